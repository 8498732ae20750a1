"""Robot profiles loaded from example-robot-data."""

import numpy as np
import pinocchio as pin
import pytest

from planner.exceptions import FrameNotFound, InvalidInput, LimbNotFound, RobotNotFound
from planner.robot import LIMBS, load_robot


@pytest.mark.parametrize("name, mass", [("talos", 90.27), ("g1", 33.34)])
def test_profiles(name, mass):
    """Both profiles load with four limbs, their mass and torque limits = effort x scale."""
    r = load_robot(name, torque_scale=0.5)
    assert r.mass == pytest.approx(mass, abs=0.01)
    assert set(r.limbs) == set(LIMBS)
    np.testing.assert_allclose(r.tau_max, 0.5 * r.model.effortLimit[6:])
    assert r.tau_max.shape == (r.model.nv - 6,)


def test_reference_posture_has_soles_on_the_floor(talos):
    """At q_reference both soles lie on z = 0 with their normals up."""
    d = talos.model.createData()
    pin.framesForwardKinematics(talos.model, d, talos.q_reference)
    for foot in talos.feet:
        M = d.oMf[talos.limb(foot).frame_id]
        assert abs(M.translation[2]) < 1e-9
        assert M.rotation[2, 2] > 0.999


def test_limb_chains(talos):
    """A hand's chain holds torso and arm joints; a foot's the six leg joints."""
    hand = talos.limb("left_hand")
    assert hand.joints[:2] == ("torso_1_joint", "torso_2_joint")
    assert hand.joints[-1] == "arm_left_7_joint"
    assert talos.limb("right_foot").joints == tuple(f"leg_right_{i}_joint" for i in range(1, 7))
    for limb in talos.limbs.values():
        assert [talos.joint_names[i] for i in limb.tau_indices] == list(limb.joints)
        # own_v: the own joints' velocity indices (actuated index + 6 for the free flyer)
        own = [talos.joint_names.index(n) + 6 for n in limb.own_joints]
        assert limb.own_v.tolist() == own and limb.own_joints == limb.joints[-len(own) :]


def test_unknown_names_list_the_valid_ones(talos):
    """Unknown robot, limb or frame: the error lists the valid names."""
    with pytest.raises(RobotNotFound, match="talos"):
        load_robot("hrp2")
    with pytest.raises(LimbNotFound, match="left_hand"):
        talos.limb("tail")
    with pytest.raises(FrameNotFound, match="base_link"):
        talos.frame_id("nose")
    for bad in (0, -1, float("nan"), "x"):
        with pytest.raises(InvalidInput, match="torque_scale"):
            load_robot("talos", torque_scale=bad)


def test_configuration_checks(talos):
    """A configuration of the wrong size or with NaN is refused."""
    with pytest.raises(InvalidInput, match="shape"):
        talos.check_configuration(np.zeros(3))
    q = np.array(talos.q_reference)
    q[10] = np.nan
    with pytest.raises(InvalidInput, match="finite"):
        talos.check_configuration(q)


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_unloaded_joints_are_those_whose_subtree_holds_no_contact(name):
    """``Robot.unloaded_joints(limbs)`` equals its definition through Pinocchio's subtrees:
    the 1-dof joints whose subtree contains none of the limbs' contact frames' parent joints
    (unlocked only, unless ``locked``), for every subset of the limbs."""
    import itertools

    robot = load_robot(name)
    m = robot.model
    for k in range(len(LIMBS) + 1):
        for limbs in itertools.combinations(LIMBS, k):
            loaded = {m.frames[robot.limb(lb).frame_id].parentJoint for lb in limbs}
            free = [j for j in range(2, m.njoints) if not loaded.intersection(m.subtrees[j])]
            expect = [m.joints[j].idx_v for j in free]
            unlocked = [v for v in expect if not robot.locked[v - 6]]
            assert robot.unloaded_joints(limbs).tolist() == unlocked
            assert robot.unloaded_joints(limbs, locked=True).tolist() == expect
    with pytest.raises(LimbNotFound):
        robot.unloaded_joints(["tail"])
