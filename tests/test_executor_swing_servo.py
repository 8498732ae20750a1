"""Integral action of the swing servo (``ExecutorConfig.hand_servo_integral_time``)."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
from state_files import talos_states

from planner.executor import ExecutorConfig, _SwingServo

#: the step ladder's one-hand stance (``tests/test_executor_foot_hold.py``), the key pose of
#: the right-hand swing that the servo's integral action made executable
STANCE_FILE = Path(__file__).parent / "data" / "step_ladder_one_hand_stance.json"


def _stance():
    robot, (state,) = talos_states(STANCE_FILE.name)
    return robot, state


def _hand_error(hand_servo_integral_time: float, steps: int = 5000) -> tuple[float, float]:
    """The right hand's distance [m] from its planned place with the base 20 mm off, before
    and after ``steps`` physics steps (1 ms) in which the arm's joints follow their corrected
    targets (the planned angles plus the servo's correction) as a first-order lag of 50 ms,
    the time constant of the joint PD (``1 / omega``)."""
    robot, state = _stance()
    m = robot.model
    q_plan = np.asarray(state.q, dtype=float)
    traj = SimpleNamespace(swing_limb="right_hand", q=q_plan[None])
    cfg = ExecutorConfig(hand_servo_integral_time=hand_servo_integral_time)
    servo = _SwingServo(robot, traj, cfg)
    fid = robot.limb("right_hand").frame_id
    data = m.createData()
    pin.framesForwardKinematics(m, data, q_plan)
    target = data.oMf[fid].translation.copy()
    q = q_plan.copy()
    q[0] -= 0.02  # the base 20 mm back, as on a stance whose holding arm gives way
    pin.framesForwardKinematics(m, data, q)
    before = float(np.linalg.norm(data.oMf[fid].translation - target))
    lag = cfg.timestep * cfg.omega
    for _ in range(steps):  # revolute joints: q index 7 + tau index
        q[7:] += lag * (q_plan[7:] + servo.correction(q, 0) - q[7:])
    pin.framesForwardKinematics(m, data, q)
    return before, float(np.linalg.norm(data.oMf[fid].translation - target))


def test_swing_servo_integral_brings_the_hand_onto_its_planned_place():
    """With the base 20 mm off its plan and the arm following its corrected joint targets,
    the correction alone leaves half the hand's error (the targets are made from the planned
    joint angles: ``dq = J^+ (e_0 - J dq)``); with the integral action the error vanishes
    (below 0.5 mm after 10 time constants of the default 0.5 s)."""
    before, proportional = _hand_error(0.0)
    assert abs(before - 0.02) < 1e-3
    assert abs(proportional - 0.5 * before) < 0.1 * before, proportional
    _, integral = _hand_error(ExecutorConfig().hand_servo_integral_time)
    assert integral < 5e-4, integral
