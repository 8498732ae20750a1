"""Talos gets into the car in PyBullet: the connect-checked car-entry plan executes to the end.

Slow (the plan 40-80 s, its execution ~4 min on one core): run with ``BRLV_SLOW=1`` (``make
test-slow``). With ``SequencerConfig.connect_check`` every transition of the plan has a
duration window and a path without jumps between IK samples; without it, 3 of the 36 segments
of the car entry's plan at 1.0 x have no window and are not executed.
"""

from __future__ import annotations

import itertools
import os

import numpy as np
import pinocchio as pin
import pytest
from conftest import assert_whole_plan_executed

from planner.connector import connect, segment_timing, transition_key
from planner.executor import Executor
from planner.playback import execute_states
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from planner.verify import check_state
from scenes import make_scene

pytestmark = pytest.mark.skipif(
    os.environ.get("BRLV_SLOW") != "1", reason="slow: set BRLV_SLOW=1 (make test-slow)"
)


@pytest.fixture(scope="module")
def car_plan():
    scene = make_scene("car_entry")
    robot = load_robot("talos", torque_scale=1.0)
    cfg = SequencerConfig(connect_check=True, max_time=600.0)
    result = plan(scene, robot, config=cfg)
    assert result.success, result.reason
    return scene, robot, cfg, result.plan.states, result.connections


def test_every_transition_is_timed_and_does_not_jump(car_plan):
    """Both feet end on the car floor; every key pose passes the independent RNEA check;
    every transition, connected again here, has a duration window and no actuated joint
    changing by more than the check's limit between consecutive IK samples (recomputed from
    the samples)."""
    scene, robot, cfg, states, _ = car_plan
    for foot in robot.feet:  # the goal: both feet on the car floor
        assert scene.candidate(states[-1].contact(foot).label).kind == "car_floor", foot
    for s in states:
        assert check_state(robot, s.q, s.contacts, s.wrenches, s.tau).ok(), (s.phase, s.target_limb)
    for k, (a, b) in enumerate(itertools.pairwise(states)):
        path = connect(robot, a, b, scene.bodies)
        assert segment_timing(robot, path)[0].feasible, k
        pairs = itertools.pairwise(path.q_samples)
        steps = [np.abs(pin.difference(robot.model, x, y)[6:]).max() for x, y in pairs]
        assert max(steps) <= cfg.connect_max_joint_step + 1e-12, (k, max(steps))


def test_talos_executes_the_whole_car_entry_in_pybullet(car_plan):
    """Issue 5's property for the car entry: every segment executes with no fall, no grasp
    lost, every contact slipping less than 2 cm, the swing limb at its target, and the
    applied torques within the motors' instantaneous and 3 s average limits. Executed on the
    paths and windows the check accepted (every transition of the plan that moves has one;
    the test above connects them again independently)."""
    scene, robot, _, states, connections = car_plan
    pairs = list(itertools.pairwise(states))
    unchecked = [
        k
        for k, (a, b) in enumerate(pairs)
        if transition_key(a, b) not in connections and not np.array_equal(a.q, b.q)
    ]
    assert not unchecked, unchecked
    with Executor(robot, scene.bodies) as ex:
        segs = execute_states(ex, robot, states, scene.bodies, connections=connections)
    assert_whole_plan_executed(segs, len(states))
