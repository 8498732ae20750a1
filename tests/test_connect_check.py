"""The sequencer's connect check (``SequencerConfig.connect_check``): a transition is accepted
only if the key-pose connector finds it a duration window (:func:`segment_timing`)."""

from __future__ import annotations

import numpy as np
import pytest
from test_connector import step_ladder_06_plan
from test_lift_off_check import _foot_removes

from planner.connector import connect, segment_timing, transition_key
from planner.playback import execute_states
from planner.sequencer import SequencerConfig, _Sequencer, default_selector


def _sequencer(scene, robot, **config) -> _Sequencer:
    cfg = SequencerConfig(**config)
    return _Sequencer(scene, robot, default_selector(scene, cfg), cfg)


def test_transitions_without_a_duration_window_are_refused():
    """On the 0.6 step-ladder plan (made without the check) some foot removes have no
    duration window within the torque and contact limits (the connector's own timing,
    computed here independently of the sequencer) and others have one. With the check the
    sequencer's remove of the first kind fails, naming the missing window, and the second
    kind is accepted unchanged; without it both are returned as planned. (The joint-step
    test is set out of the way: it runs first, and some of these paths also jump.)"""
    scene, robot, states = step_ladder_06_plan()
    removes = _foot_removes(states)
    timed = [segment_timing(robot, connect(robot, a, b, scene.bodies))[0] for a, b in removes]
    windows = [t.feasible for t in timed]
    assert any(windows) and not all(windows), windows
    off = _sequencer(scene, robot)
    on = _sequencer(scene, robot, connect_check=True, connect_max_joint_step=10.0)
    for (a, b), ok in zip(removes, windows, strict=True):
        free, _ = off.remove(a, b.target_limb)
        np.testing.assert_allclose(free.q, b.q, atol=1e-9)  # the plan's remove, recomputed
        checked, removed = on.remove(a, b.target_limb)
        assert removed
        if ok:
            np.testing.assert_allclose(checked.q, b.q, atol=1e-9)
        else:
            assert checked is None
            assert "no duration window for the remove" in on.last_reason, on.last_reason
    assert off.connect_checks == 0
    assert on.connect_checks == len(removes)
    assert on.connect_rejections == windows.count(False)


def test_transitions_whose_path_jumps_are_refused():
    """A remove with a duration window is refused when its path's largest joint step between
    IK samples (:meth:`MotionPath.largest_joint_step`, recomputed here) exceeds
    ``connect_max_joint_step``, and accepted under a limit above that step."""
    scene, robot, states = step_ladder_06_plan()
    for a, b in _foot_removes(states):  # the first with a window
        path = connect(robot, a, b, scene.bodies)
        if segment_timing(robot, path)[0].feasible:
            break
    else:
        raise AssertionError("no foot remove with a duration window")
    step, joint = path.largest_joint_step()
    qs = path.q_samples
    dq = np.abs(np.diff(qs[:, 7:], axis=0))  # revolute joints: plain differences
    assert step == np.max(dq) > 0 and joint in robot.joint_names
    for limit, accepted in ((0.5 * step, False), (2.0 * step, True)):
        seq = _sequencer(scene, robot, connect_check=True, connect_max_joint_step=limit)
        got, _ = seq.remove(a, b.target_limb)
        assert (got is not None) == accepted, seq.last_reason
        if not accepted:
            assert f"jumps {step:.2f} rad ({joint})" in seq.last_reason


class _Recorder:
    """Stands in for :class:`planner.executor.Executor`: keeps the trajectory it is given."""

    def __init__(self):
        self.trajectories = []

    def execute(self, traj, *, slip_limit):
        self.trajectories.append(traj)
        raise _Stop


class _Stop(Exception):
    pass


def test_accepted_transitions_are_executed_on_their_checked_path(monkeypatch):
    """The check keeps each accepted transition's path and window (``connections``, keyed by
    :func:`transition_key`), and :func:`execute_states` executes such a transition on that
    path, inside that window, without connecting it again; a transition not in
    ``connections`` is connected as before."""
    import planner.playback as playback

    scene, robot, states = step_ladder_06_plan()
    on = _sequencer(scene, robot, connect_check=True)
    for a, b in _foot_removes(states):
        checked, _ = on.remove(a, b.target_limb)
        if checked is not None:
            break
    else:
        raise AssertionError("no foot remove accepted")
    assert list(on.connections) == [transition_key(a, checked)]
    timed = on.connections[transition_key(a, checked)]
    assert timed.timing.feasible
    np.testing.assert_array_equal(timed.path.q_samples[0], a.q)
    np.testing.assert_array_equal(timed.path.q_samples[-1], checked.q)

    def no_connect(*args, **kwargs):
        raise AssertionError("connected again")

    monkeypatch.setattr(playback, "connect", no_connect)
    rec = _Recorder()
    with pytest.raises(_Stop):
        execute_states(rec, robot, (a, checked), scene.bodies, connections=on.connections)
    (traj,) = rec.trajectories
    assert timed.timing.t_min <= traj.duration <= timed.timing.t_max
    np.testing.assert_allclose(traj.q[0], a.q, atol=1e-9)
    np.testing.assert_allclose(traj.q[-1], checked.q, atol=1e-9)
    with pytest.raises(AssertionError, match="connected again"):  # not among the connections
        execute_states(rec, robot, (a, checked), scene.bodies, connections={})
