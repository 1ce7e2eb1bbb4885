"""Planning time of this tree against another checkout, side by side: A/B runs alternate in one session.

Run: python benchmarks/bench_plan_ab.py --base DIR [--seams 1000] [--repeat 5]; prints per-seam medians and the ratio.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]

# one plan in a fresh interpreter of one tree; both the tuple-returning load_cell of older trees and
# today's Cell, and the flat compiler/ of older trees, are understood, so an old checkout can be the base
DRIVER = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
sys.path.insert(0, sys.argv[1] + "/benchmarks")
from bench_plan import generated_part
try:
    from compiler.cell.loader import load_cell
except ImportError:  # a tree from before compiler/ had rooms
    from compiler.cell import load_cell
from compiler.planner import plan
program = generated_part(int(sys.argv[2]))
cell = load_cell(robot_name="irb1400")
args = (program,) + (cell if isinstance(cell, tuple) else (cell,))[::-1] if isinstance(cell, tuple) else (program, cell)
t0, c0 = time.perf_counter(), time.process_time()
plan(*args)
print(json.dumps({"wall": time.perf_counter() - t0, "cpu": time.process_time() - c0}))
"""


def run(tree: Path, seams: int) -> dict:
    out = subprocess.run([sys.executable, "-c", DRIVER, str(tree), str(seams)], capture_output=True, text=True,
                         cwd=tree, check=True)
    return json.loads(out.stdout.splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--base", required=True, help="the other checkout (e.g. a git worktree of the last release)")
    parser.add_argument("--seams", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    trees = {"base": Path(args.base).resolve(), "this": HERE}
    times = {name: [] for name in trees}
    for _ in range(args.repeat):
        for name, tree in trees.items():  # alternate, so both see the same machine load
            times[name].append(run(tree, args.seams))
    for key in ("wall", "cpu"):
        med = {name: statistics.median(t[key] for t in runs) for name, runs in times.items()}
        print(f"{key}: base {med['base'] / args.seams * 1e3:.2f} ms/seam, this {med['this'] / args.seams * 1e3:.2f} "
              f"ms/seam, ratio this/base {med['this'] / med['base']:.3f} (median of {args.repeat}, {args.seams} seams)")


if __name__ == "__main__":
    main()
