"""The manifest of a batch: one row per task of a sweep, as a table, a CSV file or a Parquet file.

Columns: ``task`` (its number), one per varied key (named by its path), then ``start`` (``warm``:
from its predecessor's plan; ``cold``: from the task's own lambda0; ``warm, then cold``: the warm
start failed), ``status`` (``pending`` until it is planned, ``error`` when the task could not be
planned at all), ``success``, ``iterations`` (of every initial guess tried), ``time`` (that task's
planning wall time [s]), ``terminal_error`` (the dense re-simulation's), ``margin`` (the worst
bound margin, when the task has bounds), ``cost`` (when it has an objective), ``result`` (the
result file's name in the batch directory) and ``message``.

The CSV file is the batch's record of what is done: it is rewritten, atomically, each time a task
finishes, and ``--resume`` reads it back.
"""

from __future__ import annotations

import csv
import io
import math
from typing import Any, Iterator, Sequence

from . import limits
from .errors import FILE, TaskError
from .outputs import write_atomically, write_text_atomically

#: The columns after the varied keys'.
OUTCOME = ("start", "status", "success", "iterations", "time", "terminal_error", "margin", "cost", "result",
           "message")
INTEGER = ("task", "iterations")
FLOAT = ("time", "terminal_error", "margin", "cost")
PENDING = "pending"
ERROR = "error"
CSV_NAME, PARQUET_NAME = "manifest.csv", "manifest.parquet"


def pending(row: dict[str, str]) -> dict[str, str]:
    """The row with its outcome cleared: status ``pending``, not a success, every other outcome
    column empty (its task number and swept values kept)."""
    return {**row, **{name: "" for name in OUTCOME}, "status": PENDING, "success": "False"}


def _float(text: str) -> float:
    try:
        return float(text) if text != "" else math.nan
    except ValueError:
        return math.nan


class Table:
    """The manifest as a table: rows of the CSV's text, read typed.

    ``table["iterations"]`` is a numpy array of a column (ints, floats with NaN for none, bools,
    or strings; a varied key's column is numbers when all its values are), ``list(table)`` the
    rows as dicts, ``table.to_pandas()`` a DataFrame where pandas is installed.

    Attributes:
        keys: The varied keys' columns.
        columns: Every column, in order.
        interrupted: Why the batch stopped before every task was planned (None when it did not).
    """

    def __init__(self, keys: Sequence[str], rows: Sequence[dict[str, str]], interrupted: str | None = None):
        self.keys = tuple(keys)
        self.columns = ("task", *self.keys, *OUTCOME)
        self.rows = [dict(r) for r in rows]
        self.interrupted = interrupted

    def __len__(self) -> int:
        return len(self.rows)

    def column(self, name: str):
        import numpy as np

        if name not in self.columns:
            raise KeyError(f"{name!r} is not a column of the manifest ({', '.join(self.columns)})")
        texts = [r.get(name, "") for r in self.rows]
        if name in INTEGER:
            return np.array([int(t) if t else -1 for t in texts], dtype=np.int64)
        if name in FLOAT:
            return np.array([_float(t) for t in texts], dtype=float)
        if name == "success":
            return np.array([t == "True" for t in texts], dtype=bool)
        if name in self.keys:
            numbers = [_float(t) for t in texts]
            if all(not math.isnan(v) or t.lower() == "nan" for v, t in zip(numbers, texts)):
                return np.array(numbers, dtype=float)
        return np.array(texts, dtype=str)

    __getitem__ = column

    def __iter__(self) -> Iterator[dict[str, Any]]:
        columns = {name: self.column(name) for name in self.columns}
        for i in range(len(self.rows)):
            yield {name: columns[name][i].item() for name in self.columns}

    @property
    def statuses(self) -> list[str]:
        return [r["status"] for r in self.rows]

    @property
    def done(self) -> int:
        """Tasks planned (successfully or not)."""
        return sum(s != PENDING for s in self.statuses)

    @property
    def succeeded(self) -> int:
        return sum(r["success"] == "True" for r in self.rows)

    @property
    def pending(self) -> int:
        return sum(s == PENDING for s in self.statuses)

    def to_pandas(self):
        """The table as a pandas DataFrame (pandas is not a dependency of uaplan)."""
        import pandas

        return pandas.DataFrame({name: self.column(name) for name in self.columns})

    def __repr__(self) -> str:
        return (f"<uaplan batch manifest: {len(self)} tasks, {self.succeeded} succeeded, {self.pending} pending; "
                f"columns {', '.join(self.columns)}>")

    def csv_text(self) -> str:
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=list(self.columns), lineterminator="\n")
        writer.writeheader()
        writer.writerows(self.rows)
        return buffer.getvalue()


def write_csv(path: str, table: Table) -> str:
    """Write the manifest's CSV atomically."""
    return write_text_atomically(path, table.csv_text())


def parquet_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("pyarrow") is not None


def write_parquet(path: str, table: Table) -> str:
    """Write the manifest as Parquet (pyarrow, the ``uaplan[parquet]`` extra), atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    arrow = pa.table({name: table.column(name) for name in table.columns})
    return write_atomically(path, lambda f: pq.write_table(arrow, f))


def read_csv(path: str, keys: Sequence[str], count: int) -> list[dict[str, str]]:
    """The rows of a manifest written for a sweep of ``count`` tasks with these ``keys``;
    TaskError (key ``errors.FILE``) when it is not one."""
    import os

    try:
        size = os.stat(path).st_size
    except OSError as e:
        raise TaskError(FILE, path, f"manifest cannot be read: {e.strerror}") from None
    if size > limits.MANIFEST_BYTES:
        raise TaskError(FILE, path, f"manifest has {size} bytes, more than the limit of {limits.MANIFEST_BYTES}")
    expected = ["task", *keys, *OUTCOME]
    try:
        with open(path, encoding="utf-8", newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != expected:
                raise TaskError(FILE, path, f"manifest has the columns {reader.fieldnames}, not this sweep's "
                                            f"{expected}")
            rows = list(reader)
    except (UnicodeDecodeError, csv.Error) as e:
        raise TaskError(FILE, path, f"is not a readable manifest ({e})") from None
    if len(rows) != count or [r["task"] for r in rows] != [str(i) for i in range(count)]:
        raise TaskError(FILE, path, f"manifest does not list tasks 0 to {count - 1} in order")
    if any(None in r or any(v is None for v in r.values()) for r in rows):
        raise TaskError(FILE, path, "manifest has rows of the wrong length")
    return rows
