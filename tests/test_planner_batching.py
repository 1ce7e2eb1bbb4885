"""The planner's speed-ups change no number: paths searched together plan exactly as paths searched
one by one, and the batched report configuration equals the per-joint-vector one."""

from __future__ import annotations

import numpy as np
import pytest

import compiler.planner as planner
from compiler.robot import confdata
from compiler.cell.loader import load_cell
from compiler.constraints import score_function
from compiler.search import configurations as search
from compiler.path.pieces import build_path
from compiler.robot.confdata import configuration_texts
from compiler.search.configurations import candidates, knot_search, solve_knots
from cad2robot.core.curves import Line
from importers.ir import Path, Segment, SegmentKind, Source, WeldLabel, WeldProgram, Workpiece


def scattered_seams(count: int, seed: int = 7) -> WeldProgram:
    """Short straight seams, each with a drawn approach and escape, in the IRB 1400's reach."""
    rng = np.random.default_rng(seed)
    weld = WeldLabel(0, 150.0, 21.3, None, 0.010, 0.0, "WELD 0 150 21.3 10 0")
    air = WeldLabel(1, 0.0, 0.0, None, 0.100, 0.0, "WELD 1 0 0 0 100 0")
    paths = []
    for k in range(count):
        start = np.array([rng.uniform(0.05, 0.25), rng.uniform(0.05, 0.25), 0.01])
        angle = rng.uniform(0, 2 * np.pi)
        end = start + rng.uniform(0.02, 0.05) * np.array([np.cos(angle), np.sin(angle), 0.0])
        segs = []
        for kind, label, a, b in ((SegmentKind.APPROACH, air, start + [0, 0, 0.03], start),
                                  (SegmentKind.WELD, weld, start, end), (SegmentKind.ESCAPE, air, end, end + [0, 0, 0.03])):
            line = Line(a, b)
            segs.append(Segment(kind, label, line, line.flatten(1e-5), Source("t.dxf", label.text, "LINE", line=10 * k + 1)))
        paths.append(Path(tuple(segs)))
    return WeldProgram("t.dxf", "mm", tuple(paths), Workpiece())


def test_paths_searched_together_plan_exactly_as_one_by_one(monkeypatch):
    cell = load_cell(robot_name="irb1400")
    robot = cell.robot
    program = scattered_seams(6)
    together = planner.plan(program, cell)
    monkeypatch.setattr(search, "SEARCH_BATCH_POSES", 1)  # every path its own batch
    alone = planner.plan(program, cell)
    assert len(together.motions) == len(alone.motions)
    for a, b in zip(together.motions, alone.motions):
        np.testing.assert_array_equal(a.target.pose, b.target.pose)
        np.testing.assert_array_equal(a.target.q, b.target.q)
    for name in ("t", "q", "qd", "qdd", "motion"):
        np.testing.assert_array_equal(getattr(together.trajectory, name), getattr(alone.trajectory, name))
    assert together.report.to_dict() == alone.report.to_dict()


def test_solved_search_gives_the_candidates_of_a_fresh_one():
    cell = load_cell(robot_name="irb1400")
    robot = cell.robot
    settings = cell.settings
    score = score_function(robot, settings)
    program = scattered_seams(3, seed=11)
    builds = [build_path(i, p, program, settings, np.zeros(3)) for i, p in enumerate(program.paths)]
    searches = solve_knots(robot, cell.wobj, cell.tool.tcp, [knot_search(b.samples, settings) for b in builds], score)
    for build, search in zip(builds, searches):
        fresh = candidates(cell, build.samples, score)
        shared = candidates(cell, build.samples, score, search=search)
        assert fresh, "every seam here has a configuration"
        assert [(c.branch, c.score) for c in fresh] == [(c.branch, c.score) for c in shared]
        for a, b in zip(fresh, shared):
            np.testing.assert_array_equal(a.phi, b.phi)


@pytest.mark.parametrize("strict", [True, False])
def test_turn_search_of_many_paths_at_once_is_each_paths_own(strict):
    """candidates_of stacks the paths of one shape (knots x turns x branches) into one DP: every path
    gets the branches, scores and turn profiles it gets searched alone."""
    from compiler.search.configurations import candidates_of

    cell = load_cell(robot_name="irb1400")
    robot, settings = cell.robot, cell.settings
    score = score_function(robot, settings)
    program = scattered_seams(14, seed=5)
    builds = [build_path(i, p, program, settings, np.zeros(3)) for i, p in enumerate(program.paths)]
    searches = solve_knots(robot, cell.wobj, cell.tool.tcp, [knot_search(b.samples, settings) for b in builds], score,
                           strict=strict)
    shapes = [s.score.shape for s in searches]
    assert max(shapes.count(x) for x in shapes) > 1, "some paths share a shape: they are searched stacked"
    assert len(set(shapes)) > 1, "and some do not"
    together = candidates_of(robot, settings, [(b.samples, s) for b, s in zip(builds, searches)], strict=strict)
    for build, search_, found in zip(builds, searches, together):
        alone = candidates_of(robot, settings, [(build.samples, search_)], strict=strict)[0]
        assert found, "every seam here has a configuration"
        assert [(c.branch, c.score) for c in found] == [(c.branch, c.score) for c in alone]
        for a, b in zip(found, alone):
            np.testing.assert_array_equal(a.phi, b.phi)


@pytest.mark.parametrize("robot_name", ["irb1400", "hp6"])
def test_report_configuration_of_many_joint_vectors_at_once(robot_name):
    from cad2robot.api import load_cell as load_shipped  # the hp6 cell has a [targets.inform] table

    robot = load_shipped(robot_name).robot
    rng = np.random.default_rng(3)
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    q = lo + (hi - lo) * rng.uniform(0.05, 0.95, size=(40, 6))
    texts = configuration_texts(robot, q)
    for qi, text in zip(q, texts):
        b = int(robot.branch(qi))
        assert text.startswith(f"branch {b} (")
        if robot.vendor.lower() == "abb":
            assert text.endswith("confdata [" + ",".join(str(v) for v in confdata.abb_confdata(robot, qi)) + "]")
        else:
            assert text.endswith("RCONF " + ",".join(str(v) for v in confdata.yaskawa_rconf(robot, qi)))


def test_a_failing_path_inside_a_batch_reports_exactly_as_alone(monkeypatch):
    # the path after a refused one starts from another q_prev than the batch assumed: it is re-solved
    cell = load_cell(robot_name="irb1400")
    robot = cell.robot
    good = scattered_seams(5, seed=5)
    far = scattered_seams(1, seed=9).paths[0]
    far = Path(tuple(Segment(s.kind, s.label, Line(s.curve.start + [3.0, 0, 0], s.curve.end + [3.0, 0, 0]),
                             s.points_m + [3.0, 0, 0], s.source) for s in far.segments))
    program = WeldProgram("t.dxf", "mm", good.paths[:2] + (far,) + good.paths[2:], Workpiece())

    def failures():
        with pytest.raises(planner.PlanningError) as info:
            planner.plan(program, cell)
        return info.value.failures

    together = failures()
    monkeypatch.setattr(search, "SEARCH_BATCH_POSES", 1)
    alone = failures()
    assert together == alone
    assert {f.path for f in together} == {3} and together[0].check == "reach"


def test_gradient_along_the_samples_is_numpys():
    """The arc-off speed limits differentiate q(s) with numpy's np.gradient expressions worked out once
    per piece: the same bits on even and uneven sample spacing, for a gradient and a gradient of it."""
    from compiler.search.configurations import _gradient_along

    rng = np.random.default_rng(1)
    for trial in range(300):
        n = int(rng.integers(3, 40))
        x = np.cumsum(rng.uniform(1e-4, 2e-3, n)) if trial % 3 else np.arange(n) * 1e-3
        f = rng.normal(size=(n, 6))
        gradient = _gradient_along(x)
        np.testing.assert_array_equal(gradient(f), np.gradient(f, x, axis=0))
        np.testing.assert_array_equal(gradient(gradient(f)), np.gradient(np.gradient(f, x, axis=0), x, axis=0))


def test_report_columns_of_all_rows_at_once_are_each_rows_own():
    """build_report reduces a path's columns for all its rows together: every row's value and worst
    sample are what the constraint's own reduce and worst give row by row, NaN and +inf included
    (a min column: np.nanmin, the first least sample; a max column: the largest, np.argmax's first NaN)."""
    from compiler.constraints import by_name
    from compiler.report import _columns_of_rows

    rng = np.random.default_rng(2)
    columns = [by_name("wrist"), by_name("sigma_min"), by_name("joint_speed"), by_name("torch_clearance")]
    for trial in range(200):
        n = int(rng.integers(4, 60))
        values = [np.round(rng.normal(size=n), 1) for _ in columns]  # rounded: ties happen
        for v in values:
            v[rng.random(n) < 0.2] = np.nan
            v[rng.random(n) < 0.1] = np.inf
        if trial % 5 == 0:
            values[0][: n // 2] = np.nan  # a row with no value at all
        cuts = np.sort(rng.choice(np.arange(1, n), size=min(3, n - 1), replace=False))
        rows = [np.arange(a, b) for a, b in zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [n]]))]
        got = _columns_of_rows(columns, values, rows)
        for c, v in zip(columns, values):
            for (value, worst), idx in zip(got[c], rows):
                part = v[idx]
                if np.isnan(part).all():
                    assert (value, worst) == (None, None)
                    continue
                assert value == c.reduce(part[~np.isnan(part)])
                assert worst == idx[c.worst(part, 0, len(part))]


def test_wrist_unwrapping_picks_the_turns_a_shift_of_every_sample_picks():
    """unwrap_wrist scores each whole-turn shift of axes 4 and 6 from the column's least, largest and
    first value; the oracle shifts every sample and scores those arrays: the same joints, bit for bit."""
    import math

    from compiler.search.configurations import unwrap_wrist

    def by_shifting_every_sample(q, limits, q_ref, margin):
        q = q.copy()
        valid = ~np.isnan(q).any(axis=1)
        for axis in (3, 5):
            column = np.unwrap(q[valid, axis])
            lo, hi = limits[axis]
            best, best_key = column, None
            for turns in range(-2, 3):
                shifted = column + 2 * math.pi * turns
                room = min(shifted.min() - lo, hi - shifted.max())
                near = 0.0 if q_ref is None else abs(shifted[0] - q_ref[axis])
                key = (round(min(room - margin, 0.0), 9), -near)
                if best_key is None or key > best_key:
                    best, best_key = shifted, key
            q[valid, axis] = best
        return q

    limits = np.array([[-3.0, 3.0], [-2.0, 2.0], [-2.0, 2.0], [-5.0, 5.0], [-2.0, 2.0], [-7.0, 7.0]])
    rng = np.random.default_rng(4)
    for trial in range(400):
        n = int(rng.integers(1, 40))
        q = rng.uniform(-math.pi, math.pi, (n, 6))
        if trial % 4 == 0:
            q[rng.random(n) < 0.2] = np.nan
        if not (~np.isnan(q).any(axis=1)).any():
            continue
        q_ref = None if trial % 3 == 0 else rng.uniform(-6.0, 6.0, 6)
        margin = float(rng.choice([0.0, 0.05, 0.5]))
        np.testing.assert_array_equal(unwrap_wrist(q, limits, q_ref, margin),
                                      by_shifting_every_sample(q, limits, q_ref, margin))
