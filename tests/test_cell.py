"""Cell files: defaults load and convert to SI once; every mistake is a CellError naming file and key."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pytest

from cad2robot.options import add_cell_arguments, cell_from_args
from compiler.cell.loader import euler_zyx_to_matrix, load_cell, quat_to_matrix
from compiler.errors import CellError

DEFAULT = Path(__file__).resolve().parents[1] / "compiler/data/cells/irb1400.toml"


@pytest.mark.parametrize("robot", ["irb1400", "irb140", "irb1500", "hp6"])
def test_every_robot_has_a_default_cell_with_home_inside_the_limits(robot):
    import cad2robot

    # the front door: the hp6 and irb1500 cells carry [targets.<name>] tables, checked against the targets
    cell = cad2robot.load_cell(robot)
    model = cell.robot
    assert cell.robot_name == model.name == robot
    assert model.within_limits(cell.home_q)


def test_default_cell_is_converted_to_si():
    cell = load_cell(robot_name="irb1400")
    robot = cell.robot
    # a 22 deg swan neck: 150 mm straight, then 100 mm at 22 deg about the flange y axis
    c, s = math.cos(math.radians(22.0)), math.sin(math.radians(22.0))
    assert np.allclose(cell.tool.tcp[:3, 3], [0.0375, 0.0, 0.2427])
    assert np.allclose(cell.tool.tcp[:3, 2], [s, 0.0, c])
    assert np.allclose(cell.wobj[:3, 3], [0.75, -0.35, 0.20])
    assert np.allclose(cell.home_q, np.radians([0, 0, 0, 0, 30, 0]))
    s = cell.settings
    assert s.travel_angle_rad == pytest.approx(math.radians(10.0))
    assert s.turn_rad == pytest.approx(math.pi)
    assert s.approach_m == pytest.approx(0.05)
    assert s.max_step_m == pytest.approx(0.001) and s.time_step_s == pytest.approx(0.004)
    assert cell.arc.arc_on_output == "doArcOn" and cell.wobj_name == "wobjTable"


def test_quaternion_and_euler_conventions():
    # [w, x, y, z] = [cos 45, 0, 0, sin 45]: 90 deg about z takes x to y
    assert np.allclose(quat_to_matrix([math.sqrt(0.5), 0, 0, math.sqrt(0.5)]) @ [1, 0, 0], [0, 1, 0])
    R = euler_zyx_to_matrix(np.radians([90.0, 90.0, 0.0]))
    # hand-computed: Rz(90) Ry(90) e_z = Rz(90) e_x = e_y
    assert np.allclose(R @ [0, 0, 1], [0, 1, 0])
    # Rz(90) Ry(90) Rx(90) e_y = Rz(90) Ry(90) e_z = e_y
    assert np.allclose(euler_zyx_to_matrix(np.radians([90.0, 90.0, 90.0])) @ [0, 1, 0], [0, 1, 0])


def _write(tmp_path, text, name="cell.toml"):
    path = tmp_path / name
    path.write_text(DEFAULT.read_text() + "\n" + text if text.startswith("#append") else text)
    return path


@pytest.mark.parametrize(
    "body,key",
    [
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[torch]\nturn_degs = 5\n', "torch.turn_degs"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30]\n', "home.joints_deg"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[torch]\nturn_deg = "lots"\n', "torch.turn_deg"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[torch]\nturn_deg = 270\n', "torch.turn_deg"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 90, 0, 0, 30, 0]\n', "home.joints_deg"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[tool]\ntcp_quat = [1, 1, 0, 0]\n', "tool.tcp_quat"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[tool]\ntcp_quat = [1, 0, 0, 0]\ntcp_euler_zyx_deg = [0, 0, 0]\n', "tool.tcp_quat"),
        ('robot = "irb9999"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n', "robot"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[sampling]\nmax_step_mm = 2.0\n', "sampling.max_step_mm"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[joints]\nvelocity_deg_s = [1, 1, 1, 1, 1, -1]\n', "joints.velocity_deg_s"),
        ('robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n[joints]\nlimits_deg = [[-180, 180], [-70, 70], [-65, 70], [-150, 150], [-115, 115], [-300, 300]]\n', "joints"),
        ('robot = "irb1400"\n[weird]\nx = 1\n', "weird"),
    ],
)
def test_mistakes_name_the_file_and_the_key(tmp_path, body, key):
    path = _write(tmp_path, body)
    with pytest.raises(CellError) as info:
        load_cell(path)
    text = str(info.value)
    assert str(path) in text and f"'{key}'" in text
    assert "\n" not in text


def test_bad_toml_and_missing_file(tmp_path):
    with pytest.raises(CellError, match="not valid TOML"):
        load_cell(_write(tmp_path, "robot = \n"))
    with pytest.raises(CellError, match="not found"):
        load_cell(tmp_path / "none.toml")


def test_robot_flag_must_agree_with_the_cell():
    with pytest.raises(CellError, match="cell is for 'irb1400'"):
        load_cell(DEFAULT, robot_name="hp6")


def test_joint_overrides_narrow_the_robot(tmp_path):
    text = DEFAULT.read_text().replace("# velocity_deg_s = [110, 110, 110, 280, 280, 280]", "velocity_deg_s = [55, 55, 55, 140, 140, 140]")
    cell = load_cell(_write(tmp_path, text))
    robot = cell.robot
    assert np.allclose(robot.velocity_limits, np.radians([55, 55, 55, 140, 140, 140]))


def test_command_line_flags_override_the_cell():
    parser = argparse.ArgumentParser()
    add_cell_arguments(parser)
    args = parser.parse_args(["--robot", "irb1400", "--torch-turn-deg", "0", "--travel-angle-deg", "-15", "--approach-mm", "80"])
    cell = cell_from_args(args)
    s = cell.settings
    assert s.turn_rad == 0.0
    assert s.travel_angle_rad == pytest.approx(math.radians(-15))
    assert s.approach_m == pytest.approx(0.08) and s.retract_m == pytest.approx(0.08)
    with pytest.raises(CellError, match="--robot"):
        cell_from_args(parser.parse_args([]))
