"""Partial cells: a file gives only the keys it changes and the rest comes from a robot's default cell;
the settings only one target reads live in its [targets.<name>] table, the old spelling says where."""

from __future__ import annotations

import argparse
import subprocess
import sys

import numpy as np
import pytest

import cad2robot
from cad2robot import cli
from cad2robot.options import add_cell_arguments, cell_from_args
from compiler.cell.loader import MOVED, default_cell_path
from compiler.errors import CellError
from support import REPO

SAMPLE = str(REPO / "samples" / "book_linear_weld.dxf")


def write(folder, text: str, name: str = "cell.toml"):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def made(program, cell) -> tuple:
    """(program bytes, trajectory bytes, report without the cell's name) of one plan."""
    planned = cad2robot.plan(program, cell)
    report = planned.report.to_dict()
    report.pop("cell")
    return b"".join(cad2robot.emit(planned).values()), planned.trajectory.q.tobytes(), report


def test_a_two_line_cell_that_allows_restarts_plans_like_the_full_copy(tmp_path):
    from test_pipe_fillet import full_circle

    two_lines = write(tmp_path / "two", "[weld]\nallow_restarts = true\n")
    assert len(two_lines.read_text().splitlines()) == 2
    full = write(tmp_path / "full", default_cell_path("irb1400").read_text(encoding="utf-8")
                 + "\n[weld]\nallow_restarts = true\n")
    program = full_circle()  # no one configuration welds it: it plans only with restarts
    partial = cad2robot.load_cell("irb1400", two_lines)
    assert partial.settings.allow_restarts and partial.name == "cell"
    whole = made(program, cad2robot.load_cell(None, full))
    assert made(program, partial) == whole
    # the same with the base named in the file instead of --robot, and with --allow-restarts on the default cell
    based = write(tmp_path / "based", 'base = "irb1400"\n[weld]\nallow_restarts = true\n')
    assert made(program, cad2robot.load_cell(None, based)) == whole
    parser = argparse.ArgumentParser()
    add_cell_arguments(parser)
    assert made(program, cell_from_args(parser.parse_args(["--robot", "irb1400", "--allow-restarts"]))) == whole


def test_a_partial_cell_takes_every_key_it_leaves_out_from_its_base(tmp_path):
    default = cad2robot.load_cell("hp6")
    cell = cad2robot.load_cell(None, write(tmp_path, 'base = "hp6"\n[torch]\ntravel_angle_deg = -5.0\n'))
    assert cell.robot.name == "hp6" and cell.settings.travel_angle_rad == pytest.approx(np.radians(-5.0))
    assert np.array_equal(cell.wobj, default.wobj) and np.array_equal(cell.tool.tcp, default.tool.tcp)
    assert np.array_equal(cell.home_q, default.home_q) and len(cell.torch_bodies) == len(default.torch_bodies) == 4
    assert [f.name for f in cell.fixtures] == ["table"]
    # a section merges key by key: the base's other [torch] keys stay
    assert cell.settings.turn_rad == default.settings.turn_rad and cell.settings.approach_m == default.settings.approach_m
    # a [[table]] list replaces the base's whole
    bare = cad2robot.load_cell("hp6", write(tmp_path / "bare", "fixtures = []\n"))
    assert bare.fixtures == () and len(bare.torch_bodies) == 4
    clamp = cad2robot.load_cell("hp6", write(tmp_path / "clamp", '[[fixtures]]\nname = "clamp"\nkind = "box"\n'
                                                                 "min_mm = [0, 0, 0]\nmax_mm = [10, 10, 10]\n"))
    assert [f.name for f in clamp.fixtures] == ["clamp"]


def test_a_cell_that_names_its_robot_and_no_base_takes_nothing_from_elsewhere(tmp_path):
    cell = cad2robot.load_cell("irb1400", write(tmp_path, 'robot = "irb1400"\n[home]\njoints_deg = [0, 0, 0, 0, 30, 0]\n'))
    assert cell.fixtures == () and cell.torch_bodies == () and np.array_equal(cell.wobj, np.eye(4))
    with pytest.raises(CellError, match="home.joints_deg"):  # and a whole cell still needs its home
        cad2robot.load_cell(None, write(tmp_path / "no_home", 'robot = "irb1400"\n'))


@pytest.mark.parametrize("text,key,what", [
    ('base = "irb9999"\n[weld]\nallow_restarts = true\n', "base", "irb9999"),
    ('base = 1400\n', "base", "expected a robot name"),
    ('base = "irb140"\nrobot = "irb1400"\n', "base", "is for 'irb140'"),
    ('base = "irb1400"\n[weld]\nallow_restart = true\n', "weld.allow_restart", "unknown key"),
    ("[weld]\nallow_restart = true\n", "weld.allow_restart", "unknown key"),
    ("[weld]\nallow_restarts = 1\n", "weld.allow_restarts", "expected true or false"),
])
def test_an_unknown_base_and_a_typo_are_refused_naming_the_key(tmp_path, capsys, text, key, what):
    path = write(tmp_path, text)
    with pytest.raises(CellError) as caught:
        cad2robot.load_cell("irb1400" if "base" not in text else None, path)
    assert f"'{key}'" in str(caught.value) and what in str(caught.value) and str(path) in str(caught.value)
    args = ["check", SAMPLE, "--cell", str(path)] + ([] if "base" in text else ["--robot", "irb1400"])
    assert cli.main(args) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert f"'{key}'" in line


@pytest.mark.parametrize("old", sorted(MOVED))
def test_a_setting_moved_to_its_target_is_refused_at_its_old_place_naming_the_new(tmp_path, capsys, old):
    section, _, key = old.partition(".")
    value = '"io"' if key == "flavour" else "2"
    path = write(tmp_path, f"[{section}]\n{key} = {value}\n")
    with pytest.raises(CellError) as caught:
        cad2robot.load_cell("irb1400", path)
    new_place = {"tool.number": "[targets.inform] tool_number", "wobj.user_frame": "[targets.inform] user_frame",
                 "arc.flavour": "[targets.rapid] arc_flavour"}[old]
    assert f"key '{old}': moved to {new_place}" in str(caught.value)
    assert cli.main(["check", SAMPLE, "--robot", "irb1400", "--cell", str(path)]) == 2
    assert new_place in capsys.readouterr().err


def test_the_moved_settings_are_read_from_their_targets_table_and_are_in_the_cache_key(tmp_path):
    from cad2robot.cache import fingerprint

    plain = cad2robot.load_cell("hp6")
    numbered = cad2robot.load_cell("hp6", targets={"inform": {"user_frame": 4, "tool_number": 3}})
    arcware = cad2robot.load_cell("irb140", targets={"rapid": {"arc_flavour": "arcware"}})
    # the shipped cell's speed_unit stays beside the overrides
    assert numbered.target_settings("inform") == {"speed_unit": "mm/s", "user_frame": 4, "tool_number": 3}
    assert arcware.target_settings("rapid")["arc_flavour"] == "arcware"
    assert fingerprint(numbered) != fingerprint(plain)
    assert fingerprint(arcware) != fingerprint(cad2robot.load_cell("irb140"))
    program = cad2robot.load(SAMPLE)
    (job,) = cad2robot.emit(cad2robot.plan(program, numbered)).values()
    header = job.decode("ascii").split("//INST")[0]
    assert "///USER 4" in header and "///TOOL 3" in header


def test_check_verbose_says_which_file_each_changed_key_came_from(tmp_path):
    path = write(tmp_path, "[weld]\nallow_restarts = true\n[torch]\napproach_mm = 50.0\n")
    out = subprocess.run([sys.executable, "-m", "cad2robot", "check", SAMPLE, "--robot", "irb1400", "--cell", str(path),
                          "--verbose", "--work-angle-deg", "5"], capture_output=True, text=True, cwd=REPO, timeout=300)
    assert out.returncode == 0, out.stderr
    said = {line.split()[0]: line.rsplit(" from ", 1)[1] for line in out.stdout.splitlines()
            if line.startswith("  ") and " from " in line}
    assert said["weld.allow_restarts"] == str(path)
    assert said["torch.work_angle_deg"] == "override"
    assert said["tool.tcp_mm"] == said["wobj.origin_mm"] == said["fixtures"] == str(default_cell_path("irb1400"))
    # approach_mm is given at its default (50 mm) both here and in the base: not a changed key
    assert "torch.approach_mm" not in said and "torch.turn_deg" not in said
