"""Key poses stored as JSON under ``tests/data`` (``brlv-plan/1`` state records, Talos)."""

from __future__ import annotations

import json
from functools import cache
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


#: Key poses 21 and 22 of the step-ladder plan at torque scale 1.0 with the ladder at 0.35 m
#: (``brlv-plan --scene step_ladder --torque-scale 1.0 --scene-param base_distance=0.35
#: --lift-off-check``): the left foot leaves step 1 (right foot on step 2, both hands on the
#: rails); the remove key pose's CoM is 8 cm further forward and 15 cm higher.
LEFT_FOOT_OFF_STEP1 = "step_ladder_left_foot_off_step1.json"


@cache
def left_foot_off_step1() -> tuple[Robot, tuple, RobotState, RobotState]:
    """``(robot, bodies, a, b)``: Talos at 1.0 x, the 0.35 m step ladder's bodies and the
    key poses of :data:`LEFT_FOOT_OFF_STEP1`."""
    from scenes import make_scene

    robot, (a, b) = talos_states(LEFT_FOOT_OFF_STEP1)
    return robot, make_scene("step_ladder", base_distance=0.35).bodies, a, b
