"""`cad2robot batch` and `--cache`: a catalogue of 20 small drawings (one broken) against single compiles.

The oracle is `cad2robot compile` of the same drawing: every program batch writes must be the same
bytes. The cache is proven by counting the planner's calls in this process (`--jobs 1` plans here).
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest

from cad2robot import cli
from support import REPO
from support.dxfwriter import DxfWriter
from support.sample_drawings import BOOK_APPROACH, BOOK_ESCAPE, BOOK_WELD

ROBOT = "irb1400"
CELL = REPO / "compiler" / "data" / "cells" / f"{ROBOT}.toml"


def part(k: int) -> DxfWriter:
    """Variant k of a small plate with one 40-60 mm seam and its drawn approach and escape."""
    dxf = DxfWriter("mm")
    dxf.layer("PLATE", 5)
    dxf.face("PLATE", [(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (300.0, 200.0, 0.0), (0.0, 200.0, 0.0)])
    x0, y = 60.0 + 7.0 * k, 60.0 + 4.0 * k
    x1 = x0 + 40.0 + (k % 3) * 10.0
    dxf.line(BOOK_APPROACH, (x0, y, 40.0), (x0, y, 0.0))
    dxf.line(BOOK_WELD, (x0, y, 0.0), (x1, y, 0.0))
    dxf.line(BOOK_ESCAPE, (x1, y, 0.0), (x1, y, 60.0))  # longer than its label's 50 mm zone
    return dxf


def broken() -> DxfWriter:
    """A seam 3 m from the work object: out of the robot's reach, so planning fails (exit 3)."""
    dxf = DxfWriter("mm")
    dxf.line(BOOK_APPROACH, (3000.0, 0.0, 40.0), (3000.0, 0.0, 0.0))
    dxf.line(BOOK_WELD, (3000.0, 0.0, 0.0), (3050.0, 0.0, 0.0))
    dxf.line(BOOK_ESCAPE, (3050.0, 0.0, 0.0), (3050.0, 0.0, 60.0))
    return dxf


def run(argv, capsys=None) -> int:
    code = cli.main([str(a) for a in argv])
    if capsys is not None:
        capsys.readouterr()
    return code


def programs(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.name != "batch.json"}


class PlanCounter:
    """Counts the planner's calls in this process (and still plans)."""

    def __init__(self, monkeypatch):
        from compiler import planner

        self.calls = 0
        real = planner.plan

        def counted(*args, **kwargs):
            self.calls += 1
            return real(*args, **kwargs)

        monkeypatch.setattr(planner, "plan", counted)


@pytest.fixture(scope="module")
def catalogue(tmp_path_factory):
    """20 drawings (part_00..part_18 and broken.dxf), their single compiles, and one `batch --jobs 2` of them."""
    root = tmp_path_factory.mktemp("catalogue")
    inputs = []
    for k in range(19):
        path = root / "in" / f"part_{k:02d}.dxf"
        path.parent.mkdir(exist_ok=True)
        part(k).write(path)
        inputs.append(path)
    inputs.insert(7, root / "in" / "broken.dxf")
    broken().write(inputs[7])
    singles = {}
    for path in inputs:
        out = root / "single" / path.stem
        code = cli.main(["compile", str(path), "--robot", ROBOT, "-o", str(out)])
        singles[path.name] = (code, programs(out) if out.exists() else {})
    out = root / "batch"
    code = cli.main(["batch", *map(str, inputs), "--robot", ROBOT, "-o", str(out), "--jobs", "2"])
    return {"root": root, "inputs": inputs, "singles": singles, "out": out, "code": code,
            "summary": json.loads((out / "batch.json").read_text())}


def test_batch_writes_what_single_compiles_write_and_reports_the_broken_one(catalogue):
    singles, summary = catalogue["singles"], catalogue["summary"]
    assert singles["broken.dxf"] == (3, {})
    # each drawing's program, and beside it the cell's ARCSTOP.sys (the same bytes for every drawing)
    assert all(code == 0 and len(set(files) - {"ARCSTOP.sys"}) == 1 for name, (code, files) in singles.items()
               if name != "broken.dxf")
    expected = {}
    for name, (_, files) in singles.items():
        expected.update(files)
    assert len(expected) == 20  # 19 programs of distinct names, and the one ARCSTOP.sys of the cell
    assert programs(catalogue["out"]) == expected  # byte for byte, nothing of the broken one
    assert catalogue["code"] == 3  # the broken drawing's exit code
    rows = {Path(r["input"]).name: r for r in summary["inputs"]}
    assert [Path(r["input"]) for r in summary["inputs"]] == catalogue["inputs"]  # input order
    assert (summary["compiled"], summary["cached"], summary["failed"]) == (19, 0, 1)
    bad = rows["broken.dxf"]
    assert bad["status"] == "failed" and bad["exit_code"] == 3 and bad["programs"] == []
    assert str(catalogue["inputs"][7]) in bad["error"]  # the path as given, not the worker's copy
    assert bad["failures"] and all(f["check"] for f in bad["failures"])
    for name, (_, files) in singles.items():
        if name == "broken.dxf":
            continue
        row = rows[name]
        assert row["status"] == "compiled" and row["exit_code"] == 0 and row["error"] is None
        assert sorted(Path(p).name for p in row["programs"]) == sorted(files)
        assert row["cycle_time_s"] > 0


def test_a_second_batch_with_the_cache_plans_nothing(catalogue, tmp_path, monkeypatch, capsys):
    inputs, cache = catalogue["inputs"], tmp_path / "cache"
    first, second = tmp_path / "first", tmp_path / "second"
    assert run(["batch", *inputs, "--robot", ROBOT, "-o", first, "--jobs", "2", "--cache", cache], capsys) == 3
    counter = PlanCounter(monkeypatch)
    assert run(["batch", *inputs, "--robot", ROBOT, "-o", second, "--jobs", "1", "--cache", cache], capsys) == 3
    assert counter.calls == 1  # only the broken drawing (failures are not stored) is planned again
    summary = json.loads((second / "batch.json").read_text())
    assert [r["status"] for r in summary["inputs"]].count("cached") == 19
    assert programs(second) == programs(first) == programs(catalogue["out"])


def _cell(path: Path, work_angle_deg: float) -> Path:
    text = CELL.read_text()
    assert "work_angle_deg = 0.0" in text
    path.write_text(text.replace("work_angle_deg = 0.0", f"work_angle_deg = {work_angle_deg}"))
    return path


def test_changing_a_cell_misses_exactly_its_entries(catalogue, tmp_path, monkeypatch, capsys):
    inputs, cache = catalogue["inputs"], tmp_path / "cache"
    cell_a, cell_b = _cell(tmp_path / "a.toml", 0.0), _cell(tmp_path / "b.toml", 0.0)
    group = {cell_a: inputs[:3], cell_b: inputs[3:6]}
    counter = PlanCounter(monkeypatch)

    def batch(cell):
        calls = counter.calls
        assert run(["batch", *group[cell], "--robot", ROBOT, "--cell", cell, "-o", tmp_path / cell.stem, "--jobs", "1",
                    "--cache", cache], capsys) == 0
        return counter.calls - calls

    assert (batch(cell_a), batch(cell_b)) == (3, 3)
    before = programs(tmp_path / "b")
    # the same content written again (a new mtime, a new comment): still the same cell
    cell_b.write_text(cell_b.read_text() + "\n# checked again\n")
    assert (batch(cell_a), batch(cell_b)) == (0, 0)
    _cell(cell_b, 5.0)  # the torch leans 5 deg more: every entry of b misses, none of a
    assert (batch(cell_a), batch(cell_b)) == (0, 3)
    assert programs(tmp_path / "b") != before  # and the programs did change
    # b's programs are now those a single compile with the changed cell writes
    for path in inputs[3:6]:
        out = tmp_path / "single" / path.stem
        assert run(["compile", path, "--robot", ROBOT, "--cell", cell_b, "-o", out], capsys) == 0
        for name, data in programs(out).items():
            assert (tmp_path / "b" / name).read_bytes() == data


def test_compile_cache_hit_and_a_changed_drawing_misses(catalogue, tmp_path, monkeypatch, capsys):
    source = catalogue["inputs"][0]
    drawing = tmp_path / source.name
    shutil.copy(source, drawing)
    counter = PlanCounter(monkeypatch)
    args = ["compile", drawing, "--robot", ROBOT, "--cache", tmp_path / "cache", "--report", tmp_path / "r.json"]
    assert run(args + ["-o", tmp_path / "one"], capsys) == 0
    report = (tmp_path / "r.json").read_bytes()
    assert run(args + ["-o", tmp_path / "two"], capsys) == 0
    assert counter.calls == 1
    assert programs(tmp_path / "two") == programs(tmp_path / "one") == catalogue["singles"][source.name][1]
    assert (tmp_path / "r.json").read_bytes() == report  # the stored report, as planned
    part(5).write(drawing)  # other content under the same name
    assert run(args + ["-o", tmp_path / "three"], capsys) == 0
    assert counter.calls == 2
    assert run(["compile", drawing, "--robot", ROBOT, "-o", tmp_path / "four"], capsys) == 0  # no cache
    assert programs(tmp_path / "three") == programs(tmp_path / "four") != programs(tmp_path / "one")


def test_inputs_of_one_name_are_refused_before_planning(tmp_path, monkeypatch, capsys):
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        part(1).write(tmp_path / folder / "Part.dxf")
    counter = PlanCounter(monkeypatch)
    code = cli.main(["batch", str(tmp_path / "a" / "Part.dxf"), str(tmp_path / "b" / "Part.dxf"), "--robot", ROBOT,
                     "-o", str(tmp_path / "out"), "--jobs", "1"])
    err = capsys.readouterr().err
    assert code == 2 and counter.calls == 0
    assert "have one name" in err and "rename one" in err
    assert not (tmp_path / "out").exists()


def test_programs_of_one_name_from_two_drawings_are_not_overwritten(tmp_path, capsys):
    # two file names, one program name: a program name keeps letters, digits and `_` only, so
    # `weld-1` and `weld_1` are both `weld_1` (neither is cut, so no tag tells them apart); the names
    # differ, so batch plans both, and the later one fails with nothing of it written
    first, second = tmp_path / "weld-1.dxf", tmp_path / "weld_1.dxf"
    part(1).write(first)
    part(2).write(second)
    singles = {}
    for path in (first, second):
        assert run(["compile", path, "--robot", ROBOT, "-o", tmp_path / path.stem], capsys) == 0
        singles[path] = programs(tmp_path / path.stem)
    # one program file name (beside it the cell's ARCSTOP.sys, the same bytes for both)
    assert list(singles[first]) == list(singles[second]) and len(singles[first]) == 2
    assert singles[first]["ARCSTOP.sys"] == singles[second]["ARCSTOP.sys"]
    assert singles[first] != singles[second]  # two programs
    code = cli.main(["batch", str(first), str(second), "--robot", ROBOT, "-o", str(tmp_path / "out"), "--jobs", "1"])
    captured = capsys.readouterr()
    assert code == 2
    assert programs(tmp_path / "out") == singles[first]  # the first keeps the name, the second is not written
    rows = json.loads((tmp_path / "out" / "batch.json").read_text())["inputs"]
    assert rows[0]["status"] == "compiled" and rows[1]["programs"] == []
    assert rows[1]["status"] == "failed" and "has the name of" in rows[1]["error"] and str(first) in rows[1]["error"]
    assert str(second) in captured.err


def test_dask_option_without_dask_says_how_to_install(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    code = cli.main(["batch", str(tmp_path / "x.dxf"), "--robot", ROBOT, "-o", str(tmp_path / "out"),
                     "--dask-scheduler", "tcp://127.0.0.1:1"])
    assert code == 2
    assert "pip install 'cad2robot[dask]'" in capsys.readouterr().err


def test_dask_cluster_writes_the_same_bytes_as_the_local_run(catalogue, tmp_path, capsys):
    distributed = pytest.importorskip("distributed", reason="Dask is the optional extra [dask] (also in [test])")
    inputs = catalogue["inputs"][5:10]  # the broken one among them
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://",
                                  host="127.0.0.1", scheduler_port=0,
                                  dashboard_address=None) as cluster:
        code = run(["batch", *inputs, "--robot", ROBOT, "-o", tmp_path / "dask", "--dask-scheduler",
                    cluster.scheduler_address], capsys)
    assert code == 3
    local = programs(catalogue["out"])
    written = programs(tmp_path / "dask")
    # the 4 programs of the inputs that plan, and the cell's one ARCSTOP.sys
    assert len(written) == 5 and "ARCSTOP.sys" in written and written == {name: local[name] for name in written}
    rows = json.loads((tmp_path / "dask" / "batch.json").read_text())["inputs"]
    local_rows = {r["input"]: r for r in catalogue["summary"]["inputs"]}
    for row in rows:
        mine = local_rows[row["input"]]
        assert (row["status"], row["exit_code"], row["cycle_time_s"], row["error"], row["failures"]) == \
               (mine["status"], mine["exit_code"], mine["cycle_time_s"], mine["error"], mine["failures"])


def test_the_pinned_job_date_is_part_of_the_key(catalogue, tmp_path, monkeypatch, capsys):
    # INFORM writes ///DATE from SOURCE_DATE_EPOCH: another pinned date must not be served from the cache
    drawing = catalogue["inputs"][0]
    counter = PlanCounter(monkeypatch)
    args = ["compile", drawing, "--robot", "hp6", "--cache", tmp_path / "cache"]
    assert run(args + ["-o", tmp_path / "one"], capsys) == 0
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1800000000")  # 2027-01-15
    assert run(args + ["-o", tmp_path / "two"], capsys) == 0
    assert counter.calls == 2
    one, two = programs(tmp_path / "one"), programs(tmp_path / "two")
    assert list(one) == list(two)
    (name,) = one
    changed = [(a, b) for a, b in zip(one[name].splitlines(), two[name].splitlines()) if a != b]
    assert [a.split(b" ")[0] for a, _ in changed] == [b"///DATE"] and b"2027/01/15" in changed[0][1]
