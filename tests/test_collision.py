"""The collision world against an independent oracle: brute force over every triangle and primitive.

Against triangles the oracle is the closed form of a segment's distance to a triangle (the least of
its ends' distances to the triangle, its distances to the three edges, and where it crosses the
triangle's plane); against solids it minimises a point's signed distance along the capsule axis (a
convex function) by golden-section search. Both are checked against dense samples, and the closed
form against the golden-section search too; nothing of compiler.collision is used to compute them.
"""

from __future__ import annotations

import coal  # our own dependency: pin 3.4 and 3.7 have no pinocchio.coal
import numpy as np
import pytest

from compiler.collision import (
    BoxObstacle,
    Capsule,
    CylinderObstacle,
    MeshObstacle,
    Obstacles,
    capsule_pairs_clearance,
    capsule_travel,
    max_step_for,
    swept_clearance_bound,
)

TOL = 1e-5  # the world's default tolerance: exact values may be this much above the truth
EXACT = 1e-4  # the promise to the planner: 0.1 mm
GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


# ---------------------------------------------------------------- oracle


def point_segment_distance(p, a, b):
    """Distance from points p (..., 3) to the segment a-b (..., 3), clamped projection."""
    d = b - a
    dd = np.sum(d * d, axis=-1)
    t = np.where(dd > 0, np.sum((p - a) * d, axis=-1) / np.where(dd > 0, dd, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(a + t[..., None] * d - p, axis=-1)


def point_triangles_distance(p, tri):
    """Distance from points p (..., 3) to triangles (..., 3, 3), broadcast: the face if the
    projection is inside (same-side test on the three edges), else the nearest of the three edges."""
    v0, v1, v2 = tri[..., 0, :], tri[..., 1, :], tri[..., 2, :]
    edges = np.minimum(
        np.minimum(point_segment_distance(p, v0, v1), point_segment_distance(p, v1, v2)),
        point_segment_distance(p, v2, v0),
    )
    n = np.cross(v1 - v0, v2 - v0)
    length = np.linalg.norm(n, axis=-1)
    ok = length > 1e-14
    n = n / np.where(ok, length, 1.0)[..., None]
    h = np.sum((p - v0) * n, axis=-1)
    x = p - h[..., None] * n
    side = [np.sum(np.cross(q - o, x - o) * n, axis=-1) for o, q in ((v0, v1), (v1, v2), (v2, v0))]
    inside = ok & (side[0] >= 0) & (side[1] >= 0) & (side[2] >= 0)
    return np.where(inside, np.minimum(np.abs(h), edges), edges)


def minimise_along(f, samples=41, iterations=48):
    """min over t in [0, 1] of f(t) -> (..., ) for f convex in t: golden section, and dense
    samples as a guard (the smaller wins, so a wrong convexity assumption cannot hide a minimum)."""
    ts = np.linspace(0.0, 1.0, samples)
    dense = np.min(np.stack([f(t) for t in ts]), axis=0)
    lo = np.zeros_like(dense)
    hi = np.ones_like(dense)
    m1, m2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
    f1, f2 = f(m1), f(m2)
    for _ in range(iterations):
        # the kept inner point is one of the next two (golden ratio): one new evaluation a round
        left = f1 <= f2
        hi = np.where(left, m2, hi)
        lo = np.where(left, lo, m1)
        new = np.where(left, hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo))
        f_new = f(new)
        m1, m2 = np.where(left, new, m2), np.where(left, m1, new)
        f1, f2 = np.where(left, f_new, f2), np.where(left, f1, f_new)
    return np.minimum(dense, f(0.5 * (lo + hi)))


def segments_distance(a1, b1, a2, b2):
    """Distance between segments a1-b1 and a2-b2 (broadcast), exact: the least of the four ends'
    distances to the other segment and, where the common perpendicular's feet fall inside both
    segments, its length (the squared distance is convex in the two parameters: its minimum over the
    unit square is that critical point or on an edge of the square, an end of one segment)."""
    d1, d2, w = b1 - a1, b2 - a2, a1 - a2
    aa, ee, bb = np.sum(d1 * d1, axis=-1), np.sum(d2 * d2, axis=-1), np.sum(d1 * d2, axis=-1)
    cc, ff = np.sum(d1 * w, axis=-1), np.sum(d2 * w, axis=-1)
    den = aa * ee - bb * bb
    ok = den > 1e-12 * aa * ee + 1e-300  # not parallel, neither a point
    safe = np.where(ok, den, 1.0)
    s, t = (bb * ff - cc * ee) / safe, (aa * ff - bb * cc) / safe
    ok &= (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)
    inner = np.linalg.norm(w + s[..., None] * d1 - t[..., None] * d2, axis=-1)
    ends = np.minimum(np.minimum(point_segment_distance(a1, a2, b2), point_segment_distance(b1, a2, b2)),
                      np.minimum(point_segment_distance(a2, a1, b1), point_segment_distance(b2, a1, b1)))
    return np.where(ok, np.minimum(inner, ends), ends)


def segment_triangles_distance(a, b, tri):
    """Distance from segments a-b (..., 3) to triangles (..., 3, 3), broadcast, exact. The nearest
    pair has its triangle point on an edge (a segment-edge distance) or inside the face; inside, the
    segment point is an end, or the segment meets the face (where it crosses the plane), or the
    segment runs parallel to the face and an end or an edge does as well."""
    v0, v1, v2 = tri[..., 0, :], tri[..., 1, :], tri[..., 2, :]
    out = np.minimum(point_triangles_distance(a, tri), point_triangles_distance(b, tri))
    for p, q in ((v0, v1), (v1, v2), (v2, v0)):
        out = np.minimum(out, segments_distance(a, b, p, q))
    n = np.cross(v1 - v0, v2 - v0)
    ha, hb = np.sum((a - v0) * n, axis=-1), np.sum((b - v0) * n, axis=-1)
    crosses = (ha * hb <= 0) & (ha != hb)
    f = np.where(crosses, ha / np.where(crosses, ha - hb, 1.0), 0.0)
    x = a + f[..., None] * (b - a)
    return np.where(crosses, np.minimum(out, point_triangles_distance(x, tri)), out)


def oracle_mesh_sampled(a, b, tri):
    """The same distance as oracle_mesh by golden-section search along the axis: the cross-check."""
    a, b = np.atleast_2d(a)[:, None], np.atleast_2d(b)[:, None]
    return minimise_along(lambda t: point_triangles_distance(a + np.asarray(t)[..., None] * (b - a), tri[None])).min(axis=1)


def oracle_mesh(a, b, tri, within=np.inf):
    """Axis distance from segments a-b (n, 3) to the nearest of the triangles (F, 3, 3): (n,).

    With `within`, triangles whose corners are all farther than that from the segment's
    bounding sphere are left out; the answer is then right only where it is below `within`.
    """
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    out = np.full(len(a), np.inf)
    keep = np.ones((len(a), len(tri)), dtype=bool)
    if np.isfinite(within):
        centre, half = (a + b) / 2, np.linalg.norm(b - a, axis=1) / 2
        corner = np.linalg.norm(tri[None] - centre[:, None, None], axis=3).min(axis=2)
        size = np.linalg.norm(tri - tri[:, :1], axis=2).max(axis=1)
        keep = corner - size <= half[:, None] + within
    for start in range(0, len(a), 16):  # blocks keep the (16, F) arrays small
        block = slice(start, start + 16)
        used = np.flatnonzero(keep[block].any(axis=0))
        if len(used) == 0:
            continue
        out[block] = segment_triangles_distance(a[block, None], b[block, None], tri[None, used]).min(axis=1)
    return out


def box_signed_distance(p, pose, size):
    """Signed distance of points p (n, 3) to a solid box: to the clamped point outside, minus the
    distance to the nearest face inside."""
    local = (p - pose[:3, 3]) @ pose[:3, :3]
    half = np.asarray(size) / 2
    clamped = np.clip(local, -half, half)
    outside = np.linalg.norm(local - clamped, axis=-1)
    depth = np.min(half - np.abs(local), axis=-1)
    return np.where(outside > 0, outside, -depth)


def cylinder_signed_distance(p, pose, radius, length):
    local = (p - pose[:3, 3]) @ pose[:3, :3]
    rho = np.linalg.norm(local[..., :2], axis=-1)
    z = local[..., 2]
    dr = np.maximum(rho - radius, 0.0)
    dz = np.maximum(np.abs(z) - length / 2, 0.0)
    outside = np.hypot(dr, dz)
    depth = np.minimum(radius - rho, length / 2 - np.abs(z))
    return np.where(outside > 0, outside, -depth)


def oracle_solid(a, b, sdf):
    """min over the axis of a solid's signed distance, for segments a, b (n, 3)."""
    return minimise_along(lambda t: sdf(a + np.reshape(t, (-1, 1)) * (b - a)))


def oracle_world(a, b, r, obstacles, within=np.inf):
    """(clearance (n,), per-obstacle clearance (n, k)) by brute force (see oracle_mesh for within)."""
    columns = []
    for o in obstacles:
        if isinstance(o, MeshObstacle):
            columns.append(oracle_mesh(a, b, o.triangles, within))
        elif isinstance(o, BoxObstacle):
            columns.append(oracle_solid(a, b, lambda p, o=o: box_signed_distance(p, o.pose, o.size)))
        else:
            columns.append(oracle_solid(a, b, lambda p, o=o: cylinder_signed_distance(p, o.pose, o.radius, o.length)))
    each = np.stack(columns, axis=1) - np.asarray(r, dtype=float).reshape(-1, 1)
    return each.min(axis=1), each


def random_rotation(rng):
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def random_pose(rng, spread=0.3):
    pose = np.eye(4)
    pose[:3, :3] = random_rotation(rng)
    pose[:3, 3] = rng.normal(size=3) * spread
    return pose


def triangle_soup(rng, count, spread=0.4, size=0.15):
    tri = rng.normal(size=(count, 1, 3)) * spread + rng.normal(size=(count, 3, 3)) * size
    tri[0, 2] = tri[0, 0]  # two equal corners: zero area
    tri[1] = tri[1, 0]  # all corners equal: a point
    tri[2, 2] = 0.3 * tri[2, 0] + 0.7 * tri[2, 1]  # collinear corners: a sliver of zero area
    return tri


def random_capsules(rng, count, spread=0.5, length=0.3):
    a = rng.normal(size=(count, 3)) * spread
    b = a + rng.normal(size=(count, 3)) * length
    b[:3] = a[:3]  # zero-length capsules: spheres
    r = rng.uniform(0.0, 0.05, size=count)
    r[3] = 0.0  # a bare segment
    return a, b, r


def assert_exact(got, truth, what):
    """Exact to the world's tolerance and never below the truth (a clearance must not be optimistic
    the other way either: it is an upper bound on the true nearest distance when exact)."""
    err = got - truth
    worst = int(np.argmax(np.abs(err)))
    assert np.all(err >= -1e-9) and np.all(err <= TOL + 1e-9), (
        f"{what}: error {err[worst]:.3g} m at {worst} (got {got[worst]:.9f}, truth {truth[worst]:.9f})"
    )


# ---------------------------------------------------------------- meshes


def test_oracle_agrees_with_its_dense_samples():
    # the oracle's own check: never worse than 1e-3 m sampling, and close to it
    rng = np.random.default_rng(0)
    tri = triangle_soup(rng, 30)
    a, b, _ = random_capsules(rng, 10)
    for i in range(10):
        fine = np.min(point_triangles_distance(a[i] + np.linspace(0, 1, 2001)[:, None, None] * (b[i] - a[i]), tri[None]))
        assert oracle_mesh(a[i], b[i], tri)[0] <= fine + 1e-12
        assert fine - oracle_mesh(a[i], b[i], tri)[0] < 2e-4


def test_the_closed_form_oracle_agrees_with_the_section_search():
    # two ways to the same distance: per pair of segment and triangle, random, touching, crossing and
    # parallel to the face, degenerate triangles and zero-length segments among them
    rng = np.random.default_rng(3)
    tri = triangle_soup(rng, 40)
    a, b, _ = random_capsules(rng, 40)
    centre = tri[3:13].mean(axis=1)
    w = 0.1 * rng.normal(size=(10, 3))
    a[4:14], b[4:14] = centre - w, centre + 0.5 * w  # through the faces' centres
    edge = tri[13:18, 1] - tri[13:18, 0]
    a[14:19] = tri[13:18, 0] + 0.02 * np.cross(edge, tri[13:18, 2] - tri[13:18, 0])  # over a face, along an edge
    b[14:19] = a[14:19] + 0.5 * edge
    closed = segment_triangles_distance(a[:, None], b[:, None], tri[None])
    for i in range(len(a)):
        sampled = minimise_along(lambda t: point_triangles_distance(a[i] + np.asarray(t)[..., None] * (b[i] - a[i]), tri))
        np.testing.assert_allclose(closed[i], sampled, atol=1e-9)
    assert np.all(closed[np.arange(4, 14), np.arange(3, 13)] < 1e-12)  # they do meet their faces
    np.testing.assert_allclose(oracle_mesh(a, b, tri), oracle_mesh_sampled(a, b, tri), atol=1e-9)


@pytest.mark.parametrize("seed", [1, 2])
def test_random_capsules_against_triangle_soups_are_exact(seed):
    rng = np.random.default_rng(seed)
    soups = [MeshObstacle(f"layer SOUP{k}", triangle_soup(rng, 60 + 40 * k)) for k in range(3)]
    a, b, r = random_capsules(rng, 120)
    world = Obstacles(soups, cutoff=10.0)
    got = world.capsule_clearance(a, b, r)
    truth, each = oracle_world(a, b, r, soups)
    assert_exact(got.distance, truth, "clearance")
    assert np.all(got.exact)
    # the named obstacle is one of the nearest (ties between soups are allowed)
    chosen = each[np.arange(len(a)), got.obstacle]
    assert np.all(chosen - truth <= TOL + 1e-9)


def test_witness_points_are_on_the_axis_and_on_the_surface():
    rng = np.random.default_rng(4)
    soup = MeshObstacle("part", triangle_soup(rng, 80))
    a, b, r = random_capsules(rng, 60)
    got = Obstacles([soup], cutoff=10.0).capsule_clearance(a, b, r)
    on_axis = point_segment_distance(got.axis_point, a, b)
    assert np.all(on_axis < 1e-9)
    on_surface = np.array([point_triangles_distance(p, soup.triangles).min() for p in got.obstacle_point])
    assert np.all(on_surface < 1e-9)
    gap = np.linalg.norm(got.axis_point - got.obstacle_point, axis=1)
    np.testing.assert_allclose(gap - r, got.distance, atol=1e-9)


@pytest.mark.parametrize("cutoff", [0.02, 0.05, 0.2])
def test_below_the_cutoff_exact_above_it_a_lower_bound(cutoff):
    rng = np.random.default_rng(5)
    soups = [MeshObstacle("a", triangle_soup(rng, 120)), MeshObstacle("b", triangle_soup(rng, 50))]
    a, b, r = random_capsules(rng, 200, spread=0.6, length=0.1)
    got = Obstacles(soups, cutoff=cutoff).capsule_clearance(a, b, r)
    truth, _ = oracle_world(a, b, r, soups, within=0.5)
    near = truth < cutoff - TOL
    far = truth >= cutoff
    assert near.sum() > 20 and far.sum() > 20, "the sample should have both kinds"
    assert_exact(got.distance[near], truth[near], "below the cutoff")
    assert np.all(got.obstacle[near] >= 0)
    assert np.all(got.distance[far] >= cutoff)
    assert np.all(got.distance[far] <= truth[far] + 1e-9), "above the cutoff the value is a lower bound"
    assert np.all(got.obstacle[far] == -1)
    assert np.all(np.isnan(got.axis_point[far]))


def test_cutoff_of_the_call_overrides_the_world():
    rng = np.random.default_rng(6)
    soup = [MeshObstacle("a", triangle_soup(rng, 100))]
    a, b, r = random_capsules(rng, 100)
    world = Obstacles(soup, cutoff=0.01)
    truth, _ = oracle_world(a, b, r, soup)
    wide = world.capsule_clearance(a, b, r, cutoff=10.0)
    assert_exact(wide.distance, truth, "wide cutoff")
    narrow = world.capsule_clearance(a, b, r)
    assert np.all(narrow.distance[truth >= 0.01] >= 0.01)


def plate(z=0.0, half=1.0):
    c = np.array([[-half, -half, z], [half, -half, z], [half, half, z], [-half, half, z]])
    return np.array([[c[0], c[1], c[2]], [c[0], c[2], c[3]]])


def test_capsule_exactly_touching_a_plate_has_zero_clearance():
    world = Obstacles([MeshObstacle("table top", plate())])
    got = world.capsule_clearance([[0.1, 0.2, 0.25]], [[0.3, -0.1, 0.25]], 0.25)
    assert got.distance[0] == pytest.approx(0.0, abs=1e-12)
    assert got.obstacle_name(0) == "table top"
    tip = world.capsule_clearance([[0.1, 0.2, 0.01]], [[0.1, 0.2, 0.5]], 0.01)
    assert tip.distance[0] == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(tip.obstacle_point[0], [0.1, 0.2, 0.0], atol=1e-12)


def test_penetration_into_a_surface_is_negative():
    world = Obstacles([MeshObstacle("plate", plate())])
    # the capsule dips 4 mm into the plate's plane, its axis 6 mm above
    dip = world.capsule_clearance([[0.0, 0.0, 0.006]], [[0.2, 0.0, 0.006]], 0.01)
    assert dip.distance[0] == pytest.approx(-0.004, abs=1e-12)
    # the axis pierces the plate: the depth is at least the radius, and that is what is reported
    pierce = world.capsule_clearance([[0.0, 0.0, -0.05]], [[0.0, 0.0, 0.05]], 0.01)
    assert pierce.distance[0] == pytest.approx(-0.01, abs=1e-12)
    np.testing.assert_allclose(pierce.axis_point[0], [0.0, 0.0, 0.0], atol=1e-12)


def test_degenerate_triangles_alone_are_their_edges_and_points():
    seg = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.0, 0.0]])  # collinear: a segment 0..1 on x
    dot = np.array([[5.2, 5.3, 0.4]] * 3)  # a single point
    world = Obstacles([MeshObstacle("sliver", seg[None]), MeshObstacle("dot", dot[None])], cutoff=10.0)
    got = world.capsule_clearance([[0.5, 1.0, 0.0], [5.2, 5.3, 1.4]], [[0.5, 2.0, 0.0], [5.2, 5.3, 2.0]], 0.0)
    np.testing.assert_allclose(got.distance, [1.0, 1.0], atol=1e-12)
    assert got.names[got.obstacle[0]] == "sliver" and got.names[got.obstacle[1]] == "dot"


def test_zero_length_capsules_are_spheres():
    rng = np.random.default_rng(7)
    soup = [MeshObstacle("s", triangle_soup(rng, 80))]
    centre = rng.normal(size=(50, 3)) * 0.5
    got = Obstacles(soup, cutoff=10.0).capsule_clearance(centre, centre, 0.02)
    truth = np.array([point_triangles_distance(c, soup[0].triangles).min() for c in centre]) - 0.02
    assert_exact(got.distance, truth, "spheres")


def tube(n_around=60, n_along=60, radius=0.15, height=0.3):
    th = np.linspace(0, 2 * np.pi, n_around, endpoint=False)
    zs = np.linspace(0, height, n_along + 1)
    ring = np.stack([radius * np.cos(th), radius * np.sin(th)], axis=1)
    grid = np.concatenate([np.broadcast_to(ring, (n_along + 1, n_around, 2)), np.broadcast_to(zs[:, None, None], (n_along + 1, n_around, 1))], axis=2)
    i = np.arange(n_along)[:, None]
    j = np.arange(n_around)[None, :]
    k = (j + 1) % n_around
    p, q, s, u = grid[i, j], grid[i, k], grid[i + 1, j], grid[i + 1, k]
    return np.concatenate([np.stack([p, q, u], -2).reshape(-1, 3, 3), np.stack([p, u, s], -2).reshape(-1, 3, 3)])


def test_torch_capsules_along_a_tessellated_tube_are_exact():
    # thousands of small faces close to the capsules: the tree's bounds must prune without losing any
    rng = np.random.default_rng(8)
    part = MeshObstacle("tube", tube())
    floor = MeshObstacle("plate", plate(half=0.6))
    phi = np.sort(rng.uniform(0, 2 * np.pi, 50))  # sorted: the oracle's blocks then share triangles
    radial = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=1)
    tcp = 0.152 * radial + np.array([0, 0, 0.002]) + rng.normal(size=(50, 3)) * 0.003
    axis = radial * np.sqrt(0.5) + np.array([0, 0, np.sqrt(0.5)]) + rng.normal(size=(50, 3)) * 0.2
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    a = tcp + 0.015 * axis
    b = tcp + 0.06 * axis
    world = Obstacles([floor, part], cutoff=0.05)
    got = world.capsule_clearance(a, b, 0.008)
    truth, each = oracle_world(a, b, np.full(50, 0.008), [floor, part], within=0.06)
    near = truth < 0.05 - TOL
    assert near.sum() > 40
    assert_exact(got.distance[near], truth[near], "torch near the tube")
    assert np.all(each[near, got.obstacle[near]] - truth[near] <= TOL + 1e-9)


def test_leading_shape_and_radius_broadcast():
    rng = np.random.default_rng(9)
    soup = [MeshObstacle("s", triangle_soup(rng, 40))]
    a = rng.normal(size=(7, 4, 3)) * 0.4
    b = a + rng.normal(size=(7, 4, 3)) * 0.1
    radius = np.array([0.01, 0.02, 0.03, 0.0])
    world = Obstacles(soup, cutoff=10.0)
    got = world.capsule_clearance(a, b, radius)
    assert got.distance.shape == (7, 4) and got.obstacle.shape == (7, 4) and got.axis_point.shape == (7, 4, 3)
    flat = world.capsule_clearance(a.reshape(-1, 3), b.reshape(-1, 3), np.tile(radius, 7))
    np.testing.assert_array_equal(got.distance.reshape(-1), flat.distance)


def test_capsule_values_and_a_world_without_obstacles():
    world = Obstacles([MeshObstacle("plate", plate())])
    caps = [Capsule("torch", [0, 0, 0.05], [0, 0, 0.3], 0.02), Capsule("forearm", [0, 0, 0.8], [0.5, 0, 0.8], 0.06)]
    got = world.clearance_of(caps)
    assert got.distance[0] == pytest.approx(0.03, abs=1e-12)
    assert got.distance[1] >= 0.05 and got.obstacle[1] == -1 and got.obstacle_name(1) is None
    empty = Obstacles([])
    nothing = empty.capsule_clearance(np.zeros((3, 3)), np.ones((3, 3)), 0.01)
    assert np.all(nothing.distance >= empty.cutoff) and np.all(nothing.obstacle == -1)
    none = world.capsule_clearance(np.zeros((0, 3)), np.zeros((0, 3)), 0.01)
    assert none.distance.shape == (0,) and none.stats.queries == 0


def test_far_capsules_are_culled_without_exact_distances():
    world = Obstacles([MeshObstacle("tube", tube())], cutoff=0.05)
    a = np.array([[2.0, 0, 0], [0, 3.0, 0.1], [0.16, 0, 0.1]])
    b = a + [0, 0, 0.2]
    got = world.capsule_clearance(a, b, 0.01)
    assert got.stats.queries == 3 and got.stats.culled == 2 and got.stats.exact == 1
    assert got.stats.exact_pairs >= 1
    assert got.distance[0] >= 1.0, "a far capsule still gets a useful lower bound"


# ---------------------------------------------------------------- boxes and cylinders


@pytest.mark.parametrize("seed", [10, 11])
def test_boxes_and_cylinders_are_exact_inside_and_out(seed):
    rng = np.random.default_rng(seed)
    solids = [
        BoxObstacle("table", random_pose(rng), rng.uniform(0.05, 0.6, size=3)),
        BoxObstacle("fixture clamp1", random_pose(rng), rng.uniform(0.05, 0.3, size=3)),
        CylinderObstacle("pipe", random_pose(rng), rng.uniform(0.03, 0.2), rng.uniform(0.1, 0.8)),
        CylinderObstacle("column", random_pose(rng), rng.uniform(0.03, 0.2), rng.uniform(0.1, 0.8)),
    ]
    a, b, r = random_capsules(rng, 200, spread=0.4, length=0.3)
    got = Obstacles(solids, cutoff=10.0).capsule_clearance(a, b, r)
    truth, each = oracle_world(a, b, r, solids)
    inside = truth < -r
    assert inside.sum() > 10, "some axes should enter a solid"
    assert_exact(got.distance, truth, "solids")
    assert np.all(each[np.arange(len(a)), got.obstacle] - truth <= TOL + 1e-9)
    # the witness is on the solid's surface and the axis
    surface = [
        box_signed_distance(p[None], o.pose, o.size)[0] if isinstance(o, BoxObstacle) else cylinder_signed_distance(p[None], o.pose, o.radius, o.length)[0]
        for p, o in zip(got.obstacle_point, (solids[k] for k in got.obstacle))
    ]
    assert np.max(np.abs(surface)) < 1e-6
    assert np.all(point_segment_distance(got.axis_point, a, b) < 1e-9)


def test_a_capsule_lying_on_a_box_touches_and_one_inside_is_as_deep_as_its_deepest_point():
    table = BoxObstacle("table", np.eye(4), [1.0, 1.0, 0.1])  # top face at z = 0.05
    world = Obstacles([table], cutoff=1.0)
    got = world.capsule_clearance([[0, 0, 0.07], [-0.2, 0, 0.0]], [[0.3, 0, 0.07], [0.2, 0, 0.0]], 0.02)
    assert got.distance[0] == pytest.approx(0.0, abs=1e-9)
    assert got.distance[1] == pytest.approx(-0.05 - 0.02, abs=1e-9)


# ---------------------------------------------------------------- against coal


def coal_capsule(a, b, r):
    """A coal capsule (along its z) and the transform that puts it on a-b."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    axis = b - a
    length = np.linalg.norm(axis)
    z = axis / length
    x = np.cross(z, [1.0, 0, 0] if abs(z[0]) < 0.9 else [0, 1.0, 0])
    x /= np.linalg.norm(x)
    rotation = np.column_stack([x, np.cross(z, x), z])
    return coal.Capsule(r, length), coal.Transform3s(rotation, (a + b) / 2)


def coal_distance(shape1, pose1, shape2, pose2):
    request = coal.DistanceRequest()
    request.gjk_tolerance = 1e-10  # the default stops GJK at about 1e-6 m on curved shapes
    request.epa_tolerance = 1e-10
    return coal.distance(shape1, pose1, shape2, pose2, request, coal.DistanceResult())


def coal_obstacle(o):
    if isinstance(o, BoxObstacle):
        return coal.Box(*o.size), coal.Transform3s(o.pose[:3, :3], o.pose[:3, 3])
    if isinstance(o, CylinderObstacle):
        return coal.Cylinder(o.radius, o.length), coal.Transform3s(o.pose[:3, :3], o.pose[:3, 3])
    mesh = coal.BVHModelOBBRSS()
    mesh.beginModel(len(o.triangles), 3 * len(o.triangles))
    for t in o.triangles:
        mesh.addTriangle(t[0], t[1], t[2])
    mesh.endModel()
    return mesh, coal.Transform3s()


def test_agrees_with_coal_where_the_axis_stays_outside():
    rng = np.random.default_rng(12)
    obstacles = [
        BoxObstacle("table", random_pose(rng, 0.1), [0.6, 0.4, 0.05]),
        CylinderObstacle("pipe", random_pose(rng, 0.1), 0.08, 0.5),
        MeshObstacle("part", tube(20, 10)),
    ]
    checked = 0
    penetrating = 0
    for o_index, o in enumerate(obstacles):
        solid = Obstacles([o], cutoff=10.0)
        shape, pose = coal_obstacle(o)
        for _ in range(40):
            a = rng.normal(size=3) * 0.35
            b = a + rng.normal(size=3) * 0.2
            r = rng.uniform(0.005, 0.05)
            ours = solid.capsule_clearance(a[None], b[None], r)
            axis_clear = ours.distance[0] + r
            if axis_clear <= 1e-3:
                continue  # the axis enters the obstacle: coal's depth is a different measure there
            cap, cap_pose = coal_capsule(a, b, r)
            theirs = coal_distance(cap, cap_pose, shape, pose)
            assert ours.distance[0] == pytest.approx(theirs, abs=1e-6), (o.name, a, b, r)
            checked += 1
            penetrating += ours.distance[0] < 0
    assert checked > 60 and penetrating > 3


def test_an_axis_inside_a_box_is_at_least_as_deep_by_coal():
    # coal reports the depth to push the whole capsule out; ours is the deepest axis point's depth
    # plus the radius: both negative, ours never deeper than coal's
    rng = np.random.default_rng(13)
    box = BoxObstacle("table", np.eye(4), [0.6, 0.4, 0.2])
    world = Obstacles([box], cutoff=1.0)
    shape, pose = coal_obstacle(box)
    for _ in range(20):
        a = rng.uniform(-0.25, 0.25, size=3) * [1, 0.6, 0.4]
        b = a + rng.normal(size=3) * 0.1
        r = 0.01
        ours = world.capsule_clearance(a[None], b[None], r).distance[0]
        cap, cap_pose = coal_capsule(a, b, r)
        theirs = coal_distance(cap, cap_pose, shape, pose)
        assert ours < 0 and theirs < 0
        assert theirs <= ours + 1e-6


# ---------------------------------------------------------------- capsule pairs


def oracle_segments(a1, b1, a2, b2):
    return minimise_along(lambda t: point_segment_distance(a1 + np.asarray(t)[..., None] * (b1 - a1), a2, b2))


def test_capsule_pairs_are_exact_for_random_parallel_crossing_and_point_pairs():
    rng = np.random.default_rng(14)
    n = 400
    a1, b1, r1 = random_capsules(rng, n)
    a2, b2, r2 = random_capsules(rng, n)
    # parallel pairs, collinear overlapping pairs, crossing axes
    b2[10:30] = a2[10:30] + (b1[10:30] - a1[10:30]) * rng.uniform(-2, 2, size=(20, 1))
    a2[30:40] = a1[30:40] + 0.3 * (b1[30:40] - a1[30:40])
    b2[30:40] = a1[30:40] + 1.4 * (b1[30:40] - a1[30:40])
    mid = 0.5 * (a1[40:60] + b1[40:60])
    a2[40:60] = mid - rng.normal(size=(20, 3)) * 0.1
    b2[40:60] = 2 * mid - a2[40:60]
    got = capsule_pairs_clearance(a1, b1, r1, a2, b2, r2)
    truth = oracle_segments(a1, b1, a2, b2) - r1 - r2
    err = got.distance - truth
    assert np.all(err >= -1e-9) and np.all(err <= 1e-9), np.abs(err).max()
    np.testing.assert_allclose(got.distance[40:60], -(r1 + r2)[40:60], atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(got.point1 - got.point2, axis=1) - r1 - r2, got.distance, atol=1e-12)
    assert np.all(point_segment_distance(got.point1, a1, b1) < 1e-9)
    assert np.all(point_segment_distance(got.point2, a2, b2) < 1e-9)


def test_capsule_pairs_agree_with_coal_and_broadcast():
    rng = np.random.default_rng(15)
    for _ in range(30):
        a1, a2 = rng.normal(size=(2, 3)) * 0.2
        b1, b2 = a1 + rng.normal(size=3) * 0.2, a2 + rng.normal(size=3) * 0.2
        r1, r2 = rng.uniform(0.01, 0.05, size=2)
        ours = capsule_pairs_clearance(a1, b1, r1, a2, b2, r2).distance
        if ours + r1 + r2 < 1e-3:
            continue
        c1, p1 = coal_capsule(a1, b1, r1)
        c2, p2 = coal_capsule(a2, b2, r2)
        assert float(ours) == pytest.approx(coal_distance(c1, p1, c2, p2), abs=1e-6)
    # torch vs each of three links at five samples: (5, 1, 3) against (1, 3, 3)
    torch_a = rng.normal(size=(5, 1, 3))
    links_a = rng.normal(size=(1, 3, 3))
    got = capsule_pairs_clearance(torch_a, torch_a + 0.1, 0.02, links_a, links_a + 0.2, np.array([0.03, 0.04, 0.05]))
    assert got.distance.shape == (5, 3) and got.point2.shape == (5, 3, 3)


# ---------------------------------------------------------------- sub-sampling rule


def test_a_pose_within_max_step_keeps_the_threshold():
    rng = np.random.default_rng(16)
    soup = [MeshObstacle("part", triangle_soup(rng, 100))]
    world = Obstacles(soup, cutoff=0.1)
    a, b, r = random_capsules(rng, 300, spread=0.6, length=0.2)
    threshold = 0.01
    start = world.capsule_clearance(a, b, r).distance
    step = max_step_for(start, threshold)
    # move each end by at most `step` in a random direction, and the capsule by a random rotation
    da = rng.normal(size=a.shape)
    db = rng.normal(size=b.shape)
    da *= (step * rng.uniform(0, 1, len(a)) / np.linalg.norm(da, axis=1))[:, None]
    db *= (step * rng.uniform(0, 1, len(a)) / np.linalg.norm(db, axis=1))[:, None]
    assert np.all(capsule_travel(a, b, a + da, b + db) <= step + 1e-12)
    moved, _ = oracle_world(a + da, b + db, r, soup)
    clear = start >= threshold
    assert clear.sum() > 200 and (start < 0.1).sum() > 20
    assert np.all(moved[clear] >= threshold - 1e-9)
    assert np.all(step[~clear] == 0.0)


def test_swept_bound_holds_along_straight_motions():
    rng = np.random.default_rng(17)
    soup = [MeshObstacle("part", triangle_soup(rng, 60))]
    world = Obstacles(soup, cutoff=10.0)
    a0, b0, r = random_capsules(rng, 40)
    a1 = a0 + rng.normal(size=a0.shape) * 0.05
    b1 = b0 + rng.normal(size=b0.shape) * 0.05
    c0 = world.capsule_clearance(a0, b0, r).distance
    c1 = world.capsule_clearance(a1, b1, r).distance
    bound = swept_clearance_bound(c0, c1, capsule_travel(a0, b0, a1, b1))
    for s in np.linspace(0, 1, 41):
        along = world.capsule_clearance(a0 + s * (a1 - a0), b0 + s * (b1 - b0), r).distance
        assert np.all(along >= bound - 1e-9)


# ---------------------------------------------------------------- shapes


def test_shapes_refuse_bad_numbers_and_say_which():
    with pytest.raises(ValueError, match="fixture clamp1: size"):
        BoxObstacle("fixture clamp1", np.eye(4), [0.1, 0.0, 0.1])
    with pytest.raises(ValueError, match="column: pose's rotation"):
        CylinderObstacle("column", np.diag([1.0, 1.0, -1.0, 1.0]), 0.1, 0.5)
    with pytest.raises(ValueError, match="layer WEB: triangles have shape"):
        MeshObstacle("layer WEB", np.zeros((4, 3)))
    with pytest.raises(ValueError, match="torch: radius"):
        Capsule("torch", [0, 0, 0], [0, 0, 1], -0.01)
    with pytest.raises(ValueError, match="cutoff"):
        Obstacles([], cutoff=0.0)
    mesh = MeshObstacle("web", np.zeros((1, 3, 3)))
    with pytest.raises(ValueError):
        mesh.triangles[0, 0, 0] = 1.0  # values: the arrays are read-only


def test_capsule_placed_by_a_pose():
    pose = np.eye(4)
    pose[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    pose[:3, 3] = [1, 2, 3]
    moved = Capsule("link 3", [1, 0, 0], [1, 0, 0.5], 0.05).placed(pose)
    np.testing.assert_allclose(moved.a, [1, 3, 3])
    np.testing.assert_allclose(moved.b, [1, 3, 3.5])
    assert moved.radius == 0.05 and moved.name == "link 3"


# ---------------------------------------------------------------- sequences


def test_sequence_clearance_is_exact_below_the_threshold_and_a_bound_above():
    # a torch sweeping over a plate and a tube, 1 mm a sample, three capsules
    part = [MeshObstacle("plate", plate(half=0.6)), MeshObstacle("tube", tube(24, 8))]
    world = Obstacles(part, cutoff=0.05)
    n = 200
    s = np.linspace(0, 0.4, n)[:, None]
    tip = np.column_stack([-0.2 + s[:, 0], np.full(n, 0.17), 0.004 + 0.02 * np.sin(s[:, 0] * 40) ** 2])
    axis = np.array([0.0, 0.5, 0.8]) / np.linalg.norm([0.0, 0.5, 0.8])
    a = np.stack([tip, tip + 0.06 * axis, np.array([-0.2, 0.0, 0.6]) + s * [1, 0, 0]], axis=1)
    b = np.stack([tip + 0.06 * axis, tip + 0.2 * axis, np.array([0.0, 0.0, 0.9]) + s * [1, 0, 0]], axis=1)
    radius = np.array([0.008, 0.02, 0.05])
    threshold = 0.004
    seq = world.sequence_clearance(a, b, radius, threshold)
    full = world.capsule_clearance(a, b, radius)
    # the oracle for the torch capsules; the arm capsule is far from everything (checked below)
    torch, _ = oracle_world(a[:, :2].reshape(-1, 3), b[:, :2].reshape(-1, 3), np.tile(radius[:2], n), part, within=0.06)
    truth = np.column_stack([torch.reshape(n, 2), np.full(n, np.inf)])
    assert np.all(full.distance[:, 2] >= world.cutoff)
    below = truth < threshold
    assert below.sum() > 20 and (~below).sum() > 300
    assert_exact(seq.distance[below], truth[below], "below the threshold")
    np.testing.assert_array_equal(seq.distance[seq.exact], full.distance[seq.exact])
    skipped = ~seq.exact
    assert np.all(seq.distance[skipped] >= threshold)
    assert np.all(seq.distance[skipped] <= truth[skipped] + 1e-9), "a skipped sample's value is a lower bound"
    assert seq.stats.queries < 0.6 * full.stats.queries, "the point is to check fewer samples"


def test_blocks_do_not_change_the_answer(monkeypatch):
    import compiler.collision.world as world_module

    rng = np.random.default_rng(18)
    world = Obstacles([MeshObstacle("s", triangle_soup(rng, 50)), BoxObstacle("b", random_pose(rng), [0.2, 0.3, 0.1])])
    a, b, r = random_capsules(rng, 100)
    whole = world.capsule_clearance(a, b, r)
    monkeypatch.setattr(world_module, "_BLOCK", 7)
    pieces = world.capsule_clearance(a, b, r)
    # not bit for bit: numpy may sum a block's dot products in another order than the whole array's
    # (SIMD lanes and remainders depend on the array length), which moves a distance (under 1 m here)
    # by a few units in its last place, below 1e-15 m (2.8e-17 m seen with numpy 2.4); the bound,
    # 1e-12 m, is a thousand times that and a billionth of a millimetre
    np.testing.assert_allclose(whole.distance, pieces.distance, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(whole.obstacle, pieces.obstacle)
    assert whole.stats.queries == pieces.stats.queries == 100
    assert whole.stats.culled + whole.stats.exact == 100


def test_bad_queries_are_refused_not_answered_as_clear():
    world = Obstacles([MeshObstacle("plate", plate())])
    with pytest.raises(ValueError, match="not finite"):
        world.capsule_clearance([[0, 0, np.nan]], [[0, 0, 1]], 0.01)
    with pytest.raises(ValueError, match="radius"):
        world.capsule_clearance([[0, 0, 0.5]], [[0, 0, 1]], -0.01)
    with pytest.raises(ValueError, match="above the cutoff"):
        world.sequence_clearance(np.zeros((2, 1, 3)), np.ones((2, 1, 3)), 0.01, threshold=0.1)
    with pytest.raises(ValueError, match=r"\(N, K, 3\)"):
        world.sequence_clearance(np.zeros((2, 3)), np.ones((2, 3)), 0.01, threshold=0.01)


def test_an_axis_along_a_cylinders_axis_is_as_deep_as_its_radius_and_the_witness_is_on_the_mantle():
    pipe = CylinderObstacle("pipe", np.eye(4), 0.1, 1.0)
    got = Obstacles([pipe], cutoff=1.0).capsule_clearance([[0, 0, -0.2]], [[0, 0, 0.2]], 0.01)
    assert got.distance[0] == pytest.approx(-0.11, abs=1e-9)
    assert np.hypot(*got.obstacle_point[0, :2]) == pytest.approx(0.1, abs=1e-12)


def test_obstacles_placed_by_the_work_object_keep_their_clearance():
    rng = np.random.default_rng(19)
    wobj = random_pose(rng)
    local = [
        MeshObstacle("layer WEB", triangle_soup(rng, 30)),
        BoxObstacle("table", random_pose(rng), [0.4, 0.3, 0.05]),
        CylinderObstacle("pipe", random_pose(rng), 0.05, 0.3),
    ]
    a, b, r = random_capsules(rng, 40)
    here = Obstacles(local, cutoff=10.0).capsule_clearance(a, b, r)
    moved = [o.placed(wobj) for o in local]
    there = Obstacles(moved, cutoff=10.0).capsule_clearance(a @ wobj[:3, :3].T + wobj[:3, 3], b @ wobj[:3, :3].T + wobj[:3, 3], r)
    np.testing.assert_allclose(there.distance, here.distance, atol=2 * TOL)
    np.testing.assert_allclose(moved[0].triangles[3, 1], wobj[:3, :3] @ local[0].triangles[3, 1] + wobj[:3, 3])
    assert [o.name for o in moved] == ["layer WEB", "table", "pipe"]
