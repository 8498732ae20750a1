"""evaluate.py on 3 walls: a CSV row per episode and selector; a killed run resumes cleanly."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from agents.envs import make_env
from agents.policy_io import save_policy

ROOT = Path(__file__).resolve().parents[1]
TINY_ENV = {
    "torque_scale": 1.0,
    "scene_params": {"n_rocks": 40},
    "sequencer": {
        "max_backtracks": 3,
        "max_states": 30,
        "ik_max_iterations": 10,
        "optimizer": {"max_iterations": 3, "ik_max_iterations": 20},
    },
}
SELECTORS = ("greedy", "random", "learned-replace", "learned-seed")
SEEDS = (10000, 10001, 10002)


@pytest.fixture(scope="module")
def policy(tmp_path_factory):
    """An untrained MaskablePPO policy saved with the env it belongs to."""
    from sb3_contrib import MaskablePPO

    env = make_env("brlv_gym/RockWall-v0", TINY_ENV)
    model = MaskablePPO("MultiInputPolicy", env, n_steps=16, batch_size=16, seed=0)
    meta = {"env_id": "brlv_gym/RockWall-v0", "env_kwargs": TINY_ENV}
    path = save_policy(model, tmp_path_factory.mktemp("pol") / "p", meta)
    env.close()
    return path


def _cmd(policy, out, *extra):
    return [
        sys.executable,
        str(ROOT / "evaluate.py"),
        "--policy",
        str(policy),
        "--walls",
        str(len(SEEDS)),
        "--first-seed",
        str(SEEDS[0]),
        "--out",
        str(out),
        *extra,
    ]


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_evaluate_killed_run_resumes_without_duplicates(policy, tmp_path):
    """Kill a run after two episodes; --resume keeps them and completes every pair once."""
    out = tmp_path / "ev"
    proc = subprocess.Popen(
        _cmd(policy, out, "--no-plots"), stdout=subprocess.PIPE, stderr=subprocess.STDOUT
    )
    t0 = time.time()
    try:
        while time.time() - t0 < 180:
            if (out / "episodes.csv").is_file() and len(_rows(out / "episodes.csv")) >= 2:
                break
            if proc.poll() is not None:
                break
            time.sleep(0.2)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    kept = _rows(out / "episodes.csv")
    assert 2 <= len(kept) < len(SEEDS) * len(SELECTORS)

    res = subprocess.run(
        _cmd(policy, out, "--resume", "--workers", "2"),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stdout + res.stderr
    assert f"({len(kept)} kept)" in res.stdout
    rows = _rows(out / "episodes.csv")
    pairs = [(r["selector"], int(r["seed"])) for r in rows]
    assert len(pairs) == len(set(pairs)) == len(SEEDS) * len(SELECTORS)
    assert set(pairs) == {(s, k) for s in SELECTORS for k in SEEDS}
    for r in rows:
        assert r["env_id"] == "brlv_gym/RockWall-v0" and "brlv_gym 0.1" in r["env_version"]
        assert r["success"] in ("0", "1") and float(r["plan_time_s"]) > 0
        assert int(r["optimizer_calls"]) >= 1 and float(r["brlv_peak"]) > 0
    for kept_row in kept:  # finished rows are kept as they were
        assert kept_row in rows
    data = json.loads((out / "results.json").read_text())
    assert set(data["summary"]) == set(SELECTORS)
    assert all(s["episodes"] == len(SEEDS) for s in data["summary"].values())
    assert data["settings"]["env_kwargs"] == TINY_ENV  # taken from the policy's metadata
    assert (out / "selectors.png").stat().st_size > 0 and (out / "brlv.png").stat().st_size > 0
    assert "learned-seed" in res.stdout and "success" in res.stdout  # the table


def test_evaluate_refuses_to_resume_with_other_settings(policy, tmp_path):
    """A resumed run must use the settings its rows were measured with."""
    out = tmp_path / "ev"
    out.mkdir()
    settings = {"env_id": "brlv_gym/RockWall-v0", "env_kwargs": {"torque_scale": 0.4}}
    (out / "results.json").write_text(json.dumps({"settings": settings}))
    res = subprocess.run(
        _cmd(policy, out, "--resume", "--selectors", "greedy"),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 2 and "other settings" in res.stderr


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"scene_params": {"bogus": 1}}, ("unknown parameter 'bogus'", "n_rocks")),
        ({"torque_scale": "x"}, ("torque_scale", "must be a number")),
    ],
)
def test_evaluate_names_bad_env_kwargs_before_any_run(tmp_path, kwargs, words):
    """Bad env kwargs end evaluate.py with exit 2 and one line naming the value, before any
    worker starts or any file is written (it was a traceback from each worker)."""
    out = tmp_path / "out"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "--selectors", "greedy", "--walls", "1"]
    r = subprocess.run(
        [*cmd, "--env-kwargs", json.dumps(kwargs), "--out", str(out), "--no-plots"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr
    assert not out.exists()


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--first-seed", "-1"], ("--first-seed", "non-negative")),
        (["--seed", "-2"], ("--seed", "non-negative")),
        (["--env-kwargs", "[1]"], ("--env-kwargs", "JSON object")),
    ],
)
def test_evaluate_names_bad_arguments(capsys, argv, words):
    """A negative wall seed and env kwargs that are not a JSON object exit 2 with one line
    naming the flag (they were tracebacks from numpy and from ``dict()``)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("evaluate_cli", ROOT / "evaluate.py")
    evaluate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(evaluate)
    with pytest.raises(SystemExit) as info:
        evaluate.parse_args(argv)
    assert info.value.code == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err
