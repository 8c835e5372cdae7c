"""The end-point map (7) of the regularized system (11) and its Jacobian (18).

The extended state (x, x_pen, J_1, ..., J_k) follows

    x'     = f(x) + G(x) P(t) lambda,
    x_pen' = sum of smooth plus penalties (10) of the constraints (:mod:`uaplan.penalty`),
    J_c'   = L_c(x, u, tau)            the running costs (:mod:`uaplan.costs`),

integrated with a fixed-step explicit Runge-Kutta scheme (RK4 by default) over ``steps`` steps.
The Jacobian is the exact derivative of that *discrete* map: each stage
k_i = F(z + h sum_j a_ij k_j, u(t + c_i h)) is differentiated,
dk_i = A_i (dz + h sum_j a_ij dk_j) + B_i P(t + c_i h), so that it agrees with finite differences
of the map to rounding level.  The two scalar states do not feed back into x, so only dx/dlambda is
propagated; their gradients are accumulated along the way.

A free horizon (:mod:`uaplan.horizon`) is evaluated by time scaling t = T sigma: the basis is
scaled with T, so the stage controls are fixed in sigma and only the step h = T / steps changes;
the derivative by T is then one more sensitivity column whose direct part is that of every h in
the scheme, d(h a_ij k_j)/dT = h a_ij k_j / T (likewise for the step and the integrals).  Which cost is the regularizer
r(x) = x^T x of (11) and which (if any) an objective is the planner's to decide: the map only
integrates the integrands it is given, by default r(x) alone.
"""

from __future__ import annotations

import math
from typing import NamedTuple, Sequence

import numpy as np

from . import limits, validation
from .bases import ControlBasis
from .control_system import ControlSystem
from .costs import RunningCost, StateSquared
from .integrators import RK4, ButcherTableau
from .errors import ProblemError
from .kernel import bound_codes, cost_codes, select as select_kernel
from .penalty import Penalty


class Trajectory(NamedTuple):
    """One evaluation of the end-point map.

    Attributes:
        t: Time grid (steps + 1,) [s].
        x: States on the grid (steps + 1, 2n).
        u: Controls on the grid (steps + 1, m).
        penalty: x_pen(T), the integrated bound penalty of (10).
        costs: The integrals J_c(T) of the map's running costs, in their order (k,).
        jacobian: dx(T)/dlambda (2n, s), or None when not asked for; with the state
            sensitivity d(x(T))/d(x0, lambda) (2n, 2n + s); evaluated at a free horizon, one
            more column at the end, d/dT.
        penalty_gradient: dx_pen(T)/dlambda (s,) (or d/d(x0, lambda)), or None.
        cost_gradients: dJ_c(T)/dlambda (k, s) (or d/d(x0, lambda)), or None.
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    penalty: float
    costs: np.ndarray
    jacobian: np.ndarray | None = None
    penalty_gradient: np.ndarray | None = None
    cost_gradients: np.ndarray | None = None

    @property
    def final_state(self) -> np.ndarray:
        return self.x[-1]

    @property
    def finite(self) -> bool:
        ok = bool(np.all(np.isfinite(self.x[-1]))) and np.isfinite(self.penalty)
        if self.jacobian is not None:
            ok = ok and bool(np.all(np.isfinite(self.jacobian)))
        return ok


class EndPointMap:
    """lambda -> (x(T), x_pen(T), J(T)) by explicit Runge-Kutta, with its exact discrete Jacobian.

    Over a part [t_start, t_stop] of the horizon, and with the initial state as a further
    argument, it is one segment of a multiple-shooting map (:mod:`uaplan.shooting`).

    Args:
        system: The control system (5).
        basis: Control basis defining P(t).
        x0: Initial state (2n,) (a call may give another).
        steps: Number of steps on [t_start, t_stop].
        penalty: Bound penalty of (10) (may hold no constraint).
        integrator: The Runge-Kutta scheme (default RK4).
        kernel: ``auto`` (the compiled kernel when built), ``python`` (the reference loop below)
            or ``compiled``.
        t_start: Start of the integrated interval [s] (default 0).
        t_stop: Its end [s] (default the horizon T).
        costs: The running costs to integrate beside x (default: r(x) = x^T x of (11)).
    """

    def __init__(
        self,
        system: ControlSystem,
        basis: ControlBasis,
        x0: np.ndarray,
        steps: int,
        penalty: Penalty,
        integrator: ButcherTableau = RK4,
        kernel: str = "auto",
        t_start: float = 0.0,
        t_stop: float | None = None,
        costs: Sequence[RunningCost] = (StateSquared(),),
    ):
        validation.integer("steps", steps, 1, limits.STEPS)
        self.system = system
        self.basis = basis
        self.penalty = penalty
        self.costs = tuple(costs)
        for i, cost in enumerate(self.costs):
            if not isinstance(cost, RunningCost):
                raise ProblemError.of(f"costs[{i}]", cost, "must be a uaplan RunningCost (such as StateSquared())")
        #: Whether the torques tau(x, u) are needed at the stages (by a constraint or a cost).
        self.needs_torque = penalty.needs_torque or any(c.needs_torque for c in self.costs)
        self.integrator = integrator
        self.x0 = np.array(x0, dtype=float)
        self.x0.setflags(write=False)
        self.steps = int(steps)
        self.horizon = basis.horizon
        t_stop = self.horizon if t_stop is None else float(t_stop)
        if not 0.0 <= t_start < t_stop <= self.horizon * (1 + 1e-12):
            raise ValueError(f"need 0 <= t_start < t_stop <= T = {self.horizon}, got [{t_start}, {t_stop}]")
        self.h = (t_stop - t_start) / self.steps
        self.m = system.control_dim
        self.n = system.state_dim
        self.parameter_size = basis.parameter_size(self.m)
        self.t = np.linspace(t_start, t_stop, self.steps + 1)
        # phi at every stage time t_k + c_i h, and at the grid points for the reported controls.
        stage_times = self.t[:-1, None] + self.h * integrator.c[None, :]
        self._phi = basis.values(stage_times)  # (steps, stages, k)
        self._phi_grid = basis.values(self.t)
        self._weights = [float(w) for w in integrator.b]
        self._compiled = select_kernel(system.robot, kernel)
        bound_spec, cost_spec = bound_codes(penalty.constraints), cost_codes(self.costs)
        if self._compiled is not None and (bound_spec is None or cost_spec is None):  # a member the kernel lacks
            if kernel == "compiled":
                missing = [type(c).__name__ for c in penalty.constraints if bound_codes([c]) is None]
                missing += [type(c).__name__ for c in self.costs if cost_codes([c]) is None]
                raise ProblemError.of("settings.kernel", kernel, f"the compiled kernel has no "
                                      f"{', '.join(sorted(set(missing)))}: use kernel auto or python")
            self._compiled = None
        self.kernel = "python" if self._compiled is None else "compiled"
        if self._compiled is not None and bound_spec is not None and cost_spec is not None:
            # the compiled kernel's constant arguments, converted once
            stages = integrator.stages
            self._compiled_args = (
                self._phi.reshape(self.steps * stages, basis.n_functions),
                np.ascontiguousarray(integrator.a), np.asarray(integrator.b), self.h,
                *bound_spec, penalty.lower, penalty.upper, penalty.beta, *cost_spec,
            )

    def controls(self, lam: np.ndarray) -> np.ndarray:
        """u at every stage time (steps, stages, m)."""
        return self._phi @ self._coefficients(lam).T

    def _coefficients(self, lam: np.ndarray) -> np.ndarray:
        """lambda as one row of basis coefficients per control."""
        return np.asarray(lam, float).reshape(self.m, self.basis.n_functions)

    def __call__(self, lam: np.ndarray, jacobian: bool = False, x0: np.ndarray | None = None,
                 state_sensitivity: bool = False, horizon: float | None = None) -> Trajectory:
        """Integrate the regularized system (11) for parameters lambda.

        Args:
            lam: Control parameters (s,).
            jacobian: Also integrate the variational equations (Eq. (18)).
            x0: Initial state (2n,) instead of the map's own.
            state_sensitivity: The derivatives also with respect to x0: the Jacobian is then
                (2n, 2n + s), d/dx0 first, and the penalty and regularization gradients (2n + s,).
            horizon: Evaluate at this horizon T instead of the basis' (the basis scaled with T,
                so u(t) = P(t T0 / T) lambda): the derivatives then end with the column d/dT.
        """
        lam = np.asarray(lam, float)
        if lam.shape != (self.parameter_size,):
            raise ValueError(f"lambda must have length {self.parameter_size}, got shape {lam.shape}")
        x0 = self.x0 if x0 is None else np.asarray(x0, float)
        if x0.shape != (self.n,):
            raise ValueError(f"x0 must have length {self.n}, got shape {x0.shape}")
        lead = self.n if (jacobian and state_sensitivity) else 0
        scale = 1.0
        if horizon is not None:
            horizon = float(horizon)
            if not (math.isfinite(horizon) and horizon > 0):
                raise ValueError(f"the horizon must be a positive number, got {horizon}")
            scale = horizon / self.horizon
        if self._compiled is not None:
            return self._integrate_compiled(lam, jacobian, x0, lead, scale, horizon)
        return self._integrate(lam, jacobian, x0, lead, scale, horizon)

    def _integrate_compiled(self, lam: np.ndarray, jacobian: bool, x0: np.ndarray, lead: int, scale: float,
                            horizon: float | None) -> Trajectory:
        U = self.controls(lam).reshape(self.steps * self.integrator.stages, self.m)
        phi, a, b, h, *members = self._compiled_args
        rate = 0.0 if horizon is None else 1.0 / horizon
        X, S, pen, costs, dpen, dcosts = self._compiled.integrate(U, phi, a, b, h * scale, x0, *members, jacobian,
                                                                  lead > 0, rate)
        u = self._phi_grid @ self._coefficients(lam).T
        return Trajectory(self.t * scale, X, u, float(pen), costs, S, dpen, dcosts)

    # ----------------------------------------------------------------------------------------
    def _integrate(self, lam: np.ndarray, jacobian: bool, x0: np.ndarray, lead: int, scale: float = 1.0,
                   horizon: float | None = None) -> Trajectory:
        h, n = self.h * scale, self.n
        free = jacobian and horizon is not None
        rate = 1.0 / horizon if (free and horizon is not None) else 0.0  # d h / dT = h / T
        # columns: d/dx0 (lead of them), then d/dlambda, then d/dT with a free horizon
        s = lead + self.parameter_size + int(free)
        m, nf = self.m, self.basis.n_functions
        ps = slice(lead, lead + m * nf)  # the d/dlambda columns
        system, penalty, costs, needs_torque = self.system, self.penalty, self.costs, self.needs_torque
        # (stage, weight, [(j, h a_ij)]) with the step size folded in once
        couplings = self.integrator.couplings()
        scheme = [(i, w, [(j, h * a) for j, a in c]) for i, (w, c) in enumerate(zip(self._weights, couplings))]
        U = self.controls(lam)
        phi = self._phi
        X = np.empty((self.steps + 1, n))
        X[0] = x = x0
        S = np.zeros((n, s if jacobian else 0))  # dx/d(x0, lambda)
        if jacobian and lead:
            S[:, :lead] = np.eye(n)
        pen = 0.0
        value = np.zeros(len(costs))
        dpen = np.zeros(s)
        dcost = np.zeros((len(costs), s))
        with np.errstate(all="ignore"):
            for k in range(self.steps):
                ks: list[np.ndarray] = []
                dks: list[np.ndarray] = []
                dx_sum = np.zeros(n)
                dS_sum = np.zeros(S.shape)
                Uk, phik = U[k], phi[k]
                for i, w, coupling in scheme:
                    xs, Ss = x, S
                    if jacobian:
                        for j, ha in coupling:
                            xs = xs + ha * ks[j]
                            Ss = Ss + ha * dks[j]
                        if free and coupling:  # (Ss is a new array here)
                            Ss[:, -1] += rate * (xs - x)  # the direct part of d(h a_ij k_j)/dT
                        torque = (None, None, None)
                        if w and needs_torque:  # the torques' Jacobians in the same pass
                            ki, A, B, *torque = system.dynamics_jacobians_and_torque(xs, Uk[i])
                        else:
                            ki, A, B = system.dynamics_and_jacobians(xs, Uk[i])
                        # B P(t): column block c of P(t) is e_c phi(t)^T.
                        dki = A @ Ss
                        dki[:, ps] += (B[:, :, None] * phik[i][None, None, :]).reshape(n, m * nf)
                        dks.append(dki)
                        if w:
                            dS_sum += w * dki
                            for c, cost in enumerate(costs):
                                cv, gx, gu = cost.value_and_gradient(xs, Uk[i], *torque)
                                value[c] += w * cv
                                dcost[c] += w * (gx @ Ss)
                                if np.any(gu):
                                    dcost[c, ps] += w * (gu[:, None] * phik[i][None, :]).ravel()
                            if penalty:
                                pv, gx, gu = penalty.value_and_gradient(xs, Uk[i], *torque)
                                pen += w * pv
                                # du/dlambda = P(t): control c's block is phi(t)^T
                                dpen += w * (gx @ Ss)
                                dpen[ps] += w * (gu[:, None] * phik[i][None, :]).ravel()
                    else:
                        for j, ha in coupling:
                            xs = xs + ha * ks[j]
                        tau = None
                        if w and needs_torque:
                            ki, tau = system.dynamics_and_torque(xs, Uk[i])
                        else:
                            ki = system.dynamics(xs, Uk[i])
                        if w and penalty:
                            pen += w * penalty.value(xs, Uk[i], tau)
                        if w:
                            for c, cost in enumerate(costs):
                                value[c] += w * cost.value(xs, Uk[i], tau)
                    ks.append(ki)
                    if w:
                        dx_sum += w * ki
                x = x + h * dx_sum
                X[k + 1] = x
                if jacobian:
                    S = S + h * dS_sum
                    if free:
                        S[:, -1] += rate * h * dx_sum
                if not np.all(np.isfinite(x)):
                    X[k + 2:] = np.nan
                    break
        u = self._phi_grid @ self._coefficients(lam).T
        t = self.t * scale
        if not jacobian:
            return Trajectory(t, X, u, float(h * pen), h * value)
        if free:  # the integrals' own h
            dpen[-1] += rate * pen
            dcost[:, -1] += rate * value
        return Trajectory(t, X, u, float(h * pen), h * value, S, h * dpen, h * dcost)
