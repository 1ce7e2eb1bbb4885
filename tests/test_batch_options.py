"""`batch` honours every reader option it accepts: the same programs, report.json and exit code as `compile`.

One case per reader flag, each on an input where the flag changes the outcome (the case proves that
first, with `compile` with and without it), so a batch that dropped the flag would give the other
outcome. The oracle is `cad2robot compile` of the same file with the same flags; batch's report.json
is the one its cache stored (batch writes programs and batch.json only).
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from cad2robot import cli
from support import REPO
from support.dxfwriter import DxfWriter
from support.sample_drawings import BOOK_APPROACH, BOOK_ESCAPE, BOOK_WELD

ROBOT = "irb1400"
LABEL = "WELD 0 180 22.5 8 0"
OTHER_LABEL = "WELD 0 200 24 9.5 0"


def plate(units: str = "mm", gap_mm: float = 0.0) -> DxfWriter:
    """A 300 x 200 mm plate with one 50 mm seam at y = 100 and its drawn approach and escape.

    `gap_mm`: the approach ends this far above the seam's start instead of on it.
    """
    dxf = DxfWriter(units)
    dxf.face("PLATE", [(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (300.0, 200.0, 0.0), (0.0, 200.0, 0.0)])
    dxf.line(BOOK_APPROACH, (100.0, 100.0, 40.0), (100.0, 100.0, gap_mm))
    dxf.line(BOOK_WELD, (100.0, 100.0, 0.0), (150.0, 100.0, 0.0))
    dxf.line(BOOK_ESCAPE, (150.0, 100.0, 0.0), (150.0, 100.0, 60.0))  # longer than its label's 50 mm zone
    return dxf


def with_blocks(depth: int, inserts: int) -> DxfWriter:
    """The plate, with `inserts` placements of a block of workpiece lines nested `depth` deep."""
    dxf = plate()
    for level in range(1, depth + 1):
        dxf.block(f"B{level}")
        if level == 1:
            dxf.line("FIXTURE", (0.0, 0.0, 0.0), (10.0, 0.0, 0.0))
        else:
            dxf.insert("FIXTURE", f"B{level - 1}", (0.0, 0.0, 0.0))
        dxf.end_block()
    for k in range(inserts):
        dxf.insert("FIXTURE", f"B{depth}", (250.0, 20.0 * k, 0.0))
    return dxf


def box_obj(path: Path, lo, hi) -> Path:
    """A closed box as OBJ text (unitless, so read in the drawing's units), corners `lo`, `hi` in mm."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    corners = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    lines = ["o FIXTURE"] + [f"v {x} {y} {z}" for x, y, z in corners]
    lines += [f"f {a} {b} {c}\nf {a} {c} {d}" for a, b, c, d in quads]
    path.write_text("\n".join(lines) + "\n")
    return path


def _written(maker, name):
    def write(folder: Path) -> Path:
        path = folder / name
        maker().write(path)
        return path
    return write


def _sample(name):
    return lambda folder: REPO / "samples" / name


# id -> (input, the flags, the flags of the other outcome); `{dir}` is the case's folder
CASES = {
    # the chord tolerance shapes only the flattened points (inspect --json, the preview), never a
    # program or a report; what batch can show of it is that a bad value is refused as compile refuses it
    "chord_tol_mm": (_written(plate, "plate.dxf"), ["--chord-tol-mm", "0"], []),
    # approach 0.05 mm short of the seam: two paths by default, one with a join tolerance of 0.1 mm
    "join_tol_mm": (_written(lambda: plate(gap_mm=0.05), "gap.dxf"), ["--join-tol-mm", "0.1"], []),
    # a fixture across the drawn approach (x = 100, y = 100, z = 5..40): the torch would go through it
    "workpiece": (_written(plate, "plate.dxf"), ["--workpiece", "{dir}/fixture.obj"], []),
    # the drawing says mm; read as cm it is ten times the size, and a warning says so
    "units": (_written(plate, "plate.dxf"), ["--units", "cm"], []),
    "detect_seams": (_sample("tjoint_plates.stl"), ["--detect-seams", "--label", LABEL], []),
    "label": (_sample("tjoint_plates.stl"), ["--detect-seams", "--label", OTHER_LABEL],
              ["--detect-seams", "--label", LABEL]),
    "strict": (_written(lambda: plate("unitless"), "unitless.dxf"), ["--strict"], []),
    "max_file_mb": (_written(plate, "plate.dxf"), ["--max-file-mb", "0.001"], []),
    "max_entities": (_written(plate, "plate.dxf"), ["--max-entities", "3"], []),
    "max_block_depth": (_written(lambda: with_blocks(3, 1), "nested.dxf"), ["--max-block-depth", "2"], []),
    "max_inserts": (_written(lambda: with_blocks(1, 3), "placed.dxf"), ["--max-inserts", "2"], []),
    "max_coordinate_mm": (_written(plate, "plate.dxf"), ["--max-coordinate-mm", "200"], []),
}


def _flags(flags, folder: Path) -> list[str]:
    return [flag.replace("{dir}", str(folder)) for flag in flags]


def _programs(folder: Path) -> dict[str, bytes]:
    if not folder.exists():
        return {}
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.name != "batch.json"}


def _compile(path, flags, out: Path, capsys):
    report = out.parent / f"{out.name}.json"
    code = cli.main(["compile", str(path), "--robot", ROBOT, "-o", str(out), "--report", str(report), *flags])
    err = capsys.readouterr().err
    error = next((line.split(": error: ", 1)[1] for line in err.splitlines() if ": error: " in line), None)
    return code, _programs(out), report.read_bytes() if report.exists() else None, error


def _batch(path, flags, out: Path, cache: Path, capsys):
    code = cli.main(["batch", str(path), "--robot", ROBOT, "-o", str(out), "--jobs", "1", "--cache", str(cache),
                     *flags])
    err = capsys.readouterr().err
    stored = sorted(cache.glob("*/*/report.json"))
    assert len(stored) <= 1
    summary = out / "batch.json"
    if not summary.exists():  # refused before any job: the one-line error of the command
        error = next((line.split(": error: ", 1)[1] for line in err.splitlines() if ": error: " in line), None)
        return code, {}, None, error
    (row,) = json.loads(summary.read_text())["inputs"]
    assert row["exit_code"] == code
    return code, _programs(out), stored[0].read_bytes() if stored else None, row["error"]


@pytest.mark.parametrize("option", sorted(CASES))
def test_batch_gives_what_compile_gives_with_each_reader_option(option, tmp_path, capsys):
    write, flags, other = CASES[option]
    box_obj(tmp_path / "fixture.obj", (90.0, 90.0, 5.0), (110.0, 110.0, 30.0))
    path = write(tmp_path)
    flags, other = _flags(flags, tmp_path), _flags(other, tmp_path)
    compiled = _compile(path, flags, tmp_path / "compiled", capsys)
    without = _compile(path, other, tmp_path / "without", capsys)
    # the option changes the outcome here: exit code, programs or report
    assert compiled[:3] != without[:3]
    batched = _batch(path, flags, tmp_path / "batched", tmp_path / "cache", capsys)
    assert batched[:3] == compiled[:3]
    # the same message; an option refused before any job names no one drawing
    assert batched[3] in (compiled[3], None if compiled[3] is None else compiled[3].removeprefix(f"{path}: "))
    if compiled[0] == 0:  # and compile finds batch's entry under the same key: both built one record
        assert cli.main(["compile", str(path), "--robot", ROBOT, "-o", str(tmp_path / "again"),
                         "--cache", str(tmp_path / "cache"), *flags]) == 0
        assert "(from the cache)" in capsys.readouterr().out
        assert _programs(tmp_path / "again") == compiled[1]


def test_a_job_carries_the_very_record_compile_reads_with(tmp_path):
    """Every reader flag at once: the record a batch job carries equals the one `compile` builds."""
    from cad2robot.api import load_cell
    from cad2robot.commands.batch import _read_job
    from cad2robot.options import reader_options
    from importers.options import ReaderOptions

    drawing = REPO / "samples" / "tjoint_plates.stl"
    fixture = box_obj(tmp_path / "fixture.obj", (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    flags = ["--chord-tol-mm", "0.2", "--join-tol-mm", "0.3", "--workpiece", str(fixture), "--units", "inch",
             "--detect-seams", "--label", LABEL, "--strict", "--max-file-mb", "7", "--max-entities", "8",
             "--max-block-depth", "9", "--max-inserts", "10", "--max-coordinate-mm", "11"]
    parser, _ = cli.build_parser()
    cell = load_cell(ROBOT)
    compile_args = parser.parse_args(["compile", str(drawing), "--robot", ROBOT, *flags])
    batch_args = parser.parse_args(["batch", str(drawing), "--robot", ROBOT, "-o", str(tmp_path / "o"), *flags])
    record = reader_options(compile_args, cell)
    assert reader_options(batch_args, cell) == record
    assert record != ReaderOptions()
    # each flag reached its field (by hand: the values given above)
    assert (record.chord_tol_mm, record.join_tol_mm, record.workpiece, record.units, record.strict) == \
           (0.2, 0.3, (str(fixture),), "inch", True)
    assert record.seams == dataclasses.replace(cell.seams, label=LABEL)
    assert (record.limits.max_file_mb, record.limits.max_entities, record.limits.max_block_depth,
            record.limits.max_inserts, record.limits.max_coordinate_mm) == (7.0, 8, 9, 10, 11.0)
    job = _read_job(0, str(drawing), b"", record, None, None)
    assert job.reading == record and job.workpieces == ((str(fixture), fixture.read_bytes()),)
