"""Link clearance: the arm's moving links stay this far from the workpiece and the fixtures, and the torch
this far from the arm (pairs that touch by construction, the torch's own wrist and flange, are left out).
"""

from __future__ import annotations

from cad2robot.core.units import MM
from compiler.collision.bodies import LINKS
from compiler.constraints import PATH, ClearanceConstraint
from compiler.cell.settings import Field, Threshold


class LinkClearance(ClearanceConstraint):
    name = "link_clearance"
    order = 91
    stage = PATH
    what = "arm clearance"
    hint = "move the work object or the fixture, change the torch angles, or allow the torch to turn"
    body_kind = LINKS
    setting = Threshold("link_clearance_mm", Field("number", 0.0, 500.0), 10.0, MM, section="collision")
    report_key = "min_link_clearance_mm"
    detail_key = "link_closest"
    table = ("arm mm", ".0f", 1.0)
    marker_on_joint_moves = True


CONSTRAINT = LinkClearance()
