"""The motion sequencer (paper, Section III-B): remove / reach / suspend with backtracking.

Starting from the scene's ``"start"`` stance (optimised by Algorithm 1,
:func:`planner.optimizer.optimize_robot_state`), limbs are moved one at a time in a cyclic
order (default :data:`planner.robot.LIMBS`: right hand, left hand, right foot, left foot). One
*transition* of limb ``l`` produces three states:

1. ``remove``: Algorithm 1 on the current contacts without ``l``'s contact (if ``l`` has no
   contact, the current state relabelled). If it fails, the sequencer backtracks to the
   previous transition's reach and reselects with the failure BRLV. A remove state with the
   limb lifted off its contact can be required to have a static lift-off on the way there
   (``lift_off_check``, off by default; else the touching remove, else a failed remove).
2. ``reach``: the selector (:mod:`planner.selector`) ranks ``l``'s candidates from the remove
   state. For each, in order: the IK moves the remove posture to put ``l`` on the candidate
   (CoM kept horizontally, supports kept), while the wrench QP is solved on the supports only,
   so the new contact carries zero wrench; if that is not BRLV-feasible the CoM is moved by
   Eq. 6-7 for a few iterations (the same update as Algorithm 1). If it still fails, the
   remaining candidates are re-ranked with the failure BRLV and the next one is tried, up to
   ``max_candidates``; when all fail, the sequencer backtracks.
3. ``suspend``: Algorithm 1 on all contacts, warm-started from the reach posture (which is
   itself a solution: the reach state relabelled is the fallback).

A limb with no acceptable candidate (selector returns nothing) is skipped; optionally
(``skip_failed_removes``, off by default) so is a limb whose remove fails. Backtracking pops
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

import functools
import itertools
import logging
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields, replace
from types import MappingProxyType

import numpy as np
import pinocchio as pin

from planner.brlv import compute_brlv
from planner.checks import check_integer, is_real
from planner.connector import (
    LIFT_OFF_FRACTIONS,
    RETRY_MAX_JOINT_STEP,
    SPLINE_PENETRATION,
    TimedPath,
    connect,
    lift_off,
    lift_off_retry,
    path_defect,
    segment_timing,
    transition_key,
)
from planner.contact import ContactState, check_f_cst_scaling, contact_from_candidate
from planner.exceptions import InfeasibleStance, InvalidInput, PlannerError
from planner.ik import solve_ik
from planner.optimizer import (
    OptimizerConfig,
    com_step,
    ik_tolerances,
    merit,
    optimize_robot_state,
)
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
            improvement (:func:`planner.ik.solve_ik` ``stall_iterations``). 20 before the
            IK's progress measure counted the clearance deficit of an iterate on its
            targets (the IK's default 8 had stopped a two-hand reach from the floor that
            converges in 20 iterations); with it, measured: 10 reaches the goal on the step
            ladder at 0.6 x (22 states, 49 generated instead of 52), the car entry at 1.0 x
            (the same plan), the G1 step ladder (31 states, 113 generated instead of 111) and
            the G1 vertical ladder (70 states, 13 backtracks instead of 18), at 0.79 x the
            step ladder's plan time; 8 leaves the G1 vertical ladder without a plan (budget
            of 300 states spent). The lift-off-checked step ladder at 1.0 x with the ladder
            at 0.35 m spends its 1000 states with 10 (28 key poses with 20).
        goal_height: overrides ``scene.goal["height"]`` [m] when set.
        start_stance: name of the scene stance to start from.
        reach_steps: the reach IK's homotopy seed moves the limb to the candidate through
            ``reach_steps - 1`` intermediate poses (< 2: off).
        torque_posture: when the reach posture is not BRLV-feasible, retry it with the IK's
            gravity-torque task on the zero-wrench limbs (``_torque_ik``), kept through the
            reach's CoM loop when it lowers the merit.
        torque_weight, torque_trust_region, torque_iterations: that task's weight [-], the
            IK's trust region with it [rad or m] and its iteration cap.
        approach_clearance: candidates whose outward normal is blocked by a scene body within
            this distance [m] of the contact point (the limb's distal links sit there) are
            not offered to the selector (0: off). On the rock wall, faces under or behind
            other rocks: the reach IK ended with the arm 5-15 cm inside rocks.
        remove_touching: the remove state keeps the removed limb on its contact, unloaded
            (the lift-off posture, which every continuous motion from the loaded to the lifted
            limb passes without toe-off or a jump); the swing lifts it. Otherwise the limb is
            lifted by ``approach_distance`` in the remove state: measured on the 0.6
            step-ladder plan, its foot removes then had no feasible motion (the standing knee
            at 1.6 x tau_max, or no wrenches within the contact limits, at every CoM on the
            way to the remove state). Off by default for now: with it the car entry at 1.0 x
            climbs (31 states, 19 backtracks), but the step ladder stops at the left foot's
            remove from the floor (at 0.6 x no static lift-off exists; at 1.0 x its reach
            ends at max |BRLV| 1.075).
        lift_off_check: a lifted remove state is accepted only if a lift-off posture
            exists: the limb touching its contact with zero wrench, the CoM horizontally
            somewhere on the line between the current and the remove state's CoMs
            (``planner.connector.LIFT_OFF_FRACTIONS``), within the instantaneous limits
            (:func:`planner.connector.lift_off`; :func:`~planner.connector.connect` releases
            the limb at the remove state's CoM if the posture there is within them, else at
            the least loaded fraction's). Otherwise the touching remove (as
            ``remove_touching``) is the remove state if feasible, else the remove fails.
            Measured on the 0.6 step-ladder plan without it: the right foot's remove from
            step 1 had no lift-off posture within the contact limits at any fraction (the
            lifted state's CoM 16 cm forward and 31 cm up), the left foot's from the floor
            needed 1.58 x the instantaneous limit at the remove state's CoM and 1.13 x at
            best (30 % of the way), and neither executed. Off by default: with it (budget
            1000 states / 400 backtracks) the 2-step step ladder has no plan at 0.6 x, 0.8 x
            or 1.0 x (the left foot cannot leave the floor with the right one on step 1; at
            0.6 x and 0.8 x the search is exhausted at that remove, 10 states, 30-35
            backtracks, 10-12 s; at 1.0 x after 58 backtracks, 18 s), nor with the ladder at
            ``base_distance`` 0.15 (174 backtracks, 101 s) or 0.25 (budget spent); at 0.35,
            1.0 x it has one (28 states, 964 generated, 214 backtracks, 104 s). Before the
            check counted the supports' forces (torques only), it accepted at 1.0 x a 28-state
            plan whose left foot left the floor with the right foot on step 1 at 1.11-1.13
            F_max (the wrench QP's relaxed solution); that segment's execution in PyBullet
            slipped a foot by 97 mm while unloading. The default search finds the paper's
            kind of plan (key poses all BRLV-feasible) in seconds.
        skip_failed_removes: when a limb's remove fails, the next limbs of the cycle are
            tried from the same committed state (each once) before backtracking; off (the
            default): the sequencer backtracks at once, as in the paper's strict cyclic order.
            Measured on the vertical ladder at 1.0 x (both feet on rung 1, right hand on rung
            10 at 2.0 m, left hand on rung 5-6, CoM 0.25-0.3 m behind the rungs): the right
            hand's remove has no wrench distribution within the contact limits (one hand pulls
            at most its F_max along its normal), the left hand's is feasible; with the
            option the left hand moves up (rung 9) instead of the search backtracking.
        connect_check: every transition is accepted only if the key-pose connector times it:
            :func:`~planner.connector.connect` builds its path and
            :func:`~planner.connector.segment_timing` finds a duration window within the
            instantaneous and 3 s average torque limits and the contact limits (what
            ``brlv-plan --execute`` executes; a lifted remove without one gets
            :func:`~planner.connector.lift_off_retry`'s further tries). A remove without one
            fails (backtrack), a
            reach without one is a failed candidate, a suspend without one is replaced by
            the reach state itself (no motion). The path must also not jump: no actuated
            joint may change by more than ``connect_max_joint_step`` [rad] between two of
            its IK samples (:meth:`~planner.connector.MotionPath.largest_joint_step`), and
            the joint spline between them may not go deeper than
            ``connect_max_penetration`` [m] into a body or the robot
            (:meth:`~planner.connector.MotionPath.spline_clearance`,
            :data:`~planner.connector.SPLINE_PENETRATION`). Off by
            default: it costs one connection and timing per transition (0.4-1 s each on the
            step ladder). Measured on the car entry at 1.0 x: without the check 37 states of
            which 33 of 36 segments execute (three have no window); with it 37 states (95
            generated, 11 backtracks, 12 of 73 transitions refused, 76 s) and all 36 execute
            in PyBullet. The 2-step step ladder has no plan with it (measured with the
            window test alone; the joint-step test only refuses more): at 0.6 x the search
            is exhausted at the left foot's remove from the floor (no window), at 1.0 x at
            its reach (max |BRLV| 1.075); with the ladder at 0.35 m, 1.0 x, with or without
            ``lift_off_check``, after 96 / 211 backtracks (with the joint-step test too:
            86 / 86). A lifted remove refused for its path's defect (a joint step or the
            spline into a body) or its missing window gets
            :func:`~planner.connector.lift_off_retry`'s further tries.
        connect_max_joint_step: see ``connect_check`` [rad]. Car entry at 1.0 x: with the
            joint-step test off, a 34-state plan whose one failing segment (a hand swing,
            a fall) jumped 0.76 rad; at 0.3 rad a 34-state plan (466 generated, 98
            backtracks) with one failing segment (a foot swing, a fall); at 0.5, 36 of 36.
        connect_max_penetration: see ``connect_check`` [m].

    Raises:
        InvalidInput: a field of the wrong type, NaN, or out of its range (e.g. a
            ``max_time`` that is not positive, an unknown or repeated limb in
            ``limb_order``), naming the field.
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
    ik_stall_iterations: int = 10
    goal_height: float | None = None
    start_stance: str = "start"
    reach_steps: int = 3
    torque_posture: bool = True
    torque_weight: float = 0.1
    torque_trust_region: float = 0.05
    torque_iterations: int = 80
    approach_clearance: float = 0.1
    remove_touching: bool = False
    lift_off_check: bool = False
    skip_failed_removes: bool = False
    connect_check: bool = False
    connect_max_joint_step: float = RETRY_MAX_JOINT_STEP
    connect_max_penetration: float = SPLINE_PENETRATION

    def __post_init__(self):
        if not isinstance(self.optimizer, OptimizerConfig):
            raise InvalidInput("optimizer", self.optimizer, "must be an OptimizerConfig")
        order = self.limb_order
        if isinstance(order, str) or not isinstance(order, Sequence) or not order:
            raise InvalidInput("limb_order", order, f"must be a non-empty sequence of {LIMBS}")
        unknown = [lb for lb in order if lb not in LIMBS]
        if unknown or len(set(order)) != len(order):
            raise InvalidInput("limb_order", order, f"must name each of {LIMBS} at most once")
        object.__setattr__(self, "limb_order", tuple(order))
        for name, low in _INT_FIELDS.items():
            check_integer(name, getattr(self, name), low)
        for name, check, what in _FLOAT_FIELDS:
            v = getattr(self, name)
            if not is_real(v) or np.isnan(v) or not check(float(v)):
                raise InvalidInput(name, v, what)
        g = self.goal_height
        if g is not None and not (is_real(g) and np.isfinite(g)):
            raise InvalidInput("goal_height", g, "must be None or a finite number")
        check_f_cst_scaling(self.f_cst_scaling)
        if not isinstance(self.start_stance, str) or not self.start_stance:
            raise InvalidInput("start_stance", self.start_stance, "must be a stance name")
        for name in _BOOL_FIELDS:
            if not isinstance(getattr(self, name), bool | np.bool_):
                raise InvalidInput(name, getattr(self, name), "must be true or false")


# SequencerConfig's checks: integer fields and their least value; number fields (NaN never)
_INT_FIELDS = {
    "max_states": 1,
    "max_backtracks": 0,
    "max_candidates": 1,
    "reach_iterations": 0,
    "ik_max_iterations": 1,
    "ik_stall_iterations": 1,
    "reach_steps": 0,
    "torque_iterations": 0,
}
_FLOAT_FIELDS = (
    ("max_time", lambda v: v > 0, "must be positive [s] (inf: no time budget)"),
    ("approach_distance", lambda v: 0 <= v < np.inf, "must be finite and >= 0 [m]"),
    ("torque_weight", lambda v: 0 <= v < np.inf, "must be finite and >= 0"),
    ("torque_trust_region", lambda v: 0 < v < np.inf, "must be finite and positive"),
    ("approach_clearance", lambda v: 0 <= v < np.inf, "must be finite and >= 0 [m]"),
    ("connect_max_joint_step", lambda v: 0 < v < np.inf, "must be finite and positive [rad]"),
    ("connect_max_penetration", np.isfinite, "must be finite [m]"),
)
_BOOL_FIELDS = (
    "torque_posture",
    "remove_touching",
    "lift_off_check",
    "skip_failed_removes",
    "connect_check",
)


def sequencer_config_from_dict(data: dict) -> SequencerConfig:
    """A :class:`SequencerConfig` from plain data (JSON / YAML): a dict of its fields, with
    ``optimizer`` a dict of :class:`planner.optimizer.OptimizerConfig` fields and
    ``limb_order`` a list.

    Raises:
        InvalidInput: not a dict, or an unknown field (the valid ones are listed).
    """
    if not isinstance(data, dict):
        raise InvalidInput("sequencer", data, "must be a dict of SequencerConfig fields")
    data = dict(data)
    valid = {f.name for f in fields(SequencerConfig)}
    unknown = sorted(set(data) - valid)
    if unknown:
        raise InvalidInput("sequencer", unknown, f"unknown fields; valid: {sorted(valid)}")
    opt = data.get("optimizer")
    if isinstance(opt, dict):
        ovalid = {f.name for f in fields(OptimizerConfig)}
        bad = sorted(set(opt) - ovalid)
        if bad:
            raise InvalidInput(
                "sequencer.optimizer", bad, f"unknown fields; valid: {sorted(ovalid)}"
            )
        data["optimizer"] = OptimizerConfig(**opt)
    if "limb_order" in data:
        data["limb_order"] = tuple(data["limb_order"])
    return SequencerConfig(**data)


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
        connect_checks, connect_rejections: transitions connected and timed by
            ``SequencerConfig.connect_check``, and those it refused (no duration window, or
            a joint step above ``connect_max_joint_step``).
    """

    states: int
    states_generated: int
    backtracks: int
    optimizer_calls: int
    ik_calls: int
    time_s: float
    transitions: tuple[TransitionRecord, ...]
    connect_checks: int = 0
    connect_rejections: int = 0

    def to_dict(self) -> dict:
        """Plain data for the plan file's ``stats`` (transition records summarised)."""
        return {
            "states": self.states,
            "states_generated": self.states_generated,
            "backtracks": self.backtracks,
            "optimizer_calls": self.optimizer_calls,
            "ik_calls": self.ik_calls,
            "plan_time_s": self.time_s,
            **(
                {
                    "connect_checks": self.connect_checks,
                    "connect_rejections": self.connect_rejections,
                }
                if self.connect_checks
                else {}
            ),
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
        connections: with ``SequencerConfig.connect_check``, the path and duration window
            of each transition of ``partial`` that the check accepted, by
            :func:`planner.connector.transition_key` (pass them to
            :func:`planner.playback.execute_states`); empty without the check.
    """

    plan: Plan | None
    success: bool
    reason: str
    stats: PlanStats
    partial: Plan | None = field(default=None, repr=False)
    connections: Mapping[tuple, TimedPath] = field(
        default_factory=lambda: MappingProxyType({}), repr=False
    )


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
    committed_once: bool = False
    load: RobotState | None = None  # the state whose BRLV drove the last ranking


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
        self.connect_checks = self.connect_rejections = 0  # SequencerConfig.connect_check
        self.connections: dict[tuple, TimedPath] = {}  # the transitions it accepted
        self.data = robot.model.createData()
        self.com0: np.ndarray | None = None
        self.last_failure: RobotState | None = None
        self.last_reason = ""
        self.last_lift_off = None
        self.deepest: list[_Frame] = []
        self.session = None  # the PlannerSession driving this search (selection context)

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
    def optimize(self, contacts, q, com, phase, limb, touching=()) -> RobotState | None:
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
                touching=touching,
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
        c = current.contact(limb)
        if self.cfg.remove_touching:  # the limb stays on its contact, carrying no wrench
            return self.optimize(supports, current.q, current.com, "remove", limb, (c,)), True
        # lift the limb off its surface first: once released, its links are collision-checked
        # against the body they were touching
        lifted = replace(c, position=c.position + self.cfg.approach_distance * c.normal)
        q = self._ik(_sorted([*supports, lifted]), current.com, current.q, self.bodies)
        q = current.q if q is None else q
        state = self.optimize(supports, q, current.com, "remove", limb)
        if state is None or not self.cfg.lift_off_check or self.lifts_off(current, state):
            return self._timed(current, state), True
        lo = self.last_lift_off
        touching = self.optimize(supports, current.q, current.com, "remove", limb, (c,))
        if touching is None:
            self.last_failure = None
            self.last_reason = (
                f"no static lift-off (max |BRLV| {lo.peak:.2f} under the instantaneous limits"
                f" ({lo.joint or 'no equilibrium'}) on the way to the lifted remove's CoM; "
                f"touching remove: {self.last_reason})"
            )
        return self._timed(current, touching), True

    def _timed(self, a: RobotState, b: RobotState | None) -> RobotState | None:
        """``b`` if the transition ``a -> b`` has a path without joint jumps or a spline
        through a body (:func:`~planner.connector.path_defect`) and a duration window
        (``connect_check``; always when off), else ``None`` with ``last_reason`` set (the
        defects are tested first: a path refused for one is not timed). A lifted remove
        refused either way gets :func:`~planner.connector.lift_off_retry`'s tries (the 0.35 m
        step ladder's left foot leaving step 1: the default path jumps 0.71 rad, the third
        try 0.29 rad with a window)."""
        if b is None or not self.cfg.connect_check:
            return b
        self.connect_checks += 1
        try:
            path = connect(self.robot, a, b, self.bodies)
        except PlannerError as e:
            ok, why = False, f"connect: {e}"
        else:
            cfg = self.cfg
            defect = path_defect(
                path, self.bodies, cfg.connect_max_joint_step, cfg.connect_max_penetration
            )
            ok, why = not defect, f"the {b.phase}'s path {defect}"
            if ok:
                timing, sustained = segment_timing(self.robot, path)
                ok = timing.feasible
                why = f"no duration window for the {b.phase} ({timing.limit_above or 'contact'})"
            if not ok:  # a lifted remove: the connector's further tries
                again = lift_off_retry(
                    self.robot,
                    a,
                    b,
                    self.bodies,
                    path,
                    cfg.connect_max_joint_step,
                    cfg.connect_max_penetration,
                )
                if again is not None:
                    (path, timing, sustained), ok = again, True
        if ok:
            self.connections[transition_key(a, b)] = TimedPath(path, timing, sustained)
            return b
        self.connect_rejections += 1
        self.last_failure, self.last_reason = None, why
        return None

    def prune_connections(self, frames: Sequence[_Frame]) -> None:
        """Drop the stored paths of transitions no frame of ``frames`` holds any more
        (states dropped by backtracking), so that ``connections`` stays bounded by the live
        frames' transitions (each path holds its IK samples and timing: a 0.35 m step-ladder
        search with the check accepted 221 transitions, most of them later backtracked)."""
        if not self.connections:
            return
        live = set()
        for f in frames:
            chain = [f.before, f.remove, f.reach, f.suspend]
            for a, b in itertools.pairwise(chain):
                if a is not None and b is not None:
                    live.add(transition_key(a, b))
        for k in [k for k in self.connections if k not in live]:
            del self.connections[k]

    def lifts_off(self, current: RobotState, remove: RobotState) -> bool:
        """Has the limb released from ``current`` to ``remove`` a static lift-off posture on
        the line between their horizontal CoMs (``SequencerConfig.lift_off_check``)? The
        scan is :func:`~planner.connector.connect`'s (``LIFT_OFF_FRACTIONS``, the same IK),
        so the connector finds the posture the check accepted and releases the limb there
        (at ``remove``'s CoM when that posture is within the limits). The result is kept in
        ``last_lift_off`` (its ``peak``: the least loaded posture's)."""
        self.ik_calls += len(LIFT_OFF_FRACTIONS)
        lo = lift_off(self.robot, current, remove, self.bodies, fractions=LIFT_OFF_FRACTIONS)
        self.last_lift_off = lo
        return lo.feasible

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
                **ik_tolerances(self.cfg.optimizer),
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
        cfg = self.cfg
        # joints with no loaded contact in their subtree: their torque is their gravity torque
        idx = self.robot.unloaded_joints([c.limb for c in contacts if c.limb != limb]).tolist()
        kw = dict(
            solver=cfg.optimizer.ik_solver,
            max_iterations=cfg.torque_iterations,
            **ik_tolerances(cfg.optimizer),
        )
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
                return self._timed(remove, state)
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
        s = self._timed(reach, self.optimize(reach.contacts, reach.q, reach.com, "suspend", limb))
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
            session=self.session,
        )
        return list(self.selector.rank(state, limb, self.candidates_for(limb), ctx))

    def candidates_for(self, limb: str) -> list:
        """The scene's candidates of ``limb`` the selector is offered (occluded ones dropped)."""
        return [c for c in self.scene.candidates_for(limb) if c.name not in self.occluded]

    @functools.cached_property
    def occluded(self) -> frozenset[str]:
        """Names of the candidates whose approach along the normal is blocked: a point at
        1/4 .. 4/4 of ``approach_clearance`` out of the limb's target (the candidate's
        ``limb_position`` if it has one, e.g. a sole centre set back from a rock's edge)
        lies inside a body."""
        a = self.cfg.approach_clearance
        cands = self.scene.candidates
        if a <= 0 or not cands:
            return frozenset()
        t = a * np.arange(1, 5) / 4
        pos = np.array([getattr(c, "limb_position", c.position) for c in cands])
        nrm = np.array([c.normal for c in cands])
        pts = (pos[:, None, :] + t[None, :, None] * nrm[:, None, :]).reshape(-1, 3)
        inside = np.zeros(len(pts), bool)
        for body in self.bodies:
            inside |= body.signed_distance(pts)[0] < 0.0
        hit = inside.reshape(len(cands), len(t)).any(axis=1)
        return frozenset(c.name for c, h in zip(cands, hit, strict=True) if h)

    def keep_deepest(self, frames: list[_Frame]) -> None:
        """Remember the deepest committed sequence (the partial plan on failure)."""
        if len(frames) > len(self.deepest):
            self.deepest = [replace(f, tried=list(f.tried)) for f in frames]

    # -- start -----------------------------------------------------------------------------
    def start_state(self) -> RobotState | None:
        """Algorithm 1 on the scene's start stance (``None``: infeasible, reason kept)."""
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
        return self.optimize(contacts, q0, None, "initial", None)


@dataclass(frozen=True)
class Decision:
    """A pending choice of the search: which candidate the limb should try to reach next.

    Attributes:
        limb: the limb being placed.
        transition: index of the transition (0-based; the plan's states ``3 t + 1 .. 3 t + 3``).
        remove: the remove state the reach starts from (the limb unloaded or free).
        alternatives: the candidates still open, in the selector's order (re-ranked with the
            failure BRLV after a failed attempt, as the sequencer does).
        tried: candidate names already tried at this transition, in order.
        attempts_left: reach attempts left at this transition (``max_candidates`` budget).
        reopened: the transition was reopened by a backtrack.
    """

    limb: str
    transition: int
    remove: RobotState = field(repr=False)
    alternatives: tuple[RankedCandidate, ...]
    tried: tuple[str, ...]
    attempts_left: int
    reopened: bool


@dataclass(frozen=True)
class Attempt:
    """Outcome of :meth:`PlannerSession.attempt`.

    Attributes:
        limb: the limb; candidate: the candidate tried.
        reached: the reach was BRLV-feasible and the transition was committed.
        reason: why the reach failed ("" if reached).
        backtracks: backtracks performed after the attempt (before the next decision).
        transitions: committed transitions after the attempt (and any backtrack).
        states: on success the transition's (before, remove, reach, suspend) states (kept
            even if a backtrack right after the attempt pops the transition), else ``()``.
    """

    limb: str
    candidate: str
    reached: bool
    reason: str
    backtracks: int
    transitions: int
    states: tuple[RobotState, ...] = field(default=(), repr=False)


class PlannerSession:
    """The motion sequencer as a step-wise search (what :func:`plan` runs, one choice at a time).

    The search runs by itself between *decisions*: after each committed transition it picks
    the next limb of the cyclic order that has candidates, computes its remove state, ranks
    its candidates and stops at a :class:`Decision`; a remove that fails backtracks at once
    (paper, Section III-B). :meth:`attempt` tries one of the open alternatives; :func:`plan`
    always tries the first (the selector's choice), :mod:`brlv_gym` lets a policy choose.
    A failed attempt leaves the committed plan unchanged; when a transition has no
    alternative (or attempt) left, the search backtracks to the previous transition and
    continues its own alternatives there, re-ranked with the failure BRLV.

    Budgets spent, the goal reached or backtracking exhausted end the search (``done``);
    nothing raises for an infeasible scene.

    Args:
        scene: a :class:`scenes.Scene`.
        robot: robot profile (its ``torque_scale`` should be the scene's).
        selector: contact-state selector; default :func:`default_selector` of the scene.
        config: sequencer parameters.
    """

    def __init__(
        self,
        scene,
        robot: Robot,
        *,
        selector: ContactSelector | None = None,
        config: SequencerConfig | None = None,
    ):
        self.config = config or SequencerConfig()
        self.selector = selector or default_selector(scene, self.config)
        self.scene, self.robot = scene, robot
        self._seq = _Sequencer(scene, robot, self.selector, self.config)
        self._seq.session = self
        self._frames: list[_Frame] = []
        self._pending: _Frame | None = None
        self._initial: RobotState | None = None
        self._current: RobotState | None = None
        self._cursor = 0
        self._limb = ""  # the limb whose failure started the current backtrack
        self._started = self._done = self._success = self._budget_spent = False
        self._reason = "not started"

    # -- public state ----------------------------------------------------------------------
    @property
    def done(self) -> bool:
        """The search has ended (goal, budget, or backtracking exhausted)."""
        return self._done

    @property
    def success(self) -> bool:
        return self._success

    @property
    def reason(self) -> str:
        """Why the search ended ("" while it runs)."""
        return self._reason if self._done else ""

    @property
    def budget_spent(self) -> bool:
        """The search ended because a budget (states, backtracks, time) was spent."""
        return self._budget_spent

    @property
    def initial(self) -> RobotState | None:
        """The optimised start state (``None`` before :meth:`start` or if infeasible)."""
        return self._initial

    @property
    def current(self) -> RobotState | None:
        """The last committed state (the suspend of the last transition, or the start)."""
        return self._frames[-1].suspend if self._frames else self._initial

    @property
    def states(self) -> tuple[RobotState, ...]:
        """The committed states: start, then remove, reach, suspend of every transition."""
        out = [] if self._initial is None else [self._initial]
        for f in self._frames:
            out += [f.remove, f.reach, f.suspend]
        return tuple(out)

    @property
    def transitions(self) -> int:
        return len(self._frames)

    @property
    def backtracks(self) -> int:
        return self._seq.backtracks

    @property
    def optimizer_calls(self) -> int:
        return self._seq.optimizer_calls

    @property
    def states_generated(self) -> int:
        return self._seq.generated

    @property
    def elapsed(self) -> float:
        """Wall time since the session was created [s]."""
        return self._seq.elapsed()

    @property
    def com0(self) -> np.ndarray | None:
        """CoM of the start state [m], world (the goal height is measured from it)."""
        return None if self._seq.com0 is None else np.array(self._seq.com0)

    @property
    def target_direction(self) -> np.ndarray:
        return np.array(self._seq.d)

    def candidates_for(self, limb: str) -> list:
        """The candidates of ``limb`` that the selector is offered: the scene's, without those
        whose approach along the normal is blocked (``SequencerConfig.approach_clearance``)."""
        return self._seq.candidates_for(limb)

    def goal_height(self) -> float | None:
        """The goal's CoM displacement along the target direction [m] (``None``: no height)."""
        c = self.config
        return c.goal_height if c.goal_height is not None else self.scene.goal.get("height")

    @property
    def decision(self) -> Decision | None:
        """The pending choice (``None`` when the search is done or not started)."""
        f = self._pending
        if f is None or self._done:
            return None
        return Decision(
            limb=f.limb,
            transition=len(self._frames),
            remove=f.remove,
            alternatives=tuple(f.alternatives),
            tried=tuple(f.tried),
            attempts_left=self.config.max_candidates - len(f.tried),
            reopened=f.committed_once,
        )

    # -- driving the search ----------------------------------------------------------------
    def start(self) -> None:
        """Optimise the start state and run to the first decision (or the end)."""
        if self._started:
            raise PlannerError("the session has already started")
        self._started = True
        seq = self._seq
        try:
            initial = seq.start_state()
        except _Budget as e:
            self._budget_spent = True
            self._finish(False, str(e))
            return
        if initial is None:
            self._finish(False, f"start stance infeasible: {seq.last_reason}")
            return
        self._initial = initial
        seq.com0 = np.asarray(initial.com)
        self._guarded(self._advance)

    def attempt(self, index: int = 0) -> Attempt:
        """Try to reach the open alternative ``index`` of :attr:`decision`.

        On success the transition (remove, reach, suspend) is committed and the search runs to
        the next decision; on failure the candidate is closed, the others are re-ranked with
        the failure BRLV, and the search backtracks if none (or no attempt) is left.

        Raises:
            PlannerError: no decision is pending (not started, or done).
            InvalidInput: ``index`` is not an open alternative.
        """
        frame = self._pending
        if frame is None or self._done:
            raise PlannerError("no decision is pending (the search is done or not started)")
        n = len(frame.alternatives)
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
            raise InvalidInput("index", index, "must be an integer")
        if not 0 <= index < n:
            raise InvalidInput("index", index, f"must be in [0, {n}) (open alternatives)")
        seq = self._seq
        bt0 = seq.backtracks
        rc = frame.alternatives[int(index)]
        reached, reason, states = False, "", ()

        def go():
            nonlocal reached, reason, states
            frame.alternatives.pop(int(index))
            frame.tried.append(rc.name)
            reach = seq.reach(frame.remove, frame.limb, rc.candidate)
            log.debug(
                "%.1fs reach %s -> %s: %s",
                seq.elapsed(),
                frame.limb,
                rc.name,
                f"max|BRLV| {reach.brlv_max:.3f}" if reach else seq.last_reason,
            )
            if reach is not None:
                reached = True
                frame.choice, frame.reach = rc, reach
                frame.suspend = seq.suspend(reach, frame.limb)
                frame.committed_once = True
                states = (frame.before, frame.remove, frame.reach, frame.suspend)
                self._frames.append(frame)
                seq.keep_deepest(self._frames)
                self._pending = None
                self._cursor = frame.cursor + 1
                self._advance()
                return
            reason = seq.last_reason
            frame.failure = seq.last_failure
            if seq.last_failure is not None:  # reselect with the failure BRLV
                frame.load = seq.last_failure
            # the selector is asked again after every failure (with the last load state when
            # this one left none): a greedy order does not change, a policy sees the update
            frame.alternatives = seq.rank(
                frame.remove, frame.limb, frame.load, _excluded(frame), len(self._frames)
            )
            if not self._open(frame):
                self._pending = None
                self._backtrack(frame.failure)

        self._guarded(go)
        return Attempt(
            frame.limb, rc.name, reached, reason, seq.backtracks - bt0, len(self._frames), states
        )

    def run(self) -> PlanResult:
        """Start if needed and always try the first alternative until done (:func:`plan`)."""
        if not self._started:
            self.start()
        while not self._done:
            self.attempt(0)
        return self.result()

    # -- internals -------------------------------------------------------------------------
    def _finish(self, success: bool, reason: str) -> None:
        self._done, self._success, self._reason = True, success, reason
        self._pending = None
        self._seq.prune_connections(self._live_frames())

    def _guarded(self, fn) -> None:
        try:
            fn()
        except _Budget as e:
            self._budget_spent = True
            self._finish(False, str(e))

    def _open(self, frame: _Frame) -> bool:
        """Make ``frame`` the pending decision if it has an alternative and attempts left."""
        if frame.alternatives and len(frame.tried) < self.config.max_candidates:
            self._pending = frame
            return True
        return False

    def _advance(self) -> None:
        """From the committed state, run to the next decision, or end the search."""
        seq, cfg = self._seq, self.config
        n, skipped, failed = len(cfg.limb_order), 0, 0
        while True:
            current = self.current
            if seq.goal_reached(current):
                self._finish(True, "goal reached")
                return
            seq.check_budget()
            limb = cfg.limb_order[self._cursor % n]
            if not seq.rank(current, limb, transition=len(self._frames)):
                skipped += 1
                self._cursor += 1
                if skipped >= n:
                    self._finish(False, "no limb has a useful candidate")
                    return
                continue
            skipped = 0
            self._limb = limb
            remove, removed = seq.remove(current, limb)
            log.debug(
                "%.1fs remove %s: %s",
                seq.elapsed(),
                limb,
                f"max|BRLV| {remove.brlv_max:.3f}" if remove else seq.last_reason,
            )
            if remove is None:
                if cfg.skip_failed_removes and failed < n - 1:
                    failed += 1  # try the next limb in the cycle before backtracking
                    self._cursor += 1
                    continue
                self._backtrack(seq.last_failure)
                return
            left = current.contact(limb)
            origin = left.label if left is not None else ""
            frame = _Frame(
                limb,
                self._cursor,
                current,
                remove,
                removed,
                seq.rank(remove, limb, excluded=(origin,), transition=len(self._frames)),
                origin=origin,
            )
            if self._open(frame):
                return
            self._backtrack(frame.failure)
            return

    def _backtrack(self, failure: RobotState | None) -> None:
        """Pop transitions until one has an open alternative (pending), else end the search."""
        seq, frames = self._seq, self._frames
        while frames:
            seq.backtracks += 1
            seq.check_budget()
            frame = frames.pop()
            frame.reach = frame.suspend = frame.choice = None
            frame.load = failure if failure is not None else frame.remove
            frame.alternatives = seq.rank(
                frame.remove, frame.limb, frame.load, _excluded(frame), len(frames)
            )
            if self._open(frame):
                seq.prune_connections(self._live_frames())
                return
            failure = frame.failure
        self._finish(False, f"backtracking exhausted ({self._limb}: {seq.last_reason})")

    def _live_frames(self) -> list[_Frame]:
        """The frames whose states a result can still hold: the committed ones, the pending
        decision and the deepest partial plan."""
        pending = [self._pending] if self._pending is not None else []
        return [*self._frames, *pending, *self._seq.deepest]

    def snapshot(self) -> PlanResult:
        """The committed plan as it stands now (also while the search runs), as a result.

        ``plan`` is set only if the search succeeded; ``partial`` holds the committed
        states (``None`` before the start state exists).
        """
        reason = self._reason if self._done else "search in progress"
        return _result(self._seq, self._initial, self._frames, self._success, reason)

    def result(self) -> PlanResult:
        """The plan (on success) or the deepest partial plan, with statistics."""
        if not self._done:
            raise PlannerError("the search is not done")
        frames = self._frames if self._success else self._seq.deepest
        return _result(self._seq, self._initial, frames, self._success, self._reason)


def default_selector(scene, config: SequencerConfig | None = None) -> GreedySelector:
    """The greedy selector (Eq. 8) with the scene's ``alpha``, ``beta``, ``gamma`` (and its
    optional ``arm_alignment``, default 0: Eq. 8 as in the paper)."""
    cfg = config or SequencerConfig()
    p = scene.planner
    return GreedySelector(
        alpha=float(p.get("alpha", 1.4)),
        beta=float(p.get("beta", 1.0)),
        gamma=float(p.get("gamma", cfg.optimizer.gamma)),
        arm_alignment=float(p.get("arm_alignment", 0.0)),
    )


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
    return PlannerSession(scene, robot, selector=selector, config=config).run()


def _result(seq: _Sequencer, initial, frames, success: bool, reason: str) -> PlanResult:
    """The :class:`PlanResult` of a finished search."""
    scene, robot, cfg, sel = seq.scene, seq.robot, seq.cfg, seq.selector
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
        connect_checks=seq.connect_checks,
        connect_rejections=seq.connect_rejections,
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
    keys = [transition_key(a, b) for a, b in itertools.pairwise(states)]
    connections = {k: seq.connections[k] for k in keys if k in seq.connections}
    return PlanResult(
        plan=partial if success else None,
        success=success,
        reason=reason,
        stats=stats,
        partial=partial,
        connections=MappingProxyType(connections),
    )


__all__ = [
    "Attempt",
    "Decision",
    "PlanResult",
    "PlanStats",
    "PlannerSession",
    "SequencerConfig",
    "TransitionRecord",
    "default_selector",
    "plan",
    "sequencer_config_from_dict",
]
