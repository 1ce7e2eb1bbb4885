"""Diagnoses that name the cause (issue 22 item 6): gaps between path ends, misspelt WELD layers,
drawings in other units than read, restart advice only where a restart can help, plain messages for
outputs in the way and absurd coordinates.

Every drawing is DXF text written here group by group; the oracles are the numbers written into it
(gap sizes, scale factors) and hand-worked geometry, never the code's own report.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import cad2robot
from cad2robot.cli import main
from compiler.errors import PlanningError
from importers.errors import InputError
from support.dxftext import LINE, dxf, mm_header, pairs

APPROACH = "WELD 1 0 0 0 100 0"
WELD = "WELD 0 150 21.3 10 0"
ESCAPE = "WELD 1 0 0 0 100 50"


def FACE(corners, layer="PLATE"):
    items = [0, "3DFACE", 8, layer]
    for k, (x, y, z) in enumerate(corners):
        items += [10 + k, x, 20 + k, y, 30 + k, z]
    return pairs(*items)


def plate(scale=1.0, shift=(0.0, 0.0, 0.0)):
    """The book's 300 x 200 x 10 plate (top and sides) on a table, as 3DFACEs."""
    def p(x, y, z):
        return tuple(scale * (v + d) for v, d in zip((x, y, z), shift))

    x0, y0, x1, y1, top = 0.0, 0.0, 300.0, 200.0, 10.0
    text = FACE([p(-50, -50, 0), p(350, -50, 0), p(350, 300, 0), p(-50, 300, 0)], "TABLE")
    text += FACE([p(x0, y0, top), p(x1, y0, top), p(x1, y1, top), p(x0, y1, top)])
    for (ax, ay), (bx, by) in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
        text += FACE([p(ax, ay, 0), p(bx, by, 0), p(bx, by, top), p(ax, ay, top)])
    return text


def write(tmp_path, name, entities, insunits=4):
    path = tmp_path / name
    path.write_text(dxf(entities, header=mm_header(insunits=insunits)))
    return path


# --------------------------------------------------------------------------- 1. a gap is named as a gap


def sloped_approach(gap_mm):
    """The book's weld with an approach coming down at 45 deg that stops `gap_mm` short of the weld's start."""
    return (plate() + LINE((20.0, 100.0, 40.0), (50.0 - gap_mm, 100.0, 10.0), APPROACH)
            + LINE((50.0, 100.0, 10.0), (250.0, 100.0, 10.0), WELD)
            + LINE((250.0, 100.0, 10.0), (250.0, 100.0, 60.0), ESCAPE))


@pytest.mark.parametrize("gap_mm, joining", [(0.05, 0.1), (0.011, 0.02), (0.3, 0.5), (0.9, 1.0)])
def test_a_gap_under_a_millimetre_is_warned_with_its_size_and_the_tolerance_that_joins_it(tmp_path, gap_mm, joining):
    path = write(tmp_path, "gap.dxf", sloped_approach(gap_mm))
    program = cad2robot.load(path)
    (gap,) = program.gaps
    assert gap.gap_mm == pytest.approx(gap_mm, abs=1e-9)
    assert gap.paths == (0, 1) and gap.joining_tol_mm == joining and joining > gap_mm
    (warning,) = [w for w in program.warnings if "gap" in w.text]
    assert warning.layer == APPROACH and warning.line == gap.sources[0].line
    assert f"a gap of {gap_mm:.3g} mm" in warning.text and f"--join-tol-mm {joining:g}" in warning.text
    # the advised tolerance joins the two into one path, and then there is no gap left
    joined = cad2robot.load(path, join_tol_mm=joining)
    assert len(joined.paths) == 1 and joined.gaps == ()
    assert not any("gap" in w.text for w in joined.warnings)


@pytest.mark.parametrize("gap_mm", [0.0, 0.009, 1.2, 5.0])
def test_ends_that_join_or_lie_a_millimetre_or_more_apart_are_no_gap(tmp_path, gap_mm):
    program = cad2robot.load(write(tmp_path, "far.dxf", sloped_approach(gap_mm)))
    assert program.gaps == () and not any("gap" in w.text for w in program.warnings)


def test_a_path_that_almost_closes_is_warned(tmp_path):
    corners = [(50.0, 50.0, 10.0), (250.0, 50.0, 10.0), (250.0, 150.0, 10.0), (50.0, 150.0, 10.0), (50.0, 50.3, 10.0)]
    entities = plate() + "".join(LINE(a, b, WELD) for a, b in zip(corners, corners[1:]))
    program = cad2robot.load(write(tmp_path, "square.dxf", entities))
    (gap,) = program.gaps
    assert gap.paths == (0, 0) and gap.gap_mm == pytest.approx(0.3)
    assert any("not closed" in w.text and "--join-tol-mm 0.5" in w.text for w in program.warnings)


def test_when_the_plan_fails_the_gap_is_named_before_the_clearance(tmp_path):
    path = write(tmp_path, "gap.dxf", sloped_approach(0.05))
    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(cad2robot.load(path), cad2robot.load_cell("irb1400"))
    text = str(failed.value)
    assert "a gap of 0.05 mm between path ends" in text and "--join-tol-mm 0.1" in text
    assert "clearance" in text and text.index("gap") < text.index("clearance")
    on_gap = [f for f in failed.value.failures if f.path in (1, 2)]
    assert on_gap and all(f.message.index("gap of 0.05 mm") < f.message.index(f"path {f.path}") for f in on_gap)
    # the advice is right: joined, the same drawing plans
    planned = cad2robot.plan(cad2robot.load(path, join_tol_mm=0.1), cad2robot.load_cell("irb1400"))
    assert len(planned.weld_program.paths) == 1


def test_check_prints_the_gap_first_and_strict_refuses_it(tmp_path, capsys):
    path = write(tmp_path, "gap.dxf", sloped_approach(0.05))
    assert main(["check", str(path), "--robot", "irb1400"]) == 3
    out, err = capsys.readouterr()
    fails = [line for line in out.splitlines() if line.startswith("FAIL ")]
    assert fails and all(line.index("gap of 0.05 mm") < line.index("torch clearance is") for line in fails)
    assert any("warning:" in line and "a gap of 0.05 mm" in line for line in err.splitlines())
    assert main(["inspect", str(path), "--strict"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--strict" in err and "gap of 0.05 mm" in err
    assert main(["check", str(path), "--robot", "irb1400", "--join-tol-mm", "0.1"]) == 0


# --------------------------------------------------------------------------- 2. layer typos


def seam_on(layer):
    return plate() + LINE((50.0, 100.0, 10.0), (150.0, 100.0, 10.0), WELD) + LINE((160.0, 100.0, 10.0),
                                                                                   (250.0, 100.0, 10.0), layer)


@pytest.mark.parametrize("layer, word", [("WEDL 0 150 21.3 10 0", "WEDL"), ("WLED 0 150 21.3 10 0", "WLED"),
                                         ("WELF 1 0 0 0 100 0", "WELF"), ("WEL 0 150 21.3 10 0", "WEL"),
                                         ("wedl_0_150_21_10_0", "wedl"), ("WELDS 0 150 21.3 8 10 0", "WELDS"),
                                         ("EWLD 0 150 21.3 10 0", "EWLD")])
def test_a_misspelt_weld_layer_is_a_warning_naming_it_and_an_error_under_strict(tmp_path, layer, word):
    path = write(tmp_path, "typo.dxf", seam_on(layer))
    program = cad2robot.load(path)
    (warning,) = [w for w in program.warnings if "reads as a WELD label" in w.text]
    assert warning.layer == layer and f"{word!r} for 'WELD'" in warning.text
    assert "'WELD" + layer[len(word):] + "'" in warning.text
    assert len(program.paths) == 1  # still read as workpiece: the warning says so
    assert program.workpiece.layers[layer].entities == 1
    with pytest.raises(InputError, match="--strict") as refused:
        cad2robot.load(path, strict=True)
    assert refused.value.layer == layer


@pytest.mark.parametrize("layer", ["PLATE", "WELDING_TABLE", "WEB", "WEB 2", "PLATE 0 150 21.3 10 0",
                                   "Welds", "HOLD", "W 0 150 21.3 10 0", "WAIST 0 150 21.3 10 0"])
def test_a_workpiece_layer_is_never_taken_for_a_misspelt_weld(tmp_path, layer):
    program = cad2robot.load(write(tmp_path, "plain.dxf", seam_on(layer)))
    assert not any("reads as a WELD label" in w.text for w in program.warnings)


# --------------------------------------------------------------------------- 3. unit hints


def book(scale, shift=(0.0, 0.0, 0.0)):
    def p(x, y, z):
        return tuple(scale * (v + d) for v, d in zip((x, y, z), shift))

    return (plate(scale, shift) + LINE(p(50, 100, 60), p(50, 100, 10), APPROACH)
            + LINE(p(50, 100, 10), p(250, 100, 10), WELD) + LINE(p(250, 100, 10), p(250, 100, 60), ESCAPE))


def test_a_millimetre_drawing_that_says_inches_is_said_to_be_in_millimetres(tmp_path):
    path = write(tmp_path, "says_inch.dxf", book(1.0), insunits=1)
    cell = cad2robot.load_cell("irb1400")
    program = cad2robot.load(path)
    # the premise, by hand: read as inches the 200 mm weld is 5.08 m long, more than the robot spans
    weld = program.paths[0].welds[0]
    assert weld.length_m == pytest.approx(0.2 * 25.4) and weld.length_m > 2 * cell.robot.reach_m
    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(program, cell)
    assert {f.check for f in failed.value.failures} == {"reach"}
    hint = failed.value.hint
    assert "probably in millimetres" in hint and "--units mm" in hint and "$INSUNITS to 4" in hint
    assert "allow_restarts" not in str(failed.value)


def foot_cell(tmp_path, table_at):
    """The shipped IRB 1400 cell with the work object at the robot's foot and its table left where it was."""
    import compiler

    text = (Path(compiler.__file__).parent / "data" / "cells" / "irb1400.toml").read_text()
    x, y, z = table_at
    for old, new in (("origin_mm = [750.0, -350.0, 200.0]", "origin_mm = [0.0, 0.0, 0.0]"),
                     ("min_mm = [0.0, 0.0, -30.0]", f'frame = "base"\nmin_mm = [{x}, {y}, {z - 30.0}]'),
                     ("max_mm = [400.0, 400.0, 0.0]", f"max_mm = [{x + 400.0}, {y + 400.0}, {z}]")):
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / "foot.toml"
    path.write_text(text)
    return path


def test_a_unitless_drawing_drawn_in_inches_is_said_to_be_in_inches(tmp_path):
    # drawn in inches in the robot's base frame (the work object at the robot's foot): read as mm the part
    # sits inside the robot's base; at 25.4 times it is the book's seam where the shipped cell has it
    shift = (750.0, -350.0, 200.0)
    cell = cad2robot.load_cell(path=foot_cell(tmp_path, shift))
    inches = write(tmp_path, "inches.dxf", book(1.0 / 25.4, shift), insunits=0)
    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(cad2robot.load(inches), cell)
    hint = failed.value.hint
    assert "no units" in hint and "probably in inches" in hint and "--units inch" in hint and "$INSUNITS to 1" in hint
    assert "allow_restarts" not in str(failed.value)
    # the advice is right: the same drawing in millimetres plans in the same cell
    mm = write(tmp_path, "mm.dxf", book(1.0, shift), insunits=4)
    assert cad2robot.plan(cad2robot.load(mm), cell).report.cycle_time_s > 0


def test_a_part_out_of_reach_in_the_right_units_gets_no_unit_hint_and_no_restart_advice(tmp_path):
    far = write(tmp_path, "far.dxf", book(1.0, (2500.0, 0.0, 0.0)), insunits=4)
    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(cad2robot.load(far), cad2robot.load_cell("irb1400"))
    assert {f.check for f in failed.value.failures} == {"reach"}
    assert "probably" not in str(failed.value) and "allow_restarts" not in str(failed.value)


# --------------------------------------------------------------------------- 4. restart advice


def test_a_collision_on_a_weld_gets_no_restart_advice(tmp_path):
    # a 50 mm wall standing across the seam at x = 150 mm: every configuration's torch meets it
    wall = FACE([(150.0, 60.0, 10.0), (150.0, 140.0, 10.0), (150.0, 140.0, 60.0), (150.0, 60.0, 60.0)], "WALL")
    path = write(tmp_path, "wall.dxf", book(1.0) + wall)
    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(cad2robot.load(path), cad2robot.load_cell("irb1400"))
    assert "torch_clearance" in {f.check for f in failed.value.failures}
    assert "allow_restarts" not in str(failed.value)


def test_a_full_circle_that_needs_a_configuration_change_keeps_the_restart_advice():
    from test_pipe_fillet import full_circle

    with pytest.raises(PlanningError) as failed:
        cad2robot.plan(full_circle(), cad2robot.load_cell("irb1400"))
    assert "allow_restarts" in str(failed.value)


# --------------------------------------------------------------------------- 5. plain messages


def one_line_error(capsys, command) -> str:
    code = main(command)
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "Traceback" not in err + out
    return lines[0]


def test_o_naming_an_existing_file_says_a_folder_is_needed(tmp_path, capsys):
    from support import SAMPLES

    taken = tmp_path / "programs"
    taken.write_bytes(b"not a folder")
    line = one_line_error(capsys, ["compile", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400", "-o",
                                   str(taken)])
    assert f"{taken} is a file, not a folder" in line and "-o" in line and "File exists" not in line
    assert taken.read_bytes() == b"not a folder" and sorted(tmp_path.iterdir()) == [taken]
    line = one_line_error(capsys, ["compile", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400", "-o",
                                   str(taken / "sub")])
    assert f"{taken} is a file, not a folder" in line


def test_an_output_file_naming_a_folder_says_so(tmp_path, capsys):
    from support import SAMPLES

    line = one_line_error(capsys, ["check", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400", "--report",
                                   str(tmp_path)])
    assert f"{tmp_path} is a folder, not a file" in line


@pytest.mark.parametrize("value", ["1e12", "-3e15"])
def test_an_absurd_coordinate_names_the_coordinate_the_limit_flag_and_the_likely_causes(tmp_path, capsys, value):
    path = tmp_path / "far.dxf"
    path.write_text(dxf(plate() + pairs(0, "LINE", 8, WELD, 10, 50, 20, 100, 30, 10, 11, value, 21, 100, 31, 10),
                        header=mm_header()))
    line = one_line_error(capsys, ["inspect", str(path)])
    assert f"{path}:" in line and f"layer '{WELD}'" in line
    assert "group 11" in line and f"{float(value):g}".replace("e+", "e") in line
    assert "--max-coordinate-mm" in line and "stray entity" in line and "units" in line


def test_a_nan_coordinate_says_the_export_is_broken(tmp_path, capsys):
    path = tmp_path / "nan.dxf"
    path.write_text(dxf(plate() + pairs(0, "LINE", 8, WELD, 10, 50, 20, "nan", 30, 10, 11, 250, 21, 100, 31, 10),
                        header=mm_header()))
    line = one_line_error(capsys, ["inspect", str(path)])
    assert "group 20" in line and "not a finite number" in line and "export the drawing again" in line

