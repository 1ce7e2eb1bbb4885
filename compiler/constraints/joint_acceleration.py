"""Joint acceleration on the timed trajectory: every axis within its acceleration limit at every step.

Ratios to the robot's limits (defaults or the cell's); 0.1 % over is allowed for the sampling's rounding.
"""

from __future__ import annotations

from compiler.constraints.joint_velocity import JointLimitRatio


class JointAcceleration(JointLimitRatio):
    name = "joint_acceleration"
    order = 80
    what = "joint acceleration (share of the limit)"
    derivative = "qdd"
    limits = "acceleration_limits"
    reading = ("acceleration", "deg/s^2")


CONSTRAINT = JointAcceleration()
