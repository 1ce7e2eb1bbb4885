"""The planner: weld program IR -> path models -> configurations -> motions -> timed trajectory.

`plan(program, cell)` only coordinates the stages (compiler.path, compiler.search, compiler.motions,
compiler.trajectory, compiler.report); it returns a `PlannedProgram` or raises `PlanningError` listing
every failure of the constraint table (compiler/constraints/). A failed plan keeps what was planned up to
where it stopped (`PlanningError.partial`, docs/planner.md "A failed plan"), for report.json, traj.csv and
the preview; nothing can be emitted from it.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

from compiler import constraints, deadline
from compiler.bodies import build_scene, clearances, near_seam
from compiler.errors import PlanningError
from compiler.motions import build_motions, joint_move_ends
from compiler.path import build_path
from compiler.program import Cell, PlannedProgram
from compiler.records import Failure, Location, PlanReport, RestartReport
from compiler.report import build_report
from compiler.restarts import MAX_PARTS, can_split, split_where_needed
from compiler.search import SCORE_CAP, Solution, candidates, choose_configurations, solve_branch
from compiler.trajectory import check_trajectory, sample_trajectory
from compiler.transits import joint_line, plan_transits
from importers.errors import InputError
from importers.ir import WeldProgram

STAGES = ("ik_s", "margins_s", "toppra_s", "paths_s", "search_s", "checks_s", "transits_s", "motions_s", "trajectory_s",
          "report_s")


def plan(program: WeldProgram, cell: Cell, *, progress=None, max_plan_s: float | None = None) -> PlannedProgram:
    """Plan every path of `program` for the robot of `cell`; fail closed with every failure listed.

    `max_plan_s` (default compiler.deadline.MAX_PLAN_S): past it the plan stops with a PlanningError
    that says where it was (the loops of every stage look at the deadline)."""
    with deadline.limit(max_plan_s):
        return _plan(program, cell, progress)


def _plan(program: WeldProgram, cell: Cell, progress) -> PlannedProgram:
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
    _refuse_out_of_any_reach(program, cell)
    # which side of open faces the torch works from, when nothing else says: the robot's
    side_hint = (np.linalg.inv(cell.wobj) @ np.array([0.0, 0.0, 0.0, 1.0]))[:3]
    t0 = time.perf_counter()
    paths = [_build_path(i, path, program, settings, side_hint) for i, path in enumerate(program.paths)]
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
            paths = [_build_path(i, path, program, settings, side_hint) for i, path in enumerate(program.paths)]
            stats["paths_s"] += time.perf_counter() - t0
            solutions, failures = choose_configurations(paths, cell, progress=progress, stats=stats, scene=scene)
    if progress is not None:
        progress(len(paths), len(paths), "timing")
    if failures:
        splittable = any(solution is None and not pm.failures and can_split(pm.path)
                         for pm, solution in zip(paths, solutions))
        raise _failed(cell, program, paths, solutions, failures, scene, stats, "configuration search",
                      restarts=restarts, splittable=splittable, tried=settings.allow_restarts)

    deadline.check("joint moves")
    t0 = time.perf_counter()
    ends = joint_move_ends(cell, paths, solutions)
    transits, failures = plan_transits(cell, scene, program, ends)
    stats["transits_s"] += time.perf_counter() - t0
    if failures:
        raise _failed(cell, program, paths, solutions, failures, scene, stats, "joint moves", transits=transits,
                      restarts=restarts)
    deadline.check("timing the motions")
    t0, toppra_before = time.perf_counter(), stats["toppra_s"]
    motions, blocks = build_motions(cell, paths, solutions, stats, transits, notes=notes)
    t1 = time.perf_counter()
    stats["motions_s"] += t1 - t0 - (stats["toppra_s"] - toppra_before)
    deadline.check("sampling the trajectory")
    trajectory, timeline = sample_trajectory(blocks, settings.time_step_s)
    traj_failures = check_trajectory(cell, trajectory, motions, paths, blocks, timeline)
    t2 = time.perf_counter()
    stats["trajectory_s"] += t2 - t1
    if traj_failures:
        raise _failed(cell, program, paths, solutions, traj_failures, scene, stats, "trajectory",
                      built=(motions, blocks, trajectory, timeline), restarts=restarts)
    report = build_report(cell, motions, paths, solutions, blocks, timeline)
    if restarts:
        report = replace(report, restarts=restarts)
    stats["report_s"] += time.perf_counter() - t2
    stats["total_s"] = time.perf_counter() - t_start
    return PlannedProgram(name=_name(program), source_file=program.source_file, robot=robot, cell=cell, motions=tuple(motions),
                          trajectory=trajectory, report=report, weld_program=program, stats=stats)


def reach_bound_m(cell: Cell) -> float:
    """m: no TCP of this arm and tool is ever further than this from the robot's base origin.

    The triangle inequality along the OPW chain: the shoulder (a1, b, c1 from the base origin), the
    upper arm c2, the forearm to the wrist centre (c3, a2), the wrist to the flange c4, the flange to
    the TCP. A bound, not the data sheet's reach: it can never refuse a seam the arm can weld."""
    g = cell.robot.geometry
    return float(math.sqrt(g.a1**2 + g.b**2 + g.c1**2) + abs(g.c2) + math.hypot(g.c3, g.a2) + abs(g.c4)
                 + np.linalg.norm(cell.tool.tcp[:3, 3]))


# paths with a point this many times `reach_bound_m` from the base are refused before sampling; nearer
# ones go to the search, whose reach check says where along the seam it leaves reach, with the
# report of every segment (sampling them costs little: a seam within 2 x 2.2 m is at most metres long)
REFUSE_BEYOND_BOUND = 2.0


def _refuse_out_of_any_reach(program: WeldProgram, cell: Cell) -> None:
    """PlanningError, before anything is sampled, for every path with a drawn point beyond
    REFUSE_BEYOND_BOUND x `reach_bound_m` from the robot's base (a 300 m seam is not sampled,
    searched and then refused)."""
    bound = reach_bound_m(cell)
    failures = []
    for number, path in enumerate(program.paths, start=1):
        far, far_at = 0.0, None
        for k, seg in enumerate(path.segments):
            p = np.asarray(seg.points_m, dtype=float).reshape(-1, 3)
            if not len(p):
                continue
            d = np.linalg.norm(p @ cell.wobj[:3, :3].T + cell.wobj[:3, 3], axis=1)
            if d.max() > far:
                far, far_at = float(d.max()), k
        if far <= REFUSE_BEYOND_BOUND * bound:
            continue
        seg = path.segments[far_at]
        length = sum(float(np.linalg.norm(np.diff(np.asarray(s.points_m).reshape(-1, 3), axis=0), axis=1).sum())
                     for s in path.segments)
        head = f"{seg.source.file}:{seg.source.line}" if seg.source.line is not None else seg.source.file
        where = f"{head} layer {seg.source.layer!r}, path {number} segment {far_at + 1} ({seg.kind.value})"
        location = Location(number, far_at + 1, seg.kind.value, seg.source.layer, seg.source.line, None, where)
        text = (f"the path ({length:.4g} m long) has a point {far:.4g} m from the robot's base: out of reach of the "
                f"{cell.robot.name} with this tool in any configuration, which reaches at most {bound:.3g} m (its links and tool end to "
                f"end; refused beyond {REFUSE_BEYOND_BOUND:g}x that, it never refuses a seam the arm can weld)")
        failures.append(Failure.at(location, "reach", far, bound, constraints.message(
            location, "", None, None, "", "check the drawing's units (--units for a mesh) and the work object's "
            "origin in the cell", text=text), unit="m"))
    if failures:
        raise _planning_error(cell, failures)


def _build_path(i, path, program, settings, side_hint):
    deadline.check(f"sampling path {i + 1}")
    return build_path(i, path, program, settings, side_hint)


def _name(program) -> str:
    return program.source_file.replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]


# --------------------------------------------------------------------------- a failed plan


def _failed(cell, program, paths, solutions, failures, scene, stats, stage, *, transits=None, built=None,
            restarts=(), splittable=False, tried=False):
    """The PlanningError of a plan that stopped at `stage`, with what was planned up to there.

    Paths that failed the search get the configuration the search tried first (so the robot can be
    shown where it fails); every path whose configuration exists at all its samples is timed and
    sampled (joint moves direct unless they were routed already), unchecked beyond `stage`. The
    failures get their place: TCP (work object), joints and time where these are known.
    """
    if built is None:
        shown = _shown_solutions(cell, paths, solutions, scene)
        flown = [k for k, sol in enumerate(shown) if sol is not None and not np.isnan(sol.q).any()]
        motions = blocks = trajectory = timeline = None
        if flown:
            try:
                motions, blocks = build_motions(cell, [paths[k] for k in flown], [shown[k] for k in flown], stats,
                                                transits if len(flown) == len(paths) else None)
                trajectory, timeline = sample_trajectory(blocks, cell.settings.time_step_s)
            except (PlanningError, ValueError):  # no timing for what was planned: the report and the seams stay
                motions = blocks = trajectory = timeline = None
    else:
        shown = solutions
        motions, blocks, trajectory, timeline = built
    placed = [_place(f, cell, paths, shown, motions, trajectory, scene, transits) for f in failures]
    report = build_report(cell, motions, paths, shown, blocks, timeline, failures=placed, stopped_at=stage)
    if restarts:
        report = replace(report, restarts=tuple(restarts))
    error = _planning_error(cell, placed, restarts, splittable, tried)
    error.report = report
    error.partial = PlannedProgram(name=_name(program), source_file=program.source_file, robot=cell.robot, cell=cell,
                                   motions=tuple(motions or ()), trajectory=trajectory, report=report,
                                   weld_program=program, stats=stats)
    return error


def _shown_solutions(cell, paths, solutions, scene) -> list:
    """The solutions, with the configuration the search tried first on each path that failed (its
    margins' best branch solved from where the path before ended), or None where there is none."""
    robot, settings = cell.robot, cell.settings
    score_fn = constraints.score_function(robot, settings, cap=SCORE_CAP)
    q_prev = np.asarray(cell.home_q, dtype=float)
    out = []
    for pm, solution in zip(paths, solutions):
        if solution is not None:
            out.append(solution)
            q_prev = solution.q[-1]
            continue
        if pm.failures:  # failed before any configuration was looked for (the torch frame)
            out.append(None)
            continue
        found = (candidates(robot, cell.wobj, cell.tool.tcp, pm.samples, settings, score_fn)
                 or candidates(robot, cell.wobj, cell.tool.tcp, pm.samples, settings, score_fn, strict=False))
        if not found:
            out.append(None)
            continue
        q, poses = solve_branch(robot, cell.wobj, cell.tool.tcp, pm.samples, found[0], q_prev,
                                margin=settings.joint_limit_margin_rad)
        reach = ~np.isnan(q).any(axis=1)
        table = constraints.margin_table(robot, np.where(reach[:, None], q, 0.0)) if reach.any() else None
        near = near_seam(pm.samples.p, pm.weld_mask, cell.collision.nozzle_exempt_m) if scene is not None else None
        ctx = constraints.PathContext(robot, settings, q, pm.samples.s, pm.samples.speed, pm.weld_mask,
                                      margins=table, scene=scene, near_seam=near)
        _, values = constraints.check_path(ctx, pm.locate, pm.group)
        # flown at the label's speeds (not slowed where the joints could not follow: it is not checked)
        out.append(Solution(found[0], q, poses, values, tuple(pc.speed for pc in pm.pieces),
                            tuple(settings.air_acceleration_m_s2 for _ in pm.pieces)))
    return out


def _place(failure, cell, paths, shown, motions, trajectory, scene, transits):
    """The failure with its TCP (work object, m), the joints there and its time, where known."""
    robot = cell.robot

    def tcp_of(q):
        return tuple(float(v) for v in (np.linalg.inv(cell.wobj) @ robot.fk(q) @ cell.tool.tcp)[:3, 3])

    try:
        stage = constraints.by_name(failure.check).stage
    except KeyError:
        stage = constraints.PATH
    if stage == constraints.TRAJECTORY and failure.sample is not None and trajectory is not None:
        q = trajectory.q[failure.sample]
        return replace(failure, tcp_m=tcp_of(q), q=tuple(float(v) for v in q), t_s=float(trajectory.t[failure.sample]))
    if failure.kind == "transit" and transits is not None:
        # the joint move to path N (or home): where along its joint-space line the clearance is least
        ends = [(pm.index + 1, sol) for pm, sol in zip(paths, shown)]
        k = next((i for i, (number, _) in enumerate(ends) if number == failure.path), len(ends))
        q_a = cell.home_q if k == 0 else shown[k - 1].q[-1]
        q_b = cell.home_q if k == len(ends) else shown[k].q[0]
        line = joint_line(np.asarray(q_a, dtype=float), np.asarray(q_b, dtype=float))
        c = clearances(scene, line, np.zeros(len(line), dtype=bool))
        q = line[int(np.argmin(c.torch if failure.check == "torch_clearance" else c.links))]
        return replace(failure, tcp_m=tcp_of(q), q=tuple(float(v) for v in q))
    if failure.path is None or not 0 < failure.path <= len(paths):
        return failure
    pm = paths[failure.path - 1]
    k = _sample_of(pm, failure)
    if k is None:
        return failure
    out = replace(failure, tcp_m=tuple(float(v) for v in pm.samples.p[k]))
    solution = shown[pm.index]
    if solution is None or np.isnan(solution.q[k]).any():
        return out
    q = solution.q[k]
    out = replace(out, q=tuple(float(v) for v in q))
    if trajectory is not None and motions:
        on_path = np.flatnonzero([motions[int(m)].path_index == pm.index for m in trajectory.motion])
        if len(on_path):
            nearest = on_path[int(np.argmin(np.abs(trajectory.q[on_path] - q).max(axis=1)))]
            out = replace(out, t_s=float(trajectory.t[nearest]))
    return out


def _sample_of(pm, failure) -> int | None:
    """The path sample a failure is located at: its own sample when that is where it says, else the first
    sample at its segment, kind and distance."""
    key = (failure.segment, failure.kind, failure.distance_mm)

    def at(k):
        loc = pm.locate(k)
        return (loc.segment, loc.kind, loc.distance_mm) == key

    n = len(pm.samples.s)
    if failure.sample is not None and 0 <= failure.sample < n and at(failure.sample):
        return failure.sample
    return next((k for k in range(n) if at(k)), None)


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
