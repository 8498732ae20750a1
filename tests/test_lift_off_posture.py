"""The lift-off posture of a remove (:func:`planner.connector.lift_off`): the limb touching its
contact with zero wrench, the supports within the instantaneous torque limits and within their
F_max; and :func:`planner.connector.connect` releasing the limb at the least loaded one."""

from __future__ import annotations

import itertools
from functools import cache

import numpy as np
import pinocchio as pin
from test_connector import step_ladder_06_plan

from planner.connector import (
    AVERAGE_RATIO,
    LIFT_OFF_FRACTIONS,
    connect,
    dynamic_wrenches,
    instantaneous_robot,
    lift_off,
)
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene


def _foot_removes(states):
    return [
        (a, b)
        for a, b in itertools.pairwise(states)
        if b.phase == "remove" and b.target_limb.endswith("foot") and a.contact(b.target_limb)
    ]


def _floor_remove(states):
    """The left foot's remove from the floor, the right foot on step 1."""
    (a, b) = next(
        (a, b)
        for a, b in _foot_removes(states)
        if b.target_limb == "left_foot" and a.contact("left_foot").position[2] < 0.01
    )
    assert a.contact("right_foot").position[2] > 0.15
    return a, b


@cache
def step_ladder_10_plan():
    """The default step-ladder plan at torque scale 1.0 (no lift-off check)."""
    scene = make_scene("step_ladder")
    robot = load_robot("talos", 1.0)
    res = plan(scene, robot, config=SequencerConfig(max_backtracks=50, lift_off_check=False))
    assert res.success, res.reason
    return scene, robot, res.plan.states


def _check_posture(robot, bodies_contacts, limb, q):
    """Independent statics at ``q`` (RNEA, LOCAL Jacobians): the wrench QP's distribution with
    ``limb`` unloaded satisfies ``g(q) = J^T F + S^T tau`` with zero wrench on ``limb``;
    returns ``(max |tau| / (tau_max / 0.7), max |F / F_max|)`` of the supports."""
    fast = instantaneous_robot(robot)
    contacts = tuple(bodies_contacts)
    bounds = np.array([0.0 if c.limb == limb else 1.0 for c in contacts])
    z = np.zeros(robot.model.nv)
    sol = dynamic_wrenches(fast, q, z, z, contacts, "daqp", wrench_bounds=bounds)
    m = robot.model
    d = m.createData()
    g = pin.rnea(m, d, q, z, z).copy()
    pin.computeJointJacobians(m, d, q)
    pin.updateFramePlacements(m, d)
    jtf = np.zeros(m.nv)
    for c, w in zip(contacts, sol.wrenches, strict=True):
        J = pin.getFrameJacobian(m, d, robot.limb(c.limb).frame_id, pin.LOCAL)
        jtf += J.T @ w
        if c.limb == limb:
            np.testing.assert_allclose(w, 0.0, atol=1e-9)
    scale = robot.mass * 9.81
    np.testing.assert_allclose(g[:6], jtf[:6], atol=1e-6 * scale)  # floating base balanced
    np.testing.assert_allclose(g[6:] - jtf[6:], sol.tau, atol=1e-6 * scale)
    torque = float(np.max(np.abs(sol.tau) / (np.asarray(robot.tau_max) / AVERAGE_RATIO)))
    force = max(
        float(np.max(np.abs(w / c.limits.f_max())))
        for c, w in zip(contacts, sol.wrenches, strict=True)
        if c.limb != limb
    )
    return torque, force


def test_lift_off_posture_is_an_equilibrium_within_the_instantaneous_limits():
    """The 0.6 step-ladder plan's first foot remove (both feet on the floor): its lift-off
    posture keeps the foot on its contact, and an independent RNEA statics check finds the
    robot balanced with zero wrench on the foot, the torques within ``tau_max / 0.7`` and the
    standing foot within its F_max; ``peak`` is the larger of the two."""
    scene, robot, states = step_ladder_06_plan()
    a, b = _foot_removes(states)[0]
    lo = lift_off(robot, a, b, scene.bodies)
    assert lo.feasible and lo.q is not None
    d = robot.model.createData()
    pin.framesForwardKinematics(robot.model, d, lo.q)
    foot = d.oMf[robot.limb(lo.limb).frame_id].translation
    assert np.linalg.norm(foot - a.contact(lo.limb).position) < 1e-3
    torque, force = _check_posture(robot, a.contacts, lo.limb, lo.q)
    assert torque <= 1.0 + 1e-6 and force <= 1.0 + 1e-6
    assert np.isclose(lo.peak, max(torque, force), atol=1e-6)


def test_lift_off_that_overloads_the_standing_foot_is_not_feasible():
    """At torque scale 1.0 the left foot's lift-off from the floor (right foot on step 1) has
    its torques within the instantaneous limits from 30 % of the way to the remove state's
    CoM, but only with the standing foot pushing beyond its F_max (the wrench QP's relaxed
    solution): such postures count as beyond the limits (the former torque-only check
    accepted them: the 1.0 x plan made with it kept such a remove, whose execution in
    PyBullet slipped 97 mm there)."""
    scene, robot, states = step_ladder_10_plan()
    a, b = _floor_remove(states)
    lo = lift_off(robot, a, b, scene.bodies, fractions=LIFT_OFF_FRACTIONS[:4])  # 0 to 0.3
    assert np.isinf(lo.peaks[:3]).all() and np.isfinite(lo.peaks[3])
    torque, force = _check_posture(robot, a.contacts, lo.limb, lo.q)
    assert torque < 1.0 < force
    assert not lo.feasible and lo.joint.startswith("right_foot.")  # fz (= ny, CoP at the edge)
    assert np.isclose(lo.peak, force, atol=1e-6)


def test_connect_releases_the_foot_at_the_least_loaded_lift_off():
    """The 0.6 plan's left-foot remove from the floor has its lift-off posture at the remove
    state's CoM at more than 1.4 x the instantaneous limits; ``connect`` releases the foot
    where ``lift_off`` finds the least loaded posture (30 % of the way): every IK sample
    converges, the posture at the release has the foot on its contact and the CoM there, and
    its static load is at least 0.3 lower than at the release of the former path
    (``lift_off_scan=False``: 1.58, a quarter of its IK samples not converged)."""
    scene, robot, states = step_ladder_06_plan()
    a, b = _floor_remove(states)
    lo = lift_off(robot, a, b, scene.bodies)
    assert lo.peaks[-1] > 1.4 and lo.fraction < 0.5
    loads = {}
    for scan in (True, False):
        path = connect(robot, a, b, scene.bodies, lift_off_scan=scan)
        assert path.lifted == ("left_foot",)
        assert path.lift_off_fraction == (lo.fraction if scan else 1.0)
        k = int(np.flatnonzero(np.isclose(path.sigma, path.release))[0])
        q = path.q_samples[k]
        loads[scan] = max(_check_posture(robot, a.contacts, "left_foot", q))
        if not scan:
            continue
        assert path.ik_converged == 1.0
        d = robot.model.createData()
        pin.framesForwardKinematics(robot.model, d, q)
        foot = d.oMf[robot.limb("left_foot").frame_id].translation
        assert np.linalg.norm(foot - a.contact("left_foot").position) < 1e-3
        com = pin.centerOfMass(robot.model, d, q)
        target = a.com + lo.fraction * (b.com - a.com)
        assert np.linalg.norm((com - target)[:2]) < 2e-3
    assert loads[True] < loads[False] - 0.3, loads
