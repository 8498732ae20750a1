"""The sequencer's connect check (``SequencerConfig.connect_check``): a transition is accepted
only if the key-pose connector finds it a duration window (:func:`segment_timing`)."""

from __future__ import annotations

import itertools

import numpy as np
from test_connector import step_ladder_06_plan

from planner.connector import connect, segment_timing
from planner.sequencer import SequencerConfig, _Sequencer, default_selector


def _sequencer(scene, robot, check: bool) -> _Sequencer:
    cfg = SequencerConfig(connect_check=check)
    return _Sequencer(scene, robot, default_selector(scene, cfg), cfg)


def test_transitions_without_a_duration_window_are_refused():
    """On the 0.6 step-ladder plan (made without the check) some foot removes have no
    duration window within the torque and contact limits (the connector's own timing,
    computed here independently of the sequencer) and others have one. With the check the
    sequencer's remove of the first kind fails, naming the missing window, and the second
    kind is accepted unchanged; without it both are returned as planned."""
    scene, robot, states = step_ladder_06_plan()
    removes = [
        (a, b)
        for a, b in itertools.pairwise(states)
        if b.phase == "remove" and b.target_limb.endswith("foot") and a.contact(b.target_limb)
    ]
    timed = [segment_timing(robot, connect(robot, a, b, scene.bodies))[0] for a, b in removes]
    windows = [t.feasible for t in timed]
    assert any(windows) and not all(windows), windows
    off, on = _sequencer(scene, robot, False), _sequencer(scene, robot, True)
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
