"""Tests of the greedy contact-state selector (paper, Eq. 8) and its filters."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin
import pytest
from conftest import stance_at

from planner.optimizer import com_step
from planner.selector import (
    GreedySelector,
    SeededSelector,
    SelectionContext,
    brlv_wrenches,
    limb_position,
    total_wrench,
)
from planner.state import RobotState
from planner.statics import optimize_brlv


@dataclass(frozen=True)
class Cand:
    name: str
    position: np.ndarray
    rotation: np.ndarray
    kind: str = "test"
    variant: str = ""


def _rot(normal) -> np.ndarray:
    z = np.asarray(normal, float) / np.linalg.norm(normal)
    x = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = x - (x @ z) * z
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


@pytest.fixture(scope="module")
def standing(talos):
    q = np.array(talos.q_reference)
    contacts = tuple(
        replace(c, label=name)
        for c, name in zip(
            stance_at(talos, q, ["right_foot", "left_foot"]),
            ("floor/right", "floor/left"),
            strict=True,
        )
    )
    sol = optimize_brlv(talos, q, contacts, "daqp")
    com = pin.centerOfMass(talos.model, talos.model.createData(), q).copy()
    state = RobotState(
        "initial", None, q, com, contacts, sol.wrenches, sol.tau, sol.brlv, sol.feasible
    )
    return state, sol


def _ctx(talos, d=(0.0, 0.0, 1.0)):
    return SelectionContext(talos, np.array(d))


def test_b_and_c_are_exact(talos, standing):
    """b = d^T (x_new - x_now) and c = -|x_new - x_now| for the limb's current position."""
    state, _ = standing
    x_now = limb_position(talos, state.q, "right_hand")
    x_new = x_now + np.array([0.1, -0.05, 0.2])
    d = np.array([0.6, 0.0, 0.8])
    sel = GreedySelector(alpha=1.4, beta=1.0)
    (r,) = sel.evaluate(state, "right_hand", [Cand("h", x_new, _rot([-1, 0, 0]))], _ctx(talos, d))
    assert r.b == pytest.approx(d @ (x_new - x_now), abs=1e-12)
    assert r.c == pytest.approx(-np.linalg.norm(x_new - x_now), abs=1e-12)
    assert r.score == pytest.approx(r.a + 1.4 * r.b + 1.0 * r.c, abs=1e-12)


def test_a_is_the_grasp_matrix_projection_and_flips_with_the_normal(talos, standing):
    """a = [n; x x n]^T G F_BRLV; the candidate whose normal opposes G F_BRLV scores lower."""
    state, _ = standing
    F = brlv_wrenches(talos, state, gamma=1.0)
    # grasp matrix of Eq. 1, built explicitly: world wrench at the origin of contact wrenches
    blocks = []
    for c in state.contacts:
        R, x = c.rotation, c.position
        X = np.array([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
        blocks.append(np.block([[R, np.zeros((3, 3))], [X @ R, R]]))
    W = np.hstack(blocks) @ F.reshape(-1)
    np.testing.assert_allclose(total_wrench(state, F), W, atol=1e-12)
    n = W[:3] / np.linalg.norm(W[:3])
    x = limb_position(talos, state.q, "right_hand") + [0.2, 0.0, 0.1]
    along, against = Cand("along", x, _rot(n)), Cand("against", x, _rot(-n))
    ra, rb = GreedySelector().evaluate(state, "right_hand", [along, against], _ctx(talos))
    assert ra.a == pytest.approx(n @ W[:3] + np.cross(x, n) @ W[3:], rel=1e-9)
    assert ra.a == pytest.approx(-rb.a, rel=1e-9)
    assert rb.score < ra.score


def test_arm_alignment_is_the_cosine_to_the_shoulder_and_off_by_default(talos, standing):
    """e = n^T (x_root - x_new) / |x_root - x_new| for hands (0 for feet); L gains delta e."""
    state, _ = standing
    model, data = talos.model, talos.model.createData()
    pin.forwardKinematics(model, data, state.q)
    root = data.oMi[model.getJointId(talos.limb("right_hand").own_joints[0])].translation
    x = root + np.array([0.4, 0.0, -0.3])  # 0.5 m from the shoulder, 3-4-5 triangle
    up = Cand("up", x, _rot([-0.6, 0.0, 0.8]))  # e = (0.6 * 0.4 + 0.8 * 0.3) / 0.5 = 0.96
    front = Cand("front", x, _rot([-1.0, 0.0, 0.0]))  # e = 0.4 / 0.5 = 0.8
    down = Cand("down", x, _rot([0.0, 0.0, -1.0]))  # e = -0.3 / 0.5 = -0.6
    off = GreedySelector(alpha=1.5, beta=10.0)
    on = replace(off, arm_alignment=5.0)
    r_off = off.evaluate(state, "right_hand", [up, front, down], _ctx(talos))
    r_on = on.evaluate(state, "right_hand", [up, front, down], _ctx(talos))
    for r0, r1, e in zip(r_off, r_on, (0.96, 0.8, -0.6), strict=True):
        assert r1.e == pytest.approx(e, abs=1e-12) and r0.e == pytest.approx(e, abs=1e-12)
        assert r0.score == pytest.approx(r0.a + 1.5 * r0.b + 10.0 * r0.c, abs=1e-12)
        assert r1.score == pytest.approx(r0.score + 5.0 * e, abs=1e-12)
    foot_x = limb_position(talos, state.q, "right_foot") + np.array([0.2, 0.0, 0.1])
    (rf,) = on.evaluate(state, "right_foot", [Cand("f", foot_x, _rot([0, 0, 1]))], _ctx(talos))
    assert rf.e == 0.0
    assert rf.score == pytest.approx(rf.a + 1.5 * rf.b + 10.0 * rf.c, abs=1e-12)


def test_brlv_wrenches_match_the_com_step(talos, standing):
    """com_step (Eq. 6-7) equals gain * (-W_ny, W_nx) of G(-F_BRLV) about the CoM."""
    state, sol = standing
    W = total_wrench(state, -brlv_wrenches(talos, state, 1.0), point=state.com)
    step = com_step(talos, sol, state.com, gamma=1.0, gain=0.02)
    np.testing.assert_allclose(step, 0.02 * np.array([-W[4], W[3], 0.0]), atol=1e-12)


def test_filters_reject_far_upside_down_high_behind_and_used(talos, standing):
    """Far, upside-down, above-knee, behind, and already-used candidates are rejected."""
    state, _ = standing
    foot = limb_position(talos, state.q, "right_foot")
    up = _rot([0, 0, 1])
    cands = [
        Cand("ok", foot + [0.25, 0.0, 0.1], up),
        Cand("far", foot + [3.0, 0.0, 0.1], up),
        Cand("upside_down", foot + [0.25, 0.0, 0.1], _rot([0, 0, -1])),
        Cand("tilted_60", foot + [0.25, 0.0, 0.1], _rot([np.sin(1.05), 0, np.cos(1.05)])),
        Cand("above_knee", foot + [0.25, 0.0, 0.6], up),
        Cand("behind", foot + [0.2, 0.0, -0.1], up),
        Cand("floor/right", foot, up),
        Cand("floor/left", foot + [0.2, 0.0, 0.05], up),
    ]
    got = {
        r.name: r.rejected
        for r in GreedySelector().evaluate(state, "right_foot", cands, _ctx(talos))
    }
    assert got["ok"] is None
    assert got["far"] == "out of reach"
    assert got["upside_down"] == got["tilted_60"] == "foot normal too far from vertical"
    assert got["above_knee"] == "above the knee"
    assert got["behind"] == "behind along the target direction"
    assert got["floor/right"] == "the limb's current contact"
    assert got["floor/left"] == "used by another limb"
    ranked = GreedySelector().rank(state, "right_foot", cands, _ctx(talos))
    assert [r.name for r in ranked] == ["ok"]


def test_rank_is_sorted_and_excludes_tried(talos, standing):
    """rank returns accepted candidates by decreasing L, without the excluded names."""
    state, _ = standing
    hand = limb_position(talos, state.q, "left_hand")
    cands = [Cand(f"c{i}", hand + [0.1, 0.0, 0.05 * i], _rot([-1, 0, 0])) for i in range(5)]
    ctx = SelectionContext(talos, np.array([0.0, 0, 1]), excluded=frozenset({"c4"}))
    ranked = GreedySelector().rank(state, "left_hand", cands, ctx)
    assert [r.name for r in ranked] == ["c3", "c2", "c1", "c0"]
    scores = [r.score for r in ranked]
    assert scores == sorted(scores, reverse=True)


def test_seeded_selector_puts_the_policy_choice_first(talos, standing):
    """seed mode: the policy's top choice first, then the greedy order without it."""
    state, _ = standing
    hand = limb_position(talos, state.q, "left_hand")
    cands = [Cand(f"c{i}", hand + [0.1, 0.0, 0.05 * i], _rot([-1, 0, 0])) for i in range(4)]

    class Last:
        def rank(self, state, limb, candidates, context):
            return GreedySelector().rank(state, limb, candidates, context)[::-1]

    seeded = SeededSelector(Last(), GreedySelector())
    names = [r.name for r in seeded.rank(state, "left_hand", cands, _ctx(talos))]
    assert names == ["c0", "c3", "c2", "c1"]


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_limb_points_and_cached_knee_equal_the_uncached_ones_bit_for_bit(name, talos, g1):
    """The selector's one forward kinematics per evaluation (``_limb_points``) and the
    per-robot knee cache give exactly :func:`limb_position`, ``_joint_positions`` and the
    uncached knee search, at random configurations, for every limb."""
    from planner.selector import _joint_positions, _knee_joint, _limb_points, knee_joint

    robot = talos if name == "talos" else g1
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.array(robot.q_reference)
        q[7:] += rng.normal(0.0, 0.3, len(q) - 7)
        for limb in ("left_hand", "right_hand", "left_foot", "right_foot"):
            lb = robot.limb(limb)
            knee = knee_joint(robot, limb) if lb.kind == "foot" else None
            x_now, first, knee_z = _limb_points(robot, q, limb, knee)
            assert x_now.tobytes() == limb_position(robot, q, limb).tobytes()
            assert first.tobytes() == _joint_positions(robot, q, lb.own_joints[:1])[0].tobytes()
            if knee is None:
                assert knee_z is None
            else:
                assert knee == _knee_joint(robot, limb)
                assert knee_z == _joint_positions(robot, q, [knee])[0][2]
