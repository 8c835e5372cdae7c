"""The discretization of the end-point map: which scheme, how many steps, how many segments.

A task that names none of the discretization keys (``integrator``, ``steps``, ``segments``,
``kernel``) leaves the choice to uaplan, and gets the settings measurement shows fastest across
the shipped examples (benchmarks/README.md, "Fast by default"):

* **rk8 on a coarse grid** (``AUTOMATIC``: 40 steps, at least ``FUNCTION_STEPS`` per basis
  function): the eighth-order scheme reaches the dense re-simulation's accuracy on grids 25x
  coarser than rk4's 1000 steps on the paper's cases.
* **Multiple shooting over 4 segments** with the hand-over to single shooting
  (:mod:`uaplan.handover`), which also catches a crawl.
* **A grid that follows the motion.**  A coarse grid fine for lambda0's gentle motion is not fine
  for a violent swing-up, and an iteration on a grid too coarse for its motion follows a map that
  is not the robot's (the acrobot on 40 steps: 695 iterations; on 400: 8).  So the automatic
  grid is checked (:class:`GridCheck`) at lambda0 and after every step short of a full
  Gauss-Newton one (after a full step the iterate is in the quadratic phase, its motion
  settling): the grid's own error is estimated from a forward pass on a grid half as fine;
  where it exceeds ``AIM`` of the tolerance, or a control bound is crossed between the grid's
  points, the steps grow as the order predicts and the iteration goes back to the last iterate
  the grid was fine for, on the finer grid (a step computed on a grid too coarse for its motion
  is not one to continue from).
* **Refinement by the dense re-simulation's verdict** (:mod:`uaplan.refinement`), as for every
  task.
* **Obstacles grown in ``AUTOMATIC_STAGES`` stages** (:mod:`uaplan.obstacle_growth`) where the
  task has obstacles and names no ``grow_obstacles``: the plan without them first (on the compiled
  kernel: clearance has none), then around them from a third of their size.  The arm past a post
  (examples/obstacles/rr_post.yaml) converges at once on its tuned 40 steps from lambda0 and on
  no neighbouring grid; with the automatic grid but no growth it crept for 200 iterations (261 s);
  with 2-6 stages it takes 48, 25, 29, 33 and 35 iterations in all (16, 6.0, 5.5, 6.4, 7.7 s);
  the ur5 among a table and a crate 16, 17 and 21 with 2-4 stages (3.9, 3.8, 5.1 s; 4.7 s
  without).

A task that names any discretization key gets exactly what it names, with the ``PINNED``
defaults for the rest: ``steps: 1000`` is 1000 rk4 steps of single shooting, never checked, and
obstacles planned around at full size from lambda0 unless ``grow_obstacles`` says otherwise.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np

from .integrators import INTEGRATORS

if TYPE_CHECKING:
    from .shooting import ShootingMap

#: The keys that choose the discretization: naming any of them pins it.
KEYS = ("integrator", "steps", "segments", "kernel")
#: Where uaplan chooses: the start of the automatic discretization.
AUTOMATIC: dict[str, str | int] = {"integrator": "rk8", "steps": 40, "segments": 4, "kernel": "auto"}
#: Where the task names some key: the defaults of the keys it leaves out (the paper's RK4 x 1000
#: single shooting).
PINNED: dict[str, str | int] = {"integrator": "rk4", "steps": 1000, "segments": 1, "kernel": "auto"}
#: The automatic grid has at least this many steps per basis function.
FUNCTION_STEPS = 2
#: A checked grid is fine while its error is below this fraction of the tolerance.
AIM = 0.1
#: A check grows the steps at least this and at most this many times.
GROWTH = (2.0, 16.0)
#: Control bounds are checked between the grid's points at this many samples per step.
CONTROL_SAMPLES = 20
#: Where uaplan chooses, a task with obstacles that names no ``grow_obstacles`` grows them in
#: this many stages (the module's notes).
AUTOMATIC_STAGES = 3


def automatic_steps(functions: int, segments: int) -> int:
    """The automatic start grid for a basis of ``functions`` functions: ``AUTOMATIC['steps']``,
    at least ``FUNCTION_STEPS`` per function, a multiple of the segments."""
    steps = max(int(AUTOMATIC["steps"]), FUNCTION_STEPS * functions)
    return segments * math.ceil(steps / segments)


def unpinned(task: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of a task file's contents without its discretization keys (an empty ``solver``
    section dropped): the same task with uaplan choosing its grid."""
    data = dict(task)
    solver = {key: value for key, value in (data.pop("solver", None) or {}).items() if key not in KEYS}
    if solver:
        data["solver"] = solver
    return data


def describe(settings) -> str:
    """The discretization in words, e.g. ``rk8 x 40 steps, 4 segments (automatic)``."""
    segments = "single shooting" if settings.segments == 1 else f"{settings.segments} segments"
    return (f"{settings.integrator} x {settings.steps} steps, {segments}"
            + (" (automatic)" if settings.automatic else ""))


class GridCheck:
    """The automatic grid's check (the module's notes), at lambda0 and after every step short of
    a full Gauss-Newton one (the planner decides when; a step taken on a grid found too coarse
    stays in the history, and the iteration goes on from the iterate before it).

    ``growth(shooting, z, evaluation)`` integrates the motion at z once more on a grid half as
    fine (a forward pass: about a fifth of the cost of an evaluation with the Jacobian, 0.69
    against 3.2 ms on the PR swing-up's 4 x 10 rk8 steps) and estimates the grid's own
    error by Richardson extrapolation, |e_(N/2) - e_N| / (2^p - 1) on the state's rows (the
    defects and the goal's; the penalty's own quadrature is left to the dense re-simulation,
    which measures the bounds themselves).  It returns the factor by which the steps must grow
    for that error to fall below ``AIM`` of the tolerance, or None where the grid is fine.  On
    the acrobot's plan the estimate is within a factor 15 of the true error from 300 steps on
    (tests/test_discretization.py); on coarser grids, where neither grid is near its asymptotic
    regime, it understates the error (80 steps: 0.07 for 4.7) but still far exceeds the aim, so
    the steps grow by the largest factor, and the next check judges again.
    """

    def __init__(self, planner):
        self.planner = planner
        self._coarse: dict[tuple[int, int], ShootingMap] = {}
        self._phi: dict[int, np.ndarray] = {}  # basis values on CONTROL_SAMPLES per step

    def growth(self, shooting, z: np.ndarray, evaluation) -> float | None:
        from .shooting import ShootingMap

        planner = self.planner
        settings = planner.settings
        half = shooting.steps // 2
        if half < shooting.segments:
            return None
        key = (half, shooting.segments)
        if key not in self._coarse:
            self._coarse[key] = ShootingMap(planner.problem, shooting.segments, steps=half)
        coarse = self._coarse[key](z)
        order = INTEGRATORS[settings.integrator].order
        if not coarse.finite:
            return GROWTH[0]
        rows = evaluation.defects.size + planner.problem.target.dim
        difference = planner.error(coarse)[:rows] - planner.error(evaluation)[:rows]
        shortfall = float(np.linalg.norm(difference)) / (2.0 ** order - 1.0) / (AIM * settings.tolerance)
        if not shortfall > 1.0:
            return GROWTH[0] if self._control_bound_crossed_between(z, evaluation) else None
        return min(GROWTH[1], max(GROWTH[0], shortfall ** (1.0 / order)))

    def _control_bound_crossed_between(self, z: np.ndarray, evaluation) -> bool:
        """Whether u = P(t) lambda, which needs no integration, crosses a control bound between
        the grid's points while it holds at them: the penalty's quadrature on this grid cannot
        see the crossing (a time-optimal plan riding its acceleration bound on 40 steps crosses
        it by 0.06 between them), so the grid is too coarse for the bound."""
        from .constraints import ControlBound

        problem = self.planner.problem
        bounds = [b for b in problem.bounds if isinstance(b, ControlBound)]
        if not bounds:
            return False
        samples = CONTROL_SAMPLES * self.planner.settings.steps + 1
        if samples not in self._phi:  # every basis is one of t / T: the same on a free horizon's T
            basis = problem.basis
            self._phi[samples] = basis.values(np.linspace(0.0, basis.horizon, samples))
        lam = np.asarray(z[: problem.parameter_size]).reshape(problem.robot.m, problem.basis.n_functions)
        dense, grid = self._phi[samples] @ lam.T, evaluation.trajectory.u
        return any(b.margin(b.values(None, dense)) < 0.0 <= b.margin(b.values(None, grid)) for b in bounds)
