"""Time laws: TCP speed profiles with short ramps, the quintic baseline, toppra joint moves (hand-computed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compiler.motion.timing import quintic_time, speed_profile, toppra_move


def test_speed_profile_single_weld_with_1_mm_ramps():
    v = 0.010
    prof = speed_profile([0.100], [v], [v * v / (2 * 0.001)])
    # 1 mm up in 0.2 s, 98 mm at 10 mm/s, 1 mm down in 0.2 s
    assert prof.duration == pytest.approx(0.2 + 9.8 + 0.2)
    s, sd, sdd = prof.evaluate(np.array([0.0, 0.1, 0.2, 5.0, prof.duration]))
    assert s == pytest.approx([0.0, 0.00025, 0.001, 0.001 + 0.048, 0.100])
    assert sd[3] == pytest.approx(v) and sd[-1] == pytest.approx(0.0, abs=1e-12)


def test_speed_profile_fast_approach_into_a_slow_weld_without_a_stop():
    prof = speed_profile([0.050, 0.100], [0.100, 0.010], [2.0, 0.05])
    # the weld starts at its own speed: the approach slows down within its last mm
    t = np.linspace(0, prof.duration, 20001)
    s, sd, _ = prof.evaluate(t)
    weld = (s > 0.0501) & (s < 0.149)
    assert np.allclose(sd[weld], 0.010)
    at_join = np.argmin(np.abs(s - 0.050))
    assert sd[at_join] == pytest.approx(0.010, rel=0.1)


def test_speed_profile_short_stretch_is_triangular():
    prof = speed_profile([0.0005], [0.010], [0.05])
    # peak v^2 = a L: peak 5 mm/s, up and down 0.1 s each
    assert prof.duration == pytest.approx(2 * math.sqrt(0.0005 / 0.05))


def test_quintic_baseline_time():
    vmax, amax = np.full(6, 1.0), np.full(6, 1.0)
    d = np.array([1.0, 0, 0, 0, 0, 0])
    # max(15/8 * 1 / 1, sqrt(10/sqrt 3 * 1 / 1))
    assert quintic_time(np.zeros(6), d, vmax, amax) == pytest.approx(max(1.875, math.sqrt(10 / math.sqrt(3))))


def test_toppra_joint_move_is_the_trapezoid_and_beats_the_quintic():
    vmax, amax = np.full(6, 2.0), np.full(6, 5.0)
    q_b = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 2.0])
    move = toppra_move(np.stack([np.zeros(6), q_b]), vmax, amax)
    # 0.4 s up to 2 rad/s (0.4 rad), 0.6 s cruise (1.2 rad), 0.4 s down
    assert move.duration == pytest.approx(1.4, rel=1e-3)
    assert move.duration < move.quintic_s
    t = np.linspace(0, move.duration, 500)
    q, qd, qdd = move.evaluate(t)
    assert np.allclose(q[0], 0) and np.allclose(q[-1], q_b, atol=1e-6)
    assert np.abs(qd).max() <= 2.0 * (1 + 1e-6) and np.abs(qdd).max() <= 5.0 * (1 + 1e-6)


@pytest.mark.parametrize("waypoints", [
    np.array([[0.0, 0.1, -0.2, 0.0, 0.3, 1.0], [0.5, -0.4, 0.3, 1.2, -0.2, -2.0]]),
    np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.3, 0.1, -0.1, 0.5, 0.2, 0.4], [0.4, 0.5, 0.2, 0.1, 0.6, 1.5],
              [0.2, 0.9, 0.1, -0.4, 0.3, 2.0]]),
])
def test_joint_move_evaluates_exactly_what_toppra_gives(waypoints):
    # JointMove.evaluate replaces toppra's per-sample Python loop: the numbers must stay toppra's, bit for bit
    vmax, amax = np.array([2.0, 2.0, 2.5, 5.0, 5.0, 6.0]), np.array([8.0, 8.0, 9.0, 20.0, 20.0, 25.0])
    move = toppra_move(waypoints, vmax, amax)
    t = np.concatenate([np.linspace(0.0, move.duration, 20001), move.trajectory._ts, [move.duration]])
    t = np.clip(np.sort(t), 0.0, move.duration)
    q, qd, qdd = move.evaluate(t)
    np.testing.assert_array_equal(q, move.trajectory(t))
    np.testing.assert_array_equal(qd, move.trajectory(t, 1))
    np.testing.assert_array_equal(qdd, move.trajectory(t, 2))


def test_joint_line_gives_the_bits_of_toppras_spline_through_two_waypoints():
    """The two-waypoint path toppra_move builds itself (JointLine) against toppra's own SplineInterpolator:
    every value and derivative at grid points, in between, beyond the ends and at a scalar, bit for bit."""
    import toppra

    from compiler.motion.timing import JointLine

    rng = np.random.default_rng(11)
    for trial in range(300):
        a = rng.normal(size=6) * rng.choice([1e-6, 1.0, 3.0])
        b = a + rng.normal(size=6) * rng.choice([1e-7, 0.1, 2.0])
        if trial % 5 == 0:
            b = a.copy()
            b[trial % 6] += 1e-9  # a tiny move of one axis: the others' slopes are exactly zero
        length = float(np.linalg.norm(b - a))
        ss, way = np.array([0.0, length]), np.stack([a, b])
        mine, theirs = JointLine(ss, way), toppra.SplineInterpolator(ss, way)
        s = np.concatenate([np.linspace(0.0, length, 11), rng.uniform(-0.1 * length, 1.1 * length, 7)])
        for order in (0, 1, 2):
            got, want = mine(s, order), theirs(s, order)
            assert got.shape == want.shape
            assert np.array_equal(got, want) and np.array_equal(np.signbit(got), np.signbit(want))
            assert np.array_equal(mine(s[4], order), theirs(s[4], order))
        assert mine.dof == theirs.dof == 6
        assert np.array_equal(mine.path_interval, theirs.path_interval)


def test_toppra_is_imported_without_matplotlib_and_still_finds_pyplot_on_use():
    """compiler.motion.timing keeps matplotlib out of a compile (toppra imports pyplot only to plot); the
    stand-ins leave sys.modules, and toppra's plt is the real pyplot once used."""
    import subprocess
    import sys

    code = ("import sys, compiler.planner; assert 'matplotlib' not in sys.modules, 'matplotlib imported'; "
            "import toppra.parametrizer as p; import matplotlib.pyplot as plt; "
            "assert p.plt.plot is plt.plot; assert sys.modules['matplotlib'].__file__; print('ok')")
    try:
        import matplotlib  # noqa: F401  (toppra needs it installed; the check is that it is not imported)
    except ImportError:
        pytest.skip("matplotlib is not installed")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr
