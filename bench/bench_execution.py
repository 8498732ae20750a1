"""Timing of key pose connection and PyBullet execution for Talos on the step ladder.

Builds Talos's first climbing step (floor -> right foot on step 1, hands on the rails: initial,
remove, reach, suspend; the same hand-built sequence as ``tests/test_connector.py``) and prints

* per transition: :func:`planner.connector.connect` wall time (IK along the path), one
  :func:`~planner.connector.time_trajectory` (61 samples, dynamic wrench QP per sample), the
  :func:`~planner.connector.timing_window` search and the window found;
* PyBullet: real-time factor while executing each transition (1 kHz, torque control) at a
  feasible duration, with the executor's defaults and without its feet holds and the hand
  servo's integral action (``RTF off``, same run), and the cost of one 320 x 240
  TinyRenderer frame;
* the step ladder's planned start state (0.15 m base distance, torque scale 1.0: both feet,
  hands free) held for 3 s, with the executor's CoM impedance and without it (joint PD
  only: the robot tips, see :mod:`planner.executor`).

Run: ``.venv/bin/python bench/bench_execution.py``.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import itertools

from test_connector import climb_step_key_poses

from planner.connector import connect, hold_trajectory, time_trajectory, timing_window
from planner.executor import Executor, ExecutorConfig
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig
from scenes.generators import make_scene

HOLDS_OFF = ExecutorConfig(foot_hold=0.0, release_hold=0.0, hand_servo_integral_time=0.0)
"""The executor without :class:`~planner.executor.FootHold`, :class:`~planner.executor.
ReleaseHold` and the hand servo's integral action (the tenth session's defaults)."""


def bench_stand() -> None:
    """The step ladder's start state (feet only) held 3 s, with and without the balance."""
    scene = make_scene("step_ladder", base_distance=0.15)
    robot = load_robot("talos", 1.0)
    session = PlannerSession(scene, robot, config=SequencerConfig(max_backtracks=6))
    session.start()
    traj = hold_trajectory(robot, session.initial, 3.0)
    print(f"{'stand 3 s, feet only':<28}{'RTF':>6}{'tilt [rad]':>12}{'slip [mm]':>11}  result")
    for name, omega in (("CoM impedance", ExecutorConfig.balance_omega), ("joint PD only", 0.0)):
        with Executor(robot, scene.bodies, ExecutorConfig(balance_omega=omega)) as ex:
            rep = ex.execute(traj)
        slip = max(rep.max_slip.values()) * 1e3
        print(
            f"{name:<28}{rep.real_time_factor:>6.2f}{rep.base_tilt.max():>12.3f}{slip:>11.1f}"
            f"  {rep.reason}"
        )


def main() -> None:
    t0 = time.perf_counter()
    scene, robot, states = climb_step_key_poses()
    print(f"key poses (4 optimizer / IK calls): {time.perf_counter() - t0:.2f} s")
    header = (
        f"{'transition':<18}{'connect [s]':>12}{'time_traj [ms]':>15}{'timing [s]':>11}"
        f"{'window [s]':>16}{'binds below/above':>24}{'T exec [s]':>11}{'RTF':>6}{'ok':>4}"
        f"{'RTF off':>9}"
    )
    print(header)
    print("-" * len(header))
    # the same executions without the executor's feet holds and the hand servo's integral
    # (their per-step kinematics), in the same run: the cost of those defaults
    off = Executor(robot, scene.bodies, HOLDS_OFF)
    with Executor(robot, scene.bodies, ExecutorConfig()) as ex, off:
        for a, b in itertools.pairwise(states):
            t = time.perf_counter()
            path = connect(robot, a, b, scene.bodies)
            t_connect = time.perf_counter() - t
            t = time.perf_counter()
            time_trajectory(robot, path, 2.0, samples=61)
            t_traj = time.perf_counter() - t
            timing = timing_window(robot, path)
            if timing.feasible:
                T = 0.5 * (timing.t_min + timing.t_max)
                window = f"[{timing.t_min:.2f}, {timing.t_max:.2f}]"
            else:  # no window: the slowest duration meeting the instantaneous limit
                ok = [p.duration for p in timing.peaks if p.contact_ok and p.instantaneous <= 1]
                T = min(ok) if ok else 2.0
                window = "none"
            tr = time_trajectory(robot, path, T, dt=0.01)
            rep = ex.execute(tr)
            rep_off = off.execute(tr)
            print(
                f"{a.phase + '->' + b.phase:<18}{t_connect:>12.3f}{t_traj * 1e3:>15.1f}"
                f"{timing.time:>11.2f}{window:>16}"
                f"{timing.limit_below + '/' + timing.limit_above:>24}{T:>11.2f}"
                f"{rep.real_time_factor:>6.2f}{'yes' if rep.success else 'no':>4}"
                f"{rep_off.real_time_factor:>9.2f}"
            )
        frames = []
        for _ in range(10):
            t = time.perf_counter()
            ex.render(320, 240)
            frames.append(time.perf_counter() - t)
    print(f"render 320x240 TinyRenderer: median {statistics.median(frames) * 1e3:.1f} ms/frame")
    print()
    bench_stand()


if __name__ == "__main__":
    main()
