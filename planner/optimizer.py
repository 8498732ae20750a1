"""The robot-state optimizer (paper, Algorithm 1, Section III-A).

Repeat until the loop limit, or until the state is feasible and the CoM update has converged:

1. ``inverse_kinematics(c, x_i, R_i)``: a configuration that puts the contact frames on their
   targets with the centre of mass horizontally at ``c`` (:func:`planner.ik.solve_ik`);
2. ``optimize_brlv``: wrenches minimising the BRLV norm at that configuration
   (:func:`planner.statics.optimize_brlv`);
3. ``calc_cog_to_reduce_brlv``: a horizontal CoM step from the BRLV (Eq. 6-7,
   :func:`com_step`).

The best feasible state (smallest ``max |BRLV|``) is returned; when no iteration is feasible
the result says so and holds the least-loaded state seen. The history keeps, per iteration,
the BRLV norm, ``max |BRLV|`` and the elements above 1.0 (the paper's Fig. 3).

Deliberate additions to the paper, each documented at its place: Eq. 6 takes moment arms
about the current CoM (so the step does not depend on the world origin); the step is clipped
to ``max_step`` (13 mm, as in the authors' code) and accepted only if it lowers a merit (a
backtracking line search, with a finite-difference direction as fallback when Eq. 6-7 does not
descend); if the stance cannot be held at all (the CoM outside the support), the CoM is
stepped toward the contacts' centroid. The wrench QP bounds every BRLV element by 1
(:mod:`planner.statics`), so that feasibility is found whenever it exists at a posture.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from planner.brlv import brlv_wrenches
from planner.checks import check_integer, is_real
from planner.contact import ContactState
from planner.exceptions import InfeasibleStance, InvalidInput
from planner.geometry import Body
from planner.ik import solve_ik
from planner.robot import Robot
from planner.state import RobotState
from planner.statics import WrenchSolution, check_solver, optimize_brlv


@dataclass(frozen=True)
class OptimizerConfig:
    """Parameters of Algorithm 1.

    Attributes:
        solver: QP solver for the wrench QP (named explicitly).
        gamma: gain of the torque term in Eq. 7 [-] (paper: 1.0).
        com_gain: length scale turning the Eq. 6 sum of normalised loads into a CoM step [m].
        max_step: largest CoM step per iteration [m] (authors: 13 mm).
        max_iterations: loop limit (authors: 150 standalone, 20 inside the sequencer).
        min_step: CoM step below which the update has converged [m].
        patience: stop once feasible and the merit has not fallen by a fraction
            ``min_improvement`` for this many iterations.
        min_improvement: see ``patience`` [-].
        torque_weight: weight of normalised torques in the QP objective [-].
        ik_max_iterations: iteration cap of each IK call.
        ik_solver: QP solver of the IK steps.
        max_halvings: line search: times a rejected CoM step is halved before giving up.
        free_limb_hold: weight (relative to the contacts) of a soft IK task keeping each limb
            without contact at its pose in ``q_init``, so a released limb does not drift; 0
            turns it off.
        violation_penalty: weight of BRLV elements above 1 in the line-search merit.
        fd_fallback: when the Eq. 6-7 step does not lower the merit, line-search along a
            finite-difference gradient of the merit in the CoM's (x, y) instead.
        fd_step: finite-difference step [m].
        scan_step: support scan: when no step lowers the merit and no feasible state was
            found yet, the CoM target walks from the current CoM toward the contacts'
            capacity-weighted centre (:func:`support_point`) by this much per evaluation [m],
            each IK warm-started by the previous one, until a state is feasible; the loop
            then resumes from it. The merit is not monotone along that path (measured on the
            step ladder's one-foot stance: 1.09 at 21 cm behind the foot, 1.15 at 17 cm,
            feasible at 11-13 cm), so descent alone stops in front of the feasible window.
        scan_steps: most evaluations of the scan (0: off).
        ik_position_tol, ik_rotation_tol, ik_com_tol: convergence tolerances of every IK
            call of Algorithm 1 and of the sequencer (contact position [m], contact rotation
            [rad], weighted CoM error [m]; :func:`planner.ik.solve_ik`'s defaults). Looser
            values accept the postures at which the IK stalls a fraction of a millimetre short
            against an active collision constraint; :func:`planner.verify.check_state`
            accepts contact errors up to 1 mm and 1 deg. Measured with 0.5 mm / 5 mrad /
            2 mm (``bench/bench_planner.py --ik-tol 5e-4 5e-3 2e-3``): vertical ladder at
            0.7 x, both feet on rung 1 and then both hands up to rung 11 (19 states, 287
            generated, 51 backtracks; default: 19 states with the hands on rungs 9 and 5 and
            no hand released); car entry at 1.0 x, 28 states / 3 backtracks (default 37 /
            30); step ladder at 0.6 x, no plan (16 states, backtracking exhausted; default
            22 states): so the defaults stay the IK's.

    Raises:
        SolverNotFound: ``solver`` is not available.
        InvalidInput: a field of the wrong type, NaN, or out of its range, naming it.
    """

    solver: str = "daqp"
    gamma: float = 1.0
    com_gain: float = 0.02
    max_step: float = 0.013
    max_iterations: int = 150
    min_step: float = 2e-4
    patience: int = 3
    min_improvement: float = 1e-3
    torque_weight: float = 1.0
    ik_max_iterations: int = 100
    max_halvings: int = 3
    free_limb_hold: float = 0.3
    fd_fallback: bool = True
    fd_step: float = 0.005
    violation_penalty: float = 1.0e4
    ik_solver: str = "daqp"
    scan_step: float = 0.02
    scan_steps: int = 15
    ik_position_tol: float = 1e-4
    ik_rotation_tol: float = 1e-3
    ik_com_tol: float = 1e-3

    def __post_init__(self):
        check_solver(self.solver)
        for name in ("ik_position_tol", "ik_rotation_tol", "ik_com_tol"):
            v = getattr(self, name)
            if not is_real(v) or not np.isfinite(v) or v <= 0:
                raise InvalidInput(name, v, "must be finite and positive")
        for name in _NON_NEGATIVE_FIELDS:
            v = getattr(self, name)
            if not is_real(v) or not np.isfinite(v) or v < 0:
                raise InvalidInput(name, v, "must be finite and non-negative")
        for name, low in _INT_FIELDS.items():
            check_integer(name, getattr(self, name), low)
        if not isinstance(self.fd_fallback, bool | np.bool_):
            raise InvalidInput("fd_fallback", self.fd_fallback, "must be true or false")


# OptimizerConfig's checks: number fields that must be finite and >= 0; integer fields and
# their least value
_NON_NEGATIVE_FIELDS = (
    "gamma",
    "com_gain",
    "max_step",
    "min_step",
    "min_improvement",
    "torque_weight",
    "free_limb_hold",
    "fd_step",
    "violation_penalty",
    "scan_step",
)
_INT_FIELDS = {
    "max_iterations": 1,
    "patience": 0,
    "ik_max_iterations": 1,
    "max_halvings": 0,
    "scan_steps": 0,
}


@dataclass(frozen=True)
class IterationRecord:
    """One iteration of Algorithm 1.

    Attributes:
        iteration: index (0 = the starting CoM target).
        com_target: CoM target given to the IK [m], world.
        com: CoM reached by the IK [m], world.
        ik_converged: contacts reached within tolerance.
        ik_iterations: IK iterations spent.
        brlv_norm: BRLV norm [-] (``nan`` if no equilibrium exists).
        brlv_max: ``max |BRLV|`` [-] (``nan`` if no equilibrium exists).
        above_one: BRLV elements above 1.0 as ``(limb, component, value)``.
        feasible: this iteration's state is feasible.
        step: CoM step taken after it [m], world.
    """

    iteration: int
    com_target: np.ndarray
    com: np.ndarray
    ik_converged: bool
    ik_iterations: int
    brlv_norm: float
    brlv_max: float
    above_one: tuple[tuple[str, str, float], ...]
    feasible: bool
    step: np.ndarray


@dataclass(frozen=True)
class OptimizerResult:
    """Outcome of :func:`optimize_robot_state`.

    Attributes:
        state: the returned robot state (best feasible, else least loaded), or ``None`` when
            no iteration had a static equilibrium.
        feasible: ``state`` is feasible.
        converged: the loop stopped on convergence rather than on the limit or a failure.
        reason: why the loop stopped.
        history: per-iteration records.
        best_iteration: index of ``state`` in ``history``.
        time_ik: total IK time [s]; time_qp: total QP time [s]; time_total: wall time [s].
        solution: the wrench solution of ``state``.
        evaluations: CoM targets evaluated (IK + QP), line-search trials included.
    """

    state: RobotState | None
    feasible: bool
    converged: bool
    reason: str
    history: tuple[IterationRecord, ...]
    best_iteration: int
    time_ik: float
    time_qp: float
    time_total: float
    solution: WrenchSolution | None = field(default=None, repr=False)
    evaluations: int = 0

    @property
    def iterations(self) -> int:
        return len(self.history)

    @property
    def first_feasible_iteration(self) -> int | None:
        return next((h.iteration for h in self.history if h.feasible), None)


def com_step(
    robot: Robot,
    solution: WrenchSolution,
    com: np.ndarray,
    gamma: float = 1.0,
    gain: float = 0.02,
) -> np.ndarray:
    """``calc_cog_to_reduce_brlv``: horizontal CoM step from the BRLV (Eq. 6-7) [m], world.

    Eq. 7 maps each contact's BRLV to a wrench ``F_BRLV_i = gamma (J_i^T)^+ tau_i + [f_i; n_i]``
    (normalised, contact frame; ``J_i`` is the contact Jacobian restricted to the limb's chain
    joints, ``^+`` the pseudo-inverse), rotated to the world. (Under ``tau = g - J^T F`` the
    torque term's sign is debatable; the paper's sign, kept here, measured better on the ladder
    balance: feasible at iteration 2 instead of 6.) Eq. 6 (``c`` isolated in Eq. 1) turns
    ``delta f = -F_BRLV`` into a CoM change,
    with moment arms ``r_i = x_i - c`` about the current CoM, scaled by ``gain`` [m].
    """
    delta = np.zeros(3)
    qp = solution.qp
    f_brlv = brlv_wrenches(robot, solution.brlv, qp.contacts, qp.jacobians, gamma)
    for c, fb in zip(qp.contacts, f_brlv, strict=True):
        df = -c.rotation @ fb[:3]
        dn = -c.rotation @ fb[3:]
        r = c.position - com
        delta[0] += -r[2] * df[0] + r[0] * df[2] - dn[1]
        delta[1] += -r[2] * df[1] + r[1] * df[2] + dn[0]
    return gain * delta


def ik_tolerances(cfg: OptimizerConfig) -> dict:
    """The IK convergence tolerances of ``cfg`` as :func:`planner.ik.solve_ik` keywords."""
    return {
        "position_tol": cfg.ik_position_tol,
        "rotation_tol": cfg.ik_rotation_tol,
        "com_tol": cfg.ik_com_tol,
    }


def support_point(contacts: Sequence[ContactState]) -> np.ndarray:
    """Centre of the contact points weighted by their normal-force capacity ``F_max[2]``
    (the BRLV normaliser of ``f_z``) [m], world, shape (3,): over the foot for one foot and two
    hands, where the feet carry most of the weight."""
    w = np.array([max(float(c.limits.f_max()[2]), 1e-9) for c in contacts])
    return (w[:, None] * np.array([c.position for c in contacts])).sum(axis=0) / w.sum()


def _clip(v: np.ndarray, n: float) -> np.ndarray:
    norm = float(np.linalg.norm(v))
    return v if norm <= n or norm == 0 else v * (n / norm)


def merit(brlv, penalty: float) -> float:
    """Line-search merit of a state: ``norm^2 + penalty * sum(max(0, |e| - 1)^2)`` [-]."""
    v = np.maximum(np.abs(brlv.elements) - 1.0, 0.0)
    return float(brlv.norm**2 + penalty * v @ v)


@dataclass
class _Eval:
    q: np.ndarray
    com: np.ndarray
    ik: object
    sol: WrenchSolution | None
    merit: float


@dataclass
class _Accepted:
    """A line search's (or scan's) accepted evaluation and its CoM target [m]."""

    result: _Eval
    com_target: np.ndarray


def optimize_robot_state(
    robot: Robot,
    contacts: Sequence[ContactState],
    q_init: np.ndarray,
    bodies: Sequence[Body] = (),
    *,
    com_init: np.ndarray | None = None,
    config: OptimizerConfig | None = None,
    phase: str = "initial",
    target_limb: str | None = None,
    touching: Sequence[ContactState] = (),
) -> OptimizerResult:
    """Algorithm 1: a static state on ``contacts`` that minimises the BRLV.

    Each iteration evaluates a CoM target (IK, then the wrench QP), then proposes the next
    target with ``calc_cog_to_reduce_brlv`` (:func:`com_step`, clipped to ``max_step``). A
    proposal is accepted when it lowers the :func:`merit` (BRLV norm squared plus a penalty on
    elements above 1); otherwise the step is halved up to ``max_halvings`` times. When Eq. 6-7
    gives no descent, a finite-difference gradient of the merit in the CoM's (x, y) is
    line-searched instead (``fd_fallback``); after such a fallback step, the next iteration
    first retries the same step, and a rejected Eq. 6-7 step is then not halved (these only
    save evaluations: every accepted step lowers the merit). The loop stops when nothing helps.
    A CoM target whose stance has no static equilibrium at all is followed by a step toward
    the contacts' centroid.

    Args:
        robot: robot profile.
        contacts: contact states to hold (the robot's contact frames go onto them).
        q_init: starting configuration (warm start of the first IK), shape (nq,).
        bodies: scene bodies the robot must not penetrate.
        com_init: first CoM target [m], world (default: the CoM at ``q_init``).
        config: algorithm parameters.
        phase, target_limb: labels copied into the returned state.
        touching: contacts the IK holds like ``contacts`` but that carry no wrench (not in
            the wrench QP, not in the returned state's contacts): a limb being removed keeps
            touching its surface while its load is taken off.
    """
    cfg = config or OptimizerConfig()
    t_start = time.perf_counter()
    q = robot.check_configuration(q_init, "q_init").copy()
    model, data = robot.model, robot.model.createData()
    c = pin.centerOfMass(model, data, q).copy() if com_init is None else np.array(com_init, float)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise InvalidInput("com_init", com_init, "must be a finite 3-vector [m]")
    ik_contacts = (*contacts, *touching)
    if len({ct.limb for ct in ik_contacts}) != len(ik_contacts):
        raise InvalidInput("touching", [ct.limb for ct in touching], "limbs already in contacts")
    centroid = np.mean([ct.position for ct in contacts], axis=0)
    holds: tuple[ContactState, ...] = ()
    if cfg.free_limb_hold > 0:
        pin.framesForwardKinematics(model, data, q)
        in_contact = {ct.limb for ct in ik_contacts}
        holds = tuple(
            ContactState(
                name,
                data.oMf[lb.frame_id].translation.copy(),
                data.oMf[lb.frame_id].rotation.copy(),
            )
            for name, lb in robot.limbs.items()
            if name not in in_contact
        )
    timers = {"ik": 0.0, "qp": 0.0}
    evaluations = 0

    def evaluate(target: np.ndarray, q_start: np.ndarray, hold: bool = True) -> _Eval:
        nonlocal evaluations
        evaluations += 1
        t0 = time.perf_counter()
        ik = solve_ik(
            robot,
            ik_contacts,
            target,
            q_start,
            bodies,
            solver=cfg.ik_solver,
            max_iterations=cfg.ik_max_iterations,
            soft_targets=holds if hold else (),
            soft_weight=cfg.free_limb_hold,
            **ik_tolerances(cfg),
        )
        timers["ik"] += time.perf_counter() - t0
        qk = np.array(ik.q)
        com = pin.centerOfMass(model, data, qk).copy()
        if not ik.converged:
            return _Eval(qk, com, ik, None, np.inf)
        t0 = time.perf_counter()
        try:
            sol = optimize_brlv(
                robot, qk, contacts, cfg.solver, torque_weight=cfg.torque_weight, data=data
            )
        except InfeasibleStance:
            sol = None
        timers["qp"] += time.perf_counter() - t0
        return _Eval(
            qk, com, ik, sol, np.inf if sol is None else merit(sol.brlv, cfg.violation_penalty)
        )

    def record(it: int, target: np.ndarray, e: _Eval, step: np.ndarray) -> IterationRecord:
        b = e.sol.brlv if e.sol is not None else None
        return IterationRecord(
            it,
            target.copy(),
            e.com,
            e.ik.converged,
            e.ik.iterations,
            b.norm if b else np.nan,
            b.max_abs if b else np.nan,
            tuple(b.above_one()) if b else (),
            bool(e.sol is not None and e.sol.feasible),
            step,
        )

    def line_search(cur: _Eval, step: np.ndarray, halvings: int) -> _Accepted | None:
        trial_step = step
        for _ in range(halvings + 1):
            if np.linalg.norm(trial_step) < cfg.min_step:
                return None
            trial = evaluate(cur.com + trial_step, cur.q)
            if trial.ik.converged and (trial.merit < cur.merit or cur.sol is None):
                return _Accepted(trial, cur.com + trial_step)
            trial_step = trial_step * 0.5
        return None

    def fd_direction(cur: _Eval) -> np.ndarray:
        """Steepest descent of the merit in the CoM's (x, y), by finite differences."""
        g = np.zeros(3)
        h = cfg.fd_step
        for axis in (0, 1):
            e = np.zeros(3)
            e[axis] = h
            trial = evaluate(cur.com + e, cur.q)
            if not np.isfinite(trial.merit):
                return np.zeros(3)
            g[axis] = (trial.merit - cur.merit) / h
        return _clip(-g * cfg.max_step / max(float(np.linalg.norm(g)), 1e-12), cfg.max_step)

    def support_scan(cur: _Eval) -> _Accepted | None:
        """Walk the CoM target toward :func:`support_point` until a state is feasible."""
        goal = support_point(contacts) * np.array([1.0, 1.0, 0.0])
        start = cur.com * np.array([1.0, 1.0, 0.0])
        n = float(np.linalg.norm(goal - start))
        if n < cfg.min_step:
            return None
        direction = (goal - start) / n
        q_k = cur.q
        for k in range(1, cfg.scan_steps + 1):
            d_k = min(k * cfg.scan_step, n)
            target_k = cur.com + d_k * direction
            trial = evaluate(target_k, q_k, hold=False)  # free limbs follow the body
            if not trial.ik.converged:
                return None
            if trial.sol is not None and trial.sol.feasible:
                return _Accepted(trial, target_k)
            q_k = trial.q
            if d_k >= n:
                return None
        return None

    history: list[IterationRecord] = []
    # best states by (max |BRLV| to 1e-3, BRLV norm): among feasible ones, and among all
    best: tuple[tuple[float, float], int, _Eval] | None = None
    best_any: tuple[tuple[float, float], int, _Eval] | None = None
    cur = evaluate(c, q)
    target = c
    reason, converged = "loop limit", False
    stale = 0
    prev_merit = np.inf
    last_source: str | None = None
    last_step: np.ndarray | None = None
    scanned = False
    for it in range(cfg.max_iterations):
        if not cur.ik.converged:
            history.append(record(it, target, cur, np.zeros(3)))
            reason = f"inverse kinematics failed: {cur.ik.message}"
            break
        if cur.sol is not None:
            key = (round(cur.sol.brlv.max_abs, 3), cur.sol.brlv.norm)
            if best_any is None or key < best_any[0]:
                best_any = (key, it, cur)
            if cur.sol.feasible:
                if best is None or key < best[0]:
                    best = (key, it, cur)
                gain = (prev_merit - cur.merit) / max(prev_merit, 1e-12)
                stale = 0 if gain >= cfg.min_improvement else stale + 1
            prev_merit = cur.merit
            step = _clip(com_step(robot, cur.sol, cur.com, cfg.gamma, cfg.com_gain), cfg.max_step)
        else:  # no equilibrium: move toward the support
            step = _clip((centroid - cur.com) * np.array([1.0, 1.0, 0.0]), cfg.max_step)
        history.append(record(it, target, cur, step))
        if best is not None and stale >= cfg.patience:
            reason, converged = "BRLV converged", True
            break
        # Directions, in order: after a fallback success, the last accepted step again (one
        # evaluation); Eq. 6-7 (halved only if it worked last time); the FD gradient.
        accepted = None
        if last_source == "fallback" and last_step is not None:
            accepted = line_search(cur, last_step, 0)
            source = "fallback"
        if accepted is None:
            halvings = cfg.max_halvings if last_source in (None, "eq67") else 0
            accepted = line_search(cur, step, halvings)
            source = "eq67"
        if accepted is None and cur.sol is not None and cfg.fd_fallback:
            accepted = line_search(cur, fd_direction(cur), cfg.max_halvings)
            source = "fallback"
        if accepted is None and best is None and not scanned and cfg.scan_steps > 0:
            scanned = True
            accepted = support_scan(cur)
            source = "scan"
        if accepted is not None:
            last_source, last_step = source, accepted.com_target - cur.com
            target = accepted.com_target
            accepted = accepted.result
        if accepted is None:
            if best is not None:
                reason, converged = "no CoM step lowers the BRLV (converged)", True
            else:
                reason = "no CoM step lowers the BRLV and no feasible state was found"
            break
        cur = accepted
    chosen = best if best is not None else best_any
    state = None
    if chosen is not None:
        e = chosen[2]
        state = RobotState(
            phase,
            target_limb,
            e.q.copy(),
            e.com,
            tuple(contacts),
            e.sol.wrenches,
            e.sol.tau,
            e.sol.brlv,
            e.sol.feasible,
        )
    return OptimizerResult(
        state=state,
        feasible=best is not None,
        converged=converged,
        reason=reason,
        history=tuple(history),
        best_iteration=chosen[1] if chosen else -1,
        time_ik=timers["ik"],
        time_qp=timers["qp"],
        time_total=time.perf_counter() - t_start,
        solution=chosen[2].sol if chosen else None,
        evaluations=evaluations,
    )
