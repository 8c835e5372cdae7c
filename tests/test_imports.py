"""Import-time laziness (docs/contributing.md, "Imports"): a command imports only what it uses.

Each check runs a fresh interpreter and looks at ``sys.modules`` afterwards, so it fails the day a
module-level import of something heavy creeps back in (timing is measured in benchmarks/, not
asserted here)."""

import json
import os
import subprocess
import sys

import pytest

from conftest import EXAMPLES

#: Never imported by ``import uaplan.cli`` (the interpreter and argparse are all it needs).
NOT_AT_IMPORT = ("numpy", "pinocchio", "scipy", "matplotlib", "meshcat", "yaml", "trimesh", "yourdfpy",
                 "uaplan.task", "uaplan.problem", "uaplan.planner")
#: Never imported by a plain ``uaplan solve`` (no --plot, --html or --play; Fourier basis, the
#: default dense re-simulation).
NOT_IN_SOLVE = ("scipy", "matplotlib", "meshcat", "trimesh", "yourdfpy", "uaplan.plots", "uaplan.playback",
                "uaplan.closed_loop", "uaplan.identification",
                "numpy.ma", "numpy.random",  # (70 and 27 ms: np.unique and a seeded generator pulled them in)
                "statistics", "difflib")  # (8 and 2 ms: the crawl rule's median, a message's suggestion)


def _modules(code: str, cwd) -> list[str]:
    run = subprocess.run([sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
                         capture_output=True, text=True, cwd=str(cwd), timeout=300)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout.strip().splitlines()[-1])


def _heavy(modules, names):
    return sorted({m for m in modules for n in names if m == n or m.startswith(n + ".")})


def test_importing_the_command_line_imports_nothing_heavy(tmp_path):
    assert _heavy(_modules("import uaplan.cli", tmp_path), NOT_AT_IMPORT) == []


def test_importing_uaplan_is_lazy_and_every_name_still_resolves(tmp_path):
    assert _heavy(_modules("import uaplan", tmp_path), NOT_AT_IMPORT) == []
    import uaplan

    for name in uaplan.__all__:
        assert getattr(uaplan, name) is not None, name
    assert set(uaplan.__all__) - {"__version__"} <= set(dir(uaplan))


@pytest.mark.parametrize("example", ["pr_frictionless.yaml", "rr_actuator_limits.yaml"])  # rk4 x 1000; automatic
def test_a_plain_solve_imports_no_plotting_no_playback_and_no_scipy(tmp_path, example):
    task = os.path.join(EXAMPLES, example)
    code = (f"from uaplan.cli import main\n"
            f"assert main(['solve', {task!r}, '-o', 'r.npz', '--quiet']) == 0")
    modules = _modules(code, tmp_path)
    assert "uaplan.planner" in modules  # it did plan
    assert _heavy(modules, NOT_IN_SOLVE) == []
