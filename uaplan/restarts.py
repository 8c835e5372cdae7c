"""Planning with restarts: lambda0, then seeded random initial guesses, until one plan verifies.

:func:`plan` is the entry point of the method: each initial guess is solved by the imbalanced
Jacobian iteration (:mod:`uaplan.planner`) with grid refinement (:mod:`uaplan.refinement`).
Where the plan from lambda0 stalls, the next guesses are the plans of easier tasks - without the
bounds, with the passive joints damped (:func:`easier_tasks`) -, before any random one.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import replace
from typing import Callable

import numpy as np

from . import limits, validation
from .errors import ModelError, ProblemError
from .iteration import Iteration
from .problem import Problem
from .obstacle_growth import solve_growing
from .result import MESSAGES, PlanResult, Status


def initial_guesses(problem: Problem, count: int, seed: int = 0) -> list[np.ndarray]:
    """lambda0 of the problem, then ``count - 1`` seeded random guesses around it.

    Each random guess adds normal noise, scaled like lambda0 (at least 1), to every coefficient.
    """
    validation.integer("restarts", count, 1, limits.RESTARTS)
    validation.integer("seed", seed, 0, limits.SEED)
    base = np.asarray(problem.initial, float)
    if count == 1:
        return [base]  # (numpy.random is not imported for nothing: 27 ms)
    rng = np.random.default_rng(seed)
    scale = max(1.0, float(np.abs(base).max()))
    return [base] + [base + scale * rng.standard_normal(base.size) for _ in range(count - 1)]


def learned(settings, result: PlanResult):
    """The settings the next initial guess starts from after ``result`` failed: the same, except
    that an automatic discretization keeps what the attempt learned of the problem - the grid it
    refined to (the motion needs it), and single shooting where multiple shooting handed over."""
    if not settings.automatic or result.problem is None:
        return settings
    segments = 1 if result.handed_over else settings.segments
    finer = result.problem.settings
    if finer.steps <= settings.steps:
        return settings.replace(segments=segments, automatic=True)
    pieces = finer.pieces if finer.pieces is None or segments == 1 or len(finer.pieces) == segments else None
    return settings.replace(steps=finer.steps, pieces=pieces, segments=segments, automatic=True)


#: The statuses of a first plan after which easier tasks are planned first (:func:`easier_tasks`).
EASIER_AFTER = (Status.STALLED, Status.MAX_ITERATIONS)
#: The viscous friction [N m s/rad or N s/m] the easier task gives a passive joint that has less.
DAMPING = 0.05


def easier_tasks(problem: Problem) -> list[tuple[str, Problem]]:
    """(phase suffix, task) of each easier version of ``problem`` whose plan the task itself is
    started from, in the order tried, after the plan from lambda0 stalled.

    Homotopies, each a smaller or smoother problem with the same goal, whose plan from lambda0
    converges where the task's stalls, and from whose plan the task's own iteration begins at
    (or near) the goal:

    - without the bounds (and the objective: only the plan's lambda is used): on the corpus, most
      first plans that stall break a bound where they stop (benchmarks/README.md, "The corpus");
      from the unbounded plan only the bounds are left to meet;
    - with every passive joint of less friction given ``DAMPING``: a frictionless passive joint's
      end-point map is the most nonlinear (the frictionless acrobot swing-up stalls from lambda0;
      with damping 0.05 it plans in 18 iterations, and the frictionless task from that plan in 44).
    """
    from .iteration import UNBOUNDED, UNDAMPED
    from .robot import Robot

    out = []
    if problem.bounds:
        out.append((UNBOUNDED, replace(problem, bounds=(), objective=None)))
    robot = problem.robot
    light = [j.name for j in robot.passive_joints if robot.damping[j.idx_v] < DAMPING]
    if light:
        damped = Robot(robot.model, [j.name for j in robot.passive_joints], friction={n: DAMPING for n in light},
                       gravity=robot.gravity, source=robot.source)
        damped.locked = dict(robot.locked)
        out.append((UNDAMPED, replace(problem, robot=damped, objective=None, origin=None)))
    return out


def easier_plan(easier: Problem, callback: Callable[[Iteration], object] | None = None):
    """(lambda, horizon, iterations, stopped) of the plan of an easier task, or None where that
    plan does not converge (or its start is singular)."""
    try:
        result = solve_growing(easier, callback)
    except ModelError:
        return None
    stopped = result.status is Status.STOPPED
    if not (result.success or stopped):
        return None
    return np.asarray(result.lam, float), result.horizon, result.iterations + result.stage_iterations, stopped


def plan(
    problem: Problem,
    callback: Callable[[Iteration], object] | None = None,
    restarts: int = 1,
    seed: int = 0,
    on_attempt: Callable[[int, PlanResult], None] | None = None,
    on_refine: Callable[[int, PlanResult], None] | None = None,
) -> PlanResult:
    """Plan a motion for ``problem`` with the imbalanced Jacobian algorithm (19).

    Args:
        problem: The constrained motion planning problem.
        callback: Called with an :class:`Iteration` after lambda0 and every iteration; the
            record names the attempt, the refinement and the phase.  Returning True or raising
            ``StopIteration`` ends the run with status ``STOPPED`` (no further guess is tried).
        restarts: Initial guesses to try, the first being ``problem.initial`` (see
            :func:`initial_guesses`); the first verified plan is kept.
        seed: Seed of the random guesses.
        on_attempt: Deprecated (use ``callback``: its record has ``attempt``): called with
            (attempt number, result) after each attempt.
        on_refine: Deprecated (use ``callback``: its record has ``refinement``): called with
            (new steps, unverified result) before each grid refinement
            (see :func:`solve_refining`).

    Returns:
        The :class:`~uaplan.result.PlanResult` (of the first verified attempt, else of the one
        with the smallest final error); ``result.attempts`` says how many were tried, and
        ``total_iterations`` and ``total_elapsed`` what all of them took.
    """
    if not isinstance(problem, Problem):
        hint = "; a task's problem is task.problem" if hasattr(problem, "problem") else ""
        raise ProblemError.of("problem", problem, f"must be a uaplan.Problem{hint}")
    for name, hook in (("callback", callback), ("on_attempt", on_attempt), ("on_refine", on_refine)):
        if hook is not None and not callable(hook):
            raise ProblemError.of(name, hook, "must be callable or None")
        if hook is not None and name != "callback":
            warnings.warn(f"plan({name}=...) is deprecated and will be removed in the next release: the one "
                          "callback's Iteration record carries the attempt and the refinement", DeprecationWarning,
                          stacklevel=2)
    guesses: list = initial_guesses(problem, restarts, seed)
    started = time.perf_counter()
    results: list[PlanResult] = []
    iterations = 0
    settings = problem.settings
    attempt = 0
    while guesses:
        guess, attempt = guesses.pop(0), attempt + 1
        if isinstance(guess, tuple):  # an easier task first, then the task from its plan
            suffix, easier = guess
            reports: Callable[[Iteration], object] | None = None if callback is None else (
                lambda it, k=attempt, end=suffix: callback(it._replace(attempt=k, phase=it.phase + end)))
            found = easier_plan(easier, reports)
            if found is None:
                continue
            lam, horizon, spent, stopped = found
            iterations += spent
            if stopped:
                return replace(results[-1], status=Status.STOPPED, message=MESSAGES[Status.STOPPED],
                               attempts=attempt, total_iterations=iterations,
                               total_elapsed=time.perf_counter() - started)
            trial = problem.starting_from(lam, horizon)  # (its own settings: as planned afresh)
        else:
            trial = problem if attempt == 1 else replace(problem, initial=guess, settings=settings)
        try:
            numbered = None if callback is None else (lambda it, k=attempt: callback(it._replace(attempt=k)))
            result = solve_growing(trial, numbered, on_refine)
        except ModelError:
            if attempt == 1:
                raise  # the task's own lambda0 is singular: refused
            continue  # a singular random guess: try the next one
        iterations += result.iterations + result.stage_iterations
        result = replace(result, attempts=attempt, total_iterations=iterations,
                         total_elapsed=time.perf_counter() - started)
        if on_attempt is not None:
            on_attempt(attempt, result)
        if result.success or result.status is Status.STOPPED:
            return result
        results.append(result)
        settings = learned(settings, result)
        if attempt == 1 and result.status in EASIER_AFTER:
            guesses[0:0] = easier_tasks(problem)
    best = min(results, key=lambda r: r.error_norms[-1] if r.error_norms.size else math.inf)
    return replace(best, attempts=attempt, total_iterations=iterations, total_elapsed=time.perf_counter() - started)
