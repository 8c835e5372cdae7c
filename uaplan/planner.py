"""The imbalanced Jacobian algorithm (19) with step control.

Each iteration moves lambda along d = -J^# e (19): the error e is that of the *extended*
system (10), the Jacobian J that of the *regularized* system (11).  With x_pen the penalty
state, x_reg the integral of the problem's regularizer (:mod:`uaplan.costs`; the paper's
r(x) = x^T x by default), and P* = ``penalty_target * tolerance``:

    e = ( x(T) - x_d ,  log(x_pen(T) / P*) if x_pen(T) > P* else 0 ),
    J = ( dx(T)/dlambda ;  (dx_pen(T)/dlambda + rho P* dx_reg(T)/dlambda) / x_pen(T) ).

The paper's plain iteration (fixed gamma, row x_pen with r(x) = x^T x) converges on PR-bar but
diverges on RR-bar at the paper's gamma = 0.5 and stalls for hundreds of iterations where a bound
binds.  The changes, and why each is there:

* **Step control.**  The step factor alpha starts at the user's gamma.  A trial step that does
  not lower ||e|| (or leaves a non-finite state) is halved and retried from the same lambda; an
  accepted step doubles alpha, up to ``max_step`` (1 = full Gauss-Newton step), so the iteration
  ends with quadratic convergence.  gamma is a starting point, never a value to find by trial.
* **Uphill escape.**  Where the error has a shallow local minimum (the RR-bar tasks), steps that
  lower the error exist only at vanishing alpha.  Once halving has shrunk the trial step to
  ``MONOTONE_REACH`` of its start without a decrease, the first trial whose error stays below
  ``UPHILL_FACTOR`` times the best so far is taken instead, as the plain iteration would, and
  alpha is halved for the next iteration.
* **Penalty target.**  p(x, beta) never vanishes, so the penalty row asks only for the penalty
  above P*; asking for 0 would chase an unreachable floor.
* **Logarithmic penalty row.**  Inside the smooth plus function the penalty is exponential in the
  distance to a bound, so its linearization mispredicts by a factor e^(beta * step); its
  logarithm is nearly linear in that distance, and Gauss-Newton on it converges where the plain
  row crawls (a binding bound).
* **A bounded ask (opt-in).**  With ``penalty_step`` set, the penalty row's right-hand side asks
  one step for at most that factor less penalty.  A motion through obstacles can start 10^5
  above the target: the linearized log row then asks the step to clear every collision at once,
  the step search halves it to nothing and the iteration crawls (the ur5 among a table and a
  crate: at step factors of 2e-4 after 73 iterations; with ``penalty_step: 1000``, converged in
  23).  It is not the default: on RR-bar past a post it stalls where the whole ask converges.
* **Row activation and light regularization.**  While x_pen(T) is below ``ROW_ACTIVATION`` P*
  the bound is far and its row would only constrain the step (with rho dx_reg it asks that
  integral of x^T x stay fixed, whatever rho is): it is left out.  Where it is used, the
  regularization enters relative to the target (rho P*), light enough not to steer the step
  (rho = 1 of the paper stalls on binding bounds) while keeping the row non-zero.
* **Forward trials.**  While trial steps tend to fail, or when quadratic convergence predicts
  the last step, trials are integrated without the sensitivities (a third of the cost) and the
  Jacobian once, at the step taken, if it is still needed.
* **Handover.**  Multiple shooting (``segments`` > 1) that stops making progress gives way to the
  paper's single shooting from lambda0 (:mod:`uaplan.handover`).
* **Grid refinement.**  A plan that converges on its grid but fails the dense re-simulation is
  continued on a finer grid (:func:`uaplan.refinement.solve_refining`), the steps grown as the integrator's order
  predicts for the missed error.
* **Pseudo-inverse by SVD.**  J^# e is the minimum-norm least-squares solution, singular values
  below ``RCOND`` of the largest discarded, so a nearly singular J J^T gives no blow-up.

Non-convergence, a stall (no step is acceptable) and divergence are returned as a status in the
:class:`~uaplan.result.PlanResult`, never raised.  What is refused, before any iteration, is a
lambda0 along which the Gram matrix (9) is singular: there the inertial coupling cannot move the
end point in every direction, and (19) has no direction to offer.
"""

from __future__ import annotations

import math
import time
from typing import Callable, Generator, Iterable, NamedTuple, TypeVar

import numpy as np

from .controllability import check_gram_rank
from .discretization import GridCheck
from .errors import ProblemError
from .handover import lifted_phase
from .horizon import project
from .iteration import Iteration
from .optimality import optimize
from .end_point_map import Trajectory
from .problem import OBJECTIVE, REGULARIZER, Problem
from .result import PlanResult, Status
from .shooting import ShootingEvaluation, ShootingMap
from .step_search import StepSearch, StepState
from .verification import not_resimulated, verify

#: The penalty row enters J once the penalty exceeds this fraction of its target P*.
ROW_ACTIVATION = 1e-2
#: An iteration "progresses" when it lowers the best error by this fraction (the hand-over's
#: patience counts the iterations that do not: :mod:`uaplan.handover`).
PROGRESS = 1e-3
#: Singular values of J below this fraction of the largest are discarded.
RCOND = 1e-13
#: Single shooting stops as STALLED after this many iterations without lowering its best error
#: by ``PROGRESS`` (multiple shooting hands over after ``handover.LIFTED_PATIENCE``): a run that
#: stops making progress does not run on to ``max_iterations``.  Measured on the corpus
#: (benchmarks/README.md, "The corpus"): the runs that converge never go 200 iterations without
#: progress.
SINGLE_PATIENCE = 200
#: Where lambda0's motion is not finite on the automatic grid, the grid grows this many times ...
STIFF_GROWTH = 4.0
#: ... at most this many times (40 steps to 2560) before the run is declared diverged
#: (:meth:`ImbalancedJacobianPlanner.finite_start`).
STIFF_REFINEMENTS = 3

T = TypeVar("T")


def median(values: Iterable[float]) -> float:
    """The median of ``values``, as :func:`statistics.median` computes it (the module costs a
    solve 8 ms of import, through fractions and decimal; ``np.median`` imports numpy.ma)."""
    ordered = sorted(values)
    if not ordered:
        raise ValueError("the median of no values")
    half = len(ordered) // 2
    return float(ordered[half]) if len(ordered) % 2 else 0.5 * (float(ordered[half - 1]) + float(ordered[half]))


def _confirmed(e: np.ndarray, before: float) -> bool:
    """Whether a step found on a grid too coarse for the motion it led to stands on the finer
    grid: its error ``e`` there is finite and below the error ``before`` it (the automatic grid's
    check; :meth:`ImbalancedJacobianPlanner.iterate`).

    Such a step's direction was computed where the grid was fine, and a step taken at its first
    trial was judged only there, where the finer grid judges it again; one that needed halving
    was also refused longer steps on the grid too coarse for them, and is taken again instead
    from the point before it.  A step that stands saves the Jacobian and trials of taking it again
    (the acrobot swing-up: 18 iterations instead of 20).  One that needed halving is not kept:
    the acrobot's first single-shooting step after the hand-over, on 60 steps (0.25 where 0.5 was
    refused there), lowers the error on 234 steps too, and the iteration from it crawls for 1000
    iterations."""
    norm = float(np.linalg.norm(e))
    return math.isfinite(norm) and norm < before


class Ending(NamedTuple):
    """How a run of :meth:`ImbalancedJacobianPlanner.steps` ended, for its ``finish``."""

    status: Status
    #: lambda (and T for a free horizon) of the last iterate.
    plan: np.ndarray
    evaluation: ShootingEvaluation
    #: (||e||, step factor, cost) per entry.
    history: list
    #: The objective's relative projected gradient at the end (NaN without an objective).
    measure: float
    #: Seconds the run took.
    elapsed: float


def quiet_overflow():
    """The planner's floating-point error state: an overflowing motion is an infinite error,
    not a warning."""
    return np.errstate(over="ignore", invalid="ignore")


def run(steps: Generator[None, None, T]) -> T:
    """Drive a generator of :meth:`ImbalancedJacobianPlanner.iterations` or ``steps`` to its
    end: what it returns."""
    while True:
        try:
            next(steps)
        except StopIteration as done:
            return done.value


def _least_squares(J: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The minimum-norm least-squares solution of J d = rhs, by SVD."""
    return np.linalg.lstsq(J, rhs, rcond=RCOND)[0]


class ImbalancedJacobianPlanner:
    """Solves a :class:`~uaplan.problem.Problem` by the iteration (19) with step control.

    Args:
        problem: The motion planning problem.
        callback: Called with an :class:`Iteration` after lambda0 and every iteration.
        resimulate: Whether the plan is re-simulated densely and measured
            (:func:`~uaplan.verification.verify`); without, a converged plan is UNVERIFIED and
            its report empty (:func:`~uaplan.verification.not_resimulated`).
    """

    def __init__(self, problem: Problem, callback: Callable[[Iteration], object] | None = None,
                 resimulate: bool = True):
        self.problem = problem
        self.resimulate = resimulate
        self.settings = problem.settings
        self.callback = callback
        #: The paper's end-point map (single shooting) and, with ``settings.segments`` > 1, the
        #: lifted multiple-shooting map the iteration starts on.
        self._maps: dict[tuple, ShootingMap] = {}
        self.end_point_map = self.map_for(problem, 1)
        self.shooting_map = self.map_for(problem, self.settings.segments) if self.settings.segments > 1 else None
        #: The automatic grid's check (:mod:`uaplan.discretization`), None for a pinned one.
        self._grid = GridCheck(self) if self.settings.automatic else None
        self._has_bounds = bool(problem.penalty)
        self._target = self.settings.penalty_target * self.settings.tolerance
        self._search = StepSearch(self.error, self.settings.tolerance, self._target)
        self._steps_taken = 0  # numbers the reports: iterations are steps taken
        #: (||e||, step factor, cost) per entry of the run so far (:meth:`steps`).
        self.history: list[tuple[float, float, float]] = []

    def map_for(self, problem: Problem, segments: int) -> ShootingMap:
        """The shooting map of ``problem`` (one of this planner's grids) over ``segments``,
        built once per grid."""
        key = (problem.settings.steps, problem.settings.pieces, segments)
        if key not in self._maps:
            self._maps[key] = ShootingMap(problem, segments)
        return self._maps[key]

    def check_grid(self, shooting: ShootingMap, z: np.ndarray,
                   evaluation) -> tuple[ShootingMap, ShootingEvaluation] | None:
        """The automatic grid's check at z (:class:`~uaplan.discretization.GridCheck`): the map
        on the finer grid this planner moved to and its forward evaluation at z, or None where
        the grid is fine (or pinned, or as fine as the limits allow).

        A grid found too coarse is checked again at z on the grid it grew to, by forward passes,
        until the check passes (or the limits stop it): the Richardson estimate understates the
        error of a grid far from its asymptotic regime, and every Jacobian integrated on a grid
        still too coarse is thrown away (the acrobot swing-up by single shooting from lambda0,
        grown one check at a time, went 40, 138, 291, 636 steps, one step taken and taken again
        on each)."""
        if self._grid is None:
            return None
        finer = None
        while (growth := self._grid.growth(shooting, z, evaluation)) is not None:
            grown = self.refine_grid(shooting, growth)
            if grown is None:
                break
            shooting = grown
            evaluation = shooting(z)
            finer = shooting, evaluation
            if not evaluation.finite:
                break
        return finer

    def refine_grid(self, shooting: ShootingMap, factors: tuple[float, ...]) -> ShootingMap | None:
        """Move this planner to a grid whose pieces have ``factors`` times the steps of
        ``shooting``'s (the automatic grid's check): the map on it that stands for ``shooting``,
        or None where the finer grid is beyond the limits of :mod:`uaplan.limits`."""
        pieces = tuple(math.ceil(f * n) for f, n in zip(factors, shooting.pieces))
        try:
            problem = self.problem.with_settings(pieces=pieces, automatic=True)
        except ProblemError:
            return None
        lifted = shooting is self.shooting_map
        self.problem, self.settings = problem, problem.settings
        self.end_point_map = self.map_for(problem, 1)
        if self.shooting_map is not None:
            self.shooting_map = self.map_for(problem, self.shooting_map.segments)
        return self.shooting_map if lifted else self.end_point_map

    def finite_start(self, lam: np.ndarray, evaluation: ShootingEvaluation) -> ShootingEvaluation:
        """lambda0's single-shooting evaluation on an automatic grid refined until its motion is
        finite (``STIFF_GROWTH`` times the steps, at most ``STIFF_REFINEMENTS`` times), or the last
        one tried.

        A motion that is not finite on the coarse automatic grid need not be a lambda0 too large:
        a stiff model - a damped passive joint of small inertia, whose velocity decays at
        damping / inertia per second - makes the explicit scheme blow up on steps longer than a
        few of those time constants while the motion itself is tame (an xArm7 with its damped
        joint6 passive, on 40 steps).  A lambda0 that is too large stays not finite however fine
        the grid; only then is the run declared diverged.  A pinned grid is the task's: not
        refined."""
        if self._grid is None:
            return evaluation
        shooting = self.end_point_map
        for _ in range(STIFF_REFINEMENTS):
            grown = self.refine_grid(shooting, (STIFF_GROWTH,) * len(shooting.pieces))
            if grown is None:
                break
            shooting = grown
            evaluation = shooting(lam, jacobian=True)
            if evaluation.finite:
                break
        return evaluation

    @property
    def penalty_goal(self) -> float:
        """P* = penalty_target * tolerance: the penalty the bounds' row asks for at most."""
        return self._target

    def cost(self, evaluation) -> float:
        """The objective's value at an evaluation (NaN without an objective)."""
        objective = self.problem.objective
        return math.nan if objective is None else objective.value(evaluation.costs[OBJECTIVE])

    def record(self, evaluation, alpha: float, trials: int, phase: str, history: list,
               optimality: float = math.nan) -> bool:
        """A step taken: into ``history`` as (||e||, alpha, cost), and to the callback; True when
        the callback asks the run to stop."""
        norm = float(np.linalg.norm(self.error(evaluation)))
        history.append((norm, alpha, self.cost(evaluation)))
        self._steps_taken += 1
        return self._report(self._steps_taken, norm, evaluation, alpha, trials, phase, optimality=optimality)

    # ----------------------------------------------------------------------------------------
    def error(self, evaluation: ShootingEvaluation) -> np.ndarray:
        """Extended-system error e of Eq. (12), with the penalty row in log form.

        Its rows: the multiple-shooting defects (none for single shooting), the goal's
        k(x(T)) - y_d (for a state goal x(T) - x_d), the penalty row."""
        e = np.concatenate((evaluation.defects, self.problem.target.error(evaluation.final_state)))
        if self._has_bounds:
            excess = evaluation.penalty / self._target
            e = np.append(e, math.log(excess) if excess > 1.0 else 0.0)
        return e

    def jacobian(self, evaluation: ShootingEvaluation) -> np.ndarray:
        """Regularized-system Jacobian J of Eq. (18): the defects' rows, dk/dx dx(T)/dz for the
        goal's rows, the penalty row only near a bound."""
        assert evaluation.jacobian is not None and evaluation.defect_jacobian is not None, "with its Jacobians"
        J = np.vstack((evaluation.defect_jacobian,
                       self.problem.target.jacobian(evaluation.final_state) @ evaluation.jacobian))
        if self._has_bounds and evaluation.penalty > ROW_ACTIVATION * self._target:
            rho = self.settings.regularization * self._target
            assert evaluation.penalty_gradient is not None and evaluation.cost_gradients is not None
            row = evaluation.penalty_gradient + rho * evaluation.cost_gradients[REGULARIZER]
            J = np.vstack((J, row / evaluation.penalty))
        return J

    def direction(self, J: np.ndarray, e: np.ndarray, z: np.ndarray | None = None) -> np.ndarray:
        """d = -J^# e of (19): the minimum-norm least-squares solution of J d = -e, by SVD.

        ``e`` may be longer than J (the penalty row left out): its first rows are used.  With a
        free horizon and the unknowns ``z``, a direction that would take T (``z[s]``) out of its
        bounds at the largest step factor is recomputed with T ending on the bound
        (:func:`uaplan.horizon.project`)."""
        rhs = np.array(-e[: J.shape[0]], dtype=float)
        cap = self.settings.penalty_step
        if cap is not None and self._has_bounds and J.shape[0] == e.size:  # the penalty row is in J
            rhs[-1] = max(rhs[-1], -math.log(cap))
        free = self.problem.free_horizon
        if free is None or z is None:
            return _least_squares(J, rhs)
        column = self.problem.parameter_size
        return project(J, rhs, column, float(z[column]), free, _least_squares, max(1.0, self.settings.max_step))

    def iterate(self, shooting, z, evaluation, history, budget, restart=False, patience=None, crawl=None):
        """The iteration (19) on ``shooting`` from z: (status, z, evaluation) after at most
        ``budget`` iterations; ``history`` collects (norm, step, cost) and numbers the reports
        (z's own entry, step 0, when the history is empty or on a ``restart``).  With
        ``patience``, it stops as STALLED once that many iterations have passed without lowering
        the best error by ``PROGRESS``; with ``crawl`` = (window, step), also once the median step
        factor of the last ``window`` iterations is below ``step``."""
        return run(self.iterations(shooting, z, evaluation, history, budget, restart, patience, crawl))

    def iterations(self, shooting, z, evaluation, history, budget, restart=False, patience=None,
                   crawl=None) -> Generator[None, None, tuple]:
        """:meth:`iterate` one step at a time: a generator that yields before every step and
        returns what :meth:`iterate` returns, so that two iterations can run side by side, step
        for step (:mod:`uaplan.obstacle_growth`)."""
        settings = self.settings
        e = self.error(evaluation)
        norm = float(np.linalg.norm(e))
        phase = "multiple shooting" if shooting is self.shooting_map else "single shooting"
        if not history or restart:
            history.append((norm, 0.0, self.cost(evaluation)))
            if self._report(self._steps_taken, norm, evaluation, 0.0, 1, phase, restart=bool(restart)):
                return Status.STOPPED, z, evaluation
        step = StepState(settings.gamma)
        best = norm
        progressed = 0  # iterations since the best error last fell by PROGRESS
        previous, previous_norm = z, norm  # the last iterate the automatic grid was found fine for
        first_try = False  # whether the last step was taken at its first trial
        for taken in range(budget):
            # checked at the start and after every step but a full Gauss-Newton one: there the
            # linear model held, the iterate is in the quadratic phase and its motion settles
            full_step = taken > 0 and history[-1][1] >= settings.max_step
            finer = None if full_step else self.check_grid(shooting, z, evaluation)
            if finer is not None:
                shooting, settings = finer[0], self.settings
                if not (first_try and _confirmed(self.error(finer[1]), previous_norm)):
                    z = previous
                evaluation = shooting(z, jacobian=True)
                if not evaluation.finite:
                    return Status.DIVERGED, z, evaluation
                e = self.error(evaluation)
                norm = best = float(np.linalg.norm(e))
                progressed = 0
                step = StepState(min(step.alpha, settings.gamma))
            previous, previous_norm = z, norm
            if norm <= settings.tolerance:
                return Status.CONVERGED, z, evaluation
            if patience is not None and progressed >= patience:
                return Status.STALLED, z, evaluation
            if crawl is not None and taken >= crawl[0] and \
                    median(factor for _, factor, _ in history[-crawl[0]:]) < crawl[1]:
                return Status.STALLED, z, evaluation
            yield  # (before each step: a run that has converged ends without another turn)
            J = self.jacobian(evaluation)
            d = self.direction(J, e, z)
            rows = J.shape[0]
            current = norm if rows >= e.size else float(np.linalg.norm(e[:rows]))
            found = self._search(shooting, z, d, step, current, best, rows, evaluation.penalty)
            if found is None:
                return Status.STALLED, z, evaluation
            step.previous_norm = norm
            evaluation, e, norm = found.evaluation, found.error, found.norm
            z = z + found.alpha * d
            first_try = found.trials == 1
            history.append((norm, found.alpha, self.cost(evaluation)))
            self._steps_taken += 1
            progressed = 0 if norm < (1.0 - PROGRESS) * best else progressed + 1
            best = min(best, norm)
            if self._report(self._steps_taken, norm, evaluation, found.alpha, found.trials, phase):
                return Status.STOPPED, z, evaluation
            step.alpha = min(2.0 * found.alpha, settings.max_step) if found.downhill else 0.5 * found.alpha
        return (Status.CONVERGED if norm <= settings.tolerance else Status.MAX_ITERATIONS), z, evaluation

    def solve(self) -> PlanResult:
        """Run the iteration; the result carries a status instead of raising on failure.

        With ``settings.segments`` > 1 it first converges the multiple-shooting problem
        (:mod:`uaplan.shooting`), then finishes on the single-shooting map from its lambda (a
        step or two: the defects are already below the tolerance), so that lambda alone is the
        plan to the tolerance.  Where the lifted iteration gives up (stalled, or no progress for
        ``LIFTED_PATIENCE`` iterations) the paper's single shooting starts over from lambda0 with
        the iterations left; the history then holds a restart entry (step 0).

        :meth:`steps` and :meth:`finish` are the same run one step at a time.
        """
        with quiet_overflow():
            ending = run(self.steps())
        return self.finish(ending)

    def steps(self) -> Generator[None, None, Ending]:
        """The run of :meth:`solve` up to its result: a generator that yields before every
        single-shooting step (the multiple-shooting phase and the objective's run go on within
        one resumption each) and returns the :class:`Ending` for :meth:`finish`.  Each resumption is the
        caller's to run inside :func:`quiet_overflow` (a ``with`` around a yield would leave
        numpy's error state to whichever generator resumes next)."""
        settings, problem = self.settings, self.problem
        started = time.perf_counter()
        lam = problem.initial_plan  # lambda0 (and T0 for a free horizon)
        history: list[tuple[float, float, float]] = []
        self.history = history  # (read where a run is dropped before its end: obstacle_growth)
        phase = None if self.shooting_map is None else lifted_phase(self, lam, history)
        stopped = False
        if phase is None:  # single shooting (the paper's), or from lambda0 where the lifted map failed
            evaluation, restart = self.end_point_map(lam, jacobian=True), False
            if not evaluation.finite:
                evaluation = self.finite_start(lam, evaluation)
            if evaluation.finite and evaluation.jacobian is not None:
                check_gram_rank(problem, evaluation.jacobian, evaluation.final_state)
        else:
            lam, evaluation, restart, stopped = phase
        if stopped:
            status = Status.STOPPED
        elif evaluation.finite:
            budget = settings.max_iterations - sum(1 for _, step, _ in history if step > 0)
            status, lam, evaluation = yield from self.iterations(self.end_point_map, lam, evaluation, history,
                                                                 budget, restart, patience=SINGLE_PATIENCE)
        else:
            status = Status.DIVERGED
        measure = math.nan
        if status is Status.CONVERGED and problem.objective is not None:  # a plan: now a good one
            if evaluation.jacobian is None:  # the last step was a forward trial
                evaluation = self.end_point_map(lam, jacobian=True)
            budget = settings.max_iterations - sum(1 for _, step, _ in history if step > 0)
            status, lam, evaluation, measure = optimize(self, lam, evaluation, history, budget)
        return Ending(status, lam, evaluation, history, measure, time.perf_counter() - started)

    def finish(self, ending: Ending) -> PlanResult:
        """The result of a run :meth:`steps` ended: re-simulated and measured, unless the planner
        was made without ``resimulate``."""
        problem = self.problem  # (the automatic grid may have been refined)
        norms, steps, costs = (np.array(column, dtype=float) for column in (list(zip(*ending.history)) or [(), (), ()]))
        lam, horizon = problem.split_plan(ending.plan)
        planned = problem.at_horizon(horizon)  # (itself for a fixed horizon)
        return PlanResult.build(planned, lam, ending.evaluation.trajectory, ending.status, norms, steps, ending.elapsed,
                                verify(planned, lam) if self.resimulate else not_resimulated(planned), costs,
                                ending.measure)

    def _report(self, iteration: int, norm: float, evaluation: ShootingEvaluation, alpha: float, trials: int,
                phase: str, restart: bool = False, optimality: float = math.nan) -> bool:
        """Call the callback with the iteration's record; True when it asks the run to stop."""
        if self.callback is None:
            return False
        end_point_error = float(np.linalg.norm(self.problem.target.error(evaluation.final_state)))
        margin = self._margin(evaluation.trajectory)
        record = Iteration(iteration, norm, end_point_error, evaluation.penalty, alpha, trials, margin, phase,
                           restart, steps=self.settings.steps, cost=self.cost(evaluation), optimality=optimality,
                           horizon=float(evaluation.trajectory.t[-1]))
        try:
            return self.callback(record) is True
        except StopIteration:
            return True

    #: Grid points at which the progress report evaluates torques (they cost a dynamics call each).
    _TORQUE_SAMPLES = 101

    def _margin(self, trajectory: Trajectory) -> float:
        """The smallest distance to a constraint's limit on the grid (``inf`` without constraints);
        where torques are needed, on ``_TORQUE_SAMPLES`` of its points."""
        bounds = self.problem.bounds
        x, u = trajectory.x, trajectory.u
        margins = [b.margin(b.values(x, u)) for b in bounds if not b.needs_torque]
        if any(b.needs_torque for b in bounds):
            system = self.problem.system
            pick = np.linspace(0, len(trajectory.t) - 1, self._TORQUE_SAMPLES).astype(int)
            pick = pick[np.r_[True, np.diff(pick) > 0]]  # (not np.unique: it imports numpy.ma)
            tau = np.array([system.torque(x[k], u[k]) for k in pick])
            margins += [b.margin(b.values(x[pick], u[pick], tau)) for b in bounds if b.needs_torque]
        return min(margins, default=math.inf)
