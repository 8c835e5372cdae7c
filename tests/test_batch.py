"""Batches: a dozen PR-bar tasks planned by local processes, threads and a real Dask cluster,
killed and resumed; every answer checked against an independent one (the other executor's, a
scipy re-simulation of a result, cold starts)."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import yaml

from conftest import DATA, EXAMPLES, OUTSIDE
import uaplan
from uaplan.batches import run_task
from uaplan.cli import main
from uaplan.result import load_result
from uaplan.sweep import load_sweep

SWEEP = os.path.join(DATA, "sweep_pr.yaml")
pytestmark = pytest.mark.slow


def rows(directory):
    with open(os.path.join(directory, "manifest.csv"), newline="") as f:
        return list(csv.DictReader(f))


def lambdas(directory):
    return [np.load(os.path.join(directory, r["result"]))["lambda"] for r in rows(directory)]


def uaplan_batch(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "uaplan.cli", "batch", *args], capture_output=True, text=True,
                          timeout=600, cwd=OUTSIDE, **kwargs)


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("batch") / "two")
    run = uaplan_batch(SWEEP, "-o", out, "--workers", "2", "--parquet")
    assert run.returncode == 0, run.stderr
    return out


def test_the_subprocesses_run_the_uaplan_under_test():
    """The batch's command line, its local workers and Dask's workers import this uaplan, with
    the same kernel: a checkout's sources ahead of the installed package would plan with the
    Python kernel, and no lambda would equal the in-process runs' to the last bit."""
    from uaplan.kernel import describe

    code = "import uaplan, uaplan.kernel; print(uaplan.__file__); print(uaplan.kernel.describe())"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=OUTSIDE)
    assert run.stdout.splitlines() == [uaplan.__file__, describe()], run.stderr


def test_every_task_is_planned_verified_and_written(two_workers):
    manifest = rows(two_workers)
    assert [r["task"] for r in manifest] == [str(i) for i in range(12)]
    assert list(manifest[0]) == ["task", "goal.pendulum[0]", "robot.friction.pendulum", "start", "status", "success",
                                 "iterations", "time", "terminal_error", "margin", "cost", "result", "message"]
    assert {r["status"] for r in manifest} == {"converged"}
    assert all(float(r["terminal_error"]) <= 1e-6 and float(r["margin"]) > 0 for r in manifest)
    assert [r["start"] for r in manifest[:3]] == ["cold"] * 3 and {r["start"] for r in manifest[3:]} == {"warm"}
    for r in manifest:  # each row's file is an ordinary result of its own task
        saved = load_result(os.path.join(two_workers, r["result"]))
        assert saved.success
    assert os.path.getsize(os.path.join(two_workers, "summary.png")) > 10_000
    assert not [n for n in os.listdir(two_workers) if n.startswith(".")]  # no temporary file left
    state = json.load(open(os.path.join(two_workers, "sweep.json")))
    assert state["tasks"] == 12 and state["continuation"] == "goal.pendulum[0]"


def test_a_result_reaches_its_goal_in_a_scipy_re_simulation(two_workers):
    """Task 11 (goal 1.75 rad, friction 0.02): u = P(t) lambda through the PFL dynamics with
    scipy's RK45, independent of the planner's integrators and its dense re-simulation."""
    from scipy.integrate import solve_ivp

    sweep = load_sweep(SWEEP)
    task = uaplan.task_from_mapping(sweep.tasks()[11].data, sweep.base_dir)
    problem = task.problem
    lam = np.load(os.path.join(two_workers, rows(two_workers)[11]["result"]))["lambda"]
    coefficients = lam.reshape(problem.robot.m, problem.basis.n_functions)
    system = problem.system

    def f(t, x):
        return system.dynamics(x, (problem.basis.values(np.array([t])) @ coefficients.T)[0])

    end = solve_ivp(f, (0, problem.basis.horizon), problem.start, rtol=1e-10, atol=1e-12).y[:, -1]
    np.testing.assert_allclose(end, [0, 0, 1.75, 0], atol=1e-5)  # (cart, its velocity, pendulum, its velocity)


def test_the_parquet_manifest_holds_the_same_table(two_workers):
    pq = pytest.importorskip("pyarrow.parquet")
    table = pq.read_table(os.path.join(two_workers, "manifest.parquet")).to_pydict()
    manifest = rows(two_workers)
    assert table["task"] == list(range(12))
    assert table["status"] == [r["status"] for r in manifest]
    np.testing.assert_array_equal(table["iterations"], [int(r["iterations"]) for r in manifest])
    np.testing.assert_array_equal(table["goal.pendulum[0]"], [float(r["goal.pendulum[0]"]) for r in manifest])


def test_one_worker_threads_and_the_python_api_give_the_same_plans(two_workers, tmp_path):
    one = str(tmp_path / "one")
    run = uaplan_batch(SWEEP, "-o", one, "--workers", "1", "--no-plot", "-q")
    assert run.returncode == 0, run.stderr
    assert [r["status"] for r in rows(one)] == [r["status"] for r in rows(two_workers)]
    for a, b in zip(lambdas(one), lambdas(two_workers)):
        np.testing.assert_array_equal(a, b)
    with ThreadPoolExecutor(2) as pool:
        table = uaplan.batch(SWEEP, str(tmp_path / "threads"), executor=pool, plot=False)
    assert isinstance(table, uaplan.Table) and table.succeeded == 12 and table.interrupted is None
    assert table["success"].all() and table["iterations"].dtype.kind == "i"
    np.testing.assert_allclose(table["goal.pendulum[0]"], np.repeat([1.4, 1.4 + 0.35 / 3, 1.4 + 0.7 / 3, 1.75], 3))
    for a, b in zip(lambdas(str(tmp_path / "threads")), lambdas(two_workers)):
        np.testing.assert_array_equal(a, b)


def test_continuation_takes_fewer_iterations_than_cold_starts(two_workers, tmp_path):
    cold = uaplan.batch(load_sweep(SWEEP).replace(continuation=None), str(tmp_path / "cold"), workers=2, plot=False)
    warm = rows(two_workers)
    assert cold.succeeded == 12 and set(cold["start"]) == {"cold"}
    assert sum(int(r["iterations"]) for r in warm) < 0.6 * cold["iterations"].sum()
    # the chains' first tasks start cold either way: the same plans
    for r, c in zip(warm[:3], list(cold)[:3]):
        assert int(r["iterations"]) == c["iterations"]


def test_an_existing_batch_needs_resume_and_the_same_sweep(two_workers, tmp_path, capsys):
    before = {n: os.stat(os.path.join(two_workers, n)).st_mtime_ns for n in os.listdir(two_workers)}
    assert main(["batch", SWEEP, "-o", two_workers, "-q"]) == 2
    assert "--resume" in capsys.readouterr().err
    other = tmp_path / "other.yaml"
    other.write_text(yaml.safe_dump({"task": os.path.join(EXAMPLES, "pr_friction.yaml"),
                                     "vary": {"goal.pendulum[0]": [1.4, 1.5]}}))
    assert main(["batch", str(other), "-o", two_workers, "--resume", "-q"]) == 2
    assert "another sweep" in capsys.readouterr().err
    assert main(["batch", SWEEP, "-o", two_workers, "--resume", "--seed", "3", "-q"]) == 2
    after = {n: os.stat(os.path.join(two_workers, n)).st_mtime_ns for n in os.listdir(two_workers)}
    assert after == before  # nothing written


def test_resume_replans_only_missing_or_broken_results(two_workers, tmp_path, capsys):
    import shutil

    copy = str(tmp_path / "copy")
    shutil.copytree(two_workers, copy)
    names = [r["result"] for r in rows(copy)]
    os.remove(os.path.join(copy, names[4]))
    with open(os.path.join(copy, names[7]), "r+b") as f:
        f.truncate(200)
    kept = {n: os.stat(os.path.join(copy, n)).st_mtime_ns for n in names if n not in (names[4], names[7])}
    assert main(["batch", SWEEP, "-o", copy, "--resume", "--workers", "2", "-q", "--parquet"]) == 0
    assert {n: os.stat(os.path.join(copy, n)).st_mtime_ns for n in kept} == kept
    for a, b in zip(lambdas(copy), lambdas(two_workers)):
        np.testing.assert_array_equal(a, b)


def _workers_of(pid):
    """The worker processes a batch started: its children running multiprocessing's spawn_main."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                command = f.read().replace(b"\0", b" ")
        except (OSError, ValueError, IndexError):
            continue
        if parent == pid and b"spawn_main" in command:
            found.append(int(entry))
    return found


def _done(directory):
    """Tasks finished so far: the journal's lines (the manifest is rewritten only every 2 s)."""
    try:
        with open(os.path.join(directory, "journal.jsonl")) as f:
            return sum(line.endswith("}\n") for line in f)
    except OSError:
        return 0


def test_a_killed_worker_then_resume_plans_every_task_exactly_once(tmp_path):
    out = str(tmp_path / "killed")
    process = subprocess.Popen([sys.executable, "-m", "uaplan.cli", "batch", SWEEP, "-o", out, "--workers", "2",
                                "-q", "--no-plot"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               cwd=OUTSIDE)
    try:
        deadline = time.monotonic() + 120
        while _done(out) < 2 and time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.01)
        victims = _workers_of(process.pid)
        assert victims and process.poll() is None, "the batch ended before a worker could be killed"
        os.kill(victims[0], signal.SIGKILL)
        stdout, stderr = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 1, stderr
    assert "--resume" in stderr and "worker" in stderr
    first = rows(out)
    finished = {r["result"]: os.stat(os.path.join(out, r["result"])).st_mtime_ns for r in first
                if r["status"] != "pending"}
    assert 2 <= len(finished) < 12
    for name in finished:
        assert load_result(os.path.join(out, name)).success  # what was written is whole
    run = uaplan_batch(SWEEP, "-o", out, "--resume", "--workers", "2", "-q")
    assert run.returncode == 0, run.stderr
    second = rows(out)
    assert [r["status"] for r in second] == ["converged"] * 12
    assert len({r["result"] for r in second}) == 12
    for name, stamp in finished.items():  # done once: the resumed run did not plan them again
        assert os.stat(os.path.join(out, name)).st_mtime_ns == stamp
    assert not [n for n in os.listdir(out) if n.startswith(".")]


def test_a_killed_batch_loses_no_finished_task(tmp_path):
    """The main process killed outright (a lost machine): the manifest may lag its last rewrite,
    but the journal holds every finished task's row, and its workers do not outlive it."""
    out = str(tmp_path / "lost")
    process = subprocess.Popen([sys.executable, "-m", "uaplan.cli", "batch", SWEEP, "-o", out, "--workers", "2",
                                "-q", "--no-plot"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               cwd=OUTSIDE)
    deadline = time.monotonic() + 120
    journal = os.path.join(out, "journal.jsonl")
    while time.monotonic() < deadline and process.poll() is None:
        if os.path.exists(journal) and len(open(journal).read().splitlines()) >= 3:
            break
        time.sleep(0.01)
    workers = _workers_of(process.pid)
    process.kill()
    process.communicate(timeout=60)
    lines = [json.loads(line) for line in open(journal).read().splitlines() if line.endswith("}")]
    journaled = {entry["task"] for entry in lines}
    assert len(journaled) >= 3
    stamps = {i: os.stat(os.path.join(out, load_sweep_names()[i])).st_mtime_ns for i in journaled}
    deadline = time.monotonic() + 30
    while any(_alive(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(p) for p in workers), "a worker outlived its batch"
    assert main(["batch", SWEEP, "-o", out, "--resume", "-q", "--no-plot", "--workers", "2"]) == 0
    assert [r["status"] for r in rows(out)] == ["converged"] * 12
    assert {i: os.stat(os.path.join(out, load_sweep_names()[i])).st_mtime_ns for i in journaled} == stamps
    assert not os.path.exists(journal)  # the manifest holds it all now


def load_sweep_names():
    from uaplan.batches import result_name

    return [result_name(i, 12) for i in range(12)]


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_ctrl_c_stops_the_workers_and_keeps_what_is_done(tmp_path):
    out = str(tmp_path / "interrupted")
    process = subprocess.Popen([sys.executable, "-m", "uaplan.cli", "batch", SWEEP, "-o", out, "--workers", "2",
                                "-q", "--no-plot"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               cwd=OUTSIDE)
    deadline = time.monotonic() + 120
    while _done(out) < 1 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.01)
    workers = _workers_of(process.pid)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    time.sleep(0.5)
    assert not [p for p in workers if _alive(p)], "a worker outlived the batch"
    done = [r for r in rows(out) if r["status"] != "pending"]
    assert done and all(load_result(os.path.join(out, r["result"])).success for r in done)
    assert main(["batch", SWEEP, "-o", out, "--resume", "-q", "--no-plot"]) == 0


def test_a_task_that_fails_is_a_row_not_a_crash():
    answer = run_task({"index": 3, "data": {"robot": {}}, "base_dir": ".", "task_path": None, "warm": None,
                       "restarts": 1, "seed": 0})
    assert answer["index"] == 3 and answer["npz"] is None
    assert answer["row"]["status"] == "error" and "robot.urdf" in answer["row"]["message"]


def _start(command, log):
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True, cwd=OUTSIDE)


def test_the_same_sweep_on_a_dask_cluster_gives_the_same_statuses_and_lambdas(two_workers, tmp_path):
    if os.environ.get("UAPLAN_REQUIRE_DASK"):
        import distributed  # noqa: F401  (CI: must not skip)
    else:
        pytest.importorskip("distributed")
    scheduler_file = str(tmp_path / "scheduler.json")
    log = open(tmp_path / "dask.log", "wb")
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    processes = [_start([*dask, "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file",
                         scheduler_file], log)]
    try:
        deadline = time.monotonic() + 60
        while not os.path.exists(scheduler_file) and time.monotonic() < deadline:
            time.sleep(0.1)
        worker = [sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file", scheduler_file,
                  "--nthreads", "1", "--nworkers", "1", "--no-dashboard", "--host", "127.0.0.1"]
        processes += [_start(worker, log), _start(worker, log)]
        from distributed import Client

        address = json.load(open(scheduler_file))["address"]
        assert address.startswith("tcp://127.0.0.1:")
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
            assert len(client.scheduler_info()["workers"]) == 2
        out = str(tmp_path / "dask")
        run = uaplan_batch(SWEEP, "-o", out, "--scheduler", address, "-q", "--no-plot")
        assert run.returncode == 0, run.stderr
        assert [r["status"] for r in rows(out)] == [r["status"] for r in rows(two_workers)]
        for a, b in zip(lambdas(out), lambdas(two_workers)):
            np.testing.assert_array_equal(a, b)
    finally:
        for p in processes:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for p in processes:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
        log.close()


def _script(tmp_path, text):
    path = tmp_path / "script.py"
    path.write_text(text)
    return subprocess.run([sys.executable, str(path)], capture_output=True, text=True, timeout=300, cwd=tmp_path)


def test_a_script_without_the_main_guard_raises_and_writes_nothing(tmp_path):
    """The workers (spawned: each imports the main script again) run the script's top level; the
    batch must not return a manifest of pending tasks as if it had run (issue #36, item 1)."""
    out = tmp_path / "sweep"
    run = _script(tmp_path, "import uaplan\n"
                            f"table = uaplan.batch({SWEEP!r}, {str(out)!r}, workers=2, plot=False)\n"
                            "print('returned', [r['status'] for r in table])\n")
    assert run.returncode == 1 and "returned" not in run.stdout, (run.stdout, run.stderr)
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("uaplan.errors.BatchError: ") and "if __name__ == \"__main__\":" in last, run.stderr
    assert "nothing was written" in last
    assert not out.exists()  # so the same call, guarded, runs again as it is
    guarded = _script(tmp_path, "import uaplan\nif __name__ == '__main__':\n"
                                f"    table = uaplan.batch({SWEEP!r}, {str(out)!r}, workers=2, plot=False)\n"
                                "    print('planned', table.succeeded, len(table))\n")
    assert guarded.returncode == 0 and "planned 12 12" in guarded.stdout, guarded.stderr


def test_a_batch_whose_executor_fails_raises_with_the_manifest_so_far(tmp_path):
    """Any executor: the first two tasks are planned, then every submission fails as a dead
    worker's would; the error holds the manifest, and resume plans only the rest."""
    from concurrent.futures import Future

    from uaplan.errors import BatchError

    class Dying(ThreadPoolExecutor):
        submitted = 0

        def submit(self, fn, *args):
            Dying.submitted += 1
            if Dying.submitted > 2:
                future = Future()
                future.set_exception(RuntimeError("worker lost"))
                return future
            return super().submit(fn, *args)

    out = str(tmp_path / "dying")
    with Dying(1) as executor, pytest.raises(BatchError) as caught:
        uaplan.batch(SWEEP, out, executor=executor, plot=False)
    table = caught.value.table
    assert table is not None and table.done == 2 and table.pending == 10
    assert "worker lost" in str(caught.value) and "resume" in str(caught.value)
    again = uaplan.batch(SWEEP, out, workers=2, resume=True, plot=False)
    assert again.succeeded == 12
