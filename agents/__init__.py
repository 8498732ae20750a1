"""Contact-selection agents: greedy and random baselines, learned selectors, safe policy files.

* :class:`GreedyAgent`, :class:`RandomAgent`: env agents (SB3-style ``predict``) over the
  candidate slots of :class:`brlv_gym.ClimbEnv`; :class:`RandomSelector` is the random
  baseline as a planner selector.
* :class:`LearnedSelector`: a trained SB3 policy as a :class:`planner.selector.ContactSelector`
  for the plain planner, in ``replace`` or ``seed`` mode.
* :func:`load_policy` / :func:`save_policy`: policy directories (``policy.json`` +
  ``policy.pth``) loaded with ``torch.load(weights_only=True)``, never by unpickling code.
* :mod:`agents.envs`: env kwargs from JSON, training / validation / benchmark wall seeds.

Import :mod:`agents.learned` and :mod:`agents.policy_io` only where torch is wanted: this
package's ``__init__`` imports them lazily.
"""

from agents.baselines import GreedyAgent, RandomAgent, RandomSelector
from agents.envs import EVAL_SEED_START, TRAIN_SEEDS, VALIDATION_SEED_START, SceneSeeds, make_env

__version__ = "0.1.0"

_LAZY = {
    "LearnedSelector": "agents.learned",
    "LoadedPolicy": "agents.policy_io",
    "PolicyLoadError": "agents.policy_io",
    "load_policy": "agents.policy_io",
    "save_policy": "agents.policy_io",
}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'agents' has no attribute {name!r}")


__all__ = [
    "EVAL_SEED_START",
    "TRAIN_SEEDS",
    "VALIDATION_SEED_START",
    "GreedyAgent",
    "LearnedSelector",
    "LoadedPolicy",
    "PolicyLoadError",
    "RandomAgent",
    "RandomSelector",
    "SceneSeeds",
    "load_policy",
    "make_env",
    "save_policy",
]
