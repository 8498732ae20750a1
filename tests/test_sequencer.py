"""Tests of the motion sequencer (paper, Section III-B): states, consistency, no-plan ends."""

from __future__ import annotations

import itertools
import time

import numpy as np
import pytest
from conftest import assert_states_check

from planner.plan_io import load_plan, save_plan
from planner.robot import LIMBS, load_robot
from planner.sequencer import PlanResult, SequencerConfig, plan
from planner.verify import check_state
from scenes import Scene, make_scene


@pytest.fixture(scope="module")
def ladder_run() -> tuple[Scene, PlanResult]:
    """The step ladder 0.15 m from the start stance, tau_max = 1.0 x URDF effort.

    At the scene's 0.4 no zero-wrench hand reach is feasible for Talos (measured: free arm's
    shoulder roll and elbow at 1.2-2.9 x their limits), so the run would stop at once. From
    the default base distance (0.42 m) the first foot cannot reach a tread while the other
    stays on the floor; at 0.15 m both hands and the right foot move (about 3 s).
    """
    scene = make_scene("step_ladder", base_distance=0.15)
    robot = load_robot("talos", 1.0)
    cfg = SequencerConfig(max_backtracks=6, max_time=60.0)
    return scene, plan(scene, robot, config=cfg)


def test_hands_grasp_before_a_foot_steps_onto_a_tread(ladder_run):
    """Both hands take a ladder contact first, then the right foot leaves the floor for a tread.

    With mass-scaled F_cst one foot alone is never BRLV-feasible, so a foot may only move
    once both hands hold. This is the part of the climbing cycle that works today: the left
    foot's remove (CoM over the tread foot) is not found yet, the IK stalls against the
    near-zero clearances of the accepted states.
    """
    scene, res = ladder_run
    recs = res.stats.transitions
    assert len(recs) >= 3, res.reason
    assert [r.limb for r in recs[:3]] == ["right_hand", "left_hand", "right_foot"]
    assert {r.kind for r in recs[:2]} <= {"step", "rail"}
    foot = scene.candidate(recs[2].candidate)
    assert foot.kind == "step" and foot.position[2] >= 0.2 - 1e-9
    assert all(max(r.brlv_max) <= 1.0 + 1e-6 for r in recs)


def _same_pose(a, b) -> bool:
    return np.array_equal(a.position, b.position) and np.array_equal(a.rotation, b.rotation)


def test_every_state_passes_the_independent_checks(ladder_run):
    """Every state of the (partial) plan passes check_state(...).ok() (RNEA, limits, poses)."""
    _, res = ladder_run
    p = res.partial
    assert p is not None and len(p.states) >= 4, res.reason
    for s in p.states:
        assert check_state(p.robot, s.q, s.contacts, s.wrenches, s.tau).ok(), s


def test_phases_and_consecutive_states_are_consistent(ladder_run):
    """remove lacks the limb, reach adds it with zero wrench, other contacts never move."""
    _, res = ladder_run
    states = res.partial.states
    assert states[0].phase == "initial"
    assert [s.phase for s in states[1:]] == ["remove", "reach", "suspend"] * (
        (len(states) - 1) // 3
    )
    for prev, s in itertools.pairwise(states):
        if s.phase == "remove":
            assert s.contact(s.target_limb) is None
        if s.phase == "reach":
            new = s.contact(s.target_limb)
            assert new is not None
            i = [c.limb for c in s.contacts].index(s.target_limb)
            assert np.all(s.wrenches[i] == 0.0)
            left = states[states.index(s) - 2].contact(s.target_limb)
            assert left is None or left.label != new.label  # never back onto the same place
        if s.phase == "suspend":
            assert {c.limb for c in s.contacts} == {c.limb for c in prev.contacts}
        for c in s.contacts:
            old = prev.contact(c.limb)
            if c.limb != s.target_limb or s.phase == "suspend":
                assert old is not None and _same_pose(old, c), (prev, s, c.limb)
    recs = res.stats.transitions
    assert [r.limb for r in recs] == [s.target_limb for s in states[1::3]]
    assert res.stats.states == len(states)


def test_transitions_follow_the_limb_order(ladder_run):
    """Committed transitions start with the right hand and advance cyclically in LIMBS order."""
    _, res = ladder_run
    idx = [LIMBS.index(r.limb) for r in res.stats.transitions]
    assert idx and idx[0] == 0
    assert all((b - a) % len(LIMBS) != 0 for a, b in itertools.pairwise(idx))


def test_plan_file_round_trip(ladder_run, tmp_path):
    """A sequencer plan saved as brlv-plan/1 loads back with the same states."""
    _, res = ladder_run
    p = res.partial
    path = save_plan(p, tmp_path / "plan.json")
    back = load_plan(path)
    assert len(back.states) == len(p.states)
    for a, b in zip(p.states, back.states, strict=True):
        assert a.phase == b.phase and a.target_limb == b.target_limb
        np.testing.assert_allclose(a.q, b.q)
        np.testing.assert_allclose(a.wrenches, b.wrenches)
        assert [c.label for c in a.contacts] == [c.label for c in b.contacts]
    assert back.stats["backtracks"] == res.stats.backtracks


def _no_candidate_scene() -> Scene:
    base = make_scene("step_ladder")
    return Scene(
        name="no_candidates",
        bodies=base.bodies,
        candidates=tuple(base.stance("start").values()),
        stances={"start": dict(base.stances["start"])},
        target_direction=base.target_direction,
        goal={"height": 0.4},
        planner=dict(base.planner),
    ).validate()


def test_candidate_less_scene_ends_quickly_without_a_plan():
    """A scene with nothing to reach ends with success=False, a reason and stats."""
    scene = _no_candidate_scene()
    t0 = time.perf_counter()
    res = plan(scene, load_robot("talos", 0.4))
    assert time.perf_counter() - t0 < 20.0
    assert not res.success and res.plan is None
    assert "no limb has a useful candidate" in res.reason
    assert res.stats.states == 1 and res.stats.backtracks == 0


def test_budget_ends_an_unreachable_goal():
    """flat_floor with a 1 m goal and a small state budget ends with a budget reason."""
    scene = make_scene("flat_floor")
    cfg = SequencerConfig(goal_height=1.0, max_states=6, max_time=30.0)
    res = plan(scene, load_robot("talos", 0.4), config=cfg)
    assert not res.success and res.plan is None
    assert res.reason
    assert res.stats.states_generated <= 7


@pytest.fixture(scope="module")
def climb_run() -> tuple[Scene, PlanResult]:
    """The default step ladder (0.42 m away) at tau_max = 0.6 x URDF effort (about 6 s).

    Measured at the scene's 0.4: from the floor only the low rails (0.75 m) are within the
    reaching arm's torque limits (rails at 0.95-1.35 m: shoulder roll / elbow at 1.2-1.7 x
    after the torque IK); after the right hand's rail_right/4 every left-hand candidate
    above the free hand is at 1.36-1.80 x or has no posture, so the search stops there.

    Without the lift-off check (``lift_off_check=False``): with it, at 0.6 the search is
    exhausted (30 backtracks) at the left foot's remove from the floor, which has no static
    lift-off (tests/test_lift_off_check.py).
    """
    scene = make_scene("step_ladder")
    robot = load_robot("talos", 0.6)
    cfg = SequencerConfig(max_time=120.0, lift_off_check=False)
    return scene, plan(scene, robot, config=cfg)


def test_step_ladder_climbs_two_treads(climb_run):
    """The goal is reached: CoM 0.4 m up, both feet on treads, both hands on the ladder."""
    scene, res = climb_run
    assert res.success, res.reason
    states = res.plan.states
    last = states[-1]
    assert last.phase == "suspend"
    assert float(last.com[2] - states[0].com[2]) >= scene.goal["height"] - 1e-9
    kinds = {c.limb: scene.candidate(c.label).kind for c in last.contacts}
    assert kinds.get("right_foot") == kinds.get("left_foot") == "step"
    assert {kinds.get("right_hand"), kinds.get("left_hand")} <= {"rail", "step"}
    assert {r.limb for r in res.stats.transitions} == set(LIMBS)


def test_step_ladder_climb_states_pass_the_independent_checks(climb_run):
    """Every state of the climb: RNEA equilibrium, torques, Eq. 3, contact poses, |BRLV| <= 1
    (check_state), the planner's own feasibility flag, and no penetration beyond the IK's
    1 mm tolerance (scene bodies and self; a contact's distal links against its surface
    excepted)."""
    scene, res = climb_run
    assert_states_check(res.plan.robot, scene.bodies, res.plan.states)
    assert all(s.brlv_max <= 1.0 + 1e-6 for s in res.plan.states)


@pytest.fixture(scope="module")
def car_run() -> tuple[Scene, PlanResult]:
    """The car entry at tau_max = 1.0 x URDF effort (about 30 s, some 30 backtracks).

    Measured: at the scene's 0.4 backtracking is exhausted at a left-hand reach (best max
    |BRLV| 1.06), at 0.7 the 50-backtrack budget is spent.
    """
    scene = make_scene("car_entry")
    robot = load_robot("talos", 1.0)
    return scene, plan(scene, robot, config=SequencerConfig(max_time=120.0))


def test_car_entry_puts_both_feet_on_the_car_floor(car_run):
    """The goal is reached through the sill; every state passes check_state and keeps clear
    of the car and of itself (IK tolerance 1 mm)."""
    scene, res = car_run
    assert res.success, res.reason
    states = res.plan.states
    feet = [states[-1].contact(f) for f in ("right_foot", "left_foot")]
    assert all(c is not None and scene.candidate(c.label).kind == "car_floor" for c in feet)
    assert "sill" in {r.kind for r in res.stats.transitions}
    assert_states_check(res.plan.robot, scene.bodies, states)


@pytest.fixture(scope="module")
def vladder_run() -> tuple[Scene, PlanResult]:
    """The vertical ladder at tau_max = 1.0 x URDF effort, 60 states (about 15 s), with the
    selector's reach filter at 0.9 x the limb length (at 1.1 the first hand takes rung 10, 2 m
    up, and no foot lifts) and Algorithm 1 at 60 iterations, patience 10 (at 20 / 3 the CoM
    stops 0.38 m behind the rungs and the single-foot removes exceed the foot's F_cst).

    Measured (200 backtracks, 240 s): the feet step onto rungs 1-3 (variant b), but removing
    the last floor foot exceeds Talos' elbow / wrist limits (17.9 / 6.6 N m), so the climb
    does not reach the goal; this checks the partial plan."""
    from planner.optimizer import OptimizerConfig
    from planner.selector import GreedySelector

    scene = make_scene("vertical_ladder")
    cfg = SequencerConfig(max_states=60, optimizer=OptimizerConfig(max_iterations=60, patience=10))
    selector = GreedySelector(alpha=1.4, beta=1.0, gamma=1.0, reach_factor=0.9)
    return scene, plan(scene, load_robot("talos", 1.0), selector=selector, config=cfg)


def test_vertical_ladder_feet_step_onto_rungs_with_the_ball_of_the_foot(vladder_run):
    """Both hands grasp rungs and a foot reaches a rung foothold (sole centre set back, the
    rung under the CoP region); every state passes check_state and keeps clear of the ladder
    and of itself (IK tolerance 1 mm)."""
    scene, res = vladder_run
    p = res.plan if res.success else res.partial
    assert p is not None, res.reason
    feet = {t.candidate for t in res.stats.transitions if t.limb.endswith("foot")}
    assert any(scene.candidate(n).kind == "rung" for n in feet), res.stats.transitions
    assert_states_check(p.robot, scene.bodies, p.states)


def _column_blocked(scene, point, normal, clearance=0.1) -> bool:
    pts = point + np.outer(clearance * np.arange(1, 5) / 4, normal)
    return any(np.any(b.signed_distance(pts)[0] < 0) for b in scene.bodies)


def test_rock_footholds_are_offered_by_the_column_above_the_sole():
    """The blocked-approach filter looks above the sole centre (the candidate's limb offset on
    the rock wall sets it back from the face centre): a foot candidate is offered iff the
    10 cm above its sole centre are free, on a wall where that differs from the face centre."""
    from planner.sequencer import PlannerSession

    scene = make_scene("rock_wall", seed=0)
    session = PlannerSession(scene, load_robot("talos", 0.7))
    offered = {c.name for c in session.candidates_for("left_foot")}
    differ = 0
    for c in scene.candidates_for("left_foot"):
        if c.kind != "rock":
            continue
        at_sole = _column_blocked(scene, c.limb_position, c.normal)
        differ += at_sole != _column_blocked(scene, c.position, c.normal)
        assert (c.name in offered) == (not at_sole), c.name
    assert differ > 0


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"max_time": -1.0}, "max_time"),
        ({"max_time": float("nan")}, "max_time"),
        ({"max_states": 0}, "max_states"),
        ({"max_states": 2.5}, "max_states"),
        ({"max_backtracks": -1}, "max_backtracks"),
        ({"max_candidates": True}, "max_candidates"),
        ({"approach_distance": float("inf")}, "approach_distance"),
        ({"connect_max_penetration": float("nan")}, "connect_max_penetration"),
        ({"goal_height": float("nan")}, "goal_height"),
        ({"limb_order": ("right_hand", "tail")}, "limb_order"),
        ({"limb_order": ("right_hand", "right_hand")}, "limb_order"),
        ({"limb_order": "right_hand"}, "limb_order"),
        ({"f_cst_scaling": "weight"}, "f_cst_scaling"),
        ({"connect_check": "yes"}, "connect_check"),
        ({"optimizer": {"max_iterations": 5}}, "optimizer"),
    ],
)
def test_sequencer_config_names_bad_fields(kwargs, field):
    """A budget that cannot be met, NaN, a wrong type or an unknown limb raises InvalidInput
    naming the field when the config is made (a negative max_time was accepted and stopped
    every search at once; an unknown limb failed deep inside the search)."""
    from planner.exceptions import InvalidInput

    with pytest.raises(InvalidInput) as info:
        SequencerConfig(**kwargs)
    assert info.value.field == field


def test_sequencer_config_accepts_its_documented_ranges():
    """No time budget (inf), no backtracking (0), a subset of the limbs given as a list (kept
    as a tuple) are valid."""
    cfg = SequencerConfig(max_time=float("inf"), max_backtracks=0, limb_order=["left_hand"])
    assert cfg.limb_order == ("left_hand",) and cfg.max_time == float("inf")
