"""The step search on a map whose answers are known: a one-parameter 'motion' whose goal error
changes linearly along the direction and whose penalty, negligible at the start, jumps once the
trial crosses a bound at a known step factor."""

import math
from types import SimpleNamespace

import numpy as np

from uaplan.step_search import MONOTONE_REACH, PENALTY_JUMP, StepSearch, StepState

TARGET = 5e-7  # P*
BOUND_AT = 0.3  # a trial at a step factor beyond this lands far across a bound


def map_with_slope(slope):
    """At z (the step factor taken from 0 along d = 1): goal error 1 + slope * z, and a penalty
    that is negligible below the bound and 10 x PENALTY_JUMP x P* past it."""

    def shooting(z, jacobian=False):
        alpha = float(z[0])
        penalty = 1e-12 if alpha <= BOUND_AT else 10 * PENALTY_JUMP * TARGET
        return SimpleNamespace(finite=True, penalty=penalty, jacobian=np.ones((1, 1)) if jacobian else None,
                               goal=1.0 + slope * alpha)

    return shooting


def error(evaluation):
    excess = evaluation.penalty / TARGET
    return np.array([evaluation.goal, math.log(excess) if excess > 1 else 0.0])


def search(slope, penalty_goal):
    step = StepState(alpha=1.0)
    return StepSearch(error, 1e-9, penalty_goal)(map_with_slope(slope), np.zeros(1), np.ones(1), step, current=1.0,
                                                 best=1.0, rows=1)  # the penalty row out of J


def halvings_to_reach():
    """Trials from 1 until the search stops looking below a fallback found at 1: 1, 1/2, ... 1/16."""
    return int(round(-math.log2(MONOTONE_REACH))) + 1


def test_an_uphill_escape_far_across_a_bound_is_refused():
    found = search(slope=0.5, penalty_goal=TARGET)  # uphill everywhere, within UPHILL_FACTOR of the best
    assert not found.downhill
    assert found.alpha == 0.25  # 1 and 0.5 land past the bound; 0.25 is the first escape inside it
    assert found.trials == halvings_to_reach()  # 1 ... 1/16 tried: no downhill trial among them


def test_without_a_penalty_goal_the_uphill_escape_is_the_full_step():
    found = search(slope=0.5, penalty_goal=math.inf)
    assert not found.downhill and found.alpha == 1.0 and found.trials == halvings_to_reach()


def test_a_downhill_trial_across_a_bound_is_judged_on_the_directions_rows():
    found = search(slope=-1.0, penalty_goal=TARGET)  # the full step lowers the goal error, past the bound
    assert found.downhill and found.alpha == 1.0 and found.trials == 1
    assert found.evaluation.penalty > PENALTY_JUMP * TARGET
