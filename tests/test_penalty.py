"""The penalty's sharpness chosen from the bounds (uaplan.penalty.fitting_beta): its margin is
the closed form's, it fits in a quarter of the narrowest bound and is the least beta that does,
and the summary says what was chosen, or that a given beta does not fit."""

import math
import os

import numpy as np
import pytest

from conftest import URDF, rr_robot
import uaplan
from uaplan.penalty import DEFAULT_BETA, MARGIN_SHARE, beta_note, fitting_beta, margin, narrowest

TARGET = 0.5e-6  # the default penalty target: penalty_target 0.5 x tolerance 1e-6


@pytest.mark.parametrize("beta", [100.0, 784.0, 1e4])
def test_the_margin_is_where_a_second_near_the_bound_costs_the_target(beta):
    d = margin(beta, TARGET)
    assert math.exp(-beta * d) / beta == pytest.approx(TARGET, rel=1e-12)


def _bound(width):
    robot = rr_robot()
    return uaplan.Bound(robot.state_index("shoulder", "position"), -width / 2, width / 2, "shoulder.position")


def test_wide_bounds_keep_the_default_beta():
    assert fitting_beta([_bound(2.0)], TARGET) == DEFAULT_BETA
    assert fitting_beta([], TARGET) == DEFAULT_BETA
    clearance_like = uaplan.Bound(0, 0.01, np.inf, "one-sided")
    assert narrowest([clearance_like]) is None


@pytest.mark.parametrize("width", [0.04, 0.1, 0.3, 0.001])
def test_a_narrow_bound_gets_the_least_beta_whose_margin_fits(width):
    beta = fitting_beta([_bound(2.0), _bound(width)], TARGET)
    room = MARGIN_SHARE * width
    assert beta > DEFAULT_BETA and margin(beta, TARGET) <= room
    assert margin(beta * 0.99, TARGET) > room  # the least such beta (to its three digits)


def test_the_problem_takes_beta_from_its_bounds_unless_given():
    robot = rr_robot()
    start = robot.state({"shoulder": 0.0, "elbow": 0.3}, {})
    goal = robot.state({"shoulder": 0.01, "elbow": 0.2}, {})
    basis = uaplan.FourierBasis(2, 1.0)
    narrow = uaplan.Bound(robot.state_index("shoulder", "position"), -0.02, 0.02, "shoulder.position")
    chosen = uaplan.Problem(robot, start, goal, basis, [narrow])
    assert chosen.beta == fitting_beta([narrow], TARGET) and chosen.penalty.beta == chosen.beta
    assert "chosen from the narrowest bound (shoulder.position, width 0.04)" in chosen.beta_note
    given = uaplan.Problem(robot, start, goal, basis, [narrow], settings=uaplan.SolverSettings(beta=100.0))
    assert given.beta == 100.0 and "more than 0.25 of the narrowest bound's width" in given.beta_note
    assert f"beta {chosen.beta:g} would" in given.beta_note
    wide = uaplan.Problem(robot, start, goal, basis, [])
    assert wide.beta == DEFAULT_BETA and wide.beta_note is None
    assert beta_note([narrow], chosen.beta, TARGET, given=True) is None  # a given beta that fits: nothing


def test_the_panda_with_a_failed_wrist_gets_its_beta_from_the_fingers():
    """The new user's task (issue #33): at beta = 100 the fingers' 0.04 m range is narrower than
    the penalty's margin (0.1); the beta chosen from it keeps 0.01 (the example plans and
    verifies in tests/test_examples.py)."""
    task = uaplan.load_task(os.path.join(os.path.dirname(URDF), "examples", "panda_failed_wrist.yaml"))
    assert margin(100.0, TARGET) > 0.04
    assert task.problem.beta == fitting_beta(task.problem.bounds, TARGET) and task.problem.beta > 500
    assert "panda_finger_joint1.position, width 0.04" in task.problem.beta_note
