"""Every bundled sample plans with every check green in the shipped default cells, and `check` says so."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from compiler.cell.loader import load_cell
from cad2robot.cli import main
from compiler.planner import plan
from importers import load
from support.planned import ROBOTS, SAMPLE_NAMES, planned_sample

SAMPLES = Path(__file__).resolve().parents[1] / "samples"
PAIRS = [(r, n) for r in ROBOTS for n in SAMPLE_NAMES]


@pytest.mark.parametrize("robot_name,name", PAIRS)
def test_sample_plans_green_in_the_default_cell(robot_name, name):
    """The report's own claims, checked against the trajectory it describes. The trajectory itself is
    judged by independent oracles in test_sample_trajectories.py (speeds, limits, margins, zones)."""
    program, cell, planned = planned_sample(robot_name, name)
    report = planned.report.to_dict()
    assert report["failures"] == []
    drawn = [s for s in report["segments"] if s["segment"] is not None]
    assert len(drawn) == sum(len(p.segments) for p in program.paths)
    s = cell.settings
    for seg in drawn:
        assert seg["min_wrist_margin_deg"] >= s.threshold("wrist") * 180 / 3.141592653589793 - 1e-9
        assert seg["max_joint_speed_ratio"] <= s.max_joint_speed_ratio + 1e-9
    # weld time: the time the trajectory spends with the arc on (one 4 ms step per weld run either way)
    traj = planned.trajectory
    lit = np.array([planned.motions[m].arc_on for m in traj.motion])
    arc_time = float(np.diff(traj.t)[lit[1:]].sum())
    runs = int(np.count_nonzero(np.diff(lit.astype(int)) == 1))
    assert report["weld_time_s"] == pytest.approx(arc_time, abs=2 * cell.settings.time_step_s * runs + 1e-6)
    assert report["cycle_time_s"] == pytest.approx(traj.t[-1] - traj.t[0], abs=2 * cell.settings.time_step_s)
    assert report["cycle_time_s"] == pytest.approx(report["weld_time_s"] + report["air_time_s"], abs=1e-3)
    for move in report["joint_moves"]:
        assert move["duration_s"] <= move["quintic_s"] + 1e-3


def test_check_command_prints_the_table_and_writes_the_report(tmp_path, capsys):
    report_path, traj_path = tmp_path / "report.json", tmp_path / "traj.csv"
    status = main(["check", str(SAMPLES / "book_linear_weld.dxf"), "--robot", "irb1400",
                   "--report", str(report_path), "--trajectory", str(traj_path)])
    out = capsys.readouterr().out
    assert status == 0
    assert "weld" in out and "cycle" in out
    report = json.loads(report_path.read_text())
    for key in ("robot", "cycle_time_s", "weld_time_s", "air_time_s", "segments", "failures"):
        assert key in report
    for key in ("path", "segment", "kind", "layer", "length_mm", "duration_s", "min_wrist_margin_deg",
                "min_shoulder_margin_mm", "min_elbow_margin_deg", "min_sigma", "max_joint_speed_ratio", "config"):
        assert key in report["segments"][0]
    assert [s["kind"] for s in report["segments"]] == ["approach", "weld", "escape"]
    assert report["segments"][1]["length_mm"] == pytest.approx(200.0)
    # the weld runs 200 mm at 10 mm/s: 20 s and a 1 mm ramp at each end (0.1 s extra each)
    assert report["segments"][1]["duration_s"] == pytest.approx(20.2, abs=1e-3)
    assert traj_path.read_text().splitlines()[0] == "t_s,segment,kind,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg"


def test_check_command_lists_every_failure_and_exits_3(tmp_path, capsys):
    cell = tmp_path / "far.toml"
    text = (Path(__file__).resolve().parents[1] / "compiler/data/cells/irb1400.toml").read_text()
    cell.write_text(text.replace("origin_mm = [750.0, -350.0, 200.0]", "origin_mm = [2500.0, 0.0, 0.0]"))
    status = main(["check", str(SAMPLES / "box_frame_fillets.dxf"), "--cell", str(cell), "--report", str(tmp_path / "r.json")])
    captured = capsys.readouterr()
    lines = [line for line in captured.out.splitlines() if line.startswith("FAIL ")]
    assert status == 3
    assert len(lines) >= 4  # at least one per path, each on its own line
    assert all("box_frame_fillets.dxf:" in line and "out of reach" in line for line in lines)
    assert len(json.loads((tmp_path / "r.json").read_text())["failures"]) == len(lines)


def test_check_command_bad_cell_is_exit_2(tmp_path, capsys):
    cell = tmp_path / "bad.toml"
    cell.write_text('robot = "irb1400"\n[torch]\nturn_degs = 10\n')
    status = main(["check", str(SAMPLES / "book_linear_weld.dxf"), "--cell", str(cell)])
    err = capsys.readouterr().err
    assert status == 2
    assert "bad.toml" in err and "torch.turn_degs" in err


def test_box_frame_fillet_torch_points_into_the_corner_from_the_faces():
    # path 1 welds along +x at y = 50 mm, z = 10 mm: the frame's wall (plane y = 50, above) meets
    # the base plate (z = 10, on the y < 50 side). Into the fillet: (0, 1, -1) / sqrt 2, then the
    # cell's 10 deg push tips it towards the travel direction +x.
    _, cell, planned = planned_sample("irb1400", "box_frame_fillets")
    c, s = np.cos(np.radians(10.0)), np.sin(np.radians(10.0))
    weld = [m for m in planned.motions if m.arc_on and m.path_index == 0]
    assert weld
    for m in weld:
        assert np.allclose(m.target.pose[:3, 2], [s, c / np.sqrt(2), -c / np.sqrt(2)], atol=1e-9)


@pytest.mark.parametrize("name", ["spline_seam", "tilted_arc_seam"])
def test_tcp_of_the_sampled_trajectory_stays_on_curved_seams(name):
    from scipy.spatial import cKDTree

    program, cell, planned = planned_sample("irb1400", name)
    robot = cell.robot
    traj = planned.trajectory
    tcp = (np.linalg.inv(cell.wobj) @ robot.fk(traj.q) @ cell.tool.tcp)[:, :3, 3]
    for k, segment in enumerate(program.paths[0].segments):
        rows = np.array([planned.motions[m].segment_index == k and planned.motions[m].path_index == 0
                         for m in traj.motion])
        dense = segment.curve.evaluate(np.linspace(0.0, 1.0, 200001))  # about 1.5 um apart
        distance, _ = cKDTree(dense).query(tcp[rows])
        assert rows.sum() > 10 and distance.max() < 1e-4


def test_progress_bar_only_on_a_terminal():
    import io

    from cad2robot.progress import Progress

    class Tty(io.StringIO):
        def isatty(self):
            return True

    cell = load_cell(robot_name="irb1400")

    robot = cell.robot
    program = load(SAMPLES / "box_frame_fillets.dxf")
    tty, pipe = Tty(), io.StringIO()
    for stream in (tty, pipe):
        bar = Progress(stream)
        plan(program, cell, progress=bar)
        bar.close()
    assert "planning [" in tty.getvalue() and "4/4" in tty.getvalue()
    assert pipe.getvalue() == ""


def test_approach_and_escape_hold_the_torch_of_the_weld_they_lead_to():
    program, cell, planned = planned_sample("irb1400", "box_frame_fillets")
    robot = cell.robot
    traj = planned.trajectory
    R = (np.linalg.inv(cell.wobj) @ robot.fk(traj.q) @ cell.tool.tcp)[:, :3, :3]
    for pi, path in enumerate(program.paths):
        for si, seg in enumerate(path.segments):
            if seg.kind.value not in ("approach", "escape"):
                continue
            rows = np.flatnonzero([planned.motions[m].path_index == pi and planned.motions[m].segment_index == si
                                   for m in traj.motion])
            assert len(rows) > 5
            assert np.abs(R[rows] - R[rows[0]]).max() < 1e-4


def test_spline_weld_is_linear_moves_through_points_on_the_curve_with_z1_between():
    from scipy.spatial import cKDTree

    program, cell, planned = planned_sample("irb1400", "spline_seam")
    robot = cell.robot
    weld_seg = next(s for s in program.paths[0].segments if s.kind.value == "weld")
    weld = [m for m in planned.motions if m.arc_on]
    assert len(weld) > 5 and all(m.kind.value == "linear" for m in weld)
    assert all(m.zone_m == pytest.approx(0.001) for m in weld[:-1]) and weld[-1].zone_m == weld_seg.label.zone_m
    dense = weld_seg.curve.evaluate(np.linspace(0.0, 1.0, 400001))
    tree = cKDTree(dense)
    points = np.array([m.target.pose[:3, 3] for m in weld])
    assert tree.query(points)[0].max() < 1e-6  # every target on the curve
    # the chords between targets stay within 0.05 mm of the curve
    start = weld_seg.curve.start
    for a, b in zip(np.vstack([start, points[:-1]]), points):
        chord = a + np.linspace(0, 1, 50)[:, None] * (b - a)
        assert tree.query(chord)[0].max() < 5e-5 + 2e-6
