"""Configuration numbers of a joint vector worked out independently of compiler/confdata.py.

Written from the controller documents' definitions (RAPID confdata; NX100 manual "Manipulator
Types", REFERENCE.md section 7) on pinocchio's joint placements: the read-back tests compare the
emitted confdata / RCONF with these, and tests/test_config_table.py checks these against a
table of joint vectors whose numbers were worked out by hand.
"""

from __future__ import annotations

import math

import numpy as np

from compiler import pinmodel

# a value this close to a boundary (deg) counts as on it: IK rounding. 1e-9 rad, the convention of
# compiler/confdata.py (BOUNDARY_SNAP_RAD): a hair beyond it is in the next quadrant
_SNAP_DEG = math.degrees(1e-9)


def _deg(angle_rad: float) -> float:
    d = math.degrees(angle_rad)
    nearest = round(d)
    return float(nearest) if abs(d - nearest) < _SNAP_DEG else d


def quadrant(angle_rad: float) -> int:
    """[n * 90, (n + 1) * 90) deg -> n (so -90..0 deg is -1)."""
    return math.floor(_deg(angle_rad) / 90.0)


def _arm(robot, q):
    """(r, cross) in the arm plane: r = wrist centre ahead of axis 1 along the arm's forward
    direction; cross > 0 when the elbow-to-wrist-centre line turns from the lower arm towards the
    back (the wrist centre behind the lower arm's line, seen with the arm facing forward)."""
    model, frame = _models(robot)
    oMi = pinmodel.link_placements(model, frame, np.asarray(q, float)[None])[0]
    shoulder, elbow, wc = oMi[2, :3, 3], oMi[3, :3, 3], oMi[5, :3, 3]
    forward = oMi[1, :3, 0]  # axis 1's frame turns with the arm: its x is the arm's forward direction
    u, v = elbow - shoulder, wc - elbow
    r = float(wc @ forward)
    cross = float((u @ forward) * v[2] - u[2] * (v @ forward))
    return r, cross


_CACHE: dict = {}


def _models(robot):
    if robot.name not in _CACHE:
        _CACHE[robot.name] = pinmodel.build_model(robot)
    return _CACHE[robot.name]


def confdata(robot, q) -> tuple[int, int, int, int]:
    """ABB (cf1, cf4, cf6, cfx): quadrants of axes 1, 4, 6; cfx = 4 * (wrist centre behind axis 1)
    + 2 * (wrist centre behind the lower arm) + (axis 5 negative)."""
    r, cross = _arm(robot, q)
    a5 = _deg(math.remainder(q[4], 2 * math.pi))
    cfx = 4 * (r < 0) + 2 * (cross > 0) + (a5 < 0)
    return quadrant(q[0]), quadrant(q[3]), quadrant(q[5]), int(cfx)


def rconf(robot, q) -> tuple[int, ...]:
    """Yaskawa ///RCONF l,m,n,o,p,q,0,0: l 0 flip (R in (-90, 90] or beyond +-270), 1 no flip;
    m 1 elbow below the shoulder-to-wrist line seen from the side the arm faces; n 1 rear (wrist
    centre behind the S axis); o, p, q 1 where |R|, |T|, |S| >= 180 deg."""
    r_deg = _deg(q[3])
    flip = (-90 < r_deg <= 90) or r_deg > 270 or r_deg <= -270
    r, cross = _arm(robot, q)
    rear = r < 0
    below = (cross > 0) != rear  # seen from the rear, the side of the line is mirrored
    half = [int(abs(_deg(q[k])) >= 180) for k in (3, 5, 0)]
    return (0 if flip else 1, int(below), int(rear), *half, 0, 0)
