"""ABB confdata and Yaskawa RCONF on hand-checked configurations, negative quadrants included."""

from __future__ import annotations

import numpy as np
import pytest

from compiler.robot.confdata import abb_confdata, quadrant, yaskawa_rconf
from compiler.robot.description import get_robot

D = np.pi / 180


def deg(*values):
    return np.array(values, dtype=float) * D


@pytest.mark.parametrize(
    "angle_deg, expected",
    [(0, 0), (45, 0), (89.9, 0), (90, 1), (179.9, 1), (180, 2), (270, 3), (300, 3),
     (-0.1, -1), (-90, -1), (-90.1, -2), (-180, -2), (-180.1, -3), (-300, -4)],
)
def test_quadrants_cover_n_times_90_to_the_next(angle_deg, expected):
    assert quadrant(angle_deg * D) == expected


def test_quadrant_boundaries_survive_rounding():
    assert quadrant(np.pi / 2 - 1e-12) == 1  # 90 deg that IK returned a hair short
    assert quadrant(-np.pi / 2 + 1e-12) == -1


def test_confdata_at_zeros():
    assert abb_confdata(get_robot("irb1400"), np.zeros(6)) == (0, 0, 0, 0)


def test_confdata_negative_quadrants_irb1400():
    robot = get_robot("irb1400")
    # arm in front, elbow up, axis 5 positive: cfx 0
    assert abb_confdata(robot, deg(-30, 0, 0, -100, 30, 200)) == (-1, -2, 2, 0)
    # axis 5 negative: cfx bit 0
    assert abb_confdata(robot, deg(100, 10, 5, 120, -30, -250)) == (1, 1, -3, 1)


def test_confdata_arm_over_the_back_irb1400():
    robot = get_robot("irb1400")
    # lower arm leaned back 70 deg, forearm raised 65 deg: wrist centre x = 0.15 - 0.564 -
    # 0.72*0.707 - 0.12*0.707 = -1.0 m, behind axis 1; gamma = -65 + 80.5 deg > 0: in front
    # of the lower arm
    q = deg(0, -70, -65, 0, 20, 0)
    assert robot.wrist_center(q)[0] < 0
    assert abb_confdata(robot, q) == (0, 0, 0, 4)
    assert abb_confdata(robot, deg(0, -70, -65, 0, -20, 0)) == (0, 0, 0, 5)


def test_confdata_behind_the_lower_arm_irb140():
    robot = get_robot("irb140")  # no elbow offset: the stretched arm is at axis 3 = -90 deg
    # axis 3 -120 deg: forearm folded back past the lower arm's line; with axis 2 at 40 deg the
    # wrist centre is at x = 0.07 + 0.36 sin 40 + 0.38 cos(-80) = 0.367 m: in front of axis 1
    assert abb_confdata(robot, deg(0, 40, -120, 0, 30, 0)) == (0, 0, 0, 2)
    # axis 2 at 0: x = 0.07 + 0.38 cos(-120) = -0.12 m: behind axis 1 too
    assert abb_confdata(robot, deg(0, 0, -120, 0, 30, 0)) == (0, 0, 0, 6)
    assert abb_confdata(robot, deg(0, 0, -120, 0, -30, 0)) == (0, 0, 0, 7)


def test_cfx_is_the_ik_branch():
    robot = get_robot("irb140")
    rng = np.random.default_rng(0)
    q = rng.uniform(robot.joint_limits[:, 0], robot.joint_limits[:, 1], (2000, 6))
    Q = robot.ik(robot.fk(q))
    for b in range(8):
        ok = ~np.isnan(Q[:, b, 0])
        conf = abb_confdata(robot, Q[ok, b])
        assert conf.shape == (ok.sum(), 4)
        assert np.all(conf[:, 3] == b)


def test_confdata_refuses_nan():
    with pytest.raises(ValueError):
        abb_confdata(get_robot("irb1400"), np.full(6, np.nan))


# ----------------------------------------------------------------------------------- Yaskawa


def test_rconf_at_zeros():
    assert yaskawa_rconf(get_robot("hp6"), np.zeros(6)) == (0, 0, 0, 0, 0, 0, 0, 0)


@pytest.mark.parametrize(
    "r_deg, flip_field",
    [(0, 0), (90, 0), (90.5, 1), (120, 1), (180, 1), (-89, 0), (-90, 1), (-120, 1), (-180, 1)],
)
def test_rconf_flip_by_r_axis_position(r_deg, flip_field):
    # NX100 manual: flip for -90 < R <= 90, no flip for 90 < R <= 270 and -270 < R <= -90
    assert yaskawa_rconf(get_robot("hp6"), deg(0, 0, 0, r_deg, 30, 0))[0] == flip_field


def test_rconf_half_turn_fields_are_never_negative():
    robot = get_robot("hp6")
    assert yaskawa_rconf(robot, deg(-170, 0, 0, 0, 30, -200)) == (0, 0, 0, 0, 1, 0, 0, 0)
    assert yaskawa_rconf(robot, deg(170, 0, 0, 0, 30, 200)) == (0, 0, 0, 0, 1, 0, 0, 0)
    assert yaskawa_rconf(robot, deg(0, 0, 0, 0, 30, -179)) == (0, 0, 0, 0, 0, 0, 0, 0)
    assert yaskawa_rconf(robot, deg(0, 0, 0, 180, 30, 0))[3] == 1
    assert yaskawa_rconf(robot, deg(0, 0, 0, -180, 30, 0))[3] == 1


def test_rconf_lower_arm():
    robot = get_robot("hp6")
    # L 60 deg forward, U 120 deg up: forearm gamma = -120 + 76.4 deg < 0; elbow at
    # (0.494, 0.285) m from the L axis, wrist centre at (0.679, 0.917): elbow below the line
    assert yaskawa_rconf(robot, deg(0, 60, 120, 0, 30, 0)) == (0, 1, 0, 0, 0, 0, 0, 0)


def test_rconf_rear():
    robot = get_robot("hp6")
    # L leaned back 60 deg, U 60 deg: wrist centre 0.80 m behind the S axis, elbow at
    # (-0.494, 0.285) below the line to the wrist centre (-0.948, 0.762)
    q = deg(0, -60, 60, 0, 30, 0)
    assert robot.wrist_center(q)[0] < 0
    assert yaskawa_rconf(robot, q) == (0, 1, 1, 0, 0, 0, 0, 0)
    # U -30 deg instead: the forearm points forward-up, the wrist centre comes 0.13 m in front
    # of the S axis (x = 0.15 - 0.494 + 0.554 - 0.078): front, elbow up
    assert yaskawa_rconf(robot, deg(0, -60, -30, 0, 30, 0))[1:3] == (0, 0)


def test_rconf_arm_fields_change_only_at_singularities():
    robot = get_robot("hp6")
    # sweep L with U fixed: the wrist centre passes over the L axis (no singularity) but not
    # over the S axis: m and n must not change
    L = np.linspace(-68, -40, 57)
    q = np.stack([np.zeros_like(L), L, np.full_like(L, -30), 0 * L, 30 + 0 * L, 0 * L], -1) * D
    wc = robot.wrist_center(q)
    assert wc[:, 0].min() > 0 and (wc[:, 0] - 0.15).min() < 0 < (wc[:, 0] - 0.15).max()
    assert np.all(yaskawa_rconf(robot, q)[:, 1:3] == 0)


def test_rconf_vectorised_matches_single():
    robot = get_robot("hp6")
    rng = np.random.default_rng(3)
    q = rng.uniform(robot.joint_limits[:, 0], robot.joint_limits[:, 1], (50, 6))
    batch = yaskawa_rconf(robot, q)
    assert batch.shape == (50, 8) and batch.min() >= 0
    for k in range(50):
        assert tuple(batch[k]) == yaskawa_rconf(robot, q[k])


# ----------------------------------------------------------------------------------- in words


def test_configuration_texts_abb_by_hand():
    from compiler.robot.confdata import configuration_texts

    robot = get_robot("irb1400")
    q = np.stack([deg(0, 0, 0, 0, 30, 0), deg(100, 10, 5, 120, -30, -250), deg(0, -70, -65, 0, -20, 0)])
    assert configuration_texts(robot, q) == [
        "branch 0 (front, elbow up, no flip) confdata [0,0,0,0]",
        "branch 1 (front, elbow up, flip) confdata [1,1,-3,1]",
        "branch 5 (back, elbow up, flip) confdata [0,0,0,5]",  # wrist centre behind axis 1
    ]
    # the ARLA robot is an ABB arm as well: the same four numbers
    assert configuration_texts(get_robot("irb1500"), q[1]) == ["branch 1 (front, elbow up, flip) confdata [1,1,-3,1]"]
    # IRB 140, forearm folded back past the lower arm's line: elbow down
    assert configuration_texts(get_robot("irb140"), deg(0, 0, -120, 0, -30, 0)) == [
        "branch 7 (back, elbow down, flip) confdata [0,0,0,7]"
    ]


def test_configuration_texts_yaskawa_by_hand():
    from compiler.robot.confdata import configuration_texts

    robot = get_robot("hp6")
    q = np.stack([deg(0, 0, 0, 0, 30, 0), deg(0, -60, 60, 0, 30, 0), deg(170, 0, 0, 120, -30, 200)])
    assert configuration_texts(robot, q) == [
        "branch 0 (front, elbow up, no flip) RCONF 0,0,0,0,0,0,0,0",
        # L leaned back, U up: wrist centre behind the S axis. The branch's words are the model's
        # (gamma = -60 + 76.4 deg > 0: elbow up); RCONF's m looks from the side the arm faces,
        # the rear, where the elbow is below the line to the wrist centre (test_rconf_rear)
        "branch 4 (back, elbow up, no flip) RCONF 0,1,1,0,0,0,0,0",
        # R 120 deg: no flip; T 200 deg: beyond a half turn; B negative: the branch's flip bit
        "branch 1 (front, elbow up, flip) RCONF 1,0,0,0,1,0,0,0",
    ]


def test_configuration_texts_follow_the_robots_convention_not_its_vendor():
    import dataclasses

    from compiler.robot.confdata import configuration_texts
    from compiler.errors import CellError

    robot = get_robot("irb1400")
    q = deg(0, 0, 0, 0, 30, 0)
    bare = dataclasses.replace(robot, config_convention="none")
    assert configuration_texts(bare, q) == ["branch 0 (front, elbow up, no flip)"]
    as_rconf = dataclasses.replace(robot, config_convention="yaskawa_rconf")
    assert configuration_texts(as_rconf, q) == ["branch 0 (front, elbow up, no flip) RCONF 0,0,0,0,0,0,0,0"]
    assert configuration_texts(robot, np.empty((0, 6))) == []
    with pytest.raises(CellError, match="config_convention"):
        dataclasses.replace(robot, config_convention="kuka_status")
