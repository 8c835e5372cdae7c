"""The compiled kernel against the Python reference kernel, to rounding level.

Skipped where the kernel was not built, unless UAPLAN_REQUIRE_KERNEL is set (as CI does), so a
silently failed build cannot pass.
"""

import os

import numpy as np
import pytest

from uaplan import Bound, FourierBasis, Problem, Robot, SolverSettings
from uaplan.kernel import compiled_available
from conftest import URDF, pr_robot, rr_robot

if not compiled_available():
    if os.environ.get("UAPLAN_REQUIRE_KERNEL"):
        pytest.fail("the compiled kernel is required (UAPLAN_REQUIRE_KERNEL) but was not built", pytrace=False)
    pytest.skip("compiled kernel not built", allow_module_level=True)

ROBOTS = {
    "pr": lambda: pr_robot(0.02),
    "rr": lambda: rr_robot(0.15),
    "acrobot": lambda: Robot.from_urdf("example-robot-data:double_pendulum", ["joint1"]),
    "continuous": lambda: Robot.from_urdf("example-robot-data:double_pendulum_continuous", ["joint2"]),
    "two passive": lambda: Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["elbow", "wrist"]),
    "ur5": lambda: Robot.from_urdf("example-robot-data:ur5", ["wrist_1_joint"]),
}


@pytest.mark.parametrize("bounded", ["states", "controls and torques"])
@pytest.mark.parametrize("integrator", ["rk4", "rk8"])
@pytest.mark.parametrize("name", ROBOTS)
def test_compiled_kernel_equals_python_kernel(name, integrator, bounded, rng):
    robot = ROBOTS[name]()
    n = robot.state_dim
    x0 = rng.uniform(-0.5, 0.5, n)
    # bounds the motion crosses and an infinite side, so the penalty and its gradient matter
    if bounded == "states":
        bounds = [Bound(0, x0[0] - 0.05, x0[0] + 0.05, "tight"), Bound(n - 1, -np.inf, 0.5, "one-sided")]
    else:
        bounds = [Bound(0, -0.3, 0.3, "u", "control"), Bound(robot.m - 1, -0.02, 0.05, "tau", "torque")]
    problem = Problem(robot, x0, x0, FourierBasis(3, 1.0), bounds,
                      settings=SolverSettings(steps=60, integrator=integrator))
    compiled = problem.end_point_map()
    reference = problem.with_settings(kernel="python").end_point_map()
    assert compiled.kernel == "compiled" and reference.kernel == "python"
    lam = rng.normal(scale=0.8, size=problem.parameter_size)
    a, b = compiled(lam, jacobian=True), reference(lam, jacobian=True)
    assert b.penalty > 1e-4
    scale = max(1.0, np.abs(b.jacobian).max())
    np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-12 * max(1.0, np.abs(b.x).max()))
    np.testing.assert_allclose(a.jacobian, b.jacobian, rtol=0, atol=1e-11 * scale)
    assert a.penalty == pytest.approx(b.penalty, rel=1e-11)
    assert a.regularization == pytest.approx(b.regularization, rel=1e-12)
    np.testing.assert_allclose(a.penalty_gradient, b.penalty_gradient, rtol=0, atol=1e-11 * max(1.0, np.abs(b.penalty_gradient).max()))
    np.testing.assert_allclose(a.regularization_gradient, b.regularization_gradient, rtol=0,
                               atol=1e-11 * max(1.0, np.abs(b.regularization_gradient).max()))
    forward = compiled(lam)
    np.testing.assert_allclose(forward.x, a.x, atol=1e-14 * max(1.0, np.abs(a.x).max()))
    assert forward.jacobian is None


def test_compiled_kernel_reports_non_finite_motion():
    problem = Problem(pr_robot(), [0, 0, -np.pi / 2, 0], [0, 0, 0, 0], FourierBasis(2, 1.0),
                      settings=SolverSettings(steps=50))
    lam = np.zeros(problem.parameter_size)
    lam[0] = 1e200
    assert not problem.end_point_map()(lam, jacobian=True).finite
