"""DAQP called directly, with the arrays qpsolvers would hand it (no problem checks).

``qpsolvers`` spends 15-40 us per call validating and converting a problem before it calls
``daqp.solve``; the IK and the wrench QP solve thousands of small QPs per plan. This module
builds exactly the arrays qpsolvers builds for DAQP, so the solution is the same bit for bit
(``tests/test_ik.py``, ``tests/test_statics.py``): rows ``[box; G; A]`` with upper bounds
``[ub; h; b]``, lower bounds ``[lb; -1e30; -1e30]`` and sense 5 (equality) on the ``A`` rows.
"""

from __future__ import annotations

import daqp
import numpy as np
import qpsolvers

_NO_BOUND = -1e30
_EQUALITY = 5


def solve_daqp(
    P: np.ndarray,
    q: np.ndarray,
    G: np.ndarray | None = None,
    h: np.ndarray | None = None,
    A: np.ndarray | None = None,
    b: np.ndarray | None = None,
    lb: np.ndarray | None = None,
    ub: np.ndarray | None = None,
    stacked: np.ndarray | None = None,
) -> np.ndarray | None:
    """``min 1/2 x^T P x + q^T x`` s.t. ``G x <= h``, ``A x = b``, ``lb <= x <= ub`` (box
    bounds given together), as ``qpsolvers.solve_qp(..., solver="daqp")`` solves it.

    Args:
        stacked: ``[G; A]`` as one array, if the caller keeps it (saves the copy).

    Returns:
        x (n,), or ``None`` when DAQP reports no solution.
    """
    n_box = 0 if ub is None else len(ub)
    n_ineq = 0 if h is None else len(h)
    n_eq = 0 if b is None else len(b)
    upper = np.empty(n_box + n_ineq + n_eq)
    lower = np.full(len(upper), _NO_BOUND)
    if n_box:
        upper[:n_box] = ub
        lower[:n_box] = lb
    if n_ineq:
        upper[n_box : n_box + n_ineq] = h
    if n_eq:
        upper[n_box + n_ineq :] = b
    sense = np.zeros(len(upper), dtype=np.intc)  # C int, as qpsolvers' ctypes.c_int
    sense[n_box + n_ineq :] = _EQUALITY
    if stacked is not None:
        rows = stacked
    elif n_eq:
        rows = np.vstack((G, A)) if n_ineq else A
    else:
        rows = G if n_ineq else np.zeros((0, len(q)))
    x, _, exitflag, _ = daqp.solve(P, q, rows, upper, lower, sense)
    return x if exitflag > 0 else None


def solve_daqp_problem(
    problem: qpsolvers.Problem, stacked: np.ndarray | None = None
) -> np.ndarray | None:
    """:func:`solve_daqp` of a ``qpsolvers.Problem`` (``qpsolvers.solve_problem(problem,
    "daqp")``'s solution, bit for bit)."""
    return solve_daqp(
        problem.P,
        problem.q,
        problem.G,
        problem.h,
        problem.A,
        problem.b,
        problem.lb,
        problem.ub,
        stacked,
    )


__all__ = ["solve_daqp", "solve_daqp_problem"]
