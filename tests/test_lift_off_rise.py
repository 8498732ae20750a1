"""A foot leaving a lower tread: lifted off within ``tau_max`` beyond the end key pose's CoM
(``connect(lift_off_overshoot=...)``), then the body rising smoothly on the standing leg
(``connect(lifted_com_height=True)``): the connector's second try for a lifted remove
without a duration window (:func:`planner.connector.lift_off_retry`)."""

from __future__ import annotations

from functools import cache

import numpy as np
import pinocchio as pin
from state_files import left_foot_off_step1

from planner.connector import (
    LIFT_OFF_FRACTIONS,
    LIFT_OFF_RETRY,
    _lift_off_peaks,
    _lift_off_postures,
    _smoothstep,
    connect,
    dynamic_wrenches,
    lift_off,
    lift_off_retry,
    segment_timing,
)

problem = left_foot_off_step1


@cache
def path(**options):
    robot, bodies, a, b = problem()
    return connect(robot, a, b, bodies, **options)


def _com_heights(p) -> np.ndarray:
    robot = problem()[0]
    data = robot.model.createData()
    return np.array([pin.centerOfMass(robot.model, data, q)[2] for q in p.q_samples])


def _after_release(p) -> slice:
    return slice(round(p.release * (len(p.sigma) - 1)), None)


def test_the_body_rises_along_the_smoothstep_after_the_release():
    """After the foot lifts off, the CoM height [m] of the IK samples follows the smoothstep
    from its height at the release to the end key pose's (within 5 mm), without a jump;
    left to the IK (the same lift-off), it rose 9 cm between two samples (0.4 s of 8 s)."""
    on, off = path(**LIFT_OFF_RETRY), path(lift_off_overshoot=1.0)
    for p in (on, off):
        assert p.lifted == ("left_foot",)
    z = _com_heights(on)[_after_release(on)]
    sig = on.sigma[_after_release(on)]
    law = z[0] + (z[-1] - z[0]) * _smoothstep((sig - sig[0]) / (1.0 - sig[0]))
    np.testing.assert_allclose(z, law, atol=5e-3)
    assert np.abs(np.diff(z)).max() < 0.035
    z_off = _com_heights(off)[_after_release(off)]
    assert np.abs(np.diff(z_off)).max() > 0.06


def test_the_foot_lifts_off_within_tau_max_beyond_the_end_com():
    """At the end key pose's CoM the lift-off needs the standing hip at ~1.4 tau_max (within
    the instantaneous limit 1/0.7 only); 1.3 of the way (2.5 cm further over the standing foot)
    the connector's release posture holds within tau_max (static BRLV QP, the foot's wrench
    bound 0, every |BRLV| element <= 1)."""
    robot, bodies, a, b = problem()
    at_end = lift_off(robot, a, b, bodies, fractions=(1.0,), sustained=True)
    assert at_end.peak > 1.3 and at_end.joint.startswith("leg_right")
    assert lift_off(robot, a, b, bodies, fractions=(1.0,)).feasible  # instantaneous limits
    p = path(**LIFT_OFF_RETRY)
    assert p.lift_off_fraction > 1.0
    k = _after_release(p).start
    zero = np.zeros(robot.model.nv)
    bounds = p.wrench_bounds(p.sigma[k])
    assert bounds[[c.limb for c in p.contacts].index("left_foot")] == 0.0
    sol = dynamic_wrenches(robot, p.q_samples[k], zero, zero, p.contacts, wrench_bounds=bounds)
    assert sol.feasible and np.abs(sol.brlv.elements).max() <= 1.0 + 1e-6
    flat = path(lifted_com_height=True)  # released at the end key pose's CoM
    k0 = _after_release(flat).start
    sol0 = dynamic_wrenches(
        robot, flat.q_samples[k0], zero, zero, flat.contacts, wrench_bounds=bounds
    )
    assert not sol0.feasible


def test_the_second_try_has_a_duration_window():
    """Connected with the defaults the transition has no duration within the instantaneous
    and 3 s average torque limits and the contact limits; the second try has a window, on
    its own path (both options on)."""
    robot, bodies, a, b = problem()
    plain, _ = segment_timing(robot, path())
    assert not plain.feasible
    again = lift_off_retry(robot, a, b, bodies, path())
    assert again is not None
    p, timing, _ = again
    assert timing.feasible and timing.t_max > timing.t_min > 0.0
    assert p.lift_off_fraction > 1.0


def test_a_longer_lift_off_scan_repeats_the_shorter_ones_postures():
    """The overshoot scan's first postures are the plain scan's, bit for bit (each IK is
    warm-started by the previous fraction's, and the collision checker's caches do not change
    an IK's result), so ``_lift_off_fraction`` evaluates the instantaneous limits on them
    instead of solving the IKs again; the peaks then equal :func:`lift_off`'s own."""
    robot, bodies, a, b = problem()
    short = LIFT_OFF_FRACTIONS[:3]
    longer = tuple(float(f) for f in np.linspace(0.0, 2.0, 21))[:5]
    assert longer[:3] == short
    p_long = _lift_off_postures(robot, a, b, bodies, longer)
    p_short = _lift_off_postures(robot, a, b, bodies, short)
    for u, v in zip(p_short, p_long[:3], strict=True):
        assert u is not None and np.array_equal(u, v)
    plain = lift_off(robot, a, b, bodies, fractions=short)
    assert _lift_off_peaks(robot, a, b, short, p_long[:3]).peaks == plain.peaks
