"""One plan per (robot, sample) for the whole test run: planning is deterministic and its results are
read, never changed, by the tests, so every module that judges the samples in the default cells
shares these, and with them the golden tests (tests/update_golden.py keeps the one cache)."""

from __future__ import annotations

import os

ROBOTS = ("irb1400", "irb1500", "hp6", "irb140")
SAMPLE_NAMES = ("book_linear_weld", "box_frame_fillets", "tilted_arc_seam", "spline_seam", "insert_weld_groups")


def planned_sample(robot_name: str, name: str):
    """(weld program, default cell, planned program) of samples/<name>.dxf on robot_name."""
    import update_golden as ug

    here = os.getcwd()
    os.chdir(ug.REPO)  # the golden cache reads the samples by their repository-relative path
    try:
        planned = ug.planned(name, robot_name)
    finally:
        os.chdir(here)
    return planned.weld_program, planned.cell, planned
