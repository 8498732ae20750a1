"""Scene generators with the paper's parameters as defaults (Noda et al., Sections III-V).

Every generator returns a validated :class:`~scenes.scene.Scene` whose ``params`` hold all of
its arguments, so ``make_scene(scene.name, **scene.params)`` rebuilds it exactly.

World frame, z up, [m]; the robot (Talos-sized: hips ~0.9 m, shoulders ~1.3 m, arm reach
~0.6 m, sole 0.21 x 0.13 m) starts standing at the origin facing +x with its soles on z = 0 at
y = +-0.085. Conventions of the contact frames (z = outward surface normal, into the robot):

* feet: contact x is the world +x (toward the climb) projected on the surface;
* hands on a bar (rail, rung, roof-edge bar): contact x lies along the bar axis, so Talos'
  fingers close across it; z points from the bar toward the robot. Bars along y use
  x = -y (both hands). The step ladder's rails, nearly vertical, use x = +axis (up the rail)
  for the left hand and x = -axis for the right hand, the wrist roll of an arm reaching forward;
* hands on flat tops (tread edges, seat): z up, x = -y (along the edge);
* rock faces: z is the face normal, x the world +x projected on the face (world +z for faces
  that look at the robot); the yaw about the normal is a convention, not a constraint.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from planner.contact import F0_HAND_LADDER, F_CST_FOOT, F_CST_HAND, TFMLimits
from planner.exceptions import InvalidInput, SceneError
from planner.geometry import Body, Box, Cylinder, rotation_about, sphere_gaps
from scenes.params import check_params
from scenes.scene import Candidate, Scene, contact_rotation

#: The paper's planner parameters (Sections III-A and III-C, Figs. 3, 8, 10).
PLANNER_STEP_LADDER = {"alpha": 1.4, "beta": 1.0, "gamma": 1.0, "torque_scale": 0.4}
PLANNER_VERTICAL_LADDER = {"alpha": 1.4, "beta": 1.0, "gamma": 1.0, "torque_scale": 0.7}
PLANNER_ROCK_WALL = {"alpha": 1.5, "beta": 10.0, "gamma": 1.0, "torque_scale": 0.7}

#: Lateral position [m] of the soles in the start stance.
START_FOOT_Y = 0.085
_SIDES = (("left", 1.0), ("right", -1.0))
_EX, _EY, _EZ = np.eye(3)


# -- helpers -----------------------------------------------------------------------------------
def foot_limits(mu: float = 0.3, mu_z: float = 0.1, half_size: float = 0.05) -> TFMLimits:
    """TFM limits of a foot contact: F0 = 0, the paper's F_cst of 500 N."""
    return TFMLimits(mu_xy=mu, mu_z=mu_z, l_x=half_size, l_y=half_size, f_cst=F_CST_FOOT)


def hand_limits(
    mu: float = 0.3,
    mu_z: float = 0.1,
    half_size: float = 0.05,
    f0: Sequence[float] = F0_HAND_LADDER,
) -> TFMLimits:
    """TFM limits of a hand contact: allowance ``f0`` [N, N m], the paper's F_cst of 50 N."""
    return TFMLimits(mu_xy=mu, mu_z=mu_z, l_x=half_size, l_y=half_size, f0=f0, f_cst=F_CST_HAND)


def _positive(name: str, value: float) -> float:
    v = float(value)
    if not math.isfinite(v) or v <= 0:
        raise InvalidInput(name, value, "must be positive and finite")
    return v


class _Builder:
    """Collects bodies and candidates, then makes a validated scene."""

    def __init__(self):
        self.bodies: list[Body] = []
        self.candidates: list[Candidate] = []

    def body(self, b: Body) -> int:
        self.bodies.append(b)
        return len(self.bodies) - 1

    def add(
        self,
        name,
        kind,
        limbs,
        position,
        rotation,
        half_extents,
        limits,
        body,
        variant="",
        limb_offset=(0.0, 0.0),
    ):
        self.candidates.append(
            Candidate(
                name=name,
                kind=kind,
                variant=variant,
                limbs=tuple(limbs),
                position=np.asarray(position, dtype=float),
                rotation=rotation,
                half_extents=half_extents,
                limits=limits,
                body=body,
                limb_offset=limb_offset,
            )
        )
        return name

    def build(self, name, stances, target_direction, goal, params, planner, seed=None) -> Scene:
        return Scene(
            name=name,
            bodies=tuple(self.bodies),
            candidates=tuple(self.candidates),
            stances=stances,
            target_direction=target_direction,
            goal=goal,
            params=_plain_params(params),
            seed=seed,
            planner=dict(planner),
        ).validate()


def _plain_params(params: dict) -> dict:
    out = {}
    for k, v in params.items():
        if isinstance(v, tuple | list | np.ndarray):
            v = [float(x) if not isinstance(x, int | bool) else x for x in np.asarray(v).tolist()]
        elif isinstance(v, np.generic):
            v = v.item()
        out[k] = v
    return out


def _bar_candidate(b: _Builder, name, kind, body, s, normal, x_sign, limbs, limits, variant=""):
    """Hand grasp on cylinder ``body`` at axial offset ``s`` [m] from its centre.

    The contact point is on the surface in the direction of ``normal`` (made perpendicular to
    the axis); contact x is ``x_sign`` times the cylinder axis.
    """
    cyl = b.bodies[body]
    a = cyl.axis
    n = np.asarray(normal, dtype=float)
    n = n - (n @ a) * a
    n = n / np.linalg.norm(n)
    p = cyl.position + s * a + cyl.radius * n
    R = contact_rotation(n, x_sign * a)
    return b.add(name, kind, limbs, p, R, (0.05, cyl.radius), limits, body, variant)


def _floor(b: _Builder, xs: Sequence[float], limits: TFMLimits, size=(6.0, 6.0, 0.1)) -> int:
    """Floor box (top at z = 0) and foot candidates ``floor/<side>/<k>`` at x = xs[k]."""
    fb = b.body(Box(size=size, position=(0.5, 0.0, -size[2] / 2), name="floor"))
    for k, x in enumerate(xs):
        for side, sgn in _SIDES:
            b.add(
                f"floor/{side}/{k}",
                "floor",
                (f"{side}_foot",),
                (x, sgn * START_FOOT_Y, 0.0),
                np.eye(3),
                (0.105, 0.065),
                limits,
                fb,
            )
    return fb


_START = {"left_foot": "floor/left/0", "right_foot": "floor/right/0"}


def _tilted(angle_deg: float, up: bool) -> np.ndarray:
    """Unit vector toward the robot (-x) tilted ``angle_deg`` up (+z) or down (-z)."""
    a = math.radians(angle_deg)
    return np.array([-math.cos(a), 0.0, math.sin(a) if up else -math.sin(a)])


def _hand_variants(tilt_deg: float) -> dict[str, np.ndarray]:
    """Grasp normals on a horizontal bar: "h" toward the robot, "u"/"d" tilted up/down."""
    return {"h": -_EX, "u": _tilted(tilt_deg, True), "d": _tilted(tilt_deg, False)}


# -- step ladder -------------------------------------------------------------------------------
def step_ladder(
    slope_deg: float = 70.0,
    rises: Sequence[float] = (0.2,) * 6,
    *,
    base_distance: float = 0.42,
    tread_depth: float = 0.14,
    tread_width: float = 0.60,
    tread_thickness: float = 0.03,
    foot_setback: float = 0.035,
    foot_y: float = 0.10,
    hand_setback: float = 0.03,
    hand_y: float = 0.20,
    rail_y: float = 0.33,
    rail_radius: float = 0.02,
    rail_extension: float = 1.0,
    rail_spacing: float = 0.10,
    rail_min_height: float = 0.35,
    balance_hand_height: float = 1.15,
    climb_steps: int = 2,
    mu: float = 0.3,
    mu_z: float = 0.1,
    contact_half_size: float = 0.05,
) -> Scene:
    """The paper's step ladder (Figs. 1, 3-4, 7, 13): 70 deg, 0.2 m rises, hands on rails.

    The treads' front edges lie on the line ``x = base_distance + z / tan(slope)`` (world xz
    plane). Tread ``i`` (1-based) has its top at ``z_i = sum(rises[:i])`` and spans
    ``[x_i, x_i + tread_depth]`` in x and ``tread_width`` in y. Two side rails (cylinders of
    ``rail_radius``) run along the slope through the front-edge line at ``y = +-rail_y``, from
    the floor to ``rail_extension`` above the top tread.

    Candidates: ``floor/<side>/0`` (start, soles at y = +-0.085), ``step<i>/<side>`` (feet,
    ``foot_setback`` behind the front edge at y = +-foot_y, z up, x forward; at 70 deg the next
    tread's front edge is only 7.3 cm further forward and 20 cm up, so the shin clears it only
    with the ball of the foot on the tread and the heel overhanging, as people climb such
    ladders; their CoP range along x, l_x, is clipped to the foothold's distance to the tread's
    edges, 3.5 cm by default, so every CoP the planner picks lies on the tread),
    ``step<i>/<side>_hand`` (hands on the tread top ``hand_setback`` behind the front edge),
    ``rail_<side>/<k>`` (grasps every ``rail_spacing`` of height from ``rail_min_height``,
    contact z perpendicular to the rail toward the robot). Hands use only their own side.
    The default grasp heights (0.35 + 0.1 k) sit between tread levels: grasps at a tread's
    height (0.30 + 0.1 k put every other one there) leave the hand 1 cm from the tread's end:
    in every step-ladder run logged, no collision-free reach posture was found for them.

    Stances: ``start`` (both feet on the floor) and ``balance`` (paper Figs. 3-4: right foot on
    the first tread, both hands on the rails at the grasp nearest ``balance_hand_height``
    above that tread, left foot free). Goal: CoM rise of ``sum(rises[:climb_steps])`` [m].
    TFM (paper Fig. 3): mu_xy, mu_z, l_x = l_y = ``contact_half_size`` for all contacts,
    hands F0 = (50 50 50 10 10 10); planner gamma 1.0, alpha 1.4, beta 1.0, tau_max 0.4 x.

    Args:
        slope_deg: slope of the front-edge line from the horizontal [deg], in (0, 90].
        rises: height of each tread above the previous one [m].
        base_distance: x [m] of the front-edge line at floor level (the toes are at ~0.1 m).
        (others): dimensions [m] as named; ``climb_steps`` the number of treads of the goal.
    """
    params = dict(locals())
    if not 0 < slope_deg <= 90:
        raise InvalidInput("slope_deg", slope_deg, "must be in (0, 90]")
    rises = [_positive("rises", r) for r in rises]
    if not rises:
        raise InvalidInput("rises", rises, "needs at least one tread")
    if not 1 <= climb_steps <= len(rises):
        raise InvalidInput("climb_steps", climb_steps, f"must be in [1, {len(rises)}]")
    if rail_y - rail_radius <= tread_width / 2:
        raise InvalidInput("rail_y", rail_y, "rails must clear the treads (rail_y - r > width/2)")
    s = math.radians(slope_deg)
    cot = math.cos(s) / math.sin(s)
    up = np.array([math.cos(s), 0.0, math.sin(s)])  # rail axis, up the slope
    toward = np.array([-math.sin(s), 0.0, math.cos(s)])  # perpendicular, toward the robot

    def edge_x(z: float) -> float:
        return base_distance + z * cot

    b = _Builder()
    feet = foot_limits(mu, mu_z, contact_half_size)
    hands = hand_limits(mu, mu_z, contact_half_size)
    # a tread foothold's CoP range stays on the tread: l_x (along x, the tread's depth) at
    # most the foothold's distance to either tread edge (measured: with l_x = 5 cm and the
    # foothold 3.5 cm behind the front edge, the planner put CoPs 1.5 cm off the tread and
    # PyBullet's robot fell holding six such key poses still)
    tread_feet = replace(feet, l_x=min(contact_half_size, foot_setback, tread_depth - foot_setback))
    _floor(b, (0.0,), feet)

    z = 0.0
    for i, rise in enumerate(rises, start=1):
        z += rise
        x0 = edge_x(z)
        t = b.body(
            Box(
                size=(tread_depth, tread_width, tread_thickness),
                position=(x0 + tread_depth / 2, 0.0, z - tread_thickness / 2),
                name=f"step{i}",
            )
        )
        half = (min(foot_setback, tread_depth - foot_setback), foot_y)
        for side, sgn in _SIDES:
            b.add(
                f"step{i}/{side}",
                "step",
                (f"{side}_foot",),
                (x0 + foot_setback, sgn * foot_y, z),
                np.eye(3),
                half,
                tread_feet,
                t,
            )
        for side, sgn in _SIDES:
            b.add(
                f"step{i}/{side}_hand",
                "step",
                (f"{side}_hand",),
                (x0 + hand_setback, sgn * hand_y, z),
                contact_rotation(_EZ, -_EY),
                (0.05, hand_setback),
                hands,
                t,
            )
    z_top = z

    z_lo, z_hi = rail_radius, z_top + rail_extension
    length = (z_hi - z_lo) / math.sin(s)
    z_mid = (z_lo + z_hi) / 2
    rail_R = np.column_stack([toward, np.cross(up, toward), up])
    heights = np.arange(rail_min_height, z_hi - 0.05 + 1e-9, rail_spacing)
    rails = {}
    for side, sgn in _SIDES:
        r = b.body(
            Cylinder(
                radius=rail_radius,
                length=length,
                position=(edge_x(z_mid), sgn * rail_y, z_mid),
                rotation=rail_R,
                name=f"rail_{side}",
            )
        )
        x_sign = 1.0 if side == "left" else -1.0
        names = []
        for k, hz in enumerate(heights):
            offset = (hz - z_mid) / math.sin(s)
            names.append(
                _bar_candidate(
                    b,
                    f"rail_{side}/{k}",
                    "rail",
                    r,
                    offset,
                    toward,
                    x_sign,
                    (f"{side}_hand",),
                    hands,
                )
            )
        rails[side] = names

    k_bal = int(np.argmin(np.abs(heights - (rises[0] + balance_hand_height))))
    stances = {
        "start": dict(_START),
        "balance": {
            "right_foot": "step1/right",
            "right_hand": rails["right"][k_bal],
            "left_hand": rails["left"][k_bal],
        },
    }
    goal = {"height": float(sum(rises[:climb_steps]))}
    return b.build("step_ladder", stances, _EZ, goal, params, PLANNER_STEP_LADDER)


# -- vertical ladder ---------------------------------------------------------------------------
def _rung_cop_half_length(value: float | None, contact_half_size: float) -> float:
    """A rung foothold's CoP half length across the rung [m] (contact x): ``value``, or
    ``contact_half_size`` when ``None``; positive and finite."""
    if value is None:
        return float(contact_half_size)
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise InvalidInput("rung_cop_half_length", value, "must be a number or None")
    return _positive("rung_cop_half_length", value)


def vertical_ladder(
    rung_spacing: float = 0.2,
    n_rungs: int = 20,
    *,
    ladder_distance: float = 0.45,
    rung_radius: float = 0.02,
    rail_y: float = 0.25,
    rail_radius: float = 0.025,
    rail_extension: float = 1.0,
    foot_y: float = 0.10,
    hand_y: float = 0.15,
    foot_tilt_deg: float = 15.0,
    hand_tilt_deg: float = 45.0,
    foot_setback: float = 0.05,
    climb_steps: int = 5,
    balance_hand_height: float = 1.05,
    mu: float = 0.3,
    mu_z: float = 0.1,
    contact_half_size: float = 0.05,
    rung_cop_half_length: float | None = None,
) -> Scene:
    """The paper's vertical ladder (Figs. 8-9): 90 deg, cylindrical rungs every 0.2 m.

    Rung ``k`` (1-based) is a cylinder along y at ``x = ladder_distance``, ``z = k *
    rung_spacing``, spanning the two vertical rails at ``y = +-rail_y``.

    Candidates: ``floor/<side>/0`` (start); per rung and foot three footholds
    ``rung<k>/<side>/<v>`` at y = +-foot_y (paper Fig. 9): ``a`` normal vertical, ``b`` tilted
    ``foot_tilt_deg`` toward the robot (-x), ``c`` tilted the same away from it; per rung and
    hand three grasps ``rung<k>/<side>_hand/<v>`` at y = +-hand_y with the normal ``h``
    horizontal toward the robot, ``u``/``d`` tilted ``hand_tilt_deg`` up/down. The default
    hand_y 0.15 m keeps Talos' gripper off the rails: at 0.18 m (4.5 cm from a rail) the IK
    stalled with the gripper against the rail for every ``h`` and ``u`` grasp tried.
    The footholds' ``limb_offset`` puts the sole centre ``foot_setback`` behind the rung
    (along contact x, toward the robot), the rung under the ball of the foot: with the sole
    centred on rung ``k`` Talos' ankle and shin sit right under rung ``k + 1`` (measured: ankle
    8 mm into rung 2 with the sole 5 cm above rung 1), and no foot reached rung 1 or 2.

    Rung footholds' CoP region: ``rung_cop_half_length`` [m] is its half length ``l_x``
    across the rung (contact x, centred on the sole centre; ``None``: ``contact_half_size``,
    the paper's square patch); ``l_y`` along the rung stays ``contact_half_size``. A rigid
    rung touches the sole along one line, ``foot_setback`` in front of the sole centre, so
    the only physically realizable CoP is on that line: the default patch lets the planner put
    it up to ``foot_setback + l_x`` behind the rung, over air (measured, G1 at 0.40 m: every
    loaded rung foothold's planned CoP 40-100 mm behind the rung, PyBullet's contact points
    on the rung line, the robot falls as soon as a foot stands on a rung). The realizable
    model is ``foot_setback = 0`` (the sole centred on the rung) with a few millimetres of
    ``rung_cop_half_length``; ``foot_setback`` must not exceed it (the rung inside the patch).
    Measured with it (G1, 5 mm, torque scale 0.7; states / backtracks / plan time, segments
    executed in PyBullet): 0.40 m 73 / 7 / 15 s, 51 of 72 (default footholds: 21 of 69),
    PyBullet's CoP on the rung line (0.0 mm); 0.35 m 70 / 23 / 32 s, 37 of 69; 0.42 m 91 /
    23 / 28 s, 45 of 90; 0.38 m backtrack budget at 43 states; 10 mm at 0.40 m: 41 of 69. Most
    failures are foot swings without a duration window (no wrenches within the contact
    limits along the path; at 0.40 m segment 19 times only with l_x >= 5 cm on the rung
    footholds, segment 10 not even with 8 cm). Talos does
    not climb with it (sole centred; 0.2 m rung spacing: only the hands move, state budget;
    0.25 m: the same, backtrack budget; 0.30 m: the right foot reaches rung 2, the left never
    leaves the floor, backtrack budget at 19 states).

    Stances: ``start`` (on the floor in front of the ladder) and ``balance`` (right foot on
    ``rung1/right/b``, hands on the rung nearest ``balance_hand_height`` above it, grasp ``h``).
    Goal: CoM rise of ``climb_steps * rung_spacing`` (the paper climbs 5 rungs).
    TFM (paper Fig. 8): mu 0.3, mu_z 0.1, l 0.05, hands F0 = (50 50 50 10 10 10); planner
    alpha 1.4, beta 1.0, gamma 1.0, tau_max 0.7 x.

    Robot size: ``ladder_distance`` [m] (start stance to the rungs' axis) defaults to a
    Talos-sized 0.45 m. The Unitree G1 (1.32 m) needs a nearer ladder. Measured at tau_max
    0.7 x (states, backtracks, plan time): 0.35 m 82 / 7 / 15 s, 0.38 m 76 / 32 / 26 s,
    0.40 m 70 / 18 / 20 s, 0.42 m 58 / 6 / 12 s, all 5 rungs up; at 0.43-0.45 m its left hand
    is never placed, the right foot goes to rung 1 and the floor foot's remove fails (7
    states, backtracking exhausted). On the ladder the G1 keeps its CoM 0-6 cm behind the
    soles' centres (Talos: 20 cm). Rung spacing and foothold sizes stay the paper's.
    """
    params = dict(locals())
    rung_spacing = _positive("rung_spacing", rung_spacing)
    if isinstance(n_rungs, bool) or not isinstance(n_rungs, int) or n_rungs < 2:
        raise InvalidInput("n_rungs", n_rungs, "must be an integer >= 2")
    if not 1 <= climb_steps < n_rungs:
        raise InvalidInput("climb_steps", climb_steps, f"must be in [1, {n_rungs - 1}]")
    rung_lx = _rung_cop_half_length(rung_cop_half_length, contact_half_size)
    if not 0.0 <= foot_setback <= rung_lx:
        raise InvalidInput(
            "foot_setback",
            foot_setback,
            f"must be in [0, rung_cop_half_length = {rung_lx}]: the rung inside the CoP region",
        )
    if max(foot_y, hand_y) + 0.02 > rail_y - rail_radius:
        raise InvalidInput("rail_y", rail_y, "rails must clear the foot and hand candidates")
    b = _Builder()
    feet = foot_limits(mu, mu_z, contact_half_size)
    hands = hand_limits(mu, mu_z, contact_half_size)
    rung_feet = feet if rung_lx == feet.l_x else replace(feet, l_x=rung_lx)
    _floor(b, (0.0,), feet)
    z_top = n_rungs * rung_spacing
    for side, sgn in _SIDES:
        h = z_top + rail_extension
        b.body(
            Cylinder(
                radius=rail_radius,
                length=h,
                position=(ladder_distance, sgn * rail_y, h / 2),
                name=f"rail_{side}",
            )
        )
    t = math.radians(foot_tilt_deg)
    foot_normals = {
        "a": _EZ,
        "b": np.array([-math.sin(t), 0.0, math.cos(t)]),
        "c": np.array([math.sin(t), 0.0, math.cos(t)]),
    }
    grasps = _hand_variants(hand_tilt_deg)
    along_y = rotation_about("x", -math.pi / 2)  # local z -> world +y
    for k in range(1, n_rungs + 1):
        rz = k * rung_spacing
        r = b.body(
            Cylinder(
                radius=rung_radius,
                length=2 * rail_y,
                position=(ladder_distance, 0.0, rz),
                rotation=along_y,
                name=f"rung{k}",
            )
        )
        for side, sgn in _SIDES:
            for v, n in foot_normals.items():
                R = contact_rotation(n, _EX)
                p = np.array([ladder_distance, sgn * foot_y, rz]) + rung_radius * n
                b.add(
                    f"rung{k}/{side}/{v}",
                    "rung",
                    (f"{side}_foot",),
                    p,
                    R,
                    (rung_radius, 0.08),
                    rung_feet,
                    r,
                    variant=v,
                    limb_offset=(-foot_setback, 0.0),
                )
        for side, sgn in _SIDES:
            for v, n in grasps.items():
                _bar_candidate(
                    b,
                    f"rung{k}/{side}_hand/{v}",
                    "rung",
                    r,
                    sgn * hand_y,
                    n,
                    -1.0,
                    (f"{side}_hand",),
                    hands,
                    variant=v,
                )
    k_bal = round((rung_spacing + balance_hand_height) / rung_spacing)
    k_bal = min(max(k_bal, 2), n_rungs)
    stances = {
        "start": dict(_START),
        "balance": {
            "right_foot": "rung1/right/b",
            "right_hand": f"rung{k_bal}/right_hand/h",
            "left_hand": f"rung{k_bal}/left_hand/h",
        },
    }
    goal = {"height": climb_steps * rung_spacing}
    return b.build("vertical_ladder", stances, _EZ, goal, params, PLANNER_VERTICAL_LADDER)


# -- rock wall ---------------------------------------------------------------------------------
_FACE_LABELS = ("+x", "-x", "+y", "-y", "+z", "-z")


def _top_normal(rotation: np.ndarray) -> np.ndarray:
    """Outward normal (world) of the most upward-facing face of a cube with ``rotation``."""
    j = int(np.argmax(np.abs(rotation[2])))
    return np.sign(rotation[2, j]) * rotation[:, j]


def _rock_foothold(
    centre: np.ndarray,
    rotation: np.ndarray,
    face_axes: np.ndarray,
    half: float,
    wall_point: np.ndarray,
    wall_normal: np.ndarray,
    foot: tuple[float, float, float, float],
    clearance: float,
    max_half: float,
) -> tuple[np.ndarray, float, float] | None:
    """Where a foot stands on a rock face: sole centre set back from the wall, supported area.

    The sole centre is moved from the face centre, in the face plane and away from the wall
    (``-wall_normal`` projected on the face), just enough for the foot's box (``foot``: toe
    length ahead of the sole centre, heel length behind it, half width, height [m], in the
    contact frame ``rotation``) to stay ``clearance`` [m] in front of the wall plane (through
    ``wall_point`` [m], world, with unit normal ``wall_normal`` pointing into the wall);
    on a tilted face the foot tilts with it, so every corner of the box counts. The CoP region
    (Eq. 3) is the paper's ``max_half`` square clipped to what the sole and the face share:
    the largest rectangle with half sizes ``min(l, max_half, sole half length)`` x
    ``min(l, max_half, half width)`` around the sole centre that lies on the face.

    Args:
        centre: face centre [m], world, shape (3,).
        rotation: contact frame in the world (z the face normal, x the foot's forward
            direction), shape (3, 3).
        face_axes: the face's two in-plane cube axes, world, shape (2, 3).
        half: half edge of the (square) face [m].
        wall_point, wall_normal: the wall plane, world, shape (3,) each (vertical wall at
            ``x = d``: ``(d, 0, 0)`` and ``(1, 0, 0)``).

    Returns:
        ``(offset, l_x, l_y)``: the sole centre's offset from ``centre`` along contact x, y
        [m], shape (2,), and the CoP half sizes [m]; ``None`` when no such rectangle exists.
    """
    toe, heel, half_w, height = foot
    n = rotation[:, 2]
    m = np.asarray(wall_normal, float)
    away = -m + (m @ n) * n  # away from the wall, projected on the face
    if np.linalg.norm(away) < 1e-6:
        return None  # the face looks straight at (or away from) the wall
    away /= np.linalg.norm(away)
    box = np.array(
        [[x, y, z] for x in (toe, -heel) for y in (-half_w, half_w) for z in (0, height)]
    )
    # foremost corner along the wall normal with the sole centred (the wall plane at m^T p_w)
    front = float(centre @ m + np.max(box @ (rotation.T @ m)))
    shift = max(0.0, (front - (float(wall_point @ m) - clearance)) / -float(away @ m))
    offset = shift * (rotation[:, :2].T @ away)  # in contact x, y
    lx_max, ly_max = min(toe, heel, max_half), min(half_w, max_half)
    for l_try in np.linspace(max_half, 0.0, 41)[:-1]:
        lx, ly = min(l_try, lx_max), min(l_try, ly_max)
        pts = np.array([offset + (a * lx, b * ly) for a in (-1, 1) for b in (-1, 1)])
        local = pts @ rotation[:, :2].T @ face_axes.T  # corners in the face axes
        if np.all(np.abs(local) <= half + 1e-12):
            return offset, lx, ly
    return None


def rock_wall(
    seed: int | None = 0,
    n_rocks: int = 150,
    size_range: tuple[float, float] = (0.10, 0.20),
    width: float = 1.5,
    height: float = 3.0,
    *,
    wall_distance: float = 0.5,
    wall_thickness: float = 0.2,
    min_rock_height: float = 0.1,
    rot_y_range_deg: tuple[float, float] = (80.0, 120.0),
    rot_x_range_deg: tuple[float, float] = (-30.0, 30.0),
    protrusion_range: tuple[float, float] = (0.55, 0.9),
    max_into_wall: float = 0.7,
    min_clearance: float = 0.005,
    goal_height: float = 1.5,
    mu: float = 1.0,
    contact_half_size: float = 0.10,
    foot_box: tuple[float, float, float, float] = (0.11, 0.12, 0.07, 0.16),
    toe_clearance: float = 0.02,
    min_foot_support: float = 0.03,
    footholds: int = 12,
    foothold_size: tuple[float, float] = (0.18, 0.20),
    foothold_band: tuple[float, float, float] = (1.2, 0.2, 1.9),
    foothold_inner: float = 0.05,
    foothold_tilt_deg: float = 10.0,
    foothold_protrusion: tuple[float, float] = (0.92, 0.97),
    foothold_redraws: int = 20,
    foothold_space: tuple[float, float, float] = (0.3, 0.15, 0.7),
    lean_deg: float = 0.0,
) -> Scene:
    """The paper's random rock wall (Fig. 10): 150 cubes of 0.10-0.20 m on a 1.5 x 3.0 m wall.

    The wall is a box whose face is the plane ``x = wall_distance`` (facing the robot, -x),
    ``width`` wide (centred on y = 0) and ``height`` high from the floor. Each rock is a cube
    of edge ``U(size_range)`` [m], rotated ``U(rot_y_range_deg)`` about y then
    ``U(rot_x_range_deg)`` about x (world axes), centred at a uniform y, z over the wall face
    and at a depth such that a fraction ``U(protrusion_range)`` of its x extent sticks out.
    All draws come from ``numpy.random.default_rng(seed)`` in a fixed order, so a seed gives the
    same wall on every machine (``seed=None`` draws a fresh seed and records it).

    Candidates: ``floor/<side>/0`` (start) and, for every exposed face of every cube,
    ``rock<i>/<face>/hand`` (both hands) and ``rock<i>/<face>/foot`` (both feet), ``<face>``
    the cube's local axis (``+x`` ... ``-z``). A face is skipped when its normal points into the
    wall (x component > ``max_into_wall``) or its centre is within ``min_clearance`` [m] of, or
    inside, another body (buried in the wall, the floor or another rock).
    TFM (paper Fig. 10): mu_xy = mu_z = 1.0, l_x = l_y = 0.10, F0 = 0; planner alpha 1.5,
    beta 10.0, gamma 1.0, tau_max 0.7 x. Goal: CoM rise of 1.5 m.

    Footholds: a foot points at the wall (contact x), so on most faces, 1-8 cm deep, a sole
    centred on the face would put the toes in the wall. The foot candidate's ``limb_offset``
    sets the sole centre back along -x until the foot's box (``foot_box``: toe length ahead of
    the sole centre, heel length behind it, half width, height [m]; Talos' sole link hull
    is 0.105 / 0.116 / 0.067 / 0.16) clears the wall by ``toe_clearance`` [m], and its CoP
    region is the paper's 0.10 m square clipped to the part of the face under the sole
    (:func:`_rock_foothold`): a foot on the outer edge of a rock, toes free, is supported by
    that edge only. Faces where that support is narrower than ``min_foot_support`` [m]
    (half size) or where the sole centre lies inside another body get no foot candidate.

    Uniform 10-20 cm cubes leave almost no such footholds (0-1 per wall below 2 m: their
    top faces are 1-8 cm deep and mostly covered by the rocks above), so the first
    ``footholds`` of the ``n_rocks`` cubes are a route setter's footholds: edge
    ``U(foothold_size)``, ``U(foothold_protrusion)`` of it out of the wall, tilted at most
    ``foothold_tilt_deg`` about y and x (top face level or sloping away from the wall),
    alternately right and left of the centre line (``foothold_inner`` to
    ``foothold_band[0] / 2`` [m] from it), their top faces at stratified heights, one per
    ``1 / footholds`` of ``foothold_band[1:]`` [m]. The other rocks (and a foothold landing
    on another) are redrawn, up to ``foothold_redraws`` times, while their bounding box
    reaches into the space a foot needs above a foothold (``foothold_space``: depth from
    the wall, half width, height above its top [m]; from 5 cm below the top). Seeded.
    That space is the stepping leg's, not only the foot's: with 0.45 m x 0.10 m and a 0.9 m
    band, the thigh or shin of a leg stepping onto a foothold hit the same-side foothold
    0.2-0.3 m above it (no collision-free reach posture for the first foot move; seen on
    seeds 1 and 3); hence 0.7 m x 0.15 m over a 1.2 m band (footholds up to 0.6 m from the
    centre line of the 1.5 m wall). The redraws do not always find a free place (the last draw then
    stands): on seeds 0-19, 0-3 rocks still reach into the space above each of the four
    lowest footholds (1-16 with the former 0.45 m x 0.10 m over 0.9 m). The random rocks
    redrawn out of that space bury more of each other's faces: seed 0 has 245 candidates
    (156 hand) instead of 330 (208).

    ``lean_deg`` (default 0: vertical) leans the wall with its rocks back, top away from the
    robot, by that angle [deg] about its base line (``x = wall_distance``, ``z = 0``): a slab
    of ``90 - lean_deg`` deg (negative: an overhang). The rocks are placed as on the vertical
    wall, then the wall is rotated; the footholds keep their orientation (a route setter sets
    them level), the random rocks turn with the wall. The toe clearance and ``max_into_wall``
    are measured against the leaned wall plane. The paper states no angle for its wall ("a
    steeper surface" than the ladders); 0 keeps it vertical. Why lean: a sole on a foothold
    is >= 0.13 m from a vertical wall (toes clear by 2 cm), so a one-foot stance there needs
    the CoM near the wall, where the torso meets the rocks; the remove of the floor foot
    failed with the CoM 0.2 m behind the foothold (seeds 0-3). Measured on walls 0-19 (paper
    gains, 120 s): at 20 deg the first foot moves on 10 walls (5 vertical); with the
    selector's ``arm_alignment`` 5, on 13 (14 vertical) and both feet leave the floor on one
    (seed 4, CoM +0.27 m; never on the vertical wall); no wall is climbed.
    """
    if seed is None:
        seed = int(np.random.SeedSequence().entropy % (2**63))
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InvalidInput("seed", seed, "must be a non-negative integer or None")
    seed = int(seed)
    params = dict(locals())
    if isinstance(n_rocks, bool) or not isinstance(n_rocks, int) or n_rocks < 0:
        raise InvalidInput("n_rocks", n_rocks, "must be a non-negative integer")
    lo, hi = (float(v) for v in size_range)
    if not 0 < lo <= hi or not math.isfinite(hi):
        raise InvalidInput("size_range", size_range, "must satisfy 0 < min <= max")
    width, height = _positive("width", width), _positive("height", height)
    lean = math.radians(float(lean_deg))
    if not math.isfinite(lean) or abs(lean_deg) >= 60.0:
        raise InvalidInput("lean_deg", lean_deg, "must be finite and within (-60, 60) deg")
    R_lean = rotation_about("y", lean)  # vertical wall frame -> world
    base = np.array([wall_distance, 0.0, 0.0])  # a point of the wall's base line
    wall_normal = R_lean @ _EX  # into the wall

    def leaned(p) -> np.ndarray:
        p = np.asarray(p, float)
        return base + R_lean @ (p - base) if lean else p

    if hi >= min(width, height - min_rock_height):
        raise InvalidInput("size_range", size_range, "rocks must fit on the wall")
    rng = np.random.default_rng(seed)
    sizes = rng.uniform(lo, hi, n_rocks)
    u_y = rng.uniform(0.0, 1.0, n_rocks)
    u_z = rng.uniform(0.0, 1.0, n_rocks)
    ang_y = np.radians(rng.uniform(*rot_y_range_deg, n_rocks))
    ang_x = np.radians(rng.uniform(*rot_x_range_deg, n_rocks))
    protrusion = rng.uniform(*protrusion_range, n_rocks)
    # the first `footholds` rocks: large, nearly level, well out of the wall, alternately on
    # the right and left, at stratified heights (a route setter's footholds)
    k = min(int(footholds), n_rocks)
    f_lo, f_hi = (float(v) for v in foothold_size)
    band_w, band_bottom, band_top = (float(v) for v in foothold_band)
    sizes[:k] = rng.uniform(f_lo, f_hi, k)
    side = np.where(np.arange(k) % 2 == 0, -1.0, 1.0)  # right, left, right, ...
    u_side = rng.uniform(0.0, 1.0, k)
    # top-face heights stratified over the band: one foothold per k-th of it
    tops = band_bottom + (np.arange(k) + rng.uniform(0.0, 1.0, k)) * (band_top - band_bottom) / k
    ang_y[:k] = np.radians(90.0 + rng.uniform(-foothold_tilt_deg, foothold_tilt_deg, k))
    ang_x[:k] = np.radians(rng.uniform(-foothold_tilt_deg, foothold_tilt_deg, k))
    protrusion[:k] = rng.uniform(*foothold_protrusion, k)

    def foothold_y(i: int, u: float) -> float:
        return float(side[i] * (foothold_inner + u * (band_w / 2 - foothold_inner)))

    b = _Builder()
    rock_feet = TFMLimits(
        mu_xy=mu, mu_z=mu, l_x=contact_half_size, l_y=contact_half_size, f_cst=F_CST_FOOT
    )
    rock_hands = TFMLimits(
        mu_xy=mu, mu_z=mu, l_x=contact_half_size, l_y=contact_half_size, f_cst=F_CST_HAND
    )
    hands, feet = ("right_hand", "left_hand"), ("right_foot", "left_foot")
    _floor(b, (0.0,), foot_limits())
    b.body(
        Box(
            size=(wall_thickness, width, height),
            position=leaned((wall_distance + wall_thickness / 2, 0.0, height / 2)),
            rotation=R_lean if lean else np.eye(3),
            name="wall",
        )
    )
    first_rock = len(b.bodies)
    keep_out = []  # (lower, upper) corners of the space a foot needs above each foothold
    for i in range(n_rocks):
        s = sizes[i]
        R = rotation_about("x", ang_x[i]) @ rotation_about("y", ang_y[i])
        if i < k and _top_normal(R)[0] > 0:  # a foothold's top tilts away from the wall
            R = rotation_about("x", ang_x[i]) @ rotation_about("y", np.pi - ang_y[i])
        half_x = s / 2 * np.abs(R[0]).sum()  # half extent of the cube along world x
        x = wall_distance - protrusion[i] * 2 * half_x + half_x
        half_z = s / 2 * np.abs(R[2]).sum()  # half extent along world z
        for _ in range(foothold_redraws):
            if i < k:
                y, z = foothold_y(i, u_side[i]), tops[i] - half_z
            else:
                y = -width / 2 + s / 2 + u_y[i] * (width - s)
                z = min_rock_height + s / 2 + u_z[i] * (height - min_rock_height - s)
            r = s / 2 * np.abs(R).sum(axis=1)  # half extents along world x, y, z
            p = np.array([x, y, z])
            if not any(np.all((p > lo - r) & (p < hi + r)) for lo, hi in keep_out):
                break
            if i < k:  # a foothold on a foothold: another y on its side, same height
                u_side[i] = rng.uniform(0.0, 1.0)
            else:  # a rock on a foothold: another place
                u_y[i], u_z[i] = rng.uniform(0.0, 1.0, 2)
        if i < k:
            top = z + half_z
            lo = np.array([wall_distance - foothold_space[0], y - foothold_space[1], top - 0.05])
            keep_out.append(
                (lo, np.array([wall_distance, y + foothold_space[1], top + foothold_space[2]]))
            )
        R_world = R if i < k or not lean else R_lean @ R  # footholds stay level
        b.body(Box(size=(s, s, s), position=leaned((x, y, z)), rotation=R_world, name=f"rock{i}"))

    # faces: centre, normal, label per rock. A body is measured only where its bounding
    # sphere can reach (a signed distance is never below the distance to that sphere), so
    # the faces kept are those of measuring every body, at a fraction of the cost.
    body_pos = np.array([o.position for o in b.bodies])
    body_rad = np.array([o.bounding_radius for o in b.bodies])

    def within(point, reach):
        """Indices of the bodies whose bounding sphere comes within ``reach`` of ``point``."""
        return np.flatnonzero(sphere_gaps(point, body_pos, body_rad) <= reach + 1e-9).tolist()

    for i in range(n_rocks):
        bi = first_rock + i
        cube = b.bodies[bi]
        h = cube.size[0] / 2
        normals = np.vstack([cube.rotation.T, -cube.rotation.T])[[0, 3, 1, 4, 2, 5]]
        centres = cube.position + h * normals
        keep = normals @ wall_normal <= max_into_wall
        for j in within(cube.position, 2 * h):
            other = b.bodies[j]
            if j == bi or not keep.any():
                continue
            if np.linalg.norm(other.position - cube.position) > other.bounding_radius + 2 * h:
                continue
            d, _ = other.signed_distance(centres)
            keep &= d >= min_clearance
        for f in np.flatnonzero(keep):
            n = normals[f]
            hint = _EX if abs(n[0]) < 0.7 else _EZ
            R = contact_rotation(n, hint)
            name = f"rock{i}/{_FACE_LABELS[f]}"
            b.add(f"{name}/hand", "rock", hands, centres[f], R, (h, h), rock_hands, bi)
            axes = np.delete(cube.rotation.T, f // 2, axis=0)  # the face's in-plane cube axes
            hold = _rock_foothold(
                centres[f],
                R,
                axes,
                h,
                base,
                wall_normal,
                foot_box,
                toe_clearance,
                contact_half_size,
            )
            if hold is None or min(hold[1:]) < min_foot_support:
                continue
            off, lx, ly = hold
            sole = centres[f] + R[:, :2] @ off
            if any(
                b.bodies[j].signed_distance(sole)[0][0] < min_clearance
                for j in within(sole, min_clearance)
                if j != bi
            ):
                continue
            lim = replace(rock_feet, l_x=lx, l_y=ly)
            b.add(f"{name}/foot", "rock", feet, centres[f], R, (h, h), lim, bi, "", off)
    goal = {"height": float(goal_height)}
    return b.build(
        "rock_wall", {"start": dict(_START)}, _EZ, goal, params, PLANNER_ROCK_WALL, seed=seed
    )


# -- car entry ---------------------------------------------------------------------------------
def car_entry(
    step_height: float = 0.3,
    *,
    sill_distance: float = 0.45,
    sill_depth: float = 0.15,
    sill_bottom: float = 0.10,
    door_width: float = 1.0,
    car_floor_height: float = 0.25,
    car_floor_depth: float = 0.80,
    car_floor_thickness: float = 0.10,
    car_floor_rows: Sequence[float] = (0.4, 0.75),
    seat_height: float = 0.65,
    seat_depth: float = 0.45,
    bar_height: float = 1.4,
    bar_radius: float = 0.02,
    bar_spacing: float = 0.10,
    hand_tilt_deg: float = 45.0,
    foot_y: float = 0.10,
    mu: float = 0.3,
    mu_z: float = 0.1,
    contact_half_size: float = 0.05,
) -> Scene:
    """Getting into a car (paper Figs. 1, 17): a 0.30 m sill, the car floor, a seat, a bar.

    The car is on the robot's +x side: the sill (door threshold, top at ``step_height``) spans
    ``[sill_distance, sill_distance + sill_depth]`` in x and ``door_width`` in y; behind it the
    car floor (top at ``car_floor_height``) runs ``car_floor_depth`` in x; a bench seat (top at
    ``seat_height``) fills its last ``seat_depth``. A roof-edge bar (cylinder along y) at
    ``bar_height`` above the middle of the sill gives the hands a grasp.

    Candidates: ``floor/<side>/<k>`` (k = 0 start, 1 at x = 0.15), ``sill/<side>``,
    ``car_floor/<side>/<k>`` (feet, two rows at the fractions ``car_floor_rows`` of the free
    car floor between the sill and the seat; at 0.3 Talos' heel, 10.5 cm behind the sole
    centre, met the sill's inner face and no collision-free reach posture was found for the
    first row), ``seat/<side>_hand`` (hands pushing on the seat
    top), ``bar/<k>/<v>`` (both hands, every ``bar_spacing`` along the bar, normals ``h``
    toward the robot, ``u``/``d`` tilted ``hand_tilt_deg`` up/down).
    Stances: ``start`` (on the floor beside the car, facing it), ``goal`` (both feet on the car
    floor). Goal: both feet on ``car_floor`` candidates; target direction +x.
    TFM as the step ladder (mu 0.3, mu_z 0.1, l 0.05, hands F0 (50 50 50 10 10 10)); the paper
    gives no planner gains for the car, the step ladder's are used (tau_max 0.4 x, real robot).
    """
    params = dict(locals())
    step_height = _positive("step_height", step_height)
    if not 0 < car_floor_height <= step_height:
        raise InvalidInput("car_floor_height", car_floor_height, "must be in (0, step_height]")
    if not seat_height > car_floor_height or not seat_depth < car_floor_depth - 0.3:
        raise InvalidInput("seat_height", seat_height, "seat must be above the car floor")
    b = _Builder()
    feet = foot_limits(mu, mu_z, contact_half_size)
    hands = hand_limits(mu, mu_z, contact_half_size)
    _floor(b, (0.0, 0.15), feet)
    x_in = sill_distance + sill_depth
    sill = b.body(
        Box(
            size=(sill_depth, door_width, step_height - sill_bottom),
            position=(sill_distance + sill_depth / 2, 0.0, (step_height + sill_bottom) / 2),
            name="sill",
        )
    )
    car_floor = b.body(
        Box(
            size=(car_floor_depth, door_width + 0.2, car_floor_thickness),
            position=(x_in + car_floor_depth / 2, 0.0, car_floor_height - car_floor_thickness / 2),
            name="car_floor",
        )
    )
    x_seat = x_in + car_floor_depth - seat_depth
    seat = b.body(
        Box(
            size=(seat_depth, door_width, seat_height - car_floor_height),
            position=(x_seat + seat_depth / 2, 0.0, (seat_height + car_floor_height) / 2),
            name="seat",
        )
    )
    bar = b.body(
        Cylinder(
            radius=bar_radius,
            length=door_width,
            position=(sill_distance + sill_depth / 2, 0.0, bar_height),
            rotation=rotation_about("x", -math.pi / 2),
            name="bar",
        )
    )
    for side, sgn in _SIDES:
        b.add(
            f"sill/{side}",
            "sill",
            (f"{side}_foot",),
            (sill_distance + sill_depth / 2, sgn * foot_y, step_height),
            np.eye(3),
            (sill_depth / 2, 0.1),
            feet,
            sill,
        )
    free = x_seat - x_in
    for k, x in enumerate(x_in + np.asarray(car_floor_rows, float) * free):
        for side, sgn in _SIDES:
            b.add(
                f"car_floor/{side}/{k}",
                "car_floor",
                (f"{side}_foot",),
                (x, sgn * foot_y, car_floor_height),
                np.eye(3),
                (0.1, 0.1),
                feet,
                car_floor,
            )
    for side, sgn in _SIDES:
        b.add(
            f"seat/{side}_hand",
            "seat",
            (f"{side}_hand",),
            (x_seat + 0.05, sgn * 0.2, seat_height),
            contact_rotation(_EZ, -_EY),
            (0.05, 0.05),
            hands,
            seat,
        )
    n_bar = math.floor((door_width / 2 - 0.1) / bar_spacing + 1e-9)
    for k, j in enumerate(range(-n_bar, n_bar + 1)):
        for v, n in _hand_variants(hand_tilt_deg).items():
            # the bar's axis is +y: contact x = -y means x_sign = -1
            _bar_candidate(
                b,
                f"bar/{k}/{v}",
                "bar",
                bar,
                j * bar_spacing,
                n,
                -1.0,
                ("right_hand", "left_hand"),
                hands,
                variant=v,
            )
    stances = {
        "start": {"left_foot": "floor/left/0", "right_foot": "floor/right/0"},
        "goal": {"left_foot": "car_floor/left/0", "right_foot": "car_floor/right/0"},
    }
    goal = {"feet_on_kind": ["car_floor"]}
    return b.build("car_entry", stances, _EX, goal, params, PLANNER_STEP_LADDER)


# -- flat floor --------------------------------------------------------------------------------
def flat_floor(
    *,
    spacing: float = 0.15,
    n_back: int = 2,
    n_forward: int = 8,
    rows_per_side: int = 2,
    goal_distance: float = 0.6,
    mu: float = 0.3,
    mu_z: float = 0.1,
    contact_half_size: float = 0.05,
) -> Scene:
    """A flat floor with a grid of foot candidates (a sanity scene for the planner).

    Candidates ``floor/x<i>/y<j>`` (both feet) at ``x = i * spacing`` for ``i`` in
    ``[-n_back, n_forward]`` and ``y = sign(j) * (0.085 + (|j| - 1) * spacing)`` for ``j`` in
    ``+-1 .. +-rows_per_side``. Stance ``start``: ``floor/x+0/y+1`` (left), ``floor/x+0/y-1``
    (right). Target direction +x; goal: CoM displacement of ``goal_distance`` [m] along it.
    """
    params = dict(locals())
    spacing = _positive("spacing", spacing)
    for name in ("n_back", "n_forward", "rows_per_side"):
        v = params[name]
        if (
            isinstance(v, bool)
            or not isinstance(v, int)
            or v < (1 if name == "rows_per_side" else 0)
        ):
            raise InvalidInput(name, v, "must be a non-negative integer (rows_per_side >= 1)")
    b = _Builder()
    feet = foot_limits(mu, mu_z, contact_half_size)
    extent = 2 * (max(n_back, n_forward) + 2) * spacing + 2
    fb = b.body(Box(size=(extent, extent, 0.1), position=(0.0, 0.0, -0.05), name="floor"))
    for i in range(-n_back, n_forward + 1):
        for j in [*range(-rows_per_side, 0), *range(1, rows_per_side + 1)]:
            y = math.copysign(START_FOOT_Y + (abs(j) - 1) * spacing, j)
            b.add(
                f"floor/x{i:+d}/y{j:+d}",
                "floor",
                ("right_foot", "left_foot"),
                (i * spacing, y, 0.0),
                np.eye(3),
                (spacing / 2, spacing / 2),
                feet,
                fb,
            )
    stances = {"start": {"left_foot": "floor/x+0/y+1", "right_foot": "floor/x+0/y-1"}}
    goal = {"height": float(goal_distance)}
    return b.build("flat_floor", stances, _EX, goal, params, PLANNER_STEP_LADDER)


# -- registry ----------------------------------------------------------------------------------
_GENERATORS: dict[str, Callable[..., Scene]] = {
    "step_ladder": step_ladder,
    "vertical_ladder": vertical_ladder,
    "rock_wall": rock_wall,
    "car_entry": car_entry,
    "flat_floor": flat_floor,
}
#: Names accepted by :func:`make_scene` (and of the packaged scene files).
SCENES: tuple[str, ...] = tuple(_GENERATORS)


def make_scene(name: str, **params: Any) -> Scene:
    """Build scene ``name`` (one of :data:`SCENES`) with generator keyword ``params``.

    Raises:
        SceneError: unknown ``name`` (the message lists :data:`SCENES`).
        ParameterNotFound: an unknown parameter for that generator (the message lists the
            valid ones; a ``KeyError``, not the ``TypeError`` a bad keyword would raise, which
            ``gymnasium.make`` rebuilds from its message alone).
        InvalidInput: a parameter of the wrong kind, NaN, infinite or out of range
            (:func:`scenes.params.check_params`, then the generator's own checks).
    """
    if name not in _GENERATORS:
        raise SceneError("name", f"unknown scene {name!r}; valid scenes: {', '.join(SCENES)}")
    check_params(name, _GENERATORS[name], params)
    return _GENERATORS[name](**params)
