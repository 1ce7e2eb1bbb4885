"""Link solids: each robot's capsules hold its kinematic chain, checked with pinocchio's GeometryModel and coal."""

from __future__ import annotations

import coal
import numpy as np
import pinocchio as pin
import pytest

from compiler.robot import pinmodel
from compiler.errors import CellError
from compiler.robot.links import (
    OPTIONAL_SOLIDS,
    SOLID_PARAMETERS,
    SOLIDS,
    capsule_placement,
    robot_solids,
    segment_distance,
    solid_sizes,
)
from compiler.robot.description import get_robot, list_robots


@pytest.fixture(scope="module", params=list_robots())
def robot(request):
    return get_robot(request.param)


def random_q(robot, n, seed):
    lo, hi = robot.joint_limits.T
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, 6))


def signed_distance(solid, points) -> np.ndarray:
    """coal's signed distance of points (link frame) from a solid: <= 0 inside."""
    rotation, centre = capsule_placement(solid)
    capsule, where = coal.Capsule(solid.radius, solid.length), coal.Transform3s(rotation, centre)
    dot = coal.Sphere(1e-12)
    out = []
    for p in points:
        result = coal.DistanceResult()
        out.append(coal.distance(capsule, where, dot, coal.Transform3s(np.eye(3), p), coal.DistanceRequest(), result))
    return np.array(out)


def test_every_link_has_capsules_with_positive_radii_and_a_source(robot):
    solids = robot_solids(robot)
    assert sorted({s.link for s in solids}) == list(range(7))  # base and links 1..6; the flange frame carries the tool
    assert all(s.radius > 0 and s.source for s in solids)
    names = [name for _, _, name in SOLIDS]
    assert [s.name for s in solids] == [n for n in names if n in {s.name for s in solids}]  # the layout's order
    required = [name for key, _, name in SOLIDS if key not in OPTIONAL_SOLIDS]
    assert set(required) <= {s.name for s in solids}


def test_capsules_hold_the_segment_between_consecutive_joint_origins(robot):
    # link k's body spans from its own axis to the next one: every point between the two origins
    # (link_frames, in link k's frame, where it is constant) lies inside one of link k's capsules
    solids = robot_solids(robot)
    frames = robot.link_frames(random_q(robot, 50, seed=1))
    local = np.linalg.inv(frames[:, :-1]) @ frames[:, 1:]
    np.testing.assert_allclose(np.ptp(local[:, :, :3, 3], axis=0), 0.0, atol=1e-12)
    t = np.linspace(0.0, 1.0, 41)[:, None]
    for k in range(7):
        points = t * local[0, k, :3, 3]
        own = [s for s in solids if s.link == k]
        inside = np.min([signed_distance(s, points) for s in own], axis=0)
        assert inside.max() <= 1e-9, (robot.name, k, inside.max())
    # and the foot stands on the mounting face, base_height_m below the controller's base frame
    (base,) = [s for s in solids if s.link == 0]
    np.testing.assert_allclose(base.p0, [0.0, 0.0, -robot.base_height_m], atol=1e-15)


def test_segment_distance_is_coals(robot):
    rng = np.random.default_rng(2)
    for solid in robot_solids(robot):
        points = rng.normal(scale=0.3, size=(200, 3)) + solid.p0
        np.testing.assert_allclose(segment_distance(points, solid.p0, solid.p1) - solid.radius,
                                   signed_distance(solid, points), atol=1e-9)


def test_pinocchio_geometry_model_places_the_capsules_where_link_frames_say(robot):
    model, _ = pinmodel.build_model(robot)
    geometry = pinmodel.geometry_model(robot, model)
    solids = robot_solids(robot)
    assert geometry.ngeoms == len(solids)
    data, gdata = model.createData(), geometry.createData()
    for q in random_q(robot, 20, seed=3):
        frames = robot.link_frames(q)
        pin.updateGeometryPlacements(model, data, geometry, gdata, q)
        for solid, placement in zip(solids, gdata.oMg):
            h = solid.length / 2
            ends = [placement.act(np.array([0.0, 0.0, z])) for z in (-h, h)]
            ours = [frames[solid.link, :3, :3] @ p + frames[solid.link, :3, 3] for p in (solid.p0, solid.p1)]
            np.testing.assert_allclose(ends, ours, atol=1e-12)


def test_a_capsule_on_the_axis_that_turns_it_does_not_move_with_that_axis(robot):
    # the forearm tube and the wrist ride on axis 4, tilt and flange on axis 6: turning the axis
    # leaves them where they were, so either neighbouring link may carry them
    solids = {s.name: s for s in robot_solids(robot)}
    q = random_q(robot, 10, seed=4)
    for name, axis in (("wrist", 3), ("flange", 5)):
        s = solids[name]
        turned = q.copy()
        turned[:, axis] += 0.7
        ends = [robot.link_frames(x)[:, s.link] @ np.append(p, 1.0) for x in (q, turned) for p in (s.p0, s.p1)]
        np.testing.assert_allclose(ends[0], ends[2], atol=1e-12)
        np.testing.assert_allclose(ends[1], ends[3], atol=1e-12)


def test_sizes_by_hand_irb140_and_hp6():
    # robots.toml, [irb140.solids]: lower arm 165 mm, 50 mm to -y, axis 2 -> axis 3 (c2 = 360 mm)
    lower = {s.name: s for s in robot_solids(get_robot("irb140"))}["lower arm"]
    assert lower.link == 2 and lower.radius == pytest.approx(0.165)
    np.testing.assert_allclose([lower.p0, lower.p1], [[0, -0.05, 0], [0, -0.05, 0.36]], atol=1e-15)
    # the HP6 frame sits at the L-axis height: its foot runs from 450 mm below it to 180 mm above the floor
    hp6 = {s.name: s for s in robot_solids(get_robot("hp6"))}
    np.testing.assert_allclose([hp6["base"].p0, hp6["base"].p1], [[0, 0, -0.45], [0, 0, -0.27]], atol=1e-15)
    # flange capsule: wrist centre -> flange face, c4 = 95 mm along the flange axis
    np.testing.assert_allclose(hp6["flange"].p1, [0.095, 0, 0], atol=1e-15)


def test_solid_tables_refuse_typos_missing_solids_and_empty_radii():
    good = {key: {f"{p}_mm": (10.0 if p == "radius" else 0.0) for p in params} for key, params in SOLID_PARAMETERS.items()}
    assert set(solid_sizes(good, "test")) == set(good)
    with pytest.raises(CellError, match="unknown"):
        solid_sizes({**good, "elbw": {"radius_mm": 1.0}}, "test")
    with pytest.raises(CellError, match="missing tube"):
        solid_sizes({k: v for k, v in good.items() if k != "tube"}, "test")
    with pytest.raises(CellError, match="takes"):
        solid_sizes({**good, "tube": {"radius_mm": 1.0, "back_mm": 2.0}}, "test")
    with pytest.raises(CellError, match="positive"):
        solid_sizes({**good, "tube": {"radius_mm": 0.0}}, "test")
