"""Exceptions raised by uaplan.

Every error a user can cause derives from :class:`UaplanError`, so a script (or the command
line) can catch one type.  Non-convergence is *not* an exception: the planner returns it as a
:class:`~uaplan.result.PlanResult` with ``success=False`` and a message.
"""

from __future__ import annotations

from typing import Any


class UaplanError(Exception):
    """Base class of every error raised by uaplan."""


#: The ``value`` of a :class:`TaskError` for a key that is missing.
MISSING = type("Missing", (), {"__repr__": lambda self: "<missing>"})()


class ModelError(UaplanError):
    """The robot model cannot be used for planning (bad URDF, joint, passive mask, inertia).

    Attributes:
        argument: Where an argument of the raising constructor is at fault, its name and item,
            e.g. ``passive[1]`` or ``friction.elbow`` (``None`` when no single argument is), so
            that a task file can name its own key.
        value: The offending value of that argument.
    """

    def __init__(self, message: str, argument: str | None = None, value: Any = MISSING):
        super().__init__(message)
        self.argument = argument
        self.value = value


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
        where = f"{path}: " if path else ""
        shown = f"{key} is missing" if value is MISSING else f"{key} = {value!r}"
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
