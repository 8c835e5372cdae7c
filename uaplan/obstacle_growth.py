"""Obstacle growth: a plan around the obstacles reached through plans around smaller ones.

A clearance bound's penalty pulls a motion out of an obstacle along the signed distance's
gradient.  Outside a convex obstacle that distance is smooth; inside a box it is not: the
penetration depth is the least over the faces, and its gradient jumps where the nearest face
changes.  A motion that has cut into a box's corner can sit where every step deepens one face or
the other: the three-link arm reaching between two boxes stalled 0.5-2 from its goal with a link
1-2 cm inside a box (step factors near 1e-6; the penalty's finite differences disagree with its
gradient from either side).

With ``solver.grow_obstacles: N`` the iterates stay outside instead:

1. The planner first plans the task without its clearance bounds.
2. Then it plans around every obstacle shrunk about its centre to 1/N of its size, then 2/N, and
   so on up to the full size, each stage from the last stage's plan.  A shrunk obstacle lies
   inside the next stage's (:meth:`Obstacle.scaled`: convex, scaled about a point inside it), so
   each stage starts from a motion that clears a slightly smaller obstacle, and its penalty
   pushes the motion a little further out, where the distance is smooth.  A half-space has no
   size: it is there at full size from stage 1 on.

Both halves matter on the three-link arm: from lambda0 straight against boxes at a quarter of
their size it stalls as it does at full size.

The stages before the last are stepping stones.  Each ends when it has converged on its grid,
without the dense re-simulation (the last stage runs it), and without an objective (a plan is
enough; the last stage optimizes).  The stages after the first run single shooting: they start
next to a plan, which multiple shooting's nodes on the straight line to the goal would throw
away.  Each continues on the grid the last one finished on.  A stage that fails hands the next
one the last plan that did not fail (lambda0 before any).  The result is the last stage's, the
task's own; it lists the stages before it (``PlanResult.stages``), and its ``total_iterations``
count theirs.

**Two plans side by side** (uaplan's own settings only: :func:`side_by_side`).  Which plan
without the obstacles bends most easily around them cannot be told from the plans: multiple
shooting and single shooting from lambda0 reach different ones, and the stages from each take
very different courses.  On the shipped examples planned without their discretization keys,
stage 1 from the plan by multiple shooting against the one by single shooting took 14 against 7
iterations (the three-link arm between the boxes: 70 iterations in all against 41), 6 against
76 (the arm past a post: 24 against 85 in all), 0 against 5 (the ur5 by the table and the
crate).  Picking one by what stage 1's penalty says at its start chose wrongly on two of them.
So on automatic settings stage 0 is planned both ways (on the compiled kernel: a few
milliseconds), and stage 1 runs from both plans in turn, one step of each, until one converges
on its grid: that one goes on, the other is dropped (``DROPPED``; its steps are counted).  It
costs at most twice the steps of the faster of the two, where the slower alone can take
hundreds.  The three-link arm's tuned 60 steps happen to suit its stages (on 10 other pinned
grids from 32 to 160 steps they took 1.1 to 97 times as long, on 200 more than 7 minutes); side
by side, its automatic run takes 54 iterations in all against 70 for the one plan by multiple
shooting, 0.91-0.98x of its tuned time in three runs where the one plan took 1.49-1.51x; the arm
past a post 38 against 24 (0.75-0.86x, against 0.52x), the ur5 24 against 17 (0.23-0.24x, as
before; benchmarks/README.md).  Each run takes exactly the steps it would alone
(:meth:`~uaplan.planner.ImbalancedJacobianPlanner.steps`).
A task that names its discretization gets the one plan it names.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, NamedTuple

import numpy as np

from .constraints import Clearance
from .iteration import Iteration
from .planner import ImbalancedJacobianPlanner, quiet_overflow
from .problem import Problem, SolverSettings
from .refinement import solve_refining
from .result import PlanResult, StageReport, Status

#: The status a stage before the last reports when it converged on its grid (it is not
#: re-simulated: the last stage is).
CONVERGED_ON_GRID = "converged on its grid"
#: The status of the one of two plans side by side that the other's convergence left behind.
DROPPED = "dropped"
#: How each of two plans side by side began: stage 0 by the settings' multiple shooting, and by
#: single shooting.
WAYS = ("by multiple shooting", "by single shooting")


def stage_label(stage: int, count: int) -> str:
    """What stage ``stage`` of ``solver.grow_obstacles = count`` plans around, in words."""
    if stage == 0:
        return "without the obstacles"
    return "around the obstacles at full size" if stage == count else f"around the obstacles at {stage}/{count} size"


def growing(problem: Problem) -> bool:
    """Whether ``problem`` is planned in stages: it has stages (``grow_obstacles``, or uaplan's
    choice on automatic settings) and a clearance bound has obstacles to grow."""
    return bool(problem.settings.obstacle_stages) and any(
        isinstance(b, Clearance) and b.scene.obstacles for b in problem.bounds)


def stage_problem(problem: Problem, stage: int) -> Problem:
    """The problem of stage ``stage`` (0 to the settings' ``obstacle_stages``): 0 without the clearance bounds,
    k with every obstacle at k/N of its size, N the problem itself.  The stages before the last
    have no objective: they are stepping stones, where a plan is enough."""
    count = problem.settings.obstacle_stages
    if stage == count:
        return problem
    if stage == 0:
        bounds = [b for b in problem.bounds if not isinstance(b, Clearance)]
    else:
        bounds = [b.scaled(stage / count) if isinstance(b, Clearance) else b for b in problem.bounds]
    return replace(problem, bounds=bounds, objective=None)


def solve_growing(problem: Problem, callback: Callable[[Iteration], object] | None = None,
                  on_refine: Callable[[int, PlanResult], None] | None = None) -> PlanResult:
    """Plan ``problem`` in its obstacle-growth stages (the module's notes): the stepping stones
    by the planner alone, the last (the problem itself) by
    :func:`~uaplan.refinement.solve_refining`; a problem that does not grow is solved at once.

    ``callback`` receives every stage's iterations, numbered on from the last stage's and with
    ``stage`` set (and ``branch`` for two plans side by side); ``on_refine`` is passed to the last
    stage.  Where the callback stops an earlier stage, the result is its plan re-simulated on the
    task itself, with status STOPPED."""
    if not growing(problem):
        return solve_refining(problem, callback, on_refine)
    count = problem.settings.obstacle_stages
    settings = problem.settings
    plan = None  # (lambda, T) of the last stage that did not fail
    offset, earlier = 0, []
    first = 0  # the first stage planned alone
    if side_by_side(settings):
        outcome = _two_plans(problem, callback)
        earlier.extend(outcome.reports)
        offset += sum(report.iterations for report in outcome.reports)
        if outcome.stopped is not None:
            return replace(outcome.stopped, stages=tuple(earlier))
        first, settings = outcome.next_stage, outcome.settings
        plan = outcome.plan
    for stage in range(first, count + 1):
        trial = _trial(problem, stage, settings, plan)
        numbered = _numbered(callback, offset, stage)
        if stage == count:
            result = solve_refining(trial, numbered, on_refine)
            break
        # a stepping stone: converged on its grid is enough (the dense re-simulation of the three-link
        # arm's 60 003 samples against two boxes costs 3.2 s, as much as its 5-13 iterations)
        result = ImbalancedJacobianPlanner(trial, numbered, resimulate=False).solve()
        offset += result.iterations
        earlier.append(_report(stage_label(stage, count), result))
        settings = _next_settings(result, settings)
        if result.status is Status.STOPPED:
            result = _stopped(problem, settings, result)
            break
        if result.status is Status.UNVERIFIED:  # (converged, and not re-simulated)
            plan = (result.lam, result.horizon)
    return replace(result, stages=tuple(earlier))


def side_by_side(settings) -> bool:
    """Whether the stages start with two plans side by side: on automatic settings that begin
    on multiple shooting, with at least one stepping stone around the obstacles (the module's
    notes).  A task that names its discretization gets the one plan it names."""
    return bool(settings.automatic) and settings.segments > 1 and settings.obstacle_stages >= 2


class _Outcome(NamedTuple):
    """Where the two plans side by side leave the stages."""

    reports: list  # their stage reports
    plan: tuple | None  # (lambda, T) the next stage starts from, None for lambda0
    settings: SolverSettings  # the settings it continues on
    next_stage: int  # the first stage after them
    stopped: PlanResult | None  # the task's STOPPED result where the callback ended the run


def _two_plans(problem: Problem, callback) -> _Outcome:
    """Stage 0 by multiple and by single shooting, then stage 1 from each plan, step for step,
    until one converges on its grid: it goes on, the other is dropped (the module's notes)."""
    count = problem.settings.obstacle_stages
    ways = (problem.settings, problem.settings.replace(segments=1, automatic=True))
    reports, offset, plans, afters = [], 0, [], []
    for branch, settings in enumerate(ways, start=1):
        trial = _trial(problem, 0, settings)
        result = ImbalancedJacobianPlanner(trial, _numbered(callback, offset, 0, branch), resimulate=False).solve()
        offset += result.iterations
        reports.append(_report(f"{stage_label(0, count)} {WAYS[branch - 1]}", result))
        after = _next_settings(result, settings)
        afters.append(after)
        if result.status is Status.STOPPED:
            return _Outcome(reports, None, after, 1, _stopped(problem, after, result))
        if result.status is Status.UNVERIFIED:
            plans.append((branch, (result.lam, result.horizon), after))
    if len(plans) < 2:  # one plan (or none) to start from: the stages go on from it alone
        _, plan, after = plans[0] if plans else (1, None, afters[0])  # (lambda0 on the first one's grid)
        return _Outcome(reports, plan, after, 1, None)
    steps_taken = [0, 0]
    planners = [ImbalancedJacobianPlanner(
        _trial(problem, 1, after, plan),
        _numbered(callback, offset, 1, branch, steps_taken), resimulate=False) for branch, plan, after in plans]
    endings = _step_for_step(planners)
    results = {k: planner.finish(ending) for k, (planner, ending) in enumerate(zip(planners, endings))
               if ending is not None}
    winner = next((k for k in results if results[k].status in (Status.UNVERIFIED, Status.STOPPED)), None)
    for k, planner in enumerate(planners):
        label = f"{stage_label(1, count)}, from the plan {WAYS[k]}"
        if k in results:
            reports.append(_report(label, results[k]))
        else:  # dropped where the other converged
            norms = np.array([norm for norm, _, _ in planner.history], dtype=float)
            reports.append(StageReport(label, DROPPED, sum(1 for _, step, _ in planner.history if step > 0), norms))
    if winner is None:  # neither converged: the stages go on from the first plan without the obstacles
        _, plan, after = plans[0]
        return _Outcome(reports, plan, after, 2, None)
    result = results[winner]
    after = _next_settings(result, planners[winner].problem.settings)
    if result.status is Status.STOPPED:
        return _Outcome(reports, None, after, 2, _stopped(problem, after, result))
    return _Outcome(reports, (result.lam, result.horizon), after, 2, None)


def _step_for_step(planners: list) -> list:
    """Run the planners' iterations in turn, one step each, until one ends converged (or
    stopped by the callback): the :class:`~uaplan.planner.Ending` of each run that ended, None
    for a run dropped before its end.  A run that fails leaves the other to go on alone."""
    runs = [planner.steps() for planner in planners]
    endings: list = [None] * len(runs)
    live = list(range(len(runs)))
    with quiet_overflow():
        while live:
            for k in list(live):
                try:
                    next(runs[k])
                except StopIteration as done:
                    endings[k] = done.value
                    live.remove(k)
                    if done.value.status in (Status.CONVERGED, Status.STOPPED):
                        for other in live:
                            runs[other].close()
                        return endings
    return endings


def _numbered(callback, offset: int, stage: int, branch: int = 0, steps_taken: list | None = None):
    """The callback for a stage's planner: its iterations numbered on from ``offset``, with
    ``stage`` and ``branch`` set; two plans side by side share ``steps_taken`` (each one's steps
    so far), so that their reports count the steps of both."""
    if callback is None:
        return None

    def report(it: Iteration):
        if steps_taken is None:
            number = offset + it.iteration
        else:
            steps_taken[branch - 1] = it.iteration
            number = offset + sum(steps_taken)
        return callback(it._replace(iteration=number, stage=stage, branch=branch))

    return report


def _report(label: str, result: PlanResult) -> StageReport:
    """A stepping stone's report."""
    converged = result.status is Status.UNVERIFIED  # (converged, and not re-simulated)
    return StageReport(label, CONVERGED_ON_GRID if converged else result.status.value, result.iterations,
                       result.error_norms)


def _next_settings(result: PlanResult | None, settings):
    """The settings the stage after a stepping stone runs on: single shooting (it starts next to
    a plan), on the grid the stone finished on."""
    done = result.problem.settings if result is not None and result.problem is not None else settings
    return done.replace(segments=1, automatic=done.automatic)


def _trial(problem: Problem, stage: int, settings: SolverSettings, plan: tuple | None = None) -> Problem:
    """Stage ``stage``'s problem on ``settings``, from ``plan`` = (lambda, T) (lambda0 for None)."""
    trial = replace(stage_problem(problem, stage), settings=settings)
    return trial if plan is None else trial.starting_from(*plan)


def _stopped(problem: Problem, settings: SolverSettings, stopped: PlanResult) -> PlanResult:
    """The plan of a stage the callback ``stopped``, re-simulated and verified on the task
    ``problem`` itself (on ``settings``), as a STOPPED result (the planner's own ending where its
    callback stops it before the first step)."""
    task = replace(problem, settings=settings).starting_from(stopped.lam, stopped.horizon)
    return ImbalancedJacobianPlanner(task, lambda it: True).solve()
