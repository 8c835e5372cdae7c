"""What an obstacle costs per iteration: the corpus's obstacle tasks against their obstacle-free twins.

    python benchmarks/obstacle_cost.py [--repeats 5] [--tasks 320 325]

An iteration of the imbalanced Jacobian algorithm costs about one integration of the motion
with its sensitivities (the step search's trials are forward passes, a third of that).  For each
corpus task with obstacles (``benchmarks/corpus/``), that integration at lambda0 on the task's own
automatic grid is timed on the task as written and on its twin - the same task without its
obstacles and clearance bounds -, interleaved, medians of ``--repeats``.  The twin runs on the
compiled kernel; a task with a clearance bound runs on the Python kernel (the compiled one has
no clearance), which is what the ratio shows; the twin on the Python kernel as well tells the
kernel's share from the clearance's.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import warnings

import numpy as np
import yaml

import uaplan

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def twins(corpus: str, prefixes: list[str]):
    """(name, task, twin) of each obstacle task of the corpus whose name starts with a prefix."""
    with open(os.path.join(corpus, "certificates.json"), encoding="utf-8") as f:
        tasks = json.load(f)["tasks"]
    tasks_dir = os.path.join(corpus, "tasks")
    for name, certificate in sorted(tasks.items()):
        if not certificate["features"]["obstacles"] or (prefixes and not name.startswith(tuple(prefixes))):
            continue
        path = os.path.join(tasks_dir, name + ".yaml")
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
        free = {k: v for k, v in data.items() if k != "obstacles"}
        bounds = [b for b in data.get("bounds", []) if "distance" not in b]
        if bounds:
            free["bounds"] = bounds
        else:
            free.pop("bounds", None)
        task = uaplan.load_task(path).problem
        twin = uaplan.task_from_mapping(free, tasks_dir).problem.with_settings(
            steps=task.settings.steps, integrator=task.settings.integrator, automatic=task.settings.automatic)
        yield name, task, twin


def timed(problem, repeats: int) -> list[float]:
    shooting, lam = problem.end_point_map(), np.asarray(problem.initial, float)
    shooting(lam, jacobian=True)  # warm
    out = []
    for _ in range(repeats):
        started = time.perf_counter()
        shooting(lam, jacobian=True)
        out.append(time.perf_counter() - started)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--tasks", nargs="*", default=[])
    parser.add_argument("--corpus", default=CORPUS)
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    print("| task | steps | kernels (task / twin) | with obstacles [ms] | twin [ms] | ratio | twin, Python kernel [ms] "
          "| ratio to it |")
    print("|---|---|---|---|---|---|---|---|")
    ratios = []
    for name, task, twin in twins(args.corpus, args.tasks):
        slow = twin.with_settings(kernel="python", steps=task.settings.steps, integrator=task.settings.integrator,
                                  automatic=task.settings.automatic)
        a, b, c = [], [], []
        for _ in range(args.repeats):  # interleaved
            a += timed(task, 1)
            b += timed(twin, 1)
            c += timed(slow, 1)
        ta, tb, tc = statistics.median(a), statistics.median(b), statistics.median(c)
        ratios.append(ta / tb)
        print(f"| {name} | {task.settings.steps} | {task.end_point_map().kernel} / {twin.end_point_map().kernel} "
              f"| {1e3 * ta:.1f} | {1e3 * tb:.1f} | {ta / tb:.1f}x | {1e3 * tc:.1f} | {ta / tc:.1f}x |", flush=True)
    if ratios:
        print(f"\nmedian ratio {statistics.median(ratios):.1f}x over {len(ratios)} tasks "
              f"(range {min(ratios):.1f}x to {max(ratios):.1f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
