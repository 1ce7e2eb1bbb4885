"""Typed settings of a cell: the schema of one cell-file key (`Field`) and the planner settings in SI.

The cell loader (compiler/cell.py) fills them; constraints and emitters declare their own keys with `Field`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Callable, Mapping

from cad2robot.core.units import DEG


@dataclass(frozen=True)
class Field:
    """One key of a cell file: its kind and, for numbers, the closed range it must lie in.

    `numbers` is a list of `size` numbers (any length when size is None), each within [lo, hi],
    in increasing order when `increasing`. Emitters declare their `[targets.<name>]` keys with it.
    """

    kind: str  # "number", "int", "string", "vec3", "vec4", "vec6", "bool", "limits6", "numbers"
    lo: float | None = None
    hi: float | None = None
    size: int | None = None
    increasing: bool = False
    doc: str = ""
    choices: tuple[str, ...] = ()  # for a string: the values it may take (any when empty)



@dataclass(frozen=True)
class Threshold:
    """The cell key of a constraint's threshold: `[<section>] <key>` in file units, and to SI."""

    key: str  # e.g. "wrist_deg"
    field: Field
    default: float  # in the file's units
    si_per_unit: float = 1.0  # DEG for degrees, MM for millimetres, 1 for ratios
    section: str = "thresholds"  # the cell-file section that holds the key

    def to_si(self, value) -> float:
        return float(value) * self.si_per_unit


def default_thresholds() -> Mapping[str, float]:
    """Every constraint's default threshold, SI (what a cell without [thresholds] gets)."""
    from compiler.constraints import CONSTRAINTS

    return MappingProxyType({c.name: c.setting.to_si(c.setting.default) for c in CONSTRAINTS if c.setting is not None})


@dataclass(frozen=True)
class PlanSettings:
    """Planner settings of a cell, SI units (see docs/cell.md for the file form in mm/deg)."""

    work_angle_rad: float = 0.0  # torch tilt about the travel direction from the reference direction
    travel_angle_rad: float = 0.0  # torch tilt in the travel plane: > 0 push (points ahead), < 0 pull
    turn_rad: float = math.pi  # allowed turn of the torch about its own axis, +- (0 = must not turn)
    turn_step_rad: float = 15.0 * DEG  # grid of the turn search
    turn_rate_rad_m: float = 1.0 * DEG / 0.001  # fastest turn about the torch axis per metre of travel (1 deg/mm)
    approach_m: float = 0.050  # generated approach distance along the torch axis
    retract_m: float = 0.050  # generated retract distance along the torch axis
    generated_speed_m_s: float = 0.050  # TCP speed of generated approach and retract moves
    joint_move_speed_ratio: float = 1.0  # share of the joint limits used by joint moves
    max_step_m: float = 0.001  # path samples at most this far apart
    max_step_rad: float = 1.0 * DEG  # and the torch turns at most this much between them
    ramp_m: float = 0.001  # speed ramp at a stop on a weld (TCP acceleration v^2 / (2 ramp))
    air_acceleration_m_s2: float = 2.0  # TCP acceleration cap on approach/escape (arc off)
    time_step_s: float = 0.004  # output trajectory step
    corner_rad: float = 1.0 * DEG  # tangent jump above which the TCP stops and the torch reorients
    face_tolerance_m: float = 0.0005  # a workpiece face within this of the seam is next to it
    allow_restarts: bool = False  # a weld no one configuration can make may be split, with a restart between parts
    restart_overlap_m: float = 0.010  # a restarted part begins this far back over the bead already laid
    # constraint name -> its threshold in SI (each constraint declares its cell key and default)
    thresholds: Mapping[str, float] = field(default_factory=lambda: default_thresholds())

    def threshold(self, name: str) -> float:
        """The SI threshold of the constraint `name` (compiler/constraints/)."""
        return self.thresholds[name]

    # the two thresholds the sampling planner and the search read, asked of the table by role
    @property
    def joint_limit_margin_rad(self) -> float:
        """The room kept from the joint limits: the threshold of the `Role.JOINT_RANGE` constraint."""
        from compiler.constraints import Role, bind

        return bind(self).one(Role.JOINT_RANGE).si

    @property
    def max_joint_speed_ratio(self) -> float:
        """The share of the joint speed limits a path's TCP speed may ask: the `Role.JOINT_RATE` constraint's."""
        from compiler.constraints import Role, bind

        return bind(self).one(Role.JOINT_RATE).si
