"""A static robot state: configuration, contacts, wrenches, torques and BRLV."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.brlv import BRLV
from planner.contact import ContactState

PHASES = ("initial", "remove", "reach", "suspend")


@dataclass(frozen=True)
class RobotState:
    """One key pose of a plan.

    Attributes:
        phase: ``"initial"``, ``"remove"``, ``"reach"`` or ``"suspend"``.
        target_limb: limb moved by this transition (``None`` for the initial state).
        q: Pinocchio configuration, shape (nq,) (base x y z, quaternion x y z w, joints).
        com: centre of mass [m], world frame, shape (3,).
        contacts: the contact states, in the order of ``wrenches``.
        wrenches: contact wrenches [N, N m], shape (k, 6), each in its contact frame; a contact
            being reached (``reach``) carries zero wrench.
        tau: actuated joint torques [N m], shape (nu,).
        brlv: the state's BRLV.
        feasible: every element of the BRLV within [-1, 1] and all constraints met.
    """

    phase: str
    target_limb: str | None
    q: np.ndarray
    com: np.ndarray
    contacts: tuple[ContactState, ...]
    wrenches: np.ndarray
    tau: np.ndarray
    brlv: BRLV
    feasible: bool

    @property
    def brlv_max(self) -> float:
        return self.brlv.max_abs

    def contact(self, limb: str) -> ContactState | None:
        """The contact of ``limb``, or ``None``."""
        return next((c for c in self.contacts if c.limb == limb), None)

    def __repr__(self) -> str:
        limbs = ",".join(c.limb for c in self.contacts)
        return (
            f"RobotState({self.phase!r}, target={self.target_limb!r}, contacts=[{limbs}], "
            f"brlv_max={self.brlv_max:.3f}, feasible={self.feasible})"
        )
