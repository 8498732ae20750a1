"""Talos climbs the 2-step step ladder in PyBullet: the lift-off-checked plan with the ladder
at 0.35 m (torque scale 1.0) executes to the end.

Slow (the plan ~100 s, its execution ~5 min on one core): run with ``BRLV_SLOW=1`` (``make
test-slow``). The plan is ``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param
base_distance=0.35 --lift-off-check --max-states 1000 --max-backtracks 400 --ik-stall 20``;
its segment 21 (the left foot leaving step 1) executes on the connector's third lift-off try
(:func:`planner.connector.lift_off_retry`, ``tests/test_lift_off_third_try.py``).
"""

from __future__ import annotations

import os

import pytest
from conftest import assert_whole_plan_executed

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
def ladder_plan():
    scene = make_scene("step_ladder", base_distance=0.35)
    robot = load_robot("talos", torque_scale=1.0)
    cfg = SequencerConfig(
        lift_off_check=True,
        max_states=1000,
        max_backtracks=400,
        ik_stall_iterations=20,
        max_time=1200.0,
    )
    result = plan(scene, robot, config=cfg)
    assert result.success, result.reason
    return scene, robot, result.plan.states


def test_the_plan_climbs_both_steps_with_every_key_pose_in_equilibrium(ladder_plan):
    """Every key pose passes the independent RNEA check (equilibrium, torques, Eq. 3,
    contact poses, |BRLV| <= 1), and the last one has the CoM risen by the goal height [m]."""
    scene, robot, states = ladder_plan
    for s in states:
        assert check_state(robot, s.q, s.contacts, s.wrenches, s.tau).ok(), (s.phase, s.target_limb)
    rise = float(states[-1].com[2] - states[0].com[2])
    assert rise >= scene.goal["height"] - 1e-6, rise


def test_talos_executes_the_whole_step_ladder_plan_in_pybullet(ladder_plan):
    """Issue 5's property for Talos on the step ladder: every segment executes with no fall,
    no grasp lost, every contact slipping less than 2 cm, the swing limb at its target, and
    the applied torques within the motors' instantaneous and 3 s average limits."""
    scene, robot, states = ladder_plan
    with Executor(robot, scene.bodies) as ex:
        segs = execute_states(ex, robot, states, scene.bodies)
    assert_whole_plan_executed(segs, len(states))
