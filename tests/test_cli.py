"""The command line: exit status, progress, summary, and nothing written on bad input."""

import os
import shutil
import subprocess
import sys
import tomllib

import numpy as np
import pytest
import yaml

from uaplan import load_result
from uaplan.cli import main
from uaplan.result import RESULT_SAMPLES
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


def test_a_coarse_grid_is_refined_and_says_so(tmp_path, capsys):
    task = copy_example(tmp_path, "rr_friction.yaml", steps=30)
    out = tmp_path / "result.npz"
    assert main(["solve", task, "--output", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "the plan missed the dense re-simulation: grid refined to" in printed
    assert "status: converged" in printed and "grid refined 1x to" in printed
    with np.load(out) as r:
        assert int(r["refinements"]) == 1 and int(r["steps"]) > 60
        # a grid under 1000 steps: the result's samples are the dense re-simulation's
        assert r["t"].shape == (max(int(r["steps"]), RESULT_SAMPLES) + 1,)
        assert float(r["verified_terminal_error"]) <= 1e-6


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
    with open(os.path.join(os.path.dirname(EXAMPLES), "pyproject.toml"), "rb") as f:
        assert tomllib.load(f)["project"]["scripts"] == {"uaplan": "uaplan.cli:console"}


@pytest.mark.parametrize("task, code", [("pr_frictionless.yaml", 0), ("missing.yaml", 2)])
def test_the_console_exits_with_mains_code_after_the_exit_handlers_with_the_collector_frozen(tmp_path, task, code):
    """``console`` freezes the collector and then exits normally: an ``atexit`` handler still runs
    (and sees the freeze), the result is complete, and a refused task still exits 2."""
    script = ("import atexit, gc, sys\n"
              "atexit.register(lambda: print('at exit, frozen:', gc.get_freeze_count() > 0))\n"
              f"sys.argv = ['uaplan', 'solve', {os.path.join(EXAMPLES, task)!r}, '-o', 'r.npz', '--quiet']\n"
              "from uaplan.cli import console\n"
              "console()\n"
              "print('not reached')")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert run.returncode == code, run.stderr
    assert run.stdout.rstrip().endswith("at exit, frozen: True") and "not reached" not in run.stdout
    if code == 0:
        assert "result written to r.npz" in run.stdout
        assert load_result(str(tmp_path / "r.npz")).success
    else:
        assert "task file does not exist" in run.stderr and os.listdir(tmp_path) == []


def test_check_reports_robot_layout_bounds_and_gram_rank(capsys):
    assert main(["check", os.path.join(EXAMPLES, "pr_friction.yaml")]) == 0
    out = capsys.readouterr().out
    assert "pendulum" in out and "passive" in out and "friction 0.02" in out
    assert "x1 = cart.position" in out and "-0.6 <= cart.position <= 0.6" in out
    assert "rank 4 of 4" in out and "ok:" in out


def test_check_finds_singular_lambda0(tmp_path, capsys):
    """Frictionless RR-bar at rest with u = 0 linearizes to q1'' = u, q2'' = c u: q2 - c q1 and its
    rate cannot move to first order, so J has rank 2."""
    task = copy_example(tmp_path, "rr_frictionless.yaml")
    data = yaml.safe_load(open(task))
    data["control"]["initial"] = [0] * 9
    open(task, "w").write(yaml.safe_dump(data))
    assert main(["check", task]) == 1
    out = capsys.readouterr().out
    assert "rank 2 of 4" in out and "singular" in out


def test_progress_rewrites_one_line_on_a_terminal():
    import io

    from uaplan.cli import Progress
    from uaplan.planner import Iteration

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    stream = Terminal()
    progress = Progress(stream)
    for k in range(3):
        progress(Iteration(k, 1.0 / (k + 1), 0.5, 1e-9, 0.5, 1, 0.25))
    progress.close()
    text = stream.getvalue()
    assert text.count("\r") == 3 and text.count("\n") == 1 and "margin +0.2500" in text
    piped = io.StringIO()
    Progress(piped)(Iteration(0, 1.0, 1.0, 0.0, 0.0, 1, float("inf")))
    assert piped.getvalue().endswith("\n") and "\r" not in piped.getvalue() and "margin" not in piped.getvalue()


def test_solve_with_plots_then_plot_and_html_from_the_result(tmp_path, capsys):
    task = copy_example(tmp_path, "rr_friction.yaml", steps=200)
    out = tmp_path / "r.npz"
    assert main(["solve", task, "--output", str(out), "--plot", str(tmp_path / "figs"), "--quiet"]) == 0
    assert sorted(os.listdir(tmp_path / "figs")) == ["bounds.png", "controls.png", "convergence.png", "path.png", "states.png"]
    assert main(["plot", task, str(out), "--out", str(tmp_path / "again")]) == 0
    assert len(os.listdir(tmp_path / "again")) == 5
    assert main(["play", task, str(out), "--html", str(tmp_path / "motion.html")]) == 0
    assert (tmp_path / "motion.html").stat().st_size > 100_000


def test_plot_and_play_refuse_a_result_of_another_task(tmp_path, capsys):
    task = copy_example(tmp_path, "rr_friction.yaml")
    other_task = copy_example(tmp_path, "pr_friction.yaml", steps=100, max_iterations=2)
    other = tmp_path / "other.npz"
    assert main(["solve", other_task, "--output", str(other), "--quiet"]) in (0, 1)
    capsys.readouterr()
    assert main(["plot", task, str(other), "--out", str(tmp_path / "figs")]) == 2
    err = capsys.readouterr().err
    assert "other.npz: was planned for another task" in err and "Traceback" not in err
    assert not (tmp_path / "figs").exists()
    assert main(["play", task, str(tmp_path / "none.npz"), "--html", str(tmp_path / "m.html")]) == 2
    assert "none.npz: does not exist" in capsys.readouterr().err and not (tmp_path / "m.html").exists()


def test_check_and_solve_name_the_discretization_and_say_when_the_grid_grows(tmp_path, capsys):
    data = yaml.safe_load(open(os.path.join(EXAMPLES, "acrobot_swing_up.yaml")))
    del data["solver"]  # no discretization key: uaplan chooses
    task = tmp_path / "acrobot.yaml"
    task.write_text(yaml.safe_dump(data))
    assert main(["check", str(task)]) == 0
    printed = capsys.readouterr().out
    assert "discretization: rk8 x 40 steps, 4 segments (automatic) - no discretization key given" in printed
    assert main(["solve", str(task), "-o", str(tmp_path / "r.npz")]) == 0
    printed = capsys.readouterr().out
    assert "the automatic grid is too coarse for the motion: refined to" in printed
    assert "discretization: rk8 x " in printed and "(automatic)" in printed
    pinned = copy_example(tmp_path, "rr_friction.yaml")
    assert main(["check", pinned]) == 0
    assert "discretization: rk4 x 1000 steps, single shooting\n" in capsys.readouterr().out
