"""Compare contact selectors on random rock walls with the plain BRLV planner.

    python evaluate.py                        # greedy, random, learned-replace, learned-seed
    python evaluate.py --walls 50 --workers 2 --out out/evaluate
    python evaluate.py --selectors greedy,random --walls 10 --first-seed 10000
    python evaluate.py --resume --out out/evaluate          # finish a killed run
    python evaluate.py --execute pybullet --walls 5         # also execute the plans

Every episode is one :func:`planner.sequencer.plan` call (backtracking on) on rock wall
``k`` (``k = first_seed, first_seed + 1, ...``; the default 10000 and up is held out from the
training walls 0-9999 and the validation walls 20000+) with one selector:

=================  =========================================================================
``greedy``         Eq. 8 (:class:`planner.selector.GreedySelector`, the scene's gains)
``random``         a random order of the env's K slots (:class:`agents.RandomSelector`)
``learned-replace``  the policy's order (:class:`agents.LearnedSelector`, ``replace``)
``learned-seed``   the policy's first choice, then Eq. 8 (``seed``)
=================  =========================================================================

The env id and env kwargs (robot, torque scale, scene parameters, sequencer budgets) default
to those the policy was trained with (its ``policy.json``); ``--env-kwargs`` overrides them.
Metrics per episode (a CSV row; the deepest committed sequence when the goal is not
reached): success, height reached (max CoM displacement along the target direction [m]),
transitions, states generated, backtracks, optimizer calls, planning time [s], peak and mean
max|BRLV| over the committed states, and with ``--execute pybullet`` whether PyBullet
executed every committed transition without a fall.

Output in ``--out``: ``episodes.csv`` (one row per episode and selector, with the wall seed,
the selector and the env version, appended and flushed as episodes finish), ``results.json``
(settings, rows and the per-selector summary, rewritten atomically after every episode),
``selectors.png`` (success rate, transitions, backtracks, height per selector), ``brlv.png`` (BRLV
distributions) and the summary table in the terminal. ``--resume`` keeps the finished rows
of a killed run and runs only the missing (selector, wall) pairs.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import multiprocessing
import os
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

from planner.atomic import atomic_write_text
from planner.exceptions import PlannerError

SELECTORS = ("greedy", "random", "learned-replace", "learned-seed")
DEFAULT_POLICY = Path(__file__).resolve().parent / "agents" / "policies" / "rockwall_maskableppo"
COLUMNS = (
    "selector",
    "seed",
    "env_id",
    "env_version",
    "success",
    "height",
    "transitions",
    "states",
    "plan_states",
    "backtracks",
    "optimizer_calls",
    "plan_time_s",
    "brlv_peak",
    "brlv_mean",
    "executed",
    "executed_success",
    "reason",
)
NUMERIC = ("height", "transitions", "states", "plan_states", "backtracks", "optimizer_calls")
NUMERIC += ("plan_time_s", "brlv_peak", "brlv_mean")


def parse_args(argv=None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--selectors", default=",".join(SELECTORS), help="comma-separated subset")
    p.add_argument("--policy", default=str(DEFAULT_POLICY), help="policy directory")
    p.add_argument("--walls", type=int, default=50, help="number of rock walls")
    p.add_argument("--first-seed", type=int, default=10_000, help="first wall seed (held out)")
    p.add_argument("--env-id", default=None, help="default: the policy's (else RockWall-v0)")
    p.add_argument("--env-kwargs", type=json.loads, default=None, help="JSON; default: policy's")
    p.add_argument("--execute", choices=("none", "pybullet"), default="none")
    p.add_argument("--workers", type=int, default=1, help="parallel processes")
    p.add_argument("--seed", type=int, default=0, help="seed of the random selector")
    p.add_argument("--out", default="out/evaluate", help="output folder")
    p.add_argument("--resume", action="store_true", help="keep finished rows, run the rest")
    p.add_argument("--no-plots", action="store_true")
    args = p.parse_args(argv)
    args.selectors = [s.strip() for s in args.selectors.split(",") if s.strip()]
    bad = set(args.selectors) - set(SELECTORS)
    if bad:
        p.error(f"unknown selectors {sorted(bad)}; valid: {', '.join(SELECTORS)}")
    if args.walls < 1 or args.workers < 1:
        p.error("--walls and --workers must be >= 1")
    for flag, v in (("--first-seed", args.first_seed), ("--seed", args.seed)):
        if v < 0:
            p.error(f"{flag} must be a non-negative integer, got {v}")
    if args.env_kwargs is not None and not isinstance(args.env_kwargs, dict):
        p.error(f"--env-kwargs must be a JSON object, got {args.env_kwargs!r}")
    return args


# -- one episode (in a worker) --
_W: dict = {}


def _init_worker(settings: dict) -> None:
    """Build the env's configuration (robot, budgets) and load the policy once per process."""
    import torch

    from agents.envs import make_env

    torch.set_num_threads(1)
    env = make_env(settings["env_id"], settings["env_kwargs"]).unwrapped
    _W.clear()
    _W.update(settings=settings, env=env, policy=None)
    if any(s.startswith("learned") for s in settings["selectors"]):
        from agents.policy_io import load_policy

        _W["policy"] = load_policy(settings["policy"])


def _selector(name: str, scene, seed: int):
    from agents import RandomSelector
    from planner.sequencer import default_selector

    env = _W["env"]
    greedy = default_selector(scene, env.sequencer)
    if name == "greedy":
        return greedy
    if name == "random":
        return RandomSelector(greedy, env.n_slots, seed=seed * 1009 + _W["settings"]["seed"])
    from agents.learned import LearnedSelector

    return LearnedSelector(_W["policy"], name.split("-", 1)[1], greedy=greedy)


def run_episode(job: tuple[str, int]) -> dict:
    """Plan wall ``seed`` with selector ``name``; the CSV row."""
    import brlv_gym
    from planner.sequencer import plan
    from scenes import make_scene

    name, seed = job
    env, settings = _W["env"], _W["settings"]
    if env.random_scene:
        scene = make_scene(env.scene_name, **env.scene_params, seed=seed)
    else:
        scene = make_scene(env.scene_name, **env.scene_params)
    res = plan(scene, env.robot, selector=_selector(name, scene, seed), config=env.sequencer)
    states = res.partial.states if res.partial is not None else ()
    d = np.asarray(scene.target_direction, float)
    heights = [float(d @ (np.asarray(s.com) - np.asarray(states[0].com))) for s in states]
    brlv = [float(s.brlv_max) for s in states]
    row = {
        "selector": name,
        "seed": seed,
        "env_id": settings["env_id"],
        "env_version": f"{settings['env_id']} (brlv_gym {brlv_gym.__version__})",
        "success": int(res.success),
        "height": max(heights, default=0.0),
        "transitions": len(res.stats.transitions),
        "states": res.stats.states_generated,
        "plan_states": len(states),
        "backtracks": res.stats.backtracks,
        "optimizer_calls": res.stats.optimizer_calls,
        "plan_time_s": res.stats.time_s,
        "brlv_peak": max(brlv, default=math.nan),
        "brlv_mean": float(np.mean(brlv)) if brlv else math.nan,
        "executed": 0,
        "executed_success": "",
        "reason": res.reason,
    }
    if settings["execute"] == "pybullet" and len(states) > 1:
        from planner.executor import Executor
        from planner.playback import execute_states

        ex = Executor(env.robot, scene.bodies)
        try:
            segs = execute_states(ex, env.robot, states, scene.bodies, stop_on_failure=True)
        finally:
            ex.close()
        row["executed"] = sum(seg.success for seg in segs)
        row["executed_success"] = int(bool(segs) and all(seg.success for seg in segs))
    return row


# -- files --
def _atomic_json(path: Path, data) -> None:
    atomic_write_text(path, json.dumps(data, indent=1, allow_nan=True) + "\n")


def read_rows(path: Path) -> list[dict]:
    """Finished rows of an earlier run (a line cut by a kill is dropped)."""
    if not path.is_file():
        return []
    with path.open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if all(r.get(c) is not None for c in COLUMNS)]
    for r in rows:
        r["seed"] = int(r["seed"])
    return rows


def _num(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def summarize(rows: list[dict], selectors) -> dict:
    """Per selector: episodes, success rate, means of the numeric metrics, executed rate."""
    out = {}
    for name in selectors:
        rs = [r for r in rows if r["selector"] == name]
        if not rs:
            continue
        s = {"episodes": len(rs), "success_rate": float(np.mean([_num(r["success"]) for r in rs]))}
        for k in NUMERIC:
            s[k] = float(np.nanmean([_num(r[k]) for r in rs])) if rs else math.nan
        s["brlv_peak_max"] = float(np.nanmax([_num(r["brlv_peak"]) for r in rs]))
        ex = [_num(r["executed_success"]) for r in rs if str(r["executed_success"]) != ""]
        s["executed_success_rate"] = float(np.mean(ex)) if ex else None
        out[name] = s
    return out


def print_table(summary: dict, title: str) -> None:
    from rich.console import Console
    from rich.table import Table

    t = Table(title=title)
    cols = [
        ("selector", None),
        ("walls", "episodes"),
        ("success", "success_rate"),
        ("height [m]", "height"),
        ("transitions", "transitions"),
        ("states", "states"),
        ("backtracks", "backtracks"),
        ("optimizer calls", "optimizer_calls"),
        ("plan time [s]", "plan_time_s"),
        ("peak max|BRLV|", "brlv_peak"),
        ("mean max|BRLV|", "brlv_mean"),
        ("executed", "executed_success_rate"),
    ]
    for c, _ in cols:
        t.add_column(c, justify="left" if c == "selector" else "right")
    for name, s in summary.items():
        cells = [name]
        for _, k in cols[1:]:
            v = s.get(k)
            if v is None:
                cells.append("-")
            elif k == "episodes":
                cells.append(str(v))
            elif k in ("success_rate", "executed_success_rate"):
                cells.append(f"{100 * v:.0f}%")
            else:
                cells.append(
                    f"{v:.3f}" if k in ("height", "brlv_peak", "brlv_mean") else f"{v:.2f}"
                )
        t.add_row(*cells)
    Console(width=160).print(t)


def plot(rows: list[dict], selectors, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [s for s in selectors if any(r["selector"] == s for r in rows)]
    col = {n: [r for r in rows if r["selector"] == n] for n in names}
    x = np.arange(len(names))
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
    succ = [np.mean([_num(r["success"]) for r in col[n]]) for n in names]
    ax[0].bar(x + 1, succ, color="tab:green")
    for xi, v in zip(x + 1, succ, strict=True):
        ax[0].annotate(f"{100 * v:.0f}%", (xi, v), ha="center", va="bottom")
    ax[0].set_ylim(0, 1.05)
    ax[0].set_title("success rate")
    panels = ((1, "transitions", "transitions (deepest)"), (2, "backtracks", "backtracks"))
    for i, key, title in (*panels, (3, "height", "height reached [m]")):
        data = [[_num(r[key]) for r in col[n]] for n in names]
        ax[i].boxplot(data, showmeans=True)
        ax[i].set_title(title)
    for a in ax:
        a.set_xticks(x + 1)
        a.set_xticklabels(names, rotation=20)
    fig.suptitle(f"{len(col[names[0]]) if names else 0} rock walls per selector (mean: triangle)")
    fig.tight_layout()
    p1 = out / "selectors.png"
    fig.savefig(p1, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for i, key, title in ((0, "brlv_peak", "peak max|BRLV|"), (1, "brlv_mean", "mean max|BRLV|")):
        data = [[_num(r[key]) for r in col[n]] for n in names]
        data = [[v for v in d if math.isfinite(v)] or [math.nan] for d in data]
        ax[i].boxplot(data, showmeans=True)
        rng = np.random.default_rng(0)
        for j, d in enumerate(data):
            ax[i].plot(j + 1 + rng.uniform(-0.15, 0.15, len(d)), d, ".", alpha=0.4, ms=4)
        ax[i].axhline(1.0, color="tab:red", lw=0.8, ls="--")
        ax[i].set_xticks(np.arange(1, len(names) + 1))
        ax[i].set_xticklabels(names, rotation=20)
        ax[i].set_title(f"{title} over the committed states")
    fig.tight_layout()
    p2 = out / "brlv.png"
    fig.savefig(p2, dpi=110)
    plt.close(fig)
    return [p1, p2]


# -- main --
def main(argv=None) -> int:
    args = parse_args(argv)
    policy_meta = {}
    wants_policy = any(s.startswith("learned") for s in args.selectors)
    if wants_policy:
        from agents.policy_io import PolicyLoadError, load_policy

        try:
            policy_meta = load_policy(args.policy).metadata
        except PolicyLoadError as e:
            print(f"cannot use the learned selectors: {e}", file=sys.stderr)
            return 2
    env_id = args.env_id or policy_meta.get("env_id", "brlv_gym/RockWall-v0")
    env_kwargs = args.env_kwargs if args.env_kwargs is not None else policy_meta.get("env_kwargs")
    env_kwargs = dict(env_kwargs or {})
    if wants_policy and env_kwargs != policy_meta.get("env_kwargs", {}):
        print(f"note: the policy was trained with env kwargs {policy_meta.get('env_kwargs')}")
    try:  # a bad env id or kwargs: one line here, not a traceback from every worker
        from agents.envs import make_env

        make_env(env_id, env_kwargs).close()
    except (PlannerError, gym.error.Error, TypeError, ValueError) as e:
        print(f"evaluate.py: error: env {env_id} with kwargs {env_kwargs}: {e}", file=sys.stderr)
        return 2
    settings = {
        "env_id": env_id,
        "env_kwargs": env_kwargs,
        "policy": str(args.policy) if wants_policy else None,
        "selectors": args.selectors,
        "execute": args.execute,
        "seed": args.seed,
    }
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path, json_path = out / "episodes.csv", out / "results.json"
    rows: list[dict] = []
    if args.resume and json_path.is_file():
        old = json.loads(json_path.read_text())["settings"]
        same = {k: old.get(k) for k in ("env_id", "env_kwargs", "execute", "seed")}
        if same != {k: settings[k] for k in same}:
            print(f"--resume: {out} was run with other settings: {old}", file=sys.stderr)
            return 2
        rows = read_rows(csv_path)
    seeds = list(range(args.first_seed, args.first_seed + args.walls))
    done = {(r["selector"], r["seed"]) for r in rows}
    jobs = [(n, s) for s in seeds for n in args.selectors if (n, s) not in done]
    with csv_path.open("w", newline="") as f:  # rewrite the kept rows (drops a cut last line)
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows({c: r[c] for c in COLUMNS} for r in rows)
    print(
        f"{len(jobs)} episodes to run ({len(rows)} kept), walls {seeds[0]}-{seeds[-1]}, "
        f"{env_id} {json.dumps(env_kwargs)}, {args.workers} worker(s)"
    )
    t0 = time.perf_counter()
    n_new = 0

    def record(row):
        nonlocal n_new
        rows.append(row)
        n_new += 1
        with csv_path.open("a", newline="") as f:
            csv.DictWriter(f, fieldnames=COLUMNS).writerow(row)
            f.flush()
            os.fsync(f.fileno())
        summary = summarize(rows, args.selectors)
        _atomic_json(json_path, {"settings": settings, "summary": summary, "rows": rows})
        print(
            f"[{n_new}/{len(jobs)}] {row['selector']:>15} wall {row['seed']}: "
            f"success {row['success']} height {row['height']:.3f} m, "
            f"{row['transitions']} transitions, {row['backtracks']} backtracks, "
            f"{row['plan_time_s']:.1f} s",
            flush=True,
        )

    if jobs:
        if args.workers == 1:
            _init_worker(settings)
            for job in jobs:
                record(run_episode(job))
        else:
            ctx = multiprocessing.get_context("forkserver")
            with ctx.Pool(args.workers, initializer=_init_worker, initargs=(settings,)) as pool:
                for row in pool.imap_unordered(run_episode, jobs):
                    record(row)
    dt = time.perf_counter() - t0
    summary = summarize(rows, args.selectors)
    _atomic_json(json_path, {"settings": settings, "summary": summary, "rows": rows})
    if n_new:
        rate = 60 * n_new / dt
        print(
            f"{n_new} episodes in {dt:.0f} s: {rate:.1f} episodes/min, "
            f"{rate / len(args.selectors):.1f} walls/min (all selectors), {args.workers} worker(s)"
        )
    print_table(summary, f"{len(seeds)} walls from {seeds[0]}, {env_id} {json.dumps(env_kwargs)}")
    if not args.no_plots and rows:
        for p in plot(rows, args.selectors, out):
            print(f"wrote {p}")
    print(f"wrote {csv_path} and {json_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
