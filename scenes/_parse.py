"""Reading scene plain data field by field, with errors that name the dotted field.

Every check raises :class:`~planner.exceptions.SceneError` carrying the file path (if any) and
the dotted path of the field, e.g. ``bodies[3].size[0]`` or ``stances.balance.right_foot``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from planner.contact import TFMLimits
from planner.exceptions import InvalidInput, SceneError
from planner.geometry import Body, Box, Cylinder, check_rotation


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


class Reader:
    """Checks plain data field by field; every failure is a ``SceneError`` naming the field."""

    def __init__(self, path: str | None):
        self.path = path

    def fail(self, field_name: str, reason: str):
        raise SceneError(field_name, reason, self.path)

    def mapping(self, v, name, required=(), optional=()) -> dict:
        if not isinstance(v, dict):
            self.fail(name or "(top level)", f"must be a mapping, got {type(v).__name__}")
        for k in required:
            if k not in v:
                self.fail(_join(name, k), "missing")
        extra = sorted(set(map(str, v)) - set(required) - set(optional))
        if extra:
            allowed = ", ".join((*required, *optional))
            self.fail(_join(name, extra[0]), f"unknown field; allowed: {allowed}")
        return v

    def open_mapping(self, v, name) -> dict:
        """A mapping with any string keys."""
        if not isinstance(v, dict):
            self.fail(name or "(top level)", f"must be a mapping, got {type(v).__name__}")
        for k in v:
            if not isinstance(k, str):
                self.fail(name, f"keys must be strings, got {k!r}")
        return v

    def string(self, v, name, nonempty=True) -> str:
        if not isinstance(v, str):
            self.fail(name, f"must be a string, got {type(v).__name__}")
        if nonempty and not v:
            self.fail(name, "must not be empty")
        return v

    def number(self, v, name, minimum: float | None = None, strict=False) -> float:
        if isinstance(v, bool) or not isinstance(v, int | float):
            self.fail(name, f"must be a number, got {type(v).__name__} {v!r}")
        v = float(v)
        if not math.isfinite(v):
            self.fail(name, f"must be finite, got {v!r}")
        if minimum is not None and (v < minimum or (strict and v == minimum)):
            self.fail(name, f"must be {'>' if strict else '>='} {minimum}, got {v!r}")
        return v

    def integer(self, v, name, minimum: int | None = None) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(name, f"must be an integer, got {type(v).__name__} {v!r}")
        if minimum is not None and v < minimum:
            self.fail(name, f"must be >= {minimum}, got {v!r}")
        return v

    def vector(self, v, name, n: int, minimum=None, strict=False) -> list[float]:
        if not isinstance(v, list | tuple) or len(v) != n:
            self.fail(name, f"must be a list of {n} numbers, got {v!r}")
        return [self.number(x, f"{name}[{i}]", minimum, strict) for i, x in enumerate(v)]

    def rotation(self, v, name) -> np.ndarray:
        if not isinstance(v, list | tuple) or len(v) != 3:
            self.fail(name, "must be a 3x3 matrix (a list of 3 rows)")
        rows = [self.vector(r, f"{name}[{i}]", 3) for i, r in enumerate(v)]
        try:
            return check_rotation(rows, name, tol=1e-6)
        except InvalidInput as e:
            self.fail(name, e.reason)

    def plain(self, v, name) -> Any:
        """YAML/JSON-safe data: mappings with string keys, lists, strings, finite numbers."""
        if isinstance(v, dict):
            for k, x in v.items():
                if not isinstance(k, str):
                    self.fail(name, f"keys must be strings, got {k!r}")
                self.plain(x, _join(name, k))
        elif isinstance(v, list | tuple):
            for i, x in enumerate(v):
                self.plain(x, f"{name}[{i}]")
        elif isinstance(v, float) and not math.isfinite(v):
            self.fail(name, f"must be finite, got {v!r}")
        elif v is not None and not isinstance(v, str | int | float | bool):
            self.fail(name, f"must be plain data, got {type(v).__name__}")
        return v

    def limits(self, v, name) -> TFMLimits:
        keys = ("mu_xy", "mu_z", "l_x", "l_y", "bilateral", "f0", "f_cst")
        d = self.mapping(v, name, required=keys)
        kw = {k: self.number(d[k], _join(name, k), 0.0) for k in keys[:4]}
        if not isinstance(d["bilateral"], bool):
            self.fail(_join(name, "bilateral"), f"must be true or false, got {d['bilateral']!r}")
        kw["bilateral"] = d["bilateral"]
        for k in ("f0", "f_cst"):
            kw[k] = self.vector(d[k], _join(name, k), 6, 0.0)
        try:
            return TFMLimits(**kw)
        except InvalidInput as e:
            self.fail(_join(name, e.field), e.reason)

    def body(self, v, name) -> Body:
        d = self.open_mapping(v, name)
        shape = d.get("shape")
        common = ("position", "rotation")
        if shape == "box":
            self.mapping(d, name, required=("shape", "size", *common), optional=("name",))
            kw = {"size": self.vector(d["size"], _join(name, "size"), 3, 0.0, strict=True)}
            cls = Box
        elif shape == "cylinder":
            self.mapping(
                d, name, required=("shape", "radius", "length", *common), optional=("name",)
            )
            kw = {
                k: self.number(d[k], _join(name, k), 0.0, strict=True) for k in ("radius", "length")
            }
            cls = Cylinder
        else:
            self.fail(_join(name, "shape"), f"must be 'box' or 'cylinder', got {shape!r}")
        kw["position"] = self.vector(d["position"], _join(name, "position"), 3)
        kw["rotation"] = self.rotation(d["rotation"], _join(name, "rotation"))
        kw["name"] = self.string(d.get("name", ""), _join(name, "name"), nonempty=False)
        try:
            return cls(**kw)
        except InvalidInput as e:
            self.fail(_join(name, e.field), e.reason)

    def candidate(self, v, name, table: Mapping[str, TFMLimits], cls: type) -> Any:
        """Check a candidate mapping and build ``cls(**fields)`` (``cls`` is ``Candidate``)."""
        keys = ("name", "kind", "limbs", "position", "rotation", "half_extents", "limits", "body")
        d = self.mapping(v, name, required=keys, optional=("variant", "limb_offset"))
        limbs = d["limbs"]
        if not isinstance(limbs, list | tuple) or not limbs:
            self.fail(
                _join(name, "limbs"), f"must be a non-empty list of limb names, got {limbs!r}"
            )
        lim = d["limits"]
        if isinstance(lim, str):
            if lim not in table:
                self.fail(_join(name, "limits"), f"unknown limits {lim!r}; defined: {list(table)}")
            limits = table[lim]
        else:
            limits = self.limits(lim, _join(name, "limits"))
        try:
            return cls(
                name=self.string(d["name"], _join(name, "name")),
                kind=self.string(d["kind"], _join(name, "kind")),
                variant=self.string(d.get("variant", ""), _join(name, "variant"), nonempty=False),
                limbs=tuple(
                    self.string(x, f"{_join(name, 'limbs')}[{i}]") for i, x in enumerate(limbs)
                ),
                position=self.vector(d["position"], _join(name, "position"), 3),
                rotation=self.rotation(d["rotation"], _join(name, "rotation")),
                half_extents=self.vector(d["half_extents"], _join(name, "half_extents"), 2, 0.0),
                limits=limits,
                body=self.integer(d["body"], _join(name, "body"), 0),
                limb_offset=self.vector(
                    d.get("limb_offset", (0.0, 0.0)), _join(name, "limb_offset"), 2
                ),
            )
        except InvalidInput as e:
            self.fail(_join(name, e.field), e.reason)
