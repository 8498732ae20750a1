"""Properties of the scene data, the generators and the scene files."""

from __future__ import annotations

import copy
import dataclasses
import math
import os

import numpy as np
import pytest
import yaml

import scenes
from planner.exceptions import InvalidInput, LimbNotFound, SceneError
from planner.geometry import Box, Cylinder
from planner.robot import LIMBS
from scenes import SCENES, Scene, load_named, load_scene, make_scene, save_scene
from scenes import io as scene_io
from scenes.generate import stale_packaged_scenes


@pytest.fixture(scope="module", params=SCENES)
def scene(request) -> Scene:
    return make_scene(request.param)


@pytest.fixture(scope="module")
def ladder() -> Scene:
    return make_scene("step_ladder")


@pytest.fixture(scope="module")
def vladder() -> Scene:
    return make_scene("vertical_ladder")


def _angle_deg(a, b) -> float:
    return math.degrees(math.acos(np.clip(np.dot(a, b), -1.0, 1.0)))


# -- every scene -------------------------------------------------------------------------------
def test_public_api_is_importable():
    """Every name in ``scenes.__all__`` exists."""
    for name in scenes.__all__:
        assert hasattr(scenes, name)


def test_generator_output_validates(scene):
    """Every generator returns a scene that passes its own validation, with a start stance."""
    assert scene.validate() is scene
    assert "start" in scene.stances
    assert set(scene.planner) == {"alpha", "beta", "gamma", "torque_scale"}
    assert np.isclose(np.linalg.norm(scene.target_direction), 1.0)


def test_candidates_lie_on_their_body_surface(scene):
    """Each candidate is on its body's surface; contact z is the body's outward normal there."""
    for c in scene.candidates:
        body = scene.bodies[c.body]
        d, n = body.signed_distance(c.position[None])
        assert abs(d[0]) < 1e-6, c.name
        np.testing.assert_allclose(c.normal, n[0], atol=1e-6, err_msg=c.name)
        # the normal points out of the body: outside along +n, inside along -n
        out, _ = body.signed_distance((c.position + 1e-3 * c.normal)[None])
        inside, _ = body.signed_distance((c.position - 1e-3 * c.normal)[None])
        assert out[0] > 0 > inside[0], c.name


def test_contact_frames_are_proper_rotations(scene):
    """Contact frames are orthonormal, right-handed, with unit normals; arrays are read-only."""
    for c in scene.candidates:
        R = c.rotation
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
        assert np.linalg.det(R) > 0
        assert np.isclose(np.linalg.norm(c.normal), 1.0)
        assert not c.position.flags.writeable and not c.rotation.flags.writeable
        assert np.all(c.half_extents >= 0)


def test_candidate_limbs_are_known_and_of_one_kind(scene):
    """Limbs are valid names; a candidate serves hands only or feet only (F_cst differs)."""
    for c in scene.candidates:
        assert set(c.limbs) <= set(LIMBS)
        kinds = {limb.split("_")[1] for limb in c.limbs}
        assert len(kinds) == 1


def test_limits_use_the_papers_literal_f_cst(scene):
    """F_cst is the paper's 50 N (hands) or 500 N (feet) of normal force, unscaled."""
    for c in scene.candidates:
        expected = 50.0 if c.limb_kind == "hand" else 500.0
        np.testing.assert_array_equal(c.limits.f_cst, [0, 0, expected, 0, 0, 0])


def test_start_stance_stands_on_the_floor_at_the_origin(scene):
    """Start: both feet on the floor at (0, +-0.085, 0), soles up, facing +x; hands free."""
    start = scene.stance("start")
    assert set(start) == {"left_foot", "right_foot"}
    for limb, y in (("left_foot", 0.085), ("right_foot", -0.085)):
        c = start[limb]
        np.testing.assert_allclose(c.position, [0.0, y, 0.0], atol=1e-12)
        np.testing.assert_allclose(c.rotation, np.eye(3), atol=1e-12)


def test_start_feet_are_clear_of_every_other_body(scene):
    """Nothing but the floor touches the start footholds (5 cm around them)."""
    for c in scene.stance("start").values():
        for i, body in enumerate(scene.bodies):
            if i != c.body:
                d, _ = body.signed_distance(c.position[None])
                assert d[0] > 0.05, (c.name, body.name)


def test_params_rebuild_the_same_scene(scene):
    """``make_scene(name, **params)`` reproduces the scene: params are complete and plain."""
    again = make_scene(scene.name, **dict(scene.params))
    assert again == scene
    yaml.safe_dump(scene.to_dict())  # plain data only


def test_scene_fields_are_immutable(scene):
    """Stances and parameters cannot be modified in place."""
    with pytest.raises(TypeError):
        scene.stances["start"]["left_foot"] = "x"  # type: ignore[index]
    with pytest.raises(TypeError):
        scene.params["x"] = 1  # type: ignore[index]


def test_foot_candidates_point_forward():
    """Foot contact x points along +x (toward the climb) wherever the surface allows it."""
    for name in ("step_ladder", "vertical_ladder", "car_entry", "flat_floor"):
        for c in make_scene(name).candidates:
            if c.limb_kind == "foot":
                x = c.rotation[:, 0]
                assert x[0] > 0.9 and abs(x[1]) < 1e-12, c.name


# -- look-ups ----------------------------------------------------------------------------------
def test_unknown_candidate_lists_valid_names(ladder):
    """An unknown candidate name raises SceneError suggesting close valid names."""
    with pytest.raises(SceneError, match="step2/left"):
        ladder.candidate("step2/lefft")


def test_candidates_for_filters_by_limb(ladder):
    """``candidates_for`` returns exactly the candidates that allow the limb."""
    for limb in LIMBS:
        got = ladder.candidates_for(limb)
        assert got and all(limb in c.limbs for c in got)
        assert len(got) == sum(limb in c.limbs for c in ladder.candidates)
    with pytest.raises(LimbNotFound):
        ladder.candidates_for("tail")


def test_unknown_stance_raises(ladder):
    """An unknown stance raises SceneError listing the stances."""
    with pytest.raises(SceneError, match="balance"):
        ladder.stance("sitting")


# -- step ladder -------------------------------------------------------------------------------
def _treads(scene: Scene) -> list[Box]:
    return [b for b in scene.bodies if b.name.startswith("step")]


@pytest.mark.parametrize(
    "rises", [(0.2,) * 6, (0.2, 0.2, 0.2, 0.21, 0.27, 0.27)], ids=["paper", "authors"]
)
def test_step_ladder_treads_follow_slope_and_rises(rises):
    """Tread tops rise by ``rises``; their front edges lie on a 70 deg line."""
    scene = make_scene("step_ladder", rises=rises)
    treads = _treads(scene)
    assert len(treads) == len(rises)
    tops = [t.position[2] + t.size[2] / 2 for t in treads]
    fronts = [t.position[0] - t.size[0] / 2 for t in treads]
    np.testing.assert_allclose(np.diff([0.0, *tops]), rises, atol=1e-12)
    base = scene.params["base_distance"]
    for x, z in zip([base, *fronts], [0.0, *tops], strict=True):
        if z > 0:
            assert math.degrees(math.atan2(z, x - base)) == pytest.approx(70.0, abs=1e-9)


def test_step_ladder_first_tread_is_a_step_away(ladder):
    """The ladder base is 0.3-0.4 m in front of the toes (sole half length 0.105 m)."""
    toes = 0.105
    assert 0.3 <= ladder.params["base_distance"] - toes <= 0.4
    first = ladder.candidate("step1/right")
    assert first.position[2] == pytest.approx(0.2)
    assert np.linalg.norm(first.position[:2] - [0.0, -0.085]) < 0.6


def test_step_ladder_rails_are_outside_the_body_along_the_slope(ladder):
    """Two rails of radius ~0.02 m run along the 70 deg slope at 0.3-0.35 m from the centre."""
    rails = [b for b in ladder.bodies if b.name.startswith("rail")]
    assert len(rails) == 2
    for r in rails:
        assert isinstance(r, Cylinder) and r.radius == pytest.approx(0.02)
        assert 0.3 <= abs(r.position[1]) <= 0.35
        assert _angle_deg(r.axis, [1, 0, 0]) == pytest.approx(70.0)


def test_step_ladder_rail_grasps_every_10cm_with_x_along_the_rail(ladder):
    """Rail grasps are ~0.1 m apart, contact x along the rail, z perpendicular toward the robot."""
    for side in ("left", "right"):
        cands = [c for c in ladder.candidates if c.name.startswith(f"rail_{side}/")]
        assert len(cands) >= 10
        gaps = np.linalg.norm(np.diff([c.position for c in cands], axis=0), axis=1)
        assert np.all((gaps > 0.09) & (gaps < 0.12))
        rail = ladder.bodies[cands[0].body]
        for c in cands:
            assert abs(abs(c.rotation[:, 0] @ rail.axis) - 1) < 1e-12
            assert abs(c.normal @ rail.axis) < 1e-12 and c.normal[0] < 0
            assert c.limbs == (f"{side}_hand",)


def test_step_ladder_balance_stance(ladder):
    """Balance (paper Figs. 3-4): both hands on the rails, right foot on the first tread."""
    stance = ladder.stance("balance")
    assert set(stance) == {"right_hand", "left_hand", "right_foot"}
    assert stance["right_foot"].name == "step1/right"
    foot = stance["right_foot"].position
    for limb in ("right_hand", "left_hand"):
        c = stance[limb]
        assert c.kind == "rail"
        height = c.position[2] - foot[2]
        assert 0.9 <= height <= 1.3  # about shoulder height or a bit lower on that tread
        assert np.linalg.norm(c.position[[0, 2]] - foot[[0, 2]]) < 1.3
    assert stance["right_hand"].position[1] < 0 < stance["left_hand"].position[1]


def test_step_ladder_hands_use_paper_limits(ladder):
    """Step ladder TFM (Fig. 3): mu 0.3, mu_z 0.1, l 0.05 (tread footholds: l_x clipped to the
    tread, see below); hands F0 (50 50 50 10 10 10)."""
    for c in ladder.candidates:
        lim = c.limits
        l_x = 0.035 if c.kind == "step" and c.limb_kind == "foot" else 0.05
        assert (lim.mu_xy, lim.mu_z, lim.l_x, lim.l_y) == (0.3, 0.1, l_x, 0.05)
        f0 = [50, 50, 50, 10, 10, 10] if c.limb_kind == "hand" else [0] * 6
        np.testing.assert_array_equal(lim.f0, f0)
    assert dict(ladder.planner) == {"alpha": 1.4, "beta": 1.0, "gamma": 1.0, "torque_scale": 0.4}
    assert dict(ladder.goal) == {"height": pytest.approx(0.4)}


def test_step_ladder_foot_cop_range_lies_on_the_tread(ladder):
    """Every CoP a tread foothold allows (contact x within +-l_x, y within +-l_y of the
    foothold) lies on the tread's top face: with l_x = 5 cm the planner put CoPs 1.5 cm off
    the tread and PyBullet's Talos fell holding such poses."""
    feet = [c for c in ladder.candidates if c.kind == "step" and c.limb_kind == "foot"]
    assert len(feet) == 2 * sum(1 for b in ladder.bodies if b.name.startswith("step"))
    for c in feet:
        tread = next(b for b in ladder.bodies if b.name == c.name.split("/")[0])
        lo = tread.position - np.asarray(tread.size) / 2
        hi = tread.position + np.asarray(tread.size) / 2
        R = np.asarray(c.rotation)
        for sx in (-1, 1):
            for sy in (-1, 1):
                p = c.position + R @ [sx * c.limits.l_x, sy * c.limits.l_y, 0.0]
                assert np.all(p[:2] >= lo[:2] - 1e-9) and np.all(p[:2] <= hi[:2] + 1e-9), c.name
                assert p[2] == pytest.approx(hi[2])


# -- vertical ladder ---------------------------------------------------------------------------
def test_vertical_ladder_every_rung_has_three_foot_variants(vladder):
    """Each rung and foot has variants a (vertical), b (15 deg toward the robot), c (away)."""
    rungs = [b for b in vladder.bodies if b.name.startswith("rung")]
    assert len(rungs) == 20
    np.testing.assert_allclose([r.position[2] for r in rungs], 0.2 * np.arange(1, 21))
    for k in range(1, 21):
        for side in ("left", "right"):
            a, b, c = (vladder.candidate(f"rung{k}/{side}/{v}") for v in "abc")
            assert (a.variant, b.variant, c.variant) == ("a", "b", "c")
            np.testing.assert_allclose(a.normal, [0, 0, 1], atol=1e-12)
            assert _angle_deg(a.normal, b.normal) == pytest.approx(15.0)
            assert _angle_deg(a.normal, c.normal) == pytest.approx(15.0)
            assert b.normal[0] < 0 < c.normal[0]  # the robot is on the -x side
            assert abs(b.normal[1]) < 1e-12 and abs(c.normal[1]) < 1e-12
            assert a.limbs == (f"{side}_foot",)


def test_vertical_ladder_footholds_put_the_rung_under_the_ball_of_the_foot(vladder):
    """Foothold contact points lie on the rung; the sole centre (limb_position) sits
    foot_setback behind it along contact x (toward the robot), in the plane tangent to the
    rung, so the rung line is inside the CoP region (l_x) and the contact state uses it."""
    from planner.contact import contact_from_candidate

    setback = vladder.params["foot_setback"]
    assert 0 < setback <= vladder.candidate("rung1/left/a").limits.l_x
    for v in "abc":
        c = vladder.candidate(f"rung3/right/{v}")
        np.testing.assert_allclose(c.limb_offset, [-setback, 0.0])
        d = c.limb_position - c.position
        assert np.linalg.norm(d) == pytest.approx(setback)
        assert d @ c.normal == pytest.approx(0.0, abs=1e-12)  # in the tangent plane
        assert d[0] < 0  # toward the robot (-x)
        cs = contact_from_candidate("right_foot", c, 90.0)
        np.testing.assert_allclose(cs.position, c.limb_position)
    hand = vladder.candidate("rung3/right_hand/h")
    np.testing.assert_allclose(hand.limb_position, hand.position)


def test_vertical_ladder_rejects_a_setback_beyond_the_cop_region():
    """The rung must stay under the CoP region: foot_setback <= contact_half_size."""
    with pytest.raises(InvalidInput, match="foot_setback"):
        make_scene("vertical_ladder", foot_setback=0.06)


def test_vertical_ladder_rung_cop_half_length_defaults_to_the_square_patch(vladder):
    """Without ``rung_cop_half_length`` every foothold's TFM limits are the floor's (l_x =
    l_y = contact_half_size), as before the option existed."""
    floor = vladder.candidate("floor/left/0").limits
    for k in (1, 7, 20):
        for v in "abc":
            lim = vladder.candidate(f"rung{k}/right/{v}").limits
            assert lim.to_dict() == floor.to_dict()
            assert lim.l_x == lim.l_y == vladder.params["contact_half_size"]


def test_vertical_ladder_rung_cop_half_length_narrows_only_the_rung_footholds():
    """The realizable rung foothold: sole centred on the rung (foot_setback 0), CoP within
    5 mm of it across the rung (contact x); l_y, the floor and the hands keep the patch."""
    sc = make_scene("vertical_ladder", foot_setback=0.0, rung_cop_half_length=0.005)
    ref = make_scene("vertical_ladder")
    for k in (1, 5):
        for side in ("left", "right"):
            for v in "abc":
                c = sc.candidate(f"rung{k}/{side}/{v}")
                assert c.limits.l_x == pytest.approx(0.005)
                assert c.limits.l_y == pytest.approx(0.05)
                np.testing.assert_allclose(c.limb_position, c.position)  # on the rung
                C, d = c.limits.inequalities()
                for cop_x, inside in ((0.0045, True), (-0.0045, True), (0.0055, False)):
                    w = np.array([0.0, 0.0, 100.0, 0.0, -cop_x * 100.0, 0.0])  # CoP [m]
                    assert bool(np.all(C @ w <= d + 1e-12)) is inside, (c.name, cop_x)
    for name in ("floor/left/0", "rung5/right_hand/h"):
        assert sc.candidate(name).limits.to_dict() == ref.candidate(name).limits.to_dict()


@pytest.mark.parametrize(
    ("params", "field"),
    [
        ({"foot_setback": 0.02, "rung_cop_half_length": 0.01}, "foot_setback"),
        ({"foot_setback": 0.0, "rung_cop_half_length": 0.0}, "rung_cop_half_length"),
        ({"foot_setback": 0.0, "rung_cop_half_length": -0.01}, "rung_cop_half_length"),
        ({"foot_setback": 0.0, "rung_cop_half_length": float("inf")}, "rung_cop_half_length"),
        ({"foot_setback": 0.0, "rung_cop_half_length": True}, "rung_cop_half_length"),
    ],
)
def test_vertical_ladder_rejects_a_rung_outside_the_rung_cop_region(params, field):
    """The rung must lie inside the rung footholds' CoP region (foot_setback <=
    rung_cop_half_length), which must be positive and finite: errors name the field."""
    with pytest.raises(InvalidInput, match=field):
        make_scene("vertical_ladder", **params)


def test_vertical_ladder_hand_grasps_on_rungs(vladder):
    """Rung grasps: on the rung surface, contact x along the rung, z toward the robot."""
    grasps = [c for c in vladder.candidates if "_hand/" in c.name]
    assert len(grasps) == 20 * 2 * 3
    for c in grasps:
        rung = vladder.bodies[c.body]
        assert rung.name.startswith("rung")
        assert abs(abs(c.rotation[:, 0] @ rung.axis) - 1) < 1e-12
        assert c.normal[0] < 0
        np.testing.assert_array_equal(c.limits.f0, [50, 50, 50, 10, 10, 10])
    assert vladder.planner["torque_scale"] == 0.7


# -- rock wall ---------------------------------------------------------------------------------
def _rocks(scene: Scene) -> list[Box]:
    return [b for b in scene.bodies if b.name.startswith("rock")]


def test_rock_wall_defaults_follow_the_paper():
    """150 cubes of 0.10-0.20 m over a 1.5 x 3.0 m wall; mu = 1, l = 0.10, F0 = 0; goal 1.5 m
    (a foot's CoP region is that square clipped to the part of the face under the sole)."""
    scene = make_scene("rock_wall")
    rocks = _rocks(scene)
    assert len(rocks) == 150 and scene.seed == 0
    sizes = np.array([r.size for r in rocks])
    assert np.all(sizes[:, :1] == sizes) and np.all((sizes >= 0.10) & (sizes <= 0.20))
    wall = next(b for b in scene.bodies if b.name == "wall")
    np.testing.assert_allclose(wall.size[1:], [1.5, 3.0])
    assert 0.4 <= wall.position[0] - wall.size[0] / 2 <= 0.5  # wall face, from the origin
    rock_cands = [c for c in scene.candidates if c.kind == "rock"]
    assert len(rock_cands) > 150
    for c in rock_cands:
        lim = c.limits
        assert (lim.mu_xy, lim.mu_z) == (1.0, 1.0)
        if c.limb_kind == "hand":
            assert (lim.l_x, lim.l_y) == (0.1, 0.1)
        else:
            assert 0.03 <= lim.l_x <= 0.1 and 0.03 <= lim.l_y <= 0.1
        assert not np.any(lim.f0)
    assert dict(scene.planner) == {"alpha": 1.5, "beta": 10.0, "gamma": 1.0, "torque_scale": 0.7}
    assert scene.goal["height"] == 1.5


def test_rock_wall_is_seeded():
    """Same seed, same wall (exactly); different seeds, different walls."""
    a, b = make_scene("rock_wall", seed=7), make_scene("rock_wall", seed=7)
    assert a == b
    c = make_scene("rock_wall", seed=8)
    assert a != c
    assert not np.allclose([r.position for r in _rocks(a)], [r.position for r in _rocks(c)])


@pytest.mark.parametrize("seed", [-1, 2.0, True, "3"])
def test_rock_wall_names_a_bad_seed(seed):
    """A negative seed (numpy's ``ValueError`` from inside the generator before) or one that
    is not an integer raises InvalidInput naming ``seed``."""
    from planner.exceptions import InvalidInput

    with pytest.raises(InvalidInput) as info:
        make_scene("rock_wall", seed=seed)
    assert info.value.field in ("seed", "rock_wall.seed")


def test_rock_wall_count_and_size_parameters_are_respected():
    """``n_rocks`` cubes, the first ``footholds`` with edges within ``foothold_size``, the
    others within ``size_range``, all partly embedded in the wall."""
    scene = make_scene(
        "rock_wall", seed=3, n_rocks=40, size_range=(0.12, 0.14), footholds=6,
        foothold_size=(0.17, 0.18),
    )  # fmt: skip
    rocks = _rocks(scene)
    assert len(rocks) == 40
    wall = next(b for b in scene.bodies if b.name == "wall")
    for i, r in enumerate(rocks):
        lo, hi = (0.17, 0.18) if i < 6 else (0.12, 0.14)
        assert lo <= r.size[0] <= hi
        corners = (
            r.position
            + (np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T * r.size / 2) @ r.rotation.T
        )
        d, _ = wall.signed_distance(corners)
        assert d.min() < 0 < d.max()  # partly embedded, partly exposed


def test_rock_faces_are_exposed():
    """Rock face candidates are outside every other body and do not face into the wall."""
    scene = make_scene("rock_wall", seed=1)
    rock = [c for c in scene.candidates if c.kind == "rock"]
    points = np.array([c.position for c in rock])
    own = np.array([c.body for c in rock])
    assert np.all(np.array([c.normal[0] for c in rock]) <= 0.7)
    for i, body in enumerate(scene.bodies):
        d, _ = body.signed_distance(points)
        assert np.all(d[own != i] > 0), body.name
    names = {c.name for c in scene.candidates}
    faces = {n.rsplit("/", 1)[0] for n in names if n.startswith("rock")}
    for face in faces:  # hands get every face, feet a subset
        assert f"{face}/hand" in names


def _foot_box_corners(c, foot_box=(0.11, 0.12, 0.07, 0.16)) -> np.ndarray:
    toe, heel, half_w, h = foot_box
    box = np.array([[x, y, z] for x in (toe, -heel) for y in (-half_w, half_w) for z in (0, h)])
    return c.limb_position + box @ c.rotation.T


@pytest.mark.parametrize("seed", [0, 5])
def test_rock_footholds_keep_the_toes_off_the_wall_and_the_sole_on_the_rock(seed):
    """Every rock foot candidate: the foot's box (Talos' sole hull, rounded up) is >= 2 cm in
    front of the wall, its CoP rectangle lies on the rock face, and the sole centre is outside
    every other body; a limb offset sets the sole back from the face centre, never forward."""
    scene = make_scene("rock_wall", seed=seed)
    wall = next(b for b in scene.bodies if b.name == "wall")
    wall_x = wall.position[0] - wall.size[0] / 2
    feet = [c for c in scene.candidates if c.kind == "rock" and c.limb_kind == "foot"]
    assert feet
    for c in feet:
        assert np.max(_foot_box_corners(c)[:, 0]) <= wall_x - 0.02 + 1e-9, c.name
        assert c.limb_position[0] <= c.position[0] + 1e-12, c.name  # set back, not forward
        lx, ly = c.limits.l_x, c.limits.l_y
        cop = np.array([[a * lx, b * ly] for a in (-1, 1) for b in (-1, 1)])
        corners = c.limb_position + cop @ c.rotation[:, :2].T
        d, _ = scene.bodies[c.body].signed_distance(corners)
        assert np.all(np.abs(d) < 1e-9), c.name  # on the face's plane, inside the face
        for i, body in enumerate(scene.bodies):
            if i != c.body:
                assert body.signed_distance(c.limb_position)[0][0] > 0, (c.name, body.name)


def test_rock_walls_have_footholds_up_the_climb():
    """Seeds 0-9: on each wall, >= 8 foot candidates within 45 deg of level and approachable
    (10 cm above the sole free), on both sides, at least one within a standing knee's height
    (0.40 m) and one above 1.5 m."""
    for seed in range(10):
        scene = make_scene("rock_wall", seed=seed)
        holds = []
        for c in scene.candidates:
            if c.kind != "rock" or c.limb_kind != "foot" or c.normal[2] < math.cos(math.pi / 4):
                continue
            up = c.limb_position + np.outer([0.025, 0.05, 0.075, 0.1], c.normal)
            if all(np.all(b.signed_distance(up)[0] >= 0) for b in scene.bodies):
                holds.append(c.limb_position)
        holds = np.array(holds)
        assert len(holds) >= 8, seed
        assert np.any(holds[:, 1] > 0) and np.any(holds[:, 1] < 0), seed
        assert holds[:, 2].min() <= 0.40 and holds[:, 2].max() >= 1.5, seed


def _rocks_above(rocks, hold, space=(0.3, 0.15, 0.7), wall_x=0.5) -> int:
    """Rocks whose bounding box reaches into ``space`` (depth from the wall, half width,
    height) above ``hold``'s top, from 5 cm below it."""
    top = hold.position[2] + hold.size[0] / 2 * np.abs(hold.rotation[2]).sum()
    lo = np.array([wall_x - space[0], hold.position[1] - space[1], top - 0.05])
    hi = np.array([wall_x, hold.position[1] + space[1], top + space[2]])
    n = 0
    for r in rocks:
        if r is hold:
            continue
        ext = r.size[0] / 2 * np.abs(r.rotation).sum(axis=1)
        n += bool(np.all((r.position > lo - ext) & (r.position < hi + ext)))
    return n


def test_rock_wall_leaves_the_stepping_leg_room_above_the_low_footholds():
    """Seeds 0-9: at most 3 rocks reach into the 0.7 m x 0.3 m space a stepping leg's
    thigh and shin need above each of the four lowest footholds (the former 0.45 m x 0.10 m
    keep-out over a 0.9 m band left up to 16 there, the same-side foothold 0.2-0.3 m above
    among them, and the first foot move found no collision-free reach)."""
    for seed in range(10):
        rocks = _rocks(make_scene("rock_wall", seed=seed))
        counts = [_rocks_above(rocks, rocks[i]) for i in range(4)]
        assert max(counts) <= 3, (seed, counts)


# -- car entry ---------------------------------------------------------------------------------
def test_car_entry_geometry_and_goal():
    """A 0.30 m sill, a car floor, a seat and a bar at 1.4 m; goal: both feet on the car floor."""
    scene = make_scene("car_entry")
    sill = scene.candidate("sill/left")
    assert sill.position[2] == pytest.approx(0.30)
    bar = next(b for b in scene.bodies if b.name == "bar")
    assert bar.position[2] == pytest.approx(1.4)
    kinds = {c.kind for c in scene.candidates}
    assert {"floor", "sill", "car_floor", "seat", "bar"} <= kinds
    goal = scene.stance("goal")
    assert {c.kind for c in goal.values()} == {"car_floor"}
    assert list(scene.goal["feet_on_kind"]) == ["car_floor"]
    for c in scene.candidates:
        if c.kind == "bar":
            assert abs(abs(c.rotation[:, 0] @ bar.axis) - 1) < 1e-12 and c.normal[0] < 0


# -- files -------------------------------------------------------------------------------------
def test_save_load_round_trip(scene, tmp_path):
    """Saving then loading gives an equal scene (floats exactly)."""
    path = save_scene(scene, tmp_path / f"{scene.name}.yaml")
    assert load_scene(path) == scene
    assert Scene.from_dict(scene.to_dict()) == scene


def test_packaged_files_match_the_generators():
    """The shipped ``scenes/<name>.yaml`` equal the generators' output (they cannot drift)."""
    assert stale_packaged_scenes() == []


def test_load_named_rejects_unknown_names():
    """``load_named`` of an unknown scene raises SceneError listing the packaged scenes."""
    with pytest.raises(SceneError, match="step_ladder"):
        load_named("moon_base")


def _set(data, dotted, value):
    """Set (or with value=KeyError, delete) the field at a dotted path like ``a[2].b``."""
    keys = []
    for part in dotted.split("."):
        name, *idx = part.replace("]", "").split("[")
        keys += [name, *map(int, idx)] if name else list(map(int, idx))
    node = data
    for k in keys[:-1]:
        node = node[k]
    if value is KeyError:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value


MALFORMED = [
    # (dotted field to change, new value or KeyError to delete, field expected in the error)
    ("candidates[0].position", KeyError, "candidates[0].position"),
    ("bodies[1].size", "big", "bodies[1].size"),
    ("bodies[3].size", [-0.14, 0.6, 0.03], "bodies[3].size"),
    ("candidates[2].position[0]", float("nan"), "candidates[2].position"),
    ("candidates[5].limbs", ["left_paw"], "candidates[5].limbs"),
    ("candidates[4].position[2]", 0.5, "candidates[4].position"),
    ("candidates[4].rotation[0][0]", -1.0, "candidates[4].rotation"),
    ("candidates[4].body", 99, "candidates[4].body"),
    ("candidates[4].limits", "paw", "candidates[4].limits"),
    ("stances.balance.right_foot", "step9/right", "stances.balance.right_foot"),
    ("stances.balance.right_foot", "step1/left", "stances.balance.right_foot"),
    ("stances.start.tail", "floor/left/0", "stances.start.tail"),
    ("limits.hand.mu_xy", -0.3, "limits.hand.mu_xy"),
    ("limits.foot.bilateral", "yes", "limits.foot.bilateral"),
    ("planner.arm_alignment", -5.0, "planner.arm_alignment"),
    ("bodies[2].shape", "sphere", "bodies[2].shape"),
    ("bodies", {"a": 1}, "bodies"),
    ("target_direction", [0.0, 0.0, 2.0], "target_direction"),
    ("colour", "red", "colour"),
    ("name", KeyError, "name"),
]


@pytest.mark.parametrize(("field", "value", "expected"), MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_file_names_file_and_field(ladder, tmp_path, field, value, expected):
    """A malformed file raises SceneError naming the file and the dotted field."""
    data = copy.deepcopy(ladder.to_dict())
    _set(data, field, value)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(SceneError) as info:
        load_scene(path)
    err = info.value
    assert err.path == str(path) and str(path) in str(err)
    assert err.field.startswith(expected), err.field
    assert expected in str(err)


@pytest.mark.parametrize(
    "text", ["- just\n- a list\n", "name: [unclosed\n", "", "key: !!python/object:os.system {}\n"]
)
def test_non_scene_yaml_raises_scene_error(tmp_path, text):
    """Files that are not scene mappings (or not safe YAML) raise SceneError naming the file."""
    path = tmp_path / "junk.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert info.value.path == str(path)


def test_failed_save_leaves_the_old_file_intact(ladder, tmp_path, monkeypatch):
    """A save that fails (while writing or renaming) leaves the old file and no temp file."""
    path = tmp_path / "scene.yaml"
    save_scene(make_scene("flat_floor"), path)
    before = path.read_bytes()

    def boom(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(scene_io.os, "replace", boom)
    with pytest.raises(OSError, match="disk full"):
        save_scene(ladder, path)
    monkeypatch.undo()
    monkeypatch.setattr(scene_io, "dump_scene", boom)
    with pytest.raises(OSError, match="disk full"):
        save_scene(ladder, path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["scene.yaml"]


def test_invalid_scene_is_not_saved(ladder, tmp_path):
    """Saving a scene that fails validation raises SceneError and writes nothing."""
    bad = Scene(
        name="bad",
        bodies=ladder.bodies,
        candidates=ladder.candidates,
        stances={"start": {"left_foot": "nowhere"}},
    )
    path = tmp_path / "bad.yaml"
    with pytest.raises(SceneError, match=r"stances\.start\.left_foot"):
        save_scene(bad, path)
    assert not path.exists()


def test_validate_rejects_duplicate_names_and_off_surface_candidates(ladder):
    """In-memory scenes are validated too: duplicate names, candidates off their body."""
    dup = Scene(
        name="dup",
        bodies=ladder.bodies,
        candidates=(*ladder.candidates, ladder.candidates[0]),
        stances=ladder.stances,
    )
    with pytest.raises(SceneError, match="already used"):
        dup.validate()
    c = ladder.candidates[3]
    moved = dataclasses.replace(c, position=c.position + np.array([0.0, 0.0, 0.01]))
    off = Scene(
        name="off",
        bodies=ladder.bodies,
        candidates=(*ladder.candidates[:3], moved, *ladder.candidates[4:]),
        stances=ladder.stances,
    )
    with pytest.raises(SceneError, match=r"candidates\[3\]\.position"):
        off.validate()


def test_scene_arm_alignment_reaches_the_default_selector(ladder):
    """A scene's optional ``planner.arm_alignment`` is the greedy selector's delta; without it
    delta is 0 (Eq. 8 as in the paper)."""
    from dataclasses import replace

    from planner.sequencer import default_selector

    assert default_selector(ladder).arm_alignment == 0.0
    tuned = replace(ladder, planner={**ladder.planner, "arm_alignment": 5.0})
    assert default_selector(tuned).arm_alignment == 5.0
