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
from collections import deque
from itertools import repeat
from operator import itemgetter

import numpy as np

from cad2robot.core.curves import Arc, Composite, Ellipse, Line
from . import batch
from . import entities as ent

_new = object.__new__
_LINE, _ARC, _OTHER = 0, 1, 2  # piece kinds (_OTHER: an arc placed as an ellipse, built one by one)


# Below this many curves a group's curves are built one by one, on first use: the bulk build's
# fixed cost (about 0.2 ms a group) is more than what it saves on a few curves. A drawing of 8,192
# placements of a one-line block loaded in 1.74 s CPU with every group built in bulk, 0.47 s one by one.
BULK_MIN_CURVES = 8


class Group:
    """Curves placed by one `emit_all` call: `place` = (matrix or None, scale), `tol` = chord
    tolerance (mm), `where` = (file, block path) for their `Source`."""

    __slots__ = ("place", "tol", "where", "curves", "built")

    def __init__(self, place, tol: float, where: tuple):
        self.place = place
        self.tol = tol
        self.where = where
        self.curves: list = []
        self.built = False

    def build(self) -> None:
        """Give every curve of the group its `_primitive` and `_points`, once."""
        if self.built:
            return
        self.built = True
        collecting = gc.isenabled()
        gc.disable()  # one object per piece and no cycles: the collector would only re-scan them
        try:
            if len(self.curves) >= BULK_MIN_CURVES:
                build_group(self.curves, self.place, self.tol)
        except (ValueError, ArithmeticError):
            pass  # what is left unset is built one by one, which names the curve it fails on
        finally:
            # the group and its curves refer to each other until now: a built drawing has no
            # cycle, and is freed as soon as it is dropped, as the reader promises
            self.curves = None
            _to_old_generation()
            if collecting:
                gc.enable()


def _to_old_generation() -> None:
    """Move what the collector tracks now into its oldest generation (gc.freeze, then unfreeze).

    The primitives live as long as their drawing and make no cycles; left young, the next two
    collections would walk all of them (a third of a second for a 50 MB drawing) to find nothing.
    Skipped when the program froze objects itself (unfreezing would undo that)."""
    if gc.get_freeze_count() == 0:
        gc.freeze()
        gc.unfreeze()


_ROW = np.dtype((np.void, 24))  # one (x, y, z) row of float64 as a single item


def _block(rows: int) -> np.dtype:
    return np.dtype((np.void, 24 * rows))


def _blocks(target: np.ndarray, rows: int) -> np.ndarray:
    """Every run of `rows` consecutive rows of the (N, 3) float array `target` as one item: item i
    is rows i .. i + rows - 1 (the runs overlap; assigning disjoint runs copies each as one block)."""
    return np.ndarray((len(target) - rows + 1,), dtype=_block(rows), buffer=target, strides=(24,))


def _put_rows(target: np.ndarray, rows, values: np.ndarray) -> None:
    """target[rows] = values for (N, 3) float arrays, a row as one 24-byte item (several times
    faster than numpy's two-dimensional fancy assignment)."""
    target.view(_ROW).reshape(-1)[rows] = np.ascontiguousarray(values).view(_ROW).reshape(-1)


def one_by_one(curve):
    """The primitive of one reader curve, built alone (the per-curve path the bulk build matches)."""
    d = curve.__dict__
    proto, (matrix, scale) = d["_proto"], d["_group"].place
    return proto[4](proto[5], matrix, scale)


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

    def table(self, n_curves: int):
        """The pieces ordered by curve: a curve's pieces are one run of one part, in order."""
        owner, kind, p, q, c, nrm, r, s = (np.concatenate(column) for column in zip(*self.parts))
        count = np.bincount(owner, minlength=n_curves)
        run = np.flatnonzero(np.concatenate([[True], owner[1:] != owner[:-1]]))
        rank = np.arange(len(owner)) - np.repeat(run, np.diff(np.append(run, len(owner))))
        order = np.empty(len(owner), dtype=np.int64)
        order[(np.cumsum(count) - count)[owner] + rank] = np.arange(len(owner))
        return tuple(np.take(column, order, axis=0) for column in (owner, kind, p, q, c, nrm, r, s))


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
    chord = np.hypot(dx, dy)
    bulge = bulges[pi]
    keep = chord >= 1e-12  # equal z: a zero chord is no piece
    is_arc = keep & (np.abs(bulge) >= 1e-12)
    # an arc's chord by math's hypot, as `entities.bulge_pieces`: a tiny bulge's centre is as
    # far away as one over the bulge, and one unit in the last place of its chord would move it
    arc_at = np.flatnonzero(is_arc)
    chord[arc_at] = np.fromiter(map(math.hypot, dx[arc_at].tolist(), dy[arc_at].tolist()), dtype=float,
                                count=len(arc_at))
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
    # kept pieces in edge order: the lines are the kept edges of kind 0, the arcs those of kind 1
    line_at = np.flatnonzero(kind == 0)
    arc_at = np.flatnonzero(kind)
    p[line_at], q[line_at] = p_line, q_line
    p[arc_at], c[arc_at], nrm[arc_at], r[arc_at], s[arc_at] = start, center, normal, radius, sweep
    pieces.add(owners[edge_of[kept]], kind, p, q, c, nrm, r, s)
    pieces.lines(owners[lonely], first, first * ones[:, None])


_BATCH_LINE, _BATCH_ARC, _BATCH_LW, _MAKE_LINE, _MAKE_ARC, _MAKE_PATH, _ONE_BY_ONE = range(7)
_MAKER_CODE = {batch._make_line_row: _BATCH_LINE, batch._make_arc_row: _BATCH_ARC, batch._make_lw: _BATCH_LW,
               ent.make_line: _MAKE_LINE, ent.make_arc: _MAKE_ARC, ent.make_path: _MAKE_PATH}


def _gather(curves):
    """The group's curves -> (local piece table or None, composite flags, curves left to build one by
    one, the curves' instance dicts).

    Each curve's proto says how the per-curve path would build it (`proto[4](proto[5], ...)`);
    the batch pass's protos point into its shared tables (row i of the LINE rows, say)."""
    pieces = _Pieces()
    dicts = list(map(vars, curves))
    protos = list(map(itemgetter("_proto"), dicts))
    makers = list(map(itemgetter(4), protos))
    datas = list(map(itemgetter(5), protos))
    code = np.fromiter(map(_MAKER_CODE.get, makers, repeat(_ONE_BY_ONE)), dtype=np.int8, count=len(curves))
    composite = (code == _BATCH_LW) | (code == _MAKE_PATH)
    in_batch = np.flatnonzero(code <= _BATCH_LW)
    if len(in_batch):
        # (table, row) pairs
        chosen = datas if len(in_batch) == len(datas) else list(map(datas.__getitem__, in_batch.tolist()))
        tables = list(map(itemgetter(0), chosen))
        table_id = np.fromiter(map(id, tables), dtype=np.int64, count=len(chosen))
        row = np.fromiter(map(itemgetter(1), chosen), dtype=np.int64, count=len(chosen))
        which = code[in_batch]
        # one batch pass makes one table per type (several ENTITIES sections make several passes)
        for key in dict.fromkeys(table_id.tolist()):
            mask = table_id == key
            at = int(np.argmax(mask))
            owners, index, table = in_batch[mask], row[mask], tables[at]
            if which[at] == _BATCH_LW:
                _lw_pieces(pieces, table, index, owners)
                continue
            rows = table[index]
            if which[at] == _BATCH_LINE:
                pieces.lines(owners, rows[:, 0:3], rows[:, 3:6])
            else:
                center, start = _arc_rows(rows)
                normal = np.zeros((len(rows), 3))
                normal[:, 2] = 1.0
                pieces.arcs(owners, center, normal, rows[:, 3], start, rows[:, 5])
    # the per-entity parsers' protos (blocks, extrusions, POLYLINE): plain tuples, gathered one by one
    line_owner = np.flatnonzero(code == _MAKE_LINE)
    if len(line_owner):
        rows = np.array([datas[k] for k in line_owner.tolist()], dtype=float).reshape(-1, 6)
        pieces.lines(line_owner, rows[:, 0:3], rows[:, 3:6])
    arc_owner = np.flatnonzero(code == _MAKE_ARC)
    if len(arc_owner):
        data = [datas[k] for k in arc_owner.tolist()]
        rows = np.array([d[:6] for d in data], dtype=float).reshape(-1, 6)
        center, start = _arc_rows(rows)
        normal = np.zeros((len(rows), 3))
        normal[:, 2] = 1.0
        tilted = [j for j, d in enumerate(data) if d[6] is not None]
        if tilted:  # `entities.make_arc`: ocs @ centre, ocs @ start, the OCS z axis
            for j in tilted:
                ocs = data[j][6]
                center[j], start[j], normal[j] = ocs @ center[j], ocs @ start[j], ocs[:, 2]
        pieces.arcs(arc_owner, center, normal, rows[:, 3], start, rows[:, 5])
    path_owner = np.flatnonzero(code == _MAKE_PATH)
    if len(path_owner):
        zero3 = (0.0, 0.0, 0.0)
        owner, kind, p, q, c, nrm, r, sw = ([] for _ in range(8))
        for k in path_owner.tolist():
            for piece in datas[k]:
                owner.append(k)
                if piece[0] == "L":
                    kind.append(_LINE)
                    p.append(piece[1])
                    q.append(piece[2])
                    c.append(zero3)
                    nrm.append(zero3)
                    r.append(0.0)
                    sw.append(0.0)
                else:
                    _, center, normal, radius, start, sweep = piece
                    kind.append(_ARC)
                    p.append(start)
                    q.append(zero3)
                    c.append(center)
                    nrm.append(normal)
                    r.append(radius)
                    sw.append(sweep)
        pieces.add(owner, kind, p, q, c, nrm, r, sw)
    alone = np.flatnonzero(code == _ONE_BY_ONE).tolist()
    return (pieces.table(len(curves)) if pieces.parts else None), composite, alone, dicts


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
    # each product in the shape the makers give it (a LINE's two points as one (2, 3) block, an
    # arc's centre and start as vectors, its frame as matrix @ vector), stacked: numpy then
    # computes every item as the per-curve call does, to the last bit
    a, t = matrix[:3, :3], matrix[:3, 3]
    kind = kind.copy()
    ends = np.matmul(np.stack([p, q], axis=1), a.T) + t
    p2, q2 = ends[:, 0], ends[:, 1]
    c2 = c.copy()
    nrm2, r2 = nrm.copy(), r.copy()
    axes = None
    ai = np.flatnonzero(arc)
    if len(ai):
        # Arc(...).transformed(matrix): the image of the arc's frame decides arc or ellipse
        c2[ai] = np.matmul(c[ai][:, None, :], a.T)[:, 0] + t
        p2[ai] = np.matmul(p[ai][:, None, :], a.T)[:, 0] + t
        normal = _unit_rows(nrm[ai])
        radius = r[ai][:, None]
        e1 = (p[ai] - c[ai]) / radius
        e2 = _cross_rows(normal, e1)
        u_axis = np.matmul(a, (radius * e1)[:, :, None])[:, :, 0]
        v_axis = np.matmul(a, (radius * e2)[:, :, None])[:, :, 0]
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
    table, composite, alone, dicts = _gather(curves)
    if table is not None:
        _build_pieces(dicts, table, composite, place, tol)
    for k in alone:  # kinds the table does not take: the per-curve path, as it is
        curves[k].points_mm  # noqa: B018 - builds primitive and flattening


def _build_pieces(dicts, table, composite, place, tol):
    """Primitives and flattenings of the curves whose instance dicts are `dicts`, from their pieces."""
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
    prims = _piece_objects(kind, p, q, c, nrm, r, s, others)
    # curve k owns pieces [piece_of[k], piece_of[k + 1]) and points [point_of[k], point_of[k + 1])
    owners = owner[first_piece]
    piece_at = np.flatnonzero(first_piece)
    point_of = piece_start[:-1][first_piece]
    # owners is every curve of the group, in order, unless some kind went one by one
    if len(owners) != len(dicts):
        dicts = list(map(dicts.__getitem__, owners.tolist()))
    parts = list(map(out.__getitem__, map(slice, point_of.tolist(), point_of[1:].tolist() + [total])))
    whole = composite[owners]
    primitives = np.empty(len(owners), dtype=object)
    primitives[~whole] = prims[piece_at[~whole]]
    if whole.any():
        at = np.flatnonzero(whole)
        ends = np.append(piece_at[1:], len(owner))
        pieces = prims.tolist()
        primitives[at] = _made(Composite, len(at), pieces=map(tuple, map(pieces.__getitem__, map(
            slice, piece_at[at].tolist(), ends[at].tolist()))))
    primitives = primitives.tolist()
    deque(map(dict.__setitem__, dicts, repeat("_primitive"), primitives), 0)
    deque(map(dict.__setitem__, dicts, repeat("_points"), parts), 0)


def _flatten_into(out, piece_start, skip, kind, p, q, c, nrm, r, s, chords):
    """Every line and arc piece's points into `out` (rows piece_start[j] ..), first point left out where skip.

    The arithmetic is `Arc.evaluate`'s, operation for operation, so the points are the ones the
    per-curve path computes (a tiny bulge's arc has a huge radius: any reordering would show)."""
    lines = np.flatnonzero(kind == _LINE)
    at = piece_start[lines]
    whole = skip[lines] == 0
    _put_rows(out, at[whole], np.take(p, lines[whole], axis=0))
    _put_rows(out, at + 1 - skip[lines], np.take(q, lines, axis=0))
    arcs = np.flatnonzero(kind == _ARC)
    if not len(arcs):
        return
    # arcs of one chord count n (and first point kept or not) make a regular (m, n + 1) grid:
    # broadcasting over it needs no per-point copy of the arc's data
    radius = r[arcs]
    center = c[arcs]
    e1 = (p[arcs] - center) / radius[:, None]
    e2 = _cross_rows(nrm[arcs], e1)
    n = chords[arcs]
    first = skip[arcs]
    key = 2 * n + first
    order = np.argsort(key, kind="stable")
    key = key[order]
    bounds = np.flatnonzero(key[1:] != key[:-1]) + 1
    # in chunks of about _CHUNK points, through the same few buffers: they stay in the cache
    # and the memory is not asked of the system again for every group
    most = max(_CHUNK, int(n.max()) + 1)
    buffers = np.empty((4, most)), np.empty(3 * most)
    for lo, hi in zip([0, *bounds.tolist()], [*bounds.tolist(), len(order)]):
        group = order[lo:hi]
        count, k0 = int(n[group[0]]), int(first[group[0]])
        width = count + 1 - k0
        # np.linspace(0, 1, n + 1) and the rest as in `Arc.evaluate`, operation for operation
        u = np.linspace(0.0, 1.0, count + 1)[None, k0:]
        flat = not (e1[group, 2].any() or e2[group, 2].any())
        per = max(1, _CHUNK // width)
        for start in range(0, len(group), per):
            at = group[start:start + per]
            _arc_points(out, piece_start[arcs[at]], u, s[arcs[at]], e1[at], e2[at], radius[at], center[at], flat,
                        buffers)


_CHUNK = 1 << 14  # points of arcs computed at once


def _arc_points(out, rows, u, sweep, e1, e2, radius, center, flat, buffers):
    """The points u (1, w) of arcs (m of them) into `out`, arc j at rows[j] .. rows[j] + w - 1."""
    m, w = len(rows), u.shape[1]
    (angle, cos, sin, term), block = (b[:m * w].reshape(m, w) for b in buffers[0]), buffers[1][:3 * m * w]
    np.multiply(u, sweep[:, None], out=angle)
    np.cos(angle, out=cos)
    np.sin(angle, out=sin)
    # coordinate by coordinate into the (m, w, 3) block: rows of w samples are long inner loops
    points = block.reshape(m, w, 3)
    if flat:  # arcs in planes z = const: 0 cos + 0 sin, times r, plus the centre's z is that z
        points[:, :, 2] = center[:, 2][:, None]
    for axis in range(2 if flat else 3):
        x = points[:, :, axis]
        np.multiply(cos, e1[:, axis][:, None], out=x)
        np.multiply(sin, e2[:, axis][:, None], out=term)
        x += term
        x *= radius[:, None]
        x += center[:, axis][:, None]
    # each arc's points are one run of rows of `out`: one copy of the run per arc
    _blocks(out, w)[rows] = block.reshape(m, -1).view(_block(w))[:, 0]


def _made(cls, count: int, **fields) -> list:
    """`count` objects of the slotted dataclass `cls`, each field set from its list through the
    slot descriptor (what the constructor would store: the values are validated already)."""
    objects = list(map(_new, repeat(cls, count)))
    for name, values in fields.items():
        deque(map(getattr(cls, name).__set__, objects, values), 0)
    return objects


def _same_bits(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rows of the (N, 3) float arrays `a` and `b` with the same 24 bytes (-0.0 is not 0.0)."""
    a, b = np.ascontiguousarray(a).view(np.int64), np.ascontiguousarray(b).view(np.int64)
    return (a[:, 0] == b[:, 0]) & (a[:, 1] == b[:, 1]) & (a[:, 2] == b[:, 2])


def _read_only(rows: np.ndarray) -> np.ndarray:
    rows.setflags(write=False)
    return rows


def _shared_normals(normal: np.ndarray) -> list:
    """One read-only (3,) array per row of `normal`, rows with the same bits sharing one (the few
    normals of a group: +Z and -Z in a plane drawing). Read-only, the sharing shows only in `is`."""
    views = np.empty(len(normal), dtype=object)
    left = np.arange(len(normal))
    for _ in range(8):
        if not len(left):
            break
        same = _same_bits(normal[left], np.broadcast_to(normal[left[0]], (len(left), 3)))
        one = _read_only(normal[left[0]].copy())
        views[left[same]] = np.fromiter(repeat(one, int(same.sum())), dtype=object, count=int(same.sum()))
        left = left[~same]
    if len(left):  # more than eight normals: the rest one by one
        rest = list(_read_only(normal[left]))
        views[left] = np.fromiter(rest, dtype=object, count=len(rest))
    return views.tolist()


def _piece_objects(kind, p, q, c, nrm, r, s, others) -> np.ndarray:
    """Line and Arc objects of the pieces (the Ellipses from `others`), an object array; their
    points are read-only row views."""
    prims = np.empty(len(kind), dtype=object)
    lines = np.flatnonzero(kind == _LINE)
    if len(lines):
        p0, p1 = (_read_only(np.take(a, lines, axis=0)) for a in (p, q))
        prims[lines] = _made(Line, len(lines), p0=list(p0), p1=list(p1))
    arcs = np.flatnonzero(kind == _ARC)
    if len(arcs):
        start, center = (_read_only(np.take(a, arcs, axis=0)) for a in (p, c))
        prims[arcs] = _made(Arc, len(arcs), center=list(center), normal=_shared_normals(np.take(nrm, arcs, axis=0)),
                            radius=r[arcs].tolist(), start_point=list(start), sweep=s[arcs].tolist())
    for j, (ellipse, _) in others.items():
        prims[j] = ellipse
    return prims
