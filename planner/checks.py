"""Argument checks shared by the configs and entry points: integers and real numbers.

``bool`` is an ``int`` in Python; neither check accepts it (``max_states=True`` is a mistake,
not 1).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from planner.exceptions import InvalidInput


def is_real(value: Any) -> bool:
    """``value`` is a Python or NumPy integer or float (not a bool); NaN and inf included."""
    return isinstance(value, int | float | np.integer | np.floating) and not isinstance(
        value, bool | np.bool_
    )


def check_integer(field: str, value: Any, low: int) -> None:
    """Raise :class:`InvalidInput` naming ``field`` unless ``value`` is an integer >= ``low``."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer) or value < low:
        raise InvalidInput(field, value, f"must be an integer >= {low}")
