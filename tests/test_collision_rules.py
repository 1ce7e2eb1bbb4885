"""The nozzle's exempt length: only the wire and the nozzle's last `nozzle_exempt_mm` may touch the work
near the seam (docs/cell.md). Oracles: the cell file's torch chain by hand, and the hand-worked height of
the nozzle over a plate at known torch angles."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cad2robot
from compiler.collision.bodies import torch_bodies
from compiler.errors import PlanningError
from support.dxfwriter import DxfWriter

# the shipped irb1400 cell's chain (compiler/data/cells/irb1400.toml), mm in the flange frame
NECK_END = np.array([16.857, 0.0, 191.723])
NOZZLE_END = np.array([31.842, 0.0, 228.811])
WIRE_END = np.array([37.461, 0.0, 242.718])
NOZZLE_RADIUS_MM = 11.0


@pytest.mark.parametrize("exempt_mm", [15.0, 5.0, 30.0])
def test_the_exempt_tip_is_the_wire_and_the_last_stretch_of_the_nozzle(exempt_mm):
    cell = cad2robot.load_cell("irb1400", collision={"nozzle_exempt_mm": exempt_mm})
    bodies = torch_bodies(cell)
    exempt = [b for b in bodies if b.exempt]
    # by hand: the nozzle runs 40 mm along the torch axis; the cut is exempt_mm back from its end
    axis = (NOZZLE_END - NECK_END) / np.linalg.norm(NOZZLE_END - NECK_END)
    cut = NOZZLE_END - exempt_mm * axis
    assert [(tuple(np.round(b.p0 * 1e3, 6)), tuple(np.round(b.p1 * 1e3, 6))) for b in exempt] == [
        (tuple(np.round(cut, 6)), tuple(np.round(NOZZLE_END, 6))), (tuple(np.round(NOZZLE_END, 6)), tuple(np.round(WIRE_END, 6)))]
    exempt_length = sum(np.linalg.norm(b.p1 - b.p0) for b in exempt) * 1e3
    assert exempt_length == pytest.approx(exempt_mm + np.linalg.norm(WIRE_END - NOZZLE_END), abs=1e-9)


def plate_seam(tmp_path):
    dxf = DxfWriter()
    plate = dxf.layer("PLATE")
    dxf.face(plate, [(0, 0, 0), (300, 0, 0), (300, 200, 0), (0, 200, 0)])
    dxf.line(dxf.layer("WELD 0 180 22.5 8 0"), (100, 100, 0), (200, 100, 0))
    path = tmp_path / "plate.dxf"
    path.write_text(dxf.text(), encoding="ascii")
    return path


def test_the_nozzle_above_its_exempt_tip_must_clear_the_plate(tmp_path):
    """Work angle 55 deg and travel angle 25 deg lay the torch axis at 31.3 deg to the plate (cos of the
    angle to the normal = cos 55 cos 25); the nozzle's first measured point, 15 mm of wire + 15 mm of
    nozzle from the tip, is 30 sin 31.3 = 15.6 mm above the plate: 4.6 mm clear with its 11 mm radius,
    under the 5 mm threshold. The weld is refused there, and by that much."""
    program = cad2robot.load(plate_seam(tmp_path))
    cell = cad2robot.load_cell("irb1400", torch={"work_angle_deg": 55, "travel_angle_deg": 25, "turn_deg": 0})
    theta = math.pi / 2 - math.acos(math.cos(math.radians(55)) * math.cos(math.radians(25)))
    expected_mm = 30.0 * math.sin(theta) - NOZZLE_RADIUS_MM
    assert 4.0 < expected_mm < 5.0
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cell)
    weld = [f for f in info.value.failures if f.check == "torch_clearance" and f.kind == "weld"]
    assert weld, [f.message for f in info.value.failures]
    assert all("nozzle" in f.message and "PLATE" in f.message for f in weld)
    assert min(f.value for f in weld) == pytest.approx(expected_mm, abs=0.3)
    # with a steeper torch (travel angle 0: 35 deg to the plate, 6.2 mm clear) the weld itself is clear
    steeper = cad2robot.load_cell("irb1400", torch={"work_angle_deg": 55, "travel_angle_deg": 0, "turn_deg": 0})
    try:
        cad2robot.plan(program, steeper)
    except PlanningError as error:
        assert not [f for f in error.failures if f.kind == "weld"], [f.message for f in error.failures]
