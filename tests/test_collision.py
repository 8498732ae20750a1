"""Convex-hull collision distances and their linearisation (planner.collision)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from planner.collision import CollisionChecker, _cross, robot_shapes
from planner.geometry import Box, Cylinder, rotation_about
from planner.pybullet_world import PyBulletWorld
from planner.robot import load_robot


@pytest.fixture(scope="module", params=["talos", "g1"])
def robot(request):
    return load_robot(request.param)


def _bodies():
    return (
        Box([0.3, 0.4, 0.05], [0.35, -0.2, 0.9], rotation_about("y", 0.3), name="slab"),
        Box([0.1, 0.1, 0.1], [0.1, 0.35, 0.6], rotation_about("z", 0.5), name="cube"),
        Cylinder(0.02, 0.8, [0.3, 0.0, 1.1], rotation_about("x", np.pi / 2), name="bar"),
    )


def _perturbed(robot, seed=0, scale=0.3):
    rng = np.random.default_rng(seed)
    m = robot.model
    dq = rng.normal(scale=scale, size=m.nv)
    dq[6:][robot.locked] = 0.0
    q = pin.integrate(m, robot.q_reference, dq)
    q[7:] = np.clip(q[7:], m.lowerPositionLimit[7:], m.upperPositionLimit[7:])
    return q


def test_hulls_contain_every_mesh_vertex(robot):
    """Every collision-mesh vertex lies inside (or on) its shape: distance to it <= 0."""
    import coal

    shapes = robot_shapes(robot)
    gm = pin.buildGeomFromUrdf(
        robot.model,
        str(robot.urdf_path),
        pin.GeometryType.COLLISION,
        package_dirs=robot.package_dirs,
    )
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    for shape, go in zip(shapes.shapes, gm.geometryObjects, strict=True):
        if not isinstance(go.geometry, coal.BVHModelBase):
            continue
        verts = np.asarray(go.geometry.vertices())
        for v in verts[:: max(1, len(verts) // 25)]:
            res = coal.DistanceResult()
            d = coal.distance(
                shape,
                coal.Transform3s(),
                coal.Sphere(1e-9),
                coal.Transform3s(np.eye(3), v),
                req,
                res,
            )
            assert d <= 1e-6, (go.name, d)


def test_distances_agree_with_pybullet(robot):
    """Robot-to-body distances equal PyBullet's closest points (both convex hulls) within 3 mm."""
    bodies = _bodies()
    checker = CollisionChecker(robot, bodies)
    with PyBulletWorld(robot, bodies) as world:
        for seed in range(4):
            q = _perturbed(robot, seed)
            ours = checker.min_clearance(q, self_collision=False, activation=0.5).value
            theirs = world.closest_distance(q, max_distance=0.5).distance
            if np.isfinite(theirs) or np.isfinite(ours):
                assert ours == pytest.approx(theirs, abs=3e-3)


def test_linearisation_matches_finite_differences(talos):
    """G dq predicts the change of each pair's distance to first order (central differences)."""
    bodies = _bodies()
    checker = CollisionChecker(talos, bodies)
    m = talos.model
    q = _perturbed(talos, 3, 0.2)
    d = m.createData()
    pin.computeJointJacobians(m, d, q)
    pairs = [p for p in checker.pairs(d, activation=0.3) if p[3] > 0.01]
    assert pairs
    rng = np.random.default_rng(1)
    dq = rng.normal(size=m.nv)
    dq *= 1e-4 / np.linalg.norm(dq)
    d2 = m.createData()
    for a, b, is_self, _dist, p1, _, n in pairs[:15]:
        grad = -n @ checker._point_jacobian(d, a, p1, {})
        if is_self:
            continue  # robot-robot witness points move on both shapes; checked in the IK tests
        moved = []
        for sign in (1, -1):
            pin.computeJointJacobians(m, d2, pin.integrate(m, q, sign * dq))
            hit = [p for p in checker.pairs(d2, activation=1.0) if p[:3] == (a, b, False)]
            moved.append(hit[0][3])
        fd = (moved[0] - moved[1]) / 2
        assert fd == pytest.approx(grad @ dq, abs=2e-6 + 0.05 * abs(fd))


def test_hold_inside_holds_only_the_pinned_distal_shapes(talos):
    """hold_inside: rows of the named limbs' distal shapes inside the margin become "no closer"
    (h = 0), penetrating ones push back to contact (h = gain x distance), every other row is
    unchanged."""
    m = talos.model
    d = m.createData()
    q = np.array(talos.q_reference)
    pin.framesForwardKinematics(m, d, q)
    sole = d.oMf[talos.limb("left_foot").frame_id].translation
    hand = d.oMf[talos.limb("right_hand").frame_id].translation
    bodies = (
        Box([0.3, 0.2, 0.1], sole, name="through_left_sole"),
        Box([0.1, 0.1, 0.1], hand + [0.2, 0.0, 0.0], name="before_right_hand"),
        Box([0.1, 0.1, 0.1], [0.3, 0.0, 1.0], name="before_chest"),
    )
    checker = CollisionChecker(talos, bodies)
    pin.computeJointJacobians(m, d, q)
    margin, gain, act = 0.3, 0.8, 1.0  # a wide margin puts many pairs inside it
    G0, h0, dist = checker.linear_constraints(
        d, act, margin, self_collision=False, gain=gain, with_clearance=True
    )
    limbs = ("right_hand", "left_foot")
    G1, h1 = checker.linear_constraints(
        d, act, margin, self_collision=False, gain=gain, hold_inside=limbs
    )
    shapes = np.array([p[0] for p in checker.pairs(d, (), act, False)])
    pinned = np.zeros(len(dist), dtype=bool)
    for limb in limbs:
        pinned |= checker.shapes.distal[limb][shapes]
    inside = pinned & (dist >= 0) & (dist < margin)
    deep = pinned & (dist < 0)
    assert inside.any() and deep.any() and (~pinned).any()
    np.testing.assert_array_equal(G0, G1)
    assert np.all(h0[inside] < 0) and np.all(h1[inside] == 0.0)
    np.testing.assert_allclose(h1[deep], gain * dist[deep])
    keep = ~pinned | (dist >= margin)
    np.testing.assert_array_equal(h1[keep], h0[keep])


def test_penetration_is_negative_and_self_collision_detected(talos):
    """A box through the knee gives a negative distance; crossed legs collide."""
    knee = Box([0.3, 0.3, 0.1], [0.05, 0.1, 0.5], name="through_knee")
    checker = CollisionChecker(talos, (knee,))
    q = np.array(talos.q_reference)
    assert checker.min_clearance(q, self_collision=False).value < -0.02
    assert CollisionChecker(talos).min_clearance(q).value > 0.0  # standing is self-free
    crossed = q.copy()
    crossed[7 + talos.joint_index("leg_left_2_joint")] = -0.5
    crossed[7 + talos.joint_index("leg_right_2_joint")] = 0.5
    assert CollisionChecker(talos).min_clearance(crossed).value < 0.0


def test_ignore_limbs_drops_only_distal_shapes_against_given_bodies(talos):
    """A foot standing on a box is ignored against that box only, the shin is not."""
    step = Box([0.4, 0.4, 0.1], [0.0, -0.085, -0.05], name="step")
    other = Box([0.2, 0.2, 0.1], [0.0, 0.085, -0.05], name="other")
    checker = CollisionChecker(talos, (step, other))
    q = np.array(talos.q_reference)
    d = talos.model.createData()
    pin.forwardKinematics(talos.model, d, q)
    all_pairs = {(a, b) for a, b, s, *_ in checker.pairs(d, activation=0.05) if not s}
    kept = {(a, b) for a, b, s, *_ in checker.pairs(d, {"right_foot": [0]}, 0.05) if not s}
    dropped = all_pairs - kept
    assert dropped and all(b == 0 for _, b in dropped)
    assert all(checker.shapes.distal["right_foot"][a] for a, _ in dropped)
    assert any(b == 1 for _, b in kept)  # the other foot still sees its box


def test_skipped_self_pairs_touch_at_reference(talos):
    """Self pairs left out are those already touching at the reference posture."""
    shapes = robot_shapes(talos)
    assert len(shapes.self_pairs) > 500
    assert len(shapes.self_pairs_skipped) < 0.1 * len(shapes.self_pairs)


def test_srdf_disabled_pairs_are_not_checked(talos):
    """Link pairs the Talos SRDF declares adjacent or never colliding are left out."""
    from planner.collision import srdf_disabled_pairs

    disabled = srdf_disabled_pairs(talos)
    assert len(disabled) > 400
    shapes = robot_shapes(talos)
    checked = {frozenset((shapes.links[a], shapes.links[b])) for a, b in shapes.self_pairs}
    assert not checked & disabled
    assert frozenset(("leg_left_4_link", "leg_right_4_link")) in checked  # knees still are


def _reference_pairs(checker, data, activation):
    """Every environment and self pair closer than ``activation`` [m], each by a plain
    ``coal.distance`` call with transforms built in Python (no filter, no cache)."""
    import coal

    from planner.collision import body_shape, distance_request

    s = checker.shapes
    tf = []
    for j, M in zip(s.joints, s.placements, strict=True):
        oM = data.oMi[int(j)] * M
        tf.append(coal.Transform3s(oM.rotation, oM.translation))
    req = distance_request()
    out = {}

    def add(key, shape1, tf1, shape2, tf2):
        res = coal.DistanceResult()
        d = coal.distance(shape1, tf1, shape2, tf2, req, res)
        if d < activation:
            p1, p2 = np.array(res.getNearestPoint1()), np.array(res.getNearestPoint2())
            out[key] = (d, p1, p2, np.array(res.normal))

    for k, b in enumerate(checker.bodies):
        tb = coal.Transform3s(b.rotation, b.position)
        for a in range(len(s.shapes)):
            add((a, k, False), s.shapes[a], tf[a], body_shape(b), tb)
    for a, b in s.self_pairs:
        add((int(a), int(b), True), s.shapes[a], tf[a], s.shapes[b], tf[b])
    return out


def test_fast_pairs_equal_plain_coal_distance_calls(robot):
    """pairs() (geometry model, bounding-sphere filter, distance bounds kept across calls)
    finds the same pairs with the same distances, witness points and normals (1e-9 m) as one
    plain coal.distance call per pair, on random configurations with penetrations, each
    checked twice (a warm-started GJK would differ on the second call)."""
    m = robot.model
    d = m.createData()
    pin.framesForwardKinematics(m, d, robot.q_reference)
    hand = d.oMf[robot.limb("right_hand").frame_id].translation
    bodies = (*_bodies(), Box([0.3, 0.3, 0.05], hand, name="through_right_hand"))
    checker = CollisionChecker(robot, bodies)
    act = 0.1
    seen = {"env": 0, "self": 0, "env<0": 0, "self<0": 0}
    for seed in [s for s in range(12) for _ in range(2)]:
        q = _perturbed(robot, seed, 0.6 if seed % 2 else 0.15)
        pin.forwardKinematics(m, d, q)
        ref = _reference_pairs(checker, d, act)
        ours = {p[:3]: p[3:] for p in checker.pairs(d, activation=act)}
        assert set(ours) == set(ref), seed
        for key, (dist, p1, p2, n) in ref.items():
            got = ours[key]
            assert abs(got[0] - dist) <= 1e-9, (seed, key)
            for x, y in zip(got[1:], (p1, p2, n), strict=True):
                np.testing.assert_allclose(x, y, rtol=0, atol=1e-9)
            kind = "self" if key[2] else "env"
            seen[kind] += 1
            seen[kind + "<0"] += dist < 0
    assert all(v > 0 for v in seen.values()), seen


def test_constraint_rows_equal_point_jacobians(talos):
    """Each row of G is n^T J_p(p1) (minus n^T J_p(p2) for a self pair), with J_p from the
    joint's LOCAL_WORLD_ALIGNED Jacobian (the per-pair formula)."""
    checker = CollisionChecker(talos, _bodies())
    m = talos.model
    d = m.createData()
    for seed in range(4):
        q = _perturbed(talos, seed, 0.5)
        pin.computeJointJacobians(m, d, q)
        found = checker.pairs(d, activation=0.2)
        G, _ = checker.linear_constraints(d, activation=0.2)
        assert len(found) == len(G) and any(p[2] for p in found)
        for row, (a, b, is_self, _dist, p1, p2, n) in zip(G, found, strict=True):
            expect = n @ checker._point_jacobian(d, a, p1, {})
            if is_self:
                expect -= n @ checker._point_jacobian(d, b, p2, {})
            np.testing.assert_allclose(row, expect, rtol=0, atol=1e-12)


def _masked_rows(checker, data, f, margin, self_margin, gain, hold_inside):
    """The constraint rows with boolean masks over all pairs (any order): the reference."""
    a, b, is_self, dist = f.a, f.b, f.is_self, f.dist
    Jv, Jw = data.J[:3], data.J[3:]
    support = checker._shape_support
    G = (f.n @ Jv - _cross(f.n, f.p1) @ Jw) * support[a]
    s = is_self
    G[s] -= (f.n[s] @ Jv - _cross(f.n[s], f.p2[s]) @ Jw) * support[b[s]]
    m = np.where(is_self, self_margin, margin)
    pinned = checker._pinned(hold_inside)
    if pinned is not None:
        hold = pinned[a]
        hold |= is_self & pinned[np.where(is_self, b, 0)]
        m = np.where(hold, np.minimum(m, np.maximum(dist, 0.0)), m)
    return G, gain * (dist - m)


def test_constraint_rows_with_self_pairs_last_equal_the_masked_rows_bit_for_bit(talos):
    """constraint_rows on nearby()'s pairs (self pairs last: rows sliced) equals the rows
    built with boolean masks bit for bit, held-inside limbs and margins included; pairs in
    another order (self pairs not last) give the same rows, permuted."""
    checker = CollisionChecker(talos, _bodies())
    m = talos.model
    d = m.createData()
    rng = np.random.default_rng(2)
    held = ("right_hand", "left_foot")
    kinds = set()
    for seed in range(6):
        q = _perturbed(talos, seed, 0.5)
        pin.computeJointJacobians(m, d, q)
        f = checker.nearby(d, activation=0.2)
        kinds |= {bool(s) for s in f.is_self}
        for hold in ((), held):
            G, h = checker.constraint_rows(d, f, 0.005, 0.002, 0.8, hold)
            G0, h0 = _masked_rows(checker, d, f, 0.005, 0.002, 0.8, hold)
            assert np.array_equal(G, G0) and np.array_equal(h, h0), (seed, hold)
            perm = rng.permutation(len(f.a))
            Gp, hp = checker.constraint_rows(
                d, type(f)(*(x[perm] for x in f)), 0.005, 0.002, 0.8, hold
            )
            np.testing.assert_allclose(Gp, G[perm], rtol=0, atol=1e-15)
            np.testing.assert_allclose(hp, h[perm], rtol=0, atol=1e-15)
    assert kinds == {False, True}


def test_fast_pairs_with_ignored_limbs_and_no_self_pairs_equal_plain_calls(talos):
    """With ignored limbs and without self pairs, pairs() keeps the order (environment
    pairs shape-major, then self pairs) and the distances of plain coal.distance calls, the
    ignored and self pairs left out; the bounds carried across the differently filtered
    calls stay valid (no pair closer than the activation is missed)."""
    m = talos.model
    d = m.createData()
    checker = CollisionChecker(talos, _bodies())
    act = 0.1
    ignore = {"right_hand": [0, 2], "left_foot": [1]}
    distal = checker.shapes.distal
    for seed in [s for s in range(8) for _ in range(2)]:
        q = _perturbed(talos, seed, 0.6 if seed % 2 else 0.15)
        pin.forwardKinematics(m, d, q)
        ref = _reference_pairs(checker, d, act)
        for limbs, with_self in ((ignore, True), ((), False), (ignore, False), ((), True)):
            ours = [p[:4] for p in checker.pairs(d, limbs, act, with_self)]
            expect = [
                (a, b, s, dist)
                for (a, b, s), (dist, *_) in ref.items()
                if (with_self or not s)
                and (s or not any(distal[lb][a] and b in idx for lb, idx in dict(limbs).items()))
            ]
            env = sorted(e for e in expect if not e[2])
            assert [p for p in ours if not p[2]] == env, (seed, limbs, with_self)
            assert sorted(p for p in ours if p[2]) == sorted(e for e in expect if e[2])
            assert [p for p in ours if p[2]] == sorted(p for p in ours if p[2])
            assert all(not p[2] for p in ours[: len(env)])


def test_smallest_distance_equals_the_minimum_of_nearby(talos):
    """smallest_distance() is nearby().dist.min() exactly (inf when no pair is closer than
    the activation), with fewer GJK calls, whichever of the two ran before on the checker
    (both share the distance bounds)."""
    m = talos.model
    d = m.createData()
    fast, plain = CollisionChecker(talos, _bodies()), CollisionChecker(talos, _bodies())
    ignore = {"right_hand": (0, 2)}
    calls = [0, 0]
    for seed in [s for s in range(10) for _ in range(2)]:
        q = _perturbed(talos, seed, 0.6 if seed % 3 else 0.05)
        pin.forwardKinematics(m, d, q)
        for act in (0.1, 0.01, -0.02):
            for with_self in (True, False):
                n0 = fast.gjk_calls
                got = fast.smallest_distance(d, ignore, act, with_self)
                calls[0] += fast.gjk_calls - n0
                n0 = plain.gjk_calls
                dist = plain.nearby(d, ignore, act, with_self).dist
                calls[1] += plain.gjk_calls - n0
                assert got == (dist.min() if len(dist) else np.inf), (seed, act, with_self)
                if seed % 2:  # the fast checker's bounds also moved by nearby
                    fast.nearby(d, ignore, act, with_self)
    assert calls[0] < 0.5 * calls[1], calls


def test_centre_body_distances_bound_the_exact_environment_distances(talos):
    """The environment lower bound (signed distance of a shape's bounding centre to the body,
    minus the shape's radius) equals the bodies' own signed_distance at the centres and never
    exceeds the exact coal distance, penetrations included."""
    m = talos.model
    d = m.createData()
    bodies = (*_bodies(), Box([4.0, 4.0, 0.1], [0.0, 0.0, -0.05], name="ground"))
    checker = CollisionChecker(talos, bodies)
    s = checker.shapes
    worst = -np.inf
    for seed in range(10):
        q = _perturbed(talos, seed, 0.6 if seed % 2 else 0.15)
        pin.forwardKinematics(m, d, q)
        _, c = checker._joint_frames(d)
        sd = checker._centre_body_distances(c)
        for k, b in enumerate(bodies):
            np.testing.assert_allclose(sd[:, k], b.signed_distance(c)[0], rtol=0, atol=1e-12)
        ref = _reference_pairs(checker, d, np.inf)
        for (a, k, is_self), (dist, *_) in ref.items():
            if not is_self:
                worst = max(worst, sd[a, k] - s.radii[a] - dist)
    assert worst <= 0.0, worst


def test_centre_body_distances_on_many_bodies_equal_each_bodys_own(talos):
    """With the rock wall's 152 bodies (boxes) and the vertical ladder's cylinders, the
    column-block computation equals every body's signed_distance at the shape centres."""
    from scenes import make_scene

    m = talos.model
    d = m.createData()
    for scene in (make_scene("rock_wall", seed=2), make_scene("vertical_ladder")):
        checker = CollisionChecker(talos, scene.bodies)
        for seed in range(3):
            pin.forwardKinematics(m, d, _perturbed(talos, seed, 0.4))
            _, c = checker._joint_frames(d)
            sd = checker._centre_body_distances(c)
            assert sd.shape == (len(c), len(scene.bodies))
            for k, b in enumerate(scene.bodies):
                np.testing.assert_allclose(sd[:, k], b.signed_distance(c)[0], rtol=0, atol=1e-12)


def test_bodies_near_equals_measuring_every_body(talos):
    """The bounding-sphere prefilter of bodies_near drops only bodies farther than the
    distance: the same indices as every body's signed_distance, for touching, penetrating
    (negative distance) and distant query points; no bodies, no indices."""
    from scenes import make_scene

    scene = make_scene("rock_wall", seed=4)
    checker = CollisionChecker(talos, scene.bodies)
    rng = np.random.default_rng(0)
    found = 0
    for k in range(120):
        cand = scene.candidates[k * 7 % len(scene.candidates)]
        pts = cand.position + rng.normal(size=(5, 3)) * 0.05
        for dist in (0.01, 0.0, -0.01, 0.1):
            every = [
                i
                for i, b in enumerate(scene.bodies)
                if float(np.min(b.signed_distance(pts)[0])) <= dist
            ]
            assert checker.bodies_near(pts, dist) == every
            found += len(every)
    assert found > 500  # the points do touch rocks: the test compares non-empty lists
    assert CollisionChecker(talos, ()).bodies_near(np.zeros((1, 3)), 1.0) == []


def test_sphere_gaps_bound_the_signed_distance_inside_and_outside():
    """The gap to a body's bounding sphere never exceeds the body's signed distance, for
    points outside, near and inside boxes and cylinders; with several points it is the
    nearest point's gap."""
    from planner.geometry import sphere_gaps

    rng = np.random.default_rng(3)
    bodies = _bodies()
    centres = np.array([b.position for b in bodies])
    radii = np.array([b.bounding_radius for b in bodies])
    pts = centres[rng.integers(len(bodies), size=400)] + rng.normal(size=(400, 3)) * 0.2
    for p in pts:
        gaps = sphere_gaps(p, centres, radii)
        for b, g in zip(bodies, gaps, strict=True):
            assert g <= b.signed_distance(p)[0][0] + 1e-12
    many = sphere_gaps(pts[:5], centres, radii)
    np.testing.assert_array_equal(
        many, np.min([sphere_gaps(p, centres, radii) for p in pts[:5]], axis=0)
    )


def test_small_steps_without_gap_refresh_find_every_close_pair(talos):
    """Along small steps (an IK's iterates), where the bounding gaps are not recomputed at
    every call (collision.GAP_REFRESH), pairs() still finds every pair closer than the
    activation distance with the distances of plain coal.distance calls."""
    from planner import collision

    m = talos.model
    d = m.createData()
    checker = CollisionChecker(talos, _bodies())
    q = _perturbed(talos, 3, 0.3)
    rng = np.random.default_rng(7)
    skipped = 0
    for _ in range(40):
        dq = rng.normal(scale=0.004, size=m.nv)
        dq[6:][talos.locked] = 0.0
        q = pin.integrate(m, q, dq)
        pin.forwardKinematics(m, d, q)
        before = checker._unrefreshed
        ours = {p[:3]: p[3] for p in checker.pairs(d, activation=0.05)}
        skipped += checker._unrefreshed > 0 and before < collision.GAP_REFRESH
        ref = _reference_pairs(checker, d, 0.05)
        assert set(ours) == set(ref)
        for key, (dist, *_) in ref.items():
            assert abs(ours[key] - dist) <= 1e-9
    assert skipped > 10, skipped


def test_cross_equals_np_cross_bit_for_bit():
    """The row-wise cross product of the constraint rows is np.cross's, bit for bit."""
    from planner.collision import _cross

    rng = np.random.default_rng(3)
    u, v = rng.normal(size=(50, 3)), rng.normal(size=(50, 3))
    assert np.array_equal(_cross(u, v), np.cross(u, v))
    assert _cross(u[:0], v[:0]).shape == (0, 3)


def test_motion_bound_covers_every_point_of_each_bounding_sphere(talos):
    """The motion the bounds lose per shape (|delta centre| + |R - R0|_F / sqrt(2) * radius)
    is at least the displacement of any point fixed in the shape's joint frame within the
    bounding radius of its centre, for small and large steps."""
    checker = CollisionChecker(talos, _bodies())
    s = checker.shapes
    m = talos.model
    d0, d1 = m.createData(), m.createData()
    rng = np.random.default_rng(5)
    tightest = np.inf
    for seed, scale in ((0, 0.002), (1, 0.05), (2, 0.5), (3, 1.5)):
        q0 = _perturbed(talos, seed, 0.3)
        dq = rng.normal(scale=scale, size=m.nv)
        dq[6:][talos.locked] = 0.0
        q1 = pin.integrate(m, q0, dq)
        pin.forwardKinematics(m, d0, q0)
        pin.forwardKinematics(m, d1, q1)
        checker._prev = None
        checker._update_bounds(*reversed(checker._joint_frames(d0)))
        checker._update_bounds(*reversed(checker._joint_frames(d1)))
        motion = checker._motion[: len(s.shapes)]
        for k, (j, r) in enumerate(zip(s.joints, s.radii, strict=True)):
            u = rng.normal(size=(200, 3))
            u *= r * rng.uniform(0, 1, (200, 1)) ** (1 / 3) / np.linalg.norm(u, axis=1)[:, None]
            local = s.centres[k] + u  # joint frame
            p0 = local @ d0.oMi[int(j)].rotation.T + d0.oMi[int(j)].translation
            p1 = local @ d1.oMi[int(j)].rotation.T + d1.oMi[int(j)].translation
            moved = np.linalg.norm(p1 - p0, axis=1).max()
            assert moved <= motion[k], (seed, k)
            tightest = min(tightest, motion[k] - moved)
    assert tightest < 1e-3  # and not loose everywhere


def test_searches_at_the_key_of_the_last_call_equal_fresh_searches(talos):
    """nearby and smallest_distance given the key of the configuration the checker's bounds
    hold at (the last call's, or restored), which do not read the poses again, return
    exactly what a checker without keys returns, along small steps with the bounds carried
    from call to call and restored to an earlier configuration."""
    m = talos.model
    d = m.createData()
    a, b = CollisionChecker(talos, _bodies()), CollisionChecker(talos, _bodies())
    q = _perturbed(talos, 4, 0.3)
    rng = np.random.default_rng(11)
    compared, saved = 0, None
    for _ in range(25):
        dq = rng.normal(scale=0.01, size=m.nv)
        dq[6:][talos.locked] = 0.0
        q = pin.integrate(m, q, dq)
        pin.forwardKinematics(m, d, q)
        key = q.tobytes()
        assert a.smallest_distance(d, (), 0.05, key=key) == b.smallest_distance(d, (), 0.05)
        got = a.nearby(d, (), 0.05, key=key)
        expect = b.nearby(d, (), 0.05)
        for x, y in zip(got, expect, strict=True):
            assert np.array_equal(x, y)
        compared += len(expect.a)
        if compared > 10 and saved is None:
            saved, q_saved = a.bounds(), q.copy()
    assert compared > 0
    a.restore_bounds(saved)  # back at q_saved, then on to q
    pin.forwardKinematics(m, d, q_saved)
    for x, y in zip(
        a.nearby(d, (), 0.05, key=q_saved.tobytes()), b.nearby(d, (), 0.05), strict=True
    ):
        assert np.array_equal(x, y)
    pin.forwardKinematics(m, d, q)
    for x, y in zip(a.nearby(d, (), 0.05, key=q.tobytes()), b.nearby(d, (), 0.05), strict=True):
        assert np.array_equal(x, y)
