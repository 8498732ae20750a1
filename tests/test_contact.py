"""TFM limits (Eq. 3) and the BRLV normaliser."""

import numpy as np
import pytest

from planner.contact import F0_HAND_LADDER, F_CST_HAND, ContactState, TFMLimits, scale_f_cst
from planner.exceptions import InvalidInput


def test_friction_cone_rows():
    """A wrench is inside Eq. 3 exactly when friction, CoP and torsion bounds hold."""
    lim = TFMLimits(mu_xy=0.5, mu_z=0.1, l_x=0.1, l_y=0.05)
    fz = 100.0
    assert lim.violation([49.9, -49.9, fz, 4.9, -9.9, 9.9]) < 0
    assert lim.violation([50.1, 0, fz, 0, 0, 0]) == pytest.approx(0.1)
    assert lim.violation([0, 0, fz, 5.1, 0, 0]) == pytest.approx(0.1)  # n_x <= l_y f_z
    assert lim.violation([0, 0, fz, 0, 10.1, 0]) == pytest.approx(0.1)  # n_y <= l_x f_z
    assert lim.violation([0, 0, -1.0, 0, 0, 0]) == pytest.approx(1.0)  # unilateral


def test_allowance_lets_a_hand_pull():
    """F0 lets a grasp pull and shear without normal force, up to the allowance."""
    lim = TFMLimits(f0=F0_HAND_LADDER, f_cst=F_CST_HAND)
    # pulling (f_z < 0) also shrinks the friction bound: |f_x| <= 0.3 f_z + 50 = 35.3 N
    assert lim.violation([35, 0, -49, 7.5, 0, 0]) < 0
    assert lim.violation([36, 0, -49, 0, 0, 0]) > 0
    assert lim.violation([0, 0, -51, 0, 0, 0]) > 0


def test_f_max_is_m_plus_f_cst_plus_f0():
    """F_max = M+ F_cst + F0 with the paper's hand values."""
    lim = TFMLimits(mu_xy=0.3, mu_z=0.1, l_x=0.05, l_y=0.05, f0=F0_HAND_LADDER, f_cst=F_CST_HAND)
    np.testing.assert_allclose(lim.f_max(), [65, 65, 100, 12.5, 12.5, 15])


def test_mass_scaling_of_f_cst():
    """F_cst scales with robot mass / 58 kg, F0 does not."""
    lim = scale_f_cst(TFMLimits(f0=F0_HAND_LADDER, f_cst=F_CST_HAND), 116.0)
    np.testing.assert_allclose(lim.f_cst, [0, 0, 100, 0, 0, 0])
    np.testing.assert_allclose(lim.f0, F0_HAND_LADDER)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mu_xy": -0.1},
        {"mu_z": float("nan")},
        {"f0": [1, 2, 3]},
        {"f_cst": [0, 0, -1, 0, 0, 0]},
        {"bilateral": "yes"},
        {"l_x": "0.05"},
    ],
)
def test_bad_limits_name_the_field(kwargs):
    """Malformed limits raise InvalidInput naming the field."""
    with pytest.raises(InvalidInput) as e:
        TFMLimits(**kwargs)
    assert next(iter(kwargs)) in str(e.value)


def test_contact_state_rejects_nan_and_bad_rotation():
    """A NaN position or a non-rotation matrix is refused, naming the field."""
    with pytest.raises(InvalidInput, match="position"):
        ContactState("left_foot", [0, np.nan, 0], np.eye(3))
    with pytest.raises(InvalidInput, match="rotation"):
        ContactState("left_foot", [0, 0, 0], 2 * np.eye(3))


def test_round_trip_dict():
    """to_dict / from_dict reproduce the limits; unknown keys are refused."""
    lim = TFMLimits(mu_xy=0.7, bilateral=True, f0=F0_HAND_LADDER, f_cst=F_CST_HAND)
    back = TFMLimits.from_dict(lim.to_dict())
    np.testing.assert_array_equal(back.f_max(), lim.f_max())
    assert back.bilateral
    with pytest.raises(InvalidInput, match="unknown keys"):
        TFMLimits.from_dict({**lim.to_dict(), "mu": 1})


@pytest.mark.parametrize(
    "lim",
    [
        TFMLimits(),
        TFMLimits(mu_xy=0.5, mu_z=0.07, l_x=0.1, l_y=0.03, bilateral=True),
        TFMLimits(f0=F0_HAND_LADDER, f_cst=F_CST_HAND),
    ],
)
def test_cached_normalised_rows_equal_the_formula(lim):
    """The cached F_max and unit-norm Eq. 3 rows equal C diag(F_max) / |row|, bit for bit."""
    np.testing.assert_array_equal(lim.f_max_readonly, lim.f_max())
    C, d = lim.inequalities()
    Cf = C * lim.f_max()
    s = np.linalg.norm(Cf, axis=1)
    Cn, dn = lim.normalised_inequalities
    np.testing.assert_array_equal(Cn, Cf / s[:, None])
    np.testing.assert_array_equal(dn, d / s)
    for arr in (lim.f_max_readonly, Cn, dn):
        assert not arr.flags.writeable
    assert lim.normalised_inequalities is lim.normalised_inequalities  # computed once


def _tangential_capacity(lim: TFMLimits, angle: float, fz: float = 100.0) -> float:
    """Largest |f_t| [N] in direction ``angle`` [rad] with ``C F <= d`` at normal force fz."""
    C, d = lim.inequalities()
    u = np.array([np.cos(angle), np.sin(angle), 0, 0, 0, 0])
    base = np.array([0, 0, fz, 0, 0, 0])
    coef, room = C @ u, d - C @ base
    return float(np.min(room[coef > 1e-12] / coef[coef > 1e-12]))


@pytest.mark.parametrize("f0", [np.zeros(6), np.array([8.0, 8.0, 0, 0, 0, 0])])
def test_octagon_friction_is_inside_the_coulomb_cone(f0):
    """Eq. 3's box reaches sqrt(2) (mu f_z + f0) diagonally; the octagon never leaves the
    circle mu f_z + f0 and loses at most 1 - cos(pi/8) of it, in every direction."""
    box = TFMLimits(mu_xy=0.3, f0=f0)
    octagon = TFMLimits(mu_xy=0.3, f0=f0, friction_cone="octagon")
    radius = 0.3 * 100.0 + f0[0]
    angles = np.linspace(0.0, 2 * np.pi, 145)  # 2.5 deg: the vertices at 22.5 + k 45 deg
    cap = np.array([_tangential_capacity(octagon, a) for a in angles])
    assert np.all(cap <= radius * (1 + 1e-9))
    assert np.all(cap >= radius * np.cos(np.pi / 8) * (1 - 1e-9))
    assert cap.max() == pytest.approx(radius)  # the octagon's vertices are on the circle
    assert _tangential_capacity(box, np.pi / 4) == pytest.approx(np.sqrt(2) * radius)
    # the other rows (normal force, CoP, torsion) are Eq. 3's
    np.testing.assert_array_equal(octagon.inequalities()[0][2:5], box.inequalities()[0][2:5])


def test_friction_cone_round_trips_and_rejects_unknown_names():
    lim = TFMLimits(mu_xy=0.4, friction_cone="octagon")
    back = TFMLimits.from_dict(lim.to_dict())
    assert (back.friction_cone, back.mu_xy) == ("octagon", 0.4)
    np.testing.assert_array_equal(back.inequalities()[0], lim.inequalities()[0])
    assert "friction_cone" not in TFMLimits().to_dict()  # plan files unchanged by default
    with pytest.raises(InvalidInput, match=r"friction_cone.*pyramid"):
        TFMLimits(friction_cone="circle")


def test_contact_from_candidate_names_an_unknown_limb_and_a_bad_mass():
    """An unknown limb raises LimbNotFound listing the valid ones; a mass that is not finite
    and positive raises InvalidInput naming ``robot_mass`` (it was reported as a negative
    ``f_cst``, or as a NaN ``f0``)."""
    from planner.contact import contact_from_candidate
    from planner.exceptions import LimbNotFound
    from scenes import make_scene

    cand = make_scene("step_ladder").candidates[0]
    with pytest.raises(LimbNotFound, match="right_hand"):
        contact_from_candidate("tail", cand, 90.0)
    for mass in (-1.0, 0.0, float("nan"), True):
        with pytest.raises(InvalidInput) as info:
            contact_from_candidate(cand.limbs[0], cand, mass)
        assert info.value.field == "robot_mass"
    c = contact_from_candidate(cand.limbs[0], cand, 58.0)  # HRP-2's mass: the paper's values
    assert np.allclose(c.limits.f_cst, cand.limits.f_cst)
