"""Whole-body inverse kinematics with contact, CoM, posture and collision tasks.

Each iteration solves a QP on the tangent step ``dq`` (Pinocchio velocity coordinates, shape
(nv,): free-flyer twist in the base's LOCAL frame, then the actuated joints [rad])::

    min  sum_k |W_k (A_k dq - e_k)|^2 + w_p |dq_a - (q_ref - q)_a|^2 + lambda |dq|^2
    s.t. lower - q <= dq_a <= upper - q          (joint position limits)
         |dq_i| <= trust region                  (per coordinate)
         G dq <= h                               (linearised collision clearances)
         dq_locked = 0                           (locked joints are not variables)

with the tasks

* contact ``k``: ``e_k = log6(oMf^-1 oMt)`` the 6-D error [m, rad] from the limb's contact
  frame ``f`` to its target ``t`` in the contact frame (LOCAL), and
  ``A_k = Jlog6(fMt^-1) J_f`` with ``J_f`` the LOCAL frame Jacobian, so that ``A_k dq = e_k``
  is the Gauss-Newton step of the log error; weights ``(1, 1, 1) * position_weight`` and
  ``(1, 1, 1) * rotation_weight``;
* centre of mass: ``e = w * (c_target - c)`` [m], world frame, ``A = w * J_com``, where ``w``
  selects the weighted axes (``com_weights``, default x and y only);
* posture: a small pull of the actuated joints toward ``robot.q_reference`` (keeps the
  redundancy away from degenerate straight limbs);

then ``q <- integrate(q, dq)``. The environment constraints leave out the distal spheres of a
limb in contact against the bodies its target lies on (see :mod:`planner.collision`).
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
import pinocchio as pin
import qpsolvers

from planner.checks import check_integer, is_real
from planner.collision import CollisionChecker
from planner.contact import ContactState
from planner.daqp_direct import solve_daqp
from planner.exceptions import IKNotConverged, InvalidInput, SolverNotFound, UnreachableContact
from planner.robot import Robot

#: QP solvers this module is tested with.
SOLVERS = ("daqp", "quadprog")


@dataclass(frozen=True)
class IKResult:
    """Outcome of :func:`solve_ik`.

    Attributes:
        q: final configuration (nq,), read-only (free-flyer position [m] and quaternion, then
            actuated joint positions [rad]).
        converged: every contact within the position and rotation tolerances, the CoM within
            its tolerance and the sphere clearance above ``-clearance_tol``.
        iterations: QP iterations performed.
        contact_errors: ``{limb: (position error [m], rotation error [rad])}``: distance
            between the contact frame origin and its target (world) and angle of the relative
            rotation.
        com_error: norm of the weighted CoM error [m] (world, weighted axes only).
        min_clearance: smallest sphere clearance [m] to the bodies and to the robot itself
            (``inf`` when nothing is checked), contacting limbs' distal spheres excluded
            against the bodies they stand on.
        message: what happened.
    """

    q: np.ndarray
    converged: bool
    iterations: int
    contact_errors: MappingProxyType
    com_error: float
    min_clearance: float
    message: str

    def __repr__(self) -> str:
        worst = max((e[0] for e in self.contact_errors.values()), default=0.0)
        return (
            f"IKResult(converged={self.converged}, iterations={self.iterations}, "
            f"max contact error={worst:.2e} m, com_error={self.com_error:.2e} m, "
            f"min_clearance={self.min_clearance:.3f} m)"
        )


_CHECKERS: OrderedDict = OrderedDict()


def collision_checker(robot: Robot, bodies: Sequence = ()) -> CollisionChecker:
    """A :class:`CollisionChecker` for ``robot`` and ``bodies``, reused across calls.

    Checkers are kept for the last few distinct ``(robot, bodies)`` (by identity).
    """
    key = (id(robot), tuple(id(b) for b in bodies))
    hit = _CHECKERS.get(key)
    if (
        hit is not None
        and hit.robot is robot
        and all(a is b for a, b in zip(hit.bodies, bodies, strict=True))
    ):
        _CHECKERS.move_to_end(key)
        return hit
    checker = CollisionChecker(robot, bodies)
    _CHECKERS[key] = checker
    while len(_CHECKERS) > 8:
        _CHECKERS.popitem(last=False)
    return checker


def clear_linearisation_caches() -> None:
    """Forget the collision linearisations, task rows and passed reach tests kept by
    :func:`solve_ik` (benchmarks call it so that repeating one solve measures the work, not
    the cache)."""
    for checker in _CHECKERS.values():
        checker.__dict__.pop("_rows_cache", None)
        checker.__dict__.pop("_task_cache", None)
    for *_, frames in _FRAMES.values():
        frames.reached.clear()


_VALID_CONTACTS: OrderedDict = OrderedDict()


def _identity_hit(cache, key, robot, objs) -> tuple | None:
    """The entry ``(robot, objs, ...)`` of the LRU ``cache`` at ``key`` if it was stored for
    these very objects (compared with ``is``: ids alone may be reused), moved to the end;
    else ``None``."""
    hit = cache.get(key)
    if (
        hit is not None
        and hit[0] is robot
        and all(a is b for a, b in zip(hit[1], objs, strict=True))
    ):
        cache.move_to_end(key)
        return hit
    return None


def _check_contacts(robot, contacts):
    """Raise on a malformed contact tuple; a tuple already checked for ``robot`` (the same
    objects, kept and compared with ``is``; ``ContactState`` is frozen, its arrays
    read-only) is not checked again: the optimizer solves ~50 IKs on one stance."""
    key = (id(robot), tuple(id(c) for c in contacts))
    if _identity_hit(_VALID_CONTACTS, key, robot, contacts) is not None:
        return
    limbs = []
    for i, c in enumerate(contacts):
        if not isinstance(c, ContactState):
            raise InvalidInput(f"contacts[{i}]", c, "must be a ContactState")
        robot.limb(c.limb)  # LimbNotFound lists the valid names
        if c.limb in limbs:
            raise InvalidInput(f"contacts[{i}].limb", c.limb, "each limb may appear once")
        limbs.append(c.limb)
        for name, arr in (("position", c.position), ("rotation", c.rotation)):
            if not np.all(np.isfinite(arr)):
                raise InvalidInput(f"contacts[{i}].{name}", arr.tolist(), "must be finite")
    _VALID_CONTACTS[key] = (robot, tuple(contacts))
    while len(_VALID_CONTACTS) > 16:
        _VALID_CONTACTS.popitem(last=False)


@lru_cache(maxsize=16)
def _com_weights(com_weights: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The CoM weights as a read-only array and the mask of the weighted axes (checked)."""
    w = np.asarray(com_weights, dtype=float)
    if w.shape != (3,) or not np.isfinite(w).all() or (w < 0).any():
        raise InvalidInput("com_weights", com_weights, "expected 3 finite non-negative weights")
    out = (w, w > 0)
    for arr in out:
        arr.setflags(write=False)
    return out


@lru_cache(maxsize=64)
def _check_settings(max_iterations, stall_iterations, *tolerances) -> None:
    """Raise InvalidInput on an iteration cap below 1, a contact or CoM tolerance that is not
    finite and positive, or a clearance tolerance that is not finite and >= 0 (a NaN
    tolerance made every comparison false: no iterate ever converged)."""
    check_integer("max_iterations", max_iterations, 1)
    check_integer("stall_iterations", stall_iterations, 1)
    names = ("position_tol", "rotation_tol", "com_tol", "clearance_tol")
    for name, v in zip(names, tolerances, strict=True):
        low_ok = is_real(v) and (v >= 0 if name == "clearance_tol" else v > 0)
        if not (low_ok and v < np.inf):
            what = "finite and >= 0 [m]" if name == "clearance_tol" else "finite and positive"
            raise InvalidInput(name, v, f"must be {what}")


def _check_inputs(robot, contacts, com_target, com_weights, solver):
    _check_contacts(robot, contacts)
    if isinstance(com_weights, tuple):
        w, weighted = _com_weights(com_weights)  # the default (1, 1, 0): checked once
    else:
        w, weighted = _com_weights.__wrapped__(com_weights)
    target = None
    if com_target is not None:
        target = np.asarray(com_target, dtype=float)
        if target.shape != (3,):
            raise InvalidInput("com_target", com_target, "expected shape (3,)")
        if not np.isfinite(target[weighted]).all():
            raise InvalidInput("com_target", target.tolist(), "must be finite (no NaN or inf)")
        target = np.where(weighted, target, 0.0)
    if solver not in SOLVERS or solver not in qpsolvers.available_solvers:
        raise SolverNotFound(solver, [s for s in SOLVERS if s in qpsolvers.available_solvers])
    return w, target


class _Frames(NamedTuple):
    """What :func:`solve_ik` reads from its contacts and soft targets alone: the targets as
    ``pin.SE3`` (world), the limbs' contact frame ids, per contact the limb and the joint id
    of its first joint (the reach test), and the ``(q.tobytes(), reach_margin)`` that passed
    the reach test (the optimizer's line search starts several IKs from one ``q``)."""

    targets: tuple
    fids: tuple
    reach: tuple  # (limb, joint id) per contact
    reached: set


_FRAMES: OrderedDict = OrderedDict()


def _frames(robot, contacts, soft_targets) -> _Frames:
    """The :class:`_Frames` of ``contacts`` and ``soft_targets``, kept for the last few
    (the same objects, compared with ``is``; ``ContactState`` is frozen, its arrays
    read-only): the optimizer solves ~50 IKs on one stance."""
    every = (*contacts, *soft_targets)
    key = (id(robot), len(contacts), tuple(id(c) for c in every))
    hit = _identity_hit(_FRAMES, key, robot, every)
    if hit is not None:
        return hit[2]
    m = robot.model
    limbs = [robot.limb(c.limb) for c in every]
    out = _Frames(
        tuple(pin.SE3(c.rotation, c.position) for c in every),
        tuple(limb.frame_id for limb in limbs),
        tuple((limb, m.getJointId(limb.own_joints[0])) for limb in limbs[: len(contacts)]),
        set(),
    )
    _FRAMES[key] = (robot, every, out)
    while len(_FRAMES) > 16:
        _FRAMES.popitem(last=False)
    return out


def _check_reach(robot, contacts, frames: _Frames, q, reach_margin, d):
    """Raise ``UnreachableContact`` if a target lies beyond its limb's reach at ``q`` (a
    ``q`` that passed before is not tested again)."""
    key = (q.tobytes(), reach_margin)
    if key in frames.reached:
        return
    pin.forwardKinematics(robot.model, d, q)
    for c, (limb, joint) in zip(contacts, frames.reach, strict=True):
        root = d.oMi[joint].translation
        dp = c.position - root
        dist = math.sqrt(dp @ dp)
        margin = 0.1 * limb.length if reach_margin is None else reach_margin
        if dist > limb.length + margin:
            raise UnreachableContact(
                f"contact target of {c.limb} is {dist:.3f} m from {limb.own_joints[0]}, beyond "
                f"the limb's reach {limb.length:.3f} m + margin {margin:.3f} m",
                q=q.copy(),
                errors={c.limb: dist},
                iterations=0,
            )
    if len(frames.reached) > 64:
        frames.reached.clear()
    frames.reached.add(key)


def touched_bodies(checker, contacts, touch_distance):
    """``{limb: indices of the bodies within touch_distance [m] of its contact region}``, a
    read-only mapping to tuples.

    The region is sampled at the contact point and at the ends of its CoP region (Eq. 3:
    ``+-l_x`` along contact x, ``+-l_y`` along y): a foot whose sole centre is set back
    from a rung (candidate ``limb_offset``) touches the rung under the ball of the foot, not
    at the contact point. Cached on the checker per (contacts, distance): the optimizer calls
    the IK many times with the same contacts.
    """
    key = (
        touch_distance,
        tuple((c.limb, c.position.tobytes(), c.rotation.tobytes()) for c in contacts),
    )
    cache = checker.__dict__.setdefault("_touched_cache", {})
    hit = cache.get(key)
    if hit is not None:
        return hit
    out = {}
    for c in contacts:
        lx, ly = float(c.limits.l_x), float(c.limits.l_y)
        offsets = np.array([[0, 0], [lx, 0], [-lx, 0], [0, ly], [0, -ly]], dtype=float)
        pts = c.position + offsets @ c.rotation[:, :2].T
        near = checker.bodies_near(pts, touch_distance)
        if near:
            out[c.limb] = tuple(near)
    out = MappingProxyType(out)  # read-only: the checker caches its filter by identity
    if len(cache) > 256:
        cache.clear()
    cache[key] = out
    return out


class _Linearisation:
    """The collision pairs of one IK configuration, the checker's distance bounds right
    after their search and, once asked for, their rows."""

    __slots__ = ("bounds", "pairs", "rows")

    def __init__(self, pairs, bounds):
        self.pairs = pairs
        self.bounds = bounds
        self.rows = None


def _linearisation(
    checker, d, q, activation, ignore, self_collision, compute: bool = True
) -> _Linearisation | None:
    """``checker.nearby`` at ``q`` (``d`` holds its kinematics; ``q.tobytes()`` is the
    configuration's key for the checker), kept for reuse (with ``compute=False`` only a
    kept one, else ``None``).

    The last few are kept on the checker by (``q``, arguments): the optimizer starts several
    IKs from the same ``q`` (a line search), whose first linearisation is then reused
    (measured on the ladder balance: 32 of 102). The distances do not depend on the checker's
    history (:meth:`CollisionChecker.pairs`), so a reused result equals a recomputed one.
    """
    at = q.tobytes()
    key = (at, activation, tuple(ignore.items()), self_collision)
    cache = checker.__dict__.setdefault("_rows_cache", OrderedDict())
    hit = cache.get(key)
    if hit is not None:
        cache.move_to_end(key)
        checker.restore_bounds(hit.bounds)  # tighter at the next iterate than the last ones
        return hit
    if not compute:
        return None
    pairs = checker.nearby(d, ignore, activation, self_collision, at)
    for arr in pairs:
        arr.setflags(write=False)  # shared by the IKs that reuse it
    out = cache[key] = _Linearisation(pairs, checker.bounds())
    while len(cache) > 8:
        cache.popitem(last=False)
    return out


class _Tasks(NamedTuple):
    """The task rows of one IK configuration: ``A`` (contacts, soft targets, CoM; the CoM
    rows weighted by axis), the contact errors ``b``, the errors' norms and the CoM [m]."""

    targets: tuple
    A: np.ndarray
    b: np.ndarray
    pos_err: np.ndarray
    rot_err: np.ndarray
    com: np.ndarray


def _kept_tasks(checker, q, key, targets) -> _Tasks | None:
    """The :class:`_Tasks` kept for ``q`` and ``key`` (the targets' identities, checked with
    ``is``; ``ContactState`` is frozen), or ``None``."""
    hit = checker.__dict__.get("_task_cache", {}).get((q.tobytes(), key))
    if hit is None or not all(a is b for a, b in zip(hit.targets, targets, strict=True)):
        return None
    return hit


def _keep_tasks(checker, q, key, targets, A, n_task, b, pos_err, rot_err, com) -> None:
    """Keep the task rows of the first iteration at ``q``: the optimizer starts several IKs
    from one configuration (its line search), whose first rows are then copied, not
    recomputed (the same values: they depend on ``q`` and the targets only)."""
    cache = checker.__dict__.setdefault("_task_cache", OrderedDict())
    out = _Tasks(
        targets,
        A[:n_task].copy(),
        b[: 6 * len(targets)].copy(),
        pos_err.copy(),
        rot_err.copy(),
        None if com is None else np.array(com),
    )
    cache[(q.tobytes(), key)] = out
    while len(cache) > 8:
        cache.popitem(last=False)


def _rows(checker, d, lin: _Linearisation, margin, gain, pinned):
    """``G`` (A, nv) and ``h`` (A,) [m] of ``lin`` (computed once per linearisation)."""
    key = (margin, gain, pinned)
    if lin.rows is None or lin.rows[0] != key:
        G, h = checker.constraint_rows(d, lin.pairs, margin, 0.0, gain, pinned)
        G.setflags(write=False)
        h.setflags(write=False)
        lin.rows = (key, G, h)
    return lin.rows[1], lin.rows[2]


@lru_cache(maxsize=32)
def _layout(robot, sizes, task_weights, regularisation):
    """What :func:`solve_ik` builds from its arguments alone, read-only (kept for the last
    few): the free velocity indices (the free-flyer, then the unlocked actuated joints), the
    position limits of the free actuated joints (nq indices ``free[6:] + 1``), the
    regularisation diagonal and the weight of every task row.

    Args:
        sizes: contacts, soft targets, task rows, gravity rows.
        task_weights: position, rotation, soft, CoM and gravity weights.
        regularisation: damping and posture weight.
    """
    nc, n_soft, rows, n_grav = sizes
    position_weight, rotation_weight, soft_weight, com_weight, gravity_weight = task_weights
    damping, posture_weight = regularisation
    m = robot.model
    free = np.concatenate([np.arange(6), 6 + np.flatnonzero(~robot.locked)])
    fa = free[6:]
    lower, upper = m.lowerPositionLimit[fa + 1], m.upperPositionLimit[fa + 1]
    per_frame = np.r_[[position_weight] * 3, [rotation_weight] * 3]
    weights = np.concatenate([np.tile(per_frame, nc), np.tile(soft_weight * per_frame, n_soft)])
    reg = np.full(len(free), damping)
    reg[6:] += posture_weight
    w_rows = np.concatenate(
        [weights, [com_weight] * (rows - len(weights) - n_grav), [gravity_weight] * n_grav]
    )
    out = (free, lower, upper, reg, w_rows)
    for arr in out:
        arr.setflags(write=False)
    return out


@lru_cache(maxsize=8)
def _actuated_limits(robot) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper position limits [rad] of the actuated joints (nq indices 7:),
    read-only (``model.lowerPositionLimit`` copies the whole vector at every access)."""
    m = robot.model
    out = (m.lowerPositionLimit[7:].copy(), m.upperPositionLimit[7:].copy())
    for arr in out:
        arr.setflags(write=False)
    return out


def _clearance_violation(clearance: float, clearance_tol: float) -> float:
    """The clearance deficit ``-clearance`` [m] in units of ``clearance_tol`` [m]: above 1
    exactly when ``clearance < -clearance_tol`` (``inf`` with ``clearance_tol`` 0)."""
    if clearance_tol > 0:
        return -clearance / clearance_tol
    return np.inf if clearance < 0 else 0.0


def _solve_step(P, g, G, h, lb, ub, solver):
    """QP step, checked; on failure a retry with non-negative ``h``, then damped least squares.

    Returns:
        dq (n,), and which method produced it ("qp", "qp-relaxed" or "dls").
    """
    for tag in ("qp", "qp-relaxed"):
        if tag == "qp":
            hh = h
        elif np.any(h < 0):
            hh = np.maximum(h, 0.0)
        else:
            break
        try:
            if solver == "daqp":
                x = solve_daqp(P, g, G, hh, lb=lb, ub=ub)
            else:
                x = qpsolvers.solve_qp(
                    P,
                    g,
                    G if len(hh) else None,
                    hh if len(hh) else None,
                    lb=lb,
                    ub=ub,
                    solver=solver,
                )
        except Exception:
            x = None
        # count_nonzero: the any/all tests without ndarray.any's Python-level wrapper
        if x is None or np.count_nonzero(np.isfinite(x)) < len(x):
            continue
        tol = 1e-6
        if np.count_nonzero((x < lb - tol) | (x > ub + tol)):
            continue
        if len(hh) and np.count_nonzero(G @ x > hh + tol * (1 + np.abs(hh))):
            continue
        return np.minimum(np.maximum(x, lb), ub), tag  # = np.clip, without its overhead
    x = np.linalg.solve(P, -g)
    return np.minimum(np.maximum(x, lb), ub), "dls"


def solve_ik(
    robot: Robot,
    contacts: Sequence[ContactState],
    com_target: np.ndarray | None,
    q_init: np.ndarray,
    bodies: Sequence = (),
    *,
    com_weights: Sequence[float] = (1.0, 1.0, 0.0),
    solver: str = "daqp",
    max_iterations: int = 100,
    position_tol: float = 1e-4,
    rotation_tol: float = 1e-3,
    com_tol: float = 1e-3,
    clearance_tol: float = 1e-3,
    position_weight: float = 10.0,
    rotation_weight: float = 3.0,
    com_weight: float = 1.0,
    posture_weight: float = 1e-5,
    damping: float = 1e-6,
    trust_region: float = 0.2,
    margin: float = 0.005,
    activation: float = 0.05,
    collision_gain: float = 0.8,
    self_collision: bool = True,
    hold_inside_margin: bool = True,
    touch_distance: float = 0.01,
    reach_margin: float | None = None,
    stall_iterations: int = 8,
    soft_targets: Sequence[ContactState] = (),
    soft_weight: float = 0.3,
    gravity_joints: Sequence[int] = (),
    gravity_weight: float = 0.01,
    gravity_tol: float = 0.01,
    raise_on_failure: bool = False,
) -> IKResult:
    """Find a configuration putting each contact frame on its target and the CoM on target.

    Args:
        robot: the robot profile.
        contacts: contact targets; the limb's contact frame must coincide with each
            ``(position [m], rotation)``, world frame.
        com_target: CoM target [m], world frame, shape (3,) (axes with zero weight are
            ignored), or ``None`` for no CoM task.
        q_init: starting configuration (nq,); actuated joints are clipped into their limits.
        bodies: environment bodies to keep clear of (world frame).
        com_weights: per world axis weight of the CoM task [-]; ``(1, 1, 0)``: horizontal.
        solver: QP solver name (``"daqp"`` or ``"quadprog"``).
        max_iterations: iteration cap.
        position_tol: contact position tolerance [m].
        rotation_tol: contact rotation tolerance [rad].
        com_tol: tolerance on the weighted CoM error [m].
        clearance_tol: smallest accepted sphere clearance is ``-clearance_tol`` [m].
        position_weight: weight of contact position errors [1/m].
        rotation_weight: weight of contact rotation errors [1/rad].
        com_weight: weight of the CoM task [1/m].
        posture_weight: weight of the pull toward ``robot.q_reference`` [1/rad].
        damping: Tikhonov damping of the step [-].
        trust_region: bound on each coordinate of ``dq`` per iteration [rad or m].
        margin: clearance kept to the environment by the constraints [m].
        activation: pairs enter the QP when their clearance is below this [m].
        collision_gain: fraction of the clearance one step may use, in (0, 1].
        self_collision: also keep the robot clear of itself.
        hold_inside_margin: pairs of the contacts' distal shapes already closer than
            ``margin`` (but not penetrating) are only kept from coming closer instead of
            being pushed back out to ``margin`` (:meth:`CollisionChecker.linear_constraints`,
            ``hold_inside``): those shapes are pinned by their contact, and a posture
            accepted a few mm from a body (a wrist fixed by its grasp under the next tread)
            otherwise makes every later IK from it stall.
        touch_distance: a contact's distal spheres are not checked against the bodies
            within this distance [m] of its target point.
        reach_margin: a target farther than ``limb.length + reach_margin`` [m] from the
            limb's first joint (at ``q_init``) is unreachable; default 10% of the length.
        stall_iterations: stop when the largest normalised error has not improved by 1% in
            this many iterations: the contact and CoM errors over their tolerances, and at
            an iterate meeting them but not the clearance, the clearance deficit over
            ``clearance_tol`` (so both are above 1 exactly when the iterate has not
            converged; a start on the targets inside a body is not the best iterate).
        soft_targets: poses (limb contact frame -> world pose) pursued with weight
            ``soft_weight`` relative to the contacts and left out of the convergence test:
            used to keep a free limb near where it was instead of letting it drift.
        soft_weight: see ``soft_targets`` [-].
        gravity_joints: velocity indices (>= 6) of actuated joints whose normalised gravity
            torque ``g_j(q) / tau_max_j`` is pulled toward zero, a Gauss-Newton task on
            ``d g / d q`` with weight ``gravity_weight``, left out of the convergence test:
            the joints of limbs carrying no wrench (a free or reaching arm). With it, the
            IK iterates on after the other tasks are met while that residual still falls
            by ``gravity_tol`` (a fraction) per iteration; keep ``trust_region`` small
            (e.g. 0.05 rad), the task is strongly nonlinear.
        gravity_weight: weight of the gravity task [-] (small: the contact and CoM tasks
            must win where they conflict).
        gravity_tol: see ``gravity_joints`` [-].
        raise_on_failure: raise ``IKNotConverged`` instead of returning ``converged=False``.

    Raises:
        InvalidInput: a malformed argument (NaN target, wrong shape), naming the field.
        LimbNotFound: a contact names an unknown limb.
        SolverNotFound: ``solver`` is not supported or not installed.
        UnreachableContact: a target lies beyond its limb's reach (raised before iterating).
        IKNotConverged: with ``raise_on_failure``, keeping the last ``q`` and errors.
    """
    contacts = tuple(contacts)
    w_com, target = _check_inputs(robot, contacts, com_target, com_weights, solver)
    _check_settings(
        max_iterations, stall_iterations, position_tol, rotation_tol, com_tol, clearance_tol
    )
    m = robot.model
    q = robot.check_configuration(q_init, "q_init").copy()
    q_lo, q_hi = _actuated_limits(robot)
    q[7:] = np.minimum(np.maximum(q[7:], q_lo), q_hi)
    checker = collision_checker(robot, bodies)
    d = checker.work_data
    frames = _frames(robot, contacts, soft_targets)
    _check_reach(robot, contacts, frames, q, reach_margin, d)
    ignore = touched_bodies(checker, contacts, touch_distance)
    pinned = tuple(c.limb for c in contacts) if hold_inside_margin else ()
    check_collisions = bool(checker.bodies) or self_collision
    nv = m.nv
    nc = len(contacts)
    targets, fids = frames.targets, frames.fids
    has_com = target is not None and bool((w_com > 0).any())
    grav = np.asarray(gravity_joints, dtype=int)  # velocity indices
    n_grav = len(grav)
    w_tau = 1.0 / np.asarray(robot.tau_max)[grav - 6] if n_grav else np.zeros(0)
    d_grav = m.createData() if n_grav else None  # keeps d's Jacobians untouched
    rows = 6 * len(targets) + (3 if has_com else 0) + n_grav
    free, lower, upper, reg, w_rows = _layout(
        robot,
        (nc, len(soft_targets), rows, n_grav),
        (position_weight, rotation_weight, soft_weight, com_weight, gravity_weight),
        (damping, posture_weight),
    )
    fa = free[6:]  # free actuated velocity indices
    w_col = w_rows[:, None]
    A = np.zeros((rows, nv))
    b = np.zeros(rows)
    q_ref = robot.q_reference
    fa_q = fa + 1  # their nq indices
    lb, ub = np.full(len(free), -trust_region), np.full(len(free), trust_region)

    best, since_best, message = np.inf, 0, ""
    grav_prev = grav_res = np.inf
    pos_err = np.zeros(len(contacts))
    rot_err = np.zeros(len(contacts))
    com_err, clearance, it = 0.0, np.inf, 0
    converged = False
    methods = set()
    n_task = 6 * len(targets) + (3 if has_com else 0)  # rows cached with the tasks
    task_key, com = None, None
    if not n_grav:
        all_targets = (*contacts, *soft_targets)
        task_key = (tuple(id(c) for c in all_targets), w_com.tobytes(), has_com)
    for it in range(max_iterations + 1):
        tasks = _kept_tasks(checker, q, task_key, all_targets) if it == 0 and task_key else None
        jacobians_at_q = tasks is None
        frame_errors = None  # contact rows of A still to build from these (at a step only)
        if tasks is not None:  # a restart from a configuration seen before (line search)
            A[:n_task], b[: 6 * len(targets)] = tasks.A, tasks.b
            pos_err[:], rot_err[:] = tasks.pos_err, tasks.rot_err
            com = tasks.com
        else:
            pin.computeJointJacobians(m, d, q)
            frame_errors = []
            for k, (fid, oMt) in enumerate(zip(fids, targets, strict=True)):
                oMf = pin.updateFramePlacement(m, d, fid)
                fMt = oMf.actInv(oMt)
                e = pin.log6(fMt).vector
                if k < nc:
                    dp = contacts[k].position - oMf.translation  # = oMt.translation
                    pos_err[k] = math.sqrt(dp @ dp)  # = np.linalg.norm, without its overhead
                    w = e[3:]
                    rot_err[k] = math.sqrt(w @ w)
                b[6 * k : 6 * k + 6] = e
                frame_errors.append((fid, fMt))
            if has_com:
                com = d.com[0]
                A[6 * len(targets) : n_task] = w_com[:, None] * pin.jacobianCenterOfMass(
                    m, d, False
                )
        if has_com:
            ec = w_com * (target - com)
            com_err = math.sqrt(ec @ ec)
            b[6 * len(targets) : n_task] = ec
        if n_grav:  # normalised gravity torques of the given joints, toward zero
            dg_dq = pin.computeGeneralizedGravityDerivatives(m, d_grav, q)
            g_q = pin.computeGeneralizedGravity(m, d_grav, q)
            A[rows - n_grav :] = w_tau[:, None] * dg_dq[grav]
            b[rows - n_grav :] = -w_tau * g_q[grav]
            grav_res = float(np.linalg.norm(b[rows - n_grav :]))
        # max(e) / tol = max(e / tol): the rounded division is monotonic; the errors are
        # finite norms (>= 0), whose largest Python's max finds as numpy's does
        score = max(
            max(pos_err.tolist(), default=0.0) / position_tol,
            max(rot_err.tolist(), default=0.0) / rotation_tol,
            com_err / com_tol if has_com else 0.0,
        )
        lin = None
        if check_collisions and score <= 1.0:  # the clearance decides convergence
            lin = _linearisation(checker, d, q, activation, ignore, self_collision, False)
            if lin is None:  # no rows needed yet: the smallest distance only
                if not jacobians_at_q:
                    pin.computeJointJacobians(m, d, q)
                    jacobians_at_q = True
                clearance = checker.smallest_distance(
                    d, ignore, activation, self_collision, q.tobytes()
                )
            else:
                dist = lin.pairs.dist
                clearance = float(dist.min()) if len(dist) else np.inf
        hard_ok = score <= 1.0 and clearance >= -clearance_tol
        violation = score  # the stall test's progress measure: hard_ok <=> violation <= 1
        if score <= 1.0 and not hard_ok:  # contacts and CoM met, the clearance is not
            violation = _clearance_violation(clearance, clearance_tol)
        # with the gravity task, iterate on while it still progresses (gravity_tol per step)
        grav_done = not n_grav or grav_prev - grav_res < gravity_tol * grav_prev
        grav_prev = grav_res
        if hard_ok and (grav_done or it == max_iterations):
            converged = True
            message = f"converged in {it} iterations"
            break
        if hard_ok or not grav_done:
            since_best = 0
            best = min(best, violation)
        elif violation < 0.99 * best:
            best, since_best = violation, 0
        else:
            since_best += 1
            if since_best >= stall_iterations:
                message = f"stalled after {it} iterations (no progress in {stall_iterations})"
                break
        if it == max_iterations:
            message = f"iteration cap {max_iterations} reached"
            break
        if frame_errors is not None:  # the contact rows, not needed when the loop stops
            for k, (fid, fMt) in enumerate(frame_errors):
                J = pin.getFrameJacobian(m, d, fid, pin.LOCAL)  # d still holds q's Jacobians
                A[6 * k : 6 * k + 6] = pin.Jlog6(fMt.inverse()) @ J
            if it == 0 and task_key:
                _keep_tasks(checker, q, task_key, all_targets, A, n_task, b, pos_err, rot_err, com)
        # QP on the free coordinates
        Wa = A[:, free] * w_col
        wb = b * w_rows
        P = Wa.T @ Wa
        P.ravel()[:: len(free) + 1] += reg  # the diagonal (ravel: a view, P is contiguous)
        g = -Wa.T @ wb
        g[6:] -= posture_weight * pin.difference(m, q, q_ref)[fa]
        qa = q[fa_q]
        np.maximum(lower - qa, -trust_region, out=lb[6:])
        np.minimum(upper - qa, trust_region, out=ub[6:])
        if check_collisions:
            if not jacobians_at_q and (
                lin is None or lin.rows is None or lin.rows[0] != (margin, collision_gain, pinned)
            ):
                pin.computeJointJacobians(m, d, q)  # the search and the rows read them
                jacobians_at_q = True
            if lin is None:
                lin = _linearisation(checker, d, q, activation, ignore, self_collision)
            G, h = _rows(checker, d, lin, margin, collision_gain, pinned)
            G = G[:, free]  # a copy: daqp takes writable arrays
        else:
            G, h = np.zeros((0, len(free))), np.zeros(0)
        x, method = _solve_step(P, g, G, h, lb, ub, solver)
        methods.add(method)
        dq = np.zeros(nv)
        dq[free] = x
        q = pin.integrate(m, q, dq)
        q[7:] = np.minimum(np.maximum(q[7:], q_lo), q_hi)
        if float(np.abs(x).max()) < 1e-10:
            message = f"stalled after {it + 1} iterations (zero step)"
            it += 1
            break

    errors = {c.limb: (float(pos_err[k]), float(rot_err[k])) for k, c in enumerate(contacts)}
    if converged or not check_collisions:
        min_clear = clearance  # computed at this very q by the last linearisation
    else:  # checker.min_clearance(q, ...).value, without witness points: fewer GJK calls
        pin.forwardKinematics(m, d, q)
        min_clear = checker.smallest_distance(d, ignore, activation, self_collision, q.tobytes())
    if converged and min_clear < -clearance_tol:
        converged = False
        message = f"contacts reached but clearance {min_clear:.4f} m < -{clearance_tol} m"
    if methods - {"qp"}:
        message += f" (steps: {', '.join(sorted(methods))})"
    q.setflags(write=False)
    result = IKResult(
        q=q,
        converged=converged,
        iterations=it,
        contact_errors=MappingProxyType(errors),
        com_error=com_err,
        min_clearance=float(min_clear),
        message=message,
    )
    if not converged and raise_on_failure:
        all_errors = {f"{k}.position": v[0] for k, v in errors.items()}
        all_errors |= {f"{k}.rotation": v[1] for k, v in errors.items()}
        all_errors |= {"com": com_err, "clearance": float(min_clear)}
        raise IKNotConverged(
            f"IK did not converge: {message}", q=q, errors=all_errors, iterations=it
        )
    return result
