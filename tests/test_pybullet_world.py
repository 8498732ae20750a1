"""Tests of the PyBullet world: agreement with Pinocchio, collision queries, rendering."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pybullet
import pytest

from planner.exceptions import FrameNotFound, InvalidInput, PlannerError
from planner.geometry import Box, Cylinder
from planner.pybullet_world import Camera, Proximity, PyBulletWorld, save_png
from planner.robot import load_robot

FK_TOL = 1e-6  # [m] and rotation-matrix entries
DIST_TOL = 3e-3  # [m], convex hulls vs analytic primitives


@pytest.fixture(scope="module")
def talos():
    return load_robot("talos")


@pytest.fixture(scope="module")
def talos_world(talos):
    with PyBulletWorld(talos) as world:
        yield world


def _random_configuration(robot, rng: np.random.Generator) -> np.ndarray:
    m = robot.model
    lo = np.maximum(m.lowerPositionLimit, -np.pi)
    hi = np.minimum(m.upperPositionLimit, np.pi)
    lo[:3], hi[:3] = -1.0, 1.0
    q = pin.randomConfiguration(m, lo, hi)
    q[:3] = rng.uniform(-1.0, 1.0, 3)
    quat = rng.normal(size=4)
    q[3:7] = quat / np.linalg.norm(quat)
    q[7:] = rng.uniform(lo[7:], hi[7:])
    return q


def _set_joint(robot, q: np.ndarray, name: str, value: float) -> None:
    q[robot.model.joints[robot.model.getJointId(name)].idx_q] = value


@pytest.mark.parametrize("name", ["talos", "g1"])
def test_link_poses_match_pinocchio(name):
    """Every URDF link's world pose equals Pinocchio's frame pose within 1e-6 on random q."""
    robot = load_robot(name)
    m, d = robot.model, robot.model.createData()
    rng = np.random.default_rng(7)
    with PyBulletWorld(robot) as world:
        links = [n for n in world.link_names if m.existFrame(n)]
        assert len(links) == len(world.link_names)
        for _ in range(4):
            q = _random_configuration(robot, rng)
            world.set_configuration(q)
            pin.framesForwardKinematics(m, d, q)
            for link in links:
                pos, rot = world.link_pose(link)
                oMf = d.oMf[m.getFrameId(link)]
                np.testing.assert_allclose(pos, oMf.translation, atol=FK_TOL, err_msg=link)
                np.testing.assert_allclose(rot, oMf.rotation, atol=FK_TOL, err_msg=link)


def test_render_shape_dtype_and_content(talos, talos_world):
    """A render is a non-uniform (H, W, 3) uint8 image that changes when q changes."""
    talos_world.set_configuration(talos.q_reference)
    camera = Camera(target=(0.0, 0.0, 0.9), distance=3.0)
    image = talos_world.render(160, 120, camera)
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.reshape(-1, 3).std(axis=0).max() > 10
    q = talos.q_reference.copy()
    _set_joint(talos, q, "arm_left_1_joint", 1.2)
    _set_joint(talos, q, "arm_left_4_joint", -1.5)
    q[0] += 0.3
    np.testing.assert_array_equal(talos_world.render(160, 120, camera), image)  # same q
    talos_world.set_configuration(q)
    changed = talos_world.render(160, 120, camera)
    assert np.count_nonzero(np.any(changed != image, axis=2)) > 100


def test_render_configurations_and_save_png(talos, tmp_path):
    """render_configurations gives one frame per q, and save_png writes a readable PNG."""
    import imageio.v3 as iio

    q2 = talos.q_reference.copy()
    q2[1] += 0.5
    with PyBulletWorld(talos, [Box([0.4, 0.4, 0.4], [0.6, 0.0, 0.2])]) as world:
        frames = world.render_configurations([talos.q_reference, q2], 64, 48)
    assert len(frames) == 2 and all(f.shape == (48, 64, 3) for f in frames)
    assert np.any(frames[0] != frames[1])
    path = save_png(tmp_path / "frame.png", frames[0])
    np.testing.assert_array_equal(iio.imread(path)[:, :, :3], frames[0])


def test_closest_distance_positive_far_and_negative_through_leg(talos):
    """The distance is positive to a far box and negative for a box through the leg."""
    far = Box([0.4, 0.4, 0.4], [2.0, 0.0, 0.5], name="far")
    with PyBulletWorld(talos, [far]) as world:
        assert world.closest_distance(talos.q_reference).distance == np.inf  # beyond 0.5 m
        prox = world.closest_distance(talos.q_reference, max_distance=3.0)
        assert 1.0 < prox.distance < 2.0 and prox.other == "far" and prox.body_index == 0
        knee, _ = world.link_pose("leg_left_4_link")
    through = Box([0.3, 0.3, 0.1], knee)
    with PyBulletWorld(talos, [far, through]) as world:
        prox = world.closest_distance(talos.q_reference)
        assert prox.distance < -0.02
        assert prox.link.startswith("leg_left") and prox.body_index == 1
        assert prox.other == "bodies[1]"


def test_closest_distance_agrees_with_analytic_geometry(talos):
    """Witness points lie at the reported distance per planner.geometry; gaps add one for one."""
    q = talos.q_reference
    feet = [talos.limb(n).parent_link for n in talos.feet]
    distances = []
    for gap in (0.02, 0.10):
        floor = Box([1.0, 1.0, 0.1], [0.0, 0.0, -0.05 - gap])
        post = Cylinder(0.05, 1.0, [0.1, 0.7 + gap, 0.9])  # vertical, beside the left arm
        for body in (floor, post):
            with PyBulletWorld(talos, [body]) as world:
                prox = world.closest_distance(q, max_distance=1.0)
                d_link, _ = body.signed_distance(prox.point_on_link)
                d_other, _ = body.signed_distance(prox.point_on_other)
                assert 0 < prox.distance < 0.5
                assert abs(d_link[0] - prox.distance) < DIST_TOL
                assert abs(d_other[0]) < DIST_TOL
                if body is floor:
                    assert prox.link in {"leg_left_6_link", "leg_right_6_link"}
                    distances.append(prox.distance)
                    # excluding the sole frames drops the feet's mesh links too
                    without_feet = world.closest_distance(q, max_distance=1.0, exclude_links=feet)
                    assert without_feet.distance > prox.distance + 0.02
    assert abs((distances[1] - distances[0]) - 0.08) < 1e-3


def test_self_collision_distance(talos, talos_world):
    """Self distance is positive at q_reference and negative when the legs cross."""
    ref = talos_world.self_collision_distance(talos.q_reference)
    assert ref.distance > 0
    q = talos.q_reference.copy()
    _set_joint(talos, q, "leg_left_2_joint", -0.5)
    _set_joint(talos, q, "leg_right_2_joint", 0.5)
    crossed = talos_world.self_collision_distance(q)
    assert crossed.distance < -0.05
    assert {crossed.link, crossed.other} == {"leg_left_3_link", "leg_right_3_link"}
    assert talos_world.self_collision_distance(q, exclude_links=["leg_left_3_link"]).distance > (
        crossed.distance
    )


def test_two_worlds_coexist(talos):
    """Two worlds run side by side, and closing one leaves the other working."""
    box = Box([0.2, 0.2, 0.2], [0.5, 0.0, 1.0])
    first = PyBulletWorld(talos, [box])
    second = PyBulletWorld(talos, [box])
    assert first.client != second.client
    expected = first.closest_distance(talos.q_reference)
    first.close()
    first.close()  # idempotent
    with pytest.raises(PlannerError, match="closed"):
        first.set_configuration(talos.q_reference)
    assert second.closest_distance(talos.q_reference).distance == pytest.approx(expected.distance)
    assert second.render(32, 24).shape == (24, 32, 3)
    second.close()


def test_bad_input_raises_clear_errors(talos, talos_world):
    """Wrong shapes, NaNs, non-unit quaternions and unknown links raise named errors."""
    with pytest.raises(InvalidInput, match="shape"):
        talos_world.set_configuration(np.zeros(5))
    q = talos.q_reference.copy()
    q[9] = np.nan
    with pytest.raises(InvalidInput, match="finite"):
        talos_world.set_configuration(q)
    q = talos.q_reference.copy()
    q[3:7] = [0.0, 0.0, 0.0, 2.0]
    with pytest.raises(InvalidInput, match="quaternion"):
        talos_world.closest_distance(q)
    with pytest.raises(FrameNotFound, match="valid frames"):
        talos_world.link_pose("no_such_link")
    with pytest.raises(FrameNotFound):
        talos_world.closest_distance(None, exclude_links=["no_such_link"])
    with pytest.raises(InvalidInput, match="Box or Cylinder"):
        PyBulletWorld(talos, ["not a body"])
    assert repr(Proximity(np.inf)) == "Proximity(inf)"


def test_base_state_is_the_root_link_frame_and_its_twist(talos):
    """base_state gives the root link frame (as link_pose) and its origin's velocity, which
    matches the finite difference of the origin over a short step without gravity."""
    rng = np.random.default_rng(3)
    with PyBulletWorld(talos, timestep=1e-5) as world:
        q = np.array(talos.q_reference)  # no self-contact: the links stay at rest
        q[:3] = rng.uniform(-1.0, 1.0, 3)
        q[3:7] = _random_configuration(talos, rng)[3:7]
        world.set_configuration(q)
        c = world.client
        pybullet.setGravity(0, 0, 0, physicsClientId=c)
        v0, w0 = [0.1, 0.2, -0.3], [0.5, -0.4, 0.8]
        pybullet.resetBaseVelocity(world.robot_id, v0, w0, physicsClientId=c)
        pos, R, v, w = world.base_state()
        pos_l, R_l = world.link_pose(world.link_names[0])
        np.testing.assert_allclose(pos, q[:3], atol=FK_TOL)
        np.testing.assert_allclose(pos, pos_l, atol=FK_TOL)
        np.testing.assert_allclose(R, R_l, atol=FK_TOL)
        np.testing.assert_allclose(w, w0, atol=1e-9)
        pybullet.stepSimulation(physicsClientId=c)
        pos1, R1, v1, w1 = world.base_state()  # the free joints exchange momentum: midpoint
        np.testing.assert_allclose((pos1 - pos) / 1e-5, (v + v1) / 2, atol=1e-3)
        np.testing.assert_allclose(pin.log3(R1 @ R.T) / 1e-5, (w + w1) / 2, atol=1e-3)


def test_self_collision_skips_the_srdf_disabled_pairs(talos, talos_world):
    """The simulation checks none of the link pairs the SRDF disables (as the planner), e.g.
    Talos's forearm and wrist F/T sensor, whose hulls overlap at some wrist angles."""
    from planner.collision import srdf_disabled_pairs

    disabled = srdf_disabled_pairs(talos)
    pairs = {frozenset(pr) for pr in talos_world.self_collision_pairs}
    assert pairs and not pairs & disabled
    assert frozenset(("arm_right_5_link", "wrist_right_ft_link")) in disabled
