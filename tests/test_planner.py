"""The imbalanced Jacobian planner (19): the paper's four cases, binding bounds, failures as data.

Every plan is judged by the dense DOP853 re-simulation, not by the planner's own RK4 grid.
"""

import math
import os
import statistics
from dataclasses import replace

import numpy as np
import pytest

from uaplan import Bound, FourierBasis, Problem, Robot, SolverSettings, Status, load_task, plan
from uaplan.planner import ImbalancedJacobianPlanner, median
from conftest import EXAMPLES, URDF, pr_robot, rr_robot

# iteration bounds: measured counts with headroom, so a regression in the step control shows
PAPER_CASES = {
    "pr_frictionless.yaml": 100,
    "pr_friction.yaml": 100,
    "rr_frictionless.yaml": 40,
    "rr_friction.yaml": 40,
}


def assert_verified(result, tolerance=1e-6):
    v = result.verification
    assert result.status is Status.CONVERGED, result.summary()
    assert result.success
    assert v.terminal_error <= tolerance, result.summary()
    assert v.bounds_held and all(b.violation == 0 for b in v.bounds), result.summary()
    # the error really went down, from the first to the last iterate
    assert result.error_norms[0] > 1e3 * result.error_norms[-1]


@pytest.mark.slow
@pytest.mark.parametrize("example", PAPER_CASES)
def test_paper_example_converges_and_verifies(example):
    result = plan(load_task(os.path.join(EXAMPLES, example)).problem)
    assert_verified(result)
    assert result.iterations <= PAPER_CASES[example]


def test_rr_at_papers_gamma_converges_where_plain_iteration_diverges():
    """gamma = 0.5 from lambda0 = (1, 0, ...): the plain iteration (19) leaves the basin."""
    problem = load_task(os.path.join(EXAMPLES, "rr_frictionless.yaml")).problem.with_settings(steps=200)
    planner = ImbalancedJacobianPlanner(problem)
    lam = np.array(problem.initial)
    end_point_map = planner.end_point_map
    norms = []
    for _ in range(30):  # the paper's iteration, fixed gamma, no safeguards
        trajectory = end_point_map(lam, jacobian=True)
        e = planner.error(trajectory)
        norms.append(np.linalg.norm(e))
        lam = lam + problem.settings.gamma * planner.direction(planner.jacobian(trajectory), e)
    assert min(norms[5:]) > 1e-2, "the plain iteration was expected not to converge here"
    result = plan(problem)
    # on this coarse grid the iteration converges (the dense check is the examples' test)
    assert result.error_norms[-1] <= problem.settings.tolerance and result.iterations <= 30


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["pr", "rr"])
def test_binding_bound_converges(robot):
    """Bounds that the unbounded solution would cross: the penalty row has to do real work."""
    if robot == "pr":
        # the paper's PR-bar with friction reaches x1 = 0.53 with |x1| < 0.6; here |x1| < 0.35
        r, x0, xd, T, bound, gamma = pr_robot(0.02), [0, 0, -np.pi / 2, 0], [0, 0, np.pi / 2, 0], 1.0, Bound(0, -0.35, 0.35, "cart.position"), 0.15
        loose = Bound(0, -0.6, 0.6, "cart.position")
    else:
        # the paper's RR-bar reaches |x2| = 4.0 with |x2| < 7.5; here |x2| < 3
        r, x0, xd, T, bound, gamma = rr_robot(0.0), [0, 0, np.pi / 4, 0], [0, 0, -np.pi / 4, 0], 2.0, Bound(1, -3.0, 3.0, "shoulder.velocity"), 0.5
        loose = Bound(1, -7.5, 7.5, "shoulder.velocity")
    settings = SolverSettings(gamma=gamma, steps=1000, max_iterations=300)
    penalties = []
    problem = Problem(r, x0, xd, FourierBasis(4, T), [bound], settings=settings)
    result = plan(problem, callback=lambda it: penalties.append(it.penalty))
    assert_verified(result)
    assert result.iterations <= 120
    # it binds: the penalty rose above its target during the iteration ...
    assert max(penalties) > settings.penalty_target * settings.tolerance
    # ... and the loosely bounded plan from the same start would leave the tight bound
    loose_result = plan(Problem(r, x0, xd, FourierBasis(4, T), [loose], settings=settings.replace(steps=200)))
    reached = loose_result.verification.bounds[0]
    assert max(reached.maximum, -reached.minimum) > bound.upper


def test_non_convergence_is_a_status_not_an_exception():
    problem = load_task(os.path.join(EXAMPLES, "pr_friction.yaml")).problem.with_settings(steps=100, max_iterations=3)
    result = plan(problem)
    assert result.status is Status.MAX_ITERATIONS and not result.success
    assert result.iterations == 3 and len(result.error_norms) == 4
    assert "iteration limit" in result.message


def test_divergent_start_is_a_status_not_an_exception():
    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=50)
    lam = np.zeros(problem.parameter_size)
    lam[0] = 1e200
    problem = Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds, lam, problem.settings)
    result = plan(problem)
    assert result.status is Status.DIVERGED and not result.success
    assert "not finite" in result.message


def test_unverified_when_grid_is_too_coarse():
    """Converged on a 30-step RK4 grid, but the dense re-simulation misses the goal."""
    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=30, refinements=0)
    result = plan(problem)
    assert result.status is Status.UNVERIFIED and not result.success
    assert result.error_norms[-1] <= 1e-6 < result.verification.terminal_error
    assert "also on the refined grids" in result.message


def test_a_grid_too_coarse_is_refined_until_the_plan_verifies():
    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=30)
    reports = []
    result = plan(problem, callback=reports.append)
    assert result.success, result.message
    assert result.verification.terminal_error <= 1e-6
    # RK4's error ~ h^4: the missed error e of the 30-step plan asks for (e / 1e-7)^(1/4) times the steps
    missed = plan(problem.with_settings(refinements=0)).verification.terminal_error
    assert result.refinements == 1
    assert result.problem.settings.steps == math.ceil(30 * min(16, max(2, (missed / 1e-7) ** 0.25))) > 60
    # the history runs on: a restart entry (step 0) per refinement, iterations counted without them
    assert np.count_nonzero(result.step_sizes == 0) == 1 + result.refinements
    assert result.iterations == len(result.error_norms) - 1 - result.refinements
    # reports are numbered by steps taken: a refined grid's start repeats the count before it
    assert [r.iteration for r in reports if not r.restart] == list(range(result.iterations + 1))
    assert len(reports) == len(result.error_norms) and sum(r.restart for r in reports) == result.refinements
    np.testing.assert_allclose([r.error_norm for r in reports], result.error_norms)
    # the plan is the fine grid's: planning again on that grid from its lambda takes no step
    again = plan(replace(result.problem, initial=result.lam))
    assert again.iterations == 0 and again.success
    assert f"grid refined {result.refinements}x to {result.problem.settings.steps} steps" in result.summary()


def test_refinements_must_be_a_count():
    from uaplan import ProblemError, SolverSettings

    for bad in (-1, 1.5, True, 11):
        with pytest.raises(ProblemError, match="refinements") as info:
            SolverSettings(refinements=bad)
        assert info.value.argument == "refinements"


def test_result_torque_is_feedback_law_on_grid():
    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=100, max_iterations=2)
    result = plan(problem)
    k = 37
    np.testing.assert_allclose(result.tau[k], problem.system.torque(result.x[k], result.u[k]))
    np.testing.assert_allclose(result.u[:, 0], problem.basis.controls(result.lam, result.t, 1)[:, 0], atol=1e-12)


@pytest.mark.slow
def test_two_passive_joints_are_planned():
    """A planar three-link arm, shoulder active, elbow and wrist passive with URDF friction."""
    robot = Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["elbow", "wrist"])
    start = robot.state({"shoulder": 0.0, "elbow": np.pi / 4, "wrist": 0.0}, {})
    goal = robot.state({"shoulder": 0.5, "elbow": 0.0, "wrist": 0.3}, {})
    settings = SolverSettings(gamma=0.5, steps=800, tolerance=1e-5, max_iterations=200)
    bound = Bound(robot.state_index("shoulder", "velocity"), -8.0, 8.0, "shoulder.velocity")
    result = plan(Problem(robot, start, goal, FourierBasis(5, 3.0), [bound], settings=settings))
    assert_verified(result, tolerance=1e-5)
    assert result.iterations <= 80
    np.testing.assert_allclose(result.verification.x[-1], goal, atol=1e-5)


def test_penalty_row_is_left_out_far_from_bounds_and_logarithmic_near_them():
    problem = load_task(os.path.join(EXAMPLES, "pr_friction.yaml")).problem.with_settings(steps=100)
    planner = ImbalancedJacobianPlanner(problem)
    far = planner.end_point_map(np.array(problem.initial), jacobian=True)
    assert far.penalty < 1e-8 and planner.jacobian(far).shape == (4, 9)
    assert planner.error(far)[-1] == 0.0
    lam = np.array(problem.initial)
    lam[0] = 6.0  # drives the cart through x1 = 0.6
    near = planner.end_point_map(lam, jacobian=True)
    target = problem.settings.penalty_target * problem.settings.tolerance
    J, e = planner.jacobian(near), planner.error(near)
    assert J.shape == (5, 9) and e[-1] == pytest.approx(np.log(near.penalty / target))
    # the row is d log(x_pen + rho P* x_reg): compare with finite differences of the log penalty
    rho = problem.settings.regularization * target
    h = 1e-6
    for i in (0, 3):
        step = np.zeros(9)
        step[i] = h
        plus, minus = planner.end_point_map(lam + step), planner.end_point_map(lam - step)
        fd = (np.log(plus.penalty + rho * plus.costs[0]) - np.log(minus.penalty + rho * minus.costs[0])) / (2 * h)
        assert J[4, i] == pytest.approx(fd * (near.penalty + rho * near.costs[0]) / near.penalty, rel=1e-5)


def test_direction_is_finite_for_a_rank_deficient_jacobian():
    J = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0]])  # J J^T singular
    e = np.array([1.0, 2.0])
    from uaplan.planner import _least_squares

    d = _least_squares(J, -e)  # the planner's direction without a free horizon
    assert np.all(np.isfinite(d))
    np.testing.assert_allclose(J @ d, -e, atol=1e-12)  # consistent e: solved exactly, minimum norm
    np.testing.assert_allclose(d, -np.linalg.pinv(J) @ e, atol=1e-12)


def test_a_step_asks_the_penalty_to_fall_by_at_most_penalty_step():
    """With solver.penalty_step, far outside a bound the log row's right-hand side is capped at
    log(penalty_step); near it (and on the goal's rows) the direction is the plain J^# e."""
    PENALTY_STEP = 1000.0
    problem = load_task(os.path.join(EXAMPLES, "pr_friction.yaml")).problem.with_settings(
        steps=100, penalty_step=PENALTY_STEP)
    planner = ImbalancedJacobianPlanner(problem)
    lam = np.array(problem.initial)
    lam[0] = 6.0
    near = planner.end_point_map(lam, jacobian=True)
    J, e = planner.jacobian(near), planner.error(near)
    e[-1] = 2.0  # a penalty e^2 above its target: below the cap
    np.testing.assert_allclose(planner.direction(J, e), -np.linalg.pinv(J) @ e, rtol=1e-9, atol=1e-12)
    far = e.copy()
    far[-1] = 20.0  # a penalty e^20 above its target, as a motion through an obstacle has
    d = planner.direction(J, far)
    capped = far.copy()
    capped[-1] = np.log(PENALTY_STEP)
    np.testing.assert_allclose(J @ d, -capped, atol=1e-8 * np.abs(capped).max())
    uncapped = ImbalancedJacobianPlanner(problem.with_settings(penalty_step=None))
    np.testing.assert_allclose(J @ uncapped.direction(J, far), -far, atol=1e-8 * np.abs(far).max())


def test_the_crawl_rules_median_is_the_stdlibs():
    rng = np.random.default_rng(5)
    for n in range(1, 12):
        values = list(rng.choice([1e-4, 0.5, 1.0, 2.0], n)) if n % 3 == 0 else list(rng.normal(size=n))
        assert median(iter(values)) == statistics.median(values)
    assert median([3, 1, 2, 4]) == 2.5 and isinstance(median([1, 2]), float)
    with pytest.raises(ValueError):
        median([])
