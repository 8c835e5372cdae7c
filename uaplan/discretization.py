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
  points, the steps grow as the order predicts, the finer grid is checked again at the same
  point until it passes (forward passes only), and the iteration goes on, on the finer grid,
  from the step that led there where the finer grid confirms it (taken at its first trial, its
  error there still below the error before it), else from the last iterate the grid was fine
  for (a step the step search cut short on a grid too coarse for its motion is not one to
  continue from).  The grid follows the motion in time too: it is cut into
  ``PIECES`` equal-length pieces (one per segment; on single shooting chained), each with its own
  steps, and the steps grow where the error is, not everywhere (the acrobot: 72 + 74 + 92 + 288
  steps where even pieces grew to 914).
* **Refinement by the dense re-simulation's verdict** (:mod:`uaplan.refinement`), as for every
  task.
* **Obstacles grown in ``AUTOMATIC_STAGES`` stages** (:mod:`uaplan.obstacle_growth`) where the
  task has obstacles and names no ``grow_obstacles``: the plan without them first (on the compiled
  kernel: clearance has none), then around them from a third of their size.  The arm past a post
  (examples/obstacles/rr_post.yaml) converges at full size from lambda0 on its tuned 40 steps
  and on 80, but not on 60 or 120; with the automatic grid and no growth it crept for 209
  iterations (261 s); with 2-6 stages it takes 48, 25, 29, 33 and 35 iterations in all (16, 6.0,
  5.5, 6.4, 7.7 s); the ur5 among a table and a crate 16, 17 and 21 with 2-4 stages (3.9, 3.8,
  5.1 s; 4.7 s without).  The stages start from two plans without the obstacles, by multiple
  and by single shooting, side by side until one has converged around the obstacles' first size
  (:mod:`uaplan.obstacle_growth`, "Two plans side by side").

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
#: The automatic grid is cut into this many equal-length pieces, each with its own steps (one per
#: multiple-shooting segment).
PIECES = int(AUTOMATIC["segments"])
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


def piece_steps(settings, segments: int) -> tuple[int, ...]:
    """The steps of each equal-length piece of [0, T] on a map over ``segments``: the settings'
    own ``pieces``, else their steps shared out evenly (rounded up) over the segments, or on
    automatic single shooting over ``PIECES`` pieces (the grid the check can grow piece by piece)."""
    if settings.pieces is not None:
        return tuple(settings.pieces)
    return even_pieces(settings.steps, segments if segments > 1 or not settings.automatic else PIECES)


def even_pieces(steps: int, count: int) -> tuple[int, ...]:
    """``steps`` shared out evenly over ``count`` pieces, rounded up (at least one each)."""
    return (max(1, math.ceil(steps / count)),) * count


def describe(settings) -> str:
    """The discretization in words, e.g. ``rk8 x 40 steps, 4 segments (automatic)``, with an
    uneven grid's pieces: ``rk8 x 408 steps (60+60+60+228), single shooting (automatic)``."""
    segments = "single shooting" if settings.segments == 1 else f"{settings.segments} segments"
    return (f"{settings.integrator} x {settings.steps} steps{uneven(settings)}, {segments}"
            + (" (automatic)" if settings.automatic else ""))


def uneven(settings) -> str:
    """An uneven grid's pieces, `` (72+74+92+288)``; empty for an even one."""
    pieces = settings.pieces
    return f" ({'+'.join(str(n) for n in pieces)})" if pieces is not None and len(set(pieces)) > 1 else ""


class GridCheck:
    """The automatic grid's check (the module's notes), at lambda0 and after every step short of
    a full Gauss-Newton one (the planner decides when; a step taken on a grid found too coarse
    stays in the history, and the iteration goes on from it where the finer grid confirms it,
    else from the iterate before it).

    ``growth(shooting, z, evaluation)`` integrates the motion at z once more on a grid half as
    fine (the motion alone, :meth:`motion_problem`; a forward pass: about a fifth of the cost of
    an evaluation with the Jacobian, 0.69 against 3.2 ms on the PR swing-up's 4 x 10 rk8 steps)
    and estimates the grid's own error by Richardson extrapolation, |e_(N/2) - e_N| / (2^p - 1)
    on the state's rows (the defects and the goal's; the penalty's own quadrature is left to the
    dense re-simulation, which measures the bounds themselves).  Where that error is below
    ``AIM`` of the tolerance, the grid is fine and it returns None.  On the acrobot's plan the
    estimate is within a factor 15 of the true error from 300 steps on
    (tests/test_discretization.py); on coarser grids, where neither grid is near its asymptotic
    regime, it understates the error (80 steps: 0.07 for 4.7) but still far exceeds the aim, so
    the steps grow by the largest factor, and the next check judges again.

    Otherwise it returns the factor by which each piece's steps must grow (:func:`piece_steps`):
    the error is shared out over the pieces as their own local errors are (each piece once more
    on half its steps from the state where the motion enters it; on multiple shooting that is
    the half-grid pass itself, piece by piece), and a piece grows, as the order predicts, until
    its share is below the aim's equal share, or not at all where it already is.  A swing-up's
    error sits where it is violent: the acrobot's plan on 16 pieces of 38 rk8 steps has
    local errors of 6.5e-8, 2.8e-8 and 8.6e-10 in the last three pieces and below 1e-10 in the
    other 13; on 60 + 60 + 60 + 228 steps its end point is within 9.2e-9 of the exact one, where
    600 even steps miss by 2.6e-7 and 912 by 1.3e-9.
    """

    def __init__(self, planner):
        self.planner = planner
        self._coarse: dict[tuple[tuple[int, ...], int], ShootingMap] = {}
        self._phi: dict[int, np.ndarray] = {}  # basis values on CONTROL_SAMPLES per step
        self._pieces: dict[tuple[int, ...], list] = {}  # each piece's map on half its steps
        self._motion: tuple | None = None  # (the planner's problem, its motion_problem)

    def motion_problem(self):
        """The planner's problem without its bounds and objective, on which the check's forward
        passes integrate: the check reads only the state's rows, and a bound's penalty and the
        objective's integrals are extra states the motion does not depend on.  A clearance bound
        has no compiled form, so its task's every pass runs on the Python kernel and mostly
        measures distances; without it, the check's passes run compiled."""
        from dataclasses import replace

        problem = self.planner.problem
        if self._motion is None or self._motion[0] is not problem:
            plain = problem if not problem.bounds and problem.objective is None else \
                replace(problem, bounds=(), objective=None)
            self._motion = (problem, plain)
        return self._motion[1]

    def growth(self, shooting, z: np.ndarray, evaluation) -> tuple[float, ...] | None:
        from .shooting import ShootingMap

        planner = self.planner
        settings = planner.settings
        if min(shooting.pieces) < 2:
            return None
        half = tuple(n // 2 for n in shooting.pieces)
        key = (half, shooting.segments)
        if key not in self._coarse:
            self._coarse[key] = ShootingMap(self.motion_problem(), shooting.segments, steps=half)
        coarse = self._coarse[key](z)
        order = INTEGRATORS[settings.integrator].order
        everywhere = (GROWTH[0],) * len(half)
        if not coarse.finite:
            return everywhere
        rows = evaluation.defects.size + planner.problem.target.dim
        difference = planner.error(coarse)[:rows] - planner.error(evaluation)[:rows]
        aim = AIM * settings.tolerance
        error = float(np.linalg.norm(difference)) / (2.0 ** order - 1.0)
        if not error > aim:
            return everywhere if self._control_bound_crossed_between(z, evaluation) else None
        local = self._local_errors(shooting, half, z, evaluation, coarse)
        shares = local / local.sum() if local.sum() > 0.0 and np.all(np.isfinite(local)) else \
            np.full(len(half), 1.0 / len(half))
        factors = []
        for share in shares:
            shortfall = share * error / (aim / len(half))
            factors.append(1.0 if not shortfall > 1.0 else min(GROWTH[1], max(GROWTH[0], shortfall ** (1.0 / order))))
        return tuple(factors)

    def _local_errors(self, shooting, half: tuple[int, ...], z: np.ndarray, evaluation, coarse) -> np.ndarray:
        """Each piece's own error, |x_k on half its steps - x_k| from where the motion enters it."""
        if len(shooting.pieces) == 1:
            return np.ones(1)
        if shooting.segments > 1:  # one piece per segment, each from its node: the half-grid pass's own
            fine = np.append(evaluation.defects, evaluation.final_state)
            rough = np.append(coarse.defects, coarse.final_state)
            return np.linalg.norm((rough - fine).reshape(shooting.segments, -1), axis=1)
        plan, _ = shooting.split(z)
        lam, horizon = shooting.problem.split_plan(plan)
        free = None if shooting.problem.free_horizon is None else horizon
        if half not in self._pieces:
            motion = self.motion_problem()
            cuts = np.linspace(0.0, motion.horizon, len(half) + 1)
            self._pieces[half] = [motion.end_point_map(n, a, b)
                                  for n, a, b in zip(half, cuts[:-1], cuts[1:])]
        x = evaluation.trajectory.x
        ends = np.cumsum((0,) + shooting.pieces)
        return np.array([np.linalg.norm(m(lam, x0=x[a], horizon=free).final_state - x[b])
                         for m, a, b in zip(self._pieces[half], ends[:-1], ends[1:])])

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
