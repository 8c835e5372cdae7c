"""The step search of the iteration (19): how far to go along the Jacobian direction.

The state it carries from one iteration to the next is explicit (:class:`StepState`): the step
factor alpha, whether the last first trial was taken, and the last error norm.  The planner owns
the state, one per run of the iteration; the search itself keeps none.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, NamedTuple

import numpy as np

#: Smallest step factor tried before the iteration is declared stalled.
MIN_STEP = 1e-6
#: The step search halves the step looking for a lower error down to this fraction of the
#: step it started from before it takes an uphill step.
MONOTONE_REACH = 1.0 / 16.0
#: An uphill step is taken only while its error stays below this multiple of the best so far.
UPHILL_FACTOR = 2.0
#: An uphill escape whose penalty exceeds this multiple of the larger of the current penalty
#: and its target P* is refused: it has jumped far across a bound.
PENALTY_JUMP = 1e3


@dataclass
class StepState:
    """What the step search carries between iterations.

    Attributes:
        alpha: The step factor the next search starts from (doubled after a downhill step up to
            ``max_step``, halved after an uphill one, by the planner).
        first_trial_taken: Whether the last search took its first trial (then the next one
            integrates its trials with the sensitivities: the accepted one carries its Jacobian).
        previous_norm: ||e|| before the last step (quadratic convergence is extrapolated from it).
    """

    alpha: float
    first_trial_taken: bool = True
    previous_norm: float = math.inf


class Step(NamedTuple):
    """The step a search found: its factor, the evaluation there with its error and norm, whether
    it lowered the error, and how many trials it took."""

    alpha: float
    evaluation: object
    error: np.ndarray
    norm: float
    downhill: bool
    trials: int


class StepSearch:
    """Halving search along d for a lower error, with the uphill escape of the planner's notes.

    Args:
        error: The extended error e of an evaluation (the planner's ``error``).
        tolerance: The convergence tolerance on ||e||.
        penalty_goal: The penalty target P* (``inf``: no trial is refused for its penalty).
    """

    def __init__(self, error: Callable[[Any], np.ndarray], tolerance: float, penalty_goal: float = math.inf):
        self.error = error
        self.tolerance = tolerance
        self.penalty_goal = penalty_goal

    def __call__(self, shooting, z, d, state: StepState, current: float, best: float, rows: int,
                 penalty: float = 0.0) -> Step | None:
        """The step from z along d, or None when stalled (``penalty``: x_pen(T) at z).

        A trial is judged on the rows of e that the direction was computed from (the first
        ``rows``; ``current`` is their norm at z): while the penalty row is left out of J (the
        bounds far), a trial is not refused for what the penalty says of it, so that a bound
        whose penalty is negligible does not constrain the step; the report and the
        convergence test use the whole e.  An uphill escape (a trial taken although it does not
        lower the error, while it stays within ``UPHILL_FACTOR`` of the best) is refused when it
        lands far across a bound - its penalty more than ``PENALTY_JUMP`` times the larger of the
        current penalty and the target: taken, it leaves the iterate deep in violation, where the
        run crawls (a pendubot swing-up of the corpus, 007, ran into its 120 s timeout without
        this rule and plans in seconds with it).  A downhill trial is judged on the
        direction's rows alone: refusing those too lost two corpus tasks whose first steps cross
        a bound briefly on their way (022, 079 of benchmarks/README.md, "The corpus").

        Trials are integrated with the sensitivities only while the first trial tends to be
        taken (then the accepted trial already carries its Jacobian); while trials tend to fail,
        they are forward passes (a third of the cost) and the Jacobian is integrated once, at
        the step taken.
        """
        alpha = state.alpha
        fallback = None
        trial, trials = alpha, 0
        # a step expected to end the iteration needs no sensitivities either
        with_jacobian = state.first_trial_taken and not self._last_step_expected(state, current)
        found = None
        while trial >= MIN_STEP:
            trials += 1
            candidate = shooting(z + trial * d, jacobian=with_jacobian)
            if candidate.finite:
                e = self.error(candidate)
                norm = float(np.linalg.norm(e))
                merit = norm if rows >= e.size else float(np.linalg.norm(e[:rows]))
                if merit < current:
                    found = (trial, candidate, e, norm, True)
                    break
                jumped = candidate.penalty > PENALTY_JUMP * max(penalty, self.penalty_goal)
                if fallback is None and merit <= UPHILL_FACTOR * best and not jumped:
                    fallback = (trial, candidate, e, norm, False)
            trial *= 0.5
            if fallback is not None and trial < alpha * MONOTONE_REACH:
                break
        found = found or fallback
        state.first_trial_taken = found is not None and found[0] == alpha
        if found is None:
            return None
        step, candidate, e, norm, downhill = found
        if candidate.jacobian is None and norm > self.tolerance:
            candidate = shooting(z + step * d, jacobian=True)
            if not candidate.finite:  # the sensitivities overflowed where the motion did not
                return None
        return Step(step, candidate, e, norm, downhill, trials)

    def _last_step_expected(self, state: StepState, current: float) -> bool:
        """Whether quadratic convergence, extrapolated from the last two norms, puts the next one
        below the tolerance (then trials are forward passes: no Jacobian is needed after them)."""
        previous = state.previous_norm
        return current < previous and current * current / previous < 0.1 * self.tolerance
