"""The Body Retention Load Vector (paper, Eq. 4-5).

For a contact limb ``i`` the BRLV stacks three *normalised* quantities::

    BRLV_i = [tau_i / tau_max_i,  f_i / f_max_i,  n_i / n_max_i]

* ``tau_i``: torques [N m] of the joints that carry the limb's load, i.e. the joints on the
  path from the root to the limb's contact frame (Pinocchio's ``supports``, free flyer
  excluded; for a hand this includes the torso joints), divided element-wise by the joint
  torque limits ``tau_max`` [N m];
* ``f_i``, ``n_i``: the contact force [N] and moment [N m] (contact frame) divided by
  ``F_max = M+ F_cst + F0`` of the contact's :class:`~planner.contact.TFMLimits`.

"Normalised" therefore means: 1.0 is the limit, a state is feasible (Eq. 5) when every
element lies in [-1, 1]. Limbs without contact get a BRLV with their chain torques and zero
force and moment, so that a swinging arm's torque limits are watched too. ``tau_all`` holds
the normalised torques of *every* actuated joint (including joints on no limb's chain, e.g.
the head), and :attr:`BRLV.max_abs` covers all of them.

The *BRLV norm* is ``sqrt(|tau_all|^2 + sum_i |f_i/f_max_i|^2 + |n_i/n_max_i|^2)``: every
joint counted once; it is the square root of the wrench QP's objective (with unit torque
weight).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from types import MappingProxyType

import numpy as np

from planner.contact import ContactState
from planner.robot import Robot

COMPONENTS = ("fx", "fy", "fz", "nx", "ny", "nz")


def _ro(a) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


_ZERO3 = _ro(np.zeros(3))  # force and moment of a limb without contact, shared read-only


@dataclass(frozen=True)
class LimbLoad:
    """BRLV_i of one limb (Eq. 4): normalised chain torques, force and moment.

    Attributes:
        limb: limb name.
        joints: names of the chain joints, matching ``tau``.
        tau: normalised chain torques [-], shape (n,).
        f: normalised contact force [-], shape (3,), contact frame (zeros if no contact).
        n: normalised contact moment [-], shape (3,), contact frame (zeros if no contact).
        in_contact: whether the limb is in contact.
    """

    limb: str
    joints: tuple[str, ...]
    tau: np.ndarray
    f: np.ndarray
    n: np.ndarray
    in_contact: bool

    @property
    def vector(self) -> np.ndarray:
        """``[tau; f; n]`` stacked, shape (n + 6,)."""
        return np.concatenate([self.tau, self.f, self.n])

    @property
    def max_abs(self) -> float:
        """Largest absolute element [-]."""
        return float(np.max(np.abs(self.vector)))

    def to_dict(self) -> dict:
        return {"tau": self.tau.tolist(), "f": self.f.tolist(), "n": self.n.tolist()}


@dataclass(frozen=True)
class BRLV:
    """The Body Retention Load Vector of a robot state.

    Attributes:
        limbs: load of each limb by name (read-only mapping).
        tau_all: normalised torques of every actuated joint [-], shape (nu,).
        joint_names: names matching ``tau_all``.
    """

    limbs: Mapping[str, LimbLoad]
    tau_all: np.ndarray
    joint_names: tuple[str, ...]

    @cached_property
    def max_abs(self) -> float:
        """``max |BRLV|`` over every joint torque and every contact force and moment [-]
        (computed once: the arrays are read-only; 0 when there are none)."""
        e = self.elements
        return float(np.abs(e).max()) if e.size else 0.0

    @cached_property
    def elements(self) -> np.ndarray:
        """Every element once, read-only, shape (nu + 6 n_limbs,) [-]: ``tau_all``, then
        ``f`` and ``n`` of each limb in the order of ``limbs``."""
        parts = [self.tau_all]
        for lb in self.limbs.values():
            parts += [lb.f, lb.n]
        out = np.concatenate(parts)
        out.setflags(write=False)
        return out

    @cached_property
    def element_names(self) -> tuple[str, ...]:
        """Names matching :attr:`elements`: the joint names, then ``"<limb>.<component>"``
        (``COMPONENTS``) of each limb."""
        names = list(self.joint_names)
        for lb in self.limbs.values():
            names += [f"{lb.limb}.{c}" for c in COMPONENTS]
        return tuple(names)

    @cached_property
    def norm(self) -> float:
        """The BRLV norm (module docstring) [-] (computed once)."""
        s = float(self.tau_all @ self.tau_all)
        s += sum(float(lb.f @ lb.f + lb.n @ lb.n) for lb in self.limbs.values())
        return float(np.sqrt(s))

    def feasible(self, tol: float = 1e-9) -> bool:
        """Eq. 5: every element within [-1 - tol, 1 + tol]."""
        return self.max_abs <= 1.0 + tol

    def above_one(self, tol: float = 1e-6) -> list[tuple[str, str, float]]:
        """Elements with ``|value| > 1 + tol`` as ``(limb or 'joint', component, value)``.

        These are the paper's Fig. 3 (right); ``tol`` ignores QP round-off at the bound.
        """
        out = [
            ("joint", n, float(v))
            for n, v in zip(self.joint_names, self.tau_all, strict=True)
            if abs(v) > 1.0 + tol
        ]
        for lb in self.limbs.values():
            for name, v in zip(COMPONENTS, np.concatenate([lb.f, lb.n]), strict=True):
                if abs(v) > 1.0 + tol:
                    out.append((lb.limb, name, float(v)))
        return out

    def to_dict(self) -> dict:
        return {name: lb.to_dict() for name, lb in self.limbs.items()}


def compute_brlv(
    robot: Robot,
    tau: np.ndarray,
    contacts: Sequence[ContactState],
    wrenches: np.ndarray,
) -> BRLV:
    """BRLV from joint torques and contact wrenches.

    Args:
        robot: the robot (torque limits, limb chains).
        tau: actuated joint torques [N m], shape (nu,).
        contacts: the contacts, one per wrench.
        wrenches: contact wrenches [N, N m], shape (len(contacts), 6), each in its contact
            frame (force and moment of the environment on the robot).
    """
    tau = np.asarray(tau, dtype=float)
    wrenches = np.asarray(wrenches, dtype=float).reshape(len(contacts), 6)
    tau_n = tau / robot.tau_max  # a new array, owned here
    tau_n.setflags(write=False)
    by_limb = {c.limb: (c, w) for c, w in zip(contacts, wrenches, strict=True)}
    loads = {}
    for name, limb in robot.limbs.items():
        if name in by_limb:
            c, w = by_limb[name]
            wn = w / c.limits.f_max_readonly  # new, made read-only: f and n are its views
            wn.setflags(write=False)
            f, n, contact = wn[:3], wn[3:], True
        else:
            f, n, contact = _ZERO3, _ZERO3, False
        chain = tau_n[limb.tau_indices]  # fancy indexing: a new array
        chain.setflags(write=False)
        loads[name] = LimbLoad(name, limb.joints, chain, f, n, contact)
    return BRLV(MappingProxyType(loads), tau_n, robot.joint_names)


def brlv_wrenches(
    robot: Robot,
    brlv: BRLV,
    contacts: Sequence[ContactState],
    jacobians: np.ndarray,
    gamma: float = 1.0,
) -> np.ndarray:
    """Eq. 7: the BRLV of each contact mapped to a wrench, ``F_BRLV_i``.

    ``F_BRLV_i = gamma (J_i^T)^+ tau_i + [f_i; n_i]`` with ``tau_i``, ``f_i``, ``n_i`` the
    normalised BRLV elements of contact ``i`` and ``J_i`` its LOCAL contact Jacobian restricted
    to the limb chain's joints (``^+``: pseudo-inverse, rcond 1e-6). Used by the CoM update
    (Eq. 6) and the greedy selector's index ``a`` (Eq. 8).

    Args:
        robot: the robot (limb chains).
        brlv: the state's BRLV.
        contacts: the contacts, in the order of ``jacobians``.
        jacobians: LOCAL contact Jacobians, shape (k, 6, nv).
        gamma: gain of the torque term [-].

    Returns:
        shape (k, 6), each row in its contact frame [-] (normalised force and moment).
    """
    out = np.zeros((len(contacts), 6))
    for i, c in enumerate(contacts):
        load = brlv.limbs[c.limb]
        J = jacobians[i][:, 6 + robot.limb(c.limb).tau_indices]  # (6, n) chain columns
        out[i] = gamma * pseudo_inverse(J.T, 1e-6) @ load.tau
        out[i, :3] += load.f
        out[i, 3:] += load.n
    return out


def pseudo_inverse(a: np.ndarray, rcond: float) -> np.ndarray:
    """Moore-Penrose pseudo-inverse ``V diag(1/s) U^T`` of ``a`` (m, n) -> (n, m), singular
    values ``s <= rcond * max(s)`` dropped: the values of ``np.linalg.pinv(a, rcond)``
    (same SVD and products) without its wrapper's checks (~10 us a call)."""
    u, s, vt = np.linalg.svd(a, full_matrices=False)
    large = s > rcond * s.max()
    inv = np.zeros_like(s)
    np.divide(1.0, s, out=inv, where=large)
    return vt.T @ (inv[:, None] * u.T)
