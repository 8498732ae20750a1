"""Released feet held at their planned place as they unload (``ExecutorConfig.release_hold``,
:class:`ReleaseHold`)."""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin
from state_files import talos_states

from planner.connector import connect, hold_trajectory, time_trajectory
from planner.executor import ExecutorConfig, ReleaseHold, execute

#: Key poses 9 and 10 of the step-ladder plan at torque scale 1.0 with the ladder at 0.35 m
#: (``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param base_distance=0.35``):
#: the left foot leaves the floor (right foot on tread 1, both hands on the rails); its
#: planned CoP is at the heel's outer corner of the contact box.
RELEASE_FILE = Path(__file__).parent / "data" / "step_ladder_left_foot_release.json"


@cache
def left_foot_release():
    from scenes import make_scene

    robot, (a, b) = talos_states(RELEASE_FILE.name)
    return robot, make_scene("step_ladder", base_distance=0.35).bodies, a, b


@cache
def release_trajectory():
    robot, bodies, a, b = left_foot_release()
    return time_trajectory(robot, connect(robot, a, b, bodies), 7.28, dt=0.01)


def test_release_hold_pulls_an_unloading_foot_back_in_the_contact_plane():
    """A releasing foot 10 mm off its contact (in the plane and along the normal) gets,
    through its leg's joints, the force ``(1 - u) P K (p_c - p)`` back toward it in the
    contact plane (``tau = J_a^T [f; 0]``, ``K = Lambda omega^2``); none while fully loaded
    (``u = 1``), none once released (``u = 0``), none at its place, and a foot that is not
    released gets none."""
    robot, _, a, _ = left_foot_release()
    traj = hold_trajectory(robot, a, 0.1)
    k = [c.limb for c in traj.contacts].index("left_foot")
    u = np.ones((len(traj.times), len(traj.contacts)))
    u[:, k] = np.linspace(1.0, 0.0, len(u))
    traj = dataclasses.replace(traj, wrench_bounds=u)
    m = robot.model
    q = np.array(traj.q[0])
    M = pin.crba(m, m.createData(), q)
    hold = ReleaseHold(robot, traj, 100.0, M)
    assert [f[0] for f in hold.feet] == [k]  # the right foot stays loaded: not held
    v = np.zeros(m.nv)
    i = len(u) // 4
    # at its place (within the key pose's IK residual, ~1 um): next to no torque
    np.testing.assert_allclose(hold.torques(q, v, i), 0.0, atol=0.05)
    moved = q.copy()
    moved[:3] += [0.01, 0.0, 0.01]  # the whole robot: 10 mm along x and 10 mm up
    tau = hold.torques(moved, v, i)
    data = m.createData()
    pin.computeJointJacobians(m, data, moved)
    pin.updateFramePlacements(m, data)
    lb = robot.limb("left_foot")
    J = pin.getFrameJacobian(m, data, lb.frame_id, pin.LOCAL_WORLD_ALIGNED)
    f = np.linalg.lstsq(J[:3, 6:].T, tau, rcond=None)[0]  # world axes
    np.testing.assert_allclose(J[:3, 6:].T @ f, tau, atol=1e-9)
    ct = traj.contacts[k]
    _, _, p_c, P, K, _ = hold.feet[0]
    expected = (1.0 - u[i, k]) * P @ K @ (p_c - data.oMf[lb.frame_id].translation)
    np.testing.assert_allclose(f, expected, rtol=1e-6, atol=1e-6)
    assert abs(f @ ct.normal) < 1e-6 and f[0] < -20.0  # back, in the plane
    for j in (0, len(u) - 1):  # loaded; released
        np.testing.assert_allclose(hold.torques(moved, v, j), 0.0, atol=1e-9)


def test_release_hold_keeps_the_unloading_foot_from_sliding():
    """Talos' left foot leaving the floor (the planned CoP at its heel corner) with the
    release hold: until its release its contact frame stays within 10 mm of its contact in
    the contact plane, and within 5 mm while its measured normal force is above 40 N. Without
    it the foot rolls onto its corner and slides over 20 mm (measured: 23.9 mm; 4.3 mm with
    it): the base tilts 22 mrad as the foot unloads, at the end of the nearly straight leg,
    and the hip yaw (135 N m/rad) lags under the planned foot wrench the floor no longer
    gives."""
    robot, bodies, _, _ = left_foot_release()
    tr = release_trajectory()
    k = [c.limb for c in tr.contacts].index("left_foot")
    # measured with Bullet's margin: with exact hulls the free foot slips 11.9 mm and succeeds
    held = execute(robot, tr, bodies, ExecutorConfig(release_hold=100.0, exact_hulls=False))
    free = execute(robot, tr, bodies, ExecutorConfig(release_hold=0.0, exact_hulls=False))
    assert held.success, held.reason
    assert held.max_slip["left_foot"] < 0.01
    loaded = held.wrenches[:, k, 2] > 40.0
    assert loaded.sum() > 100 and np.nanmax(held.slip[loaded, k]) < 0.005
    assert not free.success and free.max_slip["left_foot"] > 0.02, free.reason
