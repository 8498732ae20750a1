"""Demonstrations that combine the planner's parts on a fixed, hand-built key-pose sequence.

``first_step_key_poses`` is Talos's first climbing step on the step ladder, built with the
robot-state optimizer (not yet by the motion sequencer, which cannot complete a climb yet):
both feet on the floor and both hands on the rails -> remove the right foot -> reach it onto
the first tread -> suspend. ``brlv-first-step`` connects, times and executes it in PyBullet.
"""

from __future__ import annotations

import argparse
import json
import sys
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from planner.contact import contact_from_candidate
from planner.exceptions import PlannerError
from planner.ik import solve_ik
from planner.optimizer import OptimizerConfig, optimize_robot_state
from planner.robot import load_robot
from planner.state import RobotState
from planner.statics import optimize_brlv


@cache
def first_step_key_poses(rung: int = 6):
    """Talos's first climbing step on the step ladder: (scene, robot, 4 key poses).

    initial (both feet on the floor, hands on ``rail_*/rung``) -> remove (right foot unloaded,
    kept at its contact) -> reach (right foot on ``step1/right``, zero wrench) -> suspend.
    """
    from scenes import make_scene

    scene = make_scene("step_ladder")
    robot = load_robot("talos", scene.planner["torque_scale"])

    def contact(limb, name):
        return contact_from_candidate(limb, scene.candidate(name), robot.mass)

    rh, lh = contact("right_hand", f"rail_right/{rung}"), contact("left_hand", f"rail_left/{rung}")
    lf, rf0 = contact("left_foot", "floor/left/0"), contact("right_foot", "floor/right/0")
    rf1 = contact("right_foot", "step1/right")
    four, three = [rh, lh, rf0, lf], [rh, lh, lf]
    model = robot.model
    q = np.array(robot.q_reference)
    q[0] += lf.position[0]
    com = pin.centerOfMass(model, model.createData(), q).copy()
    for bodies in ((), scene.bodies):  # seed without the bodies first, as cli.balance_problem
        q = np.array(solve_ik(robot, four, com, q, bodies, max_iterations=300).q)
    cfg = OptimizerConfig(max_iterations=20)
    s0 = optimize_robot_state(robot, four, q, scene.bodies, config=cfg).state
    # remove: the optimizer's CoM on three contacts, the foot kept on its contact by the IK
    r1 = optimize_robot_state(robot, three, s0.q, scene.bodies, config=cfg).state
    q1 = np.array(solve_ik(robot, four, r1.com, s0.q, scene.bodies, max_iterations=300).q)
    sol = optimize_brlv(robot, q1, three)
    com1 = pin.centerOfMass(model, model.createData(), q1).copy()
    s1 = RobotState(
        "remove", "right_foot", q1, com1, tuple(three), sol.wrenches, sol.tau, sol.brlv,
        sol.feasible,
    )  # fmt: skip
    q2 = np.array(s1.q)
    for bodies in ((), scene.bodies):
        q2 = np.array(solve_ik(robot, [*three, rf1], s1.com, q2, bodies, max_iterations=300).q)
    sol = optimize_brlv(robot, q2, three)
    w2 = np.vstack([sol.wrenches, np.zeros((1, 6))])
    com2 = pin.centerOfMass(model, model.createData(), q2).copy()
    s2 = RobotState(
        "reach", "right_foot", q2, com2, (*three, rf1), w2, sol.tau, sol.brlv, sol.feasible
    )
    s3 = optimize_robot_state(
        robot, [*three, rf1], q2, scene.bodies, config=cfg, phase="suspend",
        target_limb="right_foot",
    ).state  # fmt: skip
    return scene, robot, (s0, s1, s2, s3)


def first_step_main(argv=None) -> int:
    """Entry point of ``brlv-first-step``: connect, time and execute Talos's first step.

    For each transition: the collision-free whole-body path (:func:`planner.connector.connect`),
    its feasible duration window (instantaneous and 3 s average torque limits), execution in
    PyBullet at the window's middle (each transition from its planned start); writes
    ``first_step.gif``, ``timing.png`` (Fig. 12: the swing at a too fast, a feasible and a too
    slow duration) and ``report.json``; prints a table. Exit 0 when every transition executes.
    """
    from rich.console import Console
    from rich.table import Table

    from planner.connector import plot_knee_torques, time_trajectory
    from planner.executor import Executor, ExecutorConfig, write_gif
    from planner.playback import execute_states
    from planner.pybullet_world import Camera

    ap = argparse.ArgumentParser(prog="brlv-first-step", description=first_step_main.__doc__)
    ap.add_argument("--out", type=Path, default=Path("out/first_step"))
    ap.add_argument("--frame-every", type=int, default=100, help="simulation steps per frame")
    args = ap.parse_args(argv)
    try:
        scene, robot, states = first_step_key_poses()
    except PlannerError as e:
        print(f"brlv-first-step: error: {e}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    c = np.mean([s.com for s in states], axis=0)
    cam = Camera(target=(c[0], c[1], c[2] - 0.2), distance=2.6, yaw=-60, pitch=-10)
    cfg = ExecutorConfig(frame_every=args.frame_every, frame_size=(320, 240), camera=cam)
    table = Table(title="Talos, first step on the step ladder")
    for col in (
        "transition",
        "window (s)",
        "limits below/above",
        "executed (s)",
        "success",
        "max slip (mm)",
        "peak |tau|/tau_inst",
        "peak |avg 3 s|/tau_max",
    ):
        table.add_column(col)
    frames, report, ok = [], [], True
    with Executor(robot, scene.bodies, cfg) as ex:
        for seg in execute_states(ex, robot, states, scene.bodies):
            rep, timing = seg.report, seg.timing
            ok &= seg.success
            if rep is None:  # the path could not be built
                table.add_row(f"{seg.start_phase} -> {seg.end_phase}", "-", "-", "-",
                              f"no ({seg.reason})", "-", "-", "-")  # fmt: skip
                continue
            frames += list(rep.frames)
            slip = max(rep.max_slip.values(), default=0.0)
            window = f"[{seg.window[0]:.2f}, {seg.window[1]:.2f}]" if seg.window else "none"
            table.add_row(
                f"{seg.start_phase} -> {seg.end_phase}",
                window,
                f"{timing.limit_below or '-'} / {timing.limit_above or '-'}",
                f"{seg.duration:.2f}",
                "yes" if rep.success else f"no ({rep.reason})",
                f"{slip * 1e3:.1f}",
                f"{rep.peak_tau_ratio:.2f}",
                f"{rep.peak_average_ratio:.2f}",
            )
            report.append(
                {
                    "transition": f"{seg.start_phase}->{seg.end_phase}",
                    "window": [timing.t_min, timing.t_max],
                    "duration": seg.duration,
                    "execution": rep.to_dict(),
                }
            )
            if seg.end_phase == "reach" and seg.window:  # Fig. 12 for the swing
                durations = (0.5 * timing.t_min, seg.duration, 1.5 * timing.t_max)
                plot_knee_torques(
                    robot,
                    [time_trajectory(robot, seg.path, d, dt=0.01) for d in durations],
                    args.out / "timing.png",
                )
    Console(width=120).print(table)
    if frames:
        write_gif(frames, args.out / "first_step.gif", fps=10)
    (args.out / "report.json").write_text(json.dumps(report, default=float))
    print(f"wrote {args.out}/")
    return 0 if ok else 1


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(first_step_main())
