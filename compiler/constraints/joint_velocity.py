"""Joint velocity on the timed trajectory: every axis within its speed limit at every time step.

Ratios to the robot's limits (cell overrides included); 0.1 % over is allowed for the sampling's rounding.
"""

from __future__ import annotations

import numpy as np

from cad2robot.core.units import rad_to_deg
from compiler.constraints import TRAJECTORY, Constraint, Sense

TRAJECTORY_BLOCK = 8192  # time steps per block: the whole trajectory is tens of MB per array


def limit_ratio(values: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """Per time step: the largest |value| / limit over the axes, in cache-sized blocks."""
    ratio = np.empty(len(values))
    scratch = np.empty(min(len(values), TRAJECTORY_BLOCK))
    inverse = 1.0 / limits
    for a in range(0, len(values), TRAJECTORY_BLOCK):
        block, out = values[a : a + TRAJECTORY_BLOCK], ratio[a : a + TRAJECTORY_BLOCK]
        part = scratch[: len(block)]
        # axis by axis into the block's row of ratios: a max over 6 columns is slow as a reduction
        np.multiply(np.abs(block[:, 0]), inverse[0], out=out)
        for axis in range(1, values.shape[1]):
            np.multiply(np.abs(block[:, axis], out=part), inverse[axis], out=part)
            np.maximum(out, part, out=out)
    return ratio


class JointLimitRatio(Constraint):
    """A joint derivative of the trajectory against the robot's limit for it, as a share."""

    stage = TRAJECTORY
    hint = "lower the label speed, or raise the joint limits in the cell if the robot allows it"
    unit = "ratio"
    sense = Sense.MAX
    fixed_threshold = 1.0
    tolerance = 1e-3
    derivative = "qd"  # the TrajectoryContext field
    limits = "velocity_limits"  # the Robot field

    def values(self, ctx) -> np.ndarray:
        return limit_ratio(getattr(ctx, self.derivative), getattr(ctx.robot, self.limits))

    def readings(self, ctx):
        """The axis with the largest share of its limit, its |value| and the limit (degrees per s or s^2)."""
        values, limits = np.abs(getattr(ctx, self.derivative)), getattr(ctx.robot, self.limits)
        axis = np.argmax(values / limits, axis=1)
        return axis, rad_to_deg(values[np.arange(len(values)), axis]), rad_to_deg(limits[axis])


class JointVelocity(JointLimitRatio):
    name = "joint_velocity"
    order = 70
    reading = ("speed", "deg/s")
    what = "joint velocity (share of the limit)"


CONSTRAINT = JointVelocity()
