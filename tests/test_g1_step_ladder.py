"""G1 on a G1-sized step ladder: the plan, and its execution in PyBullet to the end.

The scene is the paper's step ladder (70 deg, 0.2 m rises, the scene's TFM constants and
torque scale, the paper's 0.4) with the horizontal dimensions a 1.3 m robot reaches: from the
start stance G1's shoulders (1.06 m up, arm 0.47 m) reach no rail grasp of the Talos-sized
ladder (the nearest 0.81 m away), so its right foot's remove from the floor was tried first, on
one foot alone, where ``f_z`` is 1.14 ``F_max`` (the scene's F_cst, scaled by mass, is 0.88 m g).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from conftest import assert_whole_plan_executed

from planner.executor import Executor
from planner.playback import execute_segment
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from planner.verify import check_state
from scenes import make_scene

G1_STEP_LADDER = dict(
    base_distance=0.10,
    tread_width=0.40,
    rail_y=0.24,
    hand_y=0.15,
    foot_setback=0.05,
    rises=(0.2,) * 4,
    rail_extension=0.7,
)
"""Generator keywords of the G1-sized step ladder: the ladder's foot at 0.10 m instead of 0.42 m
(the perpendicular distance of the shoulders to the rails' line is then 0.50 m, G1's arm 0.47
m), treads 0.40 m wide instead of 0.60 m and rails at y = +-0.24 m instead of +-0.33 m (G1's
shoulders are at y = +-0.10 m, Talos's at +-0.16 m), tread hand holds at y = +-0.15 m (inside
the narrower tread), footholds 5 cm behind the tread's front edge instead of 3.5 cm (G1's
0.18 m sole then ends at the tread's back edge; its heel overhangs 4 cm), 4 treads instead of 6
and the rails ending 0.7 m above the top one instead of 1.0 m (grasps up to 1.45 m: with the
rails up to 2.2 m the plan took a right-hand grasp at 1.56 m, 40 cm above the last one, with
the shoulder roll at -2.0 rad where its pitch and yaw nearly align, and the swing missed it by
80-136 mm at every duration tried)."""


@pytest.fixture(scope="module")
def g1_plan():
    scene = make_scene("step_ladder", **G1_STEP_LADDER)
    robot = load_robot("g1", torque_scale=scene.planner["torque_scale"])
    result = plan(scene, robot, config=SequencerConfig(max_time=120.0))
    return scene, robot, result


def test_g1_climbs_the_g1_sized_step_ladder_plan(g1_plan):
    """The plan reaches the goal; every key pose passes the independent RNEA check."""
    scene, robot, result = g1_plan
    assert result.success, result.reason
    states = result.plan.states
    rise = states[-1].com[2] - states[0].com[2]
    assert rise >= scene.goal["height"]
    for s in states:
        assert check_state(robot, s.q, s.contacts, s.wrenches, s.tau).ok(), (s.phase, s.target_limb)


def _segment(states, phases, limb, occurrence=0):
    """The ``occurrence``-th pair of consecutive states with these phases moving ``limb``."""
    pairs = [
        (a, b)
        for a, b in itertools.pairwise(states)
        if (a.phase, b.phase) == phases and b.target_limb == limb
    ]
    assert len(pairs) > occurrence, f"no {phases} segment {occurrence} of {limb}"
    return pairs[occurrence]


def _execute(scene, robot, a, b, **options):
    """The segment ``a -> b`` executed alone with ``ExecutorConfig(**options)``."""
    from planner.executor import ExecutorConfig

    with Executor(robot, scene.bodies, ExecutorConfig(**options)) as ex:
        return execute_segment(ex, robot, a, b, scene.bodies)


def _recorded_average_ratio(robot, tau_start, rep) -> float:
    """Largest trailing 3 s mean of the recorded applied torques over ``tau_max`` [-]
    (:func:`planner.connector.moving_average`), the signal being the start key pose's torques
    held for 3 s before the motion, then the samples recorded from its start (every 10 ms):
    the executor's definition (``ExecutionReport.peak_average_ratio``, 1 kHz), recomputed;
    ``tau_start``: the start key pose's torques [N m]."""
    from planner.connector import AVERAGE_WINDOW, moving_average

    t = np.asarray(rep.times)
    keep = t >= 0.0
    dt = float(t[1] - t[0])
    n = round(AVERAGE_WINDOW / dt)
    tau = np.concatenate([np.tile(tau_start, (n, 1)), np.asarray(rep.tau)[keep]])
    _, avg = moving_average(dt * np.arange(len(tau)), tau)
    return float(np.max(np.abs(avg) / robot.tau_max))


def test_g1_executes_the_whole_step_ladder_climb_in_pybullet(g1_plan):
    """Issue 5's property on the whole 2-step plan: every segment (connected, timed at the
    middle of its window, each from its planned start) executes in PyBullet with no fall, no
    grasp lost, every contact slipping less than 2 cm, the swing limb at its target, the
    applied torques within the motors' caps (the instantaneous limit ``tau_max / 0.7``) and
    the trailing 3 s mean of the applied torques within ``tau_max`` (the sustained limit,
    which the executor's motors keep, ``ExecutorConfig.average_limit``): by the executor's
    own measure at 1 kHz, and recomputed from the recorded 100 Hz samples (within 1%)."""
    from planner.playback import execute_states

    scene, robot, result = g1_plan
    with Executor(robot, scene.bodies) as ex:
        segs = execute_states(ex, robot, result.plan.states, scene.bodies)
    assert_whole_plan_executed(segs, len(result.plan.states))
    starts = result.plan.states[:-1]
    ratios = [
        round(_recorded_average_ratio(robot, a.tau, s.report), 3)
        for a, s in zip(starts, segs, strict=True)
    ]
    assert max(ratios) <= 1.01, ratios


def test_the_motors_keep_the_sustained_limit_the_feedback_breaks(g1_plan):
    """The left foot's remove from step 1 (suspend -> remove, timed at 3.66 s, its planned 3 s
    average 0.99 ``tau_max`` on the waist pitch): without ``ExecutorConfig.average_limit`` the
    executor's feedback takes the waist pitch's trailing 3 s mean to 1.08 ``tau_max``; with it
    the mean stays within ``tau_max`` and the segment still succeeds (slip 5.5 mm instead of
    3.5 mm)."""
    scene, robot, result = g1_plan
    a, b = _segment(result.plan.states, ("suspend", "remove"), "left_foot", occurrence=1)
    peak = {}
    for limit in (False, True):
        # measured with Bullet's margin: with exact hulls the feedback keeps 0.99 tau_max
        seg = _execute(scene, robot, a, b, average_limit=limit, exact_hulls=False)
        assert seg.success, (limit, seg.reason)
        peak[limit] = seg.report.peak_average_ratio
    assert peak[False] > 1.03 and peak[True] <= 1.0 + 1e-9, peak


def test_foot_servo_lands_the_swing_the_base_drift_would_miss(g1_plan):
    """The right foot's swing onto step 2 (timed at 6.1 s) lands 21 mm from its foothold with
    the leg tracking its joint angles only (the limit is 20 mm) and ~11 mm with
    ``ExecutorConfig.foot_servo`` (the leg corrected toward the foot's planned world pose)."""
    scene, robot, result = g1_plan
    # the second right-foot swing: step 1 -> step 2
    a, b = _segment(result.plan.states, ("remove", "reach"), "right_foot", occurrence=1)
    landing = {}
    for servo in (False, True):
        # measured with Bullet's margin: with exact hulls 6.3 mm without the servo, 4.1 with
        seg = _execute(scene, robot, a, b, foot_servo=servo, exact_hulls=False)
        assert seg.window is not None
        landing[servo] = seg.report.landing_error
    assert landing[True] < 0.015 and landing[True] < landing[False] - 0.005, landing
