"""Detected seams: which way each runs (docs/seams.md, "Direction") and where each stops short of a corner.

Oracles: the samples' boxes by their corners (samples/make_mesh_samples.py), and for the planned welds
pinocchio's forward kinematics of the planned trajectory (the TCP where the arc burns).
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
import trimesh

import cad2robot
from compiler.robot import pinmodel
from support import REPO

sys.path.insert(0, str(REPO / "samples"))
import make_mesh_samples as samples  # noqa: E402

LABEL = "WELD 0 180 22.5 8 0"
SAMPLES = REPO / "samples"


def detected(file, **options):
    return cad2robot.load(file, detect_seams=True, label=LABEL, **options)


def box_mesh(lo, hi, rotation=np.eye(3), offset=np.zeros(3)) -> trimesh.Trimesh:
    corners, triangles = samples.box(lo, hi)
    return trimesh.Trimesh(np.asarray(corners) @ rotation.T + offset, np.asarray(triangles), process=False)


def first_smaller(a, b) -> bool:
    """a before b by x, then y, then z (each rounded to 1e-6 mm, as the rule reads)."""
    return tuple(np.round(a, 6)) < tuple(np.round(b, 6))


def tjoint_ends(rotation=np.eye(3), offset=np.zeros(3)) -> list[tuple[np.ndarray, np.ndarray]]:
    """The two seams of the T-joint sample by hand, each as (the end it must start at, the other)."""
    (x0, y0, z0), (x1, y1, _) = samples.WEB
    out = []
    for y in (y0, y1):
        a, b = (np.array(p) @ rotation.T + offset for p in ([x0, y, z0], [x1, y, z0]))
        out.append((a, b) if first_smaller(a, b) else (b, a))
    return out


def rotation_about_z(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# the web turned so that its seams run towards -x, -y and both, as placed
PLACEMENTS = [(0.0, (0.0, 0.0, 0.0)), (180.0, (500.0, 400.0, 0.0)), (90.0, (300.0, 0.0, 0.0)),
              (225.0, (400.0, 400.0, 20.0)), (-30.0, (-100.0, 250.0, -40.0))]


@pytest.mark.parametrize("deg, offset", PLACEMENTS)
def test_an_open_seam_starts_at_its_smaller_end_by_x_then_y_then_z(tmp_path, deg, offset):
    rotation, offset = rotation_about_z(deg), np.asarray(offset)
    parts = [box_mesh(*samples.BASE, rotation, offset), box_mesh(*samples.WEB, rotation, offset)]
    file = tmp_path / "placed.stl"
    trimesh.util.concatenate(parts).export(file)
    found = [np.asarray(p.segments[0].points_m) * 1000.0 for p in detected(file).paths]
    expected = tjoint_ends(rotation, offset)
    assert len(found) == len(expected)
    for start, end in expected:
        # one found seam runs from `start` to `end`, in that order (not the other way round)
        assert any(np.abs(line[0] - start).max() < 0.01 and np.abs(line[-1] - end).max() < 0.01 for line in found), \
            (start, end, [(line[0], line[-1]) for line in found])


def test_the_split_sides_of_a_tube_foot_each_run_towards_larger_coordinates():
    program = detected(SAMPLES / "tube_frame.stl")
    for path in program.paths:
        points = np.asarray(path.segments[0].points_m) * 1000.0
        step = points[-1] - points[0]
        # each side of a foot runs along x or along y: towards +x or +y
        axis = int(np.argmax(np.abs(step)))
        assert step[axis] > 0.0 and np.abs(np.delete(step, axis)).max() < 1e-6, points


def test_a_closed_seam_starts_at_its_smallest_corner_and_turns_towards_the_smaller_neighbour():
    whole = cad2robot.load_cell("irb1400", seams={"corner_deg": 120.0})
    loops = detected(SAMPLES / "tube_frame.stl", cell=whole).paths
    assert len(loops) == 4
    for path, ((x0, y0, z), (x1, y1, _)) in zip(sorted(loops, key=lambda p: tuple(np.round(p.segments[0].points_m[0], 9))),
                                                 sorted(samples.TUBES, key=lambda t: (t[0][0], t[0][1]))):
        points = np.asarray(path.segments[0].points_m) * 1000.0
        np.testing.assert_allclose(points[0], [x0, y0, z], atol=1e-6)  # the foot's smallest corner
        # its two neighbours on the foot: (x1, y0) and (x0, y1); (x0, y1) comes first by x
        np.testing.assert_allclose(points[1], [x0, y1, z], atol=1e-6)
        np.testing.assert_allclose(points[-1], points[0], atol=1e-9)


def tcp_where_the_arc_burns(planned) -> list[np.ndarray]:
    """Per path: the TCP (work object, mm) at every trajectory sample with the arc on, by pinocchio."""
    model, frame = pinmodel.build_model(planned.robot)
    traj, cell = planned.trajectory, planned.cell
    tcp = np.linalg.inv(cell.wobj) @ pinmodel.fk(model, frame, traj.q) @ cell.tool.tcp
    arc = np.array([m.arc_on for m in planned.motions])[traj.motion]
    path = np.array([-1 if m.path_index is None else m.path_index for m in planned.motions])[traj.motion]
    return [tcp[arc & (path == k), :3, 3] * 1000.0 for k in range(len(planned.weld_program.paths))]


def test_the_planned_t_joint_welds_run_the_stated_way():
    from support.planned import planned_sample

    planned = planned_sample("irb1400", "tjoint_plates")[2]
    burning = tcp_where_the_arc_burns(planned)
    for start, end in tjoint_ends():
        # the path that welds this seam lights up at `start` and puts the arc out at `end`
        near = [b for b in burning if np.linalg.norm(b[0] - start) < 1.0 or np.linalg.norm(b[-1] - start) < 1.0]
        assert len(near) == 1, start
        assert np.linalg.norm(near[0][0] - start) < 1.0 and np.linalg.norm(near[0][-1] - end) < 1.0


def test_the_planned_tube_welds_keep_the_setback_from_every_corner():
    """The arc never burns within corner_setback_mm (5) of a tube's corner, by forward kinematics,
    and it does get to within a millimetre of that: the seams end at the setback, not short of it."""
    from support.planned import planned_sample

    planned = planned_sample("irb1400", "tube_frame")[2]
    corners = np.array([[x, y, z] for (x0, y0, z), (x1, y1, _) in samples.TUBES for x in (x0, x1) for y in (y0, y1)])
    burning = np.concatenate(tcp_where_the_arc_burns(planned))
    gaps = np.linalg.norm(burning[:, None, :] - corners[None, :, :], axis=2).min(axis=1)
    assert gaps.min() >= 5.0 - 0.01
    assert gaps.min() <= 5.0 + 1.0
