"""A foot leaving a lower tread whose second try jumps between IK branches: the connector's
third try (:func:`planner.connector.lift_off_retry` with a joint-step limit and a limit on
the spline's penetration between IK samples, as :func:`planner.playback.execute_segment` and
the sequencer's ``connect_check`` call it) executes in PyBullet within the motors' limits."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from state_files import left_foot_off_step1

from planner.collision import CollisionChecker
from planner.connector import (
    LIFT_OFF_THIRD,
    RETRY_MAX_JOINT_STEP,
    SPLINE_PENETRATION,
    connect,
    lift_off_retry,
    path_defect,
    segment_timing,
)
from planner.exceptions import InvalidInput
from planner.executor import Executor
from planner.playback import execute_segment

problem = left_foot_off_step1


@cache
def default_path():
    robot, bodies, a, b = problem()
    return connect(robot, a, b, bodies)


@cache
def second_try():
    robot, bodies, a, b = problem()
    return lift_off_retry(robot, a, b, bodies, default_path())


def _deepest(path) -> float:
    """Smallest signed distance [m] of the path's spline (401 points, not only its IK
    samples) to the scene bodies, the contacting limbs' distal links left out."""
    robot, bodies, _, _ = problem()
    checker = CollisionChecker(robot, bodies)
    limbs = [c.limb for c in path.contacts]
    return min(
        checker.min_clearance(path.q(s), ignore_limbs=limbs, self_collision=False).value
        for s in np.linspace(0.0, 1.0, 401)
    )


def test_the_second_try_passes_the_head_through_the_rail():
    """The connector's paths: its default has no window; its second try has one, but its IK
    samples jump 1.34 rad (``arm_left_2_joint``) between two samples and the spline between
    them puts the head 4.9 cm into the right rail (the IK samples are clear). With the joint
    step limit the retry refuses it and returns the third try, which moves no joint more than
    0.5 rad between samples (0.29), has a window and whose spline stays clear of the bodies
    (4.8 mm)."""
    robot, bodies, a, b = problem()
    path = default_path()
    assert path.lifted == ("left_foot",)
    assert not segment_timing(robot, path)[0].feasible
    second = second_try()
    assert second is not None and second[1].feasible
    assert second[0].largest_joint_step()[0] > 1.0
    assert _deepest(second[0]) < -0.03
    third = lift_off_retry(robot, a, b, bodies, path, RETRY_MAX_JOINT_STEP)
    assert third is not None and third[1].feasible
    assert third[0].largest_joint_step()[0] <= RETRY_MAX_JOINT_STEP
    assert third[0].lift_off_fraction == 1.0
    assert _deepest(third[0]) > 0.0
    # the same path as connecting with the third try's options directly
    direct = connect(robot, a, b, bodies, **LIFT_OFF_THIRD)
    assert np.array_equal(np.asarray(direct.q_samples), np.asarray(third[0].q_samples))


def test_the_foot_leaves_step_1_with_the_third_try():
    """Executed at its window's short end plus 5 % (sustained wrenches): no fall, no grasp
    lost, every contact's slip below 2 cm, and the applied torques within the instantaneous
    limit tau_max / 0.7 and their trailing 3 s mean within tau_max; the path's spline keeps
    within 1 mm of the bodies between its IK samples. (With the second try the head hits the
    rail at 4.5 s, the left grasp is lost and the robot falls at 5.2 s.)"""
    robot, bodies, a, b = problem()
    with Executor(robot, bodies) as ex:
        seg = execute_segment(ex, robot, a, b, bodies)
    rep = seg.report
    assert seg.window is not None and seg.window[0] > 4.0
    assert seg.success and not rep.fall and not rep.lost_grasp, seg.reason
    assert max(rep.max_slip.values()) < 0.02
    assert rep.peak_tau_ratio <= 1.0 + 1e-9
    assert rep.peak_average_ratio <= 1.0 + 1e-6
    # the executed path's spline between IK samples, reported with the segment
    assert seg.spline_clearance == seg.path.spline_clearance(bodies).value > -1e-3
    assert seg.to_dict()["spline_clearance"] == seg.spline_clearance


def test_the_spline_check_alone_refuses_the_second_try():
    """MotionPath.spline_clearance finds the second try's head in the right rail between two
    IK samples (4 configurations per interval; the IK samples are at most 3.4 mm in), and
    lift_off_retry refuses that try on the spline's penetration alone, with no joint-step
    limit, returning the third try, whose spline keeps clear of the bodies and of the robot
    itself within the IK's 1 mm tolerance."""
    robot, bodies, a, b = problem()
    second = second_try()[0]
    gap = second.spline_clearance(bodies)
    assert gap.value < -0.03, gap
    assert gap.link.startswith("head") and gap.other == "rail_right", gap
    assert 0.5 < gap.sigma < 0.8, gap  # between the samples at 0.65 and 0.70
    assert second.min_clearance > -0.005  # the IK samples: at most 3.4 mm in
    assert "into rail_right" in path_defect(second, bodies, max_penetration=SPLINE_PENETRATION)
    assert path_defect(second, bodies) == ""  # no limits, no defect
    third = lift_off_retry(robot, a, b, bodies, default_path(), max_penetration=SPLINE_PENETRATION)
    assert third is not None and third[1].feasible
    direct = connect(robot, a, b, bodies, **LIFT_OFF_THIRD)
    assert np.array_equal(np.asarray(direct.q_samples), np.asarray(third[0].q_samples))
    assert third[0].spline_clearance(bodies).value > -1e-3
    with pytest.raises(InvalidInput, match="points"):
        second.spline_clearance(bodies, points=0)


def test_the_connect_check_retries_a_lifted_remove_refused_for_a_jump():
    """The sequencer's connect check on this transition: the default path jumps 0.71 rad
    (``leg_left_4_joint``) between IK samples, more than ``connect_max_joint_step`` (0.5);
    the lifted remove then gets lift_off_retry's tries as one without a window does, and the
    transition is accepted on the third try's path (stored for execution). Under a limit
    below the third try's step (0.29 rad) it is refused, naming the default path's jump."""
    from planner.connector import transition_key
    from planner.sequencer import SequencerConfig, _Sequencer, default_selector
    from scenes import make_scene

    robot, _, a, b = problem()
    scene = make_scene("step_ladder", base_distance=0.35)
    assert default_path().largest_joint_step()[0] > RETRY_MAX_JOINT_STEP
    cfg = SequencerConfig(connect_check=True)
    seq = _Sequencer(scene, robot, default_selector(scene, cfg), cfg)
    assert seq._timed(a, b) is b, seq.last_reason
    stored = seq.connections[transition_key(a, b)]
    direct = connect(robot, a, b, scene.bodies, **LIFT_OFF_THIRD)
    assert np.array_equal(np.asarray(stored.path.q_samples), np.asarray(direct.q_samples))
    assert stored.timing.feasible
    strict = SequencerConfig(connect_check=True, connect_max_joint_step=0.2)
    seq = _Sequencer(scene, robot, default_selector(scene, strict), strict)
    assert seq._timed(a, b) is None
    assert "jumps 0.71 rad (leg_left_4_joint)" in seq.last_reason, seq.last_reason
