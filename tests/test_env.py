"""Tests of the brlv_gym environments: API contracts, determinism, the env is the planner."""

from __future__ import annotations

import math
import os
import warnings

import gymnasium as gym
import numpy as np
import pytest

import brlv_gym
from brlv_gym import ENV_IDS, ClimbEnv
from planner.plan_io import load_plan
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene

#: The step ladder 0.15 m away at tau_max = 1.0 x effort: both hands and the right foot move
#: (tests/test_sequencer.py), so episodes have committed transitions and backtracks.
LADDER = {
    "scene": "step_ladder",
    "scene_params": {"base_distance": 0.15},
    "torque_scale": 1.0,
    "sequencer": SequencerConfig(max_backtracks=6, max_time=math.inf),
}
#: random actions per id of the fuzz test (the issue's 1,000 run with BRLV_FUZZ_STEPS=1000,
#: ``make test-slow``; the default keeps CI short)
FUZZ_STEPS = int(os.environ.get("BRLV_FUZZ_STEPS", "40"))


def _first_valid(env) -> int:
    return int(np.flatnonzero(env.unwrapped.action_masks())[0])


def _run(env, policy, seed, max_steps=200):
    """(observations, rewards, infos) of one episode."""
    obs, info = env.reset(seed=seed)
    out = [(obs, None, info)]
    for _ in range(max_steps):
        obs, r, term, trunc, info = env.step(policy(env))
        assert isinstance(r, float) and type(term) is bool and type(trunc) is bool
        out.append((obs, r, info))
        if term or trunc:
            break
    return out


def _same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and np.array_equal(a, b)
    return a == b


@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_registered_ids_make_and_pass_gymnasiums_checker(env_id):
    """Each id is made through gymnasium.make (module prefix too) and passes check_env."""
    from gymnasium.utils.env_checker import check_env

    env = gym.make(f"brlv_gym:{env_id}")
    assert env.spec.id == env_id and env.spec.max_episode_steps > 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_sb3_checker_passes(env_id):
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_checker import check_env

    env = gym.make(env_id)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, warn=True)
    env.close()


def test_first_valid_slot_reproduces_the_greedy_planner():
    """Slot 0 at every step gives the plain planner's plan: same states, same backtracks."""
    env = ClimbEnv(**LADDER)
    traj = _run(env, _first_valid, seed=0)
    scene = make_scene("step_ladder", base_distance=0.15)
    ref = plan(scene, load_robot("talos", 1.0), config=LADDER["sequencer"])
    info = traj[-1][2]
    assert info["backtracks"] == ref.stats.backtracks and info["backtracks"] > 0
    got = env.unwrapped.session.result()
    assert got.reason == ref.reason
    assert len(got.partial.states) == len(ref.partial.states) >= 10
    for a, b in zip(got.partial.states, ref.partial.states, strict=True):
        assert a.phase == b.phase and np.array_equal(a.q, b.q)
        assert [c.label for c in a.contacts] == [c.label for c in b.contacts]
    assert info["optimizer_calls"] == ref.stats.optimizer_calls
    assert [t.candidate for t in got.stats.transitions] == [
        t.candidate for t in ref.stats.transitions
    ]


def test_same_seed_same_episode_and_different_walls():
    """Two instances, same seed, same random valid actions: identical obs, rewards, infos."""

    def policy_from(seed):
        rng = np.random.default_rng(seed)
        return lambda env: int(rng.choice(np.flatnonzero(env.unwrapped.action_masks())))

    a = _run(ClimbEnv(**LADDER), policy_from(3), seed=7)
    b = _run(ClimbEnv(**LADDER), policy_from(3), seed=7)
    assert len(a) == len(b) > 3
    for (oa, ra, ia), (ob, rb, ib) in zip(a, b, strict=True):
        assert _same(oa, ob) and ra == rb and _same(ia, ib)
    walls = ClimbEnv(scene="rock_wall")
    _, i0 = walls.reset(seed=1)
    w0 = [c.position.tolist() for c in walls.scene.candidates]
    _, i1 = walls.reset(seed=2)
    assert i0["scene_seed"] != i1["scene_seed"]
    assert w0 != [c.position.tolist() for c in walls.scene.candidates]
    walls.reset(options={"scene_seed": i0["scene_seed"]})
    assert w0 == [c.position.tolist() for c in walls.scene.candidates]


def test_masked_and_failing_actions_do_not_corrupt_the_state():
    """A masked slot is a penalised no-op; an infeasible reach closes only that candidate."""
    env = ClimbEnv(**LADDER)
    obs, _ = env.reset(seed=0)
    s = env.session
    states0 = s.states
    d0 = s.decision
    mask = env.action_masks()
    assert mask.any()
    if not mask.all():
        masked = int(np.flatnonzero(~mask)[0])
        obs2, r, term, trunc, info = env.step(masked)
        assert info["invalid_action"] and r == env.weights["failed"] and not (term or trunc)
        assert _same(obs, obs2) and s.states == states0 and s.decision == d0
    # step until a reach fails: the committed states must stay as they were
    for _ in range(60):
        before = s.states
        n_alt = len(s.decision.alternatives) if s.decision else 0
        _, r, term, trunc, info = env.step(_first_valid(env))
        if not info["reached"] and not info["invalid_action"] and info["backtracks"] == 0:
            assert s.states == before and math.isclose(info["reward_failed"], -0.1)
            assert s.decision is None or len(s.decision.alternatives) <= n_alt
            break
        if term or trunc:
            pytest.fail("no failed attempt without backtrack in this episode")


@pytest.mark.parametrize(
    "action", [-1, 8, 100, 1.5, "2", None, True, np.array([1, 2]), np.float32(0.0)]
)
def test_actions_outside_the_space_raise_value_error(action):
    env = ClimbEnv(scene="car_entry")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(action)


def test_numpy_integer_actions_are_accepted():
    env = ClimbEnv(scene="car_entry")
    env.reset(seed=0)
    for a in (np.int64(0), np.array(0), np.array([0])):
        env.step(a)


@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_random_actions_never_crash_and_stay_in_the_space(env_id):
    """Uniform actions over all K slots (masked ones included), resetting at episode ends."""
    env = gym.make(env_id)
    space = env.observation_space
    env.action_space.seed(0)
    obs, _ = env.reset(seed=0)
    for _ in range(FUZZ_STEPS):
        mask = env.unwrapped.action_masks()
        assert mask.dtype == bool and mask.any()
        obs, r, term, trunc, info = env.step(env.action_space.sample())
        assert space.contains(obs) and all(np.all(np.isfinite(v)) for v in obs.values())
        assert math.isfinite(r) and 0.0 <= info["brlv_max"] <= 1.0 + 1e-6
        if term or trunc:
            obs, _ = env.reset()
    env.close()


def test_reward_terms_add_up_and_are_in_info():
    env = ClimbEnv(**LADDER)
    traj = _run(env, _first_valid, seed=0)
    keys = [f"reward_{k}" for k in ("progress", "safety", "failed", "backtrack", "terminal")]
    for _, r, info in traj[1:]:
        assert math.isclose(r, sum(info[k] for k in keys), abs_tol=1e-12)
    committed = [i for _, _, i in traj[1:] if i["reached"]]
    assert committed and all(i["reward_safety"] >= 0 for i in committed)
    heights = [i["height"] for _, _, i in traj]
    prog = sum(i["reward_progress"] for _, _, i in traj[1:])
    assert math.isclose(prog, heights[-1] - heights[0], abs_tol=1e-9)


def test_save_plan_mid_episode_round_trips(tmp_path):
    env = ClimbEnv(**LADDER)
    env.reset(seed=0)
    while env.session.transitions < 2 and not env.session.done:
        env.step(_first_valid(env))
    path = env.save_plan(tmp_path / "episode.json")
    p = load_plan(path)
    assert len(p.states) == len(env.session.states) == 1 + 3 * env.session.transitions
    for a, b in zip(p.states, env.session.states, strict=True):
        assert np.allclose(a.q, b.q) and a.phase == b.phase


def test_vector_envs_with_masks():
    """SyncVectorEnv steps; SB3's SubprocVecEnv gives the masks through env_method."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.vec_env import SubprocVecEnv

    venv = gym.vector.SyncVectorEnv([lambda: gym.make("brlv_gym/CarEntry-v0")] * 2)
    obs, _ = venv.reset(seed=[0, 1])
    obs, r, term, _, _ = venv.step(np.zeros(2, dtype=np.int64))
    assert term.dtype == bool
    assert r.shape == (2,) and obs["candidates"].shape[0] == 2
    venv.close()
    sub = SubprocVecEnv([lambda: gym.make("brlv_gym/CarEntry-v0")] * 2, start_method="fork")
    sub.seed(0)
    sub.reset()
    masks = np.stack(sub.env_method("action_masks"))
    assert masks.shape == (2, 8) and masks.any(axis=1).all()
    sub.step(np.array([int(np.flatnonzero(m)[0]) for m in masks]))
    sub.close()


def test_rgb_array_render():
    env = ClimbEnv(scene="car_entry", render_mode="rgb_array", render_size=(64, 48))
    env.reset(seed=0)
    img = env.render()
    assert img.shape == (48, 64, 3) and img.dtype == np.uint8 and img.std() > 0
    env.close()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"scene": "moon"}, "unknown scene"),
        ({"execute": "mujoco"}, "execute"),
        ({"render_mode": "ansi"}, "render_mode"),
        ({"n_slots": 0}, "n_slots"),
        ({"failed_attempt_cost": 1.0}, "failed_attempt_cost"),
        ({"safety_weight": math.nan}, "safety_weight"),
    ],
)
def test_bad_constructor_arguments_name_the_field(kwargs, match):
    with pytest.raises(ValueError, match=match):
        ClimbEnv(**kwargs)


def test_unknown_robot_lists_the_valid_ones():
    with pytest.raises(Exception, match="talos"):
        ClimbEnv(scene="car_entry", robot="atlas")


def test_package_registers_on_import():
    assert set(ENV_IDS) <= set(gym.registry) and brlv_gym.__version__


def test_pybullet_execution_of_each_committed_transition():
    """execute="pybullet": a committed transition's 3 segments run in PyBullet; a failed
    execution terminates the episode with the fall cost, a successful one does not."""
    env = ClimbEnv(**LADDER, execute="pybullet")
    env.reset(seed=0)
    for _ in range(20):
        _, _, term, trunc, info = env.step(_first_valid(env))
        if info["reached"] or term or trunc:
            break
    assert info["reached"], info["reason"]
    segs = env.execution
    assert 1 <= len(segs) <= 3 and all(s.limb == "right_hand" for s in segs)
    assert info["executed"] == all(s.success for s in segs)
    if info["executed"]:
        assert len(segs) == 3 and not term and info["reward_terminal"] == 0.0
        for s in segs:  # what "success" means, checked on the measurements themselves
            assert max(s.report.max_slip.values()) < 0.02 and not s.report.fall
    else:
        assert term and info["reward_terminal"] == env.weights["fall"]
        assert env.action_masks().any()
        _, r, term2, _, info2 = env.step(0)  # stepping on after the end changes nothing
        assert term2 and r == 0.0 and info2["transitions"] == info["transitions"]


def test_sequencer_as_plain_data():
    """gym.make(..., sequencer={...}) builds the SequencerConfig; unknown fields are named."""
    order = ["right_hand", "left_hand", "right_foot", "left_foot"]
    env = gym.make("brlv_gym/CarEntry-v0", sequencer={"max_backtracks": 3, "limb_order": order})
    cfg = env.unwrapped.sequencer
    assert cfg.max_backtracks == 3 and cfg.max_time == math.inf
    assert cfg.limb_order == tuple(order)
    with pytest.raises(ValueError, match="max_backtrack"):
        ClimbEnv(scene="car_entry", sequencer={"max_backtrack": 3})
