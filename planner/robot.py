"""Robot profiles: a Pinocchio model with named limbs, contact frames and torque limits.

Robot models come from the PyPI package ``example-robot-data`` (data only, installed under the
cmeel prefix ``share/example-robot-data/robots``). Two profiles are defined:

* ``talos``: PAL Robotics' TALOS, ``talos_data/robots/talos_reduced.urdf`` (90.3 kg), the
  default, a life-size humanoid like the paper's HRP-2;
* ``g1``: Unitree G1, ``g1_description/urdf/g1_29dof_rev_1_0.urdf`` (33.3 kg).

Each limb (``left_hand``, ``right_hand``, ``left_foot``, ``right_foot``) has a *contact frame*
added to the model as an operational frame named ``contact_<limb>``: its origin is the contact
point and its z axis points out of the limb's contact surface into the limb (for a foot, up
out of the sole; for a hand, from the grasp point back toward the wrist). A contact is made by
aligning this frame with a candidate's contact frame, whose z axis is the surface normal.

Joint torque limits are ``tau_max = effort(URDF) * torque_scale`` [N m] per actuated joint, in
Pinocchio's order of the actuated velocity coordinates (``model.idx_vs`` minus the free flyer).
"""

from __future__ import annotations

import itertools
import sysconfig
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from planner.exceptions import FrameNotFound, InvalidInput, LimbNotFound, RobotNotFound

LIMBS = ("right_hand", "left_hand", "right_foot", "left_foot")
"""Limb names, in the paper's (and authors') order: right arm, left arm, right leg, left leg."""

GRAVITY = 9.81
"""Standard gravity [m s^-2] used by every model (Pinocchio's default is 9.81)."""


def robots_dir() -> Path:
    """Folder of example-robot-data's robots, under the cmeel prefix of this environment."""
    candidates = [
        Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix/share/example-robot-data/robots",
        Path(sysconfig.get_paths()["platlib"]) / "cmeel.prefix/share/example-robot-data/robots",
    ]
    for c in candidates:
        if c.is_dir():
            return c
    raise FileNotFoundError(
        "example-robot-data is not installed (looked in "
        + ", ".join(map(str, candidates))
        + "); run `pip install example-robot-data`"
    )


def share_dir() -> Path:
    """The ``share`` folder that resolves the URDFs' ``package://`` mesh paths."""
    return robots_dir().parent.parent


@dataclass(frozen=True)
class LimbSpec:
    """Static description of a limb in a profile (before the model is loaded)."""

    name: str
    kind: str  # "hand" or "foot"
    parent_link: str  # URDF link carrying the contact frame
    translation: tuple[float, float, float]  # contact frame origin in the link frame [m]
    rotation: tuple[tuple[float, float, float], ...]  # link_R_contact, given row by row
    root_joint: str  # first joint of the limb's own branch (shoulder or hip)
    patch: tuple[float, float]  # half sizes of the contact patch (x, y) [m]


@dataclass(frozen=True)
class RobotSpec:
    """Static description of a robot profile."""

    name: str
    urdf: str  # relative to robots_dir()
    srdf: str | None
    reference_posture: str | None  # SRDF group state, or None to build one
    limbs: tuple[LimbSpec, ...]
    locked_joints: tuple[str, ...]  # joints kept at their reference value by the IK
    posture_overrides: tuple[tuple[str, float], ...] = ()


_I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
# G1 hand: contact z = -x of the wrist yaw link (back toward the forearm), x = link z.
_G1_HAND_R = ((0.0, 0.0, -1.0), (0.0, 1.0, 0.0), (1.0, 0.0, 0.0))

PROFILES: dict[str, RobotSpec] = {
    "talos": RobotSpec(
        name="talos",
        urdf="talos_data/robots/talos_reduced.urdf",
        srdf="talos_data/srdf/talos.srdf",
        reference_posture="half_sitting",
        limbs=(
            # Grasp point between the fingers, 10 cm along the gripper's approach axis (-z of
            # gripper_*_base_link); the fingers close along y, so a bar lies along contact x.
            LimbSpec(
                "right_hand",
                "hand",
                "gripper_right_base_link",
                (0.0, 0.0, -0.10),
                _I3,
                "arm_right_1_joint",
                (0.03, 0.03),
            ),
            LimbSpec(
                "left_hand",
                "hand",
                "gripper_left_base_link",
                (0.0, 0.0, -0.10),
                _I3,
                "arm_left_1_joint",
                (0.03, 0.03),
            ),
            LimbSpec(
                "right_foot",
                "foot",
                "right_sole_link",
                (0.0, 0.0, 0.0),
                _I3,
                "leg_right_1_joint",
                (0.105, 0.065),
            ),
            LimbSpec(
                "left_foot",
                "foot",
                "left_sole_link",
                (0.0, 0.0, 0.0),
                _I3,
                "leg_left_1_joint",
                (0.105, 0.065),
            ),
        ),
        locked_joints=("gripper_left_joint", "gripper_right_joint", "head_1_joint", "head_2_joint"),
    ),
    "g1": RobotSpec(
        name="g1",
        urdf="g1_description/urdf/g1_29dof_rev_1_0.urdf",
        srdf=None,
        reference_posture=None,
        limbs=(
            LimbSpec(
                "right_hand",
                "hand",
                "right_wrist_yaw_link",
                (0.06, -0.003, 0.0),
                _G1_HAND_R,
                "right_shoulder_pitch_joint",
                (0.02, 0.02),
            ),
            LimbSpec(
                "left_hand",
                "hand",
                "left_wrist_yaw_link",
                (0.06, 0.003, 0.0),
                _G1_HAND_R,
                "left_shoulder_pitch_joint",
                (0.02, 0.02),
            ),
            LimbSpec(
                "right_foot",
                "foot",
                "right_ankle_roll_link",
                (0.035, 0.0, -0.035),
                _I3,
                "right_hip_pitch_joint",
                (0.085, 0.03),
            ),
            LimbSpec(
                "left_foot",
                "foot",
                "left_ankle_roll_link",
                (0.035, 0.0, -0.035),
                _I3,
                "left_hip_pitch_joint",
                (0.085, 0.03),
            ),
        ),
        locked_joints=(),
        posture_overrides=(
            ("left_hip_pitch_joint", -0.3),
            ("left_knee_joint", 0.6),
            ("left_ankle_pitch_joint", -0.3),
            ("right_hip_pitch_joint", -0.3),
            ("right_knee_joint", 0.6),
            ("right_ankle_pitch_joint", -0.3),
            ("left_elbow_joint", 0.6),
            ("right_elbow_joint", 0.6),
            ("left_shoulder_roll_joint", 0.2),
            ("right_shoulder_roll_joint", -0.2),
        ),
    ),
}


@dataclass(frozen=True)
class Limb:
    """A limb of a loaded robot.

    Attributes:
        name: limb name (one of :data:`LIMBS`).
        kind: ``"hand"`` or ``"foot"``.
        frame: name of its contact frame in the Pinocchio model (``contact_<name>``).
        frame_id: Pinocchio frame index of the contact frame.
        parent_link: URDF link carrying the contact frame.
        placement: contact frame in the parent joint's frame (``jointMcontact``).
        link_placement: contact frame in the parent link's frame (``linkMcontact``).
        joints: names of the joints from the root (excluding the free flyer) to the limb,
            i.e. the joints whose torques the limb's contact loads (the BRLV chain).
        tau_indices: indices of ``joints`` in the actuated torque vector, shape (n,).
        own_joints: joints of the limb's own branch (from the shoulder or hip down).
        own_v: their velocity indices in the model (``idx_v``, free flyer first), shape (n,).
        patch: half sizes (x, y) of its contact surface [m].
        length: reach from the limb's first joint to its contact frame [m] (sum of the
            segment lengths along the chain, an upper bound on the reach).
    """

    name: str
    kind: str
    frame: str
    frame_id: int
    parent_link: str
    placement: pin.SE3
    link_placement: pin.SE3
    joints: tuple[str, ...]
    tau_indices: np.ndarray
    own_joints: tuple[str, ...]
    own_v: np.ndarray
    patch: tuple[float, float]
    length: float

    def __repr__(self) -> str:
        return f"Limb({self.name!r}, frame={self.frame!r}, {len(self.joints)} joints)"


class Robot:
    """A loaded robot profile.

    Attributes:
        name: profile name.
        model: Pinocchio model with a free-flyer root and the limbs' contact frames.
        urdf_path: absolute path of the URDF.
        urdf_relpath: path of the URDF relative to example-robot-data's ``robots/`` folder.
        torque_scale: factor applied to the URDF efforts.
        tau_max: torque limits [N m] of the actuated joints, shape (nv - 6,), read-only.
        joint_names: names of the actuated joints in Pinocchio's order.
        mass: total mass [kg].
        q_reference: reference configuration (Talos: SRDF half-sitting), feet on z = 0.
        data: a scratch Pinocchio data that functions use when not given one (creating one
            costs ~0.3 ms for Talos); not thread-safe: give each thread its own.
        locked: boolean mask over actuated joints the IK keeps at ``q_reference``.
    """

    def __init__(self, spec: RobotSpec, torque_scale: float):
        self.spec = spec
        self.name = spec.name
        self.urdf_relpath = spec.urdf
        self.urdf_path = robots_dir() / spec.urdf
        self.package_dirs = [str(share_dir())]
        self.torque_scale = float(torque_scale)
        model = pin.buildModelFromUrdf(str(self.urdf_path), pin.JointModelFreeFlyer())
        model.gravity = pin.Motion(np.array([0, 0, -GRAVITY, 0, 0, 0]))
        self.joint_names = tuple(model.names[j] for j in range(2, model.njoints))
        if any(model.joints[j].nv != 1 for j in range(2, model.njoints)):
            raise InvalidInput("urdf", spec.urdf, "only 1-DoF actuated joints are supported")
        self._limbs: dict[str, Limb] = {}
        for ls in spec.limbs:
            if not model.existFrame(ls.parent_link):
                raise FrameNotFound(ls.parent_link, [f.name for f in model.frames])
            parent = model.frames[model.getFrameId(ls.parent_link)]
            link_M_contact = pin.SE3(np.array(ls.rotation, dtype=float), np.array(ls.translation))
            frame = pin.Frame(
                f"contact_{ls.name}",
                parent.parentJoint,
                parent.parentFrame if hasattr(parent, "parentFrame") else 0,
                parent.placement * link_M_contact,
                pin.FrameType.OP_FRAME,
            )
            model.addFrame(frame)
        self.model = model
        self.data = model.createData()
        self.tau_max = np.array(model.effortLimit[6:], dtype=float) * self.torque_scale
        self.tau_max.setflags(write=False)
        if np.any(self.tau_max <= 0):
            bad = [n for n, t in zip(self.joint_names, self.tau_max, strict=True) if t <= 0]
            raise InvalidInput("tau_max", bad, "every actuated joint needs a positive effort")
        self.mass = float(pin.computeTotalMass(model))
        for ls in spec.limbs:
            self._limbs[ls.name] = self._make_limb(ls)
        self.locked = np.array([n in spec.locked_joints for n in self.joint_names])
        self.locked.setflags(write=False)
        self.q_reference = self._reference_configuration()
        self.q_reference.setflags(write=False)

    # -- construction helpers -------------------------------------------------------------
    def _make_limb(self, ls: LimbSpec) -> Limb:
        m = self.model
        fid = m.getFrameId(f"contact_{ls.name}")
        jid = m.frames[fid].parentJoint
        chain = [m.names[j] for j in m.supports[jid] if j > 1]
        if ls.root_joint not in chain:
            raise FrameNotFound(ls.root_joint, chain)
        own = tuple(chain[chain.index(ls.root_joint) :])
        idx = np.array([self.joint_names.index(n) for n in chain], dtype=int)
        idx.setflags(write=False)
        own_v = np.array([m.joints[m.getJointId(n)].idx_v for n in own], dtype=int)
        own_v.setflags(write=False)
        # segment lengths from the limb's root joint to the contact frame, in the neutral pose
        d = m.createData()
        pin.framesForwardKinematics(m, d, pin.neutral(m))
        points = [d.oMi[m.getJointId(n)].translation for n in own] + [d.oMf[fid].translation]
        length = float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(points)))
        return Limb(
            name=ls.name,
            kind=ls.kind,
            frame=f"contact_{ls.name}",
            frame_id=fid,
            parent_link=ls.parent_link,
            placement=m.frames[fid].placement.copy(),
            link_placement=pin.SE3(np.array(ls.rotation, dtype=float), np.array(ls.translation)),
            joints=tuple(chain),
            tau_indices=idx,
            own_joints=own,
            own_v=own_v,
            patch=ls.patch,
            length=length,
        )

    def _reference_configuration(self) -> np.ndarray:
        m = self.model
        if self.spec.srdf and self.spec.reference_posture:
            pin.loadReferenceConfigurations(m, str(robots_dir() / self.spec.srdf), False)
            q = np.array(m.referenceConfigurations[self.spec.reference_posture], dtype=float)
        else:
            q = pin.neutral(m)
        for name, value in self.spec.posture_overrides:
            q[m.joints[m.getJointId(name)].idx_q] = value
        # put the soles on z = 0
        pin.framesForwardKinematics(m, self.data, q)
        z = min(self.data.oMf[self.limb(n).frame_id].translation[2] for n in self.feet)
        q[2] -= z
        return q

    # -- accessors -------------------------------------------------------------------------
    @property
    def limbs(self) -> dict[str, Limb]:
        """Limbs by name (a copy)."""
        return dict(self._limbs)

    @property
    def hands(self) -> tuple[str, ...]:
        return tuple(n for n, lb in self._limbs.items() if lb.kind == "hand")

    @property
    def feet(self) -> tuple[str, ...]:
        return tuple(n for n, lb in self._limbs.items() if lb.kind == "foot")

    @property
    def nu(self) -> int:
        """Number of actuated joints."""
        return self.model.nv - 6

    def limb(self, name: str) -> Limb:
        """The limb called ``name``; ``LimbNotFound`` lists the valid names otherwise."""
        try:
            return self._limbs[name]
        except KeyError:
            raise LimbNotFound(name, self._limbs) from None

    def frame_id(self, name: str) -> int:
        """Pinocchio index of frame ``name``; ``FrameNotFound`` lists the valid names."""
        if not self.model.existFrame(name):
            raise FrameNotFound(name, [f.name for f in self.model.frames])
        return self.model.getFrameId(name)

    def joint_index(self, name: str) -> int:
        """Index of actuated joint ``name`` in torque vectors."""
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise FrameNotFound(name, self.joint_names) from None

    def unloaded_joints(self, limbs, *, locked: bool = False) -> np.ndarray:
        """Velocity indices (>= 6) of the actuated joints on none of ``limbs``' chains
        (:attr:`Limb.joints`, i.e. whose subtree holds none of these limbs' contact frames):
        with only ``limbs`` in contact, such a joint's static torque is its gravity torque.
        The locked joints (:attr:`locked`) only with ``locked``."""
        busy = set()
        for name in limbs:
            busy.update(self.limb(name).joints)
        return np.array(
            [
                6 + i
                for i, n in enumerate(self.joint_names)
                if n not in busy and (locked or not self.locked[i])
            ],
            dtype=int,
        )

    def check_configuration(self, q: np.ndarray, field: str = "q") -> np.ndarray:
        """Return ``q`` as a float array after checking its size and finiteness."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,):
            raise InvalidInput(field, q.shape, f"expected shape ({self.model.nq},)")
        if not np.all(np.isfinite(q)):
            raise InvalidInput(field, q.tolist(), "must be finite (no NaN or inf)")
        return q

    def __repr__(self) -> str:
        return (
            f"Robot({self.name!r}, mass={self.mass:.2f} kg, {self.nu} actuated joints, "
            f"torque_scale={self.torque_scale})"
        )


def available_robots() -> tuple[str, ...]:
    """Names of the robot profiles."""
    return tuple(PROFILES)


@cache
def _load_cached(name: str, torque_scale: float) -> Robot:
    return Robot(PROFILES[name], torque_scale)


def load_robot(name: str = "talos", torque_scale: float = 0.4) -> Robot:
    """Load robot profile ``name`` with joint torque limits ``effort * torque_scale`` [N m].

    Profiles are cached per ``(name, torque_scale)``; treat the returned object as read-only.

    Raises:
        RobotNotFound: ``name`` is not a profile (the message lists them).
        InvalidInput: ``torque_scale`` is not a positive finite number.
    """
    if name not in PROFILES:
        raise RobotNotFound(name, PROFILES)
    try:
        s = float(torque_scale)
    except (TypeError, ValueError):
        raise InvalidInput("torque_scale", torque_scale, "must be a number") from None
    if not np.isfinite(s) or s <= 0:
        raise InvalidInput("torque_scale", torque_scale, "must be positive and finite")
    return _load_cached(name, s)
