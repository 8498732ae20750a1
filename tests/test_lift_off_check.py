"""The sequencer's lift-off check (``SequencerConfig.lift_off_check``): a lifted remove state
is accepted only if the limb can leave its contact statically on the way to it."""

from __future__ import annotations

import itertools

import numpy as np
import pinocchio as pin
from test_connector import step_ladder_06_plan

from planner.connector import lift_off
from planner.sequencer import SequencerConfig, _Sequencer, default_selector


def _foot_removes(states):
    return [
        (a, b)
        for a, b in itertools.pairwise(states)
        if b.phase == "remove" and b.target_limb.endswith("foot") and a.contact(b.target_limb)
    ]


def _sequencer(scene, robot, check: bool) -> _Sequencer:
    cfg = SequencerConfig(lift_off_check=check)
    return _Sequencer(scene, robot, default_selector(scene, cfg), cfg)


def test_removes_without_a_static_lift_off_are_refused():
    """On the 0.6 step-ladder plan made without the check, some lifted foot removes have no
    lift-off posture within the instantaneous limits anywhere on the line between their CoMs
    (:func:`lift_off` over ``LIFT_OFF_FRACTIONS``, the scan the connector releases the foot
    by); the sequencer recomputes them without the check, and with the check it refuses them
    or returns the touching remove (foot on its contact, zero wrench, feasible); the removes
    that lift off are accepted unchanged."""
    scene, robot, states = step_ladder_06_plan()
    removes = _foot_removes(states)
    peaks = [lift_off(robot, a, b, scene.bodies).peak for a, b in removes]
    assert max(peaks) > 1.0 and min(peaks) <= 1.0 + 1e-6, peaks
    off, on = _sequencer(scene, robot, False), _sequencer(scene, robot, True)
    data = robot.model.createData()
    for (a, b), peak in zip(removes, peaks, strict=True):
        free, _ = off.remove(a, b.target_limb)
        np.testing.assert_allclose(free.q, b.q, atol=1e-9)  # the plan's remove, recomputed
        checked, removed = on.remove(a, b.target_limb)
        assert removed
        if peak <= 1.0 + 1e-6:  # LiftOff.feasible
            np.testing.assert_allclose(checked.q, b.q, atol=1e-9)
            continue
        assert on.last_lift_off.peak == peak
        if checked is None:
            assert "lift-off" in on.last_reason
            continue
        old = a.contact(b.target_limb)  # the touching remove: the foot on its contact
        pin.framesForwardKinematics(robot.model, data, checked.q)
        frame = data.oMf[robot.limb(old.limb).frame_id].translation
        assert checked.feasible and np.linalg.norm(frame - old.position) < 1e-3
