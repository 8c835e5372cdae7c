"""Multiple shooting: the end-point map cut into segments, the states at the cuts as unknowns.

With S segments [t_0, t_1], ..., [t_(S-1), T] the unknowns become z = (lambda, s_1, ..., s_(S-1)),
the states at the interior nodes.  Segment i integrates (11) from s_i (s_0 = x0) under the same
control u(t) = P(t) lambda, and the iteration (19) is applied to the lifted error

    e(z) = ( x_1(t_1; s_0) - s_1, ..., x_(S-1)(t_(S-1); s_(S-2)) - s_(S-1),  x_S(T; s_(S-1)) ),

defects first, then the end point, whose goal rows and penalty row the planner adds as before.
Each defect depends only on lambda and its segment's start, so J is block-sparse and exact from
the segments' sensitivities d x_i / d(s_(i-1), lambda).  Started on the straight line from the
start to the goal state, the nodes let the iteration move the middle of the motion directly
instead of through the whole horizon: on the paper's PR-bar swing-up, 7 iterations instead of 59.
At a solution the defects vanish and lambda alone is a plan; S = 1 is the paper's single shooting.
With a free horizon (:mod:`uaplan.horizon`) T is an unknown right after lambda,
z = (lambda, T, s_1, ..., s_(S-1)): the nodes sit at fixed fractions of T, and every segment's
sensitivities end with d/dT.

Each segment is integrated in one or more *pieces* of equal length, each with its own steps
(``settings.pieces``, the automatic grid that follows the motion: :mod:`uaplan.discretization`):
one piece per segment, or, for single shooting, all of them chained, each from the last one's end,
their sensitivities by the chain rule.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import limits, validation
from .end_point_map import Trajectory


class ShootingEvaluation(NamedTuple):
    """One evaluation of the lifted map at z.

    Attributes:
        defects: x_i(t_i) - s_i for the interior nodes (2n (S - 1),).
        final_state: x(T) of the last segment (2n,).
        penalty: Sum of the segments' x_pen.
        costs: Sums of the segments' running-cost integrals (k,).
        trajectory: The segments' grids joined (t, x, u on [0, T]; continuous only where the
            defects vanish).
        defect_jacobian: d defects / dz (2n (S - 1), len(z)), or None.
        jacobian: d x(T) / dz (2n, len(z)), or None.
        penalty_gradient: d penalty / dz, or None.
        cost_gradients: d costs / dz (k, len(z)), or None.
    """

    defects: np.ndarray
    final_state: np.ndarray
    penalty: float
    costs: np.ndarray
    trajectory: Trajectory
    defect_jacobian: np.ndarray | None = None
    jacobian: np.ndarray | None = None
    penalty_gradient: np.ndarray | None = None
    cost_gradients: np.ndarray | None = None

    @property
    def finite(self) -> bool:
        ok = bool(np.all(np.isfinite(self.defects))) and self.trajectory.finite
        for derivative in (self.defect_jacobian, self.jacobian, self.penalty_gradient):
            if derivative is not None:
                ok = ok and bool(np.all(np.isfinite(derivative)))
        return ok


class ShootingMap:
    """z = (lambda, s_1, ..., s_(S-1)) -> (defects, x(T), penalty) with exact Jacobians.

    Args:
        problem: The :class:`~uaplan.problem.Problem`; its ``settings.steps`` are shared out
            among the segments (at least one each).
        segments: Number S >= 1 of shooting segments.
        steps: The steps on [0, T] instead of the settings' (the automatic grid's check
            integrates on a coarser one, :mod:`uaplan.discretization`): a number, shared out
            among the segments, or the steps of each piece.
    """

    def __init__(self, problem, segments: int, steps: int | tuple[int, ...] | None = None):
        from .discretization import even_pieces, piece_steps

        validation.integer("segments", segments, 1, limits.SEGMENTS)
        self.problem = problem
        self.segments = int(segments)
        self.edges = np.linspace(0.0, problem.horizon, self.segments + 1)
        if steps is None:
            steps = piece_steps(problem.settings, self.segments)
        elif not isinstance(steps, tuple):
            steps = even_pieces(int(steps), self.segments)
        #: The steps of each piece (one piece per segment, or all on the one segment).
        self.pieces: tuple[int, ...] = tuple(int(n) for n in steps)
        if len(self.pieces) % self.segments or (self.segments > 1 and len(self.pieces) != self.segments):
            raise ValueError(f"{len(self.pieces)} pieces must be one per segment or all on one, "
                             f"not on {self.segments} segments")
        #: Steps on [0, T].
        self.steps = sum(self.pieces)
        per = len(self.pieces) // self.segments
        #: Each segment's maps, in order: its pieces, or one map where they are even (the same grid).
        self.maps = []
        for i, (a, b) in enumerate(zip(self.edges[:-1], self.edges[1:])):
            own = self.pieces[i * per:(i + 1) * per]
            cuts = np.linspace(a, b, per + 1)
            self.maps.append([problem.end_point_map(sum(own), a, b)] if len(set(own)) == 1 else
                             [problem.end_point_map(n, c, d) for n, c, d in zip(own, cuts[:-1], cuts[1:])])
        self.n = problem.robot.state_dim
        #: Length of the plan's part of z: lambda, and T with a free horizon.
        self.parameter_size = problem.plan_size
        self.size = self.parameter_size + self.n * (self.segments - 1)

    def split(self, z: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
        """(the plan: lambda (and T), [s_0 = x0, s_1, ..., s_(S-1)]) from z."""
        s, n = self.parameter_size, self.n
        nodes = [np.asarray(self.problem.start, float)]
        nodes += [z[s + i * n: s + (i + 1) * n] for i in range(self.segments - 1)]
        return z[:s], nodes

    def initial_point(self, lam: np.ndarray, trajectory: Trajectory | None) -> np.ndarray:
        """z0: the plan lambda0 (and T0) with the nodes on the straight line from the start to the
        goal state, or (for a goal that is not a state) where lambda0's own motion ``trajectory``
        passes (only then is it needed)."""
        start = np.asarray(self.problem.start, float)
        fractions = self.edges[1:-1] / self.problem.horizon
        goal = self.problem.target.nominal_state()
        if goal is not None:
            nodes = [start + f * (goal - start) for f in fractions]
        else:
            if trajectory is None:
                raise ValueError("a goal that is not a state needs lambda0's trajectory to place the nodes")
            nodes = [np.array([np.interp(f * trajectory.t[-1], trajectory.t, trajectory.x[:, j])
                               for j in range(self.n)]) for f in fractions]
        return np.concatenate([np.asarray(lam, float)] + nodes)

    def condensed_jacobian(self, evaluation: ShootingEvaluation) -> np.ndarray:
        """d x(T) / d lambda with the linearized defects held at zero (2n, s).

        The nodes' columns are eliminated: the defect rows D_s ds + D_lambda dlambda = 0 (D_s
        block bidiagonal with -I on its diagonal, always invertible) give ds, and
        dx(T) = F_lambda dlambda + F_s ds.  On a continuous motion (the nodes on it) this is the
        single-shooting dx(T)/dlambda by the chain rule.
        """
        s = self.parameter_size
        F, D = evaluation.jacobian, evaluation.defect_jacobian
        assert F is not None and D is not None, "an evaluation with its Jacobians"
        if self.segments == 1:
            return F
        ds = np.linalg.solve(D[:, s:], -D[:, :s])
        return F[:, :s] + F[:, s:] @ ds

    def __call__(self, z: np.ndarray, jacobian: bool = False) -> ShootingEvaluation:
        z = np.asarray(z, float)
        if z.shape != (self.size,):
            raise ValueError(f"z must have length {self.size}, got shape {z.shape}")
        plan, nodes = self.split(z)
        lam, horizon = self.problem.split_plan(plan)
        free = None if self.problem.free_horizon is None else horizon
        s, n, S = self.parameter_size, self.n, self.segments
        parts = [chained(pieces, lam, x0, jacobian, jacobian and i > 0, free)
                 for i, (pieces, x0) in enumerate(zip(self.maps, nodes))]
        defects = np.concatenate([parts[i].final_state - nodes[i + 1] for i in range(S - 1)]) if S > 1 else np.zeros(0)
        motion = parts[0] if S == 1 else joined(parts)  # single shooting: the one segment is the motion
        penalty, costs = motion.penalty, motion.costs
        if not jacobian:
            return ShootingEvaluation(defects, parts[-1].final_state, penalty, costs, motion)
        rows = np.zeros((n * S, self.size))  # d x_i(t_i) / dz, segment by segment
        dpen, dcost = np.zeros(self.size), np.zeros((costs.size, self.size))
        for i, part in enumerate(parts):
            assert part.jacobian is not None and part.penalty_gradient is not None and part.cost_gradients is not None
            block = slice(i * n, (i + 1) * n)
            if i == 0:  # from the fixed x0: lambda only
                rows[block, :s] = part.jacobian
                dpen[:s] += part.penalty_gradient
                dcost[:, :s] += part.cost_gradients
            else:  # columns d/ds_i first, then d/dlambda (and d/dT)
                node = slice(s + (i - 1) * n, s + i * n)
                rows[block, node] = part.jacobian[:, :n]
                rows[block, :s] = part.jacobian[:, n:]
                dpen[node] += part.penalty_gradient[:n]
                dpen[:s] += part.penalty_gradient[n:]
                dcost[:, node] += part.cost_gradients[:, :n]
                dcost[:, :s] += part.cost_gradients[:, n:]
        defect_jacobian = rows[: n * (S - 1)].copy()
        for i in range(S - 1):  # - s_(i+1) in defect i
            defect_jacobian[i * n:(i + 1) * n, s + i * n: s + (i + 1) * n] -= np.eye(n)
        return ShootingEvaluation(defects, parts[-1].final_state, penalty, costs, motion,
                                  defect_jacobian, rows[n * (S - 1):], dpen, dcost)


def chained(maps, lam: np.ndarray, x0: np.ndarray, jacobian: bool, state_sensitivity: bool,
            horizon: float | None) -> Trajectory:
    """A segment integrated piece by piece, each piece from the last one's end state: one
    :class:`Trajectory` as the single map on the segment returns it (its grids joined, the
    penalty and costs summed), its sensitivities by the chain rule,
    d x_k / d(.) = A_k d x_(k-1) / d(.) + B_k on the plan's columns, with (A_k, B_k) the
    piece's d x_k / d(x_(k-1), plan)."""
    if len(maps) == 1:
        return maps[0](lam, jacobian=jacobian, x0=x0, state_sensitivity=state_sensitivity, horizon=horizon)
    n = len(x0)
    parts: list[Trajectory] = []
    J: np.ndarray | None = None
    dpen: np.ndarray | None = None
    dcost: np.ndarray | None = None
    x = x0
    for k, m in enumerate(maps):
        part = m(lam, jacobian=jacobian, x0=x, state_sensitivity=jacobian and (k > 0 or state_sensitivity),
                 horizon=horizon)
        parts.append(part)
        x = part.final_state
        if not jacobian:
            continue
        assert part.jacobian is not None and part.penalty_gradient is not None and part.cost_gradients is not None
        if J is None:  # the first piece: its own columns
            J, dpen, dcost = part.jacobian, part.penalty_gradient, part.cost_gradients
            continue
        assert dpen is not None and dcost is not None
        A, B = part.jacobian[:, :n], part.jacobian[:, n:]
        plan = slice(J.shape[1] - B.shape[1], None)  # the plan's columns come last
        dpen = dpen + part.penalty_gradient[:n] @ J
        dpen[plan] += part.penalty_gradient[n:]
        dcost = dcost + part.cost_gradients[:, :n] @ J
        dcost[:, plan] += part.cost_gradients[:, n:]
        J = A @ J
        J[:, plan] += B
    return joined(parts, J, dpen, dcost)


def joined(parts: list[Trajectory], jacobian: np.ndarray | None = None, penalty_gradient: np.ndarray | None = None,
           cost_gradients: np.ndarray | None = None) -> Trajectory:
    """Consecutive trajectories as one: their grids joined (each one's first point dropped after
    the first: its predecessor's last, or on multiple shooting its node), penalties and costs
    summed, with the given sensitivities."""
    return Trajectory(np.concatenate([parts[0].t] + [p.t[1:] for p in parts[1:]]),
                      np.concatenate([parts[0].x] + [p.x[1:] for p in parts[1:]]),
                      np.concatenate([parts[0].u] + [p.u[1:] for p in parts[1:]]),
                      float(sum(p.penalty for p in parts)), np.sum([p.costs for p in parts], axis=0),
                      jacobian, penalty_gradient, cost_gradients)
