"""Fuzzing the boundaries: mutated task files and result files through the command line.

Hypothesis (derandomized, a fixed number of examples, so CI is reproducible and fast) replaces
one entry of a valid task file - or of a valid result file - with a hostile value: another type,
a huge or tiny size, NaN and infinities in every spelling, pi expressions that overflow, recurse
or turn complex, lists where a name is expected, YAML aliases.  Each run drives the CLI's
``main()`` in-process and must end with exit 0, 1 or 2, no traceback, a message of bounded size,
in bounded time, and with nothing written on exit 2.  A few subprocess runs under a memory limit
check that no input makes the process grow past it.
"""

import copy
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from conftest import URDF  # noqa: E402
from uaplan.cli import main  # noqa: E402
from uaplan.result import load_result  # noqa: E402

BASE = {
    "robot": {"urdf": os.path.join(URDF, "rr.urdf"), "passive": ["elbow"], "friction": {"elbow": 0.15},
              "mass_scale": {"shoulder": 1.02}},
    "horizon": 2.0,
    "start": {"shoulder": [0, 0], "elbow": ["pi/4", 0]},
    "goal": {"shoulder": [0, 0], "elbow": ["-pi/4", 0]},
    "bounds": [{"joint": "shoulder", "quantity": "velocity", "lower": -7.5, "upper": 7.5}],
    "control": {"basis": "fourier", "harmonics": 3},
    "objective": {"control_effort": {"weight": 1.0, "weights": {"shoulder": 2.0}}, "torque_effort": 0.1},
    "solver": {"gamma": 0.5, "steps": 60, "max_iterations": 2, "integrator": "rk4", "refinements": 0,
               "optimality_tolerance": 1e-6, "penalty_step": 1000.0, "grow_obstacles": 2},
}

HOSTILE = [
    None, True, False, 0, -1, 1, 2, 10**9, 10**400, 1e308, -1e308, 1e-320, 0.5, -0.0,
    "", "abc", "nan", "NaN", "inf", "-inf", ".inf", "1e999", "pi/0", "(-8)**(1/3)", "10.0**400",
    "2**2**2**2**2", "+".join(["pi"] * 60), "(" * 60 + "1" + ")" * 60, "__import__('os')", "x" * 5000,
    [], [1], [1, 2], [1, 2, 3], ["pi", 0], [[1, 2]], [None], ["rk4"], {"a": 1}, {}, [{"joint": "all"}],
    list(range(20000)),
]


def paths(value, prefix=()):
    """Every key path of a nested mapping / list."""
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from paths(v, prefix + (i,))


PATHS = [p for p in paths(BASE) if p]


def mutate(path, value, base=None):
    """A copy of ``base`` (default BASE) with the entry at ``path`` set to ``value``."""
    data = copy.deepcopy(BASE if base is None else base)
    node = data
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return data


def assert_clean_exit(code, err, before, after, started, limit=30.0):
    assert code in (0, 1, 2), (code, err)
    assert "Traceback" not in err and "internal error" not in err, err
    assert len(err) < 2000, err[:300]
    assert time.monotonic() - started < limit
    if code == 2:
        assert after == before, (before, after)


def run_cli(capsys, directory, text, argv, limit=30.0):
    """Write the task text, run ``main(argv + [task])``-style arguments (``{task}`` and ``{dir}``
    filled in), check the exit, and return (code, files after)."""
    task = directory / "task.yaml"
    task.write_text(text, encoding="utf-8")
    before = sorted(os.listdir(directory))
    started = time.monotonic()
    code = main([a.format(task=task, dir=directory) for a in argv])
    after = sorted(os.listdir(directory))
    assert_clean_exit(code, capsys.readouterr().err, before, after, started, limit)
    return code, before, after


@settings(max_examples=150, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_task_files(tmp_path_factory, capsys, path, value):
    run_cli(capsys, tmp_path_factory.mktemp("fuzz"), yaml.safe_dump(mutate(path, value)), ["check", "{task}"])


#: A free horizon, a time-optimal objective and a tracking section: their entries are fuzzed on
#: top of BASE.
FREE = {**BASE, "horizon": {"min": 1.0, "max": 3.0, "initial": 2.0},
        "objective": {"duration": 1.0, "control_effort": {"weight": 0.1}},
        "tracking": {"state": [10, 10, 10, 10], "control": 0.01, "final": 1000, "rate": 500, "input": "torque"}}
FREE_PATHS = [p for p in paths(FREE) if p and p[0] in ("horizon", "objective", "tracking")]


@settings(max_examples=60, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(FREE_PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_free_horizon_task_files(tmp_path_factory, capsys, path, value):
    solve_checked(tmp_path_factory, capsys, mutate(path, value, FREE))


def solve_checked(tmp_path_factory, capsys, data):
    """``uaplan solve`` on the task ``data``: a clean exit, and a result written exactly when it
    planned (exit 0 or 1)."""
    argv = ["solve", "{task}", "-o", "{dir}/r.npz", "--quiet"]
    code, before, after = run_cli(capsys, tmp_path_factory.mktemp("fuzz"), yaml.safe_dump(data), argv, limit=60.0)
    if code in (0, 1):
        assert after == sorted(before + ["r.npz"])


@settings(max_examples=40, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_task_files_through_solve(tmp_path_factory, capsys, path, value):
    code, before, after = run_cli(capsys, tmp_path_factory.mktemp("fuzz"), yaml.safe_dump(mutate(path, value)),
                                  ["solve", "{task}", "-o", "{dir}/r.npz", "--quiet"], limit=60.0)
    if code in (0, 1):
        assert after == sorted(before + ["r.npz"])


#: Obstacles of every shape and clearance bounds (to an obstacle, to all, self-collision): their
#: entries are fuzzed on top of BASE, through check and a 2-iteration solve.
OBSTACLES = {**BASE, "obstacles": [
    {"name": "post", "shape": "sphere", "radius": 0.05, "position": [0.05, 0.3, 0]},
    {"name": "wall", "shape": "box", "size": [0.1, 0.4, 0.2], "position": [-0.5, 0.0, 0], "rpy": [0, 0, 0.3]},
    {"name": "bar", "shape": "capsule", "radius": 0.03, "length": 0.3, "position": [0.0, -0.8, 0], "rpy": [1.57, 0, 0]},
    {"name": "can", "shape": "cylinder", "radius": 0.05, "length": 0.2, "position": [-0.4, -0.6, 0]},
    {"name": "floor", "shape": "halfspace", "normal": [0, 0, 1], "offset": -0.5}],
    "bounds": BASE["bounds"] + [{"distance": ["all", "post"], "lower": 0.02}, {"distance": ["link2", "all"]},
                                {"distance": ["link1", "link2"], "lower": -0.1}]}
OBSTACLE_PATHS = [p for p in paths(OBSTACLES) if p and (p[0] == "obstacles" or p[:2] in (("bounds", 1), ("bounds", 2),
                                                                                          ("bounds", 3))
                                                         or p == ("solver", "grow_obstacles"))]


@settings(max_examples=30, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(OBSTACLE_PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_obstacles(tmp_path_factory, capsys, path, value):
    solve_checked(tmp_path_factory, capsys, mutate(path, value, OBSTACLES))


#: A three-link arm with its wrist locked (robot.locked): the lock's entries, and the joints it
#: leaves, fuzzed through check and a 2-iteration solve.
LOCKED = {**BASE, "robot": {"urdf": os.path.join(URDF, "rrr.urdf"), "passive": ["elbow"], "locked": {"wrist": 0.3}}}
LOCKED_PATHS = [p for p in paths(LOCKED) if p[:2] in (("robot", "locked"), ("robot", "passive"))]


@settings(max_examples=30, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(LOCKED_PATHS), value=st.sampled_from(HOSTILE + ["wrist", "elbow", "shoulder", -1e3]))
def test_mutated_locked_joints(tmp_path_factory, capsys, path, value):
    solve_checked(tmp_path_factory, capsys, mutate(path, value, LOCKED))


#: BASE without its discretization keys: the automatic grid (uaplan/discretization.py), whose
#: checks may grow it within the two iterations, under every mutation of the rest.
AUTOMATIC = {**BASE, "solver": {k: v for k, v in BASE["solver"].items() if k not in ("steps", "integrator")}}
AUTOMATIC_PATHS = [p for p in paths(AUTOMATIC) if p and p[0] != "objective"]


@settings(max_examples=40, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(AUTOMATIC_PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_automatic_task_files_through_solve(tmp_path_factory, capsys, path, value):
    data = mutate(path, value, AUTOMATIC)
    code, before, after = run_cli(capsys, tmp_path_factory.mktemp("fuzz"), yaml.safe_dump(data),
                                  ["solve", "{task}", "-o", "{dir}/r.npz", "--quiet"], limit=60.0)
    if code in (0, 1):
        assert after == sorted(before + ["r.npz"])


#: A sweep over BASE (written beside it as base.yaml): every entry of the sweep file is fuzzed,
#: through ``uaplan batch`` with one local worker.
SWEEP = {"task": "base.yaml", "vary": {"horizon": [2.0, 2.1], "robot.friction.elbow": {"from": 0.1, "to": 0.2, "num": 2},
                                       "start.elbow[0]": {"uniform": [0.7, 0.8], "samples": 1}},
         "combine": "grid", "seed": 0, "continuation": "horizon"}
SWEEP_PATHS = [p for p in paths(SWEEP) if p]


@settings(max_examples=30, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(path=st.sampled_from(SWEEP_PATHS), value=st.sampled_from(HOSTILE))
def test_mutated_sweep_files_through_batch(tmp_path_factory, capsys, path, value):
    directory = tmp_path_factory.mktemp("fuzz")
    (directory / "base.yaml").write_text(yaml.safe_dump(BASE), encoding="utf-8")
    data = mutate(path, value, SWEEP)
    argv = ["batch", "{task}", "-o", "{dir}/out", "--workers", "1", "--quiet", "--no-plot"]
    code, before, after = run_cli(capsys, directory, yaml.safe_dump(data), argv, limit=60.0)
    if code in (0, 1):
        assert "manifest.csv" in os.listdir(directory / "out")


@pytest.fixture(scope="module")
def finished_batch(tmp_path_factory):
    """A finished batch of the SWEEP above (4 tasks): the directory a --resume reads back."""
    directory = tmp_path_factory.mktemp("batch")
    (directory / "base.yaml").write_text(yaml.safe_dump(BASE), encoding="utf-8")
    (directory / "sweep.yaml").write_text(yaml.safe_dump(SWEEP), encoding="utf-8")
    assert main(["batch", str(directory / "sweep.yaml"), "-o", str(directory / "out"), "--workers", "1", "-q",
                 "--no-plot"]) in (0, 1)
    return directory


CELLS = ["", "abc", "nan", "-1", "1e999", "True", "pending", "error", "converged", "../../etc/passwd",
         "task-0000.npz", "x" * 200_000, "\x00", "warm", "1,2", '"']


@settings(max_examples=40, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_mutated_batch_directories_through_resume(finished_batch, tmp_path_factory, capsys, data):
    """--resume reads back what a batch wrote: a manifest cell, a whole line, sweep.json, a journal
    or a result file changed must end in exit 0, 1 or 2, never a traceback; 0 or 1 leave a whole
    manifest whose done rows all have their result file."""
    import csv
    import shutil

    root = tmp_path_factory.mktemp("fuzz")
    for name in ("base.yaml", "sweep.yaml"):
        shutil.copy(finished_batch / name, root / name)
    out = root / "out"
    shutil.copytree(finished_batch / "out", out)
    manifest = out / "manifest.csv"
    lines = manifest.read_text().splitlines()
    how = data.draw(st.sampled_from(["cell", "line", "state", "journal", "result"]))
    if how == "cell":
        rows = list(csv.reader(lines))
        i = data.draw(st.integers(0, len(rows) - 1))
        j = data.draw(st.integers(0, len(rows[i]) - 1))
        rows[i][j] = data.draw(st.sampled_from(CELLS))
        with open(manifest, "w", newline="") as f:
            csv.writer(f).writerows(rows)
    elif how == "line":
        i = data.draw(st.integers(0, len(lines) - 1))
        change = data.draw(st.sampled_from(["drop", "twice", "cut"]))
        lines = lines[:i] + ([] if change == "drop" else [lines[i]] * 2 if change == "twice" else [lines[i][:7]]) \
            + lines[i + 1:]
        manifest.write_text("\n".join(lines) + "\n")
    elif how == "state":
        (out / "sweep.json").write_text(data.draw(st.sampled_from(["", "{", "[]", '{"format": 1}', "x" * 3_000_000])))
    elif how == "journal":
        entry = {"task": data.draw(st.sampled_from([0, 3, -1, 99, "0", None])),
                 "row": data.draw(st.sampled_from([{}, {"status": "converged"}, None, "x"]))}
        (out / "journal.jsonl").write_text(json.dumps(entry) + "\n" + data.draw(st.sampled_from(["", "{", "\x00"])))
    else:
        name = data.draw(st.sampled_from(sorted(n for n in os.listdir(out) if n.endswith(".npz"))))
        (out / name).write_bytes(data.draw(st.sampled_from([b"", b"PK", os.urandom(64)])))
    before = {n: (out / n).read_bytes() for n in sorted(os.listdir(out))}
    started = time.monotonic()
    code = main(["batch", str(root / "sweep.yaml"), "-o", str(out), "--resume", "--workers", "1", "-q", "--no-plot"])
    err = capsys.readouterr().err
    after = {n: (out / n).read_bytes() for n in sorted(os.listdir(out))}
    assert_clean_exit(code, err, before, after, started, limit=60.0)
    if code in (0, 1):
        with open(manifest, newline="") as f:
            rows = list(csv.DictReader(f))
        assert [r["task"] for r in rows] == ["0", "1", "2", "3"]
        for r in rows:
            assert r["status"] != "pending"
            if r["status"] != "error":
                load_result(os.path.join(out, r["result"]))


@settings(max_examples=30, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(text=st.sampled_from([
    "robot: &r {urdf: x}\nhorizon: *r\n",
    "a: &a [1,1,1,1,1,1,1,1,1]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
    "robot: [*c,*c,*c,*c,*c,*c,*c,*c,*c]\n",
    "[" * 5000 + "]" * 5000, "{" * 3000, "horizon: !!python/object:os.system [ls]\n", "\x00\x01\x02",
    "robot:\n  urdf: x\nrobot:\n  urdf: y\n", "- 1\n- 2\n", "just a string", "horizon: 1\n" * 3,
    "\ufeffrobot: {}\n", "robot: {urdf: /dev/zero, passive: [a]}\nhorizon: 1\nstart: {}\ngoal: {}\ncontrol: {}\n",
]), extra=st.sampled_from(["", "\n# comment\n", "\nhorizon: 1\n"]))
def test_hostile_yaml_texts(tmp_path_factory, capsys, text, extra):
    code, _, _ = run_cli(capsys, tmp_path_factory.mktemp("fuzz"), text + extra,
                         ["solve", "{task}", "-o", "{dir}/r.npz"])
    assert code == 2


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    directory = tmp_path_factory.mktemp("saved")
    task = directory / "task.yaml"
    task.write_text(yaml.safe_dump(BASE))
    result = directory / "r.npz"
    assert main(["solve", str(task), "-o", str(result), "--quiet"]) in (0, 1)
    with np.load(result) as data:
        arrays = dict(data)
    return str(task), arrays, result.read_bytes()


ARRAY_MUTATIONS = [
    lambda a: np.zeros(0), lambda a: np.full_like(a, np.nan) if a.dtype.kind == "f" else a,
    lambda a: a.astype(str), lambda a: a.reshape(-1)[:1], lambda a: np.array(a.tolist() * 2),
    lambda a: np.zeros((2, 2, 2)), lambda a: np.array("text"), lambda a: np.array(True),
    lambda a: a[::-1].copy() if a.ndim else a, lambda a: np.full_like(a, np.inf) if a.dtype.kind == "f" else a,
]


@settings(max_examples=60, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_mutated_result_files(saved, tmp_path_factory, capsys, data):
    task, arrays, raw = saved
    directory = tmp_path_factory.mktemp("fuzz")
    result = directory / "r.npz"
    how = data.draw(st.sampled_from(["array", "drop", "bytes", "truncate"]))
    if how in ("array", "drop"):
        key = data.draw(st.sampled_from(sorted(arrays)))
        changed = dict(arrays)
        if how == "drop":
            changed.pop(key)
        else:
            changed[key] = data.draw(st.sampled_from(ARRAY_MUTATIONS))(arrays[key])
        np.savez(result, **changed)
    elif how == "bytes":
        blob = bytearray(raw)
        for _ in range(data.draw(st.integers(1, 8))):
            blob[data.draw(st.integers(0, len(blob) - 1))] = data.draw(st.integers(0, 255))
        result.write_bytes(bytes(blob))
    else:
        result.write_bytes(raw[: data.draw(st.integers(0, len(raw) - 1))])
    before = sorted(os.listdir(directory))
    started = time.monotonic()
    code = main(["plot", task, str(result), "--out", str(directory / "figs")])
    err = capsys.readouterr().err
    assert_clean_exit(code, err, before, sorted(os.listdir(directory)), started)


@pytest.fixture(scope="module")
def logged(saved, tmp_path_factory):
    """A run log of the saved plan (a closed-loop trial written by uaplan track --log)."""
    task, _, raw = saved
    directory = tmp_path_factory.mktemp("logged")
    result = directory / "r.npz"
    result.write_bytes(raw)
    log = directory / "run.csv"
    assert main(["track", task, str(result), "--rate", "100", "--trials", "1", "--log", str(log)]) == 0
    return task, str(result), log.read_text()


LOG_MUTATIONS = ["nan", "inf", "", "x", "1e999", "1,2", "-0", "0x10", " ", "\x00"]


@settings(max_examples=40, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_mutated_run_logs_through_identify(logged, tmp_path_factory, capsys, data):
    """A run log with a cell, a header name, a line or its bytes changed: uaplan identify exits
    cleanly, and writes no task on exit 2."""
    task, result, text = logged
    lines = text.splitlines()
    how = data.draw(st.sampled_from(["cell", "header", "drop", "duplicate", "truncate", "bytes"]))
    row = data.draw(st.integers(1, len(lines) - 1))
    if how == "cell":
        cells = lines[row].split(",")
        cells[data.draw(st.integers(0, len(cells) - 1))] = data.draw(st.sampled_from(LOG_MUTATIONS))
        lines[row] = ",".join(cells)
    elif how == "header":
        names = lines[0].split(",")
        names[data.draw(st.integers(0, len(names) - 1))] = data.draw(st.sampled_from(["", "t", "x.q", "K.a", "q"]))
        lines[0] = ",".join(names)
    elif how == "drop":
        del lines[row]
    elif how == "duplicate":
        lines.insert(row, lines[row])
    elif how == "truncate":
        lines = lines[: data.draw(st.integers(0, 4))]
    blob = ("\n".join(lines) + "\n").encode()
    if how == "bytes":
        blob = bytearray(blob)
        blob[data.draw(st.integers(0, len(blob) - 1))] = data.draw(st.integers(0, 255))
        blob = bytes(blob)
    directory = tmp_path_factory.mktemp("fuzz")
    log = directory / "run.csv"
    log.write_bytes(blob)
    before = sorted(os.listdir(directory))
    started = time.monotonic()
    code = main(["identify", task, str(log), "--result", result, "-o", str(directory / "identified.yaml")])
    assert_clean_exit(code, capsys.readouterr().err, before, sorted(os.listdir(directory)), started)


# ------------------------------------------------------------------------------------------------
MEMORY_LIMIT = 3 << 30  # bytes of address space a subprocess may take (pinocchio and numpy need ~1 GiB)


def _limited():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


@pytest.mark.parametrize("path, value", [
    (("control", "harmonics"), 10**9), (("solver", "steps"), 10**9), (("solver", "segments"), 100000),
    (("horizon",), 1e9), (("control", "initial"), list(range(20000))),
])
def test_sizes_refused_in_a_memory_limited_process(tmp_path, path, value):
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(mutate(path, value)))
    started = time.monotonic()
    run = subprocess.run([sys.executable, "-m", "uaplan.cli", "check", str(task)], capture_output=True, text=True,
                         preexec_fn=_limited, timeout=120, cwd=str(tmp_path))
    assert run.returncode == 2, run.stderr
    assert "Traceback" not in run.stderr and len(run.stderr) < 1000
    assert time.monotonic() - started < 60


# ---- the kernel's URDF reader ------------------------------------------------------------------
#: Hostile edits of a valid URDF: truncation, a byte changed, an attribute's value replaced.
URDF_VALUES = ["nan", "inf", "-1e308", "1e400", "", "x", "0 0", "1 2 3 4", "-0", "1e-320", "\x00", "\u00e9" * 50]


@settings(max_examples=60, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))
@given(cut=st.integers(0, 4000), flip=st.integers(0, 4000), byte=st.integers(0, 255),
       attribute=st.sampled_from(["xyz", "rpy", "value", "ixx", "iyy", "mass", "damping", "lower", "effort"]),
       value=st.sampled_from(URDF_VALUES), kind=st.sampled_from(["cut", "flip", "value"]))
def test_a_mutated_urdf_reads_as_the_python_bindings_read_it_or_is_refused(tmp_path_factory, cut, flip, byte,
                                                                         attribute, value, kind):
    """The compiled reader on hostile URDF text: the same tree as Pinocchio's Python parser, or a
    ModelError from both (never a crash, never an answer where the bindings refuse)."""
    import re

    from uaplan import ModelError, Robot
    from uaplan.kernel import urdf_reader

    if urdf_reader() is None:
        pytest.skip("the compiled kernel with its URDF reader is not built")
    import pinocchio as pin

    text = open(os.path.join(URDF, "rr.urdf"), encoding="utf-8").read()
    if kind == "cut":
        text = text[:cut % (len(text) + 1)]
    elif kind == "flip":
        i = flip % len(text)
        text = text[:i] + chr(byte) + text[i + 1:]
    else:
        text = re.sub(rf'{attribute}="[^"]*"', f'{attribute}="{value}"', text, count=1)
    path = tmp_path_factory.mktemp("urdf") / "r.urdf"
    path.write_text(text, encoding="utf-8", errors="replace")
    try:
        compiled = Robot.from_urdf(str(path), ["elbow"])
    except ModelError:
        compiled = None
    try:
        reference = Robot(pin.buildModelFromXML(path.read_text(encoding="utf-8", errors="replace")), ["elbow"])
    except (ModelError, ValueError, RuntimeError):
        reference = None
    assert (compiled is None) == (reference is None)
    if compiled is not None and reference is not None:
        assert compiled.tree.same_as(reference.tree)
