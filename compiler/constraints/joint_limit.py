"""Joint limits: every axis stays this far inside its range (the robot's, narrowed by the cell).

The distance per axis comes from compiler/robot/margins.py; the smallest over the six axes is checked. A
failure names that axis, its angle and the limit it is near ("axis 4 at -189.0 deg, limit -180.0 deg").
"""

from __future__ import annotations

import numpy as np

from cad2robot.core.units import DEG, rad_to_deg
from compiler.constraints import MarginConstraint, Role
from compiler.cell.settings import Field, Threshold


class JointLimit(MarginConstraint):
    name = "joint_limit"
    order = 50
    roles = frozenset({Role.SCORED, Role.JOINT_RANGE})  # the room the wrist unwrapping keeps from the limits
    margin_key = "joint_limit_deg"
    what = "distance to a joint limit"
    hint = "move the work object, or allow the torch to turn"
    unit = "deg"
    per_si = 1.0 / DEG
    setting = Threshold("joint_limit_margin_deg", Field("number", 0.0, 90.0), 2.0, DEG)
    report_key = "min_joint_limit_margin_deg"
    marker_on_joint_moves = True
    reading = ("angle", "deg")

    def readings(self, ctx):
        """The axis nearest to (or furthest beyond) a limit, its angle and that limit, in degrees."""
        q = ctx.q_or_zero
        lo, hi = ctx.robot.joint_limits[:, 0], ctx.robot.joint_limits[:, 1]
        to_lo, to_hi = q - lo, hi - q
        axis = np.argmin(np.minimum(to_lo, to_hi), axis=1)
        rows = np.arange(len(q))
        limit = np.where(to_lo[rows, axis] <= to_hi[rows, axis], lo[axis], hi[axis])
        return axis, rad_to_deg(q[rows, axis]), rad_to_deg(limit)


CONSTRAINT = JointLimit()
