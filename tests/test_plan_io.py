"""The plan file brlv-plan/1: round trip, validation, atomic writes."""

import json

import numpy as np
import pytest
from conftest import stance_at

from planner.exceptions import PlanFormatError
from planner.geometry import Box
from planner.plan_io import FORMAT, Plan, load_plan, plan_to_dict, save_plan
from planner.state import RobotState
from planner.statics import optimize_brlv
from planner.verify import check_state


@pytest.fixture
def plan(talos):
    q = np.array(talos.q_reference)
    contacts = stance_at(talos, q, ["right_foot", "left_foot"])
    sol = optimize_brlv(talos, q, contacts, "daqp")
    state = RobotState(
        "initial",
        None,
        q,
        np.zeros(3),
        tuple(contacts),
        sol.wrenches,
        sol.tau,
        sol.brlv,
        sol.feasible,
    )
    floor = Box([2, 2, 0.1], [0, 0, -0.05], name="floor")
    return Plan(
        talos,
        (state,),
        "flat_floor",
        {"spacing": 0.15},
        None,
        (floor,),
        {"solver": "daqp"},
        {"backtracks": 0},
    )


def test_round_trip(plan, tmp_path):
    """Saving and loading gives back the same states, contacts and wrenches."""
    path = save_plan(plan, tmp_path / "p.json")
    back = load_plan(path)
    a, b = plan.states[0], back.states[0]
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.wrenches, b.wrenches)
    assert b.brlv_max == pytest.approx(a.brlv_max, abs=1e-12)
    assert back.bodies[0].name == "floor"
    assert json.loads(path.read_text())["format"] == FORMAT


def test_file_is_checkable_without_the_planner(plan, tmp_path):
    """The stored wrenches and torques satisfy RNEA equilibrium for the stored q."""
    data = plan_to_dict(plan)
    s = data["states"][0]
    assert set(s["contacts"][0]) >= {
        "limb",
        "frame",
        "position",
        "rotation",
        "wrench",
        "limits",
        "f_max",
    }
    back = load_plan(save_plan(plan, tmp_path / "p.json"))
    st = back.states[0]
    assert check_state(back.robot, st.q, st.contacts, st.wrenches, st.tau).ok()


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda d: d.update(format="brlv-plan/9"), "format"),
        (lambda d: d["states"][0].pop("q"), "states[0].q"),
        (lambda d: d["states"][0]["q"].__setitem__(3, "x"), "states[0].q"),
        (
            lambda d: d["states"][0]["contacts"][0]["wrench"].__setitem__(2, 1e9),
            "states[0].brlv_max",
        ),
        (lambda d: d["states"][0]["contacts"][0].update(limb="tail"), "states[0].contacts[0]"),
        (lambda d: d["robot"].update(name="hrp2"), "robot"),
        (lambda d: d["scene"]["bodies"][0].update(size=[1, -1, 1]), "size"),
    ],
)
def test_malformed_files_name_the_field(plan, tmp_path, mutate, field):
    """A corrupted or hand-broken file raises PlanFormatError naming the file and the field."""
    d = plan_to_dict(plan)
    mutate(d)
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(d))
    with pytest.raises(PlanFormatError) as e:
        load_plan(p)
    assert field in str(e.value) and "bad.json" in str(e.value)


def test_failed_save_keeps_the_old_file(plan, tmp_path):
    """A plan that cannot be written (NaN) leaves an existing file untouched."""
    p = save_plan(plan, tmp_path / "p.json")
    before = p.read_bytes()
    s = plan.states[0]
    bad_q = np.array(s.q)
    bad_q[0] = np.nan
    broken = Plan(
        plan.robot,
        (
            RobotState(
                s.phase, None, bad_q, s.com, s.contacts, s.wrenches, s.tau, s.brlv, s.feasible
            ),
        ),
    )
    with pytest.raises(PlanFormatError, match="non-finite"):
        save_plan(broken, p)
    assert p.read_bytes() == before
    assert [f.name for f in tmp_path.iterdir()] == ["p.json"]  # no temporary left behind
