"""Rigid geometric primitives of the environment: boxes and cylinders with a pose.

These are the scene bodies that the robot must not penetrate and that carry contact candidate
surfaces. All quantities are in the world frame unless stated otherwise: positions [m],
rotations as 3x3 matrices mapping body-frame vectors to world-frame vectors.

Signed distances are positive outside a body and negative inside; the accompanying normal is
the unit gradient of the distance field (pointing away from the body), in the world frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from planner.exceptions import InvalidInput


def _readonly(a: Any, shape: tuple[int, ...], name: str) -> np.ndarray:
    arr = np.array(a, dtype=float)
    if arr.shape != shape:
        raise InvalidInput(name, a, f"expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(name, a, "must be finite (no NaN or inf)")
    arr.setflags(write=False)
    return arr


def check_rotation(rotation: Any, name: str = "rotation", tol: float = 1e-6) -> np.ndarray:
    """Return ``rotation`` as a read-only 3x3 array after checking it is a proper rotation."""
    R = _readonly(rotation, (3, 3), name)
    if np.abs(R.T @ R - np.eye(3)).max() > tol or np.linalg.det(R) < 0:
        raise InvalidInput(name, rotation, "not a proper rotation matrix (R^T R != I or det < 0)")
    return R


def sphere_gaps(points: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Distance [m] from the nearest of ``points`` (N, 3) to each sphere ``(centres (B, 3),
    radii (B,))``, negative inside, shape (B,), world frame. With a body's bounding sphere it
    is a lower bound of the body's signed distance to the points (inside the body too), so
    bodies whose gap exceeds a distance need not be measured."""
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    d = np.sqrt(((pts[:, None, :] - np.asarray(centres)[None]) ** 2).sum(axis=2)).min(axis=0)
    return d - radii


def rotation_about(axis: str, angle: float) -> np.ndarray:
    """Rotation matrix of ``angle`` [rad] about the world ``axis`` ('x', 'y' or 'z')."""
    c, s = np.cos(angle), np.sin(angle)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    if axis == "z":
        return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    raise InvalidInput("axis", axis, "must be 'x', 'y' or 'z'")


@dataclass(frozen=True)
class Box:
    """A box of full extents ``size`` [m] centred at ``position`` [m] with ``rotation`` (world)."""

    size: np.ndarray
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))
    name: str = ""

    shape = "box"

    def __post_init__(self):
        object.__setattr__(self, "size", _readonly(self.size, (3,), "size"))
        if np.any(self.size <= 0):
            raise InvalidInput("size", self.size.tolist(), "box extents must be positive")
        object.__setattr__(self, "position", _readonly(self.position, (3,), "position"))
        object.__setattr__(self, "rotation", check_rotation(self.rotation))

    @property
    def half_extents(self) -> np.ndarray:
        """Half sizes [m], body frame."""
        return self.size / 2

    @property
    def bounding_radius(self) -> float:
        """Radius [m] of the sphere about ``position`` that contains the box."""
        return float(np.linalg.norm(self.size) / 2)

    def signed_distance(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distance [m] of world points (N, 3) to the box, and unit normals (N, 3), world."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        local = (p - self.position) @ self.rotation  # body frame
        h = self.half_extents
        q = np.abs(local) - h
        outside = np.maximum(q, 0.0)
        out_norm = np.linalg.norm(outside, axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        dist = out_norm + inside
        sign = np.where(local >= 0, 1.0, -1.0)
        n_local = np.where(
            (out_norm > 1e-12)[:, None],
            outside * sign / np.maximum(out_norm, 1e-12)[:, None],
            0.0,
        )
        # inside (or on the surface): normal of the nearest face
        inner = out_norm <= 1e-12
        if np.any(inner):
            axis = np.argmax(q[inner], axis=1)
            n_in = np.zeros((int(inner.sum()), 3))
            n_in[np.arange(len(axis)), axis] = sign[inner][np.arange(len(axis)), axis]
            n_local[inner] = n_in
        return dist, n_local @ self.rotation.T

    def to_dict(self) -> dict:
        """Plain-data description (the plan and scene file format)."""
        d = {
            "shape": "box",
            "size": self.size.tolist(),
            "position": self.position.tolist(),
            "rotation": self.rotation.tolist(),
        }
        if self.name:
            d["name"] = self.name
        return d


@dataclass(frozen=True)
class Cylinder:
    """A cylinder of ``radius``, ``length`` [m] along its local z axis, centred at ``position``."""

    radius: float
    length: float
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))
    name: str = ""

    shape = "cylinder"

    def __post_init__(self):
        for attr in ("radius", "length"):
            v = float(getattr(self, attr))
            if not np.isfinite(v) or v <= 0:
                raise InvalidInput(attr, getattr(self, attr), "must be positive and finite")
            object.__setattr__(self, attr, v)
        object.__setattr__(self, "position", _readonly(self.position, (3,), "position"))
        object.__setattr__(self, "rotation", check_rotation(self.rotation))

    @property
    def axis(self) -> np.ndarray:
        """Unit axis of the cylinder in the world frame."""
        return self.rotation[:, 2]

    @property
    def bounding_radius(self) -> float:
        """Radius [m] of the sphere about ``position`` that contains the cylinder."""
        return float(np.hypot(self.radius, self.length / 2))

    def signed_distance(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distance [m] of world points (N, 3) to the cylinder, and unit normals, world."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        local = (p - self.position) @ self.rotation
        rho = np.linalg.norm(local[:, :2], axis=1)
        radial = np.where(
            (rho > 1e-12)[:, None],
            np.column_stack([local[:, :2] / np.maximum(rho, 1e-12)[:, None], np.zeros(len(p))]),
            np.array([1.0, 0.0, 0.0]),
        )
        dr = rho - self.radius
        dz = np.abs(local[:, 2]) - self.length / 2
        zsign = np.where(local[:, 2] >= 0, 1.0, -1.0)
        axial = np.column_stack([np.zeros(len(p)), np.zeros(len(p)), zsign])
        out_r, out_z = np.maximum(dr, 0), np.maximum(dz, 0)
        out_norm = np.hypot(out_r, out_z)
        dist = out_norm + np.minimum(np.maximum(dr, dz), 0.0)
        n_out = (radial * out_r[:, None] + axial * out_z[:, None]) / np.maximum(out_norm, 1e-12)[
            :, None
        ]
        n_in = np.where((dr > dz)[:, None], radial, axial)
        n_local = np.where((out_norm > 1e-12)[:, None], n_out, n_in)
        return dist, n_local @ self.rotation.T

    def to_dict(self) -> dict:
        """Plain-data description (the plan and scene file format)."""
        d = {
            "shape": "cylinder",
            "radius": self.radius,
            "length": self.length,
            "position": self.position.tolist(),
            "rotation": self.rotation.tolist(),
        }
        if self.name:
            d["name"] = self.name
        return d


Body = Box | Cylinder


def body_from_dict(d: dict, field_name: str = "body") -> Body:
    """Build a body from its plain-data description; raises ``InvalidInput`` naming the field."""
    if not isinstance(d, dict):
        raise InvalidInput(field_name, d, "must be a mapping")
    shape = d.get("shape")
    common = {
        "position": d.get("position", [0.0, 0.0, 0.0]),
        "rotation": d.get("rotation", np.eye(3).tolist()),
        "name": str(d.get("name", "")),
    }
    if shape == "box":
        if "size" not in d:
            raise InvalidInput(f"{field_name}.size", None, "missing")
        return Box(size=d["size"], **common)
    if shape == "cylinder":
        for k in ("radius", "length"):
            if k not in d:
                raise InvalidInput(f"{field_name}.{k}", None, "missing")
        return Cylinder(radius=d["radius"], length=d["length"], **common)
    raise InvalidInput(f"{field_name}.shape", shape, "must be 'box' or 'cylinder'")
