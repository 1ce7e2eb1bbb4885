"""Which faces lie next to each seam sample: found through a k-d tree, decided exactly.

`compiler.path.torch.adjacent_faces` measures only the (sample, face) pairs inside each face's bounding
sphere; the answer must be the all-pairs answer, and the distance it decides by must be the
independent closed form of tests/test_collision.py (projection inside the face, else the edges).
"""

from __future__ import annotations

import numpy as np
import pytest

from compiler.path.torch import _point_triangle_distance, adjacent_faces
from test_collision import point_triangles_distance


def all_pairs(points, tri):
    """The quadratic form the planner used before: every sample against every face, broadcast."""
    return _point_triangle_distance(points[:, None, :], tri[None, :, 0], tri[None, :, 1], tri[None, :, 2])


def soup(rng, count, size=0.05):
    centres = rng.uniform(-0.3, 0.3, (count, 1, 3))
    return centres + rng.normal(scale=size, size=(count, 3, 3))


@pytest.fixture(autouse=True)
def through_the_tree(monkeypatch):
    """Every test measures through the k-d tree (short seams are measured all pairs, by the same formula)."""
    import compiler.path.torch as torch

    monkeypatch.setattr(torch, "ALL_PAIRS_MAX", 0)


@pytest.mark.parametrize("seed", range(6))
def test_the_tree_finds_exactly_the_faces_all_pairs_finds(seed):
    rng = np.random.default_rng(seed)
    tri = soup(rng, 60)
    points = rng.uniform(-0.35, 0.35, (800, 3))
    tolerance = [1e-4, 0.01, 0.05, 0.2, 0.0, 0.03][seed]
    d = all_pairs(points, tri)
    np.testing.assert_array_equal(adjacent_faces(points, tri, tolerance), d <= tolerance)
    # and the closed form it decides by is the independent one (to rounding)
    np.testing.assert_allclose(d, point_triangles_distance(points[:, None, :], tri[None]), rtol=0, atol=1e-12)


def test_points_at_exactly_the_tolerance_are_next_to_the_face():
    # a horizontal triangle and points straight above its inside, its edge and its corner
    tri = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])
    tol = 0.25
    points = np.array([
        [0.2, 0.2, tol],  # above the inside, at exactly the tolerance: next to it
        [0.2, 0.2, np.nextafter(tol, 1.0)],  # a hair above: not
        [0.5, -tol, 0.0],  # beside edge ab in the plane, at exactly the tolerance
        [-0.6, -0.8, 0.0],  # 1.0 from corner a: beyond
        [1.0 + tol, 0.0, 0.0],  # beyond corner b by exactly the tolerance
    ])
    got = adjacent_faces(points, tri, tol)[:, 0]
    assert got.tolist() == [True, False, True, False, True]


def test_a_long_seam_over_many_faces_keeps_the_answer():
    # a 20 m seam sampled every mm over a strip of 2,000 faces: the all-pairs form would hold
    # 40 million pairs; the tree measures only those near each face
    x = np.arange(0.0, 20.0, 0.001)
    points = np.column_stack([x, np.zeros_like(x), np.full_like(x, 0.002)])
    edges = np.linspace(0.0, 20.0, 1001)
    tri = np.concatenate([
        np.stack([np.column_stack([edges[:-1], np.full(1000, -0.05), np.zeros(1000)]),
                  np.column_stack([edges[1:], np.full(1000, -0.05), np.zeros(1000)]),
                  np.column_stack([edges[1:], np.full(1000, 0.05), np.zeros(1000)])], axis=1),
        np.stack([np.column_stack([edges[:-1], np.full(1000, -0.05), np.zeros(1000)]),
                  np.column_stack([edges[1:], np.full(1000, 0.05), np.zeros(1000)]),
                  np.column_stack([edges[:-1], np.full(1000, 0.05), np.zeros(1000)])], axis=1),
    ])
    adjacent = adjacent_faces(points, tri, 0.003)
    # every sample is 2 mm above the strip: next to the faces under it and to no face 20 mm away
    assert adjacent.any(axis=1).all()
    rows = np.arange(len(x))
    under = np.clip((x // 0.02).astype(int), 0, 999)  # the strip's cell under each sample: faces k and 1000 + k
    assert (adjacent[rows, under] | adjacent[rows, under + 1000]).all()
    # nothing is next to a sample beyond the cells beside its own (20 mm on)
    cell_of_face = np.arange(2000) % 1000
    assert not (adjacent & (np.abs(cell_of_face[None, :] - under[:, None]) > 1)).any()
