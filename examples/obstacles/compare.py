"""Plan a task with obstacles and the same task without them, and measure both motions' clearance.

    python examples/obstacles/compare.py examples/obstacles/rr_post.yaml [--plot DIR] [--html FILE]

The task's plan must keep every clearance bound at the dense re-simulation's samples (at least
20 001: coal's signed distance at each); the plan without the obstacles (the task with its
``obstacles`` and clearance bounds removed) is measured against the same obstacles, to show it
collides.  Prints one line per plan; --plot writes the figures of the plan with obstacles.
"""

import argparse
import copy
import os
import time

import uaplan
from uaplan.task import read_yaml, task_from_mapping


def clearance(problem, scene, states):
    """The smallest signed distance of every moving link to every obstacle at each state."""
    every = uaplan.Clearance(scene, ["all", "all"], 0.0)
    return every.values(states).min(axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task")
    parser.add_argument("--plot", metavar="DIR")
    parser.add_argument("--html", metavar="FILE")
    args = parser.parse_args()
    data = read_yaml(args.task)
    base = os.path.dirname(os.path.abspath(args.task))
    task = task_from_mapping(data, base, args.task)
    free_data = copy.deepcopy(data)
    free_data.pop("obstacles")
    free_data["bounds"] = [b for b in data.get("bounds", []) if "distance" not in b]
    free = task_from_mapping(free_data, base)
    for name, t in (("with obstacles", task), ("without", free)):
        started = time.perf_counter()
        result = uaplan.plan(t.problem)
        elapsed = time.perf_counter() - started
        v = result.verification
        d = clearance(t.problem, task.scene, v.x)
        lower = min((b.lower for b in task.problem.bounds if b.kind == "distance"), default=0.0)
        print(f"{name:15s} {result.status.value:10s} {result.all_iterations:4d} iterations {elapsed:7.1f} s  "
              f"terminal error {v.terminal_error:.2e}  samples {len(v.t)}  least distance {d.min():+.4f} m "
              f"(bound {lower:g})", flush=True)
        if name == "with obstacles" and args.plot:
            for path in uaplan.plot_result(task.problem, result, args.plot, scene=task.scene):
                print("  figure", path)
        if name == "with obstacles" and args.html:
            print("  animation", uaplan.export_html(task.problem, result, task.urdf, args.html, scene=task.scene))


if __name__ == "__main__":
    main()
