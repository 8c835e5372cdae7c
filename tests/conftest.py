"""Shared fixtures: the shipped robots, the paper's closed forms, and file locations."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile

import numpy as np
import pytest

from uaplan import Robot

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(ROOT, "urdf")
EXAMPLES = os.path.join(ROOT, "examples")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
#: The working directory of the tests' subprocesses (``python -m uaplan.cli``, Dask's workers):
#: outside the checkout, so that they import the installed uaplan - the one under test, with its
#: compiled kernel - and not the checkout's sources ahead of it (``-m`` puts the working
#: directory first on sys.path; in CI the checkout has no kernel built in place).
OUTSIDE = tempfile.mkdtemp(prefix="uaplan-tests-cwd-")  # empty: nothing there to import
atexit.register(shutil.rmtree, OUTSIDE, True)


#: The paper's PR-bar task with friction on a 200-step grid, as a parsed task file: the base that
#: task-file tests change one entry of.
PR_TASK = {
    "robot": {"urdf": os.path.join(URDF, "pr.urdf"), "passive": ["pendulum"], "friction": {"pendulum": 0.02}},
    "horizon": 1.0,
    "start": {"cart": [0, 0], "pendulum": ["-pi/2", 0]},
    "goal": {"cart": [0, 0], "pendulum": ["pi/2", 0]},
    "bounds": [{"joint": "cart", "quantity": "position", "lower": -0.6, "upper": 0.6}],
    "control": {"basis": "fourier", "harmonics": 4, "initial": [1, 0, 0, 0, 0, 0, 0, 0, 0]},
    "solver": {"gamma": 0.15, "tolerance": "1e-6", "steps": 200},
}


def pr_robot(friction: float = 0.0) -> Robot:
    return Robot.from_urdf(os.path.join(URDF, "pr.urdf"), ["pendulum"], friction={"pendulum": friction})


def rr_robot(friction: float = 0.0) -> Robot:
    return Robot.from_urdf(os.path.join(URDF, "rr.urdf"), ["elbow"], friction={"elbow": friction})


def pr_closed_form(x, eps, g=9.81, l2=0.2, m2=0.1):
    """f(x) and G(x) of the PR-bar manipulator, paper Sec. 4.1."""
    f = np.array([x[1], 0.0, x[3], -g / l2 * np.cos(x[2]) - eps * x[3] / (l2**2 * m2)])
    G = np.array([[0.0], [1.0], [0.0], [np.sin(x[2]) / l2]])
    return f, G


def rr_closed_form(x, eps, l1=0.5, l2=0.5, m2=0.5):
    """f(x) and G(x) of the RR-bar manipulator, paper Sec. 4.2."""
    f = np.array([x[1], 0.0, x[3], -3 * l1 * x[1] ** 2 * np.sin(x[2]) / (2 * l2) - 3 * eps * x[3] / (l2**2 * m2)])
    G = np.array([[0.0], [1.0], [0.0], [-(3 * l1 * np.cos(x[2]) + 2 * l2) / (2 * l2)]])
    return f, G


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def finite_difference(fun, x, h=1e-6):
    """Central differences of a vector function: columns are d fun / d x_i."""
    x = np.asarray(x, float)
    columns = []
    for i in range(x.size):
        dx = np.zeros_like(x)
        dx[i] = h
        columns.append((np.asarray(fun(x + dx)) - np.asarray(fun(x - dx))) / (2 * h))
    return np.stack(columns, axis=-1)
