"""Bounds (6) as the extra state of (10), on states, controls and actuator torques.

A bound ``lower <= z <= upper`` on a quantity z contributes ``p(z - upper, beta) + p(lower - z,
beta)`` to the rate of the extra state, with the smooth plus function

    p(y, beta) = y + log(1 + exp(-beta y)) / beta = log(1 + exp(beta y)) / beta,   (10)

whose derivative is the logistic function sigmoid(beta y).  z is a state component x_i, a control
u_k (an active joint's acceleration) or an actuator torque tau_k(x, u) of the feedback law (3);
the penalty's gradient goes through x and u, so the sensitivity of x_pen(T) collects both
dx/dlambda and du/dlambda = P(t).  p never vanishes: inside a bound at distance d it is about
exp(-beta d) / beta, so a motion that keeps the penalty integral below the tolerance stays some
margin inside its bounds (about 0.05-0.1 for beta = 100).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.special import expit

from . import validation
from .errors import ProblemError, shorten

#: What a bound may act on: a state component, a control, or an actuator torque.
KINDS = ("state", "control", "torque")


@dataclass(frozen=True)
class Bound:
    """``lower <= z(t) <= upper`` for all t in [0, T] (either side may be infinite).

    Attributes:
        index: For ``kind = "state"`` the component of x = (q_a, dq_a, q_b, dq_b); for
            ``"control"`` and ``"torque"`` the active joint's position k among the active joints.
        lower: Lower bound (``-inf`` for none).
        upper: Upper bound (``+inf`` for none).
        label: Human-readable name, e.g. ``cart.position`` or ``shoulder.torque``.
        kind: ``state`` (the default), ``control`` (u_k) or ``torque`` (tau_k of (3)).
    """

    index: int
    lower: float
    upper: float
    label: str = ""
    kind: str = "state"

    def __post_init__(self):
        if not isinstance(self.kind, str) or self.kind not in KINDS:
            reason = f"must be one of {', '.join(KINDS)}"
            raise ProblemError(f"bound {shorten(self.label)}: kind {reason}, got {shorten(self.kind)}", "kind",
                               self.kind, reason)
        validation.integer("index", self.index, 0, 2**31 - 1)
        if not isinstance(self.label, str):
            raise ProblemError.of("label", self.label, "must be a string")
        for name, none in (("lower", -math.inf), ("upper", math.inf)):
            value = getattr(self, name)
            if value is None:  # no limit on that side
                value = none
            if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ProblemError.of(name, value,
                                      f"bound {shorten(self.label)}: must be a number (or None for no limit)")
            if math.isnan(value):
                raise ProblemError.of(name, value, f"bound {shorten(self.label)}: NaN limit")
            object.__setattr__(self, name, float(value))
        if self.lower == -math.inf and self.upper == math.inf:
            raise ProblemError.of("lower", self.lower, f"bound {shorten(self.label)}: needs a lower or an upper limit")
        if not self.lower < self.upper:
            raise ProblemError.of(
                "lower", self.lower,
                f"bound {shorten(self.label)}: lower must be < upper, got lower={self.lower}, upper={self.upper}")

    def values(self, x: np.ndarray, u: np.ndarray | None, tau: np.ndarray | None = None) -> np.ndarray:
        """The bounded quantity along a motion: states x (K, 2n), controls u (K, m), torques tau."""
        if self.kind == "state":
            return np.asarray(x)[..., self.index]
        if self.kind == "control":
            return np.asarray(u)[..., self.index]
        if tau is None:
            raise ValueError(f"bound {shorten(self.label)} needs the torques")
        return np.asarray(tau)[..., self.index]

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
    """The rate sum_i p(z_i - ub_i) + p(lb_i - z_i) of the extra state (10), with its gradient.

    Args:
        bounds: The bounds, on states, controls and torques.
        beta: Sharpness beta > 0 of the smooth plus function.
        state_dim: Dimension 2n of x.
        control_dim: Number m of controls.
    """

    def __init__(self, bounds: Sequence[Bound], beta: float, state_dim: int, control_dim: int = 0):
        if not beta > 0:
            raise ValueError(f"beta must be > 0, got {beta}")
        self.bounds = tuple(bounds)
        self.beta = float(beta)
        self.state_dim = state_dim
        self.control_dim = control_dim
        self.kind = np.array([KINDS.index(b.kind) for b in self.bounds], dtype=int)
        self.index = np.array([b.index for b in self.bounds], dtype=int)
        self.lower = np.array([b.lower for b in self.bounds], dtype=float)
        self.upper = np.array([b.upper for b in self.bounds], dtype=float)
        # (kind, rows of z, components of x / u / tau) for each kind bounded, found once
        self._groups = [(kind, np.flatnonzero(self.kind == kind), self.index[self.kind == kind])
                        for kind in range(len(KINDS)) if np.any(self.kind == kind)]
        #: Whether the torques tau(x, u) of (3) are needed.
        self.needs_torque = bool(np.any(self.kind == 2))
        # Maps per-bound derivatives to gradients over x and u (two bounds may share a component).
        self._to_x = np.zeros((len(self.bounds), state_dim))
        self._to_u = np.zeros((len(self.bounds), control_dim))
        self._to_tau = np.zeros((len(self.bounds), control_dim))
        for row, (kind, index) in enumerate(zip(self.kind, self.index)):
            (self._to_x, self._to_u, self._to_tau)[kind][row, index] = 1.0

    def __bool__(self) -> bool:
        return bool(self.bounds)

    def _quantities(self, x, u, tau) -> np.ndarray:
        z = np.empty(len(self.bounds))
        for kind, rows, index in self._groups:
            z[rows] = np.asarray((x, u, tau)[kind])[index]
        return z

    def value(self, x: np.ndarray, u: np.ndarray | None = None, tau: np.ndarray | None = None) -> float:
        """The penalty rate at state x, control u and torque tau (the latter two where bounded)."""
        z = self._quantities(x, u, tau)
        beta = self.beta
        return float(np.logaddexp(0.0, beta * (z - self.upper)).sum()
                     + np.logaddexp(0.0, beta * (self.lower - z)).sum()) / beta

    def value_and_gradient(self, x, u=None, tau=None, dtau_dx=None, dtau_du=None):
        """The penalty rate and its gradients with respect to x and u.

        Returns:
            ``(value, d/dx (2n,), d/du (m,))``; tau's Jacobians are needed only for torque bounds.
        """
        z = self._quantities(x, u, tau)
        up, dup = smooth_plus(z - self.upper, self.beta)
        lo, dlo = smooth_plus(self.lower - z, self.beta)
        dz = dup - dlo
        gx = dz @ self._to_x
        gu = dz @ self._to_u
        if self.needs_torque:
            dtau = dz @ self._to_tau
            gx = gx + dtau @ dtau_dx
            gu = gu + dtau @ dtau_du
        return float(up.sum() + lo.sum()), gx, gu
