"""Task-space goals: a frame's world position (and joints at rest) as the output map k(x(T))."""

import os

import numpy as np
import pytest
import yaml
from conftest import EXAMPLES, URDF, finite_difference, rr_robot

from uaplan import ModelError, Robot, TaskError, load_task, plan, task_from_mapping
from uaplan.cli import main
from uaplan.goals import FrameGoal, StateGoal


def rr_tip(q1, q2, l1=0.5, l2=0.5):
    """Tip of the paper's RR-bar in the horizontal plane, by hand."""
    return np.array([l1 * np.cos(q1) + l2 * np.cos(q1 + q2), l1 * np.sin(q1) + l2 * np.sin(q1 + q2), 0.0])


def test_frame_position_matches_closed_form_kinematics(rng):
    robot = rr_robot()
    goal = FrameGoal(robot, "tip", [0, 0, 0])
    for _ in range(5):
        x = rng.uniform(-3, 3, 4)
        np.testing.assert_allclose(goal.point_position(x), rr_tip(x[0], x[2]), atol=1e-14)


CASES = {
    "rr tip, rest all": lambda: FrameGoal(rr_robot(), "tip", [0.1, 0.2, 0], axes="xy", rest=("shoulder", "elbow")),
    "pr tip + offset": lambda: FrameGoal(Robot.from_urdf(os.path.join(URDF, "pr.urdf"), ["pendulum"]), "pendulum_link",
                                         [0, 0, 0], point=[0.05, -0.02, 0.1]),
    "continuous": lambda: FrameGoal(Robot.from_urdf("example-robot-data:double_pendulum_continuous", ["joint2"]),
                                    "link2", [0, 0, 0], point=[0, 0, 0.2], axes="yz", rest=("joint2",)),
    "two passive": lambda: FrameGoal(Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["elbow", "wrist"]),
                                     "link3", [0, 0, 0], point=[0.3, 0, 0]),
    "ur5 tool0": lambda: FrameGoal(Robot.from_urdf("example-robot-data:ur5", ["wrist_1_joint"]), "tool0",
                                   [0, 0, 0], point=[0.0, 0.05, 0.1], rest=("wrist_1_joint",)),
}


@pytest.mark.parametrize("name", CASES)
def test_frame_jacobian_matches_finite_differences(name, rng):
    goal = CASES[name]()
    x = rng.uniform(-1.5, 1.5, goal.robot.state_dim)
    J = goal.jacobian(x)
    assert J.shape == (goal.dim, goal.robot.state_dim)
    np.testing.assert_allclose(J, finite_difference(goal.error, x, h=1e-6), atol=1e-8)


def test_state_goal_is_the_identity_map():
    robot = rr_robot()
    goal = StateGoal(robot, [0, 0, -0.5, 0])
    np.testing.assert_allclose(goal.error([1, 2, 3, 4]), [1, 2, 3.5, 4])
    np.testing.assert_array_equal(goal.jacobian(np.zeros(4)), np.eye(4))


def test_task_space_goal_is_reached_and_verified():
    task = load_task(os.path.join(EXAMPLES, "rr_reach.yaml"))
    goal = task.problem.target
    assert isinstance(goal, FrameGoal) and goal.labels == ["tip.x", "tip.y", "shoulder.velocity", "elbow.velocity"]
    result = plan(task.problem)
    assert result.success, result.message
    assert result.verification.terminal_error < 1e-6
    # independently: the re-simulated end state put through the closed-form kinematics
    end = result.verification.x[-1]
    np.testing.assert_allclose(rr_tip(end[0], end[2])[:2], [0.0, 0.8], atol=1e-6)
    np.testing.assert_allclose(end[[1, 3]], 0.0, atol=1e-6)
    # the joints end where the planner chose, not at the start
    assert abs(end[2] - np.pi / 4) > 0.1


def test_task_space_goal_on_the_command_line(tmp_path, capsys):
    figures = tmp_path / "figs"
    out = tmp_path / "reach.npz"
    assert main(["solve", os.path.join(EXAMPLES, "rr_reach.yaml"), "--plot", str(figures), "-q",
                 "--html", str(tmp_path / "reach.html"), "--output", str(out)]) == 0
    assert sorted(os.listdir(figures)) == ["controls.png", "convergence.png", "path.png", "states.png"]
    assert os.path.getsize(tmp_path / "reach.html") > 100_000
    with np.load(out) as data:
        assert list(data["goal_labels"]) == ["tip.x", "tip.y", "shoulder.velocity", "elbow.velocity"]
        assert np.abs(data["verified_goal_error"]).max() < 1e-6
        end = data["x"][-1]
        path, x = data["goal_path"], data["x"]
    np.testing.assert_allclose(rr_tip(end[0], end[2])[:2], [0.0, 0.8], atol=1e-5)  # the planner's own grid
    assert path.shape == (len(x), 3)
    np.testing.assert_allclose(path[::97], [rr_tip(xk[0], xk[2]) for xk in x[::97]], atol=1e-12)


def reach(change):
    with open(os.path.join(EXAMPLES, "rr_reach.yaml")) as f:
        data = yaml.safe_load(f)
    change(data["goal"])
    return task_from_mapping(data, base_dir=EXAMPLES)


@pytest.mark.parametrize("change, key, fragment", [
    (lambda g: g.update(frame="hand"), "goal.frame", "frames: "),
    (lambda g: g.pop("position"), "goal.position", "is required"),
    (lambda g: g.update(position=[0, 1]), "goal.position", "three numbers"),
    (lambda g: g.update(axes=["x", "w"]), "goal.axes", "among x, y, z"),
    (lambda g: g.update(rest=["knee"]), "goal.rest[0]", "not in the model (joints: shoulder, elbow)"),
    (lambda g: g.update(rest="some"), "goal.rest", "none, passive, all"),
    (lambda g: g.update(orientation=[0, 0, 0]), "goal.orientation", "unknown key"),
])
def test_bad_frame_goals_are_refused(change, key, fragment):
    with pytest.raises(TaskError) as info:
        reach(change)
    assert info.value.key == key and fragment in str(info.value)


def test_unknown_frame_in_the_api():
    with pytest.raises(ModelError, match="no frame 'hand'"):
        FrameGoal(rr_robot(), "hand", [0, 0, 0])


def test_a_goal_on_another_robot_is_refused():
    from conftest import pr_robot

    from uaplan import FourierBasis, Problem, ProblemError

    goal = FrameGoal(pr_robot(), "tip", [0, 0, 0.2])
    with pytest.raises(ProblemError, match="defined on another robot") as info:
        Problem(rr_robot(), [0, 0, 0.5, 0], goal, FourierBasis(2, 1.0))
    assert info.value.argument == "goal"


def test_check_refuses_a_point_no_posture_reaches(tmp_path, capsys):
    """RR-bar's two 0.5 m links reach 1 m from the shoulder: a point 1.2 m away is out of reach
    (issue #36, item 5), told by `uaplan check` before any iteration; 0.8 m is not."""
    text = open(os.path.join(EXAMPLES, "rr_reach.yaml")).read()
    assert "position: [0.0, 0.8, 0.0]" in text
    far = tmp_path / "far.yaml"
    far.write_text(text.replace("../urdf/rr.urdf", os.path.join(os.path.dirname(EXAMPLES), "urdf", "rr.urdf"))
                   .replace("position: [0.0, 0.8, 0.0]", "position: [0.0, 1.2, 0.0]"))
    assert main(["check", str(far)]) == 1
    out = capsys.readouterr().out
    assert "is out of reach" in out and "1.2 m from the chain's first joint" in out and "at most 1 m" in out
    assert main(["check", os.path.join(EXAMPLES, "rr_reach.yaml")]) == 0
    assert "out of reach" not in capsys.readouterr().out
