"""Baseline agents for the env's candidate slots, and a random selector for the planner.

Env agents follow SB3's ``predict(obs, ..., action_masks=...) -> (action, state)`` so that
``evaluate.py`` and the benchmark treat them like trained policies.

* :class:`GreedyAgent`: the paper's greedy choice (Eq. 8). Slots hold the open alternatives
  in the greedy order, so slot 0 *is* the greedy choice (``from_features=False``, exact: it
  reproduces :func:`planner.sequencer.plan`); with ``from_features=True`` it recomputes
  ``L = a + alpha b + beta c`` from the slots' features and takes the best valid slot, which
  is also slot 0 unless the observation's clipping of the terms changes the order.
* :class:`RandomAgent`: uniform over the valid slots, from its own seeded generator.
* :class:`RandomSelector`: the same choice as a :class:`planner.selector.ContactSelector`
  for the plain planner: a random permutation of the K first greedy candidates (the env's
  slots), then the others in greedy order.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from brlv_gym.observation import SLOT_FEATURES
from planner.selector import (
    CandidateLike,
    GreedySelector,
    RankedCandidate,
    SelectionContext,
)
from planner.state import RobotState

#: Column of the slot features (``brlv_gym.observation``): valid, a, b, c.
_VALID, _A, _B, _C = 0, 13, 14, 15


def _mask(obs: dict, action_masks, n: int) -> np.ndarray:
    if action_masks is not None:
        return np.asarray(action_masks, bool).reshape(-1)[:n]
    slots = np.asarray(obs["candidates"]).reshape(n, SLOT_FEATURES)
    m = slots[:, _VALID] > 0.5
    if not m.any():
        m[0] = True
    return m


def _n_slots(obs: dict) -> int:
    return int(np.asarray(obs["candidates"]).size // SLOT_FEATURES)


class GreedyAgent:
    """Eq. 8 in the env: slot 0, or the best ``L`` from the slot features.

    Args:
        from_features: compute ``L = a + alpha b + beta c`` from the observation instead of
            taking slot 0.
        alpha, beta: Eq. 8 gains [1/m] (the rock wall's: 1.5 and 10; used with
            ``from_features``).
    """

    def __init__(self, from_features: bool = False, alpha: float = 1.5, beta: float = 10.0):
        self.from_features, self.alpha, self.beta = bool(from_features), alpha, beta

    def __repr__(self) -> str:
        return f"GreedyAgent(from_features={self.from_features})"

    def scores(self, obs: dict, action_masks=None) -> np.ndarray:
        """``L`` of every slot (``-inf`` where masked), shape (K,)."""
        n = _n_slots(obs)
        slots = np.asarray(obs["candidates"], float).reshape(n, SLOT_FEATURES)
        L = slots[:, _A] + self.alpha * slots[:, _B] + self.beta * slots[:, _C]
        return np.where(_mask(obs, action_masks, n), L, -np.inf)

    def predict(self, obs, state=None, episode_start=None, deterministic=True, action_masks=None):
        if not self.from_features:
            return np.asarray(0), None
        return np.asarray(int(np.argmax(self.scores(obs, action_masks)))), None


class RandomAgent:
    """Uniform over the valid slots (``action_masks``, else the slots' valid flags).

    Args:
        seed: seed of the agent's own generator (``None``: fresh entropy).
    """

    def __init__(self, seed: int | None = None):
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    def __repr__(self) -> str:
        return f"RandomAgent(seed={self.seed})"

    def predict(self, obs, state=None, episode_start=None, deterministic=True, action_masks=None):
        valid = np.flatnonzero(_mask(obs, action_masks, _n_slots(obs)))
        return np.asarray(int(self.rng.choice(valid))), None


class RandomSelector:
    """``ContactSelector``: a random order of the K first greedy candidates, then the rest.

    Args:
        greedy: the greedy selector that filters and pre-ranks (the scene's).
        n_slots: K, as in the env.
        seed: seed of the selector's generator.
    """

    def __init__(self, greedy: GreedySelector, n_slots: int = 8, seed: int | None = None):
        self.greedy, self.n_slots, self.seed = greedy, int(n_slots), seed
        self.rng = np.random.default_rng(seed)

    def __repr__(self) -> str:
        return f"RandomSelector(K={self.n_slots}, seed={self.seed})"

    def rank(
        self,
        state: RobotState,
        limb: str,
        candidates: Sequence[CandidateLike],
        context: SelectionContext,
    ) -> list[RankedCandidate]:
        ranked = self.greedy.rank(state, limb, candidates, context)
        head, tail = ranked[: self.n_slots], ranked[self.n_slots :]
        order = self.rng.permutation(len(head))
        n = len(head)
        head = [replace(head[i], score=float(n - j)) for j, i in enumerate(order)]
        return head + tail


__all__ = ["GreedyAgent", "RandomAgent", "RandomSelector"]
