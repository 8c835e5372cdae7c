"""Optimal plans: the objective's descent among the plans (uaplan.optimality) against a closed form
on a linear system, an independent optimizer (scipy's SLSQP) on the paper's tasks, and the
objective-free path unchanged."""

from __future__ import annotations

import os
from types import SimpleNamespace

import numpy as np
import pytest

import uaplan
from uaplan import ControlEffort, EndPointMap, FourierBasis, Penalty, StateSquared, TorqueEffort
from uaplan.integrators import INTEGRATORS, RK4
from uaplan.objective import Objective, effort_gram
from uaplan.optimality import optimize
from uaplan.result import Status
from conftest import EXAMPLES, finite_difference


class DoubleIntegrator:
    """x = (q, dq), x' = (dq, u): a linear control system standing in for uaplan's ControlSystem
    (its interface: dimensions, dynamics and their Jacobians; no robot, so no compiled kernel)."""

    state_dim, control_dim, robot = 2, 1, None
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])

    def dynamics(self, x, u):
        return self.A @ x + self.B @ u

    def dynamics_and_jacobians(self, x, u):
        return self.dynamics(x, u), self.A, self.B


def _direction(J, e, z, free_horizon, column):
    """The planner's Gauss-Newton direction: least norm, T held in its bounds."""
    from uaplan.horizon import project

    solve = lambda A, b: np.linalg.lstsq(A, b, rcond=None)[0]  # noqa: E731
    if free_horizon is None or z is None:
        return solve(J, -e)
    return project(J, -e, column, float(z[column]), free_horizon, solve)


def _stand_in_planner(goal, steps=1000, harmonics=3, T=1.0, objective=None, free_horizon=None):
    """The optimality phase's view of a planner, built from the stand-in system: its problem
    (objective, goal rows, no bounds), its settings and its single-shooting map (with a free
    horizon: of z = (lambda, T))."""
    basis = FourierBasis(harmonics, T)
    objective = objective or Objective([ControlEffort()])
    epm = EndPointMap(DoubleIntegrator(), basis, np.zeros(2), steps, Penalty([], 100.0, 2, 1), RK4, "python",
                      costs=[StateSquared(), *objective.costs])
    target = SimpleNamespace(error=lambda x: x - goal, jacobian=lambda x: np.eye(2))
    s = basis.n_functions
    problem = SimpleNamespace(objective=objective, target=target, penalty=epm.penalty,
                              robot=SimpleNamespace(m=1), basis=basis, free_horizon=free_horizon,
                              parameter_size=s)
    problem.split_plan = lambda z: (z[:s], T if free_horizon is None else float(z[s]))
    problem.at_horizon = lambda horizon: SimpleNamespace(basis=basis.with_horizon(horizon))
    if free_horizon is not None:
        epm_free = epm
        epm = lambda z, jacobian=False: epm_free(z[:s], jacobian=jacobian, horizon=z[s])  # noqa: E731
    settings = SimpleNamespace(tolerance=1e-10, optimality_tolerance=1e-9, regularization=1e-6, steps=steps,
                               integrator="rk4", pieces=None, automatic=False)
    problem.settings = settings
    history = []
    planner = SimpleNamespace(problem=problem, settings=settings, end_point_map=epm, penalty_goal=0.5e-10,
                              error=lambda ev: ev.final_state - goal, jacobian=lambda ev: ev.jacobian,
                              direction=lambda J, e, z=None: _direction(J, e, z, free_horizon, s))
    planner.record = lambda ev, alpha, trials, phase, h, optimality=np.nan: h.append(alpha) and False
    planner.check_grid = lambda shooting, z, evaluation: None  # a pinned grid
    return planner, basis, history


def test_minimum_effort_on_a_linear_system_is_the_least_norm_solution():
    """Rest to rest on a double integrator: min integral of u^2 s.t. x(T) = x_d is
    lambda = G^-1 M^T (M G^-1 M^T)^-1 x_d, with G the basis' Gram matrix and M the map
    lambda -> x(T), both integrated here by Gauss-Legendre quadrature, not by the planner's grid."""
    goal = np.array([1.0, 0.0])
    planner, basis, history = _stand_in_planner(goal)
    nodes, weights = np.polynomial.legendre.leggauss(200)
    t = 0.5 * (nodes + 1.0) * basis.horizon
    w = 0.5 * basis.horizon * weights
    phi = basis.values(t)  # (K, nf)
    G = phi.T @ (w[:, None] * phi)
    M = np.vstack((((basis.horizon - t) * w) @ phi, w @ phi))
    exact = np.linalg.solve(G, M.T @ np.linalg.solve(M @ np.linalg.solve(G, M.T), goal))
    lam0 = np.zeros(basis.n_functions)
    status, lam, evaluation, optimality = optimize(planner, lam0, planner.end_point_map(lam0, jacobian=True),
                                                   history, 20)
    assert status is Status.CONVERGED and optimality <= 1e-9 and len(history) <= 3
    np.testing.assert_allclose(lam, exact, rtol=0, atol=1e-8)
    assert evaluation.costs[1] == pytest.approx(exact @ G @ exact, rel=1e-9)


def _least_norm_at_unit_horizon(basis, goal):
    """(lambda, G): the least-effort rest-to-rest plan of the double integrator at T = 1 and the
    basis' Gram matrix there, by 200-point Gauss-Legendre quadrature."""
    nodes, weights = np.polynomial.legendre.leggauss(200)
    t = 0.5 * (nodes + 1.0)
    phi = basis.with_horizon(1.0).values(t)
    G = phi.T @ (0.5 * weights[:, None] * phi)
    M = np.vstack((((1.0 - t) * 0.5 * weights) @ phi, (0.5 * weights) @ phi))
    return np.linalg.solve(G, M.T @ np.linalg.solve(M @ np.linalg.solve(G, M.T), goal)), G


def test_effort_plus_weighted_duration_with_a_free_horizon_has_its_closed_form_horizon():
    """Rest to rest over a distance D on a double integrator, minimizing J = integral u^2 + w T
    with T free: by time scaling the least-norm effort at horizon T is E1 D^2 / T^3 (E1 the
    least-norm effort at T = 1, by Gauss-Legendre quadrature as above), so
    T* = (3 E1 D^2 / w)^(1/4), and J* = E1 D^2 / T*^3 + w T*."""
    from uaplan.costs import Duration
    from uaplan.horizon import FreeHorizon

    D, w = 1.0, 2.0
    goal = np.array([D, 0.0])
    planner, basis, history = _stand_in_planner(goal, objective=Objective([ControlEffort(), (w, Duration())]),
                                                free_horizon=FreeHorizon(0.2, 5.0))
    least, G = _least_norm_at_unit_horizon(basis, goal)
    E1 = least @ G @ least
    T_star = (3.0 * E1 * D ** 2 / w) ** 0.25
    # a plan at T = 1 to start from (the least-norm one), away from T*
    z0 = np.append(least, 1.0)
    status, z, evaluation, optimality = optimize(planner, z0, planner.end_point_map(z0, jacobian=True), history, 60)
    assert status is Status.CONVERGED and optimality <= 1e-9
    assert z[-1] == pytest.approx(T_star, rel=1e-7)
    assert planner.problem.objective.value(evaluation.costs[1:]) == pytest.approx(E1 * D ** 2 / T_star ** 3
                                                                                + w * T_star, rel=1e-9)


def test_effort_alone_with_a_free_horizon_ends_on_its_longest_horizon():
    """The least-norm effort E1 D^2 / T^3 falls with T, so with T free in [0.5, 2] the optimum
    is on the bound T = 2, held there by the bound row, optimal with it (relative projected
    gradient ~ 0 with the row), at the closed-form effort."""
    from uaplan.horizon import FreeHorizon

    goal = np.array([1.0, 0.0])
    planner, basis, history = _stand_in_planner(goal, free_horizon=FreeHorizon(0.5, 2.0))
    least, G = _least_norm_at_unit_horizon(basis, goal)
    z0 = np.append(least, 1.0)
    status, z, evaluation, optimality = optimize(planner, z0, planner.end_point_map(z0, jacobian=True), history, 60)
    assert status is Status.CONVERGED and optimality <= 1e-9
    assert z[-1] == 2.0
    assert evaluation.costs[1] == pytest.approx(least @ G @ least / 8.0, rel=1e-9)


def test_the_effort_gram_is_the_exact_hessian_of_the_discrete_integral(rng):
    basis = FourierBasis(2, 1.5)
    epm = EndPointMap(DoubleIntegrator(), basis, np.zeros(2), 40, Penalty([], 100.0, 2, 1), RK4, "python",
                      costs=[ControlEffort([2.5])])
    H = effort_gram(basis, 40, RK4, [2.5])
    lam = rng.normal(size=basis.n_functions)
    np.testing.assert_allclose(finite_difference(lambda v: epm(v, jacobian=True).cost_gradients[0], lam), H,
                               rtol=0, atol=1e-6 * np.abs(H).max())
    assert epm(lam).costs[0] == pytest.approx(0.5 * lam @ H @ lam, rel=1e-12)


def _paper(name: str, **settings):
    task = uaplan.load_task(os.path.join(EXAMPLES, f"{name}.yaml"))
    return task.problem.with_settings(**settings) if settings else task.problem


def _slsqp(problem, lam0):
    """scipy's SLSQP on the same end-point map: min J s.t. x(T) = x_d and each bound held at
    every grid point (the way a transcription states it), from ``lam0``."""
    from scipy.optimize import minimize

    epm = problem.end_point_map()
    goal = problem.target

    def cost(lam):
        trajectory = epm(lam, jacobian=True)
        return trajectory.costs[1], trajectory.cost_gradients[1]

    def end(lam):
        return goal.error(epm(lam).final_state)

    def end_jacobian(lam):
        trajectory = epm(lam, jacobian=True)
        return goal.jacobian(trajectory.final_state) @ trajectory.jacobian

    constraints = [{"type": "eq", "fun": end, "jac": end_jacobian}]
    for bound in problem.bounds:  # state bounds on the grid points
        def margin(lam, b=bound):
            x = epm(lam).x[:, b.index]
            return np.concatenate((b.upper - x, x - b.lower))
        constraints.append({"type": "ineq", "fun": margin})
    solution = minimize(cost, lam0, jac=True, method="SLSQP", constraints=constraints,
                        options={"maxiter": 500, "ftol": 1e-12})
    return solution


@pytest.mark.slow
@pytest.mark.parametrize("name", ["pr_frictionless", "rr_friction"])
def test_minimum_effort_plans_match_an_independent_optimizer(name):
    problem = _paper(name, integrator="rk8", steps=100)
    free = uaplan.plan(problem)
    optimal = uaplan.plan(uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds,
                                         problem.initial, problem.settings, objective=ControlEffort()))
    assert optimal.success, optimal.message
    first = optimal.problem.end_point_map()(free.lam).costs[1]  # the effort of the plan found without it
    assert optimal.optimality <= 1e-6 and optimal.cost < first
    reference = _slsqp(optimal.problem, free.lam)  # from the same plan, the first found
    assert reference.success, reference.message
    assert optimal.cost <= 1.01 * reference.fun
    assert optimal.costs[-1] == optimal.cost and np.all(np.isfinite(optimal.costs))


def test_an_objective_of_weighted_terms_and_its_gradient(rng):
    problem = _paper("rr_actuator_limits", steps=60, integrator="rk6")
    weighted = uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds,
                              problem.initial, problem.settings,
                              objective=[(1.0, ControlEffort()), (0.1, TorqueEffort([2.0]))])
    assert weighted.objective.describe() == "1 x ControlEffort() + 0.1 x TorqueEffort(weights=[2.0])"
    epm = weighted.end_point_map()
    lam = rng.normal(scale=0.3, size=weighted.parameter_size)
    trajectory = epm(lam, jacobian=True)
    J = weighted.objective.value(trajectory.costs[1:])
    g = weighted.objective.gradient(trajectory.cost_gradients[1:])
    assert J == pytest.approx(trajectory.costs[1] + 0.1 * trajectory.costs[2])
    fd = finite_difference(lambda v: np.array([weighted.objective.value(epm(v).costs[1:])]), lam)[0]
    np.testing.assert_allclose(g, fd, rtol=0, atol=1e-6 * np.abs(fd).max())


def test_without_an_objective_the_plan_is_the_first_one_found():
    problem = _paper("rr_friction")
    result = uaplan.plan(problem)
    assert result.success and result.iterations == 6  # the paper's RR-bar with friction, as before the objective
    assert problem.objective is None and np.isnan(result.cost) and np.isnan(result.optimality)
    assert result.costs.shape == result.error_norms.shape and np.all(np.isnan(result.costs))


# ---- the task file's objective ----------------------------------------------------------------------
def _task(objective, **solver):
    import copy

    from conftest import PR_TASK

    data = copy.deepcopy(PR_TASK)
    if objective is not None:
        data["objective"] = objective
    data["solver"].update(solver)
    return uaplan.task_from_mapping(data)


def test_the_objective_key_in_its_forms():
    assert _task(None).problem.objective is None and _task("none").problem.objective is None
    assert _task("control_effort").problem.objective.describe() == "1 x ControlEffort()"
    both = _task({"control_effort": 1, "torque_effort": 0.1}).problem.objective
    assert both.describe() == "1 x ControlEffort() + 0.1 x TorqueEffort()"
    weighted = _task({"control_effort": {"weight": 2, "weights": {"cart": 3.0}}}).problem.objective
    assert weighted.describe() == "2 x ControlEffort(weights=[3.0])"
    assert _task("torque_effort", optimality_tolerance=1e-8).problem.settings.optimality_tolerance == 1e-8


@pytest.mark.parametrize("objective, solver, key, words", [
    ("effort", {}, "objective", "did you mean"),
    ({"control_efort": 1}, {}, "objective.control_efort", "unknown key"),
    ({"control_effort": 0}, {}, "objective.control_effort", "(0, 1e+06]"),
    ({"control_effort": 1e9}, {}, "objective.control_effort", "(0, 1e+06]"),
    ({"control_effort": "nan"}, {}, "objective.control_effort", ""),
    ({"control_effort": {"weight": -1}}, {}, "objective.control_effort.weight", "(0, 1e+06]"),
    ({"control_effort": {"weights": {"pendulum": 2}}}, {}, "objective.control_effort.weights.pendulum",
     "not an active joint"),
    ({"control_effort": {"weights": {"cart": 0}}}, {}, "objective.control_effort.weights", "(0, 1e+06]"),
    ({"control_effort": {"weigths": {}}}, {}, "objective.control_effort.weigths", "unknown key"),
    ({}, {}, "objective", "names no term"),
    ("duration", {}, "objective.duration", "free horizon"),
    ([1, 2], {}, "objective", "mapping"),
    ("control_effort", {"optimality_tolerance": 1.0}, "solver.optimality_tolerance", "[1e-12, 0.1]"),
])
def test_a_bad_objective_names_its_key(objective, solver, key, words):
    with pytest.raises(uaplan.TaskError) as info:
        _task(objective, **solver)
    assert info.value.key == key and words in str(info.value)


@pytest.mark.slow
def test_solve_with_an_objective_writes_its_cost_and_optimality(tmp_path, capsys):
    import yaml

    from conftest import PR_TASK
    from uaplan.cli import main

    data = dict(PR_TASK, objective="control_effort")
    data["solver"] = dict(PR_TASK["solver"], integrator="rk8", steps=100)
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    assert main(["solve", str(task), "-o", str(tmp_path / "r.npz")]) == 0
    out = capsys.readouterr().out
    assert "a plan is found: the objective now descends" in out and "objective 1 x ControlEffort()" in out
    saved = np.load(tmp_path / "r.npz")
    assert saved["costs"].shape == saved["error_norms"].shape and saved["optimality"] <= 1e-6
    assert saved["cost"] == saved["costs"][-1] and saved["horizon"] == 1.0
    loaded = uaplan.load_result(tmp_path / "r.npz")
    assert loaded.cost == saved["cost"] and loaded.optimality == saved["optimality"]
    assert main(["plot", str(task), str(tmp_path / "r.npz"), "--out", str(tmp_path / "figures")]) == 0


@pytest.mark.slow
def test_minimum_torque_lowers_the_integral_and_the_peak_and_matches_an_independent_optimizer():
    """rr_min_torque.yaml: the torque effort of the feedback law (3) falls below the first plan's
    without raising the peak torque, and equals the local optimum scipy's SLSQP finds from the
    first plan with the goal as its constraint (the bounds are not active there: checked)."""
    from scipy.optimize import minimize

    problem = _paper("rr_min_torque").with_settings(integrator="rk8", steps=40, segments=1)
    free = uaplan.plan(uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds,
                                      problem.initial, problem.settings))
    optimal = uaplan.plan(problem)
    assert free.success and optimal.success and optimal.optimality <= 1e-6

    def integral(result):
        return float(np.trapezoid(np.sum(result.tau**2, axis=1), result.t))

    assert integral(optimal) < 0.6 * integral(free)
    assert np.abs(optimal.tau).max() <= np.abs(free.tau).max()
    epm, goal = problem.end_point_map(), problem.target

    def cost(lam):
        trajectory = epm(lam, jacobian=True)
        return trajectory.costs[1], trajectory.cost_gradients[1]

    def end_jacobian(lam):
        trajectory = epm(lam, jacobian=True)
        return goal.jacobian(trajectory.final_state) @ trajectory.jacobian

    reference = minimize(cost, free.lam, jac=True, method="SLSQP", options={"maxiter": 500, "ftol": 1e-14},
                         constraints=[{"type": "eq", "fun": lambda lam: goal.error(epm(lam).final_state),
                                       "jac": end_jacobian}])
    assert reference.success, reference.message
    assert uaplan.verify(problem, reference.x).bounds_held  # the bounds do not bind at that optimum
    assert optimal.cost == pytest.approx(reference.fun, rel=1e-3)


def test_the_initial_hessian_is_the_effort_hessian_of_an_uneven_grid_in_pieces(rng):
    """On the automatic grid's uneven pieces, the control effort's Hessian is summed over the
    pieces: it equals finite differences of the gradient the chained map itself computes, which
    the same steps spread evenly would not."""
    from uaplan.optimality import Model, initial_hessian
    from uaplan.problem import OBJECTIVE
    from uaplan.shooting import ShootingMap

    problem = _paper("pr_min_effort", pieces=(4, 24, 8, 12), segments=1, automatic=True)
    (weight, cost), = problem.objective.terms
    assert isinstance(cost, ControlEffort) and problem.settings.steps == 48
    row = OBJECTIVE.start
    chained = ShootingMap(problem, 1)
    lam = problem.initial + 0.1 * rng.normal(size=problem.initial.size)
    H = initial_hessian(problem, lam, Model(np.zeros(0), np.zeros((0, lam.size)), -np.inf, None, 0.0,
                                            np.zeros(lam.size)))
    exact = finite_difference(lambda v: weight * chained(v, jacobian=True).cost_gradients[row], lam, h=1e-5)
    np.testing.assert_allclose(H, exact, rtol=0, atol=1e-6 * np.abs(exact).max())
    even = weight * effort_gram(problem.basis, 48, INTEGRATORS[problem.settings.integrator], np.ones(problem.robot.m))
    assert np.abs(even - exact).max() > 1e-4 * np.abs(exact).max()  # 100 times the tolerance: not the even grid
