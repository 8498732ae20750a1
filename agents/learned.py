"""A trained policy as a :class:`planner.selector.ContactSelector` for the plain planner.

The policy was trained in :class:`brlv_gym.ClimbEnv`, whose slots hold the K first open
candidates in the greedy (Eq. 8) order. :class:`LearnedSelector` rebuilds, inside the
planner, the observation the env would show at the same point of the search (same encoder,
same greedy pre-ranking with the same failure BRLV and exclusions, the session's committed
state, budgets and backtracks, from ``context.session``) and asks the policy for its
preference over the slots. Two modes (DESIGN section 4):

* ``replace``: the K slots in the policy's order (most preferred first), then candidates
  beyond the K slots in greedy order (the policy cannot see them). The sequencer re-ranks
  after each failed attempt that has a failure state, so every attempt is the policy's
  choice among the open slots, as in the env.
* ``seed``: at the first attempt of a transition the policy's top choice comes first, then
  the greedy order (:class:`planner.selector.SeededSelector`); every later ranking of that
  transition (after a failed attempt, or when a backtrack reopens it) is the greedy order.
  The policy proposes, Eq. 8 backtracks.

Outside a session (``context.session is None``) the observation lacks the start CoM and the
search statistics (zeros), which a policy has not seen in training: a warning is logged once.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from agents.policy_io import LoadedPolicy, load_policy
from brlv_gym.observation import ObservationEncoder
from planner.selector import (
    CandidateLike,
    GreedySelector,
    RankedCandidate,
    SeededSelector,
    SelectionContext,
)
from planner.sequencer import Decision, SequencerConfig, default_selector
from planner.state import RobotState

log = logging.getLogger(__name__)
MODES = ("replace", "seed")


class _PolicyOrder:
    """``replace`` mode as a selector of its own (used as ``SeededSelector.first``)."""

    def __init__(self, owner: LearnedSelector):
        self.owner = owner

    def rank(self, state, limb, candidates, context):
        return self.owner._policy_rank(state, limb, candidates, context)


class LearnedSelector:
    """Contact selection by a trained SB3 policy (module docstring).

    Args:
        policy: a :class:`agents.policy_io.LoadedPolicy`, or a policy directory to load
            (weights only, :func:`agents.policy_io.load_policy`).
        mode: ``"replace"`` or ``"seed"``.
        greedy: the greedy selector that pre-ranks the slots; default: the session scene's
            (:func:`planner.sequencer.default_selector`), as the env uses.
    """

    def __init__(
        self,
        policy: LoadedPolicy | str | Path,
        mode: str = "replace",
        greedy: GreedySelector | None = None,
    ):
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        self.policy = policy if isinstance(policy, LoadedPolicy) else load_policy(policy)
        self.mode, self.greedy = mode, greedy
        self.n_slots = self.policy.n_slots
        self._encoders: dict[int, ObservationEncoder] = {}
        self._warned = False
        self.queries = 0  # policy evaluations (for statistics)

    def __repr__(self) -> str:
        return f"LearnedSelector({self.policy!r}, mode={self.mode!r})"

    # -- ContactSelector ----------------------------------------------------------------------
    def rank(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        """Acceptable candidates for ``limb`` in this selector's order (module docstring)."""
        greedy = self._greedy(context)
        if self.mode == "replace":
            return self._policy_rank(state, limb, candidates, context)
        if self._tried(state, limb, context):
            return greedy.rank(state, limb, candidates, context)
        return SeededSelector(first=_PolicyOrder(self), fallback=greedy).rank(
            state, limb, candidates, context
        )

    # -- the env's observation inside the planner -------------------------------------------------
    def observation(
        self,
        state: RobotState,
        limb: str,
        ranked: Sequence[RankedCandidate],
        context: SelectionContext,
    ) -> dict[str, np.ndarray]:
        """The env's observation for a decision on ``limb`` from ``state`` (the remove state)."""
        enc = self._encoder(context)
        s = context.session
        tried = self._tried(state, limb, context)
        if s is None:
            if not self._warned:
                log.warning("LearnedSelector used outside a PlannerSession: partial observation")
                self._warned = True
            cfg = SequencerConfig()
            parts = dict(
                state=state,
                com0=None,
                target_direction=context.target_direction,
                goal_height=None,
                max_candidates=cfg.max_candidates,
                max_backtracks=cfg.max_backtracks,
                backtracks=0,
            )
        else:
            cfg = s.config
            parts = dict(
                state=s.current,
                com0=s.com0,
                target_direction=s.target_direction,
                goal_height=s.goal_height(),
                max_candidates=cfg.max_candidates,
                max_backtracks=cfg.max_backtracks,
                backtracks=s.backtracks,
            )
        decision = Decision(
            limb=limb,
            transition=context.transition,
            remove=state,
            alternatives=tuple(ranked),
            tried=tuple(tried),
            attempts_left=cfg.max_candidates - len(tried),
            reopened=self._reopened(limb, tried, context),
        )
        return enc.encode_parts(decision=decision, **parts)

    # -- internals -------------------------------------------------------------------------------
    def _greedy(self, context: SelectionContext) -> GreedySelector:
        if self.greedy is not None:
            return self.greedy
        s = context.session
        if s is None:
            return GreedySelector()
        return default_selector(s.scene, s.config)

    def _encoder(self, context: SelectionContext) -> ObservationEncoder:
        robot = context.robot
        enc = self._encoders.get(id(robot))
        if enc is None:
            enc = ObservationEncoder(robot, self.n_slots)
            for key, box in enc.space.spaces.items():
                want = self.policy.observation_space[key].shape
                if box.shape != want:
                    raise ValueError(
                        f"the policy expects observation {key!r} of shape {want}, the env "
                        f"gives {box.shape} (different n_slots or robot?)"
                    )
            self._encoders = {id(robot): enc}
        return enc

    @staticmethod
    def _tried(state: RobotState, limb: str, context: SelectionContext) -> list[str]:
        """Candidates already tried at this transition: ``excluded`` minus the limb's origin."""
        s = context.session
        current = s.current if s is not None else None
        origin = ""
        if current is not None and current.contact(limb) is not None:
            origin = current.contact(limb).label or ""
        return sorted(n for n in context.excluded if n and n != origin)

    @staticmethod
    def _reopened(limb: str, tried: Sequence[str], context: SelectionContext) -> bool:
        """Whether a backtrack reopened this transition (the env's ``decision.reopened``)."""
        s = context.session
        if s is None:
            return False
        d = s.decision
        if d is not None and d.limb == limb:  # re-ranking after a failed attempt
            return bool(d.reopened)
        return bool(tried)  # a new transition has tried nothing; a backtracked one has

    def _policy_rank(self, state, limb, candidates, context) -> list[RankedCandidate]:
        greedy = self._greedy(context)
        ranked = greedy.rank(state, limb, candidates, context)
        if not ranked:
            return []
        k = min(len(ranked), self.n_slots)
        obs = self.observation(state, limb, ranked, context)
        mask = np.zeros(self.n_slots, bool)
        mask[:k] = True
        scores = self.policy.scores(obs, mask)[:k]
        self.queries += 1
        order = sorted(range(k), key=lambda i: (-scores[i], i))  # ties: greedy order
        head = [replace(ranked[i], score=float(scores[i])) for i in order]
        return head + list(ranked[k:])


__all__ = ["MODES", "LearnedSelector"]
