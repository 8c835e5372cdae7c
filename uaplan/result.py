"""The outcome of planning: parameters, motion, controls, torques, history and verification."""

from __future__ import annotations

import enum
import math
import os
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from .end_point_map import Trajectory
from . import limits
from .errors import ResultFileError, shorten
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
    STOPPED = "stopped"
    SUBOPTIMAL = "suboptimal"


#: What each status means, in words.
MESSAGES = {
    Status.CONVERGED: "converged: the goal is reached and every bound holds in the dense re-simulation",
    Status.MAX_ITERATIONS: "not converged: the iteration limit was reached before the error fell below the tolerance",
    Status.STALLED: "stalled: no step along the Jacobian direction lowers the error any more (the diagnosis "
    "says what holds it)",
    Status.DIVERGED: "diverged: the simulated motion is not finite (where uaplan chooses the grid, also on one 64 "
    "times finer, so the initial controls are too large; on a pinned grid, the grid may also be too coarse for a "
    "stiff model: more solver.steps)",
    Status.UNVERIFIED: "converged on the integration grid, but the dense re-simulation misses the goal or a bound, "
    "also on the refined grids (the re-simulation's message says why; a finer grid no longer helped, or the motion "
    "is beyond the re-simulation's budget)",
    Status.STOPPED: "stopped: the callback ended the run (returned True or raised StopIteration); the result holds "
    "the last iterate, re-simulated",
    Status.SUBOPTIMAL: "a plan, not an optimal one: the goal is reached and every bound holds in the dense "
    "re-simulation, but the objective's optimality measure did not fall below solver.optimality_tolerance "
    "(iterations exhausted, or no step lowers the objective further)",
}


def torques(problem, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The torques of the feedback law (3) at the rows of x and u (K, m): in one call of the
    compiled kernel where the problem allows it (a result's 1001 samples: about 1 ms against
    50 ms of Python), else the Python model's, row by row."""
    from .kernel import select

    x, u = np.asarray(x, float), np.asarray(u, float)
    compiled = None if problem.settings.kernel == "python" else select(problem.robot, "auto")
    if compiled is not None:
        return np.asarray(compiled.torques(x, u)).reshape(u.shape)
    system = problem.system
    return np.array([system.torque(xk, uk) for xk, uk in zip(x, u)]).reshape(u.shape)


#: A result's t, x, u and tau have at least this many intervals: where the planning grid is
#: coarser (the automatic rk8 grid: 40-80 steps), they are the dense re-simulation's samples.
RESULT_SAMPLES = 1000


def _samples(problem, lam, trajectory: Trajectory, verification: Verification):
    """(t, x, u) of a result: the planning grid where it has at least ``RESULT_SAMPLES``
    intervals (or the re-simulation failed), else ``RESULT_SAMPLES + 1`` of the dense
    re-simulation's samples with the controls u = P(t) lambda there."""
    if len(trajectory.t) > RESULT_SAMPLES or not verification.success:
        return trajectory.t, trajectory.x, trajectory.u
    pick = np.round(np.linspace(0, len(verification.t) - 1, RESULT_SAMPLES + 1)).astype(int)
    pick = pick[np.r_[True, np.diff(pick) > 0]]  # (not np.unique: it imports numpy.ma, 70 ms)
    t = np.array(verification.t[pick])
    coefficients = np.asarray(lam, float).reshape(problem.robot.m, problem.basis.n_functions)
    return t, np.array(verification.x[pick]), problem.basis.values(t) @ coefficients.T


class StageReport(NamedTuple):
    """A stage of ``solver.grow_obstacles`` before the plan (:mod:`uaplan.obstacle_growth`)."""

    #: What it planned around, e.g. ``around the obstacles at 1/4 size``.
    label: str
    #: How it ended, e.g. ``converged on its grid``.
    status: str
    #: Its iterations.
    iterations: int
    #: ||e|| per entry of its history (as ``PlanResult.error_norms``).
    error_norms: np.ndarray


@dataclass(frozen=True)
class PlanResult:
    """Result of :func:`uaplan.plan`.

    Attributes:
        status: How the run ended.
        message: The status in words.
        lam: Control parameters lambda (s,).
        t: Time grid (K,) [s]: the planning grid, or where that has fewer than
            ``RESULT_SAMPLES`` steps, samples of the dense re-simulation.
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
        sharpened: Times beta was sharpened (``refinement.SHARPEN``) after a run the penalty alone
            held back (every bound held, the penalty above its target).
        goal_labels: A name per row of the goal's error k(x(T)) - y_d (the state's labels for a
            state goal; e.g. ``tip.x`` for a frame goal).
        goal_error: That error at the re-simulated end state.
        goal_path: For a frame goal, the world path (K, 3) of its point on the grid ``t``
            (empty for a state goal), computed when first asked for.
        problem: The :class:`~uaplan.problem.Problem` that was solved.
        total_iterations: Iterations of every initial guess tried (``iterations`` are this plan's).
        total_elapsed: Wall time of every initial guess tried [s] (``elapsed`` is this plan's).
        costs: The objective's value per iteration, as ``error_norms`` (NaN without an objective).
        cost: The objective's value at ``lam`` (NaN without an objective).
        optimality: The relative projected gradient of the objective at ``lam``
            (:mod:`uaplan.optimality`; NaN without an objective).
        stages: With ``solver.grow_obstacles``, the stages planned before this plan
            (:mod:`uaplan.obstacle_growth`), a :class:`StageReport` each; empty otherwise.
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
    sharpened: int = 0
    goal_labels: tuple[str, ...] = ()
    goal_error: np.ndarray = field(default_factory=lambda: np.zeros(0))
    problem: "Problem | None" = field(default=None, repr=False, compare=False)
    total_iterations: int | None = None
    total_elapsed: float | None = None
    costs: np.ndarray = field(default_factory=lambda: np.zeros(0))
    cost: float = math.nan
    optimality: float = math.nan
    stages: tuple[StageReport, ...] = ()

    # derived on the grid when first read (a model call per grid point, not part of the solve)
    @cached_property
    def tau(self) -> np.ndarray:
        if self.problem is None or not np.all(np.isfinite(self.x)):
            tau = np.full_like(self.u, np.nan)
        else:
            tau = torques(self.problem, self.x, self.u)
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
    def horizon(self) -> float:
        """The horizon T planned [s]."""
        return float(self.t[-1])

    @property
    def stage_iterations(self) -> int:
        """Iterations of the obstacle-growth stages before this plan (:attr:`stages`)."""
        return sum(stage.iterations for stage in self.stages)

    @property
    def all_iterations(self) -> int:
        """Iterations of every initial guess tried (and of every obstacle-growth stage)."""
        return self.iterations if self.total_iterations is None else int(self.total_iterations)

    @property
    def all_elapsed(self) -> float:
        """Wall time of every initial guess tried [s]."""
        return self.elapsed if self.total_elapsed is None else float(self.total_elapsed)

    @property
    def handed_over(self) -> bool:
        """Whether multiple shooting gave up and single shooting started over from lambda0: the
        history holds a restart (step 0) beyond lambda0's and the grid refinements' own."""
        return int(np.count_nonzero(self.step_sizes == 0)) - 1 - self.refinements > 0

    @property
    def discretization(self) -> str:
        """The grid the plan was finished on, in words, e.g. ``rk8 x 80 steps, 4 segments
        (automatic)`` (:func:`uaplan.discretization.describe`), and whether multiple shooting
        handed over to single shooting."""
        from .discretization import describe

        if self.problem is None:
            return ""
        return describe(self.problem.settings) + (", handed over to single shooting" if self.handed_over else "")

    @property
    def iterations(self) -> int:
        """Jacobian iterations taken (the steps of the history; lambda0 and the restarts of a
        refined grid have step 0)."""
        return int(np.count_nonzero(self.step_sizes))

    @classmethod
    def build(cls, problem, lam, trajectory: Trajectory, status, error_norms, step_sizes, elapsed, verification,
              costs=None, optimality: float = math.nan):
        """Assemble a result; a converged run that the re-simulation contradicts is UNVERIFIED."""
        if status in (Status.CONVERGED, Status.SUBOPTIMAL) and not (
            verification.success
            and verification.bounds_held
            and verification.terminal_error <= problem.settings.tolerance
        ):
            status = Status.UNVERIFIED
        t, x, u = _samples(problem, lam, trajectory, verification)
        arrays: dict[str, Any] = dict(lam=np.array(lam), t=t, x=x, u=u,
                      error_norms=np.asarray(error_norms), step_sizes=np.asarray(step_sizes),
                      costs=np.full(len(error_norms), np.nan) if costs is None else np.asarray(costs, float))
        for a in arrays.values():
            a.setflags(write=False)
        end = verification.x[-1]
        goal_error = problem.target.error(end) if np.all(np.isfinite(end)) else np.full(problem.target.dim, np.nan)
        goal_error.setflags(write=False)
        return cls(status=status, message=MESSAGES[status], penalty=float(trajectory.penalty),
                   elapsed=float(elapsed), verification=verification,
                   state_labels=tuple(problem.robot.state_labels), goal_labels=tuple(problem.target.labels),
                   goal_error=goal_error, problem=problem, cost=float(arrays["costs"][-1]) if len(error_norms) else
                   math.nan, optimality=float(optimality), **arrays)

    def _stages_line(self) -> str:
        """The obstacle-growth stages before this plan, in words (two plans side by side are one
        stage each time)."""
        from .obstacle_growth import DROPPED, WAYS

        count = sum(1 for st in self.stages if not st.label.endswith(WAYS[1]))
        return f"obstacles grown in {count} stages before this plan: " + ", ".join(
            f"{st.label} dropped after {st.iterations} iterations, where the plan beside it converged first"
            if st.status == DROPPED else f"{st.label} {st.status} in {st.iterations} iterations" for st in self.stages)

    @property
    def diagnosis(self) -> str | None:
        """What holds a plan that did not converge, in words: the goal rows it misses most, the
        bounds it breaks or runs along, and what to try; None for a plan that succeeded (or was
        stopped, or diverged)."""
        if self.status not in (Status.STALLED, Status.MAX_ITERATIONS, Status.UNVERIFIED):
            return None
        parts = []
        error = np.abs(np.asarray(self.goal_error, float))
        if error.size and np.all(np.isfinite(error)) and error.max() > 0:
            order = np.argsort(-error)[:2]
            shown = ", ".join(f"{self.goal_labels[i]} by {error[i]:.3g}" for i in order if error[i] > 0.1 * error.max())
            parts.append(f"the end misses the goal most in {shown} (|error| {np.linalg.norm(error):.3g})")
        broken = [b for b in self.verification.bounds if not b.held]
        near = [b for b in self.verification.bounds if b.held and b.margin < 0.02 * max(b.upper - b.lower, 1e-9)]
        if broken:
            worst = sorted(broken, key=lambda b: -b.violation)[:3]
            parts.append("the motion breaks " + ", ".join(f"{b.label} by {b.violation:.3g}" for b in worst)
                         + (f" ({len(broken)} bounds in all)" if len(broken) > 3 else ""))
            tries = "a looser bound there, a longer horizon or more basis functions"
        elif near:
            parts.append("it runs along " + ", ".join(b.label for b in near[:3]))
            tries = "a looser bound there, a longer horizon or more basis functions"
        else:
            parts.append("no bound holds it" if self.verification.bounds else "the task has no bounds")
            tries = "another initial guess (uaplan solve --restarts 4), a longer horizon or more basis functions"
        return "; ".join(parts) + f"; try {tries}"

    @property
    def urdf_limits_left(self) -> list:
        """The URDF's position, velocity and effort limits the plan leaves where the task does not
        bound them (:mod:`uaplan.urdf_limits`); the summary warns about each."""
        from .urdf_limits import exceeded

        if self.problem is None or not self.verification.success:
            return []
        return exceeded(self.problem, self.verification.x, self.tau)

    def summary(self) -> str:
        """A few lines for a terminal: status, iterations, errors, bounds, time."""
        v = self.verification
        if self.attempts > 1 or self.stages:
            work = (f"iterations: {self.iterations} in this plan, {self.all_iterations} in all; time: "
                    f"{self.elapsed:.2f} s for this plan, {self.all_elapsed:.2f} s in all"
                    + (f"; initial guesses tried: {self.attempts}" if self.attempts > 1 else ""))
        else:
            work = f"iterations: {self.iterations}, time: {self.elapsed:.2f} s"
        lines = [
            f"status: {self.message}",
            work
            + (f", grid refined {self.refinements}x to {self.problem.settings.steps} steps"
               if self.refinements and self.problem is not None else "")
            + (f", penalty sharpened {self.sharpened}x to beta {self.problem.beta:g} (the bounds held; the "
               "penalty near them held the goal back)" if self.sharpened and self.problem is not None else ""),
            f"discretization: {self.discretization or 'n/a'}",
            *([self._stages_line()] if self.stages else []),
            f"error norm (planner): {self.error_norms[-1]:.3e}" if self.error_norms.size else "error norm: n/a",
            f"terminal error (dense re-simulation): {v.terminal_error:.3e}",
        ]
        origin = getattr(self.problem, "origin", None)
        if origin is not None and origin.free_horizon is not None:
            lines.append(f"planned horizon: {self.horizon:.6g} s ({origin.free_horizon.describe()}, from "
                         f"{origin.initial_horizon:g} s)")
        if self.problem is not None and self.problem.objective is not None:
            start = f" (lambda0's motion: {self.costs[0]:.6g})" if self.costs.size else ""  # (none: not finite)
            lines.append(f"objective {self.problem.objective.describe()}: {self.cost:.6g}, optimality "
                         f"{self.optimality:.2e}{start}")
        if not v.success:
            lines.append(f"re-simulation: {v.message}")
        diagnosis = self.diagnosis
        if diagnosis is not None:
            lines.append(f"diagnosis: {diagnosis}")
        note = getattr(self.problem, "beta_note", None)
        if note is not None:
            lines.append(f"note: {note}")
        for excess in self.urdf_limits_left:
            lines.append(f"warning: {excess.describe()}")
        for b in v.bounds:
            state = "held" if b.held else f"VIOLATED by {b.violation:.3g}"
            lines.append(
                f"bound {b.label}: [{b.lower:g}, {b.upper:g}], reached [{b.minimum:.4f}, {b.maximum:.4f}], "
                f"margin {b.margin:.4f} ({state})"
            )
        return "\n".join(lines)

    def save(self, path) -> None:
        """Write the result as a ``.npz`` archive (see the README for its keys) to a path or an
        open binary file.  ``uaplan solve --output`` writes it atomically
        (:func:`uaplan.outputs.write_atomically`)."""
        v = self.verification
        fields: dict[str, Any] = dict(
            format_version=np.int64(FORMAT_VERSION),
            task_hash=np.str_(self.problem.fingerprint() if self.problem is not None else ""),
            t=self.t, x=self.x, u=self.u, tau=self.tau, **{"lambda": self.lam},
            error_norms=self.error_norms, step_sizes=self.step_sizes,
            success=np.bool_(self.success), status=np.str_(self.status.value), message=np.str_(self.message),
            iterations=np.int64(self.iterations), attempts=np.int64(self.attempts), elapsed=np.float64(self.elapsed),
            total_iterations=np.int64(self.all_iterations), total_elapsed=np.float64(self.all_elapsed),
            refinements=np.int64(self.refinements),
            stage_labels=np.array([st.label for st in self.stages], dtype=str),
            stage_statuses=np.array([st.status for st in self.stages], dtype=str),
            stage_iterations=np.array([st.iterations for st in self.stages], dtype=np.int64),
            stage_error_norms=np.concatenate([np.asarray(st.error_norms, float) for st in self.stages]
                                             or [np.zeros(0)]),
            stage_norm_counts=np.array([len(st.error_norms) for st in self.stages], dtype=np.int64),
            integrator=np.str_(self.problem.settings.integrator if self.problem is not None else ""),
            segments=np.int64(self.problem.settings.segments if self.problem is not None else 1),
            automatic=np.bool_(self.problem is not None and self.problem.settings.automatic),
            discretization=np.str_(self.discretization),
            steps=np.int64(self.problem.settings.steps if self.problem is not None else len(self.t) - 1),
            penalty=np.float64(self.penalty), state_labels=np.array(self.state_labels),
            cost=np.float64(self.cost), costs=np.asarray(self.costs, dtype=float),
            optimality=np.float64(self.optimality), horizon=np.float64(self.horizon),
            verified_terminal_error=np.float64(v.terminal_error),
            verification_message=np.str_(v.message),
            bound_labels=np.array([b.label for b in v.bounds], dtype=str),
            bound_limits=np.array([[b.lower, b.upper] for b in v.bounds], dtype=float).reshape(-1, 2),
            bound_extremes=np.array([[b.minimum, b.maximum] for b in v.bounds], dtype=float).reshape(-1, 2),
            bound_violations=np.array([b.violation for b in v.bounds], dtype=float),
            goal_labels=np.array(self.goal_labels, dtype=str),
            verified_goal_error=np.asarray(self.goal_error, dtype=float),
            goal_path=np.asarray(self.goal_path, dtype=float),
        )
        np.savez(path, **fields)


#: Version of the result-file layout; files of another version are refused by :func:`load_result`.
#: 2: ``format_version``, ``task_hash``, ``total_iterations``, ``total_elapsed``,
#: ``verification_message`` added.
FORMAT_VERSION = 2


class SavedResult(NamedTuple):
    """A result read back from its ``.npz`` file (the arrays plotting and playback need).

    Attributes have the meaning of those of :class:`PlanResult`; ``task_hash`` is the
    :meth:`~uaplan.problem.Problem.fingerprint` of the problem it was planned for.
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
    task_hash: str
    costs: np.ndarray | None = None
    cost: float = math.nan
    optimality: float = math.nan
    stages: tuple[StageReport, ...] = ()


def _read_members(path: str) -> dict[str, np.ndarray]:
    """Every array of an .npz file, each header checked against its member's size before its data
    is read (a forged header cannot make it allocate more than the file holds), none pickled."""
    import zipfile

    from numpy.lib import format as npy

    arrays: dict[str, np.ndarray] = {}
    with zipfile.ZipFile(path) as archive:
        members = archive.infolist()
        if len(members) > 64:
            raise ValueError(f"holds {len(members)} members, not a uaplan result")
        total = sum(m.file_size for m in members)
        if total > limits.RESULT_ARRAY_BYTES:
            raise ValueError(f"unpacks to {total} bytes, more than the limit of {limits.RESULT_ARRAY_BYTES}")
        for member in members:
            if not member.filename.endswith(".npy"):
                raise ValueError(f"holds {member.filename!r}, which is not an array")
            with archive.open(member) as f:
                version = npy.read_magic(f)
                if version == (1, 0):
                    shape, fortran, dtype = npy.read_array_header_1_0(f)
                elif version in ((2, 0), (3, 0)):
                    shape, fortran, dtype = npy.read_array_header_2_0(f)
                else:
                    raise ValueError(f"{member.filename}: array format {version}")
                if dtype.hasobject:
                    raise ValueError(f"{member.filename}: holds Python objects")
                size = dtype.itemsize * int(np.prod(shape, dtype=object))
                if size > member.file_size:
                    raise ValueError(f"{member.filename}: its header announces {size} bytes, the member holds "
                                     f"{member.file_size}")
                data = f.read(size)
                if len(data) != size:
                    raise ValueError(f"{member.filename}: truncated")
                array = np.frombuffer(data, dtype=dtype)
                array = array.reshape(shape[::-1]).T if fortran else array.reshape(shape)
                arrays[member.filename[:-4]] = array.copy()
    return arrays


def checked_input(path: str, limit: int) -> str:
    """``path`` when it is a regular file of at most ``limit`` bytes, else ResultFileError saying
    what it is (missing, unreadable, a device or a directory, too large)."""
    import stat

    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise ResultFileError(path, "does not exist") from None
    except OSError as e:
        raise ResultFileError(path, f"cannot be read: {e.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        raise ResultFileError(path, "is not a regular file")
    if info.st_size > limit:
        raise ResultFileError(path, f"has {info.st_size} bytes, more than the limit of {limit}")
    return path


def load_result(path) -> SavedResult:
    """Read a result written by :meth:`PlanResult.save` (or ``uaplan solve --output``).

    Everything is checked before it is used: the file's size, each array's header against the
    bytes it holds, the format version, the keys, their shapes and types; a file that fails is
    refused with :class:`~uaplan.errors.ResultFileError` saying why."""
    import zipfile

    if not isinstance(path, (str, os.PathLike)):
        raise ResultFileError(repr(path), "must be the path of a result file")
    path = checked_input(os.fspath(path), limits.RESULT_FILE_BYTES)
    try:
        data = _read_members(path)
    except (zipfile.BadZipFile, zipfile.LargeZipFile):
        raise ResultFileError(path, "is not a uaplan result file (not an .npz archive)") from None
    except (OSError, ValueError, EOFError, KeyError, NotImplementedError, RuntimeError) as e:
        raise ResultFileError(path, f"is not a uaplan result file ({shorten(str(e))})") from None
    return _saved_result(path, data)


def _saved_result(path: str, data: dict[str, np.ndarray]) -> SavedResult:
    def key(name: str, kind: str, ndim: int) -> np.ndarray:
        if name not in data:
            raise ResultFileError(path, f"has no {name!r}: not a uaplan result file")
        value = data[name]
        ok = value.ndim == ndim and (
            (kind == "float" and value.dtype.kind in "fi") or (kind == "int" and value.dtype.kind in "iu")
            or (kind == "bool" and value.dtype.kind == "b") or (kind == "str" and value.dtype.kind == "U"))
        if not ok:
            raise ResultFileError(path, f"{name!r} is {value.dtype} of shape {value.shape}, not a uaplan result file")
        return value

    if "format_version" not in data:
        raise ResultFileError(path, "has no format version: written by an older uaplan or another program; "
                                    "plan the task again")
    version = int(key("format_version", "int", 0))
    if version != FORMAT_VERSION:
        raise ResultFileError(path, f"has format version {version}; this uaplan reads version {FORMAT_VERSION}")
    t, x, u, tau = key("t", "float", 1), key("x", "float", 2), key("u", "float", 2), key("tau", "float", 2)
    K = t.shape[0]
    if K < 2 or x.shape[0] != K or u.shape[0] != K or tau.shape[0] != K or u.shape[1] != tau.shape[1]:
        raise ResultFileError(path, f"holds arrays of mismatched lengths (t {t.shape}, x {x.shape}, u {u.shape}, "
                                    f"tau {tau.shape})")
    if not (np.all(np.isfinite(t)) and np.all(np.diff(t) > 0)):
        raise ResultFileError(path, "its times t are not finite and increasing")
    goal_path = key("goal_path", "float", 2) if "goal_path" in data else np.zeros((0, 3))
    if goal_path.size and goal_path.shape != (K, 3):
        raise ResultFileError(path, f"goal_path has shape {goal_path.shape}, expected ({K}, 3)")
    norms = key("error_norms", "float", 1).astype(float)
    costs = key("costs", "float", 1).astype(float) if "costs" in data else np.full(norms.shape, np.nan)
    if costs.shape != norms.shape:
        raise ResultFileError(path, f"costs has shape {costs.shape}, expected {norms.shape} (one per iteration)")
    scalars = {name: float(key(name, "float", 0)) if name in data else math.nan for name in ("cost", "optimality")}
    stages: tuple[StageReport, ...] = ()
    if "stage_labels" in data:
        labels, statuses = key("stage_labels", "str", 1), key("stage_statuses", "str", 1)
        iterations, counts = key("stage_iterations", "int", 1), key("stage_norm_counts", "int", 1)
        stage_norms = key("stage_error_norms", "float", 1).astype(float)
        if not (labels.shape == statuses.shape == iterations.shape == counts.shape) or np.any(counts < 0) \
                or int(counts.sum()) != stage_norms.size:
            raise ResultFileError(path, "its stage_* arrays do not match each other")
        ends = np.cumsum(counts)
        stages = tuple(StageReport(str(label), str(status), int(n), stage_norms[end - count:end])
                       for label, status, n, count, end in zip(labels, statuses, iterations, counts, ends))
    return SavedResult(
        path, t.astype(float), x.astype(float), u.astype(float), tau.astype(float),
        key("lambda", "float", 1).astype(float), norms,
        bool(key("success", "bool", 0)), str(key("status", "str", 0)), str(key("message", "str", 0)),
        goal_path.astype(float), str(key("task_hash", "str", 0)), costs, scalars["cost"], scalars["optimality"],
        stages,
    )
