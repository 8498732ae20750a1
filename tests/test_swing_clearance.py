"""Swing motions of planned climbs do not penetrate the scene (PyBullet's own mesh distances).

Issue 5: the swing trajectories of the vertical-ladder and rock-wall plans are checked with
PyBullet's closest points along the whole motion, independently of the connector's convex
hulls. The plans are the sequencer's (partial) plans with small budgets: every committed
reach of a limb is connected from its remove state and sampled from the start to the
approach point (5 cm off the target surface, where the hand or foot starts closing on it).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from planner.connector import APPROACH_KNOT, connect
from planner.pybullet_world import PyBulletWorld
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene

#: PyBullet's meshes and the planner's convex hulls differ by a few mm
TOL = 3e-3

CASES = {
    # scene, generator params, torque scale (where the planner commits reaches today)
    "vertical_ladder": ("vertical_ladder", {}, 1.0),
    "rock_wall": ("rock_wall", {"seed": 10000}, 0.7),
}


@pytest.mark.parametrize("case", list(CASES))
def test_swing_trajectories_do_not_penetrate_the_scene(case):
    name, params, ts = CASES[case]
    scene = make_scene(name, **params)
    robot = load_robot("talos", ts)
    res = plan(scene, robot, config=SequencerConfig(max_backtracks=3, max_time=math.inf))
    states = res.partial.states
    swings = [(a, b) for a, b in itertools.pairwise(states) if b.phase == "reach"]
    assert swings, f"{case}: the plan has no reach to check ({res.reason})"
    worst = math.inf
    with PyBulletWorld(robot, scene.bodies) as world:
        for a, b in swings:
            path = connect(robot, a, b, scene.bodies)
            supports = [robot.limb(c.limb).parent_link for c in a.contacts]
            for sigma in np.linspace(0.0, APPROACH_KNOT, 17):
                prox = world.closest_distance(path.q(sigma), exclude_links=supports)
                assert prox.distance > -TOL, (case, b.target_limb, sigma, prox)
                worst = min(worst, prox.distance)
    assert worst < 0.5  # the check saw the bodies at all (distances are reported within 0.5 m)
