"""Optimal plans against CasADi + IPOPT over the SAME parameterization, on the paper's four cases.

    pip install ".[bench]"
    python benchmarks/optimal.py [--repeats 3] [--cases pr_frictionless,rr_friction]

Both minimize the control effort J = integral of u^2 over the task file's Fourier basis (the
paper's 4 harmonics), its RK4 grid of 1000 steps and its bound, started from the paper's lambda0:

* uaplan: ``objective: control_effort`` (examples/pr_min_effort.yaml is the PR-bar frictionless
  one): the iteration (19) to a plan, then the SQP descent among the plans (uaplan/optimality.py).
* CasADi + IPOPT: the unknowns are the same 9 coefficients; x(T) by the same RK4 steps on the
  paper's closed-form dynamics (Sec. 4), written symbolically and folded with ``mapaccum``; the
  goal x(T) = x_d as equalities, the bound at every grid point as inequalities; J = lambda^T G
  lambda with G the basis' Gram matrix on the same RK4 stage times (the integral uaplan
  integrates). Exact derivatives by CasADi's AD, IPOPT's default (exact Hessian).

Both answers are judged by uaplan's dense re-simulation (DOP853 at 1e-11): verified means terminal
error < 1e-6 and the bound held.  Times: the solve (uaplan.plan with its verification; IPOPT's
solve without building the expression graph, which is reported apart).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import uaplan  # noqa: E402
from uaplan.integrators import INTEGRATORS  # noqa: E402
from uaplan.objective import effort_gram  # noqa: E402

from peers import CASES, _closed_form, load_problem  # noqa: E402

PAPER = ["pr_frictionless", "pr_friction", "rr_frictionless", "rr_friction"]


def run_uaplan(case):
    problem = load_problem(case)
    optimal = uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds,
                             problem.initial, problem.settings, objective=uaplan.ControlEffort())
    started = time.perf_counter()
    result = uaplan.plan(optimal)
    elapsed = time.perf_counter() - started
    return elapsed, result.lam, result.iterations, result.cost, result.optimality


def run_ipopt(case):
    import casadi as ca

    problem = load_problem(case)
    settings = problem.settings
    scheme = INTEGRATORS[settings.integrator]
    basis, T, steps = problem.basis, problem.horizon, settings.steps
    started = time.perf_counter()
    f = _closed_form(case, problem)
    h = T / steps
    grid = np.linspace(0.0, T, steps + 1)
    phi = basis.values(grid[:-1, None] + h * np.asarray(scheme.c)[None, :])  # (steps, 4, nf)
    lam = ca.SX.sym("lam", basis.n_functions)
    x, p = ca.SX.sym("x", 4), ca.SX.sym("p", 4 * basis.n_functions)  # p: the step's 4 stage rows
    us = [ca.dot(p[i * basis.n_functions:(i + 1) * basis.n_functions], lam) for i in range(4)]
    k1 = f(x, us[0])
    k2 = f(x + h / 2 * k1, us[1])
    k3 = f(x + h / 2 * k2, us[2])
    k4 = f(x + h * k3, us[3])
    step = ca.Function("step", [x, p, lam], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    X0 = ca.DM(np.asarray(problem.start, float))
    rows = ca.DM(phi.reshape(steps, -1).T)  # (4 nf, steps)
    trajectory = step.mapaccum("roll", steps)(X0, rows, ca.repmat(lam, 1, steps))  # (4, steps)
    G = 0.5 * effort_gram(basis, steps, scheme, [1.0])
    J = ca.mtimes([lam.T, ca.DM(G), lam])
    constraints = [trajectory[:, -1] - ca.DM(np.asarray(problem.goal, float))]
    lower, upper = [0.0] * 4, [0.0] * 4
    for bound in problem.bounds:
        constraints.append(trajectory[bound.index, :].T)
        lower += [bound.lower] * steps
        upper += [bound.upper] * steps
    solver = ca.nlpsol("solver", "ipopt", {"x": lam, "f": J, "g": ca.vertcat(*constraints)},
                       {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.tol": 1e-10})
    build = time.perf_counter() - started
    started = time.perf_counter()
    solution = solver(x0=np.asarray(problem.initial, float), lbg=lower, ubg=upper)
    elapsed = time.perf_counter() - started
    stats = solver.stats()
    return elapsed, np.array(solution["x"]).ravel(), int(stats["iter_count"]), float(solution["f"]), build, \
        stats["return_status"]


def _rr_torque(x, u):
    """tau of the feedback law (3) for the RR-bar of urdf/rr.urdf (uniform rods l = 0.5, m1 = 1,
    m2 = 0.5, no friction): M11 u + M12 ddq2 + N1 with ddq2 of the paper's Sec. 4.2."""
    import casadi as ca

    l1, c1, c2, m1, m2 = 0.5, 0.25, 0.25, 1.0, 0.5
    I1, I2 = m1 * 0.5**2 / 12, m2 * 0.5**2 / 12
    q2, dq1, dq2 = x[2], x[1], x[3]
    M11 = I1 + I2 + m1 * c1**2 + m2 * (l1**2 + c2**2 + 2 * l1 * c2 * ca.cos(q2))
    M12 = I2 + m2 * (c2**2 + l1 * c2 * ca.cos(q2))
    M22 = I2 + m2 * c2**2
    N1 = -m2 * l1 * c2 * ca.sin(q2) * (2 * dq1 * dq2 + dq2**2)
    N2 = m2 * l1 * c2 * ca.sin(q2) * dq1**2
    ddq2 = -(M12 * u + N2) / M22
    return M11 * u + M12 * ddq2 + N1, ca.vertcat(dq1, u, dq2, ddq2)


def torque_case(repeats: int) -> None:
    """examples/rr_min_torque.yaml: the least integral of tau^2 under every bound of
    rr_actuator_limits.yaml, uaplan against IPOPT over the same basis, grid and quadrature."""
    import casadi as ca

    problem = uaplan.load_task(os.path.join(os.path.dirname(HERE), "examples", "rr_min_torque.yaml")).problem
    x, u = ca.SX.sym("x", 4), ca.SX.sym("u")
    tau, rhs = _rr_torque(x, u)
    # the symbolic torque law against uaplan's Pinocchio one
    law = ca.Function("law", [x, u], [tau])
    rng = np.random.default_rng(0)
    for _ in range(5):
        xs, us = rng.normal(size=4), rng.normal(size=1)
        assert abs(float(law(xs, us[0])) - problem.system.torque(xs, us)[0]) < 1e-9, "torque law"
    f, torque = ca.Function("f", [x, u], [rhs]), law
    scheme, basis, T, steps = INTEGRATORS["rk4"], problem.basis, problem.horizon, problem.settings.steps
    h, nf = T / steps, basis.n_functions
    grid = np.linspace(0.0, T, steps + 1)
    phi = basis.values(grid[:-1, None] + h * np.asarray(scheme.c)[None, :])
    lam, xk, p = ca.SX.sym("lam", nf), ca.SX.sym("x", 4), ca.SX.sym("p", 4 * nf)
    us = [ca.dot(p[i * nf:(i + 1) * nf], lam) for i in range(4)]
    z1 = xk
    k1 = f(z1, us[0])
    z2 = xk + h / 2 * k1
    k2 = f(z2, us[1])
    z3 = xk + h / 2 * k2
    k3 = f(z3, us[2])
    z4 = xk + h * k3
    k4 = f(z4, us[3])
    effort = h * sum(b * torque(z, v) ** 2 for b, z, v in zip(scheme.b, (z1, z2, z3, z4), us))
    acc = ca.SX.sym("a")  # the effort, accumulated as a fifth state
    step = ca.Function("step", [ca.vertcat(xk, acc), p, lam],
                       [ca.vertcat(xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), acc + effort)])
    started = time.perf_counter()
    X0 = ca.DM(list(np.asarray(problem.start, float)) + [0.0])
    rows = ca.DM(phi.reshape(steps, -1).T)
    trajectory = step.mapaccum("roll", steps)(X0, rows, ca.repmat(lam, 1, steps))
    J = trajectory[4, -1]
    constraints = [trajectory[:4, -1] - ca.DM(np.asarray(problem.goal, float))]
    lower, upper = [0.0] * 4, [0.0] * 4
    grid_phi = ca.DM(basis.values(grid[1:]))  # u on the grid points
    taus = ca.vertcat(*[torque(trajectory[:4, k], ca.dot(grid_phi[k, :].T, lam)) for k in range(steps)])
    for bound in problem.bounds:
        if bound.kind == "state":
            values = trajectory[bound.index, :].T
        elif bound.kind == "control":
            values = ca.mtimes(grid_phi, lam)
        else:
            values = taus
        constraints.append(values)
        lower += [bound.lower] * steps
        upper += [bound.upper] * steps
    # IPOPT's exact Hessian through the 1000 torque constraints took more than 10 minutes here;
    # its limited-memory quasi-Newton Hessian is the setting a CasADi user would reach for
    solver = ca.nlpsol("solver", "ipopt", {"x": lam, "f": J, "g": ca.vertcat(*constraints)},
                       {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.tol": 1e-10,
                        "ipopt.hessian_approximation": "limited-memory"})
    build = time.perf_counter() - started
    times, solution = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        solution = solver(x0=np.asarray(problem.initial, float), lbg=lower, ubg=upper)
        times.append(time.perf_counter() - started)
    ipopt_lam = np.array(solution["x"]).ravel()
    ours = [run_uaplan_problem(problem) for _ in range(repeats)]
    check = uaplan.verify(problem, ipopt_lam)
    ipopt_cost = problem.end_point_map()(ipopt_lam).costs[1]
    print(f"rr_min_torque      uaplan {ours[-1][1]:10.4f} {ours[-1][2]:5d} {statistics.median(o[0] for o in ours):10.3f}"
          f"  optimality {ours[-1][3]:.1e}")
    print(f"rr_min_torque      ipopt  {ipopt_cost:10.4f} {int(solver.stats()['iter_count']):5d} "
          f"{statistics.median(times):10.3f}  {solver.stats()['return_status']}, verified "
          f"{check.success and check.terminal_error < 1e-6 and check.bounds_held}, graph built in {build:.2f} s "
          f"(its own quadrature: {float(solution['f']):.4f})")
    print(f"{'':18s} uaplan / ipopt cost: {ours[-1][1] / ipopt_cost:.4f}")
    # the same IPOPT started from uaplan's first plan (the objective-free plan of the same task,
    # where uaplan's optimization phase starts): the same basin for both
    first = uaplan.plan(uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, problem.bounds,
                                       problem.initial, problem.settings)).lam
    started = time.perf_counter()
    solution = solver(x0=first, lbg=lower, ubg=upper)
    elapsed = time.perf_counter() - started
    from_plan = np.array(solution["x"]).ravel()
    check = uaplan.verify(problem, from_plan)
    cost = problem.end_point_map()(from_plan).costs[1]
    print(f"rr_min_torque      ipopt  {cost:10.4f} {int(solver.stats()['iter_count']):5d} {elapsed:10.3f}  from "
          f"uaplan's first plan: {solver.stats()['return_status']}, verified "
          f"{check.success and check.terminal_error < 1e-6 and check.bounds_held}")
    print(f"{'':18s} uaplan / ipopt cost (from the first plan): {ours[-1][1] / cost:.4f}")


def _pr_torque(x, u):
    """tau of the feedback law (3) for the PR-bar of urdf/pr.urdf (cart m1 = 3, point mass m2 = 0.1
    at l2 = 0.2, no friction): (m1 + m2) u - m2 l2 (sin q2 ddq2 + cos q2 dq2^2), ddq2 of Sec. 4.1."""
    import casadi as ca

    g, m1, m2, l2 = 9.81, 3.0, 0.1, 0.2
    ddq2 = -g / l2 * ca.cos(x[2]) + ca.sin(x[2]) / l2 * u
    return (m1 + m2) * u - m2 * l2 * (ca.sin(x[2]) * ddq2 + ca.cos(x[2]) * x[3] ** 2), ca.vertcat(x[1], u, x[3], ddq2)


def run_ipopt_time_optimal(problem):
    """Minimum T over (lambda, T) with IPOPT: the same Fourier basis scaled with T (its stage
    values fixed in sigma = t / T), the same RK4 grid of h = T / steps, the goal as equalities,
    every bound at every grid point, T in [min, max]; from the task's lambda0 and T0."""
    import casadi as ca

    started = time.perf_counter()
    x, u = ca.SX.sym("x", 4), ca.SX.sym("u")
    tau, rhs = _pr_torque(x, u)
    law = ca.Function("law", [x, u], [tau])
    rng = np.random.default_rng(0)
    for _ in range(5):  # the symbolic torque law against uaplan's Pinocchio one
        xs, us = rng.normal(size=4), rng.normal(size=1)
        assert abs(float(law(xs, us[0])) - problem.system.torque(xs, us)[0]) < 1e-9, "torque law"
    f = ca.Function("f", [x, u], [rhs])
    scheme, basis, steps = INTEGRATORS["rk4"], problem.basis, problem.settings.steps
    T0, nf = problem.horizon, basis.n_functions
    h0 = T0 / steps
    grid = np.linspace(0.0, T0, steps + 1)
    phi = basis.values(grid[:-1, None] + h0 * np.asarray(scheme.c)[None, :])  # fixed in sigma
    lam, T = ca.SX.sym("lam", nf), ca.SX.sym("T")
    xk, p = ca.SX.sym("x", 4), ca.SX.sym("p", 4 * nf)
    h = T / steps
    us = [ca.dot(p[i * nf:(i + 1) * nf], lam) for i in range(4)]
    k1 = f(xk, us[0])
    k2 = f(xk + h / 2 * k1, us[1])
    k3 = f(xk + h / 2 * k2, us[2])
    k4 = f(xk + h * k3, us[3])
    step = ca.Function("step", [xk, p, lam, T], [xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    rows = ca.DM(phi.reshape(steps, -1).T)
    X = step.mapaccum("roll", steps)(ca.DM(np.asarray(problem.start, float)), rows, ca.repmat(lam, 1, steps),
                                     ca.repmat(T, 1, steps))
    X = ca.horzcat(ca.DM(np.asarray(problem.start, float)), X)  # (4, steps + 1) on the grid
    U = ca.mtimes(ca.DM(basis.values(grid)), lam).T  # (1, steps + 1)
    constraints = [X[:, -1] - ca.DM(np.asarray(problem.goal, float))]
    lower, upper = [0.0] * 4, [0.0] * 4
    for bound in problem.bounds:
        if bound.kind == "state":
            values = X[bound.index, :].T
        elif bound.kind == "control":
            values = U.T
        else:
            values = law.map(steps + 1)(X, U).T
        constraints.append(values)
        lower += [bound.lower] * (steps + 1)
        upper += [bound.upper] * (steps + 1)
    free = problem.free_horizon
    solver = ca.nlpsol("solver", "ipopt", {"x": ca.vertcat(lam, T), "f": T, "g": ca.vertcat(*constraints)},
                       {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.tol": 1e-10})
    build = time.perf_counter() - started
    started = time.perf_counter()
    solution = solver(x0=problem.initial_plan, lbg=lower, ubg=upper, lbx=[-np.inf] * nf + [free.min],
                      ubx=[np.inf] * nf + [free.max])
    elapsed = time.perf_counter() - started
    z = np.array(solution["x"]).ravel()
    return elapsed, z[:nf], z[nf], int(solver.stats()["iter_count"]), build, solver.stats()["return_status"]


def time_optimal_cases(repeats: int, steps: int | None = None) -> None:
    """examples/pr_min_time.yaml (|u| <= 40) and pr_min_time_torque.yaml (|tau| <= 20): the
    shortest horizon, uaplan against IPOPT over the same parameterization (the task's grid, or
    ``steps`` RK4 steps)."""
    for name in ("pr_min_time", "pr_min_time_torque"):
        problem = uaplan.load_task(os.path.join(os.path.dirname(HERE), "examples", f"{name}.yaml")).problem
        if steps is not None:
            problem = problem.with_settings(steps=steps)
        print(f"{name}: {problem.settings.steps} RK4 steps", flush=True)
        runs = []
        for _ in range(repeats):
            started = time.perf_counter()
            result = uaplan.plan(problem)
            runs.append((time.perf_counter() - started, result))
        result = runs[-1][1]
        ipopt = [run_ipopt_time_optimal(problem) for _ in range(repeats)]
        elapsed, lam, T, iterations, build, status = ipopt[-1]
        rows = (("uaplan", result.horizon, result.iterations, statistics.median(r[0] for r in runs), result.problem,
                 result.lam, f"optimality {result.optimality:.1e}, {result.status.value}"),
                ("ipopt", T, iterations, statistics.median(r[0] for r in ipopt), problem.at_horizon(T), lam,
                 f"{status}, graph built in {build:.2f} s"))
        for tool, horizon, its, median, planned, coefficients, note in rows:
            check = uaplan.verify(planned, coefficients)
            margin = min((b.margin for b in check.bounds), default=np.inf)
            verified = check.success and check.terminal_error < 1e-6 and check.bounds_held
            print(f"{name:18s} {tool:7s} {'T ' + format(horizon, '.5f'):>10s} {its:5d} {median:10.3f} "
                  f"{'yes' if verified else 'no':>8s} {check.terminal_error:9.1e} {margin:8.4f}  {note}", flush=True)
        print(f"{'':18s} uaplan / ipopt T: {result.horizon / T:.4f}")


def run_uaplan_problem(problem):
    started = time.perf_counter()
    result = uaplan.plan(problem)
    return time.perf_counter() - started, result.cost, result.iterations, result.optimality


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=None, help="the time-optimal cases' RK4 steps (default: "
                                                                   "the task's 300)")
    parser.add_argument("--cases", default=",".join(PAPER) + ",rr_min_torque,pr_min_time")
    args = parser.parse_args()
    chosen = [c for c in CASES if c.name in args.cases.split(",")]
    header = (f"{'case':18s} {'tool':7s} {'cost':>10s} {'iter':>5s} {'median [s]':>10s} {'verified':>8s} "
              f"{'terminal':>9s} {'margin':>8s}  note")
    print(header)
    print("-" * len(header))
    for case in chosen:
        problem = load_problem(case)
        rows = {}
        for name, runner in (("uaplan", run_uaplan), ("ipopt", run_ipopt)):
            runs = [runner(case) for _ in range(args.repeats)]
            elapsed, lam, iterations, cost = runs[-1][:4]
            check = uaplan.verify(problem, lam)
            note = (f"optimality {runs[-1][4]:.1e}" if name == "uaplan"
                    else f"{runs[-1][5]}, graph built in {runs[-1][4]:.2f} s")
            margin = min((b.margin for b in check.bounds), default=np.inf)
            verified = check.success and check.terminal_error < 1e-6 and check.bounds_held
            rows[name] = cost
            print(f"{case.name:18s} {name:7s} {cost:10.4f} {iterations:5d} {statistics.median(r[0] for r in runs):10.3f} "
                  f"{'yes' if verified else 'no':>8s} {check.terminal_error:9.1e} {margin:8.4f}  {note}", flush=True)
        print(f"{'':18s} uaplan / ipopt cost: {rows['uaplan'] / rows['ipopt']:.4f}")
    if "rr_min_torque" in args.cases.split(","):
        torque_case(args.repeats)
    if "pr_min_time" in args.cases.split(","):
        time_optimal_cases(args.repeats, args.steps)


if __name__ == "__main__":
    main()
