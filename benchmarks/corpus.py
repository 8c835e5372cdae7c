"""uaplan on the corpus of tasks feasible by construction: solve rate, time profile, failures.

    python benchmarks/corpus.py                                   # every task, this tree
    python benchmarks/corpus.py --tasks 003-rr 017-ur5            # tasks whose names start so
    python benchmarks/corpus.py --base ../before                  # two trees side by side
    python benchmarks/corpus.py --guard                           # the CI regression guard

The corpus (``benchmarks/corpus/``: ``generate.py``, ``tasks/*.yaml``, ``certificates.json``)
holds tasks whose feasibility is known: each has a certificate lambda*, verified when the task
was drawn, that reaches its goal inside its bounds.  A task counts as solved when
``uaplan.plan(task.problem)`` - uaplan's defaults, what a user gets - returns a plan verified by
the dense re-simulation.

Each task is planned in a fresh process, outside the checkout: of the installed uaplan, or with
``--tree``/``--base`` of a tree's (``PYTHONPATH`` set to it, so each imports its own uaplan and
compiled kernel: build it in place first, ``python setup.py build_ext --inplace``), ``--workers`` at a time, and killed after ``--timeout``
seconds (a timeout is a failure).  The time is the task's load and plan inside that process;
(Python's start and ``import uaplan`` are not counted); with ``--base``, the tasks of both trees are interleaved so that the machine's drift falls on
both.  The report gives, per tree, the solve rate, the median and 90th percentile of the time
(a timeout counts as its limit), a performance profile (with two trees: the share solved within
tau times the faster tree's time; with one: within t seconds) and the failures grouped by each
feature of the draw (robot, basis, goal, bound kind, obstacles, difficulty).

``--guard`` plans the fixed subset of ``benchmarks/corpus/guard.json`` and exits 1 naming every
task of its ``solved`` list that no longer solves: that list is what solved at the last landing,
and a change that loses one must change the list in the same commit and say why in its message.
``--write-guard`` rewrites ``solved`` from the run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CORPUS = os.path.join(HERE, "corpus")
GUARD = os.path.join(CORPUS, "guard.json")
#: The ``--tree`` that means the uaplan this Python imports outside the checkout (CI's install).
INSTALLED = "installed"
#: A task still planning after this many seconds is stopped and counted as failed.
TIMEOUT = 120.0

WORKER = r"""
import json, sys, time, warnings
warnings.simplefilter("ignore")
import uaplan
started = time.perf_counter()
out = {"status": "error", "success": False, "iterations": 0, "terminal_error": None, "message": ""}
try:
    task = uaplan.load_task(sys.argv[1])
    result = uaplan.plan(task.problem)
    out.update(status=result.status.value, success=bool(result.success), iterations=int(result.all_iterations),
               terminal_error=float(result.verification.terminal_error),
               message="" if result.success else result.message[:300],
               norms=[float(f"{v:.4g}") for v in result.error_norms], steps=[float(f"{v:.3g}") for v in result.step_sizes])
except uaplan.UaplanError as e:
    out["message"] = f"{type(e).__name__}: {str(e)[:300]}"
out["time"] = time.perf_counter() - started
print("CORPUS-RESULT " + json.dumps(out), flush=True)
"""


def task_names(corpus: str) -> list[str]:
    return sorted(n[:-5] for n in os.listdir(os.path.join(corpus, "tasks")) if n.endswith(".yaml"))


def features(corpus: str) -> dict[str, dict]:
    """Each task's features of the draw (none while the generator is still writing the corpus)."""
    try:
        with open(os.path.join(corpus, "certificates.json"), encoding="utf-8") as f:
            return {name: c["features"] for name, c in json.load(f)["tasks"].items()}
    except FileNotFoundError:
        return {}


def plan_one(tree: str, corpus: str, name: str, timeout: float) -> dict:
    """Plan one task in a fresh process of ``tree``'s uaplan; its outcome."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    if tree == INSTALLED:
        env.pop("PYTHONPATH", None)
    else:
        env["PYTHONPATH"] = os.path.abspath(tree)
    path = os.path.join(corpus, "tasks", name + ".yaml")
    started = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, "-c", WORKER, path], env=env, capture_output=True, text=True,
                              timeout=timeout, cwd=tempfile.gettempdir())
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "success": False, "iterations": None, "time": timeout,
                "wall": time.perf_counter() - started, "message": f"stopped after {timeout:g} s"}
    for line in done.stdout.splitlines():
        if line.startswith("CORPUS-RESULT "):
            out = json.loads(line[len("CORPUS-RESULT "):])
            out["wall"] = time.perf_counter() - started
            return out
    return {"status": "crash", "success": False, "iterations": None, "time": time.perf_counter() - started,
            "wall": time.perf_counter() - started, "message": done.stderr.strip().splitlines()[-1:] or ""}


def run(trees: list[str], corpus: str, names: list[str], workers: int, timeout: float,
        progress: bool = True) -> dict[str, dict[str, dict]]:
    """Every task on every tree (interleaved task by task), ``workers`` processes at a time."""
    jobs = [(tree, name) for name in names for tree in trees]
    results: dict[str, dict[str, dict]] = {tree: {} for tree in trees}
    started = time.perf_counter()
    with ThreadPoolExecutor(workers) as pool:
        futures = {pool.submit(plan_one, tree, corpus, name, timeout): (tree, name) for tree, name in jobs}
        for count, future in enumerate(futures, 1):
            tree, name = futures[future]
            out = results[tree][name] = future.result()
            if progress:
                label = "" if len(trees) == 1 else f"[{trees.index(tree) + 1}] "
                print(f"{count:4d}/{len(jobs)} {label}{name}: {out['status']} in {out['time']:.2f} s "
                      f"({out['iterations']} iterations)  [{time.perf_counter() - started:.0f} s]",
                      file=sys.stderr, flush=True)
    return results


def percentile(values: list[float], q: float) -> float:
    values = sorted(values)
    if not values:
        return float("nan")
    k = (len(values) - 1) * q
    low = int(k)
    high = min(low + 1, len(values) - 1)
    return values[low] + (values[high] - values[low]) * (k - low)


def table(results: dict[str, dict[str, dict]], labels: list[str], feats: dict[str, dict]) -> str:
    """The report as Markdown."""
    trees = list(results)
    names = sorted(results[trees[0]])
    lines = ["| | " + " | ".join(labels) + " |", "|---|" + "---|" * len(trees)]

    def row(title, cells):
        lines.append(f"| {title} | " + " | ".join(cells) + " |")

    solved = {t: [n for n in names if results[t][n]["success"]] for t in trees}
    row("solved and verified", [f"{len(solved[t])} / {len(names)} ({100 * len(solved[t]) / len(names):.1f}%)"
                                for t in trees])
    row("timeouts", [str(sum(results[t][n]["status"] == "timeout" for n in names)) for t in trees])
    times = {t: [results[t][n]["time"] for n in names] for t in trees}
    row("median time, all tasks [s]", [f"{statistics.median(times[t]):.2f}" for t in trees])
    row("90th percentile, all tasks [s]", [f"{percentile(times[t], 0.9):.2f}" for t in trees])
    row("median time, solved [s]", [f"{statistics.median([results[t][n]['time'] for n in solved[t]]):.2f}"
                                     if solved[t] else "-" for t in trees])
    row("total time [s]", [f"{sum(times[t]):.0f}" for t in trees])
    lines.append("")
    if len(trees) > 1:
        lines += ["Performance profile: share of tasks solved within tau times the faster tree's time", "",
                  "| tau | " + " | ".join(labels) + " |", "|---|" + "---|" * len(trees)]
        best = {}
        for n in names:
            ok = [results[t][n]["time"] for t in trees if results[t][n]["success"]]
            best[n] = min(ok) if ok else None
        for tau in (1.0, 1.25, 1.5, 2.0, 4.0, 8.0, 16.0):
            row(f"{tau:g}", [f"{sum(1 for n in names if results[t][n]['success'] and best[n] is not None and results[t][n]['time'] <= tau * best[n] + 1e-12) / len(names):.3f}"
                             for t in trees])
    else:
        lines += ["Share of tasks solved within t seconds", "", "| t [s] | " + labels[0] + " |", "|---|---|"]
        for limit in (0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 120.0):
            row(f"{limit:g}", [f"{sum(1 for n in names if results[t][n]['success'] and results[t][n]['time'] <= limit) / len(names):.3f}"
                               for t in trees])
    lines.append("")
    lines += ["Failures by feature (failed / tasks)", "",
              "| feature | value | " + " | ".join(labels) + " |", "|---|---|" + "---|" * len(trees)]
    for feature in ("robot", "basis", "goal", "bounds", "obstacles", "difficulty"):
        groups = defaultdict(list)
        for n in names:
            value = feats.get(n, {}).get(feature)
            values = (value or ["none"]) if isinstance(value, list) else [value]
            for v in values:
                groups[str(v)].append(n)
        for value, members in sorted(groups.items()):
            cells = [f"{sum(not results[t][n]['success'] for n in members)} / {len(members)}" for t in trees]
            lines.append(f"| {feature} | {value} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def failures(results: dict[str, dict], names: list[str]) -> list[str]:
    return [f"{n}: {results[n]['status']} after {results[n]['iterations']} iterations, {results[n]['time']:.1f} s; "
            f"{str(results[n].get('message', ''))[:160]}" for n in names if not results[n]["success"]]


def write_json(path: str, data) -> None:
    """``data`` as JSON at ``path``, written atomically."""
    directory = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=directory, prefix=".corpus-", suffix=".json")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1)
            f.write("\n")
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def guard(args) -> int:
    with open(args.guard_file, encoding="utf-8") as f:
        spec = json.load(f)
    names = spec["subset"]
    results = run([args.tree], args.corpus, names, args.workers, args.timeout, progress=not args.quiet)[args.tree]
    solved = [n for n in names if results[n]["success"]]
    lost = [n for n in spec["solved"] if not results[n]["success"]]
    print(f"regression guard: {len(solved)} of {len(names)} subset tasks solved; "
          f"{len(spec['solved'])} solved at the last landing")
    if args.write_guard:
        write_json(args.guard_file, {**spec, "solved": solved})
        print(f"{args.guard_file}: solved list rewritten ({len(solved)} tasks)")
        return 0
    gained = [n for n in solved if n not in spec["solved"]]
    if gained:
        print(f"newly solved (add them with --guard --write-guard): {', '.join(gained)}")
    if lost:
        print("regression: these tasks solved at the last landing and do not now:", file=sys.stderr)
        for line in failures(results, lost):
            print(f"  {line}", file=sys.stderr)
        print("(a change that loses them must change benchmarks/corpus/guard.json in the same commit and say why)",
              file=sys.stderr)
        return 1
    return 0


def pick_guard(path: str, per_robot: int, quick: float) -> dict:
    """A guard from a run's ``--json`` file (its last tree, the code that lands): per robot of
    the draw, the first ``per_robot`` tasks by name whose plan took under ``quick`` seconds there,
    solved or not (an unsolved one that starts to solve is reported as newly solved)."""
    with open(path, encoding="utf-8") as f:
        run_data = json.load(f)
    results = run_data["results"][run_data["trees"][-1]]
    feats = features(CORPUS)
    chosen: dict[str, list[str]] = defaultdict(list)
    for name in sorted(results):
        robot = feats.get(name, {}).get("robot", "?")
        if results[name]["time"] < quick and len(chosen[robot]) < per_robot:
            chosen[robot].append(name)
    subset = sorted(n for names in chosen.values() for n in names)
    solved = [n for n in subset if results[n]["success"]]
    fast = sorted(solved, key=lambda n: results[n]["time"])[:2]
    return {"how": f"per robot, the first {per_robot} tasks by name planned in under {quick:g} s at the landing "
                   f"(benchmarks/corpus.py --pick-guard); solved: those that solved then; fast: the two quickest, "
                   "for the guard's own test",
            "subset": subset, "solved": solved, "fast": fast}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--corpus", default=CORPUS, help="the corpus directory (tasks/, certificates.json)")
    parser.add_argument("--tasks", nargs="+", default=None, help="only the tasks whose names start so")
    parser.add_argument("--tree", default=INSTALLED,
                        help="the uaplan tree to run (a checkout with its kernel built in place); default: the "
                             "uaplan this Python has installed")
    parser.add_argument("--base", default=None, help="an earlier tree to run side by side")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=TIMEOUT)
    parser.add_argument("--json", default=None, help="write every task's outcome here")
    parser.add_argument("--guard", action="store_true", help="run the CI regression guard")
    parser.add_argument("--write-guard", action="store_true", help="with --guard: rewrite its solved list")
    parser.add_argument("--guard-file", default=GUARD, help="the guard's subset and solved list")
    parser.add_argument("--quiet", "-q", action="store_true")
    parser.add_argument("--pick-guard", default=None, metavar="RESULTS",
                        help="write the guard's subset and solved list from a run's --json file")
    args = parser.parse_args(argv)
    if args.pick_guard:
        spec = pick_guard(args.pick_guard, per_robot=5, quick=5.0)
        write_json(args.guard_file, spec)
        print(f"{args.guard_file}: {len(spec['subset'])} tasks, {len(spec['solved'])} solved")
        return 0
    if not 1 <= args.workers <= 64 or not 1 <= args.timeout <= 3600:
        parser.error("--workers must be 1 to 64 and --timeout 1 to 3600 s")
    if args.guard:
        return guard(args)
    names = task_names(args.corpus)
    if args.tasks:
        names = [n for n in names if any(n.startswith(p) for p in args.tasks)]
    if not names:
        parser.error("no task matches --tasks")
    trees = [args.tree] if args.base is None else [args.base, args.tree]
    labels = ["this tree"] if args.base is None else [f"base ({os.path.basename(os.path.abspath(args.base))})",
                                                       "this tree"]
    results = run(trees, args.corpus, names, args.workers, args.timeout, progress=not args.quiet)
    if args.json:
        write_json(args.json, {"labels": labels, "trees": trees, "results": results})
    print(table(results, labels, features(args.corpus)))
    for tree, label in zip(trees, labels):
        lines = failures(results[tree], names)
        if lines:
            print(f"\nFailures, {label}:")
            print("\n".join(f"- {line}" for line in lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
