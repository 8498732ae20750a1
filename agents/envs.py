"""Building the climbing env from plain data (JSON / YAML) and choosing its rock walls.

``train.py`` and ``evaluate.py`` take the env id and its keyword arguments as plain data, so
that a run is reproducible from its ``config.json``. :func:`env_kwargs_from_data` turns the
JSON-able form into :class:`brlv_gym.ClimbEnv` arguments: ``sequencer`` may be a dict of
:class:`planner.sequencer.SequencerConfig` fields (``optimizer`` a dict of
:class:`planner.optimizer.OptimizerConfig` fields); its wall-time budget defaults to
infinite, as in the env (a time budget makes episodes non-deterministic).

Training, validation and benchmark walls are disjoint (0-9999, 20000+, 10000-19999):
:class:`SceneSeeds` draws each training wall from ``TRAIN_SEEDS`` with its own seeded
generator, or cycles through a fixed list of held-out walls (``rewind()`` restarts the
list), passing the wall to the env as ``reset(options={"scene_seed": k})``. Fixed scenes
(ladders, car) are left alone.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, is_dataclass

import gymnasium as gym
import numpy as np

from planner.sequencer import SequencerConfig, sequencer_config_from_dict

#: Rock walls used for training (reset draws uniformly from this range).
TRAIN_SEEDS = range(0, 10_000)
#: First benchmark (test) wall: ``evaluate.py`` uses ``10000, 10001, ...`` (up to 19999).
EVAL_SEED_START = 10_000
#: First validation wall: the periodic evaluation of ``train.py`` (model selection) uses
#: ``20000, 20001, ...``, disjoint from both the training and the benchmark walls.
VALIDATION_SEED_START = 20_000


def sequencer_from_data(data: dict | SequencerConfig | None) -> SequencerConfig | None:
    """A :class:`SequencerConfig` from a dict of its fields (``None`` passes through); the
    wall-time budget defaults to infinite (:func:`planner.sequencer.sequencer_config_from_dict`).

    Raises:
        ValueError: an unknown field name (the valid ones are listed).
    """
    if data is None or isinstance(data, SequencerConfig):
        return data
    return sequencer_config_from_dict({"max_time": math.inf, **dict(data)})


def env_kwargs_from_data(data: dict | None) -> dict:
    """``ClimbEnv`` keyword arguments from their JSON-able form (a copy; see module doc)."""
    out = dict(data or {})
    if "sequencer" in out:
        out["sequencer"] = sequencer_from_data(out["sequencer"])
    if "render_size" in out and out["render_size"] is not None:
        out["render_size"] = tuple(out["render_size"])
    return out


def to_plain(obj):
    """JSON-able form of env kwargs (dataclasses to dicts, tuples to lists, inf to a string)."""
    if is_dataclass(obj) and not isinstance(obj, type):
        return to_plain(asdict(obj))
    if isinstance(obj, dict):
        return {str(k): to_plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return obj  # json writes Infinity, which json.loads reads back
    return obj


def parse_env_kwargs(text: str | None) -> dict:
    """The ``--env-kwargs`` JSON object (empty for ``None`` / ``""``).

    Raises:
        ValueError: not a JSON object.
    """
    if not text:
        return {}
    value = json.loads(text)
    if not isinstance(value, dict):
        raise ValueError(f"--env-kwargs must be a JSON object, got {text!r}")
    return value


class SceneSeeds(gym.Wrapper):
    """Chooses the rock wall of each reset: drawn from a range, or a fixed list in turn.

    Args:
        env: a ``brlv_gym`` env (possibly wrapped).
        seeds: ``range`` to draw from uniformly (training), or a sequence cycled in order
            (held-out evaluation walls).
        cycle: cycle through ``seeds`` in order instead of drawing.
    """

    def __init__(self, env: gym.Env, seeds: Sequence[int] = TRAIN_SEEDS, cycle: bool = False):
        super().__init__(env)
        self.seeds = seeds
        self.cycle = bool(cycle)
        if len(seeds) == 0:
            raise ValueError("seeds must not be empty")
        self._rng = np.random.default_rng()
        self._next = 0
        self.active = bool(getattr(env.unwrapped, "random_scene", False))

    def rewind(self) -> None:
        """Restart the cycle at its first wall (before each periodic evaluation)."""
        self._next = 0

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        options = dict(options or {})
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        if self.active and "scene_seed" not in options:
            if self.cycle:
                options["scene_seed"] = int(self.seeds[self._next % len(self.seeds)])
                self._next += 1
            elif isinstance(self.seeds, range) and self.seeds.step == 1:
                s = self.seeds
                options["scene_seed"] = int(self._rng.integers(s.start, s.stop))
            else:
                options["scene_seed"] = int(self._rng.choice(np.asarray(self.seeds)))
        return self.env.reset(seed=seed, options=options or None)

    def action_masks(self) -> np.ndarray:
        return self.env.unwrapped.action_masks()


def make_env(
    env_id: str,
    env_kwargs: dict | None = None,
    seeds: Sequence[int] = TRAIN_SEEDS,
    cycle: bool = False,
) -> gym.Env:
    """``gymnasium.make(env_id, **kwargs)`` with walls chosen by :class:`SceneSeeds`."""
    import brlv_gym  # noqa: F401  (registers the ids)

    env = gym.make(env_id, **env_kwargs_from_data(env_kwargs))
    return SceneSeeds(env, seeds, cycle=cycle)


__all__ = [
    "EVAL_SEED_START",
    "TRAIN_SEEDS",
    "VALIDATION_SEED_START",
    "SceneSeeds",
    "env_kwargs_from_data",
    "make_env",
    "parse_env_kwargs",
    "sequencer_from_data",
    "to_plain",
]
