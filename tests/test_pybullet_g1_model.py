"""PyBullet's copy of G1 matches the planner's model: its mass, and soles that are flat."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p
import pytest

from planner.geometry import Box
from planner.pybullet_world import PyBulletWorld, massless_inertials, sole_box_urdf
from planner.robot import load_robot


def _pybullet_mass(world: PyBulletWorld) -> float:
    c, rid = world.client, world.robot_id
    n = p.getNumJoints(rid, physicsClientId=c)
    return sum(p.getDynamicsInfo(rid, i, physicsClientId=c)[0] for i in range(-1, n))


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_pybullet_mass_equals_pinocchio_mass(name):
    """The simulated robot weighs what Pinocchio's model weighs (G1: no 1 kg sensor links)."""
    robot = load_robot(name)
    with PyBulletWorld(robot) as world:
        assert _pybullet_mass(world) == pytest.approx(robot.mass, abs=0.05)


def test_massless_inertials_leaves_talos_unchanged(talos):
    """Talos's URDF has an inertial on every link: the text is returned unchanged."""
    text = Path(talos.urdf_path).read_text()
    assert massless_inertials(text) == text


def test_sole_box_spans_g1_corner_spheres(g1):
    """G1's four sole spheres become one box over their hull; Talos's mesh feet are kept."""
    text = Path(g1.urdf_path).read_text()
    new = sole_box_urdf(text, "left_ankle_roll_link")
    link = new[new.index('<link name="left_ankle_roll_link"') :]
    link = link[: link.index("</link>")]
    assert link.count("<collision>") == 1 and "<sphere" not in link
    assert 'xyz="0.035 0 -0.03"' in link and 'size="0.18 0.07 0.01"' in link
    talos = load_robot("talos")
    t_text = Path(talos.urdf_path).read_text()
    for lb in talos.limbs.values():
        assert sole_box_urdf(t_text, lb.parent_link) == t_text


@pytest.mark.parametrize("boxes", [True, False])
def test_g1_sole_touches_a_tread_edge_under_its_middle(g1, boxes):
    """A G1 foot whose heel overhangs a tread's edge touches it along the sole's middle (box
    soles), not only at the toe spheres 8.5 cm ahead of the contact frame (URDF spheres)."""
    q = np.array(g1.q_reference)
    data = g1.model.createData()
    pin.framesForwardKinematics(g1.model, data, q)
    lb = g1.limb("left_foot")
    sole = data.oMf[lb.frame_id].translation  # contact frame (sole centre), world
    edge_x = sole[0] - 0.035  # the tread's front edge 3.5 cm behind it, as on the ladder
    tread = Box(size=(0.14, 0.4, 0.03), position=(edge_x + 0.07, sole[1], sole[2] - 0.015))
    with PyBulletWorld(g1, [tread], sole_boxes=boxes) as world:
        world.set_configuration(q)
        link = world.link_names.index(lb.parent_link) - 1
        pts = p.getClosestPoints(
            world.robot_id, world.body_ids[0], 0.002, linkIndexA=link,
            physicsClientId=world.client,
        )  # fmt: skip
    xs = np.array([pt[5][0] for pt in pts]) - sole[0]  # on the foot, along x from the frame
    assert len(xs) > 0
    if boxes:
        assert xs.min() < 0.0  # the sole rests on the edge, behind the contact frame
    else:
        assert xs.min() > 0.08  # only the toe spheres
