"""With ``exact_hulls`` PyBullet's collision shapes are the planner's hulls: distances agree.

Bullet grows each hull it builds from a URDF mesh by a 1 mm margin; unshrunk, PyBullet put every
link pair 1.95-2.00 mm and every link-body pair 1.0 mm closer than the planner's collision model
(:mod:`planner.collision`), so pairs the plan lets touch pushed on each other with kN forces.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pybullet as p
import pytest

from planner.collision import CollisionChecker
from planner.exceptions import InvalidInput
from planner.geometry import Box, Cylinder
from planner.pybullet_world import URDF_HULL_MARGIN, PyBulletWorld, eroded_hull
from planner.robot import load_robot

AGREE = 3e-4
"""[m] PyBullet's distance of a pair whose closest points lie on hull faces is coal's within
this (measured on Talos' 0.35 m step-ladder plan: self pairs 0.000 to +0.258 mm, the median
+0.022; link-box 0.000 to +0.526 mm, the median +0.012, the largest where a sharp gripper
corner is closest, which Bullet's margin rounds)."""

ROUNDED = 8e-4
"""[m] at most this farther in PyBullet than in coal where a hull's edge or corner is closest
(its margin rounds it: by ``margin (1 / sin(angle / 2) - 1)`` at an edge of that interior
angle, 0.41 mm at a right angle, 0.73 mm at a cube's corner)."""

NEAR = 0.03
"""[m] pairs compared: those coal finds closer than this."""


def _scene(robot, q):
    """A floor 2 mm below the lowest sole frame and a vertical post 5 mm beside the left hand's
    links (per coal)."""
    d = robot.model.createData()
    pin.framesForwardKinematics(robot.model, d, q)
    soles = [d.oMf[robot.model.getFrameId(robot.limb(f).frame)].translation for f in robot.feet]
    top = min(s[2] for s in soles) - 0.002
    floor = Box([2.0, 2.0, 0.1], [0.0, 0.0, top - 0.05], name="floor")
    centre = d.oMf[robot.model.getFrameId(robot.limb("left_hand").frame)].translation.copy()
    for _ in range(4):  # move the post out along y until coal's clearance is 5 mm
        post = Cylinder(0.03, 1.0, centre, name="post")
        gap = CollisionChecker(robot, [post]).min_clearance(q, self_collision=False).value
        centre[1] += 0.005 - (gap if np.isfinite(gap) else 0.0)
    return floor, Cylinder(0.03, 1.0, centre, name="post")


def _offsets(robot, q, exact_hulls):
    """PyBullet minus coal distance [m] per link pair and per link-body pair within NEAR."""
    bodies = _scene(robot, q)
    checker = CollisionChecker(robot, bodies)
    d = robot.model.createData()
    pin.forwardKinematics(robot.model, d, q)
    links = checker.shapes.links
    coal_d: dict = {}
    for a, b, is_self, dist, *_ in checker.pairs(d, activation=NEAR):
        key = (links[a], links[b] if is_self else b, is_self)
        coal_d[key] = min(coal_d.get(key, np.inf), dist)
    out = {}
    with PyBulletWorld(robot, bodies, exact_hulls=exact_hulls) as world:
        world.set_configuration(q)
        index = {name: i - 1 for i, name in enumerate(world.link_names)}
        rid, c = world.robot_id, world.client
        for (la, other, is_self), dist in coal_d.items():
            if is_self:
                kw = dict(bodyB=rid, linkIndexB=index[other])
            else:
                kw = dict(bodyB=world.body_ids[other])
            pts = p.getClosestPoints(
                rid, distance=NEAR + 0.01, linkIndexA=index[la], physicsClientId=c, **kw
            )
            name = other if is_self else bodies[other].name
            out[(la, name)] = min(pt[8] for pt in pts) - dist
    return out


@pytest.fixture(scope="module", params=["talos", "g1"])
def robot(request):
    return load_robot(request.param)


def test_pybullet_distances_are_the_planners(robot):
    """With ``exact_hulls``, at the reference posture, PyBullet's closest distances of the
    nearby self pairs and of the links near a floor and a post equal coal's within AGREE (the
    median) and are never smaller by more than 0.02 mm nor larger by more than ROUNDED."""
    off = _offsets(robot, robot.q_reference, exact_hulls=True)
    self_off = np.array([v for (a, b), v in off.items() if b not in ("floor", "post")])
    body_off = np.array([v for (a, b), v in off.items() if b in ("floor", "post")])
    assert len(self_off) and len(body_off)
    assert abs(np.median(self_off)) < AGREE and abs(np.median(body_off)) < AGREE
    for key, v in off.items():
        assert -2e-5 <= v <= ROUNDED, (key, v)


def test_without_exact_hulls_pybullet_is_closer_by_the_margins(robot):
    """Without ``exact_hulls`` (the URDF's meshes as they are) each mesh hull carries Bullet's
    margin: self pairs of two meshes are 2 margins closer than in coal (the median), a mesh
    link and the post 1 margin (spheres, boxes and implicit cylinders keep theirs inside)."""
    off = _offsets(robot, robot.q_reference, exact_hulls=False)
    self_off = [v for (a, b), v in off.items() if b not in ("floor", "post")]
    assert np.median(self_off) == pytest.approx(-2 * URDF_HULL_MARGIN, abs=1e-4)
    post = [v for (a, b), v in off.items() if b == "post"]
    assert np.median(post) == pytest.approx(-URDF_HULL_MARGIN, abs=1e-4)


def test_eroded_hull_of_a_cube_is_the_smaller_cube():
    """A 0.1 m cube eroded by 1 mm is the centred 0.098 m cube; a margin at or beyond the
    inscribed radius (0.05 m) is refused."""
    corners = np.array(np.meshgrid(*[[-0.05, 0.05]] * 3)).reshape(3, -1).T
    inner = eroded_hull(corners, 1e-3)
    assert len(inner) == 8
    np.testing.assert_allclose(np.abs(inner), 0.049, atol=1e-12)
    with pytest.raises(InvalidInput):
        eroded_hull(corners, 0.05)


def test_feet_stand_on_the_floor_at_the_planners_hull():
    """With ``exact_hulls``, Talos' start stance held 1 s: each sole frame rests 0.3-0.4 mm
    above its planned contact (the planner's foot hull reaches 0.4 mm below the sole frame;
    with Bullet's margin it rested 1.35 mm above), without sinking and still (no slip beyond
    0.1 mm)."""
    from planner.connector import hold_trajectory
    from planner.demos import first_step_key_poses
    from planner.executor import ExecutorConfig, execute

    scene, robot, states = first_step_key_poses(6)
    cfg = ExecutorConfig(exact_hulls=True)
    rep = execute(robot, hold_trajectory(robot, states[0], 1.0), scene.bodies, cfg)
    assert rep.success, rep.reason
    feet = [(k, limb) for k, limb in enumerate(rep.contact_limbs) if limb in robot.feet]
    assert len(feet) == 2
    for k, limb in feet:
        sep = rep.separation[:, k]
        assert 2e-4 < np.nanmin(sep) and np.nanmax(sep) < 5e-4, (limb, sep.min(), sep.max())
        assert rep.max_slip[limb] < 1e-4, (limb, rep.max_slip[limb])
