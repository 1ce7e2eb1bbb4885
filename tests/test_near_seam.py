"""The near-seam exemption: the nozzle's tip and the wire may touch the work at the seam and within
`nozzle_exempt_mm` of it, nowhere else (docs/cell.md, compiler/collision/bodies.py `near_seam`).

Oracles: hand-placed points at known distances from a weld sample, and drawings whose approach runs
on the plate from a hand-chosen distance to the seam (the TCP's distance to the seam is the drawing's).
"""

from __future__ import annotations

import numpy as np
import pytest

import cad2robot
from compiler.collision.bodies import near_seam
from compiler.errors import PlanningError
from support.dxfwriter import DxfWriter

SEAM = "WELD 0 180 22.5 8 0"
AIR = "WELD 1 0 0 100 0"
SEAM_START_MM = np.array([100.0, 100.0, 0.0])


@pytest.mark.parametrize("gap_mm, near", [(14.9, True), (15.0, True), (15.1, False), (20.0, False)])
def test_a_sample_is_near_the_seam_up_to_the_reach_and_no_further(gap_mm, near):
    weld_points = np.array([[0.0, 0.0, 0.0], [0.01, 0.0, 0.0], [0.02, 0.0, 0.0]])
    # off the seam's first point, sideways and back (the distance is what counts, not the direction)
    direction = np.array([-3.0, 4.0, 0.0]) / 5.0
    points = np.vstack([weld_points, gap_mm * 1e-3 * direction])
    weld = np.array([True, True, True, False])
    assert near_seam(points, weld, 0.015).tolist() == [True, True, True, near]
    # the weld samples are near by their nature, whatever the reach
    assert near_seam(points, weld, 0.0).tolist() == [True, True, True, False]


def grazing_approach(tmp_path, graze_mm: float):
    """A plate at z = 0 with a seam on it from (100, 100) to (200, 100) mm; the approach comes straight
    down onto the plate `graze_mm` before the seam's start and runs on the plate to it."""
    dxf = DxfWriter()
    plate = dxf.layer("PLATE")
    dxf.face(plate, [(0, 0, 0), (300, 0, 0), (300, 200, 0), (0, 200, 0)])
    weld, air = dxf.layer(SEAM), dxf.layer(AIR)
    x = 100.0 - graze_mm
    dxf.line(air, (x, 100, 30), (x, 100, 0))
    dxf.line(air, (x, 100, 0), (100, 100, 0))
    dxf.line(weld, (100, 100, 0), (200, 100, 0))
    dxf.line(air, (200, 100, 0), (230, 100, 30))
    path = tmp_path / f"graze_{graze_mm:g}.dxf"
    path.write_text(dxf.text(), encoding="ascii")
    return path


@pytest.mark.parametrize("exempt_mm, graze_mm", [(15.0, 20.0), (10.0, 15.0)])
def test_an_approach_that_touches_the_plate_beyond_the_reach_is_refused(tmp_path, exempt_mm, graze_mm):
    program = cad2robot.load(grazing_approach(tmp_path, graze_mm))
    cell = cad2robot.load_cell("irb1400", collision={"nozzle_exempt_mm": exempt_mm})
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cell)
    touching = [f for f in info.value.failures if f.check == "torch_clearance"]
    assert touching, [f.message for f in info.value.failures]
    for failure in touching:
        assert failure.kind == "approach" and failure.value < 5.0
        # where it touches is farther from the seam than the exemption reaches, by the drawing
        gap_mm = np.linalg.norm(np.asarray(failure.tcp_m) * 1e3 - SEAM_START_MM)
        assert gap_mm > exempt_mm, (failure.message, gap_mm)


@pytest.mark.parametrize("exempt_mm, graze_mm", [(15.0, 10.0), (25.0, 20.0)])
def test_an_approach_that_touches_the_plate_within_the_reach_plans(tmp_path, exempt_mm, graze_mm):
    program = cad2robot.load(grazing_approach(tmp_path, graze_mm))
    cell = cad2robot.load_cell("irb1400", collision={"nozzle_exempt_mm": exempt_mm})
    planned = cad2robot.plan(program, cell)
    approach = [s for s in planned.report.segments if s.kind == "approach"]
    assert approach and planned.report.to_dict()["failures"] == []
