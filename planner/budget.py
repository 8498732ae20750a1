"""Contact budget of a stance: where may the centre of mass be so that the contacts hold it?

A linear program over the contacts' wrenches finds the smallest and largest CoM coordinate
(world x or y) for which the robot's weight is held in static equilibrium within the contact
limits of Eq. 3 and with every wrench component within its BRLV normaliser ``F_max``
(``|f| <= F_max``, ``|n| <= N_max``: the force and moment elements of BRLV within [-1, 1],
Eq. 5). Joint torques are left out, so the window is a necessary condition: a CoM outside it
has no feasible state at all, whatever the posture; inside it, feasibility still depends on
the torques and on whether the IK reaches that CoM without collisions.

:func:`brlv_floor` is the companion bound on the BRLV itself: the smallest ``max |BRLV|``
over the contact elements that any CoM (or a given one) allows, again with the torques left
out. A state on those contacts has ``max |BRLV|`` at least that, whatever the posture, so a
floor near 1 leaves the joint torques (and the IK) no room at all.

Used by ``bench/bench_release_budget.py``, ``bench/bench_ladder_step.py`` and
``bench/bench_rock_remove.py``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.optimize import linprog

from planner.contact import ContactState
from planner.robot import GRAVITY


def _equilibrium(contacts: Sequence[ContactState], weight: float, n: int):
    """Rows of ``sum_i [R_i f_i; R_i n_i + p_i x R_i f_i] + [0, 0, -W; c x (0, 0, -W)] = 0``
    over ``n`` variables: the stacked contact-frame wrenches, then the CoM's x and y."""
    k = len(contacts)
    A_eq = np.zeros((6, n))
    for i, c in enumerate(contacts):
        R, p = c.rotation, c.position
        A_eq[:3, 6 * i : 6 * i + 3] = R
        A_eq[3:, 6 * i : 6 * i + 3] = pin.skew(p) @ R
        A_eq[3:, 6 * i + 3 : 6 * i + 6] = R
    A_eq[3, 6 * k + 1] = -weight  # (c x (0, 0, -W))_x = -W c_y
    A_eq[4, 6 * k] = weight  # (c x (0, 0, -W))_y = W c_x
    return A_eq, np.array([0.0, 0.0, weight, 0.0, 0.0, 0.0])


def _eq3_rows(contacts: Sequence[ContactState], n: int) -> tuple[list, list]:
    """Eq. 3 of every contact as lists of row blocks ``C`` (over ``n`` variables, the stacked
    contact-frame wrenches first) and right-hand sides ``d`` [N, N m]."""
    rows, rhs = [], []
    for i, c in enumerate(contacts):
        C, d = c.limits.inequalities()
        block = np.zeros((len(d), n))
        block[:, 6 * i : 6 * i + 6] = C
        rows.append(block)
        rhs.append(d)
    return rows, rhs


def com_window(
    contacts: Sequence[ContactState], mass: float, axis: int = 0
) -> tuple[float, float] | None:
    """Smallest and largest CoM coordinate ``axis`` (world) [m] with a static wrench
    distribution on ``contacts`` (Eq. 3 and ``|F| <= F_max`` per component, contact frame;
    gravity ``mass * GRAVITY`` [kg, m s^-2] along world -z at the CoM), the other horizontal
    CoM coordinate free. ``None`` when no CoM works (e.g. no contact).

    Raises:
        ValueError: ``axis`` is not 0 (x) or 1 (y), or ``mass`` is not positive.
    """
    if axis not in (0, 1):
        raise ValueError(f"axis must be 0 (x) or 1 (y), got {axis!r}")
    if not mass > 0:
        raise ValueError(f"mass must be positive [kg], got {mass!r}")
    k = len(contacts)
    if k == 0:
        return None
    n = 6 * k + 2  # wrenches (contact frames), then the CoM's x and y
    weight = mass * GRAVITY
    rows, rhs = _eq3_rows(contacts, n)
    bounds = [(-v, v) for c in contacts for v in c.limits.f_max()]
    bounds += [(None, None), (None, None)]
    A_eq, b_eq = _equilibrium(contacts, weight, n)
    out = []
    for sign in (1.0, -1.0):
        cost = np.zeros(n)
        cost[6 * k + axis] = sign
        r = linprog(
            cost,
            A_ub=np.vstack(rows),
            b_ub=np.concatenate(rhs),
            A_eq=A_eq,
            b_eq=b_eq,
            bounds=bounds,
            method="highs",
        )
        if r.status != 0:
            return None
        out.append(sign * float(r.fun))
    return out[0], out[1]


@dataclass(frozen=True)
class BrlvFloor:
    """The least ``max |BRLV|`` the contacts of a stance allow (torques left out).

    Attributes:
        value: ``min max_j |F_j / F_max_j|`` over the contact wrench elements [-].
        com_xy: a CoM (world x, y) [m] where it is attained (the given one if fixed),
            shape (2,).
        wrenches: a distribution attaining it, per contact in its contact frame [N, N m],
            shape (k, 6).
    """

    value: float
    com_xy: np.ndarray
    wrenches: np.ndarray


def _floor_rows(contacts: Sequence[ContactState], n: int):
    """Eq. 3 of every contact and ``+-F_j / F_max_j - t <= 0`` over ``n`` variables (the
    stacked contact-frame wrenches first, ``t`` at index ``6 k + 2``)."""
    k = len(contacts)
    rows, rhs = _eq3_rows(contacts, n)
    for i, c in enumerate(contacts):
        bound = np.zeros((12, n))
        inv = 1.0 / c.limits.f_max()
        bound[:6, 6 * i : 6 * i + 6] = np.diag(inv)
        bound[6:, 6 * i : 6 * i + 6] = -np.diag(inv)
        bound[:, 6 * k + 2] = -1.0
        rows.append(bound)
        rhs.append(np.zeros(12))
    return np.vstack(rows), np.concatenate(rhs)


def brlv_floor(
    contacts: Sequence[ContactState], mass: float, com_xy: Sequence[float] | None = None
) -> BrlvFloor | None:
    """Smallest ``t`` such that the contacts hold the robot's weight in static equilibrium
    within Eq. 3 with every wrench element ``|F_j| <= t F_max_j`` (a linear program; the
    BRLV's contact elements all within ``t``), the CoM's x and y free or fixed at
    ``com_xy`` [m] (world). Any state on ``contacts`` (and at that CoM) has ``max |BRLV| >=
    value``: the joint torques can only add to it. ``None`` when no equilibrium exists
    within Eq. 3 (or no contact).

    Raises:
        ValueError: ``mass`` is not positive.
    """
    if not mass > 0:
        raise ValueError(f"mass must be positive [kg], got {mass!r}")
    k = len(contacts)
    if k == 0:
        return None
    n = 6 * k + 3  # wrenches, the CoM's x and y, t
    A_ub, b_ub = _floor_rows(contacts, n)
    A_eq, b_eq = _equilibrium(contacts, mass * GRAVITY, n)
    bounds = [(None, None)] * (6 * k + 2) + [(0.0, None)]
    if com_xy is not None:
        x, y = (float(v) for v in com_xy)
        bounds[6 * k], bounds[6 * k + 1] = (x, x), (y, y)
    cost = np.zeros(n)
    cost[-1] = 1.0
    r = linprog(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq, bounds=bounds, method="highs")
    if r.status != 0:
        return None
    w = r.x[: 6 * k].reshape(k, 6).copy()
    com = r.x[6 * k : 6 * k + 2].copy()
    for a in (w, com):
        a.setflags(write=False)
    return BrlvFloor(float(r.x[-1]), com, w)


def release_windows(state, mass: float) -> dict[str, tuple[float, float] | None]:
    """:func:`com_window` (x) of the stance left when each limb of ``state`` lets go."""
    return {
        c.limb: com_window([o for o in state.contacts if o is not c], mass) for c in state.contacts
    }
