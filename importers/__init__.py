"""Front end: CAD files (DXF, meshes) -> weld-program IR (`importers.ir`).

`load(path)` picks a reader by the file suffix (`LOADERS`), then builds the program once.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable
from pathlib import Path as _FilePath

from . import dxf, mesh
from .drawing import Drawing
from .errors import InputError
from .seams import SeamSettings
from .limits import LIMIT_OPTIONS, ReaderLimits, raise_hint, reader_limits

# Every reader takes the path (a str) and the chord tolerance in mm, and returns a `Drawing`.
Reader = Callable[..., Drawing]


def _table(*formats: tuple[tuple[str, ...], Reader]) -> dict[str, Reader]:
    table: dict[str, Reader] = {}
    for suffixes, reader in formats:
        for suffix in suffixes:
            # two formats claiming one suffix would silently shadow each other
            if suffix in table:
                raise RuntimeError(f"suffix {suffix!r} is claimed by {table[suffix].__name__} and {reader.__name__}")
            table[suffix] = reader
    return table


# suffix -> reader; the one table of formats, built from the suffixes each format module owns
LOADERS: dict[str, Reader] = _table((dxf.SUFFIXES, dxf.read_dxf), (mesh.SUFFIXES, mesh.read_mesh))


def load(path, *, chord_tol_mm: float = 0.01, join_tol_mm: float = 0.01, workpiece=(), units: str | None = None,
         seams: SeamSettings | None = None, strict: bool = False, **limits):
    """Read a CAD file into a `WeldProgram`; InputError for an unknown suffix or bad content.

    `workpiece`: mesh files (any format trimesh reads) added to the drawing's faces, in the drawing's
    units and placement (a mesh that says its units keeps them). `units`: the unit of a mesh file
    that carries none (OBJ, PLY, STL, OFF; default mm). `seams`: find the seams between the mesh's
    parts (`importers.seams`, docs/seams.md) and weld them with `seams.label`. `limits` are the
    keywords of `importers.limits.ReaderLimits` (`max_entities`, `max_inserts`, ...): a file beyond
    one is refused. `strict`: the first warning (`WeldProgram.warnings`) is an InputError instead.
    """
    unknown = sorted(set(limits) - set(LIMIT_OPTIONS))
    if unknown:
        raise TypeError(f"load() got unexpected keyword argument(s) {', '.join(unknown)}")
    limits = reader_limits(str(path), **limits)
    suffix = _FilePath(path).suffix.lower()
    if _FilePath(path).is_dir():
        raise InputError("is a directory, not a drawing", file=str(path), hint="give the path of a CAD file in it")
    if suffix not in LOADERS:
        known = ", ".join(sorted(LOADERS))
        raise InputError(
            f"unknown file type {suffix or '(no suffix)'!r}",
            file=str(path),
            hint=f"cad2robot reads {known}",
        )
    for name, value in (("chord tolerance", chord_tol_mm), ("join tolerance", join_tol_mm)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise InputError(f"{name} {value} mm is not a positive number", file=str(path),
                             hint="give a tolerance such as 0.01 mm")
    _check_file(_FilePath(path), limits)
    # imported here, not at the top: scipy (chaining) then loads with the first drawing, not
    # with every `import importers.ir` of the planner and the preview
    from .weld import build_program

    reader = LOADERS[suffix]
    mesh_options = {}
    if units is not None:
        mesh_options["units"] = units
    if seams is not None:
        _check_seam_label(seams, str(path))
        mesh_options["seams"] = seams
    if mesh_options and reader is not mesh.read_mesh:
        asked = " and ".join(f for f, o in (("--units", "units"), ("--detect-seams", "seams")) if o in mesh_options)
        raise InputError(f"{asked} applies to mesh files, not {suffix} drawings", file=str(path),
                         hint="a DXF says its own units and draws its seams on WELD layers")
    options = dict(mesh_options)
    if "limits" in inspect.signature(reader).parameters:
        options["limits"] = limits
    drawing = reader(str(path), chord_tol_mm=chord_tol_mm, **options)
    program = build_program(drawing, chord_tol_mm=chord_tol_mm, join_tol_mm=join_tol_mm, limits=limits)
    if reader is mesh.read_mesh and not program.paths:
        raise InputError(
            "the mesh has no seams: no line geometry is named with a WELD label",
            file=str(path),
            hint="name the seam lines with WELD labels (docs/seams.md), or find the seams between the parts "
                 "with --detect-seams --label 'WELD 0 ...'",
        )
    for extra in workpiece:
        program = _with_workpiece(program, str(extra), drawing.scale_to_mm)
    if strict and program.warnings:
        error = program.warnings[0].as_error(InputError)
        if len(program.warnings) > 1:
            error = InputError(error.message + f" (and {len(program.warnings) - 1} more warning(s))", file=error.file,
                               line=error.line, layer=error.layer, hint=error.hint)
        raise error
    return program


def _check_file(path: _FilePath, limits: ReaderLimits) -> None:
    """The input is a readable file within the size limit."""
    if not path.is_file():
        if path.exists():
            raise InputError("is not a regular file", file=str(path), hint="give the path of a CAD file")
        raise InputError("no such file", file=str(path), hint="check the path")
    size_mb = path.stat().st_size / 1e6
    if size_mb > limits.max_file_mb:
        raise InputError(f"the file is {size_mb:.3g} MB, more than the limit of {limits.max_file_mb:g} MB",
                         file=str(path), hint=raise_hint("max_file_mb", limits))


def _with_workpiece(program, file: str, drawing_mm_per_unit: float):
    """The program with the faces of mesh `file` added to its workpiece (layer: the file's name)."""
    import dataclasses

    import numpy as np

    from cad2robot.core.units import mm_to_m

    from .ir import LayerSummary

    if not _FilePath(file).is_file():
        raise InputError("no such workpiece file", file=file, hint="check the --workpiece path")
    extra = mesh.read_mesh(file)
    if len(extra.faces) == 0:
        raise InputError("the workpiece file has no faces", file=file, hint="give a mesh with triangles")
    scale = drawing_mm_per_unit if extra.units == "unitless" else 1.0
    faces = mm_to_m(np.asarray(extra.faces, dtype=float) * scale)
    name = _FilePath(file).name
    old = program.workpiece
    layers = dict(old.layers)
    layers[name] = LayerSummary(0, 0.0, len(faces))
    faces_all = np.concatenate([old.faces_m.reshape(-1, 3, 3), faces])
    faces_all.setflags(write=False)
    face_layers = tuple(old.face_layers) + (name,) * len(faces)
    workpiece = dataclasses.replace(old, layers=layers, faces_m=faces_all, face_layers=face_layers)
    return dataclasses.replace(program, workpiece=workpiece)


def _check_seam_label(seams: SeamSettings, file: str) -> None:
    """The label detected seams are welded with (given, a weld label of type 0), and sane limits."""
    from .labels import parse_label

    if not seams.label:
        raise InputError("--detect-seams needs the WELD label to weld the seams with", file=file,
                         hint="give --label 'WELD 0 <current> <voltage> <speed> <zone>', or the cell's "
                              "[seams] default_label")
    import math

    if not (0 < seams.min_angle_rad <= seams.max_angle_rad < math.pi and seams.min_length_m >= 0
            and seams.setback_m > 0 and 0 < seams.split_rad <= math.pi):
        raise InputError(f"seam settings out of range: {seams}", file=file,
                         hint="angles within 0..180 deg with min <= max, lengths 0 or more, a positive set-back")
    if not parse_label(seams.label, file=file).is_weld:
        raise InputError(f"the seam label {seams.label!r} is an arc-off label (type 1)", file=file,
                         layer=seams.label, hint="detected seams are welded: give a type 0 label")
