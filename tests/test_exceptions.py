"""Planner errors survive pickling (a worker process's error reaches the parent intact)."""

from __future__ import annotations

import pickle

import pytest

from planner.exceptions import (
    FrameNotFound,
    IKNotConverged,
    InfeasibleStance,
    InvalidInput,
    LimbNotFound,
    PlanFormatError,
    RobotNotFound,
    SceneError,
    SolverNotFound,
)
from scenes.params import ParameterNotFound

ERRORS = [
    RobotNotFound("atlas", ["talos", "g1"]),
    LimbNotFound("tail", ["left_hand", "right_hand"]),
    FrameNotFound("wrist", ["a", "b"]),
    ParameterNotFound("bogus", ["seed", "n_rocks"]),
    SolverNotFound("cplex", ["daqp", "quadprog"]),
    InvalidInput("torque_scale", float("inf"), "must be positive and finite"),
    SceneError("bodies[3].size", "must be positive", "wall.yaml"),
    PlanFormatError("states[2].q", "wrong length", None),
    InfeasibleStance("no wrench distribution"),
    IKNotConverged("stalled", q=[0.0, 1.0], errors={"com": 0.01}, iterations=7),
]


@pytest.mark.parametrize("error", ERRORS, ids=lambda e: type(e).__name__)
def test_errors_pickle_with_message_and_fields(error):
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is type(error)
    assert str(again) == str(error)
    fields = {k: v for k, v in vars(error).items() if k != "value"}
    assert {k: v for k, v in vars(again).items() if k != "value"} == fields
    if isinstance(error, InvalidInput):
        assert repr(again.value) == repr(error.value)  # NaN/inf compare unequal to themselves
