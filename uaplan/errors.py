"""Exceptions raised by uaplan.

Every error a user can cause derives from :class:`UaplanError`, so a script (or the command
line) can catch one type.  Non-convergence is *not* an exception: the planner returns it as a
:class:`~uaplan.result.PlanResult` with ``success=False`` and a message.

* :class:`ProblemError` - a Python-API argument is invalid; names the argument and its value.
  :class:`ModelError` (the robot model cannot be used) is one.
* :class:`TaskError` - a task file holds an invalid value; names the file, the key and the value.
* :class:`ResultFileError` - a result file cannot be read or does not fit its task.
* :class:`OutputError` - an output path that uaplan must not or cannot write.
* :class:`BatchError` - a batch's workers died (or could not start): the tasks not done are
  pending, and the manifest so far is the error's ``table``.

Every message shows a value shortened by :func:`shorten` (a YAML alias bomb expands to
gigabytes; its message stays a line).
"""

from __future__ import annotations

import reprlib
from typing import Any

#: Longest shown value, in characters.
SHOWN_LENGTH = 120

_repr = reprlib.Repr()
_repr.maxlevel = 3
_repr.maxlist = _repr.maxtuple = _repr.maxdict = _repr.maxset = 8
_repr.maxstring = 60
_repr.maxlong = 40
_repr.maxother = 60


def shorten(value: Any) -> str:
    """``repr(value)``, cut to at most :data:`SHOWN_LENGTH` characters in bounded time."""
    try:
        text = _repr.repr(value)
    except Exception:  # a value whose repr fails is still shown by its type
        text = f"<{type(value).__name__}>"
    return text if len(text) <= SHOWN_LENGTH else text[: SHOWN_LENGTH - 3] + "..."


def listing(names, most: int = 20) -> str:
    """Names joined by commas, at most ``most`` of them (then how many more)."""
    names = [str(n) for n in names]
    shown = ", ".join(shorten(n)[1:-1] if len(n) > 40 else n for n in names[:most])
    return shown + (f", ... ({len(names) - most} more)" if len(names) > most else "")


def shorten_text(text: str, length: int = 300) -> str:
    """A message of a third party (YAML, urdfdom), cut to ``length`` characters."""
    return text if len(text) <= length else text[: length - 3] + "..."


def shown_path(path: Any, length: int = 160) -> str:
    """A path for a message: whole when short, its start and end around "..." when long."""
    text = str(path)
    return text if len(text) <= length else text[: length // 3] + "..." + text[-(2 * length // 3 - 3):]


class UaplanError(Exception):
    """Base class of every error raised by uaplan."""


#: The ``key`` of a :class:`TaskError` about a whole file (its ``value`` is the path).
FILE = "<file>"

#: The ``value`` of an error for a key or argument that is missing.
MISSING = type("Missing", (), {"__repr__": lambda self: "<missing>"})()


class ProblemError(UaplanError, ValueError):
    """An argument of a uaplan constructor or function is invalid.

    Attributes:
        argument: The argument at fault with its item, e.g. ``passive[1]``, ``friction.elbow``,
            ``settings.tolerance`` or ``bounds[2]`` (``None`` when no single argument is), so
            that a task file can name its own key.
        value: The offending value of that argument.
        reason: What is wrong and what would be valid.
    """

    def __init__(self, message: str, argument: str | None = None, value: Any = MISSING,
                 reason: str | None = None):
        super().__init__(message)
        self.argument = argument
        self.value = value
        self.reason = message if reason is None else reason

    @classmethod
    def of(cls, argument: str, value: Any, reason: str) -> "ProblemError":
        """The error ``argument = value: reason``."""
        shown = f"{argument} is missing" if value is MISSING else f"{argument} = {shorten(value)}"
        return cls(f"{shown}: {reason}", argument, value, reason)


class ModelError(ProblemError):
    """The robot model cannot be used for planning (bad URDF, joint, passive mask, inertia)."""


class ControllabilityError(ModelError):
    """The Gram matrix (9) along lambda0 is rank-deficient: some goal rows cannot be moved.

    Attributes:
        rank: The rank found.
        rows: The number of goal rows.
        lost: Labels of the goal rows that cannot be moved.
    """

    def __init__(self, message: str, rank: int, rows: int, lost: list[str]):
        super().__init__(message)
        self.rank = rank
        self.rows = rows
        self.lost = lost


class TaskError(UaplanError):
    """A task file (or a task built in code) holds an invalid value.

    Attributes:
        path: The task file, or ``None`` for a task built in code.
        key: The key path of the offending entry, e.g. ``bounds[1].quantity``.
        value: The offending value.
        reason: What is wrong and what would be valid.
    """

    def __init__(self, key: str, value: Any, reason: str, path: str | None = None):
        self.path = path
        self.key = key
        self.value = value
        self.reason = reason
        if key == FILE:  # the file itself is at fault: its path, whole
            where, shown = "", str(value)
        else:
            where = f"{path}: " if path else ""
            shown = f"{key} is missing" if value is MISSING else f"{key} = {shorten(value)}"
        super().__init__(f"{where}{shown}: {reason}")

    def in_file(self, path: str) -> "TaskError":
        """The same error, located in the task file ``path``."""
        return TaskError(self.key, self.value, self.reason, path=path)


class ResultFileError(UaplanError):
    """A result file is missing, unreadable or does not fit its task.

    Attributes:
        path: The result file.
        reason: What is wrong.
    """

    def __init__(self, path: str, reason: str):
        self.path = path
        self.reason = reason
        super().__init__(f"{path}: {reason}")


class OutputError(UaplanError):
    """An output path that must not be written (a device, a directory, an input) or cannot be.

    Attributes:
        option: The option or argument that named it, e.g. ``--output``.
        path: The path as given.
        reason: What is wrong.
    """

    def __init__(self, option: str, path: str, reason: str):
        self.option = option
        self.path = path
        self.reason = reason
        super().__init__(f"{option} {shorten(path)}: {reason}")


class BatchError(UaplanError):
    """A batch stopped because its workers died or could not start (not because a task failed:
    a task that fails is a row of the manifest).

    What finished is written; the tasks not done are pending, and ``resume=True`` (``uaplan batch
    ... --resume``) plans only them.

    Attributes:
        table: The manifest as far as it got (a :class:`~uaplan.manifest.Table`), or ``None`` when
            the batch never started.
        reason: What happened and what to do.
    """

    def __init__(self, reason: str, table: Any = None):
        self.reason = reason
        self.table = table
        super().__init__(reason)
