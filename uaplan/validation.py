"""One place for the checks every constructor makes of its numeric arguments.

Each returns the value as the plain Python type it must be, or raises
:class:`~uaplan.errors.ProblemError` naming the argument, the value and the valid range, so
that ``task.py`` can report it at the task file's key.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .errors import ProblemError, shorten

#: The smallest positive float: a lower limit of ``TINY`` reads "> 0".
TINY = 5e-324


def integer(name: str, value: Any, low: int, high: int) -> int:
    """``value`` as an int in [low, high] (a bool is not an integer, nor is 2.0)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not low <= value <= high:
        what = "a positive integer" if low == 1 else f"an integer >= {low}"
        reason = f"must be {what} and at most {high}"
        raise ProblemError(f"{name} {reason}, got {shorten(value)}", name, value, reason)
    return int(value)


def number(name: str, value: Any, low: float, high: float) -> float:
    """``value`` as a finite float in [low, high] ((0, high] when ``low`` is :data:`TINY`)."""
    ok = (isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
          and math.isfinite(value) and low <= value <= high)
    if not ok:
        interval = f"(0, {high:g}]" if low == TINY else f"[{low:g}, {high:g}]"
        reason = f"must be a number in {interval}"
        raise ProblemError(f"{name} {reason}, got {shorten(value)}", name, value, reason)
    return float(value)
