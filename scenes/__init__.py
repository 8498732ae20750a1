"""Scenes: environment bodies and contact-state candidates for the planner.

Data and generators only, no planning logic. ``make_scene(name, **params)`` builds a named
scene (:data:`SCENES`), ``load_named(name)`` reads its packaged YAML file, ``load_scene`` /
``save_scene`` read and write any scene file.
"""

from scenes.generators import (
    SCENES,
    car_entry,
    flat_floor,
    make_scene,
    rock_wall,
    step_ladder,
    vertical_ladder,
)
from scenes.io import load_named, load_scene, save_scene
from scenes.scene import Candidate, Scene, contact_rotation

__all__ = [
    "SCENES",
    "Candidate",
    "Scene",
    "car_entry",
    "contact_rotation",
    "flat_floor",
    "load_named",
    "load_scene",
    "make_scene",
    "rock_wall",
    "save_scene",
    "step_ladder",
    "vertical_ladder",
]
