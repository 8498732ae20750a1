"""Timing of the whole-body IK (planner.ik.solve_ik) for Talos with three contacts.

Prints the median wall time of one cold solve (from half-sitting) and of one warm solve (from
the cold solution with the CoM target moved by 13 mm, as the BRLV optimiser does), with the
iteration counts, for each QP solver, and the median cost of one collision linearisation
(``CollisionChecker.linear_constraints``) with its GJK calls. The IK's linearisation cache is
cleared before every timed solve. Run: ``.venv/bin/python bench/bench_ik.py``.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
import pinocchio as pin
from _linearisation import linearisation_times

from planner.contact import ContactState
from planner.geometry import Box
from planner.ik import SOLVERS, clear_linearisation_caches, collision_checker, solve_ik
from planner.robot import load_robot

REPEATS = 30


def _setup():
    robot = load_robot("talos")
    m = robot.model
    d = m.createData()
    q0 = robot.q_reference
    pin.framesForwardKinematics(m, d, q0)

    def target(limb, offset):
        M = d.oMf[robot.limb(limb).frame_id]
        return ContactState(limb, M.translation + np.asarray(offset), M.rotation)

    contacts = [
        target("left_foot", (0.0, 0.0, 0.0)),
        target("right_foot", (0.2, 0.0, 0.1)),
        target("right_hand", (0.3, 0.0, 0.2)),
    ]
    com = pin.centerOfMass(m, d, q0).copy() + np.array([0.05, 0.0, 0.0])
    bodies = (
        Box([1.0, 1.0, 0.1], [0.0, 0.0, -0.05], name="floor"),
        Box([0.3, 0.3, 0.1], [0.35, -0.1, 0.05], name="step"),
        Box([0.05, 0.6, 1.5], [0.75, 0.0, 0.75], name="wall"),
    )
    return robot, contacts, com, bodies


def _median_ms(fn) -> tuple[float, object]:
    times, result = [], None
    for _ in range(REPEATS):
        clear_linearisation_caches()
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times), result


def _linearisation_us(robot, contacts, com, bodies) -> tuple[float, float, float]:
    """Median times [us] of the collision-pair searches (``CollisionChecker.nearby``) and of
    the constraint rows (``constraint_rows``) of one cold solve, and the mean GJK calls."""
    t = linearisation_times(
        collision_checker(robot, bodies),
        lambda: solve_ik(robot, contacts, com, robot.q_reference, bodies),
    )
    return (
        1e6 * statistics.median(t.nearby),
        1e6 * statistics.median(t.constraint_rows),
        statistics.mean(t.gjk),
    )


def main() -> None:
    robot, contacts, com, bodies = _setup()
    solve_ik(robot, contacts, com, robot.q_reference, bodies)  # build the collision model
    print(f"{'solver':<10}{'case':<8}{'median [ms]':>12}{'iterations':>12}{'converged':>11}")
    for solver in SOLVERS:
        ms, cold = _median_ms(
            lambda s=solver: solve_ik(robot, contacts, com, robot.q_reference, bodies, solver=s)
        )
        print(f"{solver:<10}{'cold':<8}{ms:>12.2f}{cold.iterations:>12}{cold.converged!s:>11}")
        shifted = com + np.array([0.013, 0.0, 0.0])
        ms, warm = _median_ms(
            lambda s=solver, q=cold.q, c=shifted: solve_ik(robot, contacts, c, q, bodies, solver=s)
        )
        print(f"{solver:<10}{'warm':<8}{ms:>12.2f}{warm.iterations:>12}{warm.converged!s:>11}")
    pairs_us, rows_us, gjk = _linearisation_us(robot, contacts, com, bodies)
    print(
        f"collision pairs: median {pairs_us:.0f} us per search ({gjk:.0f} GJK calls), "
        f"constraint rows {rows_us:.0f} us"
    )


if __name__ == "__main__":
    main()
