"""The end-point map (7) of the regularized system (11) and its Jacobian (18).

The extended state (x, x_pen, x_reg) follows

    x'     = f(x) + G(x) P(t) lambda,
    x_pen' = sum of smooth plus penalties (10),
    x_reg' = r(x) = x^T x                  (11),

integrated with fixed-step RK4 over ``steps`` steps.  The Jacobian is the exact derivative of that
*discrete* map: each RK4 stage k_i = F(z + c_i h k_{i-1}, u_i) is differentiated,
dk_i = A_i (dz + c_i h dk_{i-1}) + B_i P(t_i), so that it agrees with finite differences of the map
to rounding level.  The two scalar states do not feed back into x, so only dx/dlambda is
propagated; their gradients are accumulated along the way.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .basis import ControlBasis
from .constraints import Penalty
from .control_system import ControlSystem

_RK4_WEIGHTS = (1.0, 2.0, 2.0, 1.0)


class Trajectory(NamedTuple):
    """One evaluation of the end-point map.

    Attributes:
        t: Time grid (steps + 1,) [s].
        x: States on the grid (steps + 1, 2n).
        u: Controls on the grid (steps + 1, m).
        penalty: x_pen(T), the integrated bound penalty of (10).
        regularization: x_reg(T), the integral of r(x) in (11).
        jacobian: dx(T)/dlambda (2n, s), or None when not asked for.
        penalty_gradient: dx_pen(T)/dlambda (s,), or None.
        regularization_gradient: dx_reg(T)/dlambda (s,), or None.
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    penalty: float
    regularization: float
    jacobian: np.ndarray | None = None
    penalty_gradient: np.ndarray | None = None
    regularization_gradient: np.ndarray | None = None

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
    """lambda -> (x(T), x_pen(T), x_reg(T)) by RK4, with its exact discrete Jacobian.

    Args:
        system: The control system (5).
        basis: Control basis defining P(t).
        x0: Initial state (2n,).
        steps: Number of RK4 steps on [0, T].
        penalty: Bound penalty of (10) (may hold no bound).
    """

    def __init__(
        self,
        system: ControlSystem,
        basis: ControlBasis,
        x0: np.ndarray,
        steps: int,
        penalty: Penalty,
    ):
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
            raise ValueError(f"steps must be a positive integer, got {steps!r}")
        self.system = system
        self.basis = basis
        self.penalty = penalty
        self.x0 = np.array(x0, dtype=float)
        self.x0.setflags(write=False)
        self.steps = int(steps)
        self.horizon = basis.horizon
        self.h = self.horizon / self.steps
        self.m = system.control_dim
        self.n = system.state_dim
        self.parameter_size = basis.parameter_size(self.m)
        self.t = np.linspace(0.0, self.horizon, self.steps + 1)
        # phi at every half step: RK4 stages use t_k, t_k + h/2 and t_k + h.
        self._phi = basis.values(np.linspace(0.0, self.horizon, 2 * self.steps + 1))

    def controls(self, lam: np.ndarray) -> np.ndarray:
        """u at every half step (2 steps + 1, m)."""
        coefficients = np.asarray(lam, float).reshape(self.m, self.basis.n_functions)
        return self._phi @ coefficients.T

    def __call__(self, lam: np.ndarray, jacobian: bool = False) -> Trajectory:
        """Integrate the regularized system (11) for parameters lambda.

        Args:
            lam: Control parameters (s,).
            jacobian: Also integrate the variational equations (Eq. (18)).
        """
        lam = np.asarray(lam, float)
        if lam.shape != (self.parameter_size,):
            raise ValueError(f"lambda must have length {self.parameter_size}, got shape {lam.shape}")
        if jacobian:
            return self._with_jacobian(lam)
        return self._forward(lam)

    def gram_matrix(self, lam: np.ndarray) -> np.ndarray:
        """The Gram matrix (9) of the finite representation, J J^T with J = dx(T)/dlambda (18).

        lambda is regular (the end point can be moved in every direction) iff it has full rank 2n.
        """
        J = self(lam, jacobian=True).jacobian
        return J @ J.T

    # ----------------------------------------------------------------------------------------
    def _forward(self, lam: np.ndarray) -> Trajectory:
        h, dynamics, penalty = self.h, self.system.dynamics, self.penalty
        U = self.controls(lam)
        X = np.empty((self.steps + 1, self.n))
        X[0] = x = self.x0
        pen = reg = 0.0
        with np.errstate(all="ignore"):
            for k in range(self.steps):
                u0, u1, u2 = U[2 * k], U[2 * k + 1], U[2 * k + 2]
                k1 = dynamics(x, u0)
                xs2 = x + 0.5 * h * k1
                k2 = dynamics(xs2, u1)
                xs3 = x + 0.5 * h * k2
                k3 = dynamics(xs3, u1)
                xs4 = x + h * k3
                k4 = dynamics(xs4, u2)
                if penalty:
                    pen += h / 6.0 * (
                        penalty.value(x) + 2 * penalty.value(xs2) + 2 * penalty.value(xs3) + penalty.value(xs4)
                    )
                reg += h / 6.0 * (x @ x + 2 * (xs2 @ xs2) + 2 * (xs3 @ xs3) + xs4 @ xs4)
                x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
                X[k + 1] = x
                if not np.all(np.isfinite(x)):
                    X[k + 2:] = np.nan
                    break
        return Trajectory(self.t, X, U[::2], float(pen), float(reg))

    def _with_jacobian(self, lam: np.ndarray) -> Trajectory:
        h, n, s = self.h, self.n, self.parameter_size
        m, nf = self.m, self.basis.n_functions
        step = self.system.dynamics_and_jacobians
        penalty = self.penalty
        U = self.controls(lam)
        phi = self._phi
        X = np.empty((self.steps + 1, n))
        X[0] = x = self.x0
        S = np.zeros((n, s))  # dx/dlambda
        pen = reg = 0.0
        dpen = np.zeros(s)
        dreg = np.zeros(s)
        stage_offsets = (0.0, 0.5 * h, 0.5 * h, h)
        with np.errstate(all="ignore"):
            for k in range(self.steps):
                half = (2 * k, 2 * k + 1, 2 * k + 1, 2 * k + 2)
                dx_sum = np.zeros(n)
                dS_sum = np.zeros((n, s))
                k_prev = None
                dk_prev = None
                for i in range(4):
                    if i == 0:
                        xs, Ss = x, S
                    else:
                        c = stage_offsets[i]
                        xs = x + c * k_prev
                        Ss = S + c * dk_prev
                    j = half[i]
                    ki, A, B = step(xs, U[j])
                    # B P(t): column block c of P(t) is e_c phi(t)^T.
                    BP = (B[:, :, None] * phi[j][None, None, :]).reshape(n, m * nf)
                    dki = A @ Ss + BP
                    w = _RK4_WEIGHTS[i]
                    if penalty:
                        pv, pg = penalty.value_and_gradient(xs)
                        pen += w * pv
                        dpen += w * (pg @ Ss)
                    reg += w * (xs @ xs)
                    dreg += w * 2.0 * (xs @ Ss)
                    dx_sum += w * ki
                    dS_sum += w * dki
                    k_prev, dk_prev = ki, dki
                x = x + (h / 6.0) * dx_sum
                S = S + (h / 6.0) * dS_sum
                X[k + 1] = x
                if not np.all(np.isfinite(x)):
                    X[k + 2:] = np.nan
                    break
        c = h / 6.0
        return Trajectory(self.t, X, U[::2], float(c * pen), float(c * reg), S, c * dpen, c * dreg)
