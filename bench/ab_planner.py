"""Alternated A/B timing of ``bench/bench_planner.py`` between two source trees.

Runs the planner benchmark with the same arguments from tree A and tree B in turn (A, B, A,
B, ...; each run its own process with ``PYTHONPATH`` at its tree), so both see the same load
on a shared machine, and prints every run's plan time [s] (wall), the process's CPU time [s]
(user + system, imports included: less sensitive than the wall time to other jobs on the
cores) and plan digest, then the medians of each arm and the ratios B / A. Extra arguments
for arm B only (e.g. an option under test) go after ``--b-args``.

Run: ``.venv/bin/python bench/ab_planner.py --a /tmp/pl_base --b . --runs 5 -- --scenes
step_ladder --torque-scale 0.6 [--b-args --ik-stall 10]``
(make tree A with ``git archive <commit> | tar -x -C /tmp/pl_base``; its
``bench/bench_planner.py`` must print ``plan digest``).
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
from pathlib import Path

_TIME = re.compile(r"time=\s*([0-9.]+)s")
_DIGEST = re.compile(r"plan digest: ([0-9a-f]+)")


def _children_cpu() -> float:
    """CPU time [s] (user + system) of the finished child processes so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_once(tree: Path, args: list[str]) -> tuple[float, float, str]:
    """One planner benchmark run from ``tree``: (plan wall time [s], process CPU time [s],
    plan digest)."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    cpu0 = _children_cpu()
    out = subprocess.run(
        [sys.executable, str(tree / "bench" / "bench_planner.py"), *args],
        cwd=tree,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    cpu = _children_cpu() - cpu0
    t, d = _TIME.search(out), _DIGEST.search(out)
    if t is None:
        raise RuntimeError(f"no time in the output of {tree}:\n{out}")
    return float(t.group(1)), cpu, d.group(1) if d else "-"


def main(argv=None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    b_extra: list[str] = []
    if "--b-args" in argv:
        k = argv.index("--b-args")
        argv, b_extra = argv[:k], argv[k + 1 :]
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--a", type=Path, required=True, help="baseline source tree")
    ap.add_argument("--b", type=Path, required=True, help="tree under test")
    ap.add_argument("--runs", type=int, default=5, help="runs per arm")
    ap.add_argument("bench_args", nargs=argparse.REMAINDER, help="-- bench_planner arguments")
    args = ap.parse_args(argv)
    bench = [a for a in args.bench_args if a != "--"]
    wall: dict[str, list[float]] = {"A": [], "B": []}
    cpu: dict[str, list[float]] = {"A": [], "B": []}
    for k in range(args.runs):
        for arm, tree, extra in (("A", args.a, []), ("B", args.b, b_extra)):
            t, c, digest = run_once(tree.resolve(), bench + extra)
            wall[arm].append(t)
            cpu[arm].append(c)
            print(f"run {k} {arm}: plan {t:6.2f} s, CPU {c:6.2f} s, digest {digest}", flush=True)
    for name, v in (("plan wall time", wall), ("process CPU time", cpu)):
        a, b = statistics.median(v["A"]), statistics.median(v["B"])
        print(
            f"{name}: median A {a:.2f} s, B {b:.2f} s, B/A {b / a:.3f} "
            f"({args.runs} alternated runs each)",
            flush=True,
        )


if __name__ == "__main__":
    main()
