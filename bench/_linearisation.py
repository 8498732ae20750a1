"""Timing of the IK's collision linearisation, shared by the benchmarks.

Wraps a :class:`planner.collision.CollisionChecker`'s ``nearby`` (pair search: bounds, GJK
calls, witness points) and ``constraint_rows`` (the rows ``G, h`` from the pairs) while a
workload runs, after clearing the IK's linearisation caches so every call is computed.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from planner.collision import CollisionChecker
from planner.ik import clear_linearisation_caches


def linearisation_times(
    checker: CollisionChecker, workload: Callable[[], object]
) -> tuple[list[float], list[float], list[int]]:
    """Wall times [s] of each ``nearby`` and ``constraint_rows`` call made by ``workload()``
    on ``checker``, and the GJK calls of each ``nearby``."""
    times: dict[str, list[float]] = {"nearby": [], "constraint_rows": []}
    gjk: list[int] = []

    def timed(name):
        inner = getattr(checker, name)

        def run(*args, **kwargs):
            n0, t0 = checker.gjk_calls, time.perf_counter()
            out = inner(*args, **kwargs)
            times[name].append(time.perf_counter() - t0)
            if name == "nearby":
                gjk.append(checker.gjk_calls - n0)
            return out

        return run

    checker.nearby = timed("nearby")
    checker.constraint_rows = timed("constraint_rows")
    try:
        clear_linearisation_caches()
        workload()
    finally:
        del checker.nearby, checker.constraint_rows
    return times["nearby"], times["constraint_rows"], gjk
