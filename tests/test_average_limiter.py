"""The executor's sustained torque limit (``ExecutorConfig.average_limit``): the trailing 3 s
mean of the applied torques within ``tau_max``, checked against an independent computation."""

from __future__ import annotations

import numpy as np
import pytest

from planner.executor import AverageLimiter


def trailing_means(history: np.ndarray, applied: np.ndarray, n: int) -> np.ndarray:
    """Mean of every ``n``-sample window ending at an applied sample, the signal being
    ``history`` (``n`` samples held before the start) followed by ``applied``."""
    signal = np.concatenate([history, applied])
    cum = np.concatenate([np.zeros((1, signal.shape[1])), np.cumsum(signal, axis=0)])
    return (cum[n + 1 :] - cum[1 : len(applied) + 1]) / n


@pytest.fixture
def limits():
    tau_max = np.array([10.0, 40.0, 2.5])  # [N m]
    return tau_max, tau_max / 0.7


def test_the_trailing_mean_stays_within_tau_max_and_torques_within_the_instant_limit(limits):
    """Random demands up to the instantaneous limit, long stretches above ``tau_max``: every
    3 s window of the applied torques (1 kHz, the start torques held before) has its mean within
    ``tau_max``, every sample within ``tau_inst``, and the demand goes through unchanged
    wherever it keeps the window's mean within the limit."""
    tau_max, tau_inst = limits
    rng = np.random.default_rng(3)
    dt, n_steps = 1e-3, 9000
    start = np.array([0.9, -0.5, 0.2]) * tau_max
    demand = np.clip(
        np.cumsum(rng.normal(0.0, 0.05, (n_steps, 3)), axis=0) * tau_max + start,
        -tau_inst,
        tau_inst,
    )
    limiter = AverageLimiter(tau_max, start, dt)
    applied = np.array([limiter.apply(d, tau_inst) for d in demand])
    n = limiter.n
    means = trailing_means(np.tile(start, (n, 1)), applied, n)
    assert n == 3000
    assert np.all(np.abs(means) <= tau_max * (1 + 1e-9))
    assert np.all(np.abs(applied) <= tau_inst * (1 + 1e-12))
    assert limiter.peak_ratio == pytest.approx(np.max(np.abs(means) / tau_max), rel=1e-9)
    free = trailing_means(np.tile(start, (n, 1)), demand, n)
    assert np.max(np.abs(free) / tau_max) > 1.2  # the demand alone breaks the average limit
    clipped = np.any(applied != demand, axis=1)
    assert 0.05 < clipped.mean() < 0.95
    # where a sample was changed, its window is at the limit (the nearest admissible torque)
    k = np.flatnonzero(clipped)
    at_limit = np.abs(np.abs(means[k]) - tau_max) <= 1e-9 * tau_max
    at_inst = np.abs(np.abs(applied[k]) - tau_inst) <= 1e-12 * tau_inst
    assert np.all(np.any(at_limit | at_inst, axis=1))


def test_without_limit_the_torques_pass_and_the_peak_is_measured(limits):
    """``tau_inst=None``: the torques are applied as asked and ``peak_ratio`` is the largest
    trailing 3 s mean over ``tau_max`` (here a constant 1.2 ``tau_max`` after a 0.5 ``tau_max``
    hold: the mean reaches 1.2 once the window has passed)."""
    tau_max, _ = limits
    start = 0.5 * tau_max
    limiter = AverageLimiter(tau_max, start, 1e-3)
    demand = np.tile(1.2 * tau_max, (4000, 1))
    applied = np.array([limiter.apply(d, None) for d in demand])
    assert np.array_equal(applied, demand)
    assert limiter.peak_ratio == pytest.approx(1.2, rel=1e-9)


def test_a_start_above_tau_max_gets_the_instantaneous_end_nearest_the_limit(limits):
    """A history above ``tau_max`` (a start pose beyond the sustained limit) leaves no torque
    within both limits: the joint gets ``-tau_inst`` (the end nearest the average limit) until
    the window's mean is back at ``tau_max``, after ``0.3 N / (1.3 + 1 / 0.7)`` steps, and the
    mean stays within the limit from then on."""
    tau_max, tau_inst = limits
    start = np.array([1.3, 0.0, 0.0]) * tau_max
    limiter = AverageLimiter(tau_max, start, 1e-3)
    assert limiter.peak_ratio == pytest.approx(1.3, rel=1e-12)
    applied = np.array([limiter.apply(start.copy(), tau_inst) for _ in range(6000)])
    n = limiter.n
    means = trailing_means(np.tile(start, (n, 1)), applied, n)[:, 0] / tau_max[0]
    k0 = int(np.ceil(0.3 * n / (1.3 + 1 / 0.7)))
    assert np.all(applied[: k0 - 1, 0] == -tau_inst[0])
    assert np.all(np.diff(means[:k0]) < 0)
    assert np.all(means[k0:] <= 1.0 + 1e-9)
    assert np.max(means[k0:]) == pytest.approx(1.0, abs=1e-9)
