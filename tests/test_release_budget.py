"""The contact-only CoM window of :mod:`planner.budget` (Eq. 3 and |F| <= F_max), used by
bench/bench_release_budget.py and bench/bench_ladder_step.py."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from planner import budget
from planner.contact import ContactState
from planner.robot import GRAVITY
from scenes.generators import foot_limits, hand_limits

MASS = 58.0  # [kg]: 569 N, within the two feet's F_max_z of 2 x 500 N


def _foot(limb, x, y=0.0):
    return ContactState(limb, np.array([x, y, 0.0]), np.eye(3), foot_limits())


def _hand_on_bar(limb, x, y, z):
    """A hand on a vertical surface ahead of the robot: contact z (normal) along world -x."""
    R = np.column_stack([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    return ContactState(limb, np.array([x, y, z]), R, hand_limits())


def test_two_flat_feet_give_their_cop_region():
    """Two level feet side by side at x = 0: the CoM x window is the CoP range +-l_x."""
    feet = [_foot("left_foot", 0.0, 0.085), _foot("right_foot", 0.0, -0.085)]
    lo, hi = budget.com_window(feet, MASS)
    assert lo == pytest.approx(-0.05, abs=1e-7) and hi == pytest.approx(0.05, abs=1e-7)


def test_staggered_feet_window_is_cut_by_f_max():
    """Feet at x = -0.1 and 0.1: the CoM could go to a patch's outer edge (+-0.15 m) only
    with one foot carrying the whole weight; F_max_z = 500 N per foot cuts it to
    (500 N x 0.15 m + (W - 500 N) x 0.05 m) / W."""
    feet = [_foot("left_foot", 0.1, 0.085), _foot("right_foot", -0.1, -0.085)]
    lo, hi = budget.com_window(feet, MASS)
    w = MASS * GRAVITY
    edge = (500.0 * 0.15 - (w - 500.0) * 0.05) / w
    assert lo == pytest.approx(-edge, abs=1e-7) and hi == pytest.approx(edge, abs=1e-7)
    assert edge < 0.15 - 0.02


def test_weight_beyond_the_normal_force_budget_has_no_window():
    """F_max bounds the feet's normal forces (2 x 500 N): a 120 kg robot has no window."""
    feet = [_foot("left_foot", 0.0, 0.085), _foot("right_foot", 0.0, -0.085)]
    assert budget.com_window(feet, 120.0) is None


def test_a_hand_ahead_lets_the_com_go_behind_the_feet():
    """A hand pulling on a wall 0.4 m ahead, 1 m up, holds a CoM behind the feet's patches;
    releasing it (release_windows) gives back the feet's window."""
    feet = [_foot("left_foot", 0.0, 0.085), _foot("right_foot", 0.0, -0.085)]
    hand = _hand_on_bar("right_hand", 0.4, -0.15, 1.0)
    lo, hi = budget.com_window([*feet, hand], MASS)
    assert lo < -0.05 - 0.01 and hi >= 0.05
    state = SimpleNamespace(contacts=(*feet, hand))
    wins = budget.release_windows(state, MASS)
    assert set(wins) == {"left_foot", "right_foot", "right_hand"}
    assert wins["right_hand"] == pytest.approx((-0.05, 0.05), abs=1e-7)
    # one foot (F_max_z 500 N) and the hand (F_max along the wall 0.3 x 50 + 50 = 65 N)
    # cannot carry 569 N
    assert wins["left_foot"] is None and wins["right_foot"] is None


def test_bad_arguments_are_named():
    feet = [_foot("left_foot", 0.0)]
    with pytest.raises(ValueError, match="axis"):
        budget.com_window(feet, MASS, axis=2)
    with pytest.raises(ValueError, match="mass"):
        budget.com_window(feet, -1.0)
    assert budget.com_window([], MASS) is None
