"""The planner: weld program IR -> path models -> configurations -> motions -> timed trajectory.

`plan(program, cell)` only coordinates the stages (compiler.path, compiler.search, compiler.motions,
compiler.trajectory, compiler.report); it returns a `PlannedProgram` or raises `PlanningError` listing
every failure of the constraint table (compiler/constraints/).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from compiler.bodies import build_scene
from compiler.errors import PlanningError
from compiler.motions import build_motions, joint_move_ends
from compiler.path import build_path
from compiler.program import Cell, PlannedProgram
from compiler.records import PlanReport, RestartReport
from compiler.report import build_report
from compiler.restarts import MAX_PARTS, can_split, split_where_needed
from compiler.search import choose_configurations
from compiler.trajectory import check_trajectory, sample_trajectory
from compiler.transits import plan_transits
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
        raise PlanningError("the drawing has no weld paths (no layer named WELD ...)", file=program.source_file,
                            hint="put the seams on layers named like 'WELD 0 150 21.3 10 0'")
    # which side of open faces the torch works from, when nothing else says: the robot's
    side_hint = (np.linalg.inv(cell.wobj) @ np.array([0.0, 0.0, 0.0, 1.0]))[:3]
    t0 = time.perf_counter()
    paths = [build_path(i, path, program, settings, side_hint) for i, path in enumerate(program.paths)]
    stats["paths_s"] += time.perf_counter() - t0
    stats["samples"] = sum(len(pm.samples.s) for pm in paths)
    scene = build_scene(cell, program)
    solutions, failures = choose_configurations(paths, cell, progress=progress, stats=stats, scene=scene)
    restarts: tuple[RestartReport, ...] = ()
    notes: dict[int, str] = {}
    if failures and settings.allow_restarts:
        split = split_where_needed(program, paths, solutions, failures, cell, scene, stats, side_hint)
        if split is not None:
            program, restarts, notes = split
            t0 = time.perf_counter()
            paths = [build_path(i, path, program, settings, side_hint) for i, path in enumerate(program.paths)]
            stats["paths_s"] += time.perf_counter() - t0
            solutions, failures = choose_configurations(paths, cell, progress=progress, stats=stats, scene=scene)
    if progress is not None:
        progress(len(paths), len(paths), "timing")
    if failures:
        splittable = any(solution is None and not pm.failures and can_split(pm.path)
                         for pm, solution in zip(paths, solutions))
        raise _planning_error(cell, failures, restarts, splittable, tried=settings.allow_restarts)

    t0 = time.perf_counter()
    transits, failures = plan_transits(cell, scene, program, joint_move_ends(cell, paths, solutions))
    stats["transits_s"] += time.perf_counter() - t0
    if failures:
        raise _planning_error(cell, failures, restarts)
    t0, toppra_before = time.perf_counter(), stats["toppra_s"]
    motions, blocks = build_motions(cell, paths, solutions, stats, transits, notes=notes)
    t1 = time.perf_counter()
    stats["motions_s"] += t1 - t0 - (stats["toppra_s"] - toppra_before)
    trajectory, timeline = sample_trajectory(blocks, settings.time_step_s)
    traj_failures = check_trajectory(cell, trajectory, motions, paths, blocks, timeline)
    t2 = time.perf_counter()
    stats["trajectory_s"] += t2 - t1
    if traj_failures:
        raise _planning_error(cell, traj_failures, restarts)
    report = build_report(cell, motions, paths, solutions, blocks, timeline)
    if restarts:
        report = dataclasses.replace(report, restarts=restarts)
    stats["report_s"] += time.perf_counter() - t2
    stats["total_s"] = time.perf_counter() - t_start
    name = program.source_file.replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]
    return PlannedProgram(name=name, source_file=program.source_file, robot=robot, cell=cell, motions=tuple(motions),
                          trajectory=trajectory, report=report, weld_program=program, stats=stats)


def _planning_error(cell, failures, restarts=(), splittable=False, tried=False) -> PlanningError:
    count = len(failures)
    more = f" and {count - 1} more (`cad2robot check` lists them all)" if count > 1 else ""
    # a weld that no one configuration makes may plan in parts, if the process allows restarts
    offer = None
    if splittable and tried:
        offer = f"no split of a failing path into at most {MAX_PARTS} parts with restarts plans either"
    elif splittable:
        offer = ("a path that fails may plan in parts with restarts if the cell allows them "
                 "([weld] allow_restarts = true)")
    return PlanningError(f"{count} check(s) failed on {cell.robot.name}: {failures[0].message}{more}",
                         hint=offer, failures=failures, report=PlanReport(robot=cell.robot.name, cell=cell.name,
                                                              failures=tuple(failures), planned=False,
                                                              restarts=tuple(restarts)))
