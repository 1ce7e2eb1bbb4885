"""Fillet seams found in a mesh assembly: where two touching parts meet along a concave edge.

The parts (closed solids) are united with manifold3d; an edge of the union whose two triangles
come from different parts and whose opening angle (measured in the air between the two faces)
lies within the settings' range is on a seam. Those edges are chained into polylines, collinear
runs merged into lines, and seams shorter than the settings' minimum dropped. Millimetres in and
out, like every reader (`importers.mesh` turns the seams into drawing curves).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import InputError

DEFAULT_MIN_ANGLE_DEG = 30.0
DEFAULT_MAX_ANGLE_DEG = 150.0
DEFAULT_MIN_LENGTH_MM = 5.0
DEFAULT_SPLIT_DEG = 45.0
DEFAULT_SETBACK_MM = 5.0
# Every face of every part is moved out by this much before the union, so that faces meant to lie
# in one plane overlap instead of leaving a gap of rounding error (an STL's float32 coordinates
# are 6e-5 mm apart at 1 m), which manifold3d would keep as two faces and no seam
_TOUCH_MM = 1e-3
# where two parts' faces were flush (the ends of a T-joint) rounding leaves steps far lower than
# this: an edge with a face narrower than this on either side is such a step, not a seam; and a
# corner of the union this close to a corner of a part is that corner
_SLIVER_MM = 10 * _TOUCH_MM
_COLLINEAR_MM = 10 * _TOUCH_MM  # a point this close to the line between its neighbours is no corner


@dataclass(frozen=True)
class SeamSettings:
    """How seams are found, SI inside (the cell's `[seams]` section in mm / deg, docs/seams.md).

    `label` is the WELD label text every detected seam is welded with.
    """

    label: str | None = None
    min_angle_rad: float = math.radians(DEFAULT_MIN_ANGLE_DEG)
    max_angle_rad: float = math.radians(DEFAULT_MAX_ANGLE_DEG)
    min_length_m: float = DEFAULT_MIN_LENGTH_MM * 1e-3
    split_rad: float = math.radians(DEFAULT_SPLIT_DEG)  # a seam turning more at one corner is two seams
    setback_m: float = DEFAULT_SETBACK_MM * 1e-3  # ... each stopping this far short of that corner


@dataclass(frozen=True, eq=False)
class Part:
    """One body of the file: a closed solid, in millimetres."""

    name: str
    vertices: np.ndarray  # (V, 3) mm, shared by the faces
    faces: np.ndarray  # (F, 3) vertex indices, outward (counter-clockwise seen from outside)


@dataclass(frozen=True, eq=False)
class Seam:
    """A detected seam: its corner points (mm, travel order) and the two parts it joins."""

    points_mm: np.ndarray  # (N, 3); first == last for a closed seam
    parts: tuple[str, str]
    closed: bool

    @property
    def length_mm(self) -> float:
        return float(np.linalg.norm(np.diff(self.points_mm, axis=0), axis=1).sum())


@dataclass(frozen=True, eq=False)
class Assembly:
    """What detection gives: the seams, and the union's faces (mm) with the part of each face."""

    seams: tuple[Seam, ...]
    faces_mm: np.ndarray  # (T, 3, 3)
    face_parts: tuple[str, ...]


def bodies(vertices: np.ndarray, faces: np.ndarray, names: list[str]) -> list[Part]:
    """Split faces into connected bodies: faces that share an edge are one body.

    (Not a shared vertex: a reader that merges equal vertices may join a tube's foot to a corner
    of the plate under it.) `names[k]` is the object name of face k; a body takes the name of its
    first face, with " #n" added when one object holds several bodies. Bodies are in the order of
    their first face.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    vertices = np.asarray(vertices, dtype=float)
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(faces) == 0:
        return []
    a = faces.reshape(-1)
    b = faces[:, [1, 2, 0]].reshape(-1)
    key = np.minimum(a, b) * (len(vertices) + 1) + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    face_of = np.repeat(np.arange(len(faces)), 3)[order]
    same = key[order][1:] == key[order][:-1]
    graph = coo_matrix((np.ones(int(same.sum())), (face_of[:-1][same], face_of[1:][same])),
                       shape=(len(faces), len(faces)))
    _, face_body = connected_components(graph, directed=False)
    labels, first = np.unique(face_body, return_index=True)
    ordered = labels[np.argsort(first)]
    members = [np.flatnonzero(face_body == body) for body in ordered]
    totals: dict[str, int] = {}
    for picked in members:
        totals[names[int(picked[0])]] = totals.get(names[int(picked[0])], 0) + 1
    seen: dict[str, int] = {}
    out: list[Part] = []
    for picked in members:
        name = names[int(picked[0])]
        seen[name] = seen.get(name, 0) + 1
        used, local = np.unique(faces[picked], return_inverse=True)
        out.append(Part(name if totals[name] == 1 else f"{name} #{seen[name]}", vertices[used], local.reshape(-1, 3)))
    return out


@dataclass(frozen=True)
class EdgeDefects:
    """What keeps a part's faces from bounding a solid, counted on its undirected edges."""

    open: int  # edges of one face only: a hole in the surface
    non_manifold: int  # edges of three faces or more: fins, or bodies that touch along an edge
    misturned: int  # edges of two faces that run it the same way: one of them is turned over

    def __bool__(self) -> bool:
        return bool(self.open or self.non_manifold or self.misturned)

    def describe(self) -> str:
        said = []
        if self.open:
            said.append(f"{self.open} open edge(s), each on one face only")
        if self.non_manifold:
            said.append(f"{self.non_manifold} non-manifold edge(s), each on three faces or more")
        if self.misturned:
            said.append(f"{self.misturned} edge(s) between faces turned opposite ways")
        return ", ".join(said)


def edge_defects(faces: np.ndarray) -> EdgeDefects:
    """The edges of `faces` (F, 3) that a closed, consistently turned surface cannot have.

    Counted here rather than left to manifold3d, whose versions differ in how they refuse such a
    mesh (a status of `NotManifold` up to 3.x, a `ManifoldError` raised by the constructor in 4.x)
    and say neither which edges nor how many.
    """
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    # a face that names one vertex twice has no area and no edge; manifold3d drops it as well
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 2] != faces[:, 0])]
    start = faces.reshape(-1)
    end = faces[:, [1, 2, 0]].reshape(-1)
    key = np.minimum(start, end) * (int(faces.max(initial=0)) + 1) + np.maximum(start, end)
    edges, edge_of, uses = np.unique(key, return_inverse=True, return_counts=True)
    edge_of = edge_of.reshape(-1)
    # of an edge's two faces, one runs it from its lower vertex up, the other down: +1 and -1
    upward = np.where(start < end, 1, -1)
    turn = np.zeros(len(edges), dtype=np.int64)
    np.add.at(turn, edge_of, upward)
    two = uses == 2
    return EdgeDefects(open=int(np.count_nonzero(uses == 1)), non_manifold=int(np.count_nonzero(uses > 2)),
                       misturned=int(np.count_nonzero(two & (turn != 0))))


def _not_closed(part: Part, what: str, file: str) -> InputError:
    return InputError(
        f"part {part.name!r} is not a closed solid ({what}), so no seam can be found on it",
        file=file,
        hint="close the mesh so that every edge joins exactly two faces turned the same way, or give "
             "the file as --workpiece, which needs no inside, and draw the seams as WELD-labelled lines",
    )


def _manifold(part: Part, file: str):
    import manifold3d

    defects = edge_defects(part.faces)
    if defects:
        raise _not_closed(part, defects.describe(), file)
    grown = _grown(np.asarray(part.vertices, dtype=np.float64), np.asarray(part.faces), _TOUCH_MM)
    mesh = manifold3d.Mesh64(
        vert_properties=np.ascontiguousarray(grown, dtype=np.float64),
        tri_verts=np.ascontiguousarray(part.faces, dtype=np.uint32),
    )
    try:
        solid = manifold3d.Manifold(mesh)
    except _manifold_errors(manifold3d) as error:
        raise _not_closed(part, f"manifold3d says {error}", file) from None
    status = solid.status()
    if status != manifold3d.Error.NoError or solid.is_empty():
        raise _not_closed(part, f"manifold3d says {status.name}", file)
    if solid.volume() <= 0:
        raise InputError(f"part {part.name!r} is turned inside out (its volume is not positive)", file=file,
                         hint="export the part with its faces pointing outwards")
    return solid.as_original()


def _manifold_errors(manifold3d) -> tuple[type[BaseException], ...]:
    """What manifold3d raises for a mesh it refuses (4.x); before 4.0 it only sets a status."""
    error = getattr(manifold3d, "ManifoldError", None)
    return (error,) if isinstance(error, type) else ()


def _grown(vertices: np.ndarray, faces: np.ndarray, offset: float) -> np.ndarray:
    """The vertices moved so that every face plane moves `offset` outwards: at each vertex the
    least-squares displacement d with n . d = offset for the normals n of its faces."""
    tri = vertices[faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(normals, axis=1)
    normals = normals[length > 0] / length[length > 0, None]
    corners = faces[length > 0]
    a = np.zeros((len(vertices), 3, 3))
    b = np.zeros((len(vertices), 3))
    outer = normals[:, :, None] * normals[:, None, :]
    for k in range(3):
        np.add.at(a, corners[:, k], outer)
        np.add.at(b, corners[:, k], offset * normals)
    # normals a vertex's faces share only roughly (a faceted cylinder) leave a direction nearly
    # free: rcond drops it, so the vertex moves along the mean of its faces' normals there
    d = np.einsum("vij,vj->vi", np.linalg.pinv(a, rcond=1e-3, hermitian=True), b)
    return vertices + d


def detect(parts: list[Part], settings: SeamSettings, file: str) -> Assembly:
    """The seams where the parts touch (see the module's description); InputError for an open part."""
    import manifold3d

    if len(parts) < 2:
        raise InputError(
            f"the file holds {len(parts)} separate bod{'y' if len(parts) == 1 else 'ies'}: a seam needs two parts "
            "that touch", file=file, hint="export the parts as separate bodies (not merged into one)")
    solids = [_manifold(part, file) for part in parts]
    ids = {solid.original_id(): k for k, solid in enumerate(solids)}
    try:
        union = manifold3d.Manifold.batch_boolean(solids, manifold3d.OpType.Add)
        status = union.status().name
    except _manifold_errors(manifold3d) as error:
        status = str(error)
    if status != manifold3d.Error.NoError.name:
        raise InputError(f"manifold3d cannot unite the parts ({status})", file=file,
                         hint="check that every part is a clean closed solid that does not cut through itself")
    mesh = union.to_mesh64()
    verts = np.asarray(mesh.vert_properties, dtype=float)[:, :3]
    tris = np.asarray(mesh.tri_verts, dtype=np.int64).reshape(-1, 3)
    run_index = np.asarray(mesh.run_index, dtype=np.int64)
    run_ids = np.asarray(mesh.run_original_id, dtype=np.int64)
    tri_part = np.full(len(tris), -1, dtype=np.int64)
    for k, original in enumerate(run_ids):
        tri_part[run_index[k] // 3: run_index[k + 1] // 3] = ids.get(int(original), -1)
    names = [part.name for part in parts]
    edges = _seam_edges(verts, tris, tri_part, settings)

    # the union was made of the grown parts: a corner of the union that is a corner of a part goes
    # back there, and the steps growing left where faces were flush (slivers) are left out
    from scipy.spatial import cKDTree

    originals = np.concatenate([part.vertices for part in parts])
    distance, nearest = cKDTree(originals).query(verts, distance_upper_bound=10 * _TOUCH_MM)
    snapped = np.isfinite(distance)
    verts = verts.copy()
    verts[snapped] = originals[nearest[snapped]]
    faces_mm = verts[tris]
    keep = _altitudes(faces_mm) >= _SLIVER_MM
    faces_mm = faces_mm[keep]
    face_parts = tuple(names[p] if p >= 0 else "union" for p in tri_part[keep])
    seams = []
    for chain, closed in _chains(edges):
        pair = edges[chain[0], 2:4]
        points = _corners(verts[_chain_vertices(edges, chain)], closed)
        a, b = sorted((names[pair[0]], names[pair[1]]), key=names.index)
        for piece, loop, cut_start, cut_end in _split(points, closed, settings.split_rad):
            if not loop:
                piece = _set_back(piece, settings.setback_m * 1e3 if cut_start else 0.0,
                                  settings.setback_m * 1e3 if cut_end else 0.0)
                if piece is None:
                    continue
            item = Seam(_canonical(piece, loop), (a, b), loop)
            if item.length_mm * 1e-3 >= settings.min_length_m:
                seams.append(item)
    seams.sort(key=lambda s: tuple(np.round(s.points_mm[0], 6)) + tuple(np.round(s.points_mm[1], 6)))
    return Assembly(tuple(seams), faces_mm, face_parts)


def _altitudes(triangles: np.ndarray) -> np.ndarray:
    """The smallest height of each triangle (F, 3, 3) over its sides."""
    area2 = np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1)
    longest = np.max(np.linalg.norm(triangles[:, [1, 2, 0]] - triangles, axis=2), axis=1)
    return area2 / np.maximum(longest, 1e-300)


def _seam_edges(verts, tris, tri_part, settings: SeamSettings) -> np.ndarray:
    """(E, 4) rows (vertex a, vertex b, part of one side, part of the other) of the seam edges."""
    n = len(tris)
    half_a = tris.reshape(-1)
    half_b = tris[:, [1, 2, 0]].reshape(-1)
    tri_of = np.repeat(np.arange(n), 3)
    opposite = tris[:, [2, 0, 1]].reshape(-1)  # the triangle's corner off each half-edge
    lo, hi = np.minimum(half_a, half_b), np.maximum(half_a, half_b)
    key = lo * (len(verts) + 1) + hi
    order = np.argsort(key, kind="stable")
    key_sorted = key[order]
    # a manifold has every edge exactly twice: pair neighbours in the sorted keys
    starts = np.flatnonzero(np.r_[True, key_sorted[1:] != key_sorted[:-1]])
    counts = np.diff(np.r_[starts, len(key_sorted)])
    pairs = starts[counts == 2]
    h1, h2 = order[pairs], order[pairs + 1]
    t1, t2 = tri_of[h1], tri_of[h2]
    p1, p2 = tri_part[t1], tri_part[t2]
    keep = (p1 != p2) & (p1 >= 0) & (p2 >= 0)
    h1, h2, t1, t2, p1, p2 = h1[keep], h2[keep], t1[keep], t2[keep], p1[keep], p2[keep]
    tri = verts[tris]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    n1, n2 = normals[t1], normals[t2]
    a, b = verts[half_a[h1]], verts[half_b[h1]]
    axis = (b - a) / np.maximum(np.linalg.norm(b - a, axis=1), 1e-300)[:, None]
    wide = np.ones(len(a), dtype=bool)
    for corner in (verts[opposite[h1]], verts[opposite[h2]]):
        wide &= np.linalg.norm(np.cross(corner - a, axis), axis=1) >= _SLIVER_MM
    # concave: the other triangle's far corner lies outside this triangle's plane
    rise = np.einsum("ij,ij->i", verts[opposite[h2]] - a, n1)
    bend = np.arccos(np.clip(np.einsum("ij,ij->i", n1, n2), -1.0, 1.0))
    opening = math.pi - bend  # the angle in the air between the two faces
    concave = wide & (rise > 0) & (opening >= settings.min_angle_rad) & (opening <= settings.max_angle_rad)
    return np.column_stack([half_a[h1], half_b[h1], p1, p2])[concave]


def _chains(edges: np.ndarray) -> list[tuple[list[int], bool]]:
    """Edge-index chains through the vertices where exactly two seam edges of the same two parts
    meet; (chain, closed). `edges` rows: (vertex a, vertex b, part, other part)."""
    from collections import defaultdict

    at: dict[int, list[int]] = defaultdict(list)
    pairs = [frozenset(row[2:4]) for row in edges.tolist()]
    for k, (a, b) in enumerate(edges[:, :2].tolist()):
        at[a].append(k)
        at[b].append(k)
    used = np.zeros(len(edges), dtype=bool)

    def through(vertex: int) -> bool:
        ks = at[vertex]
        return len(ks) == 2 and pairs[ks[0]] == pairs[ks[1]]

    def walk(k: int, vertex: int) -> list[int]:
        chain = []
        while True:
            used[k] = True
            chain.append(k)
            a, b = edges[k][:2]
            vertex = int(b if a == vertex else a)
            nxt = [j for j in at[vertex] if not used[j]]
            if not through(vertex) or not nxt:
                return chain
            k = nxt[0]

    out = []
    for vertex, ks in at.items():  # open chains start at an end, a branch or a change of parts
        if not through(vertex):
            for k in ks:
                if not used[k]:
                    out.append((walk(k, vertex), False))
    for k in range(len(edges)):  # what is left are loops
        if not used[k]:
            out.append((walk(k, int(edges[k][0])), True))
    return out


def _chain_vertices(edges: np.ndarray, chain: list[int]) -> list[int]:
    first = edges[chain[0]]
    if len(chain) == 1:
        return [int(first[0]), int(first[1])]
    second = edges[chain[1]]
    start = int(first[0]) if first[1] in second[:2] else int(first[1])
    out = [start]
    for k in chain:
        a, b = edges[k][:2]
        out.append(int(b if a == out[-1] else a))
    return out


def _corners(points: np.ndarray, closed: bool) -> np.ndarray:
    """The polyline with the points dropped that lie within _COLLINEAR_MM of the line between the
    kept ones (Douglas-Peucker): a straight run is one line, a faceted arc keeps its shape."""
    if closed and len(points) > 3:
        # a loop as two open halves, from its start to its farthest point and back
        far = int(np.argmax(np.linalg.norm(points - points[0], axis=1)))
        first, second = _simplified(points[: far + 1]), _simplified(points[far:])
        out = np.vstack([first, second[1:]])
        if len(out) > 4:  # the start may sit in the middle of a straight run: drop it there too
            a, b, c = out[-2], out[0], out[1]
            axis = (c - a) / np.linalg.norm(c - a)
            if np.linalg.norm(np.cross(b - a, axis)) <= _COLLINEAR_MM:
                out = np.vstack([out[1:-1], out[1:2]])
        return out
    return _simplified(points)


def _simplified(points: np.ndarray) -> np.ndarray:
    keep = np.zeros(len(points), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        lo, hi = stack.pop()
        if hi - lo < 2:
            continue
        a, axis = points[lo], points[hi] - points[lo]
        length = np.linalg.norm(axis)
        inner = points[lo + 1: hi] - a
        along = inner @ (axis / length) if length > 0 else np.zeros(len(inner))
        off = np.sqrt(np.maximum(np.einsum("ij,ij->i", inner, inner) - along * along, 0.0))
        k = int(np.argmax(off))
        if off[k] > _COLLINEAR_MM:
            mid = lo + 1 + k
            keep[mid] = True
            stack += [(lo, mid), (mid, hi)]
    return points[keep]


def _split(points: np.ndarray, closed: bool, split_rad: float) -> list[tuple[np.ndarray, bool, bool, bool]]:
    """The polyline cut at every corner that turns by more than `split_rad`: (piece, closed, cut at
    its start, cut at its end)."""
    d = np.diff(points, axis=0)
    d /= np.linalg.norm(d, axis=1)[:, None]
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", d[:-1], d[1:]), -1.0, 1.0))
    cuts = [int(k) + 1 for k in np.flatnonzero(turn > split_rad)]
    if closed:
        if not cuts and math.acos(float(np.clip(d[-1] @ d[0], -1.0, 1.0))) <= split_rad:
            return [(points, True, False, False)]
        if math.acos(float(np.clip(d[-1] @ d[0], -1.0, 1.0))) > split_rad:
            cuts = [0] + cuts  # the loop's own start is a corner
        else:  # start the pieces at a cut, so the loop's start joins its end
            points = np.vstack([points[cuts[0]:-1], points[:cuts[0] + 1]])
            cuts = [c - cuts[0] for c in cuts]
        bounds = cuts + [len(points) - 1] if cuts[-1] != len(points) - 1 else cuts
        return [(points[a:b + 1], False, True, True) for a, b in zip(bounds, bounds[1:]) if b > a]
    bounds = [0] + cuts + [len(points) - 1]
    last = len(bounds) - 2
    return [(points[a:b + 1], False, k > 0, k < last) for k, (a, b) in enumerate(zip(bounds, bounds[1:])) if b > a]


def _set_back(points: np.ndarray, at_start: float, at_end: float) -> np.ndarray | None:
    """The polyline with `at_start` / `at_end` mm cut off its ends; None when nothing is left."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    lo, hi = at_start, s[-1] - at_end
    if hi - lo <= 1e-9:
        return None
    inner = points[(s > lo) & (s < hi)]
    ends = [np.array([np.interp(v, s, points[:, k]) for k in range(3)]) for v in (lo, hi)]
    return np.vstack([ends[0], inner, ends[1]])


def _canonical(points: np.ndarray, closed: bool) -> np.ndarray:
    """The same seam whatever order the union's vertices came in: start at the smallest corner."""
    rounded = [tuple(p) for p in np.round(points, 6)]
    if not closed:
        return points if rounded[0] <= rounded[-1] else points[::-1].copy()
    ring = points[:-1]
    k = min(range(len(ring)), key=lambda i: rounded[i])
    ring = np.roll(ring, -k, axis=0)
    if tuple(np.round(ring[-1], 6)) < tuple(np.round(ring[1], 6)):
        ring = np.vstack([ring[:1], ring[1:][::-1]])
    return np.vstack([ring, ring[:1]])
