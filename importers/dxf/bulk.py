"""Primitives and flattenings of a whole group of curves at once, with numpy.

A group is what one `reader._Reader.emit_all` call placed: model space, or one placement of a
block, so every curve of it shares the placing matrix (or the unit scale), the chord tolerance
and the file. The first `primitive` / `points_mm` access of any of its curves builds the group:
LINE, ARC, CIRCLE, LWPOLYLINE and POLYLINE become one table of line and arc pieces, placed and
flattened in bulk. What the table does not take (ELLIPSE, SPLINE, HELIX, and arcs that a
non-similar block placement turns into ellipses) is built one by one, by the same makers the
per-curve path uses (`entities.make_*`), so either way the result is the same curve.
"""

from __future__ import annotations

import gc
import math

import numpy as np

from cad2robot.core.curves import Arc, Composite, Ellipse, Line
from . import batch
from . import entities as ent

_new = object.__new__
_LINE, _ARC, _OTHER = 0, 1, 2  # piece kinds (_OTHER: an arc placed as an ellipse, built one by one)
_CHUNK_POINTS = 1 << 20  # flattening temporaries stay within a few tens of MB


class Group:
    """Curves placed by one `emit_all` call: `place` = (matrix or None, scale), `tol` = chord tolerance."""

    __slots__ = ("place", "tol", "curves", "built")

    def __init__(self, place, tol: float):
        self.place = place
        self.tol = tol
        self.curves: list = []
        self.built = False

    def build(self) -> None:
        """Give every curve of the group its `_primitive` and `_points` (what is already set stays)."""
        if self.built:
            return
        self.built = True
        collecting = gc.isenabled()
        gc.disable()  # one object per piece and no cycles: the collector would only re-scan them
        try:
            build_group(self.curves, self.place, self.tol)
        except (ValueError, ArithmeticError):
            pass  # what is left unset is built one by one, which names the curve it fails on
        finally:
            if collecting:
                gc.enable()


class _Pieces:
    """Local (block or file coordinates, OCS applied) line and arc pieces, gathered curve by curve."""

    def __init__(self):
        self.parts = []  # (curve index per piece (N,), kind (N,), p (N,3), q (N,3), center, normal, r, sweep)

    def add(self, owner, kind, p, q, center, normal, r, sweep):
        if len(owner):
            self.parts.append((np.asarray(owner, dtype=np.int64), np.asarray(kind, dtype=np.int8),
                               *(np.asarray(a, dtype=float) for a in (p, q, center, normal, r, sweep))))

    def lines(self, owner, p, q):
        n = len(owner)
        zeros = np.zeros(n)
        self.add(owner, np.zeros(n, dtype=np.int8), p, q, np.zeros((n, 3)), np.zeros((n, 3)), zeros, zeros)

    def arcs(self, owner, center, normal, r, start, sweep):
        n = len(owner)
        self.add(owner, np.ones(n, dtype=np.int8), start, np.zeros((n, 3)), center, normal, r, sweep)

    def table(self):
        owner, kind, p, q, c, nrm, r, s = (np.concatenate(column) for column in zip(*self.parts))
        order = np.argsort(owner, kind="stable")  # each part lists its curves' pieces in order
        return owner[order], kind[order], p[order], q[order], c[order], nrm[order], r[order], s[order]


def _arc_rows(rows):
    """(N, 6) rows cx, cy, cz, r, start angle, sweep (+Z extrusion) -> centre, start point."""
    center = rows[:, 0:3]
    r = rows[:, 3]
    start = center.copy()
    angles = rows[:, 4].tolist()  # math's cos and sin, as `entities.make_arc`
    start[:, 0] += r * np.fromiter(map(math.cos, angles), dtype=float, count=len(angles))
    start[:, 1] += r * np.fromiter(map(math.sin, angles), dtype=float, count=len(angles))
    return center, start


def _lw_pieces(pieces: _Pieces, lw, entity_index, owners) -> None:
    """`entities.bulge_pieces` of batch LWPOLYLINEs (+Z extrusion) in bulk."""
    xs, ys, bulges, offsets, flags, elevation = lw
    index = np.asarray(entity_index, dtype=np.int64)
    owners = np.asarray(owners, dtype=np.int64)
    a, b = offsets[index], offsets[index + 1]
    counts = b - a
    closed = (flags[index] & 1).astype(bool)
    n_edges = np.where(closed, counts, counts - 1)
    total = int(n_edges.sum())
    edge_of = np.repeat(np.arange(len(index)), n_edges)
    first_edge = np.concatenate([[0], np.cumsum(n_edges)[:-1]])
    i = np.arange(total) - first_edge[edge_of]  # edge number inside its polyline
    pi = a[edge_of] + i
    qi = a[edge_of] + (i + 1) % counts[edge_of]
    px, py, qx, qy = xs[pi], ys[pi], xs[qi], ys[qi]
    z = elevation[index][edge_of]
    dx, dy = qx - px, qy - py
    # math's hypot and atan, as `entities.bulge_pieces`: a tiny bulge's centre is as far away
    # as one over the bulge, and one unit in the last place of its chord would move it
    chord = np.fromiter(map(math.hypot, dx.tolist(), dy.tolist()), dtype=float, count=len(dx))
    bulge = bulges[pi]
    keep = chord >= 1e-12  # equal z: a zero chord is no piece
    is_arc = keep & (np.abs(bulge) >= 1e-12)
    is_line = keep & ~is_arc
    # a polyline left without any piece is one zero-length line at its first vertex
    has_piece = np.bincount(edge_of[keep], minlength=len(index)) > 0
    lonely = np.flatnonzero(~has_piece)
    ones = np.ones(len(lonely))
    first = np.stack([xs[a[lonely]], ys[a[lonely]], elevation[index[lonely]]], axis=1)
    # pieces of each polyline in edge order, the lonely lines after (a polyline has one or the other)
    li = np.flatnonzero(is_line)
    p_line = np.stack([px[li], py[li], z[li]], axis=1)
    q_line = np.stack([qx[li], qy[li], z[li]], axis=1)
    ai = np.flatnonzero(is_arc)
    b = bulge[ai]
    offset = (1.0 - b * b) / (4.0 * b)
    cx = (px[ai] + qx[ai]) / 2.0 - offset * dy[ai]
    cy = (py[ai] + qy[ai]) / 2.0 + offset * dx[ai]
    radius = chord[ai] * (1.0 + b * b) / (4.0 * np.abs(b))
    sweep = 4.0 * np.fromiter(map(math.atan, np.abs(b).tolist()), dtype=float, count=len(b))
    center = np.stack([cx, cy, z[ai]], axis=1)
    start = np.stack([px[ai], py[ai], z[ai]], axis=1)
    normal = np.zeros((len(ai), 3))
    normal[:, 2] = np.where(b > 0, 1.0, -1.0)
    # one part with lines and arcs interleaved in edge order
    kept = np.flatnonzero(keep)
    n = len(kept)
    kind = is_arc[kept].astype(np.int8)
    p = np.empty((n, 3))
    q = np.zeros((n, 3))
    c = np.zeros((n, 3))
    nrm = np.zeros((n, 3))
    r = np.zeros(n)
    s = np.zeros(n)
    line_at = np.searchsorted(kept, li)
    arc_at = np.searchsorted(kept, ai)
    p[line_at], q[line_at] = p_line, q_line
    p[arc_at], c[arc_at], nrm[arc_at], r[arc_at], s[arc_at] = start, center, normal, radius, sweep
    pieces.add(owners[edge_of[kept]], kind, p, q, c, nrm, r, s)
    pieces.lines(owners[lonely], first, first * ones[:, None])


def _gather(curves):
    """The group's curves -> (local piece table or None, composite flags, curves left to build one by one)."""
    pieces = _Pieces()
    composite = np.zeros(len(curves), dtype=bool)
    rows_of: dict[tuple, tuple] = {}  # (maker, id(batch table)) -> (maker, table, [entity index], [curve index])
    line_rows, line_owner = [], []
    arc_rows, arc_ocs, arc_owner = [], [], []
    path_owner, path_kind, path_p, path_q, path_c, path_n, path_r, path_s = ([] for _ in range(8))
    one_by_one = []
    make_line_row, make_arc_row, make_lw = batch._make_line_row, batch._make_arc_row, batch._make_lw
    make_line, make_arc, make_path = ent.make_line, ent.make_arc, ent.make_path
    zero3 = (0.0, 0.0, 0.0)
    for k, curve in enumerate(curves):
        d = curve.__dict__
        if "_primitive" in d or "_points" in d:
            continue
        proto = d["_proto"]
        maker, data = proto[4], proto[5]
        if maker is make_line_row or maker is make_arc_row or maker is make_lw:
            table, i = data
            entry = rows_of.get((maker, id(table)))
            if entry is None:
                entry = rows_of[(maker, id(table))] = (maker, table, [], [])
            entry[2].append(i)
            entry[3].append(k)
            if maker is make_lw:
                composite[k] = True
        elif maker is make_line:
            line_rows.append(data)
            line_owner.append(k)
        elif maker is make_arc:
            arc_rows.append(data[:6])
            arc_ocs.append(data[6])
            arc_owner.append(k)
        elif maker is make_path:
            composite[k] = True
            for piece in data:
                path_owner.append(k)
                if piece[0] == "L":
                    path_kind.append(_LINE)
                    path_p.append(piece[1])
                    path_q.append(piece[2])
                    path_c.append(zero3)
                    path_n.append(zero3)
                    path_r.append(0.0)
                    path_s.append(0.0)
                else:
                    _, center, normal, r, start, sweep = piece
                    path_kind.append(_ARC)
                    path_p.append(start)
                    path_q.append(zero3)
                    path_c.append(center)
                    path_n.append(normal)
                    path_r.append(r)
                    path_s.append(sweep)
        else:
            one_by_one.append(k)
    for maker, table, index, owners in rows_of.values():
        if maker is make_lw:
            _lw_pieces(pieces, table, index, owners)
            continue
        rows = table[np.asarray(index, dtype=np.int64)]
        if maker is make_line_row:
            pieces.lines(owners, rows[:, 0:3], rows[:, 3:6])
        else:
            center, start = _arc_rows(rows)
            normal = np.zeros((len(rows), 3))
            normal[:, 2] = 1.0
            pieces.arcs(owners, center, normal, rows[:, 3], start, rows[:, 5])
    if line_rows:
        rows = np.array(line_rows, dtype=float)
        pieces.lines(line_owner, rows[:, 0:3], rows[:, 3:6])
    if arc_rows:
        rows = np.array(arc_rows, dtype=float)
        center, start = _arc_rows(rows)
        normal = np.zeros((len(rows), 3))
        normal[:, 2] = 1.0
        tilted = [j for j, ocs in enumerate(arc_ocs) if ocs is not None]
        if tilted:
            ocs = np.stack([arc_ocs[j] for j in tilted])
            center[tilted] = np.einsum("nij,nj->ni", ocs, center[tilted])
            start[tilted] = np.einsum("nij,nj->ni", ocs, start[tilted])
            normal[tilted] = ocs[:, :, 2]
        pieces.arcs(arc_owner, center, normal, rows[:, 3], start, rows[:, 5])
    if path_owner:
        pieces.add(path_owner, path_kind, path_p, path_q, path_c, path_n, path_r, path_s)
    return (pieces.table() if pieces.parts else None), composite, one_by_one


def _unit_rows(v: np.ndarray) -> np.ndarray:
    return v / np.sqrt(v[:, 0] ** 2 + v[:, 1] ** 2 + v[:, 2] ** 2)[:, None]


def _cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _placed(table, matrix, scale):
    """Place the local pieces as `entities.make_*` do: times `scale`, or through the 4x4 `matrix`.

    Returns kind, start p, end q, centre, unit normal, radius, sweep, and the ellipse axes (u, v)
    of the arcs that the matrix does not keep circular (kind _OTHER)."""
    owner, kind, p, q, c, nrm, r, s = table
    arc = kind == _ARC
    if matrix is None:
        nrm = nrm.copy()
        nrm[arc] = _unit_rows(nrm[arc])
        return kind, p * scale, q * scale, c * scale, nrm, r * scale, s, None
    a, t = matrix[:3, :3], matrix[:3, 3]
    kind = kind.copy()
    p2, q2, c2 = p @ a.T + t, q @ a.T + t, c @ a.T + t
    nrm2, r2 = nrm.copy(), r.copy()
    axes = None
    ai = np.flatnonzero(arc)
    if len(ai):
        # Arc(...).transformed(matrix): the image of the arc's frame decides arc or ellipse
        normal = _unit_rows(nrm[ai])
        radius = r[ai][:, None]
        e1 = (p[ai] - c[ai]) / radius
        e2 = _cross_rows(normal, e1)
        u_axis, v_axis = (radius * e1) @ a.T, (radius * e2) @ a.T
        nu = np.sqrt(u_axis[:, 0] ** 2 + u_axis[:, 1] ** 2 + u_axis[:, 2] ** 2)
        nv = np.sqrt(v_axis[:, 0] ** 2 + v_axis[:, 1] ** 2 + v_axis[:, 2] ** 2)
        uv = np.abs(np.einsum("ij,ij->i", u_axis, v_axis))
        similar = (np.abs(nu - nv) <= 1e-12 * np.maximum(nu, nv)) & (uv <= 1e-12 * nu * nv)
        nrm2[ai] = _unit_rows(_cross_rows(u_axis, v_axis))
        r2[ai] = nu
        if not similar.all():
            kind[ai[~similar]] = _OTHER
            axes = {int(j): (u_axis[m], v_axis[m]) for m, j in zip(np.flatnonzero(~similar).tolist(),
                                                                     ai[~similar].tolist())}
    return kind, p2, q2, c2, nrm2, r2, s, axes


def _arc_counts(r, s, tol):
    """Chords of `Arc.flatten`, in bulk."""
    ratio = np.minimum(np.maximum(tol / r, 0.0), 1.0)
    # math's acos, not numpy's: the chord count must be the one `Arc.flatten` takes
    step = 2.0 * np.fromiter(map(math.acos, (1.0 - ratio).tolist()), dtype=float, count=len(ratio))
    step[ratio >= 1.0] = math.pi
    return np.maximum(1, np.ceil(s / np.maximum(step, 1e-9) - 1e-9)).astype(np.int64)


def build_group(curves, place, tol: float) -> None:
    table, composite, one_by_one = _gather(curves)
    if table is not None:
        _build_pieces(curves, table, composite, place, tol)
    for k in one_by_one:  # kinds the table does not take: the per-curve path, as it is
        curves[k].points_mm  # noqa: B018 - builds primitive and flattening


def _build_pieces(curves, table, composite, place, tol):
    matrix, scale = place
    owner = table[0]
    kind, p, q, c, nrm, r, s, axes = _placed(table, matrix, scale)
    n_pieces = len(owner)
    first_piece = np.ones(n_pieces, dtype=bool)
    first_piece[1:] = owner[1:] != owner[:-1]
    # points of each piece's flattening: a line 2, an arc n + 1, an ellipse what its flatten gives
    counts = np.full(n_pieces, 2, dtype=np.int64)
    arc = kind == _ARC
    chords = np.zeros(n_pieces, dtype=np.int64)
    chords[arc] = _arc_counts(r[arc], s[arc], tol)
    counts[arc] = chords[arc] + 1
    others = {}
    if axes:
        for j, (u_axis, v_axis) in axes.items():
            ellipse = Ellipse(c[j], u_axis, v_axis, 0.0, float(s[j]))
            points = ellipse.flatten(tol)
            others[j] = (ellipse, points)
            counts[j] = len(points)
    # a composite's flattening: its first piece whole, then each next piece without its first point
    skip = (~first_piece).astype(np.int64)
    kept = counts - skip
    piece_start = np.concatenate([[0], np.cumsum(kept)])
    total = int(piece_start[-1])
    out = np.empty((total, 3))
    _flatten_into(out, piece_start, skip, kind, p, q, c, nrm, r, s, chords)
    for j, (_, points) in others.items():
        out[piece_start[j]:piece_start[j + 1]] = points[skip[j]:]
    out.setflags(write=False)
    # the primitives: one object per piece, made as the dataclasses would (validated data)
    for array in (p, q, c, nrm):
        array.setflags(write=False)
    prims = _piece_objects(kind, p, q, c, nrm, r, s, others)
    # curve k owns pieces [piece_of[k], piece_of[k + 1]) and points [point_of[k], point_of[k + 1])
    owners = owner[first_piece]
    piece_of = np.flatnonzero(first_piece).tolist() + [n_pieces]
    point_of = piece_start[:-1][first_piece].tolist() + [total]
    is_composite = composite[owners].tolist()
    new = _new
    for m, k in enumerate(owners.tolist()):
        d = curves[k].__dict__
        j0, j1 = piece_of[m], piece_of[m + 1]
        if is_composite[m]:
            prim = new(Composite)
            prim.__dict__["pieces"] = tuple(prims[j0:j1])
        else:
            prim = prims[j0]
        d["_primitive"] = prim
        d["_points"] = out[point_of[m]:point_of[m + 1]]


def _flatten_into(out, piece_start, skip, kind, p, q, c, nrm, r, s, chords):
    """Every line and arc piece's points into `out` (rows piece_start[j] ..), first point left out where skip.

    The arithmetic is `Arc.evaluate`'s, operation for operation, so the points are the ones the
    per-curve path computes (a tiny bulge's arc has a huge radius: any reordering would show)."""
    lines = np.flatnonzero(kind == _LINE)
    at = piece_start[lines]
    whole = skip[lines] == 0
    out[at[whole]] = p[lines[whole]]
    out[at + 1 - skip[lines]] = q[lines]
    arcs = np.flatnonzero(kind == _ARC)
    if not len(arcs):
        return
    # per arc: centre, e1 = (start - centre) / r, e2 = normal x e1, r, 1 / n, sweep
    per_arc = np.empty((len(arcs), 12))
    radius = r[arcs]
    center = c[arcs]
    e1 = (p[arcs] - center) / radius[:, None]
    per_arc[:, 0:3] = e1
    per_arc[:, 3:6] = _cross_rows(nrm[arcs], e1)
    per_arc[:, 6:9] = center
    per_arc[:, 9] = radius
    n = chords[arcs]
    per_arc[:, 10] = 1.0 / n
    per_arc[:, 11] = s[arcs]
    first = skip[arcs]
    kept = n + 1 - first
    row_shift = piece_start[arcs] - first  # out row = row_shift + sample number inside the arc
    ends = np.cumsum(kept)
    lo = 0
    while lo < len(arcs):  # in chunks of about _CHUNK_POINTS points: the temporaries stay small
        begin = int(ends[lo - 1]) if lo else 0
        hi = max(lo + 1, int(np.searchsorted(ends, begin + _CHUNK_POINTS, side="right")))
        counts = kept[lo:hi]
        size = int(ends[hi - 1]) - begin
        data = np.repeat(per_arc[lo:hi], counts, axis=0)
        sample = np.arange(size) - np.repeat(np.concatenate([[0], np.cumsum(counts)[:-1]]) - first[lo:hi], counts)
        # np.linspace(0, 1, n + 1): k * (1 / n), the last one exactly 1
        u = sample * data[:, 10]
        u[ends[lo:hi] - begin - 1] = 1.0
        angle = u * data[:, 11]
        points = np.cos(angle)[:, None] * data[:, 0:3]
        points += np.sin(angle)[:, None] * data[:, 3:6]
        points *= data[:, 9:10]
        points += data[:, 6:9]
        out[sample + np.repeat(row_shift[lo:hi], counts)] = points
        lo = hi


def _piece_objects(kind, p, q, c, nrm, r, s, others) -> list:
    new = _new
    line_cls, arc_cls = Line, Arc
    n = len(kind)
    prims = [None] * n
    kinds = kind.tolist()
    pv, qv, cv, nv = list(p), list(q), list(c), list(nrm)
    rl, sl = r.tolist(), s.tolist()
    for j in range(n):
        kj = kinds[j]
        if kj == 0:
            o = new(line_cls)
            o.__dict__.update(p0=pv[j], p1=qv[j])
        elif kj == 1:
            o = new(arc_cls)
            o.__dict__.update(center=cv[j], normal=nv[j], radius=rl[j], start_point=pv[j], sweep=sl[j])
        else:
            o = others[j][0]
        prims[j] = o
    return prims
