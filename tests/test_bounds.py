"""Every long computation has a bound it cannot miss: OMPL never waits forever, a plan stops at
--max-plan-s, a seam out of any reach is refused before it is sampled, near_seam grows n log n,
and a sampling-planner route depends on its move alone.

Runs that could hang run in a child process with a timeout of this test's own, so a regression
fails instead of stopping the suite. Oracles: the drawing's own numbers (a TCP 50/25.4 mm above the
plate), pinocchio's FK for the reach bound, plain numpy all-pairs distances for near_seam.
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import cad2robot
from compiler import deadline
from compiler.robot import pinmodel
from compiler.motion import transits
from compiler.collision.bodies import build_scene, near_seam
from compiler.errors import PlanningError
from compiler.planner import reach_bound_m
from support import REPO, SAMPLES
from support.dxfwriter import DxfWriter
from support.sample_drawings import BOOK_APPROACH, BOOK_ESCAPE, BOOK_WELD, box_edges, box_top_and_sides

INCH = 25.4
CHILD_TIMEOUT_S = 600  # generous: the machine may be loaded; a hang is forever


def _run(args, **kw):
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=CHILD_TIMEOUT_S, cwd=REPO, **kw)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{' '.join(map(str, args[:4]))} ... ran past {CHILD_TIMEOUT_S} s: it hangs")


def book_in_inches(path):
    """The book's plate and seam drawn in inches and saved unitless: read as mm, the plate is 11.8 x
    7.9 x 0.39 mm and the approach starts 50/25.4 = 1.97 mm above it."""
    dxf = DxfWriter("unitless")
    dxf.layer("PLATE", 5)
    size = (300.0 / INCH, 200.0 / INCH, 10.0 / INCH)
    box_edges(dxf, "PLATE", (0.0, 0.0, 0.0), size)
    box_top_and_sides(dxf, "PLATE", (0.0, 0.0, 0.0), size)
    p0, p1, p2, p3 = [tuple(v / INCH for v in p) for p in
                      ((50.0, 100.0, 60.0), (50.0, 100.0, 10.0), (250.0, 100.0, 10.0), (250.0, 100.0, 60.0))]
    dxf.line(BOOK_APPROACH, p0, p1)
    dxf.line(BOOK_WELD, p1, p2)
    dxf.line(BOOK_ESCAPE, p2, p3)
    dxf.write(path)
    return path


# ----------------------------------------------------------------------- OMPL and invalid ends


def test_a_drawing_in_inches_read_as_mm_ends_with_the_blocked_end_named(tmp_path):
    pytest.importorskip("ompl", reason="the hang was OMPL's: pip install 'cad2robot[planning]'")
    drawing = book_in_inches(tmp_path / "inches.dxf")
    done = _run([sys.executable, "-m", "cad2robot", "check", str(drawing), "--robot", "irb1400"])
    assert done.returncode == 3, done.stderr
    lines = [line for line in done.stdout.splitlines() if line.startswith("FAIL")]
    home_to_path = next(line for line in lines if "joint move from home to path 1" in line)
    assert "torch clearance is" in home_to_path and "(torch wire / layer PLATE)" in home_to_path
    assert "at the move's end itself, so no route can end there" in home_to_path
    assert "check its units" in home_to_path
    # the value is the wire's clearance at the approach's start: below the TCP's own height above the
    # plate (the drawing's 50 mm read as 50/25.4 mm), not somewhere along the move
    value = float(home_to_path.split("torch clearance is ")[1].split(" mm")[0])
    assert 0.0 < value < (60.0 - 10.0) / INCH
    assert any("joint move from path 1 to home" in line and "at the move's start itself" in line for line in lines)


def _wall_fixture(tmp_path):
    sys.path.insert(0, str(REPO / "tests"))
    import test_sampling_planner as wall

    cell, lo, hi = wall.wall_cell(tmp_path)
    return wall, cell, lo, hi


DRIVER_INVALID_GOAL = """
import sys
from pathlib import Path
import numpy as np
sys.path.insert(0, sys.argv[1] + "/tests")
import test_sampling_planner as t
import cad2robot
from compiler.motion import transits
from compiler.collision.bodies import build_scene
cell, lo, hi = t.wall_cell(Path(sys.argv[2]))
scene = build_scene(cell, cad2robot.load(t.SAMPLES / "book_linear_weld.dxf"))
goal = np.array([0.0, *t.Q_A[1:]])  # the torch in the wall
found = transits._sampling_planner(cell, scene, t.Q_A, goal)
print(type(found).__name__)
print(found.why)
print(transits._worst(cell, scene, goal[None])[3])
print(t.torch_wall_clearance_mm(cell, [goal, goal], lo, hi))
"""


def test_an_invalid_goal_is_refused_before_solving_with_the_pair_named(tmp_path):
    pytest.importorskip("ompl", reason="the sampling planner needs the planning extra")
    done = _run([sys.executable, "-c", DRIVER_INVALID_GOAL, str(REPO), str(tmp_path)])
    assert done.returncode == 0, done.stderr
    kind, why, pair, oracle_mm = done.stdout.strip().splitlines()
    assert kind == "NoRoute"
    assert why == "at the move's end itself, so no route can end there"
    assert "wall" in pair
    assert float(oracle_mm) < 5.0  # pinocchio and numpy agree: the torch is inside the 5 mm threshold there


def test_the_sampling_planner_stops_at_its_clock_and_says_so(tmp_path, monkeypatch):
    pytest.importorskip("ompl", reason="the sampling planner needs the planning extra")
    wall, cell, _, _ = _wall_fixture(tmp_path)
    scene = build_scene(cell, cad2robot.load(SAMPLES / "book_linear_weld.dxf"))
    monkeypatch.setattr(transits, "OMPL_WALL_S", 1e-6)
    found = transits._sampling_planner(cell, scene, wall.Q_A, wall.Q_B)
    assert isinstance(found, transits.NoRoute)
    assert found.why.startswith("the sampling planner stopped at its 1e-06 s limit after ")
    assert f"of its {transits.OMPL_STATE_CHECKS} state checks and found no route" in found.why


def test_a_moves_seed_is_its_own():
    q_a, q_b = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]), np.array([0.6, 0.5, 0.4, 0.3, 0.2, 0.1])
    seed = transits.move_seed(q_a, q_b)
    assert seed == transits.move_seed(q_a.copy(), q_b.copy()) and 1 <= seed < 2**31
    assert seed != transits.move_seed(q_b, q_a)
    assert seed != transits.move_seed(q_a, np.nextafter(q_b, 1.0))


# ----------------------------------------------------------------------- per-move determinism

# A pillar in front of the plate, between home and the approach, and a roof over the part: the direct
# joint move hits the pillar, the detours over the part hit the roof, so the sampling planner routes it
PILLAR_AND_ROOF = """
[[fixtures]]
name = "pillar"
kind = "box"
frame = "base"
min_mm = [1080.0, -130.0, 300.0]
max_mm = [1140.0, -70.0, 1460.0]

[[fixtures]]
name = "roof"
kind = "box"
frame = "base"
min_mm = [600.0, -700.0, 1450.0]
max_mm = [1500.0, -60.0, 1500.0]
"""

DRIVER_TWICE = """
import hashlib, sys
from pathlib import Path
import numpy as np
sys.path.insert(0, sys.argv[1] + "/tests")
import cad2robot
from compiler.motion import transits
routed = []
plain = transits._sampling_planner
def counted(*args):
    found = plain(*args)
    routed.append(not isinstance(found, transits.NoRoute))
    return found
transits._sampling_planner = counted
cell = cad2robot.load_cell(path=sys.argv[2])
def program(path):
    planned = cad2robot.plan(cad2robot.load(path), cell)
    files = cad2robot.emit(planned, "rapid")
    return hashlib.sha256(b"".join(files[k] for k in sorted(files))).hexdigest()
book = "samples/book_linear_weld.dxf"
alone = program(book)
print(alone, sum(routed))
import test_sampling_planner as t
other_cell, _, _ = t.wall_cell(Path(sys.argv[3]))
from compiler.collision.bodies import build_scene
scene = build_scene(other_cell, cad2robot.load(book))
assert not isinstance(plain(other_cell, scene, t.Q_A, t.Q_B), transits.NoRoute)  # OMPL draws for another move
from compiler.errors import PlanningError
try:  # and another drawing is planned with the same cell (whether or not it plans)
    cad2robot.plan(cad2robot.load("samples/spline_seam.dxf"), cell)
except PlanningError:
    pass
print(program(book), sum(routed))
"""


def test_a_drawing_gets_the_same_program_alone_and_after_other_plans(tmp_path):
    pytest.importorskip("ompl", reason="the sampling planner needs the planning extra")
    cell_file = tmp_path / "pillar.toml"
    cell_file.write_text((REPO / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
                         + PILLAR_AND_ROOF, encoding="utf-8")
    (tmp_path / "wall").mkdir()
    done = _run([sys.executable, "-c", DRIVER_TWICE, str(REPO), str(cell_file), str(tmp_path / "wall")])
    assert done.returncode == 0, done.stderr
    (alone, routed_alone), (after, routed_after) = [line.split() for line in done.stdout.strip().splitlines()]
    assert int(routed_alone) >= 1, "the fixture no longer needs the sampling planner: it tests nothing"
    assert int(routed_after) > int(routed_alone)
    assert after == alone


# ----------------------------------------------------------------------- the plan's overall limit


def test_a_plan_stops_at_its_time_limit_with_a_located_error():
    cell = cad2robot.load_cell("irb1400")
    program = cad2robot.load(SAMPLES / "book_linear_weld.dxf")
    with pytest.raises(PlanningError) as caught:
        cad2robot.plan(program, cell, max_plan_s=1e-9)
    error = caught.value
    assert error.exit_code == 3
    assert str(error).startswith("planning stopped at its time limit of 1e-09 s, in sampling path 1;")
    assert "--max-plan-s" in str(error)
    assert [f.check for f in error.failures] == ["plan_time"]
    assert deadline.remaining_s() == math.inf  # the limit ends with its plan


def test_max_plan_s_on_the_command_line(capsys):
    from cad2robot.cli import main

    assert main(["check", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400", "--max-plan-s", "1e-9"]) == 3
    out, err = capsys.readouterr()
    assert "FAIL plan_time: planning stopped at its time limit of 1e-09 s" in out
    with pytest.raises(SystemExit) as caught:
        main(["check", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400", "--max-plan-s", "0"])
    assert caught.value.code == 2
    assert "'0' is not a number of seconds above 0" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["compile", "preview", "batch"])
def test_every_planning_command_takes_max_plan_s(command):
    from cad2robot.cli import build_parser

    parser, _ = build_parser()
    extra = {"compile": [], "preview": ["--html", "x.html"], "batch": ["-o", "out"]}[command]
    args = parser.parse_args([command, "a.dxf", "--robot", "irb1400", "--max-plan-s", "12.5", *extra])
    assert args.max_plan_s == 12.5


# ----------------------------------------------------------------------- out of any reach


@pytest.mark.parametrize("robot", ["irb1400", "irb140", "hp6"])
def test_the_reach_bound_holds_for_every_configuration(robot):
    # pinocchio's FK of random joint vectors within the limits: no TCP beyond the bound
    cell = cad2robot.load_cell(robot)
    model, frame = pinmodel.build_model(cell.robot)
    lo, hi = cell.robot.joint_limits[:, 0], cell.robot.joint_limits[:, 1]
    q = np.random.default_rng(7).uniform(lo, hi, (4000, 6))
    tcp = pinmodel.fk(model, frame, q) @ cell.tool.tcp
    farthest = float(np.linalg.norm(tcp[:, :3, 3], axis=1).max())
    assert farthest <= reach_bound_m(cell)
    assert farthest > 0.8 * reach_bound_m(cell)  # and it is not a bound that says nothing


def test_a_300_m_seam_is_refused_before_it_is_sampled():
    cell = cad2robot.load_cell("irb1400")
    program = cad2robot.load(SAMPLES / "tjoint_labelled.obj", units="m")
    with pytest.raises(PlanningError) as caught:
        cad2robot.plan(program, cell)
    error = caught.value
    assert error.exit_code == 3 and len(error.failures) == 1
    failure = error.failures[0]
    assert failure.check == "reach" and failure.path == 1
    bound = reach_bound_m(cell)
    assert failure.threshold == pytest.approx(bound)
    assert "out of reach of the irb1400 with this tool in any configuration, which reaches at most 2.16 m" in failure.message
    # its length: the drawn segments' lengths summed by hand from the mm reading, times 1000
    mm = cad2robot.load(SAMPLES / "tjoint_labelled.obj")
    length_m = sum(float(np.linalg.norm(np.diff(s.points_m, axis=0), axis=1).sum()) for s in mm.paths[0].segments) * 1e3
    assert f"the path ({length_m:.4g} m long)" in failure.message
    assert "check the drawing's units" in failure.message


def test_a_seam_inside_twice_the_bound_is_left_to_the_search():
    # the plate moved out to 4.1 m from the base: inside twice the 2.16 m bound, beyond the arm's
    # reach; the search refuses it (on reach, located along the seam, as before), not the bound
    program = cad2robot.load(SAMPLES / "book_linear_weld.dxf")
    with pytest.raises(PlanningError) as caught:
        cad2robot.plan(program, cad2robot.load_cell("irb1400", wobj={"origin_mm": [3800.0, -350.0, 200.0]}))
    assert caught.value.failures and all("in any configuration" not in f.message for f in caught.value.failures)


# ----------------------------------------------------------------------- near_seam, n log n


def near_seam_all_pairs(points, weld, reach_m, rows=None, seam_stride=1):
    """The former near_seam: every sample against every seam sample (the oracle)."""
    out = weld.copy()
    if not weld.any() or reach_m <= 0:
        return out
    seam = points[weld][::seam_stride]
    others = np.flatnonzero(~weld if rows is None else rows & ~weld)
    for start in range(0, len(others), 512):
        block = others[start:start + 512]
        out[block] = np.linalg.norm(points[block, None, :] - seam[None, :, :], axis=2).min(axis=1) <= reach_m
    return out


@pytest.mark.parametrize("by", ["tree", "table"])
@pytest.mark.parametrize("seed", range(6))
def test_near_seam_answers_as_all_pairs_did(seed, by, monkeypatch):
    import compiler.collision.bodies as bodies

    # short paths are measured all pairs, long ones through the k-d tree: both give the oracle's bits
    monkeypatch.setattr(bodies, "ALL_PAIRS_MAX", 0 if by == "tree" else 10**9)
    rng = np.random.default_rng(seed)
    n = int(rng.integers(50, 3000))
    points = rng.uniform(-0.3, 0.3, (n, 3)) + rng.uniform(-2, 2, 3)
    weld = rng.random(n) < rng.uniform(0.05, 0.6)
    reach = float(rng.uniform(0.005, 0.06))
    rows = rng.random(n) < 0.7 if seed % 2 else None
    stride = int(rng.integers(1, 4))
    # boundary: samples put at exactly the reach (as numpy measures it) from a seam sample, and a hair inside/out
    seam_at = np.flatnonzero(weld)[:: stride][:20]
    free = np.flatnonzero(~weld)[:60]
    for k, i in enumerate(free):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        r = reach * (1.0, 1.0 + 1e-15, 1.0 - 1e-15, 1.0 + 1e-10)[k % 4]
        points[i] = points[seam_at[k % len(seam_at)]] + r * direction
    expected = near_seam_all_pairs(points, weld, reach, rows, stride)
    got = near_seam(points, weld, reach, rows, stride)
    assert np.array_equal(got, expected)


def test_near_seam_on_a_grid_of_exact_distances(monkeypatch):
    import compiler.collision.bodies as bodies

    monkeypatch.setattr(bodies, "ALL_PAIRS_MAX", 0)  # through the tree
    # integers in mm scaled to m: many distances meet the reach exactly
    g = np.arange(0, 40, dtype=float)
    points = np.stack(np.meshgrid(g, g, [0.0, 3.0, 4.0]), axis=-1).reshape(-1, 3) * 1e-3
    weld = (points[:, 2] == 0.0) & (points[:, 0] % 5 == 0)
    for reach in (0.003, 0.004, 0.005, 0.0):
        assert np.array_equal(near_seam(points, weld, reach), near_seam_all_pairs(points, weld, reach))


def test_near_seam_with_no_seam_or_nothing_else():
    points = np.random.default_rng(1).uniform(size=(10, 3))
    for weld in (np.zeros(10, bool), np.ones(10, bool)):
        assert np.array_equal(near_seam(points, weld, 0.5), near_seam_all_pairs(points, weld, 0.5))
