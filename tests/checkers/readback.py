"""Read emitted programs back, independently of the emitters: points, moves and the arc state at each move.

Each reader returns (points, moves): points by name, moves in program order as `Move`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from . import arla_check, jbi_check

NUM = r"-?\d+(?:\.\d+)?(?:E[+-]?\d+)?"


@dataclass
class Move:
    instruction: str
    points: tuple[str, ...]  # (via, target) for circular moves
    lit: bool  # the arc burns during this move
    speed: str = ""
    zone: str = ""


@dataclass
class ReadPoint:
    position_mm: np.ndarray | None = None
    rotation: np.ndarray | None = None  # 3x3
    config: tuple[int, ...] | None = None
    joints_deg: np.ndarray | None = None


def _quat_matrix(q1, q2, q3, q4) -> np.ndarray:
    return Rotation.from_quat([q2, q3, q4, q1]).as_matrix()  # scipy is scalar last


def _floats(text: str) -> list[float]:
    return [float(v) for v in re.findall(NUM, text)]


# ------------------------------------------------------------------ RAPID

RAPID_MOVES = ("MoveAbsJ", "MoveJ", "MoveL", "MoveC", "ArcLStart", "ArcL", "ArcC", "ArcLEnd", "ArcCEnd")


def read_rapid(data: bytes) -> tuple[dict[str, ReadPoint], list[Move], dict]:
    text = data.decode("latin-1")
    points: dict[str, ReadPoint] = {}
    for m in re.finditer(r"CONST robtarget (\w+):=\[(.*)\];", text):
        v = _floats(m.group(2))
        points[m.group(1)] = ReadPoint(np.array(v[0:3]), _quat_matrix(*v[3:7]), tuple(int(c) for c in v[7:11]))
    for m in re.finditer(r"CONST jointtarget (\w+):=\[(.*)\];", text):
        points[m.group(1)] = ReadPoint(joints_deg=np.array(_floats(m.group(2))[0:6]))
    data_decl = {m.group(2): m.group(3) for m in re.finditer(r"CONST (speeddata|zonedata) (\w+):=\[(.*)\];", text)}
    # the program's procedure: the first PROC of the module (named after the program)
    main = text[text.index("\n  PROC ") + 1:]
    main = main[:main.index("ENDPROC")]
    main = main.split("\n  ERROR\n")[0]  # the error handler runs only on an error
    moves: list[Move] = []
    lit = False
    for line in main.splitlines():
        line = line.strip()
        if not line or line.startswith("!") or line.startswith("PROC "):
            continue
        word = re.match(r"[A-Za-z_]\w*", line).group(0)
        if word == "weld_on":
            assert not lit, "weld_on while lit"
            lit = True
        elif word == "weld_off":
            assert lit or not moves, "weld_off while off (other than the reset before the first motion)"
            lit = False
        elif word in RAPID_MOVES:
            args = [a.strip() for a in line[len(word):].rstrip(";").split(",")]
            args[0] = args[0].split("\\")[0]
            n_points = 2 if word in ("MoveC", "ArcC", "ArcCEnd") else 1
            pts = tuple(args[:n_points])
            speed, zone = args[n_points], args[-2]
            arc_lit = lit or word in ("ArcL", "ArcC", "ArcLEnd", "ArcCEnd")
            moves.append(Move(word, pts, arc_lit, speed, zone))
        elif word in ("SetDO",) and "1" in line.split(",")[-1]:
            raise AssertionError(f"arc output set outside weld_on: {line}")
    return points, moves, data_decl


# ------------------------------------------------------------------ INFORM

def yaskawa_rotation(rx, ry, rz) -> np.ndarray:
    """R = Rz Ry Rx: scipy's extrinsic x-y-z sequence."""
    return Rotation.from_euler("xyz", [rx, ry, rz], degrees=True).as_matrix()


def read_jbi(data: bytes, pulses_per_deg=None, zero_pulse=None) -> tuple[dict[str, ReadPoint], list[Move],
                                                                         jbi_check.Job]:
    """Pulse positions become joint angles with the cell's `pulses_per_deg` / `zero_pulse`."""
    job, errors = jbi_check.parse(data)
    assert not errors, errors
    points = {f"C{i:05d}": ReadPoint(np.array(v[:3]), yaskawa_rotation(*v[3:]), rconf)
              for i, (v, rconf) in job.positions.items()}
    for i, counts in job.pulses.items():
        assert pulses_per_deg is not None, "a pulse position needs the pulse data to be read"
        points[f"C{i:05d}"] = ReadPoint(joints_deg=(np.array(counts) - np.array(zero_pulse)) / np.array(pulses_per_deg))
    moves: list[Move] = []
    lit = False
    pending: list[str] = []
    for _, line in job.instructions:
        word = line.split()[0]
        if word == "ARCON":
            lit = True
        elif word == "ARCOF":
            lit = False
        elif word in ("MOVJ", "MOVL"):
            point = line.split()[1]
            def at(name):
                index = int(name[1:])
                return job.positions.get(index, job.pulses.get(index))

            if word == "MOVL" and moves and moves[-1].instruction == "MOVC" and at(point) == at(moves[-1].points[-1]):
                continue  # the zero-length step (at the arc's end) that separates two arcs: not a planned motion
            moves.append(Move(word, (point,), lit, line.split()[2], line.split()[-1]))
        elif word == "MOVC":
            pending.append(line.split()[1])
            if len(pending) == 3:  # start, circle point, end: the move is through the last two
                moves.append(Move("MOVC", tuple(pending[1:]), lit, line.split()[2], line.split()[-1]))
                pending = []
    return points, moves, job


# ------------------------------------------------------------------ ARLA-like

def read_arla(data: bytes, arc_output: int = 8) -> tuple[dict[str, ReadPoint], list[Move], arla_check.Program]:
    prog, errors = arla_check.parse(data)
    assert not errors, errors
    points = {name: ReadPoint(np.array(v[:3]), _quat_matrix(*v[3:7]), conf) for name, (v, conf) in
              prog.positions.items()}
    points.update({name: ReadPoint(joints_deg=np.array(j)) for name, j in prog.joints.items()})
    moves: list[Move] = []
    lit = False
    for _, kind, fields in prog.statements:
        if kind == "do" and fields[0] == arc_output:
            lit = bool(fields[1])
        elif kind == "move":
            point, how, via, speed, zone = fields
            moves.append(Move(how, (via, point) if via else (point,), lit, str(speed), str(zone)))
    return points, moves, prog
