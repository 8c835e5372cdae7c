"""State bounds (6) as the extra state of (10).

A bound ``lower <= x_i <= upper`` contributes ``p(x_i - upper, beta) + p(lower - x_i, beta)`` to
the rate of the extra state, with the smooth plus function

    p(y, beta) = y + log(1 + exp(-beta y)) / beta = log(1 + exp(beta y)) / beta,   (10)

whose derivative is the logistic function sigmoid(beta y).  p never vanishes: inside a bound at
distance d it is about exp(-beta d) / beta, so a motion that keeps the penalty integral below the
tolerance stays some margin inside its bounds (about 0.05-0.1 for beta = 100).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.special import expit


@dataclass(frozen=True)
class Bound:
    """``lower <= x[index] <= upper`` for all t in [0, T] (either side may be infinite).

    Attributes:
        index: Component of the state x = (q_a, dq_a, q_b, dq_b).
        lower: Lower bound (``-inf`` for none).
        upper: Upper bound (``+inf`` for none).
        label: Human-readable name, e.g. ``cart.position``.
    """

    index: int
    lower: float
    upper: float
    label: str = ""

    def __post_init__(self):
        if math.isnan(self.lower) or math.isnan(self.upper):
            raise ValueError(f"bound {self.label!r}: NaN limit")
        if not self.lower < self.upper:
            raise ValueError(
                f"bound {self.label!r}: lower must be < upper, got lower={self.lower}, upper={self.upper}"
            )

    def violation(self, values: np.ndarray) -> float:
        """Largest amount by which ``values`` leave the bound (<= 0 when held)."""
        values = np.asarray(values, float)
        return float(max(np.max(values - self.upper), np.max(self.lower - values)))

    def margin(self, values: np.ndarray) -> float:
        """Smallest distance of ``values`` to either limit (negative when violated)."""
        return -self.violation(values)


def smooth_plus(y: np.ndarray, beta: float) -> tuple[np.ndarray, np.ndarray]:
    """p(y, beta) of Eq. (10) and its derivative dp/dy, overflow-free."""
    by = beta * np.asarray(y, float)
    return np.logaddexp(0.0, by) / beta, expit(by)


class Penalty:
    """The rate sum_i p(x_i - ub_i) + p(lb_i - x_i) of the extra state (10), with its gradient.

    Args:
        bounds: The state bounds.
        beta: Sharpness beta > 0 of the smooth plus function.
        state_dim: Dimension 2n of x.
    """

    def __init__(self, bounds: Sequence[Bound], beta: float, state_dim: int):
        if not beta > 0:
            raise ValueError(f"beta must be > 0, got {beta}")
        self.bounds = tuple(bounds)
        self.beta = float(beta)
        self.state_dim = state_dim
        self.index = np.array([b.index for b in self.bounds], dtype=int)
        self.lower = np.array([b.lower for b in self.bounds], dtype=float)
        self.upper = np.array([b.upper for b in self.bounds], dtype=float)
        # Maps per-bound derivatives to the gradient over x (two bounds may share a component).
        self._selection = np.zeros((len(self.bounds), state_dim))
        self._selection[np.arange(len(self.bounds)), self.index] = 1.0

    def __bool__(self) -> bool:
        return bool(self.bounds)

    def value(self, x: np.ndarray) -> float:
        """The penalty rate at state x."""
        xi = x[self.index]
        beta = self.beta
        return float(np.logaddexp(0.0, beta * (xi - self.upper)).sum()
                     + np.logaddexp(0.0, beta * (self.lower - xi)).sum()) / beta

    def value_and_gradient(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        """The penalty rate and its gradient with respect to x."""
        xi = x[self.index]
        up, dup = smooth_plus(xi - self.upper, self.beta)
        lo, dlo = smooth_plus(self.lower - xi, self.beta)
        return float(up.sum() + lo.sum()), (dup - dlo) @ self._selection
