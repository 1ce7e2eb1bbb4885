"""DXF reader against hand-written DXF text and hand-computed geometry, entity by entity.

Each test writes a small DXF to tmp_path; expected values are worked out in the comments.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from importers.dxf import read_dxf
from cad2robot.core.errors import WarningCode
from importers.errors import InputError
from cad2robot.core.curves import Arc, Composite, Ellipse, Line, Spline
from support.dxftext import ARC, LINE, block, dxf, insert, lwpoly, mm_header, pairs, polyline, spline

S2 = math.sqrt(0.5)


def read_text(tmp_path, text, name="t.dxf", encoding="ascii", **kw):
    path = tmp_path / name
    path.write_bytes(text.encode(encoding) if isinstance(text, str) else text)
    return read_dxf(path, **kw)


def read(tmp_path, entities, **kw):
    return read_text(tmp_path, dxf(entities, header=mm_header(), **kw))


def line_of(text: str, value: str, nth: int = 0) -> int:
    """1-based line of the group code before the nth line equal to `value`."""
    lines = text.split("\n")
    found = [k for k, v in enumerate(lines) if v == value]
    return found[nth]  # 0-based index of the value == 1-based line of its code


# ---- LINE, POINT, source ------------------------------------------------------------------------

def test_line_keeps_exact_endpoints_layer_handle_and_line_number(tmp_path):
    text = dxf(pairs(0, "LINE", 5, "2A", 8, "WELD 0 150 21.3 10 0", 10, 1.5, 20, -2, 30, 3,
                     11, 4, 21, 5, 31, 6.25), header=mm_header())
    d = read_text(tmp_path, text)
    (curve,) = d.curves
    assert curve.kind == "LINE" and curve.layer == "WELD 0 150 21.3 10 0"
    assert isinstance(curve.primitive, Line)
    np.testing.assert_allclose(curve.primitive.p0, [1.5, -2, 3])
    np.testing.assert_allclose(curve.points_mm, [[1.5, -2, 3], [4, 5, 6.25]])
    assert curve.source.handle == "2A" and curve.source.entity == "LINE"
    assert curve.source.line == line_of(text, "LINE")
    assert curve.source.file == str(tmp_path / "t.dxf") and curve.source.block_path == ()
    assert d.units == "mm" and d.scale_to_mm == 1.0 and d.version == "AC1015" and d.encoding == "cp1252"


def test_point_is_a_point_not_a_curve(tmp_path):
    d = read(tmp_path, pairs(0, "POINT", 8, "P", 10, 1, 20, 2, 30, 3))
    assert d.curves == ()
    ((layer, xyz),) = d.points
    assert layer == "P"
    np.testing.assert_allclose(xyz, [1, 2, 3])


# ---- LWPOLYLINE --------------------------------------------------------------------------------

def test_bulge_semicircle_positive_turns_counter_clockwise(tmp_path):
    # bulge 1 = half circle on the chord (0,0)-(10,0): centre (5,0), radius 5; counter-clockwise
    # from angle 180 deg through 270 deg, so it passes (5,-5)
    d = read(tmp_path, lwpoly([(0, 0, 1.0), (10, 0, 0)]))
    (arc,) = d.curves[0].primitive.pieces
    assert isinstance(arc, Arc)
    np.testing.assert_allclose(arc.center, [5, 0, 0], atol=1e-12)
    assert arc.radius == pytest.approx(5) and arc.sweep == pytest.approx(math.pi)
    np.testing.assert_allclose(arc.mid, [5, -5, 0], atol=1e-12)
    np.testing.assert_allclose(arc.end, [10, 0, 0], atol=1e-12)
    assert d.curves[0].kind == "LWPOLYLINE"


def test_negative_bulge_turns_clockwise(tmp_path):
    d = read(tmp_path, lwpoly([(0, 0, -1.0), (10, 0, 0)]))
    (arc,) = d.curves[0].primitive.pieces
    np.testing.assert_allclose(arc.mid, [5, 5, 0], atol=1e-12)
    np.testing.assert_allclose(arc.normal, [0, 0, -1])


def test_quarter_bulge(tmp_path):
    # bulge tan(90deg/4): radius 10/(2 sin 45deg) = 7.0711, centre (5,5), from 225 to 315 deg
    d = read(tmp_path, lwpoly([(0, 0, math.tan(math.pi / 8)), (10, 0, 0)]))
    (arc,) = d.curves[0].primitive.pieces
    np.testing.assert_allclose(arc.center, [5, 5, 0], atol=1e-12)
    assert arc.radius == pytest.approx(math.sqrt(50)) and arc.sweep == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(arc.mid, [5, 5 - math.sqrt(50), 0], atol=1e-12)
    # the flattening stays within the chord tolerance of the circle
    pts = d.curves[0].points_mm
    assert np.all(np.abs(np.linalg.norm(pts - [5, 5, 0], axis=1) - math.sqrt(50)) < 1e-9)
    chords = (pts[:-1] + pts[1:]) / 2
    assert np.max(math.sqrt(50) - np.linalg.norm(chords - [5, 5, 0], axis=1)) <= 0.01 + 1e-12


def test_closed_lwpolyline_includes_closing_piece_and_ignores_open_last_bulge(tmp_path):
    square = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    closed = read(tmp_path, lwpoly(square, closed=True)).curves[0].primitive
    assert len(closed.pieces) == 4 and closed.length == pytest.approx(40)
    np.testing.assert_allclose(closed.end, [0, 0, 0])
    # open: the bulge on the last vertex has no segment to bend
    open_ = read(tmp_path, lwpoly(square[:3] + [(0, 10, 1.0)])).curves[0].primitive
    assert len(open_.pieces) == 3 and all(isinstance(p, Line) for p in open_.pieces)


def test_lwpolyline_elevation_and_extrusion_down(tmp_path):
    # N = (0,0,-1): arbitrary axis Ax = Wy x N = (-1,0,0), Ay = N x Ax = (0,1,0);
    # OCS (x, y, elevation) -> WCS (-x, y, -elevation)
    d = read(tmp_path, lwpoly([(1, 2, 0), (3, 2, 1.0), (5, 2, 0)], extra=(38, 5, 210, 0, 220, 0, 230, -1)))
    line, arc = d.curves[0].primitive.pieces
    np.testing.assert_allclose(line.p0, [-1, 2, -5])
    np.testing.assert_allclose(line.p1, [-3, 2, -5])
    # bulge +1 is counter-clockwise about OCS z = -Z: in WCS it passes below the chord in OCS y,
    # OCS mid (4, 1) -> WCS (-4, 1, -5)
    np.testing.assert_allclose(arc.mid, [-4, 1, -5], atol=1e-12)
    np.testing.assert_allclose(arc.end, [-5, 2, -5], atol=1e-12)


def test_xdata_points_are_not_vertices(tmp_path):
    text = lwpoly([(0, 0, 0), (10, 0, 0)]) + pairs(1001, "APP", 1010, 99, 1020, 99, 1030, 99, 1040, 0.5)
    d = read(tmp_path, text)
    assert len(d.curves[0].primitive.pieces) == 1
    d = read(tmp_path, LINE((0, 0, 0), (1, 0, 0), "0", 1001, "APP", 1010, 7, 1020, 8, 1030, 9, 1011, 5, 1021, 5, 1031, 5))
    np.testing.assert_allclose(d.curves[0].points_mm, [[0, 0, 0], [1, 0, 0]])


# ---- ARC, CIRCLE, OCS --------------------------------------------------------------------------

def test_arc_with_extrusion_down(tmp_path):
    # OCS centre (10,0,3) -> WCS (-10,0,-3); start at OCS angle 0 -> (-12,0,-3); end at 90 deg
    # -> OCS (10,2,3) -> WCS (-10,2,-3); mid at 45 deg -> (-10-sqrt2, sqrt2, -3)
    d = read(tmp_path, ARC((10, 0, 3), 2, 0, 90, normal=(0, 0, -1)))
    arc = d.curves[0].primitive
    np.testing.assert_allclose(arc.center, [-10, 0, -3])
    np.testing.assert_allclose(arc.start, [-12, 0, -3])
    np.testing.assert_allclose(arc.end, [-10, 2, -3], atol=1e-12)
    np.testing.assert_allclose(arc.mid, [-10 - math.sqrt(2), math.sqrt(2), -3], atol=1e-12)
    np.testing.assert_allclose(arc.normal, [0, 0, -1])
    assert arc.length == pytest.approx(math.pi)


def test_circle_in_a_tilted_plane(tmp_path):
    # N = (0,-s,s), s = sqrt(1/2): |Nx| < 1/64 but |Ny| >= 1/64, so Ax = Wz x N = (1,0,0),
    # Ay = N x Ax = (0,s,s). Centre OCS (0,0,sqrt2) = sqrt2 * N = (0,-1,1)
    d = read(tmp_path, pairs(0, "CIRCLE", 8, "0", 10, 0, 20, 0, 30, math.sqrt(2), 40, 1,
                             210, 0, 220, -S2, 230, S2))
    circle = d.curves[0].primitive
    assert d.curves[0].kind == "CIRCLE" and circle.sweep == pytest.approx(2 * math.pi)
    np.testing.assert_allclose(circle.center, [0, -1, 1], atol=1e-12)
    np.testing.assert_allclose(circle.start, [1, -1, 1], atol=1e-12)
    np.testing.assert_allclose(circle.evaluate([0.25])[0], [0, S2 - 1, S2 + 1], atol=1e-12)
    np.testing.assert_allclose(circle.end, circle.start, atol=1e-12)
    assert circle.length == pytest.approx(2 * math.pi)


def test_arbitrary_axis_threshold_one_sixty_fourth(tmp_path):
    # |Nx| = 0.01 < 1/64: Ax from Wy x N ~ (1, 0, -0.01); |Nx| = 0.02 >= 1/64: Ax from Wz x N = (0,1,0)
    below = read(tmp_path, pairs(0, "CIRCLE", 10, 0, 20, 0, 30, 0, 40, 1, 210, 0.01, 220, 0, 230, 1))
    np.testing.assert_allclose(below.curves[0].primitive.start, np.array([1, 0, -0.01]) / math.hypot(1, 0.01))
    above = read(tmp_path, pairs(0, "CIRCLE", 10, 0, 20, 0, 30, 0, 40, 1, 210, 0.02, 220, 0, 230, 1))
    np.testing.assert_allclose(above.curves[0].primitive.start, [0, 1, 0], atol=1e-12)
    # N = +X: Ax = Wz x X = Y, Ay = X x Y = Z: OCS (x,y,z) -> WCS (z,x,y)
    side = read(tmp_path, ARC((0, 0, 0), 1, 0, 90, normal=(1, 0, 0)))
    np.testing.assert_allclose(side.curves[0].primitive.start, [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(side.curves[0].primitive.end, [0, 0, 1], atol=1e-12)


def test_arc_across_zero_degrees(tmp_path):
    arc = read(tmp_path, ARC((0, 0, 0), 1, 350, 10)).curves[0].primitive
    assert arc.sweep == pytest.approx(math.radians(20))
    np.testing.assert_allclose(arc.mid, [1, 0, 0], atol=1e-12)


# ---- ELLIPSE -----------------------------------------------------------------------------------

def test_ellipse_quarter_and_extrusion_sets_minor_axis(tmp_path):
    up = read(tmp_path, pairs(0, "ELLIPSE", 10, 0, 20, 0, 30, 0, 11, 10, 21, 0, 31, 0, 40, 0.5,
                              41, 0, 42, math.pi / 2)).curves[0]
    assert up.kind == "ELLIPSE" and isinstance(up.primitive, Ellipse)
    np.testing.assert_allclose(up.primitive.start, [10, 0, 0], atol=1e-12)
    np.testing.assert_allclose(up.primitive.end, [0, 5, 0], atol=1e-12)
    # minor = ratio * (N x major) = 0.5 * ((0,0,-1) x (10,0,0)) = (0,-5,0)
    down = read(tmp_path, pairs(0, "ELLIPSE", 10, 0, 20, 0, 30, 0, 11, 10, 21, 0, 31, 0, 210, 0, 220, 0,
                                230, -1, 40, 0.5, 41, 0, 42, math.pi / 2)).curves[0]
    np.testing.assert_allclose(down.primitive.end, [0, -5, 0], atol=1e-12)
    full = read(tmp_path, pairs(0, "ELLIPSE", 10, 0, 20, 0, 30, 0, 11, 3, 21, 0, 31, 0, 40, 1.0, 41, 0,
                                42, 2 * math.pi)).curves[0]
    assert full.primitive.length == pytest.approx(6 * math.pi, rel=1e-9)


# ---- POLYLINE ----------------------------------------------------------------------------------

def test_2d_polyline_bulge_closed_and_elevation(tmp_path):
    # POLYLINE 30 = 2 is the elevation of every vertex (their own z is ignored)
    text = polyline(1, [(0, 0, 9, 1.0, 0), (10, 0, 9, 0, 0), (10, 10, 9, 0, 0)])
    text = text.replace("30\n0\n70\n1\n", "30\n2\n70\n1\n", 1)
    c = read(tmp_path, text).curves[0]
    assert c.kind == "POLYLINE"
    arc, l1, l2 = c.primitive.pieces
    np.testing.assert_allclose(arc.mid, [5, -5, 2], atol=1e-12)
    np.testing.assert_allclose(l2.p1, [0, 0, 2])
    assert c.primitive.length == pytest.approx(5 * math.pi + 10 + math.sqrt(200))


def test_3d_polyline_is_straight_pieces_in_wcs(tmp_path):
    c = read(tmp_path, polyline(8, [(0, 0, 0, 0.5, 32), (3, 4, 0, 0, 32), (3, 4, 12, 0, 32)])).curves[0]
    assert all(isinstance(p, Line) for p in c.primitive.pieces)
    assert c.primitive.length == pytest.approx(17)
    np.testing.assert_allclose(c.points_mm, [[0, 0, 0], [3, 4, 0], [3, 4, 12]])


def test_spline_fit_polyline_keeps_fitted_vertices(tmp_path):
    # flag 4: vertices flagged 16 are the frame, flagged 8 the fitted curve
    verts = [(0, 0, 0, 0, 16), (5, 9, 0, 0, 16), (0, 0, 0, 0, 8), (1, 1, 0, 0, 8), (2, 0, 0, 0, 8), (10, 0, 0, 0, 16)]
    c = read(tmp_path, polyline(4, verts)).curves[0]
    np.testing.assert_allclose(c.points_mm, [[0, 0, 0], [1, 1, 0], [2, 0, 0]])


def test_polyface_mesh_goes_to_faces(tmp_path):
    # 4 corners of a unit square at z=1; one quad face -> two triangles; a triangle face (74 = 0)
    verts = [(0, 0, 1, 0, 192), (1, 0, 1, 0, 192), (1, 1, 1, 0, 192), (0, 1, 1, 0, 192),
             (0, 0, 0, 0, 128, (1, 2, 3, -4)), (0, 0, 0, 0, 128, (1, 2, 4))]
    d = read(tmp_path, polyline(64, verts, extra=(71, 4, 72, 2), layer="PART"))
    assert d.curves == ()
    assert d.faces.shape == (3, 3, 3) and d.face_layers == ("PART",) * 3
    np.testing.assert_allclose(d.faces[1], [[0, 0, 1], [1, 1, 1], [0, 1, 1]])
    areas = 0.5 * np.linalg.norm(np.cross(d.faces[:, 1] - d.faces[:, 0], d.faces[:, 2] - d.faces[:, 0]), axis=1)
    np.testing.assert_allclose(areas, [0.5, 0.5, 0.5])


def test_polygon_mesh_goes_to_faces(tmp_path):
    # 2 x 3 grid in z = 0 (M = 2 rows, N = 3 columns): 1 x 2 quads -> 4 triangles, area 2
    verts = [(float(j), float(i), 0, 0, 64) for i in range(2) for j in range(3)]
    d = read(tmp_path, polyline(16, verts, extra=(71, 2, 72, 3)))
    assert d.curves == () and d.faces.shape == (4, 3, 3)
    area = 0.5 * np.linalg.norm(np.cross(d.faces[:, 1] - d.faces[:, 0], d.faces[:, 2] - d.faces[:, 0]), axis=1).sum()
    assert area == pytest.approx(2.0)


# ---- SPLINE ------------------------------------------------------------------------------------

@pytest.mark.parametrize("knots", [[0, 0, 0, 1, 1, 1], [-3, -3, -3, -1, -1, -1]])
def test_rational_quadratic_is_an_exact_quarter_circle(tmp_path, knots):
    # control (10,0) (10,10) (0,10), weights 1, sqrt(1/2), 1: quarter circle of radius 10;
    # group 42 here is a knot tolerance, never a bulge
    c = read(tmp_path, spline(2, [(10, 0, 0), (10, 10, 0), (0, 10, 0)], knots, [1, S2, 1])).curves[0]
    assert c.kind == "SPLINE" and isinstance(c.primitive, Spline)
    u = np.linspace(0, 1, 101)
    np.testing.assert_allclose(np.linalg.norm(c.primitive.evaluate(u), axis=1), 10, rtol=1e-12)
    assert c.primitive.length == pytest.approx(5 * math.pi, rel=1e-9)
    np.testing.assert_allclose(c.primitive.start, [10, 0, 0], atol=1e-12)
    np.testing.assert_allclose(c.primitive.end, [0, 10, 0], atol=1e-12)
    pts = c.points_mm
    mids = (pts[:-1] + pts[1:]) / 2
    assert np.max(10 - np.linalg.norm(mids, axis=1)) <= 0.01 + 1e-12
    np.testing.assert_allclose(np.linalg.norm(pts, axis=1), 10, rtol=1e-12)


def test_unclamped_uniform_cubic_is_evaluated_on_its_valid_range(tmp_path):
    # uniform knots 0..9, 6 control points, cubic: valid range [3, 6]; a uniform cubic B-spline
    # starts at (P0 + 4 P1 + P2)/6 and ends at (P3 + 4 P4 + P5)/6
    ctrl = [(0, 0, 0), (1, 2, 0), (3, 3, 1), (4, 0, 2), (6, 1, 0), (7, 4, 0)]
    c = read(tmp_path, spline(3, ctrl, list(range(10)))).curves[0]
    p = np.array(ctrl, dtype=float)
    np.testing.assert_allclose(c.primitive.start, (p[0] + 4 * p[1] + p[2]) / 6, atol=1e-12)
    np.testing.assert_allclose(c.primitive.end, (p[3] + 4 * p[4] + p[5]) / 6, atol=1e-12)
    np.testing.assert_allclose(c.primitive.evaluate([0.5])[0], (p[1] + 23 * p[2] + 23 * p[3] + p[4]) / 48, atol=1e-12)


def test_fit_point_spline_passes_through_its_fit_points(tmp_path):
    fit = [(0, 0, 0), (10, 5, 0), (20, 0, 0), (30, 5, 0)]
    text = pairs(0, "SPLINE", 8, "0", 70, 8, 71, 3, 72, 0, 73, 0, 74, len(fit))
    text += "".join(pairs(11, x, 21, y, 31, z) for x, y, z in fit)
    c = read(tmp_path, text).curves[0]
    chords = np.linalg.norm(np.diff(np.array(fit, float), axis=0), axis=1)
    ubar = np.concatenate([[0], np.cumsum(chords)]) / chords.sum()  # chord-length parameters
    np.testing.assert_allclose(c.primitive.evaluate(ubar), fit, atol=1e-9)
    # collinear, evenly spaced fit points: the interpolating cubic is the straight segment
    line = read(tmp_path, text.replace("21\n5\n", "21\n0\n")).curves[0].primitive
    assert line.length == pytest.approx(30, rel=1e-9)


def test_fit_point_spline_honours_end_tangents(tmp_path):
    fit = [(0, 0, 0), (10, 0, 0)]
    text = pairs(0, "SPLINE", 8, "0", 70, 8, 71, 3, 74, 2, 12, 0, 22, 1, 32, 0, 13, 0, 23, -1, 33, 0)
    text += "".join(pairs(11, x, 21, y, 31, z) for x, y, z in fit)
    s = read(tmp_path, text).curves[0].primitive
    d0, d1 = s.derivative([0.0, 1.0])
    np.testing.assert_allclose(d0 / np.linalg.norm(d0), [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(d1 / np.linalg.norm(d1), [0, -1, 0], atol=1e-12)


def test_spline_with_wrong_knot_count_is_an_input_error(tmp_path):
    text = dxf(spline(3, [(0, 0, 0), (1, 1, 0), (2, 0, 0), (3, 1, 0)], [0, 0, 0, 0, 1, 1, 1]), header=mm_header())
    with pytest.raises(InputError) as info:
        read_text(tmp_path, text)
    assert "knots" in str(info.value) and info.value.line == line_of(text, "SPLINE")


# ---- INSERT ------------------------------------------------------------------------------------

def test_insert_base_point_scale_rotation_and_layer_zero(tmp_path):
    # block base (1,0,0); LINE (1,0)-(2,0) -> local (0,0)-(1,0) -> x2 -> (0,0)-(2,0) -> rot 90
    # -> (0,0)-(0,2) -> + (10,20,0). Layer 0 takes the INSERT's layer; layer K stays K.
    blocks = block("B", LINE((1, 0, 0), (2, 0, 0), "0") + ARC((1, 0, 0), 1, 0, 90, "K"), base=(1, 0, 0))
    text = dxf(insert("B", (10, 20, 0), (2, 2, 2), 90, layer="WELD 0 1 1 1 0"), header=mm_header(), blocks=blocks)
    d = read_text(tmp_path, text)
    line, arc = d.curves
    np.testing.assert_allclose(line.points_mm, [[10, 20, 0], [10, 22, 0]], atol=1e-12)
    assert line.layer == "WELD 0 1 1 1 0" and arc.layer == "K"
    assert isinstance(arc.primitive, Arc) and arc.primitive.radius == pytest.approx(2)
    np.testing.assert_allclose(arc.primitive.center, [10, 20, 0], atol=1e-12)
    np.testing.assert_allclose(arc.primitive.start, [10, 22, 0], atol=1e-12)  # (2,0) local -> rot 90
    np.testing.assert_allclose(arc.primitive.end, [8, 20, 0], atol=1e-12)
    assert line.source.block_path == ("B",) and line.source.line == line_of(text, "LINE")


def test_nested_mirrored_and_non_uniform_inserts(tmp_path):
    # A: arc centre (0,0) r 1 from 0 to 90 deg. B inserts A mirrored in x (-1,1,1) at (5,0).
    # Model inserts B at (0,10) with scale (2,1,1): arc -> ellipse.
    blocks = block("A", ARC((0, 0, 0), 1, 0, 90, "0")) + block("B", insert("A", (5, 0, 0), (-1, 1, 1), layer="0"))
    mirrored = read_text(tmp_path, dxf(insert("A", (5, 0, 0), (-1, 1, 1), layer="M"), header=mm_header(), blocks=blocks))
    arc = mirrored.curves[0].primitive
    assert isinstance(arc, Arc) and mirrored.curves[0].layer == "M"
    np.testing.assert_allclose(arc.start, [4, 0, 0], atol=1e-12)
    np.testing.assert_allclose(arc.end, [5, 1, 0], atol=1e-12)
    np.testing.assert_allclose(arc.normal, [0, 0, -1], atol=1e-12)
    nested = read_text(tmp_path, dxf(insert("B", (0, 10, 0), (2, 1, 1), layer="N"), header=mm_header(), blocks=blocks))
    c = nested.curves[0]
    assert c.layer == "N" and c.kind == "ARC" and isinstance(c.primitive, Ellipse)
    assert c.source.block_path == ("B", "A")
    # point at local angle t: (cos t, sin t) -> A in B: (5 - cos t, sin t) -> B: (10 - 2 cos t, 10 + sin t)
    t = np.linspace(0, math.pi / 2, 7)
    np.testing.assert_allclose(c.primitive.evaluate(t / (math.pi / 2)),
                               np.stack([10 - 2 * np.cos(t), 10 + np.sin(t), 0 * t], axis=1), atol=1e-12)


def test_minsert_grid_rotates_with_the_insert(tmp_path):
    blocks = block("P", LINE((0, 0, 0), (1, 0, 0), "0"))
    text = insert("P", (100, 0, 0), rotation=90, extra=(70, 2, 71, 3, 44, 10, 45, 5)).replace("INSERT", "MINSERT", 1)
    d = read(tmp_path, text, blocks=blocks)
    starts = sorted(tuple(np.round(c.primitive.p0, 9)) for c in d.curves)
    # columns step 10 along the rotated x axis (= +Y), rows 5 along the rotated y axis (= -X)
    expected = sorted((100.0 - 5 * r, 10.0 * col, 0.0) for r in range(3) for col in range(2))
    assert starts == [tuple(e) for e in expected]
    np.testing.assert_allclose(d.curves[0].primitive.p1 - d.curves[0].primitive.p0, [0, 1, 0], atol=1e-12)


def test_insert_with_extrusion_down_and_attribs(tmp_path):
    # OCS N=(0,0,-1): (x,y,z) -> (-x,y,-z). Insertion OCS (10,0,0) -> WCS (-10,0,0); block line
    # (0,0)-(1,0) -> OCS (10,0)-(11,0) -> WCS (-10,0,0)-(-11,0,0). ATTRIB + SEQEND belong to it.
    blocks = block("E", LINE((0, 0, 0), (1, 0, 0), "0"))
    text = insert("E", (10, 0, 0), extra=(66, 1, 210, 0, 220, 0, 230, -1)) \
        + pairs(0, "ATTRIB", 8, "0", 1, "text", 2, "TAG") + pairs(0, "SEQEND", 8, "0") + LINE((0, 0, 0), (0, 0, 1))
    d = read(tmp_path, text, blocks=blocks)
    assert len(d.curves) == 2
    np.testing.assert_allclose(d.curves[0].points_mm, [[-10, 0, 0], [-11, 0, 0]], atol=1e-12)
    assert d.skipped.get("ATTRIB") == 1


def test_insert_cycle_is_reported_with_its_chain(tmp_path):
    blocks = block("A", insert("B", layer="0")) + block("B", insert("A", layer="0"))
    text = dxf(insert("A"), header=mm_header(), blocks=blocks)
    with pytest.raises(InputError) as info:
        read_text(tmp_path, text)
    assert "A -> B -> A" in str(info.value) and info.value.line is not None


# ---- 3DFACE, paper space, skipped --------------------------------------------------------------

def test_3dface_quad_gives_two_triangles_and_degenerate_one(tmp_path):
    quad = pairs(0, "3DFACE", 8, "F", 10, 0, 20, 0, 30, 0, 11, 1, 21, 0, 31, 0, 12, 1, 22, 1, 32, 0, 13, 0, 23, 1, 33, 0)
    tri = pairs(0, "3DFACE", 8, "G", 10, 0, 20, 0, 30, 5, 11, 1, 21, 0, 31, 5, 12, 1, 22, 1, 32, 5, 13, 1, 23, 1, 33, 5)
    d = read(tmp_path, quad + tri)
    assert d.faces.shape == (3, 3, 3) and d.face_layers == ("F", "F", "G")
    np.testing.assert_allclose(d.faces[1], [[0, 0, 0], [1, 1, 0], [0, 1, 0]])
    assert d.curves == ()


def test_paper_space_left_out_and_other_types_counted(tmp_path):
    text = LINE((0, 0, 0), (1, 0, 0), "A") + LINE((0, 0, 0), (2, 0, 0), "A", 67, 1) \
        + pairs(0, "TEXT", 8, "A", 10, 0, 20, 0, 30, 0, 40, 1, 1, "hi") \
        + pairs(0, "DIMENSION", 8, "A", 2, "*D1") + pairs(0, "HATCH", 8, "A", 10, 0, 20, 0, 30, 0)
    d = read(tmp_path, text, blocks=block("*D1", LINE((0, 0, 0), (5, 0, 0), "A")))
    assert [c.primitive.length for c in d.curves] == [1.0]
    assert d.skipped == {"TEXT": 1, "DIMENSION": 1, "HATCH": 1}
    assert any("paper-space" in w.text for w in d.warnings)


# ---- units -------------------------------------------------------------------------------------

@pytest.mark.parametrize("code,name,factor", [(1, "inch", 25.4), (2, "foot", 304.8), (5, "cm", 10.0),
                                              (6, "m", 1000.0), (4, "mm", 1.0), (9, "mil", 0.0254)])
def test_insunits_scale_everything_to_mm(tmp_path, code, name, factor):
    text = dxf(LINE((1, 0, 0), (2, 0, 0)) + ARC((0, 0, 0), 1, 0, 90), header=mm_header(insunits=code))
    d = read_text(tmp_path, text)
    assert d.units == name and d.scale_to_mm == factor
    np.testing.assert_allclose(d.curves[0].points_mm, [[factor, 0, 0], [2 * factor, 0, 0]])
    assert d.curves[1].primitive.radius == pytest.approx(factor)


def test_unitless_is_read_as_mm_with_a_warning(tmp_path):
    for header in (mm_header(insunits=0), mm_header(insunits=None), ""):
        d = read_text(tmp_path, dxf(LINE((1, 0, 0), (2, 0, 0)), header=header))
        assert d.units == "unitless" and d.scale_to_mm == 1.0
        assert [w.code for w in d.warnings] == [WarningCode.UNITLESS]


def test_inch_insert_scales_the_block_too(tmp_path):
    blocks = block("B", LINE((0, 0, 0), (1, 0, 0), "0"))
    text = dxf(insert("B", (1, 0, 0), (2, 2, 2)), header=mm_header(insunits=1), blocks=blocks)
    np.testing.assert_allclose(read_text(tmp_path, text).curves[0].points_mm, [[25.4, 0, 0], [76.2, 0, 0]])


# ---- text, encodings, line structure -----------------------------------------------------------

def test_cp1252_layer_names(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0), "Schweißnaht Ä"), header=mm_header(codepage="ANSI_1252"))
    d = read_text(tmp_path, text, encoding="cp1252")
    assert d.curves[0].layer == "Schweißnaht Ä" and d.encoding == "cp1252"


@pytest.mark.parametrize("spelling", ["ANSI_1251", "ansi_1251"])
def test_cp1251_layer_names(tmp_path, spelling):
    tables = pairs(0, "TABLE", 2, "LAYER", 0, "LAYER", 2, "Шов 1", 70, 0, 0, "ENDTAB")
    text = dxf(LINE((0, 0, 0), (1, 0, 0), "Шов 1"), header=mm_header(codepage=spelling), tables=tables)
    d = read_text(tmp_path, text, encoding="cp1251")
    assert d.curves[0].layer == "Шов 1" and d.layers == ("Шов 1",) and d.encoding == "cp1251"


@pytest.mark.parametrize("page,codec,name", [("DOS850", "cp850", "Naht ü"), ("dos932", "cp932", "溶接"),
                                             ("MAC-ROMAN", "mac_roman", "Naht é"), ("UNDEFINED", "cp1252", "Naht é"),
                                             ("ASCII", "cp1252", "Naht é"), (None, "cp1252", "Naht é")])
def test_code_page_spellings(tmp_path, page, codec, name):
    text = dxf(LINE((0, 0, 0), (1, 0, 0), name), header=mm_header(codepage=page))
    assert read_text(tmp_path, text, encoding=codec).curves[0].layer == name


def test_utf8_from_ac1021_whatever_the_code_page(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0), "Шов ü 溶接"), header=mm_header(version="AC1021", codepage="ANSI_1252"))
    d = read_text(tmp_path, text, encoding="utf-8")
    assert d.curves[0].layer == "Шов ü 溶接" and d.encoding == "utf-8"


def test_unicode_escapes_in_layer_names(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0), "Plankopf d\\U+00FCnn \\U+0428"), header=mm_header())
    assert read_text(tmp_path, text).curves[0].layer == "Plankopf dünn Ш"


def test_bom_crlf_padded_codes_comments_and_trailing_spaces(tmp_path):
    body = dxf(pairs(999, "written by hand", "  0", "LINE", "  8", "A  B", " 10", " 1.5 ", " 20", "-0",
                     " 30", "1.84e-1", " 11", "80", " 21", "2", " 31", "3", 999, "another"), header=mm_header())
    data = b"\xef\xbb\xbf" + body.replace("\n", "\r\n").encode()
    d = read_text(tmp_path, data)
    assert d.curves[0].layer == "A  B"
    np.testing.assert_allclose(d.curves[0].points_mm, [[1.5, 0, 0.184], [80, 2, 3]])


def test_line_separators_inside_values_are_not_line_breaks(tmp_path):
    # str.splitlines() would split at U+2028, U+0085 and form feed; DXF lines end only at \n
    name = "A\u2028B\x0cC\u0085D"
    text = dxf(LINE((0, 0, 0), (1, 0, 0), name), header=mm_header(version="AC1024"))
    assert read_text(tmp_path, text, encoding="utf-8").curves[0].layer == name


def test_only_entities_section_garbage_after_eof_and_no_eof(tmp_path):
    text = pairs(0, "SECTION", 2, "ENTITIES") + LINE((0, 0, 0), (3, 4, 0)) + pairs(0, "ENDSEC", 0, "EOF")
    d = read_text(tmp_path, text + "garbage\n\x1a\nodd")
    assert d.curves[0].primitive.length == 5 and d.version == ""
    d = read_text(tmp_path, text[: -len("0\nEOF\n")])
    assert len(d.curves) == 1 and any("EOF" in w.text for w in d.warnings)


# ---- bad files ---------------------------------------------------------------------------------

def expect_error(tmp_path, data, *, line=None, words=()):
    with pytest.raises(InputError) as info:
        read_text(tmp_path, data)
    error = info.value
    if line is not None:
        assert error.line == line, str(error)
    for word in words:
        assert word in str(error), str(error)
    assert "\n" not in str(error)
    return error


def test_binary_dxf_is_refused_with_advice(tmp_path):
    expect_error(tmp_path, b"AutoCAD Binary DXF\r\n\x1a\x00\x00\x00SECTION\x00", words=("binary DXF", "ASCII DXF"))


def test_truncated_file_odd_line_count(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0)), header=mm_header())
    cut = "\n".join(text.split("\n")[:31])  # ends on a group code without value
    expect_error(tmp_path, cut, line=31, words=("truncated",))


def test_truncated_inside_a_section(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0)) + LINE((0, 0, 0), (2, 0, 0)), header=mm_header())
    lines = text.split("\n")
    cut = "\n".join(lines[: line_of(text, "LINE", 1) + 5])
    expect_error(tmp_path, cut, words=("ENTITIES", "ENDSEC"))


def test_non_numeric_value_names_its_line(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, "x1", 0)), header=mm_header())
    expect_error(tmp_path, text, line=line_of(text, "x1") + 1, words=("LINE", "group 21", "'x1'"))


def test_decimal_comma_is_an_error_not_a_guess(tmp_path):
    text = dxf(LINE((0, 0, 0), ("1,5", 0, 0)), header=mm_header())
    expect_error(tmp_path, text, line=line_of(text, "1,5") + 1, words=("decimal comma",))


def test_non_integer_group_code(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0)), header=mm_header())
    lines = text.split("\n")
    k = line_of(text, "LINE")  # 0-based index of the LINE value; drop the code line before it
    broken = "\n".join(lines[: k - 1] + lines[k:])
    expect_error(tmp_path, broken, line=k, words=("group code", "'LINE'"))


def test_missing_entities_section(tmp_path):
    expect_error(tmp_path, pairs(0, "SECTION", 2, "HEADER", 0, "ENDSEC", 0, "EOF"), words=("no ENTITIES",))


def test_empty_and_non_dxf_files(tmp_path):
    expect_error(tmp_path, b"", words=("empty",))
    expect_error(tmp_path, b"hello world\n", words=())
    expect_error(tmp_path, b"\x89PNG\r\n\x1a\n\x00\x00", words=("binary",))


def test_polyline_without_seqend(tmp_path):
    text = polyline(8, [(0, 0, 0, 0, 32), (1, 0, 0, 0, 32)]).replace("0\nSEQEND\n8\n0\n", "")
    expect_error(tmp_path, dxf(text, header=mm_header()), words=("SEQEND",))


# ---- more structure ----------------------------------------------------------------------------

def test_layer_after_subclass_marker_is_still_the_layer(tmp_path):
    text = pairs(0, "LWPOLYLINE", 100, "AcDbPolyline", 8, "WELD 0 1 1 1 0", 90, 2, 70, 0, 10, 0, 20, 0, 10, 1, 20, 0)
    assert read(tmp_path, text).curves[0].layer == "WELD 0 1 1 1 0"


def test_closed_fit_point_spline_returns_to_its_start(tmp_path):
    fit = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    text = pairs(0, "SPLINE", 8, "0", 70, 9, 71, 3, 74, len(fit)) + "".join(pairs(11, x, 21, y, 31, z) for x, y, z in fit)
    s = read(tmp_path, text).curves[0].primitive
    np.testing.assert_allclose(s.end, s.start, atol=1e-9)
    np.testing.assert_allclose(s.start, [0, 0, 0], atol=1e-12)


def test_helix_reads_its_spline_part_only(tmp_path):
    # after 100/AcDbHelix, 10/20/30 is the axis base point, not a control point
    text = pairs(0, "HELIX", 8, "H", 100, "AcDbSpline", 70, 0, 71, 1, 72, 4, 73, 2, 74, 0,
                 40, 0, 40, 0, 40, 1, 40, 1, 10, 0, 20, 0, 30, 0, 10, 3, 20, 4, 30, 0,
                 100, "AcDbHelix", 10, 50, 20, 50, 30, 50, 40, 2.0)
    c = read(tmp_path, text).curves[0]
    assert c.kind == "HELIX" and c.primitive.length == pytest.approx(5)


def test_explicit_insert_of_a_star_d_block_is_expanded_but_dimension_is_not(tmp_path):
    # R12 files can hold an exploded dimension as an INSERT of its *D block: that geometry is
    # drawn in model space; a DIMENSION entity's own block is not a path
    blocks = block("*D7", LINE((0, 0, 0), (5, 0, 0), "0"))
    d = read(tmp_path, insert("*D7", layer="DIM") + pairs(0, "DIMENSION", 8, "DIM", 2, "*D7"), blocks=blocks)
    assert [(c.layer, c.primitive.length) for c in d.curves] == [("DIM", 5.0)]
    assert d.skipped == {"DIMENSION": 1}


def test_ellipse_in_non_uniform_insert(tmp_path):
    # ELLIPSE centre (1,0) major (2,0) ratio 0.5 in a block scaled (1,3,1): minor (0,1) -> (0,3)
    blocks = block("E", pairs(0, "ELLIPSE", 8, "0", 10, 1, 20, 0, 30, 0, 11, 2, 21, 0, 31, 0, 40, 0.5, 41, 0,
                              42, 2 * math.pi))
    e = read(tmp_path, insert("E", scale=(1, 3, 1)), blocks=blocks).curves[0].primitive
    t = np.linspace(0, 2 * math.pi, 9)
    np.testing.assert_allclose(e.evaluate(t / (2 * math.pi)), np.stack([1 + 2 * np.cos(t), 3 * np.sin(t), 0 * t], 1),
                               atol=1e-12)


def test_2d_polyline_in_ocs(tmp_path):
    # N = (0,0,-1), elevation 4: OCS (x, y, 4) -> WCS (-x, y, -4)
    text = polyline(0, [(1, 0, 0, 0, 0), (2, 0, 0, 0, 0)], extra=(210, 0, 220, 0, 230, -1))
    text = text.replace("30\n0\n70\n0\n", "30\n4\n70\n0\n", 1)
    np.testing.assert_allclose(read(tmp_path, text).curves[0].points_mm, [[-1, 0, -4], [-2, 0, -4]])


def test_invalid_utf8_is_replaced_with_a_warning_naming_the_line(tmp_path):
    text = dxf(LINE((0, 0, 0), (1, 0, 0), "L\x00"), header=mm_header(version="AC1027"))
    data = text.encode().replace(b"L\x00", b"L\xff")
    d = read_text(tmp_path, data)
    assert d.curves[0].layer == "L\ufffd"
    assert any(w.line == line_of(text, 'L' + chr(0)) + 1 and "U+FFFD" in w.text for w in d.warnings)


@pytest.mark.parametrize("text", ["1_5", "\uff11\uff12", "\u0661"])
def test_python_only_number_spellings_are_not_dxf_numbers(tmp_path, text):
    # float() takes "1_5" (15.0) and non-ASCII digits; a DXF reader must not
    for body in (LINE((0, 0, 0), (text, 0, 0)), lwpoly([(0, 0, 0), (text, 1, 0)])):
        src = dxf(body, header=mm_header(version="AC1024"))
        with pytest.raises(InputError) as info:
            read_text(tmp_path, src, encoding="utf-8")
        assert info.value.line == line_of(src, text) + 1


def test_minsert_grid_bomb_of_an_empty_block_is_refused(tmp_path):
    text = insert("E", extra=(70, 30000, 71, 30000, 44, 1, 45, 1)).replace("INSERT", "MINSERT", 1)
    src = dxf(text, header=mm_header(), blocks=block("E", ""))
    with pytest.raises(InputError) as info:
        read_text(tmp_path, src)
    assert "block placements" in str(info.value) and "--max-inserts" in str(info.value) and info.value.line == line_of(src, "MINSERT")
