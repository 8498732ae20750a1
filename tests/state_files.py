"""Key poses stored as JSON under ``tests/data`` (``brlv-plan/1`` state records, Talos)."""

from __future__ import annotations

import json
from pathlib import Path

from planner.plan_io import FORMAT, plan_from_dict
from planner.robot import Robot, load_robot
from planner.state import RobotState

DATA = Path(__file__).parent / "data"


def talos_states(name: str, torque_scale: float = 1.0) -> tuple[Robot, tuple[RobotState, ...]]:
    """Talos at ``torque_scale`` and the states of ``tests/data/<name>`` (one state record or
    a list of them), read through the plan-file reader."""
    robot = load_robot("talos", torque_scale=torque_scale)
    records = json.loads((DATA / name).read_text())
    d = {
        "format": FORMAT,
        "robot": {
            "name": "talos",
            "torque_scale": torque_scale,
            "joint_names": list(robot.joint_names),
        },
        "scene": {"bodies": []},
        "states": records if isinstance(records, list) else [records],
    }
    return robot, plan_from_dict(d).states
