"""Benchmark: loading a 20-part STEP assembly with `--detect-seams` (issue 27: under 3 s).

Run: python benchmarks/bench_step.py [--runs 3]
A 1000 x 800 x 10 mm base plate with 19 hollow square tubes (60 mm across, 5 mm wall, 100 mm tall)
standing on it, 196 B-rep faces, written as AP214 by the tests' own writer (tests/support/stepwriter.py).
Times `cad2robot.load(..., detect_seams=True)`: reading the file, the placements, the faces'
tessellation and the section of every two touching solids. Prints the median wall-clock time.
Needs the `step` extra (OCP).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

# the checkout this file is in, and the tests' STEP writer
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import cad2robot  # noqa: E402

LABEL = "WELD 0 180 22.5 8 0"


def assembly_parts():
    from support.stepwriter import Part

    parts = [Part("BASE", boxes=(((0.0, 0.0, 0.0), (1000.0, 800.0, 10.0)),))]
    for k in range(19):
        row, col = divmod(k, 5)
        x, y = 70.0 + 200.0 * col, 70.0 + 200.0 * row
        parts.append(Part(f"TUBE {k + 1}", boxes=(((x, y, 10.0), (x + 60.0, y + 60.0, 110.0)),),
                          holes=(((x + 5.0, y + 5.0, 10.0), (x + 55.0, y + 55.0, 110.0)),)))
    return parts


def measure(runs: int) -> tuple[float, int, int]:
    """(median load seconds, seams found, workpiece triangles)."""
    from support.stepwriter import write_step

    with tempfile.TemporaryDirectory() as folder:
        file = write_step(Path(folder) / "assembly.step", assembly_parts())
        times = []
        for _ in range(runs):
            start = time.perf_counter()
            program = cad2robot.load(file, detect_seams=True, label=LABEL)
            times.append(time.perf_counter() - start)
    return statistics.median(times), len(program.paths), len(program.workpiece.faces_m)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args(argv)
    seconds, seams, triangles = measure(args.runs)
    print(f"20-part STEP assembly: {seconds:.2f} s (median of {args.runs}), {seams} seam path(s), "
          f"{triangles} workpiece triangles")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
