"""The end-point map (7) and its Jacobian (18): finite differences and a dense re-simulation."""

import numpy as np
import pytest

from uaplan import Bound, ControlSystem, EndPointMap, FourierBasis, Penalty, Problem, SolverSettings, verify
from conftest import URDF, finite_difference, pr_robot, rr_robot
from uaplan import Robot
from uaplan.integrators import INTEGRATORS, RK4


def _map(robot, x0, bounds, steps=150, harmonics=3, horizon=1.0, beta=100.0, integrator=RK4):
    return EndPointMap(
        ControlSystem(robot), FourierBasis(harmonics, horizon), np.asarray(x0, float), steps,
        Penalty(bounds, beta, robot.state_dim, robot.m), integrator,
    )


CASES = {
    # a bound the motion crosses, so the penalty and its gradient are far from zero
    "pr": (pr_robot(0.02), [0, 0, -np.pi / 2, 0], [Bound(0, -0.05, 0.05, "cart"), Bound(3, -20, 1.0, "w")]),
    "rr": (rr_robot(0.15), [0, 0, np.pi / 4, 0], [Bound(1, -0.5, 0.5, "v")]),
    "two passive": (Robot.from_urdf(f"{URDF}/rrr.urdf", ["elbow", "wrist"]), [0, 0, 0.3, -0.2, 0, 0], [Bound(2, -0.2, 0.4, "e")]),
    # control and torque bounds: the penalty depends on u and on tau(x, u)
    "pr torque": (pr_robot(0.02), [0, 0, -np.pi / 2, 0],
                  [Bound(0, -0.3, 0.3, "u", "control"), Bound(0, -0.05, 0.05, "tau", "torque")]),
    "rrr torque": (Robot.from_urdf(f"{URDF}/rrr.urdf", ["wrist"], friction={"shoulder": 0.3, "wrist": 0.05}),
                   [0.1, 0, 0.3, 0, -0.2, 0], [Bound(0, -0.02, 0.02, "t1", "torque"), Bound(1, -0.01, 0.03, "t2", "torque")]),
}


@pytest.mark.parametrize("integrator", ["rk4", "rk8"])
@pytest.mark.parametrize("name", CASES)
def test_jacobian_is_derivative_of_discrete_map(name, integrator, rng):
    robot, x0, bounds = CASES[name]
    end_point_map = _map(robot, x0, bounds, integrator=INTEGRATORS[integrator])
    lam = rng.normal(scale=0.7, size=end_point_map.parameter_size)
    traj = end_point_map(lam, jacobian=True)
    assert traj.penalty > 1e-4, "the test needs an active penalty"

    def outputs(parameters):
        t = end_point_map(parameters)
        return np.concatenate((t.final_state, [t.penalty, t.costs[0]]))

    J = np.vstack((traj.jacobian, traj.penalty_gradient, traj.cost_gradients[0]))
    J_fd = finite_difference(outputs, lam, h=1e-6)
    np.testing.assert_allclose(J, J_fd, rtol=0, atol=2e-7 * max(1.0, np.abs(J).max()))
    forward = end_point_map(lam)
    np.testing.assert_allclose(traj.x, forward.x, atol=1e-13)
    assert traj.penalty == pytest.approx(forward.penalty, rel=1e-12)


def test_rk8_needs_far_fewer_steps_than_rk4(rng):
    robot = rr_robot(0.15)
    problem = Problem(robot, [0, 0, np.pi / 4, 0], [0, 0, 0, 0], FourierBasis(4, 2.0))
    lam = rng.normal(scale=0.5, size=problem.parameter_size)
    dense = verify(problem, lam).x[-1]
    rk8 = problem.with_settings(integrator="rk8", steps=60).end_point_map()(lam)
    rk4 = problem.with_settings(steps=60).end_point_map()(lam)
    assert np.abs(rk8.final_state - dense).max() < 1e-7 < np.abs(rk4.final_state - dense).max()


def test_rk4_end_point_agrees_with_dense_resimulation(rng):
    """With 1000 steps the fixed-step RK4 end point is within 1e-6 of DOP853 at tight tolerances."""
    robot = rr_robot(0.15)
    problem = Problem(robot, [0, 0, np.pi / 4, 0], [0, 0, 0, 0], FourierBasis(4, 2.0),
                      settings=SolverSettings(integrator="rk4"))
    lam = rng.normal(scale=0.5, size=problem.parameter_size)
    traj = problem.end_point_map(1000)(lam)
    dense = verify(problem, lam)
    np.testing.assert_allclose(traj.final_state, dense.x[-1], atol=1e-6)
    # and a coarse grid is measurably worse: the comparison can fail
    coarse = problem.end_point_map(20)(lam)
    assert np.abs(coarse.final_state - dense.x[-1]).max() > 1e-5


def test_penalty_integral_matches_quadrature_of_dense_motion(rng):
    robot, x0, bounds = CASES["pr"]
    end_point_map = _map(robot, x0, bounds, steps=2000)
    lam = rng.normal(scale=0.7, size=end_point_map.parameter_size)
    traj = end_point_map(lam)
    penalty = Penalty(bounds, 100.0, robot.state_dim)
    rates = np.array([penalty.value(x) for x in traj.x])
    assert traj.penalty == pytest.approx(np.trapezoid(rates, traj.t), rel=1e-4)
    assert traj.costs[0] == pytest.approx(np.trapezoid(np.sum(traj.x**2, axis=1), traj.t), rel=1e-4)


def test_non_finite_motion_is_reported_not_raised():
    robot, x0, bounds = CASES["pr"]
    end_point_map = _map(robot, x0, bounds, steps=50)
    lam = np.zeros(end_point_map.parameter_size)
    lam[0] = 1e200
    traj = end_point_map(lam, jacobian=True)
    assert not traj.finite
