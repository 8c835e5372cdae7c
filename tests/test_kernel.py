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
    np.testing.assert_allclose(a.costs, b.costs, rtol=1e-12)
    np.testing.assert_allclose(a.penalty_gradient, b.penalty_gradient, rtol=0, atol=1e-11 * max(1.0, np.abs(b.penalty_gradient).max()))
    np.testing.assert_allclose(a.cost_gradients, b.cost_gradients, rtol=0,
                               atol=1e-11 * max(1.0, np.abs(b.cost_gradients).max()))
    forward = compiled(lam)
    np.testing.assert_allclose(forward.x, a.x, atol=1e-14 * max(1.0, np.abs(a.x).max()))
    assert forward.jacobian is None


def test_compiled_kernel_reports_non_finite_motion():
    problem = Problem(pr_robot(), [0, 0, -np.pi / 2, 0], [0, 0, 0, 0], FourierBasis(2, 1.0),
                      settings=SolverSettings(steps=50))
    lam = np.zeros(problem.parameter_size)
    lam[0] = 1e200
    assert not problem.end_point_map()(lam, jacobian=True).finite


# ---- the codes shared across the boundary ---------------------------------------------------------
def test_the_kernel_exports_its_codes_and_refuses_unknown_ones():
    from uaplan import kernel
    from uaplan.constraints import KINDS
    from uaplan.costs import COSTS

    compiled = kernel._kernel
    assert set(compiled.JOINT_KINDS) == set(kernel.JOINT_KIND_NAMES)
    assert set(compiled.BOUND_KINDS) == set(KINDS)
    assert set(compiled.COST_KINDS) == set(COSTS)
    assert set(compiled.BASIS_KINDS) == {"fourier", "legendre", "bspline"}
    robot = pr_robot(0.02)
    built = kernel.select(robot, "compiled")
    steps, stages, nf = 10, 4, 3
    args = (np.zeros((steps * stages, 1)), np.zeros((steps * stages, nf)), np.zeros((4, 4)), np.ones(4) / 4, 0.1,
            np.zeros(4))
    with pytest.raises(ValueError, match="unknown bound kind code 7"):
        built.integrate(*args, [7], [0], np.zeros(1), np.ones(1), 100.0, [0], [np.zeros(0)], False, False, 0.0)
    with pytest.raises(ValueError, match="unknown cost kind code 5"):
        built.integrate(*args, [], [], np.zeros(0), np.zeros(0), 100.0, [0, 5], [np.zeros(0)] * 2, False, False, 0.0)
    with pytest.raises(ValueError, match="unknown basis kind code 9"):
        built.resimulate(np.zeros((1, 3)), 9, np.ones(1), 1.0, np.zeros(4), 1e-11, 1e-12, np.linspace(0, 1, 3),
                         np.zeros((16, 16)), np.zeros(12), np.zeros(16), np.zeros(13), np.zeros(13), np.zeros((4, 16)),
                         False, 10, 1.0)


def test_a_bound_kind_the_kernel_lacks_runs_in_python_or_is_refused(monkeypatch):
    from uaplan import ProblemError, kernel

    robot = rr_robot(0.15)
    bounds = [Bound(0, -3.0, 3.0, "shoulder.torque", "torque")]
    problem = Problem(robot, [0, 0, 0.5, 0], [0, 0, -0.5, 0], FourierBasis(2, 1.0), bounds,
                      settings=SolverSettings(steps=50))
    assert problem.end_point_map().kernel == "compiled"
    monkeypatch.setattr(kernel._kernel, "BOUND_KINDS", {"state": 0, "control": 1})  # a kernel without torques
    assert problem.end_point_map().kernel == "python"
    with pytest.raises(ProblemError, match="no TorqueBound") as info:
        problem.with_settings(kernel="compiled").end_point_map()
    assert info.value.argument == "settings.kernel"


def test_a_kernel_whose_dynamics_disagree_with_aba_is_not_used(monkeypatch):
    from uaplan import kernel

    robot = pr_robot(0.02)
    good = kernel.compiled_kernel(robot)
    assert kernel.spot_check(good, robot)

    class Off:  # the planning dynamics off by 1e-6, ABA's right
        articulated_derivative = staticmethod(good.articulated_derivative)

        @staticmethod
        def derivative(x, u):
            return np.asarray(good.derivative(x, u)) * (1 + 1e-6)

    assert not kernel.spot_check(Off, robot)
    other = pr_robot(0.02)
    monkeypatch.setattr(kernel, "compiled_kernel", lambda r: Off)
    assert kernel.select(other, "auto") is None
    with pytest.raises(kernel.UaplanError, match="against Pinocchio's ABA"):
        kernel.select(other, "compiled")


@pytest.mark.parametrize("name", ROBOTS)
def test_abas_accelerations_equal_the_python_models_at_spread_states(name):
    """The kernel's self-check holds on the Python model's own dynamics: ABA fed the torques (3)
    gives the same x' as the Python CRBA, RNEA and Schur solve (and as the compiled ones)."""
    from uaplan import ControlSystem, kernel

    robot = ROBOTS[name]()
    compiled = kernel.compiled_kernel(robot)
    system = ControlSystem(robot)
    points = kernel.spread(8, robot.state_dim + robot.m) * 2.0
    for point in points:
        x, u = point[:robot.state_dim], point[robot.state_dim:]
        reference = system.dynamics(x, u)
        np.testing.assert_allclose(compiled.articulated_derivative(x, u), reference, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(compiled.derivative(x, u), reference, rtol=1e-10, atol=1e-10)
        theta, _ = robot.split(x)
        import pinocchio as pin

        M = pin.crba(robot.model, robot.data, robot.configuration(theta))
        np.testing.assert_allclose(compiled.mass_matrix(x), np.triu(M) + np.triu(M, 1).T, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", ROBOTS)
def test_the_kernels_torques_equal_the_python_models_row_by_row(name, rng):
    from uaplan import ControlSystem, kernel
    from uaplan.result import torques

    robot = ROBOTS[name]()  # (the acrobot's and pendubot's URDF friction is on the active joint too)
    compiled = kernel.compiled_kernel(robot)
    system = ControlSystem(robot)
    X = rng.uniform(-1.0, 1.0, (25, robot.state_dim))
    U = rng.uniform(-2.0, 2.0, (25, robot.m))
    expected = np.array([system.torque(x, u) for x, u in zip(X, U)])
    np.testing.assert_allclose(compiled.torques(X, U), expected, rtol=1e-10, atol=1e-10)
    problem = Problem(robot, np.zeros(robot.state_dim), np.zeros(robot.state_dim), FourierBasis(2, 1.0))
    np.testing.assert_allclose(torques(problem, X, U), expected, rtol=1e-10, atol=1e-10)
    with pytest.raises(ValueError, match="torques"):
        compiled.torques(X, U[:3])


def test_the_spot_checks_points_are_spread_and_the_same_on_every_call():
    from uaplan.kernel import spread

    points = spread(64, 5)
    assert points.shape == (64, 5) and np.all(np.abs(points) < 1.0)
    np.testing.assert_array_equal(points, spread(64, 5))
    assert np.abs(np.corrcoef(points.T) - np.eye(5)).max() < 0.2  # no two coordinates move together
    assert np.all(points.std(axis=0) > 0.5)  # a uniform spread over [-1, 1]: std 0.577


def test_the_wheels_libraries_are_found_without_importing_pinocchio(tmp_path):
    """A checkout's kernel has its build environment's folder in its run path; kernel.py then
    loads the pin wheel's libraries from the folder above the ``pinocchio`` package."""
    import subprocess
    import sys

    code = ("import sys\nfrom uaplan import kernel\nprint(kernel._load_libraries(), 'pinocchio' in sys.modules, "
            "kernel.urdf_reader() is not None)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path), timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split() == ["True", "False", "True"]
