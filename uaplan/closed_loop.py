"""Closed-loop checks under model error: a Monte-Carlo simulation of the true robot.

The true robot is the task's URDF model with every link's mass and rotational inertia scaled by
its own random factor in [1 - mass_error, 1 + mass_error], every joint's viscous friction by one
in [1 - friction_error, 1 + friction_error] (added to Pinocchio's ABA, which ignores
``model.damping``), and a start state off by up to ``start_error`` in every entry.  The
controller runs at ``rate`` Hz on the *nominal* model: at each tick it measures the state, asks
for the active accelerations - the plan's u(t) alone (open loop) or u(t) + K(t)(x - x(t)) with the
gains of :mod:`uaplan.tracking` (closed loop) - turns them into torques by the nominal feedback
law (3), and holds those torques until the next tick.  Between the ticks the true robot is
integrated by RK4 (``substeps`` per tick).  Each trial draws its errors from its own seeded
generator, so open and closed loop meet the same robots and a run is reproducible.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from . import limits, validation


@dataclass(frozen=True)
class ModelUncertainty:
    """The spread of the true robot around the model (uniform, each factor drawn on its own)."""

    mass: float = 0.05
    friction: float = 0.1
    start: float = 0.01

    def __post_init__(self):
        for name in ("mass", "friction"):
            validation.number(f"{name}_error", getattr(self, name), 0.0, 0.9)
        validation.number("start_error", self.start, 0.0, 10.0)


class Plant:
    """The true robot: ABA on the model with scaled inertias, plus viscous friction.

    Args:
        robot: The task's :class:`~uaplan.robot.Robot` (its model is copied, not changed).
        mass_factors: One factor per joint's body (its mass and rotational inertia).
        friction_factors: One factor per velocity (its viscous friction coefficient).
    """

    def __init__(self, robot, mass_factors: np.ndarray, friction_factors: np.ndarray):
        import pinocchio as pin

        self.robot = robot
        self.model = robot.model.copy()
        for j, factor in enumerate(mass_factors, start=1):
            inertia = self.model.inertias[j]
            self.model.inertias[j] = pin.Inertia(inertia.mass * factor, inertia.lever, inertia.inertia * factor)
        self.data = self.model.createData()
        self.damping = np.asarray(robot.damping, float) * np.asarray(friction_factors, float)
        self._tau = np.zeros(robot.nv)
        self._aba = pin.aba

    def derivative(self, x: np.ndarray, tau_active: np.ndarray) -> np.ndarray:
        """x' of the true robot under the actuator torques (passive joints: none), x in the
        planning layout (q_a, dq_a, q_b, dq_b)."""
        r = self.robot
        theta, v = r.split(x)
        self._tau[r.idx_a] = tau_active
        self._tau[r.idx_b] = 0.0
        ddq = self._aba(self.model, self.data, r.configuration(theta), v, self._tau - self.damping * v)
        dx = np.empty_like(x)
        dx[r.pos_in_x] = v
        dx[r.vel_in_x] = ddq
        return dx

    def hold(self, x: np.ndarray, tau_active: np.ndarray, dt: float, substeps: int) -> np.ndarray:
        """The state after dt under torques held constant (RK4, ``substeps`` steps)."""
        h = dt / substeps
        f = self.derivative
        for _ in range(substeps):
            k1 = f(x, tau_active)
            k2 = f(x + 0.5 * h * k1, tau_active)
            k3 = f(x + 0.5 * h * k2, tau_active)
            k4 = f(x + h * k3, tau_active)
            x = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return x


def draw(robot, start: np.ndarray, error: ModelUncertainty, rng: np.random.Generator) -> tuple[Plant, np.ndarray]:
    """A true robot and its start state, drawn from ``rng``."""
    nbodies = robot.model.njoints - 1
    masses = 1.0 + error.mass * rng.uniform(-1.0, 1.0, nbodies)
    friction = 1.0 + error.friction * rng.uniform(-1.0, 1.0, robot.nv)
    x0 = np.asarray(start, float) + error.start * rng.uniform(-1.0, 1.0, robot.state_dim)
    return Plant(robot, masses, friction), x0


def held_controls(problem, lam: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The accelerations to hold over each tick: the plan's u averaged over it
    (:func:`uaplan.tracking.tick_average`)."""
    from .tracking import tick_average

    basis, m = problem.basis, problem.robot.m
    lam = np.asarray(lam, float)
    return tick_average(basis.controls(lam, t, m), basis.controls(lam, 0.5 * (t[:-1] + t[1:]), m))


@dataclass(frozen=True)
class Trial:
    """One simulated run: the ticks' times, states and torques, and how it ended."""

    t: np.ndarray
    x: np.ndarray
    tau: np.ndarray
    terminal_error: float
    closed_loop: bool

    @property
    def finite(self) -> bool:
        return bool(np.isfinite(self.terminal_error))


def simulate(problem, lam: np.ndarray, horizon: float, plant: Plant, x0: np.ndarray, gains=None,
             rate: float = 1000.0, substeps: int = 4) -> Trial:
    """One run of the true robot ``plant`` from ``x0`` under the nominal torque law, open loop
    (``gains`` None) or closed loop, the torques held between the ticks at ``rate`` Hz."""
    planned = problem.at_horizon(horizon)
    system, m = planned.system, planned.robot.m
    from .tracking import tick_times

    t = tick_times(horizon, rate)
    ticks = len(t) - 1
    u_plan = held_controls(planned, lam, t)
    X = np.full((ticks + 1, planned.robot.state_dim), np.nan)
    taus = np.full((ticks, m), np.nan)
    x = np.asarray(x0, float)
    X[0] = x
    with np.errstate(all="ignore"):
        for k in range(ticks):
            if gains is not None and gains.input == "torque":
                tau = gains.control(t[k], x)
            else:
                tau = system.torque(x, u_plan[k] if gains is None else gains.control(t[k], x))
            taus[k] = tau
            x = plant.hold(x, tau, t[k + 1] - t[k], substeps)
            if not np.all(np.isfinite(x)) or np.abs(x).max() > 1e6:
                break
            X[k + 1] = x
    end = X[-1]
    error = float(np.linalg.norm(planned.target.error(end))) if np.all(np.isfinite(end)) else np.inf
    return Trial(t, X, taus, error, gains is not None)


#: The loops a Monte-Carlo check runs: the plan alone, with the gains, and with the gains after
#: one identified run and a replan.
LOOPS = ("open", "closed", "identified")


def _loop(closed: bool | str) -> str:
    return closed if isinstance(closed, str) else ("closed" if closed else "open")


@dataclass(frozen=True)
class MonteCarlo:
    """Open- and closed-loop trials on the same drawn robots."""

    open_loop: tuple[Trial, ...]
    closed_loop: tuple[Trial, ...]
    error: ModelUncertainty
    rate: float
    seed: int
    #: Closed loop again on each robot after identifying it from its closed-loop run and
    #: replanning (:func:`simulate_closed_loop` with ``identify``); empty otherwise.
    identified: tuple[Trial, ...] = ()

    def trials(self, loop: str) -> tuple[Trial, ...]:
        """The trials of one loop: ``open``, ``closed`` or ``identified``."""
        return {"open": self.open_loop, "closed": self.closed_loop, "identified": self.identified}[loop]

    @staticmethod
    def _errors(trials) -> np.ndarray:
        return np.array([trial.terminal_error for trial in trials])

    def statistics(self, closed: bool | str, success: float = 0.05) -> dict[str, float]:
        """Median, 90th percentile and worst terminal error, and the share of trials below
        ``success``, of the closed (True) or open loop (False) or a loop by name."""
        errors = self._errors(self.trials(_loop(closed)))
        if errors.size == 0:
            return {}
        return {"median": float(np.median(errors)), "p90": float(np.percentile(errors, 90)),
                "worst": float(np.max(errors)), "success": float(np.mean(errors <= success))}

    def worst_margins(self, problem, closed: bool | str) -> dict[str, float]:
        """The smallest margin of every state and torque bound over the trials' ticks (negative:
        crossed by that much); control bounds are not measured (a trial holds torques)."""
        from .constraints import StateBound, TorqueBound

        out: dict[str, float] = {}
        for bound in problem.bounds:
            if not isinstance(bound, (StateBound, TorqueBound)):
                continue
            margins = []
            for trial in self.trials(_loop(closed)):
                finite = np.all(np.isfinite(trial.x[:-1]), axis=1) & np.all(np.isfinite(trial.tau), axis=1)
                x, tau = trial.x[:-1][finite], trial.tau[finite]
                if len(x):
                    margins.append(bound.margin(bound.values(x, np.zeros((len(x), tau.shape[1])), tau)))
            out[bound.label] = min(margins, default=np.nan)
        return out

    def table(self, success: float = 0.05, problem=None) -> str:
        """A terminal table of every loop run (with ``problem``, each bound's worst margin too)."""
        count = max(len(self.open_loop), len(self.closed_loop))
        lines = [f"{count} trials, mass +-{self.error.mass:g}, friction +-{self.error.friction:g}, "
                 f"start +-{self.error.start:g}, torques held at {self.rate:g} Hz (seed {self.seed})",
                 f"{'loop':10s} {'median':>8s} {'p90':>10s} {'worst':>10s} {'error <= ' + format(success, 'g'):>14s}"]
        for name in LOOPS:
            s = self.statistics(name, success)
            if s:
                lines.append(f"{name:10s} {s['median']:8.3g} {s['p90']:10.3g} {s['worst']:10.3g} "
                             f"{100 * s['success']:13.0f}%")
        if problem is not None:
            for name in LOOPS:
                if self.trials(name):
                    for label, margin in self.worst_margins(problem, name).items():
                        lines.append(f"{name:10s} worst margin of bound {label}: {margin:+.4g}")
        return "\n".join(lines)


def simulate_closed_loop(problem, result, gains, trials: int = 100, error: ModelUncertainty | None = None,
                         rate: float = 1000.0, seed: int = 0, open_loop: bool = True, substeps: int = 4,
                         progress: Callable[[int, int], object] | None = None, identify: bool = False,
                         weights=None) -> MonteCarlo:
    """Monte-Carlo trials of the true robot around a plan, closed loop with ``gains`` (from
    :func:`uaplan.tracking.tracking_gains`) and, with ``open_loop``, open loop on the same
    robots; ``progress(done, total)`` after every trial.

    With ``identify`` each robot runs once more: its masses and friction are identified from
    its closed-loop run (:func:`uaplan.identify`), the plan is replanned on that model from the
    plan it ran, gains (``weights``, ``rate`` and the input of ``gains``) are computed along the
    new plan, and it runs closed loop from a new start error (:attr:`MonteCarlo.identified`).
    """
    validation.integer("trials", trials, 1, limits.TRIALS)
    validation.number("rate", rate, 1.0, limits.CONTROL_RATE)
    validation.integer("substeps", substeps, 1, 64)
    validation.integer("seed", seed, 0, 2**32 - 1)
    error = error or ModelUncertainty()
    horizon = float(result.t[-1])
    robot = problem.robot
    runs: dict[bool, list[Trial]] = {False: [], True: []}
    identified: list[Trial] = []
    modes = (False, True) if open_loop else (True,)
    total = trials * (len(modes) + bool(identify))
    for i in range(trials):
        for closed in modes:
            plant, x0 = draw(robot, problem.start, error, np.random.default_rng([seed, i]))
            runs[closed].append(simulate(problem, result.lam, horizon, plant, x0, gains if closed else None, rate,
                                         substeps))
            if progress is not None:
                progress(sum(len(v) for v in runs.values()), total)
        if identify:
            x0 = np.asarray(problem.start, float) + error.start * np.random.default_rng([seed, i, 1]).uniform(
                -1.0, 1.0, robot.state_dim)
            identified.append(_identified_run(problem, result, runs[True][-1], plant, x0, gains, weights,
                                              rate, substeps))
            if progress is not None:
                progress(sum(len(v) for v in runs.values()) + len(identified), total)
    return MonteCarlo(tuple(runs[False]), tuple(runs[True]), error, float(rate), int(seed), tuple(identified))


#: Iterations of the replan from the plan the robot ran before the replan from lambda0 is tried.
WARM_ITERATIONS = 100
#: Initial guesses of the replan from the task's lambda0 when the warm one fails (``restarts``).
COLD_RESTARTS = 4


def _identified_run(problem, result, first: Trial, plant: Plant, x0: np.ndarray, gains, weights, rate: float,
                    substeps: int) -> Trial:
    """The second run on ``plant``: identified from ``first``, replanned, tracked (a failed
    identification or replan is a trial that did not arrive: terminal error inf).  The replan
    starts from the plan the robot ran (at most :data:`WARM_ITERATIONS` iterations: from there
    it takes a few) and, when that fails, from the task's lambda0 and seeded random guesses."""
    from .errors import UaplanError
    from .identification import identify
    from .restarts import plan
    from .tracking import tracking_gains

    failed = Trial(first.t, np.full_like(first.x, np.nan), np.full_like(first.tau, np.nan), np.inf, True)
    # the run up to where it leaves the plan's funnel (off by more than the plan's range plus one
    # in some entry): beyond, a robot runs away and would be stopped, and its log tells nothing
    span = np.ptp(gains.x, axis=0) + 1.0
    with np.errstate(invalid="ignore"):
        inside = np.all(np.abs(first.x - gains.x) <= span, axis=1) if first.x.shape == gains.x.shape else \
            np.all(np.isfinite(first.x), axis=1)
    finite = int(np.argmin(inside)) if not np.all(inside) else len(first.t)
    if finite < 3:
        return failed
    try:
        fit = identify(problem.robot, first.t[:finite], first.x[:finite], first.tau[:finite - 1])
        warm = fit.problem(problem, result)
        replanned = warm.with_settings(max_iterations=min(warm.settings.max_iterations, WARM_ITERATIONS))
        again = plan(replanned)
        if not again.success:
            replanned = fit.problem(problem)
            again = plan(replanned, restarts=COLD_RESTARTS)
        if not again.success:
            return failed
        new_gains = tracking_gains(replanned, again, rate, weights, gains.input)
    except UaplanError:
        return failed
    return simulate(replanned, again.lam, float(again.t[-1]), plant, x0, new_gains, rate, substeps)
