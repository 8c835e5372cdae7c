"""The corpus's CI regression guard (benchmarks/corpus.py --guard) fails when a task it lists as
solved stops converging: run against a deliberately broken iteration (every step of the
search 1000 times shorter, patched in by a sitecustomize on the workers' path) it exits 1 and
names the tasks; against the uaplan under test it passes. The corpus's certificates are checked
too: a task's lambda* reaches its goal inside its bounds in scipy's re-simulation."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import OUTSIDE, ROOT

CORPUS = os.path.join(ROOT, "benchmarks", "corpus")
SCRIPT = os.path.join(ROOT, "benchmarks", "corpus.py")
BROKEN = """
import uaplan.step_search as search

_call = search.StepSearch.__call__


def shortened(self, shooting, z, d, *args, **kwargs):
    return _call(self, shooting, z, 1e-3 * d, *args, **kwargs)


search.StepSearch.__call__ = shortened
"""


def guard(tmp_path, tree=None):
    spec = json.load(open(os.path.join(CORPUS, "guard.json")))
    fast = spec["fast"][:2]  # two of the quickest subset tasks
    path = tmp_path / "guard.json"
    path.write_text(json.dumps({"subset": fast, "solved": fast}))
    command = [sys.executable, SCRIPT, "--guard", "--guard-file", str(path), "--quiet", "--timeout", "300"]
    if tree is not None:
        command += ["--tree", str(tree)]
    return fast, subprocess.run(command, capture_output=True, text=True, timeout=900, cwd=OUTSIDE)


@pytest.mark.slow
def test_the_guard_fails_on_a_broken_iteration_and_names_the_tasks(tmp_path):
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "sitecustomize.py").write_text(BROKEN)
    fast, run = guard(tmp_path, broken)
    assert run.returncode == 1, (run.stdout, run.stderr)
    assert "regression" in run.stderr and all(name in run.stderr for name in fast), run.stderr


@pytest.mark.slow
def test_the_guard_passes_on_the_uaplan_under_test(tmp_path):
    fast, run = guard(tmp_path)
    assert run.returncode == 0, (run.stdout, run.stderr)
    assert "2 of 2 subset tasks solved" in run.stdout


def test_the_guard_lists_only_corpus_tasks_and_solved_is_part_of_the_subset():
    spec = json.load(open(os.path.join(CORPUS, "guard.json")))
    names = {n[:-5] for n in os.listdir(os.path.join(CORPUS, "tasks"))}
    assert 30 <= len(spec["subset"]) <= 50 and set(spec["subset"]) <= names
    assert set(spec["solved"]) <= set(spec["subset"]) and set(spec["fast"]) <= set(spec["solved"])


def test_the_corpus_has_300_tasks_each_with_a_certificate():
    certificates = json.load(open(os.path.join(CORPUS, "certificates.json")))["tasks"]
    names = {n[:-5] for n in os.listdir(os.path.join(CORPUS, "tasks")) if n.endswith(".yaml")}
    assert len(names) >= 300 and names == set(certificates)


@pytest.mark.parametrize("index", [0, 1, 2, 3, 4, 5])
def test_a_certificate_reaches_its_goal_inside_its_bounds_in_scipy(index):
    """Six tasks spread over the corpus, re-simulated by scipy's DOP853 on the Python model (the
    generator verified them with the compiled re-simulation)."""
    import uaplan

    certificates = json.load(open(os.path.join(CORPUS, "certificates.json")))["tasks"]
    names = sorted(certificates)
    name = names[index * (len(names) - 1) // 5]
    task = uaplan.load_task(os.path.join(CORPUS, "tasks", name + ".yaml"))
    check = uaplan.verify(task.problem, np.array(certificates[name]["lambda"]), method="scipy")
    assert check.success and check.bounds_held, name
    assert check.terminal_error < task.problem.settings.tolerance, (name, check.terminal_error)
