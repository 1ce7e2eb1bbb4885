"""Joint speed needed on a weld: the TCP speed of the label must not ask an axis for more than its limit.

From the sampled path itself (qd = dq/ds * v, torch turn and curvature included); only on welds, since
elsewhere the planner slows the TCP down instead.
"""

from __future__ import annotations

import numpy as np

from cad2robot.core.units import rad_to_deg
from compiler.constraints import PATH, Constraint, Role, Sense
from compiler.cell.settings import Field, Threshold


def joint_speed_ratio(robot, q: np.ndarray, s: np.ndarray, speed: np.ndarray, per_axis: bool = False) -> np.ndarray:
    """Per sample: largest |dq/ds| * v / limit over the axes, from the neighbouring intervals
    (with `per_axis`, (N, 6): each axis' own share)."""
    n = len(q)
    out = np.zeros((n, 6) if per_axis else n)
    if n < 2:
        return out
    ds = np.diff(s)
    v = np.minimum(speed[1:], speed[:-1])
    moving = (ds > 1e-9) & (v > 0)
    dq = np.abs(np.diff(q, axis=0))
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = dq / np.where(moving, ds, 1.0)[:, None] * v[:, None] / robot.velocity_limits
        ratio = np.where(moving[:, None], ratio, 0.0)
        if not per_axis:
            ratio = ratio.max(axis=1)
    ratio = np.nan_to_num(ratio, nan=0.0)
    out[:-1] = np.maximum(out[:-1], ratio)
    out[1:] = np.maximum(out[1:], ratio)
    return out


class JointSpeed(Constraint):
    name = "joint_speed"
    order = 60
    stage = PATH
    what = "joint speed needed for the TCP speed (share of the limit)"
    hint = "lower the weld speed, or move the work object away from the singular pose"
    unit = "ratio"
    sense = Sense.MAX
    # the search rules out moves between knots that need more, and slows approach and escape to it
    roles = frozenset({Role.JOINT_RATE})
    setting = Threshold("max_joint_speed_ratio", Field("number", 0.01, 1.0), 0.95)
    report_key = "max_joint_speed_ratio"
    report_digits = 4
    table = ("joint speed %", ".0f", 100.0)
    reading = ("speed", "deg/s")

    def readings(self, ctx):
        """The axis that needs the largest share of its limit, the speed it needs and its limit, deg/s."""
        ratio = joint_speed_ratio(ctx.robot, ctx.q_or_zero, ctx.s, ctx.speed, per_axis=True)
        axis = np.argmax(ratio, axis=1)
        limit = ctx.robot.velocity_limits[axis]
        return axis, rad_to_deg(ratio[np.arange(len(ratio)), axis] * limit), rad_to_deg(limit)

    def values(self, ctx) -> np.ndarray:
        ratio = joint_speed_ratio(ctx.robot, ctx.q_or_zero, ctx.s, ctx.speed)
        ratio[~ctx.reachable] = 0.0
        return ratio

    def applies(self, ctx) -> np.ndarray:
        return ctx.weld_mask


CONSTRAINT = JointSpeed()
