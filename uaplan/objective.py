"""The objective an optimal plan minimizes: a weighted sum of running costs from the cost family.

    J(lambda) = sum_i w_i J_i(lambda),   J_i = integral over [0, T] of L_i(x, u, tau) dt,

each J_i integrated by the end-point map beside the state with its exact discrete gradient
(:mod:`uaplan.costs`).  Which terms a task may name is :data:`TERMS`; the planner's use of it is
:mod:`uaplan.optimality`.
"""

from __future__ import annotations

import math
from typing import Iterable

import numpy as np

from . import limits
from .costs import ControlEffort, Duration, RunningCost, TorqueEffort
from .errors import ProblemError, shorten

#: The task file's names of the objective's terms.
TERMS: dict[str, type[RunningCost]] = {"control_effort": ControlEffort, "torque_effort": TorqueEffort,
                                      "duration": Duration}

#: Largest weight of a term.
MAX_WEIGHT = limits.WEIGHT


class Objective:
    """A weighted sum of running costs.

    Args:
        terms: ``(weight, cost)`` pairs, or costs (weight 1), e.g.
            ``Objective([ControlEffort()])`` or ``Objective([(1.0, ControlEffort()), (0.1, TorqueEffort())])``.
    """

    def __init__(self, terms: Iterable):
        pairs = []
        for i, term in enumerate(terms if not isinstance(terms, RunningCost) else [terms]):
            weight, cost = (1.0, term) if isinstance(term, RunningCost) else tuple(term)
            if not isinstance(cost, RunningCost):
                raise ProblemError.of(f"objective[{i}]", term, "must be a running cost or (weight, cost)")
            if (isinstance(weight, bool) or not isinstance(weight, (int, float, np.integer, np.floating))
                    or not math.isfinite(weight) or not 0 < weight <= MAX_WEIGHT):
                raise ProblemError.of(f"objective[{i}]", weight, f"the weight must be a number in (0, {MAX_WEIGHT:g}]")
            pairs.append((float(weight), cost))
        if not pairs:
            raise ProblemError.of("objective", list(terms), "needs at least one term")
        self.terms: tuple[tuple[float, RunningCost], ...] = tuple(pairs)

    @property
    def costs(self) -> tuple[RunningCost, ...]:
        return tuple(cost for _, cost in self.terms)

    @property
    def weights(self) -> np.ndarray:
        return np.array([w for w, _ in self.terms])

    def value(self, integrals: np.ndarray) -> float:
        """J from the terms' integrals (in the terms' order)."""
        return float(self.weights @ np.asarray(integrals, float))

    def gradient(self, gradients: np.ndarray) -> np.ndarray:
        """dJ/dz from the terms' gradients (one row each)."""
        return self.weights @ np.asarray(gradients, float)

    def check(self, state_dim: int, control_dim: int) -> str | None:
        for _, cost in self.terms:
            reason = cost.check(state_dim, control_dim)
            if reason is not None:
                return f"{type(cost).__name__} {reason}"
        return None

    def __repr__(self) -> str:
        return "Objective(" + shorten([(w, c) for w, c in self.terms]) + ")"

    def describe(self) -> str:
        """The objective in words, e.g. ``1 x ControlEffort() + 0.1 x TorqueEffort()``."""
        return " + ".join(f"{w:g} x {c!r}" for w, c in self.terms)


def effort_gram(basis, steps: int, integrator, weights: np.ndarray, t_start: float = 0.0,
                t_stop: float | None = None) -> np.ndarray:
    """The exact Hessian of a control effort's discrete integral sum_k h sum_i b_i u^T W u with
    u = P(t) lambda on the stage times: 2 G, G = sum h b_i (W kron phi phi^T) (s x s)."""
    t_stop = basis.horizon if t_stop is None else t_stop
    h = (t_stop - t_start) / steps
    t = np.linspace(t_start, t_stop, steps + 1)
    stage_times = t[:-1, None] + h * np.asarray(integrator.c)[None, :]
    phi = basis.values(stage_times)  # (steps, stages, nf)
    gram = h * np.einsum("ksi,s,ksj->ij", phi, np.asarray(integrator.b, float), phi)
    return 2.0 * np.kron(np.diag(np.asarray(weights, float)), gram)
