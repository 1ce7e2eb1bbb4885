"""Sequencing: Drawing (mm) -> WeldProgram (m), on drawings built here entity by entity."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import importers
from importers.limits import ReaderLimits
from cad2robot.core.errors import WarningRecord
from importers import dxf, load, mesh
from importers.drawing import Drawing, DrawingCurve
from importers.errors import InputError
from cad2robot.core.curves import Arc, Line
from importers.ir import SegmentKind
from importers.ir import Source
from importers.weld import build_program

APPROACH = "WELD 1 0 0 0 100 0"
WELD = "WELD 0 150.0 21.3 10 0"
ESCAPE = "WELD 1 0 0 0 100 50"
P0, P1, P2, P3 = (50, 100, 60), (50, 100, 10), (250, 100, 10), (250, 100, 60)
A, W, E = SegmentKind.APPROACH, SegmentKind.WELD, SegmentKind.ESCAPE


def drawing(*entities, faces=(), face_layers=(), units="mm", points=(), warnings=()):
    """entities: (layer, primitive in mm); lines numbered 10, 20, ... in the given order."""
    curves = []
    for k, (layer, primitive) in enumerate(entities):
        kind = "ARC" if isinstance(primitive, Arc) else "LINE"
        source = Source("t.dxf", layer, kind, handle=f"{k + 0x20:X}", line=10 * (k + 1))
        curves.append(DrawingCurve(layer, kind, primitive, primitive.flatten(0.01), source))
    return Drawing(
        file="t.dxf",
        curves=tuple(curves),
        faces=np.asarray(faces, dtype=float).reshape(-1, 3, 3),
        face_layers=tuple(face_layers),
        points=tuple(points),
        units=units,
        scale_to_mm=1.0,
        version="AC1015",
        encoding="cp1252",
        warnings=tuple(warnings),
    )


def line(a, b):
    return Line(np.array(a, float), np.array(b, float))


def summary(path):
    """(kind, start mm, end mm, reversed) per segment, rounded to micrometres."""
    return [
        (s.kind, tuple(np.round(s.start * 1000, 3)), tuple(np.round(s.end * 1000, 3)), s.reversed)
        for s in path.segments
    ]


def test_book_example_in_drawing_order():
    program = build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(P1, P2)), (ESCAPE, line(P2, P3))))
    assert len(program.paths) == 1
    path = program.paths[0]
    assert summary(path) == [(A, P0, P1, False), (W, P1, P2, False), (E, P2, P3, False)]
    assert path.has_approach and path.has_escape
    weld = path.segments[1]
    assert weld.length_m == pytest.approx(0.2)
    assert weld.label.speed_m_s == pytest.approx(0.01) and weld.label.current_a == 150.0
    assert weld.points_m[0] == pytest.approx(np.array(P1) / 1000)
    assert weld.source.line == 20 and weld.source.layer == WELD
    assert program.warnings == ()


def test_reversed_entities_follow_the_first_entity_of_the_file_when_both_ends_are_arc_off():
    # file order: weld drawn P1 -> P2, then escape drawn P3 -> P2, approach drawn P1 -> P0
    program = build_program(drawing((WELD, line(P1, P2)), (ESCAPE, line(P3, P2)), (APPROACH, line(P1, P0))))
    assert summary(program.paths[0]) == [(A, P0, P1, True), (W, P1, P2, False), (E, P2, P3, True)]
    # the escape's geometry is turned round, and still a Line of the same length
    escape = program.paths[0].segments[2]
    assert escape.curve.start == pytest.approx(np.array(P2) / 1000)
    assert escape.length_m == pytest.approx(0.05)


def test_weld_drawn_backwards_first_makes_the_whole_path_run_backwards():
    program = build_program(drawing((WELD, line(P2, P1)), (APPROACH, line(P0, P1)), (ESCAPE, line(P2, P3))))
    # both ends are arc-off: the first entity (weld P2 -> P1) keeps its direction
    assert summary(program.paths[0]) == [(A, P3, P2, True), (W, P2, P1, False), (E, P1, P0, True)]


def test_one_arc_off_end_drawn_towards_the_weld_is_the_approach():
    program = build_program(drawing((WELD, line(P2, P1)), (APPROACH, line(P0, P1))))
    path = program.paths[0]
    assert summary(path) == [(A, P0, P1, False), (W, P1, P2, True)]
    assert path.has_approach and not path.has_escape
    assert program.warnings == ()  # a generated escape is the documented rule, not a warning


def test_one_arc_off_end_drawn_away_from_the_weld_is_the_escape():
    program = build_program(drawing((APPROACH, line(P1, P0)), (WELD, line(P2, P1))))
    path = program.paths[0]
    assert summary(path) == [(W, P2, P1, False), (E, P1, P0, False)]
    assert not path.has_approach and path.has_escape
    assert program.warnings == ()


def test_weld_only_chain_keeps_the_first_entity_direction():
    mid = (150, 100, 10)
    program = build_program(drawing((WELD, line(mid, P2)), (WELD, line(mid, P1))))
    path = program.paths[0]
    assert summary(path) == [(W, P1, mid, True), (W, mid, P2, False)]
    assert not path.has_approach and not path.has_escape
    assert program.warnings == ()


def test_arc_off_between_welds_is_transit():
    a, b, c, d = (0, 0, 0), (100, 0, 0), (100, 50, 20), (100, 100, 0)
    program = build_program(
        drawing((APPROACH, line((0, 0, 50), a)), (WELD, line(a, b)), (APPROACH, line(b, c)),
                (APPROACH, line(c, d)), (WELD, line(d, (0, 100, 0))), (ESCAPE, line((0, 100, 0), (0, 100, 50))))
    )
    kinds = [s.kind for s in program.paths[0].segments]
    assert kinds == [A, W, SegmentKind.TRANSIT, SegmentKind.TRANSIT, W, E]


def test_join_tolerance():
    gap = (P1[0] + 0.005, P1[1], P1[2])
    assert len(build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(gap, P2)))).paths) == 1
    far = (P1[0] + 0.02, P1[1], P1[2])
    apart = build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(far, P2))))
    assert len(apart.paths) == 2
    joined = build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(far, P2))), join_tol_mm=0.05)
    assert len(joined.paths) == 1


def test_branch_is_an_error_naming_layers_and_lines():
    with pytest.raises(InputError) as caught:
        build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(P1, P2)), (WELD, line(P1, (50, 300, 10)))))
    text = str(caught.value)
    assert "3 path ends meet at (50.000, 100.000, 10.000) mm" in text
    assert "line 10" in text and "line 20" in text and "line 30" in text
    assert APPROACH in text and WELD in text and "t.dxf:10" in text


def test_closed_loop_starts_at_its_first_entity_as_drawn():
    square = [(0, 0, 0), (100, 0, 0), (100, 100, 0), (0, 100, 0)]
    # file order: side 2 -> 3 first (drawn backwards from 3 to 2), then the others
    program = build_program(
        drawing((WELD, line(square[3], square[2])), (WELD, line(square[0], square[1])),
                (WELD, line(square[1], square[2])), (WELD, line(square[0], square[3])))
    )
    path = program.paths[0]
    assert summary(path) == [
        (W, square[3], square[2], False),
        (W, square[2], square[1], True),
        (W, square[1], square[0], True),
        (W, square[0], square[3], False),
    ]


def test_circle_seam_with_approach_and_escape_at_its_start():
    circle = Arc(np.array([100.0, 100, 10]), np.array([0.0, 0, 1]), 40.0, np.array([140.0, 100, 10]), 2 * math.pi)
    start = (140, 100, 10)
    program = build_program(
        drawing((ESCAPE, line(start, (170, 100, 40))), (WELD, circle), (APPROACH, line((140, 60, 40), start)))
    )
    path = program.paths[0]
    assert [s.kind for s in path.segments] == [A, W, E]
    weld = path.segments[1]
    assert not weld.reversed  # welded counter-clockwise about +z, as drawn
    assert weld.length_m == pytest.approx(2 * math.pi * 0.04)
    quarter = weld.curve.evaluate(np.array([0.25]))[0]
    assert quarter == pytest.approx([0.1, 0.14, 0.01])
    assert path.segments[0].start == pytest.approx([0.14, 0.06, 0.04])


def test_reversed_arc_runs_clockwise():
    arc = Arc(np.array([0.0, 0, 0]), np.array([0.0, 0, 1]), 50.0, np.array([50.0, 0, 0]), math.pi / 2)
    # the arc is drawn from (50, 0) to (0, 50); the approach reaches (0, 50)
    program = build_program(drawing((WELD, arc), (APPROACH, line((0, 50, 30), (0, 50, 0)))))
    weld = program.paths[0].segments[1]
    assert weld.reversed
    assert weld.start == pytest.approx([0.0, 0.05, 0.0]) and weld.end == pytest.approx([0.05, 0.0, 0.0])
    assert weld.curve.start == pytest.approx([0.0, 0.05, 0.0])
    mid = weld.curve.evaluate(np.array([0.5]))[0]
    assert mid == pytest.approx([0.05 / math.sqrt(2)] * 2 + [0.0])
    # chord tolerance 0.01 mm on r = 50 mm: the flattening stays within it
    radii = np.linalg.norm(weld.points_m[:, :2], axis=1)
    chords = (weld.points_m[1:, :2] + weld.points_m[:-1, :2]) / 2
    assert np.all(np.abs(radii - 0.05) < 1e-12)
    assert np.all(0.05 - np.linalg.norm(chords, axis=1) <= 1e-5 + 1e-12)


def test_paths_are_ordered_by_their_earliest_entity():
    second = [(WELD, line((0, 300, 0), (100, 300, 0)))]
    first = [(APPROACH, line(P0, P1)), (WELD, line(P1, P2))]
    program = build_program(drawing(first[1], second[0], first[0]))
    assert [p.segments[-1].source.line for p in program.paths] == [10, 20]
    assert program.paths[0].segments[0].kind is A


def test_workpiece_summary_in_metres():
    face = [[(0, 0, 10), (300, 0, 10), (300, 200, 10)], [(0, 0, 10), (300, 200, 10), (0, 200, 10)]]
    program = build_program(
        drawing(("PLATE", line((0, 0, 10), (300, 0, 10))), ("PLATE", line((300, 0, 10), (300, 200, 10))),
                ("TABLE", line((-50, -50, 0), (350, -50, 0))), (WELD, line(P1, P2)),
                faces=face, face_layers=("PLATE", "PLATE"))
    )
    layers = program.workpiece.layers
    assert set(layers) == {"PLATE", "TABLE"}
    assert (layers["PLATE"].entities, layers["PLATE"].faces) == (2, 2)
    assert layers["PLATE"].length_m == pytest.approx(0.5)
    assert layers["TABLE"].length_m == pytest.approx(0.4) and layers["TABLE"].faces == 0
    assert program.workpiece.faces_m.shape == (2, 3, 3)
    assert program.workpiece.faces_m[0, 1] == pytest.approx([0.3, 0.0, 0.01])
    assert len(program.workpiece.edges_m) == 3
    assert program.workpiece.edges_m[2][1] == pytest.approx([0.35, -0.05, 0.0])


def test_warnings():
    program = build_program(
        drawing(("WELDING TABLE", line(P1, P2)), ("WELD_1_0_0_100_0", line(P0, P1)), (WELD, line(P2, P2)),
                units="unitless", points=((WELD, np.zeros(3)),))
    )
    assert all(isinstance(w, WarningRecord) and w.file == "t.dxf" for w in program.warnings)
    text = " | ".join(map(str, program.warnings))
    assert "no units" in text
    r12 = [w for w in program.warnings if "'_' separators" in w.text]
    assert len(r12) == 1 and r12[0].layer == "WELD_1_0_0_100_0" and "decimals may be lost" in r12[0].text
    assert "zero-length" in text and "POINT" in text
    assert "no weld segment" in text
    assert program.workpiece.layers["WELDING TABLE"].entities == 1
    with pytest.raises(InputError, match="'WELD0 150 21 10 0': the layer starts with 'WELD' but has '0'"):
        build_program(drawing(("WELD0 150 21 10 0", line(P1, P2))))


def test_bad_label_error_points_at_the_first_entity_of_the_layer():
    with pytest.raises(InputError) as caught:
        build_program(drawing(("PLATE", line(P1, P2)), ("WELD 0 150 21.3 0 0", line(P1, P2)), ("WELD 0 150 21.3 0 0", line(P2, P3))))
    assert caught.value.line == 20 and caught.value.file == "t.dxf"
    assert caught.value.layer == "WELD 0 150 21.3 0 0"


def test_load_dispatch_errors(tmp_path):
    with pytest.raises(InputError, match="unknown file type '.igs'"):
        load(tmp_path / "part.igs")
    with pytest.raises(InputError, match="no such file"):
        load(tmp_path / "missing.dxf")


def test_loader_table_is_built_from_the_entries_each_format_exports():
    from importers import step

    assert importers.LOADERS == {**dxf.READERS, **mesh.READERS, **step.READERS}
    assert not set(dxf.READERS) & set(mesh.READERS) and not (set(dxf.READERS) | set(mesh.READERS)) & set(step.READERS)
    assert set(dxf.READERS) == {".dxf"}
    assert set(mesh.READERS) == {".glb", ".gltf", ".obj", ".off", ".ply", ".stl"}
    assert set(step.READERS) == {".step", ".stp"}


def test_every_reader_takes_the_path_and_the_one_options_record():
    import inspect

    from importers.options import ReaderOptions

    for suffix, reader in importers.LOADERS.items():
        parameters = list(inspect.signature(reader).parameters.values())
        assert [p.name for p in parameters] == ["path", "options"], suffix
        assert parameters[1].default == ReaderOptions()


def test_load_reads_a_drawing_with_the_suffix_reader_then_builds_the_program_once(tmp_path, monkeypatch):
    calls = []

    def read_part(path, options):
        calls.append((path, options.chord_tol_mm))
        return drawing((APPROACH, line(P0, P1)), (WELD, line(P1, P2)), (WELD, line(P3, P2)))

    built = []

    def counting_build(drawing, **tolerances):
        built.append(tolerances)
        return build_program(drawing, **tolerances)

    monkeypatch.setitem(importers.LOADERS, ".part", read_part)
    monkeypatch.setattr("importers.weld.build_program", counting_build)
    (tmp_path / "a.PART").write_text("")
    program = load(tmp_path / "a.PART", chord_tol_mm=0.5, join_tol_mm=0.25)
    assert calls == [(str(tmp_path / "a.PART"), 0.5)]
    assert [{k: v for k, v in b.items() if k != "limits"} for b in built] == [{"chord_tol_mm": 0.5, "join_tol_mm": 0.25}]
    assert built[0]["limits"] == ReaderLimits()
    assert [s.kind for s in program.paths[0].segments] == [A, W, W]
    # the common checks come before any reader runs
    with pytest.raises(InputError, match="not a positive number"):
        load(tmp_path / "a.part", join_tol_mm=-1.0)
    with pytest.raises(InputError, match="no such file"):
        load(tmp_path / "b.part")
    assert len(calls) == 1
    with pytest.raises(InputError, match=r"cad2robot reads \.dxf, \.glb, .*\.part, \.ply, \.step, \.stl, \.stp"):
        load(tmp_path / "a.igs")


def test_entity_drawn_twice_is_an_error():
    with pytest.raises(InputError) as caught:
        build_program(drawing((APPROACH, line(P0, P1)), (WELD, line(P1, P2)), (WELD, line(P2, P1))))
    assert "drawn twice" in str(caught.value) and caught.value.line == 20
    # two half circles between the same points are a closed seam, not a duplicate
    half = Arc(np.array([0.0, 0, 0]), np.array([0.0, 0, 1]), 10.0, np.array([10.0, 0, 0]), math.pi)
    other = Arc(np.array([0.0, 0, 0]), np.array([0.0, 0, 1]), 10.0, np.array([-10.0, 0, 0]), math.pi)
    (path,) = build_program(drawing((WELD, half), (WELD, other))).paths
    assert sum(s.length_m for s in path.segments) == pytest.approx(2 * math.pi * 0.01)


def test_degenerate_geometry_is_an_input_error_at_its_entity():
    class Broken(Line):
        def scaled(self, factor):
            raise ValueError("knot vector is not increasing")

    with pytest.raises(InputError) as caught:
        build_program(drawing((WELD, Broken(np.array(P1, float), np.array(P2, float)))))
    assert caught.value.line == 10 and caught.value.layer == WELD and "knot vector" in str(caught.value)


@settings(max_examples=60, deadline=None)
@given(
    st.integers(1, 4).flatmap(
        lambda n: st.tuples(st.permutations(range(n + 2)), st.lists(st.booleans(), min_size=n + 2, max_size=n + 2))
    )
)
def test_any_file_order_and_drawing_directions_give_one_connected_path(order_and_flips):
    order, flips = order_and_flips
    welds = len(order) - 2
    xs = np.linspace(50.0, 250.0, welds + 1)
    chain = [(APPROACH, (50.0, 100.0, 60.0), (xs[0], 100.0, 10.0))]
    chain += [(WELD, (xs[k], 100.0, 10.0), (xs[k + 1], 100.0, 10.0)) for k in range(welds)]
    chain += [(ESCAPE, (250.0, 100.0, 10.0), (250.0, 100.0, 60.0))]
    entities = []
    for index in order:
        layer, a, b = chain[index]
        entities.append((layer, line(b, a) if flips[index] else line(a, b)))
    (path,) = build_program(drawing(*entities)).paths
    assert [s.kind for s in path.segments] == [A] + [W] * welds + [E]
    for before, after in zip(path.segments, path.segments[1:]):
        assert before.end == pytest.approx(after.start)
    # both ends are arc-off: the earliest entity keeps its drawing direction
    forwards = not flips[order[0]]
    assert path.segments[0].start == pytest.approx(np.array(P0 if forwards else P3) / 1000)
    travelled_forwards = [not s.reversed for s in path.segments]
    drawn_forwards = [not flips[k] for k in (range(len(chain)) if forwards else reversed(range(len(chain))))]
    assert travelled_forwards == [d == forwards for d in drawn_forwards]


@pytest.mark.parametrize("tolerances", [{"chord_tol_mm": -1.0}, {"join_tol_mm": 0.0}, {"chord_tol_mm": float("nan")}])
def test_load_refuses_bad_tolerances(tmp_path, tolerances):
    with pytest.raises(InputError, match="not a positive number") as caught:
        load(tmp_path / "part.dxf", **tolerances)
    assert caught.value.file.endswith("part.dxf")
