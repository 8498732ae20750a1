"""Shared fixtures: robots and simple stances built from forward kinematics."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from planner.contact import ContactState, TFMLimits, scale_f_cst
from planner.ik import collision_checker, touched_bodies
from planner.robot import load_robot
from planner.verify import check_state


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


def assert_states_check(robot, bodies, states, clearance: float = 1.5e-3) -> None:
    """Every state passes :func:`planner.verify.check_state` (RNEA equilibrium, torques,
    Eq. 3, contact poses, |BRLV| <= 1), is flagged feasible, and keeps ``clearance`` [m] to
    ``bodies`` and to itself (a contact's distal links against its own surface excepted)."""
    checker = collision_checker(robot, tuple(bodies))
    for s in states:
        chk = check_state(robot, s.q, s.contacts, s.wrenches, s.tau)
        assert chk.ok() and s.feasible, (s, chk)
        ignore = touched_bodies(checker, s.contacts, 0.01)
        assert checker.min_clearance(s.q, ignore).value >= -clearance, s


@pytest.fixture
def double_support(talos):
    q = np.array(talos.q_reference)
    return q, stance_at(talos, q, ["right_foot", "left_foot"])


def assert_whole_plan_executed(segments, n_states: int) -> None:
    """Every segment of a plan of ``n_states`` key poses executed successfully
    (:func:`planner.playback.execute_states`), at a duration inside its window, with no fall,
    no grasp lost, every contact slipping less than 2 cm and the applied torques within the
    motors' instantaneous (``tau_max / 0.7``) and 3 s average (``tau_max``) limits."""
    assert len(segments) == n_states - 1
    failed = [(k, s.reason) for k, s in enumerate(segments) if not s.success]
    assert not failed, failed
    for k, s in enumerate(segments):
        rep = s.report
        assert s.window is not None and s.window[0] <= s.duration <= s.window[1], k
        assert not rep.fall and not rep.lost_grasp, k
        assert max(np.nan_to_num(list(rep.max_slip.values()))) < 0.02, (k, rep.max_slip)
        assert rep.peak_tau_ratio <= 1.0 + 1e-9, k
        assert rep.peak_average_ratio <= 1.0 + 1e-9, k
