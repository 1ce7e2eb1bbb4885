"""Wrist singularity margin: |axis 5| stays this far from 0, where axes 4 and 6 line up.

docs/sources.md section 3; the margin itself is computed in compiler/robot/margins.py.
"""

from __future__ import annotations

from cad2robot.core.units import DEG
from compiler.constraints import MarginConstraint, Role
from compiler.cell.settings import Field, Threshold


class Wrist(MarginConstraint):
    name = "wrist"
    order = 10
    roles = frozenset({Role.SCORED, Role.NAMED_SINGULARITY})
    margin_key = "wrist_deg"
    what = "wrist margin (|axis 5|)"
    hint = "allow the torch to turn (--torch-turn-deg), change the torch angles, or move the work object"
    unit = "deg"
    per_si = 1.0 / DEG
    setting = Threshold("wrist_deg", Field("number", 0.0, 90.0), 10.0, DEG)
    report_key = "min_wrist_margin_deg"
    table = ("wrist deg", ".1f", 1.0)


CONSTRAINT = Wrist()
