"""The contact-only BRLV floor of :mod:`planner.budget` (least max |BRLV| over the contact
elements; torques left out), used by bench/bench_rock_remove.py."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import stance_at

from planner import budget
from planner.contact import ContactState, TFMLimits
from planner.robot import GRAVITY
from planner.statics import optimize_brlv
from scenes.generators import foot_limits

MASS = 58.0  # [kg] (HRP-2): W = 569 N
W = MASS * GRAVITY
ROCK_HAND = TFMLimits(mu_xy=1.0, mu_z=1.0, l_x=0.1, l_y=0.1, f_cst=(0.0, 0.0, 50.0, 0, 0, 0))


def _foot(limb, x, y=0.0):
    return ContactState(limb, np.array([x, y, 0.0]), np.eye(3), foot_limits())


def _hand_on_wall(limb, x, y, z):
    """A hand on a vertical rock face ahead of the robot: contact normal along world -x."""
    R = np.column_stack([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    return ContactState(limb, np.array([x, y, z]), R, ROCK_HAND)


def test_two_level_feet_share_the_weight():
    """Two level feet, CoM free: each carries W / 2, so the floor is W / (2 x 500 N), with
    no tangential force or moment."""
    feet = [_foot("left_foot", 0.0, 0.085), _foot("right_foot", 0.0, -0.085)]
    f = budget.brlv_floor(feet, MASS)
    assert f.value == pytest.approx(W / 1000.0, abs=1e-7)
    assert f.wrenches[:, 2].sum() == pytest.approx(W, abs=1e-6)


def test_one_foot_alone_is_above_one():
    """One foot must carry W = 569 N > F_max_z = 500 N: the floor W / 500 N exceeds 1."""
    f = budget.brlv_floor([_foot("left_foot", 0.0)], MASS)
    assert f.value == pytest.approx(W / 500.0, abs=1e-7) and f.value > 1.0


def test_hands_on_vertical_faces_carry_only_friction():
    """One foot and two hands on vertical faces (mu = 1): a hand holds weight by friction,
    at most its tangential F_max (mu x 50 N), and needs as much normal force, so the floor is
    W / (500 + 2 x 50) N, the rock wall's one-foot budget (0.95 for any mass-scaled F_cst)."""
    stance = [
        _foot("left_foot", 0.0, 0.085),
        _hand_on_wall("right_hand", 0.35, -0.3, 1.0),
        _hand_on_wall("left_hand", 0.35, 0.3, 1.0),
    ]
    f = budget.brlv_floor(stance, MASS)
    assert f.value == pytest.approx(W / 600.0, abs=1e-6)
    # the hands' normal forces push the robot back: the CoM must be ahead of the foot
    # (toward the wall) by more than the foot's CoP half-size
    assert f.com_xy[0] > 0.05
    # and that CoM is the only one near the floor: at the foot's centre it is above 1
    at_foot = budget.brlv_floor(stance, MASS, com_xy=(0.0, 0.085))
    assert at_foot is None or at_foot.value > 1.0


def test_fixed_com_never_beats_the_free_floor_and_matches_the_window():
    """Fixing the CoM can only raise the floor; inside :func:`budget.com_window` (x) there
    is a y with floor <= 1, outside it none."""
    stance = [
        _foot("left_foot", 0.0, 0.085),
        _foot("right_foot", 0.1, -0.085),
        _hand_on_wall("right_hand", 0.35, -0.3, 1.0),
    ]
    free = budget.brlv_floor(stance, MASS)
    lo, hi = budget.com_window(stance, MASS)
    for x in np.linspace(lo - 0.05, hi + 0.05, 9):
        best = min(
            (
                f.value
                for y in np.linspace(-0.3, 0.3, 61)
                if (f := budget.brlv_floor(stance, MASS, com_xy=(x, y))) is not None
            ),
            default=np.inf,
        )
        assert best >= free.value - 1e-9
        if lo + 1e-3 < x < hi - 1e-3:
            assert best <= 1.0 + 1e-9, x
        elif x < lo - 1e-3 or x > hi + 1e-3:
            assert best > 1.0, x


def test_a_robot_state_is_never_below_its_floor(talos):
    """The wrench QP's state on Talos' double support (torques included) has max |BRLV| at
    least the floor at its CoM."""
    q = np.array(talos.q_reference)
    contacts = stance_at(talos, q, ["right_foot", "left_foot"])
    sol = optimize_brlv(talos, q, contacts, "daqp")
    com = pin.centerOfMass(talos.model, talos.model.createData(), q)
    f = budget.brlv_floor(contacts, talos.mass, com_xy=com[:2])
    contact_part = max(
        float(np.abs(w / c.limits.f_max()).max())
        for w, c in zip(sol.wrenches, contacts, strict=True)
    )
    assert sol.brlv.max_abs >= f.value - 1e-6
    assert contact_part >= f.value - 1e-6


def test_bad_arguments():
    assert budget.brlv_floor([], MASS) is None
    with pytest.raises(ValueError, match="mass"):
        budget.brlv_floor([_foot("left_foot", 0.0)], 0.0)
