"""G1 on a G1-sized step ladder: the plan, and the segments PyBullet's G1 model used to fail.

The scene is the paper's step ladder (70 deg, 0.2 m rises, the scene's TFM constants and
torque scale 0.6) with the horizontal dimensions a 1.3 m robot reaches: from the start stance
G1's shoulders (1.06 m up, arm 0.47 m) reach no rail grasp of the Talos-sized ladder (the
nearest 0.81 m away), so its right foot's remove from the floor was tried first, on one foot
alone, where ``f_z`` is 1.14 ``F_max`` (the scene's F_cst, scaled by mass, is 0.88 m g).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from planner.executor import Executor
from planner.playback import execute_segment
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from planner.verify import check_state
from scenes import make_scene

G1_STEP_LADDER = dict(
    base_distance=0.10, tread_width=0.40, rail_y=0.24, hand_y=0.15, foot_setback=0.05
)
"""Generator keywords of the G1-sized step ladder: the ladder's foot at 0.10 m instead of 0.42 m
(the perpendicular distance of the shoulders to the rails' line is then 0.50 m, G1's arm 0.47
m), treads 0.40 m wide instead of 0.60 m and rails at y = +-0.24 m instead of +-0.33 m (G1's
shoulders are at y = +-0.10 m, Talos's at +-0.16 m), tread hand holds at y = +-0.15 m (inside
the narrower tread), footholds 5 cm behind the tread's front edge instead of 3.5 cm (G1's
0.18 m sole then ends at the tread's back edge; its heel overhangs 4 cm)."""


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


def _segment(states, phases, limb):
    for a, b in itertools.pairwise(states):
        if (a.phase, b.phase) == phases and b.target_limb == limb:
            return a, b
    raise AssertionError(f"no {phases} segment of {limb}")


@pytest.mark.parametrize(
    ("phases", "limb"),
    [
        (("remove", "reach"), "left_hand"),  # missed its rail by 118 mm with 4 kg too much
        (("reach", "suspend"), "right_foot"),  # slipped 40 mm on its toe spheres
    ],
)
def test_g1_segment_executes_in_pybullet(g1_plan, phases, limb):
    """The first left-hand swing to the rails and the loading of the right foot on step 1
    execute: no fall, no grasp lost, every slip below 2 cm, torques within the executor's cap,
    the swing limb at its target (they failed before PyBullet's G1 had the planner's mass and
    flat soles)."""
    scene, robot, result = g1_plan
    a, b = _segment(result.plan.states, phases, limb)
    with Executor(robot, scene.bodies) as ex:
        seg = execute_segment(ex, robot, a, b, scene.bodies)
    rep = seg.report
    assert seg.success, seg.reason
    assert not rep.fall and not rep.lost_grasp
    assert max(np.nan_to_num(list(rep.max_slip.values()))) < 0.02
    assert rep.peak_tau_ratio <= 1.0 + 1e-9
