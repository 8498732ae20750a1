"""The plan file, format ``brlv-plan/1`` (JSON); see ``docs/plan-format.md``.

A plan holds everything needed to recompute equilibrium, limits and BRLV without this
project's code: robot (URDF path inside example-robot-data, joint order, torque limits),
scene bodies, and per state the configuration, contacts (frame, target pose, limits,
normaliser) and wrenches.

:func:`save_plan` writes atomically (temporary file + ``os.replace``): a failed or interrupted
save never corrupts an existing file. :func:`load_plan` validates the structure, rebuilds the
states, and checks that the stored BRLV matches the one recomputed from the stored torques and
wrenches, so a hand-edited or corrupted file is reported with the field that is wrong.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from planner.atomic import atomic_write_text
from planner.brlv import compute_brlv
from planner.contact import ContactState, TFMLimits
from planner.exceptions import InvalidInput, PlanFormatError, PlannerError
from planner.geometry import Body, body_from_dict
from planner.robot import Robot, load_robot
from planner.state import PHASES, RobotState

FORMAT = "brlv-plan/1"


@dataclass(frozen=True)
class Plan:
    """A sequence of static robot states with its context.

    Attributes:
        robot: the robot profile the states refer to.
        states: the key poses, in order.
        scene_name: scene name; scene_params: generator parameters; scene_seed: its seed.
        bodies: scene bodies.
        planner: planner parameters (solver, gains, ...).
        stats: statistics (states, backtracks, optimizer_calls, plan_time_s, ...).
    """

    robot: Robot
    states: tuple[RobotState, ...]
    scene_name: str = ""
    scene_params: dict = field(default_factory=dict)
    scene_seed: int | None = None
    bodies: tuple[Body, ...] = ()
    planner: dict = field(default_factory=dict)
    stats: dict = field(default_factory=dict)

    @property
    def feasible(self) -> bool:
        return all(s.feasible for s in self.states)

    @property
    def brlv_max(self) -> float:
        return max((s.brlv_max for s in self.states), default=float("nan"))


def plain(obj: Any) -> Any:
    """Plain JSON data from mappings, sequences, numpy arrays and scalars (recursively)."""
    if isinstance(obj, Mapping):
        return {str(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, list | tuple):
        return [plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _floats(a) -> list:
    return np.asarray(a, dtype=float).tolist()


def _contact_dict(robot: Robot, c: ContactState, w: np.ndarray) -> dict:
    limb = robot.limb(c.limb)
    d = {
        "limb": c.limb,
        "frame": {
            "parent": limb.parent_link,
            "translation": _floats(limb.link_placement.translation),
            "rotation": _floats(limb.link_placement.rotation),
        },
        "position": _floats(c.position),
        "rotation": _floats(c.rotation),
        "wrench": _floats(w),
        "limits": c.limits.to_dict(),
        "f_max": _floats(c.limits.f_max()),
    }
    if c.label:
        d["label"] = c.label
    return d


def state_to_dict(robot: Robot, s: RobotState) -> dict:
    """Plain-data form of one state (section ``states[i]`` of the format)."""
    return {
        "phase": s.phase,
        "target_limb": s.target_limb,
        "q": _floats(s.q),
        "com": _floats(s.com),
        "contacts": [
            _contact_dict(robot, c, w) for c, w in zip(s.contacts, s.wrenches, strict=True)
        ],
        "tau": _floats(s.tau),
        "brlv": s.brlv.to_dict(),
        "brlv_max": float(s.brlv_max),
        "feasible": bool(s.feasible),
    }


def plan_to_dict(plan: Plan) -> dict:
    """The plan as a JSON-ready dict (format ``brlv-plan/1``)."""
    r = plan.robot
    return {
        "format": FORMAT,
        "robot": {
            "name": r.name,
            "urdf": r.urdf_relpath,
            "mass": r.mass,
            "torque_scale": r.torque_scale,
            "joint_names": list(r.joint_names),
            "tau_max": _floats(r.tau_max),
        },
        "scene": {
            "name": plan.scene_name,
            "params": plain(plan.scene_params),
            "seed": plan.scene_seed,
            "bodies": [b.to_dict() for b in plan.bodies],
        },
        "planner": plain(plan.planner),
        "states": [state_to_dict(r, s) for s in plan.states],
        "stats": plain({"states": len(plan.states), **plan.stats}),
    }


def _finite_json(obj: Any, where: str = "plan") -> None:
    if isinstance(obj, float) and not math.isfinite(obj):
        raise PlanFormatError(where, f"non-finite number {obj!r}")
    if isinstance(obj, dict):
        for k, v in obj.items():
            _finite_json(v, f"{where}.{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            _finite_json(v, f"{where}[{i}]")


def save_plan(plan: Plan, path: str | os.PathLike) -> Path:
    """Write ``plan`` to ``path`` atomically as JSON; returns the path."""
    data = plan_to_dict(plan)
    _finite_json(data)
    return atomic_write_text(path, json.dumps(data, indent=1))


def _get(d: Any, key: str, where: str, path: str | None, kind=None):
    if not isinstance(d, dict) or key not in d:
        raise PlanFormatError(f"{where}.{key}" if where else key, "missing", path)
    v = d[key]
    if kind is not None and not isinstance(v, kind):
        raise PlanFormatError(f"{where}.{key}", f"expected {kind}, got {type(v).__name__}", path)
    return v


def _array(v, shape, where, path) -> np.ndarray:
    try:
        a = np.array(v, dtype=float)
    except (TypeError, ValueError):
        raise PlanFormatError(where, "not an array of numbers", path) from None
    if shape is not None and a.shape != shape:
        raise PlanFormatError(where, f"expected shape {shape}, got {a.shape}", path)
    if not np.all(np.isfinite(a)):
        raise PlanFormatError(where, "contains NaN or inf", path)
    return a


def plan_from_dict(d: dict, path: str | None = None, brlv_tol: float = 1e-6) -> Plan:
    """Rebuild and validate a plan from its plain-data form (see module docstring)."""
    if not isinstance(d, dict):
        raise PlanFormatError("plan", "top level must be an object", path)
    fmt = _get(d, "format", "", path)
    if fmt != FORMAT:
        raise PlanFormatError("format", f"expected {FORMAT!r}, got {fmt!r}", path)
    rd = _get(d, "robot", "", path, dict)
    try:
        robot = load_robot(
            _get(rd, "name", "robot", path, str),
            _get(rd, "torque_scale", "robot", path, (int, float)),
        )
    except PlannerError as e:
        raise PlanFormatError("robot", str(e), path) from None
    if list(_get(rd, "joint_names", "robot", path, list)) != list(robot.joint_names):
        raise PlanFormatError("robot.joint_names", "does not match the robot model", path)
    sd = _get(d, "scene", "", path, dict)
    bodies = []
    for i, b in enumerate(_get(sd, "bodies", "scene", path, list)):
        try:
            bodies.append(body_from_dict(b, f"scene.bodies[{i}]"))
        except InvalidInput as e:
            raise PlanFormatError(e.field, e.reason, path) from None
    states = []
    for i, s in enumerate(_get(d, "states", "", path, list)):
        w = f"states[{i}]"
        phase = _get(s, "phase", w, path, str)
        if phase not in PHASES:
            raise PlanFormatError(f"{w}.phase", f"must be one of {PHASES}", path)
        q = _array(_get(s, "q", w, path), (robot.model.nq,), f"{w}.q", path)
        com = _array(_get(s, "com", w, path), (3,), f"{w}.com", path)
        tau = _array(_get(s, "tau", w, path), (robot.nu,), f"{w}.tau", path)
        contacts, wrenches = [], []
        for j, cd in enumerate(_get(s, "contacts", w, path, list)):
            cw = f"{w}.contacts[{j}]"
            try:
                lim = TFMLimits.from_dict(_get(cd, "limits", cw, path, dict))
                contacts.append(
                    ContactState(
                        limb=_get(cd, "limb", cw, path, str),
                        position=_array(
                            _get(cd, "position", cw, path), (3,), f"{cw}.position", path
                        ),
                        rotation=_array(
                            _get(cd, "rotation", cw, path), (3, 3), f"{cw}.rotation", path
                        ),
                        limits=lim,
                        label=str(cd.get("label", "")),
                    )
                )
                robot.limb(contacts[-1].limb)
            except PlannerError as e:
                if isinstance(e, PlanFormatError):
                    raise
                raise PlanFormatError(cw, str(e), path) from None
            wrenches.append(_array(_get(cd, "wrench", cw, path), (6,), f"{cw}.wrench", path))
        wr = np.array(wrenches).reshape(len(contacts), 6)
        brlv = compute_brlv(robot, tau, contacts, wr)
        stored = _get(s, "brlv_max", w, path, (int, float))
        if abs(stored - brlv.max_abs) > brlv_tol:
            raise PlanFormatError(
                f"{w}.brlv_max",
                f"stored {stored!r} but the torques and wrenches give {brlv.max_abs!r}",
                path,
            )
        for arr in (q, com, tau, wr):
            arr.setflags(write=False)
        states.append(
            RobotState(
                phase,
                s.get("target_limb"),
                q,
                com,
                tuple(contacts),
                wr,
                tau,
                brlv,
                bool(_get(s, "feasible", w, path, bool)),
            )
        )
    return Plan(
        robot=robot,
        states=tuple(states),
        scene_name=str(sd.get("name", "")),
        scene_params=dict(sd.get("params") or {}),
        scene_seed=sd.get("seed"),
        bodies=tuple(bodies),
        planner=dict(d.get("planner") or {}),
        stats=dict(d.get("stats") or {}),
    )


def load_plan(path: str | os.PathLike) -> Plan:
    """Read and validate a ``brlv-plan/1`` file; ``PlanFormatError`` names file and field."""
    p = str(path)
    try:
        with open(p) as f:
            d = json.load(f)
    except json.JSONDecodeError as e:
        raise PlanFormatError("plan", f"invalid JSON: {e}", p) from None
    return plan_from_dict(d, p)


def com_of(robot: Robot, q: Sequence[float]) -> np.ndarray:
    """Centre of mass [m], world frame, of configuration ``q``."""
    return pin.centerOfMass(robot.model, robot.model.createData(), np.asarray(q, float)).copy()
