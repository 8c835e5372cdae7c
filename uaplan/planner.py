"""The imbalanced Jacobian algorithm (19) with step control.

The error is that of the *extended* system (12),

    e = (x(T) - x_d,  max(x_pen(T) - c tol, 0)),

the Jacobian that of the *regularized* system (18),

    J = (dx(T)/dlambda;  dx_pen(T)/dlambda + rho dx_reg(T)/dlambda),

and each iteration moves lambda along the direction d = -J^# e of (19).  The paper takes a fixed
fraction gamma of d.  That is fragile: on the RR-bar task the paper's gamma = 0.5 diverges from
the paper's lambda0, and a fixed gamma needs many iterations where the error is already small.
The safeguards, and why each is there:

* **Step control.**  The step factor alpha starts at gamma.  A trial step that does not reduce
  ||e|| (or gives a non-finite state) is halved and retried from the same lambda; an accepted step
  lets alpha grow (x2) up to ``max_step``, so the iteration turns into full Gauss-Newton steps,
  with quadratic convergence, once the model is trustworthy.  The user's gamma is therefore only
  the starting point, never a value to find by trial.
* **Pseudo-inverse by SVD.**  Far from every bound the penalty gradient underflows and the
  penalty row is carried by rho * d(x_reg); J J^T is then badly conditioned, so J^# e is the
  minimum-norm least-squares solution computed by SVD, discarding singular values below
  ``1e-13`` of the largest.
* **Light regularization.**  rho ~ 1e-6 keeps the penalty row alive without letting the
  regularization dominate the direction (rho = 1, the paper's r(x) = x^T x, stalls where a bound
  binds; 1e-8 loses the row to rounding).
* **Penalty target.**  p(x, beta) never vanishes, so the penalty row asks only for the penalty
  above ``penalty_target * tolerance``; asking for 0 would chase an unreachable floor.

Non-convergence, a stall (no step reduces the error) and divergence are returned as a status in
the :class:`~uaplan.result.PlanResult`, never raised.
"""

from __future__ import annotations

import time
from typing import Callable, NamedTuple

import numpy as np

from .end_point_map import Trajectory
from .problem import Problem
from .result import PlanResult, Status
from .verification import verify

#: Smallest step factor tried before the iteration is declared stalled.
MIN_STEP = 1e-6
#: The step search halves the step looking for a lower error down to this fraction of the
#: step it started from; only then does it accept an uphill step (the first one tried).
MONOTONE_REACH = 1.0 / 16.0
#: An uphill step is accepted only while its error stays below this multiple of the best.
UPHILL_FACTOR = 2.0
#: The penalty row enters J only once the penalty exceeds this fraction of its target.
ROW_ACTIVATION = float(__import__("os").environ.get("ACT", "1e-2"))
#: Singular values of J below this fraction of the largest are discarded.
RCOND = 1e-13


class Iteration(NamedTuple):
    """Progress report passed to the callback after every iteration.

    Attributes:
        iteration: Iteration number (0 for lambda0).
        error_norm: ||e|| after the iteration.
        end_point_error: ||x(T) - x_d||.
        penalty: x_pen(T).
        step: Step factor alpha taken (0 for lambda0).
        trials: End-point evaluations the step control needed.
    """

    iteration: int
    error_norm: float
    end_point_error: float
    penalty: float
    step: float
    trials: int


class ImbalancedJacobianPlanner:
    """Solves a :class:`~uaplan.problem.Problem` by the iteration (19) with step control.

    Args:
        problem: The motion planning problem.
        callback: Called with an :class:`Iteration` after lambda0 and every iteration.
    """

    def __init__(self, problem: Problem, callback: Callable[[Iteration], None] | None = None):
        self.problem = problem
        self.settings = problem.settings
        self.callback = callback
        self.end_point_map = problem.end_point_map()
        self._has_bounds = bool(problem.penalty)
        self._target = self.settings.penalty_target * self.settings.tolerance

    # ----------------------------------------------------------------------------------------
    def error(self, trajectory: Trajectory) -> np.ndarray:
        """Extended-system error e of Eq. (12)."""
        e = trajectory.final_state - self.problem.goal
        if self._has_bounds:
            e = np.append(e, max(trajectory.penalty - self._target, 0.0))
        return e

    def jacobian(self, trajectory: Trajectory) -> np.ndarray:
        """Regularized-system Jacobian J of Eq. (18)."""
        J = trajectory.jacobian
        if self._has_bounds and trajectory.penalty > ROW_ACTIVATION * self._target:
            row = trajectory.penalty_gradient + self.settings.regularization * trajectory.regularization_gradient
            J = np.vstack((J, row))
        return J

    @staticmethod
    def direction(J: np.ndarray, e: np.ndarray) -> np.ndarray:
        """d = -J^# e of (19): the minimum-norm least-squares solution of J d = -e, by SVD."""
        d, *_ = np.linalg.lstsq(J, -e[: J.shape[0]], rcond=RCOND)
        return d

    def predicted_error(self, trajectory: Trajectory, d: np.ndarray, alpha: float) -> np.ndarray:
        """The extended error (12) that the linearization predicts after the step alpha d.

        The penalty row uses the extended system's own gradient (not the regularized row of J):
        it is the extended error the step will be judged by.
        """
        e = trajectory.final_state + alpha * (trajectory.jacobian @ d) - self.problem.goal
        if self._has_bounds:
            predicted_penalty = trajectory.penalty + alpha * (trajectory.penalty_gradient @ d)
            e = np.append(e, max(predicted_penalty - self._target, 0.0))
        return e

    def mismatch(self, trajectory, e, d, alpha, e_new) -> float:
        """How far the error after a step is from the linear prediction, relative to the
        change predicted: 0 when the model is exact, about 1 when it explains nothing."""
        predicted = self.predicted_error(trajectory, d, alpha)
        change = np.linalg.norm(e - predicted)
        if change == 0.0:
            return np.inf
        return float(np.linalg.norm(e_new - predicted) / change)

    def _report(self, *args) -> None:
        if self.callback is not None:
            self.callback(Iteration(*args))

    # ----------------------------------------------------------------------------------------
    def solve(self) -> PlanResult:
        """Run the iteration; the result carries a status instead of raising on failure."""
        settings, problem = self.settings, self.problem
        started = time.perf_counter()
        lam = np.array(problem.initial, dtype=float)
        trajectory = self.end_point_map(lam, jacobian=True)
        norms: list[float] = []
        steps_taken: list[float] = []
        status = Status.MAX_ITERATIONS
        if not trajectory.finite:
            status = Status.DIVERGED
        else:
            e = self.error(trajectory)
            norms.append(float(np.linalg.norm(e)))
            steps_taken.append(0.0)
            self._report(0, norms[-1], self._end_point_error(trajectory), trajectory.penalty, 0.0, 1)
            alpha = settings.gamma
            best = norms[-1]
            for iteration in range(1, settings.max_iterations + 1):
                if norms[-1] <= settings.tolerance:
                    status = Status.CONVERGED
                    break
                d = self.direction(self.jacobian(trajectory), e)
                trials, fallback, accepted = 0, None, None
                trial = alpha
                while trial >= MIN_STEP:
                    trials += 1
                    candidate = self.end_point_map(lam + trial * d, jacobian=True)
                    if candidate.finite:
                        e_candidate = self.error(candidate)
                        norm = float(np.linalg.norm(e_candidate))
                        if norm < norms[-1]:
                            accepted = (trial, candidate, e_candidate, norm)
                            break
                        if fallback is None and norm <= UPHILL_FACTOR * best:
                            fallback = (trial, candidate, e_candidate, norm)
                    trial *= 0.5
                    if fallback is not None and trial < alpha * MONOTONE_REACH:
                        break
                downhill = accepted is not None
                accepted = accepted or fallback
                if accepted is None:
                    status = Status.STALLED
                    break
                alpha, trajectory, e, norm = accepted
                lam = lam + alpha * d
                norms.append(norm)
                steps_taken.append(alpha)
                self._report(
                    iteration, norm, self._end_point_error(trajectory), trajectory.penalty, alpha, trials
                )
                best = min(best, norm)
                alpha = min(2.0 * alpha, settings.max_step) if downhill else 0.5 * alpha
            else:
                if norms[-1] <= settings.tolerance:
                    status = Status.CONVERGED
        elapsed = time.perf_counter() - started
        return PlanResult.build(
            problem,
            lam,
            trajectory,
            status,
            np.array(norms),
            np.array(steps_taken),
            elapsed,
            verify(problem, lam),
        )

    def _end_point_error(self, trajectory: Trajectory) -> float:
        return float(np.linalg.norm(trajectory.final_state - self.problem.goal))


def plan(problem: Problem, callback: Callable[[Iteration], None] | None = None) -> PlanResult:
    """Plan a motion for ``problem`` with the imbalanced Jacobian algorithm (19).

    Args:
        problem: The constrained motion planning problem.
        callback: Optional progress callback, called with an :class:`Iteration` per iteration.

    Returns:
        The :class:`~uaplan.result.PlanResult`; check ``result.success`` and ``result.message``.
    """
    return ImbalancedJacobianPlanner(problem, callback).solve()
