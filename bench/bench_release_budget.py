"""Contact budget of releasing one hand: where may the CoM be so that the other contacts hold?

For a stance (the contacts of a plan state) and a limb to release, a linear program over the
remaining contacts' wrenches (:func:`planner.budget.com_window`) finds the smallest and
largest CoM x (world) for which the robot's weight is held in static equilibrium within the
contact limits of Eq. 3 and with every wrench component within its BRLV normaliser ``F_max``
(Eq. 5). Joint torques are left out, so the window is a necessary condition: a CoM outside
it has no feasible state at all, whatever the posture; inside it, feasibility still depends
on the torques and on whether the IK reaches that CoM without collisions.

Plans a scene (default: the vertical ladder) and prints, for every state with both hands and
both feet in contact, the state's CoM x, the feet's contact x, its own CoM-x window and that
of each limb's release. Run: ``.venv/bin/python bench/bench_release_budget.py [--robot g1]
[--torque-scale X] [--max-time S] [--scene-param KEY=VALUE ...] [--plan plan.json]``
(``--plan``: analyse a saved ``brlv-plan/1`` file instead of planning).
"""

from __future__ import annotations

import argparse

from planner.budget import com_window, release_windows

__all__ = ["com_window", "main", "release_windows"]


def _fmt(w) -> str:
    return "none" if w is None else f"[{w[0]:.3f}, {w[1]:.3f}]"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plan", default=None, help="analyse this brlv-plan/1 file")
    ap.add_argument("--scene", default="vertical_ladder")
    ap.add_argument("--robot", default="talos")
    ap.add_argument("--torque-scale", type=float, default=None)
    ap.add_argument("--max-time", type=float, default=120.0, help="planning budget [s]")
    ap.add_argument("--scene-param", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    if args.plan:
        from planner.plan_io import load_plan

        p = load_plan(args.plan)
        print(f"{args.plan}: {p.robot.name}, {len(p.states)} states")
    else:
        from planner.robot import load_robot
        from planner.sequencer import SequencerConfig, plan
        from scenes import make_scene
        from scenes.params import parse_params

        scene = make_scene(args.scene, **parse_params(args.scene_param))
        ts = args.torque_scale or scene.planner.get("torque_scale", 0.4)
        cfg = SequencerConfig(max_time=args.max_time)
        res = plan(scene, load_robot(args.robot, ts), config=cfg)
        p = res.plan if res.success else res.partial
        print(f"{args.scene} {args.robot} x{ts}: success={res.success}, {res.stats.states} states")
        print(f"stop: {res.reason}")
    mass = p.robot.mass
    for i, s in enumerate(p.states):
        limbs = {c.limb for c in s.contacts}
        if len(limbs) < 4:
            continue
        feet_x = max(c.position[0] for c in s.contacts if c.limb.endswith("foot"))
        wins = "  ".join(f"-{k}: {_fmt(w)}" for k, w in release_windows(s, mass).items())
        own = _fmt(com_window(s.contacts, mass))
        print(f"{i:3d} {s.phase:8s} com_x {s.com[0]:.3f} feet_x {feet_x:.3f} all {own} {wins}")


if __name__ == "__main__":
    main()
