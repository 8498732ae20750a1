"""PyBullet execution of planned motions: holding, torque saturation, balance, landing, reports."""

from __future__ import annotations

import dataclasses
import json
from functools import cache

import numpy as np
import pinocchio as pin
from test_connector import climb_step_key_poses, paths

from planner.connector import hold_trajectory, time_trajectory, torque_peaks
from planner.executor import ComBalance, ExecutorConfig, execute, write_gif
from planner.robot import GRAVITY


@cache
def hold_report():
    scene, robot, states = climb_step_key_poses()
    return execute(robot, hold_trajectory(robot, states[0], 2.0), scene.bodies)


def test_static_hold_does_not_fall_or_slip():
    """Holding the 4-contact state for 2 s: no fall, slips < 2 cm, torques within tau_max."""
    rep = hold_report()
    assert rep.success and not rep.fall and not rep.lost_grasp, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    assert rep.peak_tau_ratio <= 1.0 + 1e-9
    assert rep.sim_time >= 2.0


def test_static_hold_measured_wrenches_carry_the_weight():
    """The measured contact forces add up to the robot's weight (within 5%)."""
    _, robot, states = climb_step_key_poses()
    rep = hold_report()
    last = rep.wrenches[-20:].mean(axis=0)
    total = sum(c.rotation @ w[:3] for c, w in zip(states[0].contacts, last, strict=True))
    assert abs(total[2] - robot.mass * GRAVITY) < 0.05 * robot.mass * GRAVITY
    assert np.all(np.isfinite(rep.brlv_max))


def test_too_fast_motion_saturates_torques():
    """A remove far faster than its timing window saturates joint torques in the executor."""
    scene, robot, _ = climb_step_key_poses()
    tr = time_trajectory(robot, paths()[0], 0.3, dt=0.01)
    assert torque_peaks(robot, tr).instantaneous > 1.0  # the connector predicts it
    rep = execute(robot, tr, scene.bodies, ExecutorConfig(hold_after=0.3))
    hold = hold_report()
    # motors at their (instantaneous) limit in a good part of the motion; never in a hold
    assert rep.peak_tau_ratio == 1.0 and rep.saturation > 0.2
    # the hold's peak (0.64 measured) is in the arms, which realise the CoM impedance's
    # horizontal force since the grasps do (before: 0.4x, feet only)
    assert hold.saturation == 0.0 and hold.peak_tau_ratio < 0.7


def test_report_to_dict_is_json_and_gif_is_written(tmp_path):
    """Reports serialise to JSON and frames can be written as a GIF."""
    scene, robot, states = climb_step_key_poses()
    cfg = ExecutorConfig(frame_every=100, frame_size=(80, 60))
    rep = execute(robot, hold_trajectory(robot, states[0], 0.2), scene.bodies, cfg)
    d = json.loads(json.dumps(rep.to_dict()))
    assert d["success"] and len(d["times"]) == len(rep.times)
    assert len(rep.frames) == 3 and rep.frames[0].shape == (60, 80, 3)
    out = write_gif(rep.frames, tmp_path / "hold.gif")
    assert out.read_bytes()[:6] == b"GIF89a"


def test_com_balance_torques_make_the_ground_push_the_com():
    """The balance torques H f are those of leg wrenches dF whose resultant is the force f at
    the CoM, shared by the feet as their planned normal forces; on the floating base they act
    as f applied at the CoM (Pinocchio's CoM Jacobian)."""
    _, robot, states = climb_step_key_poses()
    traj = hold_trajectory(robot, states[0], 0.1)
    bal = ComBalance(robot, traj, 10.0, hands=False)
    f = np.array([30.0, -20.0, 50.0])
    tau = bal.H[0] @ f
    m, q = robot.model, np.asarray(traj.q[0])
    data = m.createData()
    com = pin.centerOfMass(m, data, q)
    Jcom = pin.jacobianCenterOfMass(m, data, q)
    pin.computeJointJacobians(m, data, q)
    pin.updateFramePlacements(m, data)
    feet = [(k, c) for k, c in enumerate(traj.contacts) if robot.limb(c.limb).kind == "foot"]
    leg = np.zeros(len(tau), dtype=bool)
    resultant, base = np.zeros(6), np.zeros(6)
    shares = []
    for k, c in feet:
        idx = np.array([robot.joint_index(j) for j in robot.limb(c.limb).own_joints])
        leg[idx] = True
        fid = robot.limb(c.limb).frame_id
        J = pin.getFrameJacobian(m, data, fid, pin.LOCAL_WORLD_ALIGNED)
        Ja = J[:, 6 + idx]  # the leg's joints: tau_leg = -Ja^T dF
        dF = np.linalg.lstsq(-Ja.T, tau[idx], rcond=None)[0]
        np.testing.assert_allclose(-Ja.T @ dF, tau[idx], atol=1e-9)
        r = data.oMf[fid].translation - com
        resultant += np.concatenate([dF[:3], dF[3:] + np.cross(r, dF[:3])])
        base += J[:, :6].T @ dF
        shares.append((dF[2] / f[2], traj.wrenches[0, k, 2]))
    np.testing.assert_allclose(tau[~leg], 0.0, atol=1e-12)
    np.testing.assert_allclose(resultant, np.concatenate([f, np.zeros(3)]), atol=1e-9)
    np.testing.assert_allclose(base, Jcom[:, :6].T @ f, atol=1e-9)
    total = sum(fz for _, fz in shares)
    for share, fz in shares:
        assert abs(share - fz / total) < 1e-9


def test_swing_limb_off_target_fails_the_run():
    """A swing foot that ends 5 cm from the target it was meant to land on fails the run."""
    scene, robot, _ = climb_step_key_poses()
    tr = time_trajectory(robot, paths()[1], 2.0, dt=0.01)
    ok = execute(robot, tr, scene.bodies)
    target = tr.swing_target
    moved = dataclasses.replace(target, position=target.position + [0.0, 0.05, 0.0])
    rep = execute(robot, dataclasses.replace(tr, swing_target=moved), scene.bodies)
    assert ok.success and ok.landing_error < 0.02, ok.reason
    assert not rep.success and rep.reason.startswith("landing missed: right_foot")
    assert abs(rep.landing_error - 0.05) < 0.01


def test_released_foot_that_lifts_off_is_not_a_slip():
    """A remove whose end pose lifts the foot 5 cm: the executor stops measuring its slip
    when its load is zero (``nan`` from then on) and the run succeeds; the other contacts'
    slips are still measured throughout."""
    from planner.connector import connect
    from planner.ik import solve_ik

    scene, robot, (s0, s1, _, _) = climb_step_key_poses()
    foot = s0.contact("right_foot")
    lifted = dataclasses.replace(foot, position=foot.position + 0.05 * foot.normal)
    q1 = solve_ik(robot, [*s1.contacts, lifted], s1.com, s1.q, scene.bodies).q
    end = dataclasses.replace(s1, q=np.asarray(q1))
    path = connect(robot, s0, end, scene.bodies)
    tr = time_trajectory(robot, path, 4.0, dt=0.01)
    rep = execute(robot, tr, scene.bodies)
    k = rep.contact_limbs.index("right_foot")
    t_free = tr.times[np.flatnonzero(tr.wrench_bounds[:, k] <= 0)[0]]
    assert np.all(np.isfinite(rep.slip[rep.times <= t_free, k]))
    assert np.all(np.isnan(rep.slip[rep.times > t_free, k]))
    others = [j for j in range(len(rep.contact_limbs)) if j != k]
    assert np.all(np.isfinite(rep.slip[:, others]))
    assert rep.success, rep.reason
    assert rep.max_slip["right_foot"] < 0.02
    # the foot's displacement split: sliding in the contact plane, separation along the normal
    assert set(rep.max_separation) == {"left_foot", "right_foot"}
    assert np.all(np.isnan(rep.separation[rep.times > t_free, k]))
    assert rep.max_separation["right_foot"] < 0.02
    # the same motion with the foot planned to stay loaded to the end: it leaves its contact
    # while loaded, which the executor reports as an early lift-off (not hidden as a release)
    loaded = dataclasses.replace(tr, wrench_bounds=np.ones_like(tr.wrench_bounds))
    early = execute(robot, loaded, scene.bodies)
    assert not early.success
    assert early.reason == "lifted off while loaded: right_foot", early.reason
    assert early.max_separation["right_foot"] > 0.02


def test_com_balance_with_grasps_hands_push_horizontally_feet_vertically():
    """With loaded grasps, the hands produce the horizontal part of f as pure forces at their
    contact points (shared as their planned force magnitudes) and the feet its vertical part
    (as their planned normal forces): the resultant of all the limb wrenches is f."""
    _, robot, states = climb_step_key_poses()
    traj = hold_trajectory(robot, states[0], 0.1)
    f = np.array([30.0, -20.0, 50.0])
    tau = ComBalance(robot, traj, 10.0).H[0] @ f
    m, q = robot.model, np.asarray(traj.q[0])
    data = m.createData()
    pin.computeJointJacobians(m, data, q)
    pin.updateFramePlacements(m, data)
    force, hands_xy, feet_z = np.zeros(3), np.zeros(3), np.zeros(3)
    for c in traj.contacts:
        idx = np.array([robot.joint_index(j) for j in robot.limb(c.limb).own_joints])
        J = pin.getFrameJacobian(m, data, robot.limb(c.limb).frame_id, pin.LOCAL_WORLD_ALIGNED)
        dF = np.linalg.lstsq(-J[:, 6 + idx].T, tau[idx], rcond=None)[0]
        np.testing.assert_allclose(-J[:, 6 + idx].T @ dF, tau[idx], atol=1e-8)
        force += dF[:3]
        if robot.limb(c.limb).kind == "hand":
            hands_xy += dF[:3]
            np.testing.assert_allclose(dF[3:], 0.0, atol=1e-8)  # a pure force
        else:
            feet_z += dF[:3]
    np.testing.assert_allclose(force, f, atol=1e-8)
    np.testing.assert_allclose(hands_xy, [f[0], f[1], 0.0], atol=1e-8)
    np.testing.assert_allclose(feet_z, [0.0, 0.0, f[2]], atol=1e-8)


def test_hanging_by_one_hand_measures_the_gravity_wrench():
    """Hanging still by a grasp (joints locked): the measured hand wrench is the gravity
    wrench, force ``m g`` up and moment ``(c - p) x m g z`` about the grasp, contact frame
    (rotated off the hand link's axes, so a frame or sign error shows)."""
    import pybullet as p

    from planner.contact import ContactState, TFMLimits
    from planner.executor import Executor
    from planner.robot import load_robot

    robot = load_robot("talos", 1.0)
    m = robot.model
    d = m.createData()
    q = np.array(robot.q_reference)
    q[2] = 1.5
    pin.framesForwardKinematics(m, d, q)
    oMh = d.oMf[robot.limb("right_hand").frame_id]
    R = oMh.rotation @ pin.rpy.rpyToMatrix(0.4, 0.0, 0.3)
    limits = TFMLimits(bilateral=True, f0=np.full(6, 5000.0))  # the grasp holds the weight
    grasp = ContactState("right_hand", oMh.translation.copy(), R, limits)
    with Executor(robot) as ex:
        ex.world.set_configuration(q)
        ex._attach(grasp)
        qa = q[ex._qidx].tolist()
        p.setJointMotorControlArray(
            ex.rid, ex._joints, p.POSITION_CONTROL, targetPositions=qa,
            forces=[5000.0] * len(qa), physicsClientId=ex.client,
        )  # fmt: skip
        for _ in range(3000):
            p.stepSimulation(physicsClientId=ex.client)
        wrench = ex._hand_wrench(grasp)
        q_sim, _ = ex._state()
        pos, R_sim = ex.contact_pose("right_hand")
    assert np.linalg.norm(pin.log3(R_sim.T @ R)) < 0.02  # held in the planned frame
    com = pin.centerOfMass(m, d, q_sim)
    f = np.array([0.0, 0.0, robot.mass * GRAVITY])
    n = np.cross(com - pos, f)  # about the grasp, world axes
    assert np.linalg.norm(n) > 300.0  # the moment is large: a wrong frame cannot pass
    np.testing.assert_allclose(wrench[:3], R.T @ f, atol=0.03 * f[2])
    np.testing.assert_allclose(wrench[3:], R.T @ n, atol=0.05 * np.linalg.norm(n))


def test_one_hand_stance_stands_with_the_feet_torsional_friction():
    """The 0.6 step-ladder plan's one-hand stance (left hand, both feet; planned foot yaw
    moment 31 N m at 676 N, 0.46 ``mu_z f_z``) is held 2 s with the TFM's ``mu_z`` as the
    feet's spinning friction; with PyBullet's default (none) the foot spins and it falls."""
    from test_connector import step_ladder_06_plan

    scene, robot, states = step_ladder_06_plan()
    state = next(
        s
        for s in states
        if s.phase == "remove"
        and sorted(c.limb for c in s.contacts) == ["left_foot", "left_hand", "right_foot"]
    )
    traj = hold_trajectory(robot, state, 2.0)
    rep = execute(robot, traj, scene.bodies)
    assert rep.success and not rep.fall, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    free = execute(robot, traj, scene.bodies, ExecutorConfig(torsional_friction=False))
    assert free.fall


def test_com_balance_scales_the_hands_share_to_the_joints_headroom():
    """With a joint torque headroom (the executor: ``tau_inst - |tau_ff|``), the hands' part
    of the CoM impedance is scaled down so that no joint exceeds it, the feet's part is
    unchanged; without the headroom the same CoM error asks more of the arms (a single
    grasp of the 1.0 step-ladder plan: 2.45 x the wrist's limit per cm, and a fall)."""
    _, robot, states = climb_step_key_poses()
    traj = hold_trajectory(robot, states[0], 0.1)
    headroom = np.full(np.shape(traj.tau), 5.0)  # [N m]
    free = ComBalance(robot, traj, 10.0)
    capped = ComBalance(robot, traj, 10.0, headroom=headroom)
    m = robot.model
    q = np.array(traj.q[0])
    q[1] += 0.02  # the base, hence the CoM, 2 cm to the side of the planned one
    v = np.zeros(m.nv)
    c = pin.centerOfMass(m, m.createData(), q)
    f = robot.mass * (100.0 * (capped.com[0] - c) + 20.0 * capped.vcom[0])
    feet = (free.H[0] - free.H_hands[0]) @ f
    hands_free = free.torques(q, v, 0) - feet
    hands_capped = capped.torques(q, v, 0) - feet
    np.testing.assert_allclose(hands_free, free.H_hands[0] @ f, atol=1e-9)
    assert np.abs(hands_free).max() > 5.0 + 1.0
    assert np.abs(hands_capped).max() <= 5.0 + 1e-9
    # scaled, not clipped: the same direction
    s = hands_capped @ hands_free / (hands_free @ hands_free)
    assert 0.0 < s < 1.0
    np.testing.assert_allclose(hands_capped, s * hands_free, atol=1e-9)


def test_hand_servo_makes_the_grasp_the_base_drift_would_miss():
    """Segment 13 of the 0.6 step-ladder plan (a right-hand swing to the rail), timed at 6.47 s
    with Eq. 3's per-axis friction bounds on the feet (``friction_cone="pyramid"``, as before
    the connector timed with the octagon inside PyBullet's cone: window [4.94, 8] s; with
    the default octagon at 0.8 mu its 3 s average is 1.03, no window, and with the whole
    octagon the robot falls at 6.24 s with the servo, the swing's supports being at their
    limits either way): with the arm tracking only its joint angles the floating
    base drifts ~2 cm and tilts up to 0.06 rad and the hand stops > 3 cm from the rail (grasp
    not made); with ``hand_servo`` (the arm corrected toward the planned world pose of the
    hand) it lands within the grasp tolerance, without a fall or slipping supports. The
    motors' sustained limit is off here (``average_limit=False``): this swing's executed
    torques reach a trailing 3 s mean of 1.32 ``tau_max``, and under that limit the robot
    (with the servo) falls at 2.8 s; the servo's effect is on the hand's path, which this
    test is about."""
    from test_connector import step_ladder_06_plan

    from planner.connector import connect

    scene, robot, states = step_ladder_06_plan()
    a, b = states[13], states[14]
    assert (a.phase, b.phase, b.target_limb) == ("remove", "reach", "right_hand")
    path = connect(robot, a, b, scene.bodies)
    traj = time_trajectory(robot, path, 6.47, dt=0.01, friction_cone="pyramid", friction_scale=1.0)
    assert traj.contact_feasible.all()
    landing = {}
    for servo in (False, True):
        # measured with Bullet's margin: with exact hulls 3.6 mm without the servo, 0.3 with
        cfg = ExecutorConfig(hand_servo=servo, average_limit=False, exact_hulls=False)
        rep = execute(robot, traj, scene.bodies, cfg)
        landing[servo] = rep.landing_error
        if servo:
            assert rep.success, rep.reason
            assert not rep.fall and max(rep.max_slip.values()) < 0.02
    assert landing[False] > cfg.grasp_slip > landing[True], landing


def test_measured_kinematics_are_recomputed_for_every_new_state():
    """The executor's controllers share one Pinocchio data per control step
    (``planner.executor._Measured``): after a change of the configuration, or of the
    velocity alone, its frame placements, Jacobians and velocities equal a fresh
    computation; the same state twice is not recomputed (the data object is the same)."""
    from planner.executor import _Measured
    from planner.robot import load_robot

    robot = load_robot("talos")
    m = robot.model
    rng = np.random.default_rng(3)
    shared = _Measured(m)
    fid = robot.limb("left_foot").frame_id
    q = np.array(robot.q_reference)
    for _ in range(3):
        q = pin.integrate(m, q, 0.05 * rng.standard_normal(m.nv))
        for v in (rng.standard_normal(m.nv), rng.standard_normal(m.nv)):  # v alone changes
            d = shared.at(q, v)
            ref = m.createData()
            pin.forwardKinematics(m, ref, q, v)
            pin.computeJointJacobians(m, ref, q)
            pin.updateFramePlacements(m, ref)
            np.testing.assert_array_equal(d.oMf[fid].homogeneous, ref.oMf[fid].homogeneous)
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)
            np.testing.assert_array_equal(
                J, pin.getFrameJacobian(m, ref, fid, pin.LOCAL_WORLD_ALIGNED)
            )
            w = pin.getFrameVelocity(m, d, fid, pin.LOCAL_WORLD_ALIGNED).vector
            np.testing.assert_array_equal(
                w, pin.getFrameVelocity(m, ref, fid, pin.LOCAL_WORLD_ALIGNED).vector
            )
            assert shared.at(q.copy(), v.copy()) is d
