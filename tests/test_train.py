"""train.py end to end with a tiny budget: checkpoint, resume (step counter continues), YAML."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

from agents.policy_io import load_policy

ROOT = Path(__file__).resolve().parents[1]
#: Cheap episodes: 40 rocks, small search budgets, short IK (the machinery is what is tested).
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
TINY_YAML = f"""
env_kwargs: {json.dumps(TINY_ENV)}
n_envs: 2
n_steps: 32
batch_size: 32
n_epochs: 1
eval_freq: 64
eval_episodes: 1
checkpoint_freq: 64
total_timesteps: 64   # overridden on the command line
"""


def _train(*args, cwd):
    cmd = [sys.executable, str(ROOT / "train.py"), *args]
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def _load_train_module():
    spec = importlib.util.spec_from_file_location("train_script", ROOT / "train.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["train_script"] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


def test_settings_precedence_defaults_yaml_command_line(tmp_path):
    """YAML overrides the defaults and the command line overrides YAML; typos are errors."""
    train = _load_train_module()
    cfg = tmp_path / "c.yaml"
    cfg.write_text("algo: PPO\nn-steps: 16\nseed: 3\n")
    args = train.parse_args(["--config", str(cfg), "--seed", "5", "--env-kwargs", '{"a": 1}'])
    assert (args.algo, args.n_steps, args.seed, args.env_kwargs) == ("PPO", 16, 5, {"a": 1})
    assert args.batch_size == train.Args().batch_size
    cfg.write_text("n_stesp: 16\n")
    with pytest.raises(SystemExit):
        train.parse_args(["--config", str(cfg)])


@pytest.mark.parametrize(
    ("yaml_text", "argv", "words"),
    [
        ("", ["--learning-rate", "nan"], ("--learning-rate", "finite")),
        ("", ["--gamma", "1.5"], ("--gamma", "[0, 1]")),
        ("", ["--n-steps", "0"], ("--n-steps", "> 0")),
        ("", ["--net-arch", "64", "0"], ("--net-arch",)),
        ("", ["--env-kwargs", "[1]"], ("--env-kwargs", "JSON object")),
        ("", ["--seed", "-1"], ("--seed", "[0, 2**31)")),
        ("learning_rate: fast\n", [], ("--learning-rate", "'fast'")),
        ("- a list\n", [], ("mapping",)),
        (None, [], ("No such file",)),
    ],
)
def test_bad_settings_are_named(tmp_path, capsys, yaml_text, argv, words):
    """A bad setting (NaN, out of range, wrong type, a missing or malformed --config file)
    exits 2 with one line naming it."""
    train = _load_train_module()
    cfg = tmp_path / "c.yaml"
    if yaml_text is not None:
        cfg.write_text(yaml_text)
    with pytest.raises(SystemExit) as info:
        train.parse_args(["--config", str(cfg), *argv])
    assert info.value.code == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err


def test_yaml_exponent_without_dot_is_a_float(tmp_path):
    """YAML 1.1 reads ``3e-4`` as a string; a float setting takes it as the number."""
    train = _load_train_module()
    cfg = tmp_path / "c.yaml"
    cfg.write_text("learning_rate: 3e-4\n")
    assert train.parse_args(["--config", str(cfg)]).learning_rate == 3e-4


def test_bad_env_kwargs_leave_no_run_folder(tmp_path):
    """An unknown scene parameter is named (exit 2) before the run folder is created."""
    cmd = [sys.executable, str(ROOT / "train.py"), "--runs-dir", str(tmp_path / "runs")]
    kwargs = json.dumps({"scene_params": {"bogus": 1}})
    out = subprocess.run(
        [*cmd, "--env-kwargs", kwargs], capture_output=True, text=True, timeout=300
    )
    assert out.returncode == 2, out.stderr
    assert "unknown parameter 'bogus'" in out.stderr and "Traceback" not in out.stderr
    assert not (tmp_path / "runs").exists()


def test_train_tiny_run_checkpoints_and_resumes(tmp_path):
    """256 steps write a checkpoint and policies; --resume continues the step counter."""
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_YAML)
    runs = tmp_path / "runs"
    _train("--config", str(cfg), "--total-timesteps", "256", "--runs-dir", str(runs), cwd=tmp_path)
    (run,) = runs.iterdir()
    assert run.name.startswith("brlv_gym-RockWall-v0__MaskablePPO__0__")
    last = json.loads((run / "checkpoints" / "last.json").read_text())
    assert last["num_timesteps"] >= 256 and last["resumes"] == 0
    assert (run / "checkpoints" / last["checkpoint"]).is_file()
    assert not list((run / "checkpoints").glob(".tmp_*"))  # temp files renamed away
    assert (run / "progress.csv").is_file() and list((run / "tb").iterdir())
    best = load_policy(run / "best")  # evaluations ran and exported a weights-only policy
    assert best.metadata["env_kwargs"] == TINY_ENV
    config = json.loads((run / "config.json").read_text())
    assert config["args"]["n_steps"] == 32

    out = _train("--resume", str(run), "--total-timesteps", "320", cwd=tmp_path)
    assert "steps 256 -> 320" in out or f"steps {last['num_timesteps']} -> 320" in out
    last2 = json.loads((run / "checkpoints" / "last.json").read_text())
    assert last2["num_timesteps"] >= 320 and last2["resumes"] == 1
    assert last2["num_timesteps"] - last["num_timesteps"] < 256  # continued, not restarted
    assert last2["wall_time_s"] > last["wall_time_s"]
    assert len(list((run / "checkpoints").glob("ckpt_*.zip"))) == 1
    assert (run / "progress.csv").is_file() and (run / "progress-resume1.csv").is_file()
    final = load_policy(run / "final")
    assert final.metadata["training"]["num_timesteps"] == last2["num_timesteps"]
    import numpy as np

    with np.load(run / "eval" / "evaluations.npz") as ev:  # history kept across the resume
        steps = list(ev["timesteps"])
    assert steps == sorted(steps) and steps[-1] > last["num_timesteps"] and len(steps) >= 3
