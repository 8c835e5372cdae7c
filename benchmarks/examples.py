"""Baseline timings of the shipped examples: iterations, wall time, time per iteration, verification.

    python benchmarks/examples.py [--repeats N] [examples/*.yaml ...]

Prints one table row per task.  Speed targets are shown here, never asserted in tests.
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
        "iterations": result.iterations,
        "attempts": result.attempts,
        "median_s": statistics.median(times),
        "per_iteration_ms": 1e3 * result.elapsed / max(result.iterations, 1),
        "terminal_error": result.verification.terminal_error,
        "worst_bound": "" if bound is None else f"{bound.label} in [{bound.minimum:.3f}, {bound.maximum:.3f}]",
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", help="task files (default: every examples/*.yaml)")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    tasks = args.tasks or sorted(glob.glob(os.path.join(EXAMPLES, "*.yaml")))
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
