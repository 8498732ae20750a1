"""Why Talos' feet do not leave rung 1 of the vertical ladder: the foot reach, measured.

Plans the vertical ladder (Talos, the scene's 0.7 x tau_max, IK tolerances ``--ik-tol``,
default 0.5 mm / 5 mrad / 2 mm: the plan then has both feet on rung 1 and both hands moved
up after them), or reads a saved ``brlv-plan/1`` file (``--plan``), and from its last state
with four contacts puts the hands on each rung pair of ``--hands`` (grasp variant
``--grasp``), optimises that stance (Algorithm 1), removes ``--limb`` and tries to reach
each foothold of ``--footholds`` with the sequencer's reach. For each foothold it also prints
three IK solves from the remove posture (the contacts plus the foothold): with the remove
CoM kept (horizontal) and the scene's bodies, the same without bodies, and with the bodies
but no CoM task; each with the largest contact error [mm], the CoM shift from the remove
state [mm] and the pairs within 6 mm; and the supports' contact-only CoM window
(:func:`planner.budget.com_window`, x) that the reach state's CoM must lie in.

Run: ``.venv/bin/python bench/bench_ladder_step.py [--plan plan.json] [--torque-scale X]
[--hands 9,9 10,8 ...] [--grasp d] [--limb right_foot] [--footholds rung2/right/b ...]``.
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np
import pinocchio as pin

from planner.budget import com_window
from planner.contact import contact_from_candidate
from planner.ik import collision_checker, solve_ik
from planner.optimizer import ik_tolerances
from planner.robot import load_robot
from planner.sequencer import SequencerConfig, _Sequencer, _sorted, default_selector, plan
from scenes import make_scene


def _near(checker, bodies, model, q, activation=0.006) -> str:
    d = checker._data
    pin.forwardKinematics(model, d, np.asarray(q, float))
    names = checker.shapes.links
    out = [
        f"{names[a]}-{names[b] if is_self else bodies[b].name}:{1e3 * dist:.0f}"
        for a, b, is_self, dist, *_ in checker.pairs(d, (), activation, True)
    ]
    return "; ".join(sorted(out))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plan", default=None, help="a saved brlv-plan/1 file")
    ap.add_argument("--torque-scale", type=float, default=0.7)
    ap.add_argument("--ik-tol", type=float, nargs=3, default=(5e-4, 5e-3, 2e-3))
    ap.add_argument("--hands", nargs="*", default=["9,9", "10,8", "8,8"])
    ap.add_argument("--grasp", default="d", help="hand grasp variant (h, u, d)")
    ap.add_argument("--limb", default="right_foot")
    ap.add_argument(
        "--footholds", nargs="*", default=["rung2/right/a", "rung2/right/b", "rung2/right/c"]
    )
    args = ap.parse_args(argv)
    scene = make_scene("vertical_ladder")
    robot = load_robot("talos", args.torque_scale)
    names = ("ik_position_tol", "ik_rotation_tol", "ik_com_tol")
    cfg = SequencerConfig(max_time=300.0)
    cfg = replace(
        cfg, optimizer=replace(cfg.optimizer, **dict(zip(names, args.ik_tol, strict=True)))
    )
    if args.plan:
        from planner.plan_io import load_plan

        p = load_plan(args.plan)
    else:
        res = plan(scene, robot, config=cfg)
        p = res.plan if res.success else res.partial
        print(
            f"plan: {res.stats.states} states, {res.stats.states_generated} generated; {res.reason}"
        )
        print("moved:", " ".join(f"{t.limb}:{t.candidate}" for t in res.stats.transitions))
    st = next(s for s in reversed(p.states) if len(s.contacts) == 4)
    seq = _Sequencer(scene, robot, default_selector(scene, cfg), replace(cfg, max_states=10**6))
    seq.com0 = np.asarray(p.states[0].com)
    bodies, tol = seq.bodies, ik_tolerances(cfg.optimizer)
    checker = collision_checker(robot, bodies)
    data = robot.model.createData()
    keep = [c for c in st.contacts if c.limb not in ("right_hand", "left_hand")]

    def contact(limb, name):
        return contact_from_candidate(limb, scene.candidate(name), robot.mass, cfg.f_cst_scaling)

    for pair in args.hands:
        r, lft = (int(k) for k in pair.split(","))
        hands = [
            contact("right_hand", f"rung{r}/right_hand/{args.grasp}"),
            contact("left_hand", f"rung{lft}/left_hand/{args.grasp}"),
        ]
        cs = _sorted([*keep, *hands])
        q = seq._ik(cs, None, st.q, bodies)
        s = None if q is None else seq.optimize(cs, q, None, "suspend", None)
        head = f"hands {r},{lft} {args.grasp}:"
        if s is None:
            print(head, "stance:", "no IK" if q is None else seq.last_reason)
            continue
        rem, _ = seq.remove(s, args.limb)
        if rem is None:
            print(head, f"stance CoM x {s.com[0]:.3f}; remove fails: {seq.last_reason}")
            continue
        w = com_window(rem.contacts, robot.mass, 0)
        print(
            head,
            f"stance CoM x {s.com[0]:.3f}, remove CoM x {rem.com[0]:.3f}"
            f" (max |BRLV| {rem.brlv_max:.3f}); supports' CoM x window"
            f" [{w[0]:.3f}, {w[1]:.3f}]",
        )
        for name in args.footholds:
            new = contact(args.limb, name)
            both = _sorted([*rem.contacts, new])
            for label, target, bod in (
                ("CoM kept, bodies", rem.com, bodies),
                ("CoM kept, no bodies", rem.com, ()),
                ("no CoM, bodies", None, bodies),
            ):
                ik = solve_ik(
                    robot, both, target, rem.q, bod, max_iterations=200, stall_iterations=20, **tol
                )
                com = pin.centerOfMass(robot.model, data, np.asarray(ik.q))
                err = max(e[0] for e in ik.contact_errors.values())
                dx, dy = 1e3 * (com - rem.com)[:2]
                near = _near(checker, bodies, robot.model, ik.q) if bod else ""
                print(
                    f"  {name} IK {label}: converged={ik.converged} max contact error "
                    f"{1e3 * err:.1f} mm, CoM shift ({dx:.0f}, {dy:.0f}) mm  {near}"
                )
            out = seq.reach(rem, args.limb, scene.candidate(name))
            verdict = f"feasible, max |BRLV| {out.brlv_max:.3f}" if out else seq.last_reason
            print(f"  {name} reach: {verdict}", flush=True)


if __name__ == "__main__":
    main()
