"""The iteration's safeguards of issue #33, each on a task where its effect is known: a stiff
damped joint gets a finer grid instead of "diverged", single shooting stops when it stops making
progress (and says what holds it), a trial far across a bound is refused, and a run held back by
the penalty alone continues with a sharper beta."""

import os

import numpy as np

from conftest import EXAMPLES, ROOT
import uaplan
from uaplan.cli import main
from uaplan.planner import SINGLE_PATIENCE, PROGRESS
from uaplan.refinement import held_by_the_penalty

CORPUS = os.path.join(ROOT, "benchmarks", "corpus", "tasks")
#: An xArm7 with its damped joint6 passive (URDF damping 2): lambda0's motion is not finite on
#: the automatic 40 steps, and finite on 160.
STIFF = os.path.join(CORPUS, "019-xarm7-fourier-state.yaml")


def test_a_stiff_model_gets_a_finer_grid_not_a_diverged_verdict():
    task = uaplan.load_task(STIFF)
    problem = task.problem
    coarse = problem.end_point_map()(np.asarray(problem.initial, float))
    assert not coarse.finite  # the explicit scheme on 40 steps, against the damped joint
    result = uaplan.plan(problem)
    assert result.success, result.summary()
    assert result.problem.settings.steps >= 160
    # scipy's DOP853 (adaptive, on the Python model) agrees that the plan reaches its goal
    check = uaplan.verify(problem, result.lam, method="scipy")
    assert check.terminal_error < problem.settings.tolerance


def test_check_says_the_grid_not_lambda0_is_the_cause(capsys):
    assert main(["check", STIFF]) == 0
    out = capsys.readouterr().out
    assert "not finite on 40 steps but is on 160" in out and "choose a smaller" not in out


def test_a_pinned_grid_too_coarse_for_a_stiff_model_names_both_causes(tmp_path, capsys):
    text = open(STIFF).read().replace("solver: {tolerance: 1.0e-05}", "solver: {tolerance: 1.0e-05, steps: 40}")
    assert "steps: 40" in text
    task = tmp_path / "pinned.yaml"
    task.write_text(text)
    assert main(["check", str(task)]) == 1
    assert "a stiff model needs more solver.steps" in capsys.readouterr().out


def test_single_shooting_stops_when_it_stops_making_progress(monkeypatch):
    """A two-link arm's swing to a state it cannot find from lambda0 (corpus task 018): it ran
    to max_iterations (1000) before; now single shooting stops once SINGLE_PATIENCE iterations
    pass without lowering its best error by PROGRESS, and the summary says what holds it.  (The
    easier tasks tried after a stall, which plan this one, are left out here.)"""
    import uaplan.restarts

    monkeypatch.setattr(uaplan.restarts, "EASIER_AFTER", ())
    problem = uaplan.load_task(os.path.join(CORPUS, "018-rr-fourier-state.yaml")).problem
    result = uaplan.plan(problem)
    assert result.status is uaplan.Status.STALLED
    restart = np.flatnonzero(result.step_sizes == 0)[-1]  # single shooting's own start
    norms = result.error_norms[restart:]
    best = np.minimum.accumulate(norms)
    progressed = np.flatnonzero(norms < (1 - PROGRESS) * np.r_[np.inf, best[:-1]])
    assert len(norms) - 1 - progressed[-1] == SINGLE_PATIENCE  # stopped when the patience ran out
    assert result.iterations < 300
    assert f"diagnosis: {result.diagnosis}" in result.summary() and "the end misses the goal" in result.diagnosis


def test_the_diagnosis_of_a_task_without_bounds_blames_no_bound():
    problem = uaplan.load_task(os.path.join(EXAMPLES, "rr_reach.yaml")).problem
    assert not problem.bounds
    stalled = uaplan.plan(problem.with_settings(max_iterations=1))
    assert stalled.status is uaplan.Status.MAX_ITERATIONS
    assert "the task has no bounds" in stalled.diagnosis and "bound " not in stalled.diagnosis.split(";")[1]


def test_a_run_is_held_by_the_penalty_only_where_every_bound_holds():
    problem = uaplan.load_task(os.path.join(EXAMPLES, "pr_friction.yaml")).problem
    early = uaplan.plan(problem.with_settings(max_iterations=2))
    assert early.status is uaplan.Status.MAX_ITERATIONS
    v = early.verification
    target = problem.settings.penalty_target * problem.settings.tolerance
    assert held_by_the_penalty(early, problem) == (v.bounds_held and early.penalty > target)
    assert not held_by_the_penalty(uaplan.plan(problem), problem)  # converged: nothing to sharpen


def test_a_stiff_model_is_not_refused_by_the_lifted_gram_check():
    """Corpus task 025 (an xArm7, B-splines, a state goal): on the automatic 40 steps over 4
    segments the lifted map's segments are finite while lambda0's whole motion is not, and the
    condensed Jacobian's Gram rank (1 of 14) refused the task as uncontrollable. Single shooting
    refines the grid until the motion is finite, and there the Gram matrix has full rank: the
    task plans and verifies. A pinned grid keeps the refusal (the task's own discretization)."""
    import pytest

    from uaplan.errors import ControllabilityError

    problem = uaplan.load_task(os.path.join(CORPUS, "025-xarm7-bspline-state.yaml")).problem
    coarse = problem.end_point_map()(np.asarray(problem.initial, float), jacobian=True)
    assert problem.settings.automatic and problem.settings.segments > 1 and not coarse.finite
    result = uaplan.plan(problem)
    assert result.success and result.problem.settings.steps > problem.settings.steps
    with pytest.raises(ControllabilityError):
        uaplan.plan(problem.with_settings(steps=problem.settings.steps, segments=problem.settings.segments,
                                          integrator=problem.settings.integrator))
