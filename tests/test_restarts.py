"""Initial guesses: the default lambda0, seeded restarts, and the refusal of a singular lambda0."""

import os

import numpy as np
import pytest
from conftest import DATA, EXAMPLES, URDF

from uaplan import FourierBasis, ModelError, Problem, Robot, Status, load_task, plan
from uaplan.cli import main
from uaplan.restarts import initial_guesses


def tight_rr_friction():
    """RR-bar with friction and |x2| < 3.5 (examples/rr_friction_restarts.yaml): lambda0 stalls."""
    return load_task(os.path.join(EXAMPLES, "rr_friction_restarts.yaml")).problem


def test_restarts_find_a_plan_the_first_guess_misses():
    problem = tight_rr_friction()
    first = plan(problem)
    assert not first.success and first.attempts == 1
    seen = []
    with pytest.warns(DeprecationWarning, match="on_attempt"):  # the old hook works for one release
        result = plan(problem, restarts=4, seed=0, on_attempt=lambda k, r: seen.append((k, r.success)))
    assert result.success and result.attempts == len(seen) >= 2
    assert seen[-1] == (result.attempts, True) and not any(ok for _, ok in seen[:-1])
    assert result.verification.bounds_held and result.verification.terminal_error < 1e-6
    # the kept plan started from the seeded guess of that attempt
    assert not np.allclose(result.lam, first.lam)


def test_guesses_are_seeded_and_start_with_lambda0():
    problem = tight_rr_friction()
    a, b = initial_guesses(problem, 3, seed=7), initial_guesses(problem, 3, seed=7)
    np.testing.assert_array_equal(a[0], problem.initial)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert not np.allclose(a[1], a[2])
    with pytest.raises(ValueError, match="restarts must be a positive integer"):
        initial_guesses(problem, 0)


def test_default_lambda0_is_a_unit_control():
    problem = Problem(Robot.from_urdf(os.path.join(URDF, "rrr.urdf"), ["elbow", "wrist"]),
                      np.zeros(6), np.zeros(6), FourierBasis(2, 1.0))
    np.testing.assert_array_equal(problem.initial, [1, 0, 0, 0, 0])


def decoupled_problem():
    robot = Robot.from_urdf(os.path.join(DATA, "decoupled.urdf"), ["roll"])
    return Problem(robot, [0, 0, 0.3, 0], [0.2, 0, 0.0, 0], FourierBasis(3, 1.0))


@pytest.mark.parametrize("segments", [1, 3])
def test_a_passive_joint_the_coupling_cannot_move_is_refused_by_name(segments):
    with pytest.raises(ModelError, match=r"rank 2 of 4.*roll\.position.*roll\.velocity.*\(roll\)"):
        plan(decoupled_problem().with_settings(segments=segments))


def test_the_refusal_reaches_the_command_line(tmp_path, capsys):
    task = tmp_path / "task.yaml"
    task.write_text(
        f"robot: {{urdf: {os.path.join(DATA, 'decoupled.urdf')}, passive: [roll]}}\n"
        "horizon: 1.0\nstart: {cart: [0, 0], roll: [0.3, 0]}\ngoal: {cart: [0.2, 0], roll: [0, 0]}\n"
        "control: {harmonics: 3}\n"
    )
    assert main(["solve", str(task), "--output", str(tmp_path / "r.npz")]) == 2
    err = capsys.readouterr().err
    assert "Gram matrix (9)" in err and "roll" in err and "Traceback" not in err
    assert sorted(os.listdir(tmp_path)) == ["task.yaml"]
    assert main(["check", str(task)]) == 1


def test_restarts_on_the_command_line(tmp_path, capsys):
    out = tmp_path / "r.npz"
    assert main(["solve", os.path.join(EXAMPLES, "rr_friction_restarts.yaml"), "--restarts", "4",
                 "--output", str(out)]) == 0
    text = capsys.readouterr().out
    assert "initial guess 2 of 4" in text and "initial guesses tried: 2" in text
    with np.load(out) as data:
        assert int(data["attempts"]) == 2 and bool(data["success"])
    with pytest.raises(SystemExit):
        main(["solve", os.path.join(EXAMPLES, "rr_friction_restarts.yaml"), "--restarts", "0"])


def test_one_callback_names_the_attempt_and_can_stop_the_run():
    problem = tight_rr_friction()
    attempts = []
    result = plan(problem, restarts=4, seed=0, callback=lambda it: attempts.append(it.attempt))
    assert result.success and sorted(set(attempts)) == list(range(1, result.attempts + 1))
    assert attempts == sorted(attempts)
    # returning True, or raising StopIteration, ends the run with its own status
    def raising(it):
        if it.iteration >= 3:
            raise StopIteration

    for stop in (lambda it: it.iteration >= 3, raising):
        stopped = plan(problem, restarts=4, callback=stop)
        assert stopped.status is Status.STOPPED and not stopped.success and stopped.iterations == 3
        assert stopped.attempts == 1 and "stopped: the callback" in stopped.message
        assert stopped.verification.t.size > 0  # the last iterate, re-simulated
