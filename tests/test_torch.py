"""Torch frames, the face-based work angle, sampling limits (hand-computed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compiler.path.torch import reference_directions, sample_piece, slerp_frames, torch_frames
from cad2robot.core.curves import Arc, Ellipse, Line


def test_frame_on_a_line_with_the_default_reference():
    R, sine = torch_frames(np.array([[1.0, 0.0, 0.0]]), [0.0, 0.0, -1.0], 0.0, 0.0)
    assert np.allclose(R[0], [[1, 0, 0], [0, -1, 0], [0, 0, -1]])
    assert np.isclose(np.linalg.det(R[0]), 1.0) and sine[0] == pytest.approx(1.0)


def test_travel_angle_push_and_work_angle():
    t = np.array([[1.0, 0.0, 0.0]])
    R, _ = torch_frames(t, [0.0, 0.0, -1.0], 0.0, math.radians(20.0))
    assert np.allclose(R[0][:, 2], [math.sin(math.radians(20)), 0.0, -math.cos(math.radians(20))])  # push: points ahead
    R, _ = torch_frames(t, [0.0, 0.0, -1.0], math.radians(30.0), 0.0)
    # right-handed turn about the travel direction x: z = -e_z turns towards +y
    assert np.allclose(R[0][:, 2], [0.0, math.sin(math.radians(30)), -math.cos(math.radians(30))])
    assert np.allclose(R[0][:, 0], [1.0, 0.0, 0.0])


def test_seam_along_the_reference_has_no_frame():
    _, sine = torch_frames(np.array([[0.0, 0.0, 1.0]]), [0.0, 0.0, -1.0], 0.0, 0.0)
    assert sine[0] < 1e-9


def test_fillet_reference_is_the_bisector_into_the_corner():
    floor = [[[0, -1, 0], [1, -1, 0], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 0]]]
    wall = [[[0, 0, 0], [1, 0, 0], [1, 0, 1]], [[0, 0, 0], [1, 0, 1], [0, 0, 1]]]
    p = np.array([[0.2, 0.0, 0.0], [0.7, 0.0, 0.0]])
    t = np.tile([1.0, 0.0, 0.0], (2, 1))
    ref, from_faces = reference_directions(p, t, np.array(floor + wall, float), 1e-4)
    assert from_faces.all()
    assert np.allclose(ref, np.array([0.0, 1.0, -1.0]) / math.sqrt(2))
    # the mirrored corner (floor on the other side, wall facing it) points the other way
    floor2 = [[[0, 1, 0], [1, 1, 0], [1, 0, 0]], [[0, 1, 0], [1, 0, 0], [0, 0, 0]]]
    ref, _ = reference_directions(p, t, np.array(floor2 + wall, float), 1e-4)
    assert np.allclose(ref, np.array([0.0, -1.0, -1.0]) / math.sqrt(2))
    # a seam on a flat plate: the torch is normal to it
    ref, _ = reference_directions(np.array([[0.5, -0.5, 0.0]]), t[:1], np.array(floor, float), 1e-4)
    assert np.allclose(ref, [[0.0, 0.0, -1.0]])
    # faces far from the seam do not count
    ref, from_faces = reference_directions(p + [0, 0, 0.5], t, np.array(floor, float), 1e-4)
    assert not from_faces.any() and np.allclose(ref, [0, 0, -1])


def test_thin_wall_on_a_plate_welds_the_side_facing_the_robot():
    plate = [[[-1, -1, 0], [1, -1, 0], [1, 1, 0]], [[-1, -1, 0], [1, 1, 0], [-1, 1, 0]]]
    wall = [[[-1, 0, 0], [1, 0, 0], [1, 0, 1]]]
    p, t = np.array([[0.0, 0.0, 0.0]]), np.array([[1.0, 0.0, 0.0]])
    ref, _ = reference_directions(p, t, np.array(plate + wall, float), 1e-4, side_hint=[0.0, -1.0, 0.0])
    assert np.allclose(ref[0], np.array([0.0, 1.0, -1.0]) / math.sqrt(2))
    ref, _ = reference_directions(p, t, np.array(plate + wall, float), 1e-4, side_hint=[0.0, 1.0, 0.0])
    assert np.allclose(ref[0], np.array([0.0, -1.0, -1.0]) / math.sqrt(2))


def test_samples_at_most_1_mm_and_1_degree_apart():
    arc = Arc([0, 0, 0], [0, 0, 1], 0.01, [0.01, 0, 0], math.pi)  # 10 mm radius: 1 deg is 0.17 mm
    p, t, s = sample_piece(arc, 0.001, math.radians(1.0))
    turn = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", t[1:], t[:-1]), -1, 1)))
    assert turn.max() <= 1.0 + 1e-9 and np.diff(s).max() <= 0.001
    ell = Ellipse([0, 0, 0], [0.1, 0, 0], [0, 0.01, 0], 0.0, math.pi)
    p, t, s = sample_piece(ell, 0.001, math.radians(1.0))
    turn = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", t[1:], t[:-1]), -1, 1)))
    assert turn.max() <= 1.0 + 1e-6 and np.linalg.norm(np.diff(p, axis=0), axis=1).max() <= 0.001 + 1e-9
    p, t, s = sample_piece(Line([0, 0, 0], [0.0105, 0, 0]), 0.001, math.radians(1.0))
    assert len(p) == 12 and np.allclose(np.diff(s), 0.0105 / 11)


def test_slerp_frames_steps_and_ends():
    Ra = np.eye(3)
    Rb = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # 90 deg about z
    frames = slerp_frames(Ra, Rb, math.radians(1.0))
    assert len(frames) == 91 and np.allclose(frames[0], Ra) and np.allclose(frames[-1], Rb)
    assert np.allclose(frames[45][:, 0], [math.sqrt(0.5), math.sqrt(0.5), 0.0])


def faceted_pipe(radius, height, facets, centre=(0.0, 0.0)):
    """Triangles of a pipe standing on z = 0 (no caps), facet k spanning angles k and k + 1 of `facets`."""
    tris = []
    for k in range(facets):
        a0, a1 = 2 * math.pi * k / facets, 2 * math.pi * (k + 1) / facets
        p0 = [centre[0] + radius * math.cos(a0), centre[1] + radius * math.sin(a0)]
        p1 = [centre[0] + radius * math.cos(a1), centre[1] + radius * math.sin(a1)]
        tris += [[p0 + [0.0], p1 + [0.0], p1 + [height]], [p0 + [0.0], p1 + [height], p0 + [height]]]
    return tris


PLATE = [[[-0.2, -0.2, 0.0], [0.2, -0.2, 0.0], [0.2, 0.2, 0.0]], [[-0.2, -0.2, 0.0], [0.2, 0.2, 0.0], [-0.2, 0.2, 0.0]]]


@pytest.mark.parametrize("hint", [[1.0, 0.0, 0.0], [-1.0, 0.3, 0.0], [0.0, -1.0, 0.5]])
def test_a_fillet_around_a_pipe_is_welded_from_outside_all_the_way_round(hint):
    # a full circle on the plate around a 24-facet pipe (r = 40 mm, 100 mm high): the plate runs on
    # both sides of the seam, so the faces leave the side open; whatever the hint says, the torch is
    # outside (inside the pipe a ray finds the opposite wall) and keeps that side round the circle
    r, facets = 0.04, 24
    faces = np.array(PLATE + faceted_pipe(r, 0.1, facets), float)
    u = np.linspace(0.0, 2 * math.pi, 721)[:-1]
    p = np.stack([r * np.cos(u), r * np.sin(u), np.zeros_like(u)], axis=1)
    t = np.stack([-np.sin(u), np.cos(u), np.zeros_like(u)], axis=1)
    ref, from_faces = reference_directions(p, t, faces, 5e-4, side_hint=hint)
    assert from_faces.all()
    # hand value: into the fillet between the plate (normal +z) and the pipe's wall, whose facets'
    # normals made perpendicular to the seam's tangent are the round pipe's: radial at every sample,
    # so the torch points down and in, -(radial + z) / sqrt(2), with no jump at the facet edges
    expected = -np.stack([np.cos(u), np.sin(u), np.ones_like(u)], axis=1) / math.sqrt(2)
    assert np.allclose(ref, expected, atol=1e-9)
    radial = p / r
    assert (np.einsum("ij,ij->i", ref, radial) < -0.6).all()  # never from inside the pipe


def test_a_drawn_approach_inside_a_closed_wall_is_kept():
    # the same pipe, but the welder drew the approach inside it: a drawn side outranks the room test
    r = 0.04
    faces = np.array(PLATE + faceted_pipe(r, 0.1, 24), float)
    u = np.linspace(0.1, 1.0, 50)
    p = np.stack([r * np.cos(u), r * np.sin(u), np.zeros_like(u)], axis=1)
    t = np.stack([-np.sin(u), np.cos(u), np.zeros_like(u)], axis=1)
    inward = -p[0] / r
    ref, _ = reference_directions(p, t, faces, 5e-4, side_hint=inward, drawn_side=True)
    assert (np.einsum("ij,ij->i", ref, p / r) > 0.6).all()
    ref, _ = reference_directions(p, t, faces, 5e-4, side_hint=inward)  # only the robot's side: outside
    assert (np.einsum("ij,ij->i", ref, p / r) < -0.6).all()
