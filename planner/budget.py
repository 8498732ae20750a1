"""Contact budget of a stance: where may the centre of mass be so that the contacts hold it?

A linear program over the contacts' wrenches finds the smallest and largest CoM coordinate
(world x or y) for which the robot's weight is held in static equilibrium within the contact
limits of Eq. 3 and with every wrench component within its BRLV normaliser ``F_max``
(``|f| <= F_max``, ``|n| <= N_max``: the force and moment elements of BRLV within [-1, 1],
Eq. 5). Joint torques are left out, so the window is a necessary condition: a CoM outside it
has no feasible state at all, whatever the posture; inside it, feasibility still depends on
the torques and on whether the IK reaches that CoM without collisions.

Used by ``bench/bench_release_budget.py`` and ``bench/bench_ladder_step.py``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin
from scipy.optimize import linprog

from planner.contact import ContactState
from planner.robot import GRAVITY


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
    rows, rhs, bounds = [], [], []
    for i, c in enumerate(contacts):
        C, d = c.limits.inequalities()
        block = np.zeros((len(d), n))
        block[:, 6 * i : 6 * i + 6] = C
        rows.append(block)
        rhs.append(d)
        bounds += [(-v, v) for v in c.limits.f_max()]
    bounds += [(None, None), (None, None)]
    # sum_i [R_i f_i; R_i n_i + p_i x R_i f_i] + [0, 0, -W; c x (0, 0, -W)] = 0
    A_eq = np.zeros((6, n))
    for i, c in enumerate(contacts):
        R, p = c.rotation, c.position
        A_eq[:3, 6 * i : 6 * i + 3] = R
        A_eq[3:, 6 * i : 6 * i + 3] = pin.skew(p) @ R
        A_eq[3:, 6 * i + 3 : 6 * i + 6] = R
    A_eq[3, 6 * k + 1] = -weight  # (c x (0, 0, -W))_x = -W c_y
    A_eq[4, 6 * k] = weight  # (c x (0, 0, -W))_y = W c_x
    b_eq = np.array([0.0, 0.0, weight, 0.0, 0.0, 0.0])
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


def release_windows(state, mass: float) -> dict[str, tuple[float, float] | None]:
    """:func:`com_window` (x) of the stance left when each limb of ``state`` lets go."""
    return {
        c.limb: com_window([o for o in state.contacts if o is not c], mass) for c in state.contacts
    }
