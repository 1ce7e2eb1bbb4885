"""Each documented threshold at exactly its value, a hair under and a hair over, so that a `<`
written as `<=` (or the other way) fails a test.

- DXF arbitrary axis algorithm (DXF Reference): Wy x N when |Nx| < 1/64 and |Ny| < 1/64, else Wz x N;
- the margins (wrist, shoulder, elbow, sigma_min, joint-limit distance): a value below the cell's
  threshold fails, the threshold itself passes (docs/cell.md [thresholds]);
- the joint-speed and -acceleration ratios: above the allowed share (plus its 0.1 % rounding) fails;
- the robot's joint range is closed: exactly at a limit is inside.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from compiler import constraints
from compiler.constraints import MarginTable, PathContext, TrajectoryContext
from compiler.records import Location
from compiler.robot.description import get_robot
from compiler.cell.settings import PlanSettings
from importers.dxf import read_dxf
from importers.dxf.entities import ocs_matrix
from support.dxftext import dxf, mm_header, pairs

EDGE = 1.0 / 64.0
NZ = math.sqrt(1.0 - EDGE * EDGE)  # (1/64, 0, NZ) has length exactly 1.0 in floating point
UNDER, OVER = float(np.nextafter(EDGE, 0.0)), float(np.nextafter(EDGE, 1.0))


def wy_axis(n):
    ax = np.cross([0.0, 1.0, 0.0], n)
    return ax / np.linalg.norm(ax)


def wz_axis(n):
    ax = np.cross([0.0, 0.0, 1.0], n)
    return ax / np.linalg.norm(ax)


def test_the_normal_is_exactly_on_the_edge():
    n = np.array([EDGE, 0.0, NZ])
    assert float(np.linalg.norm(n)) == 1.0 and (n / np.linalg.norm(n))[0] == EDGE
    assert UNDER < EDGE < OVER


@pytest.mark.parametrize("which", [0, 1])
@pytest.mark.parametrize("value, rule", [(UNDER, "wy"), (EDGE, "wz"), (OVER, "wz"), (-UNDER, "wy"), (-EDGE, "wz")])
def test_arbitrary_axis_rule_at_one_sixty_fourth(which, value, rule):
    n = np.zeros(3)
    n[which], n[2] = value, NZ
    expected = wy_axis(n) if rule == "wy" else wz_axis(n)
    M = ocs_matrix(*n)
    np.testing.assert_allclose(M[:, 0], expected, atol=1e-15)
    np.testing.assert_allclose(M[:, 2], n / np.linalg.norm(n), atol=1e-15)


@pytest.mark.parametrize("value, rule", [(UNDER, "wy"), (EDGE, "wz"), (OVER, "wz")])
def test_arbitrary_axis_rule_through_the_reader(tmp_path, value, rule):
    # a unit circle at the OCS origin starts at the OCS x axis Ax (scaled by the drawing's mm)
    n = np.array([value, 0.0, NZ])
    path = tmp_path / "c.dxf"
    path.write_text(dxf(pairs(0, "CIRCLE", 8, "0", 10, 0, 20, 0, 30, 0, 40, 1, 210, repr(value), 220, 0, 230, repr(NZ)),
                        header=mm_header()))
    start = read_dxf(path).curves[0].primitive.start
    np.testing.assert_allclose(start, wy_axis(n) if rule == "wy" else wz_axis(n), atol=1e-12)


# --------------------------------------------------------------------------------- margins


def _locate(k: int) -> Location:
    return Location(1, 1, "weld", "WELD", 1, float(k), f"sample {k}")


def _margin_context(robot, settings, key: str, values: np.ndarray) -> PathContext:
    n = len(values)
    far = {"wrist_deg": 90.0, "shoulder_mm": 1e4, "elbow_deg": 90.0, "sigma_min": 1.0, "joint_limit_deg": 90.0}
    table = {k: np.full(n, v) for k, v in far.items()}
    table[key] = np.asarray(values, float)
    return PathContext(robot, settings, np.zeros((n, 6)), np.arange(n, dtype=float), np.full(n, 0.01),
                       np.ones(n, bool), margins=MarginTable(**table))


MARGINS = ["wrist", "shoulder", "elbow", "sigma_min", "joint_limit"]


@pytest.mark.parametrize("name", MARGINS)
def test_a_margin_exactly_at_its_threshold_passes_and_a_hair_under_fails(name):
    robot = get_robot("irb1400")
    settings = PlanSettings()
    check = constraints.by_name(name)
    threshold = check.threshold(settings)
    assert threshold > 0
    values = np.array([threshold, float(np.nextafter(threshold, np.inf)), float(np.nextafter(threshold, -np.inf))])
    failures, _ = check.check(_margin_context(robot, settings, check.margin_key, values), _locate)
    assert [f.distance_mm for f in failures] == [2.0], (name, failures)
    # the configuration search's score: exactly 1 at the threshold (>= 1 passes)
    assert values[0] / threshold == 1.0


def test_margin_thresholds_are_the_documented_defaults():
    settings = PlanSettings()
    deg, mm = math.pi / 180, 1e-3
    assert settings.threshold("wrist") == pytest.approx(10 * deg)
    assert settings.threshold("shoulder") == pytest.approx(50 * mm)
    assert settings.threshold("elbow") == pytest.approx(5 * deg)
    assert settings.threshold("sigma_min") == pytest.approx(0.02)
    assert settings.threshold("joint_limit") == pytest.approx(2 * deg)


def test_joint_limit_margin_at_exactly_the_margin_from_each_limit():
    """margins(): the distance to the nearer limit, from the lower and from the upper side."""
    from compiler.robot.margins import margins

    robot = get_robot("irb1400")
    lo, hi = robot.joint_limits.T
    q = np.zeros(6)
    q[2] = lo[2]  # axis 3 exactly at its lower limit (-65 deg): distance 0, not -0 or the upper one
    m = margins(robot, q)["joint_limit_deg"]
    assert m[2] == 0.0
    q[2] = hi[2]
    assert margins(robot, q)["joint_limit_deg"][2] == 0.0
    q[2] = float(np.nextafter(lo[2], -np.inf))
    assert margins(robot, q)["joint_limit_deg"][2] < 0.0


@pytest.mark.parametrize("name, field, limits", [("joint_velocity", "qd", "velocity_limits"),
                                                  ("joint_acceleration", "qdd", "acceleration_limits")])
def test_a_joint_ratio_exactly_at_the_allowed_share_passes_and_a_hair_over_fails(name, field, limits):
    robot = get_robot("irb1400")
    settings = PlanSettings()
    check = constraints.by_name(name)
    threshold = check.threshold(settings)
    allowed = threshold + check.tolerance  # the documented 0.1 % for the sampling's rounding
    assert check.tolerance == pytest.approx(1e-3)
    ctx = TrajectoryContext(robot, settings, np.zeros((3, 6)), np.zeros((3, 6)))
    values = np.array([allowed, float(np.nextafter(allowed, np.inf)), float(np.nextafter(allowed, -np.inf))])
    assert list(check.violations(ctx, values, threshold)) == [False, True, False]
    # and the ratio itself is |value| / limit per axis, the largest axis counting
    data = np.zeros((1, 6))
    data[0, 3] = -2.0 * getattr(robot, limits)[3]
    ctx = TrajectoryContext(robot, settings, data if field == "qd" else np.zeros((1, 6)),
                            data if field == "qdd" else np.zeros((1, 6)))
    assert check.values(ctx)[0] == pytest.approx(2.0)


def test_the_joint_range_is_closed():
    robot = get_robot("irb1400")
    lo, hi = robot.joint_limits.T
    assert robot.within_limits(lo) and robot.within_limits(hi)
    for k in range(6):
        below, above = lo.copy(), hi.copy()
        below[k] = np.nextafter(lo[k], -np.inf)
        above[k] = np.nextafter(hi[k], np.inf)
        assert not robot.within_limits(below) and not robot.within_limits(above)
