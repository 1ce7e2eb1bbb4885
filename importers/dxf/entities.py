"""One DXF entity (a run of pairs) -> a proto-record: kind, layer, and how to build its curve.

Entity geometry in the file's coordinates; `reader` places it (INSERT matrices, units).
"""

from __future__ import annotations

import math

import numpy as np

from cad2robot.core.curves import Arc, Composite, Ellipse, Line, Spline

_TWO_PI = 2.0 * math.pi
_DEG = math.pi / 180.0
_ARBITRARY_AXIS_LIMIT = 1.0 / 64.0  # DXF Reference, "Arbitrary Axis Algorithm"


class EntityError(Exception):
    """Raised by a parser with a message; `reader` adds the file and line."""

    def __init__(self, message: str, pair: int | None = None, hint: str | None = None):
        super().__init__(message)
        self.pair = pair
        self.hint = hint


def ocs_matrix(nx: float, ny: float, nz: float) -> np.ndarray | None:
    """3x3 OCS -> WCS rotation (columns Ax, Ay, N) of the arbitrary-axis algorithm, None for +Z."""
    if nx == 0.0 and ny == 0.0 and nz > 0.0:
        return None
    n = np.array([nx, ny, nz], dtype=float)
    length = float(np.linalg.norm(n))
    if not math.isfinite(length) or length < 1e-12:
        raise EntityError(f"extrusion direction ({nx}, {ny}, {nz}) has no length")
    n /= length
    if abs(n[0]) < _ARBITRARY_AXIS_LIMIT and abs(n[1]) < _ARBITRARY_AXIS_LIMIT:
        ax = np.cross([0.0, 1.0, 0.0], n)
    else:
        ax = np.cross([0.0, 0.0, 1.0], n)
    ax /= np.linalg.norm(ax)
    ay = np.cross(n, ax)
    ay /= np.linalg.norm(ay)
    return np.column_stack([ax, ay, n])


def _place(points: np.ndarray, matrix, scale: float) -> np.ndarray:
    """Local (N, 3) points -> WCS mm: through the 4x4 `matrix` when given, else times `scale`."""
    if matrix is None:
        return points * scale
    return points @ matrix[:3, :3].T + matrix[:3, 3]


# Coordinates, radii and knots beyond this many drawing units are refused: no drawing needs
# them, and their squares would overflow the length and flattening arithmetic.
COORDINATE_LIMIT = 1e12


def _finite(*values: float) -> bool:
    """All values finite and within +-COORDINATE_LIMIT (NaN makes the sum NaN)."""
    if not values:
        return True
    return math.isfinite(sum(values)) and max(values) < COORDINATE_LIMIT and min(values) > -COORDINATE_LIMIT


FAR_HINT = ("a value this far out is an entity placed far from the part by mistake or a mix-up of units: delete "
            "the stray entity or check the drawing's units; placed points must also lie within --max-coordinate-mm "
            "(default 1e7 mm)")
BROKEN_HINT = "a NaN or infinite number is a broken export: export the drawing again"


def out_of_range(kind: str, values, codes=None) -> EntityError:
    """The error for values `_finite` refused: the first bad one (with its group code when known) and the
    likely cause; `kind` says what they are ("coordinate", "value")."""
    values = [float(v) for v in values]
    k = next((i for i, v in enumerate(values) if not (math.isfinite(v) and abs(v) < COORDINATE_LIMIT)), 0)
    named = f"group {codes[k]} {kind}" if codes is not None else kind
    if not math.isfinite(values[k]):
        return EntityError(f"a {named} is {values[k]!r}, not a finite number", hint=BROKEN_HINT)
    text = f"a {named} is {values[k]:g}, out of range (beyond +-{COORDINATE_LIMIT:.0e} drawing units)"
    return EntityError(text.replace("e+", "e"), hint=FAR_HINT)


# ---- makers: (data, matrix, scale) -> Curve in WCS mm --------------------------------------

def make_line(data, matrix, scale):
    x0, y0, z0, x1, y1, z1 = data
    if matrix is None:
        return Line((x0 * scale, y0 * scale, z0 * scale), (x1 * scale, y1 * scale, z1 * scale))
    pts = _place(np.array([[x0, y0, z0], [x1, y1, z1]]), matrix, scale)
    return Line(pts[0], pts[1])


def make_arc(data, matrix, scale):
    """data: OCS centre, radius, start angle, sweep (rad), OCS matrix or None."""
    cx, cy, cz, r, a0, sweep, ocs = data
    start = np.array([cx + r * math.cos(a0), cy + r * math.sin(a0), cz])
    center = np.array([cx, cy, cz])
    if ocs is None:
        normal = np.array([0.0, 0.0, 1.0])
    else:
        center, start, normal = ocs @ center, ocs @ start, ocs[:, 2]
    if matrix is None:
        return Arc(center * scale, normal, r * scale, start * scale, sweep)
    return Arc(center, normal, r, start, sweep).transformed(matrix)


def make_ellipse(data, matrix, scale):
    center, major, normal, ratio, t0, t1 = data
    minor = ratio * np.cross(normal, major)
    curve = Ellipse(center, major, minor, t0, t1)
    if matrix is None:
        return Ellipse(center * scale, major * scale, minor * scale, t0, t1)
    return curve.transformed(matrix)


def make_path(data, matrix, scale):
    """data: list of local pieces ('L', p, q) / ('A', center, normal, r, start, sweep)."""
    pieces = []
    for piece in data:
        if piece[0] == "L":
            pts = _place(np.array([piece[1], piece[2]]), matrix, scale)
            pieces.append(Line(pts[0], pts[1]))
        else:
            _, center, normal, r, start, sweep = piece
            if matrix is None:
                pieces.append(Arc(center * scale, normal, r * scale, start * scale, sweep))
            else:
                pieces.append(Arc(center, normal, r, start, sweep).transformed(matrix))
    return Composite(tuple(pieces))


def make_spline(data, matrix, scale):
    spline = data
    if matrix is None:
        m = np.eye(4)
        m[:3, :3] *= scale
        return spline.transformed(m)
    return spline.transformed(matrix)


# ---- parsers ---------------------------------------------------------------------------------

def number(text) -> float:
    """float() of a DXF value, without Python's extras: `1_000` and non-ASCII digits are
    not DXF numbers (surrounding spaces are fine; NaN and inf are caught by the range checks)."""
    value = float(text)
    if text.__class__ is str and ("_" in text or not text.isascii()):
        raise ValueError(f"not a DXF number: {text!r}")
    return value


def integer(text) -> int:
    """int() of a DXF integer value, with the same restrictions as `number`."""
    value = int(text)
    if text.__class__ is str and ("_" in text or not text.isascii()):
        raise ValueError(f"not a DXF integer: {text!r}")
    return value


def _f(d, code, default=0.0) -> float:
    value = d.get(code)
    return default if value is None else number(value)


def _extrusion(d) -> np.ndarray | None:
    if 210 not in d and 220 not in d and 230 not in d:
        return None
    return ocs_matrix(_f(d, 210), _f(d, 220), _f(d, 230, 1.0))


def parse_line(d):
    data = (_f(d, 10), _f(d, 20), _f(d, 30), _f(d, 11), _f(d, 21), _f(d, 31))
    if not _finite(*data):
        raise out_of_range("coordinate", data, (10, 20, 30, 11, 21, 31))
    return data


def parse_arc(d, circle: bool):
    cx, cy, cz, r = _f(d, 10), _f(d, 20), _f(d, 30), _f(d, 40)
    if circle:
        a0, sweep = 0.0, _TWO_PI
    else:
        start, end = _f(d, 50), _f(d, 51)
        if not _finite(start, end):
            raise EntityError("ARC has a non-finite angle")
        sweep_deg = (end - start) % 360.0
        # equal start and end angles: AutoCAD draws the whole circle
        sweep = _TWO_PI if sweep_deg < 1e-9 else sweep_deg * _DEG
        a0 = start * _DEG
    if not _finite(cx, cy, cz, r):
        raise out_of_range("value", (cx, cy, cz, r), (10, 20, 30, 40))
    if not r > 0.0:
        raise EntityError(f"radius {r} is not positive", hint="fix or delete the degenerate arc")
    return (cx, cy, cz, r, a0, sweep, _extrusion(d))


def parse_ellipse(d):
    center = np.array([_f(d, 10), _f(d, 20), _f(d, 30)])
    major = np.array([_f(d, 11), _f(d, 21), _f(d, 31)])
    normal = np.array([_f(d, 210), _f(d, 220), _f(d, 230, 1.0)])
    ratio = _f(d, 40, 1.0)
    t0, t1 = _f(d, 41, 0.0), _f(d, 42, _TWO_PI)
    if not _finite(*center, *major, *normal, ratio, t0, t1):
        raise out_of_range("value", (*center, *major, *normal, ratio, t0, t1),
                           (10, 20, 30, 11, 21, 31, 210, 220, 230, 40, 41, 42))
    n_len = float(np.linalg.norm(normal))
    if n_len < 1e-12 or np.linalg.norm(major) < 1e-12 or not ratio > 0:
        raise EntityError("ELLIPSE is degenerate (zero axis or normal)", hint="fix or delete the ellipse")
    normal = normal / n_len
    # the major axis lies in the plane of the normal; drop any rounding component
    major = major - normal * float(major @ normal)
    if np.linalg.norm(major) < 1e-12:
        raise EntityError("ELLIPSE major axis is along its normal", hint="fix or delete the ellipse")
    t0 %= _TWO_PI
    t1 %= _TWO_PI
    if t1 <= t0 + 1e-12:
        t1 += _TWO_PI
    return (center, major, normal, ratio, t0, t1)


def bulge_pieces(vertices, bulges, closed: bool, ocs) -> list:
    """Local pieces of a 2D polyline: OCS vertices (x, y, z) with bulges -> Line / Arc pieces in
    the block's coordinates (the OCS applied). The bulge of the last vertex of an open
    polyline is ignored; zero-length pieces are left out."""
    count = len(vertices)
    pieces = []
    n_edges = count if closed else count - 1
    normal = np.array([0.0, 0.0, 1.0]) if ocs is None else ocs[:, 2]
    for i in range(n_edges):
        p = vertices[i]
        q = vertices[(i + 1) % count]
        dx, dy = q[0] - p[0], q[1] - p[1]
        chord = math.hypot(dx, dy)
        b = bulges[i]
        if chord < 1e-12:
            if abs(q[2] - p[2]) < 1e-12:
                continue
            b = 0.0
        if abs(b) < 1e-12:
            if ocs is None:
                pieces.append(("L", p, q))
            else:
                pieces.append(("L", tuple(ocs @ p), tuple(ocs @ q)))
            continue
        # bulge = tan(included angle / 4), positive counter-clockwise about the OCS z axis
        offset = (1.0 - b * b) / (4.0 * b)
        cx = (p[0] + q[0]) / 2.0 - offset * dy
        cy = (p[1] + q[1]) / 2.0 + offset * dx
        radius = chord * (1.0 + b * b) / (4.0 * abs(b))
        sweep = 4.0 * math.atan(abs(b))
        center = np.array([cx, cy, p[2]])
        start = np.array(p, dtype=float)
        arc_normal = normal if b > 0 else -normal
        if ocs is not None:
            center, start = ocs @ center, ocs @ start
        pieces.append(("A", center, arc_normal, radius, start, sweep))
    if not pieces:
        # a polyline that folds onto one point still is a (zero-length) path entity
        p = vertices[0] if ocs is None else tuple(ocs @ vertices[0])
        pieces.append(("L", p, p))
    return pieces


def parse_lwpolyline(codes, values):
    """The pairs after the entity's `0` pair (codes and values lists) -> local pieces."""
    xs, ys, bulges = [], [], []
    flags, elevation = 0, 0.0
    ex = ey = 0.0
    ez = 1.0
    have_extrusion = False
    for c, v in zip(codes, values):
        if c == 10:
            xs.append(v)
            ys.append(None)
            bulges.append(0.0)
        elif c == 20:
            if ys:
                ys[-1] = v
        elif c == 42:
            if bulges:
                bulges[-1] = number(v)
        elif c == 70:
            flags = integer(v)
        elif c == 38:
            elevation = number(v)
        elif c >= 210:
            if c == 210:
                ex, have_extrusion = number(v), True
            elif c == 220:
                ey, have_extrusion = number(v), True
            elif c == 230:
                ez, have_extrusion = number(v), True
            elif c >= 1000:
                break  # XDATA to the end of the entity
    if not xs:
        raise EntityError("LWPOLYLINE has no vertices")
    if None in ys:
        raise EntityError("LWPOLYLINE vertex has an x (10) but no y (20)")
    vertices = [(number(x), number(y), elevation) for x, y in zip(xs, ys)]
    if not _finite(*(v for vertex in vertices for v in vertex), *bulges):
        raise out_of_range("vertex coordinate or bulge", [v for vertex in vertices for v in vertex] + list(bulges))
    ocs = ocs_matrix(ex, ey, ez) if have_extrusion else None
    return bulge_pieces(vertices, bulges, bool(flags & 1), ocs)


def parse_spline(codes, values):
    """NURBS data -> Spline (control points, knots, weights), or one through the fit points.

    `codes` and `values`: the pairs after the entity's `0` pair."""
    degree, flags = 3, 0
    knots, weights, ctrl, fit = [], [], [], []
    tangents: dict[int, list] = {}
    for c, v in zip(codes, values):
        if c == 10:
            ctrl.append([number(v), 0.0, 0.0])
        elif c == 20 or c == 30:
            if ctrl:
                ctrl[-1][c // 10 - 1] = number(v)
        elif c == 11:
            fit.append([number(v), 0.0, 0.0])
        elif c == 21 or c == 31:
            if fit:
                fit[-1][c // 10 - 1] = number(v)
        elif c == 40:
            knots.append(number(v))
        elif c == 41:
            weights.append(number(v))
        elif c in (12, 22, 32, 13, 23, 33):
            tangents.setdefault(c % 10, [0.0, 0.0, 0.0])[c // 10 - 1] = number(v)
        elif c == 71:
            degree = integer(v)
        elif c == 70:
            flags = integer(v)
        elif c == 100 and v.strip() == "AcDbHelix":
            break  # HELIX: the axis data that follows reuses 10/40/41 with other meanings
        elif c >= 1000:
            break
    all_values = [x for p in ctrl + fit for x in p] + knots + weights
    if not _finite(*all_values):
        raise out_of_range("control point, fit point, knot or weight", all_values)
    if ctrl:
        if not 1 <= degree <= 25:
            raise EntityError(f"SPLINE degree {degree} is not supported")
        if len(knots) != len(ctrl) + degree + 1:
            raise EntityError(f"SPLINE has {len(ctrl)} control points of degree {degree} and {len(knots)} knots "
                              f"(needs {len(ctrl) + degree + 1})", hint="fix or redraw the spline")
        use_weights = weights if len(weights) == len(ctrl) else None
        if weights and use_weights is None:
            raise EntityError(f"SPLINE has {len(weights)} weights for {len(ctrl)} control points")
        try:
            return Spline(degree, ctrl, knots, use_weights)
        except ValueError as error:
            raise EntityError(f"SPLINE is invalid: {error}", hint="fix or redraw the spline") from None
    if len(fit) >= 2:
        start = tangents.get(2)
        end = tangents.get(3)
        if flags & 1 and fit[0] != fit[-1]:
            # closed: run back to the first fit point (end tangents do not apply)
            fit = fit + [fit[0]]
            start = end = None
        try:
            return Spline.interpolate(fit, degree=degree, start_tangent=start, end_tangent=end)
        except (ValueError, np.linalg.LinAlgError) as error:
            raise EntityError(f"SPLINE fit points cannot be interpolated: {error}") from None
    raise EntityError("SPLINE has neither control points nor two fit points")


def parse_3dface(d):
    corners = np.array([[_f(d, 10 + k), _f(d, 20 + k), _f(d, 30 + k)] for k in range(3)])
    fourth = np.array([_f(d, 13, corners[2][0]), _f(d, 23, corners[2][1]), _f(d, 33, corners[2][2])])
    if not _finite(*corners.ravel(), *fourth):
        raise out_of_range("coordinate", (*corners.ravel(), *fourth), (10, 20, 30, 11, 21, 31, 12, 22, 32, 13, 23, 33))
    triangles = [corners]
    if np.linalg.norm(fourth - corners[2]) > 1e-12:
        triangles.append(np.stack([corners[0], corners[2], fourth]))
    return np.stack(triangles)
