"""A PyBullet world built from a robot profile and scene bodies: independent checks, pictures.

The planner itself works with Pinocchio and the analytic bodies of :mod:`planner.geometry`; this
module rebuilds the same robot and scene in PyBullet, a separate engine, so that tests can check
the planner's collision handling against another implementation and so that plans can be drawn
headlessly (``ER_TINY_RENDERER``, no display needed).

Frames and conventions:

* World frame: z up, the frame of :mod:`planner.geometry` bodies and of Pinocchio's ``oMf``.
* A configuration ``q`` is a Pinocchio configuration of the robot's free-flyer model,
  ``[x, y, z, qx, qy, qz, qw, joint angles in Pinocchio order]``, whose base pose is the pose
  of the URDF *root link frame* in the world [m, unit quaternion]. PyBullet places a base by
  its *inertial* frame; :meth:`PyBulletWorld.set_configuration` converts between the two with
  the root link's local inertial frame, so that link frames agree with Pinocchio's.
* Joints are matched by name between the URDF (PyBullet) and the Pinocchio model.

Collision shapes: PyBullet uses the URDF's collision meshes as convex hulls (one per mesh), so
distances to a concave link are those of its hull; boxes and cylinders are exact primitives.
Signed distances are positive apart and negative in penetration [m].

Collision margin. Bullet grows every convex hull it builds from a URDF mesh by a 1 mm sphere
(:data:`URDF_HULL_MARGIN`), and PyBullet 3.2.7's ``p.changeDynamics(collisionMargin=...)``
changes it on the base link only (measured: ``getDynamicsInfo`` and the distances of the other
links unchanged). Unshrunk, PyBullet's link-link distances were 1.95-2.00 mm below those of the
planner's hulls (:mod:`planner.collision`, the same hulls) and its link-body distances 1.0 mm
below: the pairs the planner lets touch pushed on each other with kN forces. With
``exact_hulls`` (the default) each mesh is replaced by its convex hull eroded by the margin
(:func:`eroded_hull`), so that the eroded hull plus Bullet's margin is the planner's hull (up to
rounded edges), URDF cylinders are loaded as Bullet's implicit cylinders rather than margin-grown
hulls of a polygon (``URDF_USE_IMPLICIT_CYLINDER``), and the scene boxes get a zero margin
(Bullet keeps a box's margin inside its half extents, which only rounds its edges and corners
by 1 mm). Measured then on every third state of Talos' 0.35 m step-ladder plan (PyBullet minus
coal, pairs within 3 cm): self pairs 0.000 to +0.26 mm (median +0.02), link-box 0.000 to
+0.53 mm (median +0.01; the largest at a gripper's corner, which the margin rounds),
link-cylinder -0.001 to +0.18 mm; G1 self pairs up to +0.34 mm (its implicit shoulder
cylinders' rims). PyBullet is never closer than the planner by more than 1 um.

Each world owns its own physics client (``p.DIRECT`` by default), never PyBullet's shared
default client, so several worlds can coexist; close them with :meth:`PyBulletWorld.close` or a
``with`` block.
"""

from __future__ import annotations

import math
import re
import tempfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import coal
import numpy as np
import pinocchio as pin
import pybullet as p
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

from planner.collision import srdf_disabled_pairs
from planner.exceptions import FrameNotFound, InvalidInput, PlannerError
from planner.geometry import Body, Box, Cylinder
from planner.robot import Robot

ROBOT_RGBA = (0.82, 0.82, 0.85, 1.0)
"""Colour of the robot's links (light grey), RGBA in [0, 1]."""

BODY_RGBA = (0.85, 0.45, 0.15, 1.0)
"""Colour of the scene bodies (orange), RGBA in [0, 1]."""

URDF_HULL_MARGIN = 1e-3
"""[m] Bullet's collision margin on the convex hulls PyBullet builds from URDF meshes (its
``gUrdfDefaultCollisionMargin``): a hull's surface lies this far outside its vertices' hull."""

_PACKAGE_URI = re.compile(r"package://([^\"'<>\s]+)")
_MESH = re.compile(r'<mesh\s+filename="([^"]+)"(?:\s+scale="([^"]+)")?\s*/>')


@dataclass(frozen=True)
class Camera:
    """An orbit camera looking at ``target``.

    Attributes:
        target: point looked at, world frame [m], shape (3,).
        distance: distance from the camera to ``target`` [m].
        yaw: azimuth of the camera about the world z axis [deg], PyBullet's convention
            (``computeViewMatrixFromYawPitchRoll``); the default 45 is a front-left 3/4 view of
            a robot facing +x.
        pitch: elevation [deg], negative looks down.
        fov: vertical field of view [deg].
        near: near clipping plane [m].
        far: far clipping plane [m].
    """

    target: tuple[float, float, float] = (0.0, 0.0, 0.9)
    distance: float = 3.5
    yaw: float = 45.0
    pitch: float = -20.0
    fov: float = 50.0
    near: float = 0.05
    far: float = 50.0


@dataclass(frozen=True)
class Proximity:
    """The closest pair between a robot link and another shape.

    Attributes:
        distance: signed distance [m]; negative is penetration; ``inf`` if nothing lies within
            the query's ``max_distance``.
        link: name of the robot link (URDF link name), or ``None`` if ``distance`` is ``inf``.
        other: name of the other shape: a scene body's name (``bodies[i]`` if unnamed) or, for
            self-collision, the other link's name; ``None`` if ``distance`` is ``inf``.
        body_index: index of the scene body in the world's ``bodies``, ``None`` for self pairs.
        point_on_link: closest point on the link, world frame [m], shape (3,).
        point_on_other: closest point on the other shape, world frame [m], shape (3,).
    """

    distance: float
    link: str | None = None
    other: str | None = None
    body_index: int | None = None
    point_on_link: np.ndarray | None = None
    point_on_other: np.ndarray | None = None

    def __repr__(self) -> str:
        if self.link is None:
            return "Proximity(inf)"
        return f"Proximity({self.distance:+.4f} m, {self.link!r} <-> {self.other!r})"


_LINK = r'<link\s+name="{}"\s*>(.*?)</link>'
_COLLISION = re.compile(r"<collision>(.*?)</collision>", re.S)
_SPHERE = re.compile(r'<sphere\s+radius="([^"]+)"\s*/>')
_XYZ = re.compile(r'<origin\s+xyz="([^"]+)"')


_ANY_LINK = re.compile(r'<link\s+name="([^"]+)"\s*(?:/>|>(.*?)</link>)', re.S)
_INERTIAL = (
    '<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{m}"/>'
    '<inertia ixx="{i}" ixy="0" ixz="0" iyy="{i}" iyz="0" izz="{i}"/></inertial>'
)


def massless_inertials(text: str, mass: float = 1e-2, inertia: float = 1.0) -> str:
    """URDF ``text`` with an explicit inertial of ``mass`` on every link that has none.

    PyBullet gives a link without ``<inertial>`` a mass of 1 kg and an inertia of 1 kg m^2
    (its "No inertial data for link, using mass=1" warning), where Pinocchio gives it none:
    G1's sensor frames (``imu_in_torso``, ``imu_in_pelvis``, ``d435_link``, ``mid360_link``)
    added 4 kg to its 33 kg in the simulation, 3 kg of it on the torso and head, which the
    planned torques do not carry (0.6 x step-ladder plan: a left-hand swing saturated the
    waist pitch and missed its rail by 118 mm; made, within 27 mm, without the extra mass).
    The masses are corrected, the inertia is PyBullet's default kept: with 1e-3 kg m^2 on
    ``imu_in_pelvis`` the pelvis (PyBullet's base) was light enough that both hip pitches
    saturated within 10 ms of standing still under the executor's joint PD; 0.1 kg m^2 was
    stable. Talos's URDF has an inertial on every link (unchanged).

    Args:
        text: URDF text (links inside XML comments are skipped).
        mass: mass [kg] given to such links (PyBullet needs a positive one on a child link).
        inertia: diagonal inertia [kg m^2] given to them.
    """
    block = _INERTIAL.format(m=f"{mass:g}", i=f"{inertia:g}")
    comments = [(m.start(), m.end()) for m in re.finditer(r"<!--.*?-->", text, re.S)]
    out, last = [], 0
    for m in _ANY_LINK.finditer(text):
        inside = any(a <= m.start() < b for a, b in comments)
        if inside or "<inertial" in (m.group(2) or ""):
            continue
        out.append(text[last : m.start()])
        out.append(f'<link name="{m.group(1)}">{block}{m.group(2) or ""}</link>')
        last = m.end()
    out.append(text[last:])
    return "".join(out)


def eroded_hull(points: np.ndarray, margin: float) -> np.ndarray:
    """Vertices of the convex hull of ``points`` with every face moved inward by ``margin``.

    The eroded hull grown by a sphere of radius ``margin`` (Bullet's collision margin) is the
    original hull with its edges and corners rounded by ``margin``: the same surface wherever
    the closest point lies on a face, at most a fraction of ``margin`` inside it near an edge.

    Args:
        points: vertices [m], shape (N, 3), N >= 4 and not coplanar.
        margin: inward offset of the faces [m], >= 0.

    Returns:
        The eroded hull's vertices [m], shape (K, 3). K is about 4 times the hull's vertex
        count: a vertex where k of qhull's triangular facets meet becomes k - 2 vertices
        (Talos' collision meshes: 131-953 hull vertices, 484-3772 eroded).

    Raises:
        InvalidInput: the hull's inscribed sphere is not larger than ``margin`` (nothing would
            be left), or the points span no volume.
    """
    pts = np.asarray(points, dtype=float)
    try:
        hull = ConvexHull(pts)
    except QhullError as e:  # flat or degenerate input
        raise InvalidInput("points", pts.shape, f"span no volume ({e})") from None
    if margin == 0.0:
        return pts[hull.vertices]
    # qhull's facets: unit outward normal n and offset d, inside is n . x + d <= 0
    eq = np.unique(hull.equations, axis=0)
    eq[:, 3] += margin
    # the inscribed sphere's centre (Chebyshev centre) is strictly inside the eroded hull
    res = linprog(
        np.array([0.0, 0.0, 0.0, -1.0]),
        A_ub=np.column_stack([eq[:, :3], np.ones(len(eq))]),
        b_ub=-eq[:, 3],
        bounds=[(None, None)] * 3 + [(0.0, None)],
    )
    if res.status != 0 or res.x[3] <= 1e-9:
        raise InvalidInput("margin", margin, "is not smaller than the hull's inscribed radius")
    corners = HalfspaceIntersection(eq, res.x[:3]).intersections
    return corners[ConvexHull(corners).vertices]


def _hull_stl(points: np.ndarray) -> bytes:
    """A binary STL of the convex hull of ``points`` [m] (outward triangle normals)."""
    hull = ConvexHull(points)
    tri = points[hull.simplices]  # (T, 3, 3)
    normal = hull.equations[:, :3]
    # orient each triangle counter-clockwise seen from outside
    flip = np.einsum("ij,ij->i", np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), normal) < 0
    tri[flip] = tri[flip][:, [0, 2, 1]]
    record = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    record["n"], record["v"] = normal, tri
    return b"brlv eroded hull".ljust(80, b" ") + np.uint32(len(tri)).tobytes() + record.tobytes()


@lru_cache(maxsize=512)
def _eroded_mesh_stl(path: str, scale: tuple[float, float, float], margin: float) -> bytes:
    """The binary STL of :func:`eroded_hull` of a mesh file's vertices (loaded as Pinocchio
    does, with coal), scaled, in the mesh frame [m]; cached per file, scale and margin: the
    hulls are built once per process, not at every world's load (they were 0.34 s of a
    0.63 s Talos world)."""
    mesh = coal.MeshLoader().load(path, np.array(scale, dtype=float))
    return _hull_stl(eroded_hull(np.asarray(mesh.vertices(), dtype=float), margin))


def eroded_mesh_urdf(text: str, directory: str | Path, margin: float = URDF_HULL_MARGIN) -> str:
    """URDF ``text`` whose collision meshes are their convex hulls eroded by ``margin``.

    Each ``<mesh>`` inside a ``<collision>`` (not in an XML comment) is replaced by a binary
    STL in ``directory`` holding :func:`eroded_hull` of its vertices, scaled (the new mesh has
    no ``scale``). Bullet builds the hull of those vertices and grows it by its margin
    (:data:`URDF_HULL_MARGIN`), which gives back the mesh's hull: the hull the planner's
    collision model (:mod:`planner.collision`) uses. Visual meshes are unchanged.

    Args:
        text: URDF text whose mesh file names are absolute paths (no ``package://``).
        directory: where the STL files are written (e.g. a temporary directory that lives until
            PyBullet has loaded the URDF).
        margin: inward offset [m].
    """
    directory = Path(directory)
    comments = [(m.start(), m.end()) for m in re.finditer(r"<!--.*?-->", text, re.S)]
    written: dict[tuple, str] = {}

    def replace_mesh(m: re.Match) -> str:
        scale = tuple(float(v) for v in m.group(2).split()) if m.group(2) else (1.0, 1.0, 1.0)
        key = (m.group(1), scale)
        if key not in written:
            out = directory / f"eroded_hull_{len(written)}.stl"
            out.write_bytes(_eroded_mesh_stl(m.group(1), scale, float(margin)))
            written[key] = str(out)
        return f'<mesh filename="{written[key]}"/>'

    out, last = [], 0
    for m in re.finditer(r"<collision\b.*?</collision>", text, re.S):
        if any(a <= m.start() < b for a, b in comments):
            continue
        out.append(text[last : m.start()])
        out.append(_MESH.sub(replace_mesh, m.group(0)))
        last = m.end()
    out.append(text[last:])
    return "".join(out)


def sole_box_urdf(text: str, link: str) -> str:
    """URDF ``text`` with ``link``'s collision spheres replaced by the box that spans them.

    G1's soles are four 5 mm spheres at the corners (heel x = -0.05 m, toe x = 0.12 m in the
    ankle roll link): on a step-ladder tread, whose front edge lies under the middle of the
    planned foothold (the heel overhangs), only the toe spheres touched it in PyBullet, so the
    whole support was a line 8.5 cm in front of the contact frame, outside the CoP range
    ``l_x`` the planner used, and the loaded foot tipped about it (0.6 x plan, right foot
    loaded on step 1: 40 mm slip; 1.5 mm with the box). A box is the
    flat sole those spheres stand for: it rests on the tread's edge as a real sole does.
    Links with any collision other than spheres, or without collisions, are left unchanged.

    Args:
        text: URDF text.
        link: name of the foot link.
    """
    m = re.search(_LINK.format(re.escape(link)), text, re.S)
    if m is None:
        return text
    body = m.group(1)
    cols = _COLLISION.findall(body)
    if not cols:
        return text
    pts, radii = [], []
    for col in cols:
        sphere, xyz = _SPHERE.search(col), _XYZ.search(col)
        if sphere is None:  # a mesh, box or cylinder: a real sole shape, keep it
            return text
        pts.append([float(v) for v in xyz.group(1).split()] if xyz else [0.0, 0.0, 0.0])
        radii.append(float(sphere.group(1)))
    pts, r = np.array(pts), max(radii)
    lo, hi = pts.min(axis=0) - r, pts.max(axis=0) + r
    c, size = (lo + hi) / 2, hi - lo
    box = (
        f'<collision><origin xyz="{c[0]:.6g} {c[1]:.6g} {c[2]:.6g}" rpy="0 0 0"/>'
        f'<geometry><box size="{size[0]:.6g} {size[1]:.6g} {size[2]:.6g}"/></geometry>'
        "</collision>"
    )
    new_body = re.sub(r"\s*<collision>.*?</collision>", "", body, flags=re.S)
    new_body = new_body.rstrip() + "\n    " + box + "\n  "
    return text[: m.start(1)] + new_body + text[m.end(1) :]


class PyBulletWorld:
    """A PyBullet copy of a robot and its scene bodies, with its own physics client.

    Args:
        robot: robot profile (:func:`planner.robot.load_robot`).
        bodies: static scene bodies (boxes and cylinders), world frame.
        gui: open PyBullet's GUI instead of ``p.DIRECT`` (needs a display).
        timestep: physics timestep [s] (only used if the world is stepped).
        sole_boxes: a foot link whose collision geometry is only spheres gets one box
            spanning them instead (:func:`sole_box_urdf`; G1); feet with meshes (Talos) are
            unchanged. For simulating contacts, not for checking the planner's collisions.
        exact_hulls: collision shapes whose surface is the planner's (module docstring,
            "Collision margin"): mesh hulls eroded by Bullet's margin (:func:`eroded_mesh_urdf`),
            URDF cylinders implicit, scene bodies without a margin (the default).
            ``False`` loads the URDF's meshes as they are: every mesh hull 1 mm larger than
            the planner's.

    Attributes:
        robot: the robot profile.
        bodies: the scene bodies, as given.
        client: PyBullet physics client id.
        robot_id: PyBullet body id of the robot.
        body_ids: PyBullet body ids of the scene bodies, in the order of ``bodies``.
        link_names: URDF link names, indexed by PyBullet link index + 1 (root link first).
    """

    def __init__(
        self,
        robot: Robot,
        bodies: Iterable[Body] = (),
        *,
        gui: bool = False,
        timestep: float = 1e-3,
        sole_boxes: bool = False,
        exact_hulls: bool = True,
    ):
        self.robot = robot
        self.sole_boxes = bool(sole_boxes)
        self.exact_hulls = bool(exact_hulls)
        self.bodies: tuple[Body, ...] = tuple(bodies)
        self.client = -1
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        if self.client < 0:
            raise PlannerError("could not connect to a PyBullet physics server")
        try:
            p.setGravity(0, 0, -9.81, physicsClientId=self.client)
            p.setTimeStep(timestep, physicsClientId=self.client)
            self.robot_id = self._load_robot()
            self._map_joints()
            self._set_self_collision_filter()
            self.body_ids = tuple(self._add_body(b) for b in self.bodies)
            self.set_configuration(robot.q_reference)
        except BaseException:
            self.close()
            raise

    # -- construction -----------------------------------------------------------------------
    def _load_robot(self) -> int:
        """Load a copy of the URDF whose ``package://`` URIs are absolute paths."""
        text = Path(self.robot.urdf_path).read_text()

        def resolve(match: re.Match) -> str:
            rel = match.group(1)
            for d in self.robot.package_dirs:
                candidate = Path(d) / rel
                if candidate.exists():
                    return str(candidate)
            raise FileNotFoundError(
                f"{match.group(0)} (from {self.robot.urdf_path}) is not under any of "
                f"{self.robot.package_dirs}"
            )

        text = _PACKAGE_URI.sub(resolve, text)
        text = massless_inertials(text)
        if self.sole_boxes:
            for lb in self.robot.limbs.values():
                if lb.kind == "foot":
                    text = sole_box_urdf(text, lb.parent_link)
        flags = p.URDF_USE_INERTIA_FROM_FILE | p.URDF_USE_SELF_COLLISION
        if self.exact_hulls:
            flags |= p.URDF_USE_IMPLICIT_CYLINDER
        # PyBullet reads the meshes while loading, so the copies are removed right after.
        with tempfile.TemporaryDirectory(prefix="brlv_urdf_") as tmp:
            if self.exact_hulls:
                text = eroded_mesh_urdf(text, tmp)
            path = Path(tmp) / Path(self.robot.urdf_path).name
            path.write_text(text)
            body = p.loadURDF(
                str(path), useFixedBase=False, flags=flags, physicsClientId=self.client
            )
        if body < 0:
            raise PlannerError(f"PyBullet could not load {self.robot.urdf_path}")
        c = self.client
        n = p.getNumJoints(body, physicsClientId=c)
        root = p.getBodyInfo(body, physicsClientId=c)[0].decode()
        links = [p.getJointInfo(body, i, physicsClientId=c)[12].decode() for i in range(n)]
        self.link_names: tuple[str, ...] = (root, *links)
        self._link_index = {name: i - 1 for i, name in enumerate(self.link_names)}
        self._link_parent = {
            i: p.getJointInfo(body, i, physicsClientId=c)[16] for i in range(n)
        }  # PyBullet link index -> parent link index (-1 is the root)
        self._fixed = {
            i for i in range(n) if p.getJointInfo(body, i, physicsClientId=c)[2] == p.JOINT_FIXED
        }  # links attached to their parent by a fixed joint
        self._collision_links = tuple(
            i for i in range(-1, n) if p.getCollisionShapeData(body, i, physicsClientId=c)
        )
        # root link frame -> inertial frame (PyBullet's base pose is the inertial frame)
        info = p.getDynamicsInfo(body, -1, physicsClientId=c)
        self._link_T_inertial = (tuple(info[3]), tuple(info[4]))
        inertial_T_link = p.invertTransform(*self._link_T_inertial)
        self._inertial_p_link = np.array(inertial_T_link[0])
        self._inertial_R_link = np.array(p.getMatrixFromQuaternion(inertial_T_link[1])).reshape(
            3, 3
        )
        for i in range(-1, n):
            p.changeVisualShape(body, i, rgbaColor=ROBOT_RGBA, physicsClientId=c)
        return body

    def _map_joints(self) -> None:
        """Match the Pinocchio joints to PyBullet joints by name."""
        model, c = self.robot.model, self.client
        by_name = {}
        for i in range(p.getNumJoints(self.robot_id, physicsClientId=c)):
            info = p.getJointInfo(self.robot_id, i, physicsClientId=c)
            if info[2] != p.JOINT_FIXED:
                by_name[info[1].decode()] = i
        pb_indices, q_indices = [], []
        for j in range(2, model.njoints):  # 0 is the universe, 1 the free flyer
            name = model.names[j]
            if model.joints[j].nq != 1:
                raise InvalidInput("robot", name, "only 1-DoF joints (nq = 1) are supported")
            if name not in by_name:
                raise FrameNotFound(name, by_name)
            pb_indices.append(by_name.pop(name))
            q_indices.append(model.joints[j].idx_q)
        if by_name:
            raise InvalidInput("robot", sorted(by_name), "PyBullet joints unknown to Pinocchio")
        self._pb_joints = pb_indices
        self._q_indices = np.array(q_indices, dtype=int)
        # No velocity motors: the world is used kinematically.
        p.setJointMotorControlArray(
            self.robot_id,
            pb_indices,
            p.VELOCITY_CONTROL,
            forces=[0.0] * len(pb_indices),
            physicsClientId=c,
        )

    def _rigid_group(self, link: int) -> int:
        """Index of the first link up the tree reached through a movable joint (or the root)."""
        while link >= 0 and link in self._fixed:
            link = self._link_parent[link]
        return link

    def _set_self_collision_filter(self) -> None:
        """Pick the link pairs checked for self-collision; disable the others in the simulation.

        Ignored pairs: links on the same rigid body or on adjacent rigid bodies (joined by one
        movable joint), the pairs the robot's SRDF disables (as the planner's collision model,
        :func:`planner.collision.srdf_disabled_pairs`: adjacent or never colliding on the
        real meshes), and pairs already penetrating at the robot's reference configuration
        (the ``Default`` rule of MoveIt's SRDF), which are modelling overlaps. Without the
        SRDF rule, Talos's ``arm_right_5_link`` hull penetrated ``wrist_right_ft_link``'s by
        3.4 mm at a planned wrist angle of the step ladder (reach state 11 at torque scale
        0.6): a 23.7 kN self-contact that pushed the grasping hand with 1.7 kN (planned:
        89 N) and made the robot fall in 0.25 s.
        """
        srdf = srdf_disabled_pairs(self.robot)
        name = {i: self.link_names[i + 1] for i in self._collision_links}
        group = {i: self._rigid_group(i) for i in self._collision_links}
        parent_group = {
            g: (self._rigid_group(self._link_parent[g]) if g >= 0 else None)
            for g in set(group.values())
        }
        candidates = []
        for a_i, a in enumerate(self._collision_links):
            for b in self._collision_links[a_i + 1 :]:
                ga, gb = group[a], group[b]
                if ga == gb or parent_group[ga] == gb or parent_group[gb] == ga:
                    continue
                if frozenset((name[a], name[b])) in srdf:
                    continue
                candidates.append((a, b))
        self._self_pairs: tuple[tuple[int, int], ...] = tuple(candidates)
        self._set_q(self.robot.check_configuration(self.robot.q_reference))
        kept = [pair for pair in candidates if self._pair_distance(*pair, 0.0) is None]
        kept_set = set(kept)
        self._self_pairs = tuple(kept)
        for a_i, a in enumerate(self._collision_links):
            for b in self._collision_links[a_i + 1 :]:
                if (a, b) not in kept_set:
                    p.setCollisionFilterPair(
                        self.robot_id, self.robot_id, a, b, 0, physicsClientId=self.client
                    )

    def _add_body(self, body: Body) -> int:
        """Create a static multibody for a scene body."""
        c = self.client
        if isinstance(body, Box):
            half = body.half_extents.tolist()
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = p.createVisualShape(
                p.GEOM_BOX, halfExtents=half, rgbaColor=BODY_RGBA, physicsClientId=c
            )
        elif isinstance(body, Cylinder):
            col = p.createCollisionShape(
                p.GEOM_CYLINDER, radius=body.radius, height=body.length, physicsClientId=c
            )
            vis = p.createVisualShape(
                p.GEOM_CYLINDER,
                radius=body.radius,
                length=body.length,
                rgbaColor=BODY_RGBA,
                physicsClientId=c,
            )
        else:
            raise InvalidInput("bodies", body, "must be a planner.geometry Box or Cylinder")
        quat = pin.Quaternion(np.asarray(body.rotation)).normalized().coeffs()  # x, y, z, w
        body_id = p.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=col,
            baseVisualShapeIndex=vis,
            basePosition=body.position.tolist(),
            baseOrientation=quat.tolist(),
            physicsClientId=c,
        )
        if self.exact_hulls:  # sharp edges and corners (the margin only rounds them)
            p.changeDynamics(body_id, -1, collisionMargin=0.0, physicsClientId=c)
        return body_id

    # -- configuration ----------------------------------------------------------------------
    def _check_open(self) -> None:
        if self.client < 0:
            raise PlannerError("this PyBulletWorld is closed")

    def _set_q(self, q: np.ndarray) -> None:
        quat = q[3:7]
        norm = float(np.linalg.norm(quat))
        if abs(norm - 1.0) > 1e-3:
            raise InvalidInput("q", q[3:7].tolist(), "base quaternion q[3:7] must have unit norm")
        world_T_inertial = p.multiplyTransforms(
            q[:3].tolist(), (quat / norm).tolist(), *self._link_T_inertial
        )
        c = self.client
        p.resetBasePositionAndOrientation(self.robot_id, *world_T_inertial, physicsClientId=c)
        p.resetBaseVelocity(self.robot_id, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        p.resetJointStatesMultiDof(
            self.robot_id,
            self._pb_joints,
            targetValues=[[v] for v in q[self._q_indices]],
            targetVelocities=[[0.0]] * len(self._pb_joints),
            physicsClientId=c,
        )

    def set_configuration(self, q: np.ndarray) -> None:
        """Place the robot at Pinocchio configuration ``q`` (zero velocities).

        Args:
            q: configuration, shape (nq,): root link position in the world [m], its orientation
                as a unit quaternion (x, y, z, w), then the joint angles [rad] in Pinocchio order.

        Raises:
            InvalidInput: ``q`` has the wrong shape, is not finite, or its quaternion is not
                (close to) unit norm.
        """
        self._check_open()
        self._set_q(self.robot.check_configuration(q))

    def link_pose(self, link_name: str) -> tuple[np.ndarray, np.ndarray]:
        """World pose of a URDF link's frame at the current configuration.

        Args:
            link_name: URDF link name (the Pinocchio frame of the same name).

        Returns:
            ``(position, rotation)``: origin [m], shape (3,), and rotation matrix mapping link
            vectors to world vectors, shape (3, 3), both in the world frame.

        Raises:
            FrameNotFound: no link has that name (the message lists them).
        """
        self._check_open()
        if link_name not in self._link_index:
            raise FrameNotFound(link_name, self.link_names)
        index, c = self._link_index[link_name], self.client
        if index < 0:
            pos, orn = p.getBasePositionAndOrientation(self.robot_id, physicsClientId=c)
            inertial_T_link = p.invertTransform(*self._link_T_inertial)
            pos, orn = p.multiplyTransforms(pos, orn, *inertial_T_link)
        else:
            state = p.getLinkState(
                self.robot_id, index, computeForwardKinematics=True, physicsClientId=c
            )
            pos, orn = state[4], state[5]
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return np.array(pos), rot

    def base_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Pose and velocity of the root link frame (not PyBullet's inertial base frame).

        Returns:
            ``(position, rotation, linear velocity, angular velocity)``: origin [m], (3,);
            rotation matrix link -> world, (3, 3); velocity of the origin [m/s], (3,); angular
            velocity [rad/s], (3,); all in the world frame.
        """
        self._check_open()
        c = self.client
        pos_i, orn_i = p.getBasePositionAndOrientation(self.robot_id, physicsClientId=c)
        v_i, w = p.getBaseVelocity(self.robot_id, physicsClientId=c)
        R_i = np.array(p.getMatrixFromQuaternion(orn_i)).reshape(3, 3)
        R = R_i @ self._inertial_R_link
        r = R_i @ self._inertial_p_link  # inertial origin -> link origin, world axes
        w = np.asarray(w)
        v = np.asarray(v_i) + np.array(
            [w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]]
        )
        return np.asarray(pos_i) + r, R, v, w

    # -- collision queries ------------------------------------------------------------------
    def _excluded(self, names: Iterable[str]) -> set[int]:
        """PyBullet indices of ``names`` and of every link rigidly attached to them."""
        if isinstance(names, str):
            names = (names,)
        groups = set()
        for name in names:
            if name not in self._link_index:
                raise FrameNotFound(name, self.link_names)
            groups.add(self._rigid_group(self._link_index[name]))
        return {i for i in self._collision_links if self._rigid_group(i) in groups}

    def _pose(self, q: np.ndarray | None) -> None:
        # resetJointState updates the colliders' world transforms: getClosestPoints needs no
        # performCollisionDetection afterwards.
        self._check_open()
        if q is not None:
            self.set_configuration(q)

    def closest_distance(
        self,
        q: np.ndarray | None,
        max_distance: float = 0.5,
        exclude_links: Iterable[str] = (),
    ) -> Proximity:
        """Smallest signed distance between the robot's links and the scene bodies.

        Args:
            q: configuration to check (see :meth:`set_configuration`), or ``None`` for the
                current one.
            max_distance: pairs farther apart than this [m] are not reported.
            exclude_links: URDF link names to ignore, with every link rigidly attached to
                them (so ``right_sole_link`` also drops the foot's mesh link); e.g. the limbs
                in contact.

        Returns:
            The closest link-body pair; its ``distance`` is ``inf`` if no pair is within
            ``max_distance``.
        """
        self._pose(q)
        skip = self._excluded(exclude_links)
        best = Proximity(math.inf)
        for k, body_id in enumerate(self.body_ids):
            points = p.getClosestPoints(
                self.robot_id, body_id, max_distance, physicsClientId=self.client
            )
            for pt in points:
                if pt[3] in skip or pt[8] >= best.distance:
                    continue
                best = Proximity(
                    distance=float(pt[8]),
                    link=self.link_names[pt[3] + 1],
                    other=self.bodies[k].name or f"bodies[{k}]",
                    body_index=k,
                    point_on_link=np.array(pt[5]),
                    point_on_other=np.array(pt[6]),
                )
        return best

    def _pair_distance(self, a: int, b: int, max_distance: float) -> tuple | None:
        points = p.getClosestPoints(
            self.robot_id,
            self.robot_id,
            max_distance,
            linkIndexA=a,
            linkIndexB=b,
            physicsClientId=self.client,
        )
        return min(points, key=lambda pt: pt[8]) if points else None

    def self_collision_distance(
        self,
        q: np.ndarray | None,
        max_distance: float = 0.05,
        exclude_links: Iterable[str] = (),
        exclude_pairs: Iterable[tuple[str, str]] = (),
    ) -> Proximity:
        """Smallest signed distance between two robot links that may collide.

        Checked pairs exclude links on the same or adjacent rigid bodies and pairs that already
        overlap at the robot's reference configuration (see :attr:`self_collision_pairs`).

        Args:
            q: configuration to check, or ``None`` for the current one.
            max_distance: pairs farther apart than this [m] are not reported.
            exclude_links: URDF link names to ignore, with every link rigidly attached to them.
            exclude_pairs: URDF link-name pairs (either order) not to check, e.g. the SRDF's
                ``disable_collisions``.

        Returns:
            The closest link pair (``other`` is the second link); ``distance`` is ``inf`` if no
            pair is within ``max_distance``.
        """
        self._pose(q)
        skip = self._excluded(exclude_links)
        skip_pairs = {frozenset(p) for p in exclude_pairs}
        best = Proximity(math.inf)
        for a, b in self._self_pairs:
            if a in skip or b in skip:
                continue
            if (
                skip_pairs
                and frozenset((self.link_names[a + 1], self.link_names[b + 1])) in skip_pairs
            ):
                continue
            pt = self._pair_distance(a, b, max_distance)
            if pt is not None and pt[8] < best.distance:
                best = Proximity(
                    distance=float(pt[8]),
                    link=self.link_names[a + 1],
                    other=self.link_names[b + 1],
                    point_on_link=np.array(pt[5]),
                    point_on_other=np.array(pt[6]),
                )
        return best

    @property
    def joint_indices(self) -> tuple[int, ...]:
        """PyBullet joint indices of the actuated joints, in Pinocchio's order."""
        return tuple(self._pb_joints)

    @property
    def q_indices(self) -> np.ndarray:
        """Indices in a Pinocchio configuration of those joints' angles (read-only)."""
        out = np.array(self._q_indices)
        out.setflags(write=False)
        return out

    @property
    def self_collision_pairs(self) -> tuple[tuple[str, str], ...]:
        """Link pairs checked by :meth:`self_collision_distance` (URDF link names)."""
        return tuple((self.link_names[a + 1], self.link_names[b + 1]) for a, b in self._self_pairs)

    # -- rendering --------------------------------------------------------------------------
    def default_camera(self) -> Camera:
        """A 3/4 view framing the robot (at its current configuration) and the scene bodies."""
        self._check_open()
        c = self.client
        boxes = [p.getAABB(self.robot_id, i, physicsClientId=c) for i in self._collision_links]
        rlo = np.min([b[0] for b in boxes], axis=0)
        rhi = np.max([b[1] for b in boxes], axis=0)
        lo, hi = rlo, rhi
        for body_id in self.body_ids:
            blo, bhi = p.getAABB(body_id, physicsClientId=c)
            lo, hi = np.minimum(lo, blo), np.maximum(hi, bhi)
        # very large bodies (floors) must not push the camera away: clip to 2 m around the robot
        centre = (rlo + rhi) / 2
        lo, hi = np.maximum(lo, centre - 2.0), np.minimum(hi, centre + 2.0)
        target = (lo + hi) / 2
        radius = float(np.linalg.norm(hi - lo) / 2)
        fov = Camera.fov
        distance = max(1.0, radius / math.tan(math.radians(fov / 2)))
        return Camera(target=tuple(float(x) for x in target), distance=distance)

    def render(
        self, width: int = 320, height: int = 240, camera: Camera | None = None
    ) -> np.ndarray:
        """Picture of the world at the current configuration, without a display.

        Args:
            width: image width [px].
            height: image height [px].
            camera: viewpoint; ``None`` uses :meth:`default_camera`.

        Returns:
            RGB image, ``uint8``, shape (height, width, 3).
        """
        self._check_open()
        if width <= 0 or height <= 0:
            raise InvalidInput("width, height", (width, height), "must be positive")
        cam = camera if camera is not None else self.default_camera()
        view = p.computeViewMatrixFromYawPitchRoll(
            cameraTargetPosition=list(cam.target),
            distance=cam.distance,
            yaw=cam.yaw,
            pitch=cam.pitch,
            roll=0.0,
            upAxisIndex=2,
        )
        proj = p.computeProjectionMatrixFOV(cam.fov, width / height, cam.near, cam.far)
        _, _, rgba, _, _ = p.getCameraImage(
            width,
            height,
            viewMatrix=view,
            projectionMatrix=proj,
            renderer=p.ER_TINY_RENDERER,
            lightDirection=[1.0, -1.0, 2.0],
            shadow=0,
            physicsClientId=self.client,
        )
        image = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
        return np.ascontiguousarray(image[:, :, :3])

    def render_configurations(
        self,
        qs: Sequence[np.ndarray],
        width: int = 320,
        height: int = 240,
        camera: Camera | None = None,
    ) -> list[np.ndarray]:
        """Render each configuration of ``qs`` (one frame each, for strips and GIFs).

        Args:
            qs: configurations, each shape (nq,).
            width: image width [px].
            height: image height [px].
            camera: a fixed viewpoint for all frames; ``None`` frames the first configuration
                with :meth:`default_camera` and keeps that view.

        Returns:
            One ``uint8`` image of shape (height, width, 3) per configuration.
        """
        frames = []
        for i, q in enumerate(qs):
            self.set_configuration(q)
            if camera is None and i == 0:
                camera = self.default_camera()
            frames.append(self.render(width, height, camera))
        return frames

    # -- lifetime ---------------------------------------------------------------------------
    def close(self) -> None:
        """Disconnect the physics client (idempotent)."""
        if self.client >= 0:
            try:
                p.disconnect(physicsClientId=self.client)
            finally:
                self.client = -1

    def __enter__(self) -> PyBulletWorld:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass

    def __repr__(self) -> str:
        state = "closed" if self.client < 0 else f"client={self.client}"
        return f"PyBulletWorld({self.robot.name!r}, {len(self.bodies)} bodies, {state})"


def save_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB ``uint8`` image of shape (H, W, 3) to ``path`` as PNG; returns the path."""
    import imageio.v3 as iio

    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] not in (3, 4):
        raise InvalidInput("image", image.shape, "expected a uint8 array of shape (H, W, 3)")
    path = Path(path)
    iio.imwrite(path, image, extension=".png")
    return path
