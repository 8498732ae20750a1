"""Tests of the rock wall's ``lean_deg`` option (a slab or an overhang)."""

from __future__ import annotations

import numpy as np
import pytest

from planner.exceptions import InvalidInput
from planner.geometry import rotation_about
from scenes import make_scene

BASE = np.array([0.5, 0.0, 0.0])  # a point of the wall's base line (default wall_distance)


def _rocks(scene):
    return [b for b in scene.bodies if b.name.startswith("rock")]


def _foot_box_corners(c, foot_box=(0.11, 0.12, 0.07, 0.16)) -> np.ndarray:
    toe, heel, half_w, h = foot_box
    box = np.array([[x, y, z] for x in (toe, -heel) for y in (-half_w, half_w) for z in (0, h)])
    return c.limb_position + box @ c.rotation.T


def test_leaned_wall_is_the_vertical_wall_rotated_about_its_base_line():
    """lean_deg = 20: the wall and the random rocks are the vertical wall's, rotated 20 deg
    about y through (0.5, 0, 0), top away from the robot; the footholds move with the wall
    but keep their orientation (level)."""
    vertical = make_scene("rock_wall", seed=0)
    leaned = make_scene("rock_wall", seed=0, lean_deg=20.0)
    R = rotation_about("y", np.radians(20.0))
    assert R[0, 2] > 0  # world z goes to +x: the top leans away from the robot (+x)
    wall_v = next(b for b in vertical.bodies if b.name == "wall")
    wall_l = next(b for b in leaned.bodies if b.name == "wall")
    np.testing.assert_allclose(wall_l.rotation, R, atol=1e-12)
    np.testing.assert_allclose(wall_l.position, BASE + R @ (wall_v.position - BASE), atol=1e-12)
    footholds = vertical.params["footholds"]
    for i, (rv, rl) in enumerate(zip(_rocks(vertical), _rocks(leaned), strict=True)):
        np.testing.assert_allclose(rl.position, BASE + R @ (rv.position - BASE), atol=1e-12)
        expected = rv.rotation if i < footholds else R @ rv.rotation
        np.testing.assert_allclose(rl.rotation, expected, atol=1e-12)


@pytest.mark.parametrize("lean", [20.0, -10.0])
def test_leaned_footholds_keep_the_toes_off_the_leaned_wall(lean):
    """Every foot candidate's box (Talos' sole hull, rounded up) is >= 2 cm in front of the
    leaned wall plane, and no candidate's normal points into that wall by more than 0.7."""
    scene = make_scene("rock_wall", seed=0, lean_deg=lean)
    m = rotation_about("y", np.radians(lean)) @ np.array([1.0, 0.0, 0.0])  # into the wall
    rocks = [c for c in scene.candidates if c.kind == "rock"]
    feet = [c for c in rocks if c.limb_kind == "foot"]
    assert len(feet) >= 20
    for c in feet:
        assert np.max((_foot_box_corners(c) - BASE) @ m) <= -0.02 + 1e-9, c.name
    assert max(float(c.normal @ m) for c in rocks) <= 0.7 + 1e-12


def test_vertical_wall_is_the_default_and_lean_is_bounded():
    """lean_deg 0 is the default (the same bodies), and |lean_deg| >= 60 is rejected."""
    a, b = make_scene("rock_wall", seed=2), make_scene("rock_wall", seed=2, lean_deg=0.0)
    for x, y in zip(a.bodies, b.bodies, strict=True):
        np.testing.assert_array_equal(x.position, y.position)
    for bad in (60.0, -75.0, float("nan")):
        with pytest.raises(InvalidInput):
            make_scene("rock_wall", seed=0, lean_deg=bad)
