"""Near-degenerate geometry never crashes: it plans, or it is a located project error.

Issue 12, item 1. Drawings as CAD programs make them (tests/support/degenerate.py): kinks of
0-2 deg between two LINEs, gaps of 0-2x the join tolerance, LWPOLYLINE bulges within 1e-4 of the
values CAD files round to, segments down to 1e-6 mm. Before the fixes, a kink of 0.001-0.01 deg or
a bulge of -0.4142 gave TOPP-RA warnings and then `ValueError: cannot convert float NaN to integer`
in the trajectory sampling, and a gap just over the join tolerance "toppra found no timing": TOPP-RA
fails on joint moves under about 1e-4 rad when the path parameter is scaled to [0, 1]
(compiler/motion/timing.py). The oracle for the timing: the closed-form bang-bang time of a straight move
and the limits themselves, checked on a dense resampling.
"""

from __future__ import annotations

import logging
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st

import cad2robot
from cad2robot.core.errors import Cad2RobotError
from compiler.errors import PlanningError
from compiler.motion.timing import ConstantAccelerationMove, toppra_move
from support import degenerate as dg

ROBOTS = ("irb1400", "irb140", "hp6", "irb1500")
# CI-sized: few examples (CAD2ROBOT_PROPERTY_EXAMPLES for a longer hunt), derandomised (the same
# cases every run), no example database; a shrink runs only when a case fails
CI = settings(max_examples=int(os.environ.get("CAD2ROBOT_PROPERTY_EXAMPLES", "10")), deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
              phases=[Phase.explicit, Phase.generate, Phase.shrink])

_cells: dict = {}


def _cell(robot):
    if robot not in _cells:
        _cells[robot] = cad2robot.load_cell(robot)
    return _cells[robot]


def plans_or_located_error(dxf, robot, tmp_path_factory) -> str:
    """Plan the drawing (and emit its program); 'planned', or the located error's text. Anything
    that is not a Cad2RobotError propagates and fails the test."""
    path = tmp_path_factory.mktemp("degenerate") / "d.dxf"
    dxf.write(path)
    logging.disable(logging.WARNING)  # TOPP-RA's own log lines on badly conditioned moves
    try:
        program = cad2robot.load(path)
        planned = cad2robot.plan(program, _cell(robot))
        files = cad2robot.emit(planned)
    except Cad2RobotError as error:
        text = str(error)
        # located: the file, or for a failed check every failure with its place
        if isinstance(error, PlanningError) and error.failures:
            assert all(f.message and (f.path is not None or "joint move" in f.message) for f in error.failures), text
        else:
            assert error.file == str(path) or str(path) in text, text
        return text
    finally:
        logging.disable(logging.NOTSET)
    assert files and np.all(np.isfinite(planned.trajectory.q)) and np.all(np.isfinite(planned.trajectory.t))
    assert planned.report.cycle_time_s > 0
    return "planned"


@CI
@given(kink=st.floats(0.0, 2.0), zone=st.sampled_from([0, 1, 5]), drawn=st.booleans(), robot=st.sampled_from(ROBOTS),
       heading=st.floats(-20.0, 20.0))
@example(kink=0.005, zone=0, drawn=False, robot="irb1400", heading=0.0)  # the reported crash
@example(kink=0.001, zone=0, drawn=True, robot="hp6", heading=0.0)
@example(kink=1.0000001, zone=1, drawn=False, robot="irb140", heading=0.0)  # just over corner_deg
def test_a_kink_between_two_lines_plans(kink, zone, drawn, robot, heading, tmp_path_factory):
    outcome = plans_or_located_error(dg.kinked_lines(kink, zone=zone, drawn_approach=drawn, heading_deg=heading),
                                     robot, tmp_path_factory)
    assert outcome == "planned"  # nothing here is out of reach: a kink of 2 deg or less must plan


@CI
@given(gap=st.floats(0.0, 2.0 * dg.JOIN_TOL_MM), kink=st.sampled_from([0.0, 0.005, 0.5, 1.5]),
       zone=st.sampled_from([0, 1]), robot=st.sampled_from(ROBOTS))
@example(gap=0.011, kink=0.0, zone=1, robot="irb1400")  # two paths 0.011 mm apart: a joint move of ~1e-6 rad
@example(gap=0.0099, kink=0.0, zone=0, robot="hp6")  # just within the tolerance: one path
def test_a_gap_near_the_join_tolerance_plans(gap, kink, zone, robot, tmp_path_factory):
    outcome = plans_or_located_error(dg.kinked_lines(kink, zone=zone, gap_mm=gap), robot, tmp_path_factory)
    assert outcome == "planned"


@CI
@given(bulge=st.sampled_from(dg.COMMON_BULGES).flatmap(lambda b: st.floats(b - 1e-4, b + 1e-4)),
       zone=st.sampled_from([0, 1]), robot=st.sampled_from(ROBOTS))
@example(bulge=-0.4142, zone=0, robot="irb1400")  # the reported crash: a quarter arc as CAD files store it
@example(bulge=0.4142, zone=0, robot="hp6")
@example(bulge=1.0, zone=1, robot="irb140")
def test_a_rounded_bulge_plans_or_is_a_located_error(bulge, zone, robot, tmp_path_factory):
    plans_or_located_error(dg.bulged_polyline(bulge, zone=zone), robot, tmp_path_factory)


@CI
@given(length=st.floats(-6.0, 0.0).map(lambda e: 10.0**e), where=st.sampled_from(["between", "end", "polyline", "alone"]),
       robot=st.sampled_from(ROBOTS))
@example(length=1e-6, where="between", robot="irb1400")
@example(length=1e-6, where="polyline", robot="hp6")
@example(length=0.0105, where="between", robot="irb140")  # just over the join tolerance: a real piece
@example(length=1e-6, where="alone", robot="irb1500")
def test_a_short_segment_plans_or_is_a_located_error(length, where, robot, tmp_path_factory):
    outcome = plans_or_located_error(dg.short_segment(length, where=where), robot, tmp_path_factory)
    if where == "alone" and length <= dg.JOIN_TOL_MM:
        # the only weld is shorter than the join tolerance: left out with a warning, then nothing to weld
        assert "no weld path" in outcome
    elif where != "alone":
        assert outcome == "planned"


# ---- the time law itself: finite, within the limits, time-optimal on straight moves -----------------

V = np.array([2.0, 2.0, 2.5, 6.0, 6.0, 7.0])
A = np.array([10.0, 10.0, 12.0, 30.0, 30.0, 40.0])


def _bang_bang_time(q_a, q_b, v, a):
    """Minimum rest-to-rest time of a straight joint move: the path speed s_dot (joint distance per
    s) is bounded by min v_i / |u_i| and its acceleration by min a_i / |u_i|, u the unit direction."""
    d = np.asarray(q_b) - np.asarray(q_a)
    length = float(np.linalg.norm(d))
    u = np.abs(d) / length
    with np.errstate(divide="ignore"):
        vmax, amax = float(np.min(v / u)), float(np.min(a / u))
    if length <= vmax * vmax / amax:
        return 2.0 * math.sqrt(length / amax)
    return length / vmax + vmax / amax


def _within_limits(move, v, a, way):
    t = np.linspace(0.0, move.duration, 4001)
    q, qd, qdd = move.evaluate(t)
    np.testing.assert_allclose(q[0], way[0], atol=1e-12)
    np.testing.assert_allclose(q[-1], way[-1], atol=1e-9)
    assert np.all(np.abs(qd) <= v * (1 + 1e-6)) and np.all(np.abs(qdd) <= a * (1 + 1e-6))


@pytest.mark.parametrize("size", [1e-9, 1e-7, 1e-6, 1e-5, 3e-5, 1e-4, 1e-2, 1.0])
def test_a_straight_joint_move_of_any_size_is_timed_optimally(size):
    rng = np.random.default_rng(int(-math.log10(size) * 10))
    q_a = rng.normal(size=6)
    q_b = q_a + rng.normal(size=6) * size
    move = toppra_move(np.stack([q_a, q_b]), V, A)
    assert math.isfinite(move.duration)
    _within_limits(move, V, A, [q_a, q_b])
    # TOPP-RA's constant-acceleration grid of 11 points is optimal up to its grid
    assert move.duration == pytest.approx(_bang_bang_time(q_a, q_b, V, A), rel=0.02)


@given(size=st.floats(-11.0, 0.5).map(lambda e: 10.0**e), n=st.integers(2, 7), seed=st.integers(0, 2**16))
@settings(max_examples=40, deadline=None, derandomize=True, database=None)
def test_every_joint_move_gets_a_finite_timing_within_the_limits(size, n, seed):
    # random walks of n waypoints: curved, badly conditioned joint paths such as a reorientation
    # at a corner of a few thousandths of a degree gives
    rng = np.random.default_rng(seed)
    way = rng.normal(size=6) + np.cumsum(rng.normal(size=(n, 6)) * size, axis=0)
    logging.disable(logging.WARNING)
    try:
        move = toppra_move(way, V, A)
    finally:
        logging.disable(logging.NOTSET)
    assert math.isfinite(move.duration) and move.duration >= 0
    if move.trajectory is None:
        return
    if isinstance(move.trajectory, ConstantAccelerationMove) or len(way) == 2:
        _within_limits(move, V, A, way)
    else:
        # TOPP-RA holds the limits on its grid (with a reserve for between the points); on a random
        # walk the planner's trajectory checks are what catch more: here, ends and finiteness
        q, qd, qdd = move.evaluate(np.linspace(0.0, move.duration, 501))
        assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(qdd))
        np.testing.assert_allclose(q[[0, -1]], way[[0, -1]], atol=1e-9)


def test_the_fallback_time_law_holds_the_limits_and_ends_at_rest():
    import toppra

    way = np.array([[0.0] * 6, [1e-5, 0, 0, 0, 0, 0], [1e-5, 2e-5, 0, 0, 0, 1e-5]])
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(way, axis=0), axis=1))])
    move = ConstantAccelerationMove(toppra.SplineInterpolator(ss, way), float(ss[-1]), V, A)
    t = np.linspace(0.0, move.duration, 2001)
    q, qd, qdd = move(t), move(t, 1), move(t, 2)
    np.testing.assert_allclose(q[[0, -1]], way[[0, -1]], atol=1e-15)
    assert np.all(np.abs(qd) <= V) and np.all(np.abs(qdd) <= A * (1 + 1e-9))
    np.testing.assert_allclose(qd[[0, -1]], 0.0, atol=1e-12)
