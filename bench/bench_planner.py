"""Benchmark of the motion sequencer with the greedy selector (paper, Section III-B/C).

Plans every scene with Talos (or ``--robot g1``) and prints, per run: success, states,
backtracks, optimizer calls, total time, time per state, the candidate variants the feet
chose, the reason it stopped, and the ratios to the paper's
figures (step ladder 2 steps: 24 states / 52.4 s; vertical ladder 5 steps: 60 / 77.6 s; rock
wall 1.5 m: 160 / 456 s; the paper gives no figure for the car entry). Failures are reported
as they are.

Run: ``.venv/bin/python bench/bench_planner.py [--rock-seeds 3] [--max-time 300]
[--torque-scale X] [--reach-factor F] [--opt-iterations N --opt-patience P]
[--max-backtracks B] [--max-states S] [--ik-stall N] [--ik-max-iterations N] [--robot g1]
[--scene-param KEY=VALUE ...] [--ik-tol POS ROT COM] [--connect-check]``
(``--torque-scale`` overrides every scene's tau_max factor; the next ones override the
selector's reach filter and the sequencer's budgets (``--ik-stall`` /
``--ik-max-iterations``: ``SequencerConfig.ik_stall_iterations`` / ``ik_max_iterations`` of
the reach IK calls); ``--ik-tol`` sets the IK convergence tolerances of Algorithm 1 and the
sequencer (``OptimizerConfig.ik_position_tol`` [m], ``ik_rotation_tol`` [rad], ``ik_com_tol``
[m]); ``--connect-check`` turns on ``SequencerConfig.connect_check`` (every transition
connected and timed while planning; the summary line then counts the transitions timed and
refused); ``--scene-param`` values are read as
JSON, else as YAML scalars (:func:`scenes.params.parse_params`), and go to every scene's
generator, e.g.
``--scenes vertical_ladder --robot g1 --scene-param ladder_distance=0.4``). A summary line
per scene gives the success rate over its runs (e.g. the rock walls' seeds).
"""

from __future__ import annotations

import argparse
import hashlib
from collections import Counter
from dataclasses import replace

import numpy as np

from planner.robot import load_robot
from planner.sequencer import SequencerConfig, default_selector, plan
from scenes import make_scene
from scenes.params import parse_params

#: The paper's (states, seconds) per scene.
PAPER = {
    "step_ladder": (24, 52.4),
    "vertical_ladder": (60, 77.6),
    "rock_wall": (160, 456.0),
    "car_entry": None,
}


def plan_digest(res) -> str:
    """First 16 hex digits of the SHA-256 of a plan result, bit for bit: every state's phase,
    target limb, configuration ``q``, CoM [m], contacts (limb, label, position [m], rotation),
    wrenches [N, N m], torques [N m], BRLV elements and feasibility (the returned plan, else
    the partial one), then ``success`` and the stats states / generated / backtracks /
    optimizer and IK calls (time excluded). Two runs with the same digest planned the same."""
    h = hashlib.sha256()
    chosen = res.plan if res.plan is not None else res.partial
    for s in chosen.states if chosen is not None else ():
        h.update(f"{s.phase}|{s.target_limb}|{s.feasible}".encode())
        for a in (s.q, s.com, s.wrenches, s.tau, s.brlv.elements):
            h.update(np.ascontiguousarray(a, dtype=float).tobytes())
        for c in s.contacts:
            h.update(f"{c.limb}|{getattr(c, 'label', '')}".encode())
            h.update(np.ascontiguousarray(c.position, dtype=float).tobytes())
            h.update(np.ascontiguousarray(c.rotation, dtype=float).tobytes())
    st = res.stats
    counts = (st.states, st.states_generated, st.backtracks, st.optimizer_calls, st.ik_calls)
    h.update(f"{res.success}|{counts}".encode())
    return h.hexdigest()[:16]


def run(
    name: str,
    params: dict,
    torque_scale: float | None,
    cfg: SequencerConfig,
    reach_factor: float | None = None,
    robot: str = "talos",
) -> dict:
    """Plan one scene with ``robot``; returns the table row."""
    scene = make_scene(name, **params)
    ts = torque_scale if torque_scale is not None else scene.planner.get("torque_scale", 0.4)
    selector = None
    if reach_factor is not None:
        selector = replace(default_selector(scene, cfg), reach_factor=reach_factor)
    res = plan(scene, load_robot(robot, ts), selector=selector, config=cfg)
    st = res.stats
    paper = PAPER.get(name)
    return {
        "scene": name + (f" seed {params['seed']}" if "seed" in params else ""),
        "tau_scale": ts,
        "success": res.success,
        "states": st.states,
        "generated": st.states_generated,
        "backtracks": st.backtracks,
        "opt_calls": st.optimizer_calls,
        "connect": (st.connect_checks, st.connect_rejections),
        "time_s": st.time_s,
        "s_per_state": st.time_s / max(st.states_generated, 1),
        "states_ratio": st.states / paper[0] if paper else float("nan"),
        "time_ratio": st.time_s / paper[1] if paper else float("nan"),
        "moved": " ".join(
            f"{t.limb[:1]}{t.limb.split('_')[1][0]}:{t.candidate}" for t in st.transitions
        ),
        "foot_variants": dict(
            sorted(Counter(t.variant for t in st.transitions if t.limb.endswith("foot")).items())
        ),
        "reason": res.reason,
        "digest": plan_digest(res),
    }


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rock-seeds", type=int, default=2, help="rock walls with seeds 0..k-1")
    ap.add_argument("--max-time", type=float, default=300.0, help="budget per scene [s]")
    ap.add_argument("--torque-scale", type=float, default=None)
    ap.add_argument("--scenes", nargs="*", default=list(PAPER))
    ap.add_argument("--reach-factor", type=float, default=None, help="selector reach filter")
    ap.add_argument("--opt-iterations", type=int, default=None, help="Algorithm 1 loop limit")
    ap.add_argument("--opt-patience", type=int, default=None)
    ap.add_argument("--max-backtracks", type=int, default=None)
    ap.add_argument("--max-states", type=int, default=None)
    ap.add_argument(
        "--ik-stall", type=int, default=None, help="reach IK stall iterations (default 10)"
    )
    ap.add_argument(
        "--ik-max-iterations", type=int, default=None, help="reach IK iteration cap (200)"
    )
    ap.add_argument("--robot", default="talos", help="robot profile (talos, g1)")
    ap.add_argument("--connect-check", action="store_true", help="SequencerConfig.connect_check on")
    ap.add_argument(
        "--ik-tol",
        type=float,
        nargs=3,
        default=None,
        metavar=("POS", "ROT", "COM"),
        help="IK tolerances [m, rad, m]",
    )
    ap.add_argument(
        "--scene-param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="generator parameter for every scene (repeatable)",
    )
    args = ap.parse_args(argv)
    extra = parse_params(args.scene_param)
    cfg = SequencerConfig(max_time=args.max_time, connect_check=args.connect_check)
    oc = {
        k: v
        for k, v in (("max_iterations", args.opt_iterations), ("patience", args.opt_patience))
        if v is not None
    }
    if args.ik_tol is not None:
        names = ("ik_position_tol", "ik_rotation_tol", "ik_com_tol")
        oc |= dict(zip(names, args.ik_tol, strict=True))
    if oc:
        cfg = replace(cfg, optimizer=replace(cfg.optimizer, **oc))
    for k in ("max_backtracks", "max_states"):
        if getattr(args, k) is not None:
            cfg = replace(cfg, **{k: getattr(args, k)})
    if args.ik_stall is not None:
        cfg = replace(cfg, ik_stall_iterations=args.ik_stall)
    if args.ik_max_iterations is not None:
        cfg = replace(cfg, ik_max_iterations=args.ik_max_iterations)
    runs = []
    for name in args.scenes:
        if name == "rock_wall":
            runs += [(name, {**extra, "seed": k}) for k in range(args.rock_seeds)]
        else:
            runs.append((name, dict(extra)))
    rows = []
    for name, params in runs:
        row = run(name, params, args.torque_scale, cfg, args.reach_factor, args.robot)
        rows.append(row)
        print(
            f"{row['scene']:<18} tau x{row['tau_scale']:<4} ok={row['success']!s:<5} "
            f"states={row['states']:>3} (generated {row['generated']:>3}) "
            f"backtracks={row['backtracks']:>3} opt_calls={row['opt_calls']:>4} "
            f"time={row['time_s']:7.1f}s ({row['s_per_state']:.2f} s/state) "
            f"vs paper: states x{row['states_ratio']:.2f} time x{row['time_ratio']:.2f}",
            flush=True,
        )
        print(f"    moved: {row['moved'] or '-'}\n    stop: {row['reason']}", flush=True)
        print(f"    foot variants chosen: {row['foot_variants'] or '-'}", flush=True)
        print(f"    plan digest: {row['digest']}", flush=True)
        if cfg.connect_check:
            timed, refused = row["connect"]
            print(f"    connect check: {timed} transitions timed, {refused} refused", flush=True)
    for name in dict.fromkeys(n for n, _ in runs):
        mine = [r for r in rows if r["scene"].split(" seed ")[0] == name]
        ok = [r for r in mine if r["success"]]
        mean = {
            k: sum(r[k] for r in ok) / len(ok) if ok else float("nan")
            for k in ("states", "backtracks", "time_s")
        }
        print(
            f"{name} ({args.robot}): {len(ok)}/{len(mine)} reached the goal; over those: "
            f"states {mean['states']:.1f}, backtracks {mean['backtracks']:.1f}, "
            f"time {mean['time_s']:.1f} s (means)",
            flush=True,
        )


if __name__ == "__main__":
    main()
