"""The wrench QP (Eq. 1-3), checked against RNEA and across solvers."""

import numpy as np
import pinocchio as pin
import pytest
import qpsolvers
from conftest import stance_at

from planner.contact import TFMLimits
from planner.exceptions import InfeasibleStance, LimbNotFound, SolverNotFound
from planner.statics import TESTED_SOLVERS, build_wrench_qp, optimize_brlv
from planner.verify import check_state


@pytest.mark.parametrize("solver", TESTED_SOLVERS)
def test_double_support_equilibrium(talos, double_support, solver):
    """The QP's wrenches hold Talos in static equilibrium (RNEA) within every limit."""
    q, contacts = double_support
    sol = optimize_brlv(talos, q, contacts, solver)
    assert sol.feasible and not sol.relaxed
    check = check_state(talos, q, contacts, sol.wrenches, sol.tau)
    assert check.base_residual_mg < 1e-6
    assert check.torque_mismatch < 1e-6
    assert check.wrench_violation < 1e-6
    assert check.brlv_max == pytest.approx(sol.brlv_max, abs=1e-9)
    assert check.ok()
    # total normal force carries the weight
    assert sol.wrenches[:, 2].sum() == pytest.approx(talos.mass * 9.81, rel=1e-3)


def _four_contact_state(robot):
    """Talos in half-sitting with hands holding where they are (a 4-contact stance)."""
    q = np.array(robot.q_reference)
    hands = TFMLimits(f0=(50, 50, 50, 10, 10, 10), f_cst=(0, 0, 50, 0, 0, 0))
    contacts = stance_at(robot, q, ["right_foot", "left_foot"]) + stance_at(
        robot, q, ["right_hand", "left_hand"], hands
    )
    return q, contacts


def test_solvers_agree(talos):
    """daqp, quadprog and osqp give the same normalised wrenches within 1e-4."""
    q, contacts = _four_contact_state(talos)
    xs = {}
    for s in TESTED_SOLVERS:
        sol = optimize_brlv(talos, q, contacts, s)
        xs[s] = sol.wrenches.ravel() / sol.qp.f_max
    for s in TESTED_SOLVERS[1:]:
        np.testing.assert_allclose(xs[s], xs["daqp"], atol=1e-4)


def test_minimum_of_the_brlv_norm(talos):
    """No feasible perturbation in the null space of Eq. 1 lowers the objective."""
    q, contacts = _four_contact_state(talos)
    sol = optimize_brlv(talos, q, contacts, "daqp")
    pb = sol.qp.problem
    x = sol.wrenches.ravel() / sol.qp.f_max

    def cost(v):
        return 0.5 * v @ pb.P @ v + pb.q @ v

    _, _, vt = np.linalg.svd(pb.A)
    null = vt[pb.A.shape[0] :]
    rng = np.random.default_rng(0)
    for _ in range(200):
        dx = null.T @ rng.normal(size=null.shape[0]) * 1e-3
        y = x + dx
        if np.all(pb.G @ y <= pb.h) and np.all(np.abs(y) <= 1):
            assert cost(y) >= cost(x) - 1e-12


def test_single_foot_off_balance_is_infeasible(talos):
    """Standing on one foot with the CoM between the feet has no equilibrium."""
    q = np.array(talos.q_reference)
    contacts = stance_at(talos, q, ["right_foot"])
    with pytest.raises(InfeasibleStance) as e:
        optimize_brlv(talos, q, contacts, "daqp")
    assert e.value.problem is not None  # the evidence is kept


def test_torque_limits_make_a_stance_infeasible_not_wrong(talos):
    """With tiny torque limits the stance is reported infeasible, with BRLV > 1."""
    from planner.robot import load_robot

    weak = load_robot("talos", torque_scale=0.02)
    q = np.array(weak.q_reference)
    contacts = stance_at(weak, q, ["right_foot", "left_foot"])
    sol = optimize_brlv(weak, q, contacts, "daqp")
    assert not sol.feasible and sol.relaxed
    assert sol.brlv_max > 1
    assert any(kind == "joint" for kind, _, _ in sol.brlv.above_one())
    # the relaxed solution still satisfies equilibrium exactly
    assert check_state(weak, q, contacts, sol.wrenches, sol.tau).base_residual_mg < 1e-6


def test_bad_input(talos, double_support):
    """Unknown solver or limb raise errors naming them."""
    q, contacts = double_support
    with pytest.raises(SolverNotFound, match="gurobi"):
        optimize_brlv(talos, q, contacts, "gurobi")
    from planner.contact import ContactState

    bad = [ContactState("tail", [0, 0, 0], np.eye(3))]
    with pytest.raises(LimbNotFound, match="tail"):
        optimize_brlv(talos, q, bad, "daqp")


def test_build_is_inspectable(talos, double_support):
    """The built QP has 6 equality rows (Eq. 1) and 12 variables for two contacts."""
    q, contacts = double_support
    qp = build_wrench_qp(talos, q, contacts)
    assert qp.problem.A.shape == (6, 12)
    assert qp.problem.P.shape == (12, 12)
    np.testing.assert_allclose(qp.problem.P, qp.problem.P.T)
    assert np.all(np.linalg.eigvalsh(qp.problem.P) > 0)


def test_g1_stance(g1):
    """G1 stands on two feet within its limits (RNEA check)."""
    q = np.array(g1.q_reference)
    d = g1.model.createData()
    pin.framesForwardKinematics(g1.model, d, q)
    contacts = stance_at(g1, q, ["right_foot", "left_foot"])
    sol = optimize_brlv(g1, q, contacts, "quadprog")
    assert check_state(g1, q, contacts, sol.wrenches, sol.tau).ok()


def _reference_build(robot, q, contacts, torque_weight, torque_limits, wrench_bounds):
    """The wrench QP's arrays built the plain way: (P, q, G, h, A, b, lb, ub)."""
    k = len(contacts)
    d = robot.model.createData()
    pin.computeJointJacobians(robot.model, d, q)
    pin.updateFramePlacements(robot.model, d)
    JT = np.hstack(
        [
            pin.getFrameJacobian(robot.model, d, robot.limb(c.limb).frame_id, pin.LOCAL).T
            for c in contacts
        ]
    )
    g = pin.computeGeneralizedGravity(robot.model, d, q)
    f_max = np.concatenate([c.limits.f_max() for c in contacts])
    D = JT * f_max
    w = 1.0 / robot.tau_max
    Dt = D[6:] * w[:, None]
    P = 2.0 * (np.eye(6 * k) + torque_weight * Dt.T @ Dt)
    qv = -2.0 * torque_weight * Dt.T @ (g[6:] * w)
    Gs, hs = [], []
    for i, c in enumerate(contacts):
        C, dd = c.limits.inequalities()
        Ci = np.zeros((C.shape[0], 6 * k))
        Ci[:, 6 * i : 6 * i + 6] = C * c.limits.f_max()
        s = np.linalg.norm(Ci, axis=1)
        Gs.append(Ci / s[:, None])
        hs.append(dd / s)
    ub = np.full(6 * k, np.inf)
    if torque_limits:
        loaded = np.any(np.abs(Dt) > 1e-12, axis=1)
        Gs += [-Dt[loaded], Dt[loaded]]
        hs += [1.0 - (g[6:] * w)[loaded], 1.0 + (g[6:] * w)[loaded]]
        ub[:] = 1.0
    if wrench_bounds is not None:
        u = np.clip(np.asarray(wrench_bounds, dtype=float), 0.0, 1.0)
        if not torque_limits:
            u = np.where(u < 1.0 - 1e-9, u, np.inf)
        ub = np.minimum(ub, np.repeat(u, 6))
    lb = None
    if np.any(np.isfinite(ub)):
        ub = np.where(np.isfinite(ub), ub, 1e6)
        lb = -ub
    else:
        ub = None
    m_g = robot.mass * 9.81
    return P, qv, np.vstack(Gs), np.concatenate(hs), D[:6] / m_g, g[:6] / m_g, lb, ub


@pytest.mark.parametrize("torque_limits", [True, False])
@pytest.mark.parametrize("bounds", [None, (1.0, 0.4, 0.0, 1.0)])
@pytest.mark.parametrize("weight", [1.0, 0.7])
def test_build_equals_the_plain_construction(talos, torque_limits, bounds, weight):
    """build_wrench_qp (cached Eq. 3 rows, in-place assembly) equals the plain construction
    to 1e-12 (P, q, G, h, A, b, lb, ub)."""
    q, contacts = _four_contact_state(talos)
    q = q.copy()
    q[7:] += 0.05 * np.random.default_rng(1).normal(size=len(q) - 7)
    qp = build_wrench_qp(
        talos,
        q,
        contacts,
        torque_weight=weight,
        torque_limits=torque_limits,
        wrench_bounds=bounds,
    )
    pb = qp.problem
    want = _reference_build(talos, q, contacts, weight, torque_limits, bounds)
    for name, got, ref in zip("P q G h A b lb ub".split(), pb.unpack_as_dense(), want, strict=True):
        if ref is None:
            assert got is None, name
        else:
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("torque_limits", [True, False])
def test_direct_daqp_call_equals_qpsolvers(talos, torque_limits):
    """The direct DAQP call returns qpsolvers' x bit for bit (with and without box bounds,
    and None for both when the QP is infeasible); daqp is a required dependency."""
    from planner.daqp_direct import solve_daqp_problem as _daqp

    q, contacts = _four_contact_state(talos)
    rng = np.random.default_rng(2)
    for _ in range(5):
        qk = q.copy()
        qk[7:] += 0.05 * rng.normal(size=len(q) - 7)
        pb = build_wrench_qp(talos, qk, contacts, torque_limits=torque_limits).problem
        assert (pb.lb is None) == (not torque_limits)
        ref = qpsolvers.solve_problem(pb, solver="daqp")
        assert ref.found
        np.testing.assert_array_equal(_daqp(pb), ref.x)
    q1 = np.array(talos.q_reference)
    pb = build_wrench_qp(talos, q1, stance_at(talos, q1, ["right_foot"])).problem
    assert not qpsolvers.solve_problem(pb, solver="daqp").found
    assert _daqp(pb) is None


def test_kept_contact_blocks_follow_the_contacts(talos, double_support):
    """The Eq. 3 rows kept per contact tuple are those of the contacts given: same contacts,
    same arrays; other limits on the same limbs, other rows; [G; A] is stacked for DAQP."""
    from dataclasses import replace

    q, contacts = double_support
    first = build_wrench_qp(talos, q, contacts)
    again = build_wrench_qp(talos, q, list(contacts))
    np.testing.assert_array_equal(again.problem.G, first.problem.G)
    loose = TFMLimits(mu_xy=0.8, l_x=0.1)
    other = [replace(c, limits=loose) for c in contacts]
    qp = build_wrench_qp(talos, q, other)
    want = _reference_build(talos, q, other, 1.0, True, None)
    np.testing.assert_allclose(qp.problem.G, want[2], rtol=0, atol=1e-12)
    assert not np.allclose(qp.problem.G, first.problem.G)
    np.testing.assert_array_equal(qp.stacked, np.vstack((qp.problem.G, qp.problem.A)))
    assert np.shares_memory(qp.stacked, qp.problem.G)


def test_brlv_element_names_match_the_elements(talos):
    """``BRLV.element_names`` names ``elements`` in order: the elements above 1 under those
    names are exactly :meth:`BRLV.above_one`'s."""
    from planner.robot import load_robot

    weak = load_robot("talos", torque_scale=0.02)
    q = np.array(weak.q_reference)
    b = optimize_brlv(weak, q, stance_at(weak, q, ["right_foot", "left_foot"]), "daqp").brlv
    assert len(b.element_names) == len(b.elements) == weak.nu + 6 * len(b.limbs)
    over = {n: v for n, v in zip(b.element_names, b.elements, strict=True) if abs(v) > 1 + 1e-6}
    expected = {(n if k == "joint" else f"{k}.{n}"): v for k, n, v in b.above_one()}
    assert over == expected and over
