"""`cad2robot robots [--json]`: the robot models, with reach, payload, controller and target language.

The JSON form adds model name, axis names, and joint ranges and speeds in degrees.
"""

from __future__ import annotations

import json
import os
import sys

from compiler.robot.description import get_robot, list_robots
from cad2robot.core.units import m_to_mm, rad_to_deg


def add_arguments(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print a JSON list instead of a table")


def describe(robot) -> dict:
    """The robot's public data, at the edge units (mm, deg)."""
    return {
        "name": robot.name,
        "model": robot.model,
        "vendor": robot.vendor,
        "controller": robot.controller,
        "language": robot.language,
        "reach_mm": round(float(m_to_mm(robot.reach_m)), 1),
        "payload_kg": robot.payload_kg,
        "axes": list(robot.axis_names),
        "joint_limits_deg": [[round(float(v), 3) for v in row] for row in rad_to_deg(robot.joint_limits)],
        "velocity_limits_deg_s": [round(float(v), 3) for v in rad_to_deg(robot.velocity_limits)],
        "acceleration_limits_deg_s2": [round(float(v), 3) for v in rad_to_deg(robot.acceleration_limits)],
    }


def run(args) -> int:
    rows = [describe(get_robot(name)) for name in list_robots()]
    text = json.dumps(rows, indent=2) if args.json else _table(rows)
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:  # `robots | head`: the reader has gone, nothing is wrong
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0


def _table(rows: list[dict]) -> str:
    header = ("name", "model", "vendor", "controller", "language", "reach_mm", "payload_kg")
    table = [header] + [
        (r["name"], r["model"], r["vendor"], r["controller"], r["language"],
         f"{r['reach_mm']:.0f}", f"{r['payload_kg']:g}")
        for r in rows
    ]
    widths = [max(len(row[i]) for row in table) for i in range(len(header))]
    numeric = {5, 6}
    lines = []
    for row in table:
        cells = [f"{c:>{w}}" if i in numeric else f"{c:<{w}}" for i, (c, w) in enumerate(zip(row, widths))]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines)
