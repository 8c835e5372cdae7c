"""Planning with restarts: lambda0, then seeded random initial guesses, until one plan verifies.

:func:`plan` is the entry point of the method: each initial guess is solved by the imbalanced
Jacobian iteration (:mod:`uaplan.planner`) with grid refinement (:mod:`uaplan.refinement`).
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
from .result import PlanResult, Status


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
    guesses = initial_guesses(problem, restarts, seed)
    started = time.perf_counter()
    results, iterations = [], 0
    settings = problem.settings
    for attempt, guess in enumerate(guesses, start=1):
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
    best = min(results, key=lambda r: r.error_norms[-1] if r.error_norms.size else math.inf)
    return replace(best, attempts=attempt, total_iterations=iterations, total_elapsed=time.perf_counter() - started)
