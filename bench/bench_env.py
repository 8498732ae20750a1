"""Benchmark of the brlv_gym environment: env steps per second and where the time goes.

Runs episodes of ``--env-id`` (default ``brlv_gym/RockWall-v0``, ``execute="none"``) with
uniformly random valid actions on one core and prints: steps, steps/s (median over
episodes and overall), reset cost, and the time split of the steps measured with
``cProfile`` in the same run (IK: :func:`planner.ik.solve_ik`; QP:
:func:`planner.statics.optimize_brlv`, i.e. build, solve, check; selector:
``GreedySelector.rank``; observation encoding: ``ObservationEncoder.encode``; the rest:
Algorithm 1's own bookkeeping, the collision model, Python). The issue's goal is >= 20 steps/s.

Run: ``.venv/bin/python bench/bench_env.py [--episodes 6] [--env-id ID]
[--env-kwargs '{"torque_scale": 1.0}']``.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import pstats
import statistics
import time

import gymnasium as gym
import numpy as np

import brlv_gym  # noqa: F401  (registers the ids)

#: (label, file suffix, function name) of the split
SPLIT = (
    ("IK (solve_ik)", "planner/ik.py", "solve_ik"),
    ("wrench QP (optimize_brlv)", "planner/statics.py", "optimize_brlv"),
    ("selector (GreedySelector.rank)", "planner/selector.py", "rank"),
    ("observation (encode)", "brlv_gym/observation.py", "encode"),
)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env-id", default="brlv_gym/RockWall-v0")
    ap.add_argument("--env-kwargs", default="{}", help="JSON keyword arguments of the env")
    ap.add_argument("--episodes", type=int, default=6)
    ap.add_argument("--max-steps", type=int, default=60, help="steps per episode at most")
    args = ap.parse_args(argv)
    env = gym.make(args.env_id, **json.loads(args.env_kwargs))
    rng = np.random.default_rng(0)
    prof = cProfile.Profile()
    rates, resets, steps_total, t_steps = [], [], 0, 0.0
    for ep in range(args.episodes):
        t = time.perf_counter()
        env.reset(seed=ep)
        resets.append(time.perf_counter() - t)
        n, t0 = 0, time.perf_counter()
        prof.enable()
        for _ in range(args.max_steps):
            valid = np.flatnonzero(env.unwrapped.action_masks())
            _, _, term, trunc, _ = env.step(int(rng.choice(valid)))
            n += 1
            if term or trunc:
                break
        prof.disable()
        dt = time.perf_counter() - t0
        rates.append(n / dt)
        steps_total += n
        t_steps += dt
    env.close()
    st = pstats.Stats(prof)
    cum = {}
    for (file, _, func), (_, _, _, ct, _) in st.stats.items():
        for label, suffix, name in SPLIT:
            if file.endswith(suffix) and func == name:
                cum[label] = cum.get(label, 0.0) + ct
    print(f"{args.env_id} {args.env_kwargs}: {args.episodes} episodes, {steps_total} steps")
    print(f"  steps/s: median over episodes {statistics.median(rates):.1f}, "
          f"overall {steps_total / t_steps:.1f} (goal >= 20)")  # fmt: skip
    print(f"  reset: median {statistics.median(resets) * 1e3:.0f} ms")
    print(f"  {'part':<34} {'s':>8} {'share':>7}")
    for label, _, _ in SPLIT:
        v = cum.get(label, 0.0)
        print(f"  {label:<34} {v:8.2f} {v / t_steps:7.1%}")
    print(f"  {'(all steps, profiled)':<34} {t_steps:8.2f} {1:7.1%}")
    print("  IK, QP and selector overlap (the IK runs inside Algorithm 1 and the reach loop).")


if __name__ == "__main__":
    main()
