"""Failing plans are shown, not hidden: report.json keeps every segment and places every failure (axis,
value, limit, TCP, joints), traj.csv has what was planned, and `preview` shows it.

Oracles: the robot's limits read straight from compiler/data/robots.toml, the drawing's own coordinates,
pinocchio's forward kinematics of the reported joints, and finite differences of the written traj.csv.
"""

from __future__ import annotations

import csv
import json
import tomllib

import numpy as np
import pytest

from cad2robot.cli import main
from compiler.robot import pinmodel
from compiler.cell.loader import load_cell
from support import REPO
from support.dxfwriter import DxfWriter

ROBOTS = tomllib.loads((REPO / "compiler" / "data" / "robots.toml").read_text(encoding="utf-8"))
LIMITS_DEG = np.array(ROBOTS["irb1400"]["joint_limits_deg"], dtype=float)
SPEED_LIMITS_DEG_S = np.array(ROBOTS["irb1400"]["velocity_limits_deg_s"], dtype=float)
START, END = np.array([60.0, 100.0, 10.0]), np.array([240.0, 100.0, 10.0])  # the weld, drawing mm


def drawing(tmp_path, speed_mm_s: float = 10.0) -> tuple:
    """A plate and one weld along x with a drawn approach and escape: (path, segment ends by number)."""
    dxf = DxfWriter()
    dxf.face(dxf.layer("PLATE"), [(0, 0, 10), (300, 0, 10), (300, 200, 10), (0, 200, 10)])
    air = dxf.layer("WELD 1 0 0 100 0")
    above = START + [0.0, 0.0, 40.0]
    dxf.line(air, tuple(above), tuple(START))
    dxf.line(dxf.layer(f"WELD 0 150 21.3 {speed_mm_s:g} 0"), tuple(START), tuple(END))
    dxf.line(air, tuple(END), tuple(END + [0.0, 0.0, 40.0]))
    path = tmp_path / "one_weld.dxf"
    path.write_text(dxf.text(), encoding="ascii")
    return path, {1: (above, START), 2: (START, END), 3: (END, END + [0.0, 0.0, 40.0])}


def run_check(tmp_path, dxf, *extra):
    report, traj = tmp_path / "r.json", tmp_path / "t.csv"
    status = main(["check", str(dxf), "--robot", "irb1400", "--report", str(report), "--trajectory", str(traj),
                   *extra])
    return status, json.loads(report.read_text()), traj


def test_a_joint_limit_failure_names_the_axis_its_angle_and_the_limit_and_keeps_every_segment(tmp_path, capsys):
    dxf, ends = drawing(tmp_path)
    threshold = 60.0  # no pose of this weld keeps every axis 60 deg inside its range
    cell = load_cell(robot_name="irb1400")
    assert np.allclose(np.degrees(cell.robot.joint_limits), LIMITS_DEG)  # the default cell narrows nothing
    cell_file = tmp_path / "cell.toml"
    text = (REPO / "compiler/data/cells/irb1400.toml").read_text()
    cell_file.write_text(text.replace("joint_limit_margin_deg = 2.0", f"joint_limit_margin_deg = {threshold}"))
    status, report, traj = run_check(tmp_path, dxf, "--cell", str(cell_file))
    out = capsys.readouterr().out
    assert status == 3
    assert report["planned"] is False and report["stopped_at"] == "configuration search"
    assert report["cycle_time_s"] is None
    # every drawn segment has its row, with the value of what was planned
    drawn = [s for s in report["segments"] if s["segment"] is not None]
    assert [(s["segment"], s["kind"]) for s in drawn] == [(1, "approach"), (2, "weld"), (3, "escape")]
    assert all(s["min_joint_limit_margin_deg"] is not None and s["config"] for s in drawn)
    limit_failures = [f for f in report["failures"] if f["check"] == "joint_limit"]
    assert limit_failures
    model, frame = pinmodel.build_model(cell.robot)
    for f in limit_failures:
        q_deg = np.array(f["joints_deg"])
        # by hand from robots.toml: the axis nearest to a limit, its angle, that limit and the distance
        to_limit = np.minimum(q_deg - LIMITS_DEG[:, 0], LIMITS_DEG[:, 1] - q_deg)
        k = int(np.argmin(to_limit))
        nearer = LIMITS_DEG[k, 0] if q_deg[k] - LIMITS_DEG[k, 0] <= LIMITS_DEG[k, 1] - q_deg[k] else LIMITS_DEG[k, 1]
        assert f["axis"] == f"axis {k + 1}"
        assert f["angle_deg"] == pytest.approx(q_deg[k], abs=2e-3)
        assert f["limit_deg"] == pytest.approx(nearer, abs=1e-9)
        assert f["value"] == pytest.approx(to_limit[k], abs=2e-3) and f["value"] < f["threshold"] == pytest.approx(threshold)
        assert f["unit"] == "deg"
        text = f"axis {k + 1} at {q_deg[k]:.1f} deg, limit {nearer:.1f} deg"
        assert text in f["message"] and text in out  # the CLI's line says it too
        # the joints put the TCP where the failure is: pinocchio's FK, and the drawn segment at distance_mm
        flange = pinmodel.fk(model, frame, np.radians(q_deg)[None, :])[0]
        tcp = (np.linalg.inv(cell.wobj) @ flange @ cell.tool.tcp)[:3, 3] * 1e3
        np.testing.assert_allclose(tcp, f["tcp_mm"], atol=0.01)
        if f["segment"] is not None:
            a, b = ends[f["segment"]]
            on_segment = a + (b - a) * f["distance_mm"] / np.linalg.norm(b - a)
            np.testing.assert_allclose(f["tcp_mm"], on_segment, atol=0.02)
            assert f["layer"] and f["line"] is not None
        row = next(s for s in report["segments"] if (s["path"], s["segment"], s["kind"]) == (f["path"], f["segment"], f["kind"]))
        assert row["min_joint_limit_margin_deg"] <= f["value"] + 1e-3
    # what was planned is in traj.csv: the failing path flown in the configuration shown
    rows = list(csv.reader(traj.open()))
    assert rows[0][:3] == ["t_s", "segment", "kind"] and any(r[1] == "1.2" for r in rows[1:])


def test_a_joint_speed_failure_names_the_axis_and_matches_the_written_trajectory(tmp_path, capsys):
    dxf, _ = drawing(tmp_path, speed_mm_s=2500.0)
    status, report, traj = run_check(tmp_path, dxf)
    out = capsys.readouterr().out
    assert status == 3
    speed = [f for f in report["failures"] if f["check"] == "joint_speed"]
    assert speed, report["failures"]
    f = speed[0]
    assert (f["path"], f["segment"], f["kind"]) == (1, 2, "weld")
    k = int(f["axis"].split()[1]) - 1
    assert f["limit_deg_s"] == pytest.approx(SPEED_LIMITS_DEG_S[k])
    assert f["speed_deg_s"] == pytest.approx(f["value"] * SPEED_LIMITS_DEG_S[k], rel=1e-3)
    assert f"{f['axis']} at {f['speed_deg_s']:.0f} deg/s, limit {SPEED_LIMITS_DEG_S[k]:.0f} deg/s" in out
    # the trajectory of what was planned: the weld flown at its label speed; its joint speeds by finite
    # differences of traj.csv give the same axis and (within the sampling) the same speed
    rows = list(csv.reader(traj.open()))[1:]
    t = np.array([float(r[0]) for r in rows])
    q = np.array([[float(v) for v in r[3:9]] for r in rows])
    weld = np.array([r[1] == "1.2" for r in rows])
    assert weld.sum() > 5
    qd = np.gradient(q, t, axis=0)[weld]
    qd = qd[2:-2]  # the 1 mm ramps at the ends
    share = np.abs(qd).max(axis=0) / SPEED_LIMITS_DEG_S
    assert int(np.argmax(share)) == k
    assert np.abs(qd[:, k]).max() == pytest.approx(f["speed_deg_s"], rel=0.05)
    # every segment is in the report, timed as planned
    drawn = [s for s in report["segments"] if s["segment"] is not None]
    assert [s["segment"] for s in drawn] == [1, 2, 3]
    weld_row = drawn[1]
    assert weld_row["duration_s"] == pytest.approx(np.linalg.norm(END - START) / 2500.0, rel=0.05)
    assert weld_row["max_joint_speed_ratio"] == pytest.approx(f["value"], rel=1e-3)


def test_an_unreachable_plan_still_reports_every_segment_with_its_place(tmp_path):
    dxf, ends = drawing(tmp_path)
    status, report, traj = run_check(tmp_path, dxf)
    assert status == 0  # the drawing plans in the default cell ...
    cell_file = tmp_path / "far.toml"
    text = (REPO / "compiler/data/cells/irb1400.toml").read_text()
    cell_file.write_text(text.replace("origin_mm = [750.0, -350.0, 200.0]", "origin_mm = [2500.0, 0.0, 0.0]"))
    (tmp_path / "t.csv").unlink()
    status, report, traj = run_check(tmp_path, dxf, "--cell", str(cell_file))
    assert status == 3  # ... and not 2.5 m away
    assert [s["segment"] for s in report["segments"]] == [1, 2, 3]
    assert all(s["config"] is None and s["duration_s"] is None and s["min_wrist_margin_deg"] is None
               for s in report["segments"])
    for f in report["failures"]:
        assert f["check"] == "reach" and f["axis"] is None and "joints_deg" not in f
        a, b = ends[f["segment"]]
        np.testing.assert_allclose(f["tcp_mm"], a + (b - a) * f["distance_mm"] / np.linalg.norm(b - a), atol=0.02)
    assert not traj.exists()  # nothing could be flown: no trajectory


def test_a_trajectory_failure_is_placed_on_the_written_trajectory(tmp_path):
    # 300 mm/s with the 1 mm ramp of a fine stop: the trajectory asks axis 3 for more than its acceleration
    dxf, _ = drawing(tmp_path, speed_mm_s=300.0)
    status, report, traj = run_check(tmp_path, dxf)
    assert status == 3
    assert report["stopped_at"] == "trajectory" and report["cycle_time_s"] is None
    assert all(s["duration_s"] is not None and s["config"] for s in report["segments"])  # every segment was timed
    rows = list(csv.reader(traj.open()))[1:]
    t = np.array([float(r[0]) for r in rows])
    q = np.array([[float(v) for v in r[3:9]] for r in rows])
    # robots.toml: acceleration limit = speed limit / accel_ramp_s (no data sheet gives joint accelerations)
    accel_limits = SPEED_LIMITS_DEG_S / ROBOTS["irb1400"]["accel_ramp_s"]
    for f in report["failures"]:
        assert f["check"] in ("joint_velocity", "joint_acceleration")
        k = int(np.argmin(np.abs(t - f["t_s"])))
        assert abs(t[k] - f["t_s"]) < 1e-4
        np.testing.assert_allclose(q[k], f["joints_deg"], atol=2e-3)  # the joints of that very step
        axis = int(f["axis"].split()[1]) - 1
        if f["check"] == "joint_acceleration":
            assert f["limit_deg_s2"] == pytest.approx(accel_limits[axis])
            assert f["acceleration_deg_s2"] == pytest.approx(f["value"] * accel_limits[axis], rel=1e-3)
        else:
            assert f["limit_deg_s"] == pytest.approx(SPEED_LIMITS_DEG_S[axis])


def test_no_program_is_made_from_a_failed_plans_partial_plan(tmp_path):
    import cad2robot
    from compiler.errors import PlanningError

    dxf, _ = drawing(tmp_path, speed_mm_s=2500.0)
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(cad2robot.load(dxf), cad2robot.load_cell("irb1400"))
    partial = info.value.partial
    assert partial.trajectory is not None and partial.motions  # something was planned ...
    for target in ("rapid", "inform"):
        with pytest.raises(PlanningError, match="no program can be made"):  # ... but it is never emitted
            cad2robot.emit(partial, target, force_target=True)


def test_an_emitter_itself_refuses_a_failed_plan(tmp_path):
    """Not only `cad2robot.emit`: every emitter, called directly (as a plug-in would be), refuses the
    failed plan, and a planned program whose report says it failed."""
    import dataclasses

    import cad2robot
    from compiler.errors import PlanningError
    from compiler.program import FailedPlan, PlannedProgram
    from postprocessors import registry
    from postprocessors.errors import EmitError
    from postprocessors.rapid import RapidEmitter

    dxf, _ = drawing(tmp_path, speed_mm_s=2500.0)
    program = cad2robot.load(dxf)
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cad2robot.load_cell("irb1400"))
    failed = info.value.failed
    assert isinstance(failed, FailedPlan) and not isinstance(failed, PlannedProgram)
    assert info.value.partial is failed and info.value.report is failed.report
    assert list(failed.failures) == info.value.failures and failed.stopped_at == "configuration search"
    assert failed.motions and failed.trajectory is not None
    with pytest.raises(EmitError, match="no program can be made from a failed plan"):
        RapidEmitter.emit(failed)
    for name in ("rapid", "arla", "inform"):
        with pytest.raises(EmitError):
            registry.get_target(name).emit(failed)
    # a PlannedProgram carrying a failed plan's report
    book = cad2robot.plan(cad2robot.load(REPO / "samples" / "book_linear_weld.dxf"), cad2robot.load_cell("irb1400"))
    assert RapidEmitter.emit(book)  # the checked plan is emitted
    broken = dataclasses.replace(book, report=failed.report)
    with pytest.raises(EmitError, match="no program can be made from it"):
        RapidEmitter.emit(broken)
