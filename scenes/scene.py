"""Scene data: environment bodies, contact-state candidates and named stances.

A :class:`Scene` is plain data (no planning logic): the rigid bodies the robot must not
penetrate (:class:`planner.geometry.Box`, :class:`planner.geometry.Cylinder`), the contact-state
candidates on their surfaces (:class:`Candidate`, the paper's "feasible set of contact states",
Section II-B), named stances (limb -> candidate), the target direction and goal of the climb,
and the paper's planner parameters for the scene.

Frames and units: world frame, z up, positions in [m]. The robot starts standing at the origin
facing +x. A candidate's contact frame has its z axis along the surface normal, pointing out of
the body into the robot; for feet contact x points along the foot's forward direction, for a
grasp on a bar contact x lies along the bar axis.

TFM limits carry the paper's literal ``F_cst`` (500 N for feet, 50 N for hands); scaling it by
the robot mass is the planner's job (:func:`planner.contact.scale_f_cst`). Because ``F_cst``
differs between hands and feet, a candidate serves limbs of one kind only.
"""

from __future__ import annotations

import difflib
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from planner.contact import TFMLimits
from planner.exceptions import InvalidInput, LimbNotFound, SceneError
from planner.geometry import Body, Box, Cylinder, _readonly, check_rotation
from planner.robot import LIMBS
from scenes._parse import Reader

#: Tag and version written at the top of every scene file.
FORMAT = "brlv-scene"
FORMAT_VERSION = 1
#: Largest distance [m] of a candidate from its body's surface accepted by :meth:`Scene.validate`.
SURFACE_TOL = 1e-6
#: Largest difference between a candidate's normal and its body's outward normal [-].
NORMAL_TOL = 1e-6
#: Keys of :attr:`Scene.planner` checked by :meth:`Scene.validate` (finite, non-negative).
PLANNER_KEYS = ("alpha", "beta", "gamma", "torque_scale", "arm_alignment")


def limb_kind(limb: str) -> str:
    """``"hand"`` or ``"foot"`` for a limb name such as ``"left_hand"``."""
    return "hand" if limb.endswith("_hand") else "foot"


def contact_rotation(normal: Any, x_hint: Any) -> np.ndarray:
    """Contact frame (world) with z along ``normal`` and x along ``x_hint`` projected on the plane.

    Args:
        normal: surface normal pointing into the robot, shape (3,), world frame (normalised here).
        x_hint: preferred contact x direction, shape (3,), world frame; must not be parallel
            to ``normal``.

    Returns:
        Rotation matrix whose columns are the contact x, y, z axes in the world, shape (3, 3).
    """
    z = np.asarray(normal, dtype=float)
    z = z / np.linalg.norm(z)
    h = np.asarray(x_hint, dtype=float)
    x = h - (h @ z) * z
    nx = np.linalg.norm(x)
    if nx < 1e-9:
        raise InvalidInput("x_hint", h.tolist(), "is parallel to the normal")
    x = x / nx
    return np.column_stack([x, np.cross(z, x), z])


# -- plain-data helpers ------------------------------------------------------------------------
def _freeze(obj: Any) -> Any:
    if isinstance(obj, Mapping):
        return MappingProxyType({str(k): _freeze(v) for k, v in obj.items()})
    if isinstance(obj, list | tuple):
        return tuple(_freeze(v) for v in obj)
    if isinstance(obj, np.ndarray):
        return _freeze(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _thaw(obj: Any) -> Any:
    if isinstance(obj, Mapping):
        return {k: _thaw(v) for k, v in obj.items()}
    if isinstance(obj, tuple | list):
        return [_thaw(v) for v in obj]
    return obj


def _close(a: Any, b: Any, atol: float) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], atol) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y, atol) for x, y in zip(a, b, strict=True))
    num = (int, float)
    if isinstance(a, num) and isinstance(b, num) and not isinstance(a, bool | str):
        return not isinstance(b, bool) and abs(a - b) <= atol
    return type(a) is type(b) and a == b


# -- candidates --------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Candidate:
    """A contact-state candidate: where and how a limb may touch the environment.

    Attributes:
        name: unique name in the scene, e.g. ``"step2/left"``, ``"rung3/left/b"``.
        kind: surface kind (``"floor"``, ``"step"``, ``"rail"``, ``"rung"``, ``"rock"``,
            ``"sill"``, ``"car_floor"``, ``"seat"``, ``"bar"``).
        variant: orientation variant, e.g. ``"a"``/``"b"``/``"c"`` for the vertical ladder's
            foot candidates (paper Fig. 9), ``""`` when there is only one.
        limbs: limb names allowed on it (all hands or all feet, since ``F_cst`` differs).
        position: contact point on the body surface [m], shape (3,), world frame.
        rotation: contact frame in the world, shape (3, 3); column z is the surface normal
            pointing out of the body into the robot.
        half_extents: usable area half sizes along contact x, y [m], shape (2,).
        limits: TFM limitations (Eq. 3) with the paper's literal ``F_cst``.
        body: index of the body carrying the candidate in :attr:`Scene.bodies`.
        limb_offset: where the limb's contact frame (sole centre, grasp point) sits
            relative to ``position``, along contact x and y [m], shape (2,); default 0. E.g.
            ``(-0.05, 0)`` on a rung puts the sole centre 5 cm behind the rung, which then
            lies under the ball of the foot. The contact's wrench, CoP region (Eq. 3) and
            pose are those of the limb's frame at :attr:`limb_position`.
    """

    name: str
    kind: str
    variant: str
    limbs: tuple[str, ...]
    position: np.ndarray
    rotation: np.ndarray
    half_extents: np.ndarray
    limits: TFMLimits
    body: int
    limb_offset: np.ndarray = field(default_factory=lambda: np.zeros(2))

    def __post_init__(self):
        for attr in ("name", "kind"):
            if not isinstance(getattr(self, attr), str) or not getattr(self, attr):
                raise InvalidInput(attr, getattr(self, attr), "must be a non-empty string")
        if not isinstance(self.variant, str):
            raise InvalidInput("variant", self.variant, "must be a string")
        limbs = tuple(self.limbs) if isinstance(self.limbs, list | tuple) else None
        if not limbs or not all(isinstance(x, str) for x in limbs):
            raise InvalidInput("limbs", self.limbs, "must be a non-empty tuple of limb names")
        object.__setattr__(self, "limbs", limbs)
        object.__setattr__(self, "position", _readonly(self.position, (3,), "position"))
        object.__setattr__(self, "rotation", check_rotation(self.rotation, "rotation", tol=1e-6))
        he = _readonly(self.half_extents, (2,), "half_extents")
        if np.any(he < 0):
            raise InvalidInput("half_extents", he.tolist(), "must be non-negative")
        object.__setattr__(self, "half_extents", he)
        if not isinstance(self.limits, TFMLimits):
            raise InvalidInput("limits", self.limits, "must be a TFMLimits")
        if isinstance(self.body, bool) or not isinstance(self.body, int | np.integer):
            raise InvalidInput("body", self.body, "must be an integer index")
        if self.body < 0:
            raise InvalidInput("body", self.body, "must be >= 0")
        object.__setattr__(self, "body", int(self.body))
        object.__setattr__(self, "limb_offset", _readonly(self.limb_offset, (2,), "limb_offset"))

    @property
    def limb_position(self) -> np.ndarray:
        """Target of the limb's contact frame origin [m], world, shape (3,): ``position``
        moved by :attr:`limb_offset` in the contact plane."""
        return self.position + self.rotation[:, :2] @ self.limb_offset

    @property
    def normal(self) -> np.ndarray:
        """Surface normal pointing into the robot (contact z), shape (3,), world frame."""
        return self.rotation[:, 2]

    @property
    def limb_kind(self) -> str:
        """``"hand"`` or ``"foot"``: the kind of limbs the candidate serves."""
        return limb_kind(self.limbs[0])

    def to_dict(self, limits_name: str | None = None) -> dict:
        """Plain-data description; ``limits_name`` refers to a scene-level limits table entry."""
        return {
            "name": self.name,
            "kind": self.kind,
            "variant": self.variant,
            "limbs": list(self.limbs),
            "position": self.position.tolist(),
            "rotation": self.rotation.tolist(),
            "half_extents": self.half_extents.tolist(),
            "limits": limits_name if limits_name is not None else self.limits.to_dict(),
            "body": self.body,
            **({"limb_offset": self.limb_offset.tolist()} if np.any(self.limb_offset) else {}),
        }

    @classmethod
    def from_dict(cls, d: dict) -> Candidate:
        """Inverse of :meth:`to_dict` (limits inline); raises ``SceneError`` naming the field."""
        return Reader(None).candidate(d, "candidate", {}, cls)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Candidate):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        p = np.array2string(self.position, precision=3, suppress_small=True)
        return f"Candidate({self.name!r}, kind={self.kind!r}, limbs={self.limbs}, position={p})"


# -- scenes ------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Scene:
    """An environment for the planner: bodies, candidates, stances, goal and parameters.

    Attributes:
        name: scene name, e.g. ``"step_ladder"``.
        bodies: rigid bodies (boxes, cylinders), world frame.
        candidates: contact-state candidates; names are unique.
        stances: named stances, stance name -> (limb -> candidate name); ``"start"`` always.
        target_direction: unit direction the robot should move along (the paper's ``d``,
            Eq. 8), shape (3,), world frame.
        goal: when the climb is done, e.g. ``{"height": 0.4}`` (displacement [m] of the CoM
            along ``target_direction`` from the start stance) or ``{"feet_on_kind": [...]}``
            (both feet on candidates of these kinds).
        params: the generator's parameters (plain data), enough to rebuild the scene.
        seed: random seed of a randomised scene, ``None`` for a deterministic one.
        planner: the paper's planner parameters for this scene: ``alpha``, ``beta`` (selector
            gains, Eq. 8), ``gamma`` (BRLV gain, Eq. 7), ``torque_scale`` (tau_max factor);
            optionally ``arm_alignment`` (the selector's term ``delta``, not in the paper).
    """

    name: str
    bodies: tuple[Body, ...]
    candidates: tuple[Candidate, ...]
    stances: Mapping[str, Mapping[str, str]]
    target_direction: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    goal: Mapping[str, Any] = field(default_factory=dict)
    params: Mapping[str, Any] = field(default_factory=dict)
    seed: int | None = None
    planner: Mapping[str, Any] = field(default_factory=dict)
    _index: Mapping[str, int] = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "bodies", tuple(self.bodies))
        object.__setattr__(self, "candidates", tuple(self.candidates))
        td = _readonly(self.target_direction, (3,), "target_direction")
        object.__setattr__(self, "target_direction", td)
        for attr in ("stances", "goal", "params", "planner"):
            value = getattr(self, attr)
            if not isinstance(value, Mapping):
                raise InvalidInput(attr, value, "must be a mapping")
            object.__setattr__(self, attr, _freeze(value))
        index: dict[str, int] = {}
        for i, c in enumerate(self.candidates):
            index.setdefault(c.name, i)
        object.__setattr__(self, "_index", MappingProxyType(index))

    # -- look-ups ------------------------------------------------------------------------------
    def candidate(self, name: str) -> Candidate:
        """The candidate called ``name``; ``SceneError`` suggests valid names otherwise."""
        try:
            return self.candidates[self._index[name]]
        except (KeyError, TypeError):
            names = list(self._index)
            close = difflib.get_close_matches(str(name), names, n=5) or names[:5]
            raise SceneError(
                "candidate",
                f"no candidate {name!r} in scene {self.name!r} ({len(names)} candidates); "
                f"e.g. {', '.join(close)}",
            ) from None

    def candidates_for(self, limb: str) -> tuple[Candidate, ...]:
        """Candidates that ``limb`` may use, in scene order."""
        if limb not in LIMBS:
            raise LimbNotFound(limb, LIMBS)
        return tuple(c for c in self.candidates if limb in c.limbs)

    def stance(self, name: str) -> dict[str, Candidate]:
        """Stance ``name`` as limb -> :class:`Candidate`."""
        if name not in self.stances:
            raise SceneError(
                "stances", f"no stance {name!r} in scene {self.name!r}; have {list(self.stances)}"
            )
        return {limb: self.candidate(c) for limb, c in self.stances[name].items()}

    def body_of(self, candidate: Candidate | str) -> Body:
        """The body carrying ``candidate`` (a candidate or its name)."""
        c = self.candidate(candidate) if isinstance(candidate, str) else candidate
        return self.bodies[c.body]

    # -- checks --------------------------------------------------------------------------------
    def validate(self) -> Scene:
        """Check the scene's consistency; return it unchanged or raise ``SceneError``.

        Checks: candidate names unique, body indices valid, limbs known and of one kind, every
        candidate on its body's surface (|signed distance| <= ``SURFACE_TOL`` [m]) with its
        contact z equal to the body's outward normal there; stances (``"start"`` present) use
        known limbs and existing candidates that allow them, no candidate twice; the target
        direction is a unit vector; planner parameters are finite and non-negative.
        """
        if not isinstance(self.name, str) or not self.name:
            raise SceneError("name", "must be a non-empty string")
        if not self.bodies:
            raise SceneError("bodies", "a scene needs at least one body")
        for i, b in enumerate(self.bodies):
            if not isinstance(b, Box | Cylinder):
                raise SceneError(f"bodies[{i}]", f"must be a Box or a Cylinder, got {type(b)}")
        self._validate_candidates()
        self._validate_stances()
        if abs(np.linalg.norm(self.target_direction) - 1.0) > 1e-6:
            raise SceneError("target_direction", "must be a unit vector")
        for k in PLANNER_KEYS:
            v = self.planner.get(k)
            if v is not None and (
                isinstance(v, bool) or not isinstance(v, int | float) or not v >= 0 or v == np.inf
            ):
                raise SceneError(f"planner.{k}", f"must be a finite non-negative number, got {v!r}")
        h = self.goal.get("height")
        if h is not None and (isinstance(h, bool) or not isinstance(h, int | float)):
            raise SceneError("goal.height", f"must be a number, got {h!r}")
        return self

    def _validate_candidates(self) -> None:
        seen: dict[str, int] = {}
        by_body: dict[int, list[int]] = {}
        for i, c in enumerate(self.candidates):
            if not isinstance(c, Candidate):
                raise SceneError(f"candidates[{i}]", f"must be a Candidate, got {type(c)}")
            if c.name in seen:
                raise SceneError(
                    f"candidates[{i}].name",
                    f"{c.name!r} already used by candidates[{seen[c.name]}]",
                )
            seen[c.name] = i
            if c.body >= len(self.bodies):
                raise SceneError(
                    f"candidates[{i}].body", f"index {c.body} out of range ({len(self.bodies)})"
                )
            for limb in c.limbs:
                if limb not in LIMBS:
                    raise SceneError(
                        f"candidates[{i}].limbs", f"unknown limb {limb!r}; valid: {LIMBS}"
                    )
            if len(set(c.limbs)) != len(c.limbs):
                raise SceneError(f"candidates[{i}].limbs", "repeated limb")
            if len({limb_kind(x) for x in c.limbs}) != 1:
                raise SceneError(
                    f"candidates[{i}].limbs", "mixes hands and feet (F_cst differs); split it"
                )
            by_body.setdefault(c.body, []).append(i)
        for b, idx in by_body.items():
            body = self.bodies[b]
            pts = np.array([self.candidates[i].position for i in idx])
            dist, normals = body.signed_distance(pts)
            for k, i in enumerate(idx):
                c = self.candidates[i]
                label = f"body {b} ({body.name or body.shape})"
                if abs(dist[k]) > SURFACE_TOL:
                    raise SceneError(
                        f"candidates[{i}].position",
                        f"{c.name!r} is {dist[k]:+.3g} m from the surface of {label}",
                    )
                if np.linalg.norm(c.normal - normals[k]) > NORMAL_TOL:
                    raise SceneError(
                        f"candidates[{i}].rotation",
                        f"{c.name!r}: contact z {np.round(c.normal, 6).tolist()} is not the "
                        f"outward normal {np.round(normals[k], 6).tolist()} of {label}",
                    )

    def _validate_stances(self) -> None:
        if "start" not in self.stances:
            raise SceneError("stances.start", "missing (every scene has a start stance)")
        for s, stance in self.stances.items():
            if not isinstance(stance, Mapping):
                raise SceneError(f"stances.{s}", "must be a mapping limb -> candidate name")
            used: dict[str, str] = {}
            for limb, cname in stance.items():
                where = f"stances.{s}.{limb}"
                if limb not in LIMBS:
                    raise SceneError(where, f"unknown limb {limb!r}; valid: {LIMBS}")
                if not isinstance(cname, str) or cname not in self._index:
                    names = list(self._index)
                    close = difflib.get_close_matches(str(cname), names, n=3) or names[:3]
                    raise SceneError(where, f"unknown candidate {cname!r}; e.g. {', '.join(close)}")
                c = self.candidates[self._index[cname]]
                if limb not in c.limbs:
                    raise SceneError(where, f"candidate {cname!r} allows only {c.limbs}")
                if cname in used:
                    raise SceneError(where, f"candidate {cname!r} already used by {used[cname]}")
                used[cname] = limb

    # -- plain data ----------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """Plain-data description (the scene file format); TFM limits go in a shared table."""
        table: dict[str, dict] = {}
        keys: dict[str, str] = {}
        refs = []
        for c in self.candidates:
            d = c.limits.to_dict()
            key = json.dumps(d, sort_keys=True)
            if key not in keys:
                base = c.limb_kind if c.kind not in ("rock",) else f"{c.kind}_{c.limb_kind}"
                name, k = base, 1
                while name in table:
                    name, k = f"{base}_{k}", k + 1
                keys[key] = name
                table[name] = d
            refs.append(keys[key])
        return {
            "format": FORMAT,
            "version": FORMAT_VERSION,
            "name": self.name,
            "seed": self.seed,
            "params": _thaw(self.params),
            "planner": _thaw(self.planner),
            "target_direction": self.target_direction.tolist(),
            "goal": _thaw(self.goal),
            "stances": _thaw(self.stances),
            "limits": table,
            "bodies": [b.to_dict() for b in self.bodies],
            "candidates": [c.to_dict(r) for c, r in zip(self.candidates, refs, strict=True)],
        }

    @classmethod
    def from_dict(cls, d: Any, path: str | None = None) -> Scene:
        """Build and validate a scene from :meth:`to_dict` data.

        Args:
            d: the plain data.
            path: file it came from, named in errors.

        Raises:
            SceneError: naming ``path`` and the dotted field (e.g. ``bodies[3].size``).
        """
        r = Reader(path)
        required = ("name", "bodies", "candidates", "stances", "target_direction")
        optional = ("format", "version", "seed", "params", "planner", "goal", "limits")
        r.mapping(d, "", required=required, optional=optional)
        if d.get("format", FORMAT) != FORMAT:
            r.fail("format", f"must be {FORMAT!r}, got {d['format']!r}")
        if d.get("version", FORMAT_VERSION) != FORMAT_VERSION:
            r.fail("version", f"unsupported version {d['version']!r} (this is {FORMAT_VERSION})")
        name = r.string(d["name"], "name")
        seed = d.get("seed")
        if seed is not None:
            r.integer(seed, "seed")
        extras = {}
        for k in ("params", "planner", "goal", "limits"):
            v = d.get(k)
            extras[k] = r.plain(r.open_mapping({} if v is None else v, k), k)
        for k in PLANNER_KEYS:
            if k in extras["planner"]:
                r.number(extras["planner"][k], f"planner.{k}", 0.0)
        table = {str(k): r.limits(v, f"limits.{k}") for k, v in extras["limits"].items()}
        bodies = d["bodies"]
        if not isinstance(bodies, list):
            r.fail("bodies", f"must be a list, got {type(bodies).__name__}")
        bodies = [r.body(b, f"bodies[{i}]") for i, b in enumerate(bodies)]
        cands = d["candidates"]
        if not isinstance(cands, list):
            r.fail("candidates", f"must be a list, got {type(cands).__name__}")
        cands = [r.candidate(c, f"candidates[{i}]", table, Candidate) for i, c in enumerate(cands)]
        stances = r.open_mapping(d["stances"], "stances")
        for s, st in stances.items():
            for limb, c in r.open_mapping(st, f"stances.{s}").items():
                r.string(c, f"stances.{s}.{limb}")
        td = r.vector(d["target_direction"], "target_direction", 3)
        try:
            scene = cls(
                name=name,
                bodies=tuple(bodies),
                candidates=tuple(cands),
                stances=stances,
                target_direction=td,
                goal=extras["goal"],
                params=extras["params"],
                seed=seed,
                planner=extras["planner"],
            )
            return scene.validate()
        except SceneError as e:
            raise SceneError(e.field, e.reason, path) from None
        except InvalidInput as e:
            raise SceneError(e.field, e.reason, path) from None

    # -- comparison ----------------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Scene):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]

    def isclose(self, other: Scene, atol: float = 1e-9) -> bool:
        """Whether ``other`` has the same data with every number within ``atol``."""
        return _close(self.to_dict(), other.to_dict(), atol)

    def __repr__(self) -> str:
        return (
            f"Scene({self.name!r}, {len(self.bodies)} bodies, {len(self.candidates)} candidates, "
            f"stances={list(self.stances)})"
        )
