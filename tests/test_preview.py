"""The browser preview: scene content by kind, robot poses against FK, the static page and the local server.

A headless Chromium (Debian's `chromium`, installed by the session fixture when missing) opens the real page.
"""

from __future__ import annotations

import base64
import dataclasses
import fcntl
import io
import json
import os
import re
import select
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from cad2robot import preview
from compiler.records import PlanReport
from compiler.program import Motion, MotionKind, PlannedProgram, Role, Target, Trajectory

REPO = Path(__file__).resolve().parents[1]
BOOK = REPO / "samples" / "book_linear_weld.dxf"
CHROMIUM = "/usr/bin/chromium"
WOBJ_ORIGIN_M = (0.70, -0.25, 0.30)  # drawing origin of the hand-made plans in the base frame


# ---------------------------------------------------------------------------- plans


def _joint_path(qs, durations, dt):
    """Smooth-step joint interpolation through qs: (t, q, motion index per sample)."""
    t_all, q_all, m_all, t0 = [], [], [], 0.0
    for k, duration in enumerate(durations):
        n = int(round(duration / dt))
        last = k == len(durations) - 1
        s = np.linspace(0.0, 1.0, n + 1 if last else n, endpoint=last)
        s = 3 * s**2 - 2 * s**3
        q_all.append(qs[k] + s[:, None] * (qs[k + 1] - qs[k]))
        t_all.append(t0 + np.arange(len(s)) * dt)
        m_all.append(np.full(len(s), k))
        t0 += n * dt
    return np.concatenate(t_all), np.concatenate(q_all), np.concatenate(m_all)


def handmade_plan(program=None, *, q5_dip_deg=None, dip_role=Role.WELD) -> PlannedProgram:
    """A plan made by hand (IK at the segment ends, joint interpolation between): no planner involved.

    The torch points down (-Z of the work object) with x along the travel direction.
    `q5_dip_deg` bends axis 5 to that value in the middle of the first motion of `dip_role`.
    """
    from compiler.cell.loader import load_cell
    from importers import load

    program = program or load(str(BOOK))
    cell = load_cell(robot_name="irb1400")
    robot = cell.robot
    # a work object of our own, so that the hand-computed positions do not follow the shipped cell
    wobj = np.eye(4)
    wobj[:3, 3] = WOBJ_ORIGIN_M
    cell = dataclasses.replace(cell, wobj=wobj)
    segments = [s for p in program.paths for s in p.segments]
    ends = [segments[0].start] + [s.end for s in segments]
    rotation = cell.wobj[:3, :3] @ np.diag([1.0, -1.0, -1.0])
    flanges = []
    for p in ends:
        tcp_pose = np.eye(4)
        tcp_pose[:3, :3] = rotation
        tcp_pose[:3, 3] = cell.wobj[:3, :3] @ p + cell.wobj[:3, 3]
        flanges.append(tcp_pose @ np.linalg.inv(cell.tool.tcp))
    solutions = robot.ik(np.array(flanges))  # (P, 8, 6)
    branch = next(b for b in range(8) if np.isfinite(solutions[:, b]).all())
    qs = [cell.home_q] + list(solutions[:, branch]) + [cell.home_q]
    roles = [Role.TRANSIT] + [Role(s.kind.value) for s in segments] + [Role.HOME]
    durations = [1.5] + [max(0.2, s.length_m / s.label.speed_m_s) for s in segments] + [1.5]
    if q5_dip_deg is not None:
        weld = roles.index(dip_role)
        mid = 0.5 * (qs[weld] + qs[weld + 1])
        mid[4] = np.radians(q5_dip_deg)
        qs.insert(weld + 1, mid)
        roles.insert(weld + 1, dip_role)
        durations[weld : weld + 1] = [durations[weld] / 2] * 2
    t, q, m = _joint_path(qs, durations, 0.004)
    qd = np.gradient(q, t, axis=0)
    qdd = np.gradient(qd, t, axis=0)
    motions = tuple(
        Motion(MotionKind.LINEAR if role in (Role.APPROACH, Role.WELD, Role.ESCAPE) else MotionKind.JOINT,
               role, Target(np.eye(4), qs[k + 1]), 0.1, 0.0, role is Role.WELD)
        for k, role in enumerate(roles)
    )
    return PlannedProgram("book_linear_weld", str(BOOK), robot, cell, motions, Trajectory(t, q, qd, qdd, m),
                          PlanReport(robot=robot.name, cycle_time_s=float(t[-1])), program)


def real_plan():
    """The book's sample planned by the real chain (shared with the other tests of the samples)."""
    from support.planned import planned_sample

    return planned_sample("irb1400", "book_linear_weld")[2]


@pytest.fixture(scope="module")
def plan():
    return handmade_plan()


@pytest.fixture(scope="module")
def scene(plan):
    return preview.build_scene(plan)


# ---------------------------------------------------------------------------- scene content


def test_seams_are_coloured_by_kind_and_lie_on_the_drawn_segments_in_the_base_frame(plan, scene):
    seams = {it.kind: it for it in scene.items if it.group == "seam"}
    assert set(seams) == {"approach", "weld", "escape", "transit"}
    assert {k: it.colour for k, it in seams.items()} == {k: preview.SEAM_COLOURS[k] for k in seams}
    assert len(set(preview.SEAM_COLOURS.values())) == len(preview.SEAM_COLOURS)  # kinds are told apart
    wobj = plan.cell.wobj
    for seg in plan.weld_program.paths[0].segments:
        kind = seg.kind.value
        a = wobj[:3, :3] @ seg.start + wobj[:3, 3]
        b = wobj[:3, :3] @ seg.end + wobj[:3, 3]
        tube = seams[kind].vertices
        # distance of every tube vertex from the seam's line: the tube radius, nowhere else
        d = (b - a) / np.linalg.norm(b - a)
        rel = tube - a
        along = rel @ d
        radial = np.linalg.norm(rel - along[:, None] * d, axis=1)
        np.testing.assert_allclose(radial, preview.SEAM_RADIUS_M, atol=1e-9)
        assert along.min() == pytest.approx(0.0, abs=1e-9)
        assert along.max() == pytest.approx(np.linalg.norm(b - a), abs=1e-9)


def test_book_sample_seams_in_the_base_frame_by_hand(plan, scene):
    # the book sample's weld runs from (50, 100, 10) to (250, 100, 10) mm in the drawing, and the
    # hand-made plan puts the drawing origin at (700, -250, 300) mm in the base frame, unrotated
    weld = scene.item("seams/weld").vertices
    np.testing.assert_allclose(weld[:, 0].min(), 0.75, atol=1e-9)
    np.testing.assert_allclose(weld[:, 0].max(), 0.95, atol=1e-9)
    np.testing.assert_allclose(weld[:, 1].mean(), -0.15, atol=1e-9)
    np.testing.assert_allclose(weld[:, 2].mean(), 0.31, atol=1e-9)


def test_workpiece_is_neutral_grey_and_in_place(plan, scene):
    faces = scene.item("workpiece/faces")
    edges = scene.item("workpiece/edges")
    for item in (faces, edges):
        r, g, b = (item.colour >> 16) & 255, (item.colour >> 8) & 255, item.colour & 255
        assert max(r, g, b) - min(r, g, b) <= 16, f"{item.path} is not a neutral colour"
    wobj = plan.cell.wobj
    expected = plan.weld_program.workpiece.faces_m.reshape(-1, 3) @ wobj[:3, :3].T + wobj[:3, 3]
    np.testing.assert_allclose(faces.vertices, expected, atol=1e-12)
    assert len(faces.faces) == len(plan.weld_program.workpiece.faces_m)
    # every drawn workpiece polyline comes back as segment pairs
    pieces = sum(len(e) - 1 for e in plan.weld_program.workpiece.edges_m)
    assert len(edges.vertices) == 2 * pieces


def test_legend_names_every_kind_with_lengths_in_mm(scene):
    rows = {title: detail for title, _, detail in scene.legend}
    assert rows["weld (arc on)"] == "1 seam, 200.0 mm in all"
    assert rows["approach (drawn)"] == "1 seam, 50.0 mm in all"
    assert rows["escape (drawn)"] == "1 seam, 50.0 mm in all"
    html = preview.legend_html(scene)
    assert "mm" in html and "weld (arc on)" in html


def test_the_legend_gives_the_count_and_the_total_of_several_seams():
    from cad2robot.preview import build_scene
    from support.planned import planned_sample

    program, _, planned = planned_sample("irb1400", "box_frame_fillets")  # the run's one plan of it
    sc = build_scene(planned)
    rows = {title: detail for title, _, detail in sc.legend}
    welds = [seg.length_m for path in program.paths for seg in path.welds]
    assert rows["weld (arc on)"] == f"{len(welds)} seams, {sum(welds) * 1e3:.1f} mm in all"


def test_generated_moves_come_from_the_trajectory_when_the_drawing_has_none(plan):
    # a plan whose weld program is unknown: every kind is taken from the trajectory's roles
    from dataclasses import replace

    bare = replace(plan, weld_program=None)
    sc = preview.build_scene(bare)
    kinds = {it.kind for it in sc.items if it.group == "seam"}
    assert kinds == {"approach", "weld", "escape", "transit"}
    # the weld tube follows the TCP of the weld samples (and of the sample before, where it joins)
    traj = bare.trajectory
    weld = np.flatnonzero([bare.motions[i].role is Role.WELD for i in traj.motion])
    tcp = preview.tcp_positions(bare, traj.q[weld[0] - 1 : weld[-1] + 1])
    tube = sc.item("seams/weld").vertices
    nearest = np.min(np.linalg.norm(tube[:, None, :] - tcp[None, ::5, :], axis=2), axis=1)
    assert nearest.max() < preview.SEAM_RADIUS_M + 0.5e-3  # within a radius of a TCP point (5 samples apart)


def test_tcp_trace_is_fk_times_the_tool(plan, scene):
    trace = scene.item("trace").vertices
    flange = plan.robot.fk(plan.trajectory.q[[0, -1]])
    tcp = flange @ plan.cell.tool.tcp
    np.testing.assert_allclose(trace[0], tcp[0, :3, 3], atol=1e-12)
    np.testing.assert_allclose(trace[-1], tcp[1, :3, 3], atol=1e-12)
    # thinned to about one point per TRACE_STEP_M of travel, never a long chord
    steps = np.linalg.norm(np.diff(trace, axis=0), axis=1)
    assert np.median(steps) >= 0.9 * preview.TRACE_STEP_M and steps.max() < 0.02


# ---------------------------------------------------------------------------- robot


def test_bodies_move_with_the_kinematics_link_frames(plan, scene):
    # the preview has no kinematic chain of its own: body k is link_frames' frame k (k = 1..6,
    # then the flange as tool0), pinned to pinocchio's joints in tests/test_kinematics.py
    q = plan.trajectory.q[25]
    np.testing.assert_array_equal(scene.moving_poses[3], plan.robot.link_frames(q)[1:])
    np.testing.assert_array_equal(scene.moving_poses[3, -1], plan.robot.fk(q))


def test_home_pose_by_hand(plan):
    # all axes zero: tool0 at (955, 0, 1195) mm, z forward (docs/sources.md section 2)
    poses = plan.robot.link_frames(np.zeros(6))[1:]
    np.testing.assert_allclose(poses[6, :3, 3], [0.955, 0.0, 1.195], atol=1e-12)
    np.testing.assert_allclose(poses[6, :3, 2], [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(poses[1, :3, 3], [0.150, 0.0, 0.475], atol=1e-12)  # axis 2
    np.testing.assert_allclose(poses[2, :3, 3], [0.150, 0.0, 1.075], atol=1e-12)  # axis 3
    np.testing.assert_allclose(poses[3, :3, 3], [0.870, 0.0, 1.195], atol=1e-12)  # wrist centre


def test_the_robot_is_drawn_from_its_link_solids(plan, scene):
    # every robot mesh is the surface of its body's capsules (compiler.robot.links), in the
    # body's frame: each vertex on one capsule's surface, and every capsule drawn to its full size
    from compiler.robot.links import robot_solids, segment_distance

    solids = robot_solids(plan.robot)
    drawn = {it.kind: it for it in scene.items if it.group == "robot"}
    assert set(drawn) == {preview.scene.BODY_NAMES[s.link] for s in solids}
    for name, item in drawn.items():
        own = [s for s in solids if preview.scene.BODY_NAMES[s.link] == name]
        gap = np.array([np.abs(segment_distance(item.vertices, s.p0, s.p1) - s.radius) for s in own])
        assert gap.min(axis=0).max() < 1e-12  # on some capsule's surface
        for s in own:
            on = gap[own.index(s)] < 1e-12
            reach = (item.vertices[on] - s.p0) @ ((s.p1 - s.p0) / max(s.length, 1e-12))
            assert reach.min() == pytest.approx(-s.radius) and reach.max() == pytest.approx(s.length + s.radius)
        assert item.colour in (preview.ROBOT_COLOUR, preview.scene.JOINT_COLOUR)
        assert item.path.endswith(f"{name}/body")


def test_capsule_mesh_is_closed_and_faces_outward():
    v, f = preview.capsule_mesh([0.1, 0.2, 0.3], [0.4, -0.1, 0.5], 0.05, sides=12, rings=4)
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert (counts == 2).all()  # closed: every edge between two triangles
    tri = v[f]
    centroid = tri.mean(axis=1)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    middle = np.array([0.25, 0.05, 0.4])
    assert (np.einsum("ij,ij->i", normal, centroid - middle) > 0).all()  # three.js draws the front faces only
    volume = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
    exact = np.pi * 0.05**2 * np.linalg.norm([0.3, -0.3, 0.2]) + 4 / 3 * np.pi * 0.05**3
    assert 0.9 * exact < volume < exact  # an inscribed polyhedron


def test_animation_frames_are_real_time_at_30_fps_and_follow_the_trajectory(plan, scene):
    traj = plan.trajectory
    np.testing.assert_allclose(np.diff(scene.frame_t)[:-1], 1.0 / preview.FPS, atol=1e-12)
    assert scene.frame_t[-1] == pytest.approx(traj.t[-1])
    # frame 3 is at 0.1 s, which is trajectory sample 25 (4 ms step)
    np.testing.assert_allclose(scene.frame_q[3], traj.q[25], atol=1e-12)
    np.testing.assert_allclose(scene.moving_poses[3], plan.robot.link_frames(traj.q[25])[1:], atol=1e-12)
    # the bodies nest like the chain: robot/link1/link2/.../link6/tool0
    assert scene.moving[0] == "robot/link1"
    for parent, child, name in zip(scene.moving, scene.moving[1:], preview.LINK_NAMES[1:]):
        assert child == f"{parent}/{name}"


def test_torch_reaches_the_tcp(plan, scene):
    torch = [it for it in scene.items if it.group == "torch"]
    tip = plan.cell.tool.tcp[:3, 3]
    nearest = min(np.linalg.norm(it.vertices - tip, axis=1).min() for it in torch)
    assert nearest < 1e-9  # the nozzle's tip is the TCP (in the tool0 frame the torch hangs from)
    assert all(it.path.startswith(scene.moving[-1] + "/torch") for it in torch)  # carried by tool0


def _view_ratios(points, eye, target):
    """(nearest depth, largest |up| / depth, largest |right| / depth) of points seen from eye towards target."""
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rel = points - eye
    depth = rel @ forward
    return depth.min(), np.max(np.abs(rel @ up) / depth), np.max(np.abs(rel @ right) / depth)


def test_default_camera_frames_the_part_and_the_cell_camera_sees_part_and_arm(plan, scene, static_page):
    faces = scene.item("workpiece/faces").vertices
    edges = scene.item("workpiece/edges").vertices
    seams = [it.vertices for it in scene.items if it.group == "seam" and it.kind != "transit"]
    part = np.concatenate([faces, edges, *seams])  # the part: its faces and edges, every seam but joint moves
    centre = 0.5 * (part.min(axis=0) + part.max(axis=0))
    half_v = np.tan(np.radians(37.5))  # meshcat's 75 deg vertical field of view
    # the default view: aimed at the part's centre, the part inside it and filling a good share of it
    np.testing.assert_allclose(scene.camera_target, centre, atol=1e-12)
    near, up, right = _view_ratios(part, scene.camera_position, scene.camera_target)
    assert near > 0 and up <= half_v and right <= half_v * 16 / 9
    assert max(up / half_v, right / (half_v * 16 / 9)) > 0.5  # not a far-away speck
    # the cell's view: above the part's centre, every part point and every robot joint inside it
    cell_target, cell_eye = scene.cell_camera_target, scene.cell_camera_position
    np.testing.assert_allclose(cell_target[:2], centre[:2], atol=1e-12)
    assert centre[2] <= cell_target[2] < scene.moving_poses[:, :, 2, 3].max()
    arm = scene.moving_poses[:, :, :3, 3].reshape(-1, 3)
    near, up, right = _view_ratios(np.concatenate([part, arm]), cell_eye, cell_target)
    assert near > 0 and up <= half_v and right <= half_v * 16 / 9
    # the page aims meshcat's orbit controls at the part (three.js world: x, z, -y) and offers both views
    page = static_page.read_text(encoding="utf-8")
    x, y, z = scene.camera_target
    assert f"viewer.controls.target.set({x:.6f}, {z:.6f}, {-y:.6f})" in page
    assert 'id="cad2robot-view-part"' in page and 'id="cad2robot-view-cell"' in page
    ex, ey, ez = cell_eye
    assert f'"cell": {{"eye": [{ex:.6f}, {ez:.6f}, {-ey:.6f}]' in page


def test_quaternions_match_meshcat_transformations():
    from cad2robot.core.spatial import quaternion_xyzw
    from cad2robot.preview import server

    server._meshcat()  # imports meshcat without its pyzmq deprecation warning
    from meshcat import transformations as tf

    rng = np.random.default_rng(7)
    mats = np.array([tf.random_rotation_matrix(rng.random(3))[:3, :3] for _ in range(200)])
    mats = np.concatenate([mats, [np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1]), np.eye(3)]])
    ours = quaternion_xyzw(mats)  # what populate() sends as three.js quaternions
    for m, q in zip(mats, ours):
        w, x, y, z = tf.quaternion_from_matrix(np.block([[m, np.zeros((3, 1))], [np.zeros((1, 3)), 1]]))
        ref = np.array([x, y, z, w])
        assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) < 1e-9


def test_the_scene_is_built_without_meshcat_tornado_or_zmq(tmp_path):
    # building a Scene is plain data: only the server imports the viewer's stack
    code = (
        "import sys\n"
        "from cad2robot.preview import build_scene, scene\n"
        "from cad2robot.preview.scene import Scene\n"
        "loaded = [m for m in ('meshcat', 'tornado', 'zmq', 'umsgpack') if m in sys.modules]\n"
        "assert not loaded, loaded\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=REPO, env={**os.environ, "PYTHONPATH": str(REPO)})


def test_tube_vertices_are_one_radius_from_each_piece():
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 1, 1]], dtype=float)  # last piece empty
    v, f = preview.tube_mesh(pts, 0.01, sides=6)
    assert len(v) == 3 * 12 and len(f) == 3 * 12
    for k in range(3):
        a, b = pts[k], pts[k + 1]
        d = (b - a) / np.linalg.norm(b - a)
        rel = v[12 * k : 12 * (k + 1)] - a
        radial = rel - (rel @ d)[:, None] * d
        np.testing.assert_allclose(np.linalg.norm(radial, axis=1), 0.01, atol=1e-12)
    assert f.max() < len(v)


# ---------------------------------------------------------------------------- margins


def test_margin_markers_where_a_margin_is_within_150_percent_of_its_threshold():
    bent = handmade_plan(q5_dip_deg=12.0)  # the wrist threshold of the default cell is 10 deg
    assert bent.cell.settings.threshold("wrist") == pytest.approx(np.radians(10.0))
    sc = preview.build_scene(bent)
    wrist = [a for a in sc.alerts if a.check == "wrist"]
    assert len(wrist) == 1
    assert wrist[0].value == pytest.approx(12.0, abs=0.05)
    assert wrist[0].threshold == pytest.approx(10.0)
    # the marker sits at the TCP of the worst sample
    k = int(np.argmin(np.abs(bent.trajectory.t - wrist[0].t_s)))
    np.testing.assert_allclose(wrist[0].position, preview.tcp_positions(bent, bent.trajectory.q[k])[0], atol=1e-12)
    # one 8-corner box per alert: yellow where near the threshold, red where beyond it
    near = [a for a in sc.alerts if not a.failed]
    boxes = sc.item("margins").vertices.reshape(-1, 8, 3).mean(axis=1)
    assert len(boxes) == len(near) and wrist[0] in near
    beyond = [a for a in sc.alerts if a.failed]
    if beyond:
        assert len(sc.item("failures").vertices.reshape(-1, 8, 3)) == len(beyond)
        assert all((a.value < a.threshold) for a in beyond)
    assert np.linalg.norm(boxes - wrist[0].position, axis=1).min() < 1e-12
    assert any("near limit: wrist" in title for title, _, _ in sc.legend)
    # the straight plan keeps axis 5 far from 0: no wrist marker
    assert not [a for a in preview.build_scene(handmade_plan()).alerts if a.check == "wrist"]
    # a joint move may pass the wrist singularity unharmed: no marker there (the planner agrees)
    through = handmade_plan(q5_dip_deg=0.5, dip_role=Role.TRANSIT)
    assert np.abs(np.degrees(through.trajectory.q[:, 4])).min() < 0.6
    assert not [a for a in preview.build_scene(through).alerts if a.check == "wrist"]


# ---------------------------------------------------------------------------- static page


def _commands(page: str) -> list[dict]:
    import umsgpack

    blobs = re.findall(r'data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"', page)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


@pytest.fixture(scope="module")
def static_page(plan, tmp_path_factory):
    path = tmp_path_factory.mktemp("page") / "book.html"
    preview.write_html(plan, path)
    return path


def test_static_page_is_standalone_and_carries_the_animation(plan, scene, static_page):
    page = static_page.read_text(encoding="utf-8")
    assert "<title>cad2robot preview: book_linear_weld</title>" in page
    assert 'id="cad2robot-legend"' in page
    # nothing to fetch: no external scripts, styles or images
    assert not re.search(r'<(script|link|img)[^>]+(src|href)=', page)
    commands = _commands(page)
    objects = {c["path"] for c in commands if c["type"] == "set_object"}
    for item in scene.items:
        assert f"/meshcat/cad2robot/{item.path}" in objects
    (anim,) = [c for c in commands if c["type"] == "set_animation"]
    assert anim["options"]["play"] is True
    clips = {a["path"]: a["clip"] for a in anim["animations"]}
    assert all(c["fps"] == preview.FPS for c in clips.values())
    # rebuild the robot as the page shows it at key frame k: each body's transform relative to
    # the one before (set_transform), with the animated tracks' key k replacing position/rotation
    from meshcat import transformations as tf

    paths = [f"/meshcat/cad2robot/{p}" for p in scene.moving]
    static = {c["path"]: np.array(c["matrix"]).reshape(4, 4).T for c in commands if c["type"] == "set_transform"}
    k = 3  # 0.1 s: trajectory sample 25 (4 ms step)
    world = np.eye(4)
    for j, path in enumerate(paths):
        local = static[path].copy()
        for track in clips.get(path, {}).get("tracks", []):
            key = track["keys"][k]
            assert key["time"] == k
            if track["name"] == ".position":
                local[:3, 3] = key["value"]
            elif track["name"] == ".quaternion":
                x, y, z, w = key["value"]
                local[:3, :3] = tf.quaternion_matrix([w, x, y, z])[:3, :3]
        world = world @ local
        np.testing.assert_allclose(world, plan.robot.link_frames(plan.trajectory.q[25])[j + 1], atol=2e-6)
    np.testing.assert_allclose(world, plan.robot.fk(plan.trajectory.q[25]), atol=2e-6)
    # a joint turns its body only: the relative positions are constant, the rotations are the key frames
    assert all(t["name"] == ".quaternion" for c in clips.values() for t in c["tracks"])
    assert len(clips["/meshcat/cad2robot/robot/link1"]["tracks"][0]["keys"]) == len(scene.frame_t)


def test_write_html_refuses_an_unwritable_path(plan, tmp_path):
    (tmp_path / "a_file").write_text("not a folder")
    with pytest.raises(preview.PreviewError, match="cannot write the preview page"):
        preview.write_html(plan, tmp_path / "a_file" / "page.html")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


def test_write_html_makes_the_folder_and_uses_the_umask_mode(plan, tmp_path):
    import stat

    from cad2robot.core.files import file_mode

    page = tmp_path / "new" / "dir" / "page.html"
    preview.write_html(plan, page)
    assert "<!DOCTYPE html>" in page.read_text(encoding="utf-8")
    assert stat.S_IMODE(page.stat().st_mode) == file_mode()


# ---------------------------------------------------------------------------- live server


def _other_address() -> str | None:
    """An address of this machine that is not loopback (the one a route to the outside would use)."""
    candidates = []
    try:
        out = subprocess.run(["hostname", "-I"], capture_output=True, text=True, timeout=5).stdout
        candidates += out.split()
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.connect(("192.0.2.1", 9))  # no packet is sent for a UDP connect
            candidates.append(s.getsockname()[0])
    except OSError:
        pass
    for address in candidates:
        if ":" not in address and not address.startswith("127."):
            return address
    return None


def _refused(address: str, port: int) -> bool:
    try:
        with socket.create_connection((address, port), timeout=2):
            return False
    except OSError:
        return True


def test_server_answers_on_loopback_only(plan, scene):
    other = _other_address()
    with preview.PreviewServer(port=0) as server:
        web_port = server.web_port
        server.show(scene)
        assert server.url == f"http://127.0.0.1:{server.web_port}/static/"
        with urllib.request.urlopen(server.url, timeout=5) as response:
            page = response.read().decode("utf-8")
        assert 'id="cad2robot-legend"' in page and "main.min.js" in page
        with urllib.request.urlopen(server.url + "main.min.js", timeout=5) as response:
            assert response.status == 200
        with socket.create_connection(("127.0.0.1", server.zmq_port), timeout=2):
            pass
        if other is not None:
            assert _refused(other, server.web_port), f"the web port answers on {other}"
            assert _refused(other, server.zmq_port), f"the zmq port answers on {other}"
    assert _refused("127.0.0.1", web_port)  # closed with the server
    if other is None:
        pytest.skip("this machine has no address besides loopback to try the server on")


def test_serve_prints_the_url_and_stops(plan, capsys):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    stop = threading.Event()
    thread = threading.Thread(target=preview.serve, args=(plan, port), kwargs={"open_browser": False, "stop": stop})
    thread.start()
    out = ""
    try:
        url = f"http://127.0.0.1:{port}/static/"
        deadline = time.monotonic() + 20
        # the URL is printed once the scene is shown (the port answers a little earlier, with no title yet)
        while url not in out:
            assert time.monotonic() < deadline, f"the preview server did not print its URL: {out!r}"
            time.sleep(0.1)
            out += capsys.readouterr().out
        with urllib.request.urlopen(url, timeout=10) as response:
            assert "cad2robot preview: book_linear_weld" in response.read().decode("utf-8")
    finally:
        stop.set()
        thread.join(20)
    assert not thread.is_alive()
    assert _refused("127.0.0.1", port)


def test_a_taken_port_is_a_preview_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        with pytest.raises(preview.PreviewError, match="cannot start the preview server"):
            preview.PreviewServer(port=s.getsockname()[1])


# ---------------------------------------------------------------------------- command line


def test_cli_writes_the_page_of_the_book_sample(tmp_path, capsys):
    from cad2robot.cli import main

    out = tmp_path / "book.html"
    assert main(["preview", str(BOOK), "--robot", "irb1400", "--html", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    assert 'id="cad2robot-legend"' in out.read_text(encoding="utf-8")


def test_cli_errors_are_one_line_with_exit_2(tmp_path, capsys):
    from cad2robot.cli import main

    assert main(["preview", str(BOOK), "--robot", "irb1400", "--port", "70000"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--port 70000 is not a TCP port" in err


def test_cli_serves_until_ctrl_c(tmp_path):
    import signal
    import sys

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen(
        [sys.executable, "-m", "cad2robot.cli", "preview", str(BOOK), "--robot", "irb1400", "--port", str(port),
         "--no-browser"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO,
        # a runner started in the background hands SIGINT down ignored; Ctrl-C must reach the child
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        line = proc.stdout.readline()
        assert f"http://127.0.0.1:{port}/static/" in line, line + proc.stderr.read()
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/static/", timeout=5) as response:
            assert response.status == 200
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    assert out.strip() == "preview stopped", out
    assert err == "", err


# ---------------------------------------------------------------------------- headless Chromium


class Chromium:
    """Headless Chromium driven over the DevTools protocol on a pipe (fds 3 and 4): stdlib only.

    One browser serves many pages: `open` closes the page before it and opens a new one (a new
    target, its own session); `errors` and `requested_urls` are those of the open page only.
    """

    FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--enable-unsafe-swiftshader", "--window-size=1280,800", "--remote-debugging-pipe")

    def __init__(self, exe: str = CHROMIUM):
        self.profile = tempfile.mkdtemp(prefix="cad2robot-chromium-")
        to_child, self._write = os.pipe()
        self._read_fd, from_child = os.pipe()
        # keep the child's ends clear of 3 and 4 so the dup2 below cannot clobber them
        high_r = fcntl.fcntl(to_child, fcntl.F_DUPFD_CLOEXEC, 10)
        high_w = fcntl.fcntl(from_child, fcntl.F_DUPFD_CLOEXEC, 10)
        os.close(to_child)
        os.close(from_child)

        def child():
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        self.proc = subprocess.Popen(
            [exe, *self.FLAGS, f"--user-data-dir={self.profile}"],
            preexec_fn=child, close_fds=False, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )
        os.close(high_r)
        os.close(high_w)
        self._buffer = b""
        self._id = 0
        self.events: list[dict] = []
        self.session = None
        self.target = None

    def _pump(self, timeout: float) -> None:
        ready, _, _ = select.select([self._read_fd], [], [], max(0.0, timeout))
        if ready:
            chunk = os.read(self._read_fd, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed its DevTools pipe")
            self._buffer += chunk

    def _messages(self):
        while b"\0" in self._buffer:
            raw, self._buffer = self._buffer.split(b"\0", 1)
            yield json.loads(raw)

    def send(self, method: str, params: dict | None = None, *, page: bool = True, timeout: float = 30.0):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params or {}}
        if page and self.session:
            message["sessionId"] = self.session
        os.write(self._write, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            for m in self._messages():
                if m.get("id") == self._id:
                    if "error" in m:
                        raise RuntimeError(f"{method}: {m['error']}")
                    return m.get("result", {})
                self.events.append(m)
            if time.monotonic() > deadline:
                raise TimeoutError(method)
            self._pump(deadline - time.monotonic())

    def wait(self, seconds: float) -> None:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self._pump(deadline - time.monotonic())
            self.events.extend(self._messages())

    def open(self, url: str, timeout: float = 30.0) -> float:
        """Open url in a new page (closing the one before); returns the seconds until its load event."""
        self.close_page()
        self.target = self.send("Target.createTarget", {"url": "about:blank"}, page=False)["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": self.target, "flatten": True},
                                 page=False)["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.send(f"{domain}.enable")
        start = time.monotonic()
        self.send("Page.navigate", {"url": url})
        while not any(e.get("method") == "Page.loadEventFired" for e in self.page_events()):
            assert time.monotonic() - start < timeout, "the page did not load"
            self.wait(0.05)
        return time.monotonic() - start

    def close_page(self) -> None:
        """Close the open page, if any, and forget its events."""
        if self.target is not None:
            self.send("Target.closeTarget", {"targetId": self.target}, page=False)
        self.target = self.session = None
        self.events.clear()

    def page_events(self) -> list[dict]:
        return [e for e in self.events if e.get("sessionId") == self.session]

    def screenshot(self) -> bytes:
        return base64.b64decode(self.send("Page.captureScreenshot", {"format": "png"})["data"])

    def errors(self) -> list[str]:
        out = []
        for e in self.page_events():
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                out.append(json.dumps(params["exceptionDetails"])[:300])
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                out.append(json.dumps(params.get("args"))[:300])
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                out.append(params["entry"].get("text", "")[:300])
        return out

    def requested_urls(self) -> list[str]:
        return [e["params"]["request"]["url"] for e in self.page_events()
                if e.get("method") == "Network.requestWillBeSent"]

    def close(self) -> None:
        try:
            self.send("Browser.close", page=False, timeout=5)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._write)
        os.close(self._read_fd)
        shutil.rmtree(self.profile, ignore_errors=True)


@pytest.fixture(scope="session")
def chromium_exe():
    """Debian's chromium (.ci/run installs it before the tests when it can); the tests never install it."""
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM}: `apt-get install chromium` (as .ci/run does when run as root)")
    return CHROMIUM


@pytest.fixture(scope="session")
def shared_chromium(chromium_exe):
    """One headless Chromium for every browser test of this process (a start costs about a second)."""
    browser = Chromium(chromium_exe)
    yield browser
    browser.close()


@pytest.fixture
def browser(shared_chromium):
    """The shared Chromium; the test's page is closed after it."""
    yield shared_chromium
    shared_chromium.close_page()


SCENE_JS = """(function () {
  if (typeof viewer === "undefined" || !viewer.animator) return null;
  var n = 0;
  viewer.scene.traverse(function (o) {
    if (o.geometry && o.geometry.attributes && o.geometry.attributes.position) n += o.geometry.attributes.position.count;
  });
  return {vertices: n, clips: viewer.animator.actions.length};
})()"""


def settle(browser, *, animated: bool = True, timeout: float = 20.0) -> dict:
    """Wait until the page's scene is in: the robot's animation set (the last thing a page is sent)
    when `animated`, and the scene's vertex count the same in two looks 0.2 s apart."""
    deadline = time.monotonic() + timeout
    last = None
    while True:
        now = _evaluate(browser, SCENE_JS)
        if now is not None and now == last and (now["clips"] > 0 or not animated):
            return now
        assert time.monotonic() < deadline, f"the scene did not come in {timeout} s: {now}"
        last = now
        browser.wait(0.2)


def _image(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def _book_page(tmp_path) -> tuple[Path, str]:
    """The static page of the book's sample, planned by the real chain."""
    path = tmp_path / "book.html"
    preview.write_html(real_plan(), path)
    return path, "planner"


def _watch(browser, url):
    """Open url, let the scene come in, and take two screenshots a second apart; also the console
    errors and every URL the page asked for."""
    browser.open(url)
    settle(browser)  # the scene is decoded (from data: URLs or the websocket) after the load event
    first = _image(browser.screenshot())
    browser.wait(1.0)
    second = _image(browser.screenshot())
    return first, second, browser.errors(), browser.requested_urls()


def test_static_page_of_the_book_sample_renders_and_moves_in_headless_chromium(browser, tmp_path):
    page, origin = _book_page(tmp_path)
    first, second, errors, urls = _watch(browser, page.as_uri())
    assert not errors, f"console errors ({origin}): {errors}"
    # offline: the page asks for nothing but itself and inline data
    assert all(u.startswith(("file:", "data:")) for u in urls), [u[:80] for u in urls]
    # not blank: the robot's orange and the weld's red are on the canvas, besides the background
    orange = np.array([(preview.ROBOT_COLOUR >> s) & 255 for s in (16, 8, 0)])
    near_orange = (np.abs(first - orange).sum(axis=2) < 120).sum()
    assert near_orange > 2000, f"the robot is not on the canvas ({near_orange} orange pixels)"
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 200
    # the robot moves: the two screenshots a second apart differ in many pixels
    changed = (np.abs(first - second).sum(axis=2) > 30).sum()
    assert changed > 500, f"only {changed} pixels changed in a second: the animation does not play"


def test_live_page_gets_the_scene_over_the_websocket_and_moves(browser, plan, scene):
    with preview.PreviewServer(port=0) as server:
        server.show(scene)
        url = server.url
        first, second, errors, urls = _watch(browser, url)
    assert not errors, errors
    origin = url.split("/static/")[0] + "/"  # the page, its script, its (empty) icon: nothing elsewhere
    assert all(u.startswith((origin, "data:")) for u in urls), urls
    orange = np.array([(preview.ROBOT_COLOUR >> s) & 255 for s in (16, 8, 0)])
    assert (np.abs(first - orange).sum(axis=2) < 120).sum() > 2000
    assert (np.abs(first - second).sum(axis=2) > 30).sum() > 500


# ---------------------------------------------------------------------------- failing plans, joint chart, camera


def failing_plan(margin_deg: float = 60.0):
    """The book's sample planned with a joint-limit margin no pose of it keeps: (partial plan, error)."""
    import cad2robot
    from compiler.errors import PlanningError

    program = cad2robot.load(BOOK)
    cell = cad2robot.load_cell("irb1400", thresholds={"joint_limit_margin_deg": margin_deg})
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cell)
    assert info.value.partial is not None
    return info.value.partial, info.value


@pytest.fixture(scope="module")
def failing():
    return failing_plan()


def test_a_failing_plan_is_shown_with_the_robot_and_a_marker_at_each_failure(failing):
    planned, error = failing
    sc = preview.build_scene(planned)
    assert sc.failed and "plan failed" in sc.failure_banner and f"{len(error.failures)} check(s)" in sc.failure_banner
    assert {it.kind for it in sc.items if it.group == "seam"} >= {"weld", "approach", "escape"}
    marks = sc.failure_marks
    assert [m.text for m in marks] == [f.message for f in error.failures]
    wobj = planned.cell.wobj
    boxes = sc.item("plan_failures/markers").vertices.reshape(-1, 8, 3).mean(axis=1)
    for m, f in zip(marks, error.failures):
        # the marker at the failure's TCP (work object -> base frame), the legend row with its text
        np.testing.assert_allclose(m.position, wobj[:3, :3] @ np.array(f.tcp_m) + wobj[:3, 3], atol=1e-12)
        assert np.linalg.norm(boxes - m.position, axis=1).min() < 1e-12
        assert (f"FAIL {m.number} {f.check}", preview.scene.COLLISION_COLOUR, f.message) in sc.legend
        if f.axis is not None:
            assert f.axis.text() in m.short
    # the robot posed at a failure: its torch tip (the TCP) at the marker, its links where FK puts them
    posed = [m for m in marks if m.q is not None][: preview.scene.MAX_FAILURE_POSES]
    assert posed
    for m in posed:
        pose = sc.item(f"plan_failures/pose{m.number}").vertices
        assert np.linalg.norm(pose - m.position, axis=1).min() < 1e-9
        wrist = planned.robot.link_frames(m.q)[4, :3, 3]
        assert np.linalg.norm(pose - wrist, axis=1).min() < 0.2  # the wrist's solid around the wrist centre
    html = preview.legend_html(sc)
    assert 'id="cad2robot-plan-failed"' in html and "plan failed" in html


def test_many_failures_are_all_marked_and_the_first_twenty_listed(failing):
    planned, error = failing
    # the failing plan's report with its failures repeated: 25 x as many, each one still a real failure record
    many = tuple(f for _ in range(25) for f in planned.report.failures)
    crowded = dataclasses.replace(planned, report=dataclasses.replace(planned.report, failures=many))
    sc = preview.build_scene(crowded)
    listed = [title for title, _, _ in sc.legend if title.startswith("FAIL ")]
    assert len(listed) == preview.scene.MAX_FAILURES_LISTED
    assert any(title == f"and {len(many) - 20} more failures" for title, _, _ in sc.legend)
    placed = [f for f in many if f.tcp_m is not None]
    assert len(sc.item("plan_failures/markers").vertices) == 8 * len(placed)  # every one has its box
    assert preview.server.failure_labels_script(sc).count('"n": ') == 20


def _chart_values(svg: str, axis: int, quantity: str):
    """The series of one panel read back through its limit lines: (x px, value) pairs."""
    panel = re.search(rf'<g class="panel" data-axis="{axis}" data-quantity="{quantity}">(.*?)</g>', svg).group(1)
    limits = [(float(v), float(y)) for v, y in
              re.findall(r'class="limit"[^>]*data-value="([-0-9.]+)"[^>]*y1="([-0-9.]+)"', panel)]
    (v0, y0), (v1, y1) = limits
    points = re.search(r'<polyline class="series"[^>]*points="([^"]*)"', panel).group(1)
    xy = np.array([[float(c) for c in pt.split(",")] for pt in points.split()])
    return xy[:, 0], v0 + (xy[:, 1] - y0) * (v1 - v0) / (y1 - y0), [v for v, _ in limits]


def test_joint_chart_has_one_series_per_axis_with_its_limits_and_marks_the_failures(failing):
    from cad2robot.preview.chart import chart_svg

    planned, error = failing
    sc = preview.build_scene(planned)
    svg = chart_svg(sc.chart)
    for quantity in ("angle", "speed"):
        assert len(re.findall(rf'<polyline class="series" data-axis="\d" data-quantity="{quantity}"', svg)) == 6
    limits = np.degrees(planned.robot.joint_limits)
    speeds = np.degrees(planned.robot.velocity_limits)
    traj = planned.trajectory
    for axis in range(1, 7):
        x, angle, angle_limits = _chart_values(svg, axis, "angle")
        assert angle_limits == pytest.approx(list(limits[axis - 1]), abs=1e-3)
        # the series is the trajectory's angle (to the drawing's pixel rounding: 0.1 px of a 46 px panel)
        t = sc.chart.t
        expected = np.degrees(np.interp(t, traj.t, traj.q[:, axis - 1]))
        span = (limits[axis - 1, 1] - limits[axis - 1, 0]) * 1.1
        assert np.abs(angle - expected).max() <= span * 0.1 / 46 * 1.5 + 1e-6
        _, speed, speed_limits = _chart_values(svg, axis, "speed")
        assert speed_limits == pytest.approx([-speeds[axis - 1], speeds[axis - 1]], abs=1e-3)
        assert np.abs(speed).max() == pytest.approx(np.degrees(np.abs(traj.qd[:, axis - 1]).max()), rel=0.05, abs=1.0)
    # a red line at every failure that was timed, in every panel
    timed = [m for m in sc.failure_marks if m.t_s is not None]
    assert timed
    for m in timed:
        assert len(re.findall(rf'class="failure-mark" data-failure="{m.number}" data-t="{m.t_s:.4f}"', svg)) == 12


PROJECT_JS = """(function (paths) {
  var T = MeshCat.THREE, cam = viewer.camera, pane = document.getElementById("meshcat-pane");
  cam.updateMatrixWorld(); viewer.scene.updateMatrixWorld(true);
  var xs = [], ys = [], behind = 0;
  paths.forEach(function (p) {
    var node = viewer.scene_tree.find(["meshcat", "cad2robot"].concat(p.split("/")));
    node.object.traverse(function (o) {
      if (!o.geometry || !o.geometry.attributes || !o.geometry.attributes.position) return;
      var pos = o.geometry.attributes.position;
      for (var i = 0; i < pos.count; i++) {
        var v = new T.Vector3().fromBufferAttribute(pos, i).applyMatrix4(o.matrixWorld).project(cam);
        if (v.z >= 1) { behind++; continue; }
        xs.push((v.x + 1) / 2 * pane.clientWidth); ys.push((1 - v.y) / 2 * pane.clientHeight);
      }
    });
  });
  return {w: pane.clientWidth, h: pane.clientHeight, behind: behind, n: xs.length,
          x0: Math.min.apply(null, xs), x1: Math.max.apply(null, xs),
          y0: Math.min.apply(null, ys), y1: Math.max.apply(null, ys)};
})(%s)"""

BASE_JS = """(function () {
  var v = new MeshCat.THREE.Vector3(0, 0, 0).project(viewer.camera);
  return {x: v.x, y: v.y, z: v.z};
})()"""


def _evaluate(browser, expression):
    result = browser.send("Runtime.evaluate", {"expression": expression, "returnByValue": True})
    assert "exceptionDetails" not in result, result
    return result["result"]["value"]


def test_the_page_frames_the_part_and_a_button_frames_the_cell_in_headless_chromium(browser, tmp_path):
    planned = real_plan()
    page = tmp_path / "book.html"
    preview.write_html(planned, page)
    sc = preview.build_scene(planned)
    part = [it.path for it in sc.items if it.group == "workpiece" or (it.group == "seam" and it.kind != "transit")]
    browser.open(page.as_uri())
    settle(browser)
    box = _evaluate(browser, PROJECT_JS % json.dumps(part))
    base_before = _evaluate(browser, BASE_JS)
    _evaluate(browser, 'document.getElementById("cad2robot-view-cell").click(); 1')
    browser.wait(0.5)
    base_after = _evaluate(browser, BASE_JS)
    cell_box = _evaluate(browser, PROJECT_JS % json.dumps(part))
    errors = browser.errors()
    assert not errors, errors
    assert box["n"] > 100 and box["behind"] == 0
    # the part is in the canvas and spans a good share of it (at least 25 % of its smaller side)
    assert 0 <= box["x0"] and box["x1"] <= box["w"] and 0 <= box["y0"] and box["y1"] <= box["h"]
    share = max(box["x1"] - box["x0"], box["y1"] - box["y0"]) / min(box["w"], box["h"])
    assert share >= 0.25, box
    # "frame the cell": the robot's base comes into view, and the part (smaller now) stays in it
    assert abs(base_after["x"]) <= 1 and abs(base_after["y"]) <= 1 and base_after["z"] < 1, base_after
    assert base_after != base_before
    assert 0 <= cell_box["x0"] and cell_box["x1"] <= cell_box["w"] and 0 <= cell_box["y0"] and cell_box["y1"] <= cell_box["h"]
    assert max(cell_box["x1"] - cell_box["x0"], cell_box["y1"] - cell_box["y0"]) < share * min(box["w"], box["h"])


def test_the_page_of_a_failing_plan_shows_the_failures_in_headless_chromium(browser, failing, tmp_path):
    planned, error = failing
    page = tmp_path / "failing.html"
    preview.write_html(planned, page)
    browser.open(page.as_uri())
    settle(browser, animated=planned.trajectory is not None)
    shot = _image(browser.screenshot())
    legend = _evaluate(browser, 'document.getElementById("cad2robot-legend").innerText')
    labels = _evaluate(browser, """Array.from(document.querySelectorAll(".cad2robot-failure-label"))
        .map(function (d) { var r = d.getBoundingClientRect();
            return {text: d.textContent, shown: d.style.display !== "none", x: r.left, y: r.top}; })""")
    chart = _evaluate(browser, """(function () {
        var svg = document.getElementById("cad2robot-joint-chart-svg"), r = svg.getBoundingClientRect();
        return {w: r.width, h: r.height, series: svg.querySelectorAll("polyline.series").length,
                limits: svg.querySelectorAll("line.limit").length,
                marks: svg.querySelectorAll("line.failure-mark").length}; })()""")
    errors, urls = browser.errors(), browser.requested_urls()
    assert not errors, errors
    assert all(u.startswith(("file:", "data:")) for u in urls), [u[:80] for u in urls]  # offline
    assert "plan failed" in legend and f"{len(error.failures)} check(s) failed" in legend
    first = error.failures[0]
    assert f"FAIL 1 {first.check}" in legend and first.axis.text() in legend
    # a label on each marker, with the failure's text, on the canvas
    placed = [f for f in error.failures if f.tcp_m is not None]
    assert len(labels) == len(placed)
    assert any(lab["shown"] and 0 <= lab["x"] <= shot.shape[1] and 0 <= lab["y"] <= shot.shape[0] for lab in labels)
    assert all(f.axis.text() in lab["text"] for f, lab in zip(placed, labels) if f.axis is not None)
    # red on the canvas: the markers and the robot posed at the failures
    red = np.array([(preview.scene.COLLISION_COLOUR >> s) & 255 for s in (16, 8, 0)])
    assert (np.abs(shot - red).sum(axis=2) < 90).sum() > 300
    # the joint chart is drawn in the page (open for a failing plan): 12 series, 24 limit lines
    assert chart["w"] > 200 and chart["h"] > 200
    assert chart["series"] == 12 and chart["limits"] == 24 and chart["marks"] >= 12


def test_the_live_page_of_a_failing_plan_carries_the_failures(failing):
    planned, error = failing
    sc = preview.build_scene(planned)
    with preview.PreviewServer(port=0) as server:
        server.show(sc)
        with urllib.request.urlopen(server.url, timeout=10) as response:
            page = response.read().decode("utf-8")
    assert 'id="cad2robot-plan-failed"' in page and 'id="cad2robot-joint-chart-svg"' in page
    assert json.dumps(sc.failure_marks[0].short) in page  # the marker labels' text


def test_cli_shows_a_failing_plan_and_exits_3(tmp_path, capsys):
    from cad2robot.cli import main

    cell = tmp_path / "tight.toml"
    text = (REPO / "compiler/data/cells/irb1400.toml").read_text()
    cell.write_text(text.replace("joint_limit_margin_deg = 2.0", "joint_limit_margin_deg = 60.0"))
    out = tmp_path / "failing.html"
    assert main(["preview", str(BOOK), "--cell", str(cell), "--html", str(out)]) == 3
    captured = capsys.readouterr()
    assert f"wrote {out}" in captured.out and "FAIL joint_limit" in captured.out
    assert "check(s) failed" in captured.err and captured.err.count("\n") == 1
    assert 'id="cad2robot-plan-failed"' in out.read_text(encoding="utf-8")


def make_screenshot(out: Path = REPO / "docs" / "preview.png", wait_s: float = 3.0) -> Path:
    """Write docs/preview.png from the real page of the book's sample (`python tests/test_preview.py`)."""
    with tempfile.TemporaryDirectory() as tmp:
        page, origin = _book_page(Path(tmp))
        browser = Chromium()
        try:
            browser.open(page.as_uri())
            browser.wait(wait_s)
            out.write_bytes(browser.screenshot())
        finally:
            browser.close()
    print(f"wrote {out} from the {origin}")
    return out


if __name__ == "__main__":
    import sys

    make_screenshot(Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "docs" / "preview.png")
