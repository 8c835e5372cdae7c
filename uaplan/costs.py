"""The cost family: running integrands L(x, u, tau) whose integrals are states of the end-point map.

A :class:`RunningCost` is an integrand; the end-point map integrates each one it is given as a
further scalar state, J = integral over [0, T] of L(x(t), u(t), tau(t)) dt, with its exact
discrete gradient d J / d lambda from the same sensitivities as x(T) (both kernels).  What a cost
is *for* is not its business: the planner decides.  Today's one use is the regularization of the
penalty row (11), whose integrand is :class:`StateSquared` r(x) = x^T x; efforts to minimize
(:class:`ControlEffort`, :class:`TorqueEffort`) and time (:class:`Duration`) are members an
objective (:mod:`uaplan.objective`) weighs.

A member implements :meth:`~RunningCost.value` and :meth:`~RunningCost.derivatives` at one
stage (and may vectorize :meth:`~RunningCost.values` along a motion); the chain rule through
tau(x, u) is the integrator's.  The compiled kernel integrates a member whose
:meth:`~RunningCost.compiled_spec` names a kind it knows (``_kernel.COST_KINDS``); a problem with
any other member runs on the Python kernel.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar, Mapping, Sequence

import numpy as np

from . import limits
from .errors import ProblemError, shorten


class RunningCost(ABC):
    """An integrand L(x, u, tau) >= 0 of a cost J = integral of L dt."""

    #: Name of the kind (``state_squared``, ``control_effort``, ...).
    kind: ClassVar[str] = ""
    #: Whether L depends on the actuator torques tau(x, u) of (3).
    needs_torque: ClassVar[bool] = False

    @abstractmethod
    def value(self, x: np.ndarray, u: np.ndarray, tau: np.ndarray | None = None) -> float:
        """L at one state x (2n,), control u (m,) and (where ``needs_torque``) torque tau (m,)."""

    @abstractmethod
    def derivatives(self, x: np.ndarray, u: np.ndarray, tau: np.ndarray | None = None
                    ) -> tuple[float, np.ndarray, np.ndarray, np.ndarray | None]:
        """(L, dL/dx (2n,), dL/du (m,), dL/dtau (m,) or None) at one stage."""

    def values(self, x: np.ndarray, u: np.ndarray, tau: np.ndarray | None = None) -> np.ndarray:
        """L along a motion: x (K, 2n), u (K, m), tau (K, m) -> (K,)."""
        taus = [None] * len(x) if tau is None else tau
        return np.array([self.value(xk, uk, tk) for xk, uk, tk in zip(x, u, taus)])

    def value_and_gradient(self, x, u, tau=None, dtau_dx=None, dtau_du=None):
        """(L, dL/dx, dL/du) at one stage, the torques' part chained through tau(x, u)."""
        value, gx, gu, gtau = self.derivatives(x, u, tau)
        if gtau is not None:
            gx = gx + gtau @ dtau_dx
            gu = gu + gtau @ dtau_du
        return value, gx, gu

    def check(self, state_dim: int, control_dim: int) -> str | None:
        """Why this member cannot be used on a problem of these dimensions, or None."""
        return None

    def compiled_spec(self) -> tuple[str, list[float]] | None:
        """(the compiled kernel's kind name, its weights) for a member the kernel integrates, or
        None (then the Python kernel runs the problem)."""
        return None

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"


class _Parameterless(RunningCost):
    """A member without parameters: every instance equal, the kernel's kind by name."""

    def compiled_spec(self):
        return self.kind, []

    def __eq__(self, other):
        return type(other) is type(self)

    def __hash__(self):
        return hash(type(self))


class StateSquared(_Parameterless):
    """r(x) = x^T x, the regularizer of the penalty row (11)."""

    kind = "state_squared"

    def value(self, x, u=None, tau=None) -> float:
        return float(x @ x)

    def derivatives(self, x, u, tau=None):
        return float(x @ x), 2.0 * x, np.zeros(np.shape(u)), None

    def values(self, x, u=None, tau=None) -> np.ndarray:
        x = np.asarray(x, float)
        return np.einsum("ki,ki->k", x, x)


class _Weighted(RunningCost):
    """sum_k w_k z_k^2 over the m components of u or tau, weights w_k > 0 (default all 1)."""

    def __init__(self, weights: Sequence[float] | None = None):
        self.weights: np.ndarray | None = None
        if weights is not None:
            try:
                w = np.array(weights, dtype=float).ravel()
            except (TypeError, ValueError):
                raise ProblemError.of("weights", weights, "must be numbers, one per active joint") from None
            if w.size == 0 or not np.all(np.isfinite(w)) or not np.all(w > 0) or not np.all(w <= limits.WEIGHT):
                raise ProblemError.of("weights", weights, f"must be numbers in (0, {limits.WEIGHT:g}], one per "
                                                          "active joint")
            w.setflags(write=False)
            self.weights = w

    @classmethod
    def by_joint(cls, robot, weights: Mapping[str, float]):
        """The member with per-joint weights by active joint name (the others weigh 1)."""
        names = [j.name for j in robot.active_joints]
        unknown = sorted(set(weights) - set(names))
        if unknown:
            raise ProblemError.of(f"weights.{unknown[0]}", weights[unknown[0]],
                                  f"is not an active joint (active: {', '.join(names)})")
        return cls([weights.get(name, 1.0) for name in names])

    def _w(self, m: int) -> np.ndarray:
        return np.ones(m) if self.weights is None else self.weights

    def check(self, state_dim: int, control_dim: int) -> str | None:
        if self.weights is not None and self.weights.size != control_dim:
            return f"has {self.weights.size} weights for {control_dim} active joint(s)"
        return None

    def compiled_spec(self):
        return self.kind, None if self.weights is None else [float(w) for w in self.weights]

    def _weighted(self, z):
        w = self._w(np.shape(z)[-1])
        return float(z @ (w * z)), 2.0 * w * z

    def __eq__(self, other):
        if type(other) is not type(self):
            return False
        if self.weights is None or other.weights is None:
            return self.weights is None and other.weights is None
        return bool(np.array_equal(self.weights, other.weights))

    def __hash__(self):
        return hash((type(self), None if self.weights is None else tuple(self.weights)))

    def __repr__(self) -> str:
        return f"{type(self).__name__}()" if self.weights is None else \
            f"{type(self).__name__}(weights={shorten(self.weights.tolist())})"


class ControlEffort(_Weighted):
    """u^T W u: the squared active accelerations, W = diag(weights)."""

    kind = "control_effort"

    def value(self, x, u, tau=None) -> float:
        return self._weighted(np.asarray(u, float))[0]

    def derivatives(self, x, u, tau=None):
        value, gu = self._weighted(np.asarray(u, float))
        return value, np.zeros(np.shape(x)), gu, None

    def values(self, x, u, tau=None) -> np.ndarray:
        u = np.asarray(u, float)
        return np.einsum("ki,i,ki->k", u, self._w(u.shape[-1]), u)


class TorqueEffort(_Weighted):
    """tau^T W tau: the squared actuator torques of the feedback law (3), W = diag(weights)."""

    kind = "torque_effort"
    needs_torque = True

    def value(self, x, u, tau=None) -> float:
        if tau is None:
            raise ProblemError.of("tau", tau, "the torque effort needs the torques")
        return self._weighted(np.asarray(tau, float))[0]

    def derivatives(self, x, u, tau=None):
        if tau is None:
            raise ProblemError.of("tau", tau, "the torque effort needs the torques")
        value, gtau = self._weighted(np.asarray(tau, float))
        return value, np.zeros(np.shape(x)), np.zeros(np.shape(u)), gtau

    def values(self, x, u, tau=None) -> np.ndarray:
        if tau is None:
            raise ProblemError.of("tau", tau, "the torque effort needs the torques")
        tau = np.asarray(tau, float)
        return np.einsum("ki,i,ki->k", tau, self._w(tau.shape[-1]), tau)


class Duration(_Parameterless):
    """L = 1: its integral is the horizon T.  It depends on no state, control or torque, so its
    only derivative is the one by a free horizon (:mod:`uaplan.horizon`), dT/dT = 1, which the
    end-point map's time scaling gives exactly; with a fixed horizon it is a constant."""

    kind = "duration"

    def value(self, x, u=None, tau=None) -> float:
        return 1.0

    def derivatives(self, x, u, tau=None):
        return 1.0, np.zeros(np.shape(x)), np.zeros(np.shape(u)), None

    def values(self, x, u=None, tau=None) -> np.ndarray:
        return np.ones(len(x))


#: The members by kind name, for task files and messages.
COSTS: dict[str, type[RunningCost]] = {c.kind: c for c in (StateSquared, ControlEffort, TorqueEffort, Duration)}
