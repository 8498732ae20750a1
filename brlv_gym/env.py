"""The BRLV planner as a Gymnasium environment whose actions choose contact candidates."""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from brlv_gym.observation import ObservationEncoder
from planner.exceptions import PlannerError
from planner.plan_io import save_plan
from planner.robot import load_robot
from planner.sequencer import PlannerSession, SequencerConfig, sequencer_config_from_dict
from scenes import SCENES, make_scene

#: Scenes whose generator takes a ``seed``: a new one is drawn at every reset.
RANDOM_SCENES = ("rock_wall",)
EXECUTE_MODES = ("none", "pybullet")


def _action_index(action: Any, n: int) -> int:
    """``action`` as a Python int in ``[0, n)``; ``ValueError`` naming the value otherwise."""
    a = action
    if isinstance(a, np.ndarray):
        if a.shape not in ((), (1,)):
            raise ValueError(f"action must be a scalar slot index, got an array of shape {a.shape}")
        a = a.reshape(()).item() if np.issubdtype(a.dtype, np.integer) else a
    if isinstance(a, bool | np.bool_) or not isinstance(a, int | np.integer):
        raise ValueError(f"action must be an integer slot index in [0, {n}), got {action!r}")
    a = int(a)
    if not 0 <= a < n:
        raise ValueError(f"action {a} is out of range: valid slot indices are [0, {n})")
    return a


class ClimbEnv(gym.Env):
    """Contact selection for a humanoid climb, planned by the BRLV planner.

    ## Description

    The robot (default Talos) climbs a scene by moving one limb at a time, in the motion
    sequencer's cyclic order (right hand, left hand, right foot, left foot). For each
    transition the planner computes the *remove* state (the limb unloaded by the robot-state
    optimizer, Algorithm 1 of Noda et al.); the agent then picks which contact candidate the
    limb reaches; the planner computes the *reach* state (whole-body IK, wrench QP on the
    supports) and, if it is BRLV-feasible, the *suspend* state (Algorithm 1 on all contacts).
    This is exactly :class:`planner.sequencer.PlannerSession`: the env is the planner with
    the selection step exposed, not a second model of it. Always choosing slot 0 reproduces
    the plain greedy planner (Eq. 8), backtracks included.

    ## Action Space

    ``Discrete(K)`` (``n_slots``, default 8): the index of a candidate slot. Slots hold the
    K first *open* alternatives of the limb in the greedy selector's order (pre-ranking:
    Eq. 8's ``L = a + alpha b + beta c`` after reachability filtering, re-ranked with the
    failure BRLV after a failed attempt, as the sequencer does). :meth:`action_masks` gives
    the valid slots (for sb3-contrib's MaskablePPO); it is never all false. A masked slot is
    a *failed attempt* (penalty ``failed_attempt_cost``) that changes nothing. An action that
    is not an integer in ``[0, K)`` raises ``ValueError``.

    ## Observation Space

    A ``Dict`` of 1-D float32 ``Box``es, documented with units in
    :mod:`brlv_gym.observation`: ``limb`` (one-hot), ``contacts`` (per limb: in contact,
    point relative to the CoM [m], normal), ``com`` (relative to the start [m]), ``brlv``
    (per-limb force/moment and torque maxima, overall max |BRLV| [-]), ``goal`` (target
    direction, remaining distance [m], has-height flag), ``search`` (attempts left,
    reopened, open alternatives, backtracks), ``candidates`` (per slot: valid, relative
    position [m], normal, TFM limits mu_xy, mu_z [m], l_x, l_y [m], bilateral, F_max,z/(m g),
    greedy terms a, b [m], c [m], rank).

    ## Rewards

    Per step, the sum of (each term also in ``info`` as ``reward_<term>``):

    * ``progress``: ``progress_weight`` x the change of the committed CoM's displacement
      along the target direction [m] (negative after a backtrack);
    * ``safety``: ``safety_weight`` x (1 - max|BRLV|) of the new suspend state, when a
      transition is committed;
    * ``failed``: ``failed_attempt_cost`` (<= 0) for an infeasible reach or a masked action;
    * ``backtrack``: ``backtrack_cost`` (<= 0) x backtracks performed after the step;
    * ``terminal``: ``success_bonus`` when the goal is reached; ``fall_cost`` (<= 0) when the
      PyBullet execution of a transition fails (``execute="pybullet"``).

    ## Starting State

    The scene's ``start`` stance optimised by Algorithm 1 (both feet on the floor, the hands
    free), after which the planner runs to the first decision. ``RockWall-v0`` generates a
    new 150-rock wall at every reset, with the wall seed drawn from the env's ``np_random``
    (so ``reset(seed=s)`` fixes the whole sequence of walls); ``reset(options={"scene_seed":
    k})`` selects wall ``k`` (evaluation on held-out walls). If the start stance is
    infeasible the episode begins already over: the first step terminates with reward 0.

    ## Episode End

    *Terminated*: the goal is reached (``info["is_success"]``), or the search has no
    alternative left anywhere (backtracking exhausted, or no limb has a useful candidate: "no
    plan"), or the PyBullet execution failed. *Truncated*: a planner budget (states,
    backtracks) is spent, or the registered step limit (``max_episode_steps``) is reached.
    The planner's wall-time budget is disabled by default (it would make episodes
    non-deterministic).

    ## Arguments

    ``scene`` (a name of :data:`scenes.SCENES`), ``scene_params`` (generator keywords),
    ``robot`` (``"talos"`` or ``"g1"``), ``torque_scale`` (default: the scene's), ``n_slots``,
    ``sequencer`` (:class:`planner.sequencer.SequencerConfig` or a dict of its fields;
    default: state budget 300, backtrack budget 50, no time budget), the reward weights
    above, ``execute`` (``"none"`` or ``"pybullet"``), ``render_mode`` (``"rgb_array"``: a PyBullet
    TinyRenderer picture of the last committed state; ``"human"``: a PyBullet GUI window).

    Wall-clock figures are kept out of ``info`` (Gymnasium's checker compares the infos of
    two same-seed runs): :attr:`last_step_seconds` and :attr:`plan_seconds`.

    ## Version History

    * v0: initial version.
    """

    metadata: ClassVar[dict] = {"render_modes": ["rgb_array", "human"], "render_fps": 4}

    def __init__(
        self,
        scene: str = "rock_wall",
        scene_params: dict | None = None,
        robot: str = "talos",
        torque_scale: float | None = None,
        n_slots: int = 8,
        sequencer: SequencerConfig | None = None,
        progress_weight: float = 1.0,
        safety_weight: float = 0.1,
        failed_attempt_cost: float = -0.1,
        backtrack_cost: float = -0.5,
        success_bonus: float = 10.0,
        fall_cost: float = -5.0,
        execute: str = "none",
        render_mode: str | None = None,
        render_size: tuple[int, int] = (320, 240),
    ):
        super().__init__()
        if scene not in SCENES:
            raise ValueError(f"unknown scene {scene!r}; valid scenes: {', '.join(SCENES)}")
        if execute not in EXECUTE_MODES:
            raise ValueError(f"execute must be one of {EXECUTE_MODES}, got {execute!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode must be one of {self.metadata['render_modes']} or None, "
                f"got {render_mode!r}"
            )
        if isinstance(n_slots, bool) or not isinstance(n_slots, int) or n_slots < 1:
            raise ValueError(f"n_slots must be a positive integer, got {n_slots!r}")
        for name, value, sign in (
            ("failed_attempt_cost", failed_attempt_cost, -1),
            ("backtrack_cost", backtrack_cost, -1),
            ("fall_cost", fall_cost, -1),
            ("success_bonus", success_bonus, 1),
        ):
            if not math.isfinite(value) or value * sign < 0:
                raise ValueError(
                    f"{name} must be finite and {'<=' if sign < 0 else '>='} 0, got {value!r}"
                )
        for name, value in (("progress_weight", progress_weight), ("safety_weight", safety_weight)):
            if not math.isfinite(value):
                raise ValueError(f"{name} must be finite, got {value!r}")
        self.scene_name = scene
        self.scene_params = dict(scene_params or {})
        self.random_scene = scene in RANDOM_SCENES and "seed" not in self.scene_params
        self._fixed_scene = None if self.random_scene else make_scene(scene, **self.scene_params)
        ref = self._fixed_scene or make_scene(scene, **{**self.scene_params, "seed": 0})
        ts = torque_scale if torque_scale is not None else ref.planner.get("torque_scale", 0.4)
        self.robot = load_robot(robot, ts)
        if isinstance(sequencer, dict):  # plain data, e.g. gym.make(..., sequencer={...})
            sequencer = sequencer_config_from_dict({"max_time": math.inf, **sequencer})
        self.sequencer = sequencer or SequencerConfig(max_time=math.inf)
        self.n_slots = n_slots
        self.weights = {
            "progress": float(progress_weight),
            "safety": float(safety_weight),
            "failed": float(failed_attempt_cost),
            "backtrack": float(backtrack_cost),
            "success": float(success_bonus),
            "fall": float(fall_cost),
        }
        self.execute = execute
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        self.encoder = ObservationEncoder(self.robot, n_slots)
        self.observation_space = self.encoder.space
        self.action_space = spaces.Discrete(n_slots)
        self.session: PlannerSession | None = None
        self.scene = None
        self.scene_seed: int | None = None
        self.last_step_seconds = 0.0
        self.plan_seconds = 0.0
        self.execution: list = []  # SegmentResults of the executed transitions
        self._world = None  # PyBulletWorld for rendering
        self._executor = None
        self._world_scene = None
        self._failed = False

    # -- Gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"scene_seed"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}; valid: ['scene_seed']")
        if self.random_scene:
            k = options.get("scene_seed")
            if k is None:
                k = int(self.np_random.integers(0, 2**31 - 1))
            elif isinstance(k, bool) or not isinstance(k, int | np.integer) or k < 0:
                raise ValueError(f"scene_seed must be a non-negative integer, got {k!r}")
            self.scene_seed = int(k)
            self.scene = make_scene(self.scene_name, **self.scene_params, seed=self.scene_seed)
        else:
            if "scene_seed" in options:
                raise ValueError(f"scene {self.scene_name!r} is fixed: it takes no scene_seed")
            self.scene = self._fixed_scene
            self.scene_seed = self.scene.seed
        if self.scene is not self._world_scene:  # PyBullet worlds hold the old scene's bodies
            self._close_worlds()
            self._world_scene = self.scene
        self.execution, self._failed = [], False
        t = time.perf_counter()
        self.session = PlannerSession(self.scene, self.robot, config=self.sequencer)
        self.session.start()
        self.last_step_seconds = self.plan_seconds = time.perf_counter() - t
        obs = self.encoder.encode(self.session)
        extra = {"reached": False, "invalid_action": False, "reason": "", "limb": ""}
        info = self._info({**extra, "candidate": "", "executed": False}, {})
        if self.render_mode == "human":
            self.render()
        return obs, info

    def step(self, action):
        s = self.session
        if s is None:
            raise gym.error.ResetNeeded("call reset() before step()")
        a = _action_index(action, self.n_slots)
        t = time.perf_counter()
        w = self.weights
        terms = dict.fromkeys(("progress", "safety", "failed", "backtrack", "terminal"), 0.0)
        extra = {"reached": False, "invalid_action": False, "reason": "", "limb": ""}
        extra.update(candidate="", executed=False)
        if s.done or self._failed:  # the episode began over (infeasible start) or is over
            extra["reason"] = s.reason or "the episode is over"
        else:
            decision = s.decision
            if a >= min(len(decision.alternatives), self.n_slots):
                terms["failed"] = w["failed"]
                extra["invalid_action"] = True
                extra["reason"] = f"slot {a} is masked"
            else:
                h0 = self._height()
                attempt = s.attempt(a)
                extra.update(candidate=attempt.candidate, limb=attempt.limb)
                extra["reached"] = attempt.reached
                extra["reason"] = attempt.reason
                terms["progress"] = w["progress"] * (self._height() - h0)
                if not attempt.reached:
                    terms["failed"] = w["failed"]
                else:
                    terms["safety"] = w["safety"] * (1.0 - attempt.states[-1].brlv_max)
                    if self.execute == "pybullet":
                        ok = self._execute(attempt.states)
                        extra["executed"] = ok
                        if not ok:
                            self._failed = True
                            terms["terminal"] += w["fall"]
                terms["backtrack"] = w["backtrack"] * attempt.backtracks
                if s.success:
                    terms["terminal"] += w["success"]
        self.last_step_seconds = time.perf_counter() - t
        self.plan_seconds += self.last_step_seconds
        terminated = bool((s.done and not s.budget_spent) or self._failed)
        truncated = bool(s.done and s.budget_spent and not self._failed)
        reward = float(sum(terms.values()))
        obs = self.encoder.encode(s)
        info = self._info(extra, terms)
        if self.render_mode == "human":
            self.render()
        return obs, reward, terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """Valid slots (bool, shape (K,)); never all false (slot 0 once the episode is over)."""
        mask = np.zeros(self.n_slots, dtype=bool)
        d = None if self.session is None or self._failed else self.session.decision
        if d is None:
            mask[0] = True
        else:
            mask[: min(len(d.alternatives), self.n_slots)] = True
        return mask

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode=...")
            return None
        state = None if self.session is None else self.session.current
        world = self._render_world()
        q = np.asarray(state.q) if state is not None else np.asarray(self.robot.q_reference)
        world.set_configuration(q)
        if self.render_mode == "rgb_array":
            return world.render(*self.render_size)
        return None

    def close(self):
        self._close_worlds()
        super().close()

    # -- extras ----------------------------------------------------------------------------
    def save_plan(self, path: str | Path) -> Path:
        """Write the episode's committed plan as a ``brlv-plan/1`` file (atomic); returns it.

        Raises:
            PlannerError: no state exists yet (before reset, or the start was infeasible).
        """
        if self.session is None:
            raise PlannerError("no episode: call reset() first")
        res = self.session.snapshot()
        if res.partial is None:
            raise PlannerError("the episode has no state to save (start stance infeasible)")
        plan = res.partial
        plan = replace(plan, stats={**plan.stats, "env": self.spec.id if self.spec else None})
        return save_plan(plan, path)

    # -- internals -------------------------------------------------------------------------
    def _height(self) -> float:
        s = self.session
        if s.current is None or s.com0 is None:
            return 0.0
        return float(s.target_direction @ (np.asarray(s.current.com) - s.com0))

    def _info(self, extra: dict, terms: dict) -> dict:
        s = self.session
        info = {
            "brlv_max": float(s.current.brlv_max) if s.current is not None else 0.0,
            "height": self._height(),
            "transitions": int(s.transitions),
            "backtracks": int(s.backtracks),
            "optimizer_calls": int(s.optimizer_calls),
            "is_success": bool(s.success),
            "scene_seed": -1 if self.scene_seed is None else int(self.scene_seed),
            "stop_reason": s.reason,
            **extra,
        }
        for k in ("progress", "safety", "failed", "backtrack", "terminal"):
            info[f"reward_{k}"] = float(terms.get(k, 0.0))
        return info

    def _render_world(self):
        if self._world is None:
            from planner.pybullet_world import PyBulletWorld

            self._world = PyBulletWorld(
                self.robot, self.scene.bodies, gui=self.render_mode == "human"
            )
        return self._world

    def _execute(self, states) -> bool:
        from planner.executor import Executor
        from planner.playback import execute_states

        if self._executor is None:
            self._executor = Executor(self.robot, self.scene.bodies)
        segs = execute_states(
            self._executor, self.robot, states, self.scene.bodies, stop_on_failure=True
        )
        self.execution += list(segs)
        return all(seg.success for seg in segs)

    def _close_worlds(self) -> None:
        for attr in ("_world", "_executor"):
            obj = getattr(self, attr)
            if obj is not None:
                obj.close()
                setattr(self, attr, None)


__all__ = ["EXECUTE_MODES", "RANDOM_SCENES", "ClimbEnv"]
