"""Feedback gains along a plan: the discrete Riccati recursion, the zero-order hold, the gains'
layout."""

import os

import numpy as np
import pytest
from conftest import EXAMPLES

import uaplan
from uaplan.errors import ProblemError
from uaplan.tracking import Gains, TrackingWeights, riccati, tracking_gains, zero_order_hold


def test_the_zero_order_hold_of_a_double_integrator_is_its_closed_form():
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    Phi, Gamma = zero_order_hold(A, B, 0.01)
    np.testing.assert_allclose(Phi, [[1.0, 0.01], [0.0, 1.0]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(Gamma, [[0.5e-4], [0.01]], rtol=1e-13)


def test_the_riccati_recursion_on_a_long_horizon_reaches_the_discrete_are():
    """An unstable LTI system (the linearized upright pendulum with a cart): far from the end,
    the recursion's P and gain are those of scipy's solve_discrete_are."""
    from scipy.linalg import solve_discrete_are

    A = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 49.05, 0.0]])
    B = np.array([[0.0], [1.0], [0.0], [-5.0]])
    Phi, Gamma = zero_order_hold(A, B, 0.001)
    Q, R = np.diag([10.0, 1.0, 10.0, 1.0]), np.array([[0.01]])
    N = 6000
    K, P0 = riccati(np.repeat(Phi[None], N, 0), np.repeat(Gamma[None], N, 0), Q, R, 1000.0 * np.eye(4))
    P = solve_discrete_are(Phi, Gamma, Q, R)
    K_are = np.linalg.solve(R + Gamma.T @ P @ Gamma, Gamma.T @ P @ Phi)
    np.testing.assert_allclose(P0, P, rtol=1e-8)
    np.testing.assert_allclose(K[0], K_are, rtol=1e-8)
    # and the gain stabilizes it: the closed loop's spectral radius is below 1, the open loop's not
    assert max(abs(np.linalg.eigvals(Phi))) > 1.0
    assert max(abs(np.linalg.eigvals(Phi - Gamma @ K[0]))) < 1.0
    x = np.array([0.0, 0.0, 0.1, 0.0])
    for k in range(N):
        x = Phi @ x - Gamma @ (K[k] @ x)
    assert np.linalg.norm(x) < 1e-6


def _plan(name):
    task = uaplan.load_task(os.path.join(EXAMPLES, name))
    return task.problem, uaplan.plan(task.problem)


def test_gains_along_a_plan_have_the_documented_layout(tmp_path):
    problem, result = _plan("rr_friction.yaml")
    gains = tracking_gains(problem, result, rate=500.0)
    T, n, m = result.horizon, problem.robot.state_dim, problem.robot.m
    N = int(round(T * 500)) + 1
    assert gains.t.shape == (N,) and gains.t[0] == 0.0 and gains.t[-1] == T
    assert gains.K.shape == (N, m, n) and gains.x.shape == (N, n) and gains.u.shape == (N, m)
    assert gains.tau.shape == (N, m) and gains.input == "acceleration"
    np.testing.assert_allclose(gains.x[0], problem.start, atol=1e-12)
    np.testing.assert_allclose(gains.x[-1], problem.goal, atol=1e-5)
    np.testing.assert_allclose(gains.u, problem.basis.controls(result.lam, gains.t, m), atol=1e-12)
    np.testing.assert_allclose(gains.tau[5], problem.system.torque(gains.x[5], gains.u[5]), atol=1e-12)
    # the law: at the reference it returns the reference input, and K is minus the LQR gain
    np.testing.assert_allclose(gains.control(gains.t[7], gains.x[7]), gains.u[7], atol=1e-12)
    path = gains.save(tmp_path / "gains.npz")
    with np.load(path) as saved:
        assert sorted(saved.files) == ["K", "input", "t", "tau", "u", "x"]
        np.testing.assert_array_equal(saved["K"], gains.K)
        assert str(saved["input"]) == "acceleration"


def test_tracking_weights_are_validated():
    with pytest.raises(ProblemError, match="tracking.control"):
        TrackingWeights(control=0.0).matrices(4, 1)
    with pytest.raises(ProblemError, match="tracking.state"):
        TrackingWeights(state=[1.0, 2.0]).matrices(4, 1)
    with pytest.raises(ProblemError, match="tracking.final"):
        TrackingWeights(final=float("nan")).matrices(4, 1)
    Q, R, Qf = TrackingWeights(state=[1, 2, 3, 4]).matrices(4, 1)
    assert np.diag(Q).tolist() == [1, 2, 3, 4] and R[0, 0] == 0.01 and Qf[0, 0] == 1000.0


def test_a_rate_that_asks_for_too_many_ticks_is_refused():
    problem, result = _plan("rr_friction.yaml")
    with pytest.raises(ProblemError, match="rate"):
        tracking_gains(problem, result, rate=1e9)
    assert isinstance(tracking_gains(problem, result, rate=50.0), Gains)


# ---- the true robot and the Monte-Carlo check ---------------------------------------------------
def test_the_plant_without_error_under_the_torque_law_moves_as_the_model_says(rng):
    """ABA on the unscaled model with the friction added, under tau of the feedback law (3):
    the active joints accelerate by u and the passive ones as (4) says (Pinocchio's ABA against
    the CRBA/RNEA model of uaplan.control_system)."""
    from uaplan.closed_loop import Plant

    problem, _ = _plan("rrr_two_passive.yaml")
    robot, system = problem.robot, problem.system
    plant = Plant(robot, np.ones(robot.model.njoints - 1), np.ones(robot.nv))
    for _ in range(3):
        x, u = rng.normal(size=robot.state_dim), rng.normal(size=robot.m)
        np.testing.assert_allclose(plant.derivative(x, system.torque(x, u)), system.dynamics(x, u), atol=1e-9)


def test_monte_carlo_trials_are_reproducible_and_feedback_helps():
    from uaplan.closed_loop import ModelError, simulate_closed_loop

    problem, result = _plan("rr_friction.yaml")
    gains = tracking_gains(problem, result, rate=500.0)
    error = ModelError(0.05, 0.1, 0.01)
    one = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=7)
    two = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=7)
    other = simulate_closed_loop(problem, result, gains, trials=3, error=error, rate=500.0, seed=8)
    for a, b in zip(one.closed_loop + one.open_loop, two.closed_loop + two.open_loop):
        np.testing.assert_array_equal(a.x, b.x)
    assert one.closed_loop[0].terminal_error != other.closed_loop[0].terminal_error
    assert one.statistics(True)["median"] < one.statistics(False)["median"]
    assert "closed" in one.table() and "open" in one.table()
    # without model error the closed loop ends where the plan does, up to the torque hold
    exact = simulate_closed_loop(problem, result, gains, trials=1, error=ModelError(0, 0, 0), rate=500.0)
    assert exact.statistics(True)["median"] < 1e-2
