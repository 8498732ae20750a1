"""Key pose connection: swing paths, whole-body paths, the dynamic wrench QP and timing."""

from __future__ import annotations

import itertools
from functools import cache

import numpy as np
import pinocchio as pin
import pytest

from planner.collision import CollisionChecker
from planner.connector import (
    FOOT_FRICTION_SCALE,
    connect,
    dynamic_wrenches,
    moving_average,
    phase,
    plot_knee_torques,
    time_trajectory,
    timing_window,
    torque_peaks,
)
from planner.demos import first_step_key_poses
from planner.exceptions import InvalidInput
from planner.robot import GRAVITY, load_robot
from planner.sequencer import SequencerConfig, plan
from planner.statics import optimize_brlv
from scenes import make_scene


def climb_step_key_poses(rung: int = 6):
    """Talos's first climbing step (see :func:`planner.demos.first_step_key_poses`)."""
    return first_step_key_poses(rung)


@cache
def paths():
    """Whole-body paths of the three transitions (remove, swing, suspend)."""
    scene, robot, states = climb_step_key_poses()
    return tuple(connect(robot, a, b, scene.bodies) for a, b in itertools.pairwise(states))


def test_key_poses_are_feasible():
    """The hand-built climbing step has four feasible key poses."""
    _, _, states = climb_step_key_poses()
    assert all(s.feasible for s in states)


def test_phase_has_zero_end_derivatives():
    """The quintic time law goes from 0 to 1 with zero velocity and acceleration at both ends."""
    s, ds, dds = phase(np.array([0.0, 1.0]))
    np.testing.assert_allclose(s, [0.0, 1.0])
    np.testing.assert_allclose(ds, 0.0, atol=1e-12)
    np.testing.assert_allclose(dds, 0.0, atol=1e-12)


def test_swing_has_zero_end_velocity_and_acceleration():
    """The swing frame starts and stops with zero velocity and acceleration (finite differences)."""
    swing = paths()[1].swing
    h = 1e-4
    for s0, sign in ((0.0, 1.0), (1.0, -1.0)):
        p0, p1, p2 = (swing.pose(s0 + sign * k * h)[0] for k in range(3))
        assert np.linalg.norm((p1 - p0) / h) < 1e-6
        assert np.linalg.norm((p2 - 2 * p1 + p0) / h**2) < 1e-2
        R0, R1 = swing.pose(s0)[1], swing.pose(s0 + sign * h)[1]
        assert np.linalg.norm(pin.log3(R0.T @ R1)) / h < 1e-6


def test_swing_passes_through_start_approach_and_end():
    """The swing path keeps the start and end poses and passes 5 cm off the target surface."""
    _, robot, states = climb_step_key_poses()
    swing = paths()[1].swing
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, states[1].q)
    start = data.oMf[robot.limb("right_foot").frame_id]
    target = states[2].contact("right_foot")
    np.testing.assert_allclose(swing.pose(0.0)[0], start.translation, atol=1e-9)
    np.testing.assert_allclose(swing.pose(0.0)[1], start.rotation, atol=1e-9)
    np.testing.assert_allclose(swing.pose(1.0)[0], target.position, atol=1e-9)
    np.testing.assert_allclose(swing.pose(1.0)[1], target.rotation, atol=1e-9)
    np.testing.assert_allclose(swing.position(swing.knots[3]), swing.approach_point, atol=1e-9)
    assert (swing.approach_point - target.position) @ target.normal == pytest.approx(0.05)
    np.testing.assert_allclose(swing.rotation(swing.knots[3]), target.rotation, atol=1e-9)


def test_via_points_and_trajectory_are_clear_of_the_bodies():
    """Via points keep the margin and the sampled whole-body swing does not penetrate the bodies."""
    scene, robot, _ = climb_step_key_poses()
    path = paths()[1]
    assert min(path.swing.via_clearance) >= 0.03 - 1e-6
    checker = CollisionChecker(robot, scene.bodies)
    support = {c.limb: range(len(scene.bodies)) for c in path.contacts}
    for sigma in np.linspace(0.1, 0.75, 14):
        clearance = checker.min_clearance(path.q(sigma), support, self_collision=False)
        assert clearance.value > -2e-3, (sigma, clearance)


def test_whole_body_path_keeps_key_poses_and_contacts():
    """The joint path starts and ends on the key poses and keeps the support contacts."""
    _, robot, states = climb_step_key_poses()
    path = paths()[1]
    np.testing.assert_allclose(path.q(0.0), states[1].q, atol=1e-9)
    np.testing.assert_allclose(path.q(1.0), states[2].q, atol=1e-9)
    assert path.max_contact_error < 0.03
    data = robot.model.createData()
    for sigma in (0.25, 0.5, 0.75):
        pin.framesForwardKinematics(robot.model, data, path.q(sigma))
        for c in path.contacts:
            err = np.linalg.norm(data.oMf[robot.limb(c.limb).frame_id].translation - c.position)
            assert err < 5e-3, (sigma, c.limb, err)


def test_dynamic_wrench_qp_reproduces_rnea():
    """Wrenches and torques of the dynamic QP satisfy the equation of motion (RNEA and ABA)."""
    _, robot, _ = climb_step_key_poses()
    path = paths()[0]
    tr = time_trajectory(robot, path, 1.0, samples=21)
    i = 7
    assert np.linalg.norm(tr.ddq[i]) > 0.05
    sol = dynamic_wrenches(robot, tr.q[i], tr.dq[i], tr.ddq[i], path.contacts)
    model = robot.model
    data = model.createData()
    b = pin.rnea(model, data, tr.q[i], tr.dq[i], tr.ddq[i])
    JT = sol.qp.jacobians.transpose(2, 0, 1).reshape(model.nv, -1)
    F = sol.wrenches.reshape(-1)
    residual = b - JT @ F
    assert np.max(np.abs(residual[:6])) < 1e-6 * robot.mass * GRAVITY
    np.testing.assert_allclose(residual[6:], sol.tau, atol=1e-6)
    tau_gen = np.concatenate([np.zeros(6), sol.tau]) + JT @ F
    ddq = pin.aba(model, data, tr.q[i], tr.dq[i], tau_gen)
    np.testing.assert_allclose(ddq, tr.ddq[i], atol=1e-6)


def test_dynamic_qp_at_rest_is_the_static_qp():
    """With zero velocity and acceleration the dynamic QP gives the static QP's wrenches."""
    _, robot, states = climb_step_key_poses()
    s = states[0]
    zero = np.zeros(robot.model.nv)
    dyn = dynamic_wrenches(robot, s.q, zero, zero, s.contacts)
    stat = optimize_brlv(robot, s.q, s.contacts)
    np.testing.assert_allclose(dyn.wrenches, stat.wrenches, atol=1e-5)


def test_moving_average_of_constant_and_short_signals():
    """A constant averages to itself; a signal shorter than the window to its mean."""
    t = np.linspace(0.0, 5.0, 501)
    _, avg = moving_average(t, np.full((501, 2), 3.0))
    np.testing.assert_allclose(avg, 3.0)
    t = np.linspace(0.0, 1.0, 101)
    ta, avg = moving_average(t, t)
    assert ta.shape == (1,) and avg[0] == pytest.approx(0.5)
    _, avg = moving_average(t, t, hold=2.0)  # 2 s at 0, the ramp, 2 s at 1: window 3 s
    assert avg.max() > 0.5 and avg.min() < 0.5


def test_timing_window_fast_instantaneous_slow_average():
    """A too fast swing violates the instantaneous limit, a too slow one the 3 s average
    (paper, Section IV-B), with a feasible window between."""
    _, robot, _ = climb_step_key_poses()
    path = paths()[1]  # remove -> reach: the right foot swings onto step 1
    fast = torque_peaks(robot, time_trajectory(robot, path, 0.3, samples=41))
    assert fast.instantaneous > 1.0
    timing = timing_window(robot, path, (0.3, 1.0, 2.0, 5.0, 10.0), samples=41, bisections=3)
    assert timing.feasible and 0.3 < timing.t_min < timing.t_max < 10.0
    assert timing.limit_below == "instantaneous"
    assert timing.limit_above == "average"
    for p in timing.peaks:
        assert p.feasible == (timing.t_min <= p.duration <= timing.t_max)
    slow = [p for p in timing.peaks if p.duration > timing.t_max]
    assert all(p.average > 1.0 for p in slow)


def test_sustained_timing_keeps_torques_within_tau_max_where_possible():
    """``sustained`` timing looks for wrenches within ``tau_max`` first and only where there
    are none within the instantaneous ``tau_max / 0.7``. The default BRLV QP under
    ``tau_max / 0.7`` puts this slow swing's torques above ``tau_max`` although a distribution
    within it exists at every posture, and its slow durations fail the 3 s average; with
    ``sustained`` they pass (measured on the 0.6 step ladder: a hand swing with no window
    otherwise gets one)."""
    _, robot, _ = climb_step_key_poses()
    path = paths()[1]
    default = time_trajectory(robot, path, 10.0, samples=41)
    slow = time_trajectory(robot, path, 10.0, samples=41, sustained=True)
    z = np.zeros(robot.model.nv)
    for q in slow.q[::8]:
        assert dynamic_wrenches(robot, q, z, z, path.contacts).feasible
    assert np.max(np.abs(default.tau) / robot.tau_max) > 1.0
    assert torque_peaks(robot, default).average > 1.0
    assert np.max(np.abs(slow.tau) / robot.tau_max) <= 1.0 + 1e-6
    assert torque_peaks(robot, slow).average <= 1.0 + 1e-6
    timing = timing_window(
        robot, path, (0.3, 1.0, 2.0, 5.0, 10.0), samples=41, bisections=3, sustained=True
    )
    assert timing.feasible and timing.t_max == 10.0 and timing.limit_below == "instantaneous"


def test_fast_swing_is_reported_infeasible():
    """A swing much faster than its window breaks the instantaneous or the contact limits."""
    _, robot, _ = climb_step_key_poses()
    # 0.7 s: the key poses on rail_*/6 at 0.95 m put 0.8 s exactly at the limit (1.0000)
    p = torque_peaks(robot, time_trajectory(robot, paths()[1], 0.7, samples=41))
    assert not p.feasible and p.instantaneous > 1.0


def _foot_friction_use(robot, traj) -> float:
    """Largest ``|f_t| / (s mu_xy f_z)`` [-] over the feet's samples of ``traj``, with ``s`` the
    allowed share: ``FOOT_FRICTION_SCALE`` times the foot's wrench bound ``u`` while it ramps
    (``u < 1``); samples with ``f_z < 1 N`` or ``u < 0.01`` (the 1e-3 floor) left out."""
    worst = 0.0
    for k, c in enumerate(traj.contacts):
        if robot.limb(c.limb).kind != "foot":
            continue
        W, u = traj.wrenches[:, k], np.minimum(traj.wrench_bounds[:, k], 1.0)
        keep = traj.contact_feasible & (W[:, 2] > 1.0) & (u >= 0.01)
        share = FOOT_FRICTION_SCALE * u[keep] * c.limits.mu_xy * W[keep, 2]
        worst = max(worst, float(np.max(np.hypot(W[keep, 0], W[keep, 1]) / share)))
    return worst


def test_timed_feet_stay_inside_the_scaled_coulomb_cone():
    """The executed motions ask the feet for tangential forces inside Coulomb's circular cone
    (PyBullet's), 0.8 of mu, and an unloading foot for proportionally less: checked on the
    climbing step's three transitions (a foot's remove, its swing, its loading). Eq. 3's
    per-axis bounds (the key poses') used for timing exceed that on the same paths."""
    _, robot, _ = climb_step_key_poses()
    for path in paths():
        traj = time_trajectory(robot, path, 3.0, samples=31)
        assert traj.contact_feasible.all()
        assert _foot_friction_use(robot, traj) <= 1.0 + 1e-6
    box = []
    for path in paths():
        traj = time_trajectory(
            robot, path, 3.0, samples=31, friction_cone="pyramid", friction_scale=1.0
        )
        box.append(_foot_friction_use(robot, traj))
    assert max(box) > 1.05


def test_plot_knee_torques_writes_png(tmp_path):
    """The Fig. 12 plot is written as a PNG."""
    _, robot, _ = climb_step_key_poses()
    trs = [time_trajectory(robot, paths()[0], T, samples=31) for T in (1.0, 4.0)]
    out = plot_knee_torques(robot, trs, tmp_path / "fig12.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_released_foot_is_held_while_loaded_then_lifts_to_its_end_pose():
    """A remove whose end key pose has the foot off its contact (as the sequencer's): the foot
    stays on its contact while it carries load, which is zero from ``release`` on, then
    leaves along the contact normal to the end pose (no IK target out of the leg's reach)."""
    import dataclasses

    from planner.ik import solve_ik

    scene, robot, (s0, s1, _, _) = climb_step_key_poses()
    foot = s0.contact("right_foot")
    lifted = dataclasses.replace(foot, position=foot.position + 0.05 * foot.normal)
    q1 = solve_ik(robot, [*s1.contacts, lifted], s1.com, s1.q, scene.bodies).q
    end = dataclasses.replace(s1, q=np.asarray(q1))
    path = connect(robot, s0, end, scene.bodies, release=0.5)
    assert path.lifted == ("right_foot",) and path.release == 0.5
    k = [c.limb for c in path.contacts].index("right_foot")
    assert path.wrench_bounds(0.25)[k] == pytest.approx(0.5)
    assert path.wrench_bounds(0.5)[k] == 0.0 and path.wrench_bounds(0.9)[k] == 0.0
    data = robot.model.createData()
    fid = robot.limb("right_foot").frame_id
    for sigma, target in ((0.2, foot.position), (0.45, foot.position), (1.0, lifted.position)):
        pin.framesForwardKinematics(robot.model, data, path.q(sigma))
        err = np.linalg.norm(data.oMf[fid].translation - target)
        assert err < 5e-3, (sigma, err)
    # the held contact keeps its pose (a hand's remove): no lift-off, load to the end
    held = connect(robot, s0, s1, scene.bodies)
    assert held.lifted == () and held.release == 1.0


@cache
def step_ladder_06_plan():
    """The step-ladder plan at torque scale 0.6 without the sequencer's lift-off check
    (``lift_off_check=False``, the plan ``brlv-plan --torque-scale 0.6`` returned before it):
    22 key poses, two treads, two foot removes without a static lift-off. With the check,
    the search is exhausted at 0.6 (tests/test_lift_off_check.py)."""
    scene = make_scene("step_ladder")
    robot = load_robot("talos", 0.6)
    cfg = SequencerConfig(max_backtracks=50, lift_off_check=False)
    res = plan(scene, robot, config=cfg)
    assert res.success, res.reason
    return scene, robot, res.plan.states


def _largest_joint_step(robot, path) -> float:
    qs = path.q_samples
    return max(
        float(np.abs(pin.difference(robot.model, a, b)[6:]).max())
        for a, b in itertools.pairwise(qs)
    )


def test_suspend_paths_have_no_joint_jumps():
    """Every reach -> suspend path of the 0.6 step-ladder plan moves each joint less than
    0.25 rad between two of its 21 IK samples; with the connector's former IK (warm-started
    from the previous sample alone, the IK's light damping 1e-6), a free arm jumps to the end
    key pose's IK branch (0.9-1.3 rad measured)."""
    scene, robot, states = step_ladder_06_plan()
    pairs = [(a, b) for a, b in itertools.pairwise(states) if b.phase == "suspend"]
    assert len(pairs) >= 6
    steps = [_largest_joint_step(robot, connect(robot, a, b, scene.bodies)) for a, b in pairs]
    assert max(steps) < 0.25, steps
    former = {"seeding": "forward", "ik_damping": 1e-6}
    old = [
        _largest_joint_step(robot, connect(robot, a, b, scene.bodies, **former)) for a, b in pairs
    ]
    assert max(old) > 0.8, old


def test_lift_off_scan_tells_feasible_and_infeasible_removes():
    """``lift_off``: the first step's foot remove (flat ground) and the 0.6 step-ladder plan's
    first foot remove can leave their contact within the instantaneous limits; the plan's
    right foot leaving step 1 (the left foot on step 3) has no lift-off posture with
    wrenches within the contact limits at all, so its remove has no feasible motion."""
    from planner.connector import lift_off

    scene, robot, (s0, s1, _, _) = climb_step_key_poses()
    first = lift_off(robot, s0, s1, scene.bodies)
    assert first.limb == "right_foot" and first.feasible and first.q is not None
    scene, robot, states = step_ladder_06_plan()
    removes = [
        (a, b)
        for a, b in itertools.pairwise(states)
        if b.phase == "remove" and b.target_limb.endswith("foot") and a.contact(b.target_limb)
    ]
    assert len(removes) >= 3
    assert lift_off(robot, *removes[0], scene.bodies).feasible
    last = lift_off(robot, *removes[-1], scene.bodies)
    assert not last.feasible and last.peak == np.inf and last.q is None
    with pytest.raises(InvalidInput, match="remove"):
        lift_off(robot, states[0], states[0], scene.bodies)


def test_step_ladder_hand_swings_have_a_window():
    """The first two hand swings (remove -> reach, right then left hand) of the 0.6
    step-ladder plan have a feasible duration and the left hand's path keeps its gripper out
    of the pelvis. With the former path (no
    backward pass, via points blind to the robot's trunk) neither has one: the right-hand
    swing's polished samples jitter (no wrenches within the contact limits at short
    durations), the left hand's straight line passes 11 cm through the pelvis, where the IK's
    self-collision constraints stop it off its CoM line."""
    from planner.ik import collision_checker

    scene, robot, states = step_ladder_06_plan()
    swings = [
        (a, b)
        for a, b in itertools.pairwise(states)
        if a.phase == "remove" and b.phase == "reach" and b.target_limb.endswith("hand")
    ]
    assert len(swings) >= 2
    swings = swings[:2]
    checker = collision_checker(robot, scene.bodies)
    durations = (1.0, 2.0, 3.0, 4.0, 6.0, 8.0)
    for a, b in swings:
        path = connect(robot, a, b, scene.bodies)
        assert path.ik_converged == 1.0 and path.max_com_error < 5e-3
        tw = timing_window(robot, path, durations, bisections=0)
        assert tw.feasible, (b.target_limb, tw)
        for q in path.q_samples:  # no self-penetration deeper than the IK's tolerance
            assert checker.min_clearance(q, activation=0.2).value > -0.01
    former = {"bidirectional": False, "trunk_clearance": False}
    for a, b in swings:
        path = connect(robot, a, b, scene.bodies, **former)
        assert not timing_window(robot, path, durations, bisections=0).feasible
