"""The free horizon: T as an unknown beside lambda, kept inside [min, max].

With a free horizon the control is u(t) = P(t T0 / T) lambda: the basis is scaled with T (every
basis is defined on [0, T] through t / T), so by the time scaling t = T sigma the motion is
x'(sigma) = T (f(x) + G(x) P(sigma T0) lambda) on sigma in [0, 1], the stage controls do not move
with T, and the end-point map's derivative by T is exact from the same discrete sensitivities
(:mod:`uaplan.end_point_map`).  The unknowns of the iteration become (lambda, T); T is the last
plan parameter, before any shooting node (:mod:`uaplan.shooting`).  Without a duration in the
objective T is one more freedom for the iteration (19) and the optimality phase; with
:class:`~uaplan.costs.Duration` in it, the plan is time-optimal under the bounds.

The bounds [min, max] are held by the steps, not by a penalty: a Gauss-Newton direction that
would leave them is recomputed with T moved to the bound and the other unknowns taking up the
rest (:func:`project`); the optimality phase adds the bound as an equality row where the step
would cross it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import limits
from .errors import ProblemError

#: T is at a bound when within this fraction of it.
AT_BOUND = 1e-12


def _seconds(name: str, value) -> float:
    low, high = limits.HORIZON
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not math.isfinite(value) or not low <= value <= high:
        raise ProblemError.of(name, value, f"must be a number in [{low:g}, {high:g}] [s]")
    return float(value)


@dataclass(frozen=True)
class FreeHorizon:
    """T free in [min, max], started at ``initial`` (default: the basis' horizon).

    Args:
        min: Shortest horizon allowed [s].
        max: Longest horizon allowed [s].
        initial: The horizon the iteration starts from [s], inside [min, max]; None: the
            problem's basis horizon.
    """

    min: float
    max: float
    initial: float | None = None

    def __post_init__(self):
        low = _seconds("horizon.min", self.min)
        high = _seconds("horizon.max", self.max)
        if not low < high:
            raise ProblemError.of("horizon.max", self.max, f"must exceed horizon.min = {low:g}")
        object.__setattr__(self, "min", low)
        object.__setattr__(self, "max", high)
        if self.initial is not None:
            start = _seconds("horizon.initial", self.initial)
            if not low <= start <= high:
                raise ProblemError.of("horizon.initial", self.initial, f"must be inside [{low:g}, {high:g}]")
            object.__setattr__(self, "initial", start)

    def contains(self, horizon: float) -> bool:
        return self.min * (1 - AT_BOUND) <= horizon <= self.max * (1 + AT_BOUND)

    def clip(self, horizon: float) -> float:
        return min(max(float(horizon), self.min), self.max)

    def describe(self) -> str:
        return f"free in [{self.min:g}, {self.max:g}] s"


def project(J: np.ndarray, rhs: np.ndarray, column: int, horizon: float, bounds: FreeHorizon,
            solve, reach: float = 1.0) -> np.ndarray:
    """The step d of ``solve(J, rhs)`` (a least-squares solver) with T = z[column] kept inside
    ``bounds``: where ``horizon + reach * d_T`` would leave them, d_T is fixed so that it ends on
    the bound (0 when T is already there) and the other unknowns solve for the rest."""
    d = solve(J, rhs)
    end = horizon + reach * d[column]
    if bounds.contains(end):
        return d
    limit = bounds.max if end > bounds.max else bounds.min
    d_t = (limit - horizon) / reach
    others = np.ones(J.shape[1], dtype=bool)
    others[column] = False
    d = np.zeros(J.shape[1])
    d[column] = d_t
    d[others] = solve(J[:, others], rhs - J[:, column] * d_t)
    return d
