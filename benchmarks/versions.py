"""uaplan against an earlier uaplan on the peers benchmark's cases, side by side in one run.

    git worktree add ../base <commit>  &&  (cd ../base && python setup.py build_ext --inplace)
    python benchmarks/versions.py --base ../base [--rounds 3 --repeats 3]

Each round runs the earlier tree, then this one, in fresh processes (PYTHONPATH set to the tree,
so each imports its own uaplan and compiled kernel) and times ``uaplan.plan`` on every case of
``benchmarks/peers.py`` in its three uaplan configurations (the task files' RK4 x 1000, rk8 x 40,
and rk8 x 40 with 4 shooting segments), ``repeats`` times each.  Alternating the trees round by
round spreads the machine's drift over both; the table gives the median of rounds x repeats
plans per tree, their ratio, and the iterations, which must agree where the numbers are meant to
be unchanged.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

CONFIGURATIONS = {
    "task file": {},
    "rk8x40": {"integrator": "rk8", "steps": 40},
    "ms4": {"integrator": "rk8", "steps": 40, "segments": 4},
}

WORKER = """
import json, sys, time, warnings
sys.path.insert(0, {benchmarks!r})
warnings.simplefilter("ignore")
import peers, uaplan
configurations, repeats = json.loads({configurations!r}), {repeats}
out = {{}}
for case in peers.CASES:
    for name, settings in configurations.items():
        problem = peers.load_problem(case)
        if settings:
            problem = problem.with_settings(**settings)
        uaplan.plan(problem)  # warm: the kernel is built and spot-checked once per robot
        times = []
        for _ in range(repeats):
            started = time.perf_counter()
            result = uaplan.plan(problem)
            times.append(time.perf_counter() - started)
        out[case.name + " / " + name] = {{"times": times, "iterations": int(result.iterations),
                                          "verified": bool(result.success)}}
print(json.dumps(out))
"""


def run_tree(tree: str, repeats: int) -> dict:
    code = WORKER.format(benchmarks=HERE, configurations=json.dumps(CONFIGURATIONS), repeats=repeats)
    env = dict(os.environ, PYTHONPATH=os.path.abspath(tree))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", required=True, help="a checkout of the earlier uaplan, its kernel built in place")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    trees = {"base": args.base, "this": ROOT}
    runs: dict[str, dict[str, dict]] = {name: {} for name in trees}
    for r in range(args.rounds):
        for name, tree in trees.items():
            for key, row in run_tree(tree, args.repeats).items():
                entry = runs[name].setdefault(key, {"times": [], "iterations": row["iterations"],
                                                    "verified": row["verified"]})
                entry["times"] += row["times"]
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr, flush=True)
    header = f"{'case / configuration':44s} {'base [ms]':>9s} {'this [ms]':>9s} {'this/base':>9s} {'iterations':>11s}"
    print(header)
    print("-" * len(header))
    for key, base in runs["base"].items():
        this = runs["this"][key]
        a, b = statistics.median(base["times"]), statistics.median(this["times"])
        same = "same" if base["iterations"] == this["iterations"] else f"{base['iterations']} -> {this['iterations']}"
        print(f"{key:44s} {1e3 * a:9.2f} {1e3 * b:9.2f} {b / a:9.2f} {same:>11s}"
              + ("" if this["verified"] else "  (not verified)"))


if __name__ == "__main__":
    main()
