"""The sampling-based joint-space planner (OMPL's RRT-Connect, the `planning` extra) routes a joint move
that a wall blocks, the legs it returns stay clear, and the same move gives the same vias in every run.

The oracle is independent of the planner's collision code: pinocchio places the torch's centre line
along every leg (0.25 deg joint steps) and plain numpy measures its distance to the wall box.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import cad2robot
from compiler.robot import pinmodel
from compiler.motion import transits
from compiler.collision.bodies import build_scene
from support import REPO, SAMPLES

pytest.importorskip("ompl", reason="the sampling planner needs the planning extra: pip install 'cad2robot[planning]'")

Q_A = np.array([-0.7, 0.2, 0.1, 0.0, 1.0, 0.0])
Q_B = np.array([0.7, 0.2, 0.1, 0.0, 1.0, 0.0])  # axis 1 swung through the wall in front of the robot


def wall_cell(tmp_path):
    """The default IRB 1400 cell and a 400 x 40 x 400 mm wall (robot base frame) across the TCP's sweep
    between Q_A and Q_B, at the TCP's height at axis 1 = 0."""
    robot = cad2robot.load_cell("irb1400").robot
    cell = cad2robot.load_cell("irb1400")
    p = (robot.fk(np.array([0.0, *Q_A[1:]])) @ cell.tool.tcp)[:3, 3] * 1000.0
    lo = [p[0] - 300.0, -20.0, p[2] - 250.0]
    hi = [p[0] + 100.0, 20.0, p[2] + 150.0]
    text = (REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8") + f'''
[[fixtures]]
name = "wall"
kind = "box"
frame = "base"
min_mm = [{lo[0]:.1f}, {lo[1]:.1f}, {lo[2]:.1f}]
max_mm = [{hi[0]:.1f}, {hi[1]:.1f}, {hi[2]:.1f}]
'''
    path = tmp_path / "wall.toml"
    path.write_text(text, encoding="utf-8")
    return cad2robot.load_cell(path=path), np.array(lo) * 1e-3, np.array(hi) * 1e-3


def torch_wall_clearance_mm(cell, chain, lo, hi) -> float:
    """Smallest distance (mm) from the torch's capsules (flange to nozzle) to the box [lo, hi] (robot
    base frame) along the joint-space legs of `chain`, placed by pinocchio."""
    model, frame = pinmodel.build_model(cell.robot)
    worst = np.inf
    for a, b in zip(chain[:-1], chain[1:]):
        steps = max(2, int(np.ceil(np.abs(b - a).max() / np.radians(0.25))) + 1)
        q = a + (b - a) * np.linspace(0.0, 1.0, steps)[:, None]
        flange = pinmodel.fk(model, frame, q)
        for body in cell.torch_bodies[:-1]:
            for t in np.linspace(0.0, 1.0, 20):
                point = body.start_m + t * (body.end_m - body.start_m)
                world = flange[:, :3, :3] @ point + flange[:, :3, 3]
                gap = np.linalg.norm(world - np.clip(world, lo, hi), axis=1)
                worst = min(worst, float(gap.min()) - body.radius_m)
    return worst * 1000.0


@pytest.fixture(scope="module")
def routed(tmp_path_factory):
    """The move from Q_A to Q_B planned once in this process: (cell, scene, wall lo, wall hi, vias)."""
    cell, lo, hi = wall_cell(tmp_path_factory.mktemp("wall"))
    scene = build_scene(cell, cad2robot.load(SAMPLES / "book_linear_weld.dxf"))
    return cell, scene, lo, hi, transits._sampling_planner(cell, scene, Q_A, Q_B)


def test_the_sampling_planner_routes_around_a_wall_and_every_leg_stays_clear(routed):
    cell, scene, lo, hi, vias = routed
    # the direct move drives the torch through the wall, the oracle agrees
    assert torch_wall_clearance_mm(cell, [Q_A, Q_B], lo, hi) < 0.0
    assert transits._line_collides(cell, scene, Q_A, Q_B)
    assert vias, "RRT-Connect found no route around the wall"
    chain = [Q_A, *vias, Q_B]
    lim = cell.robot.joint_limits
    assert all(np.all(v >= lim[:, 0]) and np.all(v <= lim[:, 1]) for v in vias)
    assert torch_wall_clearance_mm(cell, chain, lo, hi) >= 5.0 - 0.5
    assert not transits._lines_collide(cell, scene, list(zip(chain[:-1], chain[1:]))).any()


DRIVER = """
import sys, numpy as np
sys.path.insert(0, sys.argv[1])
sys.path.insert(0, sys.argv[1] + "/tests")
import test_sampling_planner as t
import cad2robot
from pathlib import Path
from compiler.motion import transits
from compiler.collision.bodies import build_scene
cell, _, _ = t.wall_cell(Path(sys.argv[2]))
scene = build_scene(cell, cad2robot.load(t.SAMPLES / "book_linear_weld.dxf"))
vias = transits._sampling_planner(cell, scene, t.Q_A, t.Q_B)
print(repr(np.round(np.array(vias), 9).tolist()))
"""


def test_the_same_move_gets_the_same_vias_in_two_runs(routed, tmp_path):
    # a budget of validity checks, not seconds, and a fixed seed: one drawing, one program. The two
    # runs: this process (after whatever else it planned) and a fresh interpreter
    here = repr(np.round(np.array(routed[4]), 9).tolist())
    fresh = subprocess.run([sys.executable, "-c", DRIVER, str(REPO), str(tmp_path)], capture_output=True, text=True,
                           check=True).stdout.strip()
    assert fresh == here and here.startswith("[[")
