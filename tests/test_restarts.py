"""Initial guesses: the default lambda0, seeded restarts, and the refusal of a singular lambda0."""

import os

import numpy as np
import pytest
from conftest import DATA, EXAMPLES, URDF

from uaplan import FourierBasis, ModelError, Problem, Robot, Status, load_task, plan
from uaplan.cli import main
from uaplan import verify
from uaplan.iteration import UNBOUNDED, UNDAMPED
from uaplan.restarts import initial_guesses


def tight_rr_friction():
    """RR-bar with friction and |x2| < 3.5 (examples/rr_friction_restarts.yaml): lambda0 stalls."""
    return load_task(os.path.join(EXAMPLES, "rr_friction_restarts.yaml")).problem


def test_restarts_find_a_plan_the_first_guess_misses():
    problem = tight_rr_friction()
    first = plan(problem)
    assert not first.success and first.attempts == 2  # lambda0, then from the plan without the bounds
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
    # lambda0 stalls; then the plan without the bounds, from which the bounded task stalls too;
    # then the first random guess (the same as before the second guess was the unbounded plan)
    assert "initial guess 2: the first plan stalled, so the task without the bounds first" in text
    assert "the plan of the task without the bounds converged: the task itself from it" in text
    assert "initial guess 3 of 5" in text and "initial guesses tried: 3" in text
    with np.load(out) as data:
        assert int(data["attempts"]) == 3 and bool(data["success"])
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


CORPUS = os.path.join(os.path.dirname(EXAMPLES), "benchmarks", "corpus", "tasks")


def test_a_plan_that_stalls_against_its_bounds_goes_on_from_the_plan_without_them(monkeypatch):
    """Corpus task 000 (RR-bar, a Legendre basis, the shoulder's torque bounded): from lambda0 the
    iteration stalls with the torque bound broken; the task without its bounds converges, and
    from that plan the bounded task converges too, verified by the dense re-simulation."""
    import uaplan.restarts as restarts

    problem = load_task(os.path.join(CORPUS, "000-rr-legendre-state.yaml")).problem
    monkeypatch.setattr(restarts, "EASIER_AFTER", ())
    alone = plan(problem)
    assert alone.status is Status.STALLED and alone.attempts == 1
    assert not alone.verification.bounds_held
    monkeypatch.undo()
    phases = []
    result = plan(problem, callback=lambda it: phases.append((it.attempt, it.phase)))
    assert result.success and result.attempts == 2
    assert result.verification.bounds_held and result.verification.terminal_error < problem.settings.tolerance
    assert any(k == 2 and phase.endswith("without the bounds") for k, phase in phases)
    assert any(k == 2 and not phase.endswith("without the bounds") for k, phase in phases)
    # the bounded run started from the unbounded plan, which reaches the goal without the bounds
    (suffix, free), = restarts.easier_tasks(problem)  # (its passive joint has friction already)
    assert suffix == UNBOUNDED and not free.bounds
    lam = restarts.easier_plan(free)[0]
    unbounded = verify(problem, lam)
    assert unbounded.terminal_error < problem.settings.tolerance and not unbounded.bounds_held


def test_the_frictionless_acrobot_swings_up_with_defaults_from_the_plan_of_a_damped_one():
    """example-robot-data's double pendulum as an acrobot, no friction, no solver key (issue
    #33): from lambda0 the iteration stalls; with its passive joint damped (0.05) it plans, and
    the frictionless task from that plan converges, verified by the dense re-simulation; scipy's
    DOP853 on the frictionless Python model agrees that the plan reaches the goal."""
    import uaplan.restarts as restarts

    problem = load_task(os.path.join(DATA, "acrobot_frictionless.yaml")).problem
    assert float(problem.robot.damping.max()) == 0.0
    (suffix, damped), = restarts.easier_tasks(problem)
    assert suffix == UNDAMPED and float(damped.robot.damping[damped.robot.idx_b[0]]) == restarts.DAMPING
    result = plan(problem)
    assert result.success and result.attempts == 2
    check = verify(problem, result.lam, method="scipy")
    assert check.success and check.terminal_error < 1e-5
