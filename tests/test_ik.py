"""Tests of the whole-body inverse kinematics (planner.ik)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from planner.collision import CollisionChecker
from planner.contact import ContactState
from planner.exceptions import IKNotConverged, InvalidInput, UnreachableContact
from planner.geometry import Box, rotation_about
from planner.ik import SOLVERS, solve_ik
from planner.robot import load_robot


def _frame(robot, q, limb):
    m = robot.model
    d = m.createData()
    pin.framesForwardKinematics(m, d, q)
    return d.oMf[robot.limb(limb).frame_id]


def _target(robot, limb, offset=(0.0, 0.0, 0.0), rotation=None, q=None):
    M = _frame(robot, robot.q_reference if q is None else q, limb)
    R = M.rotation if rotation is None else rotation @ M.rotation
    return ContactState(limb, M.translation + np.asarray(offset), R)


def _com(robot, q):
    m = robot.model
    return pin.centerOfMass(m, m.createData(), q).copy()


def _check_reached(robot, result, contacts):
    for c in contacts:
        M = _frame(robot, result.q, c.limb)
        assert np.linalg.norm(M.translation - c.position) <= 1e-4, c.limb
        angle = np.linalg.norm(pin.log3(c.rotation.T @ M.rotation))
        assert angle <= 1e-3, c.limb


SCALE = {"talos": 1.0, "g1": 0.55}


def _stance(robot):
    """Feet on the ground (one stepped forward), right hand raised in front."""
    s = SCALE[robot.name]
    return [
        _target(robot, "left_foot"),
        _target(robot, "right_foot", (0.1 * s, 0.0, 0.04 * s), rotation_about("z", -0.1)),
        _target(robot, "right_hand", (0.2 * s, 0.05 * s, 0.25 * s), rotation_about("y", -0.3)),
    ]


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", ["talos", "g1"])
def test_reaches_contact_and_com_targets(name, solver):
    """From half-sitting, contacts reach their targets within 1e-4 m / 1e-3 rad, CoM on x, y."""
    robot = load_robot(name)
    contacts = _stance(robot)
    com = _com(robot, robot.q_reference) + np.array([0.02 * SCALE[name], -0.01, 0.3])
    result = solve_ik(robot, contacts, com, robot.q_reference, solver=solver)
    assert result.converged, result.message
    _check_reached(robot, result, contacts)
    assert np.abs(_com(robot, result.q)[:2] - com[:2]).max() <= 1e-3
    assert result.min_clearance >= 0.0
    assert max(e[0] for e in result.contact_errors.values()) <= 1e-4


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_joint_limits_and_locked_joints_respected(name):
    """The solution stays within the joint limits and keeps the locked joints fixed."""
    robot = load_robot(name)
    m = robot.model
    s = SCALE[name]
    contacts = [
        _target(robot, "left_foot"),
        _target(robot, "right_foot"),
        _target(robot, "left_hand", (0.35 * s, 0.1 * s, 0.45 * s)),
    ]
    result = solve_ik(robot, contacts, None, robot.q_reference)
    q = result.q
    assert np.all(q[7:] >= m.lowerPositionLimit[7:] - 1e-12)
    assert np.all(q[7:] <= m.upperPositionLimit[7:] + 1e-12)
    np.testing.assert_array_equal(q[7:][robot.locked], robot.q_reference[7:][robot.locked])
    assert not q.flags.writeable


def _arm_reach():
    """Talos on both feet reaching 0.35 m forward and up with the right hand, no obstacle:
    ``(robot, contacts, com, solution)``."""
    robot = load_robot("talos")
    hand = _frame(robot, robot.q_reference, "right_hand")
    goal = hand.translation + np.array([0.35, 0.05, 0.35])
    contacts = [
        _target(robot, "left_foot"),
        _target(robot, "right_foot"),
        ContactState("right_hand", goal, hand.rotation),
    ]
    com = _com(robot, robot.q_reference)
    return robot, contacts, com, solve_ik(robot, contacts, com, robot.q_reference)


def test_box_across_the_arm_is_not_penetrated():
    """A box across the arm's straight-path solution is not penetrated by the new solution."""
    robot, contacts, com, free = _arm_reach()
    assert free.converged, free.message
    # a box on the forearm of the unobstructed solution, between the shoulder and the target
    m = robot.model
    d = m.createData()
    pin.forwardKinematics(m, d, free.q)
    elbow = d.oMi[m.getJointId("arm_right_4_joint")].translation
    box = Box([0.08, 0.08, 0.08], elbow + np.array([0.0, -0.06, 0.0]), name="obstacle")
    checker = CollisionChecker(robot, [box])
    assert checker.min_clearance(free.q, self_collision=False).value < -0.02
    result = solve_ik(robot, contacts, com, robot.q_reference, [box])
    assert result.converged, result.message
    assert result.min_clearance >= -1e-3
    # every sphere is checked against the box: the hand's target does not touch it
    assert checker.min_clearance(result.q, self_collision=False).value >= -1e-3
    _check_reached(robot, result, contacts)


def test_pushing_out_of_a_penetration_is_progress_for_the_stall_test():
    """Started on its targets but 2 cm inside a box, the IK converges (9 iterations) with the
    default stall test (8 iterations): the contact error rises while the arm leaves the box,
    and the progress measure counts the clearance deficit (in clearance_tol units) of an
    iterate with the contacts met; with the contact error alone, the start's error is the
    best and the IK stalls after 8 iterations."""
    robot, contacts, com, free = _arm_reach()
    m = robot.model
    d = m.createData()
    pin.forwardKinematics(m, d, free.q)
    elbow = d.oMi[m.getJointId("arm_right_4_joint")].translation
    box = Box([0.08, 0.08, 0.08], elbow + np.array([0.0, -0.06, 0.0]), name="obstacle")
    assert CollisionChecker(robot, [box]).min_clearance(free.q, self_collision=False).value < -0.02
    result = solve_ik(robot, contacts, com, free.q, [box], stall_iterations=8)
    assert result.converged, result.message
    assert result.iterations > 8
    assert result.min_clearance >= -1e-3
    _check_reached(robot, result, contacts)


def test_target_out_of_reach_raises_naming_the_limb():
    """A hand target far beyond the arm's length raises UnreachableContact naming the limb."""
    robot = load_robot("talos")
    contacts = [_target(robot, "left_foot"), _target(robot, "left_hand", (0.0, 0.0, 2.0))]
    for _ in range(2):  # a failed reach test is not remembered as passed
        with pytest.raises(UnreachableContact, match="left_hand"):
            solve_ik(robot, contacts, None, robot.q_reference)


def test_nan_inputs_raise_invalid_input_naming_the_field():
    """NaN in the CoM target or the initial configuration raises InvalidInput naming it."""
    robot = load_robot("talos")
    contacts = [_target(robot, "left_foot")]
    with pytest.raises(InvalidInput, match="com_target"):
        solve_ik(robot, contacts, [np.nan, 0.0, 0.9], robot.q_reference)
    q = robot.q_reference.copy()
    q[10] = np.nan
    with pytest.raises(InvalidInput, match="q_init"):
        solve_ik(robot, contacts, None, q)
    with pytest.raises(InvalidInput, match="position"):
        ContactState("left_foot", [np.nan, 0.0, 0.0], np.eye(3))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"max_iterations": 0}, "max_iterations"),
        ({"stall_iterations": 2.5}, "stall_iterations"),
        ({"position_tol": float("nan")}, "position_tol"),
        ({"rotation_tol": 0.0}, "rotation_tol"),
        ({"com_tol": float("inf")}, "com_tol"),
        ({"clearance_tol": -1e-3}, "clearance_tol"),
    ],
)
def test_bad_iteration_caps_and_tolerances_are_named(kwargs, field):
    """An iteration cap below 1 or a NaN, zero or infinite tolerance raises InvalidInput
    naming it (a NaN tolerance was accepted: no iterate could ever converge)."""
    robot = load_robot("talos")
    with pytest.raises(InvalidInput) as info:
        solve_ik(robot, [_target(robot, "left_foot")], None, robot.q_reference, **kwargs)
    assert info.value.field == field


def test_warm_start_needs_far_fewer_iterations():
    """Re-solving with the CoM moved by 13 mm from the previous solution takes few iterations."""
    robot = load_robot("talos")
    contacts = [
        _target(robot, "left_foot"),
        _target(robot, "right_foot", (0.2, 0.0, 0.1)),
        _target(robot, "right_hand", (0.3, 0.0, 0.2)),
        _target(robot, "left_hand", (0.3, 0.0, 0.2)),
    ]
    com = _com(robot, robot.q_reference) + np.array([0.05, 0.0, 0.0])
    cold = solve_ik(robot, contacts, com, robot.q_reference)
    assert cold.converged, cold.message
    warm = solve_ik(robot, contacts, com + np.array([0.013, 0.0, 0.0]), cold.q)
    assert warm.converged, warm.message
    assert warm.iterations <= 3
    assert warm.iterations * 2 <= cold.iterations


def test_failure_raises_with_the_last_configuration():
    """An unreachable CoM target raises IKNotConverged keeping q and the remaining errors."""
    robot = load_robot("talos")
    contacts = [_target(robot, "left_foot"), _target(robot, "right_foot")]
    com = _com(robot, robot.q_reference) + np.array([2.0, 0.0, 0.0])
    result = solve_ik(robot, contacts, com, robot.q_reference, max_iterations=30)
    assert not result.converged
    with pytest.raises(IKNotConverged) as info:
        solve_ik(robot, contacts, com, robot.q_reference, max_iterations=30, raise_on_failure=True)
    assert info.value.q.shape == (robot.model.nq,)
    assert info.value.errors["com"] > 0.1
    assert "left_foot.position" in info.value.errors


def test_clearance_of_an_unconverged_solve_is_the_checkers_min_clearance():
    """An IK that stops short (iteration cap, stall) reports the smallest distance of its
    last configuration exactly as CollisionChecker.min_clearance computes it (contacting
    limbs' distal shapes left out against the bodies they touch)."""
    from planner.ik import collision_checker, touched_bodies

    robot, contacts, com, free = _arm_reach()
    m = robot.model
    d = m.createData()
    pin.forwardKinematics(m, d, free.q)
    elbow = d.oMi[m.getJointId("arm_right_4_joint")].translation
    bodies = (Box([0.08, 0.08, 0.08], elbow + np.array([0.0, -0.06, 0.0]), name="obstacle"),)
    far_com = com + np.array([2.0, 0.0, 0.0])  # beyond the feet: stalls
    for target, q0, cap in ((com, robot.q_reference, 2), (far_com, free.q, 40), (com, free.q, 1)):
        result = solve_ik(robot, contacts, target, q0, bodies, max_iterations=cap)
        assert not result.converged, result.message
        checker = CollisionChecker(robot, bodies)
        ignore = touched_bodies(collision_checker(robot, bodies), tuple(contacts), 0.01)
        expect = checker.min_clearance(result.q, ignore, True, 0.05).value
        assert result.min_clearance == expect, (result.message, result.min_clearance, expect)


def test_a_set_back_sole_touches_the_rung_under_its_cop_region():
    """touched_bodies samples the CoP region: a sole centred 5 cm behind a rung (the rung
    under the ball of the foot, l_x 5 cm) touches it; 8 cm behind it does not."""
    from planner.contact import TFMLimits
    from planner.geometry import Cylinder
    from planner.ik import touched_bodies

    robot = load_robot("talos")
    rung = Cylinder(
        radius=0.02,
        length=0.5,
        position=(0.45, 0.0, 0.2),
        rotation=rotation_about("x", -np.pi / 2),
        name="rung",
    )
    checker = CollisionChecker(robot, [rung])
    lim = TFMLimits(l_x=0.05, l_y=0.05)
    for back, touched in ((0.0, True), (0.05, True), (0.08, False)):
        c = ContactState("right_foot", (0.45 - back, -0.1, 0.22), np.eye(3), lim)
        assert ("right_foot" in touched_bodies(checker, [c], 0.01)) is touched, back


@pytest.mark.skipif("daqp" not in SOLVERS, reason="daqp not supported")
def test_direct_daqp_call_equals_qpsolvers():
    """The IK's direct DAQP call returns qpsolvers' solution bit for bit (with and without
    inequality rows, active and inactive), and None where qpsolvers returns None."""
    import qpsolvers

    from planner.daqp_direct import solve_daqp

    def _daqp(P, g, G, h, lb, ub):  # the IK's call
        return solve_daqp(P, g, G, h, lb=lb, ub=ub)

    rng = np.random.default_rng(0)
    for trial in range(20):
        n, k = 12, trial % 5 * 3
        M = rng.normal(size=(n, n))
        P = M.T @ M + 1e-3 * np.eye(n)
        g = rng.normal(size=n)
        G = rng.normal(size=(k, n))
        h = rng.normal(size=k) * 0.1
        lb, ub = -0.2 * np.ones(n), 0.2 * np.ones(n)
        ref = qpsolvers.solve_qp(
            P, g, G if k else None, h if k else None, lb=lb, ub=ub, solver="daqp"
        )
        got = _daqp(P, g, G, h, lb, ub)
        assert (ref is None) == (got is None), trial
        if ref is not None:
            np.testing.assert_array_equal(got, ref)
    # infeasible: x >= 1 and x <= 0.2
    n = 3
    G, h = -np.eye(n)[:1], np.array([-1.0])
    P, g, lb, ub = np.eye(n), np.zeros(n), -0.2 * np.ones(n), 0.2 * np.ones(n)
    assert qpsolvers.solve_qp(P, g, G, h, lb=lb, ub=ub, solver="daqp") is None
    assert _daqp(P, g, G, h, lb, ub) is None


def test_restarts_from_a_configuration_seen_before_equal_cold_solves():
    """IKs restarted from one configuration (the optimizer's line search), which reuse its
    first collision search and task rows and go back to its distance bounds, return the
    same configurations, bit for bit, as the same solves with every cache cleared."""
    from planner.cli import balance_problem
    from planner.ik import clear_linearisation_caches

    scene, robot, contacts, q0, c0 = balance_problem()
    start = solve_ik(robot, contacts, c0, q0, scene.bodies)
    assert start.converged
    targets = [_com(robot, start.q) + d for d in ([0.013, 0, 0], [0, 0.01, 0])]
    cached, plain = [], []
    for t in targets * 2:
        cached.append(solve_ik(robot, contacts, t, start.q, scene.bodies))
    for t in targets * 2:
        clear_linearisation_caches()
        plain.append(solve_ik(robot, contacts, t, start.q, scene.bodies))
    for a, b in zip(cached, plain, strict=True):
        assert a.converged and b.converged
        assert a.iterations == b.iterations and a.iterations >= 1
        assert np.array_equal(a.q, b.q)
        assert a.min_clearance == b.min_clearance
