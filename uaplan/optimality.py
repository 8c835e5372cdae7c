"""Optimal plans: the objective descends in the null space of the end-point Jacobian.

Once the iteration (19) has reached the goal inside the bounds, every lambda with e(lambda) = 0
is a plan, and the s - r directions of the null space of J (r rows) are free.  This phase moves
along them to lower an objective J(lambda) (:mod:`uaplan.objective`) while holding e at zero - the
idea of Tchoń and co-workers' Lagrangian Jacobian inverse (Nonlinear Dynamics 2015,
doi 10.1007/s11071-015-2288-6) - with second-order information, as a sequential quadratic
program on the same exact discrete derivatives:

    min_d  g^T d + d^T H d / 2   subject to   c + A d = 0,

c = (k(x(T)) - y_d, and the penalty row log(x_pen / P*) while a bound is near), A = dc/dlambda, g
= dJ/dlambda, H a damped BFGS approximation of the Lagrangian's Hessian started from the exact
Hessian of the quadratic terms (a control effort's is constant: 2 W kron G, G the basis' Gram
matrix on the integration grid).  The penalty row is an inequality (the penalty may fall below
its target): it enters the step only where the step would raise the penalty above P*, and leaves
when its multiplier says the objective pulls away from the bound.  Every trial is brought back
onto the plans by the iteration's own Gauss-Newton steps before its objective is compared
(Armijo on J + nu^T c, which takes out the first-order effect of what the restoration leaves of
c; halving the step, the first trial at twice the last step accepted), so the iterates stay
plans.  The phase stops at first-order
optimality: the relative projected gradient

    optimality = ||g + A^T nu|| / ||g||,   nu the least-squares multipliers,

below ``solver.optimality_tolerance`` with ||e|| below ``solver.tolerance``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .costs import ControlEffort
from .discretization import piece_steps
from .horizon import AT_BOUND
from .integrators import INTEGRATORS
from .objective import effort_gram
from .problem import OBJECTIVE, REGULARIZER
from .result import Status

#: The penalty row is considered once the penalty exceeds this fraction of its target P*.
ROW_ACTIVATION = 1e-2
#: Armijo's sufficient-decrease fraction and the most halvings of a step.
ARMIJO = 1e-4
MAX_TRIALS = 30
#: A trial is brought back to ||e|| <= RESTORE_AIM * tolerance in at most RESTORE_STEPS steps.
RESTORE_AIM = 0.1
RESTORE_STEPS = 4
#: Singular values below this fraction of the largest are discarded in the multiplier estimate.
RCOND = 1e-13
#: An iteration's first trial is at this multiple of the last accepted step factor (at most 1):
#: where the line search keeps halving (a time-optimal plan, whose bound's penalty row is far
#: from linear) it does not start again from 1 every time (half the time on
#: examples/pr_min_time*.yaml, the same iterations and optima elsewhere).
WARM = 2.0


class Model(NamedTuple):
    """The quadratic program's data at one lambda."""

    c: np.ndarray  # the goal's rows k(x(T)) - y_d
    A: np.ndarray  # their Jacobian
    c_pen: float  # log(x_pen / P*), or -inf without bounds
    a_pen: np.ndarray | None  # its gradient, where the penalty is near its target
    cost: float  # J
    g: np.ndarray  # dJ/dlambda

    def rows(self, with_penalty: bool) -> tuple[np.ndarray, np.ndarray]:
        """(c, A) of the rows in force: the goal's, and the penalty row where it is in the step."""
        if with_penalty and self.a_pen is not None:
            return np.append(self.c, self.c_pen), np.vstack((self.A, self.a_pen))
        return self.c, self.A


def model(planner, evaluation) -> Model:
    """The objective, the goal's rows and the penalty row at an evaluation (with its Jacobians)."""
    problem = planner.problem
    objective = problem.objective
    target = planner.penalty_goal
    c = problem.target.error(evaluation.final_state)
    A = problem.target.jacobian(evaluation.final_state) @ evaluation.jacobian
    c_pen, a_pen = -np.inf, None
    if problem.penalty and evaluation.penalty > 0:
        c_pen = float(np.log(evaluation.penalty / target))
        if evaluation.penalty > ROW_ACTIVATION * target:
            rho = planner.settings.regularization * target
            a_pen = (evaluation.penalty_gradient + rho * evaluation.cost_gradients[REGULARIZER]) / evaluation.penalty
    return Model(c, A, c_pen, a_pen, objective.value(evaluation.costs[OBJECTIVE]),
                 objective.gradient(evaluation.cost_gradients[OBJECTIVE]))


def _kkt(H: np.ndarray, g: np.ndarray, A: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(d, nu) of min g^T d + d^T H d / 2 s.t. c + A d = 0 (H positive definite)."""
    s, r = H.shape[0], A.shape[0]
    K = np.block([[H, A.T], [A, np.zeros((r, r))]])
    rhs = np.concatenate((-g, -c))
    try:
        solution = np.linalg.solve(K, rhs)
    except np.linalg.LinAlgError:
        solution = np.linalg.lstsq(K, rhs, rcond=RCOND)[0]
    return solution[:s], solution[s:]


def step(H: np.ndarray, m: Model, horizon=None) -> tuple[np.ndarray, np.ndarray, bool, tuple | None]:
    """The quadratic program's step d, the multipliers, whether the penalty row is in it, and the
    free horizon's bound row (column, T - bound, bound) where the step would take T across a bound
    (``horizon``: (column, T, :class:`~uaplan.horizon.FreeHorizon`), None for a fixed horizon)."""
    d, nu = _kkt(H, m.g, m.A, m.c)
    with_penalty = False
    if m.a_pen is not None and not (m.c_pen <= 0 and m.c_pen + m.a_pen @ d <= 0):
        c, A = m.rows(True)
        d2, nu2 = _kkt(H, m.g, A, c)
        if m.c_pen > 0 or nu2[-1] >= 0:  # the bound holds the step back (or must be restored)
            d, nu, with_penalty = d2, nu2, True
    if horizon is None:
        return d, nu, with_penalty, None
    column, T, bounds = horizon
    if bounds.contains(T + d[column]):
        return d, nu, with_penalty, None
    limit = bounds.max if T + d[column] > bounds.max else bounds.min
    bound_row = (column, T - limit, limit)
    c, A = _with_bound(m.rows(with_penalty), bound_row)
    d, nu = _kkt(H, m.g, A, c)
    return d, nu, with_penalty, bound_row


def _with_bound(rows: tuple[np.ndarray, np.ndarray], bound_row: tuple | None) -> tuple[np.ndarray, np.ndarray]:
    """The rows in force with the free horizon's bound row T + d_T = bound appended."""
    c, A = rows
    if bound_row is None:
        return c, A
    column, gap, _ = bound_row
    e = np.zeros(A.shape[1])
    e[column] = 1.0
    return np.append(c, gap), np.vstack((A, e))


def optimality(m: Model, with_penalty: bool, bound_row: tuple | None = None) -> float:
    """||g + A^T nu|| / ||g|| with the least-squares multipliers nu of the rows in force (with a
    free horizon's bound row where T is held on a bound)."""
    if bound_row is not None and abs(bound_row[1]) > AT_BOUND * bound_row[2]:
        bound_row = None  # T is not on its bound yet: the row only ends the step there
    _, A = _with_bound(m.rows(with_penalty), bound_row)
    norm = float(np.linalg.norm(m.g))
    if norm == 0.0:
        return 0.0
    nu = np.linalg.lstsq(A.T, -m.g, rcond=RCOND)[0]
    return float(np.linalg.norm(m.g + A.T @ nu)) / norm


def initial_hessian(problem, lam: np.ndarray, m: Model) -> np.ndarray:
    """The exact Hessian of the control-effort terms in lambda (constant at a fixed horizon),
    plus a scaled identity for the others and for a free horizon's T (BFGS learns them, and the
    constraints' curvature)."""
    size = lam.size
    s = problem.parameter_size
    _, horizon = problem.split_plan(lam)
    basis = problem.at_horizon(horizon).basis
    H = np.zeros((size, size))
    scale = 0.0
    settings = problem.settings
    pieces = piece_steps(settings, 1)
    cuts = np.linspace(0.0, basis.horizon, len(pieces) + 1)
    for weight, cost in problem.objective.terms:
        if isinstance(cost, ControlEffort):
            weights = np.ones(problem.robot.m) if cost.weights is None else cost.weights
            H[:s, :s] += weight * sum(  # on each piece of the grid (a single one unless automatic)
                effort_gram(basis, n, INTEGRATORS[settings.integrator], weights, a, b)
                for n, a, b in zip(pieces, cuts[:-1], cuts[1:]))
        else:
            scale += weight
    if scale or not np.any(H):
        magnitude = abs(m.cost) / max(1.0, float(lam[:s] @ lam[:s]))
        H[:s, :s] += max(magnitude, 1e-8) * np.eye(s)
    if size > s:  # T: the objective's size over T^2
        H[s, s] = max(abs(m.cost) / horizon ** 2, 1e-8)
    return H


def bfgs(H: np.ndarray, s: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Powell's damped BFGS update of H (it stays positive definite)."""
    Hs = H @ s
    sHs = float(s @ Hs)
    if sHs <= 0.0:
        return H
    sy = float(s @ y)
    if sy < 0.2 * sHs:
        theta = 0.8 * sHs / (sHs - sy)
        y = theta * y + (1.0 - theta) * Hs
        sy = float(s @ y)
    return H - np.outer(Hs, Hs) / sHs + np.outer(y, y) / sy


def _lagrangian(m: Model, nu: np.ndarray, with_penalty: bool) -> float:
    """J + nu^T c on the rows in force: on the plans (c ~ 0) the objective, with the first-order
    effect of what the restoration leaves of c taken out (the line search compares these)."""
    c, _ = m.rows(with_penalty)
    return m.cost + float(nu[: c.size] @ c)


def restore(planner, lam: np.ndarray, evaluation):
    """Back onto the plans: Gauss-Newton steps of the iteration (19) (full steps, the planner's
    own rows) until ||e|| <= ``RESTORE_AIM`` times the tolerance; (lambda, evaluation, steps) or
    None where that takes more than ``RESTORE_STEPS`` or the motion stops being finite."""
    aim = RESTORE_AIM * planner.settings.tolerance
    for steps in range(RESTORE_STEPS + 1):
        if not evaluation.finite:
            return None
        e = planner.error(evaluation)
        if float(np.linalg.norm(e)) <= aim:
            return lam, evaluation, steps
        if steps == RESTORE_STEPS:
            return None
        lam = lam + planner.direction(planner.jacobian(evaluation), e, lam)
        evaluation = planner.end_point_map(lam, jacobian=True)
    return None


def optimize(planner, lam: np.ndarray, evaluation, history: list, budget: int):
    """The optimality phase from a plan ``lam`` (its ``evaluation`` with Jacobians) on the
    single-shooting map: (status, lambda, evaluation, optimality) after at most ``budget``
    iterations, each appended to ``history`` and reported as phase ``optimization``.

    Each iteration takes the quadratic program's step, brings the trial back onto the plans
    (:func:`restore`) and accepts it where the objective fell by Armijo's fraction of the
    predicted decrease, halving the step otherwise; the iterates stay plans."""
    settings = planner.settings
    shooting = planner.end_point_map
    restored = restore(planner, lam, evaluation)
    if restored is not None:
        lam, evaluation, _ = restored
    m = model(planner, evaluation)
    problem = planner.problem
    H = initial_hessian(problem, lam, m)
    column = problem.parameter_size
    first = 1.0  # the first trial's step factor
    for taken in range(budget + 1):  # the last pass only judges the last step
        horizon = None if problem.free_horizon is None else (column, float(lam[column]), problem.free_horizon)
        d, nu, with_penalty, bound_row = step(H, m, horizon)
        measure = optimality(m, with_penalty, bound_row)
        norm = float(np.linalg.norm(planner.error(evaluation)))
        if norm <= settings.tolerance and measure <= settings.optimality_tolerance:
            return Status.CONVERGED, lam, evaluation, measure
        if taken == budget:
            break
        slope = min(float(m.g @ d), 0.0)
        merit = _lagrangian(m, nu, with_penalty)
        alpha, trials, found = first, 0, None
        while trials < MAX_TRIALS:
            trials += 1
            back = restore(planner, lam + alpha * d, shooting(lam + alpha * d, jacobian=True))
            if back is not None:
                trials += back[2]  # the restoration's evaluations
                trial_model = model(planner, back[1])
                if _lagrangian(trial_model, nu, with_penalty) <= merit + ARMIJO * alpha * slope:
                    found = back[0], back[1], trial_model
                    break
            alpha *= 0.5
        if found is None:
            return (Status.SUBOPTIMAL if norm <= settings.tolerance else Status.STALLED), lam, evaluation, measure
        new_lam, evaluation, new = found
        first = min(1.0, WARM * alpha)
        (_, rows), (_, new_rows) = m.rows(with_penalty), new.rows(with_penalty)
        if new_rows.shape == rows.shape:  # (the curvature on one grid, before any refinement)
            mu = nu[: rows.shape[0]]  # (a free horizon's bound row is linear: no curvature)
            H = bfgs(H, new_lam - lam, (new.g + new_rows.T @ mu) - (m.g + rows.T @ mu))
        finer = planner.check_grid(shooting, new_lam, evaluation)
        if finer is not None:  # the automatic grid, refined for the motion: on from here on it
            shooting = finer[0]
            back = restore(planner, new_lam, shooting(new_lam, jacobian=True))
            if back is None:
                return Status.STALLED, lam, shooting(lam, jacobian=True), measure
            new_lam, evaluation, _ = back
            new = model(planner, evaluation)
        lam, m = new_lam, new
        if planner.record(evaluation, alpha, trials, "optimization", history, optimality(m, with_penalty, bound_row)):
            return Status.STOPPED, lam, evaluation, optimality(m, with_penalty, bound_row)
    return (Status.SUBOPTIMAL if norm <= settings.tolerance else Status.MAX_ITERATIONS), lam, evaluation, measure
