"""Agents: baselines, learned selector (replace / seed), safe policy files."""

from __future__ import annotations

import os

import numpy as np
import pytest
import torch

from agents import GreedyAgent, RandomAgent, RandomSelector
from agents.envs import SceneSeeds, make_env, sequencer_from_data
from agents.learned import LearnedSelector
from agents.policy_io import PolicyLoadError, load_policy, load_weights, save_policy
from planner.selector import SelectionContext
from planner.sequencer import PlannerSession, SequencerConfig, default_selector
from scenes import make_scene

ENV_ID = "brlv_gym/RockWall-v0"
ENV_KWARGS = {"torque_scale": 1.0, "sequencer": {"max_backtracks": 3, "max_states": 30}}
WALL = 10001
PREFERRED = 3  # the slot the hand-made policy prefers


@pytest.fixture(scope="module")
def env():
    e = make_env(ENV_ID, ENV_KWARGS)
    yield e
    e.close()


@pytest.fixture(scope="module")
def policy_dir(env, tmp_path_factory):
    """A MaskablePPO policy whose logits prefer slot ``PREFERRED`` whatever the observation."""
    from sb3_contrib import MaskablePPO

    model = MaskablePPO("MultiInputPolicy", env, n_steps=16, batch_size=16, seed=0)
    with torch.no_grad():
        model.policy.action_net.weight.zero_()
        model.policy.action_net.bias.zero_()
        model.policy.action_net.bias[PREFERRED] = 5.0
    return save_policy(model, tmp_path_factory.mktemp("policy") / "p", {"env_id": ENV_ID})


@pytest.fixture(scope="module")
def session_at_first_decision(env, policy_dir):
    """A planner session with the learned selector, stopped at its first decision."""
    u = env.unwrapped
    sel = LearnedSelector(policy_dir, "replace")
    scene = make_scene("rock_wall", seed=WALL)
    s = PlannerSession(scene, u.robot, selector=sel, config=u.sequencer)
    s.start()
    assert s.decision is not None
    return s, sel


def test_sequencer_config_from_json_data():
    """Sequencer budgets given as plain data build a SequencerConfig (no time budget)."""
    cfg = sequencer_from_data({"max_backtracks": 3, "optimizer": {"max_iterations": 7}})
    assert isinstance(cfg, SequencerConfig)
    assert cfg.max_backtracks == 3 and cfg.optimizer.max_iterations == 7
    assert cfg.max_time == float("inf")
    with pytest.raises(ValueError, match="max_bactracks"):
        sequencer_from_data({"max_bactracks": 3})


def test_scene_seeds_draws_training_walls_and_cycles_held_out_ones(env):
    """Training walls come from the training range; held-out walls repeat after rewind()."""
    base = env.env  # the gym.make env under SceneSeeds
    train = SceneSeeds(base, range(5, 8))
    got = {train.reset(seed=i)[1]["scene_seed"] for i in range(6)}
    assert got <= {5, 6, 7}
    held = SceneSeeds(base, [20000, 20001], cycle=True)
    first = [held.reset()[1]["scene_seed"] for _ in range(3)]
    held.rewind()
    assert first == [20000, 20001, 20000] and held.reset()[1]["scene_seed"] == 20000


def test_greedy_agent_takes_slot_zero_and_agrees_with_eq8_features(env):
    """Slot 0 is the greedy choice; recomputing L from the slot features picks it too."""
    obs, _ = env.reset(options={"scene_seed": WALL})
    mask = env.unwrapped.action_masks()
    assert int(GreedyAgent().predict(obs, action_masks=mask)[0]) == 0
    feat = GreedyAgent(from_features=True)
    L = feat.scores(obs, mask)
    assert int(feat.predict(obs, action_masks=mask)[0]) == int(np.argmax(L)) == 0
    assert np.all(np.diff(L[mask]) <= 1e-4)  # the slots are in decreasing L


def test_random_agent_is_seeded_and_uniform_over_valid_slots():
    """Same seed, same choices; only valid slots; every valid slot is drawn."""
    obs = {"candidates": np.zeros(8 * 17, np.float32)}
    mask = np.array([1, 1, 0, 1, 0, 0, 0, 0], bool)
    r1, r2 = RandomAgent(7), RandomAgent(7)
    s1 = [int(r1.predict(obs, action_masks=mask)[0]) for _ in range(60)]
    s2 = [int(r2.predict(obs, action_masks=mask)[0]) for _ in range(60)]
    assert s1 == s2 and set(s1) == {0, 1, 3}


def test_policy_directory_round_trip(policy_dir, env):
    """A saved policy reloads (weights only) and prefers the slot it was built to prefer."""
    p = load_policy(policy_dir)
    obs, _ = env.reset(options={"scene_seed": WALL})
    mask = env.unwrapped.action_masks()
    assert p.algo == "MaskablePPO" and p.n_slots == 8
    assert int(p.predict(obs, action_masks=mask)[0]) == PREFERRED
    masked = mask.copy()
    masked[PREFERRED] = False
    assert np.isneginf(p.scores(obs, masked)[PREFERRED])


class _Payload:
    """Unpickling this object creates a marker file (what a malicious policy would do)."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


# torch warns that the evil file's pickle protocol is not its default: expected here
@pytest.mark.filterwarnings("ignore:Detected pickle protocol:UserWarning")
def test_policy_file_with_pickled_payload_is_refused_unexecuted(policy_dir, tmp_path):
    """A policy.pth carrying a pickled callable is refused and its payload never runs."""
    marker = tmp_path / "pwned"
    evil = tmp_path / "evil"
    evil.mkdir()
    (evil / "policy.json").write_text((policy_dir / "policy.json").read_text())
    state = dict(torch.load(policy_dir / "policy.pth", weights_only=True))
    state["payload"] = _Payload(marker)
    torch.save(state, evil / "policy.pth")
    with pytest.raises(PolicyLoadError, match="refused"):
        load_policy(evil)
    with pytest.raises(PolicyLoadError, match="refused"):
        load_weights(evil / "policy.pth")
    with pytest.raises(PolicyLoadError, match="refused"):
        LearnedSelector(evil)
    assert not marker.exists()
    # the same payload as a plain (non-torch) pickle file is refused as well
    import pickle

    (evil / "policy.pth").write_bytes(pickle.dumps(_Payload(marker)))
    with pytest.raises(PolicyLoadError):
        load_policy(evil)
    assert not marker.exists()


def test_policy_json_cannot_name_arbitrary_classes(policy_dir, tmp_path):
    """The algorithm and activation come from fixed tables, not from names in the file."""
    import json

    meta = json.loads((policy_dir / "policy.json").read_text())
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "policy.pth").write_bytes((policy_dir / "policy.pth").read_bytes())
    for field, value in (("algo", "os.system"), ("policy_kwargs", {"activation_fn": "os.system"})):
        (bad / "policy.json").write_text(json.dumps({**meta, field: value}))
        with pytest.raises(PolicyLoadError):
            load_policy(bad)


def test_learned_selector_observation_equals_the_env_observation(env, session_at_first_decision):
    """At the first decision the selector sees exactly what the env shows after reset."""
    obs, _ = env.reset(options={"scene_seed": WALL})
    s, sel = session_at_first_decision
    d = s.decision
    ctx = SelectionContext(
        robot=s.robot,
        target_direction=s.target_direction,
        excluded=frozenset(d.tried) | {""},
        transition=d.transition,
        scene_name=s.scene.name,
        session=s,
    )
    greedy = default_selector(s.scene, s.config)
    ranked = greedy.rank(d.remove, d.limb, s.candidates_for(d.limb), ctx)
    mine = sel.observation(d.remove, d.limb, ranked, ctx)
    for key, value in obs.items():
        np.testing.assert_array_equal(mine[key], value, err_msg=key)


def test_learned_selector_replace_and_seed_orders(env, policy_dir, session_at_first_decision):
    """replace: the policy's order first; seed: its top choice, then the greedy order."""
    s, _ = session_at_first_decision
    d = s.decision
    cands = s.scene.candidates_for(d.limb)
    greedy = default_selector(s.scene, s.config)

    def ctx(excluded):
        return SelectionContext(
            robot=s.robot,
            target_direction=s.target_direction,
            excluded=frozenset(excluded),
            transition=d.transition,
            scene_name=s.scene.name,
            session=s,
        )

    g = [r.name for r in greedy.rank(d.remove, d.limb, cands, ctx({""}))]
    assert len(g) > PREFERRED + 1
    seeded = LearnedSelector(policy_dir, "seed")
    got = [r.name for r in seeded.rank(d.remove, d.limb, cands, ctx({""}))]
    assert got == [g[PREFERRED], *g[:PREFERRED], *g[PREFERRED + 1 :]]
    replaced = LearnedSelector(policy_dir, "replace")
    rep = [r.name for r in replaced.rank(d.remove, d.limb, cands, ctx({""}))]
    assert rep[0] == g[PREFERRED] and sorted(rep) == sorted(g)
    # once a candidate was tried at this transition, seed mode backtracks in greedy order
    tried = {"", g[PREFERRED]}
    later = [r.name for r in seeded.rank(d.remove, d.limb, cands, ctx(tried))]
    assert later == [n for n in g if n != g[PREFERRED]]


def test_random_selector_permutes_the_first_k_greedy_candidates(session_at_first_decision):
    """The random selector keeps the greedy set, shuffles its first K, and is seeded."""
    s, _ = session_at_first_decision
    d = s.decision
    greedy = default_selector(s.scene, s.config)
    c = SelectionContext(
        robot=s.robot, target_direction=s.target_direction, excluded=frozenset({""}), session=s
    )
    cands = s.scene.candidates_for(d.limb)
    g = [r.name for r in greedy.rank(d.remove, d.limb, cands, c)]
    a = [r.name for r in RandomSelector(greedy, 8, seed=1).rank(d.remove, d.limb, cands, c)]
    b = [r.name for r in RandomSelector(greedy, 8, seed=1).rank(d.remove, d.limb, cands, c)]
    assert a == b and sorted(a[:8]) == sorted(g[:8]) and a[8:] == g[8:]
