"""Smooth plus function (10) and the penalty rate."""

import math

import numpy as np
import pytest

from uaplan import Bound, Penalty, smooth_plus
from conftest import finite_difference


def test_smooth_plus_matches_paper_formula_and_limits():
    y = np.linspace(-0.3, 0.3, 61)
    beta = 30.0
    value, derivative = smooth_plus(y, beta)
    # the paper form cancels for y < 0: compare with a rounding-level tolerance
    np.testing.assert_allclose(value, y + np.log1p(np.exp(-beta * y)) / beta, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(derivative, finite_difference(lambda z: smooth_plus(z, beta)[0], y).diagonal(), atol=1e-7)
    assert smooth_plus(np.array(0.0), beta)[0] == pytest.approx(math.log(2) / beta)
    # approaches max(0, y) as beta grows, and never overflows
    np.testing.assert_allclose(smooth_plus(y, 1e6)[0], np.maximum(y, 0), atol=1e-6)
    big = smooth_plus(np.array([-1e6, 1e6]), 100.0)
    assert np.all(np.isfinite(big[0])) and big[0][1] == pytest.approx(1e6)


def test_penalty_rate_and_gradient(rng):
    bounds = [Bound(0, -0.5, 0.5, "a"), Bound(3, -1.0, 2.0, "b"), Bound(3, 0.0, math.inf, "c")]
    penalty = Penalty(bounds, 20.0, 4)
    for _ in range(10):
        x = rng.uniform(-2, 3, 4)
        value, gradient, _ = penalty.value_and_gradient(x)
        expected = sum(
            smooth_plus(x[b.index] - b.upper, 20.0)[0] + smooth_plus(b.lower - x[b.index], 20.0)[0] for b in bounds
        )
        assert value == pytest.approx(expected, rel=1e-12)
        assert penalty.value(x) == pytest.approx(value, rel=1e-12)
        np.testing.assert_allclose(gradient, finite_difference(penalty.value, x), atol=1e-6)


def test_bound_rejects_empty_interval():
    with pytest.raises(ValueError, match="lower must be < upper"):
        Bound(0, 1.0, 1.0, "x")


def test_bound_violation_and_margin():
    b = Bound(0, -1.0, 2.0)
    assert b.violation(np.array([0.0, 1.5])) == pytest.approx(-0.5)
    assert b.violation(np.array([-1.25, 1.0])) == pytest.approx(0.25)
    assert b.margin(np.array([0.0, 1.5])) == pytest.approx(0.5)


def test_penalty_on_controls_and_torques_chains_through_x_and_u(rng):
    """The torque bound's gradient goes through tau(x, u) of (3): checked by finite differences
    of the penalty rate evaluated with the control system's own torques."""
    import os

    from conftest import URDF

    from uaplan import ControlSystem, Robot

    robot = Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["wrist"], friction={"shoulder": 0.2, "wrist": 0.05})
    system = ControlSystem(robot)
    bounds = [Bound(1, -0.3, 0.4, "elbow.acceleration", "control"), Bound(0, -0.5, 0.2, "shoulder.torque", "torque"),
              Bound(1, -0.1, 0.1, "elbow.torque", "torque"), Bound(2, -1.0, 1.0, "x", "state")]
    penalty = Penalty(bounds, 10.0, robot.state_dim, robot.m)
    assert penalty.needs_torque
    for _ in range(5):
        x, u = rng.normal(size=robot.state_dim), rng.normal(size=robot.m)
        tau, dtau_dx, dtau_du = system.torque_and_jacobians(x, u)
        value, gx, gu = penalty.value_and_gradient(x, u, tau, dtau_dx, dtau_du)
        expected = sum(smooth_plus(z - b.upper, 10.0)[0] + smooth_plus(b.lower - z, 10.0)[0]
                       for b, z in zip(bounds, [u[1], tau[0], tau[1], x[2]]))
        assert value == pytest.approx(expected, rel=1e-12)

        def rate(x_, u_):
            return penalty.value(x_, u_, system.torque(x_, u_))

        np.testing.assert_allclose(gx, finite_difference(lambda y: rate(y, u), x), atol=1e-6)
        np.testing.assert_allclose(gu, finite_difference(lambda w: rate(x, w), u), atol=1e-6)


def test_bound_kind_is_checked():
    with pytest.raises(ValueError, match="kind must be one of state, control, torque"):
        Bound(0, -1.0, 1.0, "x", "effort")
