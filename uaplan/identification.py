"""Identification: the link masses and the joint friction of the real robot from one logged run.

Feedback alone cannot make up for a wrong model on a passive joint: friction that is 10% off on
the acrobot's shoulder pushes the swing-up 0.2-0.8 away from upright at the end however stiff the
LQR (benchmarks/README.md), while the same robot follows a plan made for its true model to 1e-3.
A robot's model is never known to 10%, but one run tells it: the dynamics are linear in each
body's inertia scale and in each joint's friction coefficient,

    tau = ID(q, v, a) + sum_i (s_i - 1) Y_i(q, v, a) + (c - c_model) * v,

with ID the model's inverse dynamics (Pinocchio's RNEA plus its friction), Y_i body i's part of
it (Pinocchio's joint torque regressor times the body's dynamic parameters: scaling a body's mass
and rotational inertia together scales its whole spatial inertia), s_i its scale and c the
viscous coefficients.  Every sample of a run - every passive joint's row as well, where tau = 0 -
is one equation, and the least-squares fit over the run gives s and c with their standard
errors.  The torques are held between the samples (the control ticks), so the acceleration over a
tick is its velocity change over its length and the regressor is taken at the tick's middle,
exact to second order in the tick.

The workflow this serves (``uaplan identify``): run the plan on the robot with its gains, log
t, q, dq and tau (the columns of ``uaplan export``), identify, write the task with the
identified ``robot.mass_scale`` and ``robot.friction``, plan again and run again.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from . import limits
from .errors import ProblemError


@dataclass(frozen=True)
class Identification:
    """A fit of the body scales and the friction coefficients to a run.

    Attributes:
        joints: The joint names, in model order: body i is the one joint i moves.
        mass_scale: Each body's mass and inertia factor against the model (its current one).
        friction: Each joint's viscous coefficient [N s/m or N m s/rad].
        mass_scale_error: Standard errors of ``mass_scale`` (inf: the run does not excite it,
            and it keeps the model's value).
        friction_error: Standard errors of ``friction`` (likewise).
        residual: RMS of the torque residual after the fit [N or N m].
        samples: The ticks used.
    """

    joints: tuple[str, ...]
    mass_scale: np.ndarray
    friction: np.ndarray
    mass_scale_error: np.ndarray
    friction_error: np.ndarray
    residual: float
    samples: int

    def robot(self, robot):
        """``robot`` with the identified masses and friction (its model's scales multiplied)."""
        import pinocchio as pin

        from .robot import Robot

        if tuple(robot.joint_names) != self.joints:
            raise ProblemError.of("robot", robot, f"is not the robot identified (joints {', '.join(self.joints)})")
        base = robot.model.copy()  # the URDF's inertias back, so that the scales stay against them
        for name, factor in robot.mass_scale.items():
            j = base.getJointId(name)
            inertia = base.inertias[j]
            base.inertias[j] = pin.Inertia(inertia.mass / factor, inertia.lever, inertia.inertia / factor)
        low, high = limits.MASS_SCALE
        scale = {name: min(max(float(s) * robot.mass_scale.get(name, 1.0), low), high)
                 for name, s in zip(self.joints, self.mass_scale)}
        friction = {name: max(float(c), 0.0) for name, c in zip(self.joints, self.friction)}
        identified = Robot(base, [j.name for j in robot.passive_joints], friction=friction, gravity=robot.gravity,
                           source=robot.source, mass_scale=scale)
        identified.locked = dict(robot.locked)  # (base is the locked robot's reduced model already)
        return identified

    def problem(self, problem, result=None):
        """The same task on the identified robot, started from ``result``'s plan when given (the
        plan the robot ran: replanned from it the motion stays close and takes a few iterations;
        from the task's lambda0 the planner may find another, less trackable one), else from
        the task's lambda0."""
        identified = dataclasses.replace(problem, robot=self.robot(problem.robot), origin=None)
        if result is None:
            return identified
        lam = np.asarray(result.lam, float)
        if lam.shape != (problem.parameter_size,):
            raise ProblemError.of("result.lam", lam.tolist(), f"must have {problem.parameter_size} entries")
        return identified.starting_from(lam, float(result.t[-1]))

    def task_keys(self, robot) -> dict:
        """The task file's ``robot.mass_scale`` and ``robot.friction`` for the identified robot."""
        identified = self.robot(robot)
        return {"mass_scale": {k: float(f"{v:.6g}") for k, v in identified.mass_scale.items()},
                "friction": {j.name: float(f"{identified.damping[j.idx_v]:.6g}") for j in identified.joints}}

    def table(self) -> str:
        """The fit as a table: per joint the body scale and the friction, each +- its error."""
        rows = [f"{'joint':<16} {'mass scale':>18} {'friction':>22}"]
        for name, s, ds, c, dc in zip(self.joints, self.mass_scale, self.mass_scale_error, self.friction,
                                      self.friction_error):
            rows.append(f"{name:<16} {s:>10.4f} +- {ds:<6.1e} {c:>12.5g} +- {dc:<6.1e}")
        rows.append(f"{self.samples} samples, torque residual {self.residual:.3g} (RMS)")
        return "\n".join(rows)


def body_regressor(robot, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """(nv, nbodies): column i the generalized forces of body i's inertia in the motion (q, v, a)
    (gravity included), so that RNEA(q, v, a) = the columns' sum."""
    import pinocchio as pin

    model = robot.model
    Y = pin.computeJointTorqueRegressor(model, robot.data, q, v, a)
    return np.column_stack([Y[:, 10 * i: 10 * i + 10] @ model.inertias[i + 1].toDynamicParameters()
                            for i in range(model.njoints - 1)])


def identify(robot, t: np.ndarray, x: np.ndarray, tau: np.ndarray) -> Identification:
    """Fit the body scales and the viscous friction of ``robot`` to a run.

    Args:
        robot: The model the run is compared with (:class:`~uaplan.robot.Robot`).
        t: Sample times (N + 1,) [s], increasing.
        x: Measured states (N + 1, 2n) in the planning layout (q_a, dq_a, q_b, dq_b).
        tau: Actuator torques (N, m), each held from its sample to the next.
    """
    t, x, tau = (np.asarray(a, dtype=float) for a in (t, x, tau))
    n, m, nv = robot.state_dim, robot.m, robot.nv
    N = t.shape[0] - 1 if t.ndim == 1 else -1
    if N < 2 or t.shape != (N + 1,) or x.shape != (N + 1, n) or tau.shape[0] < N or tau.shape[1:] != (m,):
        raise ProblemError.of("log", f"t {t.shape}, x {x.shape}, tau {tau.shape}",
                              f"must be N + 1 >= 3 times, (N + 1, {n}) states and (N, {m}) torques")
    if N > limits.GAIN_SAMPLES:
        raise ProblemError.of("log", f"<{N} samples>", f"more than the limit of {limits.GAIN_SAMPLES}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x)) and np.all(np.isfinite(tau[:N]))):
        raise ProblemError.of("log", "the run", "has values that are not finite")
    dt = np.diff(t)
    if not np.all(dt > 0):
        raise ProblemError.of("log.t", t[:-1][dt <= 0][:3].tolist(), "must increase")
    nb = robot.model.njoints - 1
    rows, rhs, weights = [], [], []
    full = np.zeros(nv)
    for k in range(N):
        theta_0, v_0 = robot.split(x[k])
        theta_1, v_1 = robot.split(x[k + 1])
        q, v = robot.configuration(0.5 * (theta_0 + theta_1)), 0.5 * (v_0 + v_1)
        a = (v_1 - v_0) / dt[k]
        full[:] = 0.0
        full[robot.idx_a] = tau[k]
        Y = np.zeros((nv, nb + nv))
        Y[:, :nb] = body_regressor(robot, q, v, a)
        Y[np.arange(nv), nb + np.arange(nv)] = v
        rows.append(Y)
        rhs.append(full - Y[:, :nb].sum(axis=1) - robot.damping * v)  # the columns add up to RNEA
        weights.append(np.full(nv, dt[k]))
    Y, r, w = np.concatenate(rows), np.concatenate(rhs), np.sqrt(np.concatenate(weights))
    Yw, rw = Y * w[:, None], r * w
    # columns scaled to unit norm, and a ridge far below the data; a parameter the run does not
    # excite (its column below 1e-8 of the largest) keeps the model's value, its error inf
    norms = np.linalg.norm(Yw, axis=0)
    excited = norms > 1e-8 * max(float(norms.max()), np.finfo(float).tiny)
    Ys = Yw[:, excited] / norms[excited]
    H = Ys.T @ Ys + 1e-10 * np.eye(Ys.shape[1])
    delta = np.zeros(nb + nv)
    delta[excited] = np.linalg.solve(H, Ys.T @ rw) / norms[excited]
    residual = r - Y @ delta
    dof = max(Y.shape[0] - int(excited.sum()), 1)
    sigma2 = float(np.sum((residual * w) ** 2) / dof)
    spread = np.full(nb + nv, np.inf)
    spread[excited] = np.sqrt(np.maximum(np.diag(np.linalg.inv(H)), 0.0) * sigma2) / norms[excited]
    return Identification(tuple(robot.joint_names), 1.0 + delta[:nb], robot.damping + delta[nb:],
                          spread[:nb], spread[nb:], float(np.sqrt(np.mean(residual ** 2))), N)
