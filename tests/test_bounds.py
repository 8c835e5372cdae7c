"""Bounds on controls and torques, several bounds at once, and their task-file forms.

Each plan is judged by the dense DOP853 re-simulation (verification.py), where the torques come
from the feedback law (3) at the re-simulated states."""

import os

import numpy as np
import pytest
import yaml
from conftest import EXAMPLES, URDF

from uaplan import TaskError, load_task, plan, task_from_mapping


def rr_task(bounds, urdf=None):
    with open(os.path.join(EXAMPLES, "rr_frictionless.yaml")) as f:
        data = yaml.safe_load(f)
    data["bounds"] = bounds
    if urdf is not None:
        data["robot"]["urdf"] = urdf
    return task_from_mapping(data, base_dir=EXAMPLES)


def free_torque():
    """The largest shoulder torque of the unbounded RR-bar plan (4.03 N m)."""
    result = plan(rr_task([]).problem)
    assert result.success
    return float(np.abs(result.tau[:, 0]).max())


def test_torque_bound_from_the_urdf_binds_and_holds(tmp_path):
    limit = 3.3
    assert free_torque() > limit + 0.5  # the bound changes the motion
    text = open(os.path.join(URDF, "rr.urdf")).read().replace('effort="1000"', f'effort="{limit}"', 1)
    urdf = tmp_path / "rr_limited.urdf"
    urdf.write_text(text)
    task = rr_task([{"joint": "shoulder", "quantity": "torque", "urdf_limit": True}], str(urdf))
    (bound,) = task.problem.bounds
    assert (bound.kind, bound.lower, bound.upper, bound.label) == ("torque", -limit, limit, "shoulder.torque")
    result = plan(task.problem)
    assert result.success, result.message
    (report,) = result.verification.bounds
    assert report.held and report.label == "shoulder.torque"
    assert limit - 0.15 < max(-report.minimum, report.maximum) <= limit  # it binds
    # the planner's grid torques agree with the dense report
    assert np.abs(result.tau[:, 0]).max() == pytest.approx(max(-report.minimum, report.maximum), abs=2e-3)


def test_control_bound_changes_the_plan_and_holds():
    free = plan(rr_task([]).problem)
    peak = float(np.abs(free.u[:, 0]).max())  # 21.7 rad/s^2
    limit = 0.75 * peak
    result = plan(rr_task([{"joint": "shoulder", "quantity": "acceleration", "lower": -limit, "upper": limit}]).problem)
    assert result.success, result.message
    (report,) = result.verification.bounds
    # the free plan crosses the limit, the bounded one stays inside it everywhere (where inside is
    # the iteration's to find: it may end at the limit or well within)
    assert report.held and max(-report.minimum, report.maximum) <= limit
    assert np.abs(result.u[:, 0]).max() <= limit
    assert np.abs(result.lam - free.lam).max() > 0.1


def test_whole_state_and_actuator_limits_together():
    task = load_task(os.path.join(EXAMPLES, "rr_actuator_limits.yaml"))
    labels = [b.label for b in task.problem.bounds]
    assert labels == ["shoulder.position", "elbow.position", "shoulder.velocity", "elbow.velocity",
                      "shoulder.acceleration", "shoulder.torque"]
    # single shooting from lambda0 = u 1 finds a plan the torque limit shapes (multiple shooting,
    # the automatic choice, finds one 1.2 N m inside it)
    result = plan(task.problem.with_settings(integrator="rk8", steps=40, segments=1))
    assert result.success, result.message
    assert [b.label for b in result.verification.bounds] == labels
    assert all(b.held for b in result.verification.bounds)
    torque = result.verification.bounds[-1]
    assert torque.margin < 0.1  # the torque limit binds
    assert "bound shoulder.torque: [-3.3, 3.3]" in result.summary()


@pytest.mark.parametrize("bound, key, fragment", [
    ({"joint": "elbow", "quantity": "torque", "upper": 1}, "bounds[0].joint", "is passive"),
    ({"joint": "shoulder", "quantity": "jerk", "upper": 1}, "bounds[0].quantity", "position, velocity, acceleration, torque"),
    ({"joint": "shoulder", "quantity": "acceleration", "urdf_limit": True}, "bounds[0].urdf_limit", "no acceleration limits"),
    ({"joint": "shoulder", "quantity": "torque", "urdf_limit": True, "upper": 2}, "bounds[0].urdf_limit", "not both"),
    ({"joint": "shoulder", "quantity": "torque", "urdf_limit": "yes"}, "bounds[0].urdf_limit", "true or false"),
    ({"joint": "shoulder", "quantity": "torque"}, "bounds[0]", "needs 'lower', 'upper' or both"),
])
def test_bad_actuator_bounds_are_refused_with_key_and_value(bound, key, fragment):
    with pytest.raises(TaskError) as info:
        rr_task([bound])
    assert info.value.key == key and fragment in str(info.value)


def test_urdf_limit_must_exist(tmp_path):
    task = rr_task([{"joint": "all", "quantity": "velocity", "urdf_limit": True}])
    assert [(b.lower, b.upper) for b in task.problem.bounds] == [(-100, 100), (-100, 100)]
    urdf = tmp_path / "rr_no_effort.urdf"
    urdf.write_text(open(os.path.join(URDF, "rr.urdf")).read().replace('effort="1000"', 'effort="0"', 1))
    with pytest.raises(TaskError, match="no usable <limit effort>"):
        rr_task([{"joint": "shoulder", "quantity": "torque", "urdf_limit": True}], str(urdf))


def test_start_outside_a_whole_state_bound_is_refused_by_name():
    with pytest.raises(TaskError, match=r"start value elbow.position = 0.785398 is not strictly inside"):
        rr_task([{"joint": "all", "quantity": "position", "lower": -0.5, "upper": 0.5}])
