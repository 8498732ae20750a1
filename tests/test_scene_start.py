"""Tests of the scenes' start states: feasible, collision-free, on the start stance."""

from __future__ import annotations

from functools import cache

import numpy as np
import pinocchio as pin
import pytest

from planner.pybullet_world import PyBulletWorld
from planner.robot import load_robot
from planner.verify import check_state
from scenes import SCENES, make_scene
from scenes.start import start_contacts, start_seed, start_state

CLEARANCE_TOL = 3e-3  # [m]: PyBullet convex hulls; Talos's sole meshes sit ~1.5 mm below the sole
POSITION_TOL = 1e-3  # [m]
ROTATION_TOL = np.deg2rad(1.0)  # [rad]

CASES = [("talos", name) for name in SCENES] + [("g1", "flat_floor"), ("g1", "step_ladder")]


@cache
def _start(robot_name: str, scene_name: str):
    scene = make_scene(scene_name)
    robot = load_robot(robot_name, scene.planner["torque_scale"])
    return scene, robot, start_state(scene, robot)


@pytest.mark.parametrize(("robot_name", "scene_name"), CASES)
def test_start_state_is_feasible_and_passes_independent_checks(robot_name, scene_name):
    """The start state is feasible and RNEA, Eq. 3, contact poses and |BRLV| <= 1 all agree."""
    _, robot, result = _start(robot_name, scene_name)
    assert result.feasible, result.reason
    state = result.state
    assert state.feasible and state.brlv_max <= 1.0
    check = check_state(robot, state.q, state.contacts, state.wrenches, state.tau)
    assert check.ok(), check


@pytest.mark.parametrize(("robot_name", "scene_name"), CASES)
def test_start_state_contacts_are_the_start_stance(robot_name, scene_name):
    """Each contact frame lies on its start-stance candidate within 1 mm and 1 deg."""
    scene, robot, result = _start(robot_name, scene_name)
    stance = scene.stance("start")
    state = result.state
    assert {c.limb for c in state.contacts} == set(stance)
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, state.q)
    for limb, cand in stance.items():
        assert state.contact(limb).label == cand.name
        M = data.oMf[robot.limb(limb).frame_id]
        assert np.linalg.norm(M.translation - cand.position) <= POSITION_TOL
        assert np.linalg.norm(pin.log3(cand.rotation.T @ M.rotation)) <= ROTATION_TOL


@pytest.mark.parametrize(("robot_name", "scene_name"), CASES)
def test_start_state_is_collision_free_in_pybullet(robot_name, scene_name):
    """PyBullet's mesh clearance to the bodies and to itself is >= -3 mm at the start state.

    Only a grasping hand's links are left out, and only against the body it grasps; feet are
    checked against the floor they stand on too.
    """
    scene, robot, result = _start(robot_name, scene_name)
    q = result.state.q
    hands = [c for c in result.state.contacts if robot.limb(c.limb).kind == "hand"]
    grasped = {scene.stance("start")[c.limb].body for c in hands}
    with PyBulletWorld(robot, scene.bodies) as world:
        hand_links = [robot.limb(c.limb).parent_link for c in hands]
        all_but_hands = world.closest_distance(q, exclude_links=hand_links)
        assert all_but_hands.distance >= -CLEARANCE_TOL, all_but_hands
        own = world.self_collision_distance(q)
        assert own.distance >= -CLEARANCE_TOL, own
    others = [b for i, b in enumerate(scene.bodies) if i not in grasped]
    if grasped and others:
        with PyBulletWorld(robot, others) as world:
            assert world.closest_distance(q).distance >= -CLEARANCE_TOL


def test_start_seed_moves_the_reference_rigidly_onto_a_turned_stance():
    """On a stance turned 90 deg and shifted, the seed's feet match it; joints are unchanged."""
    scene = make_scene("flat_floor")
    robot = load_robot("talos", scene.planner["torque_scale"])
    contacts = start_contacts(scene, robot)
    turn = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, np.pi / 2), np.array([0.4, -0.2, 0.0]))
    moved = [
        type(c)(c.limb, turn.act(c.position), turn.rotation @ c.rotation, c.limits, c.label)
        for c in contacts
    ]
    q = start_seed(robot, moved)
    np.testing.assert_array_equal(q[7:], robot.q_reference[7:])
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    for c in moved:
        M = data.oMf[robot.limb(c.limb).frame_id]
        # the reference's feet are at y = +-0.085 m within 0.5 mm, as the stance's
        assert np.linalg.norm(M.translation - c.position) <= POSITION_TOL
        assert np.linalg.norm(pin.log3(c.rotation.T @ M.rotation)) <= ROTATION_TOL
