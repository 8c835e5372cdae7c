"""The free horizon: T as an unknown, its exact derivative in both kernels, plans and time-optimal
plans with T inside [min, max]."""

import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import EXAMPLES, OUTSIDE, finite_difference, pr_robot

import uaplan
from uaplan import Bound, FourierBasis, Problem, SolverSettings
from uaplan.costs import ControlEffort, Duration, StateSquared, TorqueEffort
from uaplan.end_point_map import EndPointMap
from uaplan.errors import ProblemError
from uaplan.horizon import FreeHorizon
from uaplan.integrators import INTEGRATORS
from uaplan.kernel import compiled_available
from uaplan.objective import Objective
from uaplan.penalty import Penalty
from uaplan.result import Status
from uaplan.shooting import ShootingMap


def _kernel(kernel):
    if kernel == "compiled" and not compiled_available():
        if os.environ.get("UAPLAN_REQUIRE_KERNEL"):
            pytest.fail("the compiled kernel is required (UAPLAN_REQUIRE_KERNEL) but was not built")
        pytest.skip("compiled kernel not built")
    return kernel


BOUNDS = [Bound(0, -0.05, 0.05, "cart"), Bound(0, -0.5, 0.5, "force", "torque"), Bound(0, -2, 2, "u", "control")]


@pytest.mark.parametrize("kernel", ["python", "compiled"])
@pytest.mark.parametrize("integrator", ["rk4", "rk8"])
@pytest.mark.parametrize("segment", [(0.0, None), (0.3, 0.9)])
def test_the_horizon_column_is_the_derivative_of_the_discrete_map(kernel, integrator, segment, rng):
    """d/dT of x(T), the penalty and every cost's integral (the duration's is 1 exactly) against
    central differences of the map, over the whole horizon and over a segment with d/dx0."""
    robot = pr_robot(0.02)
    from uaplan.control_system import ControlSystem

    basis = FourierBasis(3, 1.0)
    penalty = Penalty(BOUNDS, 100.0, 4, 1)
    costs = (StateSquared(), ControlEffort(), TorqueEffort(), Duration())
    epm = EndPointMap(ControlSystem(robot), basis, np.zeros(4), 60, penalty, INTEGRATORS[integrator],
                      _kernel(kernel), *segment, costs=costs)
    assert epm.kernel == kernel
    lam = rng.normal(scale=0.7, size=7)
    T = 1.3
    r = epm(lam, jacobian=True, horizon=T, state_sensitivity=segment[0] > 0)
    assert r.jacobian.shape == (4, (4 if segment[0] > 0 else 0) + 7 + 1)

    def outputs(v):
        q = epm(lam, horizon=v[0])
        return np.concatenate((q.final_state, [q.penalty], q.costs))

    fd = finite_difference(outputs, np.array([T]))[:, 0]
    exact = np.concatenate((r.jacobian[:, -1], [r.penalty_gradient[-1]], r.cost_gradients[:, -1]))
    assert r.penalty > 1e-4
    np.testing.assert_allclose(exact, fd, rtol=0, atol=1e-7 * np.abs(fd).max())
    share = ((segment[1] or 1.0) - segment[0])
    assert r.costs[-1] == pytest.approx(share * T, rel=1e-13) and r.cost_gradients[-1, -1] == pytest.approx(share)
    # evaluated at the basis' own horizon (horizon=None) the map has no d/dT column
    fixed = epm(lam, jacobian=True, horizon=None, state_sensitivity=segment[0] > 0)
    assert fixed.jacobian.shape[1] == r.jacobian.shape[1] - 1


@pytest.mark.parametrize("kernel", ["python", "compiled"])
def test_the_map_at_a_horizon_is_the_map_of_the_basis_scaled_to_it(kernel, rng):
    problem = Problem(pr_robot(0.02), [0, 0, -np.pi / 2, 0], [0.02, 0, np.pi / 2, 0], FourierBasis(3, 1.0), BOUNDS,
                      settings=SolverSettings(steps=80, kernel=_kernel(kernel)),
                      free_horizon=FreeHorizon(0.5, 2.0))
    lam = rng.normal(scale=0.7, size=7)
    free = problem.end_point_map()(lam, jacobian=True, horizon=1.7)
    scaled = problem.at_horizon(1.7)
    assert scaled.horizon == 1.7 and scaled.free_horizon is None
    fixed = scaled.end_point_map()(lam, jacobian=True)
    np.testing.assert_allclose(free.x, fixed.x, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(free.t, fixed.t, rtol=1e-14)
    np.testing.assert_allclose(free.jacobian[:, :-1], fixed.jacobian, rtol=1e-10, atol=1e-12)
    assert scaled.fingerprint() == problem.fingerprint()


@pytest.mark.parametrize("kernel", ["python", "compiled"])
def test_the_lifted_map_with_a_free_horizon_has_its_exact_jacobian(kernel, rng):
    problem = Problem(pr_robot(0.02), [0, 0, -np.pi / 2, 0], [0.02, 0, np.pi / 2, 0], FourierBasis(3, 1.0), BOUNDS,
                      settings=SolverSettings(steps=90, kernel=_kernel(kernel), segments=3),
                      free_horizon=FreeHorizon(0.5, 2.0, 1.2))
    shooting = ShootingMap(problem, 3)
    assert shooting.size == 7 + 1 + 2 * 4
    z = shooting.initial_point(problem.initial_plan, None)
    z[:7] = rng.normal(scale=0.7, size=7)
    assert z[7] == 1.2
    z[8:] += rng.normal(scale=0.05, size=8)
    ev = shooting(z, jacobian=True)

    def outputs(v):
        e = shooting(v)
        return np.concatenate((e.defects, e.final_state, [e.penalty], e.costs))

    J = np.vstack((ev.defect_jacobian, ev.jacobian, ev.penalty_gradient, ev.cost_gradients))
    np.testing.assert_allclose(J, finite_difference(outputs, z, h=1e-6), rtol=0, atol=3e-7 * max(1.0, np.abs(J).max()))
    assert ev.trajectory.t[-1] == pytest.approx(1.2)


def _swing_up(steps=300, **changes):
    """The paper's PR-bar swing-up with a free horizon (by default on a coarse grid)."""
    task = uaplan.load_task(os.path.join(EXAMPLES, "pr_frictionless.yaml"))
    problem = task.problem.with_settings(steps=steps)
    return Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds, problem.initial,
                   problem.settings, **changes)


def test_a_free_horizon_without_a_duration_is_one_more_freedom():
    problem = _swing_up(free_horizon=FreeHorizon(0.8, 1.5, 1.0))
    result = uaplan.plan(problem)
    assert result.success, result.summary()
    assert 0.8 <= result.horizon <= 1.5 and result.t[-1] == result.horizon
    assert result.problem.horizon == result.horizon and result.problem.fingerprint() == problem.fingerprint()
    assert result.verification.terminal_error <= problem.settings.tolerance


def test_the_free_horizon_stays_inside_its_bounds_when_the_steps_push_it_out():
    # the unconstrained iteration moves T to 1.78 from 1.0 (see the time-optimal example)
    problem = _swing_up(1000, free_horizon=FreeHorizon(0.9, 1.1, 1.0))
    seen = []
    planner = uaplan.ImbalancedJacobianPlanner(problem)
    original = planner.end_point_map.__call__

    def recording(z, jacobian=False):
        seen.append(float(z[problem.parameter_size]))
        return original(z, jacobian)

    planner.end_point_map = recording
    result = planner.solve()
    assert result.success, result.summary()
    assert min(seen) >= 0.9 and max(seen) <= 1.1 and max(seen) == pytest.approx(1.1, rel=1e-12)
    assert 0.9 <= result.horizon <= 1.1


def test_a_time_optimal_swing_up_is_a_local_optimum_slsqp_cannot_improve():
    """Minimum T under |u| <= 40 and the cart bound: converged with optimality <= 1e-6 and the
    acceleration bound reached; SLSQP (scipy) started at uaplan's plan on the same discrete
    map, goal rows as equalities and the penalty at most P*, finds nothing shorter."""
    from scipy.optimize import minimize

    bound = Bound(0, -40.0, 40.0, "cart.acceleration", "control")
    problem = _swing_up(free_horizon=FreeHorizon(0.3, 3.0, 1.0), objective=Objective([Duration()]))
    problem = Problem(problem.robot, problem.start, problem.goal, problem.basis, (*problem.bounds, bound),
                      problem.initial, problem.settings, objective=problem.objective,
                      free_horizon=problem.free_horizon)
    result = uaplan.plan(problem)
    assert result.status is Status.CONVERGED, result.summary()
    assert result.optimality <= 1e-6 and result.cost == pytest.approx(result.horizon)
    reached = next(b for b in result.verification.bounds if b.label == "cart.acceleration")
    assert reached.held and reached.margin < 0.01 * 40
    shooting = ShootingMap(problem, 1)
    target = problem.settings.penalty_target * problem.settings.tolerance
    z0 = np.append(result.lam, result.horizon)
    cache = {}

    def at(z):
        key = z.tobytes()
        if key not in cache:
            cache[key] = shooting(z, jacobian=True)
        return cache[key]

    constraints = [
        {"type": "eq", "fun": lambda z: at(z).final_state - problem.goal, "jac": lambda z: at(z).jacobian},
        {"type": "ineq", "fun": lambda z: np.array([1.0 - at(z).penalty / target]),
         "jac": lambda z: -at(z).penalty_gradient[None, :] / target},
    ]
    e_T = np.eye(z0.size)[-1]
    other = minimize(lambda z: z[-1], z0, jac=lambda z: e_T, constraints=constraints, method="SLSQP",
                     bounds=[(None, None)] * (z0.size - 1) + [(0.3, 3.0)], options={"maxiter": 200, "ftol": 1e-12})
    feasible = np.abs(at(other.x).final_state - problem.goal).max() < 1e-6 and at(other.x).penalty <= 1.01 * target
    assert not feasible or other.x[-1] >= result.horizon * (1 - 1e-4)


def test_problem_refuses_a_duration_without_a_free_horizon_and_a_start_outside_it():
    with pytest.raises(ProblemError, match="a Duration needs a free horizon"):
        _swing_up(objective=Objective([Duration()]))
    with pytest.raises(ProblemError, match="inside the free horizon"):
        _swing_up(free_horizon=FreeHorizon(1.5, 3.0))  # the basis' 1 s is outside
    with pytest.raises(ProblemError, match="must exceed horizon.min"):
        FreeHorizon(2.0, 1.0)
    with pytest.raises(ProblemError, match=r"horizon.initial"):
        FreeHorizon(1.0, 2.0, 3.0)
    with pytest.raises(ProblemError, match=r"horizon.min"):
        FreeHorizon(float("nan"), 2.0)


def _write_task(tmp_path, horizon, objective="duration", extra=""):
    text = open(os.path.join(EXAMPLES, "pr_frictionless.yaml")).read()
    text = text.replace("../urdf/pr.urdf", os.path.join(os.path.dirname(EXAMPLES), "urdf", "pr.urdf"))
    text = text.replace("horizon: 1.0", f"horizon: {horizon}")
    text = text.replace("  steps: 1000", "  steps: 300")
    text += f"objective: {objective}\n{extra}"
    path = tmp_path / "task.yaml"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize("horizon, objective, key", [
    ("{min: 2.0, max: 1.0}", "duration", "horizon.max"),
    ("{min: 0.5, max: 3.0, initial: 4}", "duration", "horizon.initial"),
    ("{min: 0.5, max: 3.0, start: 1}", "duration", "horizon.start"),
    ("{min: 0.5}", "duration", "horizon.max"),
    ("{min: 0.0, max: 3.0}", "duration", "horizon.min"),
    ("{min: 0.5, max: 1e9}", "duration", "horizon.max"),
    ("1.0", "duration", "objective.duration"),
    ("{min: 0.5, max: 3.0}", "{duration: {weights: {cart: 2}}}", "objective.duration.weights"),
])
def test_the_task_file_refuses_a_bad_free_horizon_with_exit_2(tmp_path, horizon, objective, key):
    path = _write_task(tmp_path, horizon, objective)
    out = tmp_path / "out.npz"
    run = subprocess.run([sys.executable, "-m", "uaplan.cli", "solve", path, "-o", str(out)], capture_output=True,
                         text=True, timeout=120, cwd=OUTSIDE)
    assert run.returncode == 2, run.stderr
    assert key in run.stderr and not out.exists()


def test_a_free_horizon_task_plans_saves_its_horizon_and_plots(tmp_path):
    path = _write_task(tmp_path, "{min: 0.8, max: 1.5, initial: 1.0}", "none")
    task = uaplan.load_task(path)
    assert task.problem.free_horizon == FreeHorizon(0.8, 1.5, 1.0)
    out = tmp_path / "plan.npz"
    run = subprocess.run([sys.executable, "-m", "uaplan.cli", "solve", path, "-o", str(out)], capture_output=True,
                         text=True, timeout=300, cwd=OUTSIDE)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "horizon: free in [0.8, 1.5] s" in run.stdout
    saved = np.load(out)
    assert 0.8 <= float(saved["horizon"]) <= 1.5 and float(saved["t"][-1]) == float(saved["horizon"])
    assert "planned horizon" in run.stdout
    plots = subprocess.run([sys.executable, "-m", "uaplan.cli", "plot", path, str(out), "--out", str(tmp_path)],
                           capture_output=True, text=True, timeout=300, cwd=OUTSIDE)
    assert plots.returncode == 0, plots.stderr
