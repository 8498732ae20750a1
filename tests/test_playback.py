"""Playback of the step ladder plan (0.15 m base distance, torque scale 1.0) in PyBullet.

The planner's start state stands on both feet with the hands free, the weak spot of the
executor before its CoM impedance (issue 5): the joint PD alone let the robot tip over.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from planner.connector import hold_trajectory
from planner.executor import Executor, ExecutorConfig, execute
from planner.playback import execute_states
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig
from scenes.generators import make_scene


@cache
def ladder_plan(n: int = 4):
    """The plan's first ``n`` key poses (as ``brlv-plan``: first alternative, 6 backtracks)."""
    scene = make_scene("step_ladder", base_distance=0.15)
    robot = load_robot("talos", 1.0)
    session = PlannerSession(scene, robot, config=SequencerConfig(max_backtracks=6))
    session.start()
    while not session.done and len(session.states) < n:
        session.attempt(0)
    return scene, robot, session.states[:n]


def ladder_states():
    """Initial state, then the right hand's remove, reach and suspend."""
    return ladder_plan(4)


@cache
def stand_report(balance_omega: float = ExecutorConfig.balance_omega):
    scene, robot, states = ladder_states()
    traj = hold_trajectory(robot, states[0], 3.0)
    return execute(robot, traj, scene.bodies, ExecutorConfig(balance_omega=balance_omega))


def test_start_state_has_both_feet_and_free_hands():
    """The start state stands on the two feet only."""
    _, _, states = ladder_states()
    assert [s.phase for s in states] == ["initial", "remove", "reach", "suspend"]
    assert sorted(c.limb for c in states[0].contacts) == ["left_foot", "right_foot"]


def test_start_state_stands_for_3_s():
    """Held 3 s on its feet: no fall, slips < 2 cm, torques within the instantaneous limit,
    base tilt below 0.01 rad and a measured BRLV that of the plan (no contact impulse)."""
    _, _, states = ladder_states()
    rep = stand_report()
    assert rep.success and not rep.fall, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    assert rep.peak_tau_ratio <= 1.0 + 1e-9 and rep.saturation == 0.0
    assert rep.base_tilt.max() < 0.01
    assert rep.peak_brlv < states[0].brlv_max + 0.05


def test_joint_pd_alone_lets_the_standing_robot_tip():
    """Without the CoM impedance the tilt grows exponentially (an inverted pendulum on ankle
    gains of a few N m/rad): ten times the balanced tilt after 3 s, and growing."""
    rep, ref = stand_report(0.0), stand_report()
    assert rep.base_tilt[-1] > 10 * ref.base_tilt[-1]
    half = len(rep.times) // 2
    assert rep.base_tilt[-1] > 4 * rep.base_tilt[half:].min()


def test_first_four_states_execute():
    """initial -> remove -> reach -> suspend of the right hand: every segment timed and executed
    without fall or lost grasp, slips < 2 cm, motors within their limit, the grasp made."""
    scene, robot, states = ladder_states()
    with Executor(robot, scene.bodies) as ex:
        segs = execute_states(ex, robot, states, scene.bodies)
    assert [(s.start_phase, s.end_phase) for s in segs] == [
        ("initial", "remove"),
        ("remove", "reach"),
        ("reach", "suspend"),
    ]
    for seg in segs:
        rep = seg.report
        assert seg.success, f"{seg.start_phase}->{seg.end_phase}: {seg.reason}"
        assert seg.window[0] <= seg.duration <= seg.window[1]
        assert max(rep.max_slip.values()) < 0.02
        assert rep.peak_tau_ratio <= 1.0 + 1e-9
    reach = segs[1].report
    assert reach.landing_error < ExecutorConfig.grasp_slip
    assert np.isnan(segs[0].report.landing_error)
    assert "right_hand" in segs[2].report.contact_limbs


def test_left_hand_reach_makes_its_grasp():
    """The left hand's reach onto step 4 ends with the grasp made."""
    scene, robot, states = ladder_plan(6)
    assert [s.phase for s in states[4:]] == ["remove", "reach"]
    with Executor(robot, scene.bodies) as ex:
        (seg,) = execute_states(ex, robot, states[4:], scene.bodies)
    assert seg.success, seg.reason


def test_no_window_reason_names_the_binding_limit_and_joint():
    """Without a duration window, the segment's reason says what binds at the longest
    duration tried (the most quasi-static motion), with the joint."""
    from planner.connector import TimingResult, TorquePeaks
    from planner.playback import _no_window

    def timing(*peaks):
        return TimingResult(np.nan, np.nan, peaks, 0.0, "contact", "", 0.0)

    short = TorquePeaks(1.0, np.inf, np.inf, False, "", "")
    inst = TorquePeaks(8.0, 1.59, 0.9, True, "leg_right_3_joint", "arm_left_4_joint")
    avg = TorquePeaks(8.0, 0.8, 1.05, True, "leg_right_3_joint", "arm_left_4_joint")
    assert _no_window(timing(short, inst)) == (
        "no feasible duration (8.00 s: instantaneous 1.59 leg_right_3_joint)"
    )
    assert _no_window(timing(short, avg)).endswith("3 s average 1.05 arm_left_4_joint)")
    assert "contact limits" in _no_window(timing(short))


def test_one_hand_swing_executes_with_the_sustained_timing():
    """The 0.6 step-ladder plan with a 3.5 cm CoP half size (the CoP region inside the
    tread): its second left-hand swing, on a one-hand stance whose key poses are both at load
    1.0, has no window with the instantaneous BRLV QP (3 s average 1.3-1.4 on ``arm_*_4`` at
    every duration), one with the ``sustained`` timing, and executes near its short end."""
    from planner.connector import connect, timing_window
    from planner.playback import execute_segment
    from planner.sequencer import plan

    scene = make_scene("step_ladder", contact_half_size=0.035)
    robot = load_robot("talos", 0.6)
    cfg = SequencerConfig(max_backtracks=50, lift_off_check=False)  # with it: no plan at 0.6
    res = plan(scene, robot, config=cfg)
    assert res.success, res.reason
    states = res.plan.states
    swings = [
        k
        for k in range(len(states) - 1)
        if states[k + 1].phase == "reach" and states[k + 1].target_limb == "left_hand"
    ]
    a, b = states[swings[-1]], states[swings[-1] + 1]
    path = connect(robot, a, b, scene.bodies)
    assert not timing_window(robot, path).feasible
    with Executor(robot, scene.bodies) as ex:
        seg = execute_segment(ex, robot, a, b, scene.bodies)
    assert seg.window is not None and seg.duration < 0.5 * sum(seg.window)
    assert seg.success, seg.reason
    assert max(seg.report.max_slip.values()) < 0.02
