"""Batches: the throughput of 1 and 2 local workers, and continuation against cold starts.

    python benchmarks/batch.py [--repeats 3] [--angles 20] [--frictions 10]

The sweep is the issue's: the paper's PR-bar with friction (examples/pr_friction.yaml, its
own rk4 x 1000 grid) over a grid of pendulum goal angles 1.2 .. 1.9 rad x friction 0 .. 0.02
(200 tasks by default), continued along the goal angle.  Each repeat runs it with 1 worker and
with 2, interleaved (this machine's timings drift), the whole ``uaplan.batch`` call timed
(worker start-up, validation, every result and manifest write included); then once with cold
starts on 2 workers.  Every run must give the same statuses and lambdas as the first (the chains
decide every start, not the workers).  Speed is shown here, never asserted in a test.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time

import numpy as np

import uaplan
from uaplan.sweep import sweep_from_mapping

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(os.path.dirname(HERE), "examples")


def the_sweep(angles: int, frictions: int):
    return sweep_from_mapping({"task": "pr_friction.yaml", "vary": {
        "goal.pendulum[0]": {"from": 1.2, "to": 1.9, "num": angles},
        "robot.friction.pendulum": {"from": 0.0, "to": 0.02, "num": frictions}}}, EXAMPLES)


def run(sweep, workers: int, root: str, label: str):
    out = os.path.join(root, label)
    started = time.perf_counter()
    table = uaplan.batch(sweep, out, workers=workers, plot=False)
    wall = time.perf_counter() - started
    lambdas = [np.load(os.path.join(out, r)).get("lambda") if r else None for r in table["result"]]
    return table, wall, lambdas


def same(a, b) -> bool:
    return list(a[0]["status"]) == list(b[0]["status"]) and all(
        (x is None and y is None) or (x is not None and y is not None and np.array_equal(x, y)) for x, y in zip(a[2], b[2]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--angles", type=int, default=20)
    parser.add_argument("--frictions", type=int, default=10)
    args = parser.parse_args()
    sweep = the_sweep(args.angles, args.frictions)
    n = len(sweep)
    print(f"# {platform.python_version()}, {os.cpu_count()} cores; {n} tasks, {len(sweep.chains())} chains")
    walls = {1: [], 2: []}
    reference = None
    with tempfile.TemporaryDirectory() as root:
        for repeat in range(args.repeats):
            for workers in (1, 2):
                outcome = run(sweep, workers, root, f"r{repeat}w{workers}")
                walls[workers].append(outcome[1])
                reference = reference or outcome
                assert same(outcome, reference), "a run's statuses or lambdas differ from the first run's"
                print(f"repeat {repeat}, {workers} worker(s): {outcome[1]:.1f} s", flush=True)
        cold = run(sweep.replace(continuation=None), 2, root, "cold")
    warm_table = reference[0]
    cold_table = cold[0]
    print()
    print("| workers | wall time (median) | tasks / s | speed-up |")
    print("|---|---|---|---|")
    base = statistics.median(walls[1])
    for workers in (1, 2):
        wall = statistics.median(walls[workers])
        print(f"| {workers} | {wall:.1f} s ({', '.join(f'{w:.1f}' for w in walls[workers])}) | {n / wall:.2f} | "
              f"{base / wall:.2f}x |")
    print()
    print("| starts | verified | iterations in all | median per task | wall time, 2 workers |")
    print("|---|---|---|---|---|")
    for name, table, wall in (("continuation", warm_table, statistics.median(walls[2])),
                              ("cold", cold_table, cold[1])):
        iterations = table["iterations"]
        print(f"| {name} | {table.succeeded} / {n} | {int(iterations.sum())} | {statistics.median(iterations):.0f} | "
              f"{wall:.1f} s |")
    starts = list(warm_table["start"])
    print(f"\ncontinuation: {starts.count('warm')} warm starts, {starts.count('warm, then cold')} fell back to cold, "
          f"{starts.count('cold')} chain heads")


if __name__ == "__main__":
    main()
