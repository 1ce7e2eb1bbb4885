"""Planner-made joint moves judged leg by leg: every joint move the program commands (home, via targets,
path starts) keeps the clearance thresholds along the joint-space line the controller follows, and a
detour over the part comes down the torch axis onto the path it leads to (docs/planner.md section 4).

The oracle is the test's own: pinocchio's joint placements put the link capsules of robots.toml and the
cell's torch chain in place at dense samples along each leg (no capsule end point moves more than
DENSE_STEP_M between two), and plain numpy distances (test_collision.py's closed forms: segment to
triangle, golden-section search of a box's signed distance) measure them against the drawing's faces
and the cell's fixtures. Nothing of compiler.collision.bodies, compiler.collision or compiler.motion.transits is used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import cad2robot
from compiler.robot import pinmodel
from compiler.program import MotionKind, Role
from compiler.robot.links import robot_solids
from support import REPO
from support.planned import ROBOTS, SAMPLE_NAMES, planned_sample
from test_collision import box_signed_distance, cylinder_signed_distance, oracle_solid, segment_triangles_distance
from test_planner_collision import two_seams

DENSE_STEP_M = 0.002  # at most this motion of any capsule end point between two oracle samples
TOLERANCE_M = 1e-5  # the planner's clearances may be this much above the truth (docs/collision.md section 2)
ON_LINE_M = 1e-4  # a via "on" a lift line: within 0.1 mm of it


# ------------------------------------------------------------------ the oracle


class LegOracle:
    """The bodies of one cell (link capsules on links 1..6, the torch chain on the flange) and its world
    (drawing faces in the base frame, fixtures), measured by plain numpy."""

    def __init__(self, cell, program):
        self.cell = cell
        self.model, self.frame = pinmodel.build_model(cell.robot)
        # the base never moves: where it stands is the cell's layout, not a motion's doing
        bodies = [(s.link, s.p0, s.p1, s.radius, False) for s in robot_solids(cell.robot) if s.link != 0]
        bodies += [(7, b.start_m, b.end_m, b.radius_m, True) for b in cell.torch_bodies]
        self.frames = np.array([b[0] for b in bodies])
        self.p0 = np.array([b[1] for b in bodies], dtype=float)
        self.p1 = np.array([b[2] for b in bodies], dtype=float)
        self.radius = np.array([b[3] for b in bodies])
        self.torch = np.array([b[4] for b in bodies])
        faces = np.asarray(program.workpiece.faces_m, dtype=float).reshape(-1, 3, 3)
        self.faces = faces @ cell.wobj[:3, :3].T + cell.wobj[:3, 3]
        self.solids = []  # (signed distance of points, corners (8, 3)) per box or cylinder fixture
        self.fixture_faces = [self.faces]
        for fixture in cell.fixtures:
            if fixture.kind == "mesh":
                self.fixture_faces.append(np.asarray(fixture.triangles_m, dtype=float))
                continue
            if fixture.kind == "box":
                half = np.asarray(fixture.size_m) / 2.0
                sdf = (lambda p, f=fixture: box_signed_distance(p, f.pose, f.size_m))
            else:
                half = np.array([fixture.radius_m, fixture.radius_m, fixture.size_m[2] / 2.0])
                sdf = (lambda p, f=fixture: cylinder_signed_distance(p, f.pose, f.radius_m, f.size_m[2]))
            corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * half
            self.solids.append((sdf, corners @ fixture.pose[:3, :3].T + fixture.pose[:3, 3]))
        self.triangles = np.concatenate(self.fixture_faces) if self.fixture_faces else np.zeros((0, 3, 3))
        self.threshold = np.where(self.torch, cell.settings.threshold("torch_clearance"),
                                  cell.settings.threshold("link_clearance"))

    def place(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Capsule end points (N, B, 3) x 2 at joint vectors q (N, 6), by pinocchio."""
        frames = pinmodel.link_placements(self.model, self.frame, q)[:, self.frames]  # (N, B, 4, 4)
        a = np.einsum("nbij,bj->nbi", frames[..., :3, :3], self.p0) + frames[..., :3, 3]
        b = np.einsum("nbij,bj->nbi", frames[..., :3, :3], self.p1) + frames[..., :3, 3]
        return a, b

    def dense(self, q_a: np.ndarray, q_b: np.ndarray) -> np.ndarray:
        """Joint vectors along the line q_a -> q_b, dense enough that no end point moves more than
        DENSE_STEP_M between two (measured on a first look at 0.5 deg and refined to it)."""
        coarse = max(1, int(math.ceil(float(np.abs(q_b - q_a).max()) / math.radians(0.5))))
        q = q_a + (q_b - q_a) * np.linspace(0.0, 1.0, coarse + 1)[:, None]
        a, b = self.place(q)
        moved = max(float(np.linalg.norm(np.diff(a, axis=0), axis=2).max()),
                    float(np.linalg.norm(np.diff(b, axis=0), axis=2).max()))
        count = coarse * max(1, int(math.ceil(2.0 * moved / DENSE_STEP_M)))  # 2x: the arc between looks
        return q_a + (q_b - q_a) * np.linspace(0.0, 1.0, count + 1)[:, None]

    def margins(self, q: np.ndarray) -> np.ndarray:
        """(N, B): each capsule's clearance to the world less its threshold (m); +inf where a bounding-box
        gap already proves it clear by more than 1 mm (a lower bound of the distance)."""
        a, b = self.place(q)
        out = np.full(a.shape[:2], np.inf)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        reach = (self.radius + self.threshold + 0.001)[None, :]
        if len(self.triangles):
            t_lo, t_hi = self.triangles.min(axis=1), self.triangles.max(axis=1)  # (F, 3)
            gap = np.maximum(0.0, np.maximum(t_lo[None, None] - hi[:, :, None], lo[:, :, None] - t_hi[None, None]))
            near = np.linalg.norm(gap, axis=3) < reach[..., None]  # (N, B, F)
            n, k, f = np.nonzero(near)
            if len(n):
                d = segment_triangles_distance(a[n, k], b[n, k], self.triangles[f]) - self.radius[k] - self.threshold[k]
                np.minimum.at(out, (n, k), d)
        for sdf, corners in self.solids:
            c_lo, c_hi = corners.min(axis=0), corners.max(axis=0)
            gap = np.linalg.norm(np.maximum(0.0, np.maximum(c_lo - hi, lo - c_hi)), axis=2)
            n, k = np.nonzero(gap < reach)
            if len(n):
                d = oracle_solid(a[n, k], b[n, k], sdf) - self.radius[k] - self.threshold[k]
                np.minimum.at(out, (n, k), d)
        return out

    def leg_margin(self, q_a: np.ndarray, q_b: np.ndarray) -> tuple[float, int]:
        """The smallest margin (m) along the joint move q_a -> q_b, and which body has it."""
        m = self.margins(self.dense(q_a, q_b))
        n, k = np.unravel_index(int(np.argmin(m)), m.shape)
        return float(m[n, k]), int(k)

    def tcp(self, q: np.ndarray) -> np.ndarray:
        """TCP poses (N, 4, 4) in the work object at q (N, 6), by pinocchio."""
        flange = pinmodel.fk(self.model, self.frame, np.atleast_2d(q))
        return np.linalg.inv(self.cell.wobj) @ flange @ self.cell.tool.tcp


def joint_legs(planned) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """(motion index, from q, to q) of every joint move of the program (the controller's MoveJ/MOVJ)."""
    out = []
    for k in range(1, len(planned.motions)):
        m = planned.motions[k]
        if m.kind in (MotionKind.JOINT, MotionKind.ABS_JOINT):
            out.append((k, np.asarray(planned.motions[k - 1].target.q, float), np.asarray(m.target.q, float)))
    return out


def transits(planned) -> list[tuple[np.ndarray, list[np.ndarray], np.ndarray]]:
    """(start q, via qs, end q) of every planner-made move into a path: the vias are the TRANSIT
    motions before the path's first target, which is the last TRANSIT motion of that path."""
    out, k, motions = [], 0, planned.motions
    while k < len(motions):
        if motions[k].role is Role.TRANSIT:
            first = k
            while k + 1 < len(motions) and motions[k + 1].role is Role.TRANSIT \
                    and motions[k + 1].path_index == motions[first].path_index:
                k += 1
            out.append((np.asarray(motions[first - 1].target.q, float),
                        [np.asarray(m.target.q, float) for m in motions[first:k]], np.asarray(motions[k].target.q, float)))
        k += 1
    return out


def on_lift_line(oracle, q_end: np.ndarray, q_via: np.ndarray) -> float | None:
    """Height (m, work object z) of the via's TCP when it lies above the end's TCP on the end's torch axis
    or straight above it, with the end's orientation; None otherwise."""
    end, via = oracle.tcp(np.stack([q_end, q_via]))
    if np.abs(via[:3, :3] - end[:3, :3]).max() > 1e-6:
        return None
    d = via[:3, 3] - end[:3, 3]
    for axis in (-end[:3, 2], np.array([0.0, 0.0, 1.0])):
        along = float(d @ axis)
        if along > ON_LINE_M and np.linalg.norm(d - along * axis) < ON_LINE_M:
            return float(via[2, 3])
    return None


def assert_detours_come_down_where_they_went_up(oracle, planned, what):
    """For every move whose first via is on its start's lift line (a detour over the part, not the
    sampling planner's): its vias are a climb on that line and then a descent on the end's lift line,
    the descent present whenever the end lies below the top of the climb."""
    checked = 0
    for q_start, vias, q_end in transits(planned):
        if not vias or on_lift_line(oracle, q_start, vias[0]) is None:
            continue
        checked += 1
        climb = 0
        while climb < len(vias) and on_lift_line(oracle, q_start, vias[climb]) is not None:
            climb += 1
        descent = vias[climb:]
        assert all(on_lift_line(oracle, q_end, v) is not None for v in descent), \
            f"{what}: a via after the climb is not over the move's end"
        top = float(oracle.tcp(vias[climb - 1])[0][2, 3])
        if float(oracle.tcp(q_end)[0][2, 3]) < top - ON_LINE_M:
            assert descent, f"{what}: the detour climbs to {top * 1e3:.1f} mm and drops straight onto the end"
            heights = [on_lift_line(oracle, q_end, v) for v in descent]
            assert all(h1 > h2 for h1, h2 in zip(heights[:-1], heights[1:])), f"{what}: the descent climbs"
    return checked


def assert_every_leg_keeps_its_clearance(oracle, planned, what):
    for k, q_a, q_b in joint_legs(planned):
        margin, body = oracle.leg_margin(q_a, q_b)
        assert margin >= -TOLERANCE_M, (
            f"{what}: joint move into motion {k} ({planned.motions[k].role.value}) comes "
            f"{-margin * 1e3:.2f} mm inside its threshold (body {body}, torch={bool(oracle.torch[body])})")


# ------------------------------------------------------------------ the oracle itself


def test_the_oracle_sees_a_torch_driven_into_the_table_and_a_move_clear_of_it():
    cell = cad2robot.load_cell("irb1400")
    program = cad2robot.load(REPO / "samples" / "book_linear_weld.dxf")
    oracle = LegOracle(cell, program)
    planned = planned_sample("irb1400", "book_linear_weld")[2]
    q_start = np.asarray(planned.motions[1].target.q, float)  # the first path's start, over the table
    tcp = oracle.tcp(q_start)[0]
    # the same pose 60 mm lower along the torch axis: the TCP under the table top (z = 0 of the drawing)
    assert tcp[2, 3] < 0.060
    lower = tcp.copy()
    lower[:3, 3] += 0.060 * tcp[:3, 2]
    q_low = cell.robot.ik((cell.wobj @ lower @ np.linalg.inv(cell.tool.tcp))[None])[0]
    q_low = q_low[np.nanargmin(np.abs(q_low - q_start).max(axis=1))]
    margin, body = oracle.leg_margin(q_start, q_low)
    assert margin < -0.005 and oracle.torch[body]
    # where the planner put it the start keeps both thresholds
    assert float(oracle.margins(q_start[None]).min()) >= -TOLERANCE_M


# ------------------------------------------------------------------ a detour past a post (test_planner_collision's two seams)

POST = ([40.0, 170.0, 0.0], [160.0, 200.0, 150.0])  # beside the second seam's start, 40 mm off it


def clamp_and_post_cell(tmp_path):
    """The default IRB 1400 cell with a clamp between the seams (forces a detour) and a post 150 mm
    high standing 40 mm beside the second seam's start, on the side the detour comes from."""
    default = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    text = default + f'''
[[fixtures]]
name = "clamp"
kind = "box"
min_mm = [0.0, 140.0, 0.0]
max_mm = [300.0, 160.0, 60.0]

[[fixtures]]
name = "post"
kind = "box"
min_mm = {POST[0]}
max_mm = {POST[1]}
'''
    path = tmp_path / "clamp_and_post.toml"
    path.write_text(text, encoding="utf-8")
    return cad2robot.load_cell(path=path)


def test_a_detour_comes_down_the_torch_axis_past_a_post_that_a_straight_drop_would_hit(tmp_path):
    program = cad2robot.load(two_seams(tmp_path))
    cell = clamp_and_post_cell(tmp_path)
    planned = cad2robot.plan(program, cell)
    oracle = LegOracle(cell, program)
    moves = transits(planned)
    q_start, vias, q_end = moves[1]  # the first seam's escape to the second seam's start
    assert [round(float(p), 4) for p in oracle.tcp(q_end)[0][:2, 3]] == [0.1, 0.24]
    # up the torch axis over the first seam's end, across, and down the torch axis onto the second
    assert assert_detours_come_down_where_they_went_up(oracle, planned, "two seams") == 1
    climb = [v for v in vias if on_lift_line(oracle, q_start, v) is not None]
    descent = [v for v in vias if on_lift_line(oracle, q_end, v) is not None]
    assert climb and descent and len(climb) + len(descent) == len(vias)
    # the crossing is level, 50 mm (detour_height_mm) over the post's top
    top = max(on_lift_line(oracle, q_end, v) for v in descent)
    assert top == pytest.approx(POST[1][2] * 1e-3 + 0.050, abs=1e-6)
    assert on_lift_line(oracle, q_start, climb[-1]) == pytest.approx(top, abs=1e-6)
    # the post matters: from the top of the climb straight to the second start the arm or torch
    # sweeps through it, and the drop from the crossing's end does not
    margin, body = oracle.leg_margin(climb[-1], q_end)
    assert margin < -0.005, margin
    assert_every_leg_keeps_its_clearance(oracle, planned, "two seams")


# ------------------------------------------------------------------ every sample on every robot


@pytest.mark.parametrize("sample", SAMPLE_NAMES)
@pytest.mark.parametrize("robot", ROBOTS)
def test_every_joint_move_of_every_sample_keeps_its_clearance_by_the_oracle(robot, sample):
    program, cell, planned = planned_sample(robot, sample)
    oracle = LegOracle(cell, program)
    assert_every_leg_keeps_its_clearance(oracle, planned, f"{robot} {sample}")


@pytest.mark.parametrize("sample", SAMPLE_NAMES)
@pytest.mark.parametrize("robot", ROBOTS)
def test_every_detour_of_every_sample_comes_down_over_where_it_goes(robot, sample):
    program, cell, planned = planned_sample(robot, sample)
    assert_detours_come_down_where_they_went_up(LegOracle(cell, program), planned, f"{robot} {sample}")
