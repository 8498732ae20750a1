"""Command-line entry points.

``brlv-balance``: the paper's ladder-balance experiment (Section III-A-4, Fig. 3-4). Talos holds
the step ladder with both hands and the right foot, starting from a posture whose CoM is far
behind the support foot; the robot-state optimizer moves the CoM until the state is feasible
and the BRLV stops decreasing. Prints the per-iteration table and writes, into ``--out``:
``plan.json`` (format ``brlv-plan/1``), ``history.json``, ``brlv_history.png`` (Fig. 3) and
``initial_pose.png`` / ``final_pose.png`` (Fig. 4).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

from planner.atomic import atomic_write_text
from planner.contact import F_CST_SCALINGS, ContactState, contact_from_candidate
from planner.exceptions import InvalidInput, PlannerError
from planner.ik import solve_ik
from planner.optimizer import OptimizerConfig, OptimizerResult, optimize_robot_state
from planner.plan_io import Plan, save_plan
from planner.robot import available_robots, load_robot


def balance_problem(
    robot_name="talos", torque_scale=None, f_cst_scaling="mass", back=0.18, scene_name="step_ladder"
):
    """Robot, contacts, bodies, start configuration and start CoM of the balance experiment.

    The start posture holds the balance stance (both hands on the rails, right foot on the
    first tread) with the CoM ``back`` [m] behind the support foot (toward -x, hanging on the
    arms); if no such posture is found the offset is halved, up to twice (G1 uses 9 cm). It
    is found as a sequencer would: the IK first puts both feet on the first tread without the
    scene bodies (a seed away from local minima), then with them, then lifts the left foot
    clear of the tread and releases it. The scene's stance is sized for Talos: the rails are
    grasped at 85% of the robot's shoulder height above the support tread (for Talos, the
    scene's own ``rail_*/10``).
    """
    from scenes import make_scene

    scene = make_scene(scene_name)
    ts = torque_scale if torque_scale is not None else scene.planner["torque_scale"]
    robot = load_robot(robot_name, torque_scale=ts)
    stance = dict(scene.stance("balance"))
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, np.array(robot.q_reference))
    shoulder = data.oMi[robot.model.getJointId(robot.limb("left_hand").own_joints[0])]
    height = stance["right_foot"].position[2] + 0.85 * shoulder.translation[2]
    for hand, side in (("right_hand", "right"), ("left_hand", "left")):
        rails = [c for c in scene.candidates_for(hand) if c.name.startswith(f"rail_{side}/")]
        if rails:
            stance[hand] = min(rails, key=lambda c: abs(c.position[2] - height))
    contacts = [
        contact_from_candidate(limb, cand, robot.mass, f_cst_scaling)
        for limb, cand in stance.items()
    ]
    foot = next(c for c in contacts if c.limb == "right_foot")
    com0 = pin.centerOfMass(robot.model, data, np.array(robot.q_reference))
    left = contact_from_candidate("left_foot", scene.candidate("step1/left"), robot.mass)
    lifted = ContactState(
        "left_foot", left.position + [-0.04, 0.0, 0.04], left.rotation, left.limits
    )
    error = None
    for attempt in range(3):  # a smaller robot may not lean as far back: halve the offset
        offset = back / 2**attempt
        c_far = np.array([foot.position[0] - offset, 0.0, foot.position[2] + com0[2]])
        try:
            q = _seed(robot, scene, contacts, left, lifted, c_far, foot, offset)
        except PlannerError as e:
            error = e
            continue
        return scene, robot, contacts, q, c_far
    raise error


def _seed(robot, scene, contacts, left, lifted, c_far, foot, offset):
    """IK chain of :func:`balance_problem` (4 contacts, with bodies, lift, 3 contacts)."""
    q = np.array(robot.q_reference)
    q[0] += foot.position[0] - offset
    q[2] += foot.position[2]
    steps = [
        ([*contacts, left], (), True),
        ([*contacts, left], scene.bodies, True),
        ([*contacts, lifted], scene.bodies, False),
        (contacts, scene.bodies, True),
    ]
    for cs, bodies, required in steps:  # the lift only needs to move the foot clear
        # the seed stage starts far from the stance: its reach pre-check would be meaningless
        margin = 1.0 if not bodies else None
        ik = solve_ik(robot, cs, c_far, q, bodies, max_iterations=300, reach_margin=margin)
        if required and not ik.converged:
            raise PlannerError(
                f"no start posture for the balance stance ({len(cs)} contacts, "
                f"{'with' if bodies else 'without'} bodies, CoM {offset:.3f} m behind the "
                f"foot): {ik.message}"
            )
        q = np.array(ik.q)
    return q


def print_history(result: OptimizerResult, file=None) -> None:
    """Per-iteration table: BRLV norm, max |BRLV|, elements above 1, feasibility, CoM."""
    from rich.console import Console
    from rich.table import Table

    t = Table(title="robot-state optimizer (Algorithm 1)")
    for col in (
        "iter",
        "BRLV norm",
        "max|BRLV|",
        "> 1.0",
        "feasible",
        "CoM x (m)",
        "CoM y (m)",
        "IK iters",
    ):
        t.add_column(col, justify="right")
    for h in result.history:
        t.add_row(
            str(h.iteration),
            f"{h.brlv_norm:.3f}",
            f"{h.brlv_max:.3f}",
            str(len(h.above_one)),
            "yes" if h.feasible else "no",
            f"{h.com[0]:.3f}",
            f"{h.com[1]:.3f}",
            str(h.ik_iterations),
        )
    Console(file=file or sys.stdout, width=110).print(t)


def _history_json(result: OptimizerResult) -> dict:
    return {
        "feasible": result.feasible,
        "converged": result.converged,
        "reason": result.reason,
        "best_iteration": result.best_iteration,
        "iterations": [
            {
                "iteration": h.iteration,
                "com_target": h.com_target.tolist(),
                "com": h.com.tolist(),
                "brlv_norm": None if np.isnan(h.brlv_norm) else h.brlv_norm,
                "brlv_max": None if np.isnan(h.brlv_max) else h.brlv_max,
                "above_one": [list(a) for a in h.above_one],
                "feasible": h.feasible,
                "ik_iterations": h.ik_iterations,
            }
            for h in result.history
        ],
    }


def balance_main(argv=None) -> int:
    """Entry point of ``brlv-balance``."""
    ap = argparse.ArgumentParser(prog="brlv-balance", description=__doc__.split("\n\n")[1])
    ap.add_argument("--robot", default="talos", choices=available_robots())
    ap.add_argument("--solver", default="daqp", help="QP solver (daqp, quadprog, osqp, ...)")
    ap.add_argument(
        "--torque-scale",
        type=float,
        default=None,
        help="tau_max = URDF effort x this (default: the scene's, 0.4)",
    )
    ap.add_argument(
        "--f-cst",
        choices=F_CST_SCALINGS,
        default="mass",
        help="F_cst of the BRLV normaliser: scaled by mass/58 kg, or the paper's",
    )
    ap.add_argument("--max-iterations", type=int, default=150)
    ap.add_argument("--out", type=Path, default=Path("out/balance"))
    ap.add_argument("--no-pictures", action="store_true", help="skip the PyBullet renders")
    args = ap.parse_args(argv)
    try:
        scene, robot, contacts, q0, c0 = balance_problem(args.robot, args.torque_scale, args.f_cst)
        cfg = OptimizerConfig(
            solver=args.solver,
            gamma=scene.planner.get("gamma", 1.0),
            max_iterations=args.max_iterations,
        )
        result = optimize_robot_state(robot, contacts, q0, scene.bodies, com_init=c0, config=cfg)
    except PlannerError as e:
        print(f"brlv-balance: error: {e}", file=sys.stderr)
        return 2
    print_history(result)
    print(
        f"stopped: {result.reason}; feasible: {result.feasible}; best iteration "
        f"{result.best_iteration}; {result.iterations} iterations in "
        f"{result.time_total * 1e3:.1f} ms (IK {result.time_ik * 1e3:.1f} ms, QP "
        f"{result.time_qp * 1e3:.1f} ms)"
    )
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    from planner.report import plot_history

    plot_history(result, out / "brlv_history.png")
    (out / "history.json").write_text(json.dumps(_history_json(result), indent=1))
    if result.state is not None:
        plan = Plan(
            robot=robot,
            states=(result.state,),
            scene_name=scene.name,
            scene_params=scene.params,
            scene_seed=scene.seed,
            bodies=scene.bodies,
            planner={
                "solver": cfg.solver,
                "gamma": cfg.gamma,
                "f_cst": args.f_cst,
                "max_iterations": cfg.max_iterations,
            },
            stats={
                "backtracks": 0,
                "optimizer_calls": 1,
                "optimizer_iterations": result.iterations,
                "plan_time_s": result.time_total,
            },
        )
        save_plan(plan, out / "plan.json")
    if not args.no_pictures:
        from planner.pybullet_world import Camera, PyBulletWorld, save_png

        cam = Camera(target=(c0[0] + 0.1, 0.0, 0.85), distance=3.0, yaw=-30, pitch=-10)
        with PyBulletWorld(robot, scene.bodies) as world:
            world.set_configuration(q0)
            save_png(out / "initial_pose.png", world.render(480, 360, cam))
            if result.state is not None:
                world.set_configuration(result.state.q)
                save_png(out / "final_pose.png", world.render(480, 360, cam))
    print(f"wrote {out}/")
    return 0 if result.feasible else 1


def plan_main(argv=None) -> int:
    """Entry point of ``brlv-plan``: the motion sequencer with the greedy selector.

    Plans a scene with Talos (or G1) and writes into ``--out``: ``plan.json`` (brlv-plan/1;
    the deepest partial plan when the goal is not reached), ``brlv_per_limb.png`` (Fig. 6) and
    ``key_poses.png`` (Fig. 7, every state rendered); prints a summary table. With
    ``--execute`` the (partial) plan is then connected, timed and executed in PyBullet
    (:mod:`planner.playback`, each segment from its planned start) and ``execution.gif``,
    ``execution.json`` and ``execution.png`` (planned vs. measured loads) are written. Exit
    status 0 when the goal was reached (and, with ``--execute``, every segment executed), 1
    when not (the partial plan is still written), 2 on bad input.
    """
    from rich.console import Console
    from rich.table import Table

    from planner.sequencer import SequencerConfig, plan
    from scenes import SCENES, make_scene
    from scenes.params import parse_params

    ap = argparse.ArgumentParser(prog="brlv-plan", description=plan_main.__doc__.split("\n")[0])
    ap.add_argument("--scene", default="step_ladder", choices=SCENES)
    ap.add_argument("--seed", type=int, default=None, help="rock wall seed")
    ap.add_argument("--robot", default="talos", choices=available_robots())
    ap.add_argument(
        "--torque-scale",
        type=float,
        default=None,
        help="tau_max = URDF effort x this (default: the scene's)",
    )
    ap.add_argument("--max-time", type=float, default=300.0, help="planning budget [s]")
    ap.add_argument("--max-backtracks", type=int, default=50)
    ap.add_argument("--max-states", type=int, default=300, help="states generated (budget)")
    ap.add_argument("--out", type=Path, default=Path("out/plan"))
    ap.add_argument("--no-pictures", action="store_true", help="skip the PyBullet renders")
    ap.add_argument(
        "--scene-param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="scene generator parameter (repeatable), e.g. base_distance=0.15",
    )
    ap.add_argument(
        "--remove-touching",
        action="store_true",
        help="remove states keep the limb on its contact, unloaded (SequencerConfig)",
    )
    ap.add_argument(
        "--lift-off-check",
        action="store_true",
        help="accept a lifted remove only with a static lift-off (SequencerConfig.lift_off_check)",
    )
    ap.add_argument(
        "--skip-failed-removes",
        action="store_true",
        help="after a failed remove try the next limbs before backtracking (SequencerConfig)",
    )
    ap.add_argument(
        "--connect-check",
        action="store_true",
        help="accept a transition only if the connector times it (SequencerConfig.connect_check)",
    )
    ap.add_argument(
        "--ik-stall",
        type=int,
        default=SequencerConfig.ik_stall_iterations,
        help="reach IK stall iterations (SequencerConfig.ik_stall_iterations)",
    )
    ap.add_argument("--execute", action="store_true", help="execute the plan in PyBullet")
    args = ap.parse_args(argv)
    console = Console(width=110)
    try:
        params = parse_params(args.scene_param)
        for flag, value in (
            ("--max-states", args.max_states),
            ("--max-backtracks", args.max_backtracks),
            ("--ik-stall", args.ik_stall),
        ):
            if value < 1:
                raise InvalidInput(flag, value, "must be at least 1")
        if not args.max_time > 0:  # NaN fails too
            raise InvalidInput("--max-time", args.max_time, "must be positive [s]")
        if args.seed is not None:
            params["seed"] = args.seed
        scene = make_scene(args.scene, **params)
        ts = args.torque_scale if args.torque_scale is not None else scene.planner["torque_scale"]
        robot = load_robot(args.robot, torque_scale=ts)
        cfg = SequencerConfig(
            max_time=args.max_time,
            max_backtracks=args.max_backtracks,
            max_states=args.max_states,
            remove_touching=args.remove_touching,
            lift_off_check=args.lift_off_check,
            skip_failed_removes=args.skip_failed_removes,
            connect_check=args.connect_check,
            ik_stall_iterations=args.ik_stall,
        )
        with console.status(f"planning {args.scene} with {args.robot} (tau x {ts})..."):
            result = plan(scene, robot, config=cfg)
    except PlannerError as e:
        print(f"brlv-plan: error: {e}", file=sys.stderr)
        return 2
    st = result.stats
    table = Table(title=f"brlv-plan: {args.scene}, {args.robot}")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    rows = [
        ("goal reached", "yes" if result.success else "no"),
        ("stopped because", result.reason),
        ("states in the plan", str(st.states)),
        ("states generated", str(st.states_generated)),
        ("backtracks", str(st.backtracks)),
        ("optimizer calls", str(st.optimizer_calls)),
        ("planning time (s)", f"{st.time_s:.2f}"),
        ("time per state (s)", f"{st.time_s / max(st.states_generated, 1):.3f}"),
    ]
    if st.connect_checks:
        rows.append(
            (
                "transitions timed / refused",
                f"{st.connect_checks} / {st.connect_rejections}",
            )
        )
    for k, v in rows:
        table.add_row(k, v)
    console.print(table)
    if st.transitions:
        tt = Table(title="transitions")
        for col in ("limb", "candidate", "variant", "tried", "max|BRLV| remove/reach/suspend"):
            tt.add_column(col)
        for t in st.transitions:
            tt.add_row(
                t.limb,
                t.candidate,
                t.variant,
                str(len(t.tried)),
                " / ".join(f"{v:.3f}" for v in t.brlv_max),
            )
        console.print(tt)
    out_plan = result.plan if result.success else result.partial
    args.out.mkdir(parents=True, exist_ok=True)
    if out_plan is not None:
        from planner.report import plot_plan_brlv

        save_plan(out_plan, args.out / "plan.json")
        plot_plan_brlv(out_plan, args.out / "brlv_per_limb.png")
        if not args.no_pictures:
            from planner.pybullet_world import Camera, PyBulletWorld, save_png

            c = np.mean([s.com for s in out_plan.states], axis=0)
            cam = Camera(target=(c[0], c[1], c[2] - 0.15), distance=2.8, yaw=-30, pitch=-10)
            with PyBulletWorld(robot, scene.bodies) as world:
                frames = world.render_configurations([s.q for s in out_plan.states], 240, 320, cam)
            save_png(args.out / "key_poses.png", np.concatenate(frames, axis=1))
        print(
            f"wrote {args.out}/ ({'plan' if result.success else 'partial plan'}, "
            f"{len(out_plan.states)} states)"
        )
    executed = True
    if args.execute and out_plan is not None and len(out_plan.states) > 1:
        executed = _execute_plan(console, robot, scene, out_plan, args.out, result.connections)
    return 0 if result.success and executed else 1


def _execute_plan(console, robot, scene, plan_, out: Path, connections=None) -> bool:
    """Execute ``plan_`` in PyBullet; writes the GIF, JSON report and plot; all succeeded?"""
    from rich.table import Table

    from planner.executor import Executor, ExecutorConfig, write_gif
    from planner.playback import execute_states
    from planner.pybullet_world import Camera
    from planner.report import plot_execution

    c = np.mean([s.com for s in plan_.states], axis=0)
    cam = Camera(target=(c[0], c[1], c[2] - 0.15), distance=2.8, yaw=-30, pitch=-10)
    cfg = ExecutorConfig(frame_every=100, frame_size=(320, 240), camera=cam)
    with console.status("executing in PyBullet..."), Executor(robot, scene.bodies, cfg) as ex:
        segs = execute_states(ex, robot, plan_.states, scene.bodies, connections=connections)
    table = Table(
        title="execution in PyBullet (each segment from its planned start)",
        caption="spline: smallest distance to the bodies and the robot between the path's IK "
        "samples (negative: into a body); tau/inst: peak |tau| / (tau_max / 0.7); avg 3 s/max: "
        "peak |3 s mean of tau| / tau_max (the motors keep both)",
    )
    for col, wrap in (
        ("segment", False),
        ("limb", False),
        ("window [s]", False),
        ("T [s]", False),
        ("result", True),
        ("slip [mm]", False),
        ("spline [mm]", False),
        ("tau/inst", False),
        ("avg 3 s/max", False),
    ):
        table.add_column(col, no_wrap=not wrap)
    frames = []
    for k, seg in enumerate(segs):
        rep = seg.report
        slip = max(rep.max_slip.values(), default=0.0) if rep else float("nan")
        window = f"[{seg.window[0]:.2f}, {seg.window[1]:.2f}]" if seg.window else "none"
        table.add_row(
            f"{k}: {seg.start_phase}->{seg.end_phase}",
            str(seg.limb or "-"),
            window,
            f"{seg.duration:.2f}",
            "ok" if seg.success else seg.reason,
            f"{slip * 1e3:.1f}",
            "-" if seg.spline_clearance is None else f"{seg.spline_clearance * 1e3:.1f}",
            f"{rep.peak_tau_ratio:.2f}" if rep else "-",
            f"{rep.peak_average_ratio:.2f}" if rep else "-",
        )
        if rep is not None:
            frames += list(rep.frames)
    console.print(table)
    if frames:
        write_gif(frames, out / "execution.gif", fps=10)
    atomic_write_text(out / "execution.json", json.dumps([s.to_dict() for s in segs]))
    plot_execution(robot, segs, out / "execution.png")
    ok = all(s.success for s in segs)
    print(f"executed {sum(s.success for s in segs)}/{len(segs)} segments; wrote {out}/execution.*")
    return ok


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(balance_main())
