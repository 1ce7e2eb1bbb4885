"""The configuration search: one IK branch per path, axes 4/6 unwrapped, and the torch's free turn
about its own axis chosen by dynamic programming over (samples x turn angles), checked by the constraints.

SI units; poses are TCP poses in the work object, the robot wants flange poses in its base frame.
`choose_configurations` runs it over every path of a program, in batches that share IK calls.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from compiler import constraints, deadline
from compiler.bodies import clearances, near_seam
from compiler.path import ORIENT_LENGTH, PathSamples
from compiler.records import Failure
from compiler.torch import rot_z

SCORE_CAP = 2.0  # margins beyond twice their threshold count as equally good
UNREACHABLE = -1e9
TURN_PENALTY = 0.05  # per grid step turned, against the sum of scores: turn only where margins gain


def tcp_poses(p, R, phi) -> np.ndarray:
    """TCP poses (N, 4, 4) in the work object with the torch turned by phi (N,) about its axis."""
    n = len(p)
    out = np.zeros((n, 4, 4))
    out[:, :3, :3] = R @ rot_z(np.broadcast_to(phi, (n,)))
    out[:, :3, 3] = p
    out[:, 3, 3] = 1.0
    return out


def flange_poses(tcp_in_wobj, wobj, tcp) -> np.ndarray:
    """Flange poses in the base frame: wobj @ TCP pose @ inv(tool TCP)."""
    return wobj @ tcp_in_wobj @ np.linalg.inv(tcp)


def turn_grid(turn: float, step: float) -> np.ndarray:
    """Turn angles searched: 0 and whole steps out to +-turn (just 0 for a torch that must not turn)."""
    if turn <= 1e-12:
        return np.zeros(1)
    k = int(math.floor(turn / step + 1e-9))
    grid = np.arange(-k, k + 1) * step
    if turn - k * step > 1e-6:
        grid = np.concatenate([[-turn], grid, [turn]])
    return grid


def knot_indices(s: np.ndarray, spacing, mandatory=()) -> np.ndarray:
    """Sample indices about `spacing` (a number, or one per sample) apart in s, first, last and
    `mandatory` ones included, with strictly increasing s."""
    must = set(int(i) for i in mandatory)
    gap = np.broadcast_to(np.asarray(spacing, dtype=float), s.shape)
    idx = [0]
    for i in range(1, len(s)):
        if s[i] <= s[idx[-1]] + 1e-12:
            continue
        if s[i] - s[idx[-1]] >= gap[i] - 1e-12 or i in must:
            idx.append(i)
    if s[-1] > s[idx[-1]] + 1e-12:
        idx.append(len(s) - 1)
    return np.array(idx)


def unwrap_wrist(q: np.ndarray, limits: np.ndarray, q_ref=None, margin: float = 0.0) -> np.ndarray:
    """Axes 4 and 6 made continuous along the samples, then moved by whole turns to sit best in range.

    Among the turns that keep `margin` from both limits along the whole path the one nearest
    `q_ref` wins (less travel in the joint move before); without one, the one with most room.
    """
    q = q.copy()
    valid = ~np.isnan(q).any(axis=1)
    if not valid.any():
        return q
    for axis in (3, 5):
        column = q[valid, axis]
        column = np.unwrap(column)
        lo, hi = limits[axis]
        # rounding is monotonic, so the shifted column's least, largest and first values are those of
        # the column shifted: (column + c).min() == column.min() + c, bit for bit
        least, largest, first = column.min(), column.max(), column[0]
        best_turns, best_key = 0, None
        for turns in range(-2, 3):
            shift = 2 * math.pi * turns
            room = min((least + shift) - lo, hi - (largest + shift))
            near = 0.0 if q_ref is None else abs((first + shift) - q_ref[axis])
            key = (round(min(room - margin, 0.0), 9), -near)
            if best_key is None or key > best_key:
                best_turns, best_key = turns, key
        q[valid, axis] = column + 2 * math.pi * best_turns
    return q


_TURN = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 1.0]) * 2 * math.pi
_NO_WRAP = np.array([0, 1, 2, 4])  # axes whose IK angle is their position (4 and 6 go round by whole turns)


def _joint_steps(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    """|qb - qa| per axis with axes 4 and 6 taken the short way round (..., 6)."""
    d = qb - qa
    d[..., 3::2] -= _TURN[3::2] * np.rint(d[..., 3::2] / (2 * math.pi))
    return np.abs(d)


@dataclass(frozen=True)
class Candidate:
    branch: int
    phi: np.ndarray  # (N,) turn about the torch axis at every sample
    score: float  # bottleneck of the normalised margins on the knots (>= 1: every margin holds there)


@dataclass(eq=False)
class KnotSearch:
    """One path's search: the knots, the turn grid, and (once solved) IK and scores on knots x grid."""

    knots: np.ndarray  # (M,) sample indices
    grid: np.ndarray  # (K,) turn angles
    poses: np.ndarray  # (M * K, 4, 4) TCP poses in the work object, knot-major
    q: np.ndarray | None = None  # (M, K, B, 6) of the branches kept
    valid: np.ndarray | None = None  # (M, K, B)
    branches: np.ndarray | None = None  # (B,) branch numbers kept
    score: np.ndarray | None = None  # (M, K, B), UNREACHABLE where not valid
    collisions_measured: bool = False  # the states that collide are taken out (UNREACHABLE) already


def knot_search(samples: PathSamples, settings) -> KnotSearch:
    """The knots (about one turn step of allowed turning apart) and the TCP poses to solve on them."""
    grid = turn_grid(settings.turn_rad, settings.turn_step_rad)
    k_n = len(grid)
    step = settings.turn_step_rad
    spacing = step / max(settings.turn_rate_rad_m, 1e-9) if k_n > 1 else 0.010
    turn_ok = np.ones(len(samples.s), dtype=bool) if samples.turn_ok is None else samples.turn_ok
    edges = np.flatnonzero(turn_ok[1:] != turn_ok[:-1])
    # where the turn must hold the search only needs the margins, so it looks three times less often
    gaps = np.where(turn_ok, max(spacing, 1e-4), 3.0 * max(spacing, 1e-4))
    knots = knot_indices(samples.s, gaps, mandatory=np.concatenate([edges, edges + 1]))
    m_n = len(knots)
    p, R = samples.p[knots], samples.R[knots]
    poses = tcp_poses(np.repeat(p, k_n, axis=0), np.repeat(R, k_n, axis=0), np.tile(grid, m_n))
    return KnotSearch(knots, grid, poses)


def solve_knots(robot, wobj, tcp, searches: list[KnotSearch], score_fn, *, stats=None, strict=True) -> None:
    """IK and scores of several paths' searches at once (one IK and one margin call for all: the
    work per path is small, the cost per call is not). Fills q, valid, branches and score in place."""
    if not searches:
        return
    t0 = time.perf_counter()
    q_all = robot.ik(flange_poses(np.concatenate([sr.poses for sr in searches]), wobj, tcp))
    if stats is not None:
        stats["ik_s"] = stats.get("ik_s", 0.0) + time.perf_counter() - t0
    rows, start = [], 0
    for sr in searches:
        m_n, k_n = len(sr.knots), len(sr.grid)
        q = q_all[start : start + m_n * k_n].reshape(m_n, k_n, 8, 6)
        start += m_n * k_n
        valid = ~np.isnan(q).any(axis=-1)
        # only branches that reach every knot at some turn can cover the path (strict) or most of it
        keep = valid.any(axis=1).all(axis=0) if strict else valid.any(axis=(0, 1))
        sr.branches = np.flatnonzero(keep)
        sr.q, sr.valid = q[:, :, sr.branches], valid[:, :, sr.branches]
        sr.score = np.full((m_n, k_n, len(sr.branches)), UNREACHABLE)
        if len(sr.branches) and sr.valid.any():
            rows.append(sr.q[sr.valid])
    if rows:
        t0 = time.perf_counter()
        scores = np.minimum(score_fn(np.concatenate(rows)), SCORE_CAP)
        if stats is not None:
            stats["margins_s"] = stats.get("margins_s", 0.0) + time.perf_counter() - t0
        start = 0
        for sr in searches:
            if len(sr.branches) and sr.valid.any():
                count = int(sr.valid.sum())
                sr.score[sr.valid] = scores[start : start + count]
                start += count


def candidates(robot, wobj, tcp, samples: PathSamples, settings, score_fn, *, stats=None, strict=True,
               search: KnotSearch | None = None) -> list[Candidate]:
    """Branches with their best turn profile, best bottleneck first (unreachable branches left out).

    DP over knots (about one turn step of allowed turning apart) x turn grid, per branch: the value
    of a state is (smallest score so far, sum of scores); a move between knots may change the turn
    by what the turn rate allows over that distance, and must not need joint speeds beyond the
    limits at the sample speed (that rules out wrist flips and axis-4/6 swings between knots).
    `strict=False` drops that rule: used only to explain why no configuration exists.
    `search`: the path's knot search already solved by `solve_knots` (with the same `strict`).
    """
    if search is None:
        search = knot_search(samples, settings)
        solve_knots(robot, wobj, tcp, [search], score_fn, stats=stats, strict=strict)
    return candidates_of(robot, settings, [(samples, search)], strict=strict)[0]


def candidates_of(robot, settings, jobs, *, strict=True) -> list[list[Candidate]]:
    """`candidates` of several paths, each (samples, its knot search solved by `solve_knots`): the
    paths with as many knots, turns and branches are searched together, their DP steps one array
    operation for all (every number as for the path alone: the operations are element by element)."""
    out: list = [[] for _ in jobs]
    shapes: dict = {}
    for k, (_, search) in enumerate(jobs):
        if len(search.branches):
            shapes.setdefault(search.score.shape, []).append(k)
    for group in shapes.values():
        found = _dp([jobs[k] for k in group], robot, settings, strict)
        for k, cands in zip(group, found):
            out[k] = cands
    return out


def _dp(jobs, robot, settings, strict: bool) -> list[list[Candidate]]:
    """The DP of `candidates` for G paths of one shape (M knots, K turns, B branches), stacked on a
    first axis; each path's moves, values and back pointers are exactly those it gets alone."""
    grid = jobs[0][1].grid
    m_n, k_n, nb = jobs[0][1].score.shape
    g_n = len(jobs)
    step = settings.turn_step_rad
    q = np.stack([search.q for _, search in jobs])  # (G, M, K, B, 6)
    valid = np.stack([search.valid for _, search in jobs])
    score = np.stack([search.score for _, search in jobs])
    ds = np.array([np.diff(smp.s[search.knots]) for smp, search in jobs]).reshape(g_n, m_n - 1)
    speed = np.array([np.maximum(smp.speed[search.knots][1:], smp.speed[search.knots][:-1])
                      for smp, search in jobs]).reshape(g_n, m_n - 1)
    vlim = robot.velocity_limits * settings.max_joint_speed_ratio
    best_min = score[:, 0].copy()
    best_sum = np.where(valid[:, 0], score[:, 0], UNREACHABLE)
    back = np.zeros((g_n, m_n, k_n, nb), dtype=np.int64)
    shift_max = np.zeros((g_n, max(m_n - 1, 0)), dtype=np.int64)
    if k_n > 1:
        shift_max = np.minimum(np.floor(settings.turn_rate_rad_m * ds / step + 1e-9).astype(np.int64), k_n - 1)
        for g, (smp, search) in enumerate(jobs):
            # the torch holds its turn between knots where it may not turn (every sample after the first;
            # the first may be the last of a weld, at the same place as the first of its escape)
            turn_ok = np.ones(len(smp.s), dtype=bool) if smp.turn_ok is None else smp.turn_ok
            turning = np.concatenate([[0], np.cumsum(turn_ok)])  # turning[i]: samples before i that may turn
            knots = search.knots
            shift_max[g, turning[knots[1:] + 1] == turning[knots[:-1] + 1]] = 0
    top = int(shift_max.max()) if shift_max.size else 0
    # which moves between neighbouring knots the joints can follow, for every shift at once:
    # ok[shift][g, m, k_to, b] for the move knot m -> m + 1 from turn k_to - shift to k_to
    ok_by_shift = {}
    moving = (ds > 1e-9) & (speed > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = np.where(moving, speed / np.where(ds > 1e-9, ds, 1.0), 0.0)
    allowed = 2.0 * ds / ORIENT_LENGTH + 0.05  # reorienting in place: joints move about as much as the torch turns
    for shift in range(-top, top + 1):
        k_to = np.arange(max(0, shift), min(k_n, k_n + shift))
        steps = _joint_steps(q[:, :-1][:, :, k_to - shift], q[:, 1:][:, :, k_to])  # (G, M-1, K', B, 6)
        steps = np.nan_to_num(steps, nan=np.inf)
        # the largest over the axes, axis by axis (a max reduction over 6 is slow; the same values)
        needed = steps[..., 0] * rate[:, :, None, None] / vlim[0]
        still = steps[..., 0].copy()
        whole = steps[..., 0].copy()
        for axis in range(1, 6):
            np.maximum(needed, steps[..., axis] * rate[:, :, None, None] / vlim[axis], out=needed)
            np.maximum(still, steps[..., axis], out=still)
            if axis in _NO_WRAP:
                np.maximum(whole, steps[..., axis], out=whole)
        still = still <= allowed[:, :, None, None]
        # IK gives every axis within one turn: an axis that does not wrap (1, 2, 3, 5) seen more than
        # half a turn away at the next knot went round through +-180 deg, which it cannot (at a slow
        # weld speed the half turn would otherwise pass the speed rule)
        whole = whole <= math.pi
        ok = np.where(moving[:, :, None, None], (needed <= 1.0) & whole, still)
        # the turns k_to - shift -> k_to are contiguous ranges: slices (views), not index arrays
        lo, hi = max(0, shift), min(k_n, k_n + shift)
        ok_by_shift[shift] = (slice(lo, hi), slice(lo - shift, hi - shift), np.arange(lo - shift, hi - shift)[:, None],
                              TURN_PENALTY * abs(shift), ok & (abs(shift) <= shift_max)[:, :, None, None])
    for m in range(1, m_n):
        new_min = np.full((g_n, k_n, nb), UNREACHABLE * 2)
        new_sum = np.full((g_n, k_n, nb), UNREACHABLE * 2)
        arg = back[:, m]
        score_m = score[:, m]
        for shift, (to, frm, k_from, penalty, ok_all) in ok_by_shift.items():
            active = abs(shift) <= shift_max[:, m - 1]  # the paths that may turn this much here
            if not active.any():
                continue
            score_to = score_m[:, to]
            cand_min = np.minimum(best_min[:, frm], score_to)
            cand_sum = best_sum[:, frm] + score_to - penalty
            if strict:
                cand_min = np.where(ok_all[:, m - 1], cand_min, UNREACHABLE * 2)
            cur_min, cur_sum = new_min[:, to], new_sum[:, to]
            better = (cand_min > cur_min + 1e-9) | ((np.abs(cand_min - cur_min) <= 1e-9) & (cand_sum > cur_sum))
            better &= active[:, None, None]
            np.copyto(cur_min, cand_min, where=better)
            np.copyto(cur_sum, cand_sum, where=better)
            np.copyto(arg[:, to], k_from, where=better)
        best_min, best_sum = new_min, new_sum

    # each branch's best final turn: the largest (bottleneck, sum), the last turn among equals (what
    # np.lexsort((sum, bottleneck))[-1] picks), then traced back
    top_min = best_min.max(axis=1, keepdims=True)
    at_top = best_min == top_min
    sums = np.where(at_top, best_sum, -np.inf)
    at_top &= sums == sums.max(axis=1, keepdims=True)
    k_end = k_n - 1 - np.argmax(at_top[:, ::-1], axis=1)  # (G, B)
    trace = np.zeros((g_n, m_n, nb), dtype=np.int64)
    trace[:, -1] = k_end
    g_index, b_index = np.arange(g_n)[:, None], np.arange(nb)[None, :]
    for m in range(m_n - 1, 0, -1):
        trace[:, m - 1] = back[g_index, m, trace[:, m], b_index]
    out = []
    for g, (smp, search) in enumerate(jobs):
        found = []
        knot_s = smp.s[search.knots]
        for b in range(nb):
            bottleneck = best_min[g, k_end[g, b], b]
            if bottleneck <= UNREACHABLE / 2:
                continue
            turns = grid[trace[g, :, b]]
            phi = np.interp(smp.s, knot_s, turns) if m_n > 1 else np.full(len(smp.s), turns[0])
            found.append((float(bottleneck), float(best_sum[g, k_end[g, b], b]),
                          Candidate(int(search.branches[b]), phi, float(bottleneck))))
        found.sort(key=lambda item: (-item[0], -item[1]))
        out.append([c for _, _, c in found])
    return out


def branch_solutions(robot, wobj, tcp, jobs, *, stats=None) -> list[tuple[np.ndarray, np.ndarray]]:
    """(q (N, 6) of the candidate's branch, TCP poses (N, 4, 4)) for each (samples, candidate) job,
    NaN where the branch does not exist; axes 4 and 6 as IK gives them. One IK call for all jobs."""
    poses = [tcp_poses(samples.p, samples.R, candidate.phi) for samples, candidate in jobs]
    if not poses:
        return []
    t0 = time.perf_counter()
    q_all = robot.ik(flange_poses(np.concatenate(poses), wobj, tcp))
    if stats is not None:
        stats["ik_s"] = stats.get("ik_s", 0.0) + time.perf_counter() - t0
    out, start = [], 0
    for (_, candidate), pose in zip(jobs, poses):
        out.append((q_all[start : start + len(pose), candidate.branch, :], pose))
        start += len(pose)
    return out


def solve_branch(robot, wobj, tcp, samples: PathSamples, candidate: Candidate, q_ref=None, *, stats=None, margin=0.0):
    """Joint solution (N, 6) of the candidate's branch at every sample, NaN where it does not exist."""
    (q, poses), = branch_solutions(robot, wobj, tcp, [(samples, candidate)], stats=stats)
    return unwrap_wrist(q, robot.joint_limits, q_ref, margin), poses


# ----------------------------------------------------------------------------- the whole program

SEARCH_BATCH_POSES = 16384  # knot poses solved together across paths (IK and margins per call)


@dataclass(frozen=True, eq=False)
class Solution:
    """The configuration chosen for one path, its checked values, and the arc-off speeds it allows."""

    candidate: Candidate
    q: np.ndarray  # (N, 6) joint solution at every sample
    poses: np.ndarray  # (N, 4, 4) TCP poses in the work object (the free turn applied)
    values: dict  # constraint name -> (N,) values, as checked
    speeds: tuple[float, ...]  # per piece: TCP speed (arc-off pieces slowed where the joints need it)
    accelerations: tuple[float, ...]  # per piece: TCP acceleration cap with the arc off


def choose_configurations(paths, cell, *, progress=None, stats: dict, scene=None) -> tuple[list, list]:
    """A checked configuration for every path, in order: (solutions, failures); None where a path failed.

    Paths are searched in batches (their knot searches and best candidates solved by shared IK and
    margin calls); each path's candidates are then checked in order of their margins, the first that
    passes every path-stage constraint wins, and the next path starts from where it ended.
    """
    robot, settings = cell.robot, cell.settings
    score_fn = constraints.score_function(robot, settings, cap=SCORE_CAP)
    margin = settings.joint_limit_margin_rad
    q_prev = np.asarray(cell.home_q, dtype=float)
    solutions, failures = [], []
    total = len(paths)
    # the ends of approaches, escapes and generated moves within nozzle_exempt_mm of the seam
    near = ({pm.index: near_seam(pm.samples.p, pm.weld_mask, cell.collision.nozzle_exempt_m) for pm in paths}
            if scene is not None else {})
    for batch in _batches(paths, cell, score_fn, stats):
        t0 = time.perf_counter()
        searches = {pm.index: search for pm, search in batch}
        searched = [(pm, search) for pm, search in batch if not pm.failures]
        found = {pm.index: cands for (pm, _), cands in
                 zip(searched, candidates_of(robot, settings, [(pm.samples, search) for pm, search in searched]))}
        stats["search_s"] += time.perf_counter() - t0
        ahead = _first_candidates_ahead(cell, [pm for pm, _ in batch], found, q_prev, margin, stats, scene, near)
        for pm, _ in batch:
            deadline.check(f"configuration search, path {pm.index + 1}")
            if progress is not None:
                progress(pm.index, total, f"path {pm.index + 1}")
            if pm.failures:
                failures.extend(pm.failures)
                solutions.append(None)
                continue
            chosen, first_failures = None, None
            queue, tried, repairs = list(found[pm.index]), set(), 0
            k = -1
            # bounded: each candidate is tried once (`tried`), the queue refilled at most MAX_COLLISION_REPAIRS times
            while queue:
                deadline.check(f"configuration search, path {pm.index + 1}")
                cand = queue.pop(0)
                key = (cand.branch, cand.phi.tobytes())
                if key in tried:
                    continue
                tried.add(key)
                k += 1
                if k == 0 and pm.index in ahead and np.array_equal(ahead[pm.index][0], q_prev):
                    _, q, poses, table, clear = ahead.pop(pm.index)  # solved with this very q_prev: the same numbers
                else:
                    clear = None
                    q, poses = solve_branch(robot, cell.wobj, cell.tool.tcp, pm.samples, cand, q_prev, stats=stats,
                                            margin=margin)
                    t0 = time.perf_counter()
                    reach = ~np.isnan(q).any(axis=1)
                    table = constraints.margin_table(robot, np.where(reach[:, None], q, 0.0)) if reach.any() else None
                    stats["margins_s"] += time.perf_counter() - t0
                t0 = time.perf_counter()
                fails, values = _check(pm, robot, settings, q, table, scene=scene, near=near.get(pm.index),
                                       clear=clear)
                stats["checks_s"] += time.perf_counter() - t0
                if not fails:
                    chosen = (cand, q, poses, values)
                    break
                if first_failures is None:
                    first_failures = fails
                if (repairs < MAX_COLLISION_REPAIRS and searches.get(pm.index) is not None
                        and _forbid_colliding_turns(searches[pm.index], cand, values, settings, scene,
                                                        near.get(pm.index))):
                    # the turn profile drove the torch or the arm into something: search again without
                    # the knot states it collided at (lazy collision checking: only turns that were tried)
                    repairs += 1
                    t0 = time.perf_counter()
                    queue = candidates(robot, cell.wobj, cell.tool.tcp, pm.samples, settings, score_fn, stats=stats,
                                       search=searches[pm.index])
                    stats["search_s"] += time.perf_counter() - t0
            if chosen is None:
                failures.extend(first_failures or _no_configuration(pm, cell, scene, near.get(pm.index)))
                solutions.append(None)
                continue
            t0 = time.perf_counter()
            speeds, accels = _air_speeds(pm, robot, chosen[1], chosen[3]["joint_speed"], settings)
            stats["checks_s"] += time.perf_counter() - t0
            solutions.append(Solution(*chosen, speeds, accels))
            q_prev = chosen[1][-1]
    return solutions, failures


MAX_COLLISION_REPAIRS = 6  # searches again per path after a turn profile collided


def _forbid_colliding_turns(search: KnotSearch, cand: Candidate, values: dict, settings, scene, near) -> bool:
    """After `cand` failed a clearance check: take out of the knot search every (knot, turn, branch)
    state that collides (measured at every knot the first time, so the DP no longer offers a turn
    that collides at a knot), and the states `cand` used next to the samples where it failed (a
    collision between knots). False when no clearance failed or the torch may not turn."""
    if len(search.grid) < 2 or search.score is None or scene is None:
        return False
    bad = np.zeros(len(cand.phi), dtype=bool)
    for name in ("torch_clearance", "link_clearance"):
        if name in values:
            with np.errstate(invalid="ignore"):
                bad |= values[name] < settings.threshold(name)
    b_index = np.flatnonzero(search.branches == cand.branch)
    if not bad.any() or not len(b_index):
        return False
    if not search.collisions_measured:
        search.collisions_measured = True
        m_n, k_n, nb = search.valid.shape
        states = np.flatnonzero(search.valid.reshape(-1))
        if len(states):
            q = search.q.reshape(-1, 6)[states]
            knot_of_state = states // (k_n * nb)
            tip_free = (np.zeros(len(search.knots), dtype=bool) if near is None else near[search.knots])[knot_of_state]
            hits = clearances(scene, q, tip_free).margin(settings) < 0.0
            search.score.reshape(-1)[states[hits]] = UNREACHABLE
    samples = np.flatnonzero(bad)
    m = np.clip(np.searchsorted(search.knots, samples, side="right") - 1, 0, len(search.knots) - 1)
    knots = np.unique(np.concatenate([m, np.minimum(m + 1, len(search.knots) - 1)]))
    turns = np.abs(search.grid[None, :] - cand.phi[search.knots[knots]][:, None]).argmin(axis=1)
    search.score[knots, turns, b_index[0]] = UNREACHABLE
    return True


def _check(pm, robot, settings, q, table, weld_mask=None, scene=None, near=None, clear=None):
    ctx = constraints.PathContext(robot, settings, q, pm.samples.s, pm.samples.speed,
                                  pm.weld_mask if weld_mask is None else weld_mask, margins=table, scene=scene,
                                  near_seam=near)
    if clear is not None:
        ctx.cache["clearances"] = clear  # measured with the batch, from these very q
    return constraints.check_path(ctx, pm.locate, pm.group)


def _batches(paths, cell, score_fn, stats):
    """Lists of (PathModel, KnotSearch or None) of every path in order; the knot searches of a batch
    are solved together before the batch is handed out."""
    batch, poses = [], 0
    for k, pm in enumerate(paths):
        t0 = time.perf_counter()
        search = None if pm.failures else knot_search(pm.samples, cell.settings)
        stats["paths_s"] += time.perf_counter() - t0
        batch.append((pm, search))
        if search is not None:
            poses += len(search.poses)
        if poses >= SEARCH_BATCH_POSES or k + 1 == len(paths):
            solve_knots(cell.robot, cell.wobj, cell.tool.tcp, [sr for _, sr in batch if sr is not None], score_fn,
                        stats=stats)
            yield batch
            batch, poses = [], 0


def _first_candidates_ahead(cell, batch, found, q_prev, margin, stats, scene=None, near=None) -> dict:
    """The best candidate of every path of a batch solved, its margins tabled and its clearances
    measured together, as if each path took its best candidate: {index: (q_prev assumed, q, poses,
    margin table, clearances or None)}. One clearance query for the batch, each path a run of its
    own (the same values as alone, whatever the batch). The
    wrist unwrapping depends on where the path before ended, so an entry holds only while its
    assumed q_prev is the real one (the search falls back to solving the path alone)."""
    robot, settings = cell.robot, cell.settings
    models = {pm.index: pm for pm in batch}
    jobs = [(pm.index, pm.samples, found[pm.index][0]) for pm in batch if found.get(pm.index)]
    solved = branch_solutions(robot, cell.wobj, cell.tool.tcp, [(smp, cand) for _, smp, cand in jobs], stats=stats)
    ahead, rows, runs, count = {}, [], [], 0
    for (pi, _, _), (q_raw, poses) in zip(jobs, solved):
        q = unwrap_wrist(q_raw, robot.joint_limits, q_prev, margin)
        reach = ~np.isnan(q).any(axis=1)
        ahead[pi] = (q_prev, q, poses, None, None)
        if reach.any():
            rows.append((pi, np.where(reach[:, None], q, 0.0)))
            # the checks and the report need of sigma_min each segment's smallest value and the values
            # below the threshold (runs of one check group, numbered through the batch)
            group = models[pi].group
            run = count + np.concatenate([[0], np.cumsum(group[1:] != group[:-1])])
            count = int(run[-1]) + 1
            runs.append(np.where(reach, run, -1))
        q_prev = q[-1]
    if rows:
        t0 = time.perf_counter()
        table = constraints.margin_table(robot, np.concatenate([r for _, r in rows]),
                                         sigma_runs=(np.concatenate(runs), settings.sigma_min))
        stats["margins_s"] += time.perf_counter() - t0
        start = 0
        for pi, r in rows:
            part = {key: value[start : start + len(r)] for key, value in table.items()}
            ahead[pi] = ahead[pi][:3] + (part, None)
            start += len(r)
    if rows and scene is not None:
        t0 = time.perf_counter()
        tip_free = np.concatenate([models[pi].weld_mask if near.get(pi) is None else near[pi] for pi, _ in rows])
        measured = clearances(scene, np.concatenate([r for _, r in rows]), tip_free,
                              sequence=constraints.sequence_threshold(settings),
                              runs=np.concatenate([np.full(len(r), pi) for pi, r in rows]))
        stats["checks_s"] += time.perf_counter() - t0
        start = 0
        for pi, r in rows:
            ahead[pi] = ahead[pi][:4] + (measured.part(start, start + len(r)),)
            start += len(r)
    return ahead


def _configuration_failure(location, text: str, hint: str) -> Failure:
    return Failure.at(location, "configuration", None, None,
                      constraints.message(location, "", None, None, "", hint, text=text))


def _no_configuration(pm, cell, scene=None, near=None) -> list[Failure]:
    """Why no branch covers a path: the samples no configuration reaches, or else the first flip."""
    robot, settings = cell.robot, cell.settings
    grid = turn_grid(settings.turn_rad, settings.turn_step_rad)
    smp = pm.samples
    n = len(smp.s)
    reach_any = np.zeros(n, dtype=bool)
    for phi in grid:
        q = robot.ik(flange_poses(tcp_poses(smp.p, smp.R, np.full(n, phi)), cell.wobj, cell.tool.tcp))
        reach_any |= ~np.isnan(q).any(axis=-1).all(axis=-1)
    reach = constraints.by_name("reach")
    out = [Failure.at(pm.locate(a), "reach", None, None,
                      constraints.message(pm.locate(a), reach.what, None, None, "",
                                          "move the work object closer to the robot, or change the torch angles or the tool"))
           for a, _ in constraints.runs(~reach_any, pm.group)]
    if not out:
        # every sample is reachable, but no one branch reaches them all: where the branch that covers
        # most of the path gives out, say why (a wrist flip through axis 5 = 0 is the usual reason)
        q0 = robot.ik(flange_poses(tcp_poses(smp.p, smp.R, np.zeros(n)), cell.wobj, cell.tool.tcp))
        covered = ~np.isnan(q0).any(axis=-1)
        best = int(np.argmax(covered.sum(axis=0)))
        if not covered[:, best].all() and covered[:, best].any():
            for a, b in constraints.runs(~covered[:, best], pm.group):
                edges = [e for e in (a - 1, b) if 0 <= e < n and covered[e, best]]
                if not edges:
                    continue
                edge = edges[0]
                table = constraints.margin_table(robot, q0[edge : edge + 1, best])
                for name in ("wrist", "shoulder", "elbow"):
                    check = constraints.by_name(name)
                    threshold = check.threshold(settings)
                    value = table[check.margin_key][0]
                    if value < threshold:
                        location = pm.locate(edge)
                        out.append(Failure.at(location, name, value, threshold, constraints.message(
                            location, check.what, value, threshold, check.unit,
                            check.hint + "; the path passes the singularity and would need a configuration change there")))
                        break
                else:
                    out.append(_configuration_failure(
                        pm.locate(a), "configuration change needed",
                        "the robot would have to change configuration here (not possible inside a linear move): "
                        "split the path, allow the torch to turn, or move the work object"))
    if not out:
        # every sample is reachable: let the best branch flip, and let the checks say where and why
        score_fn = constraints.score_function(robot, settings, cap=SCORE_CAP)
        found = candidates(robot, cell.wobj, cell.tool.tcp, smp, settings, score_fn, strict=False)
        if found:
            q, _ = solve_branch(robot, cell.wobj, cell.tool.tcp, smp, found[0], cell.home_q)
            reach = ~np.isnan(q).any(axis=1)
            table = constraints.margin_table(robot, np.where(reach[:, None], q, 0.0)) if reach.any() else None
            fails, _ = _check(pm, robot, settings, q, table, weld_mask=np.ones(n, dtype=bool), scene=scene, near=near)
            out.extend(fails)
    if not out:
        out.append(_configuration_failure(
            pm.locate(0), "no configuration",
            "no single robot configuration covers the whole path without a flip: "
            "split the path, allow the torch to turn, or move the work object"))
    return out


def _air_speeds(pm, robot, q: np.ndarray, ratio: np.ndarray, settings) -> tuple[tuple, tuple]:
    """Per piece (TCP speed, TCP acceleration cap). Approach and escape run at most at the label
    speed: slower where the joints could not follow, and with a TCP acceleration the joints can give
    (qdd = q'(s) a + q''(s) v^2, both kept in limits). Welds and reorientations keep theirs."""
    speeds, accels = [], []
    for j, pc in enumerate(pm.pieces):
        speed, accel = pc.speed, settings.air_acceleration_m_s2
        if pc.arc_on or pc.kind == "reorient":
            speeds.append(speed)
            accels.append(accel)
            continue
        mask = pm.piece_samples(j)
        worst = float(ratio[mask].max())
        if worst > settings.max_joint_speed_ratio:
            speed *= settings.max_joint_speed_ratio / worst
        qs, ss = q[mask], pc.s
        if len(ss) >= 3:
            gradient = _gradient_along(ss)
            slope = gradient(qs)
            d1 = np.abs(slope).max(axis=0)
            d2 = np.abs(gradient(slope)).max(axis=0)
            alim = robot.acceleration_limits
            # the path's curvature in joint space takes at most half of each joint's acceleration ...
            with np.errstate(divide="ignore"):
                v_curve = float(np.min(np.where(d2 > 1e-12, np.sqrt(0.5 * alim / np.maximum(d2, 1e-12)), np.inf)))
            speed = min(speed, v_curve)
            room = 0.9 * alim - d2 * speed**2  # >= 0.4 alim
            # ... and the TCP acceleration the rest
            with np.errstate(divide="ignore"):
                cap = float(np.min(np.where(d1 > 1e-9, room / np.maximum(d1, 1e-12), np.inf)))
            accel = min(settings.air_acceleration_m_s2, cap)
        speeds.append(speed)
        accels.append(accel)
    return tuple(speeds), tuple(accels)


def _gradient_along(x: np.ndarray):
    """f (n, ...) -> np.gradient(f, x, axis=0) for samples at x (n >= 2; edge_order 1): numpy's own
    expressions (uniform spacing when every step is equal, else the weights of uneven steps), with
    the weights worked out once for the several arrays sampled at the same x and without
    np.gradient's per-call argument handling."""
    dx = np.diff(x)
    uniform = bool((dx == dx[0]).all())
    if not uniform:
        dx1, dx2 = dx[0:-1], dx[1:]
        a = (-(dx2) / (dx1 * (dx1 + dx2)))[:, None]
        b = ((dx2 - dx1) / (dx1 * dx2))[:, None]
        c = (dx1 / (dx2 * (dx1 + dx2)))[:, None]

    def gradient(f: np.ndarray) -> np.ndarray:
        out = np.empty_like(f)
        if uniform:
            out[1:-1] = (f[2:] - f[:-2]) / (2.0 * dx[0])
            out[0] = (f[1] - f[0]) / dx[0]
            out[-1] = (f[-1] - f[-2]) / dx[0]
        else:
            out[1:-1] = a * f[:-2] + b * f[1:-1] + c * f[2:]
            out[0] = (f[1] - f[0]) / dx[0]
            out[-1] = (f[-1] - f[-2]) / dx[-1]
        return out

    return gradient
