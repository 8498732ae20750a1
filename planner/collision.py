"""Collision distances between the robot's convex link hulls, scene bodies and itself.

Each collision geometry of the robot's URDF (meshes loaded through Pinocchio) is replaced by its
convex hull (qhull, through coal), URDF primitives are kept as they are; scene bodies become
coal boxes and cylinders. Distances are exact for these convex shapes (coal's GJK) and signed:
negative when two shapes overlap (EPA penetration depth). Pairs are pre-filtered with lower
bounds on their distance (bounding spheres for self pairs, the signed distance of a shape's
bounding centre to the box or cylinder for environment pairs, and the last exact distance
minus how far the shapes may have moved since), so only nearby pairs cost a GJK call (~2 us
each). The shapes and bodies sit in one Pinocchio ``GeometryModel``: their world placements
are updated in C++ (``pin.updateGeometryPlacements``) and passed to ``coal.distance`` as they
are. (Not ``pin.computeDistance``: its per-pair functor warm-starts GJK from the pair's
previous call, so its distances depend on the call history, by up to GJK's tolerance, ~1e-6 m;
``coal.ComputeDistance`` functors too: distances, witness points or normals up to 3e-4 apart.)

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

import math
from collections.abc import Iterable, Mapping, Sequence
from functools import cache
from types import MappingProxyType
from typing import NamedTuple
from xml.etree import ElementTree as ET

import coal
import numpy as np
import pinocchio as pin
from scipy.spatial import ConvexHull, QhullError

from planner.geometry import Box, Cylinder, sphere_gaps
from planner.robot import Robot, robots_dir

DISTAL_JOINTS = {"hand": 1, "foot": 2}
"""How many of a limb's last joints (with their subtrees) count as distal."""

IgnoreLimbs = Iterable[str] | Mapping[str, Iterable[int]]

CENTRE_SLACK = 1e-6
"""[m] subtracted from the bounding-centre distances computed from a Gram matrix, whose
rounding error (~1e-7 m at worst for centres a few metres from the origin) it exceeds: the
sphere gaps stay lower bounds of the exact distances."""


SMALLEST_WITHOUT_GAPS = 100
""":meth:`CollisionChecker.smallest_distance` computes the gaps only when more pair bounds than
this are below the activation distance (a cold start; ~30 after a pair search)."""


GAP_REFRESH = 0.05
"""[m] the pair search recomputes the bounding gaps once some shape may have moved this much
since they were last computed (or when many bounds are below the activation distance); in
between, the bounds only lose the motion (the gaps would raise them by at most about twice
that)."""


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


def _geometry_model(shp: RobotShapes, bodies: Sequence) -> pin.GeometryModel:
    """One Pinocchio geometry model with the robot's shapes, then the scene bodies.

    Geometry ``i < S`` is robot shape ``i`` (on its joint), geometry ``S + k`` scene body ``k``
    (on the universe, at the body's pose). No collision pairs: only the placements are used.
    """
    gm = pin.GeometryModel()
    for i, (shape, j, M) in enumerate(zip(shp.shapes, shp.joints, shp.placements, strict=True)):
        gm.addGeometryObject(pin.GeometryObject(f"shape_{i}", int(j), M, shape))
    for k, b in enumerate(bodies):
        M = pin.SE3(np.asarray(b.rotation, dtype=float), np.asarray(b.position, dtype=float))
        gm.addGeometryObject(pin.GeometryObject(f"body_{k}", 0, M, body_shape(b)))
    return gm


def _support_columns(model) -> np.ndarray:
    """Boolean (njoints, nv): the velocity columns of the joints supporting each joint."""
    out = np.zeros((model.njoints, model.nv), dtype=bool)
    for j in range(1, model.njoints):
        for k in model.supports[j]:
            if k > 0:
                jk = model.joints[k]
                out[j, jk.idx_v : jk.idx_v + jk.nv] = True
    return out


class NearbyPairs(NamedTuple):
    """Nearby pairs as arrays (:meth:`CollisionChecker.nearby`), ``A`` pairs, world frame."""

    a: np.ndarray  # shape index (A,)
    b: np.ndarray  # body index or second shape index (A,)
    is_self: np.ndarray  # (A,) bool
    dist: np.ndarray  # signed distance [m] (A,)
    p1: np.ndarray  # witness point on a [m], world, (A, 3)
    p2: np.ndarray  # witness point on b [m], world, (A, 3)
    n: np.ndarray  # unit normal from a to b, world, (A, 3)


_ONES3 = np.ones(3)
_ROTATION_ENTRIES = np.ones((4, 4))  # 1 on the rotation block of a flattened 4 x 4 placement
_ROTATION_ENTRIES[3] = _ROTATION_ENTRIES[:, 3] = 0.0
_ROTATION_ENTRIES = _ROTATION_ENTRIES.ravel()

_NEXT = np.array([1, 2, 0])  # column i -> i + 1 (mod 3)
_PREV = np.array([2, 0, 1])  # column i -> i - 1 (mod 3)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Row-wise cross product of two (A, 3) arrays, ``u_{i+1} v_{i-1} - u_{i-1} v_{i+1}``
    per column ``i`` (np.cross's products, without its overhead; four column takes instead
    of six slices and a stack)."""
    return u.take(_NEXT, axis=1) * v.take(_PREV, axis=1) - u.take(_PREV, axis=1) * v.take(
        _NEXT, axis=1
    )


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
        self._bpos = np.array([b.position for b in self.bodies]).reshape(-1, 3)
        self._brad = np.array([b.bounding_radius for b in self.bodies])
        self._req = distance_request()
        self._geom_model = _geometry_model(self.shapes, self.bodies)
        self._geom_data = self._geom_model.createData()
        self._geoms = (*self.shapes.shapes, *self._bshapes)  # geometry index -> coal shape
        self._res = coal.DistanceResult()
        self._support = _support_columns(self.model)
        self._shape_support = self._support[self.shapes.joints]  # (S, nv) bool
        self._pinned_cache: dict = {}
        self._mask_cache: dict = {}
        self._checked_last: tuple | None = None  # (read-only ignore mapping, flag, filter)
        # every pair as one flat list of geometry indices (body k is geometry S + k):
        # the environment pairs (shape-major, as np.argwhere over (S, B)), then the self pairs
        sp = self.shapes.self_pairs
        n_s, n_b = len(self.shapes.shapes), len(self.bodies)
        env_a, env_b = np.divmod(np.arange(n_s * n_b), max(n_b, 1))
        self._pair_ga = np.concatenate([env_a, sp[:, 0]]).astype(int)
        self._pair_gb = np.concatenate([env_b + n_s, sp[:, 1]]).astype(int)
        self._n_env = n_s * n_b
        self._pair_ga_list, self._pair_gb_list = self._pair_ga.tolist(), self._pair_gb.tolist()
        # per flat pair: the body index or second shape index (NearbyPairs.b), is_self
        self._pair_other = np.concatenate([env_b, sp[:, 1]]).astype(int)
        self._pair_self = np.arange(len(self._pair_ga)) >= self._n_env
        radii = np.concatenate([self.shapes.radii, self._brad])  # per geometry [m]
        # self pair gap = centre distance - _self_pad [m], centre distances from a Gram matrix
        self._self_pad = radii[sp[:, 0]] + radii[sp[:, 1]] + CENTRE_SLACK  # (P,)
        self._self_flat = sp[:, 0] * n_s + sp[:, 1]  # into (S, S)
        # environment pair gap = signed distance of the shape's bounding centre to the body
        # (exact for a box or a cylinder; 1-Lipschitz, so minus the radius it stays below the
        # distance of every point of the shape) - radius - CENTRE_SLACK: far tighter than the
        # bodies' bounding spheres (a 4 m ground box, 1.3 m rails)
        self._body_rot = np.array([b.rotation for b in self.bodies], dtype=float).reshape(-1, 3, 3)
        self._body_cyl = np.array([isinstance(b, Cylinder) for b in self.bodies], dtype=bool)
        self._body_half = np.array(
            [
                [b.radius, 0.0, b.length / 2] if isinstance(b, Cylinder) else np.asarray(b.size) / 2
                for b in self.bodies
            ],
            dtype=float,
        ).reshape(-1, 3)
        # body frame coordinates of a world point p: p @ _body_axes - _body_offset, columns
        # (x of every body, then y, then z)
        self._body_axes = self._body_rot.transpose(1, 2, 0).reshape(3, -1)
        self._body_offset = np.einsum("bj,bjk->kb", self._bpos, self._body_rot).ravel()
        # the same columns: half sizes, the cylinders' x and y columns and radii
        self._body_half_flat = self._body_half.T.ravel()
        self._cyl_x = np.flatnonzero(self._body_cyl)
        self._cyl_y = self._cyl_x + n_b
        self._cyl_radius = self._body_half[self._cyl_x, 0]
        self._env_pad = self.shapes.radii[:, None] + CENTRE_SLACK  # (S, 1)
        self._gap = np.empty(len(self._pair_ga))  # scratch, flat pairs
        self._pair_motion = np.empty(len(self._pair_ga))  # scratch, flat pairs
        # joints carrying shapes, and each shape's bounding centre, homogeneous, (4, S)
        self._frame_joints, self._frame_of_shape = np.unique(
            self.shapes.joints, return_inverse=True
        )
        self._frame_joints = self._frame_joints.tolist()
        self._centres_h = np.vstack([self.shapes.centres.T, np.ones(n_s)])
        # centre s, axis i = row 4 * (joint of s) + i, column s of (4 J, 4) @ (4, S)
        rows = 4 * self._frame_of_shape[:, None] + np.arange(3)[None]
        self._centre_flat = rows * n_s + np.arange(n_s)[:, None]  # (S, 3)
        # |R - R0|_2 * radius = |R - R0|_F * _turn_radii (the turn part of the motion bound)
        self._turn_radii = self.shapes.radii / math.sqrt(2.0)
        self._data = self.model.createData()
        self.work_data = self.model.createData()
        # temporal coherence: lower bounds [m] on every pair's distance, kept valid by
        # subtracting how far each shape may have moved since the previous call
        self._lb = np.full(len(self._pair_ga), -np.inf)
        self._motion = np.zeros(n_s + n_b)  # per geometry [m]; bodies do not move
        # (centres, joint placements, key) of the last call's configuration (key: see nearby)
        self._prev: tuple[np.ndarray, np.ndarray, object] | None = None
        self._unrefreshed = np.inf  # [m] most any shape moved since the gaps were computed
        self.gjk_calls = 0

    @property
    def self_pairs_skipped(self) -> np.ndarray:
        return self.shapes.self_pairs_skipped

    def _mask(self, ignore_limbs: IgnoreLimbs) -> np.ndarray:
        """Boolean (S, B): environment pairs left out."""
        items = self._mask_items(ignore_limbs)
        mask = np.zeros((len(self.shapes.shapes), len(self.bodies)), dtype=bool)
        for limb, idx in items:
            self.robot.limb(limb)  # raises LimbNotFound
            mask[np.ix_(self.shapes.distal[limb], list(idx))] = True
        return mask

    def _mask_items(self, ignore_limbs: IgnoreLimbs) -> tuple:
        if not ignore_limbs:
            return ()
        if isinstance(ignore_limbs, Mapping):
            return tuple((lb, tuple(int(i) for i in idx)) for lb, idx in ignore_limbs.items())
        return tuple((lb, tuple(range(len(self.bodies)))) for lb in ignore_limbs)

    def _checked(self, ignore_limbs: IgnoreLimbs, self_collision: bool) -> np.ndarray:
        """Boolean (N,) over the flat pairs: those checked (cached per distinct argument; a
        read-only mapping of tuples, as :func:`planner.ik.solve_ik` passes, by identity)."""
        last = self._checked_last
        if last is not None and last[0] is ignore_limbs and last[1] == self_collision:
            return last[2]
        key = (self._mask_items(ignore_limbs), bool(self_collision))
        out = self._mask_cache.get(key)
        if out is None:
            out = self._checked_pairs(ignore_limbs, self_collision)
            if len(self._mask_cache) > 64:
                self._mask_cache.clear()
            self._mask_cache[key] = out
        if isinstance(ignore_limbs, MappingProxyType) and all(
            isinstance(v, tuple) for v in ignore_limbs.values()
        ):
            self._checked_last = (ignore_limbs, self_collision, out)
        return out

    def _checked_pairs(self, ignore_limbs: IgnoreLimbs, self_collision: bool) -> np.ndarray:
        out = np.zeros(len(self._pair_ga), dtype=bool)
        out[: self._n_env] = ~self._mask(ignore_limbs).ravel()
        out[self._n_env :] = self_collision
        out.setflags(write=False)
        return out

    def _joint_frames(self, data) -> tuple[np.ndarray, np.ndarray]:
        """Placements (J, 4, 4) (homogeneous matrices) of the joints carrying shapes and
        bounding-sphere centres [m] (S, 3) of the shapes, world frame (``data.oMi`` read once,
        as a list: half the cost of indexing; the centres from one product of every joint
        with every centre)."""
        oMi = data.oMi.tolist()
        H = np.array([oMi[j].homogeneous for j in self._frame_joints])  # (J, 4, 4)
        c = (H.reshape(-1, 4) @ self._centres_h).take(self._centre_flat)
        return H, c

    def _update_bounds(self, c: np.ndarray, H: np.ndarray, key: object = None) -> None:
        """Lower the distance bounds by the largest motion of each shape since the last call.

        A point within ``radius`` of a shape's bounding centre moves by at most
        ``|delta centre| + |R - R0|_2 * radius`` when the shape's joint turns from ``R0`` to
        ``R``, where ``|R - R0|_2 = 2 sin(angle / 2) = |R - R0|_F / sqrt(2)`` (the two equal
        singular values of a rotation's change; below ``angle``, and from the differences
        alone, without the rounding of an arccos near 1).

        Args:
            c: bounding-sphere centres [m], world, (S, 3).
            H: placements of the joints carrying shapes (:meth:`_joint_frames`), world,
                (J, 4, 4).
            key: the configuration's key (:meth:`nearby`), kept with the poses.
        """
        if self._prev is not None:
            c0, H0, _ = self._prev
            dH = H - H0
            dH *= dH
            dc = c - c0
            dc *= dc
            motion = self._motion  # bodies: 0
            shapes = motion[: len(c)]
            np.sqrt(dc @ _ONES3, out=shapes)  # |delta centre|
            # |R - R0|_F from the squared differences of the rotation blocks
            turn = np.sqrt(dH.reshape(-1, 16) @ _ROTATION_ENTRIES).take(self._frame_of_shape)
            turn *= self._turn_radii
            turn += 1e-9
            shapes += turn
            pair_motion = self._pair_motion  # scratch: fewer allocations
            np.add(motion.take(self._pair_ga), motion.take(self._pair_gb), out=pair_motion)
            self._lb -= pair_motion
            self._unrefreshed += float(shapes.max())
        self._prev = (c, H, key)

    def bounds(self) -> tuple:
        """A copy of the distance lower bounds and of the shape poses they hold at (the
        configuration of the last call), for :meth:`restore_bounds`."""
        return self._lb.copy(), self._prev, self._unrefreshed

    def restore_bounds(self, bounds: tuple) -> None:
        """Go back to the bounds of :meth:`bounds`: still valid, and the next call measures
        the shapes' motion from their configuration. The IK does so when it restarts from a
        configuration searched before (a line search), which is nearer to its next iterate
        than the last configuration searched (another trial's end)."""
        lb, self._prev, self._unrefreshed = bounds
        np.copyto(self._lb, lb)

    def _centre_body_distances(self, c: np.ndarray) -> np.ndarray:
        """Signed distances [m] (S, B) of the points ``c`` [m] (S, 3), world, to the bodies
        (positive outside), as :meth:`planner.geometry.Box.signed_distance` and
        :meth:`planner.geometry.Cylinder.signed_distance` compute them (component by
        component, on the x, y and z column blocks: numpy's reductions over an axis of 3
        cost more than the rest, and a (3 B, B) summing matrix grows with B squared: 1.05 ms
        instead of 0.16 ms a call for the rock wall's 152 bodies)."""
        n_b = len(self.bodies)
        local = c @ self._body_axes - self._body_offset  # (S, 3 B): x of every body, y, z
        q = np.abs(local)
        q -= self._body_half_flat  # excess over the half sizes, columns as local
        cx, cy = self._cyl_x, self._cyl_y
        if len(cx):  # (radial, -inf, axial) excess for the cylinders
            x, y = local[:, cx], local[:, cy]
            q[:, cx] = np.sqrt(x * x + y * y) - self._cyl_radius
            q[:, cy] = -np.inf
        qx, qy, qz = q[:, :n_b], q[:, n_b : 2 * n_b], q[:, 2 * n_b :]  # views
        inside = np.minimum(np.maximum(np.maximum(qx, qy), qz), 0.0)
        np.maximum(q, 0.0, out=q)
        q *= q
        out = qx + qy  # outside: norm of the positive excess
        out += qz
        np.sqrt(out, out=out)
        out += inside
        return out

    def bodies_near(self, points: np.ndarray, distance: float) -> list[int]:
        """Indices of the bodies within ``distance`` [m] (signed: <=) of any of ``points``
        [m] (N, 3), world, by :meth:`planner.geometry.Box.signed_distance` (or the
        cylinder's). Only bodies whose bounding sphere comes within ``distance`` of a point
        are measured: 0.6 ms a call instead of 9.9 ms with the rock wall's 152 bodies."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if not len(self.bodies):
            return []
        maybe = np.flatnonzero(sphere_gaps(pts, self._bpos, self._brad) <= distance + 1e-9)
        return [
            int(i)
            for i in maybe
            if float(np.min(self.bodies[i].signed_distance(pts)[0])) <= distance
        ]

    def _candidates(
        self, data, ignore_limbs, activation, self_collision, gaps: bool = True, key=None
    ) -> np.ndarray:
        """Indices (ascending) of the flat pairs checked whose distance lower bound is below
        ``activation`` [m], after updating the bounds to the configuration of ``data`` (by
        the shapes' motion, then, with ``gaps``, by the bounding-sphere and centre-to-body
        gaps at this configuration). With the ``key`` of the bounds' configuration
        (:meth:`nearby`), the bounds already hold there and its poses are not read again."""
        prev = self._prev
        if key is not None and prev is not None and prev[2] == key:
            c = prev[0]
        else:
            H, c = self._joint_frames(data)
            self._update_bounds(c, H, key)
        checked = self._checked(ignore_limbs, self_collision)
        lb = self._lb
        if not gaps or self._unrefreshed < GAP_REFRESH:
            idx = np.flatnonzero(lb < activation)
            idx = idx[checked.take(idx)]  # fewer elements than lb < activation & checked
            if not gaps or len(idx) <= SMALLEST_WITHOUT_GAPS:
                return idx
        self._unrefreshed = 0.0
        gap, n_env = self._gap, self._n_env
        if n_env:
            gap[:n_env] = (self._centre_body_distances(c) - self._env_pad).ravel()
        if len(gap) > n_env:
            # bounding-sphere gaps: centre distances from one Gram matrix
            # (|x - y|^2 = |x|^2 + |y|^2 - 2 x.y) minus the radii and CENTRE_SLACK
            sq = np.einsum("ij,ij->i", c, c)
            d2 = (sq[:, None] + sq[None]) - 2.0 * (c @ c.T)
            gap[n_env:] = np.sqrt(np.maximum(d2.take(self._self_flat), 0.0)) - self._self_pad
        np.maximum(lb, gap, out=lb)
        return np.flatnonzero((lb < activation) & checked)

    def smallest_distance(
        self,
        data,
        ignore_limbs: IgnoreLimbs = (),
        activation: float = np.inf,
        self_collision: bool = True,
        key: object = None,
    ) -> float:
        """The smallest distance [m] of :meth:`nearby`'s pairs (``inf`` when none is closer
        than ``activation``), equal to ``nearby(...).dist.min()``, with fewer GJK calls: the
        pairs are visited by increasing distance lower bound, and the search stops at the
        first bound at or above the smallest distance found (no witness points). The gaps
        are left out while few bounds are below ``activation`` (after a pair search, the
        pairs below it have exact bounds and the search stops long before the others).
        ``key``: as in :meth:`nearby`."""
        idx = self._candidates(data, ignore_limbs, activation, self_collision, False, key)
        if len(idx) > SMALLEST_WITHOUT_GAPS:
            if key is None:
                self._prev = None  # the motion is already subtracted; now the gaps
            idx = self._candidates(data, ignore_limbs, activation, self_collision, key=key)
        if not len(idx):
            return np.inf
        lb = self._lb
        bounds = lb[idx]
        by_bound = np.argsort(bounds, kind="stable")
        pin.updateGeometryPlacements(self.model, data, self._geom_model, self._geom_data)
        geoms, oMg = self._geoms, self._geom_data.oMg.tolist()
        distance, req, res = coal.distance, self._req, self._res
        ga, gb = self._pair_ga_list, self._pair_gb_list
        best, calls = np.inf, 0
        for k, bound in zip(idx[by_bound].tolist(), bounds[by_bound].tolist(), strict=True):
            if bound >= best:
                break
            res.clear()
            i, j = ga[k], gb[k]
            d = distance(geoms[i], oMg[i], geoms[j], oMg[j], req, res)
            calls += 1
            lb[k] = d
            best = min(best, d)
        self.gjk_calls += calls
        return best if best < activation else np.inf

    def nearby(
        self,
        data,
        ignore_limbs: IgnoreLimbs = (),
        activation: float = np.inf,
        self_collision: bool = True,
        key: object = None,
    ) -> NearbyPairs:
        """The pairs of :meth:`pairs` as arrays, in the same order (environment, then self).

        Args:
            data: Pinocchio data after ``pin.forwardKinematics`` at the configuration.
            ignore_limbs: environment pairs left out (see the module docstring).
            activation: pairs at or beyond this distance [m] are not returned (those whose
                distance lower bound reaches it get no GJK call).
            self_collision: also the robot's self pairs.
            key: an identifier of the configuration ``data`` holds (the IK passes
                ``q.tobytes()``), or ``None``: the poses are not read again when the bounds
                already hold at it (the last call, or :meth:`restore_bounds`, had that key;
                the IK's first step from the configuration its last IK converged at).

        Returns:
            Shape and body (or second shape) indices, signed distances [m], witness points
            [m] and unit normals from ``a`` to ``b``, world frame.
        """
        idx = self._candidates(data, ignore_limbs, activation, self_collision, key=key)
        n_pairs = len(idx)
        if n_pairs:
            pin.updateGeometryPlacements(self.model, data, self._geom_model, self._geom_data)
        dist, kept, p1, p2, n = [], [], [], [], []
        geoms, oMg = self._geoms, self._geom_data.oMg.tolist()
        distance, req, res = coal.distance, self._req, self._res
        # bound once: Boost.Python builds a new bound method (or array view) at every lookup;
        # res.normal is a view into res, which is reused, hence copied
        clear, point1, point2, copy_normal = (
            res.clear,
            res.getNearestPoint1,  # copies
            res.getNearestPoint2,
            res.normal.copy,
        )
        add_dist, add_kept, add_p1, add_p2, add_n = (
            dist.append,
            kept.append,
            p1.append,
            p2.append,
            n.append,
        )
        ga, gb = self._pair_ga_list, self._pair_gb_list
        for k in idx.tolist():
            clear()
            i, j = ga[k], gb[k]
            d = distance(geoms[i], oMg[i], geoms[j], oMg[j], req, res)
            add_dist(d)
            if d < activation:
                add_kept(k)
                add_p1(point1())
                add_p2(point2())
                add_n(copy_normal())
        self.gjk_calls += n_pairs
        dist = np.array(dist, dtype=float)
        self._lb[idx] = dist
        # one conversion (concatenate: faster than np.array's shape discovery)
        witness = (np.concatenate(p1 + p2 + n) if kept else np.empty(0)).reshape(3, -1, 3)
        if len(kept) < n_pairs:
            dist = dist[dist < activation]
        kept = np.array(kept, dtype=int)
        return NearbyPairs(
            self._pair_ga.take(kept),
            self._pair_other.take(kept),
            self._pair_self.take(kept),
            dist,
            witness[0],
            witness[1],
            witness[2],
        )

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
        f = self.nearby(data, ignore_limbs, activation, self_collision)
        return [
            (int(a), int(b), bool(is_self), float(d), p1, p2, n)
            for a, b, is_self, d, p1, p2, n in zip(*f, strict=True)
        ]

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
        f = self.nearby(data, ignore_limbs, activation, self_collision)
        G, h = self.constraint_rows(data, f, margin, self_margin, gain, hold_inside)
        return (G, h, f.dist) if with_clearance else (G, h)

    def constraint_rows(
        self,
        data: pin.Data,
        f: NearbyPairs,
        margin: float = 0.0,
        self_margin: float = 0.0,
        gain: float = 1.0,
        hold_inside: Iterable[str] = (),
    ) -> tuple[np.ndarray, np.ndarray]:
        """The rows ``G`` (A, nv) and ``h`` (A,) [m] of :meth:`linear_constraints` for pairs
        ``f`` found by :meth:`nearby` at the configuration of ``data`` (its Jacobians)."""
        nv = self.model.nv
        a, b, is_self, dist = f.a, f.b, f.is_self, f.dist
        if not len(a):
            return np.zeros((0, nv)), np.zeros(0)
        # data.J holds every joint's Jacobian columns in the WORLD frame (linear velocity of
        # the point at the world origin, angular velocity): a world point p fixed to joint j
        # moves with J_p = (Jv - [p]x Jw) over the columns supporting j, so that
        # n^T J_p = n^T Jv - (n x p)^T Jw.
        J = data.J
        Jv, Jw = J[:3], J[3:]
        support = self._shape_support
        n = f.n
        n_pairs = len(a)
        n_self = int(np.count_nonzero(is_self))
        k = n_pairs - n_self  # nearby lists the self pairs last: rows k: (slices, no masks)
        if n_self and np.count_nonzero(is_self[k:]) < n_self:  # other pairs: self ones last
            order = np.argsort(is_self, kind="stable")
            G, h = self.constraint_rows(
                data, type(f)(*(x[order] for x in f)), margin, self_margin, gain, hold_inside
            )
            back = np.argsort(order)
            return G[back], h[back]
        if n_self:  # both cross products at once: the same elementwise products
            cross = _cross(np.concatenate((n, n[k:])), np.concatenate((f.p1, f.p2[k:])))
            G = (n @ Jv - cross[:n_pairs] @ Jw) * support.take(a, axis=0)
            ns = n[k:]
            G[k:] -= (ns @ Jv - cross[n_pairs:] @ Jw) * support.take(b[k:], axis=0)
            m = np.full(n_pairs, margin, dtype=float)
            m[k:] = self_margin
        else:
            G = (n @ Jv - _cross(n, f.p1) @ Jw) * support.take(a, axis=0)
            m = np.full(n_pairs, margin)
        pinned = self._pinned(hold_inside)
        if pinned is not None:
            hold = pinned.take(a)
            if n_self:
                hold[k:] |= pinned.take(b[k:])
            m = np.where(hold, np.minimum(m, np.maximum(dist, 0.0)), m)
        h = gain * (dist - m)
        return G, h

    def _pinned(self, hold_inside: Iterable[str]) -> np.ndarray | None:
        """Boolean (S,): the distal shapes of the limbs ``hold_inside``, or ``None`` if none
        (cached per distinct tuple of names)."""
        key = tuple(hold_inside)
        cache = self._pinned_cache
        if key in cache:
            return cache[key]
        pinned = np.zeros(len(self.shapes.shapes), dtype=bool)
        for limb in key:
            pinned |= self.shapes.distal[limb]
        out = pinned if pinned.any() else None
        if out is not None:
            out.setflags(write=False)
        if len(cache) > 64:
            cache.clear()
        cache[key] = out
        return out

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
