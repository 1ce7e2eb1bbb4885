"""Front end: CAD files (DXF, meshes, STEP) -> weld-program IR (`importers.ir`).

`load(path)` picks a reader by the file suffix (`LOADERS`), then builds the program once.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path as _FilePath

from . import dxf, mesh, step
from .drawing import Drawing
from .errors import InputError
from .limits import ReaderLimits, raise_hint
from .options import ReaderOptions

# Every reader is `reader(path: str, options: ReaderOptions) -> Drawing`; what only one format
# needs (its units, the seams of a mesh) it checks itself.
Reader = Callable[[str, ReaderOptions], Drawing]


def _table(*formats: dict[str, Reader]) -> dict[str, Reader]:
    table: dict[str, Reader] = {}
    for readers in formats:
        for suffix, reader in readers.items():
            # two formats claiming one suffix would silently shadow each other
            if suffix in table:
                raise RuntimeError(f"suffix {suffix!r} is claimed by {table[suffix].__name__} and {reader.__name__}")
            table[suffix] = reader
    return table


# suffix -> reader; the one table of formats, built from the `READERS` entries each format module exports
LOADERS: dict[str, Reader] = _table(dxf.READERS, mesh.READERS, step.READERS)


def load(path, options: ReaderOptions | None = None, **keywords):
    """Read a CAD file into a `WeldProgram`; InputError for an unknown suffix or bad content.

    `options` is the `ReaderOptions` record (importers/options.py: tolerances, `workpiece` meshes,
    `units`, `seams`, `strict`, `limits`); or give its fields (and the limits one by one,
    `max_inserts=20000`) as keywords, built into the record once. `workpiece` meshes are added to
    the drawing's faces in the drawing's units and placement (a mesh that says its units keeps
    them). `strict`: the first warning (`WeldProgram.warnings`) is an InputError instead.
    """
    if options is None:
        options = ReaderOptions.of(str(path), **keywords)
    elif keywords:
        raise TypeError(f"give the reader options either as a ReaderOptions or as keywords, not both "
                        f"({', '.join(sorted(keywords))})")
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
    _check_file(_FilePath(path), options.limits)
    # imported here, not at the top: scipy (chaining) then loads with the first drawing, not
    # with every `import importers.ir` of the planner and the preview
    from .weld import build_program

    drawing = LOADERS[suffix](str(path), options)
    program = build_program(drawing, chord_tol_mm=options.chord_tol_mm, join_tol_mm=options.join_tol_mm,
                            limits=options.limits)
    for extra in options.workpiece:
        program = _with_workpiece(program, extra, drawing.scale_to_mm)
    if options.strict and program.warnings:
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
    extra = mesh.read_workpiece(file)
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
