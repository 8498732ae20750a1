"""The Unitree G1 climbs the vertical ladder 5 rungs (issue 4) on a ladder sized for it.

The generator's default ``ladder_distance`` (0.45 m from the start stance to the rungs) is
sized for Talos. On it the G1 (1.32 m, 33 kg) places its right hand on rung 5 and its right
foot on rung 1, then cannot release the floor foot (measured: 7 states, backtracking
exhausted; the same at 0.43 and 0.44 m). With the ladder at 0.40 m, the middle of the
measured working range 0.35-0.42 m, it climbs at the paper's tau_max = 0.7 x (measured: 70
states, 18 backtracks, about 20 s; 1.0 x: 70 states, 2 backtracks).
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_states_check

from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene

#: Rungs 0.40 m from the start stance [m]: the G1-sized ladder (generator default 0.45 m).
LADDER_DISTANCE = 0.40


@pytest.fixture(scope="module")
def g1_climb():
    """The plan (about 20 s; the budget is far above it, so the result does not depend on
    the machine's speed)."""
    scene = make_scene("vertical_ladder", ladder_distance=LADDER_DISTANCE)
    robot = load_robot("g1", scene.planner["torque_scale"])
    return scene, plan(scene, robot, config=SequencerConfig(max_time=300.0))


def test_g1_reaches_the_goal_five_rungs_up(g1_climb):
    """The goal (CoM rise of 5 rung spacings) is reached and both feet end on rungs >= 5."""
    scene, res = g1_climb
    assert res.success, res.reason
    p = res.plan
    rise = p.states[-1].com[2] - p.states[0].com[2]
    steps = scene.params["climb_steps"]
    assert rise >= steps * scene.params["rung_spacing"] - 1e-9, rise
    for foot in ("left_foot", "right_foot"):
        label = p.states[-1].contact(foot).label
        assert label.startswith("rung"), label
        assert int(label.split("/")[0][4:]) >= steps, label


def test_every_state_passes_the_independent_checks(g1_climb):
    """Every state is BRLV-feasible, passes check_state (RNEA equilibrium, torques, Eq. 3,
    contact poses to 1 mm) and keeps clear of the ladder and of itself (1.5 mm)."""
    scene, res = g1_climb
    p = res.plan if res.success else res.partial
    assert p is not None, res.reason
    assert_states_check(p.robot, scene.bodies, p.states)


def _poses(state, but: str | None) -> dict:
    return {c.limb: (c.label, c.position, c.rotation) for c in state.contacts if c.limb != but}


def test_consecutive_states_move_only_the_target_limb(g1_climb):
    """Between consecutive states the contacts of the other limbs keep their candidate and
    pose; a remove drops the target limb's contact, a reach adds it with zero wrench, a
    suspend keeps the reach's contacts."""
    _, res = g1_climb
    p = res.plan if res.success else res.partial
    for prev, cur in zip(p.states[:-1], p.states[1:], strict=True):
        limb = cur.target_limb
        before, after = _poses(prev, limb), _poses(cur, limb)
        assert before.keys() == after.keys(), (prev, cur)
        for k, (label, pos, rot) in before.items():
            assert after[k][0] == label, (k, prev, cur)
            np.testing.assert_allclose(after[k][1], pos, atol=1e-12)
            np.testing.assert_allclose(after[k][2], rot, atol=1e-12)
        if cur.phase == "remove":
            assert cur.contact(limb) is None, cur
        elif cur.phase == "reach":
            i = [c.limb for c in cur.contacts].index(limb)
            assert np.all(cur.wrenches[i] == 0.0), cur.wrenches[i]
        else:
            assert cur.phase == "suspend" and prev.phase == "reach", (prev, cur)
            assert cur.contact(limb).label == prev.contact(limb).label


def test_feet_climb_on_rung_footholds_and_tilted_ones_carry_the_moment(g1_climb):
    """Every foot and hand transition lands on a rung candidate (feet: variants a/b/c of
    paper Fig. 9), and the feet use a tilted variant (b or c) at least once (measured: b on
    rung 1, then c; the greedy score ranks c, a, b on most rungs, not the paper's a-then-b)."""
    scene, res = g1_climb
    tr = res.stats.transitions
    assert all(scene.candidate(t.candidate).kind == "rung" for t in tr), tr
    feet = [t.variant for t in tr if t.limb.endswith("foot")]
    assert set(feet) <= {"a", "b", "c"}, feet
    assert {"b", "c"} & set(feet), feet
