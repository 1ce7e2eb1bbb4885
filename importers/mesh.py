"""Mesh scenes (glTF/GLB, OBJ, STL, PLY, OFF) -> `Drawing`, read with trimesh (OBJ by our own reader).

Line geometry named with a WELD label becomes weld paths: glTF `LINES`, OBJ `l` records under an
`o`/`g` name, PLY edges named by a header comment (docs/seams.md). Faces are the workpiece; with
`--detect-seams` the bodies are parts and the seams where they touch are found (`importers.seams`).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path as _FilePath

import numpy as np

from .drawing import Drawing, DrawingCurve
from .errors import InputError
from cad2robot.core.curves import Line, Polyline
from .ir import Source
from .labels import is_weld_layer, parse_label
from .options import DEFAULT_READER_OPTIONS, MM_PER_UNIT, ReaderOptions, unit_name
from .seams import SeamSettings
from cad2robot.core.errors import WarningCode, WarningRecord

SUFFIXES = (".glb", ".gltf", ".obj", ".off", ".ply", ".stl")
_LINE_FORMATS = (".glb", ".gltf")  # the formats whose line geometry trimesh reads
_UNIQUE_SUFFIX = re.compile(r"_\d+$")


def read_mesh(path: str, options: ReaderOptions = DEFAULT_READER_OPTIONS) -> Drawing:
    """Read a mesh scene with its seams in millimetres; InputError when it cannot be read or has no seam.

    Of the options it reads `units` (the unit of a file that carries none: OBJ, PLY, STL, OFF;
    default mm; refused when it contradicts the file's own), `seams` (the file's bodies are parts
    and the seams where they touch are found, `importers.seams`, and welded with `seams.label`) and
    the join tolerance (a mesh without a weld line longer than it has no seams: refused). Mesh lines
    are polylines already, so the chord tolerance changes nothing here.
    """
    drawing = read_workpiece(path, options)
    # a mesh is the part, not a drawing of seams: one without weld lines (an STL read without
    # --detect-seams) would plan nothing, so it is refused; lines no longer than the join
    # tolerance are dropped as zero-length when the program is built, so they do not count
    if not any(is_weld_layer(c.layer) and c.primitive.length > options.join_tol_mm for c in drawing.curves):
        raise InputError(
            "the mesh has no seams: no line geometry is named with a WELD label",
            file=path,
            hint="name the seam lines with WELD labels (docs/seams.md), or find the seams between the parts "
                 "with --detect-seams --label 'WELD 0 ...'",
        )
    return drawing


def read_workpiece(path: str, options: ReaderOptions = DEFAULT_READER_OPTIONS) -> Drawing:
    """Read a mesh scene in millimetres as `read_mesh` does, with or without seams (a `--workpiece`)."""
    seams = options.seams
    if seams is not None:
        _check_seam_settings(seams, path)
    suffix = _FilePath(path).suffix.lower()
    if suffix == ".obj":
        scene = _read_obj(path)
    elif suffix == ".ply":
        scene = _read_ply(path)
    else:
        scene = _read_trimesh(path, suffix)

    warnings = []
    units = options.units
    file_units = scene.units
    if file_units is None and suffix in _LINE_FORMATS:
        file_units = "m"  # glTF 2.0 specification: "the units for all linear distances are meters"
    if file_units is not None and unit_name(file_units) is None:
        raise InputError(f"unknown length unit {file_units!r}", file=path, hint="export in metres or millimetres")
    file_units = None if file_units is None else unit_name(file_units)
    if file_units is not None and units is not None and MM_PER_UNIT[file_units] != MM_PER_UNIT[units]:
        raise InputError(f"the file is in {file_units}, but --units says {units}", file=path,
                         hint="leave --units out for a file that says its units")
    if file_units is None and units is None:
        mm_per_unit, unit = 1.0, "unitless"
        warnings.append(WarningRecord(f"{suffix[1:].upper()} files carry no units: unitless, read as millimetres "
                                      "(--units names them)", path, None, None, "mesh", WarningCode.UNITLESS))
    else:
        unit = file_units or units
        mm_per_unit = MM_PER_UNIT[unit]

    curves = []
    for name, points, source in scene.lines:
        points_mm = np.asarray(points, dtype=float) * mm_per_unit
        if len(points_mm) < 2:
            continue
        primitive = Line(points_mm[0], points_mm[1]) if len(points_mm) == 2 else Polyline(points_mm)
        kind = "LINE" if len(points_mm) == 2 else "POLYLINE"
        curves.append(DrawingCurve(name, kind, primitive, np.asarray(points_mm), source))
    for name in dict.fromkeys(scene.face_names):
        if is_weld_layer(name):
            raise InputError(
                f"mesh object {name!r} is named as a WELD label but has faces",
                file=path, layer=name,
                hint="a weld path must be line geometry (glTF LINES, OBJ 'l', PLY edges), not a surface",
            )
    vertices = np.asarray(scene.vertices, dtype=float).reshape(-1, 3) * mm_per_unit
    face_index = np.asarray(scene.faces, dtype=np.int64).reshape(-1, 3)
    faces = vertices[face_index] if len(face_index) else np.zeros((0, 3, 3))
    face_layers = tuple(scene.face_names)
    if seams is not None:
        from .seams import bodies, detect

        label = seams.label
        assembly = detect(bodies(vertices, face_index, list(face_layers)), seams, path)
        if not assembly.seams:
            raise InputError(
                "--detect-seams found no seam: no two parts touch along a concave edge of "
                f"{math.degrees(seams.min_angle_rad):g} to {math.degrees(seams.max_angle_rad):g} deg "
                f"at least {seams.min_length_m * 1e3:g} mm long",
                file=path, hint="check that the parts touch (not a gap), or change the cell's [seams] limits",
            )
        for number, seam in enumerate(assembly.seams, start=1):
            entity = f"seam {number}"
            primitive = (Line(seam.points_mm[0], seam.points_mm[1]) if len(seam.points_mm) == 2
                         else Polyline(seam.points_mm))
            source = Source(path, label, entity, parts=seam.parts)
            curves.append(DrawingCurve(label, primitive.kind.upper(), primitive, seam.points_mm, source))
        # the welded assembly is the workpiece: the faces of the union, each named by its part
        faces, face_layers = assembly.faces_mm, assembly.face_parts

    return Drawing(
        file=path,
        curves=tuple(curves),
        faces=faces,
        face_layers=face_layers,
        points=(),
        units=unit,
        scale_to_mm=mm_per_unit,
        version="",
        encoding="",
        layers=tuple(dict.fromkeys([name for name, _, _ in scene.lines] + list(scene.face_names))),
        skipped=scene.skipped,
        warnings=tuple(warnings),
    )


def _check_seam_settings(seams: SeamSettings, file: str) -> None:
    """The label detected seams are welded with (given, a weld label of type 0), and sane limits."""
    if not seams.label:
        raise InputError("--detect-seams needs the WELD label to weld the seams with", file=file,
                         hint="give --label 'WELD 0 <current> <voltage> <speed> <zone>', or the cell's "
                              "[seams] default_label")
    if not (0 < seams.min_angle_rad <= seams.max_angle_rad < math.pi and seams.min_length_m >= 0
            and seams.setback_m > 0 and 0 < seams.split_rad <= math.pi):
        raise InputError(f"seam settings out of range: {seams}", file=file,
                         hint="angles within 0..180 deg with min <= max, lengths 0 or more, a positive set-back")
    if not parse_label(seams.label, file=file).is_weld:
        raise InputError(f"the seam label {seams.label!r} is an arc-off label (type 1)", file=file,
                         layer=seams.label, hint="detected seams are welded: give a type 0 label")


READERS = {suffix: read_mesh for suffix in SUFFIXES}  # what `importers.load` reads with this module


@dataclass
class _Scene:
    """A mesh file before units: named lines (name, (N, 3) points, Source) and shared-vertex faces."""

    units: str | None = None
    lines: list = field(default_factory=list)
    vertices: list = field(default_factory=list)
    faces: list = field(default_factory=list)
    face_names: list = field(default_factory=list)
    skipped: dict = field(default_factory=dict)


def _read_trimesh(path: str, suffix: str) -> _Scene:
    import trimesh

    try:
        loaded = trimesh.load(path, force="scene")
    except Exception as error:  # trimesh raises many types for a bad file
        raise InputError(f"cannot read the {suffix[1:].upper()} file: {error}", file=path,
                         hint="check that the file is complete and of the type its suffix says") from None
    scene = _Scene(units=(loaded.units or "").lower() or None)
    offset = 0
    vertices, faces = [], []
    for node in loaded.graph.nodes_geometry:
        transform, geometry_name = loaded.graph[node]
        geometry = loaded.geometry[geometry_name]
        name = _label_name(geometry_name, node)
        matrix = np.asarray(transform, dtype=float)
        kind = type(geometry).__name__
        if kind == "Path3D":
            for points in _polylines(geometry, suffix in _LINE_FORMATS):
                placed = points @ matrix[:3, :3].T + matrix[:3, 3]
                scene.lines.append((name, placed, Source(path, name, f"Path3D {node}")))
        elif kind == "Trimesh" and len(geometry.faces):
            placed = np.asarray(geometry.vertices, dtype=float) @ matrix[:3, :3].T + matrix[:3, 3]
            vertices.append(placed)
            faces.append(np.asarray(geometry.faces, dtype=np.int64) + offset)
            offset += len(placed)
            scene.face_names.extend([name] * len(geometry.faces))
        else:
            scene.skipped[kind] = scene.skipped.get(kind, 0) + 1
            if is_weld_layer(name):
                raise InputError(
                    f"{kind} {node!r} is named as a WELD label but is not line geometry",
                    file=path, layer=name, hint="export the weld path as lines in glTF/GLB",
                )
    scene.vertices = np.concatenate(vertices) if vertices else np.zeros((0, 3))
    scene.faces = np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64)
    return scene


def _label_name(geometry_name: str, node: str) -> str:
    """The layer a geometry stands for: its name, or its node's when only that is a label."""
    name = geometry_name if is_weld_layer(geometry_name) or not is_weld_layer(node) else node
    # trimesh makes repeated names unique with `_<n>`; a space-separated label never ends so
    if " " in name and is_weld_layer(name):
        name = _UNIQUE_SUFFIX.sub("", name)
    return name


def _polylines(path3d, gl_lines: bool) -> list[np.ndarray]:
    """Point runs of a trimesh Path3D.

    trimesh reads a glTF `LINES` primitive as one Line through all its vertices, but the
    format means independent pairs (v0 v1, v2 v3, ...): rebuild the runs from the pairs.
    """
    vertices = np.asarray(path3d.vertices, dtype=float)
    entities = list(path3d.entities)
    if (
        gl_lines
        and len(entities) == 1
        and len(vertices) >= 2
        and len(vertices) % 2 == 0
        and np.array_equal(np.asarray(entities[0].points), np.arange(len(vertices)))
    ):
        runs, current = [], [vertices[0], vertices[1]]
        for k in range(2, len(vertices), 2):
            a, b = vertices[k], vertices[k + 1]
            if np.array_equal(a, current[-1]):
                current.append(b)
            else:
                runs.append(np.array(current))
                current = [a, b]
        runs.append(np.array(current))
        return runs
    return [np.asarray(entity.discrete(vertices), dtype=float) for entity in entities]


def _read_obj(path: str) -> _Scene:
    """An OBJ file's `v`, `f`, `l`, `o` and `g` records (trimesh drops `l` and merges objects).

    The name in force is that of the last `o` or `g` record (all of its text, so a label with
    spaces is one name); faces are split into triangles as a fan, `l` records are polylines.
    """
    try:
        with open(path, "rb") as handle:
            data = handle.read()
    except OSError as error:
        raise InputError(f"cannot read the file: {error.strerror}", file=path) from None
    scene = _Scene()
    vertices: list[list[float]] = []
    name = _FilePath(path).stem
    pending_lines = []
    faces = []
    counts: dict[str, int] = {}
    for number, raw in enumerate(data.decode("utf-8", errors="replace").splitlines(), start=1):
        record = raw.split("#", 1)[0].strip()
        if not record:
            continue
        word, _, rest = record.partition(" ")
        rest = rest.strip()
        try:
            if word == "v":
                vertices.append([float(value) for value in rest.split()[:3]])
                if len(vertices[-1]) != 3:
                    raise ValueError("a vertex needs x, y and z")
            elif word in ("o", "g"):
                name = rest or name
            elif word in ("f", "l"):
                index = [_obj_index(token, len(vertices)) for token in rest.split()]
                if word == "f":
                    if len(index) < 3:
                        raise ValueError("a face needs three vertices")
                    for k in range(1, len(index) - 1):
                        faces.append((index[0], index[k], index[k + 1]))
                        scene.face_names.append(name)
                else:
                    if len(index) < 2:
                        raise ValueError("a line needs two vertices")
                    counts[name] = counts.get(name, 0) + 1
                    pending_lines.append((name, index, number, counts[name]))
        except ValueError as error:
            raise InputError(f"cannot read the OBJ {word!r} record: {error}", file=path, line=number,
                             hint="check the file; OBJ indices start at 1") from None
    points = np.asarray(vertices, dtype=float).reshape(-1, 3)
    for name, index, number, count in pending_lines:
        if max(index) >= len(points):
            raise InputError(f"the OBJ line uses vertex {max(index) + 1}, but the file has {len(points)}",
                             file=path, line=number, layer=name, hint="check the file's vertex numbers")
        # the line number goes in the entity: program comments call a source's `line` a DXF line
        scene.lines.append((name, points[index], Source(path, name, f"OBJ l {count} (line {number})")))
    if faces and int(np.max(faces)) >= len(points):
        raise InputError(f"an OBJ face uses vertex {int(np.max(faces)) + 1}, but the file has {len(points)}",
                         file=path, hint="check the file's vertex numbers")
    scene.vertices = points
    scene.faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    return scene


def _obj_index(token: str, count: int) -> int:
    """0-based vertex index of an OBJ `f`/`l` token (`7`, `7/2/5`, `-1` = the last vertex so far)."""
    value = int(token.split("/", 1)[0])
    if value == 0:
        raise ValueError("vertex index 0 (OBJ counts from 1)")
    return value - 1 if value > 0 else count + value


def _read_ply(path: str) -> _Scene:
    """A PLY file's faces and its `edge` elements with their labels, through trimesh's PLY parser
    (trimesh's own loader refuses an edge element with a `label` property).

    An edge's label is named by a header comment: `comment label <k> WELD ...` for the edges whose
    `label` property is k, or `comment label WELD ...` for every edge of a file without that property.
    Other edges are workpiece lines (layer: the file name).
    """
    from trimesh.exchange import ply

    try:
        with open(path, "rb") as handle:
            header = []
            for raw in handle:
                text = raw.decode("utf-8", errors="replace").strip()
                header.append(text)
                if text == "end_header":
                    break
            handle.seek(0)
            elements, is_ascii, _ = ply._parse_header(handle)
            (ply._ply_ascii if is_ascii else ply._ply_binary)(elements, handle)
            edge = elements.pop("edge", None)
            mesh = ply._elements_to_kwargs(elements, fix_texture=False, image=None)
    except Exception as error:  # trimesh raises many types for a bad file
        raise InputError(f"cannot read the PLY file: {error}", file=path,
                         hint="check that the file is complete and of the type its suffix says") from None
    scene = _Scene()
    workpiece = _FilePath(path).name
    points = np.asarray(mesh.get("vertices", np.zeros((0, 3))), dtype=float).reshape(-1, 3)
    scene.vertices = points
    scene.faces = np.asarray(mesh.get("faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    scene.face_names = [workpiece] * len(scene.faces)
    if edge is None:
        return scene
    names: dict[int | None, str] = {}
    for text in header:
        words = text.split(None, 2)
        if len(words) == 3 and words[0] == "comment" and words[1] == "label":
            key, _, label = words[2].partition(" ")
            if key.isdigit() and label.strip():
                names[int(key)] = label.strip()
            else:
                names[None] = words[2].strip()
    v1, v2 = _ply_column(edge, "vertex1").astype(int), _ply_column(edge, "vertex2").astype(int)
    labels = _ply_column(edge, "label").astype(int) if "label" in edge["properties"] else None
    for k in range(len(v1)):
        if max(v1[k], v2[k]) >= len(points) or min(v1[k], v2[k]) < 0:
            raise InputError(f"PLY edge {k} uses vertex {max(v1[k], v2[k])}, but the file has {len(points)}",
                             file=path, hint="check the file's vertex numbers")
        name = names.get(int(labels[k]), workpiece) if labels is not None else names.get(None, workpiece)
        scene.lines.append((name, points[[v1[k], v2[k]]], Source(path, name, f"PLY edge {k}")))
    return scene


def _ply_column(element, name: str) -> np.ndarray:
    data = element["data"]
    column = data[name] if isinstance(data, dict) else data[name]
    return np.asarray(column).reshape(len(np.asarray(column)), -1)[:, 0]
