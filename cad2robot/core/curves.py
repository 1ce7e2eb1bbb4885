"""Exact curve primitives shared by the importers, the IR and the planner.

Unit-agnostic (the DXF reader holds them in mm, the IR in metres: `scaled` converts once).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

_EPS = 1e-12

# Gauss-Legendre nodes and weights on [0, 1], for arc lengths of ellipses and splines
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_X, _GL_W = (_GL_X + 1.0) / 2.0, _GL_W / 2.0


_max_reduce = np.maximum.reduce  # NaN propagates, as in np.max


def _vec(value) -> np.ndarray:
    array = np.asarray(value, dtype=float).reshape(3)
    array.setflags(write=False)
    return array


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (np.cross costs ~20x more on single vectors)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _norm(v) -> float:
    return math.sqrt(float(v[0]) ** 2 + float(v[1]) ** 2 + float(v[2]) ** 2)


def _unit(v: np.ndarray) -> np.ndarray:
    n = _norm(v)
    if n < _EPS:
        raise ValueError("zero-length direction")
    return v / n


def _apply(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    points = np.asarray(points, dtype=float)
    return points @ matrix[:3, :3].T + matrix[:3, 3]


class Curve:
    """Interface of every primitive.

    `evaluate(u)` and `derivative(u)` take parameters u in [0, 1] (any shape (N,)) and give
    (N, 3) points and d(point)/du. `flatten(chord_tol)` gives an (N, 3) polyline, start and
    end included, whose chords stay within `chord_tol` of the curve. `sample(max_step)`
    gives points, unit tangents and arc lengths spaced at most `max_step` apart along the
    curve. `reversed()`, `scaled(k)` and `transformed(M)` (4x4 affine) return new curves.
    """

    # slots, no instance dict: a 50 MB drawing makes half a million primitives, and a bulk
    # builder (importers/dxf/bulk.py) fills them field by field through the slot descriptors
    __slots__ = ()
    kind = "curve"

    @property
    def start(self) -> np.ndarray:
        return self.evaluate(np.array([0.0]))[0]

    def extent(self) -> float:
        """An upper bound of |coordinate| over the curve, from its defining data (no flattening:
        a reader checks it against its coordinate limit before anything is sampled)."""
        return float(np.max(np.abs(self.evaluate(np.linspace(0.0, 1.0, 65)))))

    @property
    def end(self) -> np.ndarray:
        return self.evaluate(np.array([1.0]))[0]

    @property
    def length(self) -> float:
        """Arc length from a dense polyline (exact overrides in Line, Arc, Polyline)."""
        dense = self.evaluate(np.linspace(0.0, 1.0, 4097))
        return float(np.linalg.norm(np.diff(dense, axis=0), axis=1).sum())

    def evaluate(self, u) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def derivative(self, u) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def flatten(self, chord_tol: float) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def sample(self, max_step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Points, unit tangents and arc length s, spaced evenly at most `max_step` apart.

        Generic version: invert a dense arc-length table. Line and Arc override it exactly.
        """
        dense_u = np.linspace(0.0, 1.0, 4097)
        dense = self.evaluate(dense_u)
        s_table = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
        total = s_table[-1]
        n = max(1, int(math.ceil(total / max_step - 1e-9)))
        s = np.linspace(0.0, total, n + 1)
        u = np.interp(s, s_table, dense_u)
        d = self.derivative(u)
        tangents = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), _EPS)
        return self.evaluate(u), tangents, s

    def reversed(self) -> "Curve":  # pragma: no cover - interface
        raise NotImplementedError

    def scaled(self, factor: float) -> "Curve":
        m = np.eye(4)
        m[:3, :3] *= factor
        return self.transformed(m)

    def transformed(self, matrix) -> "Curve":  # pragma: no cover - interface
        raise NotImplementedError


@dataclass(frozen=True, eq=False, slots=True)
class Line(Curve):
    """Straight segment from `p0` to `p1`."""

    p0: np.ndarray
    p1: np.ndarray
    kind = "line"

    def __post_init__(self):
        object.__setattr__(self, "p0", _vec(self.p0))
        object.__setattr__(self, "p1", _vec(self.p1))

    @property
    def start(self):
        return self.p0

    @property
    def end(self):
        return self.p1

    def extent(self) -> float:
        # the ufunc's own reduce: np.max's Python wrapper costs more than the work on 6 numbers
        return float(_max_reduce(np.abs(np.concatenate((self.p0, self.p1)))))

    @property
    def length(self) -> float:
        return _norm(self.p1 - self.p0)

    def evaluate(self, u):
        u = np.asarray(u, dtype=float).reshape(-1, 1)
        return self.p0 + u * (self.p1 - self.p0)

    def derivative(self, u):
        u = np.asarray(u, dtype=float).reshape(-1)
        return np.tile(self.p1 - self.p0, (u.size, 1))

    def flatten(self, chord_tol: float) -> np.ndarray:
        return np.array((self.p0, self.p1))

    def sample(self, max_step: float):
        length = self.length
        n = max(1, int(math.ceil(length / max_step - 1e-9)))
        s = np.linspace(0.0, length, n + 1)
        direction = (self.p1 - self.p0) / max(length, _EPS)
        return self.evaluate(s / max(length, _EPS)), np.tile(direction, (n + 1, 1)), s

    def reversed(self) -> "Line":
        return Line(self.p1, self.p0)

    def transformed(self, matrix) -> "Line":
        matrix = np.asarray(matrix, dtype=float)
        return Line(_apply(matrix, self.p0), _apply(matrix, self.p1))

    def scaled(self, factor: float) -> "Line":
        # transformed(diag(k)) without the products by zero: p k, and + 0.0 as its translation
        # adds (-0.0 becomes 0.0), so the same bits
        factor = float(factor)
        return Line(self.p0 * factor + 0.0, self.p1 * factor + 0.0)


@dataclass(frozen=True, eq=False, slots=True)
class Arc(Curve):
    """Circular arc: from `start_point`, turning `sweep` radians (0 < sweep <= 2 pi)
    counter-clockwise about the unit `normal`, around `center` at `radius`.

    A full circle has sweep = 2 pi and ends where it starts.
    """

    center: np.ndarray
    normal: np.ndarray
    radius: float
    start_point: np.ndarray
    sweep: float
    kind = "arc"

    def __post_init__(self):
        object.__setattr__(self, "center", _vec(self.center))
        object.__setattr__(self, "normal", _vec(_unit(np.asarray(self.normal, dtype=float))))
        object.__setattr__(self, "start_point", _vec(self.start_point))
        object.__setattr__(self, "radius", float(self.radius))
        object.__setattr__(self, "sweep", float(self.sweep))
        if not (self.radius > 0 and 0 < self.sweep <= 2 * math.pi + 1e-12):
            raise ValueError(f"arc with radius {self.radius} and sweep {self.sweep}")

    @property
    def _frame(self):
        e1 = (self.start_point - self.center) / self.radius
        e2 = _cross(self.normal, e1)
        return e1, e2

    @property
    def start(self):
        return self.start_point

    def extent(self) -> float:
        return float(_max_reduce(np.abs(self.center)) + self.radius)

    @property
    def length(self) -> float:
        return self.radius * self.sweep

    @property
    def mid(self) -> np.ndarray:
        return self.evaluate(np.array([0.5]))[0]

    def evaluate(self, u):
        u = np.asarray(u, dtype=float).reshape(-1, 1)
        e1, e2 = self._frame
        angle = u * self.sweep
        return self.center + self.radius * (np.cos(angle) * e1 + np.sin(angle) * e2)

    def derivative(self, u):
        u = np.asarray(u, dtype=float).reshape(-1, 1)
        e1, e2 = self._frame
        angle = u * self.sweep
        return self.radius * self.sweep * (-np.sin(angle) * e1 + np.cos(angle) * e2)

    def flatten(self, chord_tol: float) -> np.ndarray:
        ratio = min(max(chord_tol / self.radius, 0.0), 1.0)
        step = 2.0 * math.acos(1.0 - ratio) if ratio < 1.0 else math.pi
        n = max(1, int(math.ceil(self.sweep / max(step, 1e-9) - 1e-9)))
        return self.evaluate(np.linspace(0.0, 1.0, n + 1))

    def sample(self, max_step: float):
        n = max(1, int(math.ceil(self.length / max_step - 1e-9)))
        u = np.linspace(0.0, 1.0, n + 1)
        d = self.derivative(u)
        return self.evaluate(u), d / np.linalg.norm(d, axis=1, keepdims=True), u * self.length

    def reversed(self) -> "Arc":
        return Arc(self.center, -self.normal, self.radius, self.end, self.sweep)

    def transformed(self, matrix) -> Curve:
        """An arc under a similarity stays an arc; otherwise it becomes an `Ellipse`."""
        matrix = np.asarray(matrix, dtype=float)
        a = matrix[:3, :3]
        e1, e2 = self._frame
        u_axis, v_axis = a @ (self.radius * e1), a @ (self.radius * e2)
        nu, nv = _norm(u_axis), _norm(v_axis)
        similar = abs(nu - nv) <= 1e-12 * max(nu, nv) and abs(u_axis @ v_axis) <= 1e-12 * nu * nv
        if similar:
            normal = _cross(u_axis, v_axis)
            return Arc(_apply(matrix, self.center), normal, nu, _apply(matrix, self.start_point), self.sweep)
        return Ellipse(_apply(matrix, self.center), u_axis, v_axis, 0.0, self.sweep)


@dataclass(frozen=True, eq=False, slots=True)
class Ellipse(Curve):
    """Elliptical arc p(t) = center + cos(t) u_axis + sin(t) v_axis, t from t0 to t1 (t1 > t0).

    u_axis and v_axis are conjugate semi-diameters (perpendicular for a DXF ELLIPSE, not
    necessarily after an affine transform), which keeps the form closed under any affine map.
    """

    center: np.ndarray
    u_axis: np.ndarray
    v_axis: np.ndarray
    t0: float
    t1: float
    kind = "ellipse"

    def __post_init__(self):
        for name in ("center", "u_axis", "v_axis"):
            object.__setattr__(self, name, _vec(getattr(self, name)))
        object.__setattr__(self, "t0", float(self.t0))
        object.__setattr__(self, "t1", float(self.t1))
        if not self.t1 > self.t0:
            raise ValueError("ellipse parameter range is empty")

    def _t(self, u):
        return self.t0 + np.asarray(u, dtype=float).reshape(-1, 1) * (self.t1 - self.t0)

    def extent(self) -> float:
        return float(np.max(np.abs(self.center)) + np.linalg.norm(self.u_axis) + np.linalg.norm(self.v_axis))

    @property
    def length(self) -> float:
        """Gauss-Legendre quadrature of |dp/dt| over pieces of at most pi/8 (smooth integrand)."""
        n = max(1, int(math.ceil((self.t1 - self.t0) / (math.pi / 8))))
        edges = np.linspace(self.t0, self.t1, n + 1)
        width = (self.t1 - self.t0) / n
        t = (edges[:-1, None] + width * _GL_X[None, :]).reshape(-1, 1)
        speed = np.linalg.norm(-np.sin(t) * self.u_axis + np.cos(t) * self.v_axis, axis=1)
        return float((speed.reshape(n, -1) @ _GL_W).sum() * width)

    def evaluate(self, u):
        t = self._t(u)
        return self.center + np.cos(t) * self.u_axis + np.sin(t) * self.v_axis

    def derivative(self, u):
        t = self._t(u)
        return (self.t1 - self.t0) * (-np.sin(t) * self.u_axis + np.cos(t) * self.v_axis)

    def flatten(self, chord_tol: float) -> np.ndarray:
        semi = np.linalg.svd(np.stack([self.u_axis, self.v_axis], axis=1), compute_uv=False)
        a, b = float(semi[0]), float(max(semi[1], _EPS))
        kappa_max = a / (b * b)
        # sagitta of a chord of length L on curvature k is about k L^2 / 8
        chord = math.sqrt(8.0 * max(chord_tol, _EPS) / kappa_max)
        dt_max = chord / a  # |dp/dt| <= a
        n = max(2, int(math.ceil((self.t1 - self.t0) / dt_max)))
        return self.evaluate(np.linspace(0.0, 1.0, n + 1))

    def reversed(self) -> "Ellipse":
        # t -> -t swaps the direction: p(-t) = c + cos t u - sin t v
        return Ellipse(self.center, self.u_axis, -self.v_axis, -self.t1, -self.t0)

    def transformed(self, matrix) -> "Ellipse":
        matrix = np.asarray(matrix, dtype=float)
        a = matrix[:3, :3]
        return Ellipse(_apply(matrix, self.center), a @ self.u_axis, a @ self.v_axis, self.t0, self.t1)


@dataclass(frozen=True, eq=False, slots=True)
class Polyline(Curve):
    """Straight pieces through `points` (N >= 2, (N, 3)); used for already-flattened data."""

    points: np.ndarray
    kind = "polyline"

    def __post_init__(self):
        pts = np.array(self.points, dtype=float).reshape(-1, 3)
        if len(pts) < 2:
            raise ValueError("polyline needs two points")
        pts.setflags(write=False)
        object.__setattr__(self, "points", pts)

    @property
    def _s(self):
        return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(self.points, axis=0), axis=1))])

    @property
    def start(self):
        return self.points[0]

    @property
    def end(self):
        return self.points[-1]

    def extent(self) -> float:
        return float(np.max(np.abs(self.points)))

    @property
    def length(self) -> float:
        return float(self._s[-1])

    def evaluate(self, u):
        s_table = self._s
        s = np.clip(np.asarray(u, dtype=float).reshape(-1), 0.0, 1.0) * s_table[-1]
        return np.stack([np.interp(s, s_table, self.points[:, k]) for k in range(3)], axis=1)

    def derivative(self, u):
        s_table = self._s
        s = np.clip(np.asarray(u, dtype=float).reshape(-1), 0.0, 1.0) * s_table[-1]
        index = np.clip(np.searchsorted(s_table, s, side="right") - 1, 0, len(self.points) - 2)
        d = self.points[index + 1] - self.points[index]
        seg = np.linalg.norm(d, axis=1, keepdims=True)
        return d / np.maximum(seg, _EPS) * s_table[-1]

    def flatten(self, chord_tol: float) -> np.ndarray:
        return self.points.copy()

    def reversed(self) -> "Polyline":
        return Polyline(self.points[::-1])

    def transformed(self, matrix) -> "Polyline":
        return Polyline(_apply(np.asarray(matrix, dtype=float), self.points))


@dataclass(frozen=True, eq=False, slots=True)
class Composite(Curve):
    """Pieces joined end to end (an LWPOLYLINE of lines and bulge arcs, say)."""

    pieces: tuple = field(default_factory=tuple)
    kind = "composite"

    def __post_init__(self):
        object.__setattr__(self, "pieces", tuple(self.pieces))
        if not self.pieces:
            raise ValueError("composite needs at least one piece")

    @property
    def start(self):
        return self.pieces[0].start

    @property
    def end(self):
        return self.pieces[-1].end

    def extent(self) -> float:
        return max(piece.extent() for piece in self.pieces)

    @property
    def length(self) -> float:
        return float(sum(p.length for p in self.pieces))

    def _locate(self, u):
        lengths = np.array([p.length for p in self.pieces])
        edges = np.concatenate([[0.0], np.cumsum(lengths)]) / max(lengths.sum(), _EPS)
        u = np.clip(np.asarray(u, dtype=float).reshape(-1), 0.0, 1.0)
        index = np.clip(np.searchsorted(edges, u, side="right") - 1, 0, len(self.pieces) - 1)
        width = np.maximum(edges[index + 1] - edges[index], _EPS)
        return index, np.clip((u - edges[index]) / width, 0.0, 1.0), width

    def evaluate(self, u):
        index, local, _ = self._locate(u)
        out = np.empty((index.size, 3))
        for k, piece in enumerate(self.pieces):
            mask = index == k
            if mask.any():
                out[mask] = piece.evaluate(local[mask])
        return out

    def derivative(self, u):
        index, local, width = self._locate(u)
        out = np.empty((index.size, 3))
        for k, piece in enumerate(self.pieces):
            mask = index == k
            if mask.any():
                out[mask] = piece.derivative(local[mask]) / width[mask, None]
        return out

    def flatten(self, chord_tol: float) -> np.ndarray:
        parts = [self.pieces[0].flatten(chord_tol)]
        parts += [p.flatten(chord_tol)[1:] for p in self.pieces[1:]]
        return np.concatenate(parts)

    def sample(self, max_step: float):
        points, tangents, arclength, offset = [], [], [], 0.0
        for k, piece in enumerate(self.pieces):
            p, t, s = piece.sample(max_step)
            skip = 0 if k == 0 else 1
            points.append(p[skip:])
            tangents.append(t[skip:])
            arclength.append(s[skip:] + offset)
            offset += piece.length
        return np.concatenate(points), np.concatenate(tangents), np.concatenate(arclength)

    def reversed(self) -> "Composite":
        return Composite(tuple(p.reversed() for p in reversed(self.pieces)))

    def transformed(self, matrix) -> "Composite":
        return Composite(tuple(p.transformed(matrix) for p in self.pieces))

    def scaled(self, factor: float) -> "Composite":
        return Composite(tuple(p.scaled(factor) for p in self.pieces))




def _de_boor(knots: np.ndarray, degree: int, control: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of the B-spline (control (N, D)) at parameters t (already inside the valid range)."""
    n = len(control)
    hi = knots[n]
    # last span with a non-zero width, so that t == hi evaluates the curve's end
    k_max = int(np.searchsorted(knots, hi, side="left")) - 1
    span = np.searchsorted(knots, t, side="right") - 1
    span = np.clip(span, degree, max(degree, k_max))
    offsets = np.arange(degree + 1)
    d = control[span[:, None] - degree + offsets[None, :]].copy()  # (T, p+1, D)
    for r in range(1, degree + 1):
        for j in range(degree, r - 1, -1):
            i = span - degree + j
            left = knots[i]
            denom = knots[i + degree + 1 - r] - left
            with np.errstate(divide="ignore", invalid="ignore"):
                alpha = np.where(denom > 0, (t - left) / np.where(denom > 0, denom, 1.0), 0.0)
            d[:, j] = (1.0 - alpha)[:, None] * d[:, j - 1] + alpha[:, None] * d[:, j]
    return d[:, degree]


@dataclass(frozen=True, eq=False, slots=True)
class Spline(Curve):
    """NURBS curve: `degree`, `control_points` (N, 3), `knots` (N + degree + 1, non-decreasing,
    any offset, negative allowed), optional positive `weights` (N,).

    u in [0, 1] maps linearly onto the valid knot range [knots[degree], knots[N]], which is
    all a clamped, unclamped or periodic knot vector defines.
    """

    degree: int
    control_points: np.ndarray
    knots: np.ndarray
    weights: np.ndarray | None = None
    kind = "spline"

    def __post_init__(self):
        ctrl = np.array(self.control_points, dtype=float).reshape(-1, 3)
        knots = np.array(self.knots, dtype=float).reshape(-1)
        degree = int(self.degree)
        n = len(ctrl)
        if degree < 1 or n < degree + 1:
            raise ValueError(f"spline of degree {degree} needs at least {degree + 1} control points, has {n}")
        if len(knots) != n + degree + 1:
            raise ValueError(f"spline with {n} control points and degree {degree} needs {n + degree + 1} knots, has {len(knots)}")
        if not (np.all(np.isfinite(knots)) and np.all(np.isfinite(ctrl))):
            raise ValueError("spline has non-finite knots or control points")
        if np.any(np.diff(knots) < 0):
            raise ValueError("spline knots decrease")
        if not knots[n] > knots[degree]:
            raise ValueError("spline has an empty valid knot range")
        weights = None
        if self.weights is not None:
            weights = np.array(self.weights, dtype=float).reshape(-1)
            if len(weights) != n or not np.all(weights > 0) or not np.all(np.isfinite(weights)):
                raise ValueError("spline weights must be one positive number per control point")
            if np.all(weights == weights[0]):
                weights = None  # equal weights: the curve is polynomial
        for array in (ctrl, knots) + ((weights,) if weights is not None else ()):
            array.setflags(write=False)
        object.__setattr__(self, "degree", degree)
        object.__setattr__(self, "control_points", ctrl)
        object.__setattr__(self, "knots", knots)
        object.__setattr__(self, "weights", weights)

    @classmethod
    def interpolate(cls, points, degree: int = 3, start_tangent=None, end_tangent=None) -> "Spline":
        """B-spline through `points` (global interpolation, Piegl & Tiller, The NURBS Book,
        section 9.2.1/9.2.2): chord-length parameters, knots by averaging, and, when given,
        end tangent directions scaled to the total chord length.

        Consecutive duplicate points are dropped first; the degree is lowered when there
        are too few points.
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > _EPS])
        pts = pts[keep]
        if len(pts) < 2:
            raise ValueError("a spline through fit points needs two distinct points")
        chords = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        total = float(chords.sum())
        ubar = np.concatenate([[0.0], np.cumsum(chords)]) / total
        n = len(pts) - 1
        derivs = []
        if start_tangent is not None and end_tangent is not None:
            d0 = np.asarray(start_tangent, dtype=float).reshape(3)
            d1 = np.asarray(end_tangent, dtype=float).reshape(3)
            if np.linalg.norm(d0) > _EPS and np.linalg.norm(d1) > _EPS:
                derivs = [d0 / np.linalg.norm(d0) * total, d1 / np.linalg.norm(d1) * total]
        p = max(1, min(int(degree), n + (2 if derivs else 0)))
        if derivs:
            count = n + 3
            inner = [ubar[j:j + p].mean() for j in range(0, n - p + 2)]
        else:
            count = n + 1
            inner = [ubar[j:j + p].mean() for j in range(1, n - p + 1)]
        knots = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
        basis = np.zeros((len(ubar), count))
        for i in range(count):
            unit = np.zeros((count, 1))
            unit[i, 0] = 1.0
            basis[:, i] = _de_boor(knots, p, unit, np.clip(ubar, knots[p], knots[count]))[:, 0]
        if not derivs:
            ctrl = np.linalg.solve(basis, pts)
        else:
            a = np.zeros((count, count))
            b = np.zeros((count, 3))
            a[0, 0] = 1.0
            b[0] = pts[0]
            a[1, 0], a[1, 1] = -1.0, 1.0
            b[1] = knots[p + 1] / p * derivs[0]
            a[2:n + 1] = basis[1:n]
            b[2:n + 1] = pts[1:n]
            a[n + 1, count - 2], a[n + 1, count - 1] = -1.0, 1.0
            b[n + 1] = (1.0 - knots[count - 1]) / p * derivs[1]
            a[n + 2, count - 1] = 1.0
            b[n + 2] = pts[-1]
            ctrl = np.linalg.solve(a, b)
        return cls(p, ctrl, knots)

    @property
    def _range(self) -> tuple[float, float]:
        return float(self.knots[self.degree]), float(self.knots[len(self.control_points)])

    def _homogeneous(self) -> np.ndarray:
        if self.weights is None:
            return self.control_points
        return np.hstack([self.control_points * self.weights[:, None], self.weights[:, None]])

    def _t(self, u) -> np.ndarray:
        lo, hi = self._range
        return lo + np.clip(np.asarray(u, dtype=float).reshape(-1), 0.0, 1.0) * (hi - lo)

    def _eval_t(self, t: np.ndarray) -> np.ndarray:
        h = _de_boor(self.knots, self.degree, self._homogeneous(), t)
        return h if self.weights is None else h[:, :3] / h[:, 3:4]

    def _deriv_t(self, t: np.ndarray) -> np.ndarray:
        p, knots, pw = self.degree, self.knots, self._homogeneous()
        denom = knots[p + 1:p + len(pw)] - knots[1:len(pw)]
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(denom[:, None] > 0, p * np.diff(pw, axis=0) / np.where(denom > 0, denom, 1.0)[:, None], 0.0)
        if p == 1:
            lo_span = np.clip(np.searchsorted(knots, t, side="right") - 1, 1, len(pw) - 1)
            k_max = int(np.searchsorted(knots, knots[len(pw)], side="left")) - 1
            dh = q[np.minimum(lo_span, k_max) - 1]
        else:
            dh = _de_boor(knots[1:-1], p - 1, q, t)
        if self.weights is None:
            return dh
        h = _de_boor(knots, p, pw, t)
        w = h[:, 3:4]
        return (dh[:, :3] - dh[:, 3:4] * (h[:, :3] / w)) / w

    def evaluate(self, u):
        return self._eval_t(self._t(u))

    def derivative(self, u):
        lo, hi = self._range
        return self._deriv_t(self._t(u)) * (hi - lo)

    @property
    def start(self):
        return self.evaluate(np.array([0.0]))[0]

    @property
    def end(self):
        return self.evaluate(np.array([1.0]))[0]

    def _spans(self) -> np.ndarray:
        lo, hi = self._range
        inner = self.knots[(self.knots > lo) & (self.knots < hi)]
        return np.unique(np.concatenate([[lo], inner, [hi]]))

    def _gauss(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        t = (a[:, None] + (b - a)[:, None] * _GL_X[None, :]).reshape(-1)
        speed = np.linalg.norm(self._deriv_t(t), axis=1).reshape(len(a), -1)
        return speed @ _GL_W * (b - a)

    def extent(self) -> float:
        # a NURBS curve with positive weights lies in the convex hull of its control points
        return float(np.max(np.abs(self.control_points)))

    @property
    def length(self) -> float:
        """Adaptive Gauss-Legendre quadrature of the speed: 8 nodes per piece, a piece is
        halved until its halves agree with it (the speed has kinks near cusps)."""
        edges = self._spans()
        a = np.concatenate([np.linspace(p, q, 5)[:-1] for p, q in zip(edges[:-1], edges[1:])])
        b = np.concatenate([np.linspace(p, q, 5)[1:] for p, q in zip(edges[:-1], edges[1:])])
        whole = self._gauss(a, b)
        scale = max(float(whole.sum()), _EPS)
        total = 0.0
        for _ in range(40):
            m = (a + b) / 2.0
            left, right = self._gauss(a, m), self._gauss(m, b)
            halves = left + right
            done = np.abs(halves - whole) <= 1e-13 * scale
            total += float(halves[done].sum())
            if done.all() or len(a) > 200_000:
                total += float(halves[~done].sum())
                break
            keep = ~done
            a, b = np.concatenate([a[keep], m[keep]]), np.concatenate([m[keep], b[keep]])
            whole = np.concatenate([left[keep], right[keep]])
        return total

    def flatten(self, chord_tol: float) -> np.ndarray:
        """Adaptive: start with 4 * (degree + 1) chords per knot span, halve every chord whose
        midpoint lies farther than `chord_tol` from it (the midpoint sagitta bounds the
        deviation of a smooth arc between two samples)."""
        tol = max(float(chord_tol), 1e-9)
        edges = self._spans()
        per = 4 * (self.degree + 1)
        t = np.unique(np.concatenate([np.linspace(a, b, per + 1) for a, b in zip(edges[:-1], edges[1:])]))
        pts = self._eval_t(t)
        for _ in range(40):
            mid_t = (t[:-1] + t[1:]) / 2.0
            mid = self._eval_t(mid_t)
            a, b = pts[:-1], pts[1:]
            ab = b - a
            ab_len2 = np.einsum("ij,ij->i", ab, ab)
            s = np.clip(np.einsum("ij,ij->i", mid - a, ab) / np.maximum(ab_len2, _EPS), 0.0, 1.0)
            dev = np.linalg.norm(mid - (a + s[:, None] * ab), axis=1)
            bad = dev > tol
            if not bad.any() or len(t) > 2_000_000:
                break
            order = np.argsort(np.concatenate([t, mid_t[bad]]), kind="stable")
            t = np.concatenate([t, mid_t[bad]])[order]
            pts = np.concatenate([pts, mid[bad]])[order]
        return pts

    def reversed(self) -> "Spline":
        knots = self.knots[0] + self.knots[-1] - self.knots[::-1]
        weights = None if self.weights is None else self.weights[::-1]
        return Spline(self.degree, self.control_points[::-1], knots, weights)

    def transformed(self, matrix) -> "Spline":
        # NURBS are affine invariant: transform the control points, keep knots and weights
        return Spline(self.degree, _apply(np.asarray(matrix, dtype=float), self.control_points), self.knots, self.weights)
