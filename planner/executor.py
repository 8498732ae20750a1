"""Planned motion executor (paper, Section V): a :class:`~planner.connector.Trajectory` in PyBullet.

The robot and scene are a :class:`~planner.pybullet_world.PyBulletWorld` (own ``p.DIRECT``
client, URDF inertias), stepped at ``timestep`` (1 kHz) with gravity. Control is torque-based
and torque-limited:

    tau = clip(tau_ff(t) + Kp (q_ref - q) + Kd (dq_ref - dq), -tau_inst, tau_inst)

with ``tau_inst = tau_max / 0.7`` the instantaneous limit of the connector's timing model
(:func:`planner.connector.instantaneous_robot`; the planner's ``tau_max`` is the sustainable
one), ``tau_ff`` the trajectory's inverse-dynamics torques (the dynamic wrench QP), the default
velocity motors disabled (``VELOCITY_CONTROL`` with zero force) and the torques applied with
``TORQUE_CONTROL`` (``forces=`` given explicitly). The gains of joint ``j`` are those of a
critically damped second-order system of natural frequency ``omega`` on the joint's diagonal
inertia ``M_jj(q_0)`` (Pinocchio CRBA): ``Kp = M_jj omega^2``, ``Kd = 2 M_jj omega``; so light
wrist and finger joints get small gains (stable at 1 kHz) and heavy hips large ones.

Contacts:

* feet: the foot links and the scene bodies get friction ``mu`` of the contact
  (PyBullet multiplies the two bodies' coefficients; the bodies get 1.0);
* hands: a ``JOINT_FIXED`` constraint from the hand's contact frame to its planned pose in the
  world, whose ``maxForce`` is the largest force component of the hand's BRLV normaliser
  ``F_max = M+ F_cst + F0`` (its TFM limits); collisions between the hand's links and the
  grasped body are disabled (the fingers close around the rail). A grasp whose contact frame
  drifts more than ``grasp_slip`` from its planned position is lost: the constraint is removed.
  A swing hand is attached when it is within ``grasp_slip`` of its target at the end.

Measurements, at every ``record_every`` steps: applied joint torques [N m]; contact wrenches
in the planned contact frames [N, N m] (feet: sum of ``p.getContactPoints`` normal and lateral
forces with their moments about the contact point; hands: ``p.getConstraintState`` forces,
world axes, as the force on the robot); slip of each contact (distance [m] of its contact
frame from the planned position); base position and tilt; the measured BRLV
(:func:`planner.brlv.compute_brlv` of the applied torques and measured wrenches). A fall is a
base drop of more than ``fall_height`` below the planned base height or a tilt of more than
``fall_tilt`` from the planned base orientation; the run stops there.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p

from planner.brlv import compute_brlv
from planner.collision import DISTAL_JOINTS
from planner.connector import Trajectory, instantaneous_robot
from planner.contact import ContactState
from planner.exceptions import InvalidInput
from planner.pybullet_world import Camera, PyBulletWorld
from planner.robot import Robot


@dataclass(frozen=True)
class ExecutorConfig:
    """Parameters of the executor.

    Attributes:
        timestep: physics step [s].
        omega: natural frequency of the joint PD loops [rad/s].
        feedforward: add the trajectory's torques to the PD.
        settle: time [s] the start pose is held (same controller) before the motion.
        hold_after: time [s] the end pose is held after the motion.
        record_every: physics steps between recorded samples.
        fall_height: base drop [m] below the planned height that counts as a fall.
        fall_tilt: base tilt [rad] from the planned orientation that counts as a fall.
        grasp_slip: hand drift [m] from its planned position that loses the grasp.
        frame_every: physics steps between rendered frames (0: no frames).
        frame_size: (width, height) of frames [px].
        camera: viewpoint of frames (``None``: the world's default view at the start).
        grasp: ``"point"`` (``JOINT_POINT2POINT``: the hand holds forces only) or ``"fixed"``
            (``JOINT_FIXED``: forces and moments).
    """

    timestep: float = 1e-3
    omega: float = 20.0
    feedforward: bool = True
    settle: float = 0.0
    hold_after: float = 0.0
    record_every: int = 10
    fall_height: float = 0.15
    fall_tilt: float = 0.5
    grasp_slip: float = 0.03
    frame_every: int = 0
    frame_size: tuple[int, int] = (320, 240)
    camera: Camera | None = None
    grasp: str = "fixed"


@dataclass(frozen=True)
class ExecutionReport:
    """Outcome of :func:`execute`.

    Attributes:
        success: no fall, no lost grasp, every contact's slip below ``slip_limit``.
        reason: what happened.
        fall: the base fell (height drop or tilt beyond the thresholds).
        lost_grasp: limbs whose grasp was lost.
        max_slip: largest slip [m] per contact limb (planned contacts only).
        peak_tau_ratio: ``max |tau_applied| / tau_inst`` over time and joints [-].
        saturation: fraction of recorded samples with some joint at its torque limit [-].
        peak_brlv: largest measured ``max |BRLV|`` [-].
        sim_time: simulated time [s]; wall_time: wall time of the run [s].
        times: recorded times [s] (0 = start of the motion; negative while settling), (N,).
        tau: applied torques [N m], (N, nu).
        wrenches: measured contact wrenches [N, N m], (N, k, 6), planned contact frames
            (``contact_limbs`` order).
        slip: slip [m] per contact, (N, k).
        base_position: base position [m], world, (N, 3).
        base_tilt: base tilt [rad] from the planned orientation, (N,).
        brlv_max: measured ``max |BRLV|`` [-], (N,).
        contact_limbs: limbs of ``wrenches`` and ``slip``.
        frames: rendered RGB frames (uint8, (H, W, 3)), if requested.
    """

    success: bool
    reason: str
    fall: bool
    lost_grasp: tuple[str, ...]
    max_slip: dict
    peak_tau_ratio: float
    saturation: float
    peak_brlv: float
    sim_time: float
    wall_time: float
    times: np.ndarray
    tau: np.ndarray
    wrenches: np.ndarray
    slip: np.ndarray
    base_position: np.ndarray
    base_tilt: np.ndarray
    brlv_max: np.ndarray
    contact_limbs: tuple[str, ...]
    frames: tuple = ()

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall-clock time [-] (> 1 is faster than real time)."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else np.inf

    def to_dict(self, series: bool = True) -> dict:
        """Plain data for JSON (time series as lists when ``series``; frames left out)."""
        d = {
            "success": self.success,
            "reason": self.reason,
            "fall": self.fall,
            "lost_grasp": list(self.lost_grasp),
            "max_slip": {k: float(v) for k, v in self.max_slip.items()},
            "peak_tau_ratio": self.peak_tau_ratio,
            "saturation": self.saturation,
            "peak_brlv": self.peak_brlv,
            "sim_time": self.sim_time,
            "wall_time": self.wall_time,
            "contact_limbs": list(self.contact_limbs),
        }
        if series:
            for name in ("times", "tau", "wrenches", "slip", "base_position", "base_tilt"):
                d[name] = np.nan_to_num(getattr(self, name)).tolist()
            d["brlv_max"] = np.nan_to_num(self.brlv_max).tolist()
        return d

    def __repr__(self) -> str:
        slip = max(self.max_slip.values(), default=0.0)
        return (
            f"ExecutionReport(success={self.success}, reason={self.reason!r}, "
            f"max slip={slip * 1e3:.1f} mm, peak |tau|/tau_max={self.peak_tau_ratio:.2f}, "
            f"saturation={self.saturation:.2f}, RTF={self.real_time_factor:.2f})"
        )


def _quat_angle(R_a: np.ndarray, R_b: np.ndarray) -> float:
    return float(np.linalg.norm(pin.log3(R_a.T @ R_b)))


class Executor:
    """Runs trajectories of ``robot`` in a PyBullet copy of ``bodies``.

    Args:
        robot: robot profile.
        bodies: scene bodies.
        config: executor parameters.
    """

    def __init__(self, robot: Robot, bodies: Sequence = (), config: ExecutorConfig | None = None):
        self.robot = robot
        self.config = config or ExecutorConfig()
        self.world = PyBulletWorld(robot, bodies, timestep=self.config.timestep)
        self.client = self.world.client
        self.rid = self.world.robot_id
        self._joints = list(self.world.joint_indices)
        self._qidx = np.array(self.world.q_indices)
        self._constraints: dict[str, int] = {}
        self.grasp_joint = p.JOINT_FIXED if self.config.grasp == "fixed" else p.JOINT_POINT2POINT
        c = self.client
        p.setJointMotorControlArray(
            self.rid, self._joints, p.VELOCITY_CONTROL, forces=[0.0] * len(self._joints),
            physicsClientId=c,
        )  # fmt: skip
        for bid in self.world.body_ids:
            p.changeDynamics(bid, -1, lateralFriction=1.0, physicsClientId=c)
        n = p.getNumJoints(self.rid, physicsClientId=c)
        self._parent = {i: p.getJointInfo(self.rid, i, physicsClientId=c)[16] for i in range(n)}

    # -- helpers ----------------------------------------------------------------------------
    def _link(self, name: str) -> int:
        return self.world.link_names.index(name) - 1

    def _subtree(self, link: int) -> list[int]:
        """``link`` and every PyBullet link below it."""
        out = [link]
        changed = True
        while changed:
            changed = False
            for i, par in self._parent.items():
                if par in out and i not in out:
                    out.append(i)
                    changed = True
        return out

    def _limb_links(self, limb: str) -> list[int]:
        """PyBullet links of the limb's distal part (as :data:`planner.collision.DISTAL_JOINTS`)."""
        lb = self.robot.limb(limb)
        first = lb.own_joints[-DISTAL_JOINTS[lb.kind]]
        return self._subtree(self._joints[self.robot.joint_index(first)])

    def contact_pose(self, limb: str) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position [m], rotation) of ``limb``'s contact frame in the simulation."""
        lb = self.robot.limb(limb)
        pos, R = self.world.link_pose(lb.parent_link)
        M = pin.SE3(R, pos) * lb.link_placement
        return M.translation.copy(), M.rotation.copy()

    def _state(self) -> tuple[np.ndarray, np.ndarray]:
        """Pinocchio ``q`` (nq,) and ``v`` (nv,) of the simulated robot (joints only for v)."""
        c = self.client
        js = p.getJointStates(self.rid, self._joints, physicsClientId=c)
        pos, R = self.world.link_pose(self.world.link_names[0])
        q = np.zeros(self.robot.model.nq)
        q[:3] = pos
        q[3:7] = pin.Quaternion(R).coeffs()
        q[self._qidx] = [s[0] for s in js]
        dq = np.array([s[1] for s in js])
        return q, dq

    def _attach(self, contact: ContactState) -> None:
        c = self.client
        lb = self.robot.limb(contact.limb)
        link = self._link(lb.parent_link)
        info = p.getDynamicsInfo(self.rid, link, physicsClientId=c)
        link_T_inertial = (info[3], info[4])
        inertial_T_link = p.invertTransform(*link_T_inertial)
        lp = lb.link_placement
        quat = pin.Quaternion(lp.rotation).coeffs().tolist()
        pos_i, orn_i = p.multiplyTransforms(*inertial_T_link, lp.translation.tolist(), quat)
        target_q = pin.Quaternion(np.asarray(contact.rotation)).coeffs().tolist()
        cid = p.createConstraint(
            self.rid, link, -1, -1, self.grasp_joint, [0, 0, 0], pos_i, contact.position.tolist(),
            parentFrameOrientation=orn_i, childFrameOrientation=target_q, physicsClientId=c,
        )  # fmt: skip
        f_max = contact.limits.f_max()
        p.changeConstraint(cid, maxForce=float(np.max(f_max[:3])), physicsClientId=c)
        # the fingers close around the grasped body: no collisions between them
        dists = [float(b.signed_distance(contact.position[None])[0][0]) for b in self.world.bodies]
        grasped = int(np.argmin(dists)) if dists else None
        if grasped is not None:
            for li in self._limb_links(contact.limb):
                p.setCollisionFilterPair(
                    self.rid, self.world.body_ids[grasped], li, -1, 0, physicsClientId=c
                )
        self._constraints[contact.limb] = cid

    def _detach(self, limb: str) -> None:
        cid = self._constraints.pop(limb, None)
        if cid is not None:
            p.removeConstraint(cid, physicsClientId=self.client)

    def _set_foot_friction(self, contact: ContactState) -> None:
        for li in self._limb_links(contact.limb):
            p.changeDynamics(
                self.rid, li, lateralFriction=contact.limits.mu_xy, physicsClientId=self.client
            )

    def _foot_wrench(self, contact: ContactState) -> np.ndarray:
        """Wrench [N, N m] of the environment on the foot, in the planned contact frame."""
        links = set(self._limb_links(contact.limb))
        f = np.zeros(3)
        n = np.zeros(3)
        for pt in p.getContactPoints(bodyA=self.rid, physicsClientId=self.client):
            if pt[3] not in links:
                continue
            normal = np.array(pt[7])  # on B, pointing from B to A (onto the robot)
            force = pt[9] * normal + pt[10] * np.array(pt[11]) + pt[12] * np.array(pt[13])
            f += force
            n += np.cross(np.array(pt[5]) - contact.position, force)
        R = contact.rotation
        return np.concatenate([R.T @ f, R.T @ n])

    def _hand_wrench(self, contact: ContactState) -> np.ndarray:
        cid = self._constraints.get(contact.limb)
        if cid is None:
            return np.zeros(6)
        w = np.zeros(6)
        state = np.array(p.getConstraintState(cid, physicsClientId=self.client))
        w[: len(state)] = state
        R = contact.rotation
        # constraint forces on the robot's link, world axes, about the contact point
        return np.concatenate([R.T @ w[:3], R.T @ w[3:6]])

    def render(self, width: int = 320, height: int = 240, camera: Camera | None = None):
        """RGB frame (uint8, (height, width, 3)) of the current simulation state."""
        return self.world.render(width, height, camera)

    def close(self) -> None:
        """Disconnect the physics client."""
        self.world.close()

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- execution --------------------------------------------------------------------------
    def execute(self, traj: Trajectory, *, slip_limit: float = 0.02) -> ExecutionReport:
        """Run ``traj`` from its first configuration and report (module docstring).

        Args:
            traj: the timed trajectory.
            slip_limit: largest slip [m] of a contact still counted as a success.
        """
        cfg = self.config
        robot, c = self.robot, self.client
        if traj.q.shape[1] != robot.model.nq:
            raise InvalidInput("traj", traj.q.shape, "configuration size does not match robot")
        t_wall = time.perf_counter()
        for limb in list(self._constraints):
            self._detach(limb)
        self.world.set_configuration(traj.q[0])
        contacts = list(traj.contacts)
        for ct in contacts:
            if robot.limb(ct.limb).kind == "hand":
                self._attach(ct)
            else:
                self._set_foot_friction(ct)
        if traj.swing_target is not None and robot.limb(traj.swing_limb).kind == "foot":
            self._set_foot_friction(traj.swing_target)
        M = pin.crba(robot.model, robot.model.createData(), np.asarray(traj.q[0]))
        inertia = np.diag(M)[6:]
        kp = inertia * cfg.omega**2
        kd = 2.0 * inertia * cfg.omega
        tau_max = instantaneous_robot(robot).tau_max  # the motors: tau_max / 0.7 (connector)
        tau_ff = np.nan_to_num(traj.tau) if cfg.feedforward else np.zeros_like(traj.tau)
        dt = cfg.timestep
        n_settle = round(cfg.settle / dt)
        n_motion = round(traj.duration / dt)
        n_after = round(cfg.hold_after / dt)
        base_link = self.world.link_names[0]
        rec: dict[str, list] = {k: [] for k in ("t", "tau", "w", "slip", "base", "tilt", "brlv")}
        frames = []
        camera = cfg.camera
        fall, lost, reason = False, [], ""
        limbs = [ct.limb for ct in contacts]
        data_q = traj.q
        qa_ref_all = data_q[:, self._qidx]
        dqa_ref_all = traj.dq[:, 6:]
        landed = False
        for step in range(-n_settle, n_motion + n_after + 1):
            t = step * dt
            tc = min(max(t, 0.0), traj.duration)
            x = tc / traj.dt
            i0 = min(int(np.floor(x)), len(traj.times) - 2)
            a = x - i0
            qa_ref = (1 - a) * qa_ref_all[i0] + a * qa_ref_all[i0 + 1]
            dqa_ref = (1 - a) * dqa_ref_all[i0] + a * dqa_ref_all[i0 + 1]
            ff = (1 - a) * tau_ff[i0] + a * tau_ff[i0 + 1]
            q_base_ref = (1 - a) * data_q[i0, :3] + a * data_q[i0 + 1, :3]
            R_base_ref = pin.Quaternion(data_q[i0 if a < 0.5 else i0 + 1, 3:7]).matrix()
            js = p.getJointStates(self.rid, self._joints, physicsClientId=c)
            qa = np.array([s[0] for s in js])
            dqa = np.array([s[1] for s in js])
            tau = np.clip(ff + kp * (qa_ref - qa) + kd * (dqa_ref - dqa), -tau_max, tau_max)
            p.setJointMotorControlArray(
                self.rid, self._joints, p.TORQUE_CONTROL, forces=tau.tolist(), physicsClientId=c
            )
            p.stepSimulation(physicsClientId=c)
            if (
                not landed
                and t >= traj.duration
                and traj.swing_target is not None
                and robot.limb(traj.swing_limb).kind == "hand"
            ):
                pos, _ = self.contact_pose(traj.swing_limb)
                if np.linalg.norm(pos - traj.swing_target.position) < cfg.grasp_slip:
                    self._attach(traj.swing_target)
                landed = True
            if step % cfg.record_every and step != n_motion + n_after:
                continue
            pos, R = self.world.link_pose(base_link)
            tilt = _quat_angle(R, R_base_ref)
            slip, wr = [], []
            for ct in contacts:
                cp, _ = self.contact_pose(ct.limb)
                slip.append(float(np.linalg.norm(cp - ct.position)))
                hand = robot.limb(ct.limb).kind == "hand"
                wr.append(self._hand_wrench(ct) if hand else self._foot_wrench(ct))
                if hand and ct.limb in self._constraints and slip[-1] > cfg.grasp_slip:
                    self._detach(ct.limb)
                    lost.append(ct.limb)
            brlv = compute_brlv(robot, tau, contacts, np.array(wr)).max_abs
            rec["t"].append(t)
            rec["tau"].append(tau)
            rec["w"].append(wr)
            rec["slip"].append(slip)
            rec["base"].append(pos)
            rec["tilt"].append(tilt)
            rec["brlv"].append(brlv)
            if frames is not None and cfg.frame_every and step % cfg.frame_every == 0:
                if camera is None:
                    camera = self.world.default_camera()
                frames.append(self.render(*cfg.frame_size, camera))
            if q_base_ref[2] - pos[2] > cfg.fall_height or tilt > cfg.fall_tilt:
                fall = True
                reason = f"fall at t = {t:.2f} s (base drop {q_base_ref[2] - pos[2]:.3f} m, "
                reason += f"tilt {tilt:.2f} rad)"
                break
        wall = time.perf_counter() - t_wall
        tau_arr = np.array(rec["tau"])
        slip_arr = np.array(rec["slip"]).reshape(len(rec["t"]), len(contacts))
        ratio = np.abs(tau_arr) / tau_max
        max_slip = {lb: float(slip_arr[:, k].max()) for k, lb in enumerate(limbs)}
        slipped = [lb for lb, s in max_slip.items() if s > slip_limit]
        success = not fall and not lost and not slipped
        if not reason:
            if lost:
                reason = f"lost grasp: {', '.join(sorted(set(lost)))}"
            elif slipped:
                reason = f"slip above {slip_limit * 1e3:.0f} mm: {', '.join(slipped)}"
            else:
                reason = "ok"
        arrays = [
            np.array(rec["t"]),
            tau_arr,
            np.array(rec["w"]).reshape(len(rec["t"]), len(contacts), 6),
            slip_arr,
            np.array(rec["base"]),
            np.array(rec["tilt"]),
            np.array(rec["brlv"]),
        ]
        for arr in arrays:
            arr.setflags(write=False)
        return ExecutionReport(
            success=success,
            reason=reason,
            fall=fall,
            lost_grasp=tuple(sorted(set(lost))),
            max_slip=max_slip,
            peak_tau_ratio=float(ratio.max()),
            saturation=float(np.mean(np.any(ratio >= 1.0 - 1e-9, axis=1))),
            peak_brlv=float(np.max(arrays[-1])),
            sim_time=(len(range(-n_settle, n_motion + n_after + 1))) * dt,
            wall_time=wall,
            times=arrays[0],
            tau=arrays[1],
            wrenches=arrays[2],
            slip=arrays[3],
            base_position=arrays[4],
            base_tilt=arrays[5],
            brlv_max=arrays[6],
            contact_limbs=tuple(limbs),
            frames=tuple(frames),
        )


def execute(
    robot: Robot,
    traj: Trajectory,
    bodies: Sequence = (),
    config: ExecutorConfig | None = None,
    *,
    slip_limit: float = 0.02,
) -> ExecutionReport:
    """Run ``traj`` in a fresh PyBullet world of ``bodies`` (see :class:`Executor`)."""
    with Executor(robot, bodies, config) as ex:
        return ex.execute(traj, slip_limit=slip_limit)


def write_gif(frames: Sequence[np.ndarray], path: str | Path, fps: float = 20.0) -> Path:
    """Write RGB frames (uint8, (H, W, 3)) as an animated GIF at ``fps`` frames per second."""
    import imageio.v2 as imageio

    if not frames:
        raise InvalidInput("frames", len(frames), "no frames to write")
    path = Path(path)
    imageio.mimsave(path, [np.asarray(f) for f in frames], duration=1.0 / fps, loop=0)
    return path


__all__ = ["ExecutionReport", "Executor", "ExecutorConfig", "execute", "write_gif"]
