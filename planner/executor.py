"""Planned motion executor (paper, Section V): a :class:`~planner.connector.Trajectory` in PyBullet.

The robot and scene are a :class:`~planner.pybullet_world.PyBulletWorld` (own ``p.DIRECT``
client, URDF inertias), stepped at ``timestep`` (1 kHz) with gravity. Control is torque-based
and torque-limited; like the paper's executor it controls the joint angles and, through the
feet, the contact forces:

    tau = clip(tau_ff(t) + B dq_ref + Kp (q_ref - q) + Kd (dq_ref - dq) + H(t) f,
               -tau_inst, tau_inst)

with ``tau_inst = tau_max / 0.7`` the instantaneous limit of the connector's timing model
(:func:`planner.connector.instantaneous_robot`; the planner's ``tau_max`` is the sustainable
one), ``tau_ff`` the trajectory's inverse-dynamics torques (the dynamic wrench QP), the default
velocity motors disabled (``VELOCITY_CONTROL`` with zero force) and the torques applied with
``TORQUE_CONTROL`` (``forces=`` given explicitly).

* ``B dq_ref``: the URDF's viscous joint damping ``B`` (``<dynamics damping>``, Pinocchio's
  ``model.damping``; Talos: 0.5-1 N m s/rad), which PyBullet simulates and the connector's
  inverse dynamics leaves out. On a wrist (``M_jj`` ~0.006 kg m^2, ``Kp`` ~2.5 N m/rad) it
  is a disturbance of 1-2 N m at the swing's joint rates: without it the swing hand lags its
  path by up to 0.1 rad per wrist joint.
* Joint PD: the gains of joint ``j`` are those of a critically damped second-order system of
  natural frequency ``omega`` on the joint's diagonal inertia ``M_jj(q_0)`` (Pinocchio CRBA):
  ``Kp = M_jj omega^2``, ``Kd = 2 M_jj omega``; so light wrist and finger joints get small
  gains (stable at 1 kHz) and heavy hips large ones.
* Balance, ``H(t) f``: ``M_jj`` of an ankle is the foot's own inertia (Talos: 0.01-0.03
  kg m^2, ``Kp`` 4-11 N m/rad), while the whole robot tips about the ankles with a gravity
  stiffness ``m g h`` ~780 N m/rad: on its feet alone the robot is an inverted pendulum that
  the joint PD does not stabilise (measured: base tilt growing with an e-folding time of
  0.3 s, ``sqrt(h / g)``; 55 mm foot slip and a fall in the step ladder's first two
  segments). Stiffer ankles do not fix it: gains from the inertia above the ankle
  (~70 kg m^2) act on the foot's own inertia whenever an edge of the sole lifts, and the
  feet chatter. The executor therefore controls the CoM through the contact forces: the
  force the ground must add at the CoM,
  ``f = m (omega_b^2 (c_ref - c) + 2 omega_b (dc_ref - dc))`` (``c``, ``dc`` measured:
  Pinocchio on the simulated state; ``omega_b`` = ``balance_omega``), is split over the
  foot contacts in proportion to their planned normal forces; a foot's share is the wrench
  ``dF = s [f; (c - p) x f]`` at its contact point ``p`` (world axes), which the leg's joints
  produce as ``-J_a^T dF`` (``J_a``: the contact Jacobian's actuated columns), i.e.
  ``H(t) = -sum_feet s J_a^T [I; [c - p]x]`` at the planned configuration. The CoM, which
  only external forces accelerate, is fed back rather than the base pose: damping the base's
  angular velocity through one leg while the hands held the upper body chattered at 500 Hz
  (the pelvis's own small inertia) and made a foot slip 5 cm in 0.25 s.
  When a grasp carries load (``balance_hands``), the horizontal part of ``f`` is split over
  the hands instead, in proportion to their planned force magnitudes, as pure forces at
  their contact points (``J_a^T [I; 0]``: with the moment ``(c - p) x f`` the single grasp
  of segment 2 held the wrist joints at their torque limit the whole motion), and the feet
  produce only its vertical part: a grasp is bilateral and holds any direction, a foot's
  horizontal force is bounded by friction. On the step ladder at torque scale 0.6 the
  hand-supported stances need 73-92 % of the feet's friction (``mu`` 0.3), and the foot-only
  impedance made a foot slip 0.25-0.4 m within 0.3 s (segments 12 and 17, which pass now).
  The hands' share is scaled down, as a whole, so that its torques stay within what each
  joint has left under the instantaneous limit after the feedforward (``balance_headroom``):
  a single grasp cannot produce the full horizontal force (step ladder at torque scale 1.0,
  a right-hand swing holding on the left hand alone: 1 cm of CoM error asked 2.45 x the
  left wrist's limit, the arm saturated at once and the robot fell at 1.2 s; scaled, the
  swing executes). Handing the rest to the feet instead made it fall sooner (0.35 s).
* Feet held flat (``foot_hold``, :class:`FootHold`): the BRLV QP puts a loaded foot's
  moments at its TFM limits (the CoP on the edge of the ``l_x``, ``l_y`` box), and on the
  step ladder the box's back edge is the tread's (``foot_setback`` 35 mm, heel
  overhanging). A sole standing on that edge rests on it as on a hinge: nothing but the
  ankle's PD (``Kp`` 4-11 N m/rad) sets its pitch, and the ankle does not resist the foot
  turning about the edge (step ladder at 1.0 x, ladder at 0.35 m, a one-hand stance with the
  right foot at its 778 N, the right-hand swing from it: from 0.1 s all the foot's PyBullet
  contact points on the edge line, 34 mm behind the sole frame, the toe 3 mm up; its pitch
  9 mrad at 0.2 s, 52 at 0.7 s, 0.47 rad at 1.13 s, a fall at 1.52 s; the stance held 4 s
  fell at 3.2 s, the foot 66 mm off its tread, once the average limit capped the holding
  arm). Clipping the ankle torques to the moment that the foot's reported contact forces
  can react within the box does not help: the commanded ankle pitch torque (-33.6 N m at
  0.1 s) is within that range (-35.1 N m at a 2 mm CoP margin) and the swing falls at 1.53 s.
  The ankle joints therefore apply to every loaded foot a moment ``K e - D w`` that turns it
  back flat (``e``: its tilt from the contact's orientation beyond a 2 mrad deadband, ``w``:
  its angular velocity), with gains of a critically damped loop of natural frequency
  ``foot_hold`` on their own inertia, scaled by the foot's wrench bound (an unloading foot
  less and less). The ankles alone: the same moment through all the leg's joints
  (``J_a^T [0; m]``, a moment between the pelvis and the foot, at 336 rad/s) loads the
  upper body: in that swing the holding hand drifted 25.5 mm (2.9 mm through the ankles),
  and on the 0.6 x plan a left-hand swing slipped a foot 27.5 mm and another missed its
  grasp (through the ankles at 150 rad/s: 16.8 mm and made; 16.1 mm and made without a
  hold). The swing then missed its grasp (39 mm at 150 rad/s, 43 at 336): at 336 rad/s,
  from 2.25 s the holding shoulder (``arm_left_3_joint``, planned at 0.996 ``tau_max``) is
  at its 3 s average limit, the base sags 35-44 mm back and 30 mm sideways, and the hand
  servo's correction, made from the planned joint angles, took back only part of it
  (without the average limit the swing executed); with the servo's integral action
  (``ExecutorConfig.hand_servo_integral_time``) the grasp is made.
* Released feet held in place (``release_hold``): a foot that the motion releases (its
  planned wrench bound ``u`` going from > 0 to 0) is pulled back to its contact in the
  contact plane by its leg, ``f = (1 - u) P (K (p_c - p) - D v)``, a loop of natural
  frequency ``release_hold`` on the foot's operational-space inertia, so that the hold
  grows as the friction that holds the foot fades. Joint-space tracking alone keeps the
  foot where the leg's joint angles put it relative to the base, not where the plan puts it
  in the world: on the step ladder at 1.0 x (ladder at 0.35 m, segment 9) the left foot
  leaving the floor, its planned CoP on the contact box's heel corner, carried 60-80 % of its
  planned normal force, rolled onto its sole's corner (0.12 rad) and slid 24 mm over its
  last 0.2 s of load (< 46 N, ``mu`` 0.3), while the base tilted 22 mrad as the load went to
  the arms. The leg is nearly straight (knee 2.5 mrad) with the pelvis pitched 0.8 rad over
  the thigh, so the hip yaw (``Kp`` 135 N m/rad, lagging its reference by 15-20 mrad) turns
  the foot about an axis ~0.7 m away: of the foot's 27 mm sideways at 3.6 s (first-order
  split, measured vs planned angles), 14 mm are the hip yaw's, 11 the ankle roll's (the
  rolled foot) and 6 the base pose's. Neither keeping the foot flat (``foot_hold`` at 336
  rad/s through all the leg's joints: 27.5 mm) nor ``foot_servo``'s joint-target correction
  on the releasing leg (30.6 mm: it asks the weak ankle and hip yaw for it) holds it. Held
  at 100 rad/s: 4.3 mm.

Contacts:

* feet: the foot links and the scene bodies get friction ``mu`` of the contact
  (PyBullet multiplies the two bodies' coefficients; the bodies get 1.0), and the torsional
  friction ``mu_z`` [m] of the TFM limits (``|n_z| <= mu_z f_z``) as PyBullet's spinning
  friction. Without it a sole's torsional friction is only what its lateral friction gives
  over the patch (~``mu`` times a few cm), far below the planner's ``mu_z`` = 0.1 m: the
  step ladder's one-hand stances (a single grasp on one side) plan foot yaw moments up to
  0.46 ``mu_z f_z`` (31 N m at 676 N), the foot spun and the robot fell within 0.35 s.
  PyBullet's foot hulls reach ~1.4 mm below Talos's sole frames, so the robot is first
  lifted out of that penetration (along the contact normal): otherwise the first step's
  impulse (measured 576 and 931 N instead of ~440 N per foot) pops it up and the measured
  BRLV peaks at 1.5 at ``t = 0``. Slips therefore start at ~1.4 mm (the lift);
* hands: a ``JOINT_FIXED`` constraint from the hand's contact frame to its planned pose in the
  world, whose ``maxForce`` is the largest force component of the hand's BRLV normaliser
  ``F_max = M+ F_cst + F0`` (its TFM limits); collisions between the hand's links and the
  grasped body are disabled (the fingers close around the rail). A grasp whose contact frame
  drifts more than ``grasp_slip`` from its planned position is lost: the constraint is removed.
  A swing hand closes on its target once its contact frame is within ``grasp_approach`` of it
  (the connector's approach point lies 5 cm off the surface and its landing segment is not
  collision-checked; the planned fingers pass into the tread they grasp): from then on its
  distal links do not collide with the target body. It is attached when it is within
  ``grasp_slip`` of its target at the end of the motion; otherwise the grasp is not made and
  the run fails (as a swing foot more than ``slip_limit`` from its target does). Collision
  filters are reset at every :meth:`Executor.execute`.

Measurements, at every ``record_every`` steps: applied joint torques [N m]; contact wrenches
in the planned contact frames [N, N m] (feet: sum of ``p.getContactPoints`` normal and lateral
forces with their moments about the contact point; hands: ``p.getConstraintState``, the
force on the robot in world axes and the moment about the contact point in the constraint's
frame, which is the planned contact frame); slip of each contact (a hand: distance [m] of its
contact frame from the planned position; a foot: that displacement in the contact plane, its
normal part being the foot's separation from the surface; a released contact whose load
ends before the motion does, see :func:`planner.connector.connect`, is free from then on:
``nan``, and a hand's constraint is removed); base position and tilt; the measured BRLV
(:func:`planner.brlv.compute_brlv` of the applied torques and measured wrenches). A fall is a
base drop of more than ``fall_height`` below the planned base height or a tilt of more than
``fall_tilt`` from the planned base orientation; the run stops there.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p

from planner.brlv import compute_brlv
from planner.collision import DISTAL_JOINTS
from planner.connector import AVERAGE_WINDOW, Trajectory, instantaneous_robot
from planner.contact import ContactState
from planner.exceptions import InvalidInput
from planner.pybullet_world import Camera, PyBulletWorld
from planner.robot import Robot

FOOT_HOLD_OMEGA = 150.0
"""[rad/s] the default ``ExecutorConfig.foot_hold`` (measured on Talos' step-ladder plans)."""


@dataclass(frozen=True)
class ExecutorConfig:
    """Parameters of the executor.

    Attributes:
        timestep: physics step [s].
        omega: natural frequency of the joint PD loops [rad/s].
        feedforward: add the trajectory's torques to the PD.
        settle: time [s] the start pose is held (same controller) before the motion.
        hold_after: time [s] the end pose is held after the motion.
        record_every: physics steps between recorded samples.
        fall_height: base drop [m] below the planned height that counts as a fall.
        fall_tilt: base tilt [rad] from the planned orientation that counts as a fall.
        grasp_slip: hand drift [m] from its planned position that loses the grasp.
        frame_every: physics steps between rendered frames (0: no frames).
        frame_size: (width, height) of frames [px].
        camera: viewpoint of frames (``None``: the world's default view at the start).
        grasp: ``"point"`` (``JOINT_POINT2POINT``: the hand holds forces only) or ``"fixed"``
            (``JOINT_FIXED``: forces and moments).
        grasp_approach: distance [m] of a swing hand from its target below which it closes on
            it (no collisions of its distal links with the target body).
        balance_omega: natural frequency [rad/s] of the CoM impedance realised by the feet
            (module docstring); 0 turns it off.
        balance_hands: with a loaded grasp, the hands realise the impedance's horizontal
            force and the feet only its vertical one (module docstring); ``False``: the feet
            realise all of it.
        balance_headroom: the hands' share is scaled down to what their joints have left
            under the instantaneous limit after the feedforward (:class:`ComBalance`
            ``headroom``).
        torsional_friction: the feet get the TFM limits' ``mu_z`` as PyBullet's spinning
            friction (module docstring); ``False``: none (PyBullet's default).
        hand_servo: a swinging hand's arm (its own joints, shoulder down) tracks the planned
            hand pose in the world rather than only its joint angles: each step the arm's
            joint targets get the damped least-squares correction ``J^T (J J^T + l I)^-1 e``
            of the 6-D error ``e`` [m, rad] (world) between the planned contact frame at
            ``t`` and the one at the measured configuration (floating base included), and
            its integral (``hand_servo_integral_time``), until the grasp is made. Without it
            the base's drift moved the hand: on the 0.6 x step-ladder plan a swing ended
            43 mm from its rail with the base 2 cm off and tilted 0.06 rad. Needs the CoM
            balance (``balance_omega > 0``: measured state).
        hand_servo_damping: ``l`` [m^2] of ``hand_servo`` and ``foot_servo``.
        hand_servo_integral_time: time constant ``T`` [s] of the integral action of
            ``hand_servo`` (not ``foot_servo``'s): the joint targets get the step's correction
            ``dq_k`` plus ``dt / T`` times the sum of the earlier ones; 0: none. The
            correction alone is made from the planned joint angles, so once the limb
            follows it only half the error remains (``dq = J^+ (e_0 - J dq)``, ``e_0`` the
            error that the base's drift causes): on Talos' 0.35 m step-ladder plan at 1.0 x
            (segment 25, a right-hand swing on a one-hand stance) the holding shoulder at its
            3 s average limit let the base sag 35 mm back and 30 mm sideways, the arm
            tracked its corrected targets within a few mrad and the hand ended 40 mm from
            its rail (``grasp_slip`` 30 mm); with it (0.5 s) the grasp is made. On
            ``foot_servo`` it made the G1's right-foot swing onto step 2 (G1-sized step
            ladder, 0.4 x) land 36 mm from its foothold instead of 11.
        foot_servo: the same correction for a swinging foot's leg, until the end of the
            motion (its landing). Without it, on the G1-sized step ladder at 0.4 x, the right
            foot's swing onto step 2 (6.1 s) landed 21 mm from its foothold, the executor's
            landing limit being 20 mm.
        early_lift_load: a foot off its contact by more than ``slip_limit`` (along the
            normal) while its planned wrench bound ``u`` (``Trajectory.wrench_bounds``, the
            share of ``F_max`` it may carry) is above this has lifted off early: the run fails.
            Below it the foot is being released (measured: the left foot leaving the floor at
            1.0 x, ladder at 0.35 m, came off over its last 40 N, ``u`` < 0.05, its sole
            centre 12 mm up while it slid 25 mm; the slip counted in 3-D included the rise).
        sole_boxes: feet whose URDF collision is only corner spheres (G1) get the box those
            spheres span (:func:`planner.pybullet_world.sole_box_urdf`); Talos's mesh feet are
            unchanged. Without it a G1 foot on a step-ladder tread, heel overhanging, stood
            on its two toe spheres alone, 8.5 cm ahead of the planned CoP range, and slipped
            40 mm as it was loaded (0.6 x plan, right foot on step 1; 1.5 mm with the box).
        exact_hulls: PyBullet's collision shapes are the planner's hulls, without Bullet's
            1 mm margin around them (:class:`planner.pybullet_world.PyBulletWorld`); off, the
            margin puts every link pair 2 mm closer than planned, and the pairs the plan lets
            touch push on each other (measured with it on Talos' 0.35 m step-ladder plan:
            self-contact peaks of up to 43 kN -> 6.6 kN, largest slip 10.4 -> 5.6 mm, 27/27
            segments either way; the car entry: 67 kN -> 0.4 kN, 10.6 -> 1.6 mm, 36/36; the
            0.6 x step-ladder plan 17/21 instead of 18/21: segment 4's hand swing, planned
            at 1.00 of the instantaneous limit, saturates the swinging elbow, slips the feet
            50 mm instead of 16.8 and misses the grasp). On by default; four tests that
            show what a feature is for turn it off, the failure they show without the
            feature being measured with the margin (docs/execution.md, "Collision shapes
            without Bullet's margin").
        average_limit: the motors also keep the connector's sustained limit: the mean of each
            joint's applied torque over the trailing ``planner.connector.AVERAGE_WINDOW``
            (3 s) stays within ``tau_max`` (:class:`AverageLimiter`, like a drive's thermal
            protection; the history before the motion is the start key pose's torques held).
            Without it the executor's feedback, added to planned torques whose 3 s average
            is within ``tau_max``, took trailing 3 s means (this definition) to up to 1.08
            ``tau_max`` on the G1-sized step ladder at 0.4 x (7 of 30 segments above 1.0) and
            to 1.32 on Talos' 0.6 x plan (the holding shoulder of a one-hand stance).
        foot_hold: natural frequency [rad/s] of the loop through which a loaded foot's
            ankle keeps it flat on its contact (:class:`FootHold`, module docstring; at the
            default :data:`FOOT_HOLD_OMEGA` Talos' ankles get 220 and 590 N m/rad about the
            sole's x and y); 0 turns it off. Needs the CoM balance (measured state). At
            150 rad/s Talos' 0.6 x step-ladder plan executes 18 of 21 segments instead of
            17 (its right-foot swing onto step 2, which fell at 0.94 s, lands 1.4 mm off;
            the left-hand swing 4 slips 16.8 mm instead of 16.1), the 0.35 m plan at 1.0 x
            25 of 27 as without it (its segment 25 no longer falls, but without
            ``hand_servo_integral_time`` misses its grasp by 39 mm: the holding shoulder at its
            3 s average limit, the base sags 35 mm). At 336 rad/s segment 4 of the 0.6 x
            plan slips 24 mm.
        foot_hold_deadband: tilt [rad] the foot hold leaves alone (:class:`FootHold`).
        release_hold: natural frequency [rad/s] of the loop that keeps a foot released in
            the motion at its planned place in the contact plane while it unloads
            (:class:`ReleaseHold`, module docstring; at 100 rad/s Talos' left foot on the
            floor gets 17 and 8.5 kN/m along the sole's x and y); 0 turns it off. Needs the
            CoM balance (measured state). At 100 rad/s Talos' 0.35 m step-ladder plan at
            1.0 x executes 25 of its 27 segments instead of 24 (segment 9; the other foot
            releases slip 1.4 and 5.3 mm instead of 1.4 and 6.1), the 0.6 x plan 17 of 21
            as without it.
    """

    timestep: float = 1e-3
    omega: float = 20.0
    feedforward: bool = True
    settle: float = 0.0
    hold_after: float = 0.0
    record_every: int = 10
    fall_height: float = 0.15
    fall_tilt: float = 0.5
    grasp_slip: float = 0.03
    frame_every: int = 0
    frame_size: tuple[int, int] = (320, 240)
    camera: Camera | None = None
    grasp: str = "fixed"
    grasp_approach: float = 0.08
    balance_omega: float = 10.0
    balance_hands: bool = True
    balance_headroom: bool = True
    torsional_friction: bool = True
    hand_servo: bool = True
    hand_servo_damping: float = 1e-4
    foot_servo: bool = True
    early_lift_load: float = 0.1
    sole_boxes: bool = True
    exact_hulls: bool = True
    average_limit: bool = True
    foot_hold: float = FOOT_HOLD_OMEGA
    foot_hold_deadband: float = 0.002
    release_hold: float = 100.0
    hand_servo_integral_time: float = 0.5


@dataclass(frozen=True)
class ExecutionReport:
    """Outcome of :func:`execute`.

    Attributes:
        success: no fall, no lost grasp, every contact's slip below ``slip_limit``, no foot
            lifted off while loaded (``max_separation``), and the
            swing limb at its target at the end of the motion (a hand within ``grasp_slip``,
            where it grasps; a foot within ``slip_limit``).
        reason: what happened.
        fall: the base fell (height drop or tilt beyond the thresholds).
        lost_grasp: limbs whose grasp was lost.
        max_slip: largest slip [m] per contact limb (planned contacts only).
        landing_error: distance [m] of the swing limb's contact frame from its target at the
            end of the motion (``nan`` without a swing limb or after a fall).
        peak_tau_ratio: ``max |tau_applied| / tau_inst`` over time and joints [-].
        peak_average_ratio: ``max |avg_3s(tau_applied)| / tau_max`` over time and joints [-]:
            the trailing 3 s mean of the applied torques at every physics step, the history
            before the start being the start key pose's torques (:class:`AverageLimiter`,
            also when ``average_limit`` is off).
        saturation: fraction of recorded samples with some joint at its torque limit [-].
        peak_brlv: largest measured ``max |BRLV|`` [-].
        sim_time: simulated time [s]; wall_time: wall time of the run [s].
        times: recorded times [s] (0 = start of the motion; negative while settling), (N,).
        tau: applied torques [N m], (N, nu).
        wrenches: measured contact wrenches [N, N m], (N, k, 6), planned contact frames
            (``contact_limbs`` order).
        slip: slip [m] per contact, (N, k) (``nan`` once a released contact is free): a
            hand's drift from its planned position; a foot's displacement in its contact
            plane (sliding).
        separation: a foot's displacement [m] along its contact normal, off the surface
            (> 0), (N, k) (0 for hands, ``nan`` once free).
        max_separation: largest separation [m] per foot: a foot that lifts off before its
            planned release, while its planned wrench bound is still above
            ``ExecutorConfig.early_lift_load``, by more than ``slip_limit``, fails the run.
        base_position: base position [m], world, (N, 3).
        base_tilt: base tilt [rad] from the planned orientation, (N,).
        brlv_max: measured ``max |BRLV|`` [-], (N,).
        contact_limbs: limbs of ``wrenches`` and ``slip``.
        frames: rendered RGB frames (uint8, (H, W, 3)), if requested.
    """

    success: bool
    reason: str
    fall: bool
    lost_grasp: tuple[str, ...]
    max_slip: dict
    landing_error: float
    peak_tau_ratio: float
    peak_average_ratio: float
    saturation: float
    peak_brlv: float
    sim_time: float
    wall_time: float
    times: np.ndarray
    tau: np.ndarray
    wrenches: np.ndarray
    slip: np.ndarray
    separation: np.ndarray
    max_separation: dict
    base_position: np.ndarray
    base_tilt: np.ndarray
    brlv_max: np.ndarray
    contact_limbs: tuple[str, ...]
    frames: tuple = ()

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall-clock time [-] (> 1 is faster than real time)."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else np.inf

    def to_dict(self, series: bool = True) -> dict:
        """Plain data for JSON (time series as lists when ``series``; frames left out)."""
        d = {
            "success": self.success,
            "reason": self.reason,
            "fall": self.fall,
            "lost_grasp": list(self.lost_grasp),
            "max_slip": {k: float(v) for k, v in self.max_slip.items()},
            "max_separation": {k: float(v) for k, v in self.max_separation.items()},
            "landing_error": None if np.isnan(self.landing_error) else self.landing_error,
            "peak_tau_ratio": self.peak_tau_ratio,
            "peak_average_ratio": self.peak_average_ratio,
            "saturation": self.saturation,
            "peak_brlv": self.peak_brlv,
            "sim_time": self.sim_time,
            "wall_time": self.wall_time,
            "contact_limbs": list(self.contact_limbs),
        }
        if series:
            for name in (
                "times", "tau", "wrenches", "slip", "separation", "base_position", "base_tilt",
            ):  # fmt: skip
                d[name] = np.nan_to_num(getattr(self, name)).tolist()
            d["brlv_max"] = np.nan_to_num(self.brlv_max).tolist()
        return d

    def __repr__(self) -> str:
        slip = max(self.max_slip.values(), default=0.0)
        return (
            f"ExecutionReport(success={self.success}, reason={self.reason!r}, "
            f"max slip={slip * 1e3:.1f} mm, peak |tau|/tau_inst={self.peak_tau_ratio:.2f}, "
            f"peak |avg_3s|/tau_max={self.peak_average_ratio:.2f}, "
            f"saturation={self.saturation:.2f}, RTF={self.real_time_factor:.2f})"
        )


class ComBalance:
    """CoM impedance through the feet along ``traj`` (module docstring): ``tau = H_i f``.

    Args:
        robot: robot profile.
        traj: the trajectory; its foot contacts share ``f`` in proportion to their planned
            normal forces (a sample without loaded feet gets ``H_i = 0``).
        omega: natural frequency ``omega_b`` [rad/s] of the impedance.
        hands: loaded grasps take the horizontal part of ``f`` (``ExecutorConfig.
            balance_hands``).
        headroom: per sample, the torque [N m] each joint has left for the impedance,
            shape (N, nu) (the executor: ``tau_inst - |tau_ff|``); ``None``: unlimited. The
            hands' horizontal share is scaled down so that its torques stay within it
            (module docstring).

    Attributes:
        H: per sample, joint torques per unit force at the CoM [N m / N], shape (N, nu, 3),
            with the hands' full share.
        com, vcom: planned CoM position [m] and velocity [m/s], world, shape (N, 3).
    """

    def __init__(
        self,
        robot: Robot,
        traj: Trajectory,
        omega: float,
        hands: bool = True,
        headroom: np.ndarray | None = None,
    ):
        m = robot.model
        self.model, self.data = m, m.createData()
        self.mass, self.omega = robot.mass, omega
        kind = [robot.limb(ct.limb).kind for ct in traj.contacts]
        feet = [k for k, kd in enumerate(kind) if kd == "foot"]
        grasps = [k for k, kd in enumerate(kind) if kd == "hand"] if hands else []
        n = len(traj.times)
        self.H = np.zeros((n, m.nv - 6, 3))
        self.H_hands = np.zeros((n, m.nv - 6, 3))  # the hands' part of H
        self.headroom = None if headroom is None else np.maximum(np.asarray(headroom), 0.0)
        self.com = np.zeros((n, 3))
        self.vcom = np.zeros((n, 3))
        W = np.nan_to_num(np.asarray(traj.wrenches))
        fz = np.clip(W[:, feet, 2], 0.0, None)
        fh = np.linalg.norm(W[:, grasps, :3], axis=2)
        xy, z = np.diag([1.0, 1.0, 0.0]), np.diag([0.0, 0.0, 1.0])
        data = self.data
        for i in range(n):
            q, v = np.asarray(traj.q[i]), np.asarray(traj.dq[i])
            self.com[i] = pin.centerOfMass(m, data, q, v)
            self.vcom[i] = data.vcom[0]
            total = fz[i].sum() if feet else 0.0
            held = fh[i].sum() if grasps else 0.0
            if total <= 0 and held <= 0:
                continue
            pin.computeJointJacobians(m, data, q)
            pin.updateFramePlacements(m, data)

            # with a loaded grasp the hands take the horizontal part, the feet the vertical one
            shares = []
            if total > 0:
                P = z if held > 0 else np.eye(3)
                shares += [(k, fk / total, P, self.H) for k, fk in zip(feet, fz[i], strict=True)]
            if held > 0:
                P = xy if total > 0 else np.eye(3)
                shares += [
                    (k, fk / held, P, self.H_hands) for k, fk in zip(grasps, fh[i], strict=True)
                ]
            for k, weight, P, out in shares:
                fid = robot.limb(traj.contacts[k].limb).frame_id
                J = pin.getFrameJacobian(m, data, fid, pin.LOCAL_WORLD_ALIGNED)
                # wrench at the contact point [N, N m], world axes, of a force P f at the CoM
                arm = self.com[i] - data.oMf[fid].translation
                if kind[k] == "hand":  # a pure force at the grasp (module docstring)
                    arm = np.zeros(3)
                A = np.vstack([np.eye(3), pin.skew(arm)])
                out[i] -= weight * J[:, 6:].T @ A @ P
        self.H += self.H_hands

    def torques(self, q: np.ndarray, v: np.ndarray, i: int) -> np.ndarray:
        """Joint torques [N m] (nu,) pulling the CoM of state ``q``, ``v`` to sample ``i``'s."""
        c = pin.centerOfMass(self.model, self.data, q, v)
        w = self.omega
        f = self.mass * (w**2 * (self.com[i] - c) + 2.0 * w * (self.vcom[i] - self.data.vcom[0]))
        if self.headroom is None:
            return self.H[i] @ f
        hands = self.H_hands[i] @ f
        need = np.abs(hands)
        big = need > 1e-9
        s = min(1.0, float(np.min(self.headroom[i][big] / need[big], initial=np.inf)))
        return (self.H[i] - self.H_hands[i]) @ f + s * hands


class _Measured:
    """Pinocchio data at the measured state, shared by the controllers that read it in one
    control step (:class:`FootHold`, :class:`ReleaseHold`, :class:`_SwingServo`): joint
    placements, frame placements, joint Jacobians and (with ``v``) velocities, computed once
    per state (``forwardKinematics``, ``computeJointJacobians``, ``updateFramePlacements``)."""

    def __init__(self, model):
        self.model, self.data = model, model.createData()
        self._key: tuple | None = None

    def at(self, q: np.ndarray, v: np.ndarray | None = None):
        """The data at ``q`` (nq,) and ``v`` (nv,: base twist in the base's LOCAL frame,
        joint rates; ``None``: placements and Jacobians only), recomputed only for a new
        state."""
        key = (q.tobytes(), None if v is None else v.tobytes())
        if key != self._key:
            m, d = self.model, self.data
            if v is not None:
                pin.forwardKinematics(m, d, q, v)
            pin.computeJointJacobians(m, d, q)
            pin.updateFramePlacements(m, d)
            self._key = key
        return self.data


class FootHold:
    """Loaded feet held flat on their contacts by their ankles (``ExecutorConfig.foot_hold``,
    module docstring).

    A loaded foot's ankle joints (the most distal leg joints turning it about its contact's
    x and y axes) apply to it the moment [N m] ``m = R (K e - D R^T w)`` (world axes), each
    joint its part about its own axis ``z_a`` (world, at the measured configuration):
    ``tau_a = z_a . m``, the foot frame Jacobian's angular columns of those joints times
    ``m``. ``R`` is the contact's rotation, ``e`` [rad] the
    tilt (contact x and y; no yaw, which the feet's spinning friction holds) of the rotation
    from the foot's measured contact frame to its contact, less a ``deadband``, and ``w``
    [rad/s] the foot's angular velocity. Per contact axis ``K = s I omega^2`` and
    ``D = 2 sqrt(s) I omega``: ``I`` [kg m^2] is the diagonal inertia ``M_jj`` of the most
    distal leg joint turning the foot about that axis (the ankle: the foot's own small
    inertia, so that the loop is stable at the physics step for any robot), ``s`` the foot's
    planned wrench bound ``u`` (``Trajectory.wrench_bounds``): an unloading foot is held less
    and less, a released one not at all.

    Args:
        robot: robot profile.
        traj: the trajectory.
        omega: natural frequency [rad/s] of the loop on the foot's own inertia.
        M: joint-space inertia matrix (nv, nv) at the start configuration (CRBA).
        kinematics: the measured state's Pinocchio data, shared with the executor's other
            controllers (default: its own).
        deadband: tilt [rad] left alone: PyBullet's sole rests ~0.7 mrad off Talos' sole
            frame, and holding that against the ground loaded the grasping arm (segment 2 of
            the 1.0 x step-ladder plan, a right-hand grasp: the elbow's trailing 3 s mean
            0.95 instead of 0.50 ``tau_max``, the CoM 9 mm off).

    Attributes:
        feet: ``(contact index, frame id, contact rotation, I, ankle)`` per foot contact,
            ``ankle`` the velocity indices of its ankle joints about contact x and y.
        K, D: stiffness [N m/rad] and damping [N m s/rad] per foot and contact axis (x, y,
            z; z is zero), at ``s = 1``.
        u: the feet's scale ``s`` per sample and contact, shape (N, k).
    """

    def __init__(
        self,
        robot: Robot,
        traj: Trajectory,
        omega: float,
        M: np.ndarray,
        deadband: float = 0.002,
        kinematics: _Measured | None = None,
    ):
        m = robot.model
        self.model = m
        self.kinematics = kinematics if kinematics is not None else _Measured(m)
        self.deadband = float(deadband)
        n, k = len(traj.times), len(traj.contacts)
        u = np.ones((n, k)) if traj.wrench_bounds is None else np.asarray(traj.wrench_bounds)
        self.u = np.clip(u, 0.0, 1.0)
        data = self.kinematics.at(np.asarray(traj.q[0]))  # the start configuration
        self.feet = []
        for kc, ct in enumerate(traj.contacts):
            lb = robot.limb(ct.limb)
            if lb.kind != "foot":
                continue
            R = np.asarray(ct.rotation)
            J = pin.getFrameJacobian(m, data, lb.frame_id, pin.LOCAL_WORLD_ALIGNED)
            cols = lb.own_v.tolist()
            axes = R.T @ J[3:, cols]  # the leg joints' axes, contact frame
            inertia = np.zeros(3)
            ankle = []
            for a in (0, 1):  # the most distal joint turning the foot about contact x / y
                j = max(np.flatnonzero(np.abs(axes[a]) > 0.7), default=len(cols) - 1)
                inertia[a] = M[cols[j], cols[j]]
                ankle.append(cols[j])
            self.feet.append((kc, lb.frame_id, R, inertia, np.array(ankle)))
        inertias = np.array([f[3] for f in self.feet]).reshape(len(self.feet), 3)
        self.K = inertias * omega**2
        self.D = inertias * 2.0 * omega

    def torques(self, q: np.ndarray, v: np.ndarray, i: int) -> np.ndarray:
        """Joint torques [N m] (nu,) at the measured state ``q`` (nq,), ``v`` (nv,: base twist
        in the base's LOCAL frame, joint rates), sample ``i``."""
        m = self.model
        out = np.zeros(m.nv - 6)
        held = [(j, f) for j, f in enumerate(self.feet) if self.u[i, f[0]] > 0]
        if not held:
            return out
        d = self.kinematics.at(q, v)
        for j, (kc, fid, R_c, _, ankle) in held:
            s = self.u[i, kc]
            w = pin.getFrameVelocity(m, d, fid, pin.LOCAL_WORLD_ALIGNED).angular
            e = R_c.T @ pin.log3(R_c @ d.oMf[fid].rotation.T)  # contact axes
            e = np.sign(e) * np.maximum(np.abs(e) - self.deadband, 0.0)
            moment = R_c @ (s * self.K[j] * e - np.sqrt(s) * self.D[j] * (R_c.T @ w))
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)
            out[ankle - 6] += J[3:, ankle].T @ moment  # the ankle joints' axes . m
        return out


class ReleaseHold:
    """Feet released in the motion held at their planned place in the contact plane as they
    unload, through the leg joints (``ExecutorConfig.release_hold``).

    The leg applies to a releasing foot the force [N] ``f = (1 - u) P (K (p_c - p) - D v)``
    (world axes) as ``tau = J_a^T [f; 0]`` (``J_a``: the contact frame Jacobian's actuated
    columns at the measured configuration): ``p`` [m] and ``v`` [m/s] the measured position
    and velocity of the foot's contact frame, ``p_c`` the contact's position, ``P`` the
    projection on the contact plane and ``u`` the foot's planned wrench bound
    (``Trajectory.wrench_bounds``) until the release (``u = 0``), when the hold ends. ``K``
    and ``D`` are those of a critically damped loop of natural frequency ``omega`` on the
    foot's operational-space inertia in the contact plane (the leg's own joints, at the
    start configuration): ``K = Lambda omega^2``, ``D = 2 Lambda omega``.

    Args:
        robot: robot profile.
        traj: the trajectory; its foot contacts loaded at its start and free at its end
            (``u`` from > 0 to 0) are held.
        omega: natural frequency [rad/s].
        M: joint-space inertia matrix (nv, nv) at the start configuration (CRBA).
        kinematics: the measured state's Pinocchio data, shared with the executor's other
            controllers (default: its own).

    Attributes:
        feet: ``(contact index, frame id, contact position, P, K, D)`` per released foot.
        u: planned wrench bounds, shape (N, k).
    """

    def __init__(
        self,
        robot: Robot,
        traj: Trajectory,
        omega: float,
        M: np.ndarray,
        kinematics: _Measured | None = None,
    ):
        m = robot.model
        self.model = m
        self.kinematics = kinematics if kinematics is not None else _Measured(m)
        self.feet = []
        self.u = np.zeros((len(traj.times), len(traj.contacts)))
        if traj.wrench_bounds is None:
            return
        self.u = np.clip(np.asarray(traj.wrench_bounds), 0.0, 1.0)
        data = self.kinematics.at(np.asarray(traj.q[0]))  # the start configuration
        for kc, ct in enumerate(traj.contacts):
            lb = robot.limb(ct.limb)
            if lb.kind != "foot" or not self.u[0, kc] > 0 >= self.u[-1, kc]:
                continue
            cols = lb.own_v.tolist()
            R = np.asarray(ct.rotation)
            J = pin.getFrameJacobian(m, data, lb.frame_id, pin.LOCAL_WORLD_ALIGNED)
            Jt = R[:, :2].T @ J[:3, cols]  # contact x, y
            lam = np.linalg.inv(Jt @ np.linalg.solve(M[np.ix_(cols, cols)], Jt.T))
            K = R[:, :2] @ (lam * omega**2) @ R[:, :2].T  # world axes, in the contact plane
            D = R[:, :2] @ (lam * 2.0 * omega) @ R[:, :2].T
            P = np.eye(3) - np.outer(ct.normal, ct.normal)
            self.feet.append((kc, lb.frame_id, np.asarray(ct.position), P, K, D))

    def torques(self, q: np.ndarray, v: np.ndarray, i: int) -> np.ndarray:
        """Joint torques [N m] (nu,) at the measured state ``q`` (nq,), ``v`` (nv,: base twist
        in the base's LOCAL frame, joint rates), sample ``i``."""
        m = self.model
        out = np.zeros(m.nv - 6)
        held = [f for f in self.feet if self.u[i, f[0]] > 0]
        if not held:
            return out
        d = self.kinematics.at(q, v)
        for kc, fid, p_c, P, K, D in held:
            vel = pin.getFrameVelocity(m, d, fid, pin.LOCAL_WORLD_ALIGNED).linear
            f = (1.0 - self.u[i, kc]) * P @ (K @ (p_c - d.oMf[fid].translation) - D @ vel)
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)
            out += J[:3, 6:].T @ f
        return out


def _quat_angle(R_a: np.ndarray, R_b: np.ndarray) -> float:
    return float(np.linalg.norm(pin.log3(R_a.T @ R_b)))


class Executor:
    """Runs trajectories of ``robot`` in a PyBullet copy of ``bodies``.

    Args:
        robot: robot profile.
        bodies: scene bodies.
        config: executor parameters.
    """

    def __init__(self, robot: Robot, bodies: Sequence = (), config: ExecutorConfig | None = None):
        self.robot = robot
        self.config = config or ExecutorConfig()
        self.world = PyBulletWorld(
            robot,
            bodies,
            timestep=self.config.timestep,
            sole_boxes=self.config.sole_boxes,
            exact_hulls=self.config.exact_hulls,
        )
        self.client = self.world.client
        self.rid = self.world.robot_id
        self._joints = list(self.world.joint_indices)
        self._qidx = np.array(self.world.q_indices)
        self._constraints: dict[str, int] = {}
        self._filtered: set[tuple[int, int]] = set()  # (robot link, body) pairs not colliding
        self.grasp_joint = p.JOINT_FIXED if self.config.grasp == "fixed" else p.JOINT_POINT2POINT
        c = self.client
        p.setJointMotorControlArray(
            self.rid, self._joints, p.VELOCITY_CONTROL, forces=[0.0] * len(self._joints),
            physicsClientId=c,
        )  # fmt: skip
        for bid in self.world.body_ids:
            p.changeDynamics(bid, -1, lateralFriction=1.0, physicsClientId=c)
        n = p.getNumJoints(self.rid, physicsClientId=c)
        self._parent = {i: p.getJointInfo(self.rid, i, physicsClientId=c)[16] for i in range(n)}

    # -- helpers ----------------------------------------------------------------------------
    def _link(self, name: str) -> int:
        return self.world.link_names.index(name) - 1

    def _subtree(self, link: int) -> list[int]:
        """``link`` and every PyBullet link below it."""
        out = [link]
        changed = True
        while changed:
            changed = False
            for i, par in self._parent.items():
                if par in out and i not in out:
                    out.append(i)
                    changed = True
        return out

    def _limb_links(self, limb: str) -> list[int]:
        """PyBullet links of the limb's distal part (as :data:`planner.collision.DISTAL_JOINTS`)."""
        lb = self.robot.limb(limb)
        first = lb.own_joints[-DISTAL_JOINTS[lb.kind]]
        return self._subtree(self._joints[self.robot.joint_index(first)])

    def contact_pose(self, limb: str) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position [m], rotation) of ``limb``'s contact frame in the simulation."""
        lb = self.robot.limb(limb)
        pos, R = self.world.link_pose(lb.parent_link)
        M = pin.SE3(R, pos) * lb.link_placement
        return M.translation.copy(), M.rotation.copy()

    def _state(self, velocity: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Pinocchio ``q`` (nq,) of the simulated robot, and its joint rates (nu,) or, with
        ``velocity``, its Pinocchio velocity (nv,: base twist in the base's LOCAL frame)."""
        js = p.getJointStates(self.rid, self._joints, physicsClientId=self.client)
        pos, R, v, w = self.world.base_state()
        q = np.empty(self.robot.model.nq)
        q[:3] = pos
        q[3:7] = pin.Quaternion(R).coeffs()
        q[self._qidx] = [s[0] for s in js]
        dq = np.array([s[1] for s in js])
        if not velocity:
            return q, dq
        return q, np.concatenate([R.T @ v, R.T @ w, dq])

    def _seat(self, q: np.ndarray, feet: Sequence[ContactState]) -> float:
        """Place the robot at ``q``, lifted out of the bodies its ``feet`` penetrate in PyBullet.

        Talos's foot hulls reach 0.4 mm below its sole frames (1.4 mm with Bullet's collision
        margin, ``ExecutorConfig.exact_hulls`` off), so a planned sole contact starts in
        penetration and the first step's impulse (measured at 1.4 mm: 576 and 931 N instead
        of 440 N per foot) pops the robot up. The robot is moved along the deepest point's
        contact normal by its depth; returns the depth [m].
        """
        c = self.client
        self.world.set_configuration(q)
        links = {li for ct in feet for li in self._limb_links(ct.limb)}
        deepest = None
        for bid in self.world.body_ids if links else ():
            for pt in p.getClosestPoints(self.rid, bid, 0.0, physicsClientId=c):
                if pt[3] in links and (deepest is None or pt[8] < deepest[8]):
                    deepest = pt
        if deepest is None or deepest[8] >= 0:
            return 0.0
        q = np.array(q, dtype=float)
        q[:3] -= deepest[8] * np.asarray(deepest[7])  # normal on the body, toward the robot
        self.world.set_configuration(q)
        return -float(deepest[8])

    def _attach(self, contact: ContactState) -> None:
        c = self.client
        lb = self.robot.limb(contact.limb)
        link = self._link(lb.parent_link)
        info = p.getDynamicsInfo(self.rid, link, physicsClientId=c)
        link_T_inertial = (info[3], info[4])
        inertial_T_link = p.invertTransform(*link_T_inertial)
        lp = lb.link_placement
        quat = pin.Quaternion(lp.rotation).coeffs().tolist()
        pos_i, orn_i = p.multiplyTransforms(*inertial_T_link, lp.translation.tolist(), quat)
        target_q = pin.Quaternion(np.asarray(contact.rotation)).coeffs().tolist()
        cid = p.createConstraint(
            self.rid, link, -1, -1, self.grasp_joint, [0, 0, 0], pos_i, contact.position.tolist(),
            parentFrameOrientation=orn_i, childFrameOrientation=target_q, physicsClientId=c,
        )  # fmt: skip
        f_max = contact.limits.f_max()
        p.changeConstraint(cid, maxForce=float(np.max(f_max[:3])), physicsClientId=c)
        self._ignore_grasped(contact)
        self._constraints[contact.limb] = cid

    def _ignore_grasped(self, contact: ContactState) -> None:
        """No collisions between the hand's distal links and the body it grasps (the fingers
        close around it; the planner ignores the same pairs near a contact point)."""
        c = self.client
        dists = [float(b.signed_distance(contact.position[None])[0][0]) for b in self.world.bodies]
        if not dists:
            return
        body = self.world.body_ids[int(np.argmin(dists))]
        for li in self._limb_links(contact.limb):
            if (li, body) not in self._filtered:
                p.setCollisionFilterPair(self.rid, body, li, -1, 0, physicsClientId=c)
                self._filtered.add((li, body))

    def _restore_collisions(self) -> None:
        for li, body in self._filtered:
            p.setCollisionFilterPair(self.rid, body, li, -1, 1, physicsClientId=self.client)
        self._filtered.clear()

    def _detach(self, limb: str) -> None:
        cid = self._constraints.pop(limb, None)
        if cid is not None:
            p.removeConstraint(cid, physicsClientId=self.client)

    def _set_foot_friction(self, contact: ContactState) -> None:
        """The foot's friction: ``mu_xy`` lateral and ``mu_z`` [m] torsional (module docstring)."""
        lim = contact.limits
        spin = lim.mu_z if self.config.torsional_friction else 0.0
        for li in self._limb_links(contact.limb):
            p.changeDynamics(
                self.rid, li, lateralFriction=lim.mu_xy, spinningFriction=spin,
                physicsClientId=self.client,
            )  # fmt: skip

    def _foot_wrench(self, contact: ContactState) -> np.ndarray:
        """Wrench [N, N m] of the environment on the foot, in the planned contact frame."""
        links = set(self._limb_links(contact.limb))
        pts = [
            pt
            for pt in p.getContactPoints(bodyA=self.rid, physicsClientId=self.client)
            if pt[3] in links
        ]
        if not pts:
            return np.zeros(6)
        # normal pt[7] on B, pointing from B to A (onto the robot); lateral forces pt[10], pt[12]
        arr = np.array([(*pt[5], *pt[7], pt[9], *pt[11], pt[10], *pt[13], pt[12]) for pt in pts])
        force = (
            arr[:, 3:6] * arr[:, 6:7] + arr[:, 7:10] * arr[:, 10:11] + arr[:, 11:14] * arr[:, 14:]
        )
        moment = np.cross(arr[:, :3] - contact.position, force).sum(axis=0)
        R = contact.rotation
        return np.concatenate([R.T @ force.sum(axis=0), R.T @ moment])

    def _hand_wrench(self, contact: ContactState) -> np.ndarray:
        cid = self._constraints.get(contact.limb)
        if cid is None:
            return np.zeros(6)
        w = np.zeros(6)
        state = np.array(p.getConstraintState(cid, physicsClientId=self.client))
        w[: len(state)] = state
        # on the robot's link: the force in world axes, the moment about the contact point in
        # the constraint's frame, the planned contact frame (measured: hanging by one hand,
        # the moment is R^T (c - p) x m g; rotating it by R^T again, as before, gave
        # (317, 290, -37) N m instead of (-346, -231, -109) N m)
        return np.concatenate([contact.rotation.T @ w[:3], w[3:6]])

    def render(self, width: int = 320, height: int = 240, camera: Camera | None = None):
        """RGB frame (uint8, (height, width, 3)) of the current simulation state."""
        return self.world.render(width, height, camera)

    def close(self) -> None:
        """Disconnect the physics client."""
        self.world.close()

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- execution --------------------------------------------------------------------------
    def execute(self, traj: Trajectory, *, slip_limit: float = 0.02) -> ExecutionReport:
        """Run ``traj`` from its first configuration and report (module docstring).

        Args:
            traj: the timed trajectory.
            slip_limit: largest slip [m] of a contact still counted as a success.
        """
        cfg = self.config
        robot, c = self.robot, self.client
        if traj.q.shape[1] != robot.model.nq:
            raise InvalidInput("traj", traj.q.shape, "configuration size does not match robot")
        t_wall = time.perf_counter()
        for limb in list(self._constraints):
            self._detach(limb)
        self._restore_collisions()
        contacts = list(traj.contacts)
        self._seat(traj.q[0], [ct for ct in contacts if robot.limb(ct.limb).kind == "foot"])
        for ct in contacts:
            if robot.limb(ct.limb).kind == "hand":
                self._attach(ct)
            else:
                self._set_foot_friction(ct)
        if traj.swing_target is not None and robot.limb(traj.swing_limb).kind == "foot":
            self._set_foot_friction(traj.swing_target)
        M = pin.crba(robot.model, robot.model.createData(), np.asarray(traj.q[0]))
        inertia = np.diag(M)[6:]
        kp = inertia * cfg.omega**2
        kd = 2.0 * inertia * cfg.omega
        tau_max = instantaneous_robot(robot).tau_max  # the motors: tau_max / 0.7 (connector)
        balance = None
        tau_ff = np.nan_to_num(traj.tau) if cfg.feedforward else np.zeros_like(traj.tau)
        if cfg.feedforward:  # the URDF's viscous joint damping, which PyBullet simulates
            tau_ff = tau_ff + robot.model.damping[6:] * np.asarray(traj.dq[:, 6:])
        if cfg.balance_omega > 0:
            headroom = tau_max - np.abs(tau_ff) if cfg.balance_headroom else None
            balance = ComBalance(
                robot, traj, cfg.balance_omega, hands=cfg.balance_hands, headroom=headroom
            )
        measured = _Measured(robot.model)  # one kinematics update per step for all below
        hold = None
        if cfg.foot_hold > 0 and balance is not None:  # needs the measured state
            hold = FootHold(
                robot, traj, cfg.foot_hold, M, cfg.foot_hold_deadband, kinematics=measured
            )
        release = None
        if cfg.release_hold > 0 and balance is not None:  # needs the measured state
            release = ReleaseHold(robot, traj, cfg.release_hold, M, kinematics=measured)
        dt = cfg.timestep
        sustained = AverageLimiter(robot.tau_max, traj.start.tau, dt)
        n_settle = round(cfg.settle / dt)
        n_motion = round(traj.duration / dt)
        n_after = round(cfg.hold_after / dt)
        base_link = self.world.link_names[0]
        keys = ("t", "tau", "w", "slip", "sep", "base", "tilt", "brlv")
        rec: dict[str, list] = {k: [] for k in keys}
        bounds = None if traj.wrench_bounds is None else np.asarray(traj.wrench_bounds)
        early: list[str] = []  # feet off their contact while still planned to carry load
        frames = []
        camera = cfg.camera
        fall, lost, reason = False, [], ""
        limbs = [ct.limb for ct in contacts]
        # a released contact whose load ends before the motion does (its limb lifts off, see
        # planner.connector.connect) is free from then on: its slip no longer counts
        free_from = np.full(len(contacts), np.inf)
        if traj.wrench_bounds is not None:
            for k in range(len(contacts)):
                u = np.asarray(traj.wrench_bounds)[:, k]
                zero = np.flatnonzero(u <= 0.0)
                if u[0] > 0 and len(zero) and zero[0] < len(traj.times) - 1:  # loaded first
                    free_from[k] = traj.times[zero[0]]
        data_q = traj.q
        qa_ref_all = data_q[:, self._qidx]
        dqa_ref_all = traj.dq[:, 6:]
        landed = False
        landing = np.nan  # swing limb's distance from its target at the end of the motion
        closing = traj.swing_target is not None and robot.limb(traj.swing_limb).kind == "hand"
        swing_foot = traj.swing_target is not None and not closing
        servo = (
            _SwingServo(robot, traj, cfg, kinematics=measured)
            if (closing and cfg.hand_servo) or (swing_foot and cfg.foot_servo)
            else None
        )
        for step in range(-n_settle, n_motion + n_after + 1):
            t = step * dt
            tc = min(max(t, 0.0), traj.duration)
            x = tc / traj.dt
            i0 = min(int(np.floor(x)), len(traj.times) - 2)
            a = x - i0
            near = i0 if a < 0.5 else i0 + 1  # the nearest trajectory sample
            qa_ref = (1 - a) * qa_ref_all[i0] + a * qa_ref_all[i0 + 1]
            dqa_ref = (1 - a) * dqa_ref_all[i0] + a * dqa_ref_all[i0 + 1]
            ff = (1 - a) * tau_ff[i0] + a * tau_ff[i0 + 1]
            if balance is None:
                js = p.getJointStates(self.rid, self._joints, physicsClientId=c)
                qa = np.array([s[0] for s in js])
                dqa = np.array([s[1] for s in js])
            else:
                q, v = self._state(velocity=True)
                qa, dqa = q[self._qidx], v[6:]
            if servo is not None and balance is not None and not landed:
                qa_ref = qa_ref + servo.correction(q, near, v)
            tau = ff + kp * (qa_ref - qa) + kd * (dqa_ref - dqa)
            if balance is not None:
                tau += balance.torques(q, v, near)
            if hold is not None:
                tau += hold.torques(q, v, near)
            if release is not None:
                tau += release.torques(q, v, near)
            tau = np.clip(tau, -tau_max, tau_max)
            tau = sustained.apply(tau, tau_max if cfg.average_limit else None)
            p.setJointMotorControlArray(
                self.rid, self._joints, p.TORQUE_CONTROL, forces=tau.tolist(), physicsClientId=c
            )
            p.stepSimulation(physicsClientId=c)
            if not landed and step >= n_motion and traj.swing_target is not None:
                pos, _ = self.contact_pose(traj.swing_limb)
                landing = float(np.linalg.norm(pos - traj.swing_target.position))
                if robot.limb(traj.swing_limb).kind == "hand" and landing < cfg.grasp_slip:
                    self._attach(traj.swing_target)
                landed = True
            if step % cfg.record_every and step != n_motion + n_after:
                continue
            if closing:
                hand, _ = self.contact_pose(traj.swing_limb)
                if np.linalg.norm(hand - traj.swing_target.position) < cfg.grasp_approach:
                    self._ignore_grasped(traj.swing_target)
                    closing = False
            pos, R = self.world.link_pose(base_link)
            q_base_ref = (1 - a) * data_q[i0, :3] + a * data_q[i0 + 1, :3]
            R_base_ref = pin.Quaternion(data_q[near, 3:7]).matrix()
            tilt = _quat_angle(R, R_base_ref)
            slip, sep, wr = [], [], []
            for kc, (ct, t_free) in enumerate(zip(contacts, free_from, strict=True)):
                hand = robot.limb(ct.limb).kind == "hand"
                if t > t_free:
                    if hand:
                        self._detach(ct.limb)
                    slip.append(np.nan)
                    sep.append(np.nan)
                    wr.append(np.zeros(6))
                    continue
                cp, _ = self.contact_pose(ct.limb)
                off = cp - ct.position
                if hand:  # a grasp's drift, in any direction
                    slip.append(float(np.linalg.norm(off)))
                    sep.append(0.0)
                else:  # a foot: sliding in the contact plane; off it along the normal
                    gap = float(off @ ct.normal)
                    slip.append(float(np.linalg.norm(off - gap * ct.normal)))
                    sep.append(gap)
                    u = 1.0 if bounds is None else float(bounds[near, kc])
                    if gap > slip_limit and u > cfg.early_lift_load and ct.limb not in early:
                        early.append(ct.limb)
                wr.append(self._hand_wrench(ct) if hand else self._foot_wrench(ct))
                if hand and ct.limb in self._constraints and slip[-1] > cfg.grasp_slip:
                    self._detach(ct.limb)
                    lost.append(ct.limb)
            brlv = compute_brlv(robot, tau, contacts, np.array(wr)).max_abs
            rec["t"].append(t)
            rec["tau"].append(tau)
            rec["w"].append(wr)
            rec["slip"].append(slip)
            rec["sep"].append(sep)
            rec["base"].append(pos)
            rec["tilt"].append(tilt)
            rec["brlv"].append(brlv)
            if frames is not None and cfg.frame_every and step % cfg.frame_every == 0:
                if camera is None:
                    camera = self.world.default_camera()
                frames.append(self.render(*cfg.frame_size, camera))
            if q_base_ref[2] - pos[2] > cfg.fall_height or tilt > cfg.fall_tilt:
                fall = True
                reason = f"fall at t = {t:.2f} s (base drop {q_base_ref[2] - pos[2]:.3f} m, "
                reason += f"tilt {tilt:.2f} rad)"
                break
        wall = time.perf_counter() - t_wall
        tau_arr = np.array(rec["tau"])
        slip_arr = np.array(rec["slip"]).reshape(len(rec["t"]), len(contacts))
        sep_arr = np.array(rec["sep"]).reshape(len(rec["t"]), len(contacts))
        ratio = np.abs(tau_arr) / tau_max
        max_slip = {lb: float(np.nanmax(slip_arr[:, k], initial=0.0)) for k, lb in enumerate(limbs)}
        slipped = [lb for lb, s in max_slip.items() if s > slip_limit]
        missed = None
        if traj.swing_target is not None and not fall:
            hand = robot.limb(traj.swing_limb).kind == "hand"
            if not landing < (cfg.grasp_slip if hand else slip_limit):
                missed = f"{'grasp not made' if hand else 'landing missed'}: {traj.swing_limb} "
                missed += f"{landing * 1e3:.0f} mm from its target"
        success = not fall and not lost and not slipped and not early and missed is None
        if not reason:
            if missed:
                reason = missed
            elif lost:
                reason = f"lost grasp: {', '.join(sorted(set(lost)))}"
            elif slipped:
                reason = f"slip above {slip_limit * 1e3:.0f} mm: {', '.join(slipped)}"
            elif early:
                reason = f"lifted off while loaded: {', '.join(early)}"
            else:
                reason = "ok"
        arrays = [
            np.array(rec["t"]),
            tau_arr,
            np.array(rec["w"]).reshape(len(rec["t"]), len(contacts), 6),
            slip_arr,
            sep_arr,
            np.array(rec["base"]),
            np.array(rec["tilt"]),
            np.array(rec["brlv"]),
        ]
        for arr in arrays:
            arr.setflags(write=False)
        return ExecutionReport(
            success=success,
            reason=reason,
            fall=fall,
            lost_grasp=tuple(sorted(set(lost))),
            max_slip=max_slip,
            landing_error=landing,
            peak_tau_ratio=float(ratio.max()),
            peak_average_ratio=sustained.peak_ratio,
            saturation=float(np.mean(np.any(ratio >= 1.0 - 1e-9, axis=1))),
            peak_brlv=float(np.max(arrays[-1])),
            sim_time=(len(range(-n_settle, n_motion + n_after + 1))) * dt,
            wall_time=wall,
            times=arrays[0],
            tau=arrays[1],
            wrenches=arrays[2],
            slip=arrays[3],
            separation=arrays[4],
            max_separation={
                lb: float(np.nanmax(sep_arr[:, k], initial=0.0))
                for k, lb in enumerate(limbs)
                if robot.limb(lb).kind == "foot"
            },
            base_position=arrays[5],
            base_tilt=arrays[6],
            brlv_max=arrays[7],
            contact_limbs=tuple(limbs),
            frames=tuple(frames),
        )


class AverageLimiter:
    """The sustained torque limit of the motors: the trailing mean of each joint's applied
    torque over ``window`` [s] kept within ``tau_max`` [N m] (``ExecutorConfig.
    average_limit``), the definition of :func:`planner.connector.moving_average`, sampled at
    every physics step.

    Of the torques ``tau_k`` asked at step ``k`` (within the instantaneous limit
    ``tau_inst``), each joint gets the one nearest within ``|S + tau_k| <= N tau_max``, ``S``
    the sum of the ``N - 1`` previous applied torques, ``N = window / dt``. Before the first
    step the joints are taken to have held ``tau_start`` for the whole window (the start key
    pose's static torques: the plan's distribution, within ``tau_max`` for a BRLV-feasible
    pose). The interval meets ``[-tau_inst, tau_inst]`` whenever the previous window's mean
    was within ``tau_max`` (then ``|S| <= N tau_max + tau_inst``); after a window above it
    (a ``tau_start`` above ``tau_max``) the joint gets the instantaneous limit's end nearest
    to it.

    Args:
        tau_max: sustained limit per joint [N m], (nu,).
        tau_start: torques [N m] held before the first step, (nu,).
        dt: physics step [s].
        window: averaging window [s].
    """

    def __init__(
        self,
        tau_max: np.ndarray,
        tau_start: np.ndarray,
        dt: float,
        window: float = AVERAGE_WINDOW,
    ):
        self.n = max(1, round(window / dt))
        self._bound = self.n * np.asarray(tau_max, dtype=float)  # the window's sum limit
        self._ring = np.tile(np.asarray(tau_start, dtype=float), (self.n, 1))
        self._sum = self._ring.sum(axis=0)
        self._k = 0
        self.peak_ratio = float(np.max(np.abs(self._sum) / self._bound))

    def apply(self, tau: np.ndarray, tau_inst: np.ndarray | None) -> np.ndarray:
        """The torques [N m] to apply at this step, recorded in the window (``peak_ratio``
        updated with the new window's mean): ``tau`` unchanged when ``tau_inst`` is ``None``;
        otherwise the nearest torques within the average limit, and within the instantaneous
        limit ``tau_inst`` [N m] (nearest to the average limit where the two do not meet:
        only after a window above ``tau_max``)."""
        rest = self._sum - self._ring[self._k]  # the N - 1 previous torques
        if tau_inst is not None:
            bound = self._bound
            tau = np.minimum(np.maximum(tau, -bound - rest), bound - rest)
            tau = np.clip(tau, -tau_inst, tau_inst)
        self._sum = rest + tau
        self._ring[self._k] = tau
        self._k = (self._k + 1) % self.n
        ratio = float(np.max(np.abs(self._sum) / self._bound))
        self.peak_ratio = max(self.peak_ratio, ratio)
        return tau


class _SwingServo:
    """Joint-target corrections that keep a swinging limb on its planned world pose, through
    the limb's own joints (``ExecutorConfig.hand_servo``, ``foot_servo``); a hand's with
    integral action (``ExecutorConfig.hand_servo_integral_time``; :attr:`integral` [rad],
    the limb's joints)."""

    def __init__(
        self,
        robot: Robot,
        traj: Trajectory,
        cfg: ExecutorConfig,
        kinematics: _Measured | None = None,
    ):
        m = robot.model
        lb = robot.limb(traj.swing_limb)
        self.model = m
        self.kinematics = kinematics if kinematics is not None else _Measured(m)
        self.fid = lb.frame_id
        self.cols = np.array(lb.own_v)  # velocity indices
        self.n = robot.nu  # the actuated vector: velocity coordinates 6.. (as kp, tau_max)
        self.damping = float(cfg.hand_servo_damping)
        T = cfg.hand_servo_integral_time if lb.kind == "hand" else 0.0
        self.rate = cfg.timestep / T if T > 0 else 0.0  # integral gain per physics step
        self.integral = np.zeros(len(self.cols))
        ref = m.createData()
        self.targets = []
        for qk in traj.q:  # the planned contact frame at every sample [m], world
            pin.framesForwardKinematics(m, ref, np.asarray(qk))
            self.targets.append(ref.oMf[self.fid].copy())

    def correction(self, q: np.ndarray, k: int, v: np.ndarray | None = None) -> np.ndarray:
        """Correction [rad] of the actuated joint targets at measured ``q`` (nq,), sample ``k``
        (``v``: the measured velocity (nv,), for the shared :class:`_Measured` data only)."""
        m, d = self.model, self.kinematics.at(q, v)
        cur, ref = d.oMf[self.fid], self.targets[k]
        e = np.concatenate(
            [ref.translation - cur.translation, pin.log3(ref.rotation @ cur.rotation.T)]
        )
        J = pin.getFrameJacobian(m, d, self.fid, pin.LOCAL_WORLD_ALIGNED)[:, self.cols]
        dq = J.T @ np.linalg.solve(J @ J.T + self.damping * np.eye(6), e)
        out = np.zeros(self.n)
        out[self.cols - 6] = dq + self.integral
        if self.rate > 0:
            self.integral = self.integral + self.rate * dq
        return out


def execute(
    robot: Robot,
    traj: Trajectory,
    bodies: Sequence = (),
    config: ExecutorConfig | None = None,
    *,
    slip_limit: float = 0.02,
) -> ExecutionReport:
    """Run ``traj`` in a fresh PyBullet world of ``bodies`` (see :class:`Executor`)."""
    with Executor(robot, bodies, config) as ex:
        return ex.execute(traj, slip_limit=slip_limit)


def write_gif(frames: Sequence[np.ndarray], path: str | Path, fps: float = 20.0) -> Path:
    """Write RGB frames (uint8, (H, W, 3)) as an animated GIF at ``fps`` frames per second."""
    import imageio.v2 as imageio

    if not frames:
        raise InvalidInput("frames", len(frames), "no frames to write")
    path = Path(path)
    imageio.mimsave(path, [np.asarray(f) for f in frames], duration=1.0 / fps, loop=0)
    return path


__all__ = [
    "FOOT_HOLD_OMEGA",
    "AverageLimiter",
    "ComBalance",
    "ExecutionReport",
    "Executor",
    "ExecutorConfig",
    "FootHold",
    "ReleaseHold",
    "execute",
    "write_gif",
]
