"""One plan per (robot, sample) for the whole test run: planning is deterministic and its results are
read, never changed, by the tests, so every module that judges the samples in the default cells
shares these (planned once, on first use)."""

from __future__ import annotations

from functools import lru_cache

from . import SAMPLES

ROBOTS = ("irb1400", "irb1500", "hp6", "irb140")
SAMPLE_NAMES = ("book_linear_weld", "box_frame_fillets", "tilted_arc_seam", "spline_seam", "insert_weld_groups")


@lru_cache(maxsize=None)
def planned_sample(robot_name: str, name: str):
    """(weld program, default cell, planned program) of samples/<name>.dxf on robot_name."""
    from compiler.cell import load_cell
    from compiler.planner import plan
    from importers import load

    cell = load_cell(robot_name=robot_name)
    program = load(SAMPLES / f"{name}.dxf")
    return program, cell, plan(program, cell)
