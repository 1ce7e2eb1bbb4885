"""`cad2robot inspect FILE [--json]`: read a CAD file and show its weld paths.

A table for people, or the JSON form documented in docs/ir.md (millimetres, stable rounding).
"""

from __future__ import annotations

from cad2robot.commands import print_warnings
from cad2robot.options import add_drawing_arguments, reader_options

import json
import math
import re
import sys

import numpy as np

from importers.ir import Segment, WeldProgram
from cad2robot.core.units import m_to_mm, rad_to_deg

DECIMALS = 6  # mm: a nanometre, far below any chord or join tolerance, so output is stable


def add_arguments(parser) -> None:
    add_drawing_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the documented JSON form instead of a table")
    parser.add_argument("--verbose", action="store_true", help="list every path drawn without an approach or escape")


def run(args) -> int:
    from cad2robot.api import load

    program = load(args.file, reader_options(args))
    print_warnings("inspect", program.warnings)
    text = dumps(program_json(program)) if args.json else table(program, args.verbose)
    print(text)
    sys.stdout.flush()  # a closed pipe (`| head`) is handled once, in cad2robot/cli.py
    return 0


def _num(value) -> float:
    value = round(float(value), DECIMALS)
    return value + 0.0  # no "-0.0"


def _mm(value) -> float:
    return _num(m_to_mm(float(value)))


def _points(points_m) -> list:
    return [[_num(c) for c in p] for p in np.asarray(m_to_mm(np.asarray(points_m, dtype=float)))]


def _vector(v) -> list:
    return [_num(c) for c in np.asarray(v, dtype=float)]


def primitive_json(curve) -> dict:
    """The exact curve in millimetres (directions unitless, angles in degrees)."""
    kind = curve.kind
    if kind == "line":
        return {"type": "line", "start_mm": _points([curve.start])[0], "end_mm": _points([curve.end])[0]}
    if kind == "arc":
        return {
            "type": "arc",
            "center_mm": _points([curve.center])[0],
            "normal": _vector(curve.normal),
            "radius_mm": _mm(curve.radius),
            "start_mm": _points([curve.start])[0],
            "mid_mm": _points([curve.mid])[0],
            "end_mm": _points([curve.end])[0],
            "sweep_deg": _num(rad_to_deg(curve.sweep)),
        }
    if kind == "ellipse":
        return {
            "type": "ellipse",
            "center_mm": _points([curve.center])[0],
            "u_axis_mm": _points([curve.u_axis])[0],
            "v_axis_mm": _points([curve.v_axis])[0],
            "t0_deg": _num(rad_to_deg(curve.t0)),
            "t1_deg": _num(rad_to_deg(curve.t1)),
        }
    if kind == "composite":
        return {"type": "composite", "pieces": [primitive_json(piece) for piece in curve.pieces]}
    out = {"type": kind, "start_mm": _points([curve.start])[0], "end_mm": _points([curve.end])[0]}
    for name in ("degree", "knots", "weights"):
        value = getattr(curve, name, None)
        if value is not None:
            out[name] = int(value) if name == "degree" else [_num(v) for v in np.asarray(value, dtype=float)]
    control = getattr(curve, "control_points", None)
    if control is not None:
        out["control_points_mm"] = _points(control)
    return out


def segment_json(segment: Segment) -> dict:
    label = segment.label
    source = segment.source
    return {
        "kind": segment.kind.value,
        "layer": source.layer,
        "label": {
            "type": label.type,
            "current_a": _num(label.current_a),
            "voltage_v": _num(label.voltage_v),
            "wire_feed": None if label.wire_feed_m_min is None else _num(label.wire_feed_m_min),
            "speed_mm_s": _mm(label.speed_m_s),
            "zone_mm": _mm(label.zone_m),
        },
        "primitive": primitive_json(segment.curve),
        "points_mm": _points(segment.points_m),
        "length_mm": _mm(segment.length_m),
        "reversed": segment.reversed,
        "source": {
            "file": source.file,
            "entity": source.entity,
            "handle": source.handle,
            "line": source.line,
            "block_path": list(source.block_path),
            **({"parts": list(source.parts)} if source.parts else {}),
            **({"part": source.part} if source.part else {}),
        },
    }


def program_json(program: WeldProgram) -> dict:
    """The `inspect --json` document (docs/ir.md, "inspect --json")."""
    return {
        "file": program.source_file,
        "units": "mm",
        "drawing_units": program.units,
        "paths": [
            {
                "segments": [segment_json(s) for s in path.segments],
                "has_approach": path.has_approach,
                "has_escape": path.has_escape,
            }
            for path in program.paths
        ],
        "workpiece": {
            "layers": {
                name: {"entities": layer.entities, "length_mm": _mm(layer.length_m), "faces": layer.faces}
                for name, layer in program.workpiece.layers.items()
            },
            "faces": int(len(program.workpiece.faces_m)),
        },
        "skipped": dict(sorted(program.skipped.items())),
        "warnings": [w.to_dict() for w in program.warnings],
    }


_FLAT_LIST = re.compile(r"\[[^\[\]{}\"]*\]")


def dumps(document: dict) -> str:
    """JSON with two-space indents and every list of numbers on one line (a point per line)."""
    text = json.dumps(document, indent=2, ensure_ascii=False)
    return _FLAT_LIST.sub(lambda m: "[" + ", ".join(m.group(0)[1:-1].split()).replace(",,", ",") + "]", text)


def _fixed(value: float, digits: int) -> str:
    return f"{value:.{digits}f}" if math.isfinite(value) else str(value)


def table(program: WeldProgram, verbose: bool = False) -> str:
    """Readable summary: one row per segment, then what is missing, the workpiece, the warning count."""
    header = ("path", "seg", "kind", "layer", "length mm", "speed mm/s", "zone mm", "current A", "voltage V",
              "wire m/min")
    rows = []
    for p, path in enumerate(program.paths, start=1):
        for s, segment in enumerate(path.segments, start=1):
            label = segment.label
            rows.append((
                str(p), str(s), segment.kind.value, segment.source.layer,
                _fixed(m_to_mm(segment.length_m), 3), _fixed(m_to_mm(label.speed_m_s), 1),
                _fixed(m_to_mm(label.zone_m), 1), _fixed(label.current_a, 1), _fixed(label.voltage_v, 1),
                "-" if label.wire_feed_m_min is None else _fixed(label.wire_feed_m_min, 2),
            ))
    count = sum(len(path.segments) for path in program.paths)
    lines = [f"{program.source_file}: {len(program.paths)} path(s), {count} segment(s), drawing units {program.units}"]
    if rows:
        widths = [max(len(r[k]) for r in rows + [header]) for k in range(len(header))]
        numeric = set(range(4, len(header)))

        def cells(row):
            return "  ".join(c.rjust(w) if k in numeric else c.ljust(w) for k, (c, w) in enumerate(zip(row, widths)))

        lines.append(cells(header).rstrip())
        lines.extend(cells(row).rstrip() for row in rows)
    lacking = []
    for p, path in enumerate(program.paths, start=1):
        missing = [name for name, present in (("approach", path.has_approach), ("escape", path.has_escape)) if not present]
        if missing and path.welds:
            lacking.append(f"path {p}: no {' and no '.join(missing)} (the planner generates it along the torch axis)")
    if len(lacking) == 1 or (lacking and verbose):
        lines.extend(lacking)
    elif lacking:
        lines.append(f"{len(lacking)} paths have no drawn approach or escape (the planner generates them along the "
                     "torch axis; --verbose lists them)")
    layers = program.workpiece.layers
    if layers:
        lines.append("workpiece:")
        for name, layer in layers.items():
            lines.append(
                f"  {name}: {layer.entities} entities, {_fixed(m_to_mm(layer.length_m), 3)} mm, {layer.faces} faces"
            )
    lines.extend(_parts(program))
    if program.skipped:
        lines.append("skipped: " + ", ".join(f"{k} {v}" for k, v in sorted(program.skipped.items())))
    if program.warnings:
        lines.append(f"{len(program.warnings)} warning(s), printed on stderr")
    return "\n".join(lines)


def _parts(program: WeldProgram) -> list[str]:
    """A STEP assembly's parts, each with the weld paths on it (drawn on it, or detected beside it)."""
    if not program.source_file.lower().endswith((".step", ".stp")):
        return []
    paths_of: dict[str, list[int]] = {}
    chains: dict[str, tuple[str, ...]] = {}
    for p, path in enumerate(program.paths, start=1):
        for segment in path.welds:
            source = segment.source
            for part in ((source.part,) if source.part else ()) + tuple(source.parts):
                if p not in paths_of.setdefault(part, []):
                    paths_of[part].append(p)
                if source.part == part and source.block_path:
                    chains[part] = source.block_path
    names = list(dict.fromkeys([name for name, layer in program.workpiece.layers.items() if layer.faces]
                               + list(paths_of)))
    lines = ["parts:"] if names else []
    for name in names:
        layer = program.workpiece.layers.get(name)
        where = " / ".join(chains.get(name, ()) + (name,))
        paths = paths_of.get(name, [])
        seams = f"weld path(s) {', '.join(map(str, paths))}" if paths else "no weld path"
        lines.append(f"  {where}: {layer.faces if layer else 0} faces, {seams}")
    return lines
