"""Checks of the keyword parameters given to a scene generator (:func:`scenes.make_scene`).

A generator's signature is the specification: a parameter must be one of its keywords, and its
value must be of the kind of the default (a finite number where the default is a number, a
sequence of finite numbers of the default's length where it is a tuple, ``None`` only where
the annotation allows it). Command lines and env kwargs pass through here, so a typo or a NaN
is reported with the parameter's name instead of a traceback from inside the generator.
"""

from __future__ import annotations

import inspect
import json
import math
from collections.abc import Callable, Iterable, Mapping
from numbers import Integral, Real
from typing import Any

from planner.exceptions import InvalidInput, NameNotFound

#: Tuple parameters whose length is free (one entry per step, ...).
VARIABLE_LENGTH: frozenset[tuple[str, str]] = frozenset({("step_ladder", "rises")})


class ParameterNotFound(NameNotFound):
    """A keyword that the scene generator does not have."""

    kind = "parameter"


def _finite_number(field: str, value: Any, integer: bool) -> None:
    if isinstance(value, bool) or not isinstance(value, Integral if integer else Real):
        raise InvalidInput(field, value, "must be an integer" if integer else "must be a number")
    if not math.isfinite(float(value)):
        raise InvalidInput(field, value, "must be finite")


def check_params(scene: str, generator: Callable[..., Any], params: Mapping[str, Any]) -> None:
    """Raise if ``params`` do not fit ``generator``'s keywords (``scene`` names it in errors).

    Raises:
        ParameterNotFound: an unknown keyword (the message lists the valid ones).
        InvalidInput: a value of the wrong kind, NaN or infinite; ``field`` is
            ``<scene>.<parameter>`` (``[i]`` appended for a sequence element).
    """
    signature = inspect.signature(generator).parameters
    for key, value in params.items():
        p = signature.get(key)
        if p is None or p.kind not in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY):
            raise ParameterNotFound(
                key, [n for n, q in signature.items() if q.kind != q.VAR_KEYWORD]
            )
        field, default = f"{scene}.{key}", p.default
        if value is None:
            if default is None or "None" in str(p.annotation):
                continue
            raise InvalidInput(field, value, "must not be None")
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise InvalidInput(field, value, "must be true or false")
        elif isinstance(default, (int, float)):
            _finite_number(field, value, integer=isinstance(default, int))
        elif isinstance(default, tuple):
            if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__"):
                raise InvalidInput(field, value, "must be a sequence of numbers")
            if (scene, key) in VARIABLE_LENGTH:
                if len(value) == 0:
                    raise InvalidInput(field, value, "must not be empty")
            elif len(value) != len(default):
                raise InvalidInput(field, value, f"must have {len(default)} entries")
            for i, v in enumerate(value):
                _finite_number(f"{field}[{i}]", v, integer=False)
        elif isinstance(default, str) and not isinstance(value, str):
            raise InvalidInput(field, value, "must be a string")


def parse_params(items: Iterable[str], flag: str = "--scene-param") -> dict[str, Any]:
    """``KEY=VALUE`` strings (command lines) as generator keywords: each value read as JSON,
    else as a YAML scalar (``.nan``, ``true``, a bare word stays a string), for
    :func:`check_params` to judge.

    Raises:
        InvalidInput: an item without ``=`` or without a key (``field`` is ``flag``).
    """
    import yaml

    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise InvalidInput(flag, item, "must be KEY=VALUE")
        try:
            out[key.strip()] = json.loads(value)
        except json.JSONDecodeError:
            out[key.strip()] = yaml.safe_load(value)
    return out
