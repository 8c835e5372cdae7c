"""The example scripts run as documented."""

import os
import runpy

from conftest import EXAMPLES


def test_rr_from_code_example_plans_and_plots(tmp_path):
    module = runpy.run_path(os.path.join(EXAMPLES, "rr_from_code.py"))
    assert module["main"](str(tmp_path)) == 0
    assert len(os.listdir(tmp_path)) == 5


def test_every_example_is_listed():
    listed = open(os.path.join(EXAMPLES, "README.md")).read()
    for name in os.listdir(EXAMPLES):
        if name.endswith((".py", ".yaml")):
            assert f"`{name}`" in listed, name


# ---- the task files beyond the paper's four (those are in test_planner.py) ---------------------
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from uaplan import load_task, plan  # noqa: E402
from uaplan.goals import StateGoal  # noqa: E402

PAPER = {"pr_frictionless.yaml", "pr_friction.yaml", "rr_frictionless.yaml", "rr_friction.yaml"}
#: Initial guesses an example needs (its header says so).
RESTARTS = {"rr_friction_restarts.yaml": 4}
BEYOND = sorted(n for n in os.listdir(EXAMPLES) if n.endswith(".yaml") and n not in PAPER)


@pytest.mark.parametrize("name", BEYOND)
def test_example_converges_and_verifies(name):
    problem = load_task(os.path.join(EXAMPLES, name)).problem
    result = plan(problem, restarts=RESTARTS.get(name, 1))
    assert result.success, f"{name}: {result.message}"
    v = result.verification
    assert v.terminal_error < 1e-6 and v.bounds_held
    if isinstance(problem.target, StateGoal):  # the re-simulated end state is the goal state
        np.testing.assert_allclose(v.x[-1], problem.goal, atol=1e-6)


def test_catalogue_examples_use_the_urdf_damping_and_gravity():
    for name in ("acrobot_swing_up.yaml", "pendubot_swing_up.yaml"):
        robot = load_task(os.path.join(EXAMPLES, name)).problem.robot
        np.testing.assert_allclose(robot.damping, [0.05, 0.05])  # double_pendulum's <dynamics damping>
        np.testing.assert_allclose(robot.gravity, [0, 0, -9.81])
    assert [j.name for j in load_task(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")).problem.robot.passive_joints] == ["joint1"]
    continuous = load_task(os.path.join(EXAMPLES, "continuous_revolution.yaml")).problem.robot
    assert {j.kind for j in continuous.joints} == {"continuous"}
    ur5 = load_task(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml")).problem.robot
    assert ur5.nv == 6 and [j.name for j in ur5.passive_joints] == ["wrist_1_joint"]
