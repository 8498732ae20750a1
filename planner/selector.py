"""Contact-state selection (paper, Section III-C, Eq. 8).

A :class:`ContactSelector` ranks the contact-state candidates of one limb, best first; the
motion sequencer (:mod:`planner.sequencer`) tries them in that order. Two implementations:

* :class:`GreedySelector`, the paper's greedy score::

      maximise  L = a + alpha b + beta c
      a = [n; x_new x n]^T G F_BRLV        (load the new contact could take over)
      b = d^T (x_new - x_now)              (progress along the target direction)
      c = -|x_new - x_now|                 (reachability)

  ``x_new``, ``n``: candidate contact point [m] and surface normal (into the robot), world
  frame; ``x_now``: current position of the limb's contact frame [m], world; ``d``: the
  scene's target direction (unit, world); ``G``: the grasp matrix of the current contacts,
  mapping contact wrenches (world-aligned, at the contact points) to the total wrench at the
  world origin (Eq. 1); ``F_BRLV``: the per-contact wrench of Eq. 7 from the BRLV of the
  state that drives the choice (the state being left, or the failure state after a
  backtrack), see :func:`brlv_wrenches`. ``a`` is dimensionless in its force part and [m] in
  its moment part, exactly as in the paper.

  An optional fourth term, off by default (``arm_alignment = 0``), is not in the paper::

      L += delta e,   e = n^T (x_root - x_new) / |x_root - x_new|   (hands only; 0 for feet)

  ``x_root``: the limb's first joint (the shoulder) at the current state [m], world. ``e`` is
  the cosine between the hold's normal and the hold-to-shoulder direction [-]. A Talos hand
  pushes along its contact normal only (the wrist joints hold 2-5 N m, 11-24 N of tangential
  force 0.19 m from the wrist), so a hand's force on the robot lies along ``n``; when that line
  passes near the shoulder (``e`` near 1) the arm carries it mostly in compression, with
  little shoulder torque, and for holds below the shoulder ``n`` then points up and the hand
  carries weight. Eq. 8's ``a`` looks at the load of the current stance only (both feet on
  the floor while the hands are placed), so it cannot see that the next foot's remove needs
  the hands to carry weight. Measured on rock walls 0-19 (paper gains, 120 s): with
  ``delta = 5`` the first foot moves on 14 walls (5 with 0); no wall gets a second foot.

* :class:`SeededSelector`: the first choice of another selector (e.g. a learned policy),
  then the remaining candidates in a fallback selector's order (DESIGN section 4, ``seed``
  mode). A policy used in ``replace`` mode is simply a :class:`ContactSelector` itself.

Candidates are first filtered for reachability (:meth:`GreedySelector.evaluate`): farther
than ``reach_factor`` x the limb length from the limb's first joint, foot candidates whose
normal is more than ``max_foot_tilt`` from vertical or that lie above the knee, candidates
behind the limb along ``d``, the candidate the limb already uses and the candidates of the
other limbs' current contacts.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
import pinocchio as pin

from planner.brlv import brlv_wrenches as eq7_wrenches
from planner.robot import Robot
from planner.state import RobotState
from planner.statics import contact_jacobians


@runtime_checkable
class CandidateLike(Protocol):
    """What a selector needs of a candidate (e.g. :class:`scenes.Candidate`).

    Attributes:
        name: unique name in the scene.
        kind: surface kind; variant: orientation variant.
        position: contact point [m], world, shape (3,).
        rotation: contact frame in the world, shape (3, 3); column z is the normal.
    """

    name: str
    kind: str
    variant: str
    position: np.ndarray
    rotation: np.ndarray


@dataclass(frozen=True)
class SelectionContext:
    """What a selector may use besides the state, limb and candidates.

    Attributes:
        robot: the robot profile.
        target_direction: the direction to move along (the paper's ``d``), unit, world,
            shape (3,).
        load_state: the state whose BRLV drives the choice (``a`` of Eq. 8); ``None``: the
            ``state`` passed to :meth:`ContactSelector.rank`. After a failure it is the
            failure state ("call the selector with the failure BRLV").
        excluded: candidate names not to return (already tried at this transition).
        transition: index of the transition being planned (0-based).
        scene_name: name of the scene (for policies that condition on it).
        session: the :class:`planner.sequencer.PlannerSession` asking (its committed state,
            start CoM, budgets and statistics), ``None`` outside a session. Read-only use.
    """

    robot: Robot
    target_direction: np.ndarray
    load_state: RobotState | None = None
    excluded: frozenset[str] = frozenset()
    transition: int = 0
    scene_name: str = ""
    session: object | None = field(default=None, repr=False, compare=False)


@dataclass(frozen=True)
class RankedCandidate:
    """A candidate with its score terms (Eq. 8).

    Attributes:
        candidate: the candidate.
        score: ``L = a + alpha b + beta c`` [-] (for non-greedy selectors, their own score).
        a: load term ``[n; x_new x n]^T G F_BRLV`` [-].
        b: progress ``d^T (x_new - x_now)`` [m].
        c: reachability ``-|x_new - x_now|`` [m].
        rejected: why the filters rejected it, ``None`` if accepted.
        e: arm alignment ``n^T (x_root - x_new) / |x_root - x_new|`` [-] (hands; 0 for feet),
            weighted by :attr:`GreedySelector.arm_alignment` in ``score``.
    """

    candidate: CandidateLike = field(repr=False)
    score: float
    a: float
    b: float
    c: float
    rejected: str | None = None
    e: float = 0.0

    @property
    def name(self) -> str:
        return self.candidate.name

    def __repr__(self) -> str:
        tail = f", rejected={self.rejected!r}" if self.rejected else ""
        return (
            f"RankedCandidate({self.name!r}, L={self.score:.3f}, a={self.a:.3f}, "
            f"b={self.b:.3f}, c={self.c:.3f}{tail})"
        )


class ContactSelector(Protocol):
    """Ranks the candidates of one limb; the sequencer tries them in the returned order."""

    def rank(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        """Acceptable candidates for ``limb``, best first (empty: no useful candidate).

        Args:
            state: the current state (the limb's current contact, if any, is removed in it
                or about to be); ``x_now`` is read from its configuration.
            limb: the limb to place.
            candidates: the scene's candidates for that limb.
            context: robot, target direction, failure state, exclusions.
        """
        ...


def brlv_wrenches(robot: Robot, state: RobotState, gamma: float = 1.0) -> np.ndarray:
    """Eq. 7: ``F_BRLV_i = gamma (J_i^T)^+ tau_i + [f_i; n_i]`` per contact of ``state``.

    ``tau_i``, ``f_i``, ``n_i`` are the normalised BRLV elements of contact ``i`` [-];
    ``J_i`` is its LOCAL contact Jacobian restricted to the limb chain's joints, ``^+`` the
    pseudo-inverse (rcond 1e-6): :func:`planner.brlv.brlv_wrenches` at ``state``'s Jacobians.

    Returns:
        shape (k, 6), each row in its contact frame [-] (normalised force and moment).
    """
    if not state.contacts:
        return np.zeros((0, 6))
    J_all = contact_jacobians(robot, state.q, state.contacts)
    return eq7_wrenches(robot, state.brlv, state.contacts, J_all, gamma)


def total_wrench(state: RobotState, wrenches: np.ndarray, point=None) -> np.ndarray:
    """``G F``: the total wrench of per-contact wrenches, world frame, about ``point``.

    Args:
        state: gives the contacts (positions, rotations).
        wrenches: shape (k, 6), each row in its contact frame.
        point: moment reference [m], world, shape (3,) (default: the world origin, Eq. 1).

    Returns:
        ``[f; n]`` world frame, shape (6,) (units of ``wrenches``; moment times [m]).
    """
    p = np.zeros(3) if point is None else np.asarray(point, float)
    W = np.zeros(6)
    for c, w in zip(state.contacts, np.asarray(wrenches).reshape(-1, 6), strict=True):
        f = c.rotation @ w[:3]
        W[:3] += f
        W[3:] += c.rotation @ w[3:] + np.cross(c.position - p, f)
    return W


def limb_position(robot: Robot, q: np.ndarray, limb: str) -> np.ndarray:
    """Position of ``limb``'s contact frame at ``q`` [m], world, shape (3,)."""
    d = robot.model.createData()
    pin.framesForwardKinematics(robot.model, d, q)
    return d.oMf[robot.limb(limb).frame_id].translation.copy()


def _joint_positions(robot: Robot, q: np.ndarray, names: Sequence[str]) -> np.ndarray:
    d = robot.model.createData()
    pin.forwardKinematics(robot.model, d, q)
    return np.array([d.oMi[robot.model.getJointId(n)].translation for n in names])


#: Per robot: its knee joints by leg (:func:`knee_joint`, a function of the model and of the
#: read-only ``q_reference`` only) and a scratch Pinocchio data (:func:`_limb_points`).
_ROBOT_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _robot_cache(robot: Robot) -> dict:
    """The cache entry of ``robot``: ``{"data": pin.Data, "knee": {leg: joint name}}``."""
    entry = _ROBOT_CACHE.get(robot)
    if entry is None or entry["model"] is not robot.model:
        entry = {"model": robot.model, "data": robot.model.createData(), "knee": {}}
        _ROBOT_CACHE[robot] = entry
    return entry


def _limb_points(
    robot: Robot, q: np.ndarray, limb: str, knee: str | None
) -> tuple[np.ndarray, np.ndarray, float | None]:
    """At ``q``: ``limb``'s contact frame position [m], its first own joint's position [m]
    (world, (3,) each) and the height [m] of joint ``knee`` (``None`` without one), from one
    forward kinematics on the robot's scratch data: bit for bit the values of
    :func:`limb_position` and :func:`_joint_positions` (``framesForwardKinematics`` is
    ``forwardKinematics`` followed by the frame placements)."""
    m, lb = robot.model, robot.limb(limb)
    d = _robot_cache(robot)["data"]
    pin.framesForwardKinematics(m, d, q)
    x_now = d.oMf[lb.frame_id].translation.copy()
    first = d.oMi[m.getJointId(lb.own_joints[0])].translation.copy()
    knee_z = None if knee is None else float(d.oMi[m.getJointId(knee)].translation[2])
    return x_now, first, knee_z


def knee_joint(robot: Robot, limb: str) -> str:
    """The knee of a leg: the own-chain joint nearest half the leg length from the hip
    (computed once per robot and leg)."""
    knees = _robot_cache(robot)["knee"]
    name = knees.get(limb)
    if name is None:
        name = knees[limb] = _knee_joint(robot, limb)
    return name


def _knee_joint(robot: Robot, limb: str) -> str:
    """:func:`knee_joint`, uncached."""
    lb = robot.limb(limb)
    q0 = np.array(robot.q_reference)
    pts = _joint_positions(robot, q0, lb.own_joints)
    dist = np.linalg.norm(pts - pts[0], axis=1)
    return lb.own_joints[int(np.argmin(np.abs(dist - 0.5 * lb.length)))]


@dataclass(frozen=True)
class GreedySelector:
    """The paper's greedy contact-state selector (Eq. 8) with reachability filters.

    Attributes:
        alpha: gain of the progress term ``b`` [1/m] (paper: 1.4 ladders, 1.5 rock wall).
        beta: gain of the reachability term ``c`` [1/m] (paper: 1.0 ladders, 10 rock wall).
        gamma: gain of the torque part of Eq. 7 [-] (paper: 1.0).
        reach_factor: reject candidates farther than this times the limb length from the
            limb's first joint [-] (authors: 1.1).
        max_foot_tilt: reject foot candidates whose normal is farther from vertical [rad]
            (authors: 45 deg).
        knee_margin: reject foot candidates higher than the knee plus this [m].
        behind_tolerance: reject candidates with ``b < -behind_tolerance`` [m] (behind the
            limb's current position along ``d``).
        moment_reference: ``"origin"`` (the paper's G, moments about the world origin) or
            ``"com"`` (moments about the state's CoM, as the authors' ``(x - c) x n``).
        arm_alignment: gain ``delta`` of the arm-alignment term ``e`` (module docstring; not
            in the paper) [-]; 0 (default): Eq. 8 unchanged.
    """

    alpha: float = 1.4
    beta: float = 1.0
    gamma: float = 1.0
    reach_factor: float = 1.1
    max_foot_tilt: float = np.deg2rad(45.0)
    knee_margin: float = 0.0
    behind_tolerance: float = 0.0
    moment_reference: str = "origin"
    arm_alignment: float = 0.0

    def __post_init__(self):
        if self.moment_reference not in ("origin", "com"):
            raise ValueError(
                f"moment_reference must be 'origin' or 'com', got {self.moment_reference!r}"
            )

    def load_wrench(self, robot: Robot, state: RobotState) -> tuple[np.ndarray, np.ndarray]:
        """``G F_BRLV`` of ``state`` (world, shape (6,)) and the moment reference point [m]."""
        point = np.zeros(3) if self.moment_reference == "origin" else np.array(state.com)
        return total_wrench(state, brlv_wrenches(robot, state, self.gamma), point), point

    def evaluate(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        """Score terms of every candidate in input order, with the filters' verdicts."""
        robot = context.robot
        lb = robot.limb(limb)
        d = np.asarray(context.target_direction, float)
        q = np.asarray(state.q)
        knee = knee_joint(robot, limb) if lb.kind == "foot" else None
        x_now, first, knee_z = _limb_points(robot, q, limb, knee)
        load_state = context.load_state if context.load_state is not None else state
        W, point = self.load_wrench(robot, load_state)
        own = state.contact(limb)
        others = {c.label for c in state.contacts if c.limb != limb and c.label}
        out = []
        for cand in candidates:
            x = np.asarray(cand.position, float)
            n = np.asarray(cand.rotation, float)[:, 2]
            a = float(n @ W[:3] + np.cross(x - point, n) @ W[3:])
            b = float(d @ (x - x_now))
            c = -float(np.linalg.norm(x - x_now))
            e = 0.0
            if lb.kind == "hand":
                u = first - x
                e = float(n @ u / max(np.linalg.norm(u), 1e-9))
            reason = None
            if cand.name in context.excluded:
                reason = "already tried"
            elif own is not None and own.label == cand.name:
                reason = "the limb's current contact"
            elif cand.name in others:
                reason = "used by another limb"
            elif np.linalg.norm(x - first) > self.reach_factor * lb.length:
                reason = "out of reach"
            elif lb.kind == "foot" and np.arccos(np.clip(n[2], -1, 1)) > self.max_foot_tilt:
                reason = "foot normal too far from vertical"
            elif knee_z is not None and x[2] > knee_z + self.knee_margin:
                reason = "above the knee"
            elif b < -self.behind_tolerance:
                reason = "behind along the target direction"
            score = a + self.alpha * b + self.beta * c + self.arm_alignment * e
            out.append(RankedCandidate(cand, score, a, b, c, reason, e))
        return out

    def rank(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        """Accepted candidates by decreasing ``L`` (ties keep the scene order)."""
        ok = [r for r in self.evaluate(state, limb, candidates, context) if r.rejected is None]
        return sorted(ok, key=lambda r: -r.score)


@dataclass(frozen=True)
class SeededSelector:
    """``seed`` mode: ``first``'s top choice, then ``fallback``'s order for the rest.

    Attributes:
        first: e.g. a learned policy wrapped as a :class:`ContactSelector`.
        fallback: the selector that orders the alternatives tried when backtracking.
    """

    first: ContactSelector
    fallback: ContactSelector

    def rank(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        """``first``'s best candidate (if any), then ``fallback``'s ranking without it."""
        rest = self.fallback.rank(state, limb, candidates, context)
        top = self.first.rank(state, limb, candidates, context)[:1]
        if not top:
            return rest
        return top + [r for r in rest if r.name != top[0].name]


__all__ = [
    "CandidateLike",
    "ContactSelector",
    "GreedySelector",
    "RankedCandidate",
    "SeededSelector",
    "SelectionContext",
    "brlv_wrenches",
    "knee_joint",
    "limb_position",
    "total_wrench",
]
