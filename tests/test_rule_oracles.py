"""Second oracles for four collision, restart and process rules, each unlike the test that guarded it alone:

- the torch against the arm's links (compiler/collision/bodies.py `self_pairs`): pinocchio's joint placements and a
  plain numpy segment distance between the torch's and a link's capsules, against the scene's clearance
  (the first guard: test_planner_collision.py, a plan refused with both names);
- the restart overlap (compiler/search/restarts.py): where the TCP is while the arc burns, by pinocchio FK of the
  planned trajectory (the first: the parts' drawn geometry, test_pipe_fillet.py);
- the RAPID error handler's `weld_off` (postprocessors/rapid.py): the arc output's value, run statement by
  statement as the controller would, when any motion or the arc-established wait raises an error (the first:
  the handler's lines, test_post_rapid.py);
- the INFORM V= unit (postprocessors/inform.py): the read-back V= of every weld step against the TCP speed
  measured by pinocchio FK on the trajectory (the first: the motions' planned speeds, test_post_inform.py).
"""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest

import cad2robot
import post_fixtures as fx
from checkers import jbi_check, readback
from compiler.robot import pinmodel
from compiler.collision.bodies import LINKS, build_scene, clearances
from compiler.robot.links import robot_solids
from postprocessors import registry
from support import SAMPLES
from support.planned import planned_sample
from test_collision import segments_distance
from test_planner_collision import bracket_cell_file

MM = 1e-3


# ------------------------------------------------------------------ the torch against the links


def bracket_cell(tmp_path):
    """The default IRB 1400 cell with test_planner_collision's hose bracket on the torch."""
    return cad2robot.load_cell(path=bracket_cell_file(tmp_path))


def test_the_scene_measures_the_torch_against_the_forearm_as_numpy_does(tmp_path):
    """At random joint vectors the scene's link clearance is never above the bracket's distance to the
    arm's capsules on axes 1-3 (placed by pinocchio, measured by the closed-form segment distance), so
    where that distance is under the threshold the scene says so."""
    cell = bracket_cell(tmp_path)
    program = cad2robot.load(SAMPLES / "book_linear_weld.dxf")
    scene = build_scene(cell, program)
    robot = cell.robot
    model, frame = pinmodel.build_model(robot)
    rng = np.random.default_rng(30)
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    q = lo + (hi - lo) * rng.random((1000, 6))
    frames = pinmodel.link_placements(model, frame, q)
    bracket = cell.torch_bodies[0]
    assert bracket.name == "hose bracket"
    fl = frames[:, 7]
    b0 = fl[:, :3, :3] @ bracket.start_m + fl[:, :3, 3]
    b1 = fl[:, :3, :3] @ bracket.end_m + fl[:, :3, 3]
    # the column, the lower arm and the forearm's castings; not the forearm tube, the wrist, the tilt and
    # the flange, which the bracket's root sits in (in contact in every pose: mounted, not colliding)
    forearm = [s for s in robot_solids(robot) if s.link in (1, 2, 3) and s.name != "forearm tube"]
    assert {"column", "lower arm", "forearm"} <= {s.name for s in forearm}
    oracle = np.full(len(q), np.inf)
    for s in forearm:
        f = frames[:, s.link]
        s0, s1 = f[:, :3, :3] @ s.p0 + f[:, :3, 3], f[:, :3, :3] @ s.p1 + f[:, :3, 3]
        oracle = np.minimum(oracle, segments_distance(b0, b1, s0, s1) - bracket.radius_m - s.radius)
    links = clearances(scene, q, np.zeros(len(q), dtype=bool)).of(LINKS)
    threshold = cell.settings.threshold("link_clearance")
    close = oracle < threshold
    assert close.sum() >= 30, close.sum()  # the bracket does reach the arm in many poses
    assert np.all(links <= oracle + 1e-5)
    assert np.all(links[close] < threshold)


# ------------------------------------------------------------------ the restart overlap


def test_the_arc_burns_again_the_overlap_back_over_the_bead_by_forward_kinematics():
    """A full circle round the pipe's foot, split with restarts at a 12 mm overlap: where the arc burns
    (pinocchio FK of the trajectory), each part after the first lights 12 mm of arc before the place
    where the part before went out, and the lit stretches together go round the whole foot."""
    from test_pipe_fillet import CENTRE, R, full_circle

    cell = cad2robot.load_cell("irb1400", weld={"allow_restarts": True, "restart_overlap_mm": 12.0})
    planned = cad2robot.plan(full_circle(), cell)
    traj = planned.trajectory
    lit = np.array([planned.motions[m].arc_on for m in traj.motion])
    model, frame = pinmodel.build_model(planned.robot)
    tcp = (np.linalg.inv(cell.wobj) @ pinmodel.fk(model, frame, traj.q) @ cell.tool.tcp)[:, :3, 3]
    # runs of lit samples, as arc length round the foot from angle 0 (unwrapped along each run)
    edges = np.flatnonzero(np.diff(lit.astype(int)))
    starts, stops = [i + 1 for i in edges if lit[i + 1]], [i + 1 for i in edges if not lit[i + 1]]
    if lit[0]:
        starts.insert(0, 0)
    if lit[-1]:
        stops.append(len(lit))
    assert len(starts) == len(stops) >= 2
    runs = []
    for a, b in zip(starts, stops):
        p = tcp[a:b]
        assert np.abs(np.linalg.norm(p[:, :2] - CENTRE[:2], axis=1) - R).max() < 0.2 * MM  # on the foot
        angle = np.unwrap(np.arctan2(p[:, 1] - CENTRE[1], p[:, 0] - CENTRE[0]))
        runs.append((angle[0] * R, angle[-1] * R))
    # one way round: each run advances, and starts where the one before ended, less the overlap
    assert all(end > start for start, end in runs)
    step = 6.0 * MM * 0.004  # the label's 6 mm/s at the 4 ms step: the TCP between two samples
    for (_, end), (start, _) in zip(runs, runs[1:]):
        back = (end - start) % (2 * math.pi * R)
        assert back == pytest.approx(12.0 * MM, abs=2 * step + 0.05 * MM)
    total = sum(end - start for start, end in runs) - 12.0 * MM * (len(runs) - 1)
    assert total == pytest.approx(2 * math.pi * R, abs=0.2 * MM)


# ------------------------------------------------------------------ the RAPID error handler


def _procedures(text: str) -> dict[str, tuple[list[str], list[str]]]:
    """name -> (statements, error handler statements), comments and blank lines left out."""
    out = {}
    for m in re.finditer(r"\n\s*(?:LOCAL )?PROC (\w+)\(.*?\)\n(.*?)\n\s*ENDPROC", text, re.S):
        lines = [s.strip() for s in m.group(2).splitlines()]
        lines = [s for s in lines if s and not s.startswith("!")]
        if "ERROR" in lines:
            k = lines.index("ERROR")
            out[m.group(1)] = (lines[:k], lines[k + 1:])
        else:
            out[m.group(1)] = (lines, [])
    return out


class ErrorRaised(Exception):
    pass


def run_rapid(procs, name, outputs, fail_at: int, counter: list[int], at_error: list | None = None) -> None:
    """Run procedure `name` statement by statement: SetDO sets `outputs`; a call of one of the module's
    procedures runs it; the `fail_at`-th motion or WaitDI (counting from 0 over the whole run) raises an
    error, which the procedure's ERROR handler takes, or its caller's when it has none (RAPID's rule);
    `at_error` gets the outputs as they were when it came."""
    body, handler = procs[name]
    try:
        for line in body:
            word = re.match(r"[A-Za-z_]\w*", line).group(0)
            if word == "SetDO":
                signal, value = [x.strip() for x in line[len(word):].rstrip(";").split(",")]
                outputs[signal] = int(value)
            elif word in procs:
                run_rapid(procs, word, outputs, fail_at, counter, at_error)
            elif word.startswith("Move") or word.startswith("Arc") or word == "WaitDI":
                if counter[0] == fail_at:
                    counter[0] += 1
                    if at_error is not None:
                        at_error.append(dict(outputs))
                    raise ErrorRaised(line)
                counter[0] += 1
            elif word == "RAISE":
                raise ErrorRaised("RAISE")
    except ErrorRaised:
        if not handler:
            raise
        for line in handler:
            word = re.match(r"[A-Za-z_]\w*", line).group(0)
            if word == "SetDO":
                signal, value = [x.strip() for x in line[len(word):].rstrip(";").split(",")]
                outputs[signal] = int(value)
            elif word in procs:
                run_rapid(procs, word, outputs, -1, [0])
            elif word == "RAISE":
                raise
        raise AssertionError("the handler neither raises the error on nor ends the procedure")


@pytest.mark.parametrize("target", ["rapid", "rapid-s4c"])
def test_an_error_anywhere_leaves_the_arc_output_off(target):
    planned = fx.make_program("irb1400")
    data = next(iter(registry.get_target(target).emit(planned).values()))  # the program (ARCSTOP.sys after it)
    text = data.decode("latin-1")
    procs = _procedures(text)
    assert {"weld_on", "weld_off"} <= set(procs)  # LOCAL PROC read too
    main = text[text.index("\n  PROC ") + 1:].split("(")[0].split()[-1]
    arc = planned.cell.arc.arc_on_output
    # the program run without an error: every motion and wait passed
    outputs: dict[str, int] = {}
    counter = [0]
    run_rapid(procs, main, outputs, -1, counter)
    points = counter[0]
    assert outputs.get(arc) == 0 and points >= 6
    lit_at_error = 0
    for k in range(points):
        outputs, at_error = {}, []
        with pytest.raises(ErrorRaised):
            run_rapid(procs, main, outputs, k, [0], at_error)
        lit_at_error += at_error[0].get(arc, 0)
        assert outputs.get(arc) == 0, f"an error at the {k}-th motion or wait leaves {arc} at {outputs.get(arc)}"
    assert lit_at_error >= 2  # errors with the arc lit: the weld's motions and the arc-established wait


# ------------------------------------------------------------------ the INFORM V= unit


def test_every_weld_step_v_in_cm_min_is_the_tcp_speed_by_forward_kinematics():
    """The book on the HP6, the job in cm/min: each lit MOVL's V= read back (1 cm/min = 10 mm / 60 s)
    is the TCP speed pinocchio's FK measures in the middle of that step of the trajectory, within 1 %."""
    _, cell, planned = planned_sample("hp6", "book_linear_weld")
    cell = dataclasses.replace(planned.cell, targets={"inform": {"speed_unit": "cm/min"}})
    (data,) = registry.get_target("inform").emit(dataclasses.replace(planned, cell=cell)).values()
    assert jbi_check.parse(data)[0].speed_unit == "cm/min"
    _, moves, _ = readback.read_jbi(data)
    steps = [k for k, m in enumerate(planned.motions) if m.kind.value in ("linear", "circular")]
    cartesian = [m for m in moves if m.instruction in ("MOVL", "MOVC")]
    assert len(cartesian) == len(steps)
    traj = planned.trajectory
    model, frame = pinmodel.build_model(planned.robot)
    checked = 0
    for move, k in zip(cartesian, steps):
        if not move.lit or move.instruction != "MOVL":
            continue
        rows = np.flatnonzero(traj.motion == k)
        middle = rows[len(rows) // 4: 3 * len(rows) // 4]  # the ramps at the ends left out
        p = (pinmodel.fk(model, frame, traj.q[middle]) @ cell.tool.tcp)[:, :3, 3]
        measured_mm_s = np.median(np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(traj.t[middle])) / MM
        written_mm_s = float(move.speed.removeprefix("V=")) * 10.0 / 60.0
        assert written_mm_s == pytest.approx(measured_mm_s, rel=0.01)
        checked += 1
    assert checked >= 1
