"""Crocoddyl FDDP on the same tasks, judged by the same kind of dense check as benchmarks/peers.py.

Crocoddyl 3.2.1's wheel silently drops gravity beside pin 4.1.0, so this script runs in its own
environment (see benchmarks/README.md):

    python3 -m venv /tmp/crocenv
    /tmp/crocenv/bin/pip install "pin==4.0.0" "crocoddyl==3.2.1"
    UAPLAN_NO_KERNEL=1 /tmp/crocenv/bin/pip install .
    /tmp/crocenv/bin/python benchmarks/peer_crocoddyl.py [--repeats 3]

The problem is written the way a Crocoddyl user would: the URDF model, an actuation that drives
the active joints and applies the viscous friction -eps dq, RK4-integrated free forward dynamics
on N = 400 intervals, a running control regularization and a quadratic barrier on the bounded
state, a stiff terminal state cost, FDDP from a resting guess.  The torques it returns are
re-simulated with Pinocchio's ABA (plus the friction) and scipy's DOP853 at rtol 1e-11.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp

import crocoddyl
from peers import CASES, VERIFIED, load_problem

INTERVALS = 400


class PassiveJointActuation(crocoddyl.ActuationModelAbstract):
    """tau = S u - D v: the active joints take u, every joint feels its viscous friction."""

    def __init__(self, state, robot):
        super().__init__(state, robot.m)
        self.robot = robot
        nv = state.nv
        self.S = np.zeros((nv, robot.m))
        self.S[robot.idx_a, np.arange(robot.m)] = 1.0
        self.D = np.diag(robot.damping)

    def calc(self, data, x, u=None):
        v = x[self.state.nq:]
        data.tau[:] = (self.S @ u if u is not None else 0.0) - self.D @ v

    def calcDiff(self, data, x, u=None):
        data.dtau_dx[:, self.state.nv:] = -self.D
        data.dtau_du[:] = self.S.reshape(data.dtau_du.shape)  # eigenpy hands a one-column matrix as 1-D

    def commands(self, data, x, tau):
        data.u[:] = tau[self.robot.idx_a]

    def torqueTransform(self, data, x, u):
        data.Mtau[:] = self.S.T.reshape(data.Mtau.shape)


def _croc_state(robot, x):
    """uaplan's x = (q_a, dq_a, q_b, dq_b) as Crocoddyl's (q, v) in model order (revolute/prismatic)."""
    theta, v = robot.split(np.asarray(x, float))
    return np.concatenate([robot.configuration(theta).copy(), v])


def solve(case):
    started = time.perf_counter()
    problem = load_problem(case)
    robot = problem.robot
    model = robot.model
    state = crocoddyl.StateMultibody(model)
    actuation = PassiveJointActuation(state, robot)
    dt = problem.horizon / INTERVALS
    goal = _croc_state(robot, problem.goal)
    nq = model.nq

    running = crocoddyl.CostModelSum(state, actuation.nu)
    running.addCost("control", crocoddyl.CostModelResidual(state, crocoddyl.ResidualModelControl(state, actuation.nu)), 1e-4)
    for bound in problem.bounds:
        lower = np.full(state.ndx, -1e10)
        upper = np.full(state.ndx, 1e10)
        theta_or_v = int(np.where(robot.pos_in_x == bound.index)[0][0]) if bound.index in robot.pos_in_x \
            else nq + int(np.where(robot.vel_in_x == bound.index)[0][0])
        lower[theta_or_v], upper[theta_or_v] = bound.lower + 0.02, bound.upper - 0.02
        barrier = crocoddyl.ActivationModelQuadraticBarrier(crocoddyl.ActivationBounds(lower, upper))
        running.addCost(f"bound {bound.label}", crocoddyl.CostModelResidual(
            state, barrier, crocoddyl.ResidualModelState(state, np.zeros(state.nx), actuation.nu)), 1e4)
    terminal = crocoddyl.CostModelSum(state, actuation.nu)
    terminal.addCost("goal", crocoddyl.CostModelResidual(state, crocoddyl.ResidualModelState(state, goal, actuation.nu)), 1e8)

    def action(costs, step):
        dynamics = crocoddyl.DifferentialActionModelFreeFwdDynamics(state, actuation, costs)
        return crocoddyl.IntegratedActionModelRK(dynamics, crocoddyl.RKType.four, step)

    x0 = _croc_state(robot, problem.start)
    shooting = crocoddyl.ShootingProblem(x0, [action(running, dt)] * INTERVALS, action(terminal, 0.0))
    solver = crocoddyl.SolverFDDP(shooting)
    build = time.perf_counter() - started
    started = time.perf_counter()
    solver.solve([x0] * (INTERVALS + 1), [np.zeros(actuation.nu)] * INTERVALS, 500)
    elapsed = time.perf_counter() - started
    return build, elapsed, solver.iter, check(problem, np.array(solver.us))


def check(problem, torques):
    """Re-simulate the piecewise-constant torques with ABA + friction, interval by interval."""
    robot = problem.robot
    model, data = robot.model, robot.model.createData()
    nv = model.nv
    dt = problem.horizon / len(torques)

    def rhs(_, y, tau_a):
        theta, v = y[:nv], y[nv:]
        tau = np.zeros(nv)
        tau[robot.idx_a] = tau_a
        return np.concatenate([v, pin.aba(model, data, robot.configuration(theta), v, tau - robot.damping * v)])

    theta, v = robot.split(np.asarray(problem.start, float))
    y = np.concatenate([theta, v])
    path = []
    for k, tau_a in enumerate(torques):
        sol = solve_ivp(rhs, (k * dt, (k + 1) * dt), y, args=(tau_a,), method="DOP853", rtol=1e-11, atol=1e-12,
                        dense_output=True)
        if not sol.success or not np.all(np.isfinite(sol.y[:, -1])):
            return False, math.inf, "diverged"
        path.append(sol.sol(np.linspace(k * dt, (k + 1) * dt, 5)).T)
        y = sol.y[:, -1]
    path = np.concatenate(path)
    x = np.empty((len(path), 2 * nv))
    x[:, robot.pos_in_x] = path[:, :nv]
    x[:, robot.vel_in_x] = path[:, nv:]
    error = float(np.linalg.norm(x[-1] - problem.goal))
    held, worst = True, []
    for bound in problem.bounds:
        values = x[:, bound.index]
        held &= bool(values.min() >= bound.lower and values.max() <= bound.upper)
        worst.append(f"{bound.label} [{values.min():.3f}, {values.max():.3f}]")
    return held and error < VERIFIED, error, "; ".join(worst)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    g = np.array(crocoddyl.StateMultibody(load_problem(CASES[0]).robot.model).pinocchio.gravity.linear)
    print(f"crocoddyl {crocoddyl.__version__}, pin {pin.__version__}, gravity seen by crocoddyl's model: {g}")
    for case in CASES:
        times, last = [], None
        for _ in range(args.repeats):
            last = solve(case)
            times.append(last[1])
        build, _, iterations, (verified, error, worst) = last
        print(f"{'crocoddyl fddp':14s} {case.name:24s} {'yes' if verified else 'no':8s} {iterations:5d} "
              f"{statistics.median(times):10.3f} {min(times):8.3f} {build:9.3f} {error:14.2e}  {worst}", flush=True)


if __name__ == "__main__":
    main()
