"""The Python face of cad2robot: load a drawing, load a cell, plan, emit, compile.

Every command of the CLI is these functions and a little printing; see the README's "Python API".
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cad2robot.core.files import write_atomically


def load(path, *, detect_seams: bool = False, label: str | None = None, cell=None, **reader_options):
    """Read a CAD file (DXF or mesh, chosen by its suffix) into a `WeldProgram`.

    `reader_options` are the readers' own (`chord_tol_mm`, `join_tol_mm`, `units` of a mesh that
    carries none), `workpiece`, mesh files added to the drawing's faces (the part, fixtures:
    checked for collision), the limits against hostile files (`max_file_mb`, `max_entities`,
    `max_block_depth`, `max_inserts`, `max_coordinate_mm`) and `strict` (the first warning is an
    error). `detect_seams`: find the seams where the mesh's parts touch, welded with `label`
    (default: the cell's `[seams] default_label`), with the `cell`'s `[seams]` limits
    (docs/seams.md). Raises `InputError`.
    """
    import dataclasses

    import importers
    from importers.errors import InputError
    from importers.seams import SeamSettings

    if detect_seams:
        settings = cell.seams if cell is not None else SeamSettings()
        reader_options["seams"] = dataclasses.replace(settings, label=label or settings.label)
    elif label is not None:
        raise InputError("--label names the label of detected seams, but --detect-seams is not given",
                         file=str(path), hint="add --detect-seams, or leave --label out")
    return importers.load(path, **reader_options)


def load_cell(robot: str | None = None, path=None, **overrides):
    """Read a cell file, or the robot's shipped default cell, into a `Cell` (which holds its robot).

    Overrides are given per section in the file's own units, for example
    ``load_cell("irb1400", torch={"turn_deg": 0}, thresholds={"wrist_deg": 12})``, and replace what
    the file says before it is checked. `[targets.<name>]` keys are checked against the installed
    targets. Raises `CellError`.
    """
    from compiler.cell import load_cell as read_cell
    from compiler.errors import CellError
    from postprocessors import registry

    flat = {}
    for section, values in overrides.items():
        if not isinstance(values, dict):
            raise CellError(f"override {section}={values!r} must be a table of keys",
                            hint=f"write {section}={{'key': value}}, as in the cell file's [{section}]")
        for key, value in values.items():
            flat[f"{section}.{key}"] = value
    return read_cell(path, robot_name=robot, overrides=flat, target_schemas=registry.settings_schemas())


def plan(program, cell, progress=None, *, max_plan_s: float | None = None):
    """Plan `program` for the cell's robot: every check on every sample, then the timed trajectory.

    `progress(done, total, what)` is called as paths are planned. Returns a `PlannedProgram`;
    raises `PlanningError` listing every failure (nothing can be emitted from a failed plan), and
    when planning takes longer than `max_plan_s` (default 900 s, `compiler.deadline.MAX_PLAN_S`).
    """
    from compiler import deadline, planner

    with deadline.limit(max_plan_s):  # planner.plan keeps the limit opened here
        return planner.plan(program, cell, progress=progress)


def default_target(robot) -> str:
    """The robot's language; among the targets of that language, the one made for its controller."""
    from postprocessors import registry
    from postprocessors.errors import EmitError

    fitting = []
    for name in registry.list_targets():
        try:
            emitter = registry.get_target(name)
        except EmitError:
            continue  # a broken plug-in is no default
        families = getattr(emitter, "controllers", ())
        if getattr(emitter, "language", None) == robot.language and any(f in robot.controller for f in families):
            fitting.append(name)
    if robot.language in fitting or not fitting:
        return robot.language
    return fitting[0]


def choose_target(robot, target: str | None = None, force: bool = False):
    """(name, emitter class); a target for another controller's language only with `force`."""
    from compiler.errors import CellError
    from postprocessors import registry

    name = target or default_target(robot)
    if name not in registry.targets():
        raise CellError(f"unknown target {name!r}; installed: {', '.join(registry.list_targets())}",
                        hint="run `cad2robot targets` to list them")
    emitter = registry.get_target(name)
    language = getattr(emitter, "language", None)
    if language != robot.language and not force:
        raise CellError(f"target {name!r} writes {language or 'an unknown language'}, but the {robot.model} "
                        f"({robot.controller}) runs {robot.language}",
                        hint=f"use --target {robot.language}, or --force-target to write it anyway")
    return name, emitter


def emit(planned, target: str | None = None, simulate: bool = False, *, force_target: bool = False,
         name: str | None = None, main: bool = False) -> dict[str, bytes]:
    """The program files of a plan: {file name: exact bytes}. Default target: the robot's language.

    `simulate` writes the same motion with the arc never lit (under its own name). `name` is the
    program's name (module, routine, file), held to the target's rules; `main` adds a RAPID `main`
    that calls it. Raises `EmitError` (a controller limit; exit 2 for a zone or an option the target
    cannot take) or `CellError` (unknown target, or one for another controller without `force_target`).
    A failed plan's partial plan (`PlanningError.partial`) is refused with `PlanningError`.
    """
    from compiler.errors import PlanningError
    from postprocessors.errors import EmitError

    from postprocessors.errors import OptionError

    if not planned.report.planned or planned.report.failures:  # fail closed: never a program from a failed plan
        raise PlanningError(f"{planned.source_file}: the plan failed {len(planned.report.failures)} check(s); "
                            "no program can be made from it", failures=planned.report.failures,
                            hint="run `cad2robot check` for the list")
    chosen, emitter = choose_target(planned.robot, target, force_target)
    options = {key: value for key, value in (("name", name), ("main", main)) if value}
    if options:  # a plug-in that is no `Emitter` may not take them: say so, do not crash
        import inspect

        try:
            parameters = inspect.signature(emitter.emit).parameters
        except (TypeError, ValueError):
            parameters = {}
        open_ended = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values())
        for key in options:
            if key not in parameters and not open_ended:
                raise OptionError(f"target {chosen!r} takes no --{key}", hint=f"leave out --{key} for this target")
    files = emitter.emit(planned, simulate=simulate, **options)
    for name in files:
        if Path(name).name != name or name in ("", ".", ".."):
            raise EmitError(f"target produced the file name {name!r}, which is not a plain file name",
                            hint="report this bug to the target's author")
    return {name: bytes(data) for name, data in files.items()}


@dataclass(frozen=True)
class CompileResult:
    """What `compile` did: the plan and every file it wrote.

    `planned` is None when the programs came from the cache (`cached`); `report` is report.json's
    content as a dict either way.
    """

    planned: object  # PlannedProgram, or None on a cache hit
    written: tuple[Path, ...]
    report: dict | None = None
    cached: bool = False


@dataclass(frozen=True)
class CompiledFiles:
    """One drawing compiled to bytes: the program files and report.json. What `compile` writes and
    what a `batch` worker sends back."""

    programs: dict  # file name -> exact bytes
    report: bytes  # report.json
    planned: object = None  # the PlannedProgram (None when the bytes came from the cache)
    cached: bool = False


def compile_files(path, cell, target: str | None = None, *, simulate: bool = False, force_target: bool = False,
                  progress=None, reader_options: dict | None = None, name: str | None = None, main: bool = False,
                  warn=None, max_plan_s: float | None = None) -> CompiledFiles:
    """Load, plan and emit one drawing for a loaded `Cell`, writing nothing: the one code path of
    `compile` and of every `batch` job. The programs depend on the drawing's file name, not its folder.
    `name` / `main` as in `emit`; `warn` is called with the drawing's warnings once it is read."""
    from compiler.report import report_text

    program = load(path, cell=cell, **(reader_options or {}))
    if warn is not None:
        warn(program.warnings)
    choose_target(cell.robot, target, force_target)  # a wrong target is said before a long plan
    from compiler import deadline

    with deadline.limit(max_plan_s):  # the plan below keeps it
        planned = plan(program, cell, progress=progress)
    files = emit(planned, target, simulate, force_target=force_target, name=name, main=main)
    return CompiledFiles(files, report_text(planned.report, program.warnings).encode("utf-8"), planned)


def cache_key(path, cell, target: str | None = None, *, simulate: bool = False, force_target: bool = False,
              reader_options: dict | None = None, name: str | None = None, main: bool = False) -> str:
    """The content address of `compile_files(path, cell, target, ...)` (see `cad2robot.cache.compile_key`)."""
    from cad2robot import cache
    from importers.errors import InputError

    options = dict(reader_options or {})
    try:
        drawing = Path(path).read_bytes()
        workpieces = [(str(w), Path(w).read_bytes()) for w in options.get("workpiece", ())]
    except OSError as error:
        raise InputError(f"cannot read: {error.strerror or error}", file=getattr(error, "filename", None) or str(path),
                         hint="check the path") from None
    target_name, emitter = choose_target(cell.robot, target, force_target)
    return cache.compile_key(drawing_name=Path(path).name, drawing=drawing, workpieces=workpieces, cell=cell,
                             target=target_name, emitter=emitter, simulate=simulate, force_target=force_target,
                             reader_options=options, program_options={"name": name, "main": bool(main)})


def refuse_overwriting_another_program(outputs: dict) -> None:
    """`OutputError` when a program file would replace a file that holds another program.

    Every program carries its id (`postprocessors.base.PROGRAM_ID`): a file of the same drawing
    and name is replaced (compiled again), any other file of that name is left alone and refused,
    so two drawings whose names meet after the target's cut can never overwrite each other.
    """
    from cad2robot.core.files import OutputError
    from postprocessors.base import program_id_of

    for path, data in outputs.items():
        path = Path(path)
        new = program_id_of(data) if isinstance(data, bytes) else None
        if new is None or not path.exists():
            continue
        try:
            old = program_id_of(path.read_bytes())
        except OSError as error:
            raise OutputError(f"cannot read {path} to see what it holds: {error.strerror or error}") from None
        if old != new:
            held = "another cad2robot program" if old else "a file that cad2robot did not write"
            raise OutputError(f"{path} already holds {held}; it is not overwritten",
                              hint="write into another folder (-o), give the program another --name, or remove "
                                   "the file")


def compile(path, robot: str | None = None, target: str | None = None, out_dir=".", *, cell=None,
            cell_file=None, simulate: bool = False, force_target: bool = False, report=None, trajectory=None,
            preview=None, progress=None, reader_options: dict | None = None, name: str | None = None,
            main: bool = False, warn=None, cache=None, max_plan_s: float | None = None) -> CompileResult:
    """Load, plan and emit one drawing, then write the program (and the asked-for extras) atomically.

    Fail closed: when loading, planning or emitting fails nothing is written, and when writing one
    file fails none is left; a program file that would replace another program is refused
    (`OutputError`). `cell` is a loaded `Cell`; otherwise `cell_file` or the robot's default cell is
    read. `name` / `main` as in `emit`. `report`, `trajectory` and `preview` are extra output paths.
    `warn` is called with the drawing's warnings once it is read, before anything is planned or
    written (on a cache hit: the stored ones). `cache` is a folder of `cad2robot.cache` entries: a
    hit writes the stored programs (and report) without planning; `trajectory` and `preview` need
    the plan, so with them the plan is always made (and stored). `max_plan_s` as in `plan`.
    """
    import json

    from cad2robot.cache import Cache

    if cell is None:
        cell = load_cell(robot, cell_file)
    options = dict(reader_options or {})
    store = key = entry = None
    if cache is not None:
        store = Cache(cache)
        key = cache_key(path, cell, target, simulate=simulate, force_target=force_target, reader_options=options,
                        name=name, main=main)
        entry = None if (trajectory or preview) else store.get(key)
    if entry is not None:
        result = CompiledFiles(entry.files, entry.report, None, cached=True)
        if warn is not None:
            warn([w["message"] for w in json.loads(entry.report).get("warnings", [])])
    else:
        result = compile_files(path, cell, target, simulate=simulate, force_target=force_target, progress=progress,
                               reader_options=options, name=name, main=main, warn=warn, max_plan_s=max_plan_s)
        if store is not None:
            store.put(key, result.programs, result.report)
    outputs: dict = {Path(out_dir) / file: data for file, data in result.programs.items()}
    refuse_overwriting_another_program(outputs)
    if report:
        outputs[Path(report)] = result.report
    if trajectory:
        from compiler.report import write_trajectory

        planned = result.planned
        outputs[Path(trajectory)] = lambda tmp: write_trajectory(tmp, planned)  # streamed, not held as text
    if preview:
        from cad2robot import preview as page

        planned = result.planned
        outputs[Path(preview)] = lambda tmp: page.write_html(planned, tmp)
    written = tuple(write_atomically(outputs))
    return CompileResult(result.planned, written, json.loads(result.report), result.cached)
