"""Gymnasium environments over the BRLV planner: contact selection as a benchmark.

Importing the package registers the environments with Gymnasium (Gymnasium 1.x has no
plugin entry point), so both ``gymnasium.make("brlv_gym/RockWall-v0")`` after
``import brlv_gym`` and ``gymnasium.make("brlv_gym:brlv_gym/RockWall-v0")`` work.

====================================  ===============  ===================
id                                    scene            max_episode_steps
====================================  ===============  ===================
``brlv_gym/RockWall-v0``              random 150-rock  300
                                      wall per reset
``brlv_gym/StepLadder-v0``            step ladder      150
``brlv_gym/VerticalLadder-v0``        vertical ladder  300
``brlv_gym/CarEntry-v0``              car entry        150
====================================  ===============  ===================
"""

from gymnasium.envs.registration import register, registry

from brlv_gym.env import ClimbEnv

__version__ = "0.1.0"

#: id -> (scene, max_episode_steps)
ENV_IDS = {
    "brlv_gym/RockWall-v0": ("rock_wall", 300),
    "brlv_gym/StepLadder-v0": ("step_ladder", 150),
    "brlv_gym/VerticalLadder-v0": ("vertical_ladder", 300),
    "brlv_gym/CarEntry-v0": ("car_entry", 150),
}

for _id, (_scene, _steps) in ENV_IDS.items():
    if _id not in registry:
        register(
            id=_id,
            entry_point="brlv_gym.env:ClimbEnv",
            kwargs={"scene": _scene},
            max_episode_steps=_steps,
        )

__all__ = ["ENV_IDS", "ClimbEnv"]
