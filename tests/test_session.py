"""Tests of PlannerSession, the sequencer's search one decision at a time."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planner.exceptions import InvalidInput, PlannerError
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig, plan
from scenes import make_scene

CFG = SequencerConfig(max_backtracks=6, max_time=math.inf)


@pytest.fixture(scope="module")
def ladder():
    return make_scene("step_ladder", base_distance=0.15), load_robot("talos", 1.0)


def test_run_is_plan(ladder):
    """PlannerSession.run() and plan() give the same states and statistics."""
    scene, robot = ladder
    a = PlannerSession(scene, robot, config=CFG).run()
    b = plan(scene, robot, config=CFG)
    assert a.reason == b.reason and a.stats.backtracks == b.stats.backtracks
    assert a.stats.optimizer_calls == b.stats.optimizer_calls
    assert all(
        np.array_equal(x.q, y.q) for x, y in zip(a.partial.states, b.partial.states, strict=True)
    )


def test_decisions_attempts_and_commits(ladder):
    """A failed attempt closes one candidate and keeps the committed states; a success adds
    remove, reach and suspend whose unmoved contacts are where they were."""
    scene, robot = ladder
    s = PlannerSession(scene, robot, config=CFG)
    assert s.decision is None and not s.done
    s.start()
    d = s.decision
    assert d is not None and d.limb == "right_hand" and d.transition == 0
    assert d.attempts_left == CFG.max_candidates and not d.reopened
    seen_fail = seen_ok = False
    for _ in range(40):
        if s.done:
            break
        d, before = s.decision, s.states
        att = s.attempt(0)
        assert att.candidate == d.alternatives[0].name and att.limb == d.limb
        if not att.reached and att.backtracks == 0:
            seen_fail = True
            assert s.states == before and att.states == ()
            d2 = s.decision
            if d2 is not None and d2.transition == d.transition:
                assert d.alternatives[0].name not in [r.name for r in d2.alternatives]
                assert d2.tried == (*d.tried, att.candidate)
        elif att.reached and att.backtracks == 0:
            seen_ok = True
            assert len(s.states) == len(before) + 3 and s.states[: len(before)] == before
            prev, rem, reach, sus = att.states
            assert (rem.phase, reach.phase, sus.phase) == ("remove", "reach", "suspend")
            assert reach.contact(d.limb).label == att.candidate
            for c in prev.contacts:
                if c.limb != d.limb:
                    assert np.array_equal(sus.contact(c.limb).position, c.position)
            assert all(x.feasible and x.brlv_max <= 1 + 1e-6 for x in att.states[1:])
    assert seen_fail and seen_ok


def test_bad_indices_and_calls_out_of_order(ladder):
    scene, robot = ladder
    s = PlannerSession(scene, robot, config=CFG)
    with pytest.raises(PlannerError, match="no decision"):
        s.attempt(0)
    with pytest.raises(PlannerError, match="not done"):
        s.result()
    s.start()
    with pytest.raises(PlannerError, match="already started"):
        s.start()
    n = len(s.decision.alternatives)
    for bad in (-1, n, 2.0, True, "0"):
        with pytest.raises(InvalidInput, match="index"):
            s.attempt(bad)
    assert s.decision.tried == ()  # nothing was consumed by the bad calls
    snap = s.snapshot()
    assert snap.partial is not None and len(snap.partial.states) == 1
    assert snap.stats.to_dict()["transitions"] == []


def test_budget_ends_the_search_as_truncation(ladder):
    scene, robot = ladder
    s = PlannerSession(scene, robot, config=SequencerConfig(max_states=4, max_time=math.inf))
    res = s.run()
    assert s.done and s.budget_spent and not res.success
    assert "state budget" in res.reason
