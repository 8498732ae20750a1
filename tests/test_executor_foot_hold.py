"""Loaded feet held flat on their contacts (``ExecutorConfig.foot_hold``, :class:`FootHold`)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin
from state_files import talos_states

from planner.connector import hold_trajectory
from planner.executor import FOOT_HOLD_OMEGA, Executor, ExecutorConfig, FootHold

#: Key pose 25 of the step-ladder plan at torque scale 1.0 with the ladder at 0.35 m
#: (``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param base_distance=0.35
#: --lift-off-check``): a one-hand stance (left hand on tread 6, right foot on tread 2, left
#: foot on tread 4), both heels overhanging their treads, the planned CoPs on the treads' back
#: edges (35 mm behind the contact frames; the right foot at its F_max of 778 N).
STANCE_FILE = Path(__file__).parent / "data" / "step_ladder_one_hand_stance.json"


@cache
def one_hand_stance():
    from scenes import make_scene

    robot, (state,) = talos_states(STANCE_FILE.name)
    return robot, make_scene("step_ladder", base_distance=0.35).bodies, state


class _TiltLog(Executor):
    """An executor that records, at every recorded sample, each foot's tilt [rad] (contact x
    and y) from its contact's orientation."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.tilt: dict[str, list[float]] = {}

    def _foot_wrench(self, contact):
        _, R = self.contact_pose(contact.limb)
        e = contact.rotation.T @ pin.log3(contact.rotation @ R.T)
        self.tilt.setdefault(contact.limb, []).append(float(np.linalg.norm(e[:2])))
        return super()._foot_wrench(contact)


def test_one_hand_stance_on_tread_edges_is_held_with_the_feet_flat():
    """The one-hand stance with both CoPs on their treads' back edges is held 4 s with the
    motors' 3 s average limit and the default foot hold: no fall, slips below 10 mm, the feet
    tilted less than 20 mrad from their treads all along (measured: 14 mrad at most, the
    right foot, once the average limit caps the holding arm) and the trailing 3 s mean within
    ``tau_max``. Without ``foot_hold`` the right foot turns about its tread's edge (measured:
    a fall at 3.2 s, the foot tilted 1.56 rad and 66 mm off its tread)."""
    robot, bodies, state = one_hand_stance()
    traj = hold_trajectory(robot, state, 4.0)
    assert ExecutorConfig().foot_hold == FOOT_HOLD_OMEGA > 0
    with _TiltLog(robot, bodies) as ex:
        rep = ex.execute(traj)
    assert rep.success and not rep.fall, rep.reason
    assert max(rep.max_slip.values()) < 0.01
    assert max(rep.max_separation.values()) < 0.005
    assert max(max(t) for t in ex.tilt.values()) < 0.02, {k: max(t) for k, t in ex.tilt.items()}
    assert rep.peak_average_ratio <= 1.0 + 1e-9
    with _TiltLog(robot, bodies, ExecutorConfig(foot_hold=0.0)) as ex:
        free = ex.execute(traj)
    assert free.fall or max(free.max_separation.values()) > 0.02, free.reason
    assert max(ex.tilt["right_foot"]) > 0.1


def test_foot_hold_torques_turn_a_tilted_foot_back_through_its_ankle():
    """A foot tilted by 10 mrad about its contact's y axis gets from its ankle joints the
    moment ``K e`` turning it back (``K = I omega^2``, ``I`` the ankle pitch joint's inertia,
    ``e`` the tilt beyond the deadband): each ankle joint its part about its own axis,
    ``tau_a = z_a . m``, and no other joint any torque; a flat foot at rest gets none, and a
    released foot (wrench bound 0) none either."""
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
    roll = robot.joint_index(lb.own_joints[-1])  # leg_right_6_joint, about the foot's x
    q_tilt = q.copy()
    q_tilt[7 + pitch] += 0.01
    tau = hold.torques(q_tilt, v, 0)
    others = np.ones(len(tau), dtype=bool)
    others[[pitch, roll]] = False
    np.testing.assert_array_equal(tau[others], 0.0)  # the ankle alone
    data = m.createData()
    pin.computeJointJacobians(m, data, q_tilt)
    pin.updateFramePlacements(m, data)
    e = ct.rotation.T @ pin.log3(ct.rotation @ data.oMf[lb.frame_id].rotation.T)
    e = np.sign(e) * np.maximum(np.abs(e) - hold.deadband, 0.0)
    assert abs(e[1]) > 0.007 and e[0] == 0.0 and e[2] == 0.0  # the tilt is about y
    K = hold.K[[f[0] for f in hold.feet].index(k)]
    assert abs(K[1] - M[6 + pitch, 6 + pitch] * 300.0**2) < 1e-9
    assert K[2] == 0.0
    moment = ct.rotation @ (K * e)  # world axes
    J = pin.getFrameJacobian(m, data, lb.frame_id, pin.LOCAL_WORLD_ALIGNED)
    axes = J[3:, 6 + np.array([pitch, roll])]  # the ankle joints' axes, world
    np.testing.assert_allclose(tau[[pitch, roll]], axes.T @ moment, rtol=1e-9, atol=1e-9)
    assert abs(tau[pitch]) > 0.9 * np.linalg.norm(moment)  # nearly all of it the pitch's
    released = FootHold(robot, traj, 300.0, M)
    released.u[:, k] = 0.0
    np.testing.assert_allclose(released.torques(q_tilt, v, 0), 0.0, atol=1e-9)
