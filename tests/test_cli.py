"""The command line: exit status, progress, summary, and nothing written on bad input."""

import os
import shutil

import numpy as np
import pytest
import yaml

from uaplan.cli import main
from conftest import EXAMPLES, URDF


def copy_example(tmp_path, name, **solver):
    data = yaml.safe_load(open(os.path.join(EXAMPLES, name)))
    data["robot"]["urdf"] = os.path.join(URDF, os.path.basename(data["robot"]["urdf"]))
    data["solver"].update(solver)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_solve_writes_result_and_exits_zero(tmp_path, capsys):
    task = os.path.join(EXAMPLES, "rr_friction.yaml")
    out = tmp_path / "result.npz"
    assert main(["solve", task, "--output", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "iter    0" in printed and "iter    1" in printed
    assert "status: converged" in printed and "terminal error (dense re-simulation)" in printed
    assert "bound shoulder.velocity" in printed
    with np.load(out) as r:
        assert bool(r["success"])
        K = r["t"].shape[0]
        assert r["x"].shape == (K, 4) and r["u"].shape == (K, 1) and r["tau"].shape == (K, 1)
        assert r["lambda"].shape == (9,)
        assert r["error_norms"][-1] <= 1e-6 and r["error_norms"].shape[0] == int(r["iterations"]) + 1
        assert float(r["verified_terminal_error"]) <= 1e-6
        np.testing.assert_allclose(r["x"][0], [0, 0, np.pi / 4, 0])
        assert list(r["state_labels"]) == ["shoulder.position", "shoulder.velocity", "elbow.position", "elbow.velocity"]


def test_not_converged_writes_unsuccessful_result_and_exits_one(tmp_path, capsys):
    task = copy_example(tmp_path, "pr_friction.yaml", max_iterations=2, steps=100)
    out = tmp_path / "result.npz"
    assert main(["solve", task, "--output", str(out), "--quiet"]) == 1
    printed = capsys.readouterr().out
    assert "iter    " not in printed and "not converged" in printed
    with np.load(out) as r:
        assert not bool(r["success"]) and str(r["status"]) == "max_iterations"


@pytest.mark.parametrize(
    "change,fragment",
    [
        (lambda d: d["control"].update(harmonics=0), "control.harmonics = 0"),
        (lambda d: d["robot"].update(passive=["elbw"]), "robot.passive[0] = 'elbw'"),
        (lambda d: d.update(horizon=-1), "horizon = -1"),
    ],
)
def test_bad_input_exits_two_with_message_and_writes_nothing(tmp_path, capsys, change, fragment):
    data = yaml.safe_load(open(os.path.join(EXAMPLES, "rr_friction.yaml")))
    data["robot"]["urdf"] = os.path.join(URDF, "rr.urdf")
    change(data)
    task = tmp_path / "bad.yaml"
    task.write_text(yaml.safe_dump(data))
    out = tmp_path / "result.npz"
    assert main(["solve", str(task), "--output", str(out)]) == 2
    captured = capsys.readouterr()
    assert str(task) in captured.err and fragment in captured.err
    assert "Traceback" not in captured.err
    assert not out.exists() and os.listdir(tmp_path) == ["bad.yaml"]


def test_missing_task_file_exits_two(tmp_path, capsys):
    assert main(["solve", str(tmp_path / "none.yaml"), "--output", str(tmp_path / "r.npz")]) == 2
    assert "task file does not exist" in capsys.readouterr().err
    assert os.listdir(tmp_path) == []


def test_console_script_is_installed():
    assert shutil.which("uaplan") is not None, "pip install . registers the uaplan command"
