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
    assert {c.label for c in s.contacts} == {"step1/right", "rail_right/8", "rail_left/8"}
