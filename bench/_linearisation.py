"""Timing of the IK's collision linearisation, shared by the benchmarks.

Wraps a :class:`planner.collision.CollisionChecker`'s ``nearby`` (pair search: bounds, GJK
calls, witness points), ``constraint_rows`` (the rows ``G, h`` from the pairs) and
``smallest_distance`` (the IK's convergence check: the smallest distance alone) while a
workload runs, after clearing the IK's linearisation caches so every call is computed.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import NamedTuple

from planner.collision import CollisionChecker
from planner.ik import clear_linearisation_caches


class LinearisationTimes(NamedTuple):
    """Wall times [s] of each call, and the GJK calls of each search."""

    nearby: list[float]
    constraint_rows: list[float]
    gjk: list[int]  # per nearby call
    smallest: list[float]
    smallest_gjk: list[int]  # per smallest_distance call


def linearisation_times(
    checker: CollisionChecker, workload: Callable[[], object]
) -> LinearisationTimes:
    """Wall times [s] of each ``nearby``, ``constraint_rows`` and ``smallest_distance`` call
    made by ``workload()`` on ``checker``, and the GJK calls of each search."""
    names = ("nearby", "constraint_rows", "smallest_distance")
    times: dict[str, list[float]] = {name: [] for name in names}
    gjk: dict[str, list[int]] = {name: [] for name in names}

    def timed(name):
        inner = getattr(checker, name)

        def run(*args, **kwargs):
            n0, t0 = checker.gjk_calls, time.perf_counter()
            out = inner(*args, **kwargs)
            times[name].append(time.perf_counter() - t0)
            gjk[name].append(checker.gjk_calls - n0)
            return out

        return run

    for name in names:
        setattr(checker, name, timed(name))
    try:
        clear_linearisation_caches()
        workload()
    finally:
        for name in names:
            delattr(checker, name)
    return LinearisationTimes(
        times["nearby"],
        times["constraint_rows"],
        gjk["nearby"],
        times["smallest_distance"],
        gjk["smallest_distance"],
    )
