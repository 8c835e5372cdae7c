"""The URDF limits a plan leaves: found on a hand-made motion whose excess is known, left out
where the task bounds them or the URDF has none, and warned about in the summary."""

import os

import numpy as np

from conftest import EXAMPLES
import uaplan
from uaplan.urdf_limits import exceeded


def test_every_limit_left_is_found_with_what_was_reached():
    problem = uaplan.load_task(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml")).problem
    robot, tree = problem.robot, problem.robot.tree
    x = np.tile(problem.start, (5, 1))
    elbow = robot.joint("elbow_joint")
    x[2, robot.state_index("elbow_joint", "position")] = tree.upper[elbow.idx_q] + 0.25  # 3.14 + 0.25
    x[3, robot.state_index("wrist_1_joint", "velocity")] = -4.0  # the passive wrist, limit 3.2 rad/s
    tau = np.zeros((5, robot.m))
    tau[1, 0] = 151.0  # the pan joint's effort is 150 N m
    found = {(e.joint, e.quantity): e for e in exceeded(problem, x, tau)}
    assert set(found) == {("elbow_joint", "position"), ("wrist_1_joint", "velocity"), ("shoulder_pan_joint", "torque")}
    assert found[("elbow_joint", "position")].maximum == tree.upper[elbow.idx_q] + 0.25
    assert found[("wrist_1_joint", "velocity")].minimum == -4.0
    assert found[("shoulder_pan_joint", "torque")].upper == 150.0
    assert "urdf_limit: true" in found[("elbow_joint", "position")].describe()
    assert exceeded(problem, np.tile(problem.start, (5, 1)), np.zeros((5, robot.m))) == []


def test_a_bounded_quantity_is_the_tasks_to_judge():
    task = uaplan.load_task(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml"))
    problem = task.problem
    robot = problem.robot
    bounded = uaplan.Problem(robot, problem.start, problem.goal, problem.basis,
                             [uaplan.Bound(robot.state_index("elbow_joint", "position"), -10.0, 10.0,
                                           "elbow_joint.position")])
    x = np.tile(problem.start, (3, 1))
    x[1, robot.state_index("elbow_joint", "position")] = 3.5
    assert [(e.joint, e.quantity) for e in exceeded(problem, x, None)] == [("elbow_joint", "position")]
    assert exceeded(bounded, x, None) == []


def test_continuous_joints_and_missing_limits_are_no_limits():
    problem = uaplan.load_task(os.path.join(EXAMPLES, "continuous_revolution.yaml")).problem
    x = np.tile(problem.start, (3, 1))
    x[1, :] = 50.0  # far past any angle; the URDF's velocity limits are 0 there: none
    assert exceeded(problem, x, np.full((3, problem.robot.m), 1e3)) == []


def test_the_summary_warns_about_a_plan_that_leaves_a_urdf_limit():
    """The Panda with a failed wrist reaching 0.12 m: a plan inside every position limit that
    the task asks for, faster than two joints' URDF velocity limits, which it does not bound."""
    problem = uaplan.load_task(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml")).problem
    result = uaplan.plan(problem)
    assert result.success and result.urdf_limits_left == [] and "warning:" not in result.summary()
    robot = problem.robot
    slow = uaplan.Problem(robot, problem.start, problem.goal, problem.basis.with_horizon(0.4)
                          if hasattr(problem.basis, "with_horizon") else uaplan.FourierBasis(3, 0.4))
    fast = uaplan.plan(slow)
    assert fast.success
    left = fast.urdf_limits_left
    assert left, "a 0.4 s motion of the ur5 is expected to leave its 3.15 rad/s velocity limits"
    v = fast.verification
    for e in left:
        values = v.x[:, robot.state_index(e.joint, "position" if e.quantity == "position" else "velocity")] \
            if e.quantity != "torque" else fast.tau[:, [j.name for j in robot.active_joints].index(e.joint)]
        assert values.max() == e.maximum and (values.max() > e.upper or values.min() < e.lower)
        assert f"warning: {e.describe()}" in fast.summary()
