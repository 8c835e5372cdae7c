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
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

from .constraints import Clearance
from .iteration import Iteration
from .planner import ImbalancedJacobianPlanner
from .problem import Problem
from .refinement import solve_refining
from .result import PlanResult, StageReport, Status

#: The status a stage before the last reports when it converged on its grid (it is not
#: re-simulated: the last stage is).
CONVERGED_ON_GRID = "converged on its grid"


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
    ``stage`` set; ``on_refine`` is passed to the last stage.  Where the callback stops an earlier
    stage, the result is its plan re-simulated on the task itself, with status STOPPED."""
    if not growing(problem):
        return solve_refining(problem, callback, on_refine)
    count = problem.settings.obstacle_stages
    settings = problem.settings
    plan = None  # (lambda, T) of the last stage that did not fail
    offset, earlier = 0, []
    for stage in range(count + 1):
        trial = replace(stage_problem(problem, stage), settings=settings)
        if plan is not None:
            trial = trial.starting_from(*plan)
        numbered = None if callback is None else (
            lambda it, k=offset, s=stage: callback(it._replace(iteration=it.iteration + k, stage=s)))
        if stage == count:
            result = solve_refining(trial, numbered, on_refine)
            break
        # a stepping stone: converged on its grid is enough (the dense re-simulation of the three-link
        # arm's 60 003 samples against two boxes costs 3.2 s, as much as its 5-13 iterations)
        result = ImbalancedJacobianPlanner(trial, numbered, resimulate=False).solve()
        offset += result.iterations
        converged = result.status is Status.UNVERIFIED  # (converged, and not re-simulated)
        earlier.append(StageReport(stage_label(stage, count), CONVERGED_ON_GRID if converged else result.status.value,
                                   result.iterations, result.error_norms))
        # the next stage starts next to a plan: single shooting, on the grid this one finished on
        done = result.problem.settings if result.problem is not None else settings
        settings = done.replace(segments=1, automatic=done.automatic)
        if result.status is Status.STOPPED:
            result = _stopped(replace(problem, settings=settings).starting_from(result.lam, result.horizon))
            break
        if converged:
            plan = (result.lam, result.horizon)
    return replace(result, stages=tuple(earlier))


def _stopped(problem: Problem) -> PlanResult:
    """``problem``'s lambda0 re-simulated and verified, as a STOPPED result (the planner's own
    ending where its callback stops it before the first step)."""
    return ImbalancedJacobianPlanner(problem, lambda it: True).solve()
