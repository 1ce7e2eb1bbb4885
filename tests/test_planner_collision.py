"""Checked means collision-free: the torch and the arm against the drawing's faces, the fixtures and
themselves, at every sample; planner-made moves routed over the part.

The oracle is independent of the planner's collision code: pinocchio's forward kinematics places the
torch's centre line, and a plain Moller-Trumbore segment-triangle test (written here) looks for the
faces it crosses over the whole 4 ms trajectory.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import cad2robot
from compiler.robot import pinmodel
from compiler.errors import PlanningError
from compiler.program import MotionKind, Role
from support.dxfwriter import DxfWriter

SEAM_A = "WELD 0 180 22.5 8 0"
AIR = "WELD 1 0 0 100 0"


def t_joint(tmp_path, web_height=80.0, name="t_joint.dxf"):
    """A base plate (layer BASE) and an upright web (layer WEB) at y = 100 mm, a fillet seam on each
    side of the web, each with a drawn approach and escape on its own side."""
    dxf = DxfWriter()
    base, web = dxf.layer("BASE"), dxf.layer("WEB")
    dxf.face(base, [(0, 0, 0), (300, 0, 0), (300, 200, 0), (0, 200, 0)])
    dxf.face(web, [(50, 100, 0), (250, 100, 0), (250, 100, web_height), (50, 100, web_height)])
    weld, air = dxf.layer(SEAM_A), dxf.layer(AIR)
    dxf.line(air, (70, 70, 30), (70, 100, 0))
    dxf.line(weld, (70, 100, 0), (230, 100, 0))
    dxf.line(air, (230, 100, 0), (230, 70, 30))
    dxf.line(air, (225, 130, 30), (225, 100, 0))
    dxf.line(weld, (225, 100, 0), (75, 100, 0))
    dxf.line(air, (75, 100, 0), (75, 130, 30))
    path = tmp_path / name
    path.write_text(dxf.text(), encoding="ascii")
    return path


# ------------------------------------------------------------------ the independent oracle


def segment_hits_triangles(p0: np.ndarray, p1: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """For each segment p0[k] -> p1[k] (K, 3): does it cross any triangle (F, 3, 3)? Moller-Trumbore."""
    hits = np.zeros(len(p0), dtype=bool)
    d = p1 - p0
    for tri in triangles:
        e1, e2 = tri[1] - tri[0], tri[2] - tri[0]
        h = np.cross(d, e2)
        a = h @ e1
        ok = np.abs(a) > 1e-12
        f = np.where(ok, 1.0 / np.where(ok, a, 1.0), 0.0)
        s = p0 - tri[0]
        u = f * np.einsum("ij,ij->i", s, h)
        q = np.cross(s, e1)
        v = f * np.einsum("ij,ij->i", d, q)
        t = f * (q @ e2)
        hits |= ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)
    return hits


def torch_line_crossings(planned, exempt_mm: float = 30.0) -> np.ndarray:
    """Per trajectory sample: does the torch's centre line, flange to `exempt_mm` before the TCP, cross
    a face of the drawing? Placed by pinocchio's FK, not by the planner's kinematics."""
    cell, robot = planned.cell, planned.robot
    model, frame = pinmodel.build_model(robot)
    flange = pinmodel.fk(model, frame, planned.trajectory.q[::5])  # every 20 ms
    inv = np.linalg.inv(cell.wobj)
    chain = [b.start_m for b in cell.torch_bodies] + [cell.torch_bodies[-1].end_m]
    # points along the chain, in the work object frame, up to exempt_mm before the wire tip
    total = sum(np.linalg.norm(b - a) for a, b in zip(chain[:-1], chain[1:]))
    keep, done = [chain[0]], 0.0
    for a, b in zip(chain[:-1], chain[1:]):
        length = np.linalg.norm(b - a)
        stop = total - exempt_mm * 1e-3
        if done + length <= stop:
            keep.append(b)
        elif done < stop:
            keep.append(a + (b - a) * (stop - done) / length)
        done += length
    faces = planned.weld_program.workpiece.faces_m
    crossed = np.zeros(len(flange), dtype=bool)
    for a, b in zip(keep[:-1], keep[1:]):
        pa = flange[:, :3, :3] @ a + flange[:, :3, 3]
        pb = flange[:, :3, :3] @ b + flange[:, :3, 3]
        pa, pb = pa @ inv[:3, :3].T + inv[:3, 3], pb @ inv[:3, :3].T + inv[:3, 3]
        crossed |= segment_hits_triangles(pa, pb, faces)
    return crossed


def test_the_oracle_sees_a_torch_through_a_plate():
    plate = np.array([[[0, 0, 0], [1, 0, 0], [0, 1, 0]]], dtype=float)
    p0 = np.array([[0.2, 0.2, 0.1], [0.2, 0.2, 0.1], [0.9, 0.9, 0.1]])
    p1 = np.array([[0.2, 0.2, -0.1], [0.2, 0.2, 0.05], [0.9, 0.9, -0.1]])
    assert segment_hits_triangles(p0, p1, plate).tolist() == [True, False, False]


# ------------------------------------------------------------------ plans


def test_a_t_joint_plans_with_the_transit_over_the_web(tmp_path):
    planned = cad2robot.plan(cad2robot.load(t_joint(tmp_path)), cad2robot.load_cell("irb1400"))
    assert not torch_line_crossings(planned).any()
    # the move from one side of the web to the other climbs above the web's top (80 mm)
    heights = [m.target.pose[2, 3] for m in planned.motions if m.role is Role.TRANSIT and m.path_index == 1]
    assert max(heights) > 0.080 + 0.030
    segments = planned.report.to_dict()["segments"]
    welds = [s for s in segments if s["kind"] == "weld"]
    assert all(s["min_torch_clearance_mm"] >= 5.0 for s in segments)
    assert all(s["torch_closest"] for s in welds)


def test_a_torch_angle_that_drives_the_neck_into_the_web_is_refused_with_both_names(tmp_path):
    program = cad2robot.load(t_joint(tmp_path))
    # tipped 45 deg towards the web, the torch not allowed to turn out of it
    cell = cad2robot.load_cell("irb1400", torch={"work_angle_deg": -45, "turn_deg": 0})
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cell)
    hits = [f for f in info.value.failures if f.check == "torch_clearance"]
    assert hits, [f.message for f in info.value.failures]
    weld = [f for f in hits if f.layer == SEAM_A]
    assert weld and all("torch neck / layer WEB" in f.message for f in weld)
    assert weld[0].value < 0 and weld[0].distance_mm is not None and weld[0].line is not None


def two_seams(tmp_path):
    """Two 100 mm seams along x at y = 60 and 240 mm, each with a drawn 30 mm approach and escape."""
    dxf = DxfWriter()
    weld, air = dxf.layer(SEAM_A), dxf.layer(AIR)
    for y in (60.0, 240.0):
        dxf.line(air, (100, y, 30), (100, y, 0))
        dxf.line(weld, (100, y, 0), (200, y, 0))
        dxf.line(air, (200, y, 0), (200, y, 30))
    path = tmp_path / "two.dxf"
    path.write_text(dxf.text(), encoding="ascii")
    return path


def test_a_fixture_across_the_direct_move_forces_a_detour_that_stays_clear(tmp_path):
    drawing = two_seams(tmp_path)
    text = tmp_path / "cell.toml"
    from support import REPO

    default = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    text.write_text(default + '''
[[fixtures]]
name = "clamp"
kind = "box"
min_mm = [0.0, 140.0, 0.0]
max_mm = [300.0, 160.0, 60.0]
''', encoding="utf-8")
    planned = cad2robot.plan(cad2robot.load(drawing), cad2robot.load_cell(path=text))
    transit = [m for m in planned.motions if m.role is Role.TRANSIT and m.path_index == 1]
    assert len(transit) > 1  # via targets before the path's start
    assert max(m.target.pose[2, 3] for m in transit) > 0.060 + 0.030
    segments = planned.report.to_dict()["segments"]
    assert all(s["min_link_clearance_mm"] >= 10.0 and s["min_torch_clearance_mm"] >= 5.0 for s in segments)


def test_every_sample_plans_collision_free_on_the_table():
    from support.planned import SAMPLE_NAMES, planned_sample

    for sample in SAMPLE_NAMES:
        planned = planned_sample("irb1400", sample)[2]  # the default cell, shared with the other sample tests
        assert not torch_line_crossings(planned).any(), sample
        assert any(f.name == "table" for f in planned.cell.fixtures)


def test_a_mesh_given_as_workpiece_is_checked(tmp_path):
    import trimesh

    # a block standing right where the book's weld runs: with it the plan must be refused
    block = trimesh.creation.box(extents=(40.0, 40.0, 40.0))
    block.apply_translation((150.0, 100.0, 30.0))
    mesh = tmp_path / "block.stl"
    block.export(mesh)
    from support import SAMPLES

    book = SAMPLES / "book_linear_weld.dxf"
    cell = cad2robot.load_cell("irb1400")
    cad2robot.plan(cad2robot.load(book), cell)
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(cad2robot.load(book, workpiece=(mesh,)), cell)
    assert any("block.stl" in f.message for f in info.value.failures)


def bracket_cell_file(tmp_path):
    """The default IRB 1400 cell with a hose bracket 150 mm out and 250 mm back from the flange, radius 30 mm."""
    from support import REPO

    default = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    bracket = default.replace("[[torch_body]]\nname = \"body\"", "[[torch_body]]\nname = \"hose bracket\"\n"
                              "from_mm = [0, 0, 0]\nto_mm = [-150, 0, -250]\nradius_mm = 30\n\n"
                              "[[torch_body]]\nname = \"body\"", 1)
    assert bracket != default
    cell_file = tmp_path / "bracket.toml"
    cell_file.write_text(bracket, encoding="utf-8")
    return cell_file


def test_a_torch_that_reaches_back_into_the_forearm_is_refused(tmp_path):
    # a hose bracket sticking 250 mm back and 150 mm out from the flange: at the book's
    # poses it runs into the arm's forearm, which the check names
    from support import SAMPLES

    cell = cad2robot.load_cell(path=bracket_cell_file(tmp_path), torch={"turn_deg": 0})
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(cad2robot.load(SAMPLES / "book_linear_weld.dxf"), cell)
    arm = [f for f in info.value.failures if f.check == "link_clearance"]
    assert arm and all("/ torch hose bracket" in f.message for f in arm)
    assert any("forearm / torch hose bracket" in f.message for f in arm)
    assert all(f.value < 10.0 and f.layer is not None for f in arm)


def test_the_preview_shows_the_collision_bodies_the_fixtures_and_the_closest_pairs(tmp_path):
    from cad2robot.preview import build_scene

    program = cad2robot.load(t_joint(tmp_path))
    first = cad2robot.plan(program, cad2robot.load_cell("irb1400"))
    closest = min(s.columns["min_torch_clearance_mm"] for s in first.report.segments)
    # a threshold the plan still keeps, but by less than half of it again: a near miss
    planned = cad2robot.plan(program, cad2robot.load_cell("irb1400", collision={"torch_clearance_mm": closest / 1.2}))
    scene = build_scene(planned)
    paths = [item.path for item in scene.items]
    assert any(p.startswith("collision/fixtures/table") for p in paths)
    torch = [item for item in scene.items if item.group == "collision"]
    assert [item.kind for item in torch] == [b.name for b in planned.cell.torch_bodies]
    # yellow markers naming both bodies
    near = [a for a in scene.alerts if a.check == "torch_clearance"]
    assert near and all(not a.failed and " / " in a.detail for a in near)
    assert any("near limit: torch_clearance (torch" in title for title, _, _ in scene.legend)


def test_a_cell_without_torch_bodies_still_checks_a_conservative_torch(tmp_path):
    import re

    from compiler.collision.bodies import torch_bodies
    from support import REPO

    default = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    bare = re.sub(r"\[\[torch_body\]\]\n(?:[a-z_]+ = .*\n)+", "", default)
    assert "[[torch_body]]" not in bare
    cell_file = tmp_path / "bare.toml"
    cell_file.write_text(bare, encoding="utf-8")
    cell = cad2robot.load_cell(path=cell_file)
    bodies = torch_bodies(cell)
    assert bodies and bodies[-1].exempt and np.allclose(bodies[-1].p1, cell.tool.tcp[:3, 3])
    assert not any(b.exempt for b in bodies[:-2]) and bodies[0].radius >= 0.02
    # the web of the T-joint is still seen
    program = cad2robot.load(t_joint(tmp_path))
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cad2robot.load_cell(path=cell_file, torch={"work_angle_deg": -45, "turn_deg": 0}))
    assert any(f.check == "torch_clearance" and "layer WEB" in f.message for f in info.value.failures)


def torch_box_clearance_mm(planned, lo_mm, hi_mm) -> float:
    """Smallest distance (mm) between the torch's capsules (flange to nozzle, not the exempt wire) and
    an axis-aligned box of the work object frame, over the whole trajectory: points every 2 mm on each
    capsule's centre line placed by pinocchio, their plain distance to the box, minus the radius."""
    cell, robot = planned.cell, planned.robot
    model, frame = pinmodel.build_model(robot)
    flange = pinmodel.fk(model, frame, planned.trajectory.q)
    inv = np.linalg.inv(cell.wobj)
    lo, hi = np.asarray(lo_mm) * 1e-3, np.asarray(hi_mm) * 1e-3
    worst = np.inf
    for body in cell.torch_bodies[:-1]:
        n = max(2, int(np.linalg.norm(body.end_m - body.start_m) / 0.002) + 1)
        for t in np.linspace(0.0, 1.0, n):
            point = body.start_m + t * (body.end_m - body.start_m)
            world = flange[:, :3, :3] @ point + flange[:, :3, 3]
            local = world @ inv[:3, :3].T + inv[:3, 3]
            gap = np.linalg.norm(local - np.clip(local, lo, hi), axis=1)
            worst = min(worst, float(gap.min()) - body.radius_m)
    return worst * 1000.0


def test_the_turn_search_turns_the_torch_away_from_a_clamp_instead_of_failing(tmp_path):
    # a clamp where the swan-neck torch's body sits at the turn the margins prefer: a turn that
    # collides is not a candidate, so the search finds one that clears it
    dxf = DxfWriter()
    weld, air = dxf.layer(SEAM_A), dxf.layer(AIR)
    dxf.line(air, (60, 200, 30), (60, 200, 0))
    dxf.line(weld, (60, 200, 0), (300, 200, 0))
    dxf.line(air, (300, 200, 0), (300, 200, 30))
    drawing = tmp_path / "line.dxf"
    drawing.write_text(dxf.text(), encoding="ascii")
    from support import REPO

    default = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    lo, hi = (100.0, 110.0, 100.0), (220.0, 160.0, 200.0)
    cell_file = tmp_path / "clamp.toml"
    cell_file.write_text(default + f'''
[[fixtures]]
name = "clamp"
kind = "box"
min_mm = {list(lo)}
max_mm = {list(hi)}
''', encoding="utf-8")
    program = cad2robot.load(drawing)
    free = cad2robot.plan(program, cad2robot.load_cell("irb1400"))
    assert torch_box_clearance_mm(free, lo, hi) < 0.0  # without the clamp the torch would pass through it
    planned = cad2robot.plan(program, cad2robot.load_cell(path=cell_file))
    assert torch_box_clearance_mm(planned, lo, hi) >= 5.0 - 0.5
    turns = {s.kind: s.max_torch_turn_deg for s in planned.report.segments}
    assert turns != {s.kind: s.max_torch_turn_deg for s in free.report.segments}
    # the torch may not turn: the same clamp is refused, naming it
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cad2robot.load_cell(path=cell_file, torch={"turn_deg": 0}))
    assert any("fixture clamp" in f.message for f in info.value.failures)


def test_check_table_marks_a_bounded_clearance(tmp_path):
    from compiler.report import segment_table

    planned = cad2robot.plan(cad2robot.load(t_joint(tmp_path)), cad2robot.load_cell("irb1400"))
    segments = list(planned.report.segments)
    named = segments[0]
    # the same segment as if its clearance had only been bounded: no closest pair
    bounded = dataclasses.replace(named, columns={**named.columns, "torch_closest": ""})
    report = dataclasses.replace(planned.report, segments=(named, bounded))
    rows = segment_table(report).splitlines()[1:3]
    value = format(named.columns["min_torch_clearance_mm"], ".0f")
    assert f" {value} " in rows[0] and f" >={value} " in rows[1]
