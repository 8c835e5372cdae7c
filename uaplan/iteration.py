"""The record of one iteration, passed to the planner's one callback (and the CLI's progress)."""

from __future__ import annotations

import math
from typing import NamedTuple

#: The ends of ``Iteration.phase`` in the plans of easier tasks, tried as initial guesses after a
#: first plan that stalled (:func:`uaplan.restarts.easier_tasks`): the task without its bounds,
#: and with its passive joints damped.
UNBOUNDED = ", without the bounds"
UNDAMPED = ", with the passive joints damped"
EASIER = (UNBOUNDED, UNDAMPED)


class Iteration(NamedTuple):
    """Progress report passed to the callback after lambda0 and after every iteration.

    Attributes:
        iteration: Iteration number (0 for lambda0).
        error_norm: ||e|| after the iteration.
        end_point_error: ||x(T) - x_d||.
        penalty: x_pen(T).
        step: Step factor alpha taken (0 for lambda0).
        trials: End-point evaluations the step search needed.
        bound_margin: Smallest distance to a bound on the integration grid (torques on 101 of its
            points; negative when violated; ``inf`` without bounds).
        phase: ``"single shooting"`` or ``"multiple shooting"`` (``"optimization"`` in the
            objective's phase); ending in one of ``EASIER`` in the plan of an easier task.
        restart: True for the report of a new start (single shooting from lambda0 after
            multiple shooting gave up, or a refined grid); it takes no step, so ``iteration``
            repeats the count of steps taken before it.
        attempt: Which initial guess is being solved (1 for lambda0; ``plan(restarts=K)``).
        refinement: How many times the grid has been refined in this attempt.
        steps: Integration steps of the grid the iteration runs on.
        cost: The objective's value (NaN without an objective).
        optimality: The objective's relative projected gradient, in the ``optimization`` phase
            (:mod:`uaplan.optimality`; NaN before it).
        horizon: The horizon T of this iterate [s] (a free horizon's changes).
        stage: The obstacle-growth stage (``solver.grow_obstacles``, :mod:`uaplan.obstacle_growth`):
            0 without the obstacles, N at their full size; 0 where the obstacles do not grow.
        branch: Which of two plans planned side by side (:mod:`uaplan.obstacle_growth`: on
            automatic settings, the plans without the obstacles by multiple and by single
            shooting, and the first stage around them from each): 1 or 2; 0 elsewhere.

    The callback that receives it can end the run: returning True or raising ``StopIteration``
    stops the planner with status ``STOPPED`` (the result holds the last iterate, re-simulated).
    """

    iteration: int
    error_norm: float
    end_point_error: float
    penalty: float
    step: float
    trials: int
    bound_margin: float
    phase: str = "single shooting"
    restart: bool = False
    attempt: int = 1
    refinement: int = 0
    steps: int = 0
    cost: float = math.nan
    optimality: float = math.nan
    horizon: float = math.nan
    stage: int = 0
    branch: int = 0
