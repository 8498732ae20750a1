"""Observation encoding of the climbing environment: a ``Dict`` of flat float32 ``Box``es.

Every entry is 1-D, float32 and finite; values are clipped into the documented bounds (the
clipping is part of the contract: a rock 30 m away reads as 10 m). Limb order everywhere is
:data:`planner.robot.LIMBS` (right hand, left hand, right foot, left foot). Positions and
directions are in the world frame.

===============  =======  ==============================================================
key              shape    content [unit]
===============  =======  ==============================================================
``limb``         (4,)     one-hot of the limb to place (zeros once the episode is over)
``contacts``     (4*7,)   per limb: in contact {0,1}, contact point minus CoM (3) [m],
                          surface normal (3) [-]
``com``          (3,)     CoM minus the start state's CoM [m]
``brlv``         (9,)     per limb max |BRLV| of its contact force and moment (4) [-],
                          per limb max |BRLV| of its chain torques (4) [-], overall
                          max |BRLV| (1) [-] of the last committed state
``goal``         (5,)     target direction (3) [-], remaining CoM displacement along it [m]
                          (clipped at 0), 1 if the goal has a height else 0
``search``       (4,)     attempts left at this transition / ``max_candidates``, the
                          transition was reopened by a backtrack {0,1}, open alternatives
                          / K (clipped at 1), backtracks / ``max_backtracks``
``candidates``   (K*17,)  per slot: valid {0,1}, candidate point minus the limb's current
                          contact-frame position (3) [m], surface normal (3) [-], TFM limits
                          mu_xy [-], mu_z [m], l_x [m], l_y [m], bilateral {0,1},
                          F_max,z / (m g) [-], greedy terms a [-], b [m], c [m] (Eq. 8),
                          greedy rank of the slot / K [-]
===============  =======  ==============================================================

Slots hold the K first open alternatives in the greedy selector's order (the pre-ranking);
empty slots are all zeros.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from gymnasium import spaces

from planner.contact import contact_from_candidate
from planner.robot import GRAVITY, LIMBS, Robot
from planner.sequencer import Decision, PlannerSession

#: Features per candidate slot.
SLOT_FEATURES = 17
#: Features per limb in ``contacts``.
CONTACT_FEATURES = 7
_POS = 10.0  # bound of positions [m]
_TERM = 1.0e3  # bound of the greedy terms


def _box(low, high, n: int) -> spaces.Box:
    low = np.broadcast_to(np.asarray(low, np.float32), (n,)).copy()
    high = np.broadcast_to(np.asarray(high, np.float32), (n,)).copy()
    return spaces.Box(low, high, dtype=np.float32)


def _slot_bounds(k: int) -> tuple[np.ndarray, np.ndarray]:
    lo = [0, -_POS, -_POS, -_POS, -1, -1, -1, 0, 0, 0, 0, 0, 0, -_TERM, -_POS, -_POS, 0]
    hi = [1, _POS, _POS, _POS, 1, 1, 1, 10, 1, 1, 1, 1, 10, _TERM, _POS, 0, 1]
    return np.tile(lo, k), np.tile(hi, k)


class ObservationEncoder:
    """Encodes a :class:`planner.sequencer.PlannerSession` as the env's observation.

    Args:
        robot: robot profile.
        n_slots: number K of candidate slots.
    """

    def __init__(self, robot: Robot, n_slots: int):
        self.robot, self.k = robot, int(n_slots)
        self._data = robot.model.createData()
        n4 = len(LIMBS)
        lo, hi = _slot_bounds(self.k)
        self.space = spaces.Dict(
            {
                "limb": _box(0, 1, n4),
                "contacts": _box(
                    np.tile([0, -_POS, -_POS, -_POS, -1, -1, -1], n4),
                    np.tile([1, _POS, _POS, _POS, 1, 1, 1], n4),
                    n4 * CONTACT_FEATURES,
                ),
                "com": _box(-_POS, _POS, 3),
                "brlv": _box(0, _POS, 2 * n4 + 1),
                "goal": _box([-1, -1, -1, 0, 0], [1, 1, 1, _POS, 1], 5),
                "search": _box(0, 1, 4),
                "candidates": _box(lo, hi, self.k * SLOT_FEATURES),
            }
        )

    # -- parts ------------------------------------------------------------------------------
    def _contacts(self, state) -> np.ndarray:
        out = np.zeros((len(LIMBS), CONTACT_FEATURES))
        if state is None:
            return out.ravel()
        com = np.asarray(state.com)
        for i, limb in enumerate(LIMBS):
            c = state.contact(limb)
            if c is not None:
                out[i] = [1.0, *(np.asarray(c.position) - com), *np.asarray(c.normal)]
        return out.ravel()

    def _brlv(self, state) -> np.ndarray:
        out = np.zeros(2 * len(LIMBS) + 1)
        if state is None:
            return out
        for i, limb in enumerate(LIMBS):
            load = state.brlv.limbs.get(limb)
            if load is None:
                continue
            if load.in_contact:
                out[i] = max(np.max(np.abs(load.f)), np.max(np.abs(load.n)))
            if np.size(load.tau):
                out[len(LIMBS) + i] = np.max(np.abs(load.tau))
        out[-1] = state.brlv_max
        return out

    def _slots(self, decision: Decision | None) -> np.ndarray:
        out = np.zeros((self.k, SLOT_FEATURES))
        if decision is None:
            return out.ravel()
        robot = self.robot
        pin.framesForwardKinematics(robot.model, self._data, np.asarray(decision.remove.q))
        x_now = self._data.oMf[robot.limb(decision.limb).frame_id].translation
        weight = robot.mass * GRAVITY
        for j, rc in enumerate(decision.alternatives[: self.k]):
            cand = rc.candidate
            limits = contact_from_candidate(decision.limb, cand, robot.mass).limits
            x = np.asarray(cand.position)
            n = np.asarray(cand.rotation)[:, 2]
            out[j] = [
                1.0,
                *(x - x_now),
                *n,
                limits.mu_xy,
                limits.mu_z,
                limits.l_x,
                limits.l_y,
                float(limits.bilateral),
                limits.f_max()[2] / weight,
                rc.a,
                rc.b,
                rc.c,
                j / self.k,
            ]
        return out.ravel()

    # -- the observation --------------------------------------------------------------------
    def encode(self, session: PlannerSession) -> dict[str, np.ndarray]:
        """The observation of ``session`` now (float32, finite, clipped into :attr:`space`)."""
        return self.encode_parts(
            state=session.current,
            decision=session.decision,
            com0=session.com0,
            target_direction=session.target_direction,
            goal_height=session.goal_height(),
            max_candidates=session.config.max_candidates,
            max_backtracks=session.config.max_backtracks,
            backtracks=session.backtracks,
        )

    def encode_parts(
        self,
        *,
        state,
        decision: Decision | None,
        com0,
        target_direction,
        goal_height: float | None,
        max_candidates: int,
        max_backtracks: int,
        backtracks: int,
    ) -> dict[str, np.ndarray]:
        """The observation from its parts (e.g. inside a :class:`ContactSelector`).

        Args:
            state: the last committed state (``None``: no state yet).
            decision: the pending decision (``None``: the episode is over).
            com0: the start state's CoM [m], world (``None``: no state yet).
            target_direction: unit direction of the climb, world.
            goal_height: goal displacement along it [m] (``None``: the goal has no height).
            max_candidates, max_backtracks: the sequencer's budgets.
            backtracks: backtracks performed so far.
        """
        limb = np.zeros(len(LIMBS))
        if decision is not None:
            limb[LIMBS.index(decision.limb)] = 1.0
        com = np.zeros(3)
        d = np.asarray(target_direction, float)
        goal = np.zeros(5)
        goal[:3] = d
        h = goal_height
        if state is not None and com0 is not None:
            com = np.asarray(state.com) - np.asarray(com0)
            if h is not None:
                goal[3] = max(float(h) - float(d @ com), 0.0)
        goal[4] = 1.0 if h is not None else 0.0
        search = np.zeros(4)
        if decision is not None:
            search[0] = decision.attempts_left / max(max_candidates, 1)
            search[1] = float(decision.reopened)
            search[2] = min(len(decision.alternatives) / self.k, 1.0)
        search[3] = min(backtracks / max(max_backtracks, 1), 1.0)
        raw = {
            "limb": limb,
            "contacts": self._contacts(state),
            "com": com,
            "brlv": self._brlv(state),
            "goal": goal,
            "search": search,
            "candidates": self._slots(decision),
        }
        out = {}
        for key, value in raw.items():
            box = self.space[key]
            v = np.nan_to_num(np.asarray(value, np.float64), nan=0.0, posinf=0.0, neginf=0.0)
            out[key] = np.clip(v, box.low, box.high).astype(np.float32)
        return out


__all__ = ["CONTACT_FEATURES", "SLOT_FEATURES", "ObservationEncoder"]
