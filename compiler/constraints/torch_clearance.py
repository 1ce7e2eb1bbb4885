"""Torch clearance: the torch (body, neck, nozzle) stays this far from the workpiece and the fixtures.

The nozzle's tip and the wire may touch the drawing's faces near the seam (compiler/collision/bodies.py, nozzle_exempt_mm).
"""

from __future__ import annotations

from cad2robot.core.units import MM
from compiler.collision.bodies import TORCH
from compiler.constraints import PATH, ClearanceConstraint
from compiler.cell.settings import Field, Threshold


class TorchClearance(ClearanceConstraint):
    name = "torch_clearance"
    order = 90
    stage = PATH
    what = "torch clearance"
    hint = ("change the work or travel angle, the torch turn range (--torch-turn-deg), the work object, "
            "or move the fixture")
    body_kind = TORCH
    setting = Threshold("torch_clearance_mm", Field("number", 0.0, 500.0), 5.0, MM, section="collision")
    report_key = "min_torch_clearance_mm"
    detail_key = "torch_closest"
    table = ("torch mm", ".0f", 1.0)


CONSTRAINT = TorchClearance()
