"""Loading robots: joint kinds, state layout, and refusals with clear messages."""

import os

import numpy as np
import pytest

from uaplan import ModelError, Robot
from conftest import DATA, URDF


def test_state_layout_follows_paper_order_for_any_joint_order():
    # passive joint first in the URDF: x is still (q_a, dq_a, q_b, dq_b)
    robot = Robot.from_urdf("example-robot-data:double_pendulum", ["joint1"])
    assert robot.state_labels == ["joint2.position", "joint2.velocity", "joint1.position", "joint1.velocity"]
    x = robot.state({"joint1": 0.1, "joint2": 0.2}, {"joint1": 0.3, "joint2": 0.4})
    np.testing.assert_allclose(x, [0.2, 0.4, 0.1, 0.3])
    theta, v = robot.split(x)
    np.testing.assert_allclose(theta, [0.1, 0.2])
    np.testing.assert_allclose(v, [0.3, 0.4])


def test_two_passive_joints_layout():
    robot = Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["elbow", "wrist"])
    assert robot.m == 1 and robot.n_passive == 2
    assert robot.state_labels[2:4] == ["elbow.position", "wrist.position"]
    np.testing.assert_allclose(robot.damping, [0.0, 0.05, 0.02])


def test_continuous_joint_configuration():
    robot = Robot.from_urdf("example-robot-data:double_pendulum_continuous", ["joint2"])
    assert [j.kind for j in robot.joints] == ["continuous", "continuous"]
    q = robot.configuration(np.array([0.3, 2 * np.pi + 1.0]))
    np.testing.assert_allclose(q, [np.cos(0.3), np.sin(0.3), np.cos(1.0), np.sin(1.0)])


def test_friction_and_gravity_overrides():
    robot = Robot.from_urdf("example-robot-data:double_pendulum", ["joint2"], friction={"joint2": 0.7}, gravity=[0, 0, -1])
    np.testing.assert_allclose(robot.damping, [0.05, 0.7])
    np.testing.assert_allclose(robot.gravity, [0, 0, -1])


@pytest.mark.parametrize(
    "passive,match",
    [
        ([], "names no joint"),
        (["cart", "pendulum"], "names every joint"),
        (["pendlum"], r"not in the model \(joints: cart, pendulum\)"),
    ],
)
def test_bad_passive_lists_are_refused(passive, match):
    with pytest.raises(ModelError, match=match):
        Robot.from_urdf(os.path.join(URDF, "pr.urdf"), passive)


def test_singular_passive_inertia_is_refused():
    robot = Robot.from_urdf(os.path.join(DATA, "massless_tip.urdf"), ["j2"])
    with pytest.raises(ModelError, match="M_bb of the passive joints \\(j2\\) is singular"):
        robot.check_inertia(np.zeros(4))


def test_missing_urdf_and_unknown_catalogue_name():
    with pytest.raises(ModelError, match="does not exist"):
        Robot.from_urdf("no/such.urdf", ["a"])
    with pytest.raises(ModelError, match="example-robot-data has no robot 'nope'"):
        Robot.from_urdf("example-robot-data:nope", ["a"])


def test_negative_or_absurd_friction_is_refused():
    for value in (-1, 1e308, 1000.5):
        with pytest.raises(ModelError, match=r"friction of 'pendulum' must be in \[0, 1000\]"):
            Robot.from_urdf(os.path.join(URDF, "pr.urdf"), ["pendulum"], friction={"pendulum": value})
