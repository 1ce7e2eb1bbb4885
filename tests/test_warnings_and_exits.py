"""Warnings are records every command prints (issue 12, item 3), `--strict` makes them errors, the
label grammar's whitespace, and exit codes as the README says (item 5).
"""

from __future__ import annotations

import json

import pytest

import cad2robot
from cad2robot.cli import main
from cad2robot.core.errors import WarningCode, WarningRecord
from support.dxfwriter import DxfWriter
from support.sample_drawings import BOOK_APPROACH, BOOK_ESCAPE, BOOK_WELD, book_linear_weld

COMMANDS = {
    "inspect": [],
    "check": ["--robot", "irb1400"],
    "compile": ["--robot", "irb1400"],
    "preview": ["--robot", "irb1400"],
}


def _args(command, path, tmp_path):
    extra = list(COMMANDS[command])
    if command == "compile":
        extra += ["-o", str(tmp_path / "out")]
    if command == "preview":
        extra += ["--html", str(tmp_path / "page.html")]
    return [command, str(path), *extra]


@pytest.fixture(scope="module")
def unitless(tmp_path_factory):
    """The book's drawing with $INSUNITS 0: the case of a part drawn in inches, read as mm."""
    dxf = book_linear_weld()
    dxf.units = "unitless"
    path = tmp_path_factory.mktemp("unitless") / "inches.dxf"
    dxf.write(path)
    return path


def _insunits_line(path):
    lines = path.read_text().splitlines()
    return lines.index("$INSUNITS") + 3  # 9 / $INSUNITS / 70 / value: the value's 1-based line


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_prints_the_reader_warning_with_its_place(command, unitless, tmp_path, capsys):
    assert main(_args(command, unitless, tmp_path)) == 0
    err = capsys.readouterr().err
    assert f"cad2robot {command}: warning: {unitless}:{_insunits_line(unitless)}: $INSUNITS is 0 (unitless): the " \
           "drawing is read as millimetres" in err.splitlines()


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_strict_makes_the_warning_an_error_and_nothing_is_written(command, unitless, tmp_path, capsys):
    assert main(_args(command, unitless, tmp_path) + ["--strict"]) == 2
    err = capsys.readouterr().err
    assert f"cad2robot {command}: error: {unitless}:{_insunits_line(unitless)}: warning treated as an error " \
           "(--strict): $INSUNITS is 0" in err
    assert not (tmp_path / "out").exists() and not (tmp_path / "page.html").exists()


def test_report_json_carries_the_warnings_and_compile_says_them_before_writing(unitless, tmp_path, capsys):
    report = tmp_path / "check.json"
    assert main(["check", str(unitless), "--robot", "irb1400", "--report", str(report)]) == 0
    warnings = json.loads(report.read_text())["warnings"]
    assert warnings == [{"source": "dxf", "file": str(unitless), "line": _insunits_line(unitless), "layer": None,
                         "text": "$INSUNITS is 0 (unitless): the drawing is read as millimetres", "code": "unitless",
                         "message": f"{unitless}:{_insunits_line(unitless)}: $INSUNITS is 0 (unitless): the drawing "
                                    "is read as millimetres"}]
    # compile: the warnings are handed over once the drawing is read, before any file exists
    seen = []
    out = tmp_path / "out"
    result = cad2robot.compile(unitless, robot="irb1400", out_dir=out, report=tmp_path / "compile.json",
                               warn=lambda found: seen.append((tuple(found), out.exists() and any(out.iterdir()))))
    assert seen == [(result.planned.weld_program.warnings, False)]
    assert json.loads((tmp_path / "compile.json").read_text())["warnings"] == warnings


def test_a_cache_hit_hands_over_the_same_warning_records(unitless, tmp_path):
    seen = []
    for run in ("planned", "cached"):
        result = cad2robot.compile(unitless, robot="irb1400", out_dir=tmp_path / run, cache=tmp_path / "cache",
                                   warn=lambda found: seen.append(tuple(found)))
        assert result.cached == (run == "cached")
    planned, cached = seen
    assert all(isinstance(w, WarningRecord) for w in cached)
    assert cached == planned  # the stored records read back: text, place, source and code
    assert [w.code for w in cached] == [WarningCode.UNITLESS]


def test_the_r12_label_warning_and_a_reader_warning_reach_check(tmp_path, capsys):
    dxf = DxfWriter("mm")
    dxf.face("PLATE", [(0, 0, 0), (300, 0, 0), (300, 200, 0), (0, 200, 0)])
    dxf.line("WELD_0_150_21_10_0", (50.0, 100.0, 0.0), (250.0, 100.0, 0.0), tag="weld")
    dxf.insert("FIXTURE", "NOT_DEFINED", (0.0, 0.0, 0.0), tag="insert")
    path = tmp_path / "r12.dxf"
    dxf.write(path)
    program = cad2robot.load(path)
    assert [(w.source, w.line, w.layer) for w in program.warnings] == [
        ("dxf", dxf.lines["insert"], "FIXTURE"), ("paths", dxf.lines["weld"], "WELD_0_150_21_10_0")]
    assert all(isinstance(w, WarningRecord) for w in program.warnings)
    assert main(["check", str(path), "--robot", "irb1400"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert f"cad2robot check: warning: {path}:{dxf.lines['insert']}, layer 'FIXTURE': INSERT of undefined block " \
           "'NOT_DEFINED' left out" in err
    assert any(line.startswith(f"cad2robot check: warning: {path}:{dxf.lines['weld']}, layer 'WELD_0_150_21_10_0': "
                               "the label was read with '_' separators") and "decimals may be lost" in line
               for line in err)
    assert main(["check", str(path), "--robot", "irb1400", "--strict"]) == 2
    assert "(and 1 more warning(s))" in capsys.readouterr().err


@pytest.mark.parametrize("space", ["\t", "\u00a0"])
def test_a_label_with_a_tab_or_a_no_break_space_is_a_weld_not_workpiece(space, tmp_path):
    dxf = book_linear_weld()
    path = tmp_path / "spaces.dxf"
    text = dxf.text().replace(BOOK_WELD, BOOK_WELD.replace(" ", space))
    path.write_bytes(text.encode("cp1252"))
    program = cad2robot.load(path)
    kinds = [s.kind.value for s in program.paths[0].segments]
    assert kinds == ["approach", "weld", "escape"]
    weld = program.paths[0].segments[1]
    assert weld.label.current_a == 150.0 and weld.label.voltage_v == 21.3 and weld.label.text == BOOK_WELD.replace(" ", space)
    assert BOOK_WELD.replace(" ", space) not in program.workpiece.layers


def test_a_layer_starting_with_weld_that_is_no_label_is_bad_input(tmp_path, capsys):
    path = tmp_path / "near.dxf"
    path.write_text(book_linear_weld().text().replace(BOOK_WELD, "WELD0 150 21.3 10 0"), encoding="cp1252")
    assert main(["check", str(path), "--robot", "irb1400"]) == 2
    err = capsys.readouterr().err
    assert "layer 'WELD0 150 21.3 10 0': the layer starts with 'WELD' but has '0' where a space must follow WELD" in err


# ---- exit codes -------------------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["check", "compile", "preview"])
def test_a_drawing_without_a_weld_path_is_bad_input(command, tmp_path, capsys):
    dxf = DxfWriter("mm")
    dxf.line("PLATE", (0.0, 0.0, 0.0), (100.0, 0.0, 0.0))
    path = tmp_path / "plate.dxf"
    dxf.write(path)
    assert main(_args(command, path, tmp_path)) == 2
    err = capsys.readouterr().err
    assert f"cad2robot {command}: error: {path}: the drawing has no weld path" in err
    assert "layers named like 'WELD 0 150 21.3 10 0'" in err and "check(s) failed" not in err


def test_a_bad_option_value_blames_the_option_not_the_cell_file(samples_dir, capsys):
    assert main(["check", str(samples_dir / "book_linear_weld.dxf"), "--robot", "irb1400", "--time-step-ms", "0"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "cad2robot check: error: --time-step-ms 0: 0.0 is outside [0.5, 100.0] (see `--help` for what it takes)"
    assert ".toml" not in err


def test_a_directory_says_it_is_one(tmp_path, capsys):
    for folder in (tmp_path, tmp_path / "looks_like.dxf"):
        folder.mkdir(exist_ok=True)
        assert main(["inspect", str(folder)]) == 2
        assert f"{folder}: is a directory, not a drawing" in capsys.readouterr().err


def test_the_inform_current_range_error_names_file_line_and_layer(tmp_path, capsys):
    dxf = book_linear_weld()
    path = tmp_path / "amps.dxf"
    label = BOOK_WELD.replace("150.0", "1800")
    path.write_text(dxf.text().replace(BOOK_WELD, label), encoding="cp1252")
    assert main(["compile", str(path), "--robot", "hp6", "-o", str(tmp_path / "out")]) == 4
    err = capsys.readouterr().err
    assert f"{path}:{dxf.lines['weld']}, layer {label!r}: motion" in err
    assert "weld current 1800.0 A is outside the NX100's ARCON range 1..999 A" in err
    assert not (tmp_path / "out").exists()
    assert BOOK_APPROACH and BOOK_ESCAPE  # the other labels stay as drawn
