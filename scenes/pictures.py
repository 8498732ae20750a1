"""Pictures of the named scenes with the robot in its start state, and their timings.

``python -m scenes.pictures --out docs/img`` renders every scene of :data:`scenes.SCENES`
with Talos standing in its start state (:func:`scenes.start.start_state`) with PyBullet's
TinyRenderer (headless, no display), writing ``<out>/scene_<name>.png``. It also prints, per
scene, the time to build it (:func:`scenes.make_scene`), to load its packaged file
(:func:`scenes.load_named`) and to optimise its start state.

The camera frames the robot and the scene bodies near it: those whose bounding box lies
within ``NEAR`` [m] of the robot's, clipped to ``MAX_HALF_EXTENT`` around the robot, so that a
far rock or a tall ladder does not push the view away; the ground the robot stands on is not
framed and is drawn grey.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p

from planner.geometry import Body, Box
from planner.pybullet_world import Camera, PyBulletWorld, save_png
from planner.robot import Robot, load_robot
from scenes.generators import SCENES, make_scene
from scenes.io import load_named
from scenes.scene import Scene
from scenes.start import start_state

#: Picture size [px].
WIDTH, HEIGHT = 480, 360
#: Bodies within this distance [m] of the robot's bounding box are framed.
NEAR = 1.0
#: Half size [m] of the framed region around the robot's centre, per axis.
MAX_HALF_EXTENT = 1.6
#: Margin [m] from the robot's joints and contact frames to its links' surfaces.
LINK_MARGIN = 0.15
#: A body whose top is at most this [m] above the robot's lowest point is ground, not framed.
GROUND_TOL = 0.02
#: Colour of the ground (RGBA in [0, 1]); other bodies keep PyBullet world's orange.
GROUND_RGBA = (0.55, 0.58, 0.62, 1.0)
#: Smallest camera distance [m].
MIN_DISTANCE = 1.5
#: Camera azimuths [deg], PyBullet's convention (the eye sits at ``(sin yaw, -cos yaw)`` from
#: the target): a front-right 3/4 view of a robot facing +x when nothing stands near it, and a
#: rear-right one, which shows the robot and what it will climb, otherwise.
YAW_FRONT, YAW_REAR = 45.0, -30.0
#: Camera elevation [deg] (negative looks down).
PITCH = -15.0


@dataclass(frozen=True)
class SceneTiming:
    """Timings of one scene [s] (best of ``repeat`` runs for build and load).

    Attributes:
        name: scene name.
        bodies: number of bodies; candidates: number of contact candidates.
        build: :func:`scenes.make_scene`; load: :func:`scenes.load_named`;
        start: :func:`scenes.start.start_state` (one run, robot already loaded).
        feasible: the start state is feasible; brlv_max: its ``max |BRLV|`` [-];
        iterations: Algorithm 1 iterations.
    """

    name: str
    bodies: int
    candidates: int
    build: float
    load: float
    start: float
    feasible: bool
    brlv_max: float
    iterations: int


def _best(fn: Callable[[], object], repeat: int) -> float:
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def _box_corners(body: Body) -> np.ndarray:
    """Corners of ``body``'s bounding box [m], shape (8, 3), world frame."""
    if isinstance(body, Box):
        half = body.half_extents
    else:  # Cylinder: axis along its local z
        half = np.array([body.radius, body.radius, body.length / 2])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return body.position + (signs * half) @ np.asarray(body.rotation).T


def robot_points(robot: Robot, q: np.ndarray) -> np.ndarray:
    """World positions [m] of the robot's joints and contact frames at ``q``, shape (n, 3)."""
    m = robot.model
    d = m.createData()
    pin.framesForwardKinematics(m, d, q)
    pts = [d.oMi[j].translation for j in range(1, m.njoints)]
    pts += [d.oMf[limb.frame_id].translation for limb in robot.limbs.values()]
    return np.array(pts)


def frame_camera(robot: Robot, q: np.ndarray, bodies: Sequence[Body]) -> Camera:
    """A camera framing the robot at ``q`` and the bodies within ``NEAR`` of it.

    The ground the robot stands on (a body whose top is not above the robot's lowest point)
    is not framed: it would only push the camera away.
    """
    pts = robot_points(robot, q)
    lo, hi = pts.min(axis=0) - LINK_MARGIN, pts.max(axis=0) + LINK_MARGIN
    ground = pts[:, 2].min() + GROUND_TOL
    centre = (lo + hi) / 2
    box_lo, box_hi = lo, hi
    obstacles = False
    for body in bodies:
        corners = _box_corners(body)
        c_lo, c_hi = corners.min(axis=0), corners.max(axis=0)
        gap = np.maximum(0.0, np.maximum(c_lo - hi, lo - c_hi))
        if c_hi[2] > ground and np.linalg.norm(gap) <= NEAR:
            box_lo, box_hi = np.minimum(box_lo, c_lo), np.maximum(box_hi, c_hi)
            obstacles = True
    box_lo = np.maximum(box_lo, centre - MAX_HALF_EXTENT)
    box_hi = np.minimum(box_hi, centre + MAX_HALF_EXTENT)
    target = (box_lo + box_hi) / 2
    radius = float(np.linalg.norm(box_hi - box_lo) / 2)
    distance = max(MIN_DISTANCE, radius / math.tan(math.radians(Camera.fov / 2)))
    yaw = YAW_REAR if obstacles else YAW_FRONT
    return Camera(target=tuple(float(x) for x in target), distance=distance, yaw=yaw, pitch=PITCH)


def render_scene(scene: Scene, robot: Robot, q: np.ndarray, path: str | Path) -> Path:
    """Render ``scene`` with ``robot`` at ``q`` (``WIDTH`` x ``HEIGHT``) into the PNG ``path``.

    The ground is drawn in ``GROUND_RGBA`` so that the bodies to climb stand out.
    """
    ground = robot_points(robot, q)[:, 2].min() + GROUND_TOL
    with PyBulletWorld(robot, scene.bodies) as world:
        world.set_configuration(q)
        for body, body_id in zip(scene.bodies, world.body_ids, strict=True):
            if _box_corners(body)[:, 2].max() <= ground:
                p.changeVisualShape(
                    body_id, -1, rgbaColor=GROUND_RGBA, physicsClientId=world.client
                )
        image = world.render(WIDTH, HEIGHT, frame_camera(robot, q, scene.bodies))
    return save_png(path, image)


def main(argv: Sequence[str] | None = None) -> list[SceneTiming]:
    """Command line: render every scene into ``--out`` and print the timing table."""
    parser = argparse.ArgumentParser(prog="python -m scenes.pictures", description=__doc__)
    parser.add_argument("--out", default="docs/img", help="folder of the PNGs")
    parser.add_argument("--robot", default="talos", help="robot profile (default: talos)")
    parser.add_argument("--repeat", type=int, default=3, help="timing runs (best is kept)")
    parser.add_argument("--scenes", nargs="*", default=list(SCENES), help="scene names")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    header = (
        f"{'scene':<16} {'bodies':>6} {'cands':>6} {'build [s]':>10} {'load [s]':>10} "
        f"{'start [s]':>10} {'iters':>5} {'max|BRLV|':>9}  picture"
    )
    print(header)
    for name in args.scenes:
        scene = make_scene(name)
        build = _best(lambda name=name: make_scene(name), args.repeat)
        load = _best(lambda name=name: load_named(name), args.repeat)
        robot = load_robot(args.robot, scene.planner.get("torque_scale", 0.4))
        t = time.perf_counter()
        result = start_state(scene, robot)
        start = time.perf_counter() - t
        state = result.state
        if state is None:
            print(f"{name:<16} no start state: {result.reason}")
            continue
        path = render_scene(scene, robot, state.q, out / f"scene_{name}.png")
        row = SceneTiming(
            name,
            len(scene.bodies),
            len(scene.candidates),
            build,
            load,
            start,
            result.feasible,
            state.brlv_max,
            result.iterations,
        )
        rows.append(row)
        flag = "" if result.feasible else " (infeasible)"
        print(
            f"{name:<16} {row.bodies:>6} {row.candidates:>6} {build:>10.4f} {load:>10.4f} "
            f"{start:>10.3f} {row.iterations:>5} {row.brlv_max:>9.3f}  {path}{flag}"
        )
    return rows


if __name__ == "__main__":
    main()
