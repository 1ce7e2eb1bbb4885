"""Benchmark: `compiler.collision.bodies.near_seam` (which samples the torch's tip may touch the work at) on a long path.

Run: python benchmarks/bench_near_seam.py [-n 1000000] [--runs 3]
A path of n samples 1 mm apart in rows 10 m long and 50 mm apart, alternating 1,000-sample welds
with 1,000-sample air moves 10 mm above the row, reach 15 mm (the cells' nozzle_exempt_mm): the air
samples next to a weld's ends are near it, the others not. Seconds of CPU of this process, median of the runs. Target: under 2 s at 10^6.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

# the checkout this file is in, not whichever one the environment has installed
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from compiler.collision.bodies import near_seam  # noqa: E402

REACH_M = 0.015


def long_path(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A raster over a table: rows 10 m long, 50 mm apart, one sample a mm (10^6 samples: 100 rows)."""
    k = np.arange(n)
    row, along = k // 10_000, (k % 10_000) * 1e-3
    x = np.where(row % 2 == 0, along, 10.0 - along)
    weld = (k // 1000) % 2 == 0
    return np.stack([x, row * 0.050, np.where(weld, 0.0, 0.010)], axis=1), weld


def measure(n: int, runs: int) -> float:
    points, weld = long_path(n)
    times = []
    for _ in range(runs):
        start = time.process_time()
        near_seam(points, weld, REACH_M)
        times.append(time.process_time() - start)
    return statistics.median(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=1_000_000, help="path samples")
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args(argv)
    print(f"near_seam: {args.n} samples, reach {REACH_M * 1e3:g} mm: median {measure(args.n, args.runs):.3f} s CPU "
          f"of {args.runs}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
