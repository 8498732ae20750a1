"""Policy files that load safely: plain JSON for the structure, tensors only for the weights.

A policy is a directory holding two files:

=================  ===========================================================================
``policy.json``    format ``brlv-policy/1``: the algorithm (``MaskablePPO``, ``PPO`` or
                   ``DQN``), the observation and action spaces (shapes and bounds), the
                   network (``net_arch``, activation name), the env id and JSON env kwargs it
                   was trained on, and free-form ``training`` metadata (command, seed, time)
``policy.pth``     the policy's ``state_dict`` (``torch.save``)
=================  ===========================================================================

:func:`load_policy` parses the JSON with :mod:`json`, picks the policy class from a fixed
table (never a name looked up in a module), builds it, and reads the weights with
``torch.load(weights_only=True)``, whose restricted unpickler accepts tensors and plain
containers only: a file that carries any other pickled object (which could run code when
unpickled) is refused with :class:`PolicyLoadError` before anything in it is executed.
SB3's ``BaseAlgorithm.load`` is not used: it unpickles the archive's ``data`` entry with
cloudpickle, which runs whatever code the file contains.
"""

from __future__ import annotations

import json
import pickle
from pathlib import Path
from typing import Any

import numpy as np
import torch
from gymnasium import spaces

from planner.atomic import atomic_write

FORMAT = "brlv-policy/1"
ALGOS = ("MaskablePPO", "PPO", "DQN")
_ACTIVATIONS = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU, "elu": torch.nn.ELU}


class PolicyLoadError(RuntimeError):
    """A policy file is missing, malformed, or carries more than plain data and tensors."""


# -- spaces <-> JSON --------------------------------------------------------------------------
def space_to_data(space: spaces.Space) -> dict:
    """JSON-able description of a ``Dict`` of ``Box``es, a ``Box`` or a ``Discrete``."""
    if isinstance(space, spaces.Dict):
        return {"type": "Dict", "spaces": {k: space_to_data(v) for k, v in space.spaces.items()}}
    if isinstance(space, spaces.Box):
        return {
            "type": "Box",
            "shape": list(space.shape),
            "low": space.low.ravel().tolist(),
            "high": space.high.ravel().tolist(),
            "dtype": str(space.dtype),
        }
    if isinstance(space, spaces.Discrete):
        return {"type": "Discrete", "n": int(space.n)}
    raise PolicyLoadError(f"unsupported space {space!r}")


def space_from_data(data: dict) -> spaces.Space:
    """Inverse of :func:`space_to_data`."""
    try:
        kind = data["type"]
        if kind == "Dict":
            return spaces.Dict({k: space_from_data(v) for k, v in data["spaces"].items()})
        if kind == "Box":
            if data.get("dtype", "float32") != "float32":
                raise PolicyLoadError(f"Box dtype must be float32, got {data['dtype']!r}")
            shape = tuple(int(n) for n in data["shape"])
            low = np.asarray(data["low"], np.float32).reshape(shape)
            high = np.asarray(data["high"], np.float32).reshape(shape)
            return spaces.Box(low, high, dtype=np.float32)
        if kind == "Discrete":
            return spaces.Discrete(int(data["n"]))
    except (KeyError, TypeError, ValueError) as e:
        raise PolicyLoadError(f"malformed space description: {e}") from e
    raise PolicyLoadError(f"unsupported space type {kind!r}")


# -- building the policy networks -------------------------------------------------------------
def _policy_class(algo: str):
    """The SB3 policy class of ``algo`` for ``Dict`` observations (a fixed table)."""
    if algo == "MaskablePPO":
        from sb3_contrib.common.maskable.policies import MaskableMultiInputActorCriticPolicy

        return MaskableMultiInputActorCriticPolicy
    if algo == "PPO":
        from stable_baselines3.common.policies import MultiInputActorCriticPolicy

        return MultiInputActorCriticPolicy
    if algo == "DQN":
        from stable_baselines3.dqn.policies import MultiInputPolicy

        return MultiInputPolicy
    raise PolicyLoadError(f"unknown algorithm {algo!r}; valid: {', '.join(ALGOS)}")


def _net_kwargs(data: dict) -> dict:
    kw = dict(data or {})
    unknown = set(kw) - {"net_arch", "activation_fn"}
    if unknown:
        raise PolicyLoadError(f"unsupported policy_kwargs {sorted(unknown)}")
    out: dict[str, Any] = {}
    if "net_arch" in kw:
        arch = kw["net_arch"]
        ok_list = isinstance(arch, list) and all(isinstance(n, int) for n in arch)
        ok_dict = isinstance(arch, dict) and all(
            k in ("pi", "vf", "qf") and isinstance(v, list) and all(isinstance(n, int) for n in v)
            for k, v in arch.items()
        )
        if not (ok_list or ok_dict):
            raise PolicyLoadError(f"net_arch must be a list of ints or a pi/vf dict: {arch!r}")
        out["net_arch"] = arch
    if "activation_fn" in kw:
        name = kw["activation_fn"]
        if name not in _ACTIVATIONS:
            raise PolicyLoadError(f"activation_fn {name!r} not in {sorted(_ACTIVATIONS)}")
        out["activation_fn"] = _ACTIVATIONS[name]
    return out


def activation_name(fn) -> str:
    """The JSON name of an activation class (``torch.nn.Tanh`` -> ``"tanh"``)."""
    for name, cls in _ACTIVATIONS.items():
        if fn is cls:
            return name
    raise ValueError(f"activation {fn!r} has no JSON name; use one of {sorted(_ACTIVATIONS)}")


def build_policy(algo: str, observation_space, action_space, policy_kwargs: dict | None = None):
    """An untrained SB3 policy network of ``algo`` (inference only; its optimizer is unused)."""
    cls = _policy_class(algo)
    policy = cls(observation_space, action_space, lambda _: 0.0, **_net_kwargs(policy_kwargs))
    policy.set_training_mode(False)
    return policy


# -- reading weights ---------------------------------------------------------------------------
def load_weights(path: str | Path) -> dict[str, torch.Tensor]:
    """A ``state_dict`` read with ``torch.load(weights_only=True)``: tensors only, no code.

    Raises:
        PolicyLoadError: the file is missing, is not a torch file, or contains any pickled
            object other than tensors and plain containers (it is not executed).
    """
    path = Path(path)
    if not path.is_file():
        raise PolicyLoadError(f"{path}: no such weights file")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise PolicyLoadError(
            f"{path}: refused: the file contains pickled objects other than tensors "
            f"(loading it could run code), so it was not loaded ({first})"
        ) from None
    except (RuntimeError, EOFError, OSError, ValueError) as e:
        raise PolicyLoadError(f"{path}: not a readable torch weights file: {e}") from None
    if not isinstance(state, dict) or not all(
        isinstance(k, str) and isinstance(v, torch.Tensor) for k, v in state.items()
    ):
        raise PolicyLoadError(f"{path}: expected a state_dict (names -> tensors)")
    return state


# -- the loaded policy ---------------------------------------------------------------------------
class LoadedPolicy:
    """A trained policy rebuilt from a policy directory; scores the env's candidate slots.

    Attributes:
        algo: ``"MaskablePPO"``, ``"PPO"`` or ``"DQN"``.
        policy: the SB3 policy network (eval mode, CPU).
        metadata: the parsed ``policy.json``.
        n_slots: K, the number of candidate slots (the action space size).
    """

    def __init__(self, algo: str, policy, metadata: dict):
        self.algo, self.policy, self.metadata = algo, policy, metadata
        self.n_slots = int(policy.action_space.n)
        self.observation_space = policy.observation_space

    def __repr__(self) -> str:
        env = self.metadata.get("env_id", "?")
        return f"LoadedPolicy({self.algo}, K={self.n_slots}, env={env!r})"

    @torch.no_grad()
    def scores(self, obs: dict, mask: np.ndarray | None = None) -> np.ndarray:
        """Preference of every slot (higher first), shape (K,); masked slots ``-inf``.

        PPO variants: action probabilities (under the mask for MaskablePPO); DQN: Q-values.
        """
        mask = np.ones(self.n_slots, bool) if mask is None else np.asarray(mask, bool)
        obs_t, _ = self.policy.obs_to_tensor(obs)
        if self.algo == "DQN":
            s = self.policy.q_net(obs_t)[0].cpu().numpy().astype(float)
        elif self.algo == "MaskablePPO":
            dist = self.policy.get_distribution(obs_t, action_masks=mask[None])
            s = dist.distribution.probs[0].cpu().numpy().astype(float)
        else:
            s = self.policy.get_distribution(obs_t).distribution.probs[0].cpu().numpy()
            s = s.astype(float)
        return np.where(mask, s, -np.inf)

    def predict(
        self, obs, state=None, episode_start=None, deterministic=True, action_masks=None
    ) -> tuple[np.ndarray, None]:
        """SB3-style ``predict`` for one observation: the best valid slot (or a sample)."""
        s = self.scores(obs, action_masks)
        if deterministic or self.algo == "DQN":
            return np.asarray(int(np.argmax(s))), None
        p = np.where(np.isfinite(s), np.maximum(s, 0.0), 0.0)
        p = p / p.sum() if p.sum() > 0 else np.isfinite(s) / np.isfinite(s).sum()
        return np.asarray(int(np.random.default_rng().choice(len(p), p=p))), None


def save_policy(model, directory: str | Path, metadata: dict | None = None) -> Path:
    """Write ``model``'s policy (an SB3 algorithm or policy) as a policy directory, atomically.

    Args:
        model: a trained ``MaskablePPO`` / ``PPO`` / ``DQN`` (its ``policy`` is saved).
        directory: output directory (created).
        metadata: extra JSON-able fields (``env_id``, ``env_kwargs``, ``training``, ...).

    Returns:
        the directory.
    """
    directory = Path(directory)
    algo = type(model).__name__
    if algo not in ALGOS:
        raise ValueError(f"cannot save a {algo}; supported: {', '.join(ALGOS)}")
    policy = model.policy
    kw = {}
    arch = getattr(policy, "net_arch", None)
    if arch is not None:
        kw["net_arch"] = arch if isinstance(arch, list) else dict(arch)
    act = getattr(policy, "activation_fn", None)
    if act is not None:
        kw["activation_fn"] = activation_name(act)
    meta = {
        "format": FORMAT,
        "algo": algo,
        "observation_space": space_to_data(policy.observation_space),
        "action_space": space_to_data(policy.action_space),
        "policy_kwargs": kw,
        **(metadata or {}),
    }
    state = {k: v.detach().cpu() for k, v in policy.state_dict().items()}
    atomic_write(directory / "policy.pth", lambda tmp: torch.save(state, tmp))
    text = json.dumps(meta, indent=1) + "\n"
    atomic_write(directory / "policy.json", lambda tmp: Path(tmp).write_text(text))
    return directory


def load_policy(directory: str | Path) -> LoadedPolicy:
    """Rebuild a policy from ``policy.json`` + ``policy.pth`` (weights only; module doc).

    Raises:
        PolicyLoadError: missing or malformed files, an unknown algorithm, weights that do not
            fit the network, or a weights file carrying pickled objects (refused unexecuted).
    """
    directory = Path(directory)
    meta_path = directory / "policy.json"
    if not meta_path.is_file():
        raise PolicyLoadError(f"{directory}: no policy.json (not a policy directory)")
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise PolicyLoadError(f"{meta_path}: not valid JSON: {e}") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise PolicyLoadError(f"{meta_path}: format must be {FORMAT!r}")
    algo = meta.get("algo")
    obs_space = space_from_data(meta.get("observation_space") or {})
    act_space = space_from_data(meta.get("action_space") or {})
    if not isinstance(act_space, spaces.Discrete):
        raise PolicyLoadError(f"{meta_path}: action_space must be Discrete")
    policy = build_policy(algo, obs_space, act_space, meta.get("policy_kwargs"))
    state = load_weights(directory / "policy.pth")
    try:
        policy.load_state_dict(state, strict=True)
    except RuntimeError as e:
        raise PolicyLoadError(f"{directory}: weights do not fit the network: {e}") from None
    return LoadedPolicy(algo, policy, meta)


__all__ = [
    "ALGOS",
    "FORMAT",
    "LoadedPolicy",
    "PolicyLoadError",
    "build_policy",
    "load_policy",
    "load_weights",
    "save_policy",
    "space_from_data",
    "space_to_data",
]
