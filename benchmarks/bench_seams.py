"""Benchmark: `--detect-seams` on a 200,000-triangle assembly of 20 parts.

Run: python benchmarks/bench_seams.py [--runs 3] [--sections 2500]
A 1000 x 800 x 10 mm base plate (12,288 triangles) with 19 round tubes (modelled solid, 40 mm
across, 100 mm tall, `sections` facets round) standing on it, written as one binary STL. Times
`cad2robot.load(..., detect_seams=True)`: reading the STL, splitting it into parts, the
manifold3d union, the seam edges and chaining. Prints the median of `runs` wall-clock times and
of the process's CPU times.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

# the checkout this file is in, not whichever one the environment has installed
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import trimesh  # noqa: E402

import cad2robot  # noqa: E402

LABEL = "WELD 0 180 22.5 8 0"


def assembly(sections: int) -> trimesh.Trimesh:
    base = trimesh.creation.box(bounds=[[0.0, 0.0, 0.0], [1000.0, 800.0, 10.0]])
    for _ in range(5):
        base = base.subdivide()
    parts = [base]
    for k in range(19):
        row, col = divmod(k, 5)
        tube = trimesh.creation.cylinder(radius=20.0, height=100.0, sections=sections)
        tube.apply_translation([100.0 + 200.0 * col, 100.0 + 200.0 * row, 60.0])
        parts.append(tube)
    return trimesh.util.concatenate(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--sections", type=int, default=2500)
    args = parser.parse_args(argv)
    mesh = assembly(args.sections)
    with tempfile.TemporaryDirectory() as folder:
        file = Path(folder) / "assembly.stl"
        mesh.export(file)
        times, cpu = [], []
        for _ in range(args.runs):
            start, start_cpu = time.perf_counter(), time.process_time()
            program = cad2robot.load(file, detect_seams=True, label=LABEL)
            times.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)
    lengths = [p.segments[0].length_m * 1000.0 for p in program.paths]
    print(f"{len(mesh.faces):,} triangles, 20 parts: {len(program.paths)} seams "
          f"({min(lengths):.1f} .. {max(lengths):.1f} mm)")
    print(f"detect seams (load with --detect-seams): median of {args.runs} = {statistics.median(times):.2f} s "
          f"(runs: {', '.join(f'{t:.2f}' for t in times)}); CPU of this process: median "
          f"{statistics.median(cpu):.2f} s (the machine is shared: wall time counts the others' load too)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
