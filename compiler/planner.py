"""The planner: weld program IR -> path models -> configurations -> motions -> timed trajectory.

`plan(program, cell)` only coordinates the stages (compiler.path, compiler.search, compiler.motions,
compiler.trajectory, compiler.report); it returns a `PlannedProgram` or raises `PlanningError` listing
every failure of the constraint table (compiler/constraints/).
"""

from __future__ import annotations

import time

import numpy as np

from compiler.bodies import build_scene
from compiler.errors import PlanningError
from compiler.motions import build_motions, joint_move_ends
from compiler.path import build_path
from compiler.program import Cell, PlannedProgram
from compiler.records import PlanReport
from compiler.report import build_report
from compiler.search import choose_configurations
from compiler.trajectory import check_trajectory, sample_trajectory
from compiler.transits import plan_transits
from importers.errors import InputError
from importers.ir import WeldProgram

STAGES = ("ik_s", "margins_s", "toppra_s", "paths_s", "search_s", "checks_s", "transits_s", "motions_s", "trajectory_s",
          "report_s")


def plan(program: WeldProgram, cell: Cell, *, progress=None) -> PlannedProgram:
    """Plan every path of `program` for the robot of `cell`; fail closed with every failure listed."""
    robot, settings = cell.robot, cell.settings
    # seconds by stage (ik, margins and toppra wherever they run; the other stages without them)
    stats = dict.fromkeys(STAGES, 0.0)
    t_start = time.perf_counter()
    if not program.paths:
        # bad input, not a failed check: nothing to plan (exit 2)
        raise InputError("the drawing has no weld path: no curve lies on a layer named as a WELD label",
                         file=program.source_file,
                         hint="put the seams on layers named like 'WELD 0 150 21.3 10 0' (`cad2robot inspect` lists "
                              "the layers read)")
    # which side of open faces the torch works from, when nothing else says: the robot's
    side_hint = (np.linalg.inv(cell.wobj) @ np.array([0.0, 0.0, 0.0, 1.0]))[:3]
    t0 = time.perf_counter()
    paths = [build_path(i, path, program, settings, side_hint) for i, path in enumerate(program.paths)]
    stats["paths_s"] += time.perf_counter() - t0
    stats["samples"] = sum(len(pm.samples.s) for pm in paths)
    scene = build_scene(cell, program)
    solutions, failures = choose_configurations(paths, cell, progress=progress, stats=stats, scene=scene)
    if progress is not None:
        progress(len(paths), len(paths), "timing")
    if failures:
        raise _planning_error(cell, failures)

    t0 = time.perf_counter()
    transits, failures = plan_transits(cell, scene, program, joint_move_ends(cell, paths, solutions))
    stats["transits_s"] += time.perf_counter() - t0
    if failures:
        raise _planning_error(cell, failures)
    t0, toppra_before = time.perf_counter(), stats["toppra_s"]
    motions, blocks = build_motions(cell, paths, solutions, stats, transits)
    t1 = time.perf_counter()
    stats["motions_s"] += t1 - t0 - (stats["toppra_s"] - toppra_before)
    trajectory, timeline = sample_trajectory(blocks, settings.time_step_s)
    traj_failures = check_trajectory(cell, trajectory, motions, paths, blocks, timeline)
    t2 = time.perf_counter()
    stats["trajectory_s"] += t2 - t1
    if traj_failures:
        raise _planning_error(cell, traj_failures)
    report = build_report(cell, motions, paths, solutions, blocks, timeline)
    stats["report_s"] += time.perf_counter() - t2
    stats["total_s"] = time.perf_counter() - t_start
    name = program.source_file.replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]
    return PlannedProgram(name=name, source_file=program.source_file, robot=robot, cell=cell, motions=tuple(motions),
                          trajectory=trajectory, report=report, weld_program=program, stats=stats)


def _planning_error(cell, failures) -> PlanningError:
    count = len(failures)
    more = f" and {count - 1} more (`cad2robot check` lists them all)" if count > 1 else ""
    return PlanningError(f"{count} check(s) failed on {cell.robot.name}: {failures[0].message}{more}",
                         failures=failures, report=PlanReport(robot=cell.robot.name, cell=cell.name,
                                                              failures=tuple(failures), planned=False))
