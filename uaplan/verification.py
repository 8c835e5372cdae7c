"""Independent check of a plan: a dense re-simulation that does not use the planner's fixed steps.

The continuous control u(t) = P(t) lambda is applied to the system (5) with the adaptive DOP853
at tight tolerances: scipy's on the Python model, or the same algorithm in the compiled kernel
(about ten times faster; its dynamics are first spot-checked on the motion against Pinocchio's
ABA, :func:`uaplan.kernel.agrees`, and scipy takes over where they disagree).  The terminal error
and each bound's worst value are measured on that trajectory, sampled densely (control and torque
bounds on the same samples, the torques by the feedback law (3)).  This report, not the penalty,
tells whether a plan is real.
"""

from __future__ import annotations

import time
from typing import NamedTuple

import numpy as np

from . import dop853, limits
from .constraints import Constraint
from .errors import ProblemError
from .kernel import agrees, basis_code, compiled_available, select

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
        bounds: One :class:`BoundReport` per constraint row (one per bound).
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


def report_bound(bound: Constraint, values: np.ndarray) -> tuple[BoundReport, ...]:
    """Worst values of ``values`` (K, size) against each row of the constraint ``bound``."""
    values = np.asarray(values, float).reshape(-1, bound.size)
    reports = []
    for row, (label, lower, upper) in enumerate(zip(bound.labels, *bound.limits)):
        lower, upper = float(lower), float(upper)
        low, high = float(np.min(values[:, row])), float(np.max(values[:, row]))
        violation = max(0.0, high - upper, lower - low)
        margin = min(upper - high, low - lower)
        reports.append(BoundReport(label, lower, upper, low, high, violation, margin))
    return tuple(reports)


class _NotFinite(Exception):
    """The re-simulated motion left the finite numbers."""


class _OverBudget(Exception):
    """The re-simulation needs more steps or time than its budget."""


#: Right-hand side evaluations of one DOP853 step (12 stages; the budget counts them on scipy's path).
_EVALUATIONS_PER_STEP = 12


def _over_budget(code: str) -> str:
    """The compiled re-simulation's budget code in words, with the limit in force."""
    if code == "step budget exceeded":
        return (f"the re-simulation needs more than {limits.RESIMULATION_STEPS} adaptive steps (the motion is too "
                "fast or too violent to verify): not verified")
    if code == "time budget exceeded":
        return (f"the re-simulation takes longer than {limits.RESIMULATION_SECONDS:g} s (the motion is too fast "
                "or too violent to verify): not verified")
    return code


def verify(problem, lam: np.ndarray, method: str = "auto") -> Verification:
    """Re-simulate ``problem`` under parameters ``lam`` with DOP853 and measure it.

    Args:
        problem: The :class:`~uaplan.problem.Problem`.
        lam: Control parameters lambda (s,).
        method: ``scipy`` (scipy's DOP853 on the Python model), ``compiled`` (the same algorithm
            in the compiled kernel, its dynamics spot-checked against Pinocchio's ABA) or
            ``auto``: compiled where the kernel is built, the problem's ``solver.kernel`` allows
            it and the basis has a compiled form; else scipy.
    """
    from .problem import Problem

    if not isinstance(problem, Problem):
        raise ProblemError.of("problem", problem, "must be a uaplan.Problem (a task's is task.problem)")
    if not isinstance(method, str) or method not in ("auto", "scipy", "compiled"):
        raise ProblemError.of("method", method, "must be auto, scipy or compiled")
    system, basis, m = problem.system, problem.basis, problem.robot.m
    try:
        lam = np.asarray(lam, float)
    except (TypeError, ValueError):
        raise ProblemError.of("lam", lam, f"must be {problem.parameter_size} numbers") from None
    if lam.shape != (problem.parameter_size,):
        raise ProblemError.of("lam", lam, f"must have shape ({problem.parameter_size},), got {lam.shape}")
    coefficients = lam.reshape(m, basis.n_functions)
    T = problem.horizon
    t = np.linspace(0.0, T, max(SAMPLES, int(SAMPLES * T)))
    if not np.all(np.isfinite(coefficients)):
        return _failed(problem, t, "lambda is not finite")
    needs_torque = any(b.needs_torque for b in problem.bounds)
    kernel = None if method == "scipy" else _compiled(problem)
    if method == "compiled" and kernel is None:
        raise ProblemError.of("method", method, "the compiled re-simulation is not available for this problem")
    code = basis_code(basis) if kernel is not None else None
    if code is None:
        kernel = None  # (_compiled asks for a basis with a compiled form)
    tau = None
    if kernel is not None and code is not None:
        kind, params = code
        c = dop853
        with np.errstate(all="ignore"):
            x, end, tau, _, failure = kernel.resimulate(
                coefficients, kind, np.asarray(params, float), T, np.asarray(problem.start, float), RTOL, ATOL, t,
                c.A, c.B, c.C, c.E3, c.E5, c.D, needs_torque, limits.RESIMULATION_STEPS,
                limits.RESIMULATION_SECONDS)
        failure = None if failure is None else _over_budget(failure)
        message = failure or "compiled DOP853 (scipy's algorithm) reached the horizon"
        controls = basis.values(t[SPOT_CHECKS]) @ coefficients.T
        if failure is None and not agrees(kernel, x[SPOT_CHECKS], controls):
            kernel = None  # the compiled dynamics fail their check against ABA: trust scipy on the Python model
    if kernel is None:
        from scipy.integrate import solve_ivp  # here only: importing scipy.integrate costs ~0.5 s

        started, calls = time.monotonic(), [0]

        def rhs(time_, state):
            calls[0] += 1
            if calls[0] % 256 == 0:
                if calls[0] > _EVALUATIONS_PER_STEP * limits.RESIMULATION_STEPS:
                    raise _OverBudget(_over_budget("step budget exceeded"))
                if time.monotonic() - started > limits.RESIMULATION_SECONDS:
                    raise _OverBudget(_over_budget("time budget exceeded"))
            derivative = system.dynamics(state, coefficients @ basis.values(time_))
            if not np.all(np.isfinite(derivative)):
                raise _NotFinite  # scipy's step control would shrink the step forever on NaN
            return derivative

        try:
            with np.errstate(all="ignore"):
                sol = solve_ivp(rhs, (0.0, T), problem.start, method="DOP853", rtol=RTOL, atol=ATOL,
                                dense_output=True)
        except _NotFinite:
            failure = message = "the motion is not finite"
        except _OverBudget as e:
            failure = message = str(e)
        else:
            failure = None if sol.success and np.all(np.isfinite(sol.y[:, -1])) else sol.message
            message = sol.message
            if failure is None:
                x, end = sol.sol(t).T, sol.y[:, -1]
    if failure is not None or not np.all(np.isfinite(end)):
        return _failed(problem, t, message)
    x[-1] = end
    with np.errstate(over="ignore"):  # an end state near the largest floats: an infinite error
        terminal_error = float(np.linalg.norm(problem.target.error(end)))
    u = None  # the controls on the samples, only where a constraint needs them
    if any(not b.state_only for b in problem.bounds):
        u = basis.values(t) @ coefficients.T
    if needs_torque and tau is None and u is not None:  # (a constraint on tau is not state-only)
        tau = np.array([system.torque(xk, uk) for xk, uk in zip(x, u)])
    bounds = tuple(report for b in problem.bounds for report in report_bound(b, b.values(x, u, tau)))
    return Verification(t, x, terminal_error, bounds, True, message)


#: The message of a plan left without its dense re-simulation.
NOT_RESIMULATED = "not re-simulated (a stage on the way to the plan)"


def not_resimulated(problem) -> Verification:
    """The report of a plan left without its dense re-simulation (an obstacle-growth stage
    before the last, :mod:`uaplan.obstacle_growth`): nothing measured, ``success`` False."""
    return _failed(problem, np.array([0.0, problem.horizon]), NOT_RESIMULATED)


def _failed(problem, t: np.ndarray, message: str) -> Verification:
    """The report of a re-simulation that did not reach T: nothing reached, every bound lost."""
    nan_bounds = tuple(BoundReport(label, float(lower), float(upper), np.nan, np.nan, np.inf, -np.inf)
                       for b in problem.bounds for label, lower, upper in zip(b.labels, *b.limits))
    return Verification(t, np.full((t.size, problem.robot.state_dim), np.nan), np.inf, nan_bounds, False, message)


#: Samples (indices into the sample grid) at which the compiled dynamics are checked against
#: Pinocchio's ABA (:func:`uaplan.kernel.agrees`) before the compiled re-simulation is trusted.
SPOT_CHECKS = np.array([0, 2001, 7001, 12001, 17001, 20000])


def _compiled(problem):
    """The compiled kernel for the problem's robot, where it and the basis allow."""
    if problem.settings.kernel == "python" or basis_code(problem.basis) is None or not compiled_available():
        return None
    return select(problem.robot, "auto")  # None where the model has terms the kernel lacks
