"""Independent checks of a static robot state, for tests and for users checking a plan.

Nothing here reuses the wrench QP's matrices: equilibrium and torques are recomputed with
Pinocchio's RNEA (``v = a = 0``) with the contact wrenches applied as external forces on the
contact frames' parent joints, contact poses with forward kinematics.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from planner.brlv import compute_brlv
from planner.contact import ContactState
from planner.robot import GRAVITY, Robot


@dataclass(frozen=True)
class StateCheck:
    """Measured residuals of a static state.

    Attributes:
        base_residual: max abs of the floating-base rows of RNEA [N, N m] (0 at equilibrium).
        base_residual_mg: ``base_residual / (m g)`` [-].
        torque_mismatch: max abs difference between RNEA's joint torques and the state's
            torques [N m].
        torque_ratio: ``max |tau / tau_max|`` of RNEA's torques [-].
        wrench_violation: largest violation of Eq. 3 over contacts [N or N m] (<= 0: none).
        position_error: largest contact frame position error [m].
        rotation_error: largest contact frame rotation error [rad].
        brlv_max: ``max |BRLV|`` recomputed from RNEA's torques [-].
    """

    base_residual: float
    base_residual_mg: float
    torque_mismatch: float
    torque_ratio: float
    wrench_violation: float
    position_error: float
    rotation_error: float
    brlv_max: float

    def ok(
        self,
        equilibrium_tol: float = 1e-6,
        torque_tol: float = 1e-6,
        wrench_tol: float = 1e-6,
        position_tol: float = 1e-3,
        rotation_tol: float = np.deg2rad(1.0),
        brlv_tol: float = 1e-6,
    ) -> bool:
        """All checks pass (defaults: 1e-6 m g, 1e-6 N m, 1 mm, 1 deg, |BRLV| <= 1)."""
        return (
            self.base_residual_mg <= equilibrium_tol
            and self.torque_mismatch <= torque_tol
            and self.wrench_violation <= wrench_tol
            and self.position_error <= position_tol
            and self.rotation_error <= rotation_tol
            and self.brlv_max <= 1.0 + brlv_tol
        )


def rnea_torques(robot: Robot, q, contacts: Sequence[ContactState], wrenches) -> np.ndarray:
    """Generalised forces ``g(q) - sum J_i^T F_i`` [N, N m], shape (nv,), by RNEA."""
    model = robot.model
    data = model.createData()
    fext = [pin.Force.Zero() for _ in range(model.njoints)]
    for c, w in zip(contacts, np.asarray(wrenches, float).reshape(-1, 6), strict=True):
        frame = model.frames[robot.limb(c.limb).frame_id]
        # wrench on the robot at the contact frame -> expressed in the parent joint frame
        fext[frame.parentJoint] += frame.placement.act(pin.Force(w[:3], w[3:]))
    z = np.zeros(model.nv)
    return pin.rnea(model, data, np.asarray(q, float), z, z, fext).copy()


def check_state(
    robot: Robot,
    q,
    contacts: Sequence[ContactState],
    wrenches,
    tau,
) -> StateCheck:
    """Recompute equilibrium, torques, contact limits, contact poses and BRLV of a state."""
    q = robot.check_configuration(q)
    wrenches = np.asarray(wrenches, float).reshape(len(contacts), 6)
    full = rnea_torques(robot, q, contacts, wrenches)
    base = float(np.max(np.abs(full[:6])))
    tau_rnea = full[6:]
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    pos_err = rot_err = 0.0
    viol = -np.inf
    for c, w in zip(contacts, wrenches, strict=True):
        M = data.oMf[robot.limb(c.limb).frame_id]
        pos_err = max(pos_err, float(np.linalg.norm(M.translation - c.position)))
        rot_err = max(rot_err, float(np.linalg.norm(pin.log3(c.rotation.T @ M.rotation))))
        viol = max(viol, c.limits.violation(w))
    brlv = compute_brlv(robot, tau_rnea, contacts, wrenches)
    return StateCheck(
        base_residual=base,
        base_residual_mg=base / (robot.mass * GRAVITY),
        torque_mismatch=float(np.max(np.abs(tau_rnea - np.asarray(tau, float)))),
        torque_ratio=float(np.max(np.abs(tau_rnea / robot.tau_max))),
        wrench_violation=float(viol) if contacts else 0.0,
        position_error=pos_err,
        rotation_error=rot_err,
        brlv_max=brlv.max_abs,
    )
