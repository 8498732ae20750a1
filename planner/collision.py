"""Collision distances between the robot's convex link hulls, scene bodies and itself.

Each collision geometry of the robot's URDF (meshes loaded through Pinocchio) is replaced by its
convex hull (qhull, through coal), URDF primitives are kept as they are; scene bodies become
coal boxes and cylinders. Distances are exact for these convex shapes (coal's GJK) and signed:
negative when two shapes overlap (EPA penetration depth). Pairs are pre-filtered with bounding
spheres, so only nearby pairs cost a GJK call (~2 us each).

For a pair with witness points ``p1`` (on the robot link) and ``p2`` and unit normal ``n`` from
shape 1 to shape 2 (world frame), the distance changes under a configuration step ``dq``
(Pinocchio tangent coordinates) by ``-n^T J_p(p1) dq`` (+ ``n^T J_p(p2) dq`` when shape 2 is a
robot link), with ``J_p`` the translational Jacobian of the point, world axes. The
linearised constraints keep ``distance + delta >= margin``.

Contacting limbs. A limb in contact touches the body it stands on. Its *distal* geometries are
those attached to

* a hand: the limb's last joint and every joint below it (Talos: ``arm_*_7_link``, wrist
  force sensor, gripper; G1: ``*_wrist_yaw_link`` with the hand);
* a foot: the limb's last two joints and below (Talos: ``leg_*_5_link``, ``leg_*_6_link``;
  G1: ``*_ankle_pitch_link``, ``*_ankle_roll_link``).

``ignore_limbs`` leaves a limb's distal geometries out of the environment pairs, against every
body (a sequence of limb names) or only against given bodies (a mapping limb -> body indices,
as :func:`planner.ik.solve_ik` does with the bodies a contact point lies on). Everything else
(shins, forearms, the toes against the next tread) stays checked.

Self-collision pairs join geometries on different, non-adjacent joints (not parent and child),
skipping the link pairs the robot's SRDF disables (adjacent or never colliding; Talos: 459)
and pairs that already touch at the reference posture (closer than 5 mm there; they are
listed in :attr:`CollisionChecker.self_pairs_skipped`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from functools import cache
from typing import NamedTuple
from xml.etree import ElementTree as ET

import coal
import numpy as np
import pinocchio as pin
from scipy.spatial import ConvexHull, QhullError

from planner.geometry import Box, Cylinder
from planner.robot import Robot, robots_dir

DISTAL_JOINTS = {"hand": 1, "foot": 2}
"""How many of a limb's last joints (with their subtrees) count as distal."""

IgnoreLimbs = Iterable[str] | Mapping[str, Iterable[int]]


class MinClearance(NamedTuple):
    """Smallest distance of a configuration.

    Attributes:
        value: signed distance [m] (``inf`` when nothing is checked).
        link: robot link involved.
        body: index of the environment body, or -1 for a self-collision pair.
        other: the body's name (or ``bodies[i]``), or the other link.
    """

    value: float
    link: str
    body: int
    other: str


class RobotShapes(NamedTuple):
    """Convex collision shapes of a robot (one per URDF collision geometry)."""

    shapes: tuple  # coal convex shapes, in the geometry frame
    joints: np.ndarray  # parent joint of each shape
    placements: tuple  # jointMgeometry (pin.SE3)
    links: tuple[str, ...]  # URDF link of each shape
    centres: np.ndarray  # bounding-sphere centres in the joint frame, (S, 3)
    radii: np.ndarray  # bounding-sphere radii [m], (S,)
    limbs: tuple  # limb whose own branch carries the shape, or None
    distal: dict  # limb -> boolean mask over shapes
    self_pairs: np.ndarray  # (P, 2) shape indices checked for self-collision
    self_pairs_skipped: np.ndarray  # (Q, 2) pairs touching at the reference posture


def _convex(points: np.ndarray):
    try:
        pts = points[ConvexHull(points).vertices]
    except QhullError:  # flat or degenerate geometry: keep all points
        pts = points
    vec = coal.StdVec_Vec3s()
    for p in pts:
        vec.append(np.asarray(p, dtype=float))
    return coal.Convex.convexHull(vec, False, "Qt"), pts


def _subtree(model, joint_names: Sequence[str]) -> set[int]:
    roots = {model.getJointId(n) for n in joint_names}
    out = set()
    for j in range(1, model.njoints):
        if roots & set(model.supports[j]):
            out.add(j)
    return out


@cache
def robot_shapes(robot: Robot) -> RobotShapes:
    """Convex shapes of ``robot``'s collision geometry, built once per robot object."""
    m = robot.model
    gm = pin.buildGeomFromUrdf(
        m, str(robot.urdf_path), pin.GeometryType.COLLISION, package_dirs=robot.package_dirs
    )
    owner: dict[int, str] = {}
    for name, lb in robot.limbs.items():
        for j in _subtree(m, lb.own_joints[:1]):
            owner[j] = name
    shapes, joints, placements, links, centres, radii = [], [], [], [], [], []
    for go in gm.geometryObjects:
        g = go.geometry
        if isinstance(g, coal.BVHModelBase):
            shape, pts = _convex(np.asarray(g.vertices(), dtype=float))
        elif isinstance(g, coal.Sphere):
            shape, pts = g, np.zeros((1, 3))
        elif isinstance(g, coal.Box):
            shape = g
            h = np.asarray(g.halfSide)
            pts = np.array(np.meshgrid(*[[-x, x] for x in h])).reshape(3, -1).T
        elif isinstance(g, coal.Cylinder):
            shape = g
            pts = np.array([[0, 0, -g.halfLength], [0, 0, g.halfLength]])
        else:  # pragma: no cover - no such geometry in the shipped robots
            continue
        extra = {coal.Sphere: lambda s: s.radius, coal.Cylinder: lambda s: s.radius}
        pad = extra.get(type(shape), lambda s: 0.0)(shape)
        centre_g = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
        r = float(np.max(np.linalg.norm(pts - centre_g, axis=1)) + pad)
        shapes.append(shape)
        joints.append(go.parentJoint)
        placements.append(go.placement.copy())
        links.append(m.frames[go.parentFrame].name)
        centres.append(go.placement.act(centre_g))
        radii.append(r)
    joints = np.array(joints, dtype=int)
    limbs = tuple(owner.get(int(j)) for j in joints)
    distal = {
        name: np.isin(joints, sorted(_subtree(m, lb.own_joints[-DISTAL_JOINTS[lb.kind] :])))
        for name, lb in robot.limbs.items()
    }
    # self pairs: different joints, not parent/child
    parent = np.array([m.parents[int(j)] for j in joints])
    i, k = np.triu_indices(len(joints), 1)
    keep = (joints[i] != joints[k]) & (parent[i] != joints[k]) & (parent[k] != joints[i])
    pairs = np.column_stack([i[keep], k[keep]])
    disabled = srdf_disabled_pairs(robot)
    if disabled:
        pairs = np.array(
            [p for p in pairs if frozenset((links[p[0]], links[p[1]])) not in disabled],
            dtype=int,
        ).reshape(-1, 2)
    shp = RobotShapes(
        tuple(shapes),
        joints,
        tuple(placements),
        tuple(links),
        np.array(centres),
        np.array(radii),
        limbs,
        distal,
        pairs,
        np.zeros((0, 2)),
    )
    # drop pairs already touching at the reference posture
    data = m.createData()
    pin.forwardKinematics(m, data, np.array(robot.q_reference))
    tf = _transforms(shp, data)
    good, bad = [], []
    req, res = distance_request(), coal.DistanceResult()
    for a, b in pairs:
        res.clear()
        d = coal.distance(shp.shapes[a], tf[a], shp.shapes[b], tf[b], req, res)
        (good if d > 0.005 else bad).append((a, b))
    return shp._replace(
        self_pairs=np.array(good, dtype=int).reshape(-1, 2),
        self_pairs_skipped=np.array(bad, dtype=int).reshape(-1, 2),
    )


def srdf_disabled_pairs(robot: Robot) -> set[frozenset[str]]:
    """Link pairs the robot's SRDF marks ``disable_collisions`` (adjacent or never colliding,
    as sampled by MoveIt's setup assistant); empty without an SRDF."""
    if not robot.spec.srdf:
        return set()
    root = ET.parse(robots_dir() / robot.spec.srdf).getroot()
    return {frozenset((e.get("link1"), e.get("link2"))) for e in root.iter("disable_collisions")}


def distance_request() -> coal.DistanceRequest:
    """A coal distance request with signed distances (penetration depth when overlapping)."""
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    return req


def _transforms(shp: RobotShapes, data) -> list:
    out = []
    for j, M in zip(shp.joints, shp.placements, strict=True):
        oM = data.oMi[int(j)] * M
        out.append(coal.Transform3s(oM.rotation, oM.translation))
    return out


def body_shape(b):
    """The coal shape of a scene body (box or cylinder), in the body's frame."""
    if isinstance(b, Box):
        return coal.Box(*b.size)
    if isinstance(b, Cylinder):
        return coal.Cylinder(b.radius, b.length)
    raise TypeError(f"unsupported body {b!r}")


class CollisionChecker:
    """Distances of a robot's convex link shapes to scene bodies and to itself.

    Methods taking ``data`` expect ``pin.computeJointJacobians(model, data, q)`` (or at least
    ``pin.forwardKinematics``) to have been run for the configuration of interest.

    Attributes:
        robot, model: the robot and its Pinocchio model.
        bodies: the scene bodies.
        shapes: the robot's convex shapes (:func:`robot_shapes`).
        work_data: scratch Pinocchio data for callers (not thread-safe).
    """

    def __init__(self, robot: Robot, bodies: Sequence = ()):
        self.robot = robot
        self.model = robot.model
        self.bodies = tuple(bodies)
        self.shapes = robot_shapes(robot)
        self._bshapes = [body_shape(b) for b in self.bodies]
        self._btf = [coal.Transform3s(b.rotation, b.position) for b in self.bodies]
        self._bpos = np.array([b.position for b in self.bodies]).reshape(-1, 3)
        self._brad = np.array([b.bounding_radius for b in self.bodies])
        self._req = distance_request()
        self._data = self.model.createData()
        self.work_data = self.model.createData()
        # temporal coherence: lower bounds [m] on every pair's distance, kept valid by
        # subtracting how far each shape may have moved since the previous call
        n = len(self.shapes.shapes)
        self._env_lb = np.full((n, len(self.bodies)), -np.inf)
        self._self_lb = np.full(len(self.shapes.self_pairs), -np.inf)
        self._prev: tuple[np.ndarray, np.ndarray] | None = None
        self.gjk_calls = 0

    @property
    def self_pairs_skipped(self) -> np.ndarray:
        return self.shapes.self_pairs_skipped

    def _mask(self, ignore_limbs: IgnoreLimbs) -> np.ndarray:
        """Boolean (S, B): environment pairs left out."""
        mask = np.zeros((len(self.shapes.shapes), len(self.bodies)), dtype=bool)
        if not ignore_limbs:
            return mask
        items = (
            ignore_limbs.items()
            if isinstance(ignore_limbs, Mapping)
            else ((lb, range(len(self.bodies))) for lb in ignore_limbs)
        )
        for limb, idx in items:
            self.robot.limb(limb)  # raises LimbNotFound
            mask[np.ix_(self.shapes.distal[limb], list(idx))] = True
        return mask

    def _world_centres(self, data) -> np.ndarray:
        s = self.shapes
        return np.array([data.oMi[int(j)].act(c) for j, c in zip(s.joints, s.centres, strict=True)])

    def _update_bounds(self, c: np.ndarray, data) -> None:
        """Lower the distance bounds by the largest motion of each shape since the last call.

        A point within ``radius`` of a shape's bounding centre moves by at most
        ``|delta centre| + angle * radius`` when the shape turns by ``angle`` [rad].
        """
        R = np.array([data.oMi[int(j)].rotation for j in self.shapes.joints])
        if self._prev is not None:
            c0, R0 = self._prev
            cos = (np.einsum("sij,sij->s", R0, R) - 1.0) / 2.0
            angle = np.arccos(np.clip(cos, -1.0, 1.0))
            motion = np.linalg.norm(c - c0, axis=1) + angle * self.shapes.radii + 1e-9
            self._env_lb -= motion[:, None]
            if len(self._self_lb):
                pairs = self.shapes.self_pairs
                self._self_lb -= motion[pairs[:, 0]] + motion[pairs[:, 1]]
        self._prev = (c, R)

    def pairs(
        self,
        data,
        ignore_limbs: IgnoreLimbs = (),
        activation: float = np.inf,
        self_collision: bool = True,
    ):
        """Nearby pairs with their signed distance, witness points and normal (world frame).

        Returns a list of ``(a, b, is_self, distance [m], p1, p2, n)``: ``a`` a shape index,
        ``b`` a body index (``is_self`` False) or a second shape index; ``p1``/``p2`` witness
        points [m] on ``a``/``b``; ``n`` the unit normal from ``a`` to ``b``. Pairs whose
        bounding spheres are farther apart than ``activation`` [m] are not computed.
        """
        s = self.shapes
        c = self._world_centres(data)
        self._update_bounds(c, data)
        tf: dict[int, coal.Transform3s] = {}

        def transform(i: int) -> coal.Transform3s:
            t = tf.get(i)
            if t is None:
                oM = data.oMi[int(s.joints[i])] * s.placements[i]
                t = tf[i] = coal.Transform3s(oM.rotation, oM.translation)
            return t

        out = []
        res = coal.DistanceResult()
        req = self._req
        if self.bodies:
            gap = (
                np.linalg.norm(c[:, None] - self._bpos[None], axis=2)
                - s.radii[:, None]
                - self._brad[None]
            )
            lb = np.maximum(self._env_lb, gap)
            self._env_lb = lb
            near = lb < activation
            if ignore_limbs:
                near &= ~self._mask(ignore_limbs)
            for a, b in zip(*np.nonzero(near), strict=True):
                res.clear()
                d = coal.distance(
                    s.shapes[a], transform(a), self._bshapes[b], self._btf[b], req, res
                )
                self.gjk_calls += 1
                lb[a, b] = d
                if d < activation:
                    out.append(
                        (
                            int(a),
                            int(b),
                            False,
                            float(d),
                            np.array(res.getNearestPoint1()),
                            np.array(res.getNearestPoint2()),
                            np.array(res.normal),
                        )
                    )
        if self_collision and len(s.self_pairs):
            i, k = s.self_pairs[:, 0], s.self_pairs[:, 1]
            gap = np.linalg.norm(c[i] - c[k], axis=1) - s.radii[i] - s.radii[k]
            lb = np.maximum(self._self_lb, gap)
            self._self_lb = lb
            for p in np.flatnonzero(lb < activation):
                a, b = int(i[p]), int(k[p])
                res.clear()
                d = coal.distance(s.shapes[a], transform(a), s.shapes[b], transform(b), req, res)
                self.gjk_calls += 1
                lb[p] = d
                if d < activation:
                    out.append(
                        (
                            a,
                            b,
                            True,
                            float(d),
                            np.array(res.getNearestPoint1()),
                            np.array(res.getNearestPoint2()),
                            np.array(res.normal),
                        )
                    )
        return out

    def _point_jacobian(self, data, shape: int, p: np.ndarray, cache: dict) -> np.ndarray:
        """Translational Jacobian (3, nv) of world point ``p`` fixed to ``shape``'s joint."""
        j = int(self.shapes.joints[shape])
        J = cache.get(j)
        if J is None:
            J = cache[j] = pin.getJointJacobian(self.model, data, j, pin.LOCAL_WORLD_ALIGNED)
        r = p - data.oMi[j].translation
        return J[:3] - pin.skew(r) @ J[3:]

    def linear_constraints(
        self,
        data: pin.Data,
        activation: float = 0.05,
        margin: float = 0.0,
        ignore_limbs: IgnoreLimbs = (),
        self_collision: bool = True,
        self_margin: float = 0.0,
        gain: float = 1.0,
        with_clearance: bool = False,
        hold_inside: Iterable[str] = (),
    ) -> tuple[np.ndarray, ...]:
        """Linearised constraints ``G dq <= h`` keeping nearby pairs apart.

        Each pair closer than ``activation`` [m] gives the row of
        ``distance + d(distance)/dq dq >= margin`` (``self_margin`` for self pairs), written
        ``-d(distance)/dq dq <= gain (distance - margin)``; ``gain`` in (0, 1] lets a step use
        only part of the remaining distance (a velocity damper). ``hold_inside`` names limbs
        (in contact) whose distal shapes are pinned by their contact: a pair of such a shape
        already closer than its margin but not penetrating only may not come closer (its
        margin becomes its distance), a penetrating one is pushed back to 0. Pushing it out
        to the margin would pull the limb off its contact (measured: a wrist fixed by its
        grasp 2.4 mm under the next tread made every later IK stall at 2 mm contact error).

        Returns:
            G: shape (A, nv); h: shape (A,) [m]; with ``with_clearance`` the distances (A,).
        """
        found = self.pairs(data, ignore_limbs, activation, self_collision)
        nv = self.model.nv
        if not found:
            empty = (np.zeros((0, nv)), np.zeros(0))
            return (*empty, np.zeros(0)) if with_clearance else empty
        a = np.array([f[0] for f in found])
        b = np.array([f[1] for f in found])
        is_self = np.array([f[2] for f in found])
        dist = np.array([f[3] for f in found])
        p1 = np.array([f[4] for f in found])
        p2 = np.array([f[5] for f in found])
        n = np.array([f[6] for f in found])
        joints = self.shapes.joints
        ja = joints[a]
        jb = np.where(is_self, joints[np.where(is_self, b, 0)], 0)
        needed = np.unique(np.concatenate([ja, jb[is_self]]))
        J6 = {
            int(j): pin.getJointJacobian(self.model, data, int(j), pin.LOCAL_WORLD_ALIGNED)
            for j in needed
        }
        origin = {int(j): data.oMi[int(j)].translation for j in needed}

        def normal_rows(jidx, points, n):
            """``n^T J_p(point)`` for each pair: translational Jacobian of a point on a joint,
            ``J_v - [r]x J_w`` with ``r`` from the joint origin, projected on ``n``."""
            Jv = np.array([J6[int(j)][:3] for j in jidx])
            Jw = np.array([J6[int(j)][3:] for j in jidx])
            r = points - np.array([origin[int(j)] for j in jidx])
            # n^T [r]x Jw = (n x r)^T Jw
            return np.einsum("ai,aij->aj", n, Jv) - np.einsum("ai,aij->aj", np.cross(n, r), Jw)

        grad = -normal_rows(ja, p1, n)
        if is_self.any():
            grad[is_self] += normal_rows(jb[is_self], p2[is_self], n[is_self])
        G = -grad
        m = np.where(is_self, self_margin, margin)
        pinned = np.zeros(len(self.shapes.shapes), dtype=bool)
        for limb in hold_inside:
            pinned |= self.shapes.distal[limb]
        if pinned.any():
            hold = pinned[a] | (is_self & pinned[np.where(is_self, b, 0)])
            m = np.where(hold, np.minimum(m, np.maximum(dist, 0.0)), m)
        h = gain * (dist - m)
        return (G, h, dist) if with_clearance else (G, h)

    def min_clearance(
        self,
        q: np.ndarray,
        ignore_limbs: IgnoreLimbs = (),
        self_collision: bool = True,
        activation: float = 0.05,
    ) -> MinClearance:
        """Smallest signed distance [m] of configuration ``q`` to the bodies and to itself
        (pairs farther than ``activation`` [m] are not computed)."""
        d = self._data
        pin.forwardKinematics(self.model, d, np.asarray(q, dtype=float))
        best = MinClearance(np.inf, "", -1, "")
        for a, b, is_self, dist, *_ in self.pairs(d, ignore_limbs, activation, self_collision):
            if dist < best.value:
                other = self.shapes.links[b] if is_self else (self.bodies[b].name or f"bodies[{b}]")
                best = MinClearance(dist, self.shapes.links[a], -1 if is_self else b, other)
        return best

    def __repr__(self) -> str:
        return (
            f"CollisionChecker({self.robot.name!r}, {len(self.shapes.shapes)} shapes, "
            f"{len(self.bodies)} bodies, {len(self.shapes.self_pairs)} self pairs)"
        )
