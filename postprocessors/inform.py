"""Yaskawa INFORM job files (`.JBI`) for the NX100 controller.

Layout from REFERENCE.md section 7 and the public sources listed below (job data format, arc welding instructions).
"""

from __future__ import annotations

import datetime as _dt
import os
import textwrap
from dataclasses import dataclass

import numpy as np

from compiler.settings import Field
from compiler.program import Motion, MotionKind, Target
from cad2robot.core.spatial import euler_zyx
from cad2robot.core.units import m_to_mm, rad_to_deg

from . import text
from .base import Emitter
from .errors import EmitError
from .lowering import ArcChange, ArcOn, Move, MotionStep, Step

# Sources of the format facts below (none of them is Yaskawa's own NX100 manual, which was not
# available here; where two public sources agree the fact is taken, else it is marked assumed):
#   [NX100-OM] Yaskawa NX100 Operator's Manual 149235-1CD (RE-CSO-A031), easymanua.ls copy, section 3.9
#       "Manipulator Types" (RCONF, see compiler/confdata.py).
#   [RDK] RoboDK Motoman (INFORM) post processor, Apache-2.0, 2017, with a controller-written JBI in its
#       comments (`///DATE 2012/04/25 14:11`, `///RCONF 0,0,0,0,1,0,0,0`, `///ATTR SC,RW`).
#   [CAM] public JBI writers with Cartesian C positions (SprutCAM's Yaskawa post and several DXF/G-code
#       converters on GitHub): all write `///ATTR SC,RW,RJ` then `////FRAME USER n` for such jobs.
#   [INF] "YASKAWA YRC1000 INFORM Language" parts 4 and 6 (third-party summary of the YRC1000 manual
#       on GitHub): MOVJ/MOVL/ARCON tags and ranges; the NX100 shares these instruction forms.
#   [IMD] industrialmonitordirect.com knowledge base, "Yaskawa robot PL accuracy" and "NX100 out of
#       reach error" (MOVL V= in mm/s; PL1..8 set by parameters S1CxG033..S1CxG040).

# NX100 job names hold at most 8 characters (REFERENCE.md section 7; [RDK] cuts CALL JOB names to 8).
NAME_LENGTH = 8
# The comment instruction (') and ///COMM: 32 characters (REFERENCE.md; the NX100 manual's COMMENT
# limit as commonly quoted). A controller-written ///COMM of 31 characters is in [RDK]; [RDK] itself
# wraps comments at 29, so 32 is the upper end of what is known to load.
COMMENT_LENGTH = 32
# Position levels PL=1..8: their distances are controller parameters (S1CxG033..S1CxG040, [IMD],
# [INF] part 4), not fixed by the language. The values here are an ASSUMPTION (no public default
# table was found): set `pl_mm` in the cell's [targets.inform] table to the controller's own. A zone maps to
# the largest level that is not wider than the zone, so the robot never cuts a corner more than asked.
DEFAULT_PL_MM = (12.5, 25.0, 50.0, 100.0, 150.0, 200.0, 250.0, 300.0)
# Positions per job: an assumed conservative limit (C indices have five digits; the NX100's job
# capacity is counted in steps and memory, and no public figure for it was found; [RDK] splits
# at 2000 lines by default, a setting of that tool). Larger programs are refused, not split (yet).
MAX_POSITIONS = 9999
# ARCON/ARCSET condition tags ([INF] part 6): AC= welding current 1..999 A, AV= arc voltage
# 0.1..50.0 V (AVP= is the alternative, 50..150 % of the proper voltage); a condition file ASF#(n)
# may replace them. ARCOF alone ends the weld with the power source's own end condition.
CURRENT_RANGE_A = (1.0, 999.0)
VOLTAGE_RANGE_V = (0.1, 50.0)
# VJ= is a share of the joint speed limits, 0.01..100.00 % with two decimals ([INF] part 4, [RDK]).
VJ_RANGE = (0.01, 100.0)
# V= is the TCP speed in mm/s with one decimal ([INF] part 4, [IMD], [RDK] `V=100.0`). The unit is a
# controller setting: cells set to cm/min read the same number as cm/min ([RDK] converts to cm/min
# for such controllers), i.e. 6 times too slow: check the NX100's speed unit before running.
V_MIN_MM_S = 0.1

def yaskawa_angles_deg(rotation: np.ndarray) -> np.ndarray:
    """Rx, Ry, Rz in degrees of a rotation, Yaskawa's convention: R = Rz(rz) @ Ry(ry) @ Rx(rx).

    The tool is turned about the user frame's fixed X axis first, then fixed Y, then fixed Z
    (roll, pitch, yaw); Ry stays within [-90, 90] deg, Rx and Rz within (-180, 180]. At Ry = +-90 deg only Rz +- Rx is
    defined: Rx is then written as 0. Source: Roboception rc_visard manual, "Yaskawa pose
    format" (doc.rc-visard.com): rotation order x-y-z, computed as r_z(Rz) r_y(Ry) r_x(Rx).
    """
    # imported here, not at the top: the module head is being reworked in parallel (hoist it after the merge)
    rz, ry, rx = euler_zyx(rotation)
    angles = rad_to_deg(np.array([rx, ry, rz]))
    # -180 and +180 deg are one angle; atan2 picks by the sign of a zero: write +180 always
    return np.where(angles <= -180.0 + 0.5e-4, angles + 360.0, angles)


def source_date() -> _dt.datetime:
    """The job date: SOURCE_DATE_EPOCH (UTC) when set, for reproducible files; else the local time now."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is not None and epoch.strip():
        try:
            return _dt.datetime.fromtimestamp(int(epoch), tz=_dt.timezone.utc)
        except (ValueError, OverflowError, OSError):
            raise EmitError(f"SOURCE_DATE_EPOCH={epoch!r} is not a number of seconds since 1970",
                            hint="set it to an integer or unset it") from None
    return _dt.datetime.now()


@dataclass(frozen=True, eq=False)
class Junction(MotionStep):
    """A zero-length linear step to `at`, the end of the arc before, that ends that arc's run of MOVC points."""

    at: Target


def separate_arcs(emitter: Emitter, steps: list[Step]) -> list[Step]:
    """A `Junction` before every circular move that follows a circular move.

    A run of MOVC points is one circle to the controller, and the junction written twice would
    make a degenerate three-point circle. A linear step at the junction ends the first run (the
    NX100 manual asks for one between arcs of different curvature); every arc then is its own
    run of three points.
    """
    out: list[Step] = []
    before = None
    for step in steps:
        if isinstance(step, Move):
            if step.motion.kind is MotionKind.CIRCULAR and before is not None \
                    and before.motion.kind is MotionKind.CIRCULAR:
                out.append(Junction(step.motion, step.index, step.start))
            before = step
        out.append(step)
    return out


class InformEmitter(Emitter):
    name = "inform"
    language = "inform"
    controllers = ("NX100",)
    description = "Yaskawa NX100 INFORM"
    file_suffix = ".JBI"
    newline = "\r\n"
    encoding = "ascii"
    comment_forbidden = "'"  # a comment is ' to the end of the line: keep the text free of more
    max_identifier = NAME_LENGTH
    upper_names = True
    settings_schema = {
        "pl_mm": Field("numbers", 0.001, 10000.0, size=8, increasing=True,
                       doc="distances of the position levels PL=1..8 in mm, as set on the controller"),
    }

    LOWERINGS = Emitter.LOWERINGS + (separate_arcs,)
    STEPS = {**Emitter.STEPS, Junction: "step_junction"}

    def make_program_name(self, wanted):
        return self.names.take(wanted or "WELD", prefix="J")

    def point_name(self, index, motion, target, joint):
        return f"C{index - 1:05d}"  # positions are numbered from 0, in order of first use

    def is_joint_target(self, motion, target):
        return False  # home is written as a Cartesian point with its RCONF (no pulse data needed)

    def prepare(self):
        self.rconfs = [self.rconf(point.target) for point in self.points]

    # ---------------------------------------------------------------- limits

    def problems(self):
        problems = super().problems()
        if len(self.points) > MAX_POSITIONS:
            problems.append(EmitError(f"program {self.planned.name!r} needs {len(self.points)} positions, more "
                                      f"than a job holds ({MAX_POSITIONS})", hint="split the drawing into smaller parts"))
        for step in self.steps:
            if isinstance(step, Move):
                problems += self.move_problems(step)
            elif isinstance(step, (ArcOn, ArcChange)):
                problems += self.arc_problems(step)
        for point, values in zip(self.points, self.rconfs):
            if len(values) != 8 or any(v not in (0, 1) for v in values):
                problems.append(EmitError(f"RCONF {values} of {point.name} is not 8 flags of 0 or 1",
                                          hint="report this bug"))
        try:
            source_date()
        except EmitError as error:
            problems.append(error)
        return problems

    def move_problems(self, move: Move) -> list[EmitError]:
        motion, index = move.motion, move.index
        where = self.where(motion, index)
        if motion.kind in (MotionKind.JOINT, MotionKind.ABS_JOINT):
            percent = self.vj_percent(motion)
            if percent is None:
                return [EmitError(f"{where}: joint move without a joint speed share",
                                  hint="the planner must set Motion.joint_speed_fraction")]
            if not VJ_RANGE[0] - 1e-9 <= percent <= VJ_RANGE[1] + 1e-9:
                return [EmitError(f"{where}: joint speed share {percent:g} % is outside INFORM's VJ= range "
                                  f"{VJ_RANGE[0]}..{VJ_RANGE[1]} %",
                                  hint="set joint_move_speed_ratio in the cell between 0.0001 and 1")]
            return []
        problems = []
        if motion.kind is MotionKind.CIRCULAR and move.start is None:
            problems.append(EmitError(f"{where}: a program cannot start with a circular motion"))
        speed_mm_s = m_to_mm(motion.speed_m_s)
        # fail closed: a speed the job cannot write must not be raised to the smallest one it can
        if not speed_mm_s >= V_MIN_MM_S - 1e-9:
            src = motion.source
            problems.append(EmitError(f"TCP speed {speed_mm_s:g} mm/s is below the {V_MIN_MM_S} mm/s that INFORM's "
                                      "V= can write", file=src.file if src else None,
                                      layer=src.layer if src else None, line=src.line if src else None,
                                      hint="use a speed of at least 0.1 mm/s in the WELD label"))
        return problems

    def arc_problems(self, step) -> list[EmitError]:
        values, place = step.values, self.place(step.motion)
        # with the drawing's place known, say it once, as the error's place (file:line, layer)
        where = f"motion {step.index + 1}" if place else self.where(step.motion, step.index)
        problems = []
        if not CURRENT_RANGE_A[0] <= round(values.current_a) <= CURRENT_RANGE_A[1]:
            problems.append(EmitError(f"{where}: weld current {values.current_a} A is outside the NX100's ARCON "
                                      f"range {CURRENT_RANGE_A[0]:g}..{CURRENT_RANGE_A[1]:g} A",
                                      hint="fix the WELD label", **place))
        if not VOLTAGE_RANGE_V[0] <= round(values.voltage_v, 1) <= VOLTAGE_RANGE_V[1]:
            problems.append(EmitError(f"{where}: weld voltage {values.voltage_v} V is outside the NX100's ARCON "
                                      f"range {VOLTAGE_RANGE_V[0]:g}..{VOLTAGE_RANGE_V[1]:g} V",
                                      hint="fix the WELD label", **place))
        return problems

    # ---------------------------------------------------------------- values

    def user_frame(self) -> int:
        return int(self.cell.user_frame)

    def rconf(self, target: Target) -> tuple[int, ...]:
        from compiler.confdata import yaskawa_rconf

        return tuple(int(v) for v in yaskawa_rconf(self.robot, np.asarray(target.q, dtype=float)))

    def position(self, target: Target) -> str:
        xyz = m_to_mm(np.asarray(target.pose, dtype=float)[:3, 3])
        angles = yaskawa_angles_deg(np.asarray(target.pose)[:3, :3])
        return ",".join([text.fixed(v, 3) for v in xyz] + [text.fixed(v, 4) for v in angles])

    def pl(self, zone_m: float) -> int:
        zone_mm = m_to_mm(zone_m)
        if zone_mm <= 0:
            return 0
        table = self.setting("pl_mm", DEFAULT_PL_MM)
        level = 0
        for n, distance in enumerate(table, start=1):
            if distance <= zone_mm + 1e-9:
                level = n
        return level

    def vj_percent(self, motion: Motion) -> float | None:
        fraction = motion.joint_speed_fraction
        if fraction is None:
            fraction = self.cell.settings.joint_move_speed_ratio
        return None if fraction is None else 100.0 * float(fraction)

    def vj(self, motion: Motion) -> str:
        return text.fixed(min(max(self.vj_percent(motion), VJ_RANGE[0]), VJ_RANGE[1]), 2)

    def v(self, motion: Motion) -> str:
        return text.fixed(m_to_mm(motion.speed_m_s), 1)

    # ---------------------------------------------------------------- instructions

    def comment(self, line):
        return "'" + self.safe_comment(line, max_length=COMMENT_LENGTH)

    def comment_lines(self, line):
        # long text is wrapped into several 32-character comments, never lost
        clean = self.safe_comment(line)
        return ["'" + part for part in textwrap.wrap(clean, COMMENT_LENGTH, break_on_hyphens=False)] or ["'"]

    def provenance(self, motion):
        words = [motion.role.value]
        src = motion.source
        if src is not None:
            if src.line is not None:
                words.append(f"L{src.line}")
            words.append(src.layer)
        elif motion.role.value == "home":
            words.append("cell home")
        else:
            words.append("planner")
        return " ".join(words)

    def abs_joint_motion(self, motion, move):
        return self.joint_motion(motion, move)

    def joint_motion(self, motion, move):
        return [f"MOVJ {self.point(motion.target).name} VJ={self.vj(motion)} PL={self.pl(move.zone_m)}"]

    def linear_motion(self, motion, move):
        return [f"MOVL {self.point(motion.target).name} V={self.v(motion)} PL={self.pl(move.zone_m)}"]

    def circular_motion(self, motion, move):
        """MOVC needs three consecutive points: arc start (where the robot is), circle point, end."""
        speed = self.v(motion)
        return [f"MOVC {self.point(move.start).name} V={speed} PL=0",
                f"MOVC {self.point(motion.via).name} V={speed} PL=0",
                f"MOVC {self.point(motion.target).name} V={speed} PL={self.pl(move.zone_m)}"]

    def step_junction(self, step: Junction) -> list[str]:
        return [f"MOVL {self.point(step.at).name} V={self.v(step.motion)} PL=0"]

    def arc_tags(self, values) -> str:
        return f"AC={int(round(values.current_a))} AV={text.fixed(values.voltage_v, 1)}"

    def arc_on(self, motion, values):
        lines = self.comment_lines(f"arc on {values.describe()}")
        return lines + [f"ARCON {self.arc_tags(values)}"]

    def arc_change(self, motion, values):
        lines = self.comment_lines(f"weld values {values.describe()}")
        return lines + [f"ARCSET {self.arc_tags(values)}"]

    def arc_off(self, motion):
        return ["ARCOF"]

    # ---------------------------------------------------------------- layout

    def render(self):
        lines = ["/JOB", f"//NAME {self.program_name}", "//POS",
                 f"///NPOS {len(self.points)},0,0,0,0,0",
                 f"///USER {self.user_frame()}", f"///TOOL {int(self.cell.tool_number)}",
                 "///POSTYPE USER", "///RECTAN"]
        last_rconf = None
        for point, rconf in zip(self.points, self.rconfs):
            if rconf != last_rconf:
                lines.append("///RCONF " + ",".join(str(v) for v in rconf))
                last_rconf = rconf
            lines.append(f"{point.name}={self.position(point.target)}")
        date = source_date()
        job_comment = self.safe_comment(("SIMULATION " if self.simulate else "") + self.planned.name,
                                        max_length=COMMENT_LENGTH)
        lines += ["//INST", f"///DATE {date:%Y/%m/%d %H:%M}"]
        if job_comment:
            lines.append("///COMM " + job_comment)
        # C positions in XYZ of a user frame make a relative job ([CAM], [RDK] with its relative-job
        # switch): attribute RJ and the frame the positions are relative to. The controller needs
        # Yaskawa's relative job function for it (an option on some NX100 systems).
        lines += ["///ATTR SC,RW,RJ", f"////FRAME USER {self.user_frame()}", "///GROUP1 RB1", "NOP"]
        for line in self.header_comments():
            lines += self.comment_lines(line)
        lines += self.body()
        lines.append("END")
        return lines
