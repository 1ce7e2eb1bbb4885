"""Bulk building of a drawing's primitives and flattenings (importers/dxf/bulk.py) against the
per-curve path (`bulk.one_by_one`, each maker of importers/dxf/entities.py called alone).

The drawings mix every path entity with the cases where bulk arithmetic could drift from the
per-curve one: blocks placed with scales, mirrors and rotations (and non-uniform scales, which
turn arcs into ellipses), nested blocks, extrusion (OCS) entities, bulges negative, tiny and
large, full circles, arcs across 0 degrees, zero-length and one-point entities.
"""

from __future__ import annotations

import dataclasses
import gc
import random
import weakref

import numpy as np
import pytest

from cad2robot.core.curves import Composite, Curve, Line
from importers.dxf import read_dxf
from importers.dxf import bulk
from support.dxftext import ARC, LINE, block, dxf, insert, lwpoly, mm_header, pairs, polyline
from support.dxfwriter import DxfWriter

TOL_MM = 1e-9
NORMALS = ((0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (0.3, -0.2, 0.9), (1.0, 0.0, 0.0), (0.01, 0.005, 1.0))
BULGES = (0.0, 0.5, -0.5, 1.0, -1.0, 3.0, -2.5, 1e-9, -1e-9, 1e-11, 2e-13, -0.02)


@pytest.fixture(autouse=True)
def every_group_in_bulk(monkeypatch, request):
    """The comparisons build every group in bulk, the small ones too (their blocks hold few curves);
    the test of the threshold itself keeps the shipped value."""
    if "shipped_threshold" not in request.keywords:
        monkeypatch.setattr(bulk, "BULK_MIN_CURVES", 1)


def _mix(w: DxfWriter, rng: random.Random, layer: str, count: int, bulge_choices=BULGES) -> None:
    """`count` rounds of every kind the writer has, with the edge cases among them."""
    for k in range(count):
        x, y, z = rng.uniform(-500, 500), rng.uniform(-500, 500), rng.choice((0.0, rng.uniform(-50, 50)))
        w.line(layer, (x, y, z), (x + rng.uniform(-80, 80), y + rng.uniform(-80, 80), z + rng.uniform(-5, 5)))
        w.line(layer, (x, y, z), (x, y, z))  # zero length
        normal = NORMALS[k % len(NORMALS)]
        start = rng.choice((rng.uniform(0, 360), 350.0, 359.9, 0.0))
        end = rng.choice(((start + rng.uniform(1, 359)) % 360, 10.0, start, (start + 1e-3) % 360))
        w.arc(layer, (x, y, z), rng.choice((rng.uniform(0.5, 200), 1e-3, 5e3)), start, end, normal=normal)
        w.circle(layer, (x, -y, z), rng.uniform(0.2, 100), normal=NORMALS[(k + 2) % len(NORMALS)])
        n = rng.randint(1, 7)
        points, px, py = [], x, y
        for _ in range(n):
            points.append((px, py))
            if rng.random() < 0.2:
                continue  # the next vertex repeats this one: a zero-length edge
            px, py = px + rng.uniform(-40, 40), py + rng.uniform(-40, 40)
        bulges = [rng.choice(bulge_choices) for _ in points]
        w.lwpolyline(layer, points, closed=rng.random() < 0.5, elevation=z, bulges=bulges,
                     normal=NORMALS[(k + 1) % len(NORMALS)] if k % 3 == 0 else (0.0, 0.0, 1.0))
        w.lwpolyline(layer, [(x, y)] * rng.randint(1, 3), closed=k % 2 == 0, elevation=z)  # one point
    w.spline(layer, 3, [(0, 0, 0), (10, 5, 0), (20, -5, 3), (30, 0, 0)], [0, 0, 0, 0, 1, 1, 1, 1])


def _varied_writer_drawing(seed: int, bulges=BULGES) -> str:
    rng = random.Random(seed)
    w = DxfWriter()
    w.block("PART", base=(5.0, -3.0, 1.0))
    _mix(w, rng, "0", 6, bulges)  # layer 0 in a block takes the INSERT's layer
    _mix(w, rng, "INNER", 2, bulges)
    w.end_block()
    w.block("NEST")
    w.insert("0", "PART", (100.0, 50.0, 0.0), scale=(0.5, 0.5, 0.5), rotation_deg=33.0)
    w.line("0", (0, 0, 0), (1, 1, 1))
    w.end_block()
    _mix(w, rng, "PART", 30, bulges)
    _mix(w, rng, "WELD 0 150.0 21.3 10 0", 10, bulges)
    w.insert("A", "PART", (10.0, 20.0, 30.0))
    w.insert("A", "PART", (-40.0, 20.0, 0.0), scale=(2.0, 2.0, 2.0), rotation_deg=30.0)
    w.insert("B", "PART", (0.0, 0.0, 0.0), scale=(-1.0, 1.0, 1.0), rotation_deg=-115.0)  # mirrored
    w.insert("C", "PART", (7.0, 0.0, 0.0), scale=(1.0, 2.5, 0.5))  # non-uniform: ellipses
    w.insert("D", "PART", (0.0, 3.0, -4.0), rotation_deg=12.0, normal=(0.2, 0.6, 0.7))
    w.insert("E", "NEST", (1e4, -2e3, 7.0), scale=(3.0, 3.0, 3.0), rotation_deg=200.0)
    return w.text()


def _tagged_drawing() -> str:
    """The kinds the writer does not write (POLYLINE, ELLIPSE), and R12-style entities without
    extrusion groups, in model space and in a block (dxftext)."""
    entities = ""
    for k, (b, closed) in enumerate(((0.5, False), (-1.0, True), (1e-10, False), (0.0, True))):
        entities += polyline(1 if closed else 0, [(0, 0, 0, b, 0), (10 + k, 0, 0, -b, 0), (10, 8, 0, b, 0),
                                                  (10, 8, 0, 0, 0)])
    entities += polyline(8, [(0, 0, 0, 0, 32), (5, 5, 5, 0, 32), (5, 5, 5, 0, 32), (9, 1, -2, 0, 32)])
    entities += polyline(8, [(1, 1, 1, 0, 32), (1, 1, 1, 0, 32)])  # a 3D polyline on one point
    entities += pairs(0, "ELLIPSE", 8, "0", 10, 3, 20, 4, 30, 0, 11, 20, 21, 5, 31, 0, 40, 0.4, 41, 0.5, 42, 4.0)
    entities += LINE((1, 2, 3), (4, 5, 6)) + ARC((0, 0, 0), 7, 300, 45) + ARC((1, 1, 0), 2, 90, 90)
    entities += lwpoly([(0, 0, 0.3), (5, 0, -1e-7), (5, 5, 0), (0, 5, 2.0)], closed=True)
    entities += insert("BLK", (4, 5, 6), (1.5, 1.5, 1.5), 45, layer="INS")
    entities += insert("BLK", (0, 0, 0), (1, 3, 1), 10, layer="INS")  # non-uniform: ellipses
    blocks = block("BLK", polyline(0, [(0, 0, 0, 0.4, 0), (10, 0, 0, 0, 0), (10, 10, 0, -0.7, 0)])
                   + ARC((2, 2, 0), 3, 10, 350) + lwpoly([(0, 0, -0.2), (3, 1, 0), (6, 0, 0)])
                   + LINE((0, 0, 0), (0, 0, 0)), base=(1, 1, 0))
    # more than 64 model-space entities: the batch pass takes the plain ones
    entities += "".join(LINE((k, 0, 0), (k, 1, 0)) + ARC((k, 5, 0), 0.5 + k / 10, 20 * k, 15 * k) for k in range(40))
    return dxf(entities, header=mm_header(), blocks=blocks)


def _fields_apart(a: Curve, b: Curve) -> float:
    """Largest difference between two primitives' fields (mm, rad); types and structure equal."""
    assert type(a) is type(b), (type(a), type(b))
    if isinstance(a, Composite):
        assert len(a.pieces) == len(b.pieces)
        return max(_fields_apart(p, q) for p, q in zip(a.pieces, b.pieces))
    worst = 0.0
    for item in dataclasses.fields(a):
        u, v = getattr(a, item.name), getattr(b, item.name)
        if v is None:
            assert u is None
            continue
        if isinstance(v, int) and not isinstance(v, bool) and item.name == "degree":
            assert u == v
            continue
        u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
        assert u.shape == v.shape, item.name
        worst = max(worst, float(np.max(np.abs(u - v), initial=0.0)))
    return worst


def _compare(path) -> dict:
    """Bulk vs per-curve on every curve of the drawing at `path`; returns counts by primitive type."""
    bulk_drawing = read_dxf(path)
    alone = read_dxf(path)
    # laziness: reading built nothing, and one curve's access builds its whole group
    assert not any("_primitive" in c.__dict__ or "_points" in c.__dict__ for c in bulk_drawing.curves)
    first = bulk_drawing.curves[0]
    placed_with_it = list(first.__dict__["_group"].curves)
    first.points_mm  # noqa: B018
    assert len(placed_with_it) > 1
    assert all("_primitive" in c.__dict__ and "_points" in c.__dict__ for c in placed_with_it)
    kinds: dict[str, int] = {}
    for fast, slow in zip(bulk_drawing.curves, alone.curves, strict=True):
        reference = bulk.one_by_one(slow)
        points = reference.flatten(slow.__dict__["_group"].tol)
        assert (fast.layer, fast.kind, fast.source) == (slow.layer, slow.kind, slow.source)
        assert _fields_apart(fast.primitive, reference) <= TOL_MM, fast.source
        assert fast.points_mm.shape == points.shape, (fast.source, fast.points_mm.shape, points.shape)
        assert float(np.max(np.abs(fast.points_mm - points))) <= TOL_MM, fast.source
        assert not fast.points_mm.flags.writeable
        if isinstance(reference, Line):  # a line's flattening is its exact end points
            assert np.array_equal(fast.points_mm, [reference.p0, reference.p1])
        name = type(fast.primitive).__name__
        if isinstance(fast.primitive, Composite):
            name += "(" + ",".join(sorted({type(p).__name__ for p in fast.primitive.pieces})) + ")"
        kinds[name] = kinds.get(name, 0) + 1
    return kinds


@pytest.mark.parametrize("seed", [1, 2])
def test_bulk_build_equals_the_per_curve_path_on_a_varied_drawing(tmp_path, seed):
    path = tmp_path / "varied.dxf"
    path.write_text(_varied_writer_drawing(seed), encoding="cp1252", newline="\n")
    kinds = _compare(path)
    # every branch of the bulk builder was exercised
    for name in ("Line", "Arc", "Ellipse", "Spline"):
        assert kinds.get(name, 0) > 0, kinds
    assert any(name.startswith("Composite(") and "Arc" in name and "Line" in name for name in kinds), kinds
    assert any(name.startswith("Composite(") and "Ellipse" in name for name in kinds), kinds


def test_bulk_build_equals_the_per_curve_path_on_polylines_ellipses_and_r12_entities(tmp_path):
    path = tmp_path / "tagged.dxf"
    path.write_text(_tagged_drawing(), encoding="ascii", newline="\n")
    kinds = _compare(path)
    assert kinds.get("Ellipse", 0) >= 1 and kinds.get("Arc", 0) >= 40 and kinds.get("Line", 0) >= 40, kinds


def test_a_tiny_bulge_arc_is_bitwise_the_per_curve_arc(tmp_path):
    """A bulge of 1e-9 on a 40 mm chord: radius up to 1e10 mm, the centre as far; one unit in the last
    place of the chord would move the flattening by micrometres, so the bulk arithmetic is the
    per-curve arithmetic, operation for operation."""
    w = DxfWriter()
    for k in range(80):  # enough for the batch pass
        w.lwpolyline("0", [(0.0, 0.0), (40.0 + k / 7, 3.0), (41.0, 9.0)], bulges=[1e-9 * (k + 1), -3e-10, 0.0])
    path = tmp_path / "tiny.dxf"
    w.write(path)
    drawing, alone = read_dxf(path), read_dxf(path)
    for fast, slow in zip(drawing.curves, alone.curves, strict=True):
        reference = bulk.one_by_one(slow)
        arc = fast.primitive.pieces[0]
        assert arc.radius > 1e8 and arc.radius == reference.pieces[0].radius
        assert np.array_equal(fast.points_mm, reference.flatten(0.01))


def _weld_drawing(seed: int) -> str:
    """Seams apart from each other (no branches): lines, arcs, circles, bulged polylines, in model
    space and in a block placed scaled and turned; the workpiece is the writer mix."""
    rng = random.Random(seed)
    w = DxfWriter()
    weld = "WELD 0 150.0 21.3 10 0"

    def seams(layer, count):
        for k in range(count):
            x, y = 300.0 * k, 200.0 * (k % 5)
            w.line(layer, (x, y, 0.0), (x + rng.uniform(10, 90), y + rng.uniform(-50, 50), rng.uniform(-5, 5)))
            w.arc(layer, (x, y + 1000.0, 0.0), rng.uniform(5, 80), rng.uniform(0, 360), rng.uniform(0, 360),
                  normal=NORMALS[k % 3])
            w.circle(layer, (x, y - 1000.0, 0.0), rng.uniform(2, 50))
            w.lwpolyline(layer, [(x, y + 2000.0), (x + 40, y + 2010.0), (x + 70, y + 1990.0), (x + 90, y + 2030.0)],
                         bulges=[rng.choice((0.0, 0.4, -0.7, 1.0)) for _ in range(4)], closed=k % 2 == 0)

    w.block("SEAMS")
    seams("0", 6)
    w.end_block()
    seams(weld, 30)
    w.insert(weld, "SEAMS", (0.0, 9000.0, 0.0), scale=(1.5, 1.5, 1.5), rotation_deg=25.0)
    _mix(w, rng, "PART", 10, (0.0, 0.5, -0.5, 1.0, -2.5, -0.02))
    return w.text()


def test_the_weld_program_is_the_same_with_the_readers_flattening_reused(tmp_path):
    """build_program takes each curve's points_mm when the drawing was flattened at its own chord
    tolerance, and scales lines to metres without the 4x4 product: the same bits either way."""
    from importers.weld import build_program

    path = tmp_path / "welds.dxf"
    path.write_text(_weld_drawing(3), encoding="cp1252", newline="\n")
    reused = build_program(read_dxf(path), chord_tol_mm=0.01)
    again = build_program(dataclasses.replace(read_dxf(path), chord_tol_mm=None), chord_tol_mm=0.01)
    segments = [s for p in reused.paths for s in p.segments]
    assert len(segments) >= 140
    assert len(segments) == sum(len(p.segments) for p in again.paths)
    for a, b in zip(segments, (s for p in again.paths for s in p.segments)):
        assert a.source == b.source and a.reversed == b.reversed
        assert np.array_equal(a.points_m, b.points_m)
        assert _fields_apart(a.curve, b.curve) == 0.0


def test_line_scaled_has_the_bits_of_the_general_transform():
    rng = np.random.default_rng(3)
    values = np.concatenate([rng.normal(size=3000) * 10.0 ** rng.integers(-30, 30, 3000), [0.0, -0.0, 5e-324]])
    for factor in (1e-3, 25.4, -1.0, 3.0):
        for p, q in rng.choice(values, size=(500, 2, 3)):
            line = Line(p, q)
            fast, general = line.scaled(factor), Curve.scaled(line, factor)
            assert fast.p0.tobytes() == general.p0.tobytes() and fast.p1.tobytes() == general.p1.tobytes()


def test_a_built_drawing_is_freed_when_dropped(tmp_path):
    """No reference cycle is left once the curves are built: the drawing goes without the collector."""
    path = tmp_path / "varied.dxf"
    path.write_text(_varied_writer_drawing(4), encoding="cp1252", newline="\n")
    collecting = gc.isenabled()
    gc.disable()
    try:
        drawing = read_dxf(path)
        for curve in drawing.curves:
            curve.points_mm  # noqa: B018
        refs = [weakref.ref(drawing.curves[0]), weakref.ref(drawing.curves[-1])]
        del drawing, curve
        assert [ref() for ref in refs] == [None, None]
    finally:
        if collecting:
            gc.enable()


def _shared_normals_drawing() -> str:
    """Enough plain entities for the batch pass: zero-length lines whose ends differ only in the
    sign of a zero, polylines open and closed (lines and bulge arcs of both turns), arcs."""
    entities = ""
    for k in range(30):
        entities += LINE((k, 0.0, 0.0), (k, "-0.0", 0.0)) + LINE((k, 2.0, 1.0), (k, 2.0, 1.0))
        entities += LINE((k, 5.0, 0.0), (k + 0.5, 6.0, 0.25))
        entities += lwpoly([(k, 10.0, 0.0), (k + 0.7, 10.0, 0.5 if k % 2 else 0.0), (k + 0.7, 11.0, -0.3),
                            (k, 11.5, 0.0)], closed=k % 3 == 0)
        entities += ARC((k, 20.0, 0.0), 0.3 + k / 50, 10.0 * k, 200.0)
    return dxf(entities, header=mm_header())


def test_arcs_share_one_read_only_normal_per_value_and_line_ends_keep_their_bits(tmp_path):
    """The bulk build gives the arcs of a group one normal array per normal value (same bits):
    +Z for the ARCs and the left-turning bulges, -Z for the right-turning ones. Every stored
    point is read-only, shared or not, and a line's ends are the drawing's numbers to the bit
    (a -0.0 end stays -0.0 beside its +0.0 start)."""
    path = tmp_path / "shared.dxf"
    path.write_text(_shared_normals_drawing(), encoding="ascii", newline="\n")
    drawing, alone = read_dxf(path), read_dxf(path)
    drawing.curves[0].points_mm  # noqa: B018 - the whole group at once, by the bulk build
    assert all("_primitive" in c.__dict__ for c in drawing.curves)
    signed, normals = 0, {}
    for fast, slow in zip(drawing.curves, alone.curves, strict=True):
        reference = bulk.one_by_one(slow)
        assert _fields_apart(fast.primitive, reference) <= TOL_MM, fast.source
        pieces = fast.primitive.pieces if isinstance(fast.primitive, Composite) else (fast.primitive,)
        expected = reference.pieces if isinstance(reference, Composite) else (reference,)
        for piece, oracle in zip(pieces, expected, strict=True):
            for item in dataclasses.fields(piece):
                value = getattr(piece, item.name)
                if isinstance(value, np.ndarray):
                    assert not value.flags.writeable
                    with pytest.raises(ValueError):
                        value[0] = 1.0
                    if isinstance(piece, Line):
                        assert value.tobytes() == getattr(oracle, item.name).tobytes(), fast.source
            if isinstance(piece, Line) and np.signbit(piece.p1).any():
                signed += 1
                assert not np.signbit(piece.p0).any()
            if hasattr(piece, "normal"):
                assert float(piece.normal @ oracle.normal) == 1.0  # the same unit normal
                normals.setdefault(piece.normal.tobytes(), set()).add(id(piece.normal))
    assert signed == 30  # the -0.0 ends
    assert [len(ids) for ids in normals.values()] == [1, 1]  # +Z and -Z, one array each


@pytest.mark.shipped_threshold
def test_a_group_of_few_curves_is_built_one_by_one_and_a_big_one_in_bulk(tmp_path):
    """Below bulk.BULK_MIN_CURVES a group's curves are built each on its own first use (the bulk build's
    fixed cost is more than it saves on a few curves); from it on, one access builds the whole group.
    Either way the curves are what the per-curve makers give."""
    small, big = bulk.BULK_MIN_CURVES - 1, bulk.BULK_MIN_CURVES
    for count, whole_group in ((small, False), (big, True)):
        w = DxfWriter("mm")
        for k in range(count):
            w.line("PLATE", (0.0, 10.0 * k, 0.0), (100.0, 10.0 * k, 1.0))
        path = tmp_path / f"lines_{count}.dxf"
        w.write(path)
        drawing = read_dxf(path)
        assert len(drawing.curves) == count
        drawing.curves[0].points_mm  # noqa: B018
        built = ["_points" in c.__dict__ for c in drawing.curves]
        assert built == [True] + [whole_group] * (count - 1), (count, built)
        for curve in drawing.curves:
            reference = bulk.one_by_one(curve)
            assert _fields_apart(curve.primitive, reference) == 0.0
            assert np.array_equal(curve.points_mm, [reference.p0, reference.p1])
