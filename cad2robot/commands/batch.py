"""`cad2robot batch INPUTS... --robot R [--target T] [--cell C] -o DIR [--jobs N | --dask-scheduler ADDR] [--cache DIR]`.

Many drawings at once, each job exactly `cad2robot.api.compile_files` on the drawing's bytes; one failure stops no other.

A job travels as bytes (the drawing, the --workpiece meshes, the pickled cell) and comes back as
bytes (the programs, report.json), so a Dask worker needs no shared file system; this process
does the cache look-ups, writes every output and batch.json. Every input's programs go into DIR
itself, in input order; two inputs whose programs have one name (in any case) are refused before
planning when their file names match, and otherwise the later input fails with nothing of it written.
"""

from __future__ import annotations

import contextlib
import copyreg
import dataclasses
import io
import json
import os
import pickle
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path, PurePath
from types import MappingProxyType

from typing import TYPE_CHECKING

from cad2robot.core.errors import Cad2RobotError
from cad2robot.core.files import OutputError, write_atomically
from cad2robot.options import add_cell_arguments, add_reader_arguments, cell_from_args, reader_options
from cad2robot.progress import Progress

if TYPE_CHECKING:
    from cad2robot.api import EmitOptions
    from importers.options import ReaderOptions

BATCH_JSON = "batch.json"
DASK_HINT = "install it with pip install 'cad2robot[dask]' (dask and distributed)"


def add_arguments(parser) -> None:
    parser.add_argument("inputs", metavar="INPUTS", nargs="+", help="CAD files, as `compile` reads them")
    add_reader_arguments(parser)
    add_cell_arguments(parser)
    parser.add_argument("--target", help="program language (`cad2robot targets`); default: the robot's own")
    parser.add_argument("--force-target", action="store_true",
                        help="write the target even when it is not the robot controller's language")
    parser.add_argument("--simulate", action="store_true", help="the same motion with the arc never lit")
    parser.add_argument("-o", "--output-dir", metavar="DIR", required=True,
                        help="directory for every input's programs and batch.json")
    parser.add_argument("--jobs", type=int, default=None, metavar="N",
                        help="parallel processes on this machine (default: one per core; 1 = in this process); "
                             "with --dask-scheduler the cluster's workers decide")
    parser.add_argument("--dask-scheduler", metavar="ADDRESS",
                        help="run the jobs on this Dask distributed scheduler (e.g. tcp://host:8786) instead")
    parser.add_argument("--cache", metavar="DIR", help="content-addressed cache, shared with `compile --cache`")


# ------------------------------------------------------------------------------------- the job

@dataclass(frozen=True)
class Job:
    """One drawing to compile, all as bytes: what a worker process or a Dask worker is sent."""

    index: int
    input: str  # the path as given, for messages
    drawing: bytes
    workpieces: tuple  # ((path as given, bytes), ...)
    cell: bytes  # the loaded Cell, pickled (`cell_bytes`)
    reading: ReaderOptions  # every reader option, as given (its workpieces as given: the worker's copies replace them)
    emitting: EmitOptions
    environment: tuple = ()  # (name, value or None) of OUTPUT_ENVIRONMENT, as this process has them
    max_plan_s: float | None = None  # --max-plan-s: each job's own plan limit


@dataclass(frozen=True)
class JobResult:
    """What came back: the programs and report.json on success, the one-line error otherwise."""

    index: int
    status: str  # "compiled", "cached" or "failed"
    exit_code: int
    programs: dict = field(default_factory=dict)  # file name -> bytes
    report: bytes | None = None
    error: str | None = None
    failures: tuple = ()  # Failure.to_dict() of a failed plan
    seconds: float = 0.0


def _mapping_proxy(items: dict) -> MappingProxyType:
    return MappingProxyType(items)


def cell_bytes(cell) -> bytes:
    """The Cell pickled (its read-only tables as well, which plain pickle refuses)."""
    buffer = io.BytesIO()
    pickler = pickle.Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL)
    pickler.dispatch_table = copyreg.dispatch_table.copy()
    pickler.dispatch_table[MappingProxyType] = lambda proxy: (_mapping_proxy, (dict(proxy),))
    pickler.dump(cell)
    return buffer.getvalue()


def _set_environment(values: dict) -> None:
    """os.environ[name] = value for each item, the name removed where the value is None."""
    for name, value in values.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value


@contextlib.contextmanager
def _environment(values: dict):
    """The client's values of the variables that change program bytes, for the time of one job (a Dask
    worker's own environment may differ; the local pool has them already)."""
    before = {name: os.environ.get(name) for name in values}
    try:
        _set_environment(values)
        yield
    finally:
        _set_environment(before)


def run_job(job: Job) -> JobResult:
    """Compile one job in a private temporary folder; every error becomes a failed result, never an exception.

    The drawing keeps its file name (the program is named after it); paths in messages are the
    ones the user gave.
    """
    from cad2robot.api import compile_files

    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="cad2robot-batch-") as tmp:
        path = Path(tmp) / PurePath(job.input).name
        path.write_bytes(job.drawing)
        given = {str(path): job.input}
        workpieces = []
        for k, (name, data) in enumerate(job.workpieces):
            folder = Path(tmp) / f"workpiece-{k}"
            folder.mkdir()
            local = folder / PurePath(name).name
            local.write_bytes(data)
            workpieces.append(str(local))
            given[str(local)] = name

        def as_given(text: str) -> str:
            for local_path, name in given.items():
                text = text.replace(local_path, name)
            return text

        try:
            cell = pickle.loads(job.cell)
            reading = dataclasses.replace(job.reading, workpiece=tuple(workpieces))
            with _environment(dict(job.environment)):
                out = compile_files(path, cell, reading=reading, emitting=job.emitting, max_plan_s=job.max_plan_s)
        except Cad2RobotError as error:
            failures = tuple({k: (as_given(v) if isinstance(v, str) else v) for k, v in f.to_dict().items()}
                             for f in getattr(error, "failures", ()))
            return JobResult(job.index, "failed", error.exit_code, error=as_given(str(error)), failures=failures,
                             seconds=time.perf_counter() - start)
        except Exception as error:  # a bug met by one drawing must not stop the others
            where = traceback.extract_tb(error.__traceback__)[-1]
            return JobResult(job.index, "failed", 1, error=as_given(
                f"internal error {type(error).__name__}: {error} (at {PurePath(where.filename).name}:{where.lineno}; "
                "please report it with the drawing)"), seconds=time.perf_counter() - start)
    return JobResult(job.index, "compiled", 0, out.programs, _report_as_given(out.report, as_given),
                     seconds=time.perf_counter() - start)


def _report_as_given(report: bytes, as_given) -> bytes:
    """report.json with the worker's copies named by the paths the user gave (the warnings' places), so that
    it is the report `compile` writes, and the cache entry it goes into serves both alike."""
    def given(value):
        if isinstance(value, str):
            return as_given(value)
        if isinstance(value, list):
            return [given(v) for v in value]
        if isinstance(value, dict):
            return {k: given(v) for k, v in value.items()}
        return value

    document = json.loads(report)
    # report_text's layout; values read back from JSON are written back to the same text
    return (json.dumps(given(document), indent=2, allow_nan=False) + "\n").encode("utf-8")


# ------------------------------------------------------------------------------------- engines

def _default_jobs() -> int:
    count = getattr(os, "process_cpu_count", None)
    if count is not None:
        return count() or 1
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:
        return os.cpu_count() or 1


def _run_local(jobs: list[Job], workers: int):
    """Yield results as they finish: in this process for one worker, else a process pool."""
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            yield run_job(job)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed

    pool = ProcessPoolExecutor(max_workers=min(workers, len(jobs)))
    try:
        futures = {pool.submit(run_job, job): job for job in jobs}
        for future in as_completed(futures):
            yield _result_of(future, futures[future])
    finally:
        pool.shutdown(wait=True, cancel_futures=True)  # Ctrl-C: the queued jobs are dropped, not run


def _run_dask(jobs: list[Job], address: str):
    """Yield results as they finish on the Dask cluster at `address` (Dask schedules; nothing here does)."""
    from importers.errors import InputError

    try:
        from distributed import Client, as_completed
    except ImportError:
        raise InputError("--dask-scheduler needs Dask, which is not installed", hint=DASK_HINT) from None
    try:
        client = Client(address, timeout="20s")
    except (OSError, TimeoutError, ValueError) as error:
        raise InputError(f"cannot reach the Dask scheduler at {address}: {error}",
                         hint="check the address (tcp://host:8786) and that the scheduler runs") from None
    try:
        futures = {client.submit(run_job, job, pure=False): job for job in jobs}
        for future in as_completed(futures):
            yield _result_of(future, futures[future])
    finally:
        client.close()


def _result_of(future, job: Job) -> JobResult:
    try:
        return future.result()
    except Exception as error:  # the worker died or could not run the job
        return JobResult(job.index, "failed", 1, error=f"{job.input}: the worker failed: {type(error).__name__}: {error}")


# ------------------------------------------------------------------------------------- the command

def _read_job(index: int, given: str, cell: bytes, reading: ReaderOptions, emitting: EmitOptions,
              max_plan_s: float | None) -> Job | JobResult:
    from cad2robot.cache import OUTPUT_ENVIRONMENT
    from importers.errors import InputError

    try:
        drawing = Path(given).read_bytes()
    except OSError:
        return JobResult(index, "failed", InputError.exit_code,
                         error=str(InputError("no such file", file=given, hint="check the path")))
    workpieces = tuple((w, Path(w).read_bytes()) for w in reading.workpiece)
    return Job(index, given, drawing, workpieces, cell, reading, emitting,
               tuple((name, os.environ.get(name)) for name in OUTPUT_ENVIRONMENT), max_plan_s)


def _check_names(inputs: list[str]) -> None:
    """Two inputs of one file name (in any case) would write one program: refused before planning."""
    from importers.errors import InputError

    seen: dict[str, str] = {}
    for given in inputs:
        name = PurePath(given).stem.casefold()
        if name in seen:
            raise InputError(f"{seen[name]!r} and {given!r} have one name, so their programs would have one name too",
                             hint="rename one of them, or compile them in two batches into two folders")
        seen[name] = given


def run(args) -> int:
    from cad2robot.api import EmitOptions, cache_key, choose_target
    from cad2robot.cache import Cache
    from importers.errors import InputError

    if args.jobs is not None and args.jobs < 1:
        raise InputError(f"--jobs {args.jobs}: give at least 1", hint="--jobs 1 runs every job in this process")
    if args.dask_scheduler:
        try:
            import distributed  # noqa: F401 - said before anything is read or planned
        except ImportError:
            raise InputError("--dask-scheduler needs Dask, which is not installed", hint=DASK_HINT) from None
    _check_names(args.inputs)
    cell = cell_from_args(args)  # first: its [seams] section is read by --detect-seams
    emitting = EmitOptions(target=args.target, simulate=args.simulate, force_target=args.force_target)
    choose_target(cell.robot, emitting.target, emitting.force_target)  # a wrong target is said before any plan
    reading = reader_options(args, cell)  # one record for every job, the cache key and the Dask workers alike
    for mesh in reading.workpiece:
        if not Path(mesh).is_file():
            raise InputError("no such workpiece file", file=mesh, hint="check the --workpiece path")
    store = Cache(args.cache) if args.cache else None
    packed = cell_bytes(cell)

    results: dict[int, JobResult] = {}
    keys: dict[int, str] = {}
    todo: list[Job] = []
    for index, given in enumerate(args.inputs):
        job = _read_job(index, given, packed, reading, emitting, args.max_plan_s)
        if isinstance(job, JobResult):
            results[index] = job
            continue
        if store is not None:
            keys[index] = cache_key(given, cell, reading, emitting)
            entry = store.get(keys[index])
            if entry is not None:
                results[index] = JobResult(index, "cached", 0, entry.files, entry.report)
                continue
        todo.append(job)

    # the biggest drawings first, so that no worker starts a long job when the others are done
    # (results still come back by index, and the outputs are written in input order)
    todo.sort(key=lambda job: (-len(job.drawing), job.index))
    progress = Progress(title="compiling")
    total = len(args.inputs)
    progress(len(results), total, "")
    engine = _run_dask(todo, args.dask_scheduler) if args.dask_scheduler else \
        _run_local(todo, args.jobs or _default_jobs())
    try:
        for result in engine:
            results[result.index] = result
            if result.status == "compiled" and store is not None:
                store.put(keys[result.index], result.programs, result.report)
            progress(len(results), total, PurePath(args.inputs[result.index]).name)
    finally:
        progress.close()

    rows = _write_outputs(args, [results[i] for i in range(total)])
    _print_summary(rows)
    failed = [row for row in rows if row["status"] == "failed"]
    for row in failed:
        print(f"cad2robot batch: {row['input']}: error (exit {row['exit_code']}): {row['error']}", file=sys.stderr)
    return failed[0]["exit_code"] if failed else 0


def _write_outputs(args, results: list[JobResult]) -> list[dict]:
    """Each input's programs (in input order, the first to claim a file name keeps it), then batch.json."""
    out_dir = Path(args.output_dir)
    claimed: dict[str, str] = {}
    claimed_bytes: dict[str, bytes] = {}  # a file two inputs write alike (RAPID's ARCSTOP.sys of one cell) is no clash
    rows = []
    for result in results:
        given = args.inputs[result.index]
        row = {"input": given, "status": result.status, "exit_code": result.exit_code, "programs": [],
               "cycle_time_s": None, "seconds": round(result.seconds, 3), "error": result.error,
               "failures": list(result.failures)}
        if result.status != "failed":
            clash = next((name for name, data in result.programs.items()
                          if name.casefold() in claimed and claimed_bytes[name.casefold()] != data), None)
            if clash is not None:
                error = OutputError(f"its program {clash} has the name of {claimed[clash.casefold()]}'s; nothing of it "
                                    "is written", hint="rename one of the drawings")
                row.update(status="failed", exit_code=error.exit_code, error=str(error))
            else:
                written = write_atomically({out_dir / name: data for name, data in result.programs.items()})
                for name, data in result.programs.items():
                    claimed.setdefault(name.casefold(), given)
                    claimed_bytes.setdefault(name.casefold(), data)
                row["programs"] = [str(path) for path in written]
                row["cycle_time_s"] = json.loads(result.report).get("cycle_time_s")
        rows.append(row)
    summary = {
        "robot": args.robot, "target": args.target, "inputs": rows,
        "compiled": sum(r["status"] == "compiled" for r in rows), "cached": sum(r["status"] == "cached" for r in rows),
        "failed": sum(r["status"] == "failed" for r in rows),
    }
    write_atomically({out_dir / BATCH_JSON: (json.dumps(summary, indent=2) + "\n").encode("utf-8")})
    return rows


def _print_summary(rows: list[dict]) -> None:
    table = [("input", "status", "exit", "cycle s", "programs / error")]
    for row in rows:
        cycle = "-" if row["cycle_time_s"] is None else f"{row['cycle_time_s']:.2f}"
        what = ", ".join(PurePath(p).name for p in row["programs"]) if row["status"] != "failed" else row["error"]
        table.append((row["input"], row["status"], str(row["exit_code"]), cycle, what))
    widths = [max(len(r[i]) for r in table) for i in range(4)]
    for r in table:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + "  " + r[4])
    counts = {s: sum(row["status"] == s for row in rows) for s in ("compiled", "cached", "failed")}
    print(f"{counts['compiled']} compiled, {counts['cached']} from the cache, {counts['failed']} failed")
