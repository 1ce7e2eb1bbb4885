"""Robot data checked from outside compiler/data/robots.toml: every robot's forward kinematics
against a link table written by hand from the cited source, and against poses worked out by hand.

A link table lists, at all joints zero, a point on each joint axis and the axis direction in the
controller's positive sense (base frame, mm), and the flange (tool0) pose; forward kinematics is
then the product of the six screw motions (product of exponentials), written here without any of
the project's kinematics. A wrong OPW value, sign, joint direction or flange turn in robots.toml
moves the flange of `Robot.fk` away from this table.

Sources (mm):
- IRB 1400: docs/sources.md section 2 (Pires 2007): DH 475 / 150 / 600 / 120 / 720 / 85; tool0 at
  (955, 0, 1195) at zeros, z forward, x down; axes 2, 3, 5 about +Y (the ABB directions).
- IRB 1500: no data sheet was found (robots.toml); its documented assumption is the IRB 1400's arm,
  so its table is the IRB 1400's: a change to one of the two without the other fails here.
- IRB 140: the data-sheet figures as quoted by P. Corke's Robotics Toolbox (models/DH/IRB140.py:
  d1 352, a1 70, a2 360, d4 380, d6 65) and ABB's RobotStudio SDK example (axis 2 at x 70 / z 352,
  axes 3 and 4 at z 712); reach 810 mm to the wrist centre (docs/sources.md section 5). Cross-check:
  ROS-Industrial abb_irb140_support irb140_macro.xacro (copy in solid-sinusoid/abb_irb140_packages):
  joint origins (0,0,90.3), (70,0,263), (0,0,360), (218.5,0,0), (161.5,0,0), (10,0,0), tool0 52.56
  further: within 4 mm of the data-sheet table everywhere (1.3 mm at axis 2, 2.4 mm at the flange).
- HP6: W. Swart's HP6 DH model (rvctools mdl_MotomanHP6.m: a 150, 570, 155, d6 95) with the MH6's
  640 mm forearm (ROS-Industrial motoman_mh6_support mh6_macro.xacro: joint_r x 197 + joint_b x 443)
  and the robot frame at the L-axis height; axis directions of the ROS-Industrial motoman URDFs
  (S +Z, L +Y, U -Y, R -X, B -Y, T -X); flange frame z forward, x up (motoman GP7 tool0). Reach
  1378 mm to the P point (data sheet as commonly quoted, robots.toml).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from compiler.robot.description import get_robot, list_robots

DEG = np.pi / 180
X, Y, Z = np.eye(3)
# tool0 rotations at zeros, columns = tool x, y, z in the base frame
ABB_TOOL0 = np.column_stack([-Z, Y, X])  # z forward, x down (docs/sources.md section 2)
YASKAWA_TOOL0 = np.column_stack([Z, -Y, X])  # z forward, x up (motoman GP7 link_6_t -> tool0)

# (point on the axis mm, positive direction) per joint at zeros, then tool0 (position mm, rotation)
IRB1400_TABLE = (
    [((0, 0, 0), Z), ((150, 0, 475), Y), ((150, 0, 1075), Y), ((0, 0, 1195), X), ((870, 0, 1195), Y), ((0, 0, 1195), X)],
    ((955, 0, 1195), ABB_TOOL0),
)
IRB140_TABLE = (
    [((0, 0, 0), Z), ((70, 0, 352), Y), ((70, 0, 712), Y), ((0, 0, 712), X), ((450, 0, 712), Y), ((0, 0, 712), X)],
    ((515, 0, 712), ABB_TOOL0),
)
# ROS-Industrial's IRB 140 model, summed joint origins (a second, slightly different source)
IRB140_ROSI_TABLE = (
    [((0, 0, 90.3), Z), ((70, 0, 353.3), Y), ((70, 0, 713.3), Y), ((288.5, 0, 713.3), X), ((450, 0, 713.3), Y),
     ((460, 0, 713.3), X)],
    ((512.56, 0, 713.3), ABB_TOOL0),
)
HP6_TABLE = (
    [((0, 0, 0), Z), ((150, 0, 0), Y), ((150, 0, 570), -Y), ((0, 0, 725), -X), ((790, 0, 725), -Y), ((0, 0, 725), -X)],
    ((885, 0, 725), YASKAWA_TOOL0),
)
TABLES = {"irb1400": IRB1400_TABLE, "irb1500": IRB1400_TABLE, "irb140": IRB140_TABLE, "hp6": HP6_TABLE}


def poe_fk(table, q) -> np.ndarray:
    """tool0 (4, 4) in metres of the link table at joint angles q (6,) rad, controller convention."""
    joints, (flange_p, flange_R) = table
    T = np.eye(4)
    for (p, w), angle in zip(joints, q):
        p = np.asarray(p, float) * 1e-3
        R = Rotation.from_rotvec(np.asarray(w, float) * angle).as_matrix()
        step = np.eye(4)
        step[:3, :3] = R
        step[:3, 3] = p - R @ p  # rotation about the line through p
        T = T @ step
    M = np.eye(4)
    M[:3, :3] = flange_R
    M[:3, 3] = np.asarray(flange_p, float) * 1e-3
    return T @ M


def test_every_robot_has_a_table():
    assert sorted(TABLES) == sorted(list_robots())


@pytest.mark.parametrize("name", sorted(TABLES))
def test_forward_kinematics_is_the_hand_written_link_table(name):
    robot = get_robot(name)
    rng = np.random.default_rng(5)
    lo, hi = robot.joint_limits.T
    q = np.vstack([np.zeros(6), rng.uniform(lo, hi, size=(200, 6))])
    ours = robot.fk(q)
    for qi, T in zip(q, ours):
        np.testing.assert_allclose(T, poe_fk(TABLES[name], qi), atol=1e-9)


def test_irb140_data_sheet_table_agrees_with_the_ros_industrial_model_within_4_mm():
    rng = np.random.default_rng(6)
    robot = get_robot("irb140")
    lo, hi = robot.joint_limits.T
    for q in rng.uniform(lo, hi, size=(200, 6)):
        a, b = poe_fk(IRB140_TABLE, q), poe_fk(IRB140_ROSI_TABLE, q)
        # both frames at the foot on axis 1; the models differ by 1.3 mm at axis 2 and 2.4 mm at the flange
        assert np.linalg.norm(a[:3, 3] - b[:3, 3]) < 4e-3
        np.testing.assert_allclose(a[:3, :3], b[:3, :3], atol=1e-12)


# ----------------------------------------------------------------------- poses worked out by hand
# Each axis turned +90 deg alone (outside some ranges: FK does not care). Rotating a point about a
# horizontal axis through c by +90 deg about +Y maps (x, z) - c to (z, -x); about -Y to (-z, x).
# Columns: pose, tool0 position mm, tool z direction.
HAND_POSES = {
    "irb1400": [
        ("zeros", (955, 0, 1195), X),
        ("axis 1", (0, 955, 1195), Y),
        ("axis 2", (150 + 720, 0, 475 - 805), -Z),  # about (150, 475): rel (805, 720) -> (720, -805)
        ("axis 3", (150 + 120, 0, 1075 - 805), -Z),  # about (150, 1075): rel (805, 120) -> (120, -805)
        ("axis 4", (955, 0, 1195), X),
        ("axis 5", (870, 0, 1195 - 85), -Z),  # tool down
        ("axis 6", (955, 0, 1195), X),
    ],
    "irb140": [
        ("zeros", (515, 0, 712), X),
        ("axis 1", (0, 515, 712), Y),
        ("axis 2", (70 + 360, 0, 352 - 445), -Z),  # about (70, 352): rel (445, 360) -> (360, -445)
        ("axis 3", (70, 0, 712 - 445), -Z),  # about (70, 712): rel (445, 0) -> (0, -445)
        ("axis 4", (515, 0, 712), X),
        ("axis 5", (450, 0, 712 - 65), -Z),
        ("axis 6", (515, 0, 712), X),
    ],
    "hp6": [
        ("zeros", (885, 0, 725), X),
        ("axis 1", (0, 885, 725), Y),
        ("axis 2", (150 + 725, 0, -735), -Z),  # L leans forward: about (150, 0): rel (735, 725) -> (725, -735)
        ("axis 3", (150 - 155, 0, 570 + 735), Z),  # U lifts: about (150, 570): rel (735, 155) -> (-155, 735)
        ("axis 4", (885, 0, 725), X),
        ("axis 5", (790, 0, 725 + 95), Z),  # B lifts the flange
        ("axis 6", (885, 0, 725), X),
    ],
}
HAND_POSES["irb1500"] = HAND_POSES["irb1400"]


@pytest.mark.parametrize("name", sorted(HAND_POSES))
def test_tool0_at_hand_worked_poses(name):
    robot = get_robot(name)
    for pose, position_mm, tool_z in HAND_POSES[name]:
        q = np.zeros(6)
        if pose != "zeros":
            q[int(pose.split()[1]) - 1] = 90 * DEG
        T = robot.fk(q)
        np.testing.assert_allclose(T[:3, 3] * 1e3, position_mm, atol=1e-9, err_msg=f"{name} {pose}")
        np.testing.assert_allclose(T[:3, 2], tool_z, atol=1e-12, err_msg=f"{name} {pose}")


def test_tool0_frames_at_zeros_are_the_controllers():
    for name in ("irb1400", "irb1500", "irb140"):
        np.testing.assert_allclose(get_robot(name).fk(np.zeros(6))[:3, :3], ABB_TOOL0, atol=1e-12)
    np.testing.assert_allclose(get_robot("hp6").fk(np.zeros(6))[:3, :3], YASKAWA_TOOL0, atol=1e-12)


def test_wrist_centre_at_zeros_and_its_distance_from_the_flange():
    # wrist centre = the axis-5 point of each table; the flange sits c4 ahead of it along tool z
    for name, (wc_mm, c4_mm) in {"irb1400": ((870, 0, 1195), 85), "irb1500": ((870, 0, 1195), 85),
                                 "irb140": ((450, 0, 712), 65), "hp6": ((790, 0, 725), 95)}.items():
        robot = get_robot(name)
        np.testing.assert_allclose(robot.wrist_center(np.zeros(6)) * 1e3, wc_mm, atol=1e-9, err_msg=name)
        rng = np.random.default_rng(1)
        q = rng.uniform(*robot.joint_limits.T, size=(50, 6))
        T = robot.fk(q)
        gap = T[:, :3, 3] - robot.wrist_center(q)
        np.testing.assert_allclose(gap, T[:, :3, 2] * c4_mm * 1e-3, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("name, reach_mm, tolerance_mm", [("irb140", 810.0, 0.5), ("hp6", 1378.0, 1.0)])
def test_the_data_sheet_reach_is_the_stretched_arm(name, reach_mm, tolerance_mm):
    """The data sheets' reach: the wrist centre (P point) furthest from axis 1, arm stretched forward
    with the lower arm horizontal (axis 2 at +90 deg), found over a fine sweep of axis 3."""
    robot = get_robot(name)
    q = np.zeros((36001, 6))
    q[:, 1] = 90 * DEG
    q[:, 2] = np.linspace(-180, 180, len(q)) * DEG
    wc = robot.wrist_center(q)
    assert np.hypot(wc[:, 0], wc[:, 1]).max() * 1e3 == pytest.approx(reach_mm, abs=tolerance_mm)
    assert robot.reach_m * 1e3 == pytest.approx(reach_mm)


def test_irb140_reach_pose_by_hand():
    # axis 2 +90 (lower arm forward), axis 3 -90 (forearm raised back to in line): wrist centre
    # 70 + 360 + 380 = 810 mm ahead at the shoulder height 352 mm
    wc = get_robot("irb140").wrist_center(np.array([0, 90, -90, 0, 0, 0]) * DEG)
    np.testing.assert_allclose(wc * 1e3, [810, 0, 352], atol=1e-9)


# ----------------------------------------------------------------------- ranges and speeds
# deg and deg/s, copied by hand from the sources robots.toml cites for each robot
LIMITS = {
    # docs/sources.md section 2
    "irb1400": ([(-170, 170), (-70, 70), (-65, 70), (-150, 150), (-115, 115), (-300, 300)],
                [110, 110, 110, 280, 280, 280]),
    # ROS-Industrial abb_irb140_support (ABB data sheet values): 3.1416, -1.5708/1.91986, -4.01426/0.872665 ... rad
    "irb140": ([(-180, 180), (-90, 110), (-230, 50), (-200, 200), (-115, 115), (-400, 400)],
               [150, 150, 150, 360, 360, 450]),
    # the IRB 1400's ranges (assumption), 80 % of its speeds (assumption)
    "irb1500": ([(-170, 170), (-70, 70), (-65, 70), (-150, 150), (-115, 115), (-300, 300)],
                [88, 88, 88, 224, 224, 224]),
    # HP6 data sheet as commonly quoted (unverified; robots.toml)
    "hp6": ([(-170, 170), (-90, 155), (-170, 190), (-180, 180), (-135, 135), (-360, 360)],
            [150, 160, 170, 335, 335, 500]),
}


@pytest.mark.parametrize("name", sorted(LIMITS))
def test_ranges_and_speeds_are_the_sources(name):
    robot = get_robot(name)
    ranges, speeds = LIMITS[name]
    np.testing.assert_allclose(robot.joint_limits / DEG, ranges, atol=1e-9)
    np.testing.assert_allclose(robot.velocity_limits / DEG, speeds, atol=1e-9)
