"""Shared fixtures: robots and simple stances built from forward kinematics."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from planner.contact import ContactState, TFMLimits, scale_f_cst
from planner.robot import load_robot


@pytest.fixture(scope="session")
def talos():
    return load_robot("talos")


@pytest.fixture(scope="session")
def g1():
    return load_robot("g1")


def stance_at(robot, q, limbs, limits=None):
    """Contacts placed where the limbs' contact frames are at ``q`` (mass-scaled F_cst)."""
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    lim = scale_f_cst(limits or TFMLimits(), robot.mass)
    out = []
    for name in limbs:
        M = data.oMf[robot.limb(name).frame_id]
        out.append(ContactState(name, M.translation.copy(), M.rotation.copy(), lim))
    return out


@pytest.fixture
def double_support(talos):
    q = np.array(talos.q_reference)
    return q, stance_at(talos, q, ["right_foot", "left_foot"])
