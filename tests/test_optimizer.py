"""The robot-state optimizer (Algorithm 1) on the paper's ladder-balance experiment."""

import numpy as np
import pytest

from planner.cli import balance_problem
from planner.contact import ContactState
from planner.exceptions import InvalidInput, SolverNotFound, UnreachableContact
from planner.optimizer import OptimizerConfig, optimize_robot_state
from planner.verify import check_state


@pytest.fixture(scope="module")
def balance():
    scene, robot, contacts, q0, c0 = balance_problem()
    result = optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0)
    return scene, robot, contacts, q0, c0, result


def test_balance_starts_infeasible_and_becomes_feasible(balance):
    """Fig. 3: infeasible at iteration 0 (BRLV > 1), feasible within a few iterations."""
    *_, result = balance
    first = result.history[0]
    assert not first.feasible and first.brlv_max > 1.0 and first.above_one
    assert result.feasible
    assert result.first_feasible_iteration is not None
    assert result.first_feasible_iteration <= 5


def test_balance_ends_with_a_lower_brlv_norm(balance):
    """The returned state's BRLV norm is below iteration 0's and below the first feasible one."""
    *_, result = balance
    first_feasible = next(h for h in result.history if h.feasible)
    assert result.state.brlv.norm < result.history[0].brlv_norm
    assert result.state.brlv.norm < first_feasible.brlv_norm
    assert result.state.brlv_max <= 1.0 + 1e-6


def test_balance_state_passes_independent_checks(balance):
    """RNEA equilibrium within 1e-6 m g, torques, Eq. 3, contact poses 1 mm / 1 deg, |BRLV| <= 1."""
    _, robot, contacts, *_, result = balance
    s = result.state
    check = check_state(robot, s.q, s.contacts, s.wrenches, s.tau)
    assert check.base_residual_mg < 1e-6
    assert check.torque_mismatch < 1e-6
    assert check.torque_ratio <= 1.0 + 1e-6
    assert check.wrench_violation <= 1e-6
    assert check.position_error < 1e-3 and check.rotation_error < np.deg2rad(1.0)
    assert check.ok()
    assert [c.limb for c in s.contacts] == [c.limb for c in contacts]


def test_balance_state_is_collision_free_in_pybullet(balance):
    """PyBullet's mesh distances (independent of the planner's hulls) show no penetration of
    the scene or of the robot itself."""
    from planner.collision import srdf_disabled_pairs
    from planner.pybullet_world import PyBulletWorld

    scene, robot, _, *_, result = balance
    with PyBulletWorld(robot, scene.bodies) as world:
        # the contacting hands and foot touch their rail and tread; check everything else
        distal = ["right_sole_link", "gripper_left_base_link", "gripper_right_base_link"]
        prox = world.closest_distance(result.state.q, exclude_links=distal)
        # every link pair except those the robot's SRDF declares adjacent or never colliding
        own = world.self_collision_distance(
            result.state.q, exclude_pairs=[tuple(p) for p in srdf_disabled_pairs(robot)]
        )
    assert prox.distance > -2e-3, prox
    assert own.distance > -2e-3, own


def test_history_records_the_com_path(balance):
    """Each iteration's CoM moves at most the 13 mm step (plus the IK tolerance)."""
    *_, result = balance
    coms = np.array([h.com for h in result.history])
    steps = np.linalg.norm(np.diff(coms[:, :2], axis=0), axis=1)
    assert np.all(steps <= 0.013 + 2e-3)


def test_deterministic(balance):
    """The same problem gives the same result, bit for bit."""
    scene, robot, contacts, q0, c0, result = balance
    again = optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0)
    np.testing.assert_array_equal(again.state.q, result.state.q)
    assert again.iterations == result.iterations


def test_solvers_give_the_same_balance(balance):
    """quadprog inside Algorithm 1 reaches the same final max|BRLV| as daqp."""
    scene, robot, contacts, q0, c0, result = balance
    other = optimize_robot_state(
        robot, contacts, q0, scene.bodies, com_init=c0, config=OptimizerConfig(solver="quadprog")
    )
    assert other.feasible
    assert other.state.brlv_max == pytest.approx(result.state.brlv_max, abs=1e-4)


def test_bad_input(balance):
    """NaN CoM target, unknown solver and unreachable contacts raise errors naming them."""
    scene, robot, contacts, q0, _, _ = balance
    with pytest.raises(InvalidInput, match="com_init"):
        optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=[np.nan, 0, 1])
    with pytest.raises(SolverNotFound, match="cplex"):
        OptimizerConfig(solver="cplex")
    far = ContactState("left_hand", [3.0, 0.0, 1.0], np.eye(3), contacts[1].limits)
    with pytest.raises(UnreachableContact, match="left_hand"):
        optimize_robot_state(robot, [contacts[0], contacts[1], far], q0, scene.bodies)
    q = np.array(q0)
    q[12] = np.nan
    with pytest.raises(InvalidInput, match="q_init"):
        optimize_robot_state(robot, contacts, q, scene.bodies)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"patience": -1}, "patience"),
        ({"max_iterations": 2.5}, "max_iterations"),
        ({"max_halvings": True}, "max_halvings"),
        ({"ik_max_iterations": 0}, "ik_max_iterations"),
        ({"fd_step": float("nan")}, "fd_step"),
        ({"fd_fallback": "no"}, "fd_fallback"),
    ],
)
def test_config_names_bad_fields(kwargs, field):
    """Negative, fractional, boolean-for-integer, NaN and wrong-type settings raise
    InvalidInput naming the field when the config is made."""
    with pytest.raises(InvalidInput) as info:
        OptimizerConfig(**kwargs)
    assert info.value.field == field


def test_free_limb_is_held_where_it_was(balance):
    """The limb without contact (left foot) stays within 5 mm / 1 deg of its starting pose."""
    import pinocchio as pin

    _, robot, _, q0, _, result = balance
    d = robot.model.createData()
    fid = robot.limb("left_foot").frame_id
    pin.framesForwardKinematics(robot.model, d, q0)
    start = d.oMf[fid].copy()
    pin.framesForwardKinematics(robot.model, d, result.state.q)
    moved = start.actInv(d.oMf[fid])
    assert np.linalg.norm(moved.translation) < 5e-3
    assert np.linalg.norm(pin.log3(moved.rotation)) < np.deg2rad(1.0)


def test_balance_table_is_unchanged(balance):
    """The ladder balance's table (README, issue 2): 18 iterations, 52 evaluations, iteration
    0 infeasible, feasible from iteration 2, max|BRLV| 1.000, BRLV norm 2.560 (the speed-ups
    of the IK, collision and wrench QP must not change it; the numbers changed last when the
    tread footholds' CoP range was clipped to the tread, l_x 5 -> 3.5 cm)."""
    *_, result = balance
    assert (result.iterations, result.evaluations) == (18, 52)
    assert not result.history[0].feasible and result.first_feasible_iteration == 2
    assert round(result.state.brlv_max, 3) == 1.0
    assert round(result.state.brlv.norm, 3) == 2.560


def test_cached_brlv_values_equal_the_plain_formulas(balance):
    """merit, max|BRLV|, the norm and the stacked elements (computed once per BRLV) equal
    their plain definitions exactly, and the BRLV arrays are read-only."""
    from planner.optimizer import merit

    *_, result = balance
    b = result.state.brlv
    parts = [b.tau_all]
    for lb in b.limbs.values():
        parts += [lb.f, lb.n]
    allv = np.concatenate(parts)
    np.testing.assert_array_equal(b.elements, allv)
    assert b.max_abs == float(np.max(np.abs(allv)))
    s = float(b.tau_all @ b.tau_all) + sum(
        float(lb.f @ lb.f + lb.n @ lb.n) for lb in b.limbs.values()
    )
    assert b.norm == float(np.sqrt(s))
    over = np.maximum(np.abs(allv) - 1.0, 0.0)
    assert merit(b, 1e4) == float(b.norm**2 + 1e4 * over @ over)
    for arr in [b.tau_all, b.elements] + [
        a for lb in b.limbs.values() for a in (lb.tau, lb.f, lb.n)
    ]:
        assert not arr.flags.writeable


def test_pseudo_inverse_equals_numpy_pinv():
    """brlv.pseudo_inverse returns np.linalg.pinv's values bit for bit (full rank, rank
    deficient, wide and tall)."""
    from planner.brlv import pseudo_inverse

    rng = np.random.default_rng(3)
    mats = [rng.normal(size=(6, 6)), rng.normal(size=(9, 6)), rng.normal(size=(6, 9))]
    low = rng.normal(size=(9, 2)) @ rng.normal(size=(2, 6))  # rank 2
    mats += [low, np.eye(6)[:, :5] * [1, 1e-9, 1, 1, 1], np.zeros((6, 6))]
    for a in mats:
        np.testing.assert_array_equal(pseudo_inverse(a, 1e-6), np.linalg.pinv(a, rcond=1e-6))
