"""Feedback along a plan: time-varying LQR gains from the exact linearization of the system (5).

A plan is an open-loop control; around it the passive joints are mostly unstable.  The gains act
on the input the robot really has after partial feedback linearization: the active accelerations
u, from which the torque law (3) computes tau at the *measured* state.  Around the plan
(x_ref(t), u_ref(t)) the system (5) is dx' = A(t) dx + B(t) du with A = d(f + G u)/dx and B = G,
Pinocchio's exact derivatives (:mod:`uaplan.control_system`).  With the input held between
control ticks (a rate of 1 kHz by default) the exact discretization of that linearization over
a tick of length dt is the zero-order hold

    [Phi  Gamma]          ( [A  B]      )
    [ 0     I  ]  = expm  ( [0  0] * dt ),

and the gains come from the discrete Riccati recursion backwards from P_N = Q_f,

    K_k = (R + Gamma^T P Gamma)^-1 Gamma^T P Phi,   P <- Q + Phi^T P (Phi - Gamma K_k),

stable where the continuous sweep on the same horizon is stiff.  The law is
u = u_ref(t) + K(t) (x - x_ref(t)) with K = -K_k (the u = -K x convention negated), interpolated
linearly between the ticks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import limits, validation
from .errors import ProblemError

#: The state order of the gains: that of the result file, (q_a, dq_a, q_b, dq_b).
INPUT = "acceleration"


@dataclass(frozen=True)
class TrackingWeights:
    """The LQR weights: Q = diag(state) per tick, R = diag(control), Q_f = diag(final).

    Each is a number (the same for every entry) or one number per entry (2n for the state and the
    final state, m for the control); every entry positive (Q and Q_f may be 0 entry-wise, R not).
    """

    state: float | Sequence[float] = 10.0
    control: float | Sequence[float] = 0.01
    final: float | Sequence[float] = 1000.0

    def matrices(self, n: int, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Q, R, Q_f) for a state of length n and m controls."""
        return (np.diag(_entries("tracking.state", self.state, n, 0.0)),
                np.diag(_entries("tracking.control", self.control, m, validation.TINY)),
                np.diag(_entries("tracking.final", self.final, n, 0.0)))


def _entries(name: str, value, size: int, low: float) -> np.ndarray:
    values = np.atleast_1d(np.asarray(value, dtype=float)) if not isinstance(value, bool) else np.zeros(0)
    if values.ndim != 1 or values.size not in (1, size):
        raise ProblemError.of(name, value, f"must be a number or {size} numbers")
    for v in values:
        validation.number(name, float(v), low, limits.WEIGHT)
    return np.broadcast_to(values, (size,)).astype(float)


def zero_order_hold(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(Phi, Gamma): the exact discretization of dx' = A dx + B du with du held for dt."""
    from scipy.linalg import expm

    n, m = B.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n] = A
    block[:n, n:] = B
    E = expm(block * dt)
    return E[:n, :n], E[:n, n:]


def riccati(Phi: np.ndarray, Gamma: np.ndarray, Q: np.ndarray, R: np.ndarray, Q_final: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """The discrete Riccati recursion backwards over the ticks: (K (N, m, n) in the u = -K x
    convention, P_0 (n, n)); Phi (N, n, n), Gamma (N, n, m) the ticks' discretizations."""
    N = Phi.shape[0]
    m, n = Gamma.shape[2], Phi.shape[1]
    K = np.empty((N, m, n))
    P = np.array(Q_final, dtype=float)
    for k in range(N - 1, -1, -1):
        F, G = Phi[k], Gamma[k]
        PG = P @ G
        K[k] = np.linalg.solve(R + G.T @ PG, PG.T @ F)
        P = Q + F.T @ P @ (F - G @ K[k])
        P = 0.5 * (P + P.T)  # symmetric to rounding
    return K, P


@dataclass(frozen=True)
class Gains:
    """Time-varying feedback gains along a plan, on the ticks t (N,).

    The law: u = u(t) + K(t) (x - x(t)), everything interpolated linearly between the ticks; tau
    is the torque law (3) at the measured state (``input`` "acceleration").

    Attributes:
        t: Tick times (N,) [s], from 0 to the horizon.
        K: Gains (N, m, 2n), the state in the result file's order (q_a, dq_a, q_b, dq_b).
        x: Reference states (N, 2n).
        u: Reference accelerations (N, m).
        tau: Reference torques (N, m).
        input: "acceleration".
    """

    t: np.ndarray
    K: np.ndarray
    x: np.ndarray
    u: np.ndarray
    tau: np.ndarray
    input: str = INPUT

    def at(self, time: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K, x_ref, u_ref) at a time, interpolated linearly between the ticks."""
        t = self.t
        time = min(max(float(time), t[0]), t[-1])
        k = int(np.clip(np.searchsorted(t, time, side="right") - 1, 0, len(t) - 2))
        w = (time - t[k]) / (t[k + 1] - t[k])
        mix = lambda a: (1.0 - w) * a[k] + w * a[k + 1]  # noqa: E731
        return mix(self.K), mix(self.x), mix(self.u)

    def control(self, time: float, x: np.ndarray) -> np.ndarray:
        """The law's u at a time and a measured state."""
        K, x_ref, u_ref = self.at(time)
        return u_ref + K @ (np.asarray(x, float) - x_ref)

    def save(self, path) -> str:
        """Write GAINS.npz atomically (keys t, K, x, u, tau, input)."""
        from .outputs import write_atomically

        return write_atomically(path, lambda f: np.savez(f, t=self.t, K=self.K, x=self.x, u=self.u, tau=self.tau,
                                                         input=np.str_(self.input)))


def tracking_gains(problem, result, rate: float = 1000.0, weights: TrackingWeights | None = None) -> Gains:
    """Time-varying LQR gains along a plan (its lambda on ``problem``, at the horizon planned), on
    ticks at ``rate`` Hz, from the exact linearization of (5) and the zero-order hold.

    Args:
        problem: The problem the plan solves (a free horizon's: the result's own is used).
        result: A :class:`~uaplan.result.PlanResult` (or a result read back; its ``lam``).
        rate: Control rate [Hz]: the ticks are 1 / rate apart (the last one shortened to end at T).
        weights: The LQR weights (default :class:`TrackingWeights`()).
    """
    validation.number("rate", rate, 1.0, limits.CONTROL_RATE)
    weights = weights or TrackingWeights()
    lam = np.asarray(result.lam, float)
    horizon = float(result.t[-1])
    planned = problem.at_horizon(horizon)
    if lam.shape != (planned.parameter_size,):
        raise ProblemError.of("result.lam", lam.tolist(), f"must have {planned.parameter_size} entries")
    ticks = int(np.ceil(horizon * rate - 1e-9))
    if ticks + 1 > limits.GAIN_SAMPLES:
        raise ProblemError.of("rate", rate, f"gives {ticks + 1} ticks over {horizon:g} s, more than the limit of "
                                            f"{limits.GAIN_SAMPLES}")
    t = np.minimum(np.arange(ticks + 1) / rate, horizon)
    t[-1] = horizon
    x = _reference_states(planned, lam, t)
    u = planned.basis.controls(lam, t, planned.robot.m)
    system = planned.system
    n, m = system.state_dim, system.control_dim
    Phi, Gamma = np.empty((ticks, n, n)), np.empty((ticks, n, m))
    for k in range(ticks):
        _, A, B = system.dynamics_and_jacobians(x[k], u[k])
        Phi[k], Gamma[k] = zero_order_hold(A, B, t[k + 1] - t[k])
    Q, R, Qf = weights.matrices(n, m)
    K, _ = riccati(Phi, Gamma, Q, R, Qf)
    K = np.concatenate((-K, -K[-1:]))  # the last tick keeps the gain of the one before
    tau = np.array([system.torque(xk, uk) for xk, uk in zip(x, u)]).reshape(len(t), m)
    for a in (t, K, x, u, tau):
        a.setflags(write=False)
    return Gains(t, K, x, u, tau)


def _reference_states(problem, lam: np.ndarray, t: np.ndarray) -> np.ndarray:
    """x_ref at the ticks: the dense re-simulation's motion (DOP853 at 1e-11), interpolated
    linearly from its samples (at least 1000 per second)."""
    from .verification import verify

    check = verify(problem, lam)
    if not check.success:
        raise ProblemError.of("result", "the plan", f"cannot be tracked: its re-simulation failed ({check.message})")
    return np.array([np.interp(t, check.t, check.x[:, i]) for i in range(check.x.shape[1])]).T
