"""The PFL control system (5): closed forms of the paper, finite differences, Pinocchio's ABA."""

import numpy as np
import pinocchio as pin
import pytest

from uaplan import ControlSystem, Robot
from conftest import URDF, finite_difference, pr_closed_form, pr_robot, rr_closed_form, rr_robot


@pytest.mark.parametrize(
    "robot,closed_form,eps",
    [(pr_robot, pr_closed_form, 0.0), (pr_robot, pr_closed_form, 0.02),
     (rr_robot, rr_closed_form, 0.0), (rr_robot, rr_closed_form, 0.15)],
    ids=["pr-frictionless", "pr-friction", "rr-frictionless", "rr-friction"],
)
def test_f_and_G_match_paper_closed_forms(robot, closed_form, eps, rng):
    system = ControlSystem(robot(eps))
    for _ in range(20):
        x = rng.uniform(-3, 3, 4)
        f, G = closed_form(x, eps)
        np.testing.assert_allclose(system.drift(x), f, rtol=0, atol=1e-10)
        np.testing.assert_allclose(system.input_matrix(x), G, rtol=0, atol=1e-10)
        u = rng.normal(size=1)
        np.testing.assert_allclose(system.dynamics(x, u), f + G @ u, rtol=0, atol=1e-10)


def _robots():
    yield "pr", pr_robot(0.02)
    yield "rr", rr_robot(0.15)
    # example-robot-data double pendulum: gravity and URDF damping, either joint passive.
    yield "acrobot", Robot.from_urdf("example-robot-data:double_pendulum", ["joint1"])
    yield "pendubot", Robot.from_urdf("example-robot-data:double_pendulum", ["joint2"])
    # continuous joints: Pinocchio stores (cos, sin), the planning state the angle.
    yield "continuous", Robot.from_urdf("example-robot-data:double_pendulum_continuous", ["joint2"])
    yield "two passive", Robot.from_urdf(f"{URDF}/rrr.urdf", ["elbow", "wrist"])


@pytest.mark.parametrize("name,robot", list(_robots()), ids=[n for n, _ in _robots()])
def test_jacobians_match_finite_differences(name, robot, rng):
    system = ControlSystem(robot)
    assert np.any(robot.damping > 0) or name in ("pr", "rr")
    for _ in range(5):
        x = rng.uniform(-2, 2, robot.state_dim)
        u = rng.normal(size=robot.m)
        dx, A, B = system.dynamics_and_jacobians(x, u)
        A, B = A.copy(), B.copy()
        np.testing.assert_allclose(dx, system.dynamics(x, u), rtol=0, atol=1e-12)
        A_fd = finite_difference(lambda y: system.dynamics(y, u), x)
        B_fd = finite_difference(lambda v: system.dynamics(x, v), u)
        scale = max(1.0, np.abs(A_fd).max())
        np.testing.assert_allclose(A, A_fd, rtol=0, atol=1e-6 * scale)
        np.testing.assert_allclose(B, B_fd, rtol=0, atol=1e-6 * max(1.0, np.abs(B_fd).max()))


@pytest.mark.parametrize("name,robot", list(_robots()), ids=[n for n, _ in _robots()])
def test_feedback_torque_reproduces_planned_accelerations_through_aba(name, robot, rng):
    """tau of (3), applied with friction F = -eps dq to Pinocchio's ABA, gives ddq_a = u."""
    system = ControlSystem(robot)
    for _ in range(5):
        x = rng.uniform(-2, 2, robot.state_dim)
        u = rng.normal(size=robot.m)
        tau_a = system.torque(x, u)
        theta, v = robot.split(x)
        q = robot.configuration(theta).copy()
        tau = np.zeros(robot.nv)
        tau[robot.idx_a] = tau_a
        tau -= robot.damping * v  # aba ignores model.damping
        ddq = pin.aba(robot.model, robot.model.createData(), q, v, tau)
        np.testing.assert_allclose(ddq[robot.idx_a], u, rtol=0, atol=1e-9)
        np.testing.assert_allclose(ddq[robot.idx_b], system.dynamics(x, u)[robot.x_vb], rtol=0, atol=1e-9)


def test_active_friction_changes_torque_not_motion(rng):
    """Friction on an active joint is compensated by the feedback (3)."""
    plain = ControlSystem(rr_robot(0.1))
    rubbed = ControlSystem(Robot.from_urdf(rr_robot().source, ["elbow"], friction={"elbow": 0.1, "shoulder": 0.3}))
    x = rng.uniform(-2, 2, 4)
    u = rng.normal(size=1)
    np.testing.assert_allclose(rubbed.dynamics(x, u), plain.dynamics(x, u), atol=1e-12)
    np.testing.assert_allclose(rubbed.torque(x, u) - plain.torque(x, u), 0.3 * x[1], atol=1e-12)


def test_continuous_joint_uses_unwrapped_angle(rng):
    """A continuous joint behaves exactly like the revolute one at the same angle, 2 pi apart too."""
    continuous = ControlSystem(Robot.from_urdf("example-robot-data:double_pendulum_continuous", ["joint2"]))
    x = rng.uniform(-2, 2, 4)
    u = rng.normal(size=1)
    shifted = x.copy()
    shifted[[0, 2]] += 2 * np.pi
    np.testing.assert_allclose(continuous.dynamics(shifted, u), continuous.dynamics(x, u), atol=1e-10)
    revolute = ControlSystem(Robot.from_urdf("example-robot-data:double_pendulum", ["joint2"]))
    np.testing.assert_allclose(continuous.dynamics(x, u), revolute.dynamics(x, u), rtol=1e-6, atol=1e-8)
