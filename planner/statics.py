"""The wrench QP ``optimize_brlv`` (paper, Section III-A-2, Eq. 1-3).

Given a fixed configuration ``q`` and contacts, find contact wrenches that hold the robot in
static equilibrium and minimise the quadratic BRLV norm:

    minimise    |x|^2 + w_tau |tau(x) / tau_max|^2          (x = F / F_max, normalised)
    subject to  floating-base rows of tau_full = g(q) - J^T F are zero      (Eq. 1)
                -tau_max <= tau = g_a(q) - J_a^T F <= tau_max              (Eq. 2)
                -(M- F_i + F0_i) <= F_i <= M+ F_i + F0_i   for every contact (Eq. 3)
                -1 <= x <= 1                                               (Eq. 5, forces)

``J`` stacks the contact frames' Jacobians in their LOCAL frames, so each ``F_i`` is the
wrench of the environment on the robot in contact frame ``i`` [N, N m]; ``g`` is the
generalised gravity [N, N m]; the subscript ``a`` selects actuated joints. The Eq. 1 rows are
the Newton-Euler equations of the floating base, equivalent to the paper's grasp-matrix form.

The variables are the wrenches normalised by ``F_max`` (better conditioned; BRLV force
elements are the variables themselves). Bounding them by 1 is an addition to the paper: the
QP then finds a BRLV-feasible distribution whenever one exists, instead of hoping that the
unconstrained minimiser of the norm has no element above 1.

When that QP is infeasible the stance is *not* returned as a solution: the result says
``feasible=False`` and carries the minimiser of the relaxed problem (Eq. 1 and 3 only), whose
BRLV shows which limits are exceeded and by how much (the "failure BRLV" used by the CoM update
and by backtracking). If even the relaxed problem has no solution, ``InfeasibleStance`` is
raised. Every solution is checked independently of the solver's status: equality residual
below ``1e-6 m g`` and inequality violation below ``1e-6`` (normalised units).
"""

from __future__ import annotations

import time
import warnings
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import qpsolvers
import scipy.sparse

from planner.brlv import BRLV, compute_brlv
from planner.contact import ContactState
from planner.daqp_direct import solve_daqp_problem
from planner.exceptions import InfeasibleStance, InvalidInput, NoSolutionFound, SolverNotFound
from planner.robot import GRAVITY, Robot

#: Solvers tested with this problem; any other installed qpsolvers backend may be named.
TESTED_SOLVERS = ("daqp", "quadprog", "osqp")
EQ_TOL = 1e-6  # times m g [N]
INEQ_TOL = 1e-6  # normalised units

_SOLVER_OPTIONS = {
    # OSQP's defaults (1e-3) are far too loose for equilibrium checks; polishing recovers an
    # active-set-accurate solution.
    "osqp": {
        "eps_abs": 1e-10,
        "eps_rel": 1e-10,
        "polishing": True,
        "max_iter": 200000,
        "verbose": False,
    },
    "proxqp": {"eps_abs": 1e-10},
    "clarabel": {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10},
}


def check_solver(solver: str) -> str:
    """Return ``solver`` if qpsolvers has it installed, else raise ``SolverNotFound``."""
    if not isinstance(solver, str) or solver not in qpsolvers.available_solvers:
        raise SolverNotFound(str(solver), qpsolvers.available_solvers)
    return solver


@dataclass(frozen=True)
class WrenchQP:
    """The built wrench QP and what is needed to interpret and check its solution.

    Attributes:
        problem: the QP over normalised wrenches ``x = F / F_max``, shape (6k,).
        f_max: normalisers [N, N m], shape (6k,).
        g_base: floating-base gravity wrench [N, N m], shape (6,): Eq. 1 is
            ``A_base @ F = g_base``.
        A_base: floating-base rows of ``J^T`` [-, m], shape (6, 6k).
        g_act: actuated gravity torques [N m], shape (nu,).
        JT_act: actuated rows of ``J^T``, shape (nu, 6k): ``tau = g_act - JT_act @ F``.
        contacts: the contacts in variable order.
        torque_limits: whether Eq. 2 and the BRLV bound are in the problem.
        jacobians: contact Jacobians (LOCAL), shape (k, 6, nv).
        stacked: ``[G; A]`` of ``problem`` as one array (``G`` and ``A`` are its views), for
            the direct DAQP call; ``None`` if not built that way.
    """

    problem: qpsolvers.Problem
    f_max: np.ndarray
    g_base: np.ndarray
    A_base: np.ndarray
    g_act: np.ndarray
    JT_act: np.ndarray
    contacts: tuple[ContactState, ...]
    torque_limits: bool
    jacobians: np.ndarray
    stacked: np.ndarray | None = None


@dataclass(frozen=True)
class WrenchSolution:
    """Contact wrenches of a static robot state and their BRLV.

    Attributes:
        wrenches: contact wrenches [N, N m], shape (k, 6), each in its contact frame.
        tau: actuated joint torques ``g(q) - J^T F`` [N m], shape (nu,).
        brlv: the state's BRLV.
        feasible: the fully constrained QP was solved and ``max |BRLV| <= 1``.
        relaxed: the torque limits and BRLV bounds were dropped to obtain ``wrenches``.
        solver: the QP solver used.
        eq_residual: floating-base equilibrium residual [N, N m] (max abs).
        violation: largest violation of the problem's inequalities [normalised].
        solve_time: wall time of the QP solve(s) [s].
        qp: the problem that produced ``wrenches``.
    """

    wrenches: np.ndarray
    tau: np.ndarray
    brlv: BRLV
    feasible: bool
    relaxed: bool
    solver: str
    eq_residual: float
    violation: float
    solve_time: float
    qp: WrenchQP

    @property
    def brlv_max(self) -> float:
        return self.brlv.max_abs

    def __repr__(self) -> str:
        return (
            f"WrenchSolution(feasible={self.feasible}, relaxed={self.relaxed}, "
            f"brlv_max={self.brlv_max:.4f}, solver={self.solver!r})"
        )


def contact_jacobians(robot: Robot, q: np.ndarray, contacts: Sequence[ContactState], data=None):
    """LOCAL Jacobians of the contacts' frames, shape (k, 6, nv); runs forward kinematics."""
    model = robot.model
    data = data if data is not None else robot.data  # scratch, not thread-safe
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    return np.array(
        [
            pin.getFrameJacobian(model, data, robot.limb(c.limb).frame_id, pin.LOCAL)
            for c in contacts
        ]
    ).reshape(len(contacts), 6, model.nv)


def build_wrench_qp(
    robot: Robot,
    q: np.ndarray,
    contacts: Sequence[ContactState],
    *,
    torque_weight: float = 1.0,
    torque_limits: bool = True,
    data=None,
    jacobians: np.ndarray | None = None,
    generalized_force: np.ndarray | None = None,
    wrench_bounds: np.ndarray | None = None,
) -> WrenchQP:
    """Build the wrench QP at configuration ``q`` (module docstring) without solving it.

    Args:
        robot: robot profile.
        q: Pinocchio configuration, shape (nq,).
        contacts: contacts holding the robot (at least one, distinct limbs).
        torque_weight: weight of the normalised torques in the objective [-].
        torque_limits: include Eq. 2 and the BRLV bound ``|x| <= 1``.
        data: optional Pinocchio data to reuse.
        jacobians: optional precomputed LOCAL contact Jacobians (k, 6, nv).
        generalized_force: the generalised force the contacts must balance [N, N m], shape
            (nv,); default the gravity ``g(q)`` (statics). The connector passes the inverse
            dynamics ``rnea(q, dq, ddq) = M ddq + h`` for motions.
        wrench_bounds: optional per-contact bound ``u_i`` in [0, 1], shape (k,):
            ``|F_i / F_max_i| <= u_i`` (applied also without torque limits, where only bounds
            below 1 are kept), e.g. to ramp a contact's load in or out during a motion.
    """
    q = robot.check_configuration(q)
    _check_contacts(robot, contacts)
    model = robot.model
    data = data if data is not None else robot.data  # scratch, not thread-safe
    k = len(contacts)
    J = contact_jacobians(robot, q, contacts, data) if jacobians is None else jacobians
    if generalized_force is None:
        g = pin.computeGeneralizedGravity(model, data, q)
    else:
        g = np.asarray(generalized_force, dtype=float)
        if g.shape != (model.nv,) or not np.all(np.isfinite(g)):
            raise InvalidInput("generalized_force", g.shape, f"expected finite ({model.nv},)")
    JT = J.transpose(2, 0, 1).reshape(model.nv, 6 * k)  # (nv, 6k): column block i = J_i^T
    blocks = _contact_blocks(contacts)
    f_max = blocks.f_max
    D = JT * f_max  # maps x to J^T F
    A_base, g_base = JT[:6], g[:6]
    JT_act, g_act = JT[6:], g[6:]
    w = 1.0 / robot.tau_max
    Dt = D[6:] * w[:, None]  # normalised torque map: tau/tau_max = g_act*w - Dt x
    P, qv = _objective(Dt, g_act * w, torque_weight)
    GA, h = _inequalities(blocks, Dt, g_act * w, torque_limits)
    G, A = GA[: len(h)], GA[len(h) :]
    scale_eq = 1.0 / (robot.mass * GRAVITY)
    np.multiply(D[:6], scale_eq, out=A)  # Eq. 1 in units of m g
    lb, ub = _box(k, torque_limits, wrench_bounds)
    problem = qpsolvers.Problem(P=P, q=qv, G=G, h=h, A=A, b=g_base * scale_eq, lb=lb, ub=ub)
    return WrenchQP(
        problem, f_max, g_base, A_base, g_act, JT_act, tuple(contacts), torque_limits, J, GA
    )


@dataclass(frozen=True)
class _ContactBlocks:
    """What the wrench QP takes from its contacts alone, read-only: ``f_max`` (6k,) [N, N m],
    Eq. 3 as ``G x <= h`` in the normalised wrenches (rows of
    :attr:`TFMLimits.normalised_inequalities` on the diagonal), ``G`` (m, 6k), ``h`` (m,)."""

    contacts: tuple[ContactState, ...]
    f_max: np.ndarray
    G: np.ndarray
    h: np.ndarray


_BLOCKS: OrderedDict = OrderedDict()


def _contact_blocks(contacts: Sequence[ContactState]) -> _ContactBlocks:
    """The :class:`_ContactBlocks` of ``contacts``, kept for the last few contact tuples.

    Keyed by the contacts' identities (``ContactState`` and its limits are frozen, their
    arrays read-only) and checked with ``is`` against the kept contacts, as
    :func:`planner.ik.collision_checker` does: the optimizer solves ~34 QPs on one stance.
    """
    key = tuple(id(c) for c in contacts)
    hit = _BLOCKS.get(key)
    if hit is not None and all(a is b for a, b in zip(hit.contacts, contacts, strict=True)):
        _BLOCKS.move_to_end(key)
        return hit
    rows = [c.limits.normalised_inequalities for c in contacts]
    G = np.zeros((sum(len(d) for _, d in rows), 6 * len(contacts)))
    start = 0
    for i, (Cn, dn) in enumerate(rows):
        G[start : start + len(dn), 6 * i : 6 * i + 6] = Cn
        start += len(dn)
    out = _ContactBlocks(
        tuple(contacts),
        np.concatenate([c.limits.f_max_readonly for c in contacts]),
        G,
        np.concatenate([dn for _, dn in rows]),
    )
    for arr in (out.f_max, out.G, out.h):
        arr.setflags(write=False)
    _BLOCKS[key] = out
    while len(_BLOCKS) > 16:
        _BLOCKS.popitem(last=False)
    return out


def _check_contacts(robot: Robot, contacts: Sequence[ContactState]) -> None:
    """Raise ``InvalidInput`` (none, or a limb twice) or ``LimbNotFound``."""
    if not contacts:
        raise InvalidInput("contacts", contacts, "at least one contact is needed")
    limbs = [c.limb for c in contacts]
    if len(set(limbs)) != len(limbs):
        raise InvalidInput("contacts", limbs, "each limb may have one contact only")
    for c in contacts:
        robot.limb(c.limb)  # raises LimbNotFound


def _objective(Dt: np.ndarray, tau_g: np.ndarray, torque_weight: float):
    """``P = 2 (I + w Dt^T Dt)`` (6k, 6k) and ``q = -2 w Dt^T tau_g`` (6k,) of the QP [-].

    ``Dt`` (nu, 6k) maps the normalised wrenches to normalised torques, ``tau_g`` (nu,) is
    the normalised gravity torque. The identity is added in place on the diagonal: the same
    values as ``2.0 * (np.eye(n) + M)`` (adding 0.0 elsewhere is exact).
    """
    M = torque_weight * Dt.T @ Dt
    n = M.shape[0]
    M.flat[:: n + 1] += 1.0
    M *= 2.0
    return M, -2.0 * torque_weight * Dt.T @ tau_g


def _inequalities(
    blocks: _ContactBlocks, Dt: np.ndarray, tau_g: np.ndarray, torque_limits: bool
) -> tuple[np.ndarray, np.ndarray]:
    """``G x <= h`` [-]: Eq. 3 of every contact (``blocks``), then, with ``torque_limits``,
    Eq. 2 as ``-Dt x <= 1 - tau_g`` and ``Dt x <= 1 + tau_g`` for the joints some contact
    loads (the others have a constant torque, checked after the solve).

    Returns:
        ``GA`` (m + 6, 6k): ``G`` then 6 rows left for the caller's Eq. 1 matrix ``A``, so
        that DAQP gets ``[G; A]`` without a copy; ``h`` (m,).
    """
    row = len(blocks.h)
    loaded = np.abs(Dt).max(axis=1) > 1e-12 if torque_limits else np.zeros(0, bool)
    n_tau = int(np.count_nonzero(loaded))
    GA = np.empty((row + 2 * n_tau + 6, Dt.shape[1]))
    h = np.empty(row + 2 * n_tau)
    GA[:row] = blocks.G
    h[:row] = blocks.h
    if n_tau:
        Dl, tl = Dt[loaded], tau_g[loaded]
        np.negative(Dl, out=GA[row : row + n_tau])
        GA[row + n_tau : row + 2 * n_tau] = Dl
        np.subtract(1.0, tl, out=h[row : row + n_tau])
        np.add(1.0, tl, out=h[row + n_tau :])
    return GA, h


def _box(k: int, torque_limits: bool, wrench_bounds: np.ndarray | None):
    """Box bounds ``(lb, ub)`` (6k,) [-] of the normalised wrenches, or ``(None, None)``."""
    if wrench_bounds is None:  # the common case: the values of the general path below
        if not torque_limits:
            return None, None
        ub = np.ones(6 * k)
        return -ub, ub
    ub = np.full(6 * k, 1.0 if torque_limits else np.inf)
    u = np.clip(np.asarray(wrench_bounds, dtype=float).reshape(k), 0.0, 1.0)
    if not torque_limits:
        u = np.where(u < 1.0 - 1e-9, u, np.inf)
    ub = np.minimum(ub, np.repeat(u, 6))
    if not np.any(np.isfinite(ub)):
        return None, None
    ub = np.where(np.isfinite(ub), ub, 1e6)  # solvers want finite boxes
    return -ub, ub


_SPARSE_SOLVERS = ("osqp", "scs", "clarabel", "piqp", "highs", "qpalm")


def _sparse(problem: qpsolvers.Problem) -> qpsolvers.Problem:
    csc = scipy.sparse.csc_matrix
    return qpsolvers.Problem(
        csc(problem.P),
        problem.q,
        csc(problem.G),
        problem.h,
        csc(problem.A),
        problem.b,
        problem.lb,
        problem.ub,
    )


def _solve(qp: WrenchQP, solver: str) -> tuple[np.ndarray | None, float]:
    opts = _SOLVER_OPTIONS.get(solver, {})
    t0 = time.perf_counter()
    try:
        if solver == "daqp":
            x = solve_daqp_problem(qp.problem, qp.stacked)
        else:
            problem = _sparse(qp.problem) if solver in _SPARSE_SOLVERS else qp.problem
            with warnings.catch_warnings():  # osqp's pending change of a default, not ours
                warnings.simplefilter("ignore", PendingDeprecationWarning)
                sol = qpsolvers.solve_problem(problem, solver=solver, **opts)
            x = sol.x if sol.found else None
    except Exception:  # a backend error is a failed solve; the caller decides what it means
        x = None
    return x, time.perf_counter() - t0


def _violation(problem: qpsolvers.Problem, x: np.ndarray) -> float:
    v = float((problem.G @ x - problem.h).max())
    if problem.lb is not None:
        v = max(v, float((problem.lb - x).max()), float((x - problem.ub).max()))
    return v


def _check(qp: WrenchQP, x: np.ndarray | None, robot: Robot) -> tuple[bool, float, float]:
    """Independent residual checks of a candidate solution: (ok, eq residual [N], violation)."""
    if x is None or not np.isfinite(x).all():
        return False, np.inf, np.inf
    F = x * qp.f_max
    eq = float(np.abs(qp.A_base @ F - qp.g_base).max())
    viol = _violation(qp.problem, x)
    ok = eq <= EQ_TOL * robot.mass * GRAVITY and viol <= INEQ_TOL
    return ok, eq, viol


def solve_wrench_qp(qp: WrenchQP, solver: str, robot: Robot):
    """Solve a built wrench QP and check it independently of the solver's status.

    Returns:
        ``(x, eq_residual, violation, solve_time)``: ``x`` the normalised wrenches, or ``None``
        when the solve failed or its equilibrium residual exceeds ``1e-6 m g`` [N] or its
        inequality violation ``1e-6`` (normalised); the residuals of the candidate; [s].
    """
    x, t = _solve(qp, solver)
    ok, eq, viol = _check(qp, x, robot)
    return (x if ok else None), eq, viol, t


def optimize_brlv(
    robot: Robot,
    q: np.ndarray,
    contacts: Sequence[ContactState],
    solver: str = "daqp",
    *,
    torque_weight: float = 1.0,
    relax: bool = True,
    data=None,
    jacobians: np.ndarray | None = None,
    generalized_force: np.ndarray | None = None,
    wrench_bounds: np.ndarray | None = None,
) -> WrenchSolution:
    """Contact wrenches minimising the BRLV norm at fixed ``q`` (paper's ``optimize_brlv``).

    Args:
        robot: robot profile.
        q: Pinocchio configuration, shape (nq,).
        contacts: contacts holding the robot.
        solver: qpsolvers backend, named explicitly (``"daqp"``, ``"quadprog"``, ``"osqp"``).
        torque_weight: weight of the normalised torques in the objective.
        relax: when the fully constrained QP is infeasible, return the relaxed minimiser with
            ``feasible=False`` instead of raising.
        data: optional Pinocchio data to reuse.
        jacobians: optional precomputed LOCAL contact Jacobians (k, 6, nv).
        generalized_force, wrench_bounds: see :func:`build_wrench_qp` (the connector passes
            the inverse dynamics of a motion and the load hand-over bounds).

    Raises:
        SolverNotFound: ``solver`` is not installed.
        InfeasibleStance: no wrenches satisfy equilibrium and the contact limits (or the full
            problem is infeasible and ``relax`` is False).
    """
    check_solver(solver)
    extra = {"generalized_force": generalized_force, "wrench_bounds": wrench_bounds}
    qp = build_wrench_qp(
        robot,
        q,
        contacts,
        torque_weight=torque_weight,
        torque_limits=True,
        data=data,
        jacobians=jacobians,
        **extra,
    )
    x, t = _solve(qp, solver)
    ok, eq, viol = _check(qp, x, robot)
    relaxed = False
    if not ok:
        if not relax:
            raise InfeasibleStance(
                f"no wrenches within the torque and BRLV limits (solver {solver}, eq residual "
                f"{eq:.3g} N, violation {viol:.3g})",
                qp.problem,
                x,
            )
        qp = build_wrench_qp(
            robot,
            q,
            contacts,
            torque_weight=torque_weight,
            torque_limits=False,
            data=data,
            jacobians=qp.jacobians,
            **extra,
        )
        x, t2 = _solve(qp, solver)
        t += t2
        ok2, eq, viol = _check(qp, x, robot)
        if not ok2:
            raise InfeasibleStance(
                f"no contact wrenches hold the robot in static equilibrium within the contact "
                f"limits (solver {solver}, eq residual {eq:.3g} N, violation {viol:.3g})",
                qp.problem,
                x,
            )
        relaxed = True
    F = x * qp.f_max
    tau = qp.g_act - qp.JT_act @ F
    brlv = compute_brlv(robot, tau, contacts, F.reshape(-1, 6))
    feasible = (not relaxed) and brlv.feasible(tol=INEQ_TOL)
    wrenches = F.reshape(-1, 6)
    wrenches.setflags(write=False)
    tau.setflags(write=False)
    return WrenchSolution(wrenches, tau, brlv, feasible, relaxed, solver, eq, viol, t, qp)


__all__ = [
    "TESTED_SOLVERS",
    "NoSolutionFound",
    "WrenchQP",
    "WrenchSolution",
    "build_wrench_qp",
    "check_solver",
    "contact_jacobians",
    "optimize_brlv",
    "solve_wrench_qp",
]
