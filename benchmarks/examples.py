"""Baseline timings of the shipped examples: iterations, wall time, time per iteration, verification.

    python benchmarks/examples.py [--repeats N] [examples/*.yaml ...]
    python benchmarks/examples.py --defaults [--repeats 9]

Prints one table row per task; without task files, every shipped example (examples/*.yaml and
examples/obstacles/*.yaml; the obstacle tasks take 5-260 s a plan).  Iterations are counted in
all, every attempt and obstacle-growth stage (ms/iter is the kept plan's own).  ``--defaults``
plans every task twice per repeat, interleaved: with its own settings ("tuned") and with its
discretization keys (integrator, steps, segments, kernel) removed, uaplan's own choice; it prints
both medians and their ratio.  Speed targets are shown here, never asserted in tests.
"""

from __future__ import annotations

import argparse
import glob
import os
import platform
import statistics
import time

import uaplan

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(os.path.dirname(HERE), "examples")
#: Initial guesses an example is meant to be run with (``uaplan solve --restarts K``).
RESTARTS = {"rr_friction_restarts.yaml": 4}


def run(path: str, repeats: int) -> dict:
    task = uaplan.load_task(path)
    times, result = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        result = uaplan.plan(task.problem, restarts=RESTARTS.get(os.path.basename(path), 1))
        times.append(time.perf_counter() - started)
    bound = result.verification.bounds[0] if result.verification.bounds else None
    return {
        "task": os.path.basename(path),
        "status": result.status.value,
        "iterations": result.total_iterations,
        "attempts": result.attempts,
        "median_s": statistics.median(times),
        "per_iteration_ms": 1e3 * result.elapsed / max(result.iterations, 1),
        "terminal_error": result.verification.terminal_error,
        "worst_bound": "" if bound is None else f"{bound.label} in [{bound.minimum:.3f}, {bound.maximum:.3f}]",
    }


def without_keys(path: str) -> "uaplan.Task":
    """The task at ``path`` with its discretization keys removed."""
    import yaml

    from uaplan.discretization import unpinned

    with open(path) as f:
        data = unpinned(yaml.safe_load(f))
    return uaplan.task_from_mapping(data, base_dir=os.path.dirname(os.path.abspath(path)))


def defaults(tasks: list[str], repeats: int) -> None:
    """Tuned settings against uaplan's own choice, interleaved repeat by repeat."""
    print(f"median of {repeats} interleaved runs, planning plus verification; 'defaults': the task without "
          f"{', '.join(uaplan.discretization.KEYS)}")
    header = (f"{'task':28s} {'tuned':22s} {'iter':>5s} {'time [s]':>9s}   {'defaults (final grid)':32s} "
              f"{'iter':>5s} {'time [s]':>9s} {'ratio':>6s}")
    print(header)
    print("-" * len(header))
    for path in tasks:
        name = os.path.basename(path)
        problems = {"tuned": uaplan.load_task(path).problem, "defaults": without_keys(path).problem}
        times: dict[str, list[float]] = {k: [] for k in problems}
        results = {}
        for _ in range(repeats):
            for label, problem in problems.items():
                started = time.perf_counter()
                results[label] = uaplan.plan(problem, restarts=RESTARTS.get(name, 1))
                times[label].append(time.perf_counter() - started)
        tuned, auto = results["tuned"], results["defaults"]
        t, a = statistics.median(times["tuned"]), statistics.median(times["defaults"])

        def grid(result) -> str:
            s = result.problem.settings
            return (f"{s.integrator} x {s.steps}{uaplan.discretization.uneven(s)}"
                    + (f" x {s.segments}" if s.segments > 1 else ""))
        flag = lambda r: "" if r.success else f" {r.status.value}"  # noqa: E731
        print(f"{name:28s} {grid(tuned) + flag(tuned):22s} {tuned.total_iterations:5d} {t:9.3f}   "
              f"{grid(auto) + flag(auto):32s} {auto.total_iterations:5d} {a:9.3f} {a / t:6.2f}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", help="task files (default: every examples/*.yaml)")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--defaults", action="store_true",
                        help="each task with its settings and without its discretization keys, interleaved")
    args = parser.parse_args()
    tasks = args.tasks or [path for pattern in ("*.yaml", os.path.join("obstacles", "*.yaml"))
                           for path in sorted(glob.glob(os.path.join(EXAMPLES, pattern)))]
    if args.defaults:
        defaults(tasks, args.repeats)
        return
    print(f"uaplan {uaplan.__version__}, Python {platform.python_version()}, {platform.machine()}, "
          f"{os.cpu_count()} cores; median of {args.repeats} run(s), planning plus verification")
    header = f"{'task':28s} {'status':10s} {'tries':>5s} {'iter':>5s} {'time [s]':>9s} {'ms/iter':>8s} {'verified error':>15s}  worst bound"
    print(header)
    print("-" * len(header))
    for path in tasks:
        r = run(path, args.repeats)
        print(f"{r['task']:28s} {r['status']:10s} {r['attempts']:5d} {r['iterations']:5d} {r['median_s']:9.2f} "
              f"{r['per_iteration_ms']:8.1f} {r['terminal_error']:15.2e}  {r['worst_bound']}", flush=True)


if __name__ == "__main__":
    main()
