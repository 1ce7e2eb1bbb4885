"""`--units` for a DXF: the stated unit replaces `$INSUNITS`, and a warning says so when the two disagree.

Hand-written DXF text; every expected coordinate is the drawn number times the stated unit's
millimetres (an inch is 25.4 mm, a centimetre 10 mm), worked out in the comments.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import cad2robot
from cad2robot.cli import main
from cad2robot.core.errors import WarningCode
from importers.dxf import read_dxf
from importers.errors import InputError
from importers.options import ReaderOptions
from support.dxftext import ARC, LINE, dxf, mm_header, pairs

# a line (1,0,0)-(2,0,0) and an arc of radius 2 about (0,5,0), in drawing units, and a seam
ENTITIES = LINE((1, 0, 0), (2, 0, 0), "PLATE") + ARC((0, 5, 0), 2, 0, 90, "PLATE") \
    + LINE((0, 2, 0), (4, 2, 0), "WELD 0 150 21.3 10 0")


def write(tmp_path, insunits, name="t.dxf", entities=ENTITIES):
    path = tmp_path / name
    header = "" if insunits == "no header" else mm_header(insunits=insunits)
    path.write_text(dxf(entities, header=header))
    return path


def insunits_line(path) -> int:
    lines = path.read_text().split("\n")
    return lines.index("$INSUNITS") + 3  # 9 / $INSUNITS / 70 / value: the value's 1-based line


def test_the_stated_unit_overrides_insunits_with_a_warning_at_its_line(tmp_path):
    path = write(tmp_path, 4)  # $INSUNITS 4: millimetres
    drawing = read_dxf(path, ReaderOptions(units="inch"))
    assert (drawing.units, drawing.scale_to_mm) == ("inch", 25.4)
    # (1,0,0)-(2,0,0) inches = (25.4,0,0)-(50.8,0,0) mm; radius 2 in = 50.8 mm about (0,127,0) mm
    np.testing.assert_allclose(drawing.curves[0].points_mm, [[25.4, 0, 0], [50.8, 0, 0]])
    arc = drawing.curves[1].primitive
    assert arc.radius == pytest.approx(50.8)
    np.testing.assert_allclose(arc.center, [0.0, 127.0, 0.0])
    (warning,) = drawing.warnings
    assert warning.code is WarningCode.UNITS_OVERRIDDEN
    assert (warning.file, warning.line, warning.source) == (str(path), insunits_line(path), "dxf")
    assert warning.text == ("$INSUNITS says the drawing is in mm, but --units inch overrides it: read as inch "
                            "(25.4 mm per drawing unit, not 1)")


def test_without_units_insunits_decides_as_before(tmp_path):
    drawing = read_dxf(write(tmp_path, 1))  # $INSUNITS 1: inches
    assert (drawing.units, drawing.scale_to_mm, drawing.warnings) == ("inch", 25.4, ())
    np.testing.assert_allclose(drawing.curves[0].points_mm, [[25.4, 0, 0], [50.8, 0, 0]])


def test_a_stated_unit_that_agrees_says_nothing(tmp_path):
    drawing = read_dxf(write(tmp_path, 6), ReaderOptions(units="m"))  # $INSUNITS 6: metres
    assert (drawing.units, drawing.scale_to_mm, drawing.warnings) == ("m", 1000.0, ())
    np.testing.assert_allclose(drawing.curves[0].points_mm, [[1000, 0, 0], [2000, 0, 0]])


@pytest.mark.parametrize("insunits", [0, None, "no header"], ids=["insunits 0", "no insunits", "no header"])
def test_a_unitless_drawing_read_in_the_stated_unit_has_no_unit_warning(tmp_path, insunits):
    path = write(tmp_path, insunits)
    assert [w.code for w in read_dxf(path).warnings] == [WarningCode.UNITLESS]
    drawing = read_dxf(path, ReaderOptions(units="cm"))
    assert (drawing.units, drawing.scale_to_mm, drawing.warnings) == ("cm", 10.0, ())
    np.testing.assert_allclose(drawing.curves[0].points_mm, [[10, 0, 0], [20, 0, 0]])
    # nor does the program: --strict reads it
    program = cad2robot.load(path, units="cm", strict=True)
    assert program.units == "cm" and program.warnings == ()


def test_a_damaged_insunits_is_an_error_unless_a_unit_is_stated(tmp_path):
    path = tmp_path / "bad.dxf"
    path.write_text(dxf(ENTITIES, header=pairs(9, "$ACADVER", 1, "AC1015", 9, "$INSUNITS", 70, "mm")))
    with pytest.raises(InputError, match=r"\$INSUNITS 'mm' is not an integer"):
        read_dxf(path)
    drawing = read_dxf(path, ReaderOptions(units="mm"))
    assert drawing.scale_to_mm == 1.0
    assert [(w.code, w.text) for w in drawing.warnings] == [
        (WarningCode.UNITS_OVERRIDDEN, "$INSUNITS 'mm' is not a unit code; read as mm (--units mm)")]


def test_a_unitless_workpiece_follows_the_stated_unit(tmp_path):
    path = write(tmp_path, 4)
    mesh = tmp_path / "fixture.obj"
    mesh.write_text("o FIXTURE\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")  # one triangle, unitless
    program = cad2robot.load(path, units="inch", workpiece=[mesh])
    faces = program.workpiece.faces_m[-1:]
    # the corner (1,0,0) drawing units is 25.4 mm = 0.0254 m, like the drawing's own lines
    np.testing.assert_allclose(faces[0], [[0, 0, 0], [0.0254, 0, 0], [0, 0.0254, 0]])


def test_the_cli_says_the_override_and_strict_refuses_it(tmp_path, capsys):
    path = write(tmp_path, 4)
    assert main(["inspect", str(path), "--json", "--units", "inch"]) == 0
    captured = capsys.readouterr()
    document = json.loads(captured.out)
    assert document["drawing_units"] == "inch"
    assert document["warnings"][0]["code"] == "units-overridden"
    assert f"cad2robot inspect: warning: {path}:{insunits_line(path)}: $INSUNITS says the drawing is in mm, but " \
           "--units inch overrides it" in captured.err
    assert main(["inspect", str(path), "--units", "inch", "--strict"]) == 2
    assert "warning treated as an error (--strict): $INSUNITS says the drawing is in mm" in capsys.readouterr().err
    assert main(["inspect", str(path), "--units", "mm", "--strict"]) == 0  # agreeing: nothing to refuse


def test_an_unknown_unit_is_refused_with_the_units_known():
    with pytest.raises(InputError, match="unknown length unit 'furlong'.*mm, cm, m, inch, foot"):
        ReaderOptions(units="furlong")
    assert ReaderOptions(units="Inches").units == "inch"  # one unit, one spelling (and one cache key)
