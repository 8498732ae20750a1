"""Benchmark of the robot-state optimizer on the ladder balance (issue 2).

Prints the median wall time of: one wrench QP per solver (3 and 4 contacts) and the parts of
the daqp one (build, solve with its residual checks, BRLV), one Eq. 6-7 CoM step, one IK (cold
and warm), one optimizer evaluation (IK + QP + CoM step), the whole balance optimisation; and the
ratio of the last to the paper's 2.7 s (14 iterations, EusLisp on a Core i7-3520M). Also the
cost of one collision linearisation (pairs, GJK calls, constraint rows) inside the balance, and a
digest of the balance's result (its configuration, BRLV and CoM targets, bit for bit), which a
speed-up that keeps the results leaves as it is.
The IK's linearisation cache is cleared before every timed call (a repeated identical call
would otherwise be served from it).

    .venv/bin/python bench/bench_optimizer.py [--repeat N]
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import time

import numpy as np
from _linearisation import linearisation_times

from planner.brlv import compute_brlv
from planner.cli import balance_problem
from planner.contact import contact_from_candidate
from planner.ik import clear_linearisation_caches, collision_checker, solve_ik
from planner.optimizer import OptimizerConfig, com_step, optimize_robot_state
from planner.statics import build_wrench_qp, optimize_brlv, solve_wrench_qp

PAPER_BALANCE_S = 2.7


def median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        clear_linearisation_caches()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def linearisation_cost(robot, contacts, q0, c0, bodies):
    """Wall times [s] and GJK calls of ``CollisionChecker.nearby`` (bounds, GJK calls,
    witness points), ``constraint_rows`` and ``smallest_distance`` (the IK's convergence
    check) over the calls of one balance optimisation
    (:class:`_linearisation.LinearisationTimes`)."""
    return linearisation_times(
        collision_checker(robot, bodies),
        lambda: optimize_robot_state(robot, contacts, q0, bodies, com_init=c0),
    )


def result_digest(result) -> str:
    """First 16 hex digits of the SHA-256 of the optimizer's final configuration, BRLV
    elements and the CoM target of every iteration (their bytes)."""
    h = hashlib.sha256(np.asarray(result.state.q).tobytes())
    h.update(np.asarray(result.state.brlv.elements).tobytes())
    for record in result.history:
        h.update(record.com_target.tobytes())
    return h.hexdigest()[:16]


def wrench_qp_parts(robot, q, contacts, result) -> list[tuple[str, float, str]]:
    """Median wall times [s] of the parts of one daqp wrench QP (the ladder's 3 contacts):
    the build, the solve with its residual checks, the BRLV, and the Eq. 6-7 CoM step."""
    qp = build_wrench_qp(robot, q, contacts)
    x, *_ = solve_wrench_qp(qp, "daqp", robot)
    F = x * qp.f_max
    tau = qp.g_act - qp.JT_act @ F
    parts = [
        ("build (Jacobians, gravity, P, G, h)", lambda: build_wrench_qp(robot, q, contacts)),
        ("solve + residual checks", lambda: solve_wrench_qp(qp, "daqp", robot)),
        ("BRLV of the solution", lambda: compute_brlv(robot, tau, contacts, F.reshape(-1, 6))),
    ]
    rows = [(f"  3 contacts, daqp: {name}", median_time(fn, 500), "") for name, fn in parts]
    t = median_time(lambda: com_step(robot, result.solution, result.state.com), 200)
    rows.append(("Eq. 6-7 CoM step (com_step, 3 pseudo-inverses)", t, ""))
    return rows


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=7, help="runs of the whole optimisation")
    args = ap.parse_args(argv)
    scene, robot, contacts, q0, c0 = balance_problem()
    result = optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0)
    q = np.array(result.state.q)
    left = contact_from_candidate("left_foot", scene.candidate("step1/left"), robot.mass)
    rows = []
    for solver in ("daqp", "quadprog", "osqp"):
        for cs in (contacts, [*contacts, left]):
            t = median_time(lambda s=solver, c=cs: optimize_brlv(robot, q, c, s), 200)  # robot.data
            rows.append(
                (f"wrench QP (build + solve + checks), {len(cs)} contacts, {solver}", t, "")
            )
    rows += wrench_qp_parts(robot, q, contacts, result)
    cold = median_time(
        lambda: solve_ik(
            robot, contacts, c0, np.array(robot.q_reference), scene.bodies, max_iterations=300
        ),
        5,
    )
    rows.append(("IK cold (from half-sitting at the origin)", cold, "may stall: local"))
    target = result.state.com + [0.013, 0.0, 0.0]
    warm = median_time(lambda: solve_ik(robot, contacts, target, q, scene.bodies), 30)
    rows.append(("IK warm (CoM moved 13 mm)", warm, ""))

    def evaluation():
        ik = solve_ik(robot, contacts, target, q, scene.bodies)
        sol = optimize_brlv(robot, ik.q, contacts, "daqp")
        com_step(robot, sol, target)

    rows.append(("optimizer evaluation (IK + QP + Eq. 6-7)", median_time(evaluation, 30), ""))
    runs = []
    for _ in range(args.repeat):
        clear_linearisation_caches()
        runs.append(optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0))
    total = statistics.median(r.time_total for r in runs)
    r0 = runs[0]
    rows.append(
        (
            f"whole balance optimisation ({r0.iterations} iterations, "
            f"{r0.evaluations} evaluations)",
            total,
            f"paper 2.7 s -> x{PAPER_BALANCE_S / total:.1f} faster",
        )
    )
    rows.append(("  of which IK", statistics.median(r.time_ik for r in runs), ""))
    rows.append(("  of which wrench QP", statistics.median(r.time_qp for r in runs), ""))
    lin = linearisation_cost(robot, contacts, q0, c0, scene.bodies)
    rows.append(
        (
            "  one collision-pair search (bounds + GJK + witness points)",
            statistics.median(lin.nearby),
            f"{len(lin.gjk)} in one balance, {statistics.mean(lin.gjk):.0f} GJK calls each",
        )
    )
    rows.append(
        (
            "  one set of constraint rows (G, h) from the pairs",
            statistics.median(lin.constraint_rows),
            "",
        )
    )
    if lin.smallest:
        rows.append(
            (
                "  one convergence check (smallest distance only)",
                statistics.median(lin.smallest),
                f"{len(lin.smallest)} in one balance, "
                f"{statistics.mean(lin.smallest_gjk):.1f} GJK calls each",
            )
        )
    cfg20 = OptimizerConfig(max_iterations=20)
    t20 = median_time(
        lambda: optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0, config=cfg20),
        3,
    )
    rows.append(("balance with the sequencer's 20-iteration cap", t20, ""))
    print(
        f"machine: {os.cpu_count()} cores; medians; result feasible={r0.feasible}, "
        f"first feasible iteration {r0.first_feasible_iteration}, "
        f"max|BRLV| {r0.state.brlv_max:.3f}, norm {r0.state.brlv.norm:.3f}, "
        f"digest {result_digest(r0)}"
    )
    print(f"{'what':62s} {'median':>12s}  note")
    for name, t, note in rows:
        unit = f"{t * 1e6:9.0f} us" if t < 1e-3 else f"{t * 1e3:9.2f} ms"
        print(f"{name:62s} {unit:>12s}  {note}")


if __name__ == "__main__":
    main()
