"""The hand-over from multiple to single shooting.

With ``solver.segments`` > 1 the planner first iterates on the lifted map of
:mod:`uaplan.shooting` (lambda and the node states), then finishes on the paper's single
shooting from the lambda it found, so that lambda alone is the plan.  Where the lifted
iteration gives up - it stalls, goes ``LIFTED_PATIENCE`` iterations without lowering its best
error, or crawls (its step factors stay small: ``CRAWL_STEP``) - single shooting starts over from
lambda0 instead (the acrobot swing-up on the automatic grid: 8 lifted iterations that crawl from
the first on, then 10 single-shooting ones).
"""

from __future__ import annotations

import numpy as np

from .controllability import check_gram_rank
from .errors import ControllabilityError
from .result import Status

#: The multiple-shooting iteration hands over to single shooting from lambda0 after this many
#: iterations without lowering its best error by ``planner.PROGRESS`` (the acrobot swing-up: best
#: error 3.4 from iteration 19 on; the slowest lifted run that converges waits 74).
LIFTED_PATIENCE = 100
#: ... and as soon as it crawls: the median step factor of its last ``CRAWL_WINDOW`` iterations
#: below ``CRAWL_STEP``.  A lifted run that helps takes full steps within a dozen iterations, or
#: dips to 0.03-0.1 and recovers (a three-link arm with two passive joints, a 9-knot B-spline
#: and every velocity within 8 rad/s: converged in 29 lifted iterations, where single shooting
#: takes more than 1000); one that does not help creeps at 1e-3 to 2e-2 for hundreds (the same
#: arm with 6 knots and |v| <= 10: 112 lifted iterations before the patience ran out, 136 in all
#: against 25 by single shooting; the acrobot; a frame goal).  Over the automatic lifted runs of
#: the 19 shipped examples without obstacles and these two arms, windows of 4 to 8 iterations
#: stop the same runs and spare the same ones, the shorter window sooner: on 5, the two-link reach
#: of a frame goal (examples/rr_reach.yaml) hands over after 5 iterations instead of 28 (14 in
#: all instead of 37), the acrobot after 9 instead of 11 (after 8 since a step the finer grid
#: confirms stands: :func:`uaplan.planner._confirmed`).
CRAWL_WINDOW = 5
CRAWL_STEP = 3e-2


def lifted_phase(planner, lam: np.ndarray, history):
    """Multiple shooting from lambda0: (lambda, its single-shooting evaluation, restart,
    stopped) for the finish, the evaluation at lambda0 with restart True where the lifted
    iteration gave up, or None where the lifted map is not finite at its start; stopped is
    True where the callback ended the run."""
    problem, lifted = planner.problem, planner.shooting_map
    # nodes on the straight line to a goal state, else on lambda0's motion (a forward pass)
    motion = None if problem.target.nominal_state() is not None else planner.end_point_map(lam).trajectory
    z = lifted.initial_point(lam, motion)
    first = lifted(z, jacobian=True)
    if not first.finite:
        return None
    try:
        check_gram_rank(problem, lifted.condensed_jacobian(first), first.final_state)
    except ControllabilityError:
        if not planner.settings.automatic:
            raise
        # on the automatic grid the lifted map's segments can be finite where lambda0's whole
        # motion is not (a stiff model on 40 steps: an xArm7 with damped joints), and its
        # condensed Jacobian then says nothing; single shooting refines the grid until lambda0's
        # motion is finite and checks the Gram rank there (a task the coupling cannot move is
        # refused by that check just the same)
        return None

    status, z, _ = planner.iterate(lifted, z, first, history, planner.settings.max_iterations,
                                   patience=LIFTED_PATIENCE, crawl=(CRAWL_WINDOW, CRAWL_STEP))
    if status is Status.STOPPED:
        lam = z[: problem.plan_size]
        return lam, planner.end_point_map(lam), False, True
    if status is not Status.CONVERGED:  # the paper's single shooting from lambda0 instead
        return lam, planner.end_point_map(lam, jacobian=True), True, False
    lam = z[: problem.plan_size]
    evaluation = planner.end_point_map(lam)  # the sensitivities only if a step is needed
    if not (evaluation.finite and np.linalg.norm(planner.error(evaluation)) <= planner.settings.tolerance):
        evaluation = planner.end_point_map(lam, jacobian=True)
    return lam, evaluation, False, False
