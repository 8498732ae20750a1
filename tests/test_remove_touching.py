"""The paper-symmetric remove (``SequencerConfig.remove_touching``): the removed limb stays on
its contact, unloaded, in the remove state, so every remove has a static lift-off posture."""

from __future__ import annotations

import itertools

import numpy as np
import pinocchio as pin
import pytest

from planner.ik import collision_checker, touched_bodies
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from planner.statics import optimize_brlv
from planner.verify import check_state
from scenes import make_scene


@pytest.fixture(scope="module")
def car_touching():
    """The car entry at tau_max = 1.0 x URDF effort with touching removes (about 6 s)."""
    scene = make_scene("car_entry")
    robot = load_robot("talos", 1.0)
    cfg = SequencerConfig(max_time=120.0, remove_touching=True)
    return scene, robot, plan(scene, robot, config=cfg)


def test_car_entry_climbs_with_touching_removes(car_touching):
    """The goal is reached and every state passes the independent checks and keeps clear of
    the car (the removed limb touches its old surface: distance >= -1.5 mm)."""
    scene, robot, res = car_touching
    assert res.success, res.reason
    checker = collision_checker(robot, tuple(scene.bodies))
    states = res.plan.states
    for k, s in enumerate(states):
        chk = check_state(robot, s.q, s.contacts, s.wrenches, s.tau)
        assert chk.ok() and s.feasible, (s, chk)
        touched = [*s.contacts]
        if s.phase == "remove" and k > 0:
            old = states[k - 1].contact(s.target_limb)
            touched += [old] if old is not None else []
        ignore = touched_bodies(checker, touched, 0.01)
        assert checker.min_clearance(s.q, ignore).value >= -1.5e-3, s


def test_removed_limb_stays_on_its_contact_unloaded(car_touching):
    """In each remove state the removed limb's frame is on its previous contact (1 mm, 1 deg),
    the limb is not among the contacts, and the same posture with the limb as a contact whose
    wrench is bounded to zero is BRLV-feasible: the lift-off posture exists."""
    _, robot, res = car_touching
    data = robot.model.createData()
    removes = 0
    for prev, s in itertools.pairwise(res.plan.states):
        if s.phase != "remove" or prev.contact(s.target_limb) is None:
            continue
        removes += 1
        old = prev.contact(s.target_limb)
        assert s.contact(s.target_limb) is None
        pin.framesForwardKinematics(robot.model, data, s.q)
        frame = data.oMf[robot.limb(s.target_limb).frame_id]
        assert np.linalg.norm(frame.translation - old.position) < 1e-3
        err = pin.log3(old.rotation.T @ frame.rotation)
        assert np.linalg.norm(err) < np.deg2rad(1.0)
        contacts = [*s.contacts, old]
        bounds = np.array([1.0] * len(s.contacts) + [0.0])
        sol = optimize_brlv(robot, s.q, contacts, "daqp", wrench_bounds=bounds)
        assert sol.feasible and np.abs(sol.wrenches[-1]).max() < 1e-6
    assert removes >= 4
