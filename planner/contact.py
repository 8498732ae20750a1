"""Contact states and their TFM limitations (paper, Eq. 3).

A contact wrench ``F = (f, n)`` is the force [N] and moment [N m] that the environment exerts
on the robot, expressed in the contact frame at the contact point; the contact frame's z axis
is the surface normal pointing into the robot.

Eq. 3 bounds each component of ``F`` by a term proportional to the normal force ``f_z`` plus
an allowance ``F0``::

    -(M- F + F0) <= F <= (M+ F + F0)

with the rows of ``M+-`` acting on ``f_z``: ``mu_xy`` for ``f_x`` and ``f_y`` (friction),
``b+-`` for ``f_z``, ``l_y`` for ``n_x`` and ``l_x`` for ``n_y`` (centre of pressure inside the
patch of half sizes ``l_x``, ``l_y``) and ``mu_z`` for ``n_z`` (torsional friction).
``b+ = 1`` always (pushing is unbounded by this row), ``b- = 0`` for a unilateral contact
(``f_z >= -f0_z``: no pull beyond the allowance) and ``b- = 1`` when ``bilateral`` is set, the
literal reading of the paper (``2 f_z >= -f0_z``).

BRLV normalises the wrench by ``F_max = M+ F_cst + F0`` (paper, Section III-A-2) with a
constant vector ``F_cst``: the paper uses 50 N (hands) and 500 N (legs) of normal force for the
58 kg HRP-2. :func:`scale_f_cst` rescales it for another robot mass.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from planner.checks import is_real
from planner.exceptions import InvalidInput, LimbNotFound
from planner.geometry import _readonly, check_rotation
from planner.robot import LIMBS

#: Mass [kg] of HRP-2, the robot for which the paper's F_cst values were chosen.
HRP2_MASS = 58.0
#: The paper's F_cst for hands and feet [N, N m] (normal force only).
F_CST_HAND = (0.0, 0.0, 50.0, 0.0, 0.0, 0.0)
F_CST_FOOT = (0.0, 0.0, 500.0, 0.0, 0.0, 0.0)
#: Friction models of :class:`TFMLimits`: Eq. 3's per-axis bounds, or the octagon inscribed
#: in Coulomb's circular cone.
FRICTION_CONES = ("pyramid", "octagon")
#: The paper's hand allowance F0 on the ladders [N, N m].
F0_HAND_LADDER = (50.0, 50.0, 50.0, 10.0, 10.0, 10.0)


@dataclass(frozen=True)
class TFMLimits:
    """Contact force and moment limits of one contact (Eq. 3) and the BRLV normaliser.

    Attributes:
        mu_xy: translational friction coefficient [-].
        mu_z: torsional friction coefficient [m] (n_z <= mu_z f_z).
        l_x: half length of the support patch along contact x [m] (bounds n_y).
        l_y: half width of the support patch along contact y [m] (bounds n_x).
        bilateral: whether ``b- = 1`` in the normal-force row (see module docstring).
        f0: allowance F0 [N, N m], shape (6,), contact frame, non-negative.
        f_cst: constant F_cst of the BRLV normaliser [N, N m], shape (6,), non-negative.
        friction_cone: ``"pyramid"`` (default): Eq. 3 as written, ``|f_x|, |f_y| <= mu_xy
            f_z + f0`` separately, which lets the tangential force reach ``sqrt(2) mu_xy f_z``
            diagonally; ``"octagon"``: the regular octagon inscribed in the circular cone
            ``|f_t| <= mu_xy f_z + f0`` (:data:`FRICTION_CONES`), for a contact whose friction
            is Coulomb's, as PyBullet's (the connector times the executed motions with it).
        friction_scale: share of ``mu_xy`` (and of ``f0_x``, ``f0_y``) that the friction rows
            allow, in (0, 1]: below 1 it keeps the tangential force off the slipping limit;
            ``F_max`` (the BRLV normaliser) is unchanged.
    """

    mu_xy: float = 0.3
    mu_z: float = 0.1
    l_x: float = 0.05
    l_y: float = 0.05
    bilateral: bool = False
    f0: np.ndarray = field(default_factory=lambda: np.zeros(6))
    f_cst: np.ndarray = field(default_factory=lambda: np.array(F_CST_FOOT))
    friction_cone: str = "pyramid"
    friction_scale: float = 1.0

    def __post_init__(self):
        for name in ("mu_xy", "mu_z", "l_x", "l_y"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float | np.floating | np.integer):
                raise InvalidInput(name, v, "must be a number")
            v = float(v)
            if not np.isfinite(v) or v < 0:
                raise InvalidInput(name, v, "must be finite and non-negative")
            object.__setattr__(self, name, v)
        if not isinstance(self.bilateral, bool | np.bool_):
            raise InvalidInput("bilateral", self.bilateral, "must be a bool")
        object.__setattr__(self, "bilateral", bool(self.bilateral))
        if self.friction_cone not in FRICTION_CONES:
            raise InvalidInput(
                "friction_cone", self.friction_cone, f"must be one of {FRICTION_CONES}"
            )
        fs = self.friction_scale
        if isinstance(fs, bool) or not isinstance(fs, int | float | np.floating | np.integer):
            raise InvalidInput("friction_scale", fs, "must be a number")
        if not 0.0 < float(fs) <= 1.0:
            raise InvalidInput("friction_scale", fs, "must be in (0, 1]")
        object.__setattr__(self, "friction_scale", float(fs))
        for name in ("f0", "f_cst"):
            arr = _readonly(getattr(self, name), (6,), name)
            if np.any(arr < 0):
                raise InvalidInput(name, arr.tolist(), "components must be non-negative")
            object.__setattr__(self, name, arr)
        if np.any(self.f_max() <= 0):
            raise InvalidInput(
                "f_cst", self.f_cst.tolist(), "F_max = M+ F_cst + F0 must be positive everywhere"
            )

    def _m_column(self, b: float) -> np.ndarray:
        return np.array([self.mu_xy, self.mu_xy, b, self.l_y, self.l_x, self.mu_z])

    def inequalities(self) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 3 as ``C F <= d`` for the wrench F of this contact (contact frame).

        Returns:
            C: shape (11, 6); d: shape (11,) [N, N m]. The trivial upper normal row
            (``f_z <= f_z + f0_z``) is left out. The four friction rows allow ``s mu_xy``,
            ``s = friction_scale``; with ``friction_cone="octagon"`` they are scaled by
            ``cos(pi/8)`` too and four diagonal rows ``(+-f_x +- f_y) / sqrt(2) <= s
            cos(pi/8) (mu_xy f_z + min(f0_x, f0_y))`` follow: (15, 6), (15,).
        """
        m_plus = self._m_column(1.0)
        m_minus = self._m_column(1.0 if self.bilateral else 0.0)
        upper = np.eye(6)
        upper[:, 2] -= m_plus  # F - M+ F <= F0
        lower = -np.eye(6)
        lower[:, 2] -= m_minus  # -F - M- F <= F0
        keep = [0, 1, 3, 4, 5]
        C = np.vstack([upper[keep], lower])
        d = np.concatenate([self.f0[keep], self.f0])
        rows = [0, 1, 5, 6]  # +f_x, +f_y, -f_x, -f_y
        c = self.friction_scale
        if self.friction_cone == "octagon":
            c *= np.cos(np.pi / 8.0)  # facet distance of the octagon inscribed in the circle
        if c != 1.0:
            C[rows, 2] *= c
            d[rows] *= c
        if self.friction_cone == "octagon":
            diag = np.zeros((4, 6))
            diag[:, :2] = np.array([[1, 1], [1, -1], [-1, 1], [-1, -1]]) / np.sqrt(2.0)
            diag[:, 2] = -c * self.mu_xy
            C = np.vstack([C, diag])
            d = np.concatenate([d, np.full(4, c * min(self.f0[0], self.f0[1]))])
        return C, d

    def f_max(self) -> np.ndarray:
        """BRLV normaliser ``F_max = M+ F_cst + F0`` [N, N m], shape (6,), contact frame."""
        return self._m_column(1.0) * self.f_cst[2] + self.f0

    @cached_property
    def f_max_readonly(self) -> np.ndarray:
        """:meth:`f_max` computed once, read-only [N, N m], shape (6,) (for hot loops)."""
        arr = self.f_max()
        arr.setflags(write=False)
        return arr

    @cached_property
    def normalised_inequalities(self) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 3 in the normalised wrench ``x = F / F_max`` with unit-norm rows, computed once.

        Returns:
            ``(Cn, dn)``, read-only: ``Cn`` shape (11, 6) [-], ``dn`` shape (11,) [-], with
            ``Cn = diag(1/s) C diag(F_max)`` and ``dn = d / s``, ``s`` the row norms of
            ``C diag(F_max)`` (``C``, ``d`` from :meth:`inequalities`), so that
            ``C F <= d`` iff ``Cn x <= dn``.
        """
        C, d = self.inequalities()
        Cf = C * self.f_max_readonly
        s = np.linalg.norm(Cf, axis=1)
        Cn, dn = Cf / s[:, None], d / s
        Cn.setflags(write=False)
        dn.setflags(write=False)
        return Cn, dn

    def violation(self, wrench: np.ndarray) -> float:
        """Largest violation of Eq. 3 by ``wrench`` [N or N m]; <= 0 when it is satisfied."""
        C, d = self.inequalities()
        return float(np.max(C @ np.asarray(wrench, dtype=float) - d))

    def with_f_cst_scale(self, factor: float) -> TFMLimits:
        """A copy whose F_cst is multiplied by ``factor`` (F0 unchanged)."""
        if not np.isfinite(factor) or factor <= 0:
            raise InvalidInput("factor", factor, "must be positive and finite")
        return replace(self, f_cst=self.f_cst * factor)

    def to_dict(self) -> dict:
        """Plain-data description (plan and scene file format)."""
        return {
            "mu_xy": self.mu_xy,
            "mu_z": self.mu_z,
            "l_x": self.l_x,
            "l_y": self.l_y,
            "bilateral": self.bilateral,
            "f0": self.f0.tolist(),
            "f_cst": self.f_cst.tolist(),
            **({} if self.friction_cone == "pyramid" else {"friction_cone": self.friction_cone}),
            **({} if self.friction_scale == 1.0 else {"friction_scale": self.friction_scale}),
        }

    @classmethod
    def from_dict(cls, d: dict) -> TFMLimits:
        """Inverse of :meth:`to_dict`; unknown keys raise ``InvalidInput``."""
        allowed = {"mu_xy", "mu_z", "l_x", "l_y", "bilateral", "f0", "f_cst"}
        allowed |= {"friction_cone", "friction_scale"}
        if not isinstance(d, dict):
            raise InvalidInput("limits", d, "must be a mapping")
        extra = set(d) - allowed
        if extra:
            raise InvalidInput("limits", sorted(extra), f"unknown keys; allowed: {sorted(allowed)}")
        return cls(**d)


def scale_f_cst(limits: TFMLimits, robot_mass: float, reference_mass: float = HRP2_MASS):
    """Scale ``limits.f_cst`` by ``robot_mass / reference_mass`` (default: HRP-2's 58 kg)."""
    return limits.with_f_cst_scale(robot_mass / reference_mass)


@dataclass(frozen=True)
class ContactState:
    """A contact of one limb: target pose of its contact frame and its TFM limits.

    Attributes:
        limb: limb name, e.g. ``"left_hand"``.
        position: contact point in the world frame [m], shape (3,).
        rotation: contact frame in the world (columns: x, y, z = surface normal into the
            robot), shape (3, 3).
        limits: TFM limitations of this contact.
        label: free text naming the candidate (e.g. ``"rung3/b"``), kept in plans.
    """

    limb: str
    position: np.ndarray
    rotation: np.ndarray
    limits: TFMLimits = field(default_factory=TFMLimits)
    label: str = ""

    def __post_init__(self):
        object.__setattr__(self, "position", _readonly(self.position, (3,), "position"))
        object.__setattr__(self, "rotation", check_rotation(self.rotation, tol=1e-5))

    @property
    def normal(self) -> np.ndarray:
        """Surface normal pointing into the robot (contact z), world frame."""
        return self.rotation[:, 2]

    def __repr__(self) -> str:
        p = np.array2string(self.position, precision=3)
        return f"ContactState({self.limb!r}, position={p}, label={self.label!r})"


F_CST_SCALINGS = ("mass", "literal")


def check_f_cst_scaling(value) -> None:
    """Raise :class:`InvalidInput` unless ``value`` is one of :data:`F_CST_SCALINGS`."""
    if value not in F_CST_SCALINGS:
        raise InvalidInput("f_cst_scaling", value, f"must be one of {F_CST_SCALINGS}")


def contact_from_candidate(limb: str, candidate, robot_mass: float, f_cst_scaling: str = "mass"):
    """A :class:`ContactState` for ``limb`` on a scene candidate.

    Args:
        limb: limb name.
        candidate: any object with ``position`` (3,) [m], ``rotation`` (3, 3) (world),
            ``limits`` (:class:`TFMLimits` with the paper's literal F_cst and F0) and ``name``;
            its ``limb_position`` (3,) [m], if it has one, is where the limb's contact frame
            goes (e.g. the sole centre of a foot set back from a rung), else ``position``.
        robot_mass: robot mass [kg].
        f_cst_scaling: ``"mass"`` (default) scales F_cst *and* F0 by ``robot_mass / 58 kg``:
            the paper's values are for the 58 kg HRP-2, and a hand's allowance F0 (its grip)
            bounds how much weight a grasp carries just as F_cst does (for Talos this gives
            F0 = 77.8 N, close to the 80 N of the authors' own code); ``"literal"`` keeps the
            paper's values.
    """
    if limb not in LIMBS:
        raise LimbNotFound(limb, LIMBS)
    check_f_cst_scaling(f_cst_scaling)
    if not (is_real(robot_mass) and 0 < robot_mass < np.inf):
        raise InvalidInput("robot_mass", robot_mass, "must be finite and positive [kg]")
    limits = candidate.limits
    if f_cst_scaling == "mass":
        factor = robot_mass / HRP2_MASS
        limits = replace(limits, f_cst=limits.f_cst * factor, f0=limits.f0 * factor)
    return ContactState(
        limb,
        getattr(candidate, "limb_position", candidate.position),
        candidate.rotation,
        limits,
        label=str(getattr(candidate, "name", "")),
    )
