"""The control system (5) obtained by partial feedback linearization (3)-(4).

With u the active joints' accelerations, the passive joints follow

    ddq_b = -M_bb^{-1} (M_ba u + N_b - F_b),    F_b = -eps_b dq_b,          (4)

so that x' = f(x) + G(x) u with x = (q_a, dq_a, q_b, dq_b).  M and N come from Pinocchio's CRBA
and RNEA; the Jacobians A = d(f + G u)/dx and B = G come from ``computeRNEADerivatives`` and the
implicit-function rule applied to the passive rows of the dynamics,

    R(q, v, ddq) = rnea_b(q, v, ddq) + eps_b dq_b = 0,
    d ddq_b = -M_bb^{-1} (dR/dq dq + dR/dv dv + M_ba du).

Pinocchio's ``rnea``/``aba`` ignore ``model.damping``; friction is added here explicitly.
"""

from __future__ import annotations

import numpy as np

from .robot import Robot


class ControlSystem:
    """x' = f(x) + G(x) u of a :class:`~uaplan.robot.Robot`, with its Jacobians.

    Args:
        robot: The robot (model, passive joints, friction, gravity).
    """

    def __init__(self, robot: Robot):
        self.robot = robot
        self.state_dim = robot.state_dim
        self.control_dim = robot.m
        self._acc = np.zeros(robot.nv)
        self._ab = np.ix_(robot.idx_b, robot.idx_a)
        self._bb = np.ix_(robot.idx_b, robot.idx_b)
        self._ab_t = np.ix_(robot.idx_a, robot.idx_b)
        self._aa = np.ix_(robot.idx_a, robot.idx_a)
        self._single_passive = int(robot.idx_b[0]) if robot.n_passive == 1 else None
        # A and B are filled in place: the constant rows (dq_a, dq_b -> positions) once here.
        n = self.state_dim
        r = robot
        self._A = np.zeros((n, n))
        self._A[r.x_qa, r.x_va] = np.eye(r.m)
        self._A[r.x_qb, r.x_vb] = np.eye(r.n_passive)
        self._B = np.zeros((n, r.m))
        self._B[r.x_va, :] = np.eye(r.m)
        self._eps_b = np.diag(r.damping_b)

    @property
    def _model(self):
        return self.robot.model

    @property
    def _data(self):
        return self.robot.data

    # ----------------------------------------------------------------------------------------
    def _passive_acceleration(self, q: np.ndarray, v: np.ndarray, u: np.ndarray):
        """ddq_b from (4), with M_bb^{-1}, M itself and h_a = (M[:, a] u + N)_a."""
        r = self.robot
        acc = self._acc
        acc[r.idx_a] = u
        acc[r.idx_b] = 0.0
        import pinocchio as pin  # (imported on first use: a compiled plan never needs it)

        M = pin.crba(self._model, self._data, q)
        h = pin.rnea(self._model, self._data, q, v, acc)  # M[:, a] u + N
        rhs = h[r.idx_b] + r.damping_b * v[r.idx_b]
        h_a = h[r.idx_a]  # a copy: data.tau is overwritten by the next Pinocchio call
        # M_bb is small (one row per passive joint): an explicit inverse is cheapest here.
        if self._single_passive is not None:
            M_bb_inv = np.full((1, 1), 1.0 / M[self._single_passive, self._single_passive])
            return -M_bb_inv[0, 0] * rhs, M_bb_inv, M, h_a
        M_bb_inv = np.linalg.inv(M[self._bb])
        return -M_bb_inv @ rhs, M_bb_inv, M, h_a

    def _torque(self, M: np.ndarray, h_a: np.ndarray, ddq_b: np.ndarray, v: np.ndarray) -> np.ndarray:
        """tau_a = rnea_a(q, v, (u, ddq_b)) + eps_a dq_a = h_a + M_ab ddq_b + eps_a dq_a (rnea is
        affine in the accelerations)."""
        r = self.robot
        return h_a + M[self._ab_t] @ ddq_b + r.damping_a * v[r.idx_a]

    def _state_derivative(self, x: np.ndarray, u: np.ndarray, ddq_b: np.ndarray) -> np.ndarray:
        r = self.robot
        dx = np.empty(self.state_dim)
        dx[r.x_qa] = x[r.x_va]
        dx[r.x_va] = u
        dx[r.x_qb] = x[r.x_vb]
        dx[r.x_vb] = ddq_b
        return dx

    def dynamics(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x' = f(x) + G(x) u (5)."""
        r = self.robot
        theta, v = r.split(x)
        ddq_b, _, _, _ = self._passive_acceleration(r.configuration(theta), v, np.asarray(u, float))
        return self._state_derivative(x, u, ddq_b)

    def dynamics_and_torque(self, x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """x' (5) and the actuator torques tau (3), from one pass of CRBA and RNEA."""
        r = self.robot
        theta, v = r.split(x)
        u = np.asarray(u, float)
        ddq_b, _, M, h_a = self._passive_acceleration(r.configuration(theta), v, u)
        return self._state_derivative(x, u, ddq_b), self._torque(M, h_a, ddq_b, v)

    def drift(self, x: np.ndarray) -> np.ndarray:
        """f(x) of (5)."""
        return self.dynamics(x, np.zeros(self.control_dim))

    def input_matrix(self, x: np.ndarray) -> np.ndarray:
        """G(x) of (5): [0; I; 0; -M_bb^{-1} M_ba]."""
        r = self.robot
        theta, _ = r.split(x)
        import pinocchio as pin

        M = pin.crba(self._model, self._data, r.configuration(theta))
        G = np.zeros((self.state_dim, r.m))
        G[r.x_va] = np.eye(r.m)
        G[r.x_vb] = -np.linalg.solve(M[self._bb], M[self._ab])
        return G

    def dynamics_and_jacobians(self, x: np.ndarray, u: np.ndarray):
        """x' together with A = d(f + G u)/dx and B = G (Eq. (8)).

        Returns:
            ``(dx, A, B)``; A and B are buffers reused by the next call.
        """
        return self._linearization(x, u, torque=False)[:3]

    def dynamics_jacobians_and_torque(self, x: np.ndarray, u: np.ndarray):
        """``(dx, A, B, tau, dtau_dx, dtau_du)``: :meth:`dynamics_and_jacobians` and
        :meth:`torque_and_jacobians` from one pass of the Pinocchio algorithms."""
        return self._linearization(x, u, torque=True)

    def _linearization(self, x: np.ndarray, u: np.ndarray, torque: bool):
        r = self.robot
        theta, v = r.split(x)
        q = r.configuration(theta)
        ddq_b, M_bb_inv, M, h_a = self._passive_acceleration(q, v, u)
        acc = self._acc
        acc[r.idx_b] = ddq_b
        import pinocchio as pin

        dtau_dq, dtau_dv, _ = pin.computeRNEADerivatives(self._model, self._data, q, v, acc)
        dR_dq = dtau_dq[r.idx_b]
        dR_dv = dtau_dv[r.idx_b]
        dR_dv[:, r.idx_b] += self._eps_b
        # One solve for all three right-hand sides: columns q (nv), v (nv), u (m).
        rhs = np.hstack((dR_dq, dR_dv, M[self._ab]))
        sol = -M_bb_inv @ rhs
        nv = r.nv
        A, B = self._A, self._B
        A[r.x_vb, r.pos_in_x] = sol[:, :nv]
        A[r.x_vb, r.vel_in_x] = sol[:, nv:2 * nv]
        B[r.x_vb] = sol[:, 2 * nv:]
        dx = self._state_derivative(x, u, ddq_b)
        if not torque:
            return dx, A, B
        # d tau = drnea_a/d(q, v) + M_ab d ddq_b + M_aa du, with d ddq_b the rows of A and B
        M_ab = M[self._ab_t]
        dtau_dx = np.zeros((r.m, self.state_dim))
        dtau_dx[:, r.pos_in_x] = dtau_dq[r.idx_a]
        dtau_dx[:, r.vel_in_x] = dtau_dv[r.idx_a]
        dtau_dx[:, r.x_va] += np.diag(r.damping_a)
        dtau_dx += M_ab @ A[r.x_vb]
        dtau_du = M[self._aa] + M_ab @ B[r.x_vb]
        return dx, A, B, self._torque(M, h_a, ddq_b, v), dtau_dx, dtau_du

    def torque(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Actuator torques tau of the feedback law (3) that realise u at state x.

        Active-joint friction F_a = -eps_a dq_a is compensated here, so it changes the torque and
        not the planned motion.
        """
        return self.dynamics_and_torque(x, u)[1]

    def torque_and_jacobians(self, x: np.ndarray, u: np.ndarray):
        """tau of (3) with d tau/dx (m, 2n) and d tau/du (m, m), for torque bounds."""
        return self.dynamics_jacobians_and_torque(x, u)[3:]
