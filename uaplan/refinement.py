"""Grid refinement: a plan that converges on its grid but fails the dense re-simulation is
continued on a finer grid from its lambda, as long as that helps."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, Callable

import numpy as np

from . import limits
from .discretization import piece_steps
from .errors import ProblemError
from .integrators import INTEGRATORS
from .iteration import Iteration
from .planner import ImbalancedJacobianPlanner
from .problem import Problem
from .result import PlanResult, Status

#: A refined grid aims at this fraction of the tolerance for the re-simulated terminal error.
REFINE_AIM = 0.1
#: A refinement must at least halve the missed terminal error to be followed by another.
REFINE_PROGRESS = 0.5
#: A run held back by the penalty alone is continued with beta this many times sharper ...
SHARPEN = 4.0
#: ... at most this many times (100 -> 6400).
SHARPENINGS = 3


def held_by_the_penalty(result: PlanResult, problem: Problem) -> bool:
    """Whether a run that did not converge was held back by the smooth penalty alone: every
    bound holds in the dense re-simulation, yet the penalty (which never vanishes) is above its
    target.  The penalty's margin, about ln(1 / (beta P*)) / beta per second near a bound, is
    then wider than the room the goal leaves inside the bounds: a sharper beta shrinks it
    (exponentially for a motion that stays where it is), so the goal's rows can move on."""
    if result.status not in (Status.STALLED, Status.MAX_ITERATIONS) or not problem.bounds:
        return False
    v = result.verification
    target = problem.settings.penalty_target * problem.settings.tolerance
    return v.success and v.bounds_held and result.penalty > target


def solve_refining(problem: Problem, callback: Callable[[Iteration], object] | None = None,
                   on_refine: Callable[[int, PlanResult], None] | None = None) -> PlanResult:
    """Solve on the problem's grid; while a plan converges there but fails the dense
    re-simulation (UNVERIFIED), refine the grid and continue from its lambda by single shooting
    (it starts near the solution: two or three iterations per refinement), at most
    ``settings.refinements`` times.  The result carries the whole history, the total time, and
    in ``refinements`` and ``problem.settings.steps`` how far the grid was refined.

    A missed goal is the grid's discretization error e ~ h^p (p the integrator's order), so the
    steps grow by (e / (REFINE_AIM tolerance))^(1/p), at least 2 and at most 16 times; a crossed
    bound alone doubles them.  Refinement stops when it stops helping: when a refined grid did
    not lower the missed error by ``REFINE_PROGRESS`` (the re-simulation's own error floor, or a
    bound the penalty target lets the plan touch), or when the grid would exceed the limits of
    :mod:`uaplan.limits` (steps, grid table).  ``on_refine`` is called with (new steps, the
    unverified result) before each refinement.
    """
    result = ImbalancedJacobianPlanner(problem, callback).solve()
    norms, steps, costs, elapsed, done = [result.error_norms], [result.step_sizes], [result.costs], result.elapsed, 0
    sharpened = 0

    def go_on(problem: Problem, refinement: int) -> PlanResult:
        """The run continued on ``problem`` (from where the last stopped), its reports numbered
        after the steps so far and stamped with ``refinement``, its history appended."""
        nonlocal elapsed
        offset = sum(int(np.count_nonzero(s)) for s in steps)  # reports count steps taken
        numbered: Callable[[Iteration], object] | None = None if callback is None else (
            lambda it: callback(it._replace(iteration=it.iteration + offset, refinement=refinement,
                                            restart=it.restart or it.step == 0)))
        result = ImbalancedJacobianPlanner(problem, numbered).solve()
        norms.append(result.error_norms)
        steps.append(result.step_sizes)
        costs.append(result.costs)
        elapsed += result.elapsed
        return result

    while held_by_the_penalty(result, problem) and sharpened < SHARPENINGS and problem.beta < limits.BETA:
        # on the grid the run refined to, by single shooting from where it stopped
        settings = (result.problem or problem).settings
        beta = min(limits.BETA, SHARPEN * problem.beta)
        changes: dict[str, Any] = {"beta": beta}
        if settings.automatic:
            changes.update(segments=1, automatic=True)
        problem = replace(problem, settings=settings.replace(**changes)).starting_from(result.lam, result.horizon)
        sharpened += 1
        result = go_on(problem, refinement=0)  # (the planner's own records say 0 too)
    previous = math.inf
    while result.status is Status.UNVERIFIED and done < problem.settings.refinements:
        settings = problem.settings
        missed = result.verification.terminal_error
        if not missed < REFINE_PROGRESS * previous:
            break  # the last refinement did not help: the next would not either
        factor = 2.0
        if math.isfinite(missed) and missed > settings.tolerance:
            order = INTEGRATORS[settings.integrator].order
            factor = min(16.0, max(2.0, (missed / (REFINE_AIM * settings.tolerance)) ** (1.0 / order)))
        # (an automatic grid's pieces keep their proportions: the motion needs them)
        pieces = tuple(math.ceil(factor * n) for n in piece_steps(settings, 1)) if settings.automatic else None
        refined = math.ceil(factor * settings.steps) if pieces is None else sum(pieces)
        try:  # a grid beyond the steps or grid-table limits is not tried
            finer = problem.with_settings(steps=refined, pieces=pieces, segments=1, automatic=settings.automatic)
            finer = finer.starting_from(result.lam, result.horizon)
        except ProblemError:
            break
        previous = missed
        done += 1
        problem = finer
        if on_refine is not None:
            on_refine(problem.settings.steps, result)
        result = go_on(problem, refinement=done)
    if not done and not sharpened:
        return result
    history: dict[str, Any] = {name: np.concatenate(parts)
                               for name, parts in (("error_norms", norms), ("step_sizes", steps), ("costs", costs))}
    for array in history.values():
        array.setflags(write=False)
    return replace(result, elapsed=elapsed, refinements=done, sharpened=sharpened, **history)
