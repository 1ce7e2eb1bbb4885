"""Confdata and RCONF against a table of joint vectors whose numbers were worked out by hand.

The table is the oracle: both compiler/robot/confdata.py and the read-back's independent oracle
(tests/support/config_oracle.py) must give every row. Quadrant boundaries (exactly n * 90 deg)
and negative quadrants are in it, so a `<` / `<=` slip, a swapped field or a sign error fails.
"""

from __future__ import annotations

import numpy as np
import pytest

from compiler.robot.confdata import abb_confdata, yaskawa_rconf
from compiler.robot.description import get_robot
from support import config_oracle

# (robot, joint vector deg, (cf1, cf4, cf6, cfx)); the reasoning for each row is beside it
CONFDATA = [
    ("irb1400", (0, 0, 0, 0, 30, 0), (0, 0, 0, 0)),
    # exactly on the boundaries: 90 -> quadrant 1, -90 -> -1, 180 -> 2, -180 -> -2, 270 -> 3, -270 -> -3
    ("irb1400", (90, 0, 0, -90, 30, 180), (1, -1, 2, 0)),
    ("irb1400", (-90, 0, 0, 90, 30, -180), (-1, 1, -2, 0)),
    ("irb1400", (-170, 0, 0, 0, 30, 270), (-2, 0, 3, 0)),
    ("irb1400", (0, 0, 0, -150, 30, -270), (0, -2, -3, 0)),
    # a hair under a boundary stays in the quadrant below: -0.01 deg is -1, 89.99 is 0
    ("irb1400", (-0.01, 0, 0, 89.99, 30, -90.01), (-1, 0, -2, 0)),
    # axis 5 negative: cfx bit 0 (the wrist flipped)
    ("irb1400", (100, 10, 5, 120, -30, -250), (1, 1, -3, 1)),
    ("irb1400", (-30, 0, 0, -100, 30, 200), (-1, -2, 2, 0)),
    # axis 5 a rounding hair below 0 (-1.34e-12 rad, as IK gives at the wrist singularity) is on the
    # boundary, as the quadrants are: not negative, cfx bit 0 clear; a clear -0.01 deg sets it
    ("irb1400", (0, 0, 0, 0, -7.7e-11, 0), (0, 0, 0, 0)),
    ("irb1400", (0, 0, 0, 0, -0.01, 0), (0, 0, 0, 1)),
    # lower arm leaned back 70 deg, forearm raised 65: wrist centre at x = 0.15 - 0.564 - 0.72 cos 25
    # - 0.12 sin 25 = -1.12 m, behind axis 1 (bit 2); still in front of the lower arm's line
    ("irb1400", (0, -70, -65, 0, 20, 0), (0, 0, 0, 4)),
    ("irb1400", (0, -70, -65, 0, -20, 0), (0, 0, 0, 5)),
    # axis 1 turned 180: the arm faces backwards, the wrist centre in front of the arm as always
    ("irb1400", (170, 0, 0, 0, 30, 0), (1, 0, 0, 0)),
    # IRB 140: no elbow offset, the stretched arm at axis 3 = -90; axis 3 -120 folds the forearm back
    # past the lower arm's line (bit 1). Axis 2 at 40: wrist centre x = 0.07 + 0.36 sin 40 + 0.38 cos 80
    # = 0.367 m, in front of axis 1; axis 2 at 0: x = 0.07 + 0.38 cos 120 = -0.12 m, behind it too
    ("irb140", (0, 40, -120, 0, 30, 0), (0, 0, 0, 2)),
    ("irb140", (0, 0, -120, 0, 30, 0), (0, 0, 0, 6)),
    ("irb140", (0, 0, -120, 0, -30, 0), (0, 0, 0, 7)),
    ("irb140", (-180, 0, 0, -200, 30, 400), (-2, -3, 4, 0)),
    # the IRB 1500 (ARLA) writes the same four numbers of the same arm
    ("irb1500", (90, 0, 0, -90, -30, 180), (1, -1, 2, 1)),
]

# (joint vector deg S L U R B T, RCONF l,m,n,o,p,q,0,0)
RCONF = [
    ((0, 0, 0, 0, 30, 0), (0, 0, 0, 0, 0, 0, 0, 0)),
    # R flip field by the NX100 manual's table: flip (0) for -90 < R <= 90, no flip (1) beyond
    ((0, 0, 0, 90, 30, 0), (0, 0, 0, 0, 0, 0, 0, 0)),
    ((0, 0, 0, 90.01, 30, 0), (1, 0, 0, 0, 0, 0, 0, 0)),
    ((0, 0, 0, -90, 30, 0), (1, 0, 0, 0, 0, 0, 0, 0)),
    ((0, 0, 0, -89.99, 30, 0), (0, 0, 0, 0, 0, 0, 0, 0)),
    # |R|, |T|, |S| at exactly 180 deg are "180 or more": 1; a hair under: 0
    ((0, 0, 0, 180, 30, 0), (1, 0, 0, 1, 0, 0, 0, 0)),
    ((0, 0, 0, -180, 30, -180), (1, 0, 0, 1, 1, 0, 0, 0)),
    ((0, 0, 0, 0, 30, 179.99), (0, 0, 0, 0, 0, 0, 0, 0)),
    ((-170, 0, 0, 0, 30, -200), (0, 0, 0, 0, 1, 0, 0, 0)),
    # L 60 forward, U 120 up: from the L axis the elbow is at (0.494, 0.285) m and the wrist centre at
    # (0.679, 0.917): the elbow below the line between them, lower arm (m = 1)
    ((0, 60, 120, 0, 30, 0), (0, 1, 0, 0, 0, 0, 0, 0)),
    # L leaned back 60, U 60: wrist centre 0.80 m behind the S axis (n = 1), seen from the rear the
    # elbow is below the line (m = 1)
    ((0, -60, 60, 0, 30, 0), (0, 1, 1, 0, 0, 0, 0, 0)),
    # U -30 instead: wrist centre 0.13 m in front of the S axis, elbow above: front, upper arm
    ((0, -60, -30, 0, 30, 0), (0, 0, 0, 0, 0, 0, 0, 0)),
]

DEG = np.pi / 180


@pytest.mark.parametrize("robot_name, q_deg, expected", CONFDATA)
def test_confdata_table(robot_name, q_deg, expected):
    robot = get_robot(robot_name)
    q = np.array(q_deg, float) * DEG
    assert abb_confdata(robot, q) == expected
    assert config_oracle.confdata(robot, q) == expected


@pytest.mark.parametrize("q_deg, expected", RCONF)
def test_rconf_table(q_deg, expected):
    robot = get_robot("hp6")
    q = np.array(q_deg, float) * DEG
    assert yaskawa_rconf(robot, q) == expected
    assert config_oracle.rconf(robot, q) == expected


@pytest.mark.parametrize("robot_name", ["irb1400", "irb140", "irb1500", "hp6"])
def test_the_oracle_agrees_with_the_compiler_on_random_ik_solutions(robot_name):
    robot = get_robot(robot_name)
    rng = np.random.default_rng(8)
    q = rng.uniform(*robot.joint_limits.T, size=(60, 6))
    Q = robot.ik(robot.fk(q)).reshape(-1, 6)
    Q = Q[~np.isnan(Q).any(axis=1)]
    assert len(Q) > 60
    for qk in Q:
        if robot.config_convention == "yaskawa_rconf":
            assert config_oracle.rconf(robot, qk) == yaskawa_rconf(robot, qk), qk / DEG
        else:
            assert config_oracle.confdata(robot, qk) == abb_confdata(robot, qk), qk / DEG
