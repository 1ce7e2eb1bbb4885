"""Singularity and joint-limit margins: zero on each singularity, hand-checked values elsewhere."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from compiler.robot import pinmodel
from compiler.robot.margins import DEFAULT_LENGTH_SCALE_M, margins
from compiler.robot.description import get_robot, list_robots

D = np.pi / 180


def test_hand_checked_margins_irb1400():
    robot = get_robot("irb1400")
    m = margins(robot, np.array([0, 0, 0, 0, 30, 0]) * D)
    assert m["wrist_deg"] == pytest.approx(30)
    assert m["shoulder_mm"] == pytest.approx(150 + 720)  # a1 + forearm, arm at zeros
    assert m["elbow_deg"] == pytest.approx(np.degrees(np.arctan2(720, 120)))  # 80.54 deg
    np.testing.assert_allclose(m["joint_limit_deg"], [170, 70, 65, 150, 85, 300])
    assert m["sigma_min"] > 0.01


@pytest.mark.parametrize("name", list_robots())
def test_wrist_singularity_has_zero_margin(name):
    robot = get_robot(name)
    rng = np.random.default_rng(0)
    q = rng.uniform(robot.joint_limits[:, 0], robot.joint_limits[:, 1], (100, 6)) * 0.5
    q[:, 4] = 0.0
    m = margins(robot, q)
    assert np.all(m["wrist_deg"] == 0)
    assert m["sigma_min"].max() < 1e-12


def shoulder_singular_q(robot, q3):
    """Axis 2 angle putting the wrist centre on axis 1 for the given axis 3 (bisection)."""

    def x(q2):
        return robot.wrist_center(np.array([0, q2, q3, 0.3, 0.5, 0.2]))[0]

    return np.array([0.0, brentq(x, robot.joint_limits[1, 0], 0.0, xtol=1e-15), q3, 0.3, 0.5, 0.2])


@pytest.mark.parametrize("name, q3_deg", [("irb1400", -60), ("irb140", 0), ("hp6", 0), ("hp6", 60)])
def test_shoulder_singularity_has_zero_margin(name, q3_deg):
    robot = get_robot(name)
    q = shoulder_singular_q(robot, q3_deg * D)
    assert robot.within_limits(q)
    m = margins(robot, q)
    assert m["shoulder_mm"] < 1e-9
    assert m["sigma_min"] < 1e-9
    assert m["wrist_deg"] > 1 and m["elbow_deg"] > 1


@pytest.mark.parametrize("name", list_robots())
def test_elbow_singularity_has_zero_margin_even_outside_the_range(name):
    robot = get_robot(name)
    beta = robot.geometry.forearm_angle
    q3 = (-beta - robot.joint_offsets[2]) / robot.joint_signs[2]  # model axis 3 = -beta: stretched
    q = np.array([0.1, 0.2, q3, 0.3, 0.5, 0.2])
    m = margins(robot, q)
    assert m["elbow_deg"] < 1e-9
    assert m["sigma_min"] < 1e-9
    # stretched: lower arm and forearm in line, wrist centre at c2 + k from axis 2
    g = robot.geometry
    shoulder = np.array([g.a1 * np.cos(0.1), g.a1 * np.sin(0.1), g.c1])
    assert np.linalg.norm(robot.wrist_center(q) - shoulder) == pytest.approx(g.c2 + g.forearm_length)
    if name in ("irb1400", "irb1500"):  # docs/sources.md section 3: outside J3's range
        assert m["joint_limit_deg"][2] < 0


@pytest.mark.parametrize("name", list_robots())
def test_sigma_min_uses_the_documented_length_scale(name):
    robot = get_robot(name)
    model, frame = pinmodel.build_model(robot)
    rng = np.random.default_rng(1)
    q = rng.uniform(robot.joint_limits[:, 0], robot.joint_limits[:, 1], (50, 6))
    J = pinmodel.jacobian(model, frame, q)  # independent Jacobian
    for L in (DEFAULT_LENGTH_SCALE_M, 0.4):
        scaled = J * np.r_[1, 1, 1, L, L, L][None, :, None]
        expected = np.linalg.svd(scaled, compute_uv=False)[:, -1]
        np.testing.assert_allclose(margins(robot, q, length_scale_m=L)["sigma_min"], expected, rtol=1e-9, atol=1e-12)


def test_joint_limit_margin_is_signed_and_vectorised():
    robot = get_robot("irb1400")
    q = np.zeros((3, 6))
    q[1, 0] = 175 * D  # 5 deg beyond +170
    q[2, 5] = -299 * D
    m = margins(robot, q)
    assert m["joint_limit_deg"].shape == (3, 6)
    assert m["wrist_deg"].shape == (3,)
    assert m["joint_limit_deg"][1, 0] == pytest.approx(-5)
    assert m["joint_limit_deg"][2, 5] == pytest.approx(1)


def test_bad_length_scale_is_refused():
    with pytest.raises(ValueError):
        margins(get_robot("irb1400"), np.zeros(6), length_scale_m=0.0)


def _near_singular_configurations(robot, rng, n):
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    q = rng.uniform(lo, hi, (n, 6)) * 0.9
    third = n // 3
    q[:third, 4] = rng.normal(0.0, 0.05, third)  # near the wrist singularity
    q[third : 2 * third, 2] = -robot.geometry.forearm_angle * robot.joint_signs[2] + rng.normal(0.0, 0.05, third)
    return q


@pytest.mark.parametrize("name", list_robots())
def test_sigma_floor_skips_only_values_above_it(name):
    robot = get_robot(name)
    rng = np.random.default_rng(4)
    q = _near_singular_configurations(robot, rng, 3000)
    exact = margins(robot, q)["sigma_min"]
    floor = rng.uniform(-0.01, 0.08, len(q))
    floor[:50] = exact[:50]  # exactly on the floor: must be computed
    floored = margins(robot, q, sigma_floor=lambda table: floor)["sigma_min"]
    skipped = np.isinf(floored)
    assert 0.2 < skipped.mean() < 0.98  # the floor does skip work, and not everywhere
    assert not skipped[:50].any()
    assert np.all(exact[skipped] > floor[skipped])  # skipped only where sigma_min is above the floor
    np.testing.assert_array_equal(floored[~skipped], exact[~skipped])  # elsewhere the SVD's very numbers


@pytest.mark.parametrize("name", list_robots())
def test_capped_score_is_the_capped_full_score_bit_for_bit(name):
    from cad2robot.api import load_cell
    from compiler.constraints import score_function

    cell = load_cell(name)  # the shipped cells' [targets.<name>] tables need the targets' schemas

    robot = cell.robot
    settings = cell.settings
    q = _near_singular_configurations(robot, np.random.default_rng(5), 3000)
    full = score_function(robot, settings)(q)
    np.testing.assert_array_equal(score_function(robot, settings, cap=2.0)(q), np.minimum(full, 2.0))


@pytest.mark.parametrize("name", list_robots())
def test_sigma_runs_keep_each_runs_minimum_and_every_low_value(name):
    robot = get_robot(name)
    rng = np.random.default_rng(6)
    # smooth runs, as along a path: a random walk in joint space, some through the wrist singularity
    steps = rng.normal(0.0, 0.01, (4000, 6))
    q = np.cumsum(steps, axis=0) + rng.uniform(-0.5, 0.5, 6)
    q[1000:1400, 4] = np.linspace(-0.1, 0.1, 400)
    run = np.repeat(np.arange(40), 100)
    run[2000:2100] = -1  # not needed
    exact = margins(robot, q)["sigma_min"]
    least = 0.02
    got = margins(robot, q, sigma_runs=(run, least))["sigma_min"]
    computed = np.isfinite(got)
    np.testing.assert_array_equal(got[computed], exact[computed])  # the SVD's very numbers
    assert not computed[run == -1].any()
    assert computed[(run >= 0) & (exact < least)].all()  # every low value is there
    for r in range(40):
        if r == 20:
            continue
        in_run = run == r
        assert got[in_run].min() == exact[in_run].min()  # and each run's minimum
    assert computed[run >= 0].mean() < 0.5  # while most of the SVDs are skipped
