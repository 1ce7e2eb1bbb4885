"""Shoulder singularity margin: the wrist centre stays this far from axis 1.

docs/sources.md section 3; the margin itself is computed in compiler/robot/margins.py.
"""

from __future__ import annotations

from cad2robot.core.units import MM
from compiler.constraints import MarginConstraint, Role
from compiler.cell.settings import Field, Threshold


class Shoulder(MarginConstraint):
    name = "shoulder"
    order = 20
    roles = frozenset({Role.SCORED, Role.NAMED_SINGULARITY})
    margin_key = "shoulder_mm"
    what = "shoulder margin (wrist centre to axis 1)"
    hint = "move the work object so the seam does not pass over the robot's base axis"
    unit = "mm"
    per_si = 1.0 / MM
    setting = Threshold("shoulder_mm", Field("number", 0.0, 1000.0), 50.0, MM)
    report_key = "min_shoulder_margin_mm"
    table = ("shoulder mm", ".0f", 1.0)


CONSTRAINT = Shoulder()
