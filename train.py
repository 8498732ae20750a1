"""Train a contact-selection policy on a brlv_gym env with stable-baselines3 (one file).

    python train.py                                   # MaskablePPO on RockWall-v0, 2 workers
    python train.py --env-kwargs '{"torque_scale": 1.0}' --total-timesteps 3000
    python train.py --config configs/rockwall_maskableppo.yaml
    python train.py --resume runs/brlv_gym-RockWall-v0__MaskablePPO__0__20261213-130501

Algorithms: ``MaskablePPO`` (sb3-contrib, default: it reads ``env.action_masks()``), ``PPO``
and ``DQN`` (they ignore the mask; a masked slot is a penalised no-op in the env). Settings
come from the defaults of :class:`Args`, then the ``--config`` YAML file, then the command
line (highest). Walls: training resets draw rock walls 0-9999, the periodic evaluation
(model selection) uses walls 20000, 20001, ..., and the benchmark (``evaluate.py``) walls
10000 and up, so none of them overlap (:mod:`agents.envs`).

A run folder ``runs/<env>__<algo>__<seed>__<time>/`` holds:

====================  ==========================================================================
``config.json``       the resolved settings (what ``--resume`` rebuilds the run from)
``checkpoints/``      ``ckpt_<steps>.zip`` (SB3 format, written to a temp file and renamed) and
                      ``last.json`` (its step counter, best evaluation, wall time), written
                      after the zip the same way: a crash leaves the previous pair intact
``best/``             the best evaluated policy as a weights-only policy directory
                      (``policy.json`` + ``policy.pth``, :mod:`agents.policy_io`)
``final/``            the policy at the end of the run (same format)
``progress*.csv``     SB3's training log (``progress.csv``; ``progress-resume<k>.csv`` after
                      the k-th resume), ``eval/evaluations.npz`` the evaluations
``tb/``               TensorBoard event files (``tensorboard --logdir runs``)
====================  ==========================================================================

``--resume RUN_DIR`` rebuilds the model from ``config.json`` and loads the last checkpoint's
weights and optimizer state with ``set_parameters`` (tensors only: no file is unpickled),
then continues the step counter to ``--total-timesteps`` (which a resume may raise). The best
evaluation so far and the evaluation history are restored, so a worse policy never replaces
``best/``. The PPO rollout in progress and DQN's replay buffer are not saved (a resumed DQN
starts with an empty buffer). Ctrl-C writes a checkpoint and exits with status 130.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import multiprocessing
import os
import re
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml

from planner.atomic import atomic_write_text
from planner.exceptions import PlannerError

ALGOS = ("MaskablePPO", "PPO", "DQN")


@dataclass
class Args:
    env_id: str = "brlv_gym/RockWall-v0"
    """Gymnasium id of the env (``brlv_gym/...``)."""
    env_kwargs: dict = field(default_factory=dict)
    """Env keyword arguments (JSON object; ``sequencer`` may be a dict of SequencerConfig)."""
    algo: str = "MaskablePPO"
    """MaskablePPO, PPO or DQN."""
    total_timesteps: int = 2048
    """Env steps to train for, counted over all workers and resumes."""
    seed: int = 0
    """Seed of the model, the workers and the training walls."""
    n_envs: int = 2
    """Parallel envs (SubprocVecEnv; DummyVecEnv when 1)."""
    learning_rate: float = 3e-4
    """Adam step size."""
    n_steps: int = 64
    """PPO: env steps per worker per rollout."""
    batch_size: int = 64
    """Minibatch size (PPO and DQN)."""
    n_epochs: int = 4
    """PPO: passes over each rollout."""
    gamma: float = 0.99
    """Discount."""
    gae_lambda: float = 0.95
    """PPO: GAE lambda."""
    ent_coef: float = 0.01
    """PPO: entropy bonus."""
    clip_range: float = 0.2
    """PPO: clipping."""
    buffer_size: int = 20_000
    """DQN: replay buffer size."""
    learning_starts: int = 256
    """DQN: env steps before learning starts."""
    train_freq: int = 4
    """DQN: env steps between updates."""
    target_update_interval: int = 500
    """DQN: env steps between target-network updates."""
    exploration_fraction: float = 0.3
    """DQN: fraction of the run over which epsilon decays."""
    exploration_final_eps: float = 0.05
    """DQN: final epsilon."""
    net_arch: list = field(default_factory=lambda: [64, 64])
    """Hidden layers of the policy (and value) networks."""
    activation: str = "tanh"
    """Hidden activation: tanh, relu or elu."""
    eval_freq: int = 512
    """Env steps between evaluations on the validation walls (0: never)."""
    eval_episodes: int = 4
    """Validation walls per evaluation (the same walls every time)."""
    checkpoint_freq: int = 512
    """Env steps between checkpoints (one is also written at the end and on Ctrl-C)."""
    runs_dir: str = "runs"
    """Parent folder of the run folders."""
    run_name: str = ""
    """Run folder name (default ``<env>__<algo>__<seed>__<time>``)."""
    export: str = ""
    """Also copy the final policy directory here (e.g. agents/policies/...)."""
    progress_bar: bool = True
    """Show a progress bar (rich)."""
    verbose: int = 0
    """SB3 verbosity (1 prints the training table)."""
    config: str = ""
    """YAML file of settings (keys as above, with underscores or dashes)."""
    resume: str = ""
    """Run folder to continue from its last checkpoint."""


# -- settings --
def parse_args(argv=None) -> Args:
    """Defaults < ``--config`` YAML < command line; ``--resume`` < its own config.json."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for f in dataclasses.fields(Args):
        flag = "--" + f.name.replace("_", "-")
        help_text = _FIELD_DOCS.get(f.name, "")
        if f.type in ("bool", bool):
            p.add_argument(
                flag, action=argparse.BooleanOptionalAction, default=None, help=help_text
            )
        elif f.name in ("env_kwargs",):
            p.add_argument(flag, type=json.loads, default=None, help=help_text + " (JSON)")
        elif f.name == "net_arch":
            p.add_argument(flag, type=int, nargs="+", default=None, help=help_text)
        else:
            typ = {"int": int, "float": float, "str": str}[str(f.type)]
            p.add_argument(flag, type=typ, default=None, help=help_text)
    ns = {k: v for k, v in vars(p.parse_args(argv)).items() if v is not None}
    values: dict = {}
    if ns.get("resume"):
        cfg = Path(ns["resume"]) / "config.json"
        if not cfg.is_file():
            p.error(f"--resume {ns['resume']}: no config.json (not a run folder)")
        values.update(json.loads(cfg.read_text())["args"])
        values["resume"] = ns["resume"]
        changed = set(ns) - {"resume", "total_timesteps", "progress_bar", "verbose", "export"}
        if changed:
            p.error(
                f"--resume takes its settings from the run; only --total-timesteps, "
                f"--export, --progress-bar, --verbose may change (got {sorted(changed)})"
            )
    elif ns.get("config"):
        try:
            data = yaml.safe_load(Path(ns["config"]).read_text()) or {}
        except (OSError, yaml.YAMLError) as e:
            p.error(f"--config {ns['config']}: {e}")
        if not isinstance(data, dict):
            p.error(f"--config {ns['config']}: must be a mapping of settings, got {data!r}")
        values.update({str(k).replace("-", "_"): v for k, v in data.items()})
    values.update(ns)
    names = {f.name for f in dataclasses.fields(Args)}
    unknown = set(values) - names
    if unknown:
        p.error(f"unknown settings {sorted(unknown)}")
    for f in dataclasses.fields(Args):  # YAML 1.1 reads 3e-4 (no dot) as a string
        if f.type == "float" and isinstance(values.get(f.name), str):
            try:
                values[f.name] = float(values[f.name])
            except ValueError:
                pass  # reported below, naming the flag
    args = Args(**values)
    for problem in _range_problems(args):
        p.error(problem)
    if args.algo not in ALGOS:
        p.error(f"--algo must be one of {ALGOS}, got {args.algo!r}")
    if not 1 <= args.n_envs <= os.cpu_count() * 4:
        p.error(f"--n-envs must be >= 1, got {args.n_envs}")
    if not 0 <= args.seed < 2**31:  # SB3 seeds numpy, torch and the envs from it
        p.error(f"--seed must be an integer in [0, 2**31), got {args.seed}")
    return args


#: Settings that must be > 0 (positive) or >= 0, and those within [0, 1].
_POSITIVE = (
    "total_timesteps",
    "learning_rate",
    "n_steps",
    "batch_size",
    "n_epochs",
    "clip_range",
    "buffer_size",
    "train_freq",
    "target_update_interval",
    "eval_episodes",
)
_NON_NEGATIVE = ("ent_coef", "learning_starts", "eval_freq", "checkpoint_freq", "verbose")
_UNIT = ("gamma", "gae_lambda", "exploration_fraction", "exploration_final_eps")


def _range_problems(args: Args) -> list[str]:
    """What is wrong with the numeric settings (types as the fields', finite, in range)."""
    out = []
    for f in dataclasses.fields(Args):
        v = getattr(args, f.name)
        flag = "--" + f.name.replace("_", "-")
        if f.type in ("int", "float"):
            kinds = (int,) if f.type == "int" else (int, float)
            if isinstance(v, bool) or not isinstance(v, kinds) or not math.isfinite(v):
                out.append(f"{flag} must be a finite {f.type}, got {v!r}")
            elif f.name in _POSITIVE and v <= 0:
                out.append(f"{flag} must be > 0, got {v!r}")
            elif f.name in _NON_NEGATIVE and v < 0:
                out.append(f"{flag} must be >= 0, got {v!r}")
            elif f.name in _UNIT and not 0 <= v <= 1:
                out.append(f"{flag} must be within [0, 1], got {v!r}")
    if not isinstance(args.env_kwargs, dict):
        out.append(f"--env-kwargs must be a JSON object, got {args.env_kwargs!r}")
    arch = args.net_arch
    if not isinstance(arch, list) or not all(isinstance(n, int) and n > 0 for n in arch):
        out.append(f"--net-arch must be positive layer sizes, got {arch!r}")
    return out


def _field_docs() -> dict:
    """The docstring under each field of :class:`Args` (cleanrl style), for ``--help``."""
    src = Path(__file__).read_text().split("class Args:", 1)[1].split("\n\n\n", 1)[0]
    return dict(re.findall(r"^    (\w+): .*\n    \"\"\"(.*)\"\"\"", src, flags=re.M))


_FIELD_DOCS = _field_docs()


# -- envs --
def make_env(env_id: str, env_kwargs: dict, seeds, cycle: bool = False):
    """A thunk building one monitored env (shared by training and evaluation)."""

    def thunk():
        if multiprocessing.current_process().name != "MainProcess":
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's job
        from stable_baselines3.common.monitor import Monitor

        from agents.envs import make_env as make_brlv_env

        return Monitor(make_brlv_env(env_id, env_kwargs, seeds, cycle=cycle))

    return thunk


def make_vec_env(args: Args, seeds, n_envs: int, cycle: bool = False):
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    thunks = [make_env(args.env_id, args.env_kwargs, seeds, cycle) for _ in range(n_envs)]
    return SubprocVecEnv(thunks) if n_envs > 1 else DummyVecEnv(thunks)


# -- model --
def make_model(args: Args, env, seed: int):
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3 import DQN, PPO

    act = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU, "elu": torch.nn.ELU}[args.activation]
    policy_kwargs = {"net_arch": list(args.net_arch), "activation_fn": act}
    common = dict(
        policy="MultiInputPolicy",
        env=env,
        learning_rate=args.learning_rate,
        gamma=args.gamma,
        batch_size=args.batch_size,
        policy_kwargs=policy_kwargs,
        seed=seed,
        verbose=args.verbose,
        device="cpu",
    )
    if args.algo == "DQN":
        return DQN(
            buffer_size=args.buffer_size,
            learning_starts=args.learning_starts,
            train_freq=args.train_freq,
            target_update_interval=args.target_update_interval,
            exploration_fraction=args.exploration_fraction,
            exploration_final_eps=args.exploration_final_eps,
            **common,
        )
    cls = MaskablePPO if args.algo == "MaskablePPO" else PPO
    return cls(
        n_steps=args.n_steps,
        n_epochs=args.n_epochs,
        gae_lambda=args.gae_lambda,
        ent_coef=args.ent_coef,
        clip_range=args.clip_range,
        **common,
    )


def policy_metadata(args: Args, extra: dict | None = None) -> dict:
    """What a policy directory records about its training (plain JSON)."""
    return {
        "env_id": args.env_id,
        "env_kwargs": args.env_kwargs,
        "n_slots": int(args.env_kwargs.get("n_slots", 8)),
        "training": {"algo": args.algo, "seed": args.seed, **(extra or {})},
    }


# -- files --
def save_checkpoint(model, run_dir: Path, state: dict) -> Path:
    """``ckpt_<steps>.zip`` then ``last.json``, each via a temp file + rename; old zips removed."""
    ckpt_dir = run_dir / "checkpoints"
    ckpt_dir.mkdir(parents=True, exist_ok=True)
    steps = int(model.num_timesteps)
    name = f"ckpt_{steps:09d}.zip"
    tmp = ckpt_dir / f".tmp_{os.getpid()}_{name}"
    model.save(tmp)
    os.replace(tmp, ckpt_dir / name)
    state = {**state, "checkpoint": name, "num_timesteps": steps}
    atomic_write_text(ckpt_dir / "last.json", json.dumps(state, indent=1) + "\n")
    for old in ckpt_dir.glob("ckpt_*.zip"):
        if old.name != name:
            old.unlink(missing_ok=True)
    return ckpt_dir / name


# -- callbacks --
def make_callbacks(args: Args, run_dir: Path, eval_env, session: dict):
    """Checkpoints, evaluation on the validation walls (with best-policy export), progress."""
    from sb3_contrib.common.maskable.callbacks import MaskableEvalCallback
    from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EvalCallback

    from agents.policy_io import save_policy

    class Checkpoint(BaseCallback):
        """Writes a checkpoint every ``every`` env steps."""

        def __init__(self, every: int):
            super().__init__()
            self.every, self.last = every, None

        def _on_step(self) -> bool:
            if self.last is None:
                self.last = self.num_timesteps
            if self.every > 0 and self.num_timesteps - self.last >= self.every:
                save_checkpoint(self.model, run_dir, session["state"]())
                self.last = self.num_timesteps
            return True

    class SaveBest(BaseCallback):
        """On a new best evaluation: the policy to ``best/`` (weights only) + ``best.json``."""

        def _on_step(self) -> bool:
            ev = self.parent
            extra = {"num_timesteps": int(self.num_timesteps), "mean_reward": ev.best_mean_reward}
            save_policy(self.model, run_dir / "best", policy_metadata(args, extra))
            session["best"] = float(ev.best_mean_reward)
            return True

    class Progress(BaseCallback):
        """A rich progress bar over the whole run (resumes included)."""

        def _on_training_start(self) -> None:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self.bar = Progress(
                TextColumn("[bold]train"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("steps"),
                TimeElapsedColumn(),
                TimeRemainingColumn(),
            )
            self.bar.start()
            self.task = self.bar.add_task("train", total=args.total_timesteps)
            self.bar.update(self.task, completed=self.model.num_timesteps)

        def _on_step(self) -> bool:
            self.bar.update(self.task, completed=min(self.num_timesteps, args.total_timesteps))
            return True

        def _on_training_end(self) -> None:
            self.bar.stop()

    class Rewind:
        """Restart the validation walls before each evaluation (same walls every time)."""

        def _on_step(self) -> bool:
            if self.eval_freq > 0 and self.n_calls % self.eval_freq == 0:
                self.eval_env.env_method("rewind")
            return super()._on_step()

    base = MaskableEvalCallback if args.algo == "MaskablePPO" else EvalCallback
    Eval = type("HeldOutEval", (Rewind, base), {})
    callbacks = [Checkpoint(args.checkpoint_freq)]
    evaluator = None
    if args.eval_freq > 0 and eval_env is not None:
        evaluator = Eval(
            eval_env,
            callback_on_new_best=SaveBest(),
            n_eval_episodes=args.eval_episodes,
            eval_freq=max(args.eval_freq // args.n_envs, 1),
            log_path=str(run_dir / "eval"),
            best_model_save_path=None,
            deterministic=True,
            verbose=0,
        )
        _restore_evaluations(evaluator, run_dir, session)
        callbacks.append(evaluator)
    if args.progress_bar:
        callbacks.append(Progress())
    return CallbackList(callbacks), evaluator


def _restore_evaluations(evaluator, run_dir: Path, session: dict) -> None:
    """A resumed run keeps its evaluation history and its best score."""
    evaluator.best_mean_reward = session.get("best", -np.inf)
    npz = run_dir / "eval" / "evaluations.npz"
    if not npz.is_file():
        return
    with np.load(npz, allow_pickle=False) as d:
        evaluator.evaluations_timesteps = list(d["timesteps"])
        evaluator.evaluations_results = [list(r) for r in d["results"]]
        evaluator.evaluations_length = [list(r) for r in d["ep_lengths"]]
        if "successes" in d:
            evaluator.evaluations_successes = [list(r) for r in d["successes"]]


def make_logger(run_dir: Path, resumes: int, verbose: int):
    """CSV (a new file per resume, none is overwritten) + TensorBoard (+ stdout if verbose)."""
    from stable_baselines3.common.logger import Logger, make_output_format

    suffix = "" if resumes == 0 else f"-resume{resumes}"
    formats = [make_output_format("stdout", str(run_dir))] if verbose > 0 else []
    formats += [
        make_output_format("csv", str(run_dir), suffix),
        make_output_format("tensorboard", str(run_dir / "tb")),
    ]
    return Logger(str(run_dir), formats)


# -- main --
def main(argv=None) -> int:
    args = parse_args(argv)
    import warnings

    import torch

    # the evaluation env runs in-process (DummyVecEnv) while training uses SubprocVecEnv
    warnings.filterwarnings("ignore", message="Training and eval env are not of the same type")

    from agents.envs import TRAIN_SEEDS, VALIDATION_SEED_START
    from agents.policy_io import save_policy

    torch.set_num_threads(1)
    # Ctrl-C (SIGINT) saves and exits, even when a shell started us with SIGINT ignored
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if args.resume:
        run_dir = Path(args.resume)
        last = json.loads((run_dir / "checkpoints" / "last.json").read_text())
    else:
        stamp = time.strftime("%Y%m%d-%H%M%S")
        name = (
            args.run_name or f"{args.env_id.replace('/', '-')}__{args.algo}__{args.seed}__{stamp}"
        )
        run_dir = Path(args.runs_dir) / name
        try:  # a bad env id or kwargs: one line, and no run folder left behind
            make_env(args.env_id, args.env_kwargs, TRAIN_SEEDS)().close()
        except (PlannerError, gym.error.Error, TypeError, ValueError) as e:
            print(
                f"train.py: error: env {args.env_id} with {args.env_kwargs}: {e}", file=sys.stderr
            )
            return 2
        run_dir.mkdir(parents=True, exist_ok=False)
        last = None
        config = {"args": dataclasses.asdict(args), "command": sys.argv, "created": stamp}
        atomic_write_text(run_dir / "config.json", json.dumps(config, indent=1) + "\n")
    resumes = 0 if last is None else int(last.get("resumes", 0)) + 1
    session = {
        "best": -np.inf if last is None else float(last.get("best_mean_reward", -np.inf)),
        "wall": 0.0 if last is None else float(last.get("wall_time_s", 0.0)),
    }
    t0 = time.perf_counter()
    session["state"] = lambda: {
        "resumes": resumes,
        "best_mean_reward": session["best"],
        "wall_time_s": session["wall"] + time.perf_counter() - t0,
        "algo": args.algo,
    }

    env = make_vec_env(args, TRAIN_SEEDS, args.n_envs)
    val_seeds = list(range(VALIDATION_SEED_START, VALIDATION_SEED_START + args.eval_episodes))
    eval_env = make_vec_env(args, val_seeds, 1, cycle=True) if args.eval_freq > 0 else None
    model = make_model(args, env, seed=args.seed + 7919 * resumes)
    if last is not None:
        model.set_parameters(str(run_dir / "checkpoints" / last["checkpoint"]), exact_match=True)
        model.num_timesteps = int(last["num_timesteps"])
    model.set_logger(make_logger(run_dir, resumes, args.verbose))
    callbacks, _ = make_callbacks(args, run_dir, eval_env, session)
    remaining = args.total_timesteps - model.num_timesteps
    print(f"run folder: {run_dir}  (steps {model.num_timesteps} -> {args.total_timesteps})")
    status = 0
    try:
        if remaining > 0:
            model.learn(remaining, callback=callbacks, reset_num_timesteps=False)
    except KeyboardInterrupt:
        status = 130
        print(f"\ninterrupted at step {model.num_timesteps}: checkpoint saved, exiting")
    wall = session["state"]()["wall_time_s"]
    save_checkpoint(model, run_dir, session["state"]())
    extra = {"num_timesteps": int(model.num_timesteps), "wall_time_s": round(wall, 1)}
    extra["command"] = " ".join(["python", "train.py", *(sys.argv[1:] if argv is None else argv)])
    save_policy(model, run_dir / "final", policy_metadata(args, extra))
    if args.export:
        save_policy(model, args.export, policy_metadata(args, extra))
    steps_done = model.num_timesteps - (0 if last is None else int(last["num_timesteps"]))
    dt = time.perf_counter() - t0
    print(
        f"steps {model.num_timesteps} (this session {steps_done} in {dt:.0f} s, "
        f"{steps_done / max(dt, 1e-9):.2f} env steps/s with {args.n_envs} env(s)); "
        f"best validation reward {session['best']:.3f}; folder {run_dir}"
    )
    env.close()
    if eval_env is not None:
        eval_env.close()
    return status


if __name__ == "__main__":
    sys.exit(main())
