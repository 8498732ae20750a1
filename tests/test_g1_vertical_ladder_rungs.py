"""The G1 on the vertical ladder with rung footholds whose CoP lies on the rung.

A rigid rung (a cylinder of radius 2 cm) touches a flat sole along one line, so the centre of
pressure of a foot standing on it can only lie on that line. The default footholds put the
sole centre ``foot_setback`` (5 cm) behind the rung with a 5 cm CoP half length around it:
measured on the G1 plan at 0.40 m, every loaded rung foothold's planned CoP was 40-100 mm
behind the rung (over air), PyBullet's contact points were on the rung line, and the robot
fell within 0.3-3 s of any segment with a foot on a rung (21 of 69 segments executed). With
the sole centred on the rung (``foot_setback = 0``) and a 5 mm ``rung_cop_half_length`` the
planned CoP stays on the rung.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_states_check

from planner.robot import load_robot
from planner.sequencer import SequencerConfig, plan
from scenes import make_scene

#: The realizable rung foothold: sole centre on the rung, CoP within 5 mm of it [m].
REALIZABLE = {"ladder_distance": 0.40, "foot_setback": 0.0, "rung_cop_half_length": 0.005}


@pytest.fixture(scope="module")
def g1_first_rung():
    """A plan to one rung spacing of CoM rise (both feet onto rungs 1-2, a few seconds)."""
    scene = make_scene("vertical_ladder", **REALIZABLE)
    robot = load_robot("g1", scene.planner["torque_scale"])
    cfg = SequencerConfig(max_time=300.0, goal_height=scene.params["rung_spacing"])
    return scene, plan(scene, robot, config=cfg)


def _cop_across_rung(scene, contact, wrench: np.ndarray) -> float:
    """Signed distance [m] of the planned CoP from the rung's contact line, along contact x
    (across the rung, in the contact plane), from the rung body's own geometry (world)."""
    rung = next(b for b in scene.bodies if b.name == contact.label.split("/")[0])
    R = contact.rotation
    f_z, n_x, n_y = wrench[2], wrench[3], wrench[4]
    cop = contact.position + R[:, :2] @ np.array([-n_y / f_z, n_x / f_z])  # world [m]
    line_point = rung.position + rung.radius * R[:, 2]  # the rung's top along the normal
    d = cop - line_point
    d = d - (d @ rung.axis) * rung.axis  # along the rung does not count
    return float(d @ R[:, 0])


def test_g1_climbs_onto_the_rungs_with_the_realizable_footholds(g1_first_rung):
    """The plan reaches the goal with both feet on rungs, every state passing check_state."""
    scene, res = g1_first_rung
    assert res.success, res.reason
    last = res.plan.states[-1]
    for foot in ("left_foot", "right_foot"):
        assert last.contact(foot).label.startswith("rung"), last.contact(foot).label
    assert_states_check(res.plan.robot, scene.bodies, res.plan.states)


def test_every_loaded_rung_foothold_has_its_cop_on_the_rung(g1_first_rung):
    """Every rung foothold carrying load has its planned CoP within rung_cop_half_length
    (5 mm) of the rung line, measured from the rung cylinder (the default footholds put it
    40-100 mm behind the rung)."""
    scene, res = g1_first_rung
    half = scene.params["rung_cop_half_length"]
    seen = 0
    for s in res.plan.states:
        for c, w in zip(s.contacts, s.wrenches, strict=True):
            if c.limb.endswith("foot") and c.label.startswith("rung") and w[2] > 1.0:
                assert abs(_cop_across_rung(scene, c, w)) <= half + 1e-6, (s, c.label, w)
                seen += 1
    assert seen >= 4, seen
