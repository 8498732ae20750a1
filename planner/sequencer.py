"""The motion sequencer (paper, Section III-B): remove / reach / suspend with backtracking.

Starting from the scene's ``"start"`` stance (optimised by Algorithm 1,
:func:`planner.optimizer.optimize_robot_state`), limbs are moved one at a time in a cyclic
order (default :data:`planner.robot.LIMBS`: right hand, left hand, right foot, left foot). One
*transition* of limb ``l`` produces three states:

1. ``remove``: Algorithm 1 on the current contacts without ``l``'s contact (if ``l`` has no
   contact, the current state relabelled). If it fails, the sequencer backtracks to the
   previous transition's reach and reselects with the failure BRLV.
2. ``reach``: the selector (:mod:`planner.selector`) ranks ``l``'s candidates from the remove
   state. For each, in order: the IK moves the remove posture to put ``l`` on the candidate
   (CoM kept horizontally, supports kept), while the wrench QP is solved on the supports only,
   so the new contact carries zero wrench; if that is not BRLV-feasible the CoM is moved by
   Eq. 6-7 for a few iterations (the same update as Algorithm 1). If it still fails, the
   remaining candidates are re-ranked with the failure BRLV and the next one is tried, up to
   ``max_candidates``; when all fail, the sequencer backtracks.
3. ``suspend``: Algorithm 1 on all contacts, warm-started from the reach posture (which is
   itself a solution: the reach state relabelled is the fallback).

A limb with no acceptable candidate (selector returns nothing) is skipped. Backtracking pops
the last committed transition and continues its candidate list, ranked with the failure
BRLV. The search stops on the goal, or when a budget (states, backtracks, time) is spent or
backtracking is exhausted; it never raises for an infeasible scene.

Goals supported (``scene.goal``): ``height`` [m], displacement of the CoM along the target
direction from the start state, checked at suspend states; ``feet_on_kind`` (list of
candidate kinds), every foot's contact on a candidate of one of these kinds. Both must hold
when both are given.

Deliberate additions to the paper: the reach IK is seeded (directly; through an approach
point ``approach_distance`` along the candidate normal; or through an IK without the scene
bodies) because the IK is local; the reach's CoM loop is a short version of Algorithm 1
whose wrench QP excludes the new contact, since :func:`optimize_robot_state` solves the QP on
the same contacts as the IK.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from planner.brlv import compute_brlv
from planner.contact import ContactState, contact_from_candidate
from planner.exceptions import InfeasibleStance, PlannerError
from planner.ik import solve_ik
from planner.optimizer import OptimizerConfig, com_step, merit, optimize_robot_state
from planner.plan_io import Plan
from planner.robot import LIMBS, Robot
from planner.selector import (
    CandidateLike,
    ContactSelector,
    GreedySelector,
    RankedCandidate,
    SelectionContext,
)
from planner.state import RobotState
from planner.statics import optimize_brlv

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SequencerConfig:
    """Parameters of the motion sequencer.

    Attributes:
        optimizer: Algorithm 1 parameters for remove and suspend (authors: loop limit 20
            inside the sequencer).
        limb_order: cyclic limb order.
        max_states: budget on states generated (all phases, discarded ones included).
        max_backtracks: budget on backtracks.
        max_time: wall-time budget [s], checked between optimiser calls.
        max_candidates: reach attempts per transition (authors: a handful).
        reach_iterations: CoM updates of the reach step's loop.
        f_cst_scaling: ``"mass"`` or ``"literal"`` (:func:`contact_from_candidate`).
        approach_distance: stand-off of the IK's approach seed along the normal [m].
        ik_max_iterations: iteration cap of the reach IK calls.
        ik_stall_iterations: the reach IK calls stop after this many iterations without a 1 %
            improvement (the IK's default 8 stopped a two-hand reach from the floor that
            converges in 20 iterations).
        goal_height: overrides ``scene.goal["height"]`` [m] when set.
        start_stance: name of the scene stance to start from.
        reach_steps: the reach IK's homotopy seed moves the limb to the candidate through
            ``reach_steps - 1`` intermediate poses (< 2: off).
        torque_posture: when the reach posture is not BRLV-feasible, retry it with the IK's
            gravity-torque task on the zero-wrench limbs (``_torque_ik``), kept through the
            reach's CoM loop when it lowers the merit.
        torque_weight, torque_trust_region, torque_iterations: that task's weight [-], the
            IK's trust region with it [rad or m] and its iteration cap.
    """

    optimizer: OptimizerConfig = field(default_factory=lambda: OptimizerConfig(max_iterations=20))
    limb_order: tuple[str, ...] = LIMBS
    max_states: int = 300
    max_backtracks: int = 50
    max_time: float = 600.0
    max_candidates: int = 10
    reach_iterations: int = 8
    f_cst_scaling: str = "mass"
    approach_distance: float = 0.05
    ik_max_iterations: int = 200
    ik_stall_iterations: int = 20
    goal_height: float | None = None
    start_stance: str = "start"
    reach_steps: int = 3
    torque_posture: bool = True
    torque_weight: float = 0.1
    torque_trust_region: float = 0.05
    torque_iterations: int = 80


@dataclass(frozen=True)
class TransitionRecord:
    """One committed transition of the final plan.

    Attributes:
        limb: the limb moved.
        candidate: name of the chosen candidate; kind, variant: its kind and variant.
        choice: the chosen candidate's score terms.
        tried: candidate names tried at this transition, in order (the chosen one last).
        removed: the limb had a contact that was removed (False: it was free).
        brlv_max: ``max |BRLV|`` of the remove, reach and suspend states [-].
    """

    limb: str
    candidate: str
    kind: str
    variant: str
    choice: RankedCandidate
    tried: tuple[str, ...]
    removed: bool
    brlv_max: tuple[float, float, float]


@dataclass(frozen=True)
class PlanStats:
    """Statistics of a sequencer run.

    Attributes:
        states: states in the returned (or partial) plan.
        states_generated: states computed, discarded ones included.
        backtracks: backtracks performed.
        optimizer_calls: Algorithm 1 calls (remove, suspend, start) plus reach attempts.
        ik_calls: IK calls made by reach attempts (Algorithm 1's own IK calls excluded).
        time_s: wall time [s].
        transitions: the plan's transitions, in order.
    """

    states: int
    states_generated: int
    backtracks: int
    optimizer_calls: int
    ik_calls: int
    time_s: float
    transitions: tuple[TransitionRecord, ...]

    def to_dict(self) -> dict:
        """Plain data for the plan file's ``stats`` (transition records summarised)."""
        return {
            "states": self.states,
            "states_generated": self.states_generated,
            "backtracks": self.backtracks,
            "optimizer_calls": self.optimizer_calls,
            "ik_calls": self.ik_calls,
            "plan_time_s": self.time_s,
            "transitions": [
                {
                    "limb": t.limb,
                    "candidate": t.candidate,
                    "kind": t.kind,
                    "variant": t.variant,
                    "score": {
                        "L": t.choice.score,
                        "a": t.choice.a,
                        "b": t.choice.b,
                        "c": t.choice.c,
                    },
                    "tried": list(t.tried),
                    "brlv_max": list(t.brlv_max),
                }
                for t in self.transitions
            ],
        }


@dataclass(frozen=True)
class PlanResult:
    """Outcome of :func:`plan`.

    Attributes:
        plan: the plan (``None`` unless ``success``).
        success: the goal was reached.
        reason: why the search stopped.
        stats: statistics.
        partial: on failure, the deepest committed sequence as a plan (``None`` if even the
            start state failed); on success the same object as ``plan``.
    """

    plan: Plan | None
    success: bool
    reason: str
    stats: PlanStats
    partial: Plan | None = field(default=None, repr=False)


class _Budget(Exception):
    """Internal: a budget is spent."""


@dataclass
class _Frame:
    """A transition being planned or committed (mutable search bookkeeping)."""

    limb: str
    cursor: int
    before: RobotState
    remove: RobotState
    removed: bool
    alternatives: list[RankedCandidate]
    tried: list[str] = field(default_factory=list)
    origin: str = ""  # the candidate the limb leaves (not to be reached again)
    failure: RobotState | None = None
    choice: RankedCandidate | None = None
    reach: RobotState | None = None
    suspend: RobotState | None = None


def _excluded(frame: _Frame) -> tuple[str, ...]:
    return (*frame.tried, frame.origin)


def _sorted(contacts: Sequence[ContactState]) -> tuple[ContactState, ...]:
    order = {n: i for i, n in enumerate(LIMBS)}
    return tuple(sorted(contacts, key=lambda c: order.get(c.limb, len(order))))


def _relabel(state: RobotState, phase: str, limb: str | None) -> RobotState:
    return replace(state, phase=phase, target_limb=limb)


class _Sequencer:
    def __init__(self, scene, robot: Robot, selector: ContactSelector, cfg: SequencerConfig):
        self.scene, self.robot, self.selector, self.cfg = scene, robot, selector, cfg
        self.bodies = tuple(scene.bodies)
        self.d = np.asarray(scene.target_direction, float)
        self.t0 = time.perf_counter()
        self.generated = self.backtracks = self.optimizer_calls = self.ik_calls = 0
        self.data = robot.model.createData()
        self.com0: np.ndarray | None = None
        self.last_failure: RobotState | None = None
        self.last_reason = ""
        self.deepest: list[_Frame] = []

    # -- budgets ---------------------------------------------------------------------------
    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def check_budget(self) -> None:
        c = self.cfg
        if self.elapsed() > c.max_time:
            raise _Budget(f"time budget of {c.max_time:.0f} s spent")
        if self.generated >= c.max_states:
            raise _Budget(f"state budget of {c.max_states} states spent")
        if self.backtracks > c.max_backtracks:
            raise _Budget(f"backtrack budget of {c.max_backtracks} spent")

    # -- goal ------------------------------------------------------------------------------
    def goal_reached(self, state: RobotState) -> bool:
        goal = self.scene.goal
        h = self.cfg.goal_height if self.cfg.goal_height is not None else goal.get("height")
        kinds = goal.get("feet_on_kind")
        if h is None and not kinds:
            return False
        ok = True
        if h is not None:
            ok &= float(self.d @ (np.asarray(state.com) - self.com0)) >= float(h)
        if kinds:
            for foot in self.robot.feet:
                c = state.contact(foot)
                kind = None
                if c is not None and c.label:
                    try:
                        kind = self.scene.candidate(c.label).kind
                    except PlannerError:
                        kind = None
                ok &= kind in tuple(kinds)
        return bool(ok)

    # -- the three steps -------------------------------------------------------------------
    def optimize(self, contacts, q, com, phase, limb) -> RobotState | None:
        """Algorithm 1; the state if feasible, else ``None`` (failure kept in ``last_failure``)."""
        self.check_budget()
        self.optimizer_calls += 1
        self.generated += 1
        self.last_failure = None
        try:
            res = optimize_robot_state(
                self.robot,
                _sorted(contacts),
                q,
                self.bodies,
                com_init=com,
                config=self.cfg.optimizer,
                phase=phase,
                target_limb=limb,
            )
        except PlannerError as e:
            self.last_reason = str(e)
            return None
        if res.feasible:
            return res.state
        self.last_failure = res.state
        self.last_reason = res.reason
        return None

    def remove(self, current: RobotState, limb: str) -> tuple[RobotState | None, bool]:
        """The remove state (or ``None``) and whether a contact was removed."""
        if current.contact(limb) is None:
            return _relabel(current, "remove", limb), False
        supports = [c for c in current.contacts if c.limb != limb]
        if not supports:
            self.last_failure, self.last_reason = None, "no contact would be left"
            return None, True
        # lift the limb off its surface first: once released, its links are collision-checked
        # against the body they were touching
        c = current.contact(limb)
        lifted = replace(c, position=c.position + self.cfg.approach_distance * c.normal)
        q = self._ik(_sorted([*supports, lifted]), current.com, current.q, self.bodies)
        q = current.q if q is None else q
        return self.optimize(supports, q, current.com, "remove", limb), True

    def _ik(self, contacts, com, q, bodies):
        self.ik_calls += 1
        try:
            ik = solve_ik(
                self.robot,
                contacts,
                com,
                q,
                bodies,
                solver=self.cfg.optimizer.ik_solver,
                max_iterations=self.cfg.ik_max_iterations,
                stall_iterations=self.cfg.ik_stall_iterations,
            )
        except PlannerError:
            return None
        return np.array(ik.q) if ik.converged else None

    def _torque_ik(self, contacts, com, q, limb: str) -> np.ndarray | None:
        """The reach IK with a gravity-torque task (:func:`solve_ik` ``gravity_joints``) on
        every joint whose subtree holds no loaded contact (the reaching ``limb``'s new contact
        carries no wrench; limbs without contact; the torso when no hand holds), whose torque
        in the reach state is its gravity torque: the posture pull alone leaves a
        reaching or free arm at several times its torque limits. Small trust region (the task
        is strongly nonlinear); if the contact and CoM tasks are not met in the end, an IK
        without posture pull finishes from there (with it, the posture would walk back)."""
        m, cfg = self.robot.model, self.cfg
        # joints with no loaded contact in their subtree: their torque is their gravity torque
        loaded = {
            m.frames[self.robot.limb(c.limb).frame_id].parentJoint
            for c in contacts
            if c.limb != limb
        }
        idx = [
            m.joints[j].idx_v
            for j in range(2, m.njoints)
            if m.joints[j].nv == 1
            and not self.robot.locked[m.joints[j].idx_v - 6]
            and not loaded.intersection(m.subtrees[j])
        ]
        kw = dict(solver=cfg.optimizer.ik_solver, max_iterations=cfg.torque_iterations)
        self.ik_calls += 1
        try:
            ik = solve_ik(
                self.robot,
                contacts,
                com,
                q,
                self.bodies,
                gravity_joints=idx,
                gravity_weight=cfg.torque_weight,
                trust_region=cfg.torque_trust_region,
                **kw,
            )
            if ik.converged:
                return np.array(ik.q)
            self.ik_calls += 1
            ik = solve_ik(self.robot, contacts, com, ik.q, self.bodies, posture_weight=0.0, **kw)
        except PlannerError:
            return None
        return np.array(ik.q) if ik.converged else None

    def _homotopy(self, remove: RobotState, new: ContactState, contacts, com):
        """Seed through intermediate targets: the limb's contact frame moved from its pose at
        ``remove.q`` toward ``new`` in ``reach_steps`` IK solves, each warm-started by the
        previous one (a far target fails the IK's reach test at the upright start posture,
        while each intermediate one is within reach of the posture before it)."""
        n = self.cfg.reach_steps
        if n < 2:
            return None
        d = self.robot.model.createData()
        pin.framesForwardKinematics(self.robot.model, d, np.asarray(remove.q))
        start = d.oMf[self.robot.limb(new.limb).frame_id]
        goal = pin.SE3(np.asarray(new.rotation), np.asarray(new.position))
        q = remove.q
        for k in range(1, n):
            mid = pin.SE3.Interpolate(start, goal, k / n)
            mid_c = replace(new, position=mid.translation, rotation=mid.rotation)
            q = self._ik(_sorted([*remove.contacts, mid_c]), com, q, self.bodies)
            if q is None:
                return None
        return self._ik(contacts, com, q, self.bodies)

    def reach_posture(self, remove: RobotState, new: ContactState) -> np.ndarray | None:
        """A collision-free configuration on supports + ``new`` with the remove CoM."""
        contacts = _sorted([*remove.contacts, new])
        com = np.asarray(remove.com)
        q = self._ik(contacts, com, remove.q, self.bodies)
        if q is not None:
            return q
        approach = replace(new, position=new.position + self.cfg.approach_distance * new.normal)
        pre = self._ik(_sorted([*remove.contacts, approach]), com, remove.q, self.bodies)
        if pre is not None:
            q = self._ik(contacts, com, pre, self.bodies)
            if q is not None:
                return q
        q = self._homotopy(remove, new, contacts, com)
        if q is not None:
            return q
        for target in (com, None):  # seeds without the bodies, then with the CoM released
            free = self._ik(contacts, target, remove.q, ())
            if free is not None:
                q = self._ik(contacts, target, free, self.bodies)
                if q is not None:
                    return q
        return self._ik(contacts, None, remove.q, self.bodies)

    def _reach_state(self, q, supports, new, sol, limb) -> RobotState:
        contacts = _sorted([*supports, new])
        by_limb = {c.limb: w for c, w in zip(sol.qp.contacts, sol.wrenches, strict=True)}
        wrenches = np.array([by_limb.get(c.limb, np.zeros(6)) for c in contacts])
        tau = np.array(sol.tau)
        brlv = compute_brlv(self.robot, tau, contacts, wrenches)
        for a in (q, wrenches, tau):
            a.setflags(write=False)
        com = pin.centerOfMass(self.robot.model, self.data, q).copy()
        feasible = bool(sol.feasible and brlv.feasible(1e-6))
        return RobotState("reach", limb, q, com, contacts, wrenches, tau, brlv, feasible)

    def reach(self, remove: RobotState, limb: str, cand: CandidateLike) -> RobotState | None:
        """The reach state on ``cand`` (feasible) or ``None`` (``last_failure`` set)."""
        self.check_budget()
        self.optimizer_calls += 1
        self.generated += 1
        self.last_failure, self.last_reason = None, "no collision-free reach posture"
        cfg, oc = self.cfg, self.cfg.optimizer
        new = contact_from_candidate(limb, cand, self.robot.mass, cfg.f_cst_scaling)
        supports = _sorted(remove.contacts)
        contacts = _sorted([*supports, new])
        q = self.reach_posture(remove, new)
        if q is None:
            return None

        def qp(qk):
            try:
                return optimize_brlv(
                    self.robot, qk, supports, oc.solver, torque_weight=oc.torque_weight
                )
            except InfeasibleStance:
                return None

        sol = qp(q)
        torque_ik = False  # the free-limb torque task shaped the posture: keep it on
        if cfg.torque_posture and (
            sol is None or not self._reach_state(q, supports, new, sol, limb).feasible
        ):
            com_q = pin.centerOfMass(self.robot.model, self.data, q).copy()  # may differ from
            q2 = self._torque_ik(contacts, com_q, q, limb)  # remove's (IK seed without CoM)
            sol2 = None if q2 is None else qp(q2)
            m0 = np.inf if sol is None else merit(sol.brlv, oc.violation_penalty)
            if sol2 is not None and merit(sol2.brlv, oc.violation_penalty) < m0:
                q, sol, torque_ik = q2, sol2, True
        best = None
        for _ in range(cfg.reach_iterations + 1):
            if sol is None:
                self.last_reason = "no static equilibrium on the supports at the reach posture"
                break
            state = self._reach_state(q, supports, new, sol, limb)
            if best is None or merit(state.brlv, oc.violation_penalty) < best[0]:
                best = (merit(state.brlv, oc.violation_penalty), state)
            if state.feasible:
                return state
            com = state.com
            step = com_step(self.robot, sol, com, oc.gamma, oc.com_gain)
            n = float(np.linalg.norm(step))
            if n < oc.min_step:
                break
            step = step * min(1.0, oc.max_step / n)
            if torque_ik:
                q2 = self._torque_ik(contacts, com + step, q, limb)
            else:
                q2 = self._ik(contacts, com + step, q, self.bodies)
            if q2 is None:
                break
            sol2 = qp(q2)
            if sol2 is None or merit(sol2.brlv, oc.violation_penalty) >= best[0]:
                self.last_reason = "the CoM update does not lower the BRLV"
                break
            q, sol = q2, sol2
        self.last_failure = best[1] if best else None
        if best:
            self.last_reason = f"reach not BRLV-feasible (max |BRLV| {best[1].brlv_max:.3f})"
        return None

    def suspend(self, reach: RobotState, limb: str) -> RobotState:
        s = self.optimize(reach.contacts, reach.q, reach.com, "suspend", limb)
        return s if s is not None else _relabel(reach, "suspend", limb)

    # -- selection -------------------------------------------------------------------------
    def rank(self, state, limb, load_state=None, excluded=(), transition=0):
        ctx = SelectionContext(
            robot=self.robot,
            target_direction=self.d,
            load_state=load_state,
            excluded=frozenset(excluded),
            transition=transition,
            scene_name=self.scene.name,
        )
        return list(self.selector.rank(state, limb, self.scene.candidates_for(limb), ctx))

    def try_reach(self, frame: _Frame, depth: int) -> bool:
        """Try ``frame``'s alternatives in order; on success fill reach and suspend."""
        while frame.alternatives and len(frame.tried) < self.cfg.max_candidates:
            rc = frame.alternatives.pop(0)
            frame.tried.append(rc.name)
            reach = self.reach(frame.remove, frame.limb, rc.candidate)
            log.debug(
                "%.1fs reach %s -> %s: %s",
                self.elapsed(),
                frame.limb,
                rc.name,
                f"max|BRLV| {reach.brlv_max:.3f}" if reach else self.last_reason,
            )
            if reach is not None:
                frame.choice, frame.reach = rc, reach
                frame.suspend = self.suspend(reach, frame.limb)
                return True
            frame.failure = self.last_failure
            if self.last_failure is not None:  # reselect with the failure BRLV
                frame.alternatives = self.rank(
                    frame.remove, frame.limb, self.last_failure, _excluded(frame), depth
                )
        return False

    # -- search ----------------------------------------------------------------------------
    def run(self) -> tuple[RobotState | None, list[_Frame], bool, str]:
        cfg = self.cfg
        stance = self.scene.stance(cfg.start_stance)
        contacts = [
            contact_from_candidate(limb, c, self.robot.mass, cfg.f_cst_scaling)
            for limb, c in stance.items()
        ]
        q0 = np.array(self.robot.q_reference)
        feet = [c.position for c in contacts if self.robot.limb(c.limb).kind == "foot"]
        if feet:  # stand the reference posture on the start footholds
            pin.framesForwardKinematics(self.robot.model, self.data, q0)
            ref = np.mean(
                [self.data.oMf[self.robot.limb(f).frame_id].translation for f in self.robot.feet],
                axis=0,
            )
            q0[:3] += np.mean(feet, axis=0) - ref
        frames: list[_Frame] = []
        try:
            initial = self.optimize(contacts, q0, None, "initial", None)
        except _Budget as e:
            return None, frames, False, str(e)
        if initial is None:
            return None, frames, False, f"start stance infeasible: {self.last_reason}"
        self.com0 = np.asarray(initial.com)
        current, cursor, skipped = initial, 0, 0
        n = len(cfg.limb_order)
        try:
            while True:
                if self.goal_reached(current):
                    return initial, frames, True, "goal reached"
                self.check_budget()
                limb = cfg.limb_order[cursor % n]
                if not self.rank(current, limb, transition=len(frames)):
                    skipped += 1
                    cursor += 1
                    if skipped >= n:
                        return initial, frames, False, "no limb has a useful candidate"
                    continue
                skipped = 0
                remove, removed = self.remove(current, limb)
                log.debug(
                    "%.1fs remove %s: %s",
                    self.elapsed(),
                    limb,
                    f"max|BRLV| {remove.brlv_max:.3f}" if remove else self.last_reason,
                )
                frame = None
                if remove is not None:
                    left = current.contact(limb)
                    origin = left.label if left is not None else ""
                    frame = _Frame(
                        limb,
                        cursor,
                        current,
                        remove,
                        removed,
                        self.rank(remove, limb, excluded=(origin,), transition=len(frames)),
                        origin=origin,
                    )
                    if self.try_reach(frame, len(frames)):
                        frames.append(frame)
                        self.keep_deepest(frames)
                        current, cursor = frame.suspend, cursor + 1
                        continue
                    failure = frame.failure
                else:
                    failure = self.last_failure
                resumed = self.backtrack(frames, failure)
                if resumed is None:
                    what = f"{limb}: {self.last_reason}"
                    return initial, frames, False, f"backtracking exhausted ({what})"
                self.keep_deepest(frames)
                current, cursor = resumed.suspend, resumed.cursor + 1
        except _Budget as e:
            return initial, frames, False, str(e)

    def keep_deepest(self, frames: list[_Frame]) -> None:
        """Remember the deepest committed sequence (the partial plan on failure)."""
        if len(frames) > len(self.deepest):
            self.deepest = [replace(f, tried=list(f.tried)) for f in frames]

    def backtrack(self, frames: list[_Frame], failure: RobotState | None) -> _Frame | None:
        """Pop transitions until one reaches another candidate; ``None`` if none does."""
        while frames:
            self.backtracks += 1
            self.check_budget()
            frame = frames.pop()
            frame.reach = frame.suspend = frame.choice = None
            load = failure if failure is not None else frame.remove
            frame.alternatives = self.rank(
                frame.remove, frame.limb, load, _excluded(frame), len(frames)
            )
            if self.try_reach(frame, len(frames)):
                frames.append(frame)
                return frame
            failure = frame.failure
        return None


def plan(
    scene,
    robot: Robot,
    *,
    selector: ContactSelector | None = None,
    config: SequencerConfig | None = None,
) -> PlanResult:
    """Plan the key poses of a climb on ``scene`` (paper, Section III-B and III-C).

    Args:
        scene: a :class:`scenes.Scene` (bodies, candidates, ``"start"`` stance, target
            direction, goal, planner gains).
        robot: robot profile (its ``torque_scale`` should be the scene's).
        selector: contact-state selector; default :class:`GreedySelector` with the scene's
            ``alpha``, ``beta``, ``gamma``.
        config: sequencer parameters.

    Returns:
        The result; ``success`` is False with a ``reason`` (and a partial plan) when no plan
        was found within the budgets. Infeasible scenes do not raise.
    """
    cfg = config or SequencerConfig()
    p = scene.planner
    sel = selector or GreedySelector(
        alpha=float(p.get("alpha", 1.4)),
        beta=float(p.get("beta", 1.0)),
        gamma=float(p.get("gamma", cfg.optimizer.gamma)),
    )
    seq = _Sequencer(scene, robot, sel, cfg)
    initial, frames, success, reason = seq.run()
    if not success:
        frames = seq.deepest
    states: list[RobotState] = []
    if initial is not None:
        states.append(initial)
        for f in frames:
            states += [f.remove, f.reach, f.suspend]
    records = tuple(
        TransitionRecord(
            limb=f.limb,
            candidate=f.choice.name,
            kind=str(getattr(f.choice.candidate, "kind", "")),
            variant=str(getattr(f.choice.candidate, "variant", "")),
            choice=f.choice,
            tried=tuple(f.tried),
            removed=f.removed,
            brlv_max=(f.remove.brlv_max, f.reach.brlv_max, f.suspend.brlv_max),
        )
        for f in frames
    )
    stats = PlanStats(
        states=len(states),
        states_generated=seq.generated,
        backtracks=seq.backtracks,
        optimizer_calls=seq.optimizer_calls,
        ik_calls=seq.ik_calls,
        time_s=seq.elapsed(),
        transitions=records,
    )
    oc = cfg.optimizer
    planner_params = {
        "solver": oc.solver,
        "gamma": oc.gamma,
        "selector": type(sel).__name__,
        "f_cst": cfg.f_cst_scaling,
        "max_iterations": oc.max_iterations,
        "limb_order": list(cfg.limb_order),
    }
    for k in ("alpha", "beta", "gamma"):
        if hasattr(sel, k):
            planner_params[k if k != "gamma" else "selector_gamma"] = getattr(sel, k)
    partial = None
    if states:
        partial = Plan(
            robot=robot,
            states=tuple(states),
            scene_name=scene.name,
            scene_params=dict(scene.params),
            scene_seed=scene.seed,
            bodies=tuple(scene.bodies),
            planner=planner_params,
            stats={**stats.to_dict(), "success": success, "reason": reason},
        )
    return PlanResult(
        plan=partial if success else None,
        success=success,
        reason=reason,
        stats=stats,
        partial=partial,
    )


__all__ = ["PlanResult", "PlanStats", "SequencerConfig", "TransitionRecord", "plan"]
