"""PyBullet execution of planned motions: holding, torque saturation, reports and frames."""

from __future__ import annotations

import json
from functools import cache

import numpy as np
from test_connector import climb_step_key_poses, paths

from planner.connector import hold_trajectory, time_trajectory, torque_peaks
from planner.executor import ExecutorConfig, execute, write_gif
from planner.robot import GRAVITY


@cache
def hold_report():
    scene, robot, states = climb_step_key_poses()
    return execute(robot, hold_trajectory(robot, states[0], 2.0), scene.bodies)


def test_static_hold_does_not_fall_or_slip():
    """Holding the 4-contact state for 2 s: no fall, slips < 2 cm, torques within tau_max."""
    rep = hold_report()
    assert rep.success and not rep.fall and not rep.lost_grasp, rep.reason
    assert max(rep.max_slip.values()) < 0.02
    assert rep.peak_tau_ratio <= 1.0 + 1e-9
    assert rep.sim_time >= 2.0


def test_static_hold_measured_wrenches_carry_the_weight():
    """The measured contact forces add up to the robot's weight (within 5%)."""
    _, robot, states = climb_step_key_poses()
    rep = hold_report()
    last = rep.wrenches[-20:].mean(axis=0)
    total = sum(c.rotation @ w[:3] for c, w in zip(states[0].contacts, last, strict=True))
    assert abs(total[2] - robot.mass * GRAVITY) < 0.05 * robot.mass * GRAVITY
    assert np.all(np.isfinite(rep.brlv_max))


def test_too_fast_motion_saturates_torques():
    """A remove far faster than its timing window saturates joint torques in the executor."""
    scene, robot, _ = climb_step_key_poses()
    tr = time_trajectory(robot, paths()[0], 0.3, dt=0.01)
    assert torque_peaks(robot, tr).instantaneous > 1.0  # the connector predicts it
    rep = execute(robot, tr, scene.bodies, ExecutorConfig(hold_after=0.3))
    hold = hold_report()
    # motors at their (instantaneous) limit in a good part of the motion; never in a hold
    assert rep.peak_tau_ratio == 1.0 and rep.saturation > 0.2
    assert hold.saturation == 0.0 and hold.peak_tau_ratio < 0.5


def test_report_to_dict_is_json_and_gif_is_written(tmp_path):
    """Reports serialise to JSON and frames can be written as a GIF."""
    scene, robot, states = climb_step_key_poses()
    cfg = ExecutorConfig(frame_every=100, frame_size=(80, 60))
    rep = execute(robot, hold_trajectory(robot, states[0], 0.2), scene.bodies, cfg)
    d = json.loads(json.dumps(rep.to_dict()))
    assert d["success"] and len(d["times"]) == len(rep.times)
    assert len(rep.frames) == 3 and rep.frames[0].shape == (60, 80, 3)
    out = write_gif(rep.frames, tmp_path / "hold.gif")
    assert out.read_bytes()[:6] == b"GIF89a"
