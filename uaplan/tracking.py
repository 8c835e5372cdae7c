"""Feedback along a plan: time-varying LQR gains from the exact linearization of the dynamics.

A plan is an open-loop control; around it the passive joints are mostly unstable.  The gains act
on the actuator torques tau directly (``input: torque``, the default) or on the active
accelerations u, from which the nominal torque law (3) computes tau at the measured state
(``input: acceleration``).  Torques are what a robot holds between control ticks, and the
torque law's output changes with the state within a tick; gains on tau are designed for exactly
that sampled system, and track best: on the acrobot swing-up with no model error at all, the
1 kHz hold alone leaves 0.34 at the end with gains on u and 0.0008 with gains on tau, and under
mass, friction and start errors 2 to 5 times less (benchmarks/README.md).

Around the plan (x_ref(t), tau_ref(t)) the full dynamics x' = (v, ABA(q, v, tau - D v)) are
linearized by Pinocchio's ABA derivatives (the friction's -M^-1 D added: ABA ignores
``model.damping``); for u the system (5) by :mod:`uaplan.control_system`.  With the input held
over a tick of length dt the exact discretization of that linearization is the zero-order hold

    [Phi  Gamma]          ( [A  B]      )
    [ 0     I  ]  = expm  ( [0  0] * dt ),

and the gains come from the discrete Riccati recursion backwards from P_N = Q_f,

    K_k = (R + Gamma^T P Gamma)^-1 Gamma^T P Phi,   P <- Q + Phi^T P (Phi - Gamma K_k),

stable where the continuous sweep on the same horizon is stiff.  The reference input of tick k
is the plan's input averaged over the tick (Simpson's rule: the best constant input to second
order).  The law is input = input_ref(t) + K(t) (x - x_ref(t)), K = -K_k (the u = -K x
convention negated), linear between the ticks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import limits, validation
from .errors import ProblemError

#: What the gains act on, the default first.
INPUTS = ("torque", "acceleration")
INPUT = INPUTS[0]


@dataclass(frozen=True)
class TrackingWeights:
    """The LQR weights: Q = diag(state) per tick, R = diag(control), Q_f = diag(final).

    Each is a number (the same for every entry) or one number per entry (2n for the state and the
    final state, m for the control); every entry positive (Q and Q_f may be 0 entry-wise, R not).
    The defaults weigh the end 1e5 times a tick's state error: of the weights measured on the
    swing-ups (benchmarks/README.md), they track best; the naive Q = 10, R = 0.01, Q_f = 1000
    leaves 2 to 3 times the terminal error.
    """

    state: float | Sequence[float] = 10.0
    control: float | Sequence[float] = 0.001
    final: float | Sequence[float] = 1e6

    def matrices(self, n: int, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Q, R, Q_f) for a state of length n and m controls."""
        return (np.diag(_entries("tracking.state", self.state, n, 0.0)),
                np.diag(_entries("tracking.control", self.control, m, validation.TINY)),
                np.diag(_entries("tracking.final", self.final, n, 0.0)))


@dataclass(frozen=True)
class TrackingSettings:
    """The task file's ``tracking`` section: the weights, the control rate [Hz] and the input."""

    weights: TrackingWeights = TrackingWeights()
    rate: float = 1000.0
    input: str = INPUT

    def __post_init__(self):
        validation.number("tracking.rate", self.rate, 1.0, limits.CONTROL_RATE)
        if self.input not in INPUTS:
            raise ProblemError.of("tracking.input", self.input, f"must be one of {', '.join(INPUTS)}")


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

    The law: input = input_ref(t) + K(t) (x - x(t)), everything interpolated linearly between
    the ticks; the input is the actuator torques (``input`` "torque") or the active accelerations,
    turned into torques by the law (3) at the measured state (``input`` "acceleration").

    Attributes:
        t: Tick times (N,) [s], from 0 to the horizon, 1 / rate apart.
        K: Gains (N, m, 2n), the state in the result file's order (q_a, dq_a, q_b, dq_b).
        x: Reference states at the ticks (N, 2n).
        u: Reference accelerations (N, m): the plan's, averaged over the tick that starts there.
        tau: Reference torques (N, m): likewise.
        input: "torque" or "acceleration".
    """

    t: np.ndarray
    K: np.ndarray
    x: np.ndarray
    u: np.ndarray
    tau: np.ndarray
    input: str = INPUT

    def at(self, time: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K, x_ref, input_ref) at a time, interpolated linearly between the ticks."""
        t = self.t
        time = min(max(float(time), t[0]), t[-1])
        k = int(np.clip(np.searchsorted(t, time, side="right") - 1, 0, len(t) - 2))
        w = (time - t[k]) / (t[k + 1] - t[k])
        mix = lambda a: (1.0 - w) * a[k] + w * a[k + 1]  # noqa: E731
        return mix(self.K), mix(self.x), mix(self.tau if self.input == "torque" else self.u)

    def control(self, time: float, x: np.ndarray) -> np.ndarray:
        """The law's input (u or tau, as ``input`` says) at a time and a measured state."""
        K, x_ref, reference = self.at(time)
        return reference + K @ (np.asarray(x, float) - x_ref)

    def save(self, path) -> str:
        """Write GAINS.npz atomically (keys t, K, x, u, tau, input)."""
        from .outputs import write_atomically

        return write_atomically(path, lambda f: np.savez(f, t=self.t, K=self.K, x=self.x, u=self.u, tau=self.tau,
                                                         input=np.str_(self.input)))


def torque_linearization(robot, x: np.ndarray, tau_active: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of the full dynamics x' = (v, ABA(q, v, tau - D v)) in the planning layout, B by the
    actuator torques: Pinocchio's ABA derivatives, the friction's -M^-1 D added to d/dv."""
    import pinocchio as pin

    r = robot
    theta, v = r.split(x)
    q = r.configuration(theta)
    tau = np.zeros(r.nv)
    tau[r.idx_a] = tau_active
    model, data = r.model, r.data
    pin.computeABADerivatives(model, data, q, v, tau - r.damping * v)
    Minv = np.array(data.Minv)
    Minv = np.triu(Minv) + np.triu(Minv, 1).T  # Pinocchio fills the upper triangle
    ddq_dq, ddq_dv = np.array(data.ddq_dq), np.array(data.ddq_dv) - Minv * r.damping[None, :]
    n = r.state_dim
    A, B = np.zeros((n, n)), np.zeros((n, r.m))
    A[np.ix_(r.pos_in_x, r.vel_in_x)] = np.eye(r.nv)
    A[np.ix_(r.vel_in_x, r.pos_in_x)] = ddq_dq
    A[np.ix_(r.vel_in_x, r.vel_in_x)] = ddq_dv
    B[r.vel_in_x, :] = Minv[:, r.idx_a]
    return A, B


def tracking_gains(problem, result, rate: float = 1000.0, weights: TrackingWeights | None = None,
                   input: str = INPUT) -> Gains:
    """Time-varying LQR gains along a plan (its lambda on ``problem``, at the horizon planned), on
    ticks at ``rate`` Hz, from the exact linearization of (5) and the zero-order hold.

    Args:
        problem: The problem the plan solves (a free horizon's: the result's own is used).
        result: A :class:`~uaplan.result.PlanResult` (or a result read back; its ``lam``).
        rate: Control rate [Hz]: the ticks are 1 / rate apart (the last one shortened to end at T).
        weights: The LQR weights (default :class:`TrackingWeights`()).
        input: What the gains act on: ``torque`` (the default) or ``acceleration``.
    """
    validation.number("rate", rate, 1.0, limits.CONTROL_RATE)
    if input not in INPUTS:
        raise ProblemError.of("input", input, f"must be one of {', '.join(INPUTS)}")
    weights = weights or TrackingWeights()
    lam = np.asarray(result.lam, float)
    horizon = float(result.t[-1])
    planned = problem.at_horizon(horizon)
    if lam.shape != (planned.parameter_size,):
        raise ProblemError.of("result.lam", lam.tolist(), f"must have {planned.parameter_size} entries")
    t = tick_times(horizon, rate)
    ticks = len(t) - 1
    system = planned.system
    n, m = system.state_dim, system.control_dim
    mid = 0.5 * (t[:-1] + t[1:])
    x_all = reference_states(planned, lam, np.concatenate((t, mid)))
    x, x_mid = x_all[: len(t)], x_all[len(t):]
    u = planned.basis.controls(lam, t, m)
    tau = np.array([system.torque(xk, uk) for xk, uk in zip(x, u)]).reshape(len(t), m)
    # what a controller holds over tick k: the tick's average (Simpson), the best constant input
    u_mid = planned.basis.controls(lam, mid, m)
    tau_mid = np.array([system.torque(xk, uk) for xk, uk in zip(x_mid, u_mid)]).reshape(ticks, m)
    u, tau = tick_average(u, u_mid), tick_average(tau, tau_mid)
    Phi, Gamma = np.empty((ticks, n, n)), np.empty((ticks, n, m))
    for k in range(ticks):
        if input == "torque":
            A, B = torque_linearization(planned.robot, x[k], tau[k])
        else:
            _, A, B = system.dynamics_and_jacobians(x[k], u[k])
        Phi[k], Gamma[k] = zero_order_hold(A, B, t[k + 1] - t[k])
    Q, R, Qf = weights.matrices(n, m)
    K, _ = riccati(Phi, Gamma, Q, R, Qf)
    K = np.concatenate((-K, -K[-1:]))  # the last tick keeps the gain of the one before
    for a in (t, K, x, u, tau):
        a.setflags(write=False)
    return Gains(t, K, x, u, tau, input)


def tick_times(horizon: float, rate: float) -> np.ndarray:
    """The control ticks 1 / rate apart over [0, horizon], the last one at the horizon."""
    validation.number("rate", rate, 1.0, limits.CONTROL_RATE)
    count = int(np.ceil(horizon * rate - 1e-9)) + 1
    if count > limits.GAIN_SAMPLES:
        raise ProblemError.of("rate", rate, f"gives {count} samples over {horizon:g} s, more than the limit of "
                                            f"{limits.GAIN_SAMPLES}")
    t = np.minimum(np.arange(count) / rate, horizon)
    t[-1] = horizon
    return t


def tick_average(at_ticks: np.ndarray, at_middles: np.ndarray) -> np.ndarray:
    """What to hold over each tick: the average over it by Simpson's rule from the values at the
    ticks (N, ...) and at the ticks' middles (N - 1, ...), the best constant to second order; the
    last tick keeps its own value."""
    held = np.array(at_ticks, dtype=float)
    held[:-1] = (at_ticks[:-1] + 4.0 * at_middles + at_ticks[1:]) / 6.0
    return held


def reference_states(problem, lam: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The plan's states at times t: the dense re-simulation's motion (DOP853 at 1e-11),
    interpolated linearly from its samples (at least 1000 per second)."""
    from .verification import verify

    check = verify(problem, lam)
    if not check.success:
        raise ProblemError.of("result", "the plan", f"has no motion to follow: its re-simulation failed "
                                                    f"({check.message})")
    return np.array([np.interp(t, check.t, check.x[:, i]) for i in range(check.x.shape[1])]).T


def load_gains(path, problem) -> Gains:
    """Read a gains file written by :meth:`Gains.save` for ``problem``, everything checked
    (sizes before data, shapes against the problem's state and controls, finite values)."""
    from .errors import ResultFileError
    from .result import _read_members

    path = str(path)
    try:
        arrays = _read_members(path)
    except (OSError, ValueError, EOFError) as e:
        raise ResultFileError(path, f"is not a uaplan gains file ({e})") from None
    except Exception as e:  # a damaged archive: zipfile's BadZipFile and the like
        raise ResultFileError(path, f"is not a uaplan gains file ({type(e).__name__})") from None
    missing = sorted({"t", "K", "x", "u", "tau", "input"} - set(arrays))
    if missing:
        raise ResultFileError(path, f"has no {', '.join(missing)}: not a uaplan gains file")
    n, m = problem.robot.state_dim, problem.robot.m
    t, K, x, u, tau = (np.asarray(arrays[k]) for k in ("t", "K", "x", "u", "tau"))
    N = t.shape[0] if t.ndim == 1 else -1
    shapes = {"t": (t, (N,)), "K": (K, (N, m, n)), "x": (x, (N, n)), "u": (u, (N, m)), "tau": (tau, (N, m))}
    for key, (a, shape) in shapes.items():
        if N < 2 or a.shape != shape or a.dtype.kind != "f" or not np.all(np.isfinite(a)):
            raise ResultFileError(path, f"{key} must be finite numbers of shape {shape} for this task "
                                        f"(N ticks >= 2, m = {m}, 2n = {n}), got {a.shape}")
    if not np.all(np.diff(t) > 0):
        raise ResultFileError(path, "t must increase")
    if str(arrays["input"]) not in INPUTS:
        raise ResultFileError(path, f"input must be one of {', '.join(INPUTS)}, got {str(arrays['input'])[:40]!r}")
    return Gains(t, K, x, u, tau, str(arrays["input"]))
