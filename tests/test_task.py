"""Task files: values, pi expressions, and errors that name the file, key and value."""

import copy
import math
import os

import numpy as np
import pytest
import yaml

from uaplan import TaskError, load_task
from conftest import EXAMPLES, PR_TASK, URDF
from uaplan.cli import main
from uaplan.task import parse_number

BASE = PR_TASK


def write(tmp_path, data, name="task.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return str(path)


def modified(change):
    data = copy.deepcopy(BASE)
    change(data)
    return data


def test_shipped_example_loads_with_paper_values():
    task = load_task(os.path.join(EXAMPLES, "pr_friction.yaml"))
    problem = task.problem
    np.testing.assert_allclose(problem.start, [0, 0, -np.pi / 2, 0])
    np.testing.assert_allclose(problem.goal, [0, 0, np.pi / 2, 0])
    assert problem.horizon == 1.0 and problem.parameter_size == 9
    assert problem.robot.damping[problem.robot.joint("pendulum").idx_v] == 0.02
    assert problem.settings.gamma == 0.15 and problem.settings.steps == 1000
    assert [(b.label, b.lower, b.upper) for b in problem.bounds] == [("cart.position", -0.6, 0.6)]


def test_yaml_strings_for_numbers(tmp_path):
    task = load_task(write(tmp_path, BASE))
    assert task.problem.settings.tolerance == 1e-6  # PyYAML reads 1e-6 as a string
    assert parse_number("3*pi/4", "k") == pytest.approx(3 * math.pi / 4)
    assert parse_number("-pi", "k") == pytest.approx(-math.pi)
    with pytest.raises(TaskError, match="expression in pi"):
        parse_number("__import__('os')", "k")


def test_urdf_is_relative_to_task_file(tmp_path):
    data = modified(lambda d: d["robot"].update(urdf=os.path.relpath(os.path.join(URDF, "pr.urdf"), tmp_path)))
    assert load_task(write(tmp_path, data)).problem.robot.joint_names == ["cart", "pendulum"]


def test_optional_initial_defaults_to_paper_lambda0(tmp_path):
    data = modified(lambda d: d["control"].pop("initial"))
    np.testing.assert_allclose(load_task(write(tmp_path, data)).problem.initial, [1] + [0] * 8)


ERRORS = {
    "unknown key": (lambda d: d.update(horizn=1), "horizn", "did you mean 'horizon'"),
    "unknown solver key": (lambda d: d["solver"].update(gama=0.1), "solver.gama", "did you mean 'gamma'"),
    "joint not in URDF": (lambda d: d["robot"].update(passive=["pole"]), "robot.passive[0]", "joints: cart, pendulum"),
    "passive names all": (lambda d: d["robot"].update(passive=["cart", "pendulum"]), "robot.passive", "every joint"),
    "passive names none": (lambda d: d["robot"].update(passive=[]), "robot.passive", "names no joint"),
    "bad quantity": (lambda d: d["bounds"][0].update(quantity="speed"), "bounds[0].quantity", "'speed'"),
    "lower >= upper": (lambda d: d["bounds"][0].update(lower=0.7), "bounds[0].lower", "0.7"),
    "start outside bound": (lambda d: d["start"].update(cart=[0.9, 0]), "bounds[0]", "start value cart.position = 0.9"),
    "goal outside bound": (lambda d: d["goal"].update(cart=[-0.7, 0]), "bounds[0]", "goal value cart.position = -0.7"),
    "non-positive beta": (lambda d: d["solver"].update(beta=-100), "solver.beta", "-100"),
    "unknown integrator": (lambda d: d["solver"].update(integrator="euler"), "solver.integrator", "rk4, rk6, rk8"),
    "wrong type": (lambda d: d.update(bounds={"joint": "cart"}), "bounds", "must be a list"),
    "non-positive horizon": (lambda d: d.update(horizon=0), "horizon", "must be > 0"),
    "non-positive steps": (lambda d: d["solver"].update(steps=-5), "solver.steps", "positive integer"),
    "negative refinements": (lambda d: d["solver"].update(refinements=-1), "solver.refinements", "integer >= 0"),
    "non-positive gamma": (lambda d: d["solver"].update(gamma=0), "solver.gamma", "must be > 0"),
    "harmonics": (lambda d: d["control"].update(harmonics=-2), "control.harmonics", "-2"),
    "lambda0 length": (lambda d: d["control"].update(initial=[1, 0]), "control.initial", "must have 9 entries"),
    "missing goal joint": (lambda d: d["goal"].pop("cart"), "goal.cart", "goal.cart is missing"),
    "bad state pair": (lambda d: d["start"].update(cart=[0]), "start.cart", "[position, velocity]"),
    "bad number": (lambda d: d["goal"].update(cart=["two", 0]), "goal.cart[0]", "'two'"),
    "missing URDF": (lambda d: d["robot"].update(urdf="nothere.urdf"), "robot.urdf", "does not exist"),
    "unknown catalogue robot": (lambda d: d["robot"].update(urdf="example-robot-data:nope"), "robot.urdf", "no robot 'nope'"),
    "unknown basis": (lambda d: d["control"].update(basis="wavelet"), "control.basis", "available: bspline, fourier, legendre"),
    "friction joint": (lambda d: d["robot"].update(friction={"elbow": 1}), "robot.friction.elbow", "not in the model (joints: cart, pendulum)"),
    "negative friction": (lambda d: d["robot"].update(friction={"pendulum": -1}), "robot.friction.pendulum", "must be in [0, 1000]"),
    "size key of another basis": (lambda d: d["control"].update(knots=6), "control.knots", "belongs to the bspline basis"),
    "bspline without knots": (lambda d: d.update(control={"basis": "bspline"}), "control.knots", "is required"),
    "too few knots": (lambda d: d.update(control={"basis": "bspline", "knots": 1}), "control.knots", "integer >= 2"),
    "negative degree": (lambda d: d.update(control={"basis": "legendre", "degree": -1}), "control.degree", "-1"),
}


@pytest.mark.parametrize("case", ERRORS)
def test_bad_task_names_file_key_and_value(case, tmp_path, capsys):
    change, key, fragment = ERRORS[case]
    path = write(tmp_path, modified(change))
    with pytest.raises(TaskError) as info:
        load_task(path)
    message = str(info.value)
    assert message.startswith(path), message
    assert info.value.key == key, message
    assert fragment in message, message
    # the command line: exit status 2, the same message, no traceback, nothing written
    out = tmp_path / "result.npz"
    assert main(["solve", path, "--output", str(out), "--plot", str(tmp_path / "figs")]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert sorted(os.listdir(tmp_path)) == ["task.yaml"]


def test_unparsable_urdf_and_yaml(tmp_path, capsys):
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'></robot>")
    task = write(tmp_path, modified(lambda d: d["robot"].update(urdf=str(broken))))
    with pytest.raises(TaskError, match="robot.urdf"):
        load_task(task)
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: [unclosed\n")
    with pytest.raises(TaskError, match="not valid YAML"):
        load_task(str(bad))
    for path, fragment in ((task, "could not be parsed"), (str(bad), "not valid YAML")):
        assert main(["solve", path, "--output", str(tmp_path / "r.npz")]) == 2
        err = capsys.readouterr().err
        assert path in err and fragment in err and "Traceback" not in err
    assert sorted(os.listdir(tmp_path)) == ["bad.yaml", "broken.urdf", "task.yaml"]


@pytest.mark.parametrize("libyaml", [True, False])
def test_every_example_reads_the_same_on_libyamls_parser_and_on_pyyamls(monkeypatch, tmp_path, libyaml):
    """The task reader takes libyaml's parser where PyYAML has it: the same data as PyYAML's own
    safe loader, and a key given twice refused on either."""
    from uaplan.task import _yaml_loader, read_yaml

    assert yaml.__with_libyaml__, "the wheel this suite runs on has libyaml; both paths are then tested"
    if not libyaml:
        monkeypatch.delattr(yaml, "CSafeLoader")
    assert issubclass(_yaml_loader(), yaml.cyaml.CParser if libyaml else yaml.reader.Reader)
    for name in sorted(os.listdir(EXAMPLES)):
        if name.endswith(".yaml"):
            path = os.path.join(EXAMPLES, name)
            with open(path) as f:
                assert read_yaml(path) == yaml.load(f, Loader=yaml.SafeLoader), name
    twice = tmp_path / "twice.yaml"
    twice.write_text("horizon: 1\nstart: {}\nhorizon: 2\n")
    with pytest.raises(TaskError, match="found the key 'horizon' twice"):
        read_yaml(str(twice))
