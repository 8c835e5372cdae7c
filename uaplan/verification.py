"""Independent check of a plan: a dense re-simulation that does not use the planner's RK4.

The continuous control u(t) = P(t) lambda is applied to the system (5) with scipy's adaptive
DOP853 at tight tolerances; the terminal error and each bound's worst value are measured on that
trajectory, sampled densely (controls and torques bounds on the same samples, the torques by the
feedback law (3)).  This report, not the penalty, tells whether a plan is real.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.integrate import solve_ivp

from .constraints import Bound

#: Tolerances of the re-simulation, well below the planner's default tolerance.
RTOL = 1e-11
ATOL = 1e-12
#: Samples per second of horizon, and at least this many, at which bounds are measured.
SAMPLES = 20001


class BoundReport(NamedTuple):
    """A bound's worst values along the re-simulated motion.

    Attributes:
        label: The bounded quantity, e.g. ``cart.position``.
        lower: Lower limit.
        upper: Upper limit.
        minimum: Smallest value reached.
        maximum: Largest value reached.
        violation: How far the motion leaves the bound (0 when held).
        margin: Smallest distance to a limit (negative when violated).
    """

    label: str
    lower: float
    upper: float
    minimum: float
    maximum: float
    violation: float
    margin: float

    @property
    def held(self) -> bool:
        return self.violation <= 0.0


class Verification(NamedTuple):
    """Result of the dense re-simulation.

    Attributes:
        t: Sample times (K,) [s].
        x: Re-simulated states at the samples (K, 2n).
        terminal_error: ||k(x(T)) - y_d|| of the re-simulation (||x(T) - x_d|| for a state goal).
        bounds: One :class:`BoundReport` per bound.
        success: Whether the integrator reached T.
        message: The integrator's message.
    """

    t: np.ndarray
    x: np.ndarray
    terminal_error: float
    bounds: tuple[BoundReport, ...]
    success: bool
    message: str

    @property
    def bounds_held(self) -> bool:
        return all(b.held for b in self.bounds)


def report_bound(bound: Bound, values: np.ndarray) -> BoundReport:
    """Worst values of ``values`` against ``bound``."""
    low, high = float(np.min(values)), float(np.max(values))
    violation = max(0.0, high - bound.upper, bound.lower - low)
    margin = min(bound.upper - high, low - bound.lower)
    return BoundReport(bound.label, bound.lower, bound.upper, low, high, violation, margin)


def _sample(sol, t: np.ndarray) -> np.ndarray:
    """The dense output at the sorted times t (K, 2n), each step's interpolant on its own times
    (what ``sol.sol(t)`` does, without its sorting and grouping of every sample)."""
    steps = sol.t
    first = np.searchsorted(t, steps[:-1], side="left")
    first[0] = 0
    last = np.append(first[1:], t.size)
    x = np.empty((t.size, sol.y.shape[0]))
    for interpolant, a, b in zip(sol.sol.interpolants, first, last):
        if b > a:
            x[a:b] = interpolant(t[a:b]).T
    return x


def verify(problem, lam: np.ndarray) -> Verification:
    """Re-simulate ``problem`` under parameters ``lam`` with DOP853 and measure it.

    Args:
        problem: The :class:`~uaplan.problem.Problem`.
        lam: Control parameters lambda (s,).
    """
    system, basis, m = problem.system, problem.basis, problem.robot.m
    coefficients = np.asarray(lam, float).reshape(m, basis.n_functions)

    def rhs(t, x):
        return system.dynamics(x, coefficients @ basis.values(t))

    T = problem.horizon
    t = np.linspace(0.0, T, max(SAMPLES, int(SAMPLES * T)))
    with np.errstate(all="ignore"):
        sol = solve_ivp(rhs, (0.0, T), problem.start, method="DOP853", rtol=RTOL, atol=ATOL, dense_output=True)
    if not sol.success or not np.all(np.isfinite(sol.y[:, -1])):
        n = problem.robot.state_dim
        nan_bounds = tuple(
            BoundReport(b.label, b.lower, b.upper, np.nan, np.nan, np.inf, -np.inf) for b in problem.bounds
        )
        return Verification(t, np.full((t.size, n), np.nan), np.inf, nan_bounds, False, sol.message)
    x = _sample(sol, t)
    x[-1] = sol.y[:, -1]
    terminal_error = float(np.linalg.norm(problem.target.error(sol.y[:, -1])))
    u = basis.values(t) @ coefficients.T
    tau = None
    if any(b.kind == "torque" for b in problem.bounds):
        tau = np.array([system.torque(xk, uk) for xk, uk in zip(x, u)])
    bounds = tuple(report_bound(b, b.values(x, u, tau)) for b in problem.bounds)
    return Verification(t, x, terminal_error, bounds, True, sol.message)
