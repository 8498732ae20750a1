"""Swing motions of planned climbs do not penetrate the scene (PyBullet's own mesh distances).

Issue 5: the swing trajectories of the vertical-ladder and rock-wall plans are checked with
PyBullet's closest points along the whole motion, independently of the connector's convex
hulls. The plans are the sequencer's (partial) plans with small budgets: every committed
reach of a limb is connected from its remove state and sampled from the start to the
approach point (5 cm off the target surface, where the hand or foot starts closing on it).

A foot whose start pose has its toe under the next tread (the step ladder at 70 deg) backs out
from under it before it rises: its swing path, built here from a hand-placed start pose, does
not penetrate the tread (the path of the plain rule went 60 mm into it).
"""

from __future__ import annotations

import itertools
import math
from functools import cache

import numpy as np
import pinocchio as pin
import pytest

from planner.connector import (
    APPROACH_KNOT,
    _lifted_path,
    _LiftedPath,
    _LimbShapes,
    connect,
    swing_path,
)
from planner.contact import ContactState
from planner.pybullet_world import PyBulletWorld
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene

#: PyBullet's meshes and the planner's convex hulls differ by a few mm
TOL = 3e-3

CASES = {
    # scene, generator params, torque scale (where the planner commits reaches today)
    "vertical_ladder": ("vertical_ladder", {}, 1.0),
    "rock_wall": ("rock_wall", {"seed": 10000}, 0.7),
}


@pytest.mark.parametrize("case", list(CASES))
def test_swing_trajectories_do_not_penetrate_the_scene(case):
    name, params, ts = CASES[case]
    scene = make_scene(name, **params)
    robot = load_robot("talos", ts)
    res = plan(scene, robot, config=SequencerConfig(max_backtracks=3, max_time=math.inf))
    states = res.partial.states
    swings = [(a, b) for a, b in itertools.pairwise(states) if b.phase == "reach"]
    assert swings, f"{case}: the plan has no reach to check ({res.reason})"
    worst = math.inf
    with PyBulletWorld(robot, scene.bodies) as world:
        for a, b in swings:
            path = connect(robot, a, b, scene.bodies)
            supports = [robot.limb(c.limb).parent_link for c in a.contacts]
            for sigma in np.linspace(0.0, APPROACH_KNOT, 17):
                prox = world.closest_distance(path.q(sigma), exclude_links=supports)
                assert prox.distance > -TOL, (case, b.target_limb, sigma, prox)
                worst = min(worst, prox.distance)
    assert worst < 0.5  # the check saw the bodies at all (distances are reported within 0.5 m)


# -- a foot starting under the next tread ---------------------------------------------------
#: the lift-checked step-ladder plan's remove pose: right foot over step 1, its toe under
#: step 2 (70 deg ladder, base distance 0.35 m); foot centre ``foot_setback`` behind the edge
FOOT_SETBACK = 0.035
START_LIFT = 0.006  # the plan: 5 mm, its ankle a little bent (step 2 at 9.9 mm)


def _tread_pose(scene, name: str, lift: float = 0.0) -> np.ndarray:
    """Right foot position [m], world, on tread ``name`` (``lift`` over its top surface)."""
    tread = next(b for b in scene.bodies if b.name == name)
    x = tread.position[0] - 0.5 * tread.size[0] + FOOT_SETBACK
    return np.array([x, -0.1, tread.position[2] + 0.5 * tread.size[2] + lift])


def _placed(robot, limb: str, position: np.ndarray) -> np.ndarray:
    """The neutral configuration with its base moved so ``limb``'s contact frame sits flat at
    ``position`` [m], world."""
    m = robot.model
    q = pin.neutral(m)
    d = m.createData()
    pin.framesForwardKinematics(m, d, q)
    oMc = d.oMf[robot.limb(limb).frame_id]
    oMb = pin.XYZQUATToSE3(q[:7])
    q[:7] = pin.SE3ToXYZQUAT(pin.SE3(np.eye(3), position) * oMc.inverse() * oMb)
    return q


@cache
def _under_tread():
    scene = make_scene("step_ladder", base_distance=0.35)
    robot = load_robot("talos", 1.0)
    q = _placed(robot, "right_foot", _tread_pose(scene, "step1", START_LIFT))
    target = ContactState("right_foot", _tread_pose(scene, "step2"), np.eye(3))
    return scene, robot, q, target


def test_start_pose_has_the_toe_under_the_next_tread():
    """The set-up reproduces the failing case: the foot clears step 1 by a few mm and step 2
    (over its toe) by less than the 10 mm touching tolerance, and rising 2 cm straight up
    would take it into step 2."""
    scene, robot, q, target = _under_tread()
    names = [b.name for b in scene.bodies]
    shapes = _LimbShapes(robot, "right_foot", q, scene.bodies)
    swing = swing_path(robot, "right_foot", q, target, scene.bodies)
    p0, R0 = swing.pose(0.0)

    def alone(name, p):
        others = [i for i in range(len(shapes.bshapes)) if i != names.index(name)]
        return shapes.clearance(p, R0, others)[0]

    assert 0.0 < alone("step1", p0) < 0.01
    assert 0.0 < alone("step2", p0) < 0.01
    assert alone("step2", p0 + [0.0, 0.0, 0.02]) < 0.0


def test_swing_from_under_a_tread_leaves_it_first():
    """The swing backs out from under step 2 before rising (old path: 60 mm into step 2) and
    slides in under step 3 on landing; no sample of the limb's shapes penetrates a body but
    the one it leaves (before the departure) or lands on (after the approach point)."""
    scene, robot, q, target = _under_tread()
    names = [b.name for b in scene.bodies]
    shapes = _LimbShapes(robot, "right_foot", q, scene.bodies)
    swing = swing_path(robot, "right_foot", q, target, scene.bodies)
    step1, step2 = names.index("step1"), names.index("step2")
    for sigma in np.linspace(0.0, 1.0, 201)[1:-1]:
        support = [step1] if sigma <= swing.knots[1] else []
        if sigma >= APPROACH_KNOT:
            support = [step2]
        x, R = swing.position(sigma), swing.rotation(sigma)
        dist, _, b = shapes.clearance(x, R, support)
        assert dist > -1e-3, (sigma, names[b] if b < len(names) else b, dist)
    # the same guarantees as any swing: end poses, stand-off, zero end velocity
    p0 = swing.pose(0.0)[0]
    np.testing.assert_allclose(swing.pose(1.0)[0], target.position, atol=1e-9)
    np.testing.assert_allclose(swing.pose(1.0)[1], target.rotation, atol=1e-9)
    assert (swing.approach_point - target.position) @ target.normal == pytest.approx(0.05)
    np.testing.assert_allclose(swing.rotation(APPROACH_KNOT), target.rotation, atol=1e-9)
    h = 1e-4
    for s0, sign in ((0.0, 1.0), (1.0, -1.0)):
        a, b = swing.pose(s0)[0], swing.pose(s0 + sign * h)[0]
        assert np.linalg.norm((b - a) / h) < 1e-6
    # it leaves backwards (away from the ladder, -x), not up into the tread
    assert swing.position(swing.knots[1])[0] < p0[0] - 0.05
    assert min(swing.via_clearance) >= 0.03 - 1e-6


def test_lift_off_from_under_a_tread_backs_out_first():
    """A remove's released foot with its toe under step 2 (the 0.35 m plan's segment 21:
    the IK samples after the release stalled 20-32 mm off the lifted path, the ankle held
    5 mm under step 2) leaves it like a swing: backwards, then up, then to its end pose,
    without penetrating a body but step 1 (which it stands on at the start). The plain
    lift along the contact normal goes into step 2."""
    scene, robot, q, _ = _under_tread()
    names = [b.name for b in scene.bodies]
    step1 = names.index("step1")
    d = robot.model.createData()
    pin.framesForwardKinematics(robot.model, d, q)
    oMc = d.oMf[robot.limb("right_foot").frame_id]
    contact = ContactState("right_foot", oMc.translation.copy(), oMc.rotation.copy())
    p1 = contact.position + np.array([-0.4, -0.3, 0.4])  # the remove pose: up, back, outward
    R1 = pin.rpy.rpyToMatrix(0.6, 0.3, 0.0)
    shapes = _LimbShapes(robot, "right_foot", q, scene.bodies)
    plain = _LiftedPath(contact.position, contact.rotation, p1, R1)
    assert min(shapes.clearance(*plain.pose(u), [step1])[0] for u in np.linspace(0, 1, 41)) < -0.01
    rise = float((p1 - contact.position) @ contact.normal)
    lift = _lifted_path(robot, contact, p1, R1, q, scene.bodies, margin=0.03, rise=rise, top=0.05)
    assert lift.departure is not None
    for u in np.linspace(0.0, 1.0, 201)[1:]:
        pos, R = lift.pose(float(u))
        dist, _, b = shapes.clearance(pos, R, [step1])
        assert dist > -1e-3, (u, names[b] if b < len(names) else b, dist)
    # the end poses, and it leaves backwards (-x) before it rises past step 2's underside
    np.testing.assert_allclose(lift.pose(0.0)[0], contact.position, atol=1e-9)
    np.testing.assert_allclose(lift.pose(1.0)[0], p1, atol=1e-9)
    np.testing.assert_allclose(lift.pose(1.0)[1], R1, atol=1e-9)
    assert lift.departure.direction[0] < -0.99 and lift.departure.shift >= 0.05
    # a lift the tread does not block stays the plain one
    free = _lifted_path(
        robot, contact, p1, R1, q, [scene.bodies[step1]], margin=0.03, rise=rise, top=0.05
    )
    assert free.departure is None
