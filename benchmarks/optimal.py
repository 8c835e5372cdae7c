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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cases", default=",".join(PAPER))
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


if __name__ == "__main__":
    main()
