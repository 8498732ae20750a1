"""The vertical ladder's stall (both feet on rung 1, no hand can be released), the
sequencer's ``skip_failed_removes`` option and looser IK tolerances (OptimizerConfig)."""

from __future__ import annotations

import pytest
from conftest import assert_states_check

import planner.sequencer as sequencer
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from planner.verify import check_state
from scenes import make_scene


def _run(monkeypatch, skip: bool):
    """Step ladder 0.15 m away (cheap) with the right hand's remove made to fail."""
    orig = sequencer._Sequencer.remove

    def remove(self, current, limb):
        if limb == "right_hand":
            self.last_failure, self.last_reason = None, "forced failure (test)"
            return None, True
        return orig(self, current, limb)

    monkeypatch.setattr(sequencer._Sequencer, "remove", remove)
    scene = make_scene("step_ladder", base_distance=0.15)
    cfg = SequencerConfig(max_states=6, max_time=60.0, skip_failed_removes=skip)
    return plan(scene, load_robot("talos", 1.0), config=cfg)


@pytest.mark.parametrize("skip", [False, True])
def test_skip_failed_removes_tries_the_next_limb_before_backtracking(monkeypatch, skip):
    """Off (default): a failed remove backtracks (here: nothing to pop, the search ends with
    no transition). On: the next limb in the cycle (left hand) is tried."""
    assert SequencerConfig().skip_failed_removes is False
    res = _run(monkeypatch, skip)
    limbs = [t.limb for t in res.stats.transitions]
    if skip:
        assert limbs and limbs[0] == "left_hand", res.reason
        assert "right_hand" not in limbs
    else:
        assert limbs == [] and "backtracking exhausted" in res.reason, res.reason


STATES = 130  # the left hand's rung 9 reach is state ~110 (measured)


@pytest.fixture(scope="module")
def skip_run():
    """The vertical ladder at tau_max = 1.0 x with ``skip_failed_removes`` (about 30 s).

    Measured (300 states, about 50 s): without the option the search stalls with both feet
    on rung 1 (right hand on rung 10, left on rung 5-6) and spends its budget backtracking (4
    transitions); with it the left hand's remove is tried and the left hand moves to rung 9.
    Why the right hand's remove fails (bench/bench_release_budget.py, measured at the stall,
    1.0 x): at the stall's CoM (x = 0.194 m; soles' centres at 0.397 m, rungs at 0.45 m) no
    wrench distribution exists (contact limits and |F| <= F_max alone need CoM x in [0.247,
    0.487] m), but one exists closer to the ladder: an IK from the stall with a CoM target
    of 0.30 m reaches 0.285 m, contacts within 0.2 mm, no collision, and the wrench QP is
    feasible there (max |BRLV| 0.78; 1.00 with 0.7 x tau_max at that posture; arm_left_3
    binding). Algorithm 1's remove does not get there: with no equilibrium it steps toward
    the contacts' centroid, its IK converges only for 3 mm steps (the left elbow against the
    pelvis, self-clearance 0), and it stops at CoM x 0.21-0.22 m.
    """
    scene = make_scene("vertical_ladder")
    cfg = SequencerConfig(max_states=STATES, max_time=120.0, skip_failed_removes=True)
    return scene, plan(scene, load_robot("talos", 1.0), config=cfg)


def test_a_hand_moves_after_both_feet_are_on_rung_1(skip_run):
    """With the option a hand transition follows the two feet's on rung 1, and every state
    of the partial plan is BRLV-feasible and passes the independent statics check."""
    scene, res = skip_run
    tr = res.stats.transitions
    feet = [i for i, t in enumerate(tr) if t.limb.endswith("foot")]
    assert len(feet) >= 2, tr
    on_rung = {tr[i].limb: tr[i].candidate for i in feet}
    assert all(scene.candidate(c).kind == "rung" for c in on_rung.values()), tr
    assert any(t.limb.endswith("hand") for t in tr[max(feet) + 1 :]), tr
    p = res.plan if res.success else res.partial
    for s in p.states:
        chk = check_state(p.robot, s.q, s.contacts, s.wrenches, s.tau)
        assert chk.ok() and s.feasible, (s, chk)


#: IK tolerances looser than solve_ik's (0.1 mm, 1e-3 rad, 1 mm CoM), within check_state's
#: 1 mm / 1 deg: the postures at which the IK stalls a fraction of a millimetre short against
#: an active collision constraint are accepted.
LOOSE_IK = dict(ik_position_tol=5e-4, ik_rotation_tol=5e-3, ik_com_tol=2e-3)


def test_ik_tolerances_reach_every_ik_call(monkeypatch):
    """OptimizerConfig's IK tolerances go to the IK calls of Algorithm 1 and of the sequencer
    (remove lift, reach postures); invalid values are refused."""
    import planner.optimizer as optimizer
    from planner.exceptions import InvalidInput
    from planner.optimizer import OptimizerConfig

    seen = {"optimizer": [], "sequencer": []}
    for name, module in (("optimizer", optimizer), ("sequencer", sequencer)):
        orig = module.solve_ik

        def spy(*a, _orig=orig, _name=name, **kw):
            seen[_name].append((kw.get("position_tol"), kw.get("rotation_tol"), kw.get("com_tol")))
            return _orig(*a, **kw)

        monkeypatch.setattr(module, "solve_ik", spy)
    oc = OptimizerConfig(max_iterations=20, **LOOSE_IK)
    cfg = SequencerConfig(max_states=4, max_time=60.0, optimizer=oc)
    plan(make_scene("step_ladder", base_distance=0.15), load_robot("talos", 1.0), config=cfg)
    want = (5e-4, 5e-3, 2e-3)
    assert seen["optimizer"] and seen["sequencer"], seen
    assert set(seen["optimizer"]) == {want} and set(seen["sequencer"]) == {want}, seen
    for bad in (0.0, -1e-4, float("nan")):
        with pytest.raises(InvalidInput, match="ik_position_tol"):
            OptimizerConfig(ik_position_tol=bad)


@pytest.fixture(scope="module")
def loose_run():
    """The vertical ladder at the scene's 0.7 x with LOOSE_IK, ``LOOSE_STATES`` states
    generated (about 25 s)."""
    from dataclasses import replace

    scene = make_scene("vertical_ladder")
    cfg = SequencerConfig(max_states=LOOSE_STATES, max_time=150.0)
    cfg = replace(cfg, optimizer=replace(cfg.optimizer, **LOOSE_IK))
    return scene, plan(scene, load_robot("talos", 0.7), config=cfg)


LOOSE_STATES = 200


def test_loose_ik_moves_both_hands_after_both_feet_are_on_rung_1(loose_run):
    """Default tolerances (measured, 0.7 x): within these 200 states only the right foot is
    on rung 1; at 300 states both feet are, with the hands on rungs 9 and 5, and no hand can
    be released (19 states, 51 backtracks). With LOOSE_IK the left hand is on rung 8 when the
    feet climb, and both hands then move up (rungs 11); every state passes the checks.

    The next obstacle (measured, bench/bench_ladder_step.py, hands on rungs 8-10): the right
    foot does not leave rung 1. Without the scene's bodies the IK puts it on rung 2 (a, b, c)
    with the remove state's CoM; with them it stops 4-30 mm short with the CoM 5-16 cm
    further back (shin against rungs 3-4, thighs together), and the postures that do reach
    the foothold (variant b, no CoM task; none for a and c) have the CoM 20-23 cm back,
    outside the supports' contact-only window (lower bound 0.12-0.16 m; max |BRLV| 3.1-3.6
    or no equilibrium). With 300 backtracks
    and 1500 states the search ends at the same 19 states."""
    scene, res = loose_run
    tr = res.stats.transitions
    feet = [i for i, t in enumerate(tr) if t.limb.endswith("foot")]
    assert len(feet) >= 2 and all(scene.candidate(tr[i].candidate).kind == "rung" for i in feet)
    hands_after = {t.limb for t in tr[max(feet) + 1 :] if t.limb.endswith("hand")}
    assert hands_after == {"right_hand", "left_hand"}, tr
    p = res.plan if res.success else res.partial
    assert_states_check(p.robot, scene.bodies, p.states)
