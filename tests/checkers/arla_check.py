"""Strict checker of the ARLA-like dialect defined in docs/arla.md.

`check(data) -> list of error strings`; `parse(data) -> (Program, errors)` for tests that re-read positions and statements.
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass, field

NUM = r"-?\d+(?:\.\d+)?"
NAME = r"[A-Z][A-Z0-9_]{0,15}"
KEYWORDS = set("""program endprogram main endmain tool frame jpos pos use move joint linear circle via speed
fine zone wait timeout while endwhile do switch case endswitch""".split())
XYZQ = rf"\[({NUM}),({NUM}),({NUM})\],\[({NUM}),({NUM}),({NUM}),({NUM})\]"
DECL_POSE = re.compile(rf"  (tool|frame) ({NAME}) = {XYZQ};\Z")
DECL_JPOS = re.compile(rf"  jpos ({NAME}) = \[({NUM}),({NUM}),({NUM}),({NUM}),({NUM}),({NUM})\];\Z")
DECL_POS = re.compile(rf"  pos ({NAME}) = {XYZQ},\[(-?\d+),(-?\d+),(-?\d+),(\d+)\];\Z")
USE = re.compile(rf"  use (tool|frame) ({NAME});\Z")
MOVE = re.compile(rf"  move ({NAME}) (joint|linear|circle via ({NAME})) speed ({NUM}) (fine|zone ({NUM}));\Z")
SET_DO = re.compile(r"  DO(\d+) = ([01]);\Z")
WAIT_DI = re.compile(r"  wait DI(\d+) = ([01]) timeout ([1-9]\d*);\Z")  # every wait has its time-out
WHILE = re.compile(r"  while DI(\d+) = ([01]) do\Z")
COMMENT = re.compile(r"\s*!([ -~]*)\Z")


@dataclass
class Program:
    name: str = ""
    poses: dict[str, tuple[str, list[float]]] = field(default_factory=dict)  # tool/frame name -> (kind, 7 values)
    positions: dict[str, tuple[list[float], tuple[int, ...]]] = field(default_factory=dict)  # xyz+quat, confdata
    joints: dict[str, list[float]] = field(default_factory=dict)
    statements: list[tuple[int, str, tuple]] = field(default_factory=list)  # (line, kind, fields)
    comments: list[str] = field(default_factory=list)


def parse(data: bytes) -> tuple[Program, list[str]]:
    prog = Program()
    errors: list[str] = []
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError as e:
        return prog, [f"byte {e.start}: not ASCII"]
    if "\r" in text:
        errors.append("CR in file (lines end with LF only)")
    if not text.endswith("\n"):
        errors.append("file does not end with a line end")
    lines = text[:-1].split("\n") if text.endswith("\n") else text.split("\n")
    section = "head"  # head -> decl -> main -> done
    names: dict[str, str] = {}
    used = {"tool": None, "frame": None}
    loops = 0

    def error(n, message):
        errors.append(f"line {n}: {message}")

    def declare(n, name, kind):
        if name.lower() in KEYWORDS or re.fullmatch(r"D[IO]\d+", name):
            error(n, f"{name} is a keyword or an I/O name")
        if name in names:
            error(n, f"{name} declared twice")
        names[name] = kind

    for n, line in enumerate(lines, 1):
        if line != line.rstrip():
            error(n, "trailing white space")
        if not line.strip():
            continue
        if m := COMMENT.match(line):
            prog.comments.append(m.group(1))
            continue
        if section == "head":
            if m := re.fullmatch(rf"program ({NAME});", line):
                prog.name = m.group(1)
                section = "decl"
            else:
                error(n, f"expected `program NAME;`, found {line!r}")
            continue
        if section == "decl":
            if line == "main;":
                section = "main"
            elif m := DECL_POSE.match(line):
                kind, name = m.group(1), m.group(2)
                declare(n, name, kind)
                values = [float(v) for v in m.groups()[2:]]
                _check_quaternion(n, values[3:], error)
                prog.poses[name] = (kind, values)
            elif m := DECL_JPOS.match(line):
                declare(n, m.group(1), "jpos")
                prog.joints[m.group(1)] = [float(v) for v in m.groups()[1:]]
            elif m := DECL_POS.match(line):
                declare(n, m.group(1), "pos")
                values = [float(v) for v in m.groups()[1:8]]
                conf = tuple(int(v) for v in m.groups()[8:])
                _check_quaternion(n, values[3:], error)
                if not all(-4 <= c <= 3 for c in conf[:3]) or not 0 <= conf[3] <= 7:
                    error(n, f"confdata {conf} out of range (quadrants -4..3, cfx 0..7)")
                prog.positions[m.group(1)] = (values, conf)
            else:
                error(n, f"not a declaration: {line!r}")
            continue
        if section == "main":
            if line == "endmain;":
                if loops:
                    error(n, "while without endwhile")
                section = "end"
            elif m := USE.match(line):
                kind, name = m.groups()
                if names.get(name) != kind:
                    error(n, f"{name} is not a declared {kind}")
                used[kind] = name
                prog.statements.append((n, "use", (kind, name)))
            elif m := MOVE.match(line):
                point, how, via, speed, _, zone = m.groups()
                if used["tool"] is None or used["frame"] is None:
                    error(n, "move before `use tool` and `use frame`")
                kind = names.get(point)
                if kind not in ("pos", "jpos"):
                    error(n, f"{point} is not a declared position")
                if kind == "jpos" and how != "joint":
                    error(n, f"{point} is a joint position: only `joint` can move to it")
                if via is not None and names.get(via) != "pos":
                    error(n, f"circle point {via} is not a declared pos")
                if float(speed) <= 0:
                    error(n, "speed must be positive")
                if zone is not None and float(zone) <= 0:
                    error(n, "zone must be positive (use fine)")
                prog.statements.append((n, "move", (point, how.split()[0], via, float(speed),
                                                    0.0 if zone is None else float(zone))))
            elif m := SET_DO.match(line):
                if not 1 <= int(m.group(1)) <= 16:
                    error(n, f"DO{m.group(1)}: the S3 has DO1..DO16")
                prog.statements.append((n, "do", (int(m.group(1)), int(m.group(2)))))
            elif m := WAIT_DI.match(line):
                if not 1 <= int(m.group(1)) <= 16:
                    error(n, f"DI{m.group(1)}: the S3 has DI1..DI16")
                prog.statements.append((n, "wait", (int(m.group(1)), int(m.group(2)), int(m.group(3)))))
            elif m := WHILE.match(line):
                loops += 1
                prog.statements.append((n, "while", (int(m.group(1)), int(m.group(2)))))
            elif line == "  endwhile;":
                if not loops:
                    error(n, "endwhile without while")
                loops = max(0, loops - 1)
                prog.statements.append((n, "endwhile", ()))
            else:
                error(n, f"not a statement: {line!r}")
            continue
        if section == "end":
            if line == "endprogram;":
                section = "done"
            else:
                error(n, f"expected `endprogram;`, found {line!r}")
            continue
        error(n, f"text after endprogram: {line!r}")
    if section != "done":
        errors.append(f"file ends before `endprogram;` (in the {section} part)")
    return prog, errors


def _check_quaternion(n, quat, error):
    norm = math.sqrt(sum(v * v for v in quat))
    if abs(norm - 1.0) > 1e-6:
        error(n, f"quaternion norm {norm:.9f} is not 1")


def check(data: bytes) -> list[str]:
    return parse(data)[1]


if __name__ == "__main__":
    status = 0
    for path in sys.argv[1:]:
        for problem in check(open(path, "rb").read()):
            print(f"{path}: {problem}")
            status = 1
    sys.exit(status)
