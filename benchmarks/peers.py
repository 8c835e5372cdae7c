"""uaplan against the trajectory optimizers a user would pick instead, on the same tasks.

    pip install ".[bench]"
    python benchmarks/peers.py [--repeats 5] [--cases pr_frictionless,rr_friction]
    python benchmarks/peers.py --whole-process [--repeats 5]

The tools run interleaved, each repeat every tool once, and each row is the median (and min) of
its repeats.  ``uaplan defaults`` is each task written without discretization keys
(``integrator``, ``steps``, ``segments``, ``kernel``): what uaplan chooses itself
(uaplan/discretization.py).
``--whole-process`` times what a user waits for, each run a fresh interpreter: ``uaplan solve``
on the defaults task (imports, model, solve, its own verification) against a whole CasADi +
IPOPT script (imports casadi and numpy only, builds the NLP, solves); the answers are then
checked by the shared checker, outside the timing.  Run it as a user installs uaplan (a fresh
virtual environment, ``pip install ".[bench]"``, from outside the checkout): an editable
install's import finder costs every process of both tools, and a run inside the checkout imports
the checkout's ``uaplan`` in the timed processes.

Every tool's answer is judged by one shared checker: the control it returns is applied to the same
Pinocchio model (uaplan's control system, PFL of M and N) and re-simulated with scipy's DOP853 at
tight tolerances, interval by interval for piecewise-constant controls; verified means terminal
error < 1e-6 and every bound held.  Peers:

* CasADi + IPOPT, direct multiple shooting, N = 100 intervals with 4 RK4 sub-steps each,
  piecewise-constant u, dynamics written symbolically from the paper's closed forms (Sec. 4),
  hard terminal equality, state bounds on the shooting nodes, minimum integral of u^2.

Crocoddyl FDDP is not run here: its 3.2.1 wheel silently drops gravity beside pin 4.1.0, which
uaplan uses; benchmarks/peer_crocoddyl.py runs it in its own environment (benchmarks/README.md).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.integrate import solve_ivp

import uaplan

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
EXAMPLES = os.path.join(ROOT, "examples")
VERIFIED = 1e-6


@dataclass
class Case:
    name: str
    task: str
    bound_override: tuple[float, float] | None = None  # binding variant: tighter bound


CASES = [
    Case("pr_frictionless", "pr_frictionless.yaml"),
    Case("pr_friction", "pr_friction.yaml"),
    Case("rr_frictionless", "rr_frictionless.yaml"),
    Case("rr_friction", "rr_friction.yaml"),
    Case("pr_friction_binding", "pr_friction.yaml", (-0.35, 0.35)),
    Case("rr_frictionless_binding", "rr_frictionless.yaml", (-3.0, 3.0)),
]


def defaults_task(case: Case, directory: str) -> str:
    """The case's task file without discretization keys (and without ``max_iterations: 1000``,
    the default): the paper's robot, horizon, start, goal, bound, harmonics, lambda0, gamma and
    tolerance, written into ``directory``; its path."""
    import yaml

    from uaplan.discretization import unpinned

    with open(os.path.join(EXAMPLES, case.task)) as f:
        data = unpinned(yaml.safe_load(f))
    data["robot"]["urdf"] = os.path.normpath(os.path.join(EXAMPLES, data["robot"]["urdf"]))
    data["solver"].pop("max_iterations", None)
    if case.bound_override is not None:
        data["bounds"][0].update(lower=case.bound_override[0], upper=case.bound_override[1])
    path = os.path.join(directory, f"{case.name}.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(data, f)
    return path


def load_problem(case: Case, task: str | None = None) -> uaplan.Problem:
    problem = uaplan.load_task(task or os.path.join(EXAMPLES, case.task)).problem
    if case.bound_override is not None:
        (bound,) = problem.bounds
        tight = uaplan.Bound(bound.index, *case.bound_override, bound.label)
        problem = uaplan.Problem(problem.robot, problem.start, problem.goal, problem.basis, [tight],
                                 problem.initial, problem.settings)
    return problem


# ---- the shared checker --------------------------------------------------------------------------
@dataclass
class Check:
    verified: bool
    terminal_error: float
    worst_bound: str
    iteration_time: float | None = None  # uaplan: the solve without its own dense verification


def check(problem: uaplan.Problem, control: Callable[[float], np.ndarray], breakpoints: np.ndarray) -> Check:
    """Dense re-simulation of a control on the task's own model, interval by interval."""
    system = problem.system
    x = np.array(problem.start, dtype=float)
    samples = []
    for a, b in zip(breakpoints[:-1], breakpoints[1:]):
        mid = 0.5 * (a + b)
        sol = solve_ivp(lambda t, y: system.dynamics(y, control(t if a < t < b else mid)), (a, b), x,
                        method="DOP853", rtol=1e-11, atol=1e-12, dense_output=True)
        if not sol.success or not np.all(np.isfinite(sol.y[:, -1])):
            return Check(False, math.inf, "diverged")
        samples.append(sol.sol(np.linspace(a, b, 50)).T)
        x = sol.y[:, -1]
    path = np.concatenate(samples)
    error = float(np.linalg.norm(x - problem.goal))
    held, worst = True, []
    for bound in problem.bounds:
        values = path[:, bound.index]
        held &= bool(values.min() >= bound.lower and values.max() <= bound.upper)
        worst.append(f"{bound.label} [{values.min():.3f}, {values.max():.3f}]")
    return Check(held and error < VERIFIED, error, "; ".join(worst))


# ---- uaplan --------------------------------------------------------------------------------------
def run_uaplan(case: Case, task: str | None = None, **settings):
    started = time.perf_counter()
    problem = load_problem(case, task)
    if settings:
        problem = problem.with_settings(**settings)
    build = time.perf_counter() - started
    started = time.perf_counter()
    result = uaplan.plan(problem)
    solve = time.perf_counter() - started
    coefficients = result.lam.reshape(problem.robot.m, problem.basis.n_functions)

    def control(t):
        return coefficients @ problem.basis.values(t)

    checked = check(problem, control, np.linspace(0.0, problem.horizon, 21))
    checked.iteration_time = result.elapsed
    return build, solve, result.iterations, checked


# ---- CasADi + IPOPT ------------------------------------------------------------------------------
#: The paper's closed-form f + G u (Sec. 4) as CasADi source, shared by the in-process peer and
#: the whole-process script: given ``ca``, ``x``, ``u``, the friction ``eps`` and ``pr`` (PR-bar
#: or RR-bar), it defines ``f``.
CLOSED_FORM = """
if pr:
    g, l2, m2 = 9.81, 0.2, 0.1
    ddq2 = -g / l2 * ca.cos(x[2]) - eps * x[3] / (l2**2 * m2) + ca.sin(x[2]) / l2 * u
else:
    l1, l2, m2 = 0.5, 0.5, 0.5
    ddq2 = (-3 * l1 * x[1] ** 2 * ca.sin(x[2]) / (2 * l2) - 3 * eps * x[3] / (l2**2 * m2)
            - (3 * l1 * ca.cos(x[2]) + 2 * l2) / (2 * l2) * u)
f = ca.Function("f", [x, u], [ca.vertcat(x[1], u, x[3], ddq2)])
"""


def _closed_form(case: Case, problem: uaplan.Problem):
    """f + G u of the paper's Sec. 4, symbolically; friction from the task's model."""
    import casadi as ca

    names = dict(ca=ca, x=ca.SX.sym("x", 4), u=ca.SX.sym("u"), eps=float(problem.robot.damping_b[0]),
                 pr=case.task.startswith("pr"))
    exec(CLOSED_FORM, names)
    return names["f"]


def run_casadi(case: Case, intervals: int = 100, substeps: int = 4):
    import casadi as ca

    started = time.perf_counter()
    problem = load_problem(case)
    f = _closed_form(case, problem)
    T = problem.horizon
    h = T / intervals / substeps
    xs, us = ca.SX.sym("x", 4), ca.SX.sym("u")
    y = xs
    for _ in range(substeps):
        k1 = f(y, us)
        k2 = f(y + h / 2 * k1, us)
        k3 = f(y + h / 2 * k2, us)
        k4 = f(y + h * k3, us)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    step = ca.Function("step", [xs, us], [y])
    X = ca.SX.sym("X", 4, intervals + 1)
    U = ca.SX.sym("U", intervals)
    constraints = [X[:, 0] - problem.start]
    for k in range(intervals):
        constraints.append(step(X[:, k], U[k]) - X[:, k + 1])
    constraints.append(X[:, intervals] - problem.goal)
    objective = ca.sumsqr(U) * (T / intervals)
    variables = ca.vertcat(ca.vec(X), U)
    lower = -np.inf * np.ones(variables.shape[0])
    upper = np.inf * np.ones(variables.shape[0])
    for bound in problem.bounds:
        for k in range(intervals + 1):
            lower[4 * k + bound.index] = bound.lower
            upper[4 * k + bound.index] = bound.upper
    solver = ca.nlpsol("solver", "ipopt", {"x": variables, "f": objective, "g": ca.vertcat(*constraints)},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-10})
    guess = np.concatenate([np.linspace(problem.start, problem.goal, intervals + 1).ravel(), np.zeros(intervals)])
    build = time.perf_counter() - started
    started = time.perf_counter()
    solution = solver(x0=guess, lbx=lower, ubx=upper, lbg=0, ubg=0)
    solve = time.perf_counter() - started
    iterations = int(solver.stats()["iter_count"])
    controls = np.array(solution["x"][-intervals:]).ravel()
    grid = np.linspace(0.0, T, intervals + 1)

    def control(t):
        return np.array([controls[min(int(t / T * intervals), intervals - 1)]])

    return build, solve, iterations, check(problem, control, grid)


# ---- whole processes -------------------------------------------------------------------------------
#: A whole CasADi + IPOPT script as a user would write it: the same transcription as run_casadi,
#: importing casadi and numpy only; the case's numbers come as JSON on the command line, the
#: controls go to a .npy file.
CASADI_SCRIPT = """
import json, sys
import casadi as ca
import numpy as np
c = json.loads(sys.argv[1])
N, M, T, eps, pr = 100, 4, c["T"], c["eps"], c["pr"]
x, u = ca.SX.sym("x", 4), ca.SX.sym("u")
""" + CLOSED_FORM + """h = T / N / M
y = x
for _ in range(M):
    k1 = f(y, u); k2 = f(y + h / 2 * k1, u); k3 = f(y + h / 2 * k2, u); k4 = f(y + h * k3, u)
    y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
step = ca.Function("step", [x, u], [y])
X, U = ca.SX.sym("X", 4, N + 1), ca.SX.sym("U", N)
g = [X[:, 0] - c["start"]] + [step(X[:, k], U[k]) - X[:, k + 1] for k in range(N)] + [X[:, N] - c["goal"]]
lower, upper = -np.inf * np.ones(5 * N + 4), np.inf * np.ones(5 * N + 4)
lower[c["index"]:4 * (N + 1):4], upper[c["index"]:4 * (N + 1):4] = c["lower"], c["upper"]
solver = ca.nlpsol("s", "ipopt", {"x": ca.vertcat(ca.vec(X), U), "f": ca.sumsqr(U) * (T / N), "g": ca.vertcat(*g)},
                   {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-10})
guess = np.concatenate([np.linspace(c["start"], c["goal"], N + 1).ravel(), np.zeros(N)])
solution = solver(x0=guess, lbx=lower, ubx=upper, lbg=0, ubg=0)
np.save(c["out"], np.array(solution["x"][-N:]).ravel())
"""

#: ``uaplan solve`` as the console script runs it.
UAPLAN_CLI = "from uaplan.cli import console; console()"


def _wall(command: list[str]) -> tuple[float, int]:
    started = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return time.perf_counter() - started, done.returncode


def whole_process(chosen: list[Case], repeats: int) -> None:
    """Wall time of whole processes, interleaved repeat by repeat (module docstring)."""
    # byte-compiled as pip installs it (a checkout run with PYTHONDONTWRITEBYTECODE=1 would
    # otherwise compile every edited module in every run)
    subprocess.run([sys.executable, "-m", "compileall", "-q", os.path.dirname(uaplan.__file__)], check=True)
    print(f"whole processes, median and min of {repeats} interleaved runs each; verified by the shared checker")
    header = f"{'tool':28s} {'case':24s} {'verified':8s} {'median [s]':>10s} {'min [s]':>8s}  exit"
    print(header)
    print("-" * len(header))
    with tempfile.TemporaryDirectory() as directory:
        for case in chosen:
            task = defaults_task(case, directory)
            problem = load_problem(case, task)
            (bound,) = problem.bounds
            numbers = dict(T=problem.horizon, eps=float(problem.robot.damping_b[0]), pr=case.task.startswith("pr"),
                           start=list(map(float, problem.start)), goal=list(map(float, problem.goal)),
                           index=int(bound.index), lower=float(bound.lower), upper=float(bound.upper),
                           out=os.path.join(directory, f"{case.name}_casadi.npy"))
            result = os.path.join(directory, f"{case.name}.npz")
            commands = {
                "uaplan solve (defaults)": [sys.executable, "-c", UAPLAN_CLI, "solve", task, "-o", result, "--quiet"],
                "casadi+ipopt script": [sys.executable, "-c", CASADI_SCRIPT, json.dumps(numbers)],
            }
            times: dict[str, list[float]] = {name: [] for name in commands}
            codes: dict[str, int] = {}
            for _ in range(repeats):
                for name, command in commands.items():
                    elapsed, codes[name] = _wall(command)
                    times[name].append(elapsed)
            lam = uaplan.load_result(result).lam.reshape(problem.robot.m, problem.basis.n_functions)
            controls = np.load(numbers["out"])
            intervals, T = controls.size, problem.horizon
            checks = {
                "uaplan solve (defaults)": check(problem, lambda t: lam @ problem.basis.values(t),
                                                 np.linspace(0.0, T, 21)),
                "casadi+ipopt script": check(problem, lambda t: np.array([controls[min(int(t / T * intervals),
                                                                                      intervals - 1)]]),
                                             np.linspace(0.0, T, intervals + 1)),
            }
            for name in commands:
                print(f"{name:28s} {case.name:24s} {'yes' if checks[name].verified else 'no':8s} "
                      f"{statistics.median(times[name]):10.3f} {min(times[name]):8.3f}  {codes[name]}", flush=True)
            ratio = statistics.median(times["uaplan solve (defaults)"]) / statistics.median(times["casadi+ipopt script"])
            print(f"{'':28s} {case.name:24s} whole uaplan process / whole CasADi script: {ratio:.2f}x the time")


# ---- the table -----------------------------------------------------------------------------------
def measure(tools: dict, case: Case, repeats: int) -> dict:
    """Every tool on ``case``, interleaved repeat by repeat (each repeat runs every tool once), so
    that a slow spell of this machine falls on all of them instead of on one tool's repeats."""
    runs: dict[str, list] = {name: [] for name in tools}
    for _ in range(repeats):
        for name, runner in tools.items():
            runs[name].append(runner(case))
    return {name: _summary(results) for name, results in runs.items()}


def _summary(results: list) -> dict:
    """One tool's row from its runs' (build, time, iterations, check)."""
    times = [r[1] for r in results]
    iteration_times = [r[1] if r[3].iteration_time is None else r[3].iteration_time for r in results]
    build, _, iterations, result = results[-1]
    return {"build": build, "median": statistics.median(times), "min": min(times),
            "iterations": iterations, "check": result, "iteration_median": statistics.median(iteration_times)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--cases", default=",".join(c.name for c in CASES))
    parser.add_argument("--whole-process", action="store_true",
                        help="time whole processes: uaplan solve on the defaults task against a CasADi script")
    args = parser.parse_args()
    chosen = [c for c in CASES if c.name in args.cases.split(",")]
    if args.whole_process:
        whole_process(chosen, args.repeats)
        return
    directory = tempfile.mkdtemp()
    tools = {
        "uaplan": run_uaplan,  # the task files' settings: RK4, 1000 steps
        # the task without discretization keys: uaplan's own choice
        "uaplan defaults": lambda case: run_uaplan(case, defaults_task(case, directory)),
        "uaplan rk8x40": lambda case: run_uaplan(case, integrator="rk8", steps=40),
        # multiple shooting, 4 segments of 10 rk8 steps (solver.segments: 4)
        "uaplan ms4": lambda case: run_uaplan(case, integrator="rk8", steps=40, segments=4),
    }
    try:
        import casadi  # noqa: F401

        tools["casadi+ipopt"] = run_casadi
    except ImportError:
        print("casadi not installed (pip install '.[bench]'): CasADi peer skipped")
    header = (f"{'tool':15s} {'case':24s} {'verified':8s} {'iter':>5s} {'median [s]':>10s} {'min [s]':>8s} "
              f"{'build [s]':>9s} {'terminal error':>14s}  worst bound")
    print(header)
    print("-" * len(header))
    for case in chosen:
        rows = measure(tools, case, args.repeats)
        for name, row in rows.items():
            c = row["check"]
            print(f"{name:15s} {case.name:24s} {'yes' if c.verified else 'no':8s} {row['iterations']:5d} "
                  f"{row['median']:10.3f} {row['min']:8.3f} {row['build']:9.3f} {c.terminal_error:14.2e}  {c.worst_bound}",
                  flush=True)
        ours = [row for name, row in rows.items() if name.startswith("uaplan") and row["check"].verified]
        mine = min((row["median"] for row in ours), default=math.nan)
        bare = min((row["iteration_median"] for row in ours), default=math.nan)
        defaults = rows["uaplan defaults"]
        for name, row in rows.items():
            if not name.startswith("uaplan"):
                print(f"{'':15s} {case.name:24s} fastest verified uaplan / {name}: {mine / row['median']:.2f}x the time "
                      f"({bare / row['median']:.2f}x without uaplan's own verification)")
                print(f"{'':15s} {case.name:24s} uaplan defaults ({'verified' if defaults['check'].verified else 'NOT verified'})"
                      f" / {name}: {defaults['median'] / row['median']:.2f}x the time "
                      f"({defaults['iteration_median'] / row['median']:.2f}x without uaplan's own verification)")


if __name__ == "__main__":
    main()
