"""The sequencer's connect check (``SequencerConfig.connect_check``): a transition is accepted
only if the key-pose connector finds it a duration window (:func:`segment_timing`)."""

from __future__ import annotations

import itertools
from functools import cache

import numpy as np
import pytest
from test_connector import step_ladder_06_plan
from test_lift_off_check import _foot_removes

from planner.connector import SplineClearance, connect, segment_timing, transition_key
from planner.playback import execute_states
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig, _Sequencer, default_selector
from scenes import make_scene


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


@cache
def _timed_foot_remove():
    """The 0.6 step-ladder plan's first foot remove with a duration window: scene, robot,
    the two key poses and the connector's path between them."""
    scene, robot, states = step_ladder_06_plan()
    for a, b in _foot_removes(states):
        path = connect(robot, a, b, scene.bodies)
        if segment_timing(robot, path)[0].feasible:
            return scene, robot, a, b, path
    raise AssertionError("no foot remove with a duration window")


def test_transitions_whose_path_jumps_are_refused():
    """A remove with a duration window is refused when its path's largest joint step between
    IK samples (:meth:`MotionPath.largest_joint_step`, recomputed here) exceeds
    ``connect_max_joint_step``, and accepted under a limit above that step."""
    scene, robot, a, b, path = _timed_foot_remove()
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


def test_transitions_whose_spline_penetrates_are_refused():
    """The spline test: ``MotionPath.spline_clearance`` equals the smallest distance that
    ``CollisionChecker.min_clearance`` computes at the same configurations (4 inside each
    interval between IK samples, the contacting limbs' distal links left out against the
    bodies they touch), and the sequencer refuses the remove when that distance is below
    ``-connect_max_penetration``, naming the pair, and accepts it otherwise."""
    from planner.ik import collision_checker, touched_bodies

    scene, robot, a, b, path = _timed_foot_remove()
    gap = path.spline_clearance(scene.bodies)
    checker = collision_checker(robot, scene.bodies)
    ignore = touched_bodies(checker, path.contacts, 0.01)
    sig = path.sigma
    u = np.arange(1, 5) / 5
    points = [s0 + x * (s1 - s0) for s0, s1 in itertools.pairwise(sig) for x in u]
    values = [checker.min_clearance(path.q(s), ignore).value for s in points]
    assert gap.value == pytest.approx(min(values), abs=1e-9)
    assert gap.sigma == pytest.approx(points[int(np.argmin(values))])
    assert np.isfinite(gap.value)
    for limit, accepted in ((-gap.value - 1e-3, False), (-gap.value + 1e-3, True)):
        seq = _sequencer(scene, robot, connect_check=True, connect_max_penetration=limit)
        got, _ = seq.remove(a, b.target_limb)
        assert (got is not None) == accepted, seq.last_reason
        if not accepted:
            assert f"{gap.other} ({gap.link}) between IK samples" in seq.last_reason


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


class _AnyPath:
    """Stands in for a connected path: no joint jumps, its spline clear."""

    def largest_joint_step(self):
        return 0.0, "none"

    def spline_clearance(self, bodies=()):
        return SplineClearance(np.inf, float("nan"), "", "")


class _AnyWindow:
    feasible = True
    limit_above = None


def test_backtracked_transitions_do_not_keep_their_paths(monkeypatch):
    """The stored paths (``_Sequencer.connections``) are pruned on backtrack: after a search
    with backtracks, every stored transition is one of the live frames' (committed, pending
    or deepest), fewer are stored than were accepted, and the plan's transitions are all
    there. (The connector is replaced by one accepting every transition, so the search is
    the unchecked one: 0.6 x step ladder, 4 backtracks.)"""
    import planner.sequencer as sequencer

    monkeypatch.setattr(sequencer, "connect", lambda *a, **k: _AnyPath())
    monkeypatch.setattr(sequencer, "segment_timing", lambda *a, **k: (_AnyWindow(), False))
    scene = make_scene("step_ladder")
    robot = load_robot("talos", 0.6)
    cfg = SequencerConfig(max_backtracks=50, lift_off_check=False, connect_check=True)
    session = PlannerSession(scene, robot, config=cfg)
    res = session.run()
    assert res.success, res.reason
    seq = session._seq
    assert res.stats.backtracks > 0
    accepted = seq.connect_checks - seq.connect_rejections
    assert seq.connect_rejections == 0
    live = set()
    for f in session._live_frames():
        chain = [s for s in (f.before, f.remove, f.reach, f.suspend) if s is not None]
        live |= {transition_key(a, b) for a, b in itertools.pairwise(chain)}
    assert set(seq.connections) <= live
    assert len(seq.connections) < accepted
    states = res.plan.states
    for a, b in itertools.pairwise(states):
        key = transition_key(a, b)
        unchecked = np.array_equal(a.q, b.q)  # a relabelled state: nothing to connect
        assert key in res.connections or unchecked, (a.phase, b.phase, b.target_limb)
        if key in res.connections:
            assert isinstance(res.connections[key].path, _AnyPath)


def test_stored_connections_and_connect_options_are_not_mixed():
    """A stored connection was made with the connector's defaults: asking to execute it
    with other ``connect_options`` is an error naming them, not a silent choice."""
    from planner.connector import TimedPath
    from planner.exceptions import InvalidInput
    from planner.playback import execute_segment

    scene = make_scene("step_ladder")
    robot = load_robot("talos", 0.6)
    timed = TimedPath(_AnyPath(), _AnyWindow(), False)
    opts = {"approach_distance": 0.1}
    with pytest.raises(InvalidInput, match="connect_options"):
        execute_segment(_Recorder(), robot, None, None, scene.bodies, timed=timed,
                        connect_options=opts)  # fmt: skip
    with pytest.raises(InvalidInput, match="approach_distance"):
        execute_states(_Recorder(), robot, (), scene.bodies, connections={"k": timed},
                       connect_options=opts)  # fmt: skip
