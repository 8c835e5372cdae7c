"""Many plans at once: a sweep's tasks planned by local worker processes or any executor.

:func:`batch` validates every task of a sweep (:mod:`uaplan.sweep`) before any work, then plans
them on an executor - local processes by default, a Dask cluster with ``scheduler=``, or any
``concurrent.futures``-style executor - and writes, into one directory:

- ``task-NNNN.npz``: each task's result, an ordinary uaplan result file;
- ``manifest.csv`` (and ``manifest.parquet`` with ``parquet=True``): one row per task
  (:mod:`uaplan.manifest`), rewritten atomically each time a task finishes;
- ``sweep.json``: what the directory was written for (``resume`` continues only that sweep);
- ``summary.png``: iterations and terminal errors over the swept values.

**Continuation.** A task whose chain predecessor (:meth:`~uaplan.sweep.Sweep.chains`) produced a
verified plan starts from that plan's lambda (and horizon, when it is free); if that start fails,
it is planned again from its own lambda0 with ``restarts``.  The main process submits the next
task of a chain when its predecessor finishes, so the start of every task is decided by the
chains, never by the workers' timing: the statuses and lambdas are the same for any number of
workers, on any executor, and after ``resume``.

**Interruptions.** Nothing finished is lost: a result file and its manifest row are written as
the task finishes.  Ctrl-C stops the workers; a worker that dies (killed, out of memory) ends the
batch with the rest pending and raises :class:`~uaplan.errors.BatchError`, whose ``table`` is the
manifest so far; ``resume=True`` (``uaplan batch ... --resume``) plans only the tasks not done,
after checking that each done task's result file is whole and is of its task.

**Scripts.** Local workers are started by Python's ``spawn`` method (a fresh interpreter each: no
fork of a process holding Pinocchio, BLAS or meshcat threads), and each imports the main script
again.  A script that calls :func:`batch` outside ``if __name__ == "__main__":`` would run the
batch again in every worker; there :func:`batch` refuses to run (:func:`_in_worker_start`), the
workers die before planning anything, and the main process raises a
:class:`~uaplan.errors.BatchError` that says to add the guard - never a manifest of pending tasks
returned as if the batch had run.
"""

from __future__ import annotations

import copy
import heapq
import io
import json
import math
import os
import signal
import threading
import time
from contextlib import contextmanager
from typing import Any, Callable, Mapping

from . import limits
from .errors import (BatchError, OutputError, ProblemError, ResultFileError, TaskError, UaplanError, shorten,
                     shorten_text)
from .manifest import (CSV_NAME, ERROR, OUTCOME, PARQUET_NAME, PENDING, Table, parquet_available, pending,
                       read_csv, write_csv)
from .outputs import check_output_directory, write_atomically, write_text_atomically
from .sweep import Sweep, load_sweep, shown, validate

STATE_NAME, SUMMARY_NAME, JOURNAL_NAME = "sweep.json", "summary.png", "journal.jsonl"
#: The manifest is rewritten at most this often [s] while a batch runs (the journal has each row).
MANIFEST_INTERVAL = 2.0
#: How often a local worker checks that the batch that started it is still there [s].
ORPHAN_CHECK = 0.5
STATE_FORMAT = 1
#: Environment variables that pin the BLAS libraries of local workers to one thread each (the
#: plans' matrices are small: threads would only compete with the other workers for the cores).
SINGLE_THREADED = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS",
                   "NUMEXPR_NUM_THREADS")


def result_name(index: int, count: int) -> str:
    """The result file of task ``index`` of ``count``: ``task-0007.npz`` (at least 4 digits)."""
    return f"task-{index:0{max(4, len(str(count - 1)))}d}.npz"


# ---------------------------------------------------------------------------------------------
# In the worker

_LOCAL = threading.local()


def _robots():
    """This thread's robots (a Dask worker may run several threads): a model and its compiled
    kernel are built once per worker and robot."""
    from .task import RobotCache

    if not hasattr(_LOCAL, "robots"):
        _LOCAL.robots = RobotCache()
    return _LOCAL.robots


def _worker_start() -> None:
    """A local worker leaves Ctrl-C to the main process, which stops it, and ends itself when
    the main process is gone (killed outright, it cannot stop its workers; they would otherwise
    wait for work forever, each holding the pool's pipes)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(ORPHAN_CHECK)
        os._exit(1)

    threading.Thread(target=watch, name="uaplan-orphan-check", daemon=True).start()


def _warm_data(data: dict, warm: Mapping) -> dict:
    """The task mapping started from a predecessor's plan: its lambda as ``control.initial``, its
    horizon as a free horizon's ``initial``."""
    data = copy.deepcopy(data)
    data["control"] = {**data["control"], "initial": list(warm["lam"])}
    if isinstance(data.get("horizon"), dict) and warm.get("horizon") is not None:
        data["horizon"] = {**data["horizon"], "initial": warm["horizon"]}
    return data


def run_task(job: Mapping[str, Any]) -> dict:
    """Plan one task of a sweep (runs in a worker; every argument and the answer are plain data).

    ``job``: ``index``, ``data`` (the task mapping), ``base_dir``, ``task_path``, ``warm``
    (None, or the predecessor's ``lam`` and ``horizon``), ``restarts``, ``seed``.  Returns the
    ``index``, the manifest ``row`` (its outcome columns), the result file's bytes ``npz`` (None
    when the task could not be planned) and the plan's ``lam`` and ``horizon`` for the next task
    of the chain.  Failure is returned as data: a task that raises is a row with status
    ``error`` and the message."""
    from .errors import ModelError
    from .restarts import plan
    from .task import task_from_mapping

    started = time.perf_counter()
    row = {"start": "cold", "status": ERROR, "success": "False", "iterations": "0", "time": "",
           "terminal_error": "", "margin": "", "cost": "", "result": "", "message": ""}
    answer: dict[str, Any] = {"index": job["index"], "row": row, "npz": None, "lam": None, "horizon": None}
    try:
        robots = _robots()
        task = task_from_mapping(job["data"], job["base_dir"], job["task_path"], robots=robots)
        result, iterations = None, 0
        if job.get("warm") is not None:
            try:
                warm = task_from_mapping(_warm_data(job["data"], job["warm"]), job["base_dir"], job["task_path"],
                                         robots=robots)
                result = plan(warm.problem, restarts=1, seed=job["seed"])
                iterations += result.all_iterations
            except (TaskError, ModelError, ProblemError):  # e.g. a singular Gram matrix there
                result = None
            row["start"] = "warm" if result is not None and result.success else "warm, then cold"
        if result is None or not result.success:
            result = plan(task.problem, restarts=job["restarts"], seed=job["seed"])
            iterations += result.all_iterations
        v = result.verification
        margins = [b.margin for b in v.bounds]
        row.update(status=result.status.value, success=str(result.success), iterations=str(iterations),
                   terminal_error=repr(float(v.terminal_error)),
                   margin=repr(float(min(margins))) if margins else "",
                   cost=repr(float(result.cost)) if task.problem.objective is not None else "",
                   message="" if result.success else shorten_text(result.message, 200))
        buffer = io.BytesIO()
        result.save(buffer)
        answer.update(npz=buffer.getvalue(), lam=[float(v) for v in result.lam], horizon=float(result.horizon))
    except (UaplanError, ValueError) as e:
        row["message"] = shorten_text(str(e), 300)
    except MemoryError:
        row["message"] = "out of memory"
    except Exception as e:  # a bug of ours: the batch goes on, the row says what happened
        row["message"] = f"internal error: {type(e).__name__}: {shorten_text(str(e), 200)} (please report it)"
    row["time"] = f"{time.perf_counter() - started:.4f}"
    return answer


# ---------------------------------------------------------------------------------------------
# In the main process


@contextmanager
def _single_threaded_blas():
    """BLAS pinned to one thread in the processes started inside (they inherit the environment)."""
    saved = {name: os.environ.get(name) for name in SINGLE_THREADED}
    for name in SINGLE_THREADED:
        os.environ.setdefault(name, "1")
    try:
        yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


def default_workers() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _stop_local(pool) -> None:
    """Stop a local process pool now: its queued tasks cancelled, its running workers terminated."""
    processes = list((getattr(pool, "_processes", None) or {}).values())  # (no public way before Python 3.14)
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        try:
            process.terminate()
        except Exception:  # pragma: no cover - already gone
            pass
    for process in processes:
        process.join(timeout=10)


def _state(sweep: Sweep, restarts: int, seed: int) -> dict:
    return {"format": STATE_FORMAT, "fingerprint": sweep.fingerprint(), "tasks": len(sweep),
            "keys": list(sweep.keys), "continuation": sweep.continuation, "restarts": restarts, "seed": seed}


def _read_state(path: str, option: str, shown_dir: str) -> dict:
    try:
        if os.path.getsize(path) > 1 << 20:
            raise ValueError("too large")
        with open(path, encoding="utf-8") as f:
            state = json.load(f)
        if not isinstance(state, dict):
            raise ValueError("not a mapping")
        return state
    except (OSError, ValueError, UnicodeDecodeError) as e:
        raise OutputError(option, shown_dir, f"holds an unreadable {STATE_NAME} ({shorten(str(e))}); "
                                             "choose another directory") from None


def _well_formed(row: Mapping[str, str], name: str) -> bool:
    """Whether a done row read back from a manifest or a journal is one uaplan wrote for this
    task: a known status and start, numbers where numbers belong, its own result file's name."""
    from .result import Status

    statuses = {s.value for s in Status} | {ERROR}
    if row.get("status") not in statuses or row.get("success") not in ("True", "False"):
        return False
    if row.get("start") not in ("cold", "warm", "warm, then cold"):
        return False
    if row["result"] != ("" if row["status"] == ERROR else name):
        return False
    try:
        int(row["iterations"])
        for column in ("time", "terminal_error", "margin", "cost"):
            if row[column] != "":
                float(row[column])
    except (ValueError, KeyError, TypeError):
        return False
    return True


def _checked_done(directory: str, rows: list[dict[str, str]], prints: list[str],
                  names: list[str]) -> dict[int, dict]:
    """The done tasks of a manifest being resumed: rows uaplan wrote (:func:`_well_formed`) whose
    result file is whole and of its task, with their lambda and horizon; every other row is set
    back to pending, to be planned again."""
    from .result import load_result

    done: dict[int, dict] = {}
    for index, row in enumerate(rows):
        if row["status"] == PENDING:
            rows[index] = pending(row)
            continue
        if not _well_formed(row, names[index]):
            rows[index] = pending(row)
            continue
        if row["status"] == ERROR:
            done[index] = {"lam": None, "horizon": None}
            continue
        try:
            saved = load_result(os.path.join(directory, names[index]))
            if saved.task_hash != prints[index] or str(saved.success) != row["success"]:
                raise ResultFileError(row["result"], "is not this task's result")
            done[index] = {"lam": [float(v) for v in saved.lam], "horizon": float(saved.t[-1])}
        except (ResultFileError, OSError, ValueError):
            rows[index] = pending(row)
    return done


def batch(
    sweep: "Sweep | str | os.PathLike[str]",
    output: "str | os.PathLike[str]",
    workers: int | None = None,
    executor=None,
    scheduler: str | None = None,
    resume: bool = False,
    restarts: int = 1,
    seed: int = 0,
    parquet: bool = False,
    plot: bool = True,
    progress: Callable[[Table, float], object] | None = None,
) -> Table:
    """Plan every task of a sweep; the manifest as a :class:`~uaplan.manifest.Table`.

    Args:
        sweep: A :class:`~uaplan.sweep.Sweep` or the path of a sweep file.
        output: The directory of the results (created; an existing batch there is refused
            unless ``resume``).
        workers: Local worker processes (default: the cores this process may use); ignored with
            an ``executor`` or a ``scheduler``.
        executor: Any ``concurrent.futures``-style executor (``submit`` returning futures), e.g.
            ``dask.distributed.Client(...).get_executor()``; it must be able to import uaplan.
        scheduler: The address of a Dask scheduler (``tcp://HOST:PORT``): the batch runs on its
            workers (the ``uaplan[dask]`` extra).
        resume: Complete the batch in ``output``: only tasks not done are planned.
        restarts: Initial guesses per task when it starts cold (see :func:`uaplan.plan`).
        seed: Seed of those guesses.
        parquet: Also write ``manifest.parquet`` (the ``uaplan[parquet]`` extra, pyarrow).
        plot: Write ``summary.png`` at the end.
        progress: Called with the manifest and the elapsed seconds after every task.

    Returns:
        The manifest, every task planned (a task that failed is a row with its status).

    Raises:
        TaskError: The sweep or one of its tasks is invalid (nothing is written).
        OutputError: ``output`` cannot hold the batch (nothing is written).
        ProblemError: An argument is out of its range.
        BatchError: The workers died or could not start; what finished is written, the rest is
            pending (``error.table``), and ``resume=True`` plans only that.  A script whose
            call is not under ``if __name__ == "__main__":`` gets this error, saying so; a new
            batch whose workers died before any task finished removes what it wrote
            (``error.table`` is None), so that the same call can run again.
    """
    from . import validation

    if _in_worker_start():
        raise BatchError(GUARD_HINT.format(what="uaplan.batch() was called again while a worker process of a batch "
                                                "imported the main script"))
    if isinstance(sweep, (str, os.PathLike)):
        sweep = load_sweep(sweep)
    if not isinstance(sweep, Sweep):
        raise ProblemError.of("sweep", sweep, "must be a uaplan.Sweep or the path of a sweep file")
    validation.integer("restarts", restarts, 1, limits.RESTARTS)
    validation.integer("seed", seed, 0, limits.SEED)
    if workers is not None:
        validation.integer("workers", workers, 1, limits.WORKERS)
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise ProblemError.of("executor", executor, "must have a submit method (a concurrent.futures executor)")
    if scheduler is not None and (not isinstance(scheduler, str) or not scheduler.strip() or len(scheduler) > 500):
        raise ProblemError.of("scheduler", scheduler, "must be a Dask scheduler address such as tcp://127.0.0.1:8786")
    if executor is not None and scheduler is not None:
        raise ProblemError.of("scheduler", scheduler, "cannot be given with an executor")
    if scheduler is not None:
        _distributed()
    if parquet and not parquet_available():
        raise ProblemError.of("parquet", parquet, "needs pyarrow: pip install 'uaplan[parquet]'")

    prints = validate(sweep)  # every task, before anything is written
    count = len(sweep)
    names = [result_name(i, count) for i in range(count)]
    inputs = [p for p in (sweep.path, sweep.task_path) if p]
    files = [CSV_NAME, STATE_NAME, JOURNAL_NAME, SUMMARY_NAME, *([PARQUET_NAME] if parquet else []), *names]
    directory = check_output_directory("--output", output, files, inputs)
    run = _Run(sweep, directory, names, restarts, seed)
    state = _state(sweep, restarts, seed)
    existing = any(os.path.exists(run.path(n)) for n in (CSV_NAME, STATE_NAME, JOURNAL_NAME))
    if existing and not resume:
        raise OutputError("--output", os.fspath(output), "holds a batch already; add --resume to complete it, "
                                                           "or choose another directory")
    if existing:
        if _read_state(run.path(STATE_NAME), "--output", os.fspath(output)) != state:
            raise OutputError("--output", os.fspath(output), "holds a batch of another sweep (or other restarts or "
                                                               "seed); --resume continues only the same one")
        try:
            rows = read_csv(run.path(CSV_NAME), run.keys, count)
        except TaskError as e:
            raise OutputError("--output", os.fspath(output), f"cannot be resumed: {e.reason}") from None
        run.resume(rows, prints)
    else:
        made = not os.path.isdir(directory)
        os.makedirs(directory, exist_ok=True)
        write_text_atomically(run.path(STATE_NAME), json.dumps(state, indent=1) + "\n")
    run.write_manifest()

    pool, client, limit = None, None, None
    if executor is None and scheduler is not None:
        client = _distributed().Client(scheduler, timeout="20s")
        executor = client.get_executor(pure=False)  # (each task is planned, never taken from a cache)
        limit = 2 * max(1, sum(client.nthreads().values()))
    elif executor is not None:
        # a concurrent.futures pool's own size; for another executor, as many as local workers may be
        limit = getattr(executor, "_max_workers", None) or limits.WORKERS
    todo = run.chains_left()
    try:
        with _single_threaded_blas():
            if executor is None and todo:
                import multiprocessing
                from concurrent.futures import ProcessPoolExecutor

                limit = min(workers or default_workers(), len(todo))
                pool = ProcessPoolExecutor(limit, mp_context=multiprocessing.get_context("spawn"),
                                           initializer=_worker_start)
                executor = pool
            if todo:
                run.execute(executor, limit, progress, local=pool is not None)
    except BaseException:
        if pool is not None:
            _stop_local(pool)
            pool = None
        raise
    finally:
        run.close()
        if pool is not None:
            pool.shutdown(wait=True)
        if client is not None:
            client.close()
    if parquet:
        from .manifest import write_parquet

        write_parquet(run.path(PARQUET_NAME), run.table)
    if run.table.interrupted is not None:
        if not existing and run.table.done == 0 and run.never_started:
            _remove_fresh(run, directory, made)  # a run that planned nothing leaves nothing to resume
            raise BatchError(f"{run.table.interrupted}; nothing was written")
        run.table.interrupted += (f"; the {run.table.pending} tasks not done are pending: "
                                  "resume the batch to plan them")
        raise BatchError(run.table.interrupted, run.table)
    if plot and run.table.done:
        from .plots import plot_sweep

        plot_sweep(sweep, run.table, run.path(SUMMARY_NAME))
    return run.table


class _Run:
    """The main process's side of a batch: which task of each chain is next and how it starts,
    and the record of what is done - each answer's result file, a line of the journal (appended
    and flushed to disk as the task finishes), and the manifest (rewritten atomically from the
    journal's rows at most every ``MANIFEST_INTERVAL`` seconds and at the end: a rewrite per task
    would cost a sweep of N tasks N^2 rows)."""

    def __init__(self, sweep: Sweep, directory: str, names: list[str], restarts: int, seed: int):
        self.sweep, self.directory, self.names = sweep, directory, names
        self.restarts, self.seed = restarts, seed
        self.keys = list(sweep.keys)
        rows = [pending({"task": str(t), **{k: shown(v) for k, v in zip(self.keys, combination)}})
                for t, combination in enumerate(sweep.combinations())]
        self.table = Table(self.keys, rows)
        self.rows = self.table.rows
        self.jobs = sweep.tasks()
        self.chains = sweep.chains()
        self.cursor = [0] * len(self.chains)  # the position of each chain's next task
        self.done: dict[int, dict] = {}  # task -> the lambda and horizon its successor starts from
        self._journal: "io.TextIOWrapper | None" = None
        self.never_started = False  # this batch's own workers died before any task finished
        self._written = -math.inf

    def path(self, name: str) -> str:
        return os.path.join(self.directory, name)

    def resume(self, rows: list[dict[str, str]], prints: list[str]) -> None:
        """Take over the rows of the manifest and of the journal of an earlier run; keep the done
        tasks whose result file is whole and of its task."""
        for index, row in enumerate(rows):  # the swept values are the sweep's own, not the file's
            self.rows[index] = {**self.rows[index], **{k: row[k] for k in OUTCOME}}
        for index, row in _journal_rows(self.path(JOURNAL_NAME), len(rows)):
            self.rows[index] = {**self.rows[index], **row}
        self.done = _checked_done(self.directory, self.rows, prints, self.names)

    def chains_left(self) -> list[int]:
        return [c for c in range(len(self.chains)) if self.next_job(c) is not None]

    def remaining(self, c: int) -> int:
        return sum(i not in self.done for i in self.chains[c][self.cursor[c]:])

    def next_job(self, c: int) -> dict | None:
        """The next task of chain ``c`` not done, with its start, or None."""
        chain, k = self.chains[c], self.cursor[c]
        while k < len(chain) and chain[k] in self.done:
            k += 1
        self.cursor[c] = k
        if k == len(chain):
            return None
        warm = None
        if k > 0:
            before = self.done.get(chain[k - 1])
            if before is not None and before["lam"] is not None and self.rows[chain[k - 1]]["success"] == "True":
                warm = before
        return {"index": chain[k], "data": self.jobs[chain[k]].data, "base_dir": self.sweep.base_dir,
                "task_path": self.sweep.task_path, "warm": warm, "restarts": self.restarts, "seed": self.seed}

    def record(self, answer: dict) -> None:
        """Write a finished task: its result file, its journal line, and now and then the manifest."""
        index = answer["index"]
        row = {**self.rows[index], **answer["row"]}
        if answer["npz"] is not None:
            row["result"] = self.names[index]
            data = answer["npz"]
            write_atomically(self.path(self.names[index]), lambda f: f.write(data))
        journal = self._journal
        if journal is None:
            journal = self._journal = open(self.path(JOURNAL_NAME), "a", encoding="utf-8")
        journal.write(json.dumps({"task": index, "row": {k: row[k] for k in OUTCOME}}) + "\n")
        journal.flush()
        os.fsync(journal.fileno())
        self.rows[index] = row
        self.done[index] = {"lam": answer["lam"], "horizon": answer["horizon"]}
        if time.monotonic() - self._written >= MANIFEST_INTERVAL:
            self.write_manifest()

    def write_manifest(self) -> None:
        write_csv(self.path(CSV_NAME), self.table)
        self._written = time.monotonic()

    def close(self) -> None:
        """The manifest made whole; the journal it now holds removed."""
        self.write_manifest()
        if self._journal is not None:
            self._journal.close()
            self._journal = None
        try:
            os.unlink(self.path(JOURNAL_NAME))
        except FileNotFoundError:
            pass

    def execute(self, executor, limit: int | None, progress, local: bool = False) -> None:
        """Plan every task left: at most ``limit`` in flight,
        the next submitted from the chain with the most tasks left, so that the chains end
        together; a failure of the executor (a worker died) stops new submissions and is
        recorded in ``table.interrupted`` (``local``: the executor is this batch's own process
        pool, whose workers import the main script)."""
        from concurrent.futures import FIRST_COMPLETED, wait

        started = time.perf_counter()
        finished_here = 0
        self.never_started = False
        # the chains whose next task may start, most tasks left first (a heap: a sweep of 10 000
        # one-task chains would cost 10^8 comparisons if each submission looked at them all)
        ready = [(-self.remaining(c), c) for c in self.chains_left()]
        heapq.heapify(ready)
        inflight: dict[Any, int] = {}

        def fill() -> None:
            while ready and (limit is None or len(inflight) < limit):
                _, c = heapq.heappop(ready)
                job = self.next_job(c)
                if job is not None:
                    inflight[executor.submit(run_task, job)] = c

        fill()
        try:
            while inflight:
                finished, _ = wait(list(inflight), return_when=FIRST_COMPLETED)
                for future in finished:
                    c = inflight.pop(future)
                    try:
                        answer = future.result()
                    except Exception as e:  # the executor's failure, not the task's: a worker died
                        if self.table.interrupted is None:
                            self.never_started = local and finished_here == 0
                            self.table.interrupted = self.failure(e, local, finished_here)
                        continue
                    finished_here += 1
                    self.record(answer)
                    if progress is not None:
                        progress(self.table, time.perf_counter() - started)
                    if self.table.interrupted is None and self.next_job(c) is not None:
                        heapq.heappush(ready, (-self.remaining(c), c))
                if self.table.interrupted is None:
                    fill()
        finally:
            for future in inflight:
                future.cancel()


    def failure(self, error: BaseException, local: bool, finished: int) -> str:
        """Why the batch stopped: the executor's error; when this batch's own workers died before
        any task finished, most likely the main script's missing ``__main__`` guard."""
        what = f"{type(error).__name__}: {shorten_text(str(error), 200) or 'killed'}"
        if local and finished == 0:
            return GUARD_HINT.format(what=f"the batch's worker processes died before finishing a task ({what})") + \
                "; if that is not the cause, see the workers' messages above"
        return f"a worker failed ({what})"


#: Said when a batch's local workers could not start, with ``what`` happened.
GUARD_HINT = ("{what}: in a script, call uaplan.batch() under 'if __name__ == \"__main__\":' - each local "
              "worker process imports the main script again (Python's spawn start method)")


def _remove_fresh(run: _Run, directory: str, made: bool) -> None:
    """Undo a new batch that planned nothing: its state and manifest files (and its directory,
    when this batch made it and nothing else is in it), so that the same call can run again."""
    for name in (STATE_NAME, CSV_NAME, JOURNAL_NAME):
        try:
            os.unlink(run.path(name))
        except FileNotFoundError:
            pass
    if made:
        try:
            os.rmdir(directory)
        except OSError:  # something else is there now: leave it
            pass


def _in_worker_start() -> bool:
    """Whether this process is a worker started by ``spawn`` that is still importing the main
    script (multiprocessing's own test for a process started while importing the main module)."""
    import multiprocessing

    return bool(getattr(multiprocessing.current_process(), "_inheriting", False))


def _journal_rows(path: str, count: int) -> list[tuple[int, dict[str, str]]]:
    """The rows of a journal left by a run that stopped before its manifest was whole; a line
    that is not a whole row (the last one, cut off by a kill) is skipped."""
    try:
        if os.path.getsize(path) > limits.MANIFEST_BYTES:
            return []
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.readlines()
    except OSError:
        return []
    rows = []
    for line in lines:
        try:
            entry = json.loads(line)
            index, row = entry["task"], entry["row"]
            if (isinstance(index, int) and 0 <= index < count and isinstance(row, dict)
                    and set(row) == set(OUTCOME) and all(isinstance(v, str) for v in row.values())):
                rows.append((index, row))
        except (ValueError, KeyError, TypeError):
            continue
    return rows

def _distributed():
    try:
        import distributed
    except ImportError:
        raise ProblemError.of("scheduler", "dask", "needs Dask's distributed scheduler: pip install 'uaplan[dask]'") \
            from None
    return distributed
