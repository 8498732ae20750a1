"""Why the foot removes on the rock wall fail: contact budget, BRLV elements, reachable CoMs.

Plans one rock wall (``--seed``, ``--robot``, ``--scene-param``) with the default sequencer and
records every foot remove (the state before it and the remove's result or failure state).
For each it prints the remaining contacts (hold, position, normal), the CoM, the CoM window
of the remaining contacts (:func:`planner.budget.com_window`, x and y), the contact-only BRLV
floor (:func:`planner.budget.brlv_floor`: the least ``max |BRLV|`` any posture can have on
these contacts, torques left out) free and at the state's CoM, and the largest BRLV
elements of the result (or failure) state.

``--probe N`` takes the N-th recorded remove (0-based) and probes whether a feasible remove
posture exists: for CoM targets on a grid around the current CoM (``--dx``, ``--dy``: start,
stop, count [m]) whose floor is <= 1, an IK on the remaining contacts (the removed limb
free) with and without the scene bodies, then the wrench QP; it prints the CoM the IK
reached, the floor there and the QP's ``max |BRLV|`` with its largest elements.

Run: ``.venv/bin/python bench/bench_rock_remove.py [--seed 0] [--robot talos]
[--max-time 120] [--probe 0 --dx 0 0.25 6 --dy -0.1 0.15 6]
[--scene-param KEY=VALUE ...]``
"""

from __future__ import annotations

import argparse

import numpy as np
import pinocchio as pin

from planner.budget import brlv_floor, com_window
from planner.exceptions import PlannerError
from planner.ik import solve_ik
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig
from planner.statics import optimize_brlv
from scenes import make_scene
from scenes.params import parse_params


def _top(brlv, n: int = 6) -> str:
    e, names = brlv.elements, brlv.element_names
    return ", ".join(f"{names[i]} {e[i]:+.2f}" for i in np.argsort(-np.abs(e))[:n])


def _fmt(w) -> str:
    return "none" if w is None else f"[{w[0]:+.3f}, {w[1]:+.3f}]"


def _floor(f) -> str:
    return "no equilibrium" if f is None else f"{f.value:.3f}"


def record_foot_removes(session: PlannerSession) -> list:
    """Wrap the session's remove step (its private sequencer) to record foot removes as
    ``(limb, state before, result or None, failure state or None, reason)``."""
    seq, out = session._seq, []
    remove = seq.remove

    def wrapped(current, limb):
        state, removed = remove(current, limb)
        if removed and limb in session.robot.feet:
            out.append((limb, current, state, seq.last_failure, seq.last_reason))
        return state, removed

    seq.remove = wrapped
    return out


def _supports(record) -> list:
    limb, before = record[:2]
    return [c for c in before.contacts if c.limb != limb]


def describe(robot, limb, before, result, failure, reason) -> None:
    supports = _supports((limb, before))
    shown = result if result is not None else failure
    print(f"== {limb} remove: {'feasible' if result is not None else 'FAILED: ' + reason}")
    print(f"   before: CoM {np.round(before.com, 3)}, max |BRLV| {before.brlv_max:.3f}")
    for c in supports:
        print(
            f"   {c.limb:10s} {c.label:18s} at {np.round(c.position, 3)} n {np.round(c.normal, 2)}"
        )
    m = robot.mass
    wx, wy = com_window(supports, m, 0), com_window(supports, m, 1)
    print(f"   CoM window x {_fmt(wx)} y {_fmt(wy)}")
    free = brlv_floor(supports, m)
    where = "" if free is None else f" at CoM xy {np.round(free.com_xy, 3)}"
    print(f"   contact-only floor of max |BRLV|: {_floor(free)}{where}")
    if shown is not None:
        at = brlv_floor(supports, m, shown.com[:2])
        print(
            f"   {'result' if result is not None else 'failure'}: CoM {np.round(shown.com, 3)},"
            f" max |BRLV| {shown.brlv_max:.3f} (floor there {_floor(at)}); {_top(shown.brlv)}"
        )


def probe(robot, scene, limb, before, dx, dy) -> None:
    """IK to CoM targets around ``before``'s CoM on the contacts left, then the wrench QP."""
    supports = tuple(c for c in before.contacts if c.limb != limb)
    data = robot.model.createData()
    com0 = np.asarray(before.com)
    print(f"-- probe: {limb} remove from CoM {np.round(com0, 3)} (the removed limb free)")
    for x in np.linspace(dx[0], dx[1], int(dx[2])):
        for y in np.linspace(dy[0], dy[1], int(dy[2])):
            target = com0 + np.array([x, y, 0.0])
            f = brlv_floor(supports, robot.mass, target[:2])
            if f is None or f.value > 1.0:
                continue
            for bodies, tag in ((tuple(scene.bodies), "with bodies"), ((), "no bodies  ")):
                ik = solve_ik(
                    robot, supports, target, before.q, bodies, max_iterations=200,
                    stall_iterations=20,
                )  # fmt: skip
                q = np.asarray(ik.q)
                com = pin.centerOfMass(robot.model, data, q)
                err = 1000 * float(np.linalg.norm(com[:2] - target[:2]))
                try:
                    sol = optimize_brlv(robot, q, supports, "daqp")
                    qp = f"max |BRLV| {sol.brlv.max_abs:.3f} feasible {sol.feasible!s:5}; "
                    qp += _top(sol.brlv, 4)
                except PlannerError:
                    qp = "no equilibrium"
                print(
                    f"   d=({x:+.2f}, {y:+.2f}) {tag}: CoM off target {err:5.1f} mm,"
                    f" floor {f.value:.3f}; {qp}"
                )


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--robot", default="talos")
    ap.add_argument("--torque-scale", type=float, default=None)
    ap.add_argument("--max-time", type=float, default=120.0)
    ap.add_argument("--probe", type=int, default=None, help="probe the N-th foot remove")
    ap.add_argument("--dx", type=float, nargs=3, default=(0.0, 0.25, 6))
    ap.add_argument("--dy", type=float, nargs=3, default=(-0.1, 0.15, 6))
    ap.add_argument("--show", type=int, default=6, help="foot removes to describe")
    ap.add_argument("--scene-param", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    scene = make_scene("rock_wall", **{**parse_params(args.scene_param), "seed": args.seed})
    ts = args.torque_scale or scene.planner.get("torque_scale", 0.7)
    robot = load_robot(args.robot, ts)
    session = PlannerSession(scene, robot, config=SequencerConfig(max_time=args.max_time))
    removes = record_foot_removes(session)
    res = session.run()
    st = res.stats
    print(
        f"rock wall seed {args.seed}, {args.robot} x{ts}: success {res.success}, "
        f"{st.states} states, {st.backtracks} backtracks, {st.time_s:.1f} s; stop: {res.reason}"
    )
    ok = [r[2].brlv_max for r in removes if r[2] is not None]
    floors = [f.value for r in removes if (f := brlv_floor(_supports(r), robot.mass))]
    line = f"foot removes: {len(removes)}, feasible {len(ok)}"
    if ok:
        line += f" (max |BRLV| {min(ok):.3f}-{max(ok):.3f})"
    if floors:
        line += f"; contact-only floors {min(floors):.3f}-{max(floors):.3f}"
    print(line)
    for r in removes[: args.show]:
        describe(robot, *r)
    if args.probe is not None and args.probe < len(removes):
        limb, before, *_ = removes[args.probe]
        probe(robot, scene, limb, before, args.dx, args.dy)


if __name__ == "__main__":
    main()
