"""Loaded feet held flat on their contacts (``ExecutorConfig.foot_hold``, :class:`FootHold`)."""

from __future__ import annotations

import json
from functools import cache

import numpy as np
import pinocchio as pin

from planner.connector import hold_trajectory
from planner.executor import ExecutorConfig, FootHold, execute
from planner.plan_io import FORMAT, plan_from_dict
from planner.robot import load_robot

#: Key pose 25 of the step-ladder plan at torque scale 1.0 with the ladder at 0.35 m
#: (``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param base_distance=0.35
#: --lift-off-check``): a one-hand stance (left hand on tread 6, right foot on tread 2, left
#: foot on tread 4), both heels overhanging their treads, the planned CoPs on the treads' back
#: edges (35 mm behind the contact frames; the right foot at its F_max of 778 N).
STANCE = (
    '{"phase":"remove","target_limb":"right_hand","q":[0.3005812633100254,-0.07276456937442873,'
    "1.427266172158921,0.22513542028307504,0.05503083885784027,0.14677037612332838,0.9616361609"
    "263568,-0.349065850399,-0.4510515164558853,-1.754612719964821,1.3038684880445746,0.2585247"
    "3303899665,0.02146763546216343,-0.36540108665487375,-0.5236,-0.7157749528963497,0.24726995"
    "220020134,0.2686493935137258,0.09543688040517406,-0.5680960005876369,0.59646048127333,-0.4"
    "6542981507320547,1.0538206744479854,0.02947159443115552,-1.5692803976295875,0.189051388616"
    "4973,-0.5259295181806808,0.39863590324062503,0.0,0.5995040604916566,-0.43191047224951107,-"
    "0.2587905102599388,-1.0966589488681668,-0.04014795235127743,-0.3556652746819845,-0.6981317"
    '00798,0.0,0.0,0.0],"com":[0.41400452332395055,-0.07187324077142068,1.3041031306268709],"co'
    'ntacts":[{"limb":"left_hand","frame":{"parent":"gripper_left_base_link","translation":[0.0'
    ',0.0,-0.1],"rotation":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]},"position":[0.816764281'
    '119443,0.2,1.2],"rotation":[[-0.0,1.0,0.0],[-1.0,0.0,0.0],[-0.0,0.0,1.0]],"wrench":[-8.390'
    "838790430557,72.72927990235893,-16.971917566849584,-14.138287609835045,-1.823828210928833,"
    '-0.09837738020036313],"limits":{"mu_xy":0.3,"mu_z":0.1,"l_x":0.05,"l_y":0.05,"bilateral":f'
    'alse,"f0":[77.8208551724138,77.8208551724138,77.8208551724138,15.564171034482758,15.564171'
    '034482758,15.564171034482758],"f_cst":[0.0,0.0,77.8208551724138,0.0,0.0,0.0]},"f_max":[101'
    ".16711172413794,101.16711172413794,155.6417103448276,19.455213793103447,19.455213793103447"
    ',23.34625655172414],"label":"step6/left_hand"},{"limb":"right_foot","frame":{"parent":"rig'
    'ht_sole_link","translation":[0.0,0.0,0.0],"rotation":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0'
    ',1.0]]},"position":[0.530588093706481,-0.1,0.4],"rotation":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0'
    '.0,0.0,1.0]],"wrench":[-120.48788429498742,2.941421934867135,743.3271896637273,1.451433092'
    '1567817,24.56328155612084,14.795970438294114],"limits":{"mu_xy":0.3,"mu_z":0.1,"l_x":0.035'
    ',"l_y":0.05,"bilateral":false,"f0":[0.0,0.0,0.0,0.0,0.0,0.0],"f_cst":[0.0,0.0,778.20855172'
    '41379,0.0,0.0,0.0]},"f_max":[233.46256551724136,233.46256551724136,778.2085517241379,38.91'
    '04275862069,27.23729931034483,77.8208551724138],"label":"step2/right"},{"limb":"left_foot"'
    ',"frame":{"parent":"left_sole_link","translation":[0.0,0.0,0.0],"rotation":[[1.0,0.0,0.0],'
    '[0.0,1.0,0.0],[0.0,0.0,1.0]]},"position":[0.676176187412962,0.1,0.8],"rotation":[[1.0,0.0,'
    '0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]],"wrench":[47.7647228833342,-11.334906509541572,159.21574'
    '29444474,0.7090658507460812,5.572551003055661,15.92157429444475],"limits":{"mu_xy":0.3,"mu'
    '_z":0.1,"l_x":0.035,"l_y":0.05,"bilateral":false,"f0":[0.0,0.0,0.0,0.0,0.0,0.0],"f_cst":[0'
    '.0,0.0,778.2085517241379,0.0,0.0,0.0]},"f_max":[233.46256551724136,233.46256551724136,778.'
    '2085517241379,38.9104275862069,27.23729931034483,77.8208551724138],"label":"step4/left"}],'
    '"tau":[-28.13925365786791,12.424604494174236,49.41151526579156,24.608840019650223,0.341512'
    "1709079359,0.5007964161211156,-29.467658943106148,31.80294357860663,67.63220651248272,-13."
    "372002401787253,-35.41572929747066,-1.7691379196867212,42.02633141643524,-59.5114789995992"
    "34,26.810017105684366,-6.522850018114758,-9.673454342133478,-7.320796789124554,-0.08808686"
    "14671106,0.23616647095455107,0.14382111214137153,0.029507525542770224,-2.3369544161177758,"
    "5.954423969110502,2.554069086250554,-5.302898561081771,0.5767266848462745,-0.0681050912244"
    '5477,-1.631631710618476,0.010090603193313783,-1.4423212428955963,-0.05004223492788423],"br'
    'lv_max":0.9551773596124968,"feasible":true}'
)


@cache
def one_hand_stance():
    from scenes import make_scene

    robot = load_robot("talos", torque_scale=1.0)
    d = {
        "format": FORMAT,
        "robot": {"name": "talos", "torque_scale": 1.0, "joint_names": list(robot.joint_names)},
        "scene": {"bodies": []},
        "states": [json.loads("".join(STANCE))],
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
    rep = execute(robot, traj, bodies)
    assert rep.success and not rep.fall, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    assert max(rep.max_separation.values()) < 0.005
    assert rep.peak_average_ratio <= 1.0 + 1e-9
    free = execute(robot, traj, bodies, ExecutorConfig(foot_hold=0.0))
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
