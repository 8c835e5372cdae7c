"""The outcome of planning: parameters, motion, controls, torques, history and verification."""

from __future__ import annotations

import enum
import os
import zipfile
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from .end_point_map import Trajectory
from .errors import ResultFileError
from .verification import Verification

if TYPE_CHECKING:
    from .problem import Problem


class Status(enum.Enum):
    """How a planning run ended."""

    CONVERGED = "converged"
    MAX_ITERATIONS = "max_iterations"
    STALLED = "stalled"
    DIVERGED = "diverged"
    UNVERIFIED = "unverified"


#: What each status means, in words.
MESSAGES = {
    Status.CONVERGED: "converged: the goal is reached and every bound holds in the dense re-simulation",
    Status.MAX_ITERATIONS: "not converged: the iteration limit was reached before the error fell below the tolerance",
    Status.STALLED: "stalled: no step along the Jacobian direction reduces the error "
    "(bounds too tight for the horizon and basis, or a singular configuration)",
    Status.DIVERGED: "diverged: the simulated motion is not finite (the initial controls are too large?)",
    Status.UNVERIFIED: "converged on the integration grid, but the dense re-simulation misses the goal or a bound "
    "(after the grid refinements solver.refinements allows): raise solver.steps or solver.refinements",
}


@dataclass(frozen=True)
class PlanResult:
    """Result of :func:`uaplan.plan`.

    Attributes:
        status: How the run ended.
        message: The status in words.
        lam: Control parameters lambda (s,).
        t: Time grid (K,) [s].
        x: States on the grid (K, 2n), order (q_a, dq_a, q_b, dq_b).
        u: Controls (active joint accelerations) on the grid (K, m).
        tau: Actuator torques of the feedback law (3) on the grid (K, m), computed when first
            asked for (a dynamics call per grid point, not part of the solve).
        error_norms: ||e|| per iteration, the first for lambda0.
        step_sizes: Step factor taken per iteration (0 for lambda0).
        penalty: Integrated bound penalty x_pen(T) of the planner's trajectory.
        elapsed: Wall time of the iteration [s].
        verification: The dense re-simulation.
        state_labels: Names of the components of x.
        attempts: Initial guesses tried to get this result (``plan(..., restarts=K)``).
        refinements: Times the grid was refined after a plan failed the dense re-simulation
            (the final grid is ``problem.settings.steps``).
        goal_labels: A name per row of the goal's error k(x(T)) - y_d (the state's labels for a
            state goal; e.g. ``tip.x`` for a frame goal).
        goal_error: That error at the re-simulated end state.
        goal_path: For a frame goal, the world path (K, 3) of its point on the grid ``t``
            (empty for a state goal), computed when first asked for.
        problem: The :class:`~uaplan.problem.Problem` that was solved.
    """

    status: Status
    message: str
    lam: np.ndarray
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    error_norms: np.ndarray
    step_sizes: np.ndarray
    penalty: float
    elapsed: float
    verification: Verification
    state_labels: tuple[str, ...]
    attempts: int = 1
    refinements: int = 0
    goal_labels: tuple[str, ...] = ()
    goal_error: np.ndarray = field(default_factory=lambda: np.zeros(0))
    problem: "Problem | None" = field(default=None, repr=False, compare=False)

    # derived on the grid when first read (a model call per grid point, not part of the solve)
    @cached_property
    def tau(self) -> np.ndarray:
        if self.problem is None or not np.all(np.isfinite(self.x)):
            tau = np.full_like(self.u, np.nan)
        else:
            system = self.problem.system
            tau = np.array([system.torque(x, u) for x, u in zip(self.x, self.u)]).reshape(self.u.shape)
        tau.setflags(write=False)
        return tau

    @cached_property
    def goal_path(self) -> np.ndarray:
        point = getattr(getattr(self.problem, "target", None), "point_position", None)
        path = np.array([point(x) for x in self.x]) if point is not None and np.all(np.isfinite(self.x)) \
            else np.zeros((0, 3))
        path.setflags(write=False)
        return path

    @property
    def success(self) -> bool:
        """True when the run converged and the dense re-simulation confirms it."""
        return self.status is Status.CONVERGED

    @property
    def iterations(self) -> int:
        """Jacobian iterations taken (the steps of the history; lambda0 and the restarts of a
        refined grid have step 0)."""
        return int(np.count_nonzero(self.step_sizes))

    @classmethod
    def build(cls, problem, lam, trajectory: Trajectory, status, error_norms, step_sizes, elapsed, verification):
        """Assemble a result; a converged run that the re-simulation contradicts is UNVERIFIED."""
        if status is Status.CONVERGED and not (
            verification.success
            and verification.bounds_held
            and verification.terminal_error <= problem.settings.tolerance
        ):
            status = Status.UNVERIFIED
        arrays = dict(lam=np.array(lam), t=trajectory.t, x=trajectory.x, u=trajectory.u,
                      error_norms=np.asarray(error_norms), step_sizes=np.asarray(step_sizes))
        for a in arrays.values():
            a.setflags(write=False)
        end = verification.x[-1]
        goal_error = problem.target.error(end) if np.all(np.isfinite(end)) else np.full(problem.target.dim, np.nan)
        goal_error.setflags(write=False)
        return cls(status=status, message=MESSAGES[status], penalty=float(trajectory.penalty),
                   elapsed=float(elapsed), verification=verification,
                   state_labels=tuple(problem.robot.state_labels), goal_labels=tuple(problem.target.labels),
                   goal_error=goal_error, problem=problem, **arrays)

    def summary(self) -> str:
        """A few lines for a terminal: status, iterations, errors, bounds, time."""
        v = self.verification
        lines = [
            f"status: {self.message}",
            f"iterations: {self.iterations}, time: {self.elapsed:.2f} s"
            + (f", initial guesses tried: {self.attempts}" if self.attempts > 1 else "")
            + (f", grid refined {self.refinements}x to {self.problem.settings.steps} steps" if self.refinements else ""),
            f"error norm (planner): {self.error_norms[-1]:.3e}" if self.error_norms.size else "error norm: n/a",
            f"terminal error (dense re-simulation): {v.terminal_error:.3e}",
        ]
        for b in v.bounds:
            state = "held" if b.held else f"VIOLATED by {b.violation:.3g}"
            lines.append(
                f"bound {b.label}: [{b.lower:g}, {b.upper:g}], reached [{b.minimum:.4f}, {b.maximum:.4f}], "
                f"margin {b.margin:.4f} ({state})"
            )
        return "\n".join(lines)

    def save(self, path) -> None:
        """Write the result as a ``.npz`` archive (see the README for its keys)."""
        v = self.verification
        np.savez(
            path,
            t=self.t, x=self.x, u=self.u, tau=self.tau, **{"lambda": self.lam},
            error_norms=self.error_norms, step_sizes=self.step_sizes,
            success=np.bool_(self.success), status=np.str_(self.status.value), message=np.str_(self.message),
            iterations=np.int64(self.iterations), attempts=np.int64(self.attempts), elapsed=np.float64(self.elapsed),
            refinements=np.int64(self.refinements),
            steps=np.int64(self.problem.settings.steps if self.problem is not None else len(self.t) - 1),
            penalty=np.float64(self.penalty), state_labels=np.array(self.state_labels),
            verified_terminal_error=np.float64(v.terminal_error),
            bound_labels=np.array([b.label for b in v.bounds], dtype=str),
            bound_limits=np.array([[b.lower, b.upper] for b in v.bounds], dtype=float).reshape(-1, 2),
            bound_extremes=np.array([[b.minimum, b.maximum] for b in v.bounds], dtype=float).reshape(-1, 2),
            bound_violations=np.array([b.violation for b in v.bounds], dtype=float),
            goal_labels=np.array(self.goal_labels, dtype=str),
            verified_goal_error=np.asarray(self.goal_error, dtype=float),
            goal_path=np.asarray(self.goal_path, dtype=float),
        )


class SavedResult(NamedTuple):
    """A result read back from its ``.npz`` file (the arrays plotting and playback need).

    Attributes have the meaning of those of :class:`PlanResult`.
    """

    path: str
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    tau: np.ndarray
    lam: np.ndarray
    error_norms: np.ndarray
    success: bool
    status: str
    message: str
    goal_path: np.ndarray


def load_result(path) -> SavedResult:
    """Read a result written by :meth:`PlanResult.save` (or ``uaplan solve --output``)."""
    path = os.fspath(path)
    try:
        with np.load(path) as data:
            return SavedResult(
                path, data["t"], data["x"], data["u"], data["tau"], data["lambda"], data["error_norms"],
                bool(data["success"]), str(data["status"]), str(data["message"]),
                data["goal_path"] if "goal_path" in data else np.zeros((0, 3)),
            )
    except FileNotFoundError:
        raise ResultFileError(path, "does not exist") from None
    except (OSError, ValueError, KeyError, zipfile.BadZipFile) as e:
        raise ResultFileError(path, f"is not a uaplan result file ({e})") from e
