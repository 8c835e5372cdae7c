"""The constrained motion planning problem of Sec. 3: start, goal, horizon, basis, bounds.

A :class:`Problem` is built once and inspected before solving: it owns the robot, the control
system (5), the constraints (6) with their penalty (10), the running cost that regularizes the
penalty row (11) and the solver settings, and builds the end-point map of (11).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np
import numpy.typing as npt

from .bases import ControlBasis
from .constraints import Constraint
from .control_system import ControlSystem
from .costs import Duration, RunningCost, StateSquared
from .end_point_map import EndPointMap
from . import discretization, limits, validation
from .errors import ProblemError, shorten
from .goals import Goal, StateGoal
from .horizon import FreeHorizon
from .integrators import INTEGRATORS
from .kernel import KERNELS, compiled_available
from .objective import Objective
from .penalty import Penalty, beta_note, fitting_beta
from .robot import Robot

#: Where the regularizer sits among :attr:`Problem.costs` (the running costs the end-point map
#: integrates; an objective's terms will follow it).
REGULARIZER = 0
#: Where the objective's terms sit among :attr:`Problem.costs`: after the regularizer.
OBJECTIVE = slice(REGULARIZER + 1, None)


@dataclass(frozen=True)
class SolverSettings:
    """Settings of the imbalanced Jacobian iteration (19) and its safeguards.

    Attributes:
        gamma: Base step gamma of (19); the first step, and the one the step control returns to.
        tolerance: Convergence threshold on the norm of the extended error (12).
        max_iterations: Jacobian iterations before giving up.
        steps: Integration steps on [0, T].
        beta: Sharpness of the smooth plus function p(x, beta) (10); None (the default): the
            least beta >= 100 whose margin fits the narrowest bound
            (:func:`uaplan.penalty.fitting_beta`; the problem's ``beta``).
        regularization: Weight rho of the regularizer's integral x_reg (11) in the penalty row
            (the problem's ``regularizer``, by default r(x) = x^T x), relative to the penalty
            target (the row's extra state is x_pen + rho P* x_reg).
        max_step: Largest step factor the step control may grow to (1 = full Gauss-Newton step).
        penalty_target: The penalty row asks only for the penalty above
            ``penalty_target * tolerance`` (the smooth plus function never vanishes).
        penalty_step: None (the default: the linearized log row asks for the whole way to the
            target), or the largest factor by which one step asks the penalty to fall, in
            (1, 1e12].  For motions that start deep in violation, through obstacles: 1000 lets
            the ur5 among a table and a crate converge in 23 iterations where the whole ask
            crawls (``examples/obstacles/ur5_table_crate.yaml``).
        integrator: Fixed-step scheme of the end-point map: ``rk4``, ``rk6`` or ``rk8``; a
            higher order needs fewer steps for the same accuracy.
        kernel: ``auto`` (the compiled kernel when it was built), ``python`` (the reference) or
            ``compiled``.
        segments: Shooting segments: 1 is the paper's single shooting; S > 1 first solves with
            the states at S - 1 interior nodes as further unknowns, started on the straight line
            from start to goal (:mod:`uaplan.shooting`); ``steps`` are shared out.
        refinements: How many times a plan that converged on the grid but fails the dense
            re-simulation may refine the grid and continue from its lambda (0: never; see
            :func:`uaplan.refinement.solve_refining`).
        optimality_tolerance: With an objective, the plan is optimal once the objective's relative
            projected gradient falls below this (:mod:`uaplan.optimality`).
        grow_obstacles: With obstacles, how many stages they grow in (0: planned around at full
            size from lambda0): the plan without them first, then around the obstacles shrunk to
            1/N, 2/N, ... of their size and at full size, each from the last plan
            (:mod:`uaplan.obstacle_growth`).  None (the default) leaves it to uaplan:
            ``discretization.AUTOMATIC_STAGES`` on automatic settings, 0 on pinned ones
            (:attr:`obstacle_stages` is the number planned).
        pieces: The automatic grid that follows the motion: the steps of each of equal-length
            pieces of [0, T] (they sum to ``steps``; one piece per segment, or all chained on
            single shooting; without ``steps``, their sum is the steps).  None (the default)
            shares ``steps`` out evenly
            (:func:`uaplan.discretization.piece_steps`).  The automatic grid's check sets it
            (:mod:`uaplan.discretization`); :meth:`replace` with ``steps`` alone drops it, and so
            does a :class:`Problem` whose automatic grid starts finer than the pieces' sum
            (:func:`uaplan.discretization.automatic_steps`: it starts on that grid, even).
        automatic: Whether uaplan chooses the discretization (:mod:`uaplan.discretization`), and
            with it the obstacle growth where ``grow_obstacles`` is not given.  By default True
            exactly when none of ``integrator``, ``steps``, ``segments``, ``kernel`` is given:
            they start at ``discretization.AUTOMATIC`` and the grid follows the motion.  Naming
            any of them pins the discretization: the others take ``discretization.PINNED`` (rk4 x
            1000 steps, single shooting, no obstacle growth), in the constructor and in
            :meth:`replace` alike.

    The four discretization fields are None only until construction resolves them.
    """

    gamma: float = 0.5
    tolerance: float = 1e-6
    max_iterations: int = 1000
    steps: int = None  # type: ignore[assignment]  # (resolved in __post_init__, as the others below)
    beta: float | None = None
    regularization: float = 1e-6
    max_step: float = 1.0
    penalty_target: float = 0.5
    penalty_step: float | None = None
    integrator: str = None  # type: ignore[assignment]
    kernel: str = None  # type: ignore[assignment]
    segments: int = None  # type: ignore[assignment]
    refinements: int = 3
    optimality_tolerance: float = 1e-6
    grow_obstacles: int | None = None
    pieces: tuple[int, ...] | None = None
    automatic: bool = None  # type: ignore[assignment]

    def __post_init__(self):
        named = [key for key in discretization.KEYS if getattr(self, key) is not None]
        automatic = not named if self.automatic is None else self.automatic
        if not isinstance(automatic, bool):
            raise ProblemError.of("automatic", automatic, "must be True or False")
        defaults = discretization.AUTOMATIC if automatic else discretization.PINNED
        if self.steps is None and isinstance(self.pieces, tuple) and self.pieces and \
                all(isinstance(n, int) and not isinstance(n, bool) for n in self.pieces):
            object.__setattr__(self, "steps", sum(self.pieces))  # (the pieces' steps: not a pin)
        for key in discretization.KEYS:
            if getattr(self, key) is None:
                object.__setattr__(self, key, defaults[key])
        object.__setattr__(self, "automatic", automatic)
        tiny = validation.TINY  # the positive numbers: > 0
        if self.beta is not None:
            validation.number("beta", self.beta, tiny, limits.BETA)
        for name, low, high in (("gamma", tiny, limits.MAX_STEP), ("tolerance", *limits.TOLERANCE),
                                ("regularization", tiny, limits.REGULARIZATION),
                                ("max_step", tiny, limits.MAX_STEP), ("penalty_target", tiny, 1.0 - 1e-12),
                                ("optimality_tolerance", *limits.OPTIMALITY_TOLERANCE)):
            validation.number(name, getattr(self, name), low, high)
        for name, low, high in (("max_iterations", 1, limits.ITERATIONS), ("steps", 1, limits.STEPS),
                                ("segments", 1, limits.SEGMENTS), ("refinements", 0, limits.REFINEMENTS)):
            validation.integer(name, getattr(self, name), low, high)
        if self.grow_obstacles is not None:
            validation.integer("grow_obstacles", self.grow_obstacles, 0, limits.OBSTACLE_STAGES)
        if self.pieces is not None:
            if not isinstance(self.pieces, tuple) or not 1 <= len(self.pieces) <= limits.SEGMENTS:
                raise ProblemError.of("pieces", self.pieces, f"must be a tuple of 1 to {limits.SEGMENTS} step counts")
            for count in self.pieces:
                validation.integer("pieces", count, 1, limits.STEPS)
            if sum(self.pieces) != self.steps:
                raise ProblemError.of("pieces", self.pieces, f"must sum to steps = {self.steps}")
            if self.segments > 1 and len(self.pieces) != self.segments:
                raise ProblemError.of("pieces", self.pieces, f"must be one per segment ({self.segments})")
        if self.penalty_step is not None:
            validation.number("penalty_step", self.penalty_step, 1.0 + 1e-12, limits.PENALTY_STEP)
        if self.gamma > self.max_step:
            raise ProblemError.of("gamma", self.gamma, f"must not exceed max_step = {self.max_step}")
        if self.segments > self.steps:
            raise ProblemError.of("segments", self.segments, f"must not exceed steps = {self.steps} (a step each)")
        for name, choices in (("kernel", KERNELS), ("integrator", INTEGRATORS)):
            value = getattr(self, name)
            if not isinstance(value, str) or value not in choices:
                raise ProblemError.of(name, value, f"must be one of {', '.join(choices)}")
        if self.kernel == "compiled" and not compiled_available():
            raise ProblemError.of("kernel", self.kernel, "the compiled kernel was not built with this install")

    @property
    def obstacle_stages(self) -> int:
        """The obstacle-growth stages planned: ``grow_obstacles`` where given, else
        ``discretization.AUTOMATIC_STAGES`` on automatic settings and 0 on pinned ones."""
        if self.grow_obstacles is not None:
            return self.grow_obstacles
        return discretization.AUTOMATIC_STAGES if self.automatic else 0

    def replace(self, **changes) -> "SolverSettings":
        """A copy with some settings changed.  Naming a discretization key (without
        ``automatic``) pins the discretization as the constructor would: on automatic settings,
        ``replace(steps=60)`` is ``SolverSettings(steps=60)`` (60 rk4 steps, single shooting), on
        pinned ones only the keys named change."""
        if "automatic" not in changes and any(key in changes for key in discretization.KEYS):
            changes["automatic"] = False
            if self.automatic:
                for key in discretization.KEYS:
                    changes.setdefault(key, discretization.PINNED[key])
        if "steps" in changes and "pieces" not in changes:
            changes["pieces"] = None  # the new steps shared out evenly
        elif changes.get("pieces") is not None and "steps" not in changes:
            changes["steps"] = sum(changes["pieces"])  # (pieces are not a discretization key: no pin)
        return replace(self, **changes)


@dataclass
class Problem:
    """Drive ``robot`` from ``start`` to ``goal`` in time ``horizon`` inside ``bounds``.

    ``target`` is the goal as an output map (:class:`~uaplan.goals.Goal`): for a state goal a
    :class:`~uaplan.goals.StateGoal` of ``goal``.

    Args:
        robot: The robot with its passive joints.
        start: Initial state x0 = (q_a, dq_a, q_b, dq_b) (2n,).
        goal: Desired state x_d (2n,), or a :class:`~uaplan.goals.Goal` such as a
            :class:`~uaplan.goals.FrameGoal` (a frame's position in the world).
        basis: Control basis P(t); its horizon is the time horizon T [s].
        bounds: Constraints (6): :class:`~uaplan.constraints.Bound` on states, controls and
            torques, or any other :class:`~uaplan.constraints.Constraint`.
        initial: Initial parameters lambda0 (s,); default: the coefficients of u = 1 on every
            active joint (for the Fourier basis the paper's lambda0 = (1, 0, ..., 0) per joint).
        settings: Solver settings.
        regularizer: The running cost whose integral keeps the penalty row of (11) alive
            (default the paper's r(x) = x^T x, :class:`~uaplan.costs.StateSquared`).
        objective: What to minimize once the goal is reached inside the bounds: an
            :class:`~uaplan.objective.Objective`, a running cost or a list of them (default
            none: the first plan found, the paper's method).
        free_horizon: A :class:`~uaplan.horizon.FreeHorizon`: T becomes an unknown in
            [min, max], started at its ``initial`` (default the basis' horizon), the basis
            scaled with T (default none: T is the basis' horizon).
        origin: The free-horizon problem this one is the planned horizon of
            (:meth:`at_horizon`; it shares its fingerprint).
    """

    robot: Robot
    start: npt.ArrayLike
    goal: npt.ArrayLike | Goal
    basis: ControlBasis
    bounds: Sequence[Constraint] = ()
    initial: npt.ArrayLike | None = None
    settings: SolverSettings = field(default_factory=SolverSettings)
    regularizer: RunningCost = field(default_factory=StateSquared)
    objective: Objective | None = None  # (a running cost or a list of them is wrapped in one)
    free_horizon: FreeHorizon | None = None
    origin: "Problem | None" = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        if not isinstance(self.robot, Robot):
            raise ProblemError.of("robot", self.robot,
                                  "must be a uaplan.Robot, e.g. Robot.from_urdf(path, passive=[...])")
        if not isinstance(self.basis, ControlBasis):
            raise ProblemError.of("basis", self.basis, "must be a control basis such as "
                                                       "FourierBasis(harmonics=4, horizon=2.0)")
        if isinstance(self.settings, Mapping):
            unknown = sorted(set(self.settings) - set(SolverSettings.__dataclass_fields__))
            if unknown:
                raise ProblemError.of(f"settings.{unknown[0]}", self.settings[unknown[0]],
                                      f"unknown setting (valid: {', '.join(SolverSettings.__dataclass_fields__)})")
            try:
                self.settings = SolverSettings(**self.settings)
            except ProblemError as e:
                raise ProblemError.of(f"settings.{e.argument}", e.value, e.reason) from None
        if not isinstance(self.settings, SolverSettings):
            raise ProblemError.of("settings", self.settings, "must be a SolverSettings (or a mapping of its fields)")
        n = self.robot.state_dim
        self.start = self._state("start", self.start, n)
        if isinstance(self.goal, Goal):
            self.target = self.goal
            goal_robot = getattr(self.goal, "robot", self.robot)
            if goal_robot.state_dim != n or goal_robot.joint_names != self.robot.joint_names:
                raise ProblemError.of("goal", self.goal,
                                      f"is defined on another robot ({shorten(goal_robot)}, not {shorten(self.robot)})")
        else:
            self.goal = self._state("goal", self.goal, n)
            self.target = StateGoal(self.robot, self.goal)
        goal_state = self.target.nominal_state()
        if self.bounds is None:
            self.bounds = ()
        if isinstance(self.bounds, Constraint) or not isinstance(self.bounds, Sequence):
            raise ProblemError.of("bounds", self.bounds, "must be a list of constraints (such as Bound)")
        self.bounds = tuple(self.bounds)
        if len(self.bounds) > limits.BOUNDS:
            raise ProblemError.of("bounds", f"<{len(self.bounds)} bounds>", f"more than the limit of {limits.BOUNDS}")
        for i, b in enumerate(self.bounds):
            if not isinstance(b, Constraint):
                raise ProblemError.of(f"bounds[{i}]", b, "must be a constraint (such as Bound)")
            reason = b.check(n, self.robot.m)
            if reason is not None:
                raise ProblemError.of(f"bounds[{i}]", b, reason)
            if b.state_only:  # u and tau depend on lambda: held or not is the planner's to find
                self._check_inside(i, b, goal_state)
        if not isinstance(self.regularizer, RunningCost):
            raise ProblemError.of("regularizer", self.regularizer, "must be a running cost (such as StateSquared())")
        reason = self.regularizer.check(n, self.robot.m)
        if reason is not None:
            raise ProblemError.of("regularizer", self.regularizer, reason)
        if self.objective is not None and not isinstance(self.objective, Objective):
            self.objective = Objective(self.objective)
        if self.objective is not None:
            reason = self.objective.check(n, self.robot.m)
            if reason is not None:
                raise ProblemError.of("objective", self.objective, reason)
        if self.objective is not None and self.free_horizon is None and self.origin is None and \
                any(isinstance(cost, Duration) for cost in self.objective.costs):
            raise ProblemError.of("objective", self.objective, "a Duration needs a free horizon (free_horizon="
                                  "FreeHorizon(min, max)): with a fixed horizon it is a constant")
        if self.free_horizon is not None:
            if not isinstance(self.free_horizon, FreeHorizon):
                raise ProblemError.of("free_horizon", self.free_horizon,
                                      "must be a FreeHorizon(min, max, initial) or None")
            if not self.free_horizon.contains(self.initial_horizon):
                raise ProblemError.of("horizon", self.initial_horizon,
                                      f"the horizon the iteration starts from must be inside the free horizon's "
                                      f"[{self.free_horizon.min:g}, {self.free_horizon.max:g}] s")
        s = self.basis.parameter_size(self.robot.m)
        if s > limits.PARAMETERS:
            raise ProblemError.of("basis", self.basis, f"gives {s} control parameters, more than the limit of "
                                                       f"{limits.PARAMETERS}")
        functions = self.basis.n_functions
        if self.settings.automatic:  # the automatic grid sees every basis function
            start = discretization.automatic_steps(functions, self.settings.segments)
            if self.settings.steps < start:
                self.settings = self.settings.replace(steps=start, automatic=True)
        steps = self.settings.steps
        if steps < functions:
            raise ProblemError.of("settings.steps", steps, f"must be at least the {functions} basis functions of "
                                                           f"{shorten(self.basis)}: a coarser grid does not see "
                                                           "the control")
        table = steps * INTEGRATORS[self.settings.integrator].stages * functions
        if table > limits.GRID_TABLE:
            raise ProblemError.of("settings.steps", steps,
                                  f"with {functions} basis functions and the {self.settings.integrator} scheme needs "
                                  f"a table of {table} numbers, more than the limit of {limits.GRID_TABLE}")
        if self.initial is None:
            lam = np.tile(self.basis.constant(), self.robot.m)
        else:
            try:
                lam = np.array(self.initial, dtype=float).ravel()
            except (TypeError, ValueError):
                raise ProblemError.of("initial", self.initial, f"must be {s} numbers") from None
            if lam.shape != (s,):
                raise ProblemError.of(
                    "initial",
                    lam.tolist(),
                    f"must have {s} entries ({self.basis.n_functions} per active joint x {self.robot.m} "
                    f"active joint(s)), got {lam.size}",
                )
            if not np.all(np.isfinite(lam)):
                raise ProblemError.of("initial", self.initial, "must be finite numbers")
        lam.setflags(write=False)
        self.initial = lam
        self.system = ControlSystem(self.robot)
        settings = self.settings
        target = settings.penalty_target * settings.tolerance
        given = settings.beta is not None
        #: The sharpness of the penalty: the settings' beta, or one that fits the bounds.
        self.beta = float(settings.beta) if given else fitting_beta(self.bounds, target)
        #: What the summary says of beta (None: nothing to say).
        self.beta_note = beta_note(self.bounds, self.beta, target, given)
        self.penalty = Penalty(self.bounds, self.beta, n, self.robot.m)
        self.robot.check_inertia(self.start)

    def _check_inside(self, i: int, constraint: Constraint, goal_state: np.ndarray | None) -> None:
        """A state-only constraint must hold strictly at the start and at a goal state."""
        lower, upper = constraint.limits
        for which, x in (("start", self.start), ("goal", goal_state)):
            if x is None:
                continue
            values = np.asarray(constraint.values(np.asarray(x), None), dtype=np.float64).reshape(-1)
            for row, (label, value) in enumerate(zip(constraint.labels, values)):
                if not lower[row] < value < upper[row]:
                    raise ProblemError.of(
                        f"bounds[{i}]", {"state": label or getattr(constraint, "index", row),
                                         "lower": float(lower[row]), "upper": float(upper[row])},
                        f"the {which} value {label or getattr(constraint, 'index', row)} = {value:g} is not "
                        "strictly inside the bound")

    @staticmethod
    def _state(name: str, value, n: int) -> np.ndarray:
        try:
            x = np.array(value, dtype=float).ravel()
        except (TypeError, ValueError):
            x = np.zeros(0)
        if x.shape != (n,) or not np.all(np.isfinite(x)):
            raise ProblemError.of(name, value, f"must be {n} finite numbers (the state (q_a, dq_a, q_b, dq_b))")
        x.setflags(write=False)
        return x

    def fingerprint(self) -> str:
        """A SHA-256 of what the problem is - the robot's model (joints, passive mask, placements,
        inertias, friction, gravity), start, goal, basis and horizon (a free horizon's range),
        bounds - but not the solver settings, lambda0 or the horizon a free one starts from: a
        result file records it, and ``uaplan plot`` and ``play`` refuse a result whose
        fingerprint is not their task's.  A planned horizon (:meth:`at_horizon`) has its free
        problem's."""
        if self.origin is not None:
            return self.origin.fingerprint()
        import hashlib

        digest = hashlib.sha256()

        def add(*items) -> None:
            for item in items:
                if isinstance(item, str):
                    digest.update(item.encode("utf-8") + b"\0")
                else:
                    digest.update(np.ascontiguousarray(item, dtype=float).tobytes())

        tree = self.robot.tree
        for k, joint in enumerate(self.robot.joints):
            shortname = tree.shortnames[k]
            add(joint.name, joint.kind, "passive" if joint.passive else "active", shortname,
                tree.placements[k], [tree.masses[k]], tree.levers[k], tree.rotational_inertias[k],
                [tree.parents[k], self.robot.damping[joint.idx_v]])
            if "Unaligned" in shortname:  # the *Unaligned joints store their axis
                add(tree.axes[k])
        basis = self.basis if self.free_horizon is None else self.basis.with_horizon(1.0)
        add(self.robot.gravity, self.start, repr(self.target), repr(basis))
        if self.free_horizon is not None:
            add("free horizon", [self.free_horizon.min, self.free_horizon.max])
        if self.target.nominal_state() is not None:
            add(self.target.nominal_state())
        for b in self.bounds:
            add(*b.fingerprint_items())
        return digest.hexdigest()

    @property
    def horizon(self) -> float:
        """Time horizon T [s] (of a free horizon: the basis' reference horizon)."""
        return self.basis.horizon

    @property
    def initial_horizon(self) -> float:
        """The horizon the iteration starts from [s]: a free horizon's ``initial``, else T."""
        fh = self.free_horizon
        return self.basis.horizon if fh is None or fh.initial is None else fh.initial

    @property
    def plan_size(self) -> int:
        """The plan's unknowns: lambda, and T after it with a free horizon."""
        return self.parameter_size + (self.free_horizon is not None)

    @property
    def initial_plan(self) -> np.ndarray:
        """lambda0, and with a free horizon the horizon to start from after it."""
        if self.free_horizon is None:
            return np.array(self.initial, dtype=float)
        return np.append(np.asarray(self.initial, float), self.initial_horizon)

    def split_plan(self, plan: np.ndarray) -> tuple[np.ndarray, float]:
        """(lambda, T) of a plan vector (T the fixed horizon when it is not free)."""
        plan = np.asarray(plan, float)
        s = self.parameter_size
        return plan[:s], (float(plan[s]) if self.free_horizon is not None else self.horizon)

    def at_horizon(self, horizon: float) -> "Problem":
        """The problem with T fixed at ``horizon`` (the basis scaled to it; the fingerprint
        stays this one's), as the dense re-simulation, the plots and the playback need it; a
        fixed-horizon problem is itself."""
        if self.free_horizon is None:
            return self
        return replace(self, basis=self.basis.with_horizon(float(horizon)), free_horizon=None,
                       initial=self.initial, origin=self.origin or self)

    def starting_from(self, lam: np.ndarray, horizon: float | None = None) -> "Problem":
        """The same problem started from ``lam`` (and a free horizon from ``horizon``)."""
        fh = self.free_horizon
        if fh is None or horizon is None:
            return replace(self, initial=lam)
        return replace(self, initial=lam, free_horizon=replace(fh, initial=fh.clip(horizon)))

    @property
    def costs(self) -> tuple[RunningCost, ...]:
        """The running costs the end-point map integrates: the regularizer first
        (:data:`REGULARIZER`)."""
        return (self.regularizer,) + (() if self.objective is None else self.objective.costs)

    @property
    def parameter_size(self) -> int:
        """Length s of lambda."""
        return self.basis.parameter_size(self.robot.m)

    def end_point_map(self, steps: int | None = None, t_start: float = 0.0,
                      t_stop: float | None = None) -> EndPointMap:
        """The end-point map (7) of the regularized system (11) on ``steps`` steps, over
        [t_start, t_stop] (default the horizon: a multiple-shooting segment otherwise)."""
        return EndPointMap(
            self.system, self.basis, np.asarray(self.start), steps or self.settings.steps, self.penalty,
            INTEGRATORS[self.settings.integrator], self.settings.kernel, t_start, t_stop, self.costs,
        )

    def with_settings(self, **changes) -> "Problem":
        """The same problem with some solver settings changed."""
        return replace(self, settings=self.settings.replace(**changes), initial=self.initial)
