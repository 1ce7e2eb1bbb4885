"""ARLA-like programs for the ABB S3 controller (IRB1500): the dialect defined in docs/arla.md.

No public ARLA grammar exists; this writes the documented dialect, which tests/checkers/arla_check.py checks.
"""

from __future__ import annotations

import re

import numpy as np

from compiler.program import ArcControl, Target
from compiler.cell.settings import Field
from cad2robot.core.units import m_to_mm

from . import text
from .base import Emitter, WeldValues, quaternion
from .errors import EmitError, SettingError
from .lowering import Move

KEYWORDS = frozenset("""
program endprogram main endmain tool frame jpos pos use move joint linear circle via speed fine zone
wait timeout while endwhile switch case endswitch
""".split())

# how long the arc start waits for the arc-established input: the 2 s of RAPID's weld_on (docs/arla.md)
ARC_WAIT_S = 2
# what the cell confirms before an ARLA program may light the arc: the S3's stop handling of its
# outputs is not known here (no public ARLA manual), so the arc must be cut by the cell's wiring
# on every stop (docs/postprocessors.md, "The arc when a program stops")
ARC_STOP_CHOICES = ("wired",)

# The basic S3 controller has 16 digital inputs and 16 outputs and no analog output
# (docs/sources.md section 7). Defaults used when the cell keeps the I/O-flavour names of an IRC5.
DEFAULT_ARC_OUTPUT = 8
DEFAULT_ARC_INPUT = 8
SCHEDULE_OUTPUTS = (9, 10, 11, 12)  # binary weld-schedule number, DO9 = least significant bit
IO_COUNT = 16

_DO = re.compile(r"DO([1-9]|1[0-6])\Z", re.IGNORECASE)
_DI = re.compile(r"DI([1-9]|1[0-6])\Z", re.IGNORECASE)


class ArlaEmitter(Emitter):
    name = "arla"
    language = "arla"
    controllers = ("S3",)
    description = "ABB S3, ARLA-like dialect"
    file_suffix = ".arl"
    encoding = "ascii"
    max_identifier = 16
    upper_names = True
    reserved_words = frozenset(word.upper() for word in KEYWORDS) | frozenset(
        [f"DO{n}" for n in range(1, IO_COUNT + 1)] + [f"DI{n}" for n in range(1, IO_COUNT + 1)])
    # the dialect's identifiers (docs/arla.md): 16 characters, written in capitals
    name_rules = text.NameRules(16, upper=True, reserved=reserved_words, what="ARLA program name")
    settings_schema = {
        "arc_stop": Field("string", choices=ARC_STOP_CHOICES,
                          doc="wired: the cell's wiring cuts the arc on every stop of the S3 (its run signal in "
                              "series with the arc contactor); no default, a program that lights the arc is "
                              "refused without it"),
    }

    def prepare(self):
        if self.burns_the_arc() and not self.simulate and self.setting("arc_stop", None) is None:
            raise SettingError(
                "cell: an ARLA program cannot put the arc out when the S3 stops (the dialect has no stop or error "
                "handler), and the cell does not say that its wiring does ([targets.arla] arc_stop)",
                hint='wire the arc contactor through the S3\'s run signal so that every stop cuts the arc, then set '
                     '[targets.arla] arc_stop = "wired" in the cell file (or write a --simulate program)')
        self.tool_name = self.names.take(self.cell.tool.name or "TORCH", prefix="T")
        self.frame_name = self.names.take(self.cell.wobj_name or "PART", prefix="F")
        self.arc_output, self.arc_input, self.io_problems = self._io()
        self.schedules: dict[WeldValues, int] = {}
        for motion in self.motions:
            if motion.arc_on:
                values = self.weld_values(motion)
                if values not in self.schedules:
                    self.schedules[values] = self.cell.arc.schedule_base + len(self.schedules)

    def problems(self):
        problems = super().problems() + self.io_problems
        for number in self.schedules.values():
            if not 0 <= number < 2 ** len(SCHEDULE_OUTPUTS):
                problems.append(EmitError(
                    f"weld schedule {number} cannot be selected with the {len(SCHEDULE_OUTPUTS)} schedule outputs "
                    f"DO{SCHEDULE_OUTPUTS[0]}..DO{SCHEDULE_OUTPUTS[-1]} (0..{2 ** len(SCHEDULE_OUTPUTS) - 1})",
                    hint="use fewer distinct current/voltage pairs or a lower [arc] schedule_base"))
        return problems

    def _io(self) -> tuple[int | None, int | None, list[EmitError]]:
        """S3 I/O numbers from the cell: `DO8` / `DI8`, or the documented defaults for IRC5-style names;
        None for a name that is neither, with the problem it makes."""
        arc, default = self.cell.arc, ArcControl()
        problems = []
        out = inp = None
        if arc.arc_on_output == default.arc_on_output:
            out = DEFAULT_ARC_OUTPUT
        elif match := _DO.match(arc.arc_on_output or ""):
            out = int(match.group(1))
        else:
            problems.append(EmitError(f"cell arc_on_output {arc.arc_on_output!r} is not an S3 digital output "
                                      "(DO1..DO16)", hint='set [arc] arc_on_output = "DO8" in the cell file'))
        if out in SCHEDULE_OUTPUTS:
            problems.append(EmitError(f"cell arc_on_output DO{out} is one of the weld-schedule outputs "
                                      f"DO{SCHEDULE_OUTPUTS[0]}..DO{SCHEDULE_OUTPUTS[-1]}",
                                      hint="choose another output"))
        if arc.arc_ok_input == default.arc_ok_input:
            inp = DEFAULT_ARC_INPUT
        elif arc.arc_ok_input is None:
            pass  # no arc-established input: nothing is waited on
        elif match := _DI.match(arc.arc_ok_input):
            inp = int(match.group(1))
        else:
            problems.append(EmitError(f"cell arc_ok_input {arc.arc_ok_input!r} is not an S3 digital input "
                                      "(DI1..DI16)", hint='set [arc] arc_ok_input = "DI8" in the cell file'))
        return out, inp, problems

    def point_name(self, index, motion, target, joint):
        return self.names.take("HOME" if joint else f"P{index}", prefix="P")

    # ---------------------------------------------------------------- values

    def pose(self, pose: np.ndarray) -> str:
        pose = np.asarray(pose, dtype=float)
        xyz = ",".join(text.fixed(v, 3) for v in m_to_mm(pose[:3, 3]))
        quat = ",".join(text.fixed(v, 7) for v in quaternion(pose[:3, :3]))
        return f"[{xyz}],[{quat}]"

    def confdata(self, target: Target) -> str:
        from compiler.robot.confdata import abb_confdata

        return ",".join(str(int(v)) for v in abb_confdata(self.robot, np.asarray(target.q, dtype=float)))

    def precision(self, zone: float) -> str:
        return "fine" if text.trimmed(m_to_mm(zone), 1) == "0" else f"zone {text.trimmed(m_to_mm(zone), 1)}"

    def speed(self, motion, move: Move | None = None) -> str:
        """The TCP speed in mm/s; a joint move the lowering slowed (the first) at its share of the
        plan's, as the dialect's joint moves take a speed, not a share of the joint limits."""
        speed = m_to_mm(motion.speed_m_s)
        if move is not None and move.joint_share is not None:
            planned = motion.joint_speed_fraction or self.cell.settings.joint_move_speed_ratio
            speed *= move.joint_share / float(planned)
        return text.trimmed(speed, 1)

    # ---------------------------------------------------------------- statements

    def comment(self, line):
        return ("  ! " + self.safe_comment(line)).rstrip()

    def move(self, point: str, how: str, motion, step: Move) -> list[str]:
        return [f"  move {point} {how} speed {self.speed(motion, step)} {self.precision(step.zone_m)};"]

    def abs_joint_motion(self, motion, move):
        return self.move(self.point(motion.target).name, "joint", motion, move)

    def joint_motion(self, motion, move):
        return self.move(self.point(motion.target).name, "joint", motion, move)

    def linear_motion(self, motion, move):
        return self.move(self.point(motion.target).name, "linear", motion, move)

    def circular_motion(self, motion, move):
        return self.move(self.point(motion.target).name, f"circle via {self.point(motion.via).name}", motion, move)

    def schedule_lines(self, values: WeldValues) -> list[str]:
        number = self.schedules[values]
        lines = [self.comment(f"weld schedule {number}: {values.describe()}")]
        for bit, output in enumerate(SCHEDULE_OUTPUTS):
            lines.append(f"  DO{output} = {(number >> bit) & 1};")
        return lines

    def arc_on(self, motion, values):
        lines = self.schedule_lines(values)
        lines.append(self.comment("arc on"))
        lines.append(f"  DO{self.arc_output} = 1;")
        if self.arc_input is not None:
            # at most ARC_WAIT_S: the wait's expiry stops the program, and the wiring puts the arc out
            lines.append(f"  wait DI{self.arc_input} = 1 timeout {ARC_WAIT_S};")
        return lines

    def arc_change(self, motion, values):
        return self.schedule_lines(values)

    def arc_off(self, motion):
        return [self.comment("arc off"), f"  DO{self.arc_output} = 0;"]

    # ---------------------------------------------------------------- layout

    def render(self):
        tool = self.cell.tool
        lines = ["! " + self.safe_comment(c) for c in self.header_comments()]
        if self.schedules and not self.simulate:
            lines.append("! weld schedules to set on the power source (the S3 has no analog outputs):")
            for values, number in self.schedules.items():
                lines.append("! " + self.safe_comment(f"schedule {number} = {values.describe()}"))
        lines.append(f"program {self.program_name};")
        lines.append(f"  ! torch {self.safe_comment(tool.name)}: TCP in the flange frame, mm")
        lines.append(f"  tool {self.tool_name} = {self.pose(tool.tcp)};")
        lines.append("  ! work object: the drawing origin in the robot base frame, mm")
        lines.append(f"  frame {self.frame_name} = {self.pose(self.cell.wobj)};")
        for point in self.points:
            if point.joint:
                joints = ",".join(text.fixed(v, 4) for v in self.joints_deg(point.target))
                lines.append(f"  jpos {point.name} = [{joints}];")
            else:
                lines.append(f"  pos {point.name} = {self.pose(point.target.pose)},[{self.confdata(point.target)}];")
        lines += ["main;", f"  use tool {self.tool_name};", f"  use frame {self.frame_name};",
                  self.comment("arc off before the first motion"), f"  DO{self.arc_output} = 0;"]
        lines += self.body()
        lines += ["endmain;", "endprogram;"]
        return lines
