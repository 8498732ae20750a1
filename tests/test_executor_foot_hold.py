"""Loaded feet held flat on their contacts (``ExecutorConfig.foot_hold``, :class:`FootHold`)."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from planner.connector import hold_trajectory
from planner.executor import FOOT_HOLD_OMEGA, ExecutorConfig, FootHold, execute
from planner.plan_io import FORMAT, plan_from_dict
from planner.robot import load_robot

#: Key pose 25 of the step-ladder plan at torque scale 1.0 with the ladder at 0.35 m
#: (``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param base_distance=0.35
#: --lift-off-check``): a one-hand stance (left hand on tread 6, right foot on tread 2, left
#: foot on tread 4), both heels overhanging their treads, the planned CoPs on the treads' back
#: edges (35 mm behind the contact frames; the right foot at its F_max of 778 N).
STANCE_FILE = Path(__file__).parent / "data" / "step_ladder_one_hand_stance.json"


@cache
def one_hand_stance():
    from scenes import make_scene

    robot = load_robot("talos", torque_scale=1.0)
    d = {
        "format": FORMAT,
        "robot": {"name": "talos", "torque_scale": 1.0, "joint_names": list(robot.joint_names)},
        "scene": {"bodies": []},
        "states": [json.loads(STANCE_FILE.read_text())],
    }
    state = plan_from_dict(d).states[0]
    return robot, make_scene("step_ladder", base_distance=0.35).bodies, state


def test_one_hand_stance_on_tread_edges_is_held_with_the_feet_flat():
    """The one-hand stance with both CoPs on their treads' back edges is held 4 s with the
    motors' 3 s average limit: no fall, no slip, the feet on their treads (separation at
    the contact frame < 5 mm) and the trailing 3 s mean within ``tau_max``. Without
    ``foot_hold`` the right foot's ankle moment outgrows what the edge holds when the
    average limit caps the holding arm (measured: a fall at 3.2 s, the right foot 66 mm off
    its tread)."""
    robot, bodies, state = one_hand_stance()
    traj = hold_trajectory(robot, state, 4.0)
    rep = execute(robot, traj, bodies, ExecutorConfig(foot_hold=FOOT_HOLD_OMEGA))
    assert rep.success and not rep.fall, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    assert max(rep.max_separation.values()) < 0.005
    assert rep.peak_average_ratio <= 1.0 + 1e-9
    free = execute(robot, traj, bodies)  # the default: no foot hold
    assert free.fall or max(free.max_separation.values()) > 0.02, free.reason


def test_foot_hold_torques_apply_a_restoring_moment_to_a_tilted_foot():
    """A foot tilted by 10 mrad about its contact's y axis gets, through the leg joints, the
    moment ``K e`` turning it back (``K = I omega^2``, ``I`` the ankle pitch joint's inertia,
    ``e`` the tilt beyond the deadband), i.e. the joint torques ``J_a^T [0; m]``; a flat foot
    at rest gets none, and a released foot (wrench bound 0) none either."""
    robot, _, state = one_hand_stance()
    traj = hold_trajectory(robot, state, 0.1)
    m = robot.model
    q = np.array(traj.q[0])
    M = pin.crba(m, m.createData(), q)
    hold = FootHold(robot, traj, 300.0, M)
    v = np.zeros(m.nv)
    np.testing.assert_allclose(hold.torques(q, v, 0), 0.0, atol=1e-6)
    k = [c.limb for c in traj.contacts].index("right_foot")
    ct = traj.contacts[k]
    lb = robot.limb("right_foot")
    pitch = robot.joint_index(lb.own_joints[-2])  # leg_right_5_joint, about the foot's y
    q_tilt = q.copy()
    q_tilt[7 + pitch] += 0.01
    tau = hold.torques(q_tilt, v, 0)
    data = m.createData()
    pin.computeJointJacobians(m, data, q_tilt)
    pin.updateFramePlacements(m, data)
    J = pin.getFrameJacobian(m, data, lb.frame_id, pin.LOCAL_WORLD_ALIGNED)
    moment = np.linalg.lstsq(J[3:, 6:].T, tau, rcond=None)[0]  # world axes
    np.testing.assert_allclose(J[3:, 6:].T @ moment, tau, atol=1e-9)
    e = ct.rotation.T @ pin.log3(ct.rotation @ data.oMf[lb.frame_id].rotation.T)
    e = np.sign(e) * np.maximum(np.abs(e) - hold.deadband, 0.0)
    K = hold.K[[f[0] for f in hold.feet].index(k)]
    assert abs(K[1] - M[6 + pitch, 6 + pitch] * 300.0**2) < 1e-9
    np.testing.assert_allclose(ct.rotation.T @ moment, K * e, rtol=1e-6, atol=1e-6)
    assert abs(e[1]) > 0.007 and e[0] == 0.0 and e[2] == 0.0  # the tilt is about y
    assert K[2] == 0.0
    released = FootHold(robot, traj, 300.0, M)
    released.u[:, k] = 0.0
    np.testing.assert_allclose(released.torques(q_tilt, v, 0), 0.0, atol=1e-9)
