"""Benchmark of the DXF reader: a generated ~50 MB drawing, MB/s and ratio to the bare line split.

Run: `python benchmarks/bench_dxf.py [--mb 50] [--repeat 3] [--keep PATH | --file DXF]`; prints medians.
The whole load (read_dxf, then every primitive built and flattened) is timed in child processes.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# this checkout's packages first (not an installed copy), and the entity generator the DXF
# tests share (tests/support)
REPO = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(REPO), str(REPO / "tests")]

from importers.dxf import read_dxf  # noqa: E402
from support.dxftext import random_entity  # noqa: E402


def generate(path: Path, megabytes: float, seed: int = 1) -> int:
    rng = random.Random(seed)
    header = ("  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1015\n  9\n$DWGCODEPAGE\n  3\nANSI_1252\n"
              "  9\n$INSUNITS\n 70\n4\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n")
    target = int(megabytes * 1e6)
    chunks, size, handle, count = [header], len(header), 0x100, 0
    while size < target:
        text = random_entity(rng, handle)
        chunks.append(text)
        size += len(text)
        handle += 1
        count += 1
    chunks.append("  0\nENDSEC\n  0\nEOF\n")
    path.write_text("".join(chunks), encoding="ascii", newline="\n")
    return count


def _median_read(path: Path, repeat: int):
    """Like `_median_time` for read_dxf, whose Drawing is kept (freed outside the timing)."""
    wall, cpu, drawing = [], [], None
    for _ in range(repeat):
        drawing = None
        start, start_cpu = time.perf_counter(), time.process_time()
        drawing = read_dxf(path)
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(wall), statistics.median(cpu), drawing


def _median_time(function, repeat: int) -> tuple[float, float]:
    """Median wall time and median CPU time of this process (the CPU time is steadier when
    other jobs share the machine). What `function` builds and drops counts, so the bare
    split pays for freeing its lines as the reader does."""
    wall, cpu = [], []
    for _ in range(repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(wall), statistics.median(cpu)


def generate_file(path: Path, megabytes: float) -> int:
    """Write the benchmark drawing in a child process (the generator's garbage would otherwise
    fragment this process's heap and slow the timed runs); returns its entity count."""
    child = subprocess.run([sys.executable, __file__, "--generate-only", str(path), str(megabytes)],
                           check=True, capture_output=True, text=True)
    return int(child.stdout.strip())


def build_every_primitive(drawing) -> None:
    for curve in drawing.curves:
        curve.points_mm  # noqa: B018 - builds primitive and flattening


def measure(path: Path, repeat: int) -> dict:
    """Medians (wall and CPU s) of the bare splits, read_dxf, and the whole load (read_dxf, then every
    primitive built and flattened), each load in a fresh child process (the primitives are cached
    on the curves, so a second build in one process would measure nothing).

    `read_s` is read_dxf repeated in this process (its heap warm, like the bare splits it is compared
    with); `cold_read_s` is the read_dxf part of each fresh child's load, the first read of a
    process as a CLI run makes it, so `load_s / cold_read_s` compares two figures of the same runs."""
    def bare():
        return len(path.read_bytes().decode("cp1252").split("\n"))

    def bare_bytes():
        return len(path.read_bytes().split(b"\n"))

    t_bare, c_bare = _median_time(bare, repeat)
    t_bytes, c_bytes = _median_time(bare_bytes, repeat)
    t_read, c_read, drawing = _median_read(path, repeat)
    curves = len(drawing.curves)
    drawing = None
    loads = [json.loads(subprocess.run([sys.executable, __file__, "--load-only", str(path)], check=True,
                                       capture_output=True, text=True).stdout) for _ in range(repeat)]
    return {"size_mb": path.stat().st_size / 1e6, "curves": curves, "bare_s": t_bare, "bare_cpu_s": c_bare,
            "bytes_s": t_bytes, "bytes_cpu_s": c_bytes, "read_s": t_read, "read_cpu_s": c_read,
            "load_s": statistics.median(r["load_s"] for r in loads),
            "load_cpu_s": statistics.median(r["load_cpu_s"] for r in loads),
            "build_s": statistics.median(r["build_s"] for r in loads),
            "cold_read_s": statistics.median(r["read_s"] for r in loads)}


def _load_once(path: Path) -> dict:
    start, start_cpu = time.perf_counter(), time.process_time()
    drawing = read_dxf(path)
    read = time.perf_counter() - start
    build_every_primitive(drawing)
    return {"load_s": time.perf_counter() - start, "load_cpu_s": time.process_time() - start_cpu,
            "build_s": time.perf_counter() - start - read, "read_s": read}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mb", type=float, default=50.0, help="size of the generated DXF in MB (default 50)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per measurement, at least 3; the median is printed")
    parser.add_argument("--keep", type=Path, help="write the generated DXF here and keep it")
    parser.add_argument("--file", type=Path, help="time this DXF instead of generating one")
    args = parser.parse_args(argv)
    args.repeat = max(3, args.repeat)  # a median of fewer runs says little on a shared machine

    with tempfile.TemporaryDirectory() as tmp:
        if args.file:
            path, entities = args.file, "?"
        else:
            path = args.keep or Path(tmp) / "bench.dxf"
            entities = generate_file(path, args.mb)
        m = measure(path, args.repeat)

    size_mb = m["size_mb"]
    print(f"file: {size_mb:.1f} MB, {entities} entities ({m['curves']} curves); medians of {args.repeat}")
    print(f"{'':34s} {'wall s':>8s} {'MB/s':>7s} {'CPU s':>8s} {'MB/s':>7s}")
    for name, wall, cpu in (("bare read + decode + split('\\n')", m["bare_s"], m["bare_cpu_s"]),
                            ("bare read + bytes split", m["bytes_s"], m["bytes_cpu_s"]),
                            ("read_dxf", m["read_s"], m["read_cpu_s"]),
                            ("read_dxf, first in a fresh process", m["cold_read_s"], math.nan),
                            ("read_dxf + every primitive built", m["load_s"], m["load_cpu_s"])):
        print(f"{name:34s} {wall:8.3f} {size_mb / wall:7.1f} {cpu:8.3f} {size_mb / cpu:7.1f}")
    print(f"ratio read_dxf / bare text split: wall {m['read_s'] / m['bare_s']:.2f}, CPU "
          f"{m['read_cpu_s'] / m['bare_cpu_s']:.2f} (goal <= 3)")
    print(f"whole load / read_dxf, both in fresh processes: {m['load_s'] / m['cold_read_s']:.2f} (goal <= 2; "
          f"{m['load_s'] / m['read_s']:.2f} against the warm read_dxf); building every primitive and flattening "
          f"{m['build_s']:.2f} s ({m['curves'] / m['build_s'] / 1e3:.0f} k curves/s)")
    return 0 if math.isfinite(m["read_s"]) else 1


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--generate-only":
        print(generate(Path(sys.argv[2]), float(sys.argv[3])))
        raise SystemExit(0)
    if len(sys.argv) == 3 and sys.argv[1] == "--load-only":
        print(json.dumps(_load_once(Path(sys.argv[2]))))
        raise SystemExit(0)
    raise SystemExit(main())
