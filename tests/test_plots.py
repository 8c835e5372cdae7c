"""Figures: every file is written, is a real PNG, and shows what it claims."""

import os

import numpy as np
import pytest

from uaplan import load_task, plan
from uaplan.plots import plot_result
from conftest import EXAMPLES


@pytest.fixture(scope="module")
def planned():
    problem = load_task(os.path.join(EXAMPLES, "rr_friction.yaml")).problem.with_settings(steps=200)
    return problem, plan(problem)


def test_all_figures_are_written(planned, tmp_path):
    from PIL import Image

    problem, result = planned
    paths = plot_result(problem, result, str(tmp_path / "figs"))
    names = sorted(os.path.basename(p) for p in paths)
    assert names == ["bounds.png", "controls.png", "convergence.png", "path.png", "states.png"]
    for path in paths:
        with Image.open(path) as image:
            assert image.format == "PNG" and image.width > 400 and image.height > 250
            pixels = np.asarray(image.convert("L"))
            assert pixels.std() > 5, f"{path} looks blank"


def test_path_is_drawn_in_the_plane_of_motion(planned):
    """RR-bar moves in the horizontal plane: the path figure uses x and y."""
    from uaplan.plots import _plane

    problem, result = planned
    robot = problem.robot
    points = np.array([robot.link_points(robot.split(x)[0])[0] for x in result.x[::10]])
    assert _plane(points) == (0, 1)
    # the end effector of RR-bar is the tip of link 2: |tip - elbow| = l2 = 0.5
    p, _ = robot.link_points(robot.split(result.x[0])[0])
    assert np.linalg.norm(p[-1] - p[-2]) == pytest.approx(0.5)
    # and the elbow sits at l1 = 0.5 from the shoulder
    assert np.linalg.norm(p[2] - p[1]) == pytest.approx(0.5)


def test_end_effector_without_tip_frame_is_end_of_uniform_rod():
    from uaplan import Robot

    robot = Robot.from_urdf("example-robot-data:double_pendulum", ["joint2"])
    joint, offset = robot.end_effector()
    assert joint == 2
    np.testing.assert_allclose(offset, 2 * np.array(robot.model.inertias[2].lever))
