"""Elbow singularity margin: the forearm stays this far from stretched out (the workspace boundary).

docs/sources.md section 3; the margin itself is computed in compiler/robot/margins.py.
"""

from __future__ import annotations

from cad2robot.core.units import DEG
from compiler.constraints import MarginConstraint, Role
from compiler.cell.settings import Field, Threshold


class Elbow(MarginConstraint):
    name = "elbow"
    order = 30
    roles = frozenset({Role.SCORED, Role.NAMED_SINGULARITY})
    margin_key = "elbow_deg"
    what = "elbow margin (forearm from stretched)"
    hint = "move the work object closer to the robot"
    unit = "deg"
    per_si = 1.0 / DEG
    setting = Threshold("elbow_deg", Field("number", 0.0, 90.0), 5.0, DEG)
    report_key = "min_elbow_margin_deg"
    table = ("elbow deg", ".1f", 1.0)


CONSTRAINT = Elbow()
