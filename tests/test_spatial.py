"""The shared rotation maths against independent oracles: pinocchio, hand values, round trips, the sign rule."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from cad2robot.core import spatial

RNG = np.random.default_rng(2026)
X, Y, Z = np.eye(3)


def random_rotations(n: int) -> np.ndarray:
    return np.array([pin.Quaternion(*q / np.linalg.norm(q)).toRotationMatrix() for q in RNG.normal(size=(n, 4))])


def signed_permutations() -> np.ndarray:
    """The 24 proper rotations that map axes onto axes: every half and quarter turn, the hard cases."""
    out = []
    for perm in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
        for signs in np.array(np.meshgrid([1, -1], [1, -1], [1, -1])).T.reshape(-1, 3):
            m = np.zeros((3, 3))
            m[np.arange(3), perm] = signs
            if np.linalg.det(m) > 0:
                out.append(m)
    return np.array(out)


ROTATIONS = np.concatenate([random_rotations(300), signed_permutations()])


# --------------------------------------------------------------------------- axis rotations


@pytest.mark.parametrize("fn, axis", [(spatial.rot_x, X), (spatial.rot_y, Y), (spatial.rot_z, Z)])
def test_axis_rotations_are_pinocchio_angle_axis_batched(fn, axis):
    angles = RNG.uniform(-7, 7, size=(4, 5))
    got = fn(angles)
    assert got.shape == (4, 5, 3, 3)
    for a, r in zip(angles.ravel(), got.reshape(-1, 3, 3)):
        np.testing.assert_allclose(r, pin.AngleAxis(a, axis).toRotationMatrix(), atol=1e-15)
    assert fn(0.3).shape == (3, 3)


def test_axis_rotations_by_hand():
    # a quarter turn, right-handed: x -> y about z, y -> z about x, z -> x about y
    q = math.pi / 2
    np.testing.assert_allclose(spatial.rot_z(q) @ X, Y, atol=1e-16)
    np.testing.assert_allclose(spatial.rot_x(q) @ Y, Z, atol=1e-16)
    np.testing.assert_allclose(spatial.rot_y(q) @ Z, X, atol=1e-16)


# --------------------------------------------------------------------------- quaternions


def test_quaternion_is_pinocchios_up_to_sign():
    for r, q in zip(ROTATIONS, spatial.quaternion_wxyz(ROTATIONS)):
        ref = pin.Quaternion(r).coeffs()  # Eigen order [x, y, z, w]
        ref = np.array([ref[3], ref[0], ref[1], ref[2]])
        assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) < 1e-12
        assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)


def test_quaternion_sign_rule_w_first_then_first_non_zero():
    q = spatial.quaternion_wxyz(ROTATIONS)
    assert (q[:, 0] >= 0).all()
    half_turns = q[np.abs(q[:, 0]) < 1e-15]
    assert len(half_turns) >= 9  # the signed permutations include 9 half turns
    for row in half_turns:
        assert row[np.flatnonzero(np.abs(row) > 1e-15)[0]] > 0
    # hand values: a half turn about x, about y, about z and about (0, -1, 1)/sqrt 2
    h = math.sqrt(0.5)
    np.testing.assert_allclose(spatial.quaternion_wxyz(np.diag([1.0, -1, -1])), [0, 1, 0, 0], atol=1e-16)
    np.testing.assert_allclose(spatial.quaternion_wxyz(np.diag([-1.0, 1, -1])), [0, 0, 1, 0], atol=1e-16)
    np.testing.assert_allclose(spatial.quaternion_wxyz(np.diag([-1.0, -1, 1])), [0, 0, 0, 1], atol=1e-16)
    about_diagonal = np.array([[-1.0, 0, 0], [0, 0, -1], [0, -1, 0]])  # 2 u u^T - I, exact: w is 0, not 6e-17
    np.testing.assert_allclose(spatial.quaternion_wxyz(about_diagonal), [0, 0, h, -h], atol=1e-15)


def test_abb_tool0_at_zeros_by_hand():
    # docs/sources.md section 2: tool0 of the IRB 1400 at all zeros, 90 deg about y: [0.7071068, 0, 0.7071068, 0]
    q = spatial.quaternion_wxyz(spatial.rot_y(math.pi / 2))
    np.testing.assert_allclose(q, [math.sqrt(0.5), 0, math.sqrt(0.5), 0], atol=1e-16)
    assert ",".join(f"{v:.7f}" for v in q) == "0.7071068,0.0000000,0.7071068,0.0000000"


def test_quaternion_round_trips_both_orders():
    back = spatial.rotation_from_quaternion_wxyz(spatial.quaternion_wxyz(ROTATIONS))
    np.testing.assert_allclose(back, ROTATIONS, atol=1e-15)
    xyzw = spatial.quaternion_xyzw(ROTATIONS)
    np.testing.assert_array_equal(xyzw, np.roll(spatial.quaternion_wxyz(ROTATIONS), -1, axis=-1))
    np.testing.assert_allclose(spatial.rotation_from_quaternion_xyzw(xyzw), ROTATIONS, atol=1e-15)


def test_quaternion_to_matrix_is_pinocchios_and_normalises():
    raw = RNG.normal(size=(200, 4)) * 3.0  # not unit: the matrix is that of the unit quaternion
    got = spatial.rotation_from_quaternion_wxyz(raw)
    for w, r in zip(raw, got):
        u = w / np.linalg.norm(w)
        np.testing.assert_allclose(r, pin.Quaternion(*u).toRotationMatrix(), atol=1e-15)
    # hand value: [cos 45, 0, 0, sin 45] turns x onto y
    np.testing.assert_allclose(spatial.rotation_from_quaternion_wxyz([math.sqrt(0.5), 0, 0, math.sqrt(0.5)]) @ X, Y,
                               atol=1e-15)


def test_a_batch_gives_the_bits_of_each_rotation_alone():
    # emitted programs quote one pose at a time: batching must not move a last digit
    batch = spatial.quaternion_wxyz(ROTATIONS)
    for r, q in zip(ROTATIONS, batch):
        np.testing.assert_array_equal(spatial.quaternion_wxyz(r), q)
    raw = RNG.normal(size=(100, 4))
    for w, r in zip(raw, spatial.rotation_from_quaternion_wxyz(raw)):
        np.testing.assert_array_equal(spatial.rotation_from_quaternion_wxyz(w), r)


# --------------------------------------------------------------------------- Euler angles


def test_euler_zyx_is_pinocchio_rpy_read_backwards():
    # pinocchio's rpy: R = Rz(yaw) Ry(pitch) Rx(roll), so (a, b, c) = (yaw, pitch, roll)
    for r in ROTATIONS[:300]:
        a, b, c = spatial.euler_zyx(r)
        roll, pitch, yaw = pin.rpy.matrixToRpy(r)
        np.testing.assert_allclose([a, b, c], [yaw, pitch, roll], atol=1e-12)
        np.testing.assert_allclose(spatial.rotation_from_euler_zyx((a, b, c)), pin.rpy.rpyToMatrix(c, b, a),
                                   atol=1e-15)


def test_euler_zyx_round_trip_and_ranges():
    for r in ROTATIONS:
        a, b, c = spatial.euler_zyx(r)
        assert -math.pi / 2 <= b <= math.pi / 2 and abs(a) <= math.pi and abs(c) <= math.pi
        np.testing.assert_allclose(spatial.rotation_from_euler_zyx((a, b, c)), r, atol=1e-12)


def test_euler_zyx_at_gimbal_lock_puts_the_turn_on_z():
    for a, c in ((0.4, 0.3), (-2.0, 1.0)):
        r = spatial.rotation_from_euler_zyx((a, math.pi / 2, c))
        a2, b2, c2 = spatial.euler_zyx(r)
        assert b2 == pytest.approx(math.pi / 2) and c2 == 0.0
        np.testing.assert_allclose(spatial.rotation_from_euler_zyx((a2, b2, c2)), r, atol=1e-12)


def test_euler_zyx_by_hand():
    # the cell file's euler_zyx_deg [90, 90, 0]: z about z first, then about the new y; [90, 90, 90] fixes y
    r = spatial.rotation_from_euler_zyx(np.radians([90.0, 90.0, 0.0]))
    np.testing.assert_allclose(r @ Z, Y, atol=1e-15)
    np.testing.assert_allclose(r @ X, -Z, atol=1e-15)
    np.testing.assert_allclose(spatial.rotation_from_euler_zyx(np.radians([90.0, 90.0, 90.0])) @ Y, Y, atol=1e-15)


# --------------------------------------------------------------------------- axis-angle and slerp


def test_axis_angle_is_pinocchio_log3():
    for r in ROTATIONS:
        axis, angle = spatial.axis_angle(r)
        log = pin.log3(r)
        assert angle == pytest.approx(np.linalg.norm(log), abs=1e-9)
        if 1e-6 < angle < math.pi - 1e-6:
            np.testing.assert_allclose(axis * angle, log, atol=1e-9)
        else:  # half a turn: +-axis are the same rotation
            np.testing.assert_allclose(spatial.rotation_about(axis, angle), r, atol=1e-9)
    axis, angle = spatial.axis_angle(np.eye(3))
    assert angle == 0.0 and np.linalg.norm(axis) == 1.0


def test_rotation_about_is_pinocchio_angle_axis():
    for axis, angle in zip(RNG.normal(size=(100, 3)), RNG.uniform(-4, 4, size=100)):
        u = axis / np.linalg.norm(axis)
        np.testing.assert_allclose(spatial.rotation_about(u, angle), pin.AngleAxis(angle, u).toRotationMatrix(),
                                   atol=1e-15)


def test_frame_between_and_rotation_angle_against_pinocchio_exp_log():
    for Ra, Rb in zip(ROTATIONS[:200], ROTATIONS[1:201]):
        log = pin.log3(Ra.T @ Rb)
        assert spatial.rotation_angle(Ra, Rb) == pytest.approx(np.linalg.norm(log), abs=1e-9)
        if np.linalg.norm(log) > math.pi - 1e-6:
            continue  # half a turn has two shortest ways
        for f in (0.0, 0.3, 1.0):
            np.testing.assert_allclose(spatial.frame_between(Ra, Rb, f), Ra @ pin.exp3(f * log), atol=1e-12)


def test_slerp_frames_are_evenly_spaced_about_one_axis():
    Ra, Rb = ROTATIONS[0], ROTATIONS[1]
    frames = spatial.slerp_frames(Ra, Rb, math.radians(2.0))
    total = spatial.rotation_angle(Ra, Rb)
    steps = [spatial.rotation_angle(a, b) for a, b in zip(frames[:-1], frames[1:])]
    assert len(frames) == math.ceil(total / math.radians(2.0)) + 1
    np.testing.assert_allclose(steps, total / (len(frames) - 1), atol=1e-12)
    np.testing.assert_allclose(frames[[0, -1]], [Ra, Rb], atol=1e-12)
