"""Key pose connection (paper, Section IV): swing and CoM trajectories, whole-body IK, timing.

Geometry (IV-A). A transition between two key poses (:class:`~planner.state.RobotState`) moves
at most one *swing limb*, the limb whose contact exists in the end state but not (at the same
pose) in the start state. Its contact frame follows a :class:`SwingPath`: a cubic spline in a
path parameter ``sigma`` through

    start -> via 1 -> via 2 -> approach -> end,

with the two via points on the straight line from the start to the approach point, split in 3
(the paper splits the line start-end; going to the approach point keeps the via points above
the target surface). The approach point lies ``approach_distance`` (5 cm) off the target
surface along its normal; if the limb there comes closer than ``margin / 2`` to another body
(Talos's ankle under the next tread of the step ladder), the point slides parallel to the
target surface, along the tangential part of the collision normal, until clear. A via point
whose limb shapes (the convex hulls of the limb's distal links, placed as at the start
configuration relative to the contact frame) come closer than
``margin`` to a scene body is pushed along the collision normal, away from the body, until
clear. As an addition to the paper, the spline between the points is also sampled, and a
sample before the approach point closer than ``margin / 2`` pushes its nearest via point the
same way (a few rounds; the landing segment is not checked, its ends are fixed):
on the step ladder the straight line passes the tread edges. Near the target body (or the
start body) a point is pushed along that surface's normal, i.e. away from the plane of the
contact surface, rather than along the collision normal of the nearest feature: at a tread's
front edge that normal points back and down and never clears it. The
via points also keep ``margin`` to the robot's own trunk (pelvis, torso, head) placed as at
the start and at the end key pose (``trunk_clearance``): on the step ladder a hand swing from
the remove pose (hand at the hip, 26 cm behind) to the rail passed 11 cm through the pelvis;
the IK's self-collision constraints stopped it there (CoM 4 cm off its line, contacts 6 mm
off, 3 samples of 19 not converged), the torso twisted (``torso_2`` at 1.68 x the
instantaneous limit at 8 s) and the swing had no window; with the via point pushed 25 cm
outward: [3.53, 8.0] s. The spline leaves the start along
the start surface normal and lands along the target normal (clamped end tangents). The
orientation goes from the start to the end orientation by a slerp driven by a quintic
smoothstep of ``sigma / sigma_approach``: the limb is aligned with the target from the
approach point on.

Limbs under another body (an addition to the paper). A body the limb touches at its start
pose (within 10 mm) and comes closer to when the limb rises 2 cm along the start normal
*overhangs* it: on the 70 deg step ladder the next tread lies 9.9 mm over the toes of a foot
5 mm above its own tread. Rising first, as the plain path does, goes through it (measured on
the lift-checked 0.35 m plan's segment 19: the spline 60 mm into step 2, the PyBullet
closest points of the IK samples 41 mm, 74 % of them converged; executed, the foot pushed on
step 2 and landed 32 mm beside its target). Such a swing first backs out: the departure
point is the smallest shift of the limb in the start contact's tangent plane (16
directions, the first tried the one away from the overhanging body; 1 cm steps up to 25 cm)
from which it rises straight along the start normal to the approach point's height keeping
``margin / 2`` of every body but the one it stands on, the way there not penetrating any.
The path is then start -> departure point (the shift, ``margin / 2`` up; the start tangent
points to it) -> top of the rise -> half-way from there to the approach point -> approach
-> end at ``sigma`` 0, 0.15, 0.45, 0.65, 0.8, 1; the last two inner points are the via
points, pushed as above, and until the top of the rise a sample or via point near the
overhanging body pushes along the departure direction. The overhanging body may be closer
than ``margin / 2`` before the departure point but is not penetrated; after it, it keeps
``margin / 2``. Symmetrically, when the limb at its target is within ``margin`` under a
body it would come closer to by rising (a foot's ankle 15 mm under the tread above its
target), the approach point lies ``approach_distance`` over an arrival point found the same
way from the target, 1 cm over the target surface at ``sigma`` 0.92, and the limb slides in
from there (the end tangent points from the arrival point to the target). The plain landing
from the slid approach point went 7 to 24 mm (convex hulls) into the tread above on every
Talos foot swing of the 0.35 m and the 0.6-torque step-ladder plans, and caught it in
PyBullet (segment 19 with the departure alone: 74 N on step 3, landed 23 mm off). Where no
departure or arrival exists within 25 cm, the plain path is kept.

The horizontal CoM moves on the straight line between the key poses' CoMs, linear in
``sigma``. Time enters only through ``sigma = phase(s)``, ``s = t / T``, with the quintic
``phase(s) = 10 s^3 - 15 s^4 + 6 s^5``: velocities and accelerations of the swing frame, of the
CoM and of every joint are exactly zero at both ends, and the start and end poses are kept.

Remove transitions. A released contact (in the start state, not in the end state) carries its
load down to zero while the CoM moves over the remaining supports. When the end key pose has
its limb off the contact (the sequencer's remove poses do: a foot lifted 5 cm, or 38 cm and
forward on the step ladder, where the base rises 19 cm and the contact ends up 1.04 m from
the hip), holding it there to the end asks the IK for a contact beyond the limb's reach.
Such a limb is therefore held only until ``release`` (``sigma`` = 0.5): its wrench bound is
``1 - sigma / release``, the CoM reaches the end key pose's (horizontally) at ``release``,
and then the limb leaves along its contact normal to its end pose (cubic Hermite in a
smoothstep of the remaining ``sigma``, zero speed at both ends). A limb whose end pose is its
contact's (the hands') is held, with its load decreasing as ``1 - sigma``, to the end.
A lifted limb under another body (a body within ``margin`` it comes closer to when rising
2 cm, and which the plain lift along the normal penetrates) backs out first, as a swing
does (:func:`_lifted_path`, :func:`_departure`): contact -> departure point (shifted in the
contact's tangent plane, ``margin / 2`` up) -> ``approach_distance`` up from there (the
shift clears a straight rise to the end pose's height) -> end pose, a cubic spline with
chord-length knots in the remaining ``sigma``'s smoothstep, the contact orientation held
until the top of the rise. Measured on the lift-checked 0.35 m step-ladder plan's segment
21 (left foot leaving step 1, its ankle 15 mm under step 2, to an end pose 41 cm up and
50 cm back): the plain lift took the ankle 23 mm into step 2 at 4 cm; the IK samples after
the release stalled there (left foot 20 to 32 mm off, 89 % converged); backing out 9 cm
first, all converge (contact errors < 0.1 mm). The segment still has no duration window
(8 s: instantaneous 1.18 on the standing hip ``leg_right_3`` at ``sigma`` 0.59, 1.15
before): the release posture is 1.28 rad from the end key pose (the arms holding the rails
fold as the CoM moves 8 cm forward and unfold as the base rises 15 cm after the release,
the left knee straight until then), and half of the path carries that motion.
The posture at ``release`` is the lift-off: the limb touching its contact with zero wrench,
which every continuous motion from the loaded to the lifted limb passes. When that posture at
the end key pose's CoM exceeds the instantaneous limits (:func:`lift_off`; the posture is held
for an instant only), the CoM at ``release`` is instead where :func:`lift_off`'s scan of the
line between the key poses' CoMs finds the least loaded lift-off posture
(``MotionPath.lift_off_fraction``), and it goes on to the end key pose's CoM (smoothstep) while
the limb leaves (``connect(lift_off_scan=True)``, the default). Measured on the step ladder's
left-foot remove from the floor (other foot on step 1), where no lift-off posture is within
the limits: at torque scale 0.6 the lift-off at the remove state's CoM has max |BRLV| 1.58
(standing knee), at 30 % of the way 1.13; the path's posture at the release is at 1.11
instead of 1.58 and all its IK samples converge (74 % before); at 0.8, 1.25 and 1.06 (80 %,
the standing foot's normal force), the path's release posture (another IK branch, 0.74 rad
from the scan's) at 1.15, its IK samples 95 % converged (79 %), contact errors 3.5 mm (8.7
mm). Neither has a duration window, either way.

Whole-body motion. :func:`connect` solves the IK (:func:`planner.ik.solve_ik`, collision-free)
at ``samples`` values of ``sigma``: the support contacts fixed, the swing frame on its path and
the CoM horizontally on its line, warm-started sample to sample. A forward pass from the start
configuration does not end exactly on the end key pose (redundancy); the remaining difference
is spread over the path with a smoothstep and every sample is polished by the IK again, so the
joint path starts at the start key pose and ends at the end key pose. Each forward sample's
seed is the previous sample moved by one step of the joint-space interpolation between the
key poses, and the IK steps are damped (1e-3): warm-started from the previous sample alone
with the IK's light damping, a redundant or free arm drifted to another IK branch than the end
key pose's and the path jumped back in its last sample (step ladder at torque scale 0.6: up to
1.8 rad between two samples of 21 on a free arm, accelerations that tipped the robot). By
default (``bidirectional``) a backward pass from the end key pose (seeded the same way,
backwards) is solved too, and each inner sample is polished from the blend of the two
passes, ``interpolate(forward, backward, smoothstep(sigma))``: the path leaves on the start
key pose's IK branch and arrives on the end key pose's. Measured on the step ladder at torque
scale 0.6, right-hand swing: with the forward pass alone the polished samples jittered
(single joints up to 0.47 rad between samples, the free left arm and the torso
included) and at every duration up to 4 s some sample had no wrenches within the contact
limits; with the backward pass the largest step is 0.27 rad and the window is [2.56, 4.62]
s. Its upper end is the static load of the swinging arm, not the dynamics: the arm held out
toward the approach point loads ``arm_right_2`` to 1.37 ``tau_max`` at sigma 0.75 (the end
key pose: 0.95) with either pass, and a slower swing holds that posture for longer than the
3 s average allows. If the backward pass fails (a target out of reach from the end's side)
or a backward sample does not converge (a stalled IK may jump on to another branch; measured
on the torque-scale 1.0 step ladder's first hand swing, stalled from sigma 0.95 to 0.75 near
the rail, then 0.4 rad off at 0.7: the blend zig-zagged there and the swing fell in
PyBullet at 5, 6.2 and 7 s, base distance 0.15 m), the forward pass alone is used. The
samples are joined by a cubic spline in the tangent space at the start configuration
(``pin.difference``).

Timing (IV-B). For a duration ``T`` [s], :func:`time_trajectory` samples ``q(t)``, ``dq``,
``ddq`` (Pinocchio velocity coordinates, free-flyer twist in the base's LOCAL frame) and
distributes contact wrenches with the BRLV wrench QP generalised to dynamics
(:func:`build_dynamic_wrench_qp`): the equality is the floating-base rows of

    M(q) ddq + h(q, dq) - J^T F = S^T tau      (``rnea(q, dq, ddq) - J^T F``)

instead of ``g(q) - J^T F``. A contact being released (present in the start state, absent in
the end state) or loaded (the new contact of a ``reach`` state, which carries zero wrench)
has its normalised wrench bounded by ``1 - sigma`` or ``sigma``, so the load is handed over
smoothly and the end samples reproduce the key poses' static distributions. Two limits
decide feasibility:

* instantaneous: ``|tau_j(t)| <= tau_max_j / 0.7`` at every sample;
* average: ``|avg_3s(tau_j)(t)| <= tau_max_j`` where ``avg_3s`` is the mean over the
  trailing window ``[t - 3 s, t]``.

Here ``tau_max`` is the planner's limit (URDF effort x ``torque_scale``), the one the BRLV of
the key poses respects. The paper says only that the average limit is 0.7 times the
instantaneous one; we read the planner's ``tau_max`` as the *sustainable* (average) limit,
since key poses are held, and the instantaneous limit as ``tau_max / 0.7``
(:func:`instantaneous_robot`). With ``tau_max`` as the instantaneous limit instead, a key pose
whose BRLV reaches 0.7 could never be held for 3 s: Talos's one-foot swing on the step ladder
had no window at all, while with this reading it has one bounded below by the instantaneous
and above by the average limit, as in the paper's Section IV-B.

Average over a motion shorter than the window: the torque signal is extended by static holds
of ``hold`` seconds before (the start key pose's torques) and after (the end key pose's), and
only windows lying completely inside the extended signal are evaluated; when the extended
signal is shorter than the window, its whole mean is the single average. With the default
``hold = 0`` a motion shorter than 3 s is judged by its mean torque, a longer one by its worst
3 s stretch. :func:`timing_window` sweeps ``T``, refines the boundaries by bisection and returns
the feasible window ``[T_min, T_max]``.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import NamedTuple

import coal
import numpy as np
import pinocchio as pin
from scipy.interpolate import CubicSpline

from planner.brlv import BRLV
from planner.collision import body_shape, distance_request, robot_shapes
from planner.contact import FRICTION_CONES, ContactState
from planner.exceptions import InfeasibleStance, InvalidInput, NoSolutionFound, PlannerError
from planner.ik import collision_checker, solve_ik, touched_bodies
from planner.robot import Robot, load_robot
from planner.state import RobotState
from planner.statics import (
    WrenchQP,
    WrenchSolution,
    build_wrench_qp,
    optimize_brlv,
)

#: Length of the moving-average window of the average torque limit [s] (paper: 3 s).
AVERAGE_WINDOW = 3.0
#: Average limit as a fraction of tau_max (paper: 0.7).
AVERAGE_RATIO = 0.7
#: Path parameters of the via points and of the approach point (authors: ~0.65 and 0.8).
VIA_KNOTS = (0.3, 0.6)
APPROACH_KNOT = 0.8
#: Path parameters of the departure point and of the two via points of a swing that first
#: leaves an overhanging body (:func:`swing_path`).
DEPARTURE_KNOTS = (0.15, 0.45, 0.65)
#: Path parameter of the arrival point of a swing whose target lies under another body
#: (:func:`swing_path`). At 0.9 the 0.6-torque step-ladder plan's segment 10 fell at every
#: duration from 5 s (the whole-body IK on another branch of the grasping left arm, 0.26 rad
#: off at sigma 0.15; it executes at 3 to 4.5 s); at 0.92 it executes at 3 to 8 s (0.88: falls).
ARRIVAL_KNOT = 0.92
#: Height [m] of the arrival point over the target surface (0.5 cm: the spline dipped 0.8 mm
#: into the target surface on the way in).
ARRIVAL_LIFT = 0.01
#: Tolerance on the normalised torque peaks (QP round-off at an active torque bound) [-].
LIMIT_TOL = 1e-6
#: Fractions of the way between a remove's key poses' horizontal CoMs at which the lift-off
#: posture is looked for (:func:`lift_off`; shared by the connector and the sequencer).
LIFT_OFF_FRACTIONS = tuple(float(f) for f in np.linspace(0.0, 1.0, 11))


def _ro(a, dtype=float) -> np.ndarray:
    arr = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


# -- time law ---------------------------------------------------------------------------------
def phase(s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quintic time law ``sigma(s) = 10 s^3 - 15 s^4 + 6 s^5`` on ``s`` in [0, 1].

    Returns:
        ``(sigma, dsigma/ds, d2sigma/ds2)``, each of the shape of ``s``; the derivatives are
        zero at ``s = 0`` and ``s = 1``.
    """
    s = np.clip(np.asarray(s, dtype=float), 0.0, 1.0)
    return (
        s**3 * (10 - 15 * s + 6 * s**2),
        30 * s**2 * (1 - s) ** 2,
        60 * s * (1 - s) * (1 - 2 * s),
    )


def _smoothstep(u: np.ndarray | float) -> np.ndarray:
    return phase(u)[0]


# -- swing path -------------------------------------------------------------------------------
@dataclass(frozen=True)
class SwingPath:
    """Path of a swing limb's contact frame, world frame, in the path parameter ``sigma``.

    Attributes:
        limb: the swing limb.
        knots: path parameters of ``points``, shape (5,): start, via 1, via 2, approach, end;
            (6,) or (7,) with a departure point after the start or an arrival point before
            the end (:func:`swing_path`).
        points: the positions [m], world, at ``knots``, shape (len(knots), 3).
        rotation_start: contact frame orientation at the start, shape (3, 3), world.
        rotation_end: orientation at the end (the target contact's), shape (3, 3), world.
        via_clearance: distance [m] of the limb's distal shapes to the nearest body at each
            via point (after pushing).
        pushes: how many times the via points were pushed away from a body.
    """

    limb: str
    knots: np.ndarray
    points: np.ndarray
    rotation_start: np.ndarray
    rotation_end: np.ndarray
    via_clearance: tuple[float, float]
    pushes: int
    _spline: CubicSpline = field(repr=False, compare=False)

    @property
    def approach_point(self) -> np.ndarray:
        """The approach point [m], world."""
        return self.points[int(np.flatnonzero(self.knots == APPROACH_KNOT)[0])]

    def position(self, sigma: np.ndarray | float) -> np.ndarray:
        """Contact frame origin [m], world, at path parameter(s) ``sigma`` in [0, 1]."""
        return self._spline(np.clip(sigma, 0.0, 1.0))

    def rotation(self, sigma: float) -> np.ndarray:
        """Contact frame orientation at ``sigma``: slerp reaching the end at the approach."""
        u = float(_smoothstep(min(max(sigma, 0.0) / APPROACH_KNOT, 1.0)))
        w = pin.log3(self.rotation_start.T @ self.rotation_end)
        return self.rotation_start @ pin.exp3(u * w)

    def pose(self, s: float) -> tuple[np.ndarray, np.ndarray]:
        """``(position [m], rotation)`` at normalised time ``s`` in [0, 1] (through ``phase``)."""
        sigma = float(phase(s)[0])
        return self.position(sigma), self.rotation(sigma)


class _LimbShapes:
    """The distal convex shapes of a limb, rigidly attached to its contact frame."""

    def __init__(self, robot: Robot, limb: str, q: np.ndarray, bodies: Sequence):
        shp = robot_shapes(robot)
        m = robot.model
        d = m.createData()
        pin.framesForwardKinematics(m, d, q)
        oMc = d.oMf[robot.limb(limb).frame_id]
        idx = np.flatnonzero(shp.distal[limb])
        self.shapes = [shp.shapes[i] for i in idx]
        self.cMs = [oMc.actInv(d.oMi[int(shp.joints[i])] * shp.placements[i]) for i in idx]
        self.bodies = tuple(bodies)
        self.bshapes = [body_shape(b) for b in self.bodies]
        self.btf = [coal.Transform3s(b.rotation, b.position) for b in self.bodies]
        self.req = distance_request()

    def add_trunk(self, robot: Robot, configurations: Sequence[np.ndarray]) -> None:
        """Also keep clear of the robot's trunk (the shapes on no limb's own branch: pelvis,
        torso, head) placed as at each of ``configurations``; obstacle indices from
        ``len(bodies)`` on."""
        shp = robot_shapes(robot)
        m = robot.model
        d = m.createData()
        trunk = [i for i, lb in enumerate(shp.limbs) if lb is None]
        for q in configurations:
            pin.forwardKinematics(m, d, np.asarray(q, dtype=float))
            for i in trunk:
                oMs = d.oMi[int(shp.joints[i])] * shp.placements[i]
                self.bshapes.append(shp.shapes[i])
                self.btf.append(coal.Transform3s(oMs.rotation, oMs.translation))

    def clearance(self, position, rotation, skip: Sequence[int] = ()):
        """``(distance [m], unit direction away from the nearest body, body index)``."""
        oMc = pin.SE3(rotation, np.asarray(position, dtype=float))
        best = (np.inf, np.zeros(3), -1)
        res = coal.DistanceResult()
        for s, cMs in zip(self.shapes, self.cMs, strict=True):
            oMs = oMc * cMs
            tf = coal.Transform3s(oMs.rotation, oMs.translation)
            for b, (bs, btf) in enumerate(zip(self.bshapes, self.btf, strict=True)):
                if b in skip:
                    continue
                res.clear()
                dist = coal.distance(s, tf, bs, btf, self.req, res)
                if dist < best[0]:
                    best = (float(dist), -np.array(res.normal), b)
        return best


def _touching(shapes: _LimbShapes, position, rotation, tol: float = 0.01) -> list[int]:
    out = []
    for b in range(len(shapes.bodies)):
        others = [i for i in range(len(shapes.bshapes)) if i != b]
        if shapes.clearance(position, rotation, others)[0] < tol:
            out.append(b)
    return out


def _alone(shapes: _LimbShapes, b: int, position, rotation) -> float:
    """Distance [m] of the limb shapes at ``position`` (world) to obstacle ``b`` alone."""
    others = [i for i in range(len(shapes.bshapes)) if i != b]
    return shapes.clearance(position, rotation, others)[0]


def _overhanging(
    shapes: _LimbShapes, touched: Sequence[int], position, rotation, rise: float = 0.02
) -> list[int]:
    """The touched bodies the limb runs into when it rises ``rise`` [m] along its contact
    normal (the contact frame's z axis, world) from ``position``: a tread over the toes,
    as opposed to the surface the limb stands on, which it leaves that way."""
    up = np.asarray(position, dtype=float) + rise * rotation[:, 2]
    return [
        b
        for b in touched
        if _alone(shapes, b, up, rotation) < _alone(shapes, b, position, rotation)
    ]


@dataclass(frozen=True)
class _Departure:
    """Where a swing leaves an overhanging body: ``shift`` [m] along ``direction`` (unit,
    world, in the start contact's tangent plane), from which the limb rises straight along
    the start normal to ``height`` [m] over its start position clear of every body but its
    support."""

    direction: np.ndarray
    shift: float
    height: float


def _departure(
    shapes: _LimbShapes,
    position,
    rotation,
    support: Sequence[int],
    height: float,
    clearance: float,
    *,
    lift: float,
    max_shift: float = 0.25,
    step: float = 0.01,
    directions: int = 16,
    rises: int = 16,
) -> _Departure:
    """The smallest shift of the limb in its start contact's tangent plane after which it
    can rise along the start normal without coming closer than ``clearance`` [m] to any
    body but ``support`` (indices of the bodies it stands on).

    The limb, at ``position`` (world) with ``rotation`` (its start pose), is moved by
    ``lift`` [m] along the start normal and ``shift`` along one of ``directions`` directions
    of the tangent plane, then raised to ``height`` [m] over ``position`` (checked at
    ``rises`` heights). On the way there (rising linearly to ``lift`` while shifting), the
    limb may start closer than ``clearance`` to a body (the tread over the toes) but may
    not penetrate one.

    Raises:
        NoSolutionFound: no shift up to ``max_shift`` [m] clears the limb.
    """
    p0 = np.asarray(position, dtype=float)
    n0, t1, t2 = rotation[:, 2], rotation[:, 0], rotation[:, 1]
    skip = list(support)
    heights = np.linspace(lift, max(height, lift), rises)

    def clear(p) -> bool:
        return shapes.clearance(p, rotation, skip)[0] >= clearance

    def way_free(u, a) -> bool:  # the way there, rising linearly to the lift: no penetration
        return all(
            shapes.clearance(p0 + f * (a * u + lift * n0), rotation, skip)[0] >= 0.0
            for f in np.linspace(0.0, 1.0, int(np.ceil(a / step)) + 1)[1:]
        )

    # directions tried from the one most away from the nearest body (ties: the first wins)
    n_away = shapes.clearance(p0, rotation, skip)[1]
    phis = np.linspace(0.0, 2 * np.pi, directions, endpoint=False)
    phis = sorted(phis, key=lambda f: -(np.cos(f) * t1 + np.sin(f) * t2) @ n_away)
    best = None
    for phi in phis:
        u = np.cos(phi) * t1 + np.sin(phi) * t2
        for a in np.arange(step, max_shift + 0.5 * step, step):
            if best is not None and a >= best.shift:
                break
            if all(clear(p0 + a * u + h * n0) for h in heights):
                if way_free(u, a):
                    best = _Departure(u, float(a), float(height))
                break
    if best is None:
        raise NoSolutionFound(f"no departure within {max_shift} m clears the limb")
    return best


def swing_path(
    robot: Robot,
    limb: str,
    q_start: np.ndarray,
    target: ContactState,
    bodies: Sequence = (),
    *,
    approach_distance: float = 0.05,
    margin: float = 0.03,
    max_pushes: int = 40,
    check_samples: int = 40,
    trunk_configurations: Sequence[np.ndarray] = (),
) -> SwingPath:
    """Collision-free swing path of ``limb`` from its pose at ``q_start`` to ``target``.

    Args:
        robot: robot profile.
        limb: the swing limb.
        q_start: start configuration (nq,); gives the start pose and the limb's shapes.
        target: the contact to reach (world pose; its z axis is the surface normal).
        bodies: scene bodies to keep clear of.
        approach_distance: offset [m] of the approach point along the target normal (5 cm).
        margin: clearance [m] the via points keep to the bodies.
        trunk_configurations: configurations (nq,) at which the robot's trunk shapes (those
            on no limb's own branch: pelvis, torso, head) count as further bodies to keep
            clear of (trunk shapes within ``margin`` of the limb at its start or end pose
            are left out: they cannot be cleared).
        max_pushes: cap on the number of pushes.
        check_samples: samples of the spline checked between the points.

    A limb starting under another body leaves it first along a departure point, and a target
    under another body is reached by sliding in from an arrival point (module docstring):
    the path then has 6 or 7 points (``SwingPath.knots``); the end poses, the approach point
    ``approach_distance`` off the target surface and the zero end velocities are kept.
    """
    q_start = robot.check_configuration(q_start, "q_start")
    m = robot.model
    d = m.createData()
    pin.framesForwardKinematics(m, d, q_start)
    oMs = d.oMf[robot.limb(limb).frame_id]
    p0, R0 = oMs.translation.copy(), oMs.rotation.copy()
    p3 = target.position + approach_distance * target.normal
    p4 = np.array(target.position)
    length = float(np.linalg.norm(p3 - p0) + approach_distance)  # scale of the end tangents
    shapes = _LimbShapes(robot, limb, q_start, bodies)
    start_bodies = _touching(shapes, p0, R0)
    end_bodies = _touching(shapes, p4, target.rotation)
    overhang = _overhanging(shapes, start_bodies, p0, R0)
    support = [b for b in start_bodies if b not in overhang]
    if trunk_configurations:
        # a trunk shape the limb starts or ends near (a hand resting on the hip) cannot be
        # kept clear of: left out
        n0 = len(shapes.bshapes)
        shapes.add_trunk(robot, trunk_configurations)
        n1 = len(shapes.bshapes)

        def alone(k, p, R):
            return shapes.clearance(p, R, [j for j in range(n1) if j != k])[0]

        keep = list(range(n0)) + [
            k
            for k in range(n0, n1)
            if min(alone(k, p0, R0), alone(k, p4, target.rotation)) >= margin
        ]
        shapes.bshapes = [shapes.bshapes[k] for k in keep]
        shapes.btf = [shapes.btf[k] for k in keep]

    pushes = 0
    nt = np.array(target.normal)
    arrival = None
    near = [
        b
        for b in range(len(bodies))
        if b not in end_bodies and _alone(shapes, b, p4, target.rotation) < margin
    ]
    if _overhanging(shapes, near, p4, target.rotation):  # the target under another body
        try:
            arrival = _departure(
                shapes,
                p4,
                target.rotation,
                end_bodies,
                approach_distance,
                0.5 * margin,
                lift=ARRIVAL_LIFT,
            )
        except NoSolutionFound:  # no way in from the side: the approach point slides instead
            arrival = None
    if arrival is not None:  # approach point over the arrival point, which slides in
        behind = p4 + arrival.shift * arrival.direction
        p3 = behind + approach_distance * nt
        landing = [behind + ARRIVAL_LIFT * nt]
    else:
        landing = []
    for _ in range(max_pushes if arrival is None else 0):
        # approach pose near another body: slide parallel to the surface
        dist, n, b = shapes.clearance(p3, target.rotation, end_bodies)
        if dist >= 0.5 * margin:
            break
        tangential = n - (n @ nt) * nt
        if np.linalg.norm(tangential) < 1e-6:
            break
        p3 = p3 + tangential / np.linalg.norm(tangential) * (0.5 * margin - dist + 0.005)
        pushes += 1
    departure = None
    if overhang:  # the limb under another body (toes under the next tread): leave it first
        try:
            departure = _departure(
                shapes,
                p0,
                R0,
                support,
                float((p3 - p0) @ R0[:, 2]),
                0.5 * margin,
                lift=0.5 * margin,
            )
        except NoSolutionFound:  # nowhere to go: the path of a limb without overhang
            departure = None
    last = (ARRIVAL_KNOT,) if landing else ()
    if departure is None:
        knots = np.array([0.0, *VIA_KNOTS, APPROACH_KNOT, *last, 1.0])
        inner = [p0 + (p3 - p0) * k / 3.0 for k in (1, 2)]
        tangent0 = R0[:, 2] * length
        exempt = list(start_bodies)  # not checked before the first inner point
    else:
        knots = np.array([0.0, *DEPARTURE_KNOTS, APPROACH_KNOT, *last, 1.0])
        back = p0 + departure.shift * departure.direction
        top = back + departure.height * R0[:, 2]
        inner = [back + 0.5 * margin * R0[:, 2], top, 0.5 * (top + p3)]
        tangent0 = (inner[0] - p0) / knots[1]
        exempt = list(support)
    vias = (len(inner) - 2, len(inner) - 1)  # indices in ``inner`` of the two via points
    if landing:  # slides in from the arrival point
        tangent1 = (p4 - landing[0]) / (1.0 - ARRIVAL_KNOT)
    else:
        tangent1 = -target.normal * length

    def spline(pts):
        return CubicSpline(knots, np.array(pts), bc_type=((1, tangent0), (1, tangent1)))

    def rot(sigma):
        u = float(_smoothstep(min(sigma / APPROACH_KNOT, 1.0)))
        return R0 @ pin.exp3(u * pin.log3(R0.T @ target.rotation))

    def away(n, b, sigma):
        if departure is not None and b in overhang and sigma <= knots[vias[0] + 1]:
            return departure.direction  # still under it: back off along the departure
        if b in end_bodies:  # near the target body: rise along its normal (over its edge)
            return np.array(target.normal)
        if b in start_bodies:
            return R0[:, 2]
        return n

    for _ in range(max_pushes):  # the paper's rule: push colliding via points along the normal
        moved = False
        for i in vias:
            sigma = knots[1 + i]
            dist, n, b = shapes.clearance(inner[i], rot(sigma))
            if dist < margin:
                inner[i] = inner[i] + away(n, b, sigma) * (margin - dist + 0.005)
                pushes += 1
                moved = True
        if moved:
            continue
        # addition: samples of the spline between the points
        sp = spline([p0, *inner, p3, *landing, p4])
        worst = None
        for sigma in np.linspace(0.0, APPROACH_KNOT, check_samples + 1)[1:-1]:
            near_end = sigma > knots[1 + vias[1]]
            skip = (exempt if sigma < knots[1] else []) + (end_bodies if near_end else [])
            x, R = sp(sigma), rot(sigma)
            dist, n, b = shapes.clearance(x, R, skip + overhang if sigma < knots[1] else skip)
            n = away(n, b, sigma)
            if dist < 0.5 * margin and (worst is None or dist < worst[0]):
                worst = (dist, n, sigma)
            guarded = []  # bodies that may come closer than the margin but not be penetrated
            if near_end:
                # the target body itself between via 2 and the approach point: the margin is
                # not required there (the hand closes on it) but it may not be penetrated
                # (measured: fingertips 20 mm inside a tread's front edge 9 cm before the
                # target caught the edge in PyBullet)
                guarded += end_bodies
            if departure is not None and sigma < knots[1]:
                guarded += overhang  # on the way back from under it, it starts closer
            if guarded:
                others = [k for k in range(len(shapes.bshapes)) if k not in guarded]
                d_in, n_in, b_in = shapes.clearance(x, R, others)
                eff = d_in + 0.5 * margin  # < 0.5 margin exactly when penetrating
                if d_in < 0 and (worst is None or eff < worst[0]):
                    worst = (eff, away(n_in, b_in, sigma), sigma)
        if worst is None:
            break
        dist, n, sigma = worst
        i = int(np.argmin([abs(sigma - k) for k in knots[1 : 1 + len(inner)]]))
        inner[i] = inner[i] + n * (margin - dist + 0.005)
        pushes += 1
    pts = np.array([p0, *inner, p3, *landing, p4])
    clear = tuple(float(shapes.clearance(inner[i], rot(knots[1 + i]))[0]) for i in vias)
    return SwingPath(
        limb, _ro(knots), _ro(pts), _ro(R0), _ro(target.rotation), clear, pushes, spline(pts)
    )


@dataclass(frozen=True)
class _LiftedPath:
    """The contact frame of a limb lifted off its contact after ``release`` (world frame):
    ``pose(u)`` for ``u`` in [0, 1] (0: at the contact, 1: the end key pose). Without a
    ``departure`` a cubic Hermite along the contact normal (zero end speed); with one, a
    cubic spline through the contact, the departure point, the top of the rise and the end
    pose, the start orientation held until the top (module docstring)."""

    position0: np.ndarray
    rotation0: np.ndarray
    position1: np.ndarray
    rotation1: np.ndarray
    departure: _Departure | None = None
    _spline: CubicSpline | None = field(default=None, repr=False)

    def pose(self, u: float) -> tuple[np.ndarray, np.ndarray]:
        """``(position [m], rotation)`` of the contact frame (world) at ``u`` in [0, 1]."""
        u = float(np.clip(u, 0.0, 1.0))
        p0, R0, p1, R1 = self.position0, self.rotation0, self.position1, self.rotation1
        if self._spline is None:
            length = float(np.linalg.norm(p1 - p0))
            h00, h10, h01 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2
            pos = h00 * p0 + h10 * length * R0[:, 2] + h01 * p1
            return pos, R0 @ pin.exp3(u * pin.log3(R0.T @ R1))
        top = float(self._spline.x[2])
        w = float(_smoothstep(max(u - top, 0.0) / (1.0 - top)))
        return np.asarray(self._spline(u)), R0 @ pin.exp3(w * pin.log3(R0.T @ R1))


def _plain_lift_clearance(
    shapes: _LimbShapes, path: _LiftedPath, bodies: Sequence[int], checks: int
) -> list[float]:
    """Distances [m] of the limb shapes to ``bodies`` (indices) at ``checks`` poses of the
    plain lift ``path`` after its start (negative: penetration)."""
    out = []
    for u in np.linspace(0.0, 1.0, checks + 1)[1:]:
        pos, R = path.pose(float(u))
        out += [_alone(shapes, b, pos, R) for b in bodies]
    return out


def _lifted_path(
    robot: Robot,
    contact: ContactState,
    position1: np.ndarray,
    rotation1: np.ndarray,
    q_start: np.ndarray,
    bodies: Sequence,
    *,
    margin: float,
    rise: float,
    top: float,
    checks: int = 20,
) -> _LiftedPath:
    """The lift-off path of a released limb from ``contact`` to its end key pose
    (``position1`` [m], ``rotation1``, world).

    The limb's shapes are placed as at ``q_start`` relative to its contact frame. When a
    body within ``margin`` [m] overhangs it (:func:`_overhanging`: the next tread 15 mm over
    the ankle, farther than a swing's 10 mm touch) and the plain lift along the contact
    normal penetrates that body at one of ``checks`` poses, the limb first backs out like a
    swing (:func:`_departure`: the smallest shift in the contact's tangent plane from which
    it rises straight to ``rise`` [m] over the contact, clear of every body but its support
    by ``margin / 2``), ``margin / 2`` up, rises to ``top`` [m] over the contact and then goes
    to its end pose (module docstring); else (or when no departure exists) it leaves along
    the contact normal, the plain lift.
    """
    p0, R0 = np.array(contact.position, dtype=float), np.array(contact.rotation, dtype=float)
    p1, R1 = np.array(position1, dtype=float), np.array(rotation1, dtype=float)
    plain = _LiftedPath(_ro(p0), _ro(R0), _ro(p1), _ro(R1))
    if not bodies:
        return plain
    shapes = _LimbShapes(robot, contact.limb, q_start, bodies)
    touched = _touching(shapes, p0, R0)
    near = [b for b in range(len(bodies)) if _alone(shapes, b, p0, R0) < margin]
    overhang = _overhanging(shapes, near, p0, R0)
    if not overhang or min(_plain_lift_clearance(shapes, plain, overhang, checks)) >= 0.0:
        return plain  # nothing over the limb, or the plain lift passes it
    support = [b for b in touched if b not in overhang]
    try:
        dep = _departure(shapes, p0, R0, support, rise, 0.5 * margin, lift=0.5 * margin)
    except NoSolutionFound:  # nowhere to back out to: the plain lift
        return plain
    back = p0 + dep.shift * dep.direction
    up = float(np.clip(top, 0.5 * margin, dep.height))
    pts = [p0, back + 0.5 * margin * R0[:, 2], back + up * R0[:, 2], p1]
    chords = np.linalg.norm(np.diff(np.array(pts), axis=0), axis=1)
    knots = np.concatenate([[0.0], np.cumsum(chords) / chords.sum()])  # chord length
    tangent0 = (pts[1] - p0) / knots[1]
    sp = CubicSpline(knots, np.array(pts), bc_type=((1, tangent0), (1, np.zeros(3))))
    return replace(plain, departure=dep, _spline=sp)


# -- whole-body path --------------------------------------------------------------------------
def _same_pose(a: ContactState, b: ContactState, tol: float = 1e-6) -> bool:
    return bool(
        np.allclose(a.position, b.position, atol=tol)
        and np.allclose(a.rotation, b.rotation, atol=tol)
    )


def _loaded(state: RobotState, limb: str) -> bool:
    """The limb's contact carries load in ``state`` (a reach state's new contact does not)."""
    if state.contact(limb) is None:
        return False
    return not (state.phase == "reach" and state.target_limb == limb)


SPLINE_POINTS = 4
"""Configurations :meth:`MotionPath.spline_clearance` checks between two IK samples."""

SPLINE_PENETRATION = 0.02
"""[m] deepest penetration of the joint spline between IK samples
(:meth:`MotionPath.spline_clearance`) that :func:`lift_off_retry` accepts with
:func:`planner.playback.execute_segment`'s settings (also the default of the sequencer's
``connect_max_penetration``). Measured on the paths the executed plans are played back on
(Talos' 0.35 m step ladder, 27 segments; the car entry with ``connect_check``, 36; the G1's
step ladder, 30; all executed to the end in PyBullet): the deepest is 10.9 mm (the step
ladder's segment 18, the left forearm into the left rail it holds at 0.48, a 0.83 rad joint
step), then 5.3 mm (segment 9, the head into step 6), every other one within 1 mm; the
lift-off try that made segment 21 fall went 48.6 mm into the rail."""


class SplineClearance(NamedTuple):
    """Smallest distance of a path's joint spline between its IK samples.

    Attributes:
        value: signed distance [m] (negative: penetration; ``inf``: nothing within 5 cm).
        sigma: path parameter where it occurs (``nan`` with ``inf``).
        link: robot link involved.
        other: the scene body's name or the other robot link.
    """

    value: float
    sigma: float
    link: str
    other: str


@dataclass(frozen=True)
class MotionPath:
    """The whole-body path of a transition, before timing.

    Attributes:
        start, end: the key poses connected.
        contacts: contacts held during the motion (the swing limb excluded), in wrench order.
        load_start, load_end: per contact, whether it carries load at the start / end
            (its wrench bound goes linearly in ``sigma`` from one to the other).
        swing: the swing limb's path, or ``None`` (a remove or suspend transition).
        sigma: path parameters of the IK samples, shape (K,).
        q_samples: IK configurations at ``sigma``, shape (K, nq); first = start.q, last = end.q.
        com_start, com_end: CoM targets [m], world (only x and y are tracked).
        max_contact_error: largest contact position error [m] of the IK samples (support and
            swing tasks).
        max_com_error: largest horizontal CoM error [m] of the IK samples.
        min_clearance: smallest IK clearance [m] to the bodies and to the robot itself.
        ik_converged: fraction of the IK samples that converged.
        build_time: wall time [s] of :func:`connect`.
    """

    start: RobotState
    end: RobotState
    contacts: tuple[ContactState, ...]
    load_start: tuple[bool, ...]
    load_end: tuple[bool, ...]
    swing: SwingPath | None
    sigma: np.ndarray
    q_samples: np.ndarray
    com_start: np.ndarray
    com_end: np.ndarray
    max_contact_error: float
    max_com_error: float
    min_clearance: float
    ik_converged: float
    build_time: float
    _spline: CubicSpline = field(repr=False, compare=False)

    @property
    def swing_limb(self) -> str | None:
        return None if self.swing is None else self.swing.limb

    def largest_joint_step(self) -> tuple[float, str]:
        """The largest change [rad] of an actuated joint between two consecutive IK samples,
        and that joint's name. A path whose samples jump between IK branches is not followed
        by the spline between them (measured: 0.61-0.86 rad on four of the five failing
        segments of the lift-off-checked step-ladder plan, 0.76 rad on the car entry's only
        failing one, at most 0.24 rad on the car entry's 32 executed ones)."""
        m, qs = self._model, self.q_samples
        steps = np.array([np.abs(pin.difference(m, a, b)[6:]) for a, b in itertools.pairwise(qs)])
        j = int(np.argmax(steps.max(axis=0)))
        return float(steps[:, j].max()), str(m.names[j + 2])  # 1-DoF joints after the base

    def spline_clearance(
        self, bodies: Sequence = (), points: int = SPLINE_POINTS
    ) -> SplineClearance:
        """The smallest signed distance [m] of the joint spline *between* its IK samples.

        The IK keeps each sample clear (to ``-clearance_tol``, 1 mm), but not the spline
        joining them: where consecutive samples lie on different IK branches the spline
        cuts through whatever lies between (measured on the 0.35 m step-ladder plan's
        segment 21, second lift-off try: samples clear, the spline 48.6 mm into the rail).
        Checked at ``points`` values of ``sigma`` evenly inside each interval, against
        ``bodies`` and the robot itself, with the IK's exemptions: the distal shapes of
        the held contacts, and of the swing limb at its target, are not checked against
        the bodies within 10 mm of their contact regions (:func:`planner.ik.touched_bodies`).

        Args:
            bodies: the scene bodies the path was connected among (the same objects).
            points: configurations checked per interval between two IK samples (>= 1).

        Returns:
            The smallest distance [m] (``inf`` if nothing is within 5 cm), where
            (``sigma``) and which pair (:class:`SplineClearance`).
        """
        if points < 1:
            raise InvalidInput("points", points, "must be >= 1")
        bodies = tuple(bodies)
        key = (tuple(id(b) for b in bodies), points)
        hit = self._clearances.get(key)  # the same path checked again (a retry, playback)
        if hit is not None and all(x is y for x, y in zip(hit[0], bodies, strict=True)):
            return hit[1]
        out = self._spline_clearance(bodies, points)
        self._clearances[key] = (bodies, out)
        return out

    def _spline_clearance(self, bodies: tuple, points: int) -> SplineClearance:
        """:meth:`spline_clearance`, computed."""
        checker = collision_checker(self._robot, bodies)
        held = list(self.contacts)
        if self.swing is not None:
            held.append(self.end.contact(self.swing.limb))
        ignore = touched_bodies(checker, tuple(held), 0.01)
        m, d = self._model, checker.work_data
        u = np.arange(1, points + 1) / (points + 1)
        sig = (self.sigma[:-1, None] + u[None] * np.diff(self.sigma)[:, None]).ravel()
        best, at = np.inf, None
        for x in sig:
            pin.forwardKinematics(m, d, self.q(float(x)))
            dist = checker.smallest_distance(d, ignore, 0.05)
            if dist < best:
                best, at = dist, float(x)
        if at is None:
            return SplineClearance(np.inf, float("nan"), "", "")
        worst = checker.min_clearance(self.q(at), ignore)
        return SplineClearance(float(worst.value), at, worst.link, worst.other)

    def q(self, sigma: float) -> np.ndarray:
        """Configuration (nq,) at path parameter ``sigma`` in [0, 1]."""
        v = self._spline(float(np.clip(sigma, 0.0, 1.0)))
        return pin.integrate(self.start_model, np.asarray(self.start.q), v)

    @property
    def start_model(self):
        return self._model

    def derivatives(self, sigma: float, h: float = 1e-3) -> tuple[np.ndarray, np.ndarray]:
        """``dq/dsigma`` and ``d2q/dsigma2`` (nv,) by central differences of the spline."""
        m = self._model

        def vel(x):
            return pin.difference(m, self.q(x - h), self.q(x + h)) / (2 * h)

        v = vel(sigma)
        a = (vel(sigma + h) - vel(sigma - h)) / (2 * h)
        return v, a

    def wrench_bounds(self, sigma: float) -> np.ndarray:
        """Bound on each contact's normalised wrench at ``sigma``, shape (k,) in [0, 1].

        A loaded contact goes up as ``sigma``; a released one down as ``1 - sigma /
        release`` (zero from ``release`` on, where its limb lifts off).
        """
        a = np.array(self.load_start, dtype=float)
        b = np.array(self.load_end, dtype=float)
        down = float(np.clip(1.0 - sigma / self.release, 0.0, 1.0))
        return a * b + a * (1.0 - b) * down + (1.0 - a) * b * sigma

    _model: object = field(default=None, repr=False, compare=False)
    _robot: Robot | None = field(default=None, repr=False, compare=False)
    #: :meth:`spline_clearance`'s results kept: (body ids, points) -> (bodies, result)
    _clearances: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    #: Path parameter at which released contacts carry no load and their limbs lift off
    #: (1: held to the end, the end key pose keeps the limb on its contact).
    release: float = 1.0
    #: The released limbs that lift off their contact at ``release`` (module docstring).
    lifted: tuple[str, ...] = ()
    #: Where on the line between the key poses' horizontal CoMs the CoM is at ``release``
    #: (1: the end key pose's; less: the least loaded lift-off posture, module docstring).
    lift_off_fraction: float = 1.0


def connect(
    robot: Robot,
    start: RobotState,
    end: RobotState,
    bodies: Sequence = (),
    *,
    samples: int = 21,
    approach_distance: float = 0.05,
    margin: float = 0.03,
    ik_iterations: int = 60,
    release: float = 0.5,
    lift_tol: float = 1e-3,
    seeding: str = "interpolate",
    ik_damping: float = 1e-3,
    bidirectional: bool = True,
    trunk_clearance: bool = True,
    gravity_weight: float = 0.0,
    gravity_trust_region: float = 0.05,
    lift_off_scan: bool = True,
    lifted_com_height: bool = False,
    lift_off_overshoot: float = 0.0,
) -> MotionPath:
    """Whole-body path from key pose ``start`` to key pose ``end`` (module docstring).

    Args:
        robot: robot profile.
        start, end: consecutive key poses of a plan.
        bodies: scene bodies (collision-free IK, via points).
        samples: number of IK samples along the path (>= 3).
        approach_distance: stand-off [m] of the swing limb's approach point (5 cm).
        margin: clearance [m] kept by the swing path's via points.
        ik_iterations: IK iteration cap per sample.
        release: path parameter in (0, 1) at which a released contact whose limb is off its
            contact in the end key pose carries no load any more and the limb lifts off.
        lift_tol: distance [m] of the released limb's end pose from its contact above which
            it lifts off (below, the contact is held to the end, as a hand's remove).
        seeding: ``"interpolate"``: each IK sample starts from the previous one moved by one
            step of the key poses' joint-space interpolation (then from the previous one
            alone if that does not converge); ``"forward"``: from the previous one only.
        ik_damping: Tikhonov damping of the IK steps (larger than the IK's default: the
            solution stays near its seed in the null space, module docstring).
        bidirectional: also solve a backward pass from the end key pose and polish the
            smoothstep blend of the two passes (module docstring; the forward pass alone
            where a backward sample does not converge); off: the forward pass with the
            remaining difference to the end spread over it (the former path).
        trunk_clearance: the swing path's via points also keep ``margin`` to the robot's
            trunk (pelvis, torso, head) as placed at the start and at the end key pose
            (:func:`swing_path`'s ``trunk_configurations``).
        gravity_weight: weight of the IK's gravity task (:func:`planner.ik.solve_ik`) on
            the actuated joints whose subtree holds no contact (0: off). Measured on the
            0.6 step-ladder plan's 21 segments (with the two options above, before the
            backward pass's convergence rule): at 0.01 the
            hand swings' windows become [3.53, 8.0] and [1.98, 8.0] s (from [2.56, 4.62]
            and [3.53, 8.0]) and one more segment gets one, but two lose theirs and ten
            start later (e.g. 0.6 -> 3.3 s), so it is off by default.
        gravity_trust_region: the IK's trust region [rad or m] with the gravity task.
        lift_off_scan: for a remove whose limb lifts off, if the static lift-off posture at
            the end key pose's CoM exceeds the instantaneous limits, release the limb with
            the CoM where :func:`lift_off` finds the least loaded lift-off posture on the
            line between the key poses' CoMs (``MotionPath.lift_off_fraction``; module
            docstring); off: always at the end key pose's CoM (the former path).
        lifted_com_height: after a lift-off the CoM height follows the smoothstep from its
            height at the release (the forward pass's) to the end key pose's (a CoM task on
            all three axes); off: the height is left to the IK, as before the release.
            Measured on the 0.35 m step-ladder plan's segment 21 (the left foot leaving
            step 1, 8 s): off, the base rose 9 cm within 0.2 s after the release (the IK
            straightening the standing leg at one sample), 1.16 x the instantaneous limit
            on the standing hip; on, 1.02. Off by default; :func:`lift_off_retry` uses it.
        lift_off_overshoot: the lift-off may happen beyond the end key pose's CoM, up to
            ``1 + lift_off_overshoot`` of the way, where its posture holds within
            ``tau_max`` (:func:`_lift_off_fraction`); 0: within the way (default;
            :func:`lift_off_retry` uses 1).

    Raises:
        InvalidInput: the two states move more than one limb, or ``samples < 3``.
    """
    t0 = time.perf_counter()
    if samples < 3:
        raise InvalidInput("samples", samples, "need at least 3 samples")
    moved = [
        c.limb
        for c in end.contacts
        if start.contact(c.limb) is None or not _same_pose(start.contact(c.limb), c)
    ]
    if len(moved) > 1:
        raise InvalidInput("end", moved, "a transition moves one limb at most")
    swing_limb = moved[0] if moved else None
    limbs = [c.limb for c in start.contacts] + [
        c.limb for c in end.contacts if start.contact(c.limb) is None
    ]
    contacts = tuple(start.contact(lb) or end.contact(lb) for lb in limbs if lb != swing_limb)
    load_start = tuple(_loaded(start, c.limb) for c in contacts)
    load_end = tuple(_loaded(end, c.limb) for c in contacts)
    swing = None
    if swing_limb is not None:
        swing = swing_path(
            robot,
            swing_limb,
            start.q,
            end.contact(swing_limb),
            bodies,
            approach_distance=approach_distance,
            margin=margin,
            trunk_configurations=(start.q, end.q) if trunk_clearance else (),
        )
    m = robot.model
    c0, c1 = np.array(start.com), np.array(end.com)
    sig = np.linspace(0.0, 1.0, samples)
    lifts = {}  # released limb -> (contact, end position, end rotation)
    d_end = m.createData()
    pin.framesForwardKinematics(m, d_end, np.asarray(end.q))
    for ct, was, now in zip(contacts, load_start, load_end, strict=True):
        if was and not now and end.contact(ct.limb) is None:
            oMe = d_end.oMf[robot.limb(ct.limb).frame_id]
            if np.linalg.norm(oMe.translation - ct.position) > lift_tol:
                lifts[ct.limb] = (ct, oMe.translation.copy(), oMe.rotation.copy())
    if lifts and not 0.0 < release < 1.0:
        raise InvalidInput("release", release, "must lie in (0, 1)")
    rel = release if lifts else 1.0
    frac = 1.0  # where on the CoM line the released limb lifts off
    if lifts and lift_off_scan:
        frac = _lift_off_fraction(robot, start, end, bodies, lift_off_overshoot)
    c_rel = c0 + frac * (c1 - c0)  # CoM target at the lift-off
    lift_paths = {
        lb: _lifted_path(
            robot,
            ct,
            p1,
            R1,
            start.q,
            bodies,
            margin=margin,
            rise=max(float((p1 - ct.position) @ ct.normal), approach_distance),
            top=approach_distance,
        )
        for lb, (ct, p1, R1) in lifts.items()
    }

    def lifted(ct, x):
        """The released limb's contact frame after lift-off (:func:`_lifted_path`)."""
        pos, R = lift_paths[ct.limb].pose(float(_smoothstep((x - rel) / (1.0 - rel))))
        return ContactState(ct.limb, pos, R, ct.limits)

    rise = {}  # lifted_com_height: the CoM height [m] of the forward pass at the release

    def tasks(x):
        cs = [lifted(ct, x) if ct.limb in lifts and x > rel else ct for ct in contacts]
        if swing is not None:
            lim = end.contact(swing.limb).limits
            cs.append(ContactState(swing.limb, swing.position(x), swing.rotation(x), lim))
        # with a lift-off, the CoM is over the remaining supports before the limb leaves
        # (at c_rel), then goes on to the end key pose's with the limb off its contact
        if x <= rel:
            return cs, c0 + (c_rel - c0) * (x / rel)
        u = float(_smoothstep((x - rel) / (1.0 - rel)))
        com = c_rel + (c1 - c_rel) * u
        if "z" in rise:
            com = com.copy()
            com[2] = rise["z"] + (c1[2] - rise["z"]) * u
        return cs, com

    kw = dict(max_iterations=ik_iterations, damping=ik_damping)
    if gravity_weight > 0:  # actuated joints whose subtree holds no contact: least gravity torque
        held = [c.limb for c in contacts]
        kw["gravity_joints"] = robot.unloaded_joints(held, locked=True).tolist()
        kw["gravity_weight"] = gravity_weight
        kw["trust_region"] = gravity_trust_region
    qa, qb = np.asarray(start.q), np.asarray(end.q)

    def solve(x, *seeds):
        """The IK from the first seed that converges (else the smallest contact error)."""
        cs, com = tasks(x)
        # lifted_com_height after the release: the CoM task on all three axes
        axes = {"com_weights": (1.0, 1.0, 1.0)} if "z" in rise and x > rel else {}
        best, error = None, None
        for q_init in seeds:
            try:
                ik = solve_ik(robot, cs, com, q_init, bodies, **kw, **axes)
                if not ik.converged:  # finish with the plain IK (damping: slow near singularities)
                    ik = solve_ik(
                        robot, cs, com, ik.q, bodies, max_iterations=ik_iterations, **axes
                    )
            except PlannerError as e:  # e.g. a target out of reach from this seed's hip
                error = e
                continue
            if ik.converged:
                return ik
            err = max(e[0] for e in ik.contact_errors.values())
            if best is None or err < best[0]:
                best = (err, ik)
        if best is None:
            raise error
        return best[1]

    if seeding not in ("interpolate", "forward"):
        raise InvalidInput("seeding", seeding, "must be 'interpolate' or 'forward'")
    # forward pass: each sample warm-started by the previous one, moved by the step of the
    # key poses' joint-space interpolation ("interpolate") or not ("forward")
    step = pin.difference(m, qa, qb) / (samples - 1) if seeding == "interpolate" else np.zeros(m.nv)
    qs = [np.array(qa)]
    for x in sig[1:]:
        if lifted_com_height and lifts and x > rel and "z" not in rise:
            rise["z"] = float(pin.centerOfMass(m, m.createData(), qs[-1])[2])
        seeds = [pin.integrate(m, qs[-1], step), qs[-1]] if seeding == "interpolate" else [qs[-1]]
        qs.append(np.array(solve(x, *seeds).q))
    if bidirectional:  # backward pass from the end key pose, blended with the forward one
        qr = [np.array(qb)]
        try:
            for x in sig[-2::-1]:
                ik = solve(x, pin.integrate(m, qr[-1], -step), qr[-1])
                if not ik.converged:  # a stalled backward sample may jump on: forward only
                    raise PlannerError("the backward pass does not converge")
                qr.append(np.array(ik.q))
            qr = qr[::-1]
        except PlannerError:  # or a target out of reach from the end's side
            bidirectional = False
    # spread the remaining difference to the end key pose, then polish
    delta = pin.difference(m, qs[-1], qb)
    errs, com_errs, clear, conv = [], [], [], 0
    out = []
    for k, x in enumerate(sig):
        if k == 0:
            out.append(np.array(start.q))
        elif k == samples - 1:
            out.append(np.array(end.q))
        else:
            if bidirectional:
                u = float(_smoothstep(x))
                q_blend = pin.interpolate(m, qs[k], qr[k], u)
                ik = solve(x, q_blend, qs[k] if u < 0.5 else qr[k])
            else:
                q_blend = pin.integrate(m, qs[k], float(_smoothstep(x)) * delta)
                ik = solve(x, q_blend, qs[k])
            out.append(np.array(ik.q))
            errs.append(max(e[0] for e in ik.contact_errors.values()))
            com_errs.append(ik.com_error)
            clear.append(ik.min_clearance)
            conv += int(ik.converged)
    qs = np.array(out)
    v = np.array([pin.difference(m, qs[0], q) for q in qs])
    sp = CubicSpline(sig, v, axis=0)
    qs.setflags(write=False)
    return MotionPath(
        start=start,
        end=end,
        contacts=contacts,
        load_start=load_start,
        load_end=load_end,
        swing=swing,
        sigma=_ro(sig),
        q_samples=qs,
        com_start=_ro(c0),
        com_end=_ro(c1),
        max_contact_error=float(max(errs, default=0.0)),
        max_com_error=float(max(com_errs, default=0.0)),
        min_clearance=float(min(clear, default=np.inf)),
        ik_converged=conv / max(samples - 2, 1),
        build_time=time.perf_counter() - t0,
        _spline=sp,
        _model=m,
        _robot=robot,
        release=rel,
        lifted=tuple(lifts),
        lift_off_fraction=frac,
    )


def _lift_off_fraction(
    robot: Robot, start: RobotState, end: RobotState, bodies, overshoot: float = 0.0
) -> float:
    """Where on the line between the key poses' horizontal CoMs [-] (0: start, 1: end) a
    remove's limb lifts off in :func:`connect`.

    With ``overshoot`` > 0, first the postures within ``tau_max`` (:func:`lift_off`,
    ``sustained``) at fractions 0, 0.1, ..., ``1 + overshoot``: 1 when the one at the end
    key pose's CoM is, else the fraction nearest 1 of those that are. Measured on the 0.35 m
    step-ladder plan's segment 21 (the left foot leaving step 1, the right foot on step 2):
    at the end key pose's CoM the standing hip needs 1.42 ``tau_max`` to lift the foot (within
    the instantaneous limit, so the lift-off check accepts it), and the body then rises
    15 cm on that leg: every duration broke the 3 s average or, faster, the instantaneous
    limit. At 1.3 of the way (2.5 cm further over the standing foot) the lift-off is within
    ``tau_max`` and the motion has a window ([7.4, 8] s).

    Otherwise (no such posture, or ``overshoot`` 0): 1 when the static lift-off posture at
    the end key pose's CoM is within the instantaneous limits (or the transition is not a
    plain remove), else the fraction of :func:`lift_off`'s least loaded posture over
    ``LIFT_OFF_FRACTIONS`` (1 when none has wrenches within the contact limits)."""
    fr, n_plain = LIFT_OFF_FRACTIONS, len(LIFT_OFF_FRACTIONS)
    if overshoot > 0:
        n = round(10 * (1.0 + overshoot))
        fr = tuple(float(f) for f in np.linspace(0.0, 1.0 + overshoot, n + 1))
    try:
        postures = _lift_off_postures(robot, start, end, bodies, fr)
    except InvalidInput:  # e.g. a released contact while another limb swings
        return 1.0
    if overshoot > 0:
        lo = _lift_off_peaks(robot, start, end, fr, postures, sustained=True)
        ok = [f for f, p in zip(fr, lo.peaks, strict=True) if p <= 1.0 + LIMIT_TOL]
        if ok:
            return float(min(ok, key=lambda f: abs(f - 1.0)))
        if fr[:n_plain] != LIFT_OFF_FRACTIONS:  # another IK chain: scan again
            postures = _lift_off_postures(robot, start, end, bodies, LIFT_OFF_FRACTIONS)
        fr, postures = LIFT_OFF_FRACTIONS, postures[:n_plain]
    lo = _lift_off_peaks(robot, start, end, fr, postures)
    if lo.peaks[-1] <= 1.0 + LIMIT_TOL or not np.isfinite(lo.peak):
        return 1.0
    return float(lo.fraction)


@dataclass(frozen=True)
class LiftOff:
    """The best static lift-off posture of a remove transition (:func:`lift_off`).

    Attributes:
        limb: the removed limb.
        peak: ``max |BRLV|`` [-] of the best posture under the instantaneous limits (joint
            torques over ``tau_max / 0.7``, or over ``tau_max`` with ``sustained``; contact
            forces and moments over their F_max),
            the removed limb touching its contact with zero wrench (``inf``: no posture has
            wrenches within the contact limits).
        fraction: where on the line between the key poses' horizontal CoMs the best posture
            lies [-] (0: start, 1: end).
        joint: the element of ``peak``: a joint name, or ``"<limb>.<component>"`` for a
            contact force or moment (e.g. ``"right_foot.fz"``).
        q: the best posture (nq,) (``None`` if no IK solved).
        peaks: ``peak`` per fraction tried.
    """

    limb: str
    peak: float
    fraction: float
    joint: str
    q: np.ndarray | None
    peaks: tuple[float, ...]

    @property
    def feasible(self) -> bool:
        """Some posture is within the instantaneous limits (to ``LIMIT_TOL``)."""
        return self.peak <= 1.0 + LIMIT_TOL


def lift_off(
    robot: Robot,
    start: RobotState,
    end: RobotState,
    bodies: Sequence = (),
    *,
    fractions: Sequence[float] = LIFT_OFF_FRACTIONS,
    ik_iterations: int = 100,
    solver: str = "daqp",
    q_init: np.ndarray | None = None,
    contact_tol: tuple[float, float] = (1e-3, 1e-2),
    sustained: bool = False,
) -> LiftOff:
    """Can the limb removed from ``start`` to ``end`` leave its contact statically?

    Any continuous motion from a key pose with the limb loaded to one with the limb off its
    contact passes a posture where the limb touches with zero wrench (the lift-off; without
    toe-off or a jump). This scans such postures: the IK holds all of ``start``'s contacts
    with the CoM horizontally at ``fractions`` of the way to ``end``'s (warm-started from one
    fraction to the next), and the static BRLV QP under the instantaneous limits gives the
    removed limb zero wrench; a posture is within the limits when its whole BRLV is (the
    torques and the supports' normalised forces and moments: the QP's relaxed solution keeps
    the torques within the limits by loading a support beyond its F_max). Measured on the
    step ladder at torque scale 0.6 (CoP half size 3.5 cm): leaving the ground with the
    other foot on step 1 (20 cm up, 53 cm ahead) needs the standing knee at 1.6-2.3
    ``tau_max`` (1.13-1.6 x the instantaneous limit) at every fraction, also with the CoM
    raised (30 % of the way: 1.13; the CoM cannot rise there, the IK does not reach it);
    at 0.8 the standing foot carries 1.06-1.07 F_max at every fraction from 30 % (the knee
    then at 0.85-0.99 x the instantaneous limit), at 1.0 it does except at the remove
    state's CoM; leaving step 1 with the other foot on step 3 has no wrenches within the
    contact limits at any fraction (the CoM cannot come within 24 cm of the step-3 foot
    with the step-1 foot still touching). Such a remove key pose has no
    feasible motion to it, whatever the timing. A fraction whose IK leaves a contact more
    than ``contact_tol`` off counts as ``inf`` (no such posture found); the CoM need not be
    met (the wrench QP is solved at the posture found; as in :func:`connect`, whose IK
    samples keep the best effort).

    :func:`connect` releases such a limb at ``release`` with the CoM at ``end``'s (fraction
    1) when that posture is within the limits, else at the best fraction (``lift_off_scan``);
    the sequencer accepts a lifted remove when some fraction is
    (``SequencerConfig.lift_off_check``).

    Args:
        fractions: where on the line between the key poses' horizontal CoMs to look [-].
        ik_iterations: iteration cap of each IK.
        solver: QP solver of the wrench QP.
        q_init: the first IK's seed (nq,) (default ``start.q``; later ones are
            warm-started by the previous fraction's posture).
        contact_tol: largest contact position [m] and rotation [rad] error of a posture.
        sustained: the postures' BRLV under ``tau_max`` instead of the instantaneous limits.

    Raises:
        InvalidInput: ``start`` and ``end`` are not a remove (one contact of ``start``
            absent from ``end``, no new contact).
    """
    postures = _lift_off_postures(
        robot, start, end, bodies, fractions, ik_iterations, q_init, contact_tol
    )
    return _lift_off_peaks(robot, start, end, fractions, postures, solver, sustained)


def _removed_limb(start: RobotState, end: RobotState) -> str:
    """The one limb in contact at ``start`` and not at ``end`` (:func:`lift_off`'s check)."""
    gone = [c.limb for c in start.contacts if end.contact(c.limb) is None]
    new = [c.limb for c in end.contacts if start.contact(c.limb) is None]
    if len(gone) != 1 or new:
        raise InvalidInput("end", (gone, new), "a remove releases exactly one contact")
    return gone[0]


def _lift_off_postures(
    robot: Robot,
    start: RobotState,
    end: RobotState,
    bodies: Sequence,
    fractions: Sequence[float],
    ik_iterations: int = 100,
    q_init: np.ndarray | None = None,
    contact_tol: tuple[float, float] = (1e-3, 1e-2),
) -> tuple[np.ndarray | None, ...]:
    """:func:`lift_off`'s postures (nq,) per fraction, ``None`` where the IK does not hold
    ``start``'s contacts within ``contact_tol`` ([m], [rad]). Each IK is warm-started by the
    previous fraction's result, so a scan whose fractions begin with another's repeats its
    postures exactly (:func:`_lift_off_fraction` evaluates one scan under both limits)."""
    _removed_limb(start, end)
    contacts = tuple(start.contacts)
    c0, c1 = np.asarray(start.com, float), np.asarray(end.com, float)
    q = np.asarray(start.q if q_init is None else q_init)
    out: list[np.ndarray | None] = []
    for f in fractions:
        try:
            ik = solve_ik(
                robot, contacts, c0 + f * (c1 - c0), q, bodies,
                max_iterations=ik_iterations, damping=1e-3,
            )  # fmt: skip
        except PlannerError:
            out.append(None)
            continue
        q = np.asarray(ik.q)
        pos, rot = np.max(list(ik.contact_errors.values()), axis=0)
        held = ik.converged or (pos <= contact_tol[0] and rot <= contact_tol[1])
        out.append(q if held else None)
    return tuple(out)


def _lift_off_peaks(
    robot: Robot,
    start: RobotState,
    end: RobotState,
    fractions: Sequence[float],
    postures: Sequence[np.ndarray | None],
    solver: str = "daqp",
    sustained: bool = False,
) -> LiftOff:
    """:func:`lift_off`'s result from its postures (:func:`_lift_off_postures`): the static
    BRLV QP at each, the removed limb's wrench bound 0, under ``tau_max`` (``sustained``) or
    the instantaneous limits."""
    limb = _removed_limb(start, end)
    contacts = tuple(start.contacts)
    bounds = np.array([0.0 if c.limb == limb else 1.0 for c in contacts])
    limits = robot if sustained else instantaneous_robot(robot)
    z = np.zeros(robot.model.nv)
    best = (np.inf, np.nan, "", None)
    peaks = []
    for f, q in zip(fractions, postures, strict=True):
        try:
            if q is None:
                raise PlannerError("the IK does not hold the contacts at this fraction")
            sol = dynamic_wrenches(limits, q, z, z, contacts, solver, wrench_bounds=bounds)
        except (InfeasibleStance, PlannerError):
            peaks.append(np.inf)
            continue
        peak, what = _largest_element(sol.brlv)
        peaks.append(peak)
        if peak < best[0]:
            best = (peak, float(f), what, q)
    return LiftOff(limb, best[0], best[1], best[2], best[3], tuple(peaks))


def _largest_element(brlv: BRLV) -> tuple[float, str]:
    """``(max |BRLV| [-], its name)``: a joint name, or ``"<limb>.<component>"`` for a
    contact force or moment (normalised by its F_max)."""
    e = np.abs(brlv.elements)
    j = int(np.argmax(e))
    return float(e[j]), brlv.element_names[j]


# -- dynamic wrench QP ------------------------------------------------------------------------
def build_dynamic_wrench_qp(
    robot: Robot,
    q: np.ndarray,
    dq: np.ndarray,
    ddq: np.ndarray,
    contacts: Sequence[ContactState],
    *,
    torque_weight: float = 1.0,
    torque_limits: bool = True,
    wrench_bounds: np.ndarray | None = None,
    data=None,
) -> WrenchQP:
    """The BRLV wrench QP of :mod:`planner.statics` with the equation of motion as equality.

    ``g(q)`` is replaced by the inverse dynamics ``b = rnea(q, dq, ddq) = M ddq + h`` [N, N m]
    (Pinocchio, gravity included): the floating-base rows require ``b_base = J_base^T F`` and
    the actuated torques are ``tau = b_act - J_act^T F``. With ``dq = ddq = 0`` the problem is
    exactly :func:`planner.statics.build_wrench_qp`'s.

    Args:
        robot: robot profile.
        q: configuration (nq,).
        dq: velocity (nv,) (free-flyer twist in the base's LOCAL frame, joint rates [rad/s]).
        ddq: acceleration (nv,), same coordinates.
        contacts: contacts (wrench order), each wrench in its contact frame.
        torque_weight: weight of the normalised torques in the objective.
        torque_limits: include ``|tau| <= tau_max`` and ``|F / F_max| <= 1``.
        wrench_bounds: optional per-contact bound ``u_i`` in [0, 1], shape (k,):
            ``|F_i / F_max_i| <= u_i`` (always applied when given, also without torque limits).
        data: optional Pinocchio data.
    """
    q = robot.check_configuration(q)
    model = robot.model
    data = data if data is not None else model.createData()
    b = pin.rnea(model, data, q, np.asarray(dq, float), np.asarray(ddq, float)).copy()
    return build_wrench_qp(
        robot,
        q,
        contacts,
        torque_weight=torque_weight,
        torque_limits=torque_limits,
        data=data,
        generalized_force=b,
        wrench_bounds=wrench_bounds,
    )


def dynamic_wrenches(
    robot: Robot,
    q: np.ndarray,
    dq: np.ndarray,
    ddq: np.ndarray,
    contacts: Sequence[ContactState],
    solver: str = "daqp",
    *,
    wrench_bounds: np.ndarray | None = None,
    torque_weight: float = 1.0,
    data=None,
) -> WrenchSolution:
    """Contact wrenches and joint torques of a moving robot, minimising the BRLV norm.

    Solves :func:`build_dynamic_wrench_qp`; when the torque limits make it infeasible, the
    relaxed problem (equation of motion and contact limits only) gives ``relaxed=True`` and
    torques that show by how much the limits are exceeded.

    Raises:
        InfeasibleStance: no wrenches within the contact limits produce the motion.
    """
    q = robot.check_configuration(q)
    data = data if data is not None else robot.model.createData()
    b = pin.rnea(robot.model, data, q, np.asarray(dq, float), np.asarray(ddq, float)).copy()
    return optimize_brlv(
        robot,
        q,
        contacts,
        solver,
        torque_weight=torque_weight,
        data=data,
        generalized_force=b,
        wrench_bounds=wrench_bounds,
    )


# -- timed trajectory -------------------------------------------------------------------------
@dataclass(frozen=True)
class Trajectory:
    """A timed whole-body trajectory with its inverse dynamics.

    Attributes:
        duration: motion time T [s].
        times: sample times [s], shape (N,), from 0 to T.
        q: configurations, shape (N, nq).
        dq: velocities, shape (N, nv) (free-flyer twist in the base's LOCAL frame [m/s, rad/s],
            joint rates [rad/s]).
        ddq: accelerations, shape (N, nv), same coordinates [m/s^2, rad/s^2].
        tau: actuated joint torques [N m], shape (N, nu) (``nan`` where no wrenches exist).
        wrenches: contact wrenches [N, N m], shape (N, k, 6), contact frames.
        brlv_max: ``max |BRLV|`` per sample [-], shape (N,), normalised by the instantaneous
            ``tau_max / 0.7`` (``sustained`` timing: by ``tau_max`` where a distribution
            within it exists, :func:`_motion_wrenches`).
        wrench_feasible: per sample, the full QP (torque and BRLV limits) was solvable.
        contact_feasible: per sample, wrenches within the contact limits exist at all.
        contacts: the contacts held during the motion (wrench order).
        swing_limb: limb moved, or ``None``.
        swing_target: the contact the swing limb lands on, or ``None``.
        start: the start key pose; end: the end key pose.
        wrench_bounds: per sample, the bound on each contact's normalised wrench, shape
            (N, k) in [0, 1] (:meth:`MotionPath.wrench_bounds`; 0: the contact carries no
            load, e.g. a released limb after lift-off); ``None``: all contacts loaded.
    """

    duration: float
    times: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    tau: np.ndarray
    wrenches: np.ndarray
    brlv_max: np.ndarray
    wrench_feasible: np.ndarray
    contact_feasible: np.ndarray
    contacts: tuple[ContactState, ...]
    swing_limb: str | None
    swing_target: ContactState | None
    start: RobotState
    end: RobotState
    wrench_bounds: np.ndarray | None = None

    @property
    def dt(self) -> float:
        """Sample spacing [s]."""
        return float(self.times[1] - self.times[0])

    def __repr__(self) -> str:
        return (
            f"Trajectory(T={self.duration:.2f} s, {len(self.times)} samples, "
            f"swing={self.swing_limb!r}, contacts={[c.limb for c in self.contacts]})"
        )


#: Friction model of the feet when a motion is timed (:func:`time_trajectory`). Eq. 3 bounds
#: ``f_x`` and ``f_y`` separately, so the BRLV QP may ask a foot for a tangential force of up
#: to ``sqrt(2) mu f_z`` diagonally, which PyBullet's (Coulomb) friction cone does not carry:
#: measured on the step ladder (1.0 x, ladder at 0.35 m), the left foot leaving the floor was
#: planned at ``|f_t| / f_z`` = 0.28-0.42 against mu = 0.3 and slipped 42 mm. The key poses
#: keep Eq. 3 as the paper writes it.
FOOT_FRICTION_CONE = "octagon"
#: Share of the feet's ``mu_xy`` a timed motion may use (:func:`time_trajectory`). With the
#: whole of it, the same foot was still planned at ``|f_t| / f_z`` = 0.30 = mu in its last
#: 0.3 s of unloading (56 N left). A right-hand swing of that plan slipped the left foot
#: 24 mm with the whole octagon and 4 mm at 0.8 (the unloading foot still slides 24 mm, from
#: forces the plan does not ask for); the 0.6 x plan's hand swing 13 loses its window at 0.8
#: (3 s average 1.03).
FOOT_FRICTION_SCALE = 0.8


def foot_friction(
    robot: Robot, contacts: Sequence[ContactState], friction_cone: str, friction_scale: float
) -> tuple[ContactState, ...]:
    """``contacts`` with the feet's :attr:`~planner.contact.TFMLimits.friction_cone` and
    ``friction_scale`` set (hands are held by grasp constraints in the executor: unchanged)."""
    if friction_cone not in FRICTION_CONES:
        raise InvalidInput("friction_cone", friction_cone, f"must be one of {FRICTION_CONES}")
    out = []
    for c in contacts:
        lim = c.limits
        if robot.limb(c.limb).kind == "foot" and (
            lim.friction_cone != friction_cone or lim.friction_scale != friction_scale
        ):
            lim = replace(lim, friction_cone=friction_cone, friction_scale=friction_scale)
            c = replace(c, limits=lim)
        out.append(c)
    return tuple(out)


def _unloading_friction(
    contacts: tuple[ContactState, ...], feet: Sequence[bool], bounds: np.ndarray
) -> tuple[ContactState, ...]:
    """``contacts`` with a foot whose wrench bound ``u`` [-] is below 1 (its load ramping out
    or in) allowed only ``u`` times its friction scale: an unloading foot carries less and
    less tangential force, so that it is not at the slipping limit when nearly free.

    Measured on the step ladder (1.0 x, ladder at 0.35 m): with the constant scale, the left
    foot leaving the floor was planned at ``|f_t| / f_z`` = 0.24 (0.8 mu) down to 56 N of
    normal force, slid at mu from there and had slipped 36-41 mm when it was released.
    """
    out = None
    for k, (c, foot) in enumerate(zip(contacts, feet, strict=True)):
        u = float(bounds[k])
        if foot and u < 1.0:
            out = list(contacts) if out is None else out
            scale = max(c.limits.friction_scale * u, 1e-3)
            out[k] = replace(c, limits=replace(c.limits, friction_scale=scale))
    return contacts if out is None else tuple(out)


def instantaneous_robot(robot: Robot) -> Robot:
    """``robot`` with the instantaneous torque limits ``tau_max / 0.7`` (module docstring)."""
    return load_robot(robot.name, torque_scale=robot.torque_scale / AVERAGE_RATIO)


def _motion_wrenches(
    robot: Robot,
    fast: Robot,
    q: np.ndarray,
    dq: np.ndarray,
    ddq: np.ndarray,
    contacts: Sequence[ContactState],
    solver: str,
    bounds: np.ndarray | None,
    data,
) -> WrenchSolution:
    """Wrenches of one trajectory sample: the BRLV QP under the instantaneous limits
    (``fast``); with ``robot`` not ``fast`` (``sustained`` timing), first under ``robot``'s
    limits and only where that is infeasible under ``fast``'s.

    The BRLV QP under the instantaneous limits minimises the BRLV norm in units of
    ``tau_max / 0.7``, so it trades torque between joints up to 1.43 ``tau_max`` even where a
    distribution within ``tau_max`` exists: measured on the step ladder (torque scale 0.6,
    CoP half size 3.5 cm), a foot swing and a hand swing whose key poses are both at load 1.0
    (distributions within ``tau_max`` hold them) got ``arm_*_4`` at 1.3-1.43 ``tau_max`` on
    every sample, and the 3 s average failed at every duration. Under ``tau_max`` first, the
    hand swing has a window; but executed in PyBullet, the distributions at ``tau_max``
    stand worse than the instantaneous ones (two segments of the default 0.6 plan that
    executed slipped 23 mm or fell, and the one-hand stance of ``test_executor`` fell), so
    :mod:`planner.playback` uses them only for a transition without a window otherwise.
    """
    if robot is not fast:
        sol = dynamic_wrenches(robot, q, dq, ddq, contacts, solver, wrench_bounds=bounds, data=data)
        if sol.feasible:
            return sol
    return dynamic_wrenches(fast, q, dq, ddq, contacts, solver, wrench_bounds=bounds, data=data)


def time_trajectory(
    robot: Robot,
    path: MotionPath,
    duration: float,
    *,
    dt: float | None = None,
    samples: int = 61,
    solver: str = "daqp",
    sustained: bool = False,
    friction_cone: str = FOOT_FRICTION_CONE,
    friction_scale: float = FOOT_FRICTION_SCALE,
) -> Trajectory:
    """Sample ``path`` over ``duration`` [s] and compute torques and contact wrenches.

    Args:
        robot: robot profile.
        path: the whole-body path (:func:`connect`).
        duration: motion time T [s] (> 0).
        dt: sample spacing [s]; overrides ``samples`` when given.
        samples: number of samples (uniform in time, both ends included).
        solver: QP solver of the dynamic wrench QP.
        sustained: wrenches within ``tau_max`` where they exist, else within the
            instantaneous limits (:func:`_motion_wrenches`); default: the BRLV QP under the
            instantaneous limits.
        friction_cone: the feet's friction model in the wrench QP
            (:attr:`~planner.contact.TFMLimits.friction_cone`); default ``"octagon"``
            (:data:`FOOT_FRICTION_CONE`), the wrenches that PyBullet's Coulomb cone carries.
        friction_scale: the share of the feet's ``mu_xy`` the wrench QP may use
            (:data:`FOOT_FRICTION_SCALE`).
    """
    if not np.isfinite(duration) or duration <= 0:
        raise InvalidInput("duration", duration, "must be positive and finite [s]")
    n = samples if dt is None else max(round(duration / dt) + 1, 3)
    times = np.linspace(0.0, duration, n)
    s = times / duration
    sig, ds, dds = phase(s)
    m = robot.model
    data = m.createData()
    fast = instantaneous_robot(robot)  # the motion's torque bounds
    k = len(path.contacts)
    Q = np.zeros((n, m.nq))
    V = np.zeros((n, m.nv))
    A = np.zeros((n, m.nv))
    tau = np.full((n, robot.nu), np.nan)
    W = np.full((n, k, 6), np.nan)
    bmax = np.full(n, np.nan)
    wf = np.zeros(n, dtype=bool)
    cf = np.zeros(n, dtype=bool)
    U = np.array([path.wrench_bounds(x) for x in sig]).reshape(n, k)
    contacts = foot_friction(robot, path.contacts, friction_cone, friction_scale)
    feet = [robot.limb(c.limb).kind == "foot" for c in contacts]
    for i in range(n):
        Q[i] = path.q(sig[i])
        dv, dd = path.derivatives(sig[i])
        V[i] = dv * ds[i] / duration
        A[i] = (dd * ds[i] ** 2 + dv * dds[i]) / duration**2
        try:
            first = robot if sustained else fast
            here = _unloading_friction(contacts, feet, U[i])
            sol = _motion_wrenches(first, fast, Q[i], V[i], A[i], here, solver, U[i], data)
        except InfeasibleStance:
            continue
        tau[i], W[i], bmax[i] = sol.tau, sol.wrenches, sol.brlv_max
        wf[i], cf[i] = sol.feasible, True
    end = path.end
    for a in (times, Q, V, A, tau, W, bmax, wf, cf, U):
        a.setflags(write=False)
    return Trajectory(
        duration=float(duration),
        times=times,
        q=Q,
        dq=V,
        ddq=A,
        tau=tau,
        wrenches=W,
        brlv_max=bmax,
        wrench_feasible=wf,
        contact_feasible=cf,
        contacts=path.contacts,
        swing_limb=path.swing_limb,
        swing_target=None if path.swing is None else end.contact(path.swing.limb),
        start=path.start,
        end=end,
        wrench_bounds=U,
    )


def hold_trajectory(
    robot: Robot,
    state: RobotState,
    duration: float,
    *,
    dt: float = 0.01,
    solver: str = "daqp",
    friction_cone: str = FOOT_FRICTION_CONE,
    friction_scale: float = FOOT_FRICTION_SCALE,
) -> Trajectory:
    """A static hold of key pose ``state`` for ``duration`` [s] (its contacts, its torques;
    the feet's wrenches within ``friction_cone`` and ``friction_scale``, as
    :func:`time_trajectory`'s)."""
    n = max(round(duration / dt) + 1, 2)
    times = np.linspace(0.0, duration, n)
    contacts = tuple(c for c in state.contacts if _loaded(state, c.limb))
    sol = dynamic_wrenches(
        instantaneous_robot(robot), state.q, np.zeros(robot.model.nv),
        np.zeros(robot.model.nv), foot_friction(robot, contacts, friction_cone, friction_scale),
        solver,
    )  # fmt: skip
    arrays = (
        times,
        np.tile(state.q, (n, 1)),
        np.zeros((n, robot.model.nv)),
        np.zeros((n, robot.model.nv)),
        np.tile(sol.tau, (n, 1)),
        np.tile(sol.wrenches, (n, 1, 1)),
        np.full(n, sol.brlv_max),
        np.full(n, sol.feasible),
        np.ones(n, dtype=bool),
    )
    for a in arrays:
        a.setflags(write=False)
    return Trajectory(float(duration), *arrays, contacts, None, None, state, state)


# -- timing -----------------------------------------------------------------------------------
def moving_average(
    times: np.ndarray,
    values: np.ndarray,
    window: float = AVERAGE_WINDOW,
    hold: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Trailing moving average of a sampled signal extended by static holds.

    Args:
        times: uniform sample times [s], shape (N,).
        values: signal, shape (N, ...) (e.g. torques [N m]).
        window: averaging window [s].
        hold: the first and last values are held for this long [s] before and after.

    Returns:
        ``(t, avg)``: end times [s] of the windows lying inside the extended signal and the
        averages there; when the extended signal is shorter than ``window``, the single mean
        of the whole extended signal, at its end time.
    """
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    dt = float(times[1] - times[0])
    nh = round(hold / dt)
    ext = np.concatenate([np.repeat(values[:1], nh, 0), values, np.repeat(values[-1:], nh, 0)])
    t = times[0] - nh * dt + dt * np.arange(len(ext))
    # trapezoidal cumulative integral
    cum = np.concatenate(
        [np.zeros((1, *ext.shape[1:])), np.cumsum(0.5 * (ext[1:] + ext[:-1]) * dt, 0)]
    )
    nw = round(window / dt)
    if nw >= len(ext) - 1:
        span = t[-1] - t[0]
        return t[-1:], (cum[-1:] / span) if span > 0 else ext[-1:]
    avg = (cum[nw:] - cum[:-nw]) / (nw * dt)
    return t[nw:], avg


@dataclass(frozen=True)
class TorquePeaks:
    """Torque peaks of one timed trajectory.

    Attributes:
        duration: T [s].
        instantaneous: ``max_t,j |tau_j| / (tau_max_j / 0.7)`` [-] (``inf`` if some sample
            has no wrenches within the contact limits).
        average: ``max_t,j |avg_3s(tau_j)| / tau_max_j`` [-].
        contact_ok: every sample has wrenches within the contact limits.
        joint_instantaneous: joint name of the instantaneous peak.
        joint_average: joint name of the average peak.
    """

    duration: float
    instantaneous: float
    average: float
    contact_ok: bool
    joint_instantaneous: str
    joint_average: str

    @property
    def feasible(self) -> bool:
        """Both limits met (to ``LIMIT_TOL``) and wrenches within the contact limits."""
        tol = 1.0 + LIMIT_TOL
        return self.contact_ok and self.instantaneous <= tol and self.average <= tol


def torque_peaks(robot: Robot, traj: Trajectory, *, hold: float = 0.0) -> TorquePeaks:
    """Both torque limits of ``traj`` as normalised peaks (module docstring, ``hold`` [s])."""
    ok = bool(np.all(traj.contact_feasible))
    names = robot.joint_names
    if not ok:
        return TorquePeaks(traj.duration, np.inf, np.inf, False, "", "")
    inst = np.abs(traj.tau) / instantaneous_robot(robot).tau_max
    _, avg = moving_average(traj.times, traj.tau, AVERAGE_WINDOW, hold)
    avgn = np.abs(avg) / robot.tau_max
    ji = int(np.argmax(inst.max(axis=0)))
    ja = int(np.argmax(avgn.max(axis=0)))
    return TorquePeaks(
        traj.duration, float(inst.max()), float(avgn.max()), True, names[ji], names[ja]
    )


@dataclass(frozen=True)
class TimingResult:
    """The feasible durations of a transition.

    Attributes:
        t_min, t_max: the feasible window [s] (``nan`` if no duration tried is feasible);
            the first contiguous feasible interval of the sweep, boundaries bisected.
        peaks: per tried duration (sorted by duration), the torque peaks.
        hold: hold [s] used for the average (module docstring).
        limit_below: what makes durations just below ``t_min`` infeasible
            (``"instantaneous"``, ``"average"``, ``"contact"`` or ``""``); without a window,
            what makes the shortest duration tried infeasible.
        limit_above: what makes durations just above ``t_max`` infeasible (``""`` when the
            largest duration tried is feasible); without a window, the longest one's.
        time: wall time of the search [s].
    """

    t_min: float
    t_max: float
    peaks: tuple[TorquePeaks, ...]
    hold: float
    limit_below: str
    limit_above: str
    time: float

    @property
    def feasible(self) -> bool:
        return bool(np.isfinite(self.t_min))

    @property
    def durations(self) -> np.ndarray:
        return np.array([p.duration for p in self.peaks])

    def __repr__(self) -> str:
        return (
            f"TimingResult(window=[{self.t_min:.3f}, {self.t_max:.3f}] s, "
            f"below: {self.limit_below!r}, above: {self.limit_above!r}, "
            f"{len(self.peaks)} durations)"
        )


def _binding(p: TorquePeaks) -> str:
    if not p.contact_ok:
        return "contact"
    if p.instantaneous > 1.0 + LIMIT_TOL:
        return "instantaneous"
    if p.average > 1.0 + LIMIT_TOL:
        return "average"
    return ""


def timing_window(
    robot: Robot,
    path: MotionPath,
    durations: Sequence[float] = (0.4, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0),
    *,
    hold: float = 0.0,
    samples: int = 61,
    bisections: int = 5,
    solver: str = "daqp",
    sustained: bool = False,
    friction_cone: str = FOOT_FRICTION_CONE,
    friction_scale: float = FOOT_FRICTION_SCALE,
) -> TimingResult:
    """Search the motion time T satisfying both torque limits (paper, IV-B).

    Sweeps ``durations`` [s], then bisects the boundaries of the first contiguous feasible
    interval ``bisections`` times each.

    Args:
        robot: robot profile.
        path: the whole-body path.
        durations: durations tried [s], increasing.
        hold: static holds [s] around the motion for the 3 s average.
        samples: time samples per trajectory.
        bisections: bisection steps per boundary.
        solver: QP solver.
        sustained, friction_cone, friction_scale: see :func:`time_trajectory`.
    """
    t0 = time.perf_counter()
    cache: dict[float, TorquePeaks] = {}

    def peaks(T: float) -> TorquePeaks:
        if T not in cache:
            tr = time_trajectory(
                robot, path, T, samples=samples, solver=solver, sustained=sustained,
                friction_cone=friction_cone, friction_scale=friction_scale,
            )  # fmt: skip
            cache[T] = torque_peaks(robot, tr, hold=hold)
        return cache[T]

    ds = sorted(float(d) for d in durations)
    ok = [peaks(T).feasible for T in ds]
    if not any(ok):
        ps = tuple(cache[k] for k in sorted(cache))
        return TimingResult(
            np.nan, np.nan, ps, hold, _binding(cache[ds[0]]), _binding(cache[ds[-1]]),
            time.perf_counter() - t0,
        )  # fmt: skip
    i = ok.index(True)
    j = i
    while j + 1 < len(ds) and ok[j + 1]:
        j += 1
    lo_bad = ds[i - 1] if i > 0 else None
    hi_bad = ds[j + 1] if j + 1 < len(ds) else None
    t_min, t_max = ds[i], ds[j]
    for _ in range(bisections if lo_bad is not None else 0):
        mid = 0.5 * (lo_bad + t_min)
        if peaks(mid).feasible:
            t_min = mid
        else:
            lo_bad = mid
    for _ in range(bisections if hi_bad is not None else 0):
        mid = 0.5 * (hi_bad + t_max)
        if peaks(mid).feasible:
            t_max = mid
        else:
            hi_bad = mid
    ps = tuple(cache[k] for k in sorted(cache))
    below = _binding(cache[lo_bad]) if lo_bad is not None else ""
    above = _binding(cache[hi_bad]) if hi_bad is not None else ""
    return TimingResult(t_min, t_max, ps, hold, below, above, time.perf_counter() - t0)


def segment_timing(robot: Robot, path: MotionPath) -> tuple[TimingResult, bool]:
    """The duration window a transition is executed in, and whether it needs the
    ``sustained`` wrench distribution (:func:`time_trajectory`): :func:`timing_window` with
    the default distribution first, then, if it finds no window, with the wrenches kept
    within tau_max. Used by :func:`planner.playback.execute_segment` and by the sequencer's
    ``connect_check``, so that both accept the same transitions."""
    timing = timing_window(robot, path)
    if timing.feasible:
        return timing, False
    alt = timing_window(robot, path, sustained=True)
    return (alt, True) if alt.feasible else (timing, False)


#: :func:`connect` options of :func:`lift_off_retry`.
LIFT_OFF_RETRY = MappingProxyType({"lifted_com_height": True, "lift_off_overshoot": 1.0})

#: :func:`connect` options of :func:`lift_off_retry`'s third try: the second try's, but the
#: lift-off at the end key pose's CoM (no ``lift_off_scan``) and twice the default IK samples.
LIFT_OFF_THIRD = MappingProxyType({**LIFT_OFF_RETRY, "lift_off_scan": False, "samples": 41})

RETRY_MAX_JOINT_STEP = 0.5
"""[rad] largest change of an actuated joint between two IK samples of a retried lifted
remove that :func:`planner.playback.execute_segment` accepts (also the default of the
sequencer's ``connect_max_joint_step``)."""


def path_defect(
    path: MotionPath,
    bodies: Sequence = (),
    max_joint_step: float = np.inf,
    max_penetration: float = np.inf,
) -> str:
    """Why ``path`` would not be followed as planned, or ``""``: an actuated joint moves
    more than ``max_joint_step`` [rad] between two IK samples
    (:meth:`MotionPath.largest_joint_step`), or the joint spline between them goes deeper
    than ``max_penetration`` [m] into ``bodies`` or the robot itself
    (:meth:`MotionPath.spline_clearance`; not computed when ``inf``). The cheap joint-step
    test comes first; both come before any timing."""
    jump, joint = path.largest_joint_step()
    if jump > max_joint_step:
        return f"jumps {jump:.2f} rad ({joint}) between IK samples"
    if max_penetration < np.inf:
        gap = path.spline_clearance(bodies)
        if gap.value < -max_penetration:
            if gap.value < 0:
                how = f"goes {-gap.value * 1e3:.1f} mm into"
            else:  # a limit below zero asks for clearance
                how = f"comes within {gap.value * 1e3:.1f} mm of"
            return f"{how} {gap.other} ({gap.link}) between IK samples (sigma {gap.sigma:.2f})"
    return ""


def lift_off_retry(
    robot: Robot,
    start: RobotState,
    end: RobotState,
    bodies: Sequence,
    path: MotionPath,
    max_joint_step: float = np.inf,
    max_penetration: float = np.inf,
) -> tuple[MotionPath, TimingResult, bool] | None:
    """More tries for a remove whose limb lifts off and whose ``path`` (:func:`connect`
    with its defaults) has no duration window or a :func:`path_defect` (the callers decide;
    the tries are the same): ``(path, timing, sustained)`` of the first
    that connects, has no :func:`path_defect` (no actuated joint moving more than
    ``max_joint_step`` [rad] between two IK samples, the joint spline no deeper than
    ``max_penetration`` [m] in a body or the robot; tested before the timing) and has a
    :func:`segment_timing` window; ``None`` when none does (or ``path`` lifts nothing off).

    1. ``LIFT_OFF_RETRY``: the lift-off beyond the end key pose's CoM where it holds within
       ``tau_max``, the CoM height after it a smoothstep.
    2. ``LIFT_OFF_THIRD``: the same, but the lift-off at the end key pose's CoM, with 41 IK
       samples. Measured on Talos' 0.35 m step-ladder plan at 1.0 x, segment 21 (the left
       foot leaving step 1, the right foot on step 2, both hands on the rails): the second
       try has a window ([7.38, 8] s), but its lift-off scan releases the foot 1.3 of the way
       with the left elbow folded to -2.34 rad, and its IK samples jump back to the end key
       pose's arm branch between sigma 0.65 and 0.70 (``arm_left_2_joint`` 1.34 rad, the
       standing knee 0.75 rad, in 0.22 s): the spline between them puts the head 48.6 mm
       into the right rail (the samples are clear), and in PyBullet the head hits it, the
       left grasp is lost and the robot falls at 5.2 s. The third try jumps 0.29 rad at
       most (0.57 with 21 samples, which have no window), keeps 4.8 mm from the bodies, has
       the window [6.81, 8] s and executes. Either test alone refuses the second try.

    Tries, not the default, because they change the paths of removes that have a window:
    measured with the second try's options on by default, the car entry's ``connect_check``
    search (1.0 x) spent its 50 backtracks without a plan (it finds one with the defaults,
    every segment executed), and the 0.35 m step-ladder plan's segment 9 had [3.75, 6.31] s
    instead of [6.56, 8] s. Used by :func:`planner.playback.execute_segment` (with
    ``RETRY_MAX_JOINT_STEP`` and ``SPLINE_PENETRATION``) and the sequencer's
    ``connect_check`` (with its ``connect_max_joint_step`` and
    ``connect_max_penetration``, the same by default), which thus accept the same
    transitions.
    """
    if not path.lifted:
        return None
    for options in (LIFT_OFF_RETRY, LIFT_OFF_THIRD):
        try:
            retry = connect(robot, start, end, bodies, **options)
        except PlannerError:
            continue
        if path_defect(retry, bodies, max_joint_step, max_penetration):
            continue
        timing, sustained = segment_timing(robot, retry)
        if timing.feasible:
            return retry, timing, sustained
    return None


@dataclass(frozen=True)
class TimedPath:
    """A transition connected and timed: :func:`connect`'s path and :func:`segment_timing`'s
    window (``sustained``: found with the wrenches kept within ``tau_max``). The sequencer's
    ``connect_check`` keeps those of the transitions it accepts
    (:attr:`planner.sequencer.PlanResult.connections`), so that executing the plan
    (:func:`planner.playback.execute_states`) does not connect and time them again."""

    path: MotionPath
    timing: TimingResult
    sustained: bool


def transition_key(a: RobotState, b: RobotState) -> tuple[bytes, bytes, str]:
    """Key of the transition ``a -> b`` in :attr:`planner.sequencer.PlanResult.connections`:
    the two configurations (exact bytes) and ``b``'s phase."""
    return (np.asarray(a.q, dtype=float).tobytes(), np.asarray(b.q, dtype=float).tobytes(), b.phase)


# -- Fig. 12 ----------------------------------------------------------------------------------
def plot_knee_torques(
    robot: Robot,
    trajectories: Sequence[Trajectory],
    path: str | Path,
    *,
    joints: Sequence[str] | None = None,
    hold: float = 0.0,
) -> Path:
    """Fig. 12: 3 s average (top) and instantaneous (bottom) knee torques over time (PNG).

    Args:
        robot: robot profile (torque limits).
        trajectories: timed trajectories (e.g. several durations of one transition).
        path: PNG file to write.
        joints: joints to draw (default: the knees, ``*knee*`` or ``leg_*_4_joint``).
        hold: hold [s] of the average (as in :func:`torque_peaks`).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if joints is None:
        joints = [
            n for n in robot.joint_names if "knee" in n or (n.endswith("_4_joint") and "leg" in n)
        ]
    if not joints:
        raise PlannerError("no knee joints found; pass joints=")
    fig, (ax_a, ax_i) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for tr in trajectories:
        for name in joints:
            j = robot.joint_index(name)
            lbl = f"{name} T={tr.duration:.2f} s"
            ax_i.plot(tr.times, tr.tau[:, j], label=lbl)
            ta, avg = moving_average(tr.times, tr.tau[:, j], AVERAGE_WINDOW, hold)
            ax_a.plot(ta, avg, marker="." if len(ta) == 1 else None, label=lbl)
    for name in joints[:1]:
        lim = robot.tau_max[robot.joint_index(name)]
        for ax, value in ((ax_i, lim / AVERAGE_RATIO), (ax_a, lim)):
            ax.axhline(value, color="k", ls="--", lw=0.8)
            ax.axhline(-value, color="k", ls="--", lw=0.8)
    ax_a.set_ylabel("3 s average torque [N m]")
    ax_i.set_ylabel("instantaneous torque [N m]")
    ax_i.set_xlabel("time [s]")
    ax_a.legend(fontsize=7)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


__all__ = [
    "AVERAGE_RATIO",
    "AVERAGE_WINDOW",
    "FOOT_FRICTION_CONE",
    "FOOT_FRICTION_SCALE",
    "LIFT_OFF_RETRY",
    "LIFT_OFF_THIRD",
    "RETRY_MAX_JOINT_STEP",
    "SPLINE_PENETRATION",
    "SPLINE_POINTS",
    "LiftOff",
    "MotionPath",
    "SplineClearance",
    "SwingPath",
    "TimedPath",
    "TimingResult",
    "TorquePeaks",
    "Trajectory",
    "build_dynamic_wrench_qp",
    "connect",
    "dynamic_wrenches",
    "foot_friction",
    "hold_trajectory",
    "lift_off",
    "lift_off_retry",
    "moving_average",
    "path_defect",
    "phase",
    "plot_knee_torques",
    "segment_timing",
    "swing_path",
    "time_trajectory",
    "timing_window",
    "torque_peaks",
    "transition_key",
]
