"""The brlv-balance command, end to end."""

import json
import subprocess
import sys

import imageio.v3 as iio
import numpy as np

from planner.cli import balance_main
from planner.plan_io import load_plan
from planner.verify import check_state


def test_balance_command_writes_a_checkable_plan_and_pictures(tmp_path, capsys):
    """brlv-balance exits 0, prints the table, writes a verifiable plan, the plot and poses."""
    assert balance_main(["--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "robot-state optimizer" in out and "feasible: True" in out
    plan = load_plan(tmp_path / "plan.json")
    s = plan.states[0]
    assert s.feasible and check_state(plan.robot, s.q, s.contacts, s.wrenches, s.tau).ok()
    hist = json.loads((tmp_path / "history.json").read_text())
    assert not hist["iterations"][0]["feasible"] and hist["feasible"]
    for name in ("brlv_history.png", "initial_pose.png", "final_pose.png"):
        img = iio.imread(tmp_path / name)
        assert img.ndim == 3 and img.std() > 5  # a real picture, not a blank frame
    a = iio.imread(tmp_path / "initial_pose.png").astype(float)
    b = iio.imread(tmp_path / "final_pose.png").astype(float)
    assert np.abs(a - b).mean() > 0.5  # the pose changed


def test_bad_arguments_fail_cleanly(tmp_path):
    """An unknown robot or solver exits non-zero with a message, no traceback."""
    r = subprocess.run(
        [sys.executable, "-m", "planner.cli", "--robot", "hrp2", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and "invalid choice" in r.stderr
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "planner.cli",
            "--solver",
            "nope",
            "--out",
            str(tmp_path),
            "--no-pictures",
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and "nope" in r.stderr and "Traceback" not in r.stderr


def test_balance_with_g1(tmp_path):
    """G1 (33 kg) holds the same ladder with rails chosen for its size, verifiably."""
    assert balance_main(["--robot", "g1", "--out", str(tmp_path), "--no-pictures"]) == 0
    plan = load_plan(tmp_path / "plan.json")
    s = plan.states[0]
    assert plan.robot.name == "g1"
    assert check_state(plan.robot, s.q, s.contacts, s.wrenches, s.tau).ok()
    # grasps at 0.35 + 0.1 k m: rail_*/7 (1.05 m) is nearest 85% of G1's shoulder height
    assert {c.label for c in s.contacts} == {"step1/right", "rail_right/7", "rail_left/7"}


def test_plan_command_writes_a_verifiable_plan(tmp_path, capsys):
    """brlv-plan writes a (partial) plan whose every state passes the RNEA checks, the
    Fig. 6 plot and the key-pose strip; its exit status says whether the goal was reached."""
    from planner.cli import plan_main

    code = plan_main(
        [
            "--scene",
            "step_ladder",
            "--torque-scale",
            "1.0",
            "--max-time",
            "40",
            "--out",
            str(tmp_path),
        ]
    )
    out = capsys.readouterr().out
    assert code in (0, 1)
    assert ("goal reached" in out) and (("yes" in out) == (code == 0))
    plan = load_plan(tmp_path / "plan.json")
    assert plan.states[0].phase == "initial" and len(plan.states) >= 1
    for s in plan.states:
        assert check_state(plan.robot, s.q, s.contacts, s.wrenches, s.tau).ok(), s
    for name in ("brlv_per_limb.png", "key_poses.png"):
        assert iio.imread(tmp_path / name).std() > 5


def test_plan_command_bad_input(tmp_path):
    """An unknown scene exits 2 with a message naming the valid ones, no traceback."""
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "from planner.cli import plan_main; raise SystemExit(plan_main(['--scene', 'moon']))",
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and "step_ladder" in r.stderr and "Traceback" not in r.stderr


def test_plan_command_budgets_and_lift_off_check(tmp_path, capsys, monkeypatch):
    """--max-states bounds the search (the budget is named in the summary); a budget below 1
    exits 2 naming the flag; --lift-off-check, --skip-failed-removes, --ik-stall and
    --connect-check reach the sequencer's config."""
    import planner.sequencer
    from planner.cli import plan_main
    from planner.exceptions import PlannerError

    base = ["--scene", "step_ladder", "--torque-scale", "1.0", "--no-pictures"]
    code = plan_main([*base, "--max-states", "4", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 1 and "state budget of 4" in out
    assert plan_main([*base, "--max-states", "0", "--out", str(tmp_path)]) == 2
    assert "--max-states" in capsys.readouterr().err
    assert plan_main([*base, "--max-backtracks", "0", "--out", str(tmp_path)]) == 2
    assert "--max-backtracks" in capsys.readouterr().err
    for bad in ("-5", "0", "nan"):  # a time budget that cannot be met was accepted
        assert plan_main([*base, "--max-time", bad, "--out", str(tmp_path / "t")]) == 2
        assert "--max-time" in capsys.readouterr().err
    rock = ["--scene", "rock_wall", "--seed", "-3", "--no-pictures", "--out", str(tmp_path / "r")]
    assert plan_main(rock) == 2  # it was numpy's traceback
    assert "invalid seed: must be a non-negative integer" in capsys.readouterr().err
    assert not (tmp_path / "t").exists() and not (tmp_path / "r").exists()
    seen = []

    def fake_plan(scene, robot, config):
        seen.append(config)
        raise PlannerError("stop here")

    monkeypatch.setattr(planner.sequencer, "plan", fake_plan)
    assert plan_main([*base, "--out", str(tmp_path)]) == 2
    assert plan_main([*base, "--lift-off-check", "--out", str(tmp_path)]) == 2
    assert plan_main([*base, "--skip-failed-removes", "--out", str(tmp_path)]) == 2
    assert plan_main([*base, "--ik-stall", "20", "--out", str(tmp_path)]) == 2
    assert plan_main([*base, "--connect-check", "--out", str(tmp_path)]) == 2
    assert [c.lift_off_check for c in seen] == [False, True, False, False, False]
    assert [c.skip_failed_removes for c in seen] == [False, False, True, False, False]
    assert [c.ik_stall_iterations for c in seen] == [10, 10, 10, 20, 10]
    assert [c.connect_check for c in seen] == [False] * 4 + [True]
    assert plan_main([*base, "--ik-stall", "0", "--out", str(tmp_path)]) == 2
    assert "--ik-stall" in capsys.readouterr().err


def test_plan_command_executes_the_plan_in_pybullet(tmp_path, capsys):
    """``--execute`` connects, times and executes the (partial) plan: the table, the GIF, the
    JSON report (one entry per segment, each within the motors' instantaneous and 3 s average
    limits, its spline within a few mm of the bodies between IK samples) and the planned-vs-measured
    plot; the exit status counts the execution."""
    from planner.cli import plan_main

    base = ["--scene", "step_ladder", "--torque-scale", "1.0", "--no-pictures"]
    code = plan_main([*base, "--max-states", "4", "--execute", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 1  # the 4-state budget ends the plan before the goal
    plan = load_plan(tmp_path / "plan.json")
    segs = json.loads((tmp_path / "execution.json").read_text())
    assert len(segs) == len(plan.states) - 1 >= 1
    n_ok = sum(s["success"] for s in segs)
    assert f"executed {n_ok}/{len(segs)} segments" in out and "avg 3 s/max" in out
    for s in segs:
        # the executed paths' splines stay within a few mm of the bodies between the IK
        # samples (measured: 1.5 mm into one at worst; null: nothing within 5 cm)
        assert s["spline_clearance"] is None or s["spline_clearance"] > -5e-3
        ex = s["execution"]
        assert ex["peak_tau_ratio"] <= 1.0 + 1e-9 and ex["peak_average_ratio"] <= 1.0 + 1e-9
        assert s["success"] == (s["window"] is not None and ex["success"])
    frames = iio.imread(tmp_path / "execution.gif", index=None)
    assert frames.shape[0] > 2 and frames.std() > 5
    assert iio.imread(tmp_path / "execution.png").std() > 5
