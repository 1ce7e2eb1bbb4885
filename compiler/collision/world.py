"""The static collision world and its batched clearance queries for capsules.

Everything in one frame (the robot base), metres; clearance is signed, negative inside an obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cad2robot.core.spatial import distances
from compiler.collision import kernels as K
from compiler.collision.bvh import Segments, TriangleTree
from compiler.collision.shapes import BoxObstacle, Capsule, CylinderObstacle, MeshObstacle, Obstacle

# Queries are answered in blocks of this many capsules: big enough that numpy's per-call cost
# vanishes, small enough that a block's working arrays stay in the processor's cache.
_BLOCK = 8192


@dataclass(frozen=True, eq=False)
class QueryStats:
    """How a batch was answered: by bounds alone, or with exact distances."""

    queries: int  # capsules asked about
    culled: int  # answered by bounds alone: no exact distance was computed for them
    exact: int  # capsules for which at least one exact distance was computed
    exact_pairs: int  # capsule-triangle and capsule-primitive exact distances computed

    def __add__(self, other: "QueryStats") -> "QueryStats":
        return QueryStats(
            self.queries + other.queries,
            self.culled + other.culled,
            self.exact + other.exact,
            self.exact_pairs + other.exact_pairs,
        )


@dataclass(frozen=True, eq=False)
class Clearance:
    """Signed clearance of a batch of capsules (leading shape S) to the nearest obstacle.

    Where `distance < cutoff` it is exact (within the world's tolerance, never below the truth),
    `obstacle` indexes `names` and the two points are the closest pair; elsewhere `distance` is
    a lower bound that is at least `cutoff`, `obstacle` is -1 and the points are NaN.
    """

    distance: np.ndarray  # S, m; negative: the capsule is inside by that much (see docs/collision.md)
    obstacle: np.ndarray  # S, int
    axis_point: np.ndarray  # S + (3,): the point of the capsule's axis nearest the obstacle
    obstacle_point: np.ndarray  # S + (3,): the nearest point of the obstacle's surface
    names: tuple[str, ...]  # the world's obstacle names, for messages
    cutoff: float
    stats: QueryStats

    @property
    def exact(self) -> np.ndarray:
        return self.obstacle >= 0

    def obstacle_name(self, index) -> str | None:
        """The name of the obstacle nearest to capsule `index` (None above the cutoff)."""
        k = int(self.obstacle[index])
        return self.names[k] if k >= 0 else None


@dataclass(frozen=True, eq=False)
class PairClearance:
    """Signed clearance between pairs of capsules (leading shape S), exact."""

    distance: np.ndarray  # S; negative: the capsules overlap by that much
    point1: np.ndarray  # S + (3,): nearest point of the first axis
    point2: np.ndarray  # S + (3,): nearest point of the second axis


def capsule_pairs_clearance(a1, b1, r1, a2, b2, r2) -> PairClearance:
    """Clearance between capsules (a1-b1, r1) and (a2-b2, r2), arrays (..., 3) broadcast together.

    The distance of the axes less both radii: exact, also in overlap, where it is minus the depth
    (two convex capsules separate by moving along their axes' common normal).
    """
    a1, b1, a2, b2 = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (a1, b1, a2, b2)))
    shape = a1.shape[:-1]
    rows = [np.ascontiguousarray(x.reshape(-1, 3).T) for x in (a1, b1, a2, b2)]
    d1 = rows[1] - rows[0]
    d2 = rows[3] - rows[2]
    dist, s, t = K.segment_segment(rows[0], d1, rows[2], d2)
    radii = np.broadcast_to(np.asarray(r1, dtype=float) + np.asarray(r2, dtype=float), shape).reshape(-1)
    p1 = rows[0] + s * d1
    p2 = rows[2] + t * d2
    return PairClearance((dist - radii).reshape(shape), p1.T.reshape(shape + (3,)), p2.T.reshape(shape + (3,)))


def body_pairs_clearance(a: np.ndarray, b: np.ndarray, radius: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """(N, P) clearances between the capsules i[k] and j[k] of N poses of one set of B capsules (end
    points a, b (N, B, 3), radii (B,)): `capsule_pairs_clearance(...).distance` (the same kernel on the
    same numbers), gathered straight into the kernel's (3, N * P) rows, without the closest points."""
    ends_a, ends_b = a.transpose(2, 0, 1), b.transpose(2, 0, 1)  # (3, N, B) views
    p, q = ends_a[:, :, i].reshape(3, -1), ends_a[:, :, j].reshape(3, -1)
    distance, _, _ = K.segment_segment(p, ends_b[:, :, i].reshape(3, -1) - p, q, ends_b[:, :, j].reshape(3, -1) - q)
    return distance.reshape(len(a), len(i)) - (radius[i] + radius[j])[None, :]


def capsule_travel(a0, b0, a1, b1) -> np.ndarray:
    """How far any point of a capsule moves when its end points go straight from a0, b0 to a1, b1.

    A point (1 - t) a + t b moves by (1 - t) da + t db, never more than the larger end move.
    """
    return np.maximum(distances(a0, a1), distances(b0, b1))


def max_step_for(clearance, threshold) -> np.ndarray:
    """How far every point of a capsule may move from a checked pose and stay `threshold` clear.

    Clearance is 1-Lipschitz in the motion of the capsule's points: a pose whose points are all
    within `clearance - threshold` of those of a pose with `clearance` has at least `threshold`.
    A lower bound (a value above the cutoff) works as well as an exact clearance.
    """
    return np.maximum(np.asarray(clearance, dtype=float) - threshold, 0.0)


def swept_clearance_bound(clearance0, clearance1, travel) -> np.ndarray:
    """A lower bound on the clearance along a motion between two checked poses.

    `travel` bounds the path length of every capsule point between them (`capsule_travel` for
    straight end-point motion). A pose reached after moving s has clearance >= c0 - s and
    >= c1 - (travel - s); the smaller of the two is largest at their crossing.
    """
    return 0.5 * (np.asarray(clearance0, dtype=float) + np.asarray(clearance1, dtype=float) - np.asarray(travel))


class _Primitive:
    """A box or cylinder as the kernels see it: its frame, signed distance and a bounding box."""

    def __init__(self, obstacle: BoxObstacle | CylinderObstacle):
        self.rotation = np.ascontiguousarray(obstacle.pose[:3, :3])
        self.origin = obstacle.pose[:3, 3].reshape(3, 1).copy()
        if isinstance(obstacle, BoxObstacle):
            self.half = 0.5 * obstacle.size
            self.sdf = K.box_sdf(self.half)
        else:
            self.half = np.array([obstacle.radius, obstacle.radius, 0.5 * obstacle.length])
            self.sdf = K.cylinder_sdf(obstacle.radius, 0.5 * obstacle.length)

    def nearest(self, seg: Segments, limit: np.ndarray, resolution: float):
        """(signed axis distance or a lower bound, t, obstacle point (3, m), examined, pairs)."""
        a = self.rotation.T @ (seg.a - self.origin)
        d = self.rotation.T @ seg.d
        lo = np.minimum(a, a + d)
        hi = np.maximum(a, a + d)
        # the gap between the segment's box and the obstacle's box, in its own frame: a lower bound
        gap = np.maximum(np.maximum(lo - self.half[:, None], -self.half[:, None] - hi), 0.0)
        bound = np.sqrt(K.dot(gap, gap))
        m = seg.count
        t = np.full(m, np.nan)
        point = np.full((3, m), np.nan)
        examined = bound <= limit
        idx = np.flatnonzero(examined)
        if len(idx):
            value, tt = K.segment_convex_sdf(a[:, idx], d[:, idx], self.sdf, resolution)
            p = a[:, idx] + tt * d[:, idx]
            _, grad = self.sdf(p)
            surface = p - value * grad
            bound[idx] = value
            t[idx] = tt
            point[:, idx] = self.rotation @ surface + self.origin
        return bound, t, point, examined, len(idx)


class Obstacles:
    """The static world, in the robot base frame, built once; clearance queries for capsules.

    `cutoff` (m): clearances below it are exact; above it a lower bound of at least `cutoff` is
    returned, which lets far capsules cost almost nothing. `tolerance` (m): how far above the
    truth an exact clearance may be (pruning stops when nothing can improve by more).
    """

    def __init__(self, obstacles: Sequence[Obstacle], cutoff: float = 0.05, tolerance: float = 1e-5):
        self.obstacles: tuple[Obstacle, ...] = tuple(obstacles)
        self.names: tuple[str, ...] = tuple(o.name for o in self.obstacles)
        if not np.isfinite(cutoff) or cutoff <= 0.0:
            raise ValueError(f"collision world: cutoff is {cutoff!r} m, it must be finite and > 0")
        if not 0.0 < tolerance <= 1e-4:
            raise ValueError(f"collision world: tolerance is {tolerance!r} m, it must be in (0, 1e-4]")
        self.cutoff = float(cutoff)
        self.tolerance = float(tolerance)
        models = []
        for obstacle in self.obstacles:
            if isinstance(obstacle, MeshObstacle):
                models.append(TriangleTree(obstacle.triangles))
            elif isinstance(obstacle, (BoxObstacle, CylinderObstacle)):
                models.append(_Primitive(obstacle))
            else:
                raise TypeError(f"{getattr(obstacle, 'name', obstacle)!r}: not an obstacle shape ({type(obstacle).__name__})")
        self._models = tuple(models)
        # world-frame bounding boxes, (3, k): the first cut, one box test per capsule and obstacle
        boxes = [self._bounding_box(o) for o in self.obstacles]
        self._box_low = np.array([lo for lo, _ in boxes]).reshape(-1, 3).T.copy()
        self._box_high = np.array([hi for _, hi in boxes]).reshape(-1, 3).T.copy()
        # cheap shapes first: what they find lowers the limit the big meshes are searched to
        self._order = tuple(
            sorted(range(len(models)), key=lambda i: len(self.obstacles[i].triangles) if isinstance(models[i], TriangleTree) else 0)
        )

    @staticmethod
    def _bounding_box(obstacle: Obstacle) -> tuple[np.ndarray, np.ndarray]:
        if isinstance(obstacle, MeshObstacle):
            corners = obstacle.triangles.reshape(-1, 3)
        else:
            half = 0.5 * obstacle.size if isinstance(obstacle, BoxObstacle) else np.array(
                [obstacle.radius, obstacle.radius, 0.5 * obstacle.length]
            )
            signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
            corners = (signs * half) @ obstacle.pose[:3, :3].T + obstacle.pose[:3, 3]
        return corners.min(axis=0), corners.max(axis=0)

    def capsule_clearance(self, a, b, radius, cutoff: float | None = None) -> Clearance:
        """Clearance of capsules a-b (arrays (..., 3)) of `radius` (scalar or broadcast to (...)).

        `cutoff` overrides the world's for this call.
        """
        cutoff = self.cutoff if cutoff is None else float(cutoff)
        a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
        if a.shape[-1:] != (3,):
            raise ValueError(f"capsule end points have shape {a.shape}, expected (..., 3)")
        shape = a.shape[:-1]
        a2 = a.reshape(-1, 3)
        b2 = b.reshape(-1, 3)
        r = np.broadcast_to(np.asarray(radius, dtype=float), shape).reshape(-1)
        # a NaN would fail every comparison of the walk and come out as "clear": refuse it
        if not (np.all(np.isfinite(a2)) and np.all(np.isfinite(b2))):
            raise ValueError("capsule clearance: an end point is not finite (check the poses fed in)")
        if not np.all((r >= 0.0) & np.isfinite(r)):
            raise ValueError("capsule clearance: a radius is negative or not finite")
        m = len(a2)
        distance = np.empty(m)
        obstacle = np.full(m, -1, dtype=np.int64)
        axis_point = np.full((m, 3), np.nan)
        obstacle_point = np.full((m, 3), np.nan)
        stats = QueryStats(0, 0, 0, 0)
        for start in range(0, m, _BLOCK):
            stop = min(start + _BLOCK, m)
            block = self._block(a2[start:stop], b2[start:stop], r[start:stop], cutoff)
            distance[start:stop], obstacle[start:stop], axis_point[start:stop], obstacle_point[start:stop], s = block
            stats = stats + s
        return Clearance(
            distance.reshape(shape),
            obstacle.reshape(shape),
            axis_point.reshape(shape + (3,)),
            obstacle_point.reshape(shape + (3,)),
            self.names,
            cutoff,
            stats,
        )

    def _block(self, a: np.ndarray, b: np.ndarray, r: np.ndarray, cutoff: float):
        ar = np.ascontiguousarray(a.T)
        seg = Segments.from_ends(ar, np.ascontiguousarray(b.T) - ar)
        m = seg.count
        reach = cutoff + r  # axis distance below which the clearance is below the cutoff
        # just above reach, so that a distance exactly at reach still counts as found
        best = np.nextafter(reach, np.inf)
        floor = np.full(m, np.inf)
        which = np.full(m, -1, dtype=np.int64)
        t = np.full(m, np.nan)
        point = np.full((3, m), np.nan)
        examined = np.zeros(m, dtype=bool)
        pairs = 0
        seg_low = np.minimum(seg.a, seg.a + seg.d)
        seg_high = np.maximum(seg.a, seg.a + seg.d)
        for k in self._order:
            model = self._models[k]
            gap = np.maximum(self._box_low[:, k : k + 1] - seg_high, seg_low - self._box_high[:, k : k + 1])
            np.maximum(gap, 0.0, out=gap)
            bound = np.sqrt(K.dot(gap, gap))
            near = bound <= best
            floor = np.where(near, floor, np.minimum(floor, bound))
            idx = np.flatnonzero(near)
            if not len(idx):
                continue
            part = seg if len(idx) == m else seg.take(idx)
            limit = best[idx]
            if isinstance(model, TriangleTree):
                answer = model.nearest(part, limit, self.tolerance)
                value, tk, pk, ek, nk = answer.distance, answer.t, answer.point, answer.examined, answer.exact_pairs
                exact = answer.triangle >= 0
            else:
                value, tk, pk, ek, nk = model.nearest(part, limit, 0.25 * self.tolerance)
                exact = ek
            examined[idx] |= ek
            pairs += nk
            # a value that is not exact is only a lower bound: it can never be the answer
            hit = exact & (value < limit)
            floor[idx] = np.where(hit, floor[idx], np.minimum(floor[idx], value))
            won = idx[hit]
            best[won] = value[hit]
            which[won] = k
            t[won] = tk[hit]
            point[:, won] = pk[:, hit]
        found = which >= 0
        clearance = np.where(found, best - r, np.maximum(floor - r, cutoff))
        axis = seg.a + t * seg.d
        axis[:, ~found] = np.nan
        stats = QueryStats(m, int(m - examined.sum()), int(examined.sum()), pairs)
        return clearance, which, axis.T, point.T, stats

    def sequence_clearance(self, a, b, radius, threshold: float, strides: Sequence[int] = (16, 4),
                           runs: np.ndarray | None = None) -> Clearance:
        """Clearance of K capsules at N consecutive samples (a, b (N, K, 3)), skipping what is
        provably clear: exact wherever the clearance is below `threshold`, else possibly only a
        lower bound of at least `threshold` (obstacle -1, points NaN).

        Clearance is 1-Lipschitz in the capsule's end points (`capsule_travel`), so a sample j
        has at least c_i - travel(i, j) for any checked sample i. Samples are checked on the
        coarse grid of `strides[0]` first, then on finer grids only where the nearest checked
        samples before and after do not prove `threshold`, finally one by one.
        `runs` (N,): ids of
        runs of samples (consecutive, e.g. the paths of a batch) that are measured as if each
        were alone.
        """
        if not threshold <= self.cutoff:
            raise ValueError(f"sequence clearance: threshold {threshold!r} m is above the cutoff {self.cutoff} m")
        a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
        if a.ndim != 3 or a.shape[-1] != 3:
            raise ValueError(f"sequence clearance: end points have shape {a.shape}, expected (N, K, 3)")
        n, k = a.shape[:2]
        r = np.broadcast_to(np.asarray(radius, dtype=float), (n, k))
        flat_a, flat_b = a.reshape(-1, 3), b.reshape(-1, 3)
        distance = np.full((n, k), -np.inf)
        obstacle = np.full((n, k), -1, dtype=np.int64)
        axis_point = np.full((n, k, 3), np.nan)
        obstacle_point = np.full((n, k, 3), np.nan)
        checked = np.zeros((n, k), dtype=bool)
        settled = np.zeros((n, k), dtype=bool)
        stats = QueryStats(0, 0, 0, 0)
        samples = np.arange(n)
        # the grid starts again at each run (one path of a batch): every run gets exactly the values it
        # would get alone, as its first and last samples are always checked, no bound crosses a run
        if runs is None:
            local, last = samples, samples == n - 1
        else:
            runs = np.asarray(runs)
            first = np.concatenate([[True], runs[1:] != runs[:-1]])
            local = samples - np.maximum.accumulate(np.where(first, samples, 0))
            last = np.concatenate([runs[1:] != runs[:-1], [True]])
        for stride in (*strides, 1):
            on_grid = (local % max(int(stride), 1) == 0) | last
            todo = on_grid[:, None] & ~settled & ~checked
            if todo.any():
                got = self.capsule_clearance(a[todo], b[todo], r[todo])
                distance[todo] = got.distance
                obstacle[todo] = got.obstacle
                axis_point[todo] = got.axis_point
                obstacle_point[todo] = got.obstacle_point
                checked |= todo
                stats = stats + got.stats
            if stride <= 1:
                break
            # the nearest checked sample before and after each sample, per capsule
            index = np.where(checked, samples[:, None], -1)
            before = np.maximum.accumulate(index, axis=0)
            index = np.where(checked, samples[:, None], n)
            after = np.minimum.accumulate(index[::-1], axis=0)[::-1]
            cols = np.arange(k)[None, :]
            bound = np.full((n, k), -np.inf)
            for near in (before, after):
                ok = (near >= 0) & (near < n)
                # the checked sample's row of each capsule, gathered by flat index (take: a third of the
                # time of a[i, cols])
                flat = (np.clip(near, 0, n - 1) * k + cols).reshape(-1)
                a_near = flat_a.take(flat, axis=0).reshape(n, k, 3)
                b_near = flat_b.take(flat, axis=0).reshape(n, k, 3)
                travel = capsule_travel(a_near, b_near, a, b)
                bound = np.maximum(bound, np.where(ok, distance.reshape(-1).take(flat).reshape(n, k) - travel, -np.inf))
            proven = ~checked & (bound >= threshold)
            distance = np.where(proven, bound, distance)
            settled |= proven
        return Clearance(distance, obstacle, axis_point, obstacle_point, self.names, self.cutoff, stats)

    def clearance_of(self, capsules: Sequence[Capsule], cutoff: float | None = None) -> Clearance:
        """`capsule_clearance` for a list of `Capsule` values (one pose each)."""
        a = np.array([c.a for c in capsules]).reshape(-1, 3)
        b = np.array([c.b for c in capsules]).reshape(-1, 3)
        r = np.array([c.radius for c in capsules], dtype=float)
        return self.capsule_clearance(a, b, r, cutoff)
