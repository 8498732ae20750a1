"""The robot's start state in a scene: its ``"start"`` stance made a feasible robot state.

:func:`start_state` builds the start stance's contacts from the scene's candidates
(:func:`planner.contact.contact_from_candidate`), places the robot's reference posture on them
(:func:`start_seed`) and runs the robot-state optimizer (paper, Algorithm 1) from there. The
robot starts at the origin facing +x, and the reference posture already has its soles on
z = 0, so the seed only moves the base by the planar rigid motion (yaw about z, then a
translation) that best maps the reference's contact frames onto the stance's.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from planner.contact import ContactState, contact_from_candidate
from planner.optimizer import OptimizerConfig, OptimizerResult, optimize_robot_state
from planner.robot import Robot
from scenes.scene import Scene

#: Loop limit of Algorithm 1 for the start state (the authors' value inside the sequencer).
START_MAX_ITERATIONS = 20


def start_contacts(
    scene: Scene, robot: Robot, f_cst_scaling: str = "mass"
) -> tuple[ContactState, ...]:
    """The contacts of ``scene``'s ``"start"`` stance, in the robot's limb order.

    Args:
        scene: the scene.
        robot: robot profile (its mass scales F_cst, see ``f_cst_scaling``).
        f_cst_scaling: ``"mass"`` or ``"literal"``
            (:func:`planner.contact.contact_from_candidate`).
    """
    stance = scene.stance("start")
    order = [limb for limb in robot.limbs if limb in stance]
    return tuple(
        contact_from_candidate(limb, stance[limb], robot.mass, f_cst_scaling) for limb in order
    )


def start_seed(robot: Robot, contacts: tuple[ContactState, ...] | list) -> np.ndarray:
    """``robot.q_reference`` moved rigidly so that its contact frames best match ``contacts``.

    The motion is a yaw about the world z axis and a translation [m]: the yaw aligns the
    mean horizontal x axis of the contact frames, the translation the mean contact position.
    When the stance has feet, only the feet are matched (the reference posture is a standing
    one; its hands are not placed).

    Returns:
        A configuration, shape (nq,), with the reference joint angles.
    """
    q = np.array(robot.q_reference, dtype=float)
    feet = [c for c in contacts if robot.limb(c.limb).kind == "foot"]
    matched = feet or list(contacts)
    if not matched:
        return q
    m = robot.model
    d = m.createData()
    pin.framesForwardKinematics(m, d, q)
    ref = [d.oMf[robot.limb(c.limb).frame_id] for c in matched]

    def heading(rotations) -> float:
        x = np.sum([R[:2, 0] for R in rotations], axis=0)
        return float(np.arctan2(x[1], x[0])) if np.linalg.norm(x) > 1e-9 else 0.0

    yaw = heading([c.rotation for c in matched]) - heading([M.rotation for M in ref])
    Rz = pin.utils.rpyToMatrix(0.0, 0.0, yaw)
    p_ref = np.mean([M.translation for M in ref], axis=0)
    p_tgt = np.mean([c.position for c in matched], axis=0)
    motion = pin.SE3(Rz, p_tgt - Rz @ p_ref)  # world_new <- world_reference
    base = motion * pin.XYZQUATToSE3(q[:7])
    q[:7] = pin.SE3ToXYZQUAT(base)
    return q


def start_state(
    scene: Scene,
    robot: Robot,
    *,
    f_cst_scaling: str = "mass",
    solver: str = "daqp",
    max_iterations: int = START_MAX_ITERATIONS,
) -> OptimizerResult:
    """The robot's start state in ``scene``: Algorithm 1 on the ``"start"`` stance.

    Args:
        scene: the scene; its ``"start"`` stance gives the contacts.
        robot: robot profile, e.g. ``load_robot("talos", scene.planner["torque_scale"])``.
        f_cst_scaling: ``"mass"`` or ``"literal"``
            (:func:`planner.contact.contact_from_candidate`).
        solver: QP solver of the wrench QP and of the IK steps.
        max_iterations: loop limit of Algorithm 1.

    Returns:
        The optimizer's result; ``result.feasible`` says whether a feasible state was found
        and ``result.state`` holds it (``phase="initial"``).
    """
    contacts = start_contacts(scene, robot, f_cst_scaling)
    q_seed = start_seed(robot, contacts)
    config = OptimizerConfig(solver=solver, ik_solver=solver, max_iterations=max_iterations)
    return optimize_robot_state(robot, contacts, q_seed, scene.bodies, config=config)
