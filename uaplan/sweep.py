"""Sweep files: one base task and the keys to vary, expanded into many tasks.

A sweep file (``docs/task_file.md``, "Sweep files") names a base task file and, for any of its
keys by its path (``goal.pendulum[0]``, ``robot.friction.pendulum``, ``horizon``), the values
to try - a list, a range ``{from, to, num}`` with both ends, or ``{uniform: [low, high],
samples: N}`` drawn with the sweep's ``seed`` - combined as a ``grid`` (every combination) or
``zip``ped (the i-th value of each key).  Every generated task is validated as a task file
before any work starts; a bad one is refused with the sweep key and the value that made it.

The tasks are arranged in **continuation chains** (:meth:`Sweep.chains`): along the
``continuation`` key (by default the first one varied), each task starts from the plan of its
predecessor in the chain.  The chains depend on the sweep file alone, never on the workers, so a
sweep's results are the same for any number of workers and after ``--resume``.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
import os
import re
from dataclasses import dataclass, field, replace
from typing import Any, Mapping, Sequence

from . import limits
from .errors import FILE, MISSING, TaskError, shorten

SWEEP_KEYS = ("task", "vary", "combine", "seed", "continuation")
COMBINE = ("grid", "zip")
RANGE_KEYS = ("from", "to", "num")
RANDOM_KEYS = ("uniform", "samples")

_SEGMENT = re.compile(r"([^.\[\]\s]+)((?:\[\d+\])*)")


def parse_path(path: Any, key: str = "vary") -> tuple[str | int, ...]:
    """``goal.pendulum[0]`` as ``("goal", "pendulum", 0)``; TaskError at ``key`` when it is not a
    key path (names joined by dots, each optionally followed by ``[index]``)."""
    from .task import TOP_KEYS

    if not isinstance(path, str) or not path or len(path) > 200:
        raise TaskError(key, path, "must be a task-file key path such as goal.pendulum[0]")
    tokens: list[str | int] = []
    for part in path.split("."):
        match = _SEGMENT.fullmatch(part)
        if match is None:
            raise TaskError(key, path, "must be a task-file key path such as goal.pendulum[0] "
                                       "(names joined by dots, each optionally followed by [index])")
        tokens.append(match.group(1))
        tokens.extend(int(i) for i in re.findall(r"\[(\d+)\]", match.group(2)))
    if tokens[0] not in TOP_KEYS:
        raise TaskError(key, path, f"must start with a task-file section ({', '.join(TOP_KEYS)})")
    if len(tokens) > 16:
        raise TaskError(key, path, "is nested too deeply (at most 16 names and indices)")
    return tuple(tokens)


def assign(data: dict, path: Sequence[str | int], value: Any, shown: str) -> None:
    """Set the entry at ``path`` of the task mapping ``data`` to ``value``, creating missing
    mappings on the way (``robot.friction.pendulum`` in a task without friction); a list index
    must exist in the base task."""
    node: Any = data
    for depth, token in enumerate(path):
        last = depth == len(path) - 1
        where = ".".join(str(t) for t in path[:depth]) or "the task"
        if isinstance(token, int):
            if not isinstance(node, list) or token >= len(node):
                size = f"a list of {len(node)}" if isinstance(node, list) else f"not a list ({shorten(node)})"
                raise TaskError(f"vary.{shown}", value, f"index {token} is not in the base task's {where}, "
                                                        f"which is {size}")
        elif not isinstance(node, dict):
            raise TaskError(f"vary.{shown}", value, f"the base task's {where} is not a mapping ({shorten(node)})")
        if last:
            node[token] = value
        else:
            if isinstance(token, str) and node.get(token) is None:
                node[token] = {}
            node = node[token]


def _count(value: Any, key: str) -> int:
    """A ``num`` or ``samples``: a positive integer as a task file's (:func:`uaplan.task._positive`),
    at most ``limits.SWEEP_VALUES``."""
    from .task import _positive

    count = int(_positive(value, key, integer=True))
    if count > limits.SWEEP_VALUES:
        raise TaskError(key, value, f"must be a positive integer, at most {limits.SWEEP_VALUES}")
    return count


def _values(spec: Any, key: str, seed: int, position: int) -> tuple:
    """The values of one varied key: a list, a range or random samples."""
    from .task import parse_number

    if isinstance(spec, list):
        if not spec:
            raise TaskError(key, spec, "must list at least one value")
        if len(spec) > limits.SWEEP_VALUES:
            raise TaskError(key, f"a list of {len(spec)}", f"must have at most {limits.SWEEP_VALUES} values")
        return tuple(spec)
    if isinstance(spec, Mapping) and set(spec) == set(RANGE_KEYS):
        low = parse_number(spec["from"], f"{key}.from")
        high = parse_number(spec["to"], f"{key}.to")
        num = _count(spec["num"], f"{key}.num")
        if num == 1:
            return (low,)
        return tuple(low + (high - low) * k / (num - 1) for k in range(num))
    if isinstance(spec, Mapping) and set(spec) == set(RANDOM_KEYS):
        interval = spec["uniform"]
        if not isinstance(interval, list) or len(interval) != 2:
            raise TaskError(f"{key}.uniform", interval, "must be [low, high]")
        low, high = (parse_number(v, f"{key}.uniform[{i}]") for i, v in enumerate(interval))
        if not low <= high:
            raise TaskError(f"{key}.uniform", interval, "must be [low, high] with low <= high")
        samples = _count(spec["samples"], f"{key}.samples")
        import numpy as np

        rng = np.random.default_rng([seed, position])  # one stream per key: adding a key changes no other
        return tuple(float(v) for v in rng.uniform(low, high, samples))
    raise TaskError(key, spec, "must be a list of values, a range {from: A, to: B, num: N} (both ends "
                               "included) or random samples {uniform: [low, high], samples: N}")


@dataclass(frozen=True)
class SweepTask:
    """One task of a sweep.

    Attributes:
        index: Its number, 0 .. len(sweep) - 1 (the manifest's row).
        values: The varied keys' values, in the sweep's key order.
        data: The task mapping: the base task with those values set.
    """

    index: int
    values: tuple
    data: dict = field(repr=False)


@dataclass(frozen=True)
class Sweep:
    """A base task and the keys varied over it.

    Attributes:
        base: The base task's mapping (its parsed YAML).
        base_dir: The folder relative URDF paths of the base task are resolved in.
        keys: The varied key paths, as written (``goal.pendulum[0]``).
        values: Per key, its values.
        combine: ``grid`` (every combination; the first key varies slowest) or ``zip``.
        continuation: The key along which tasks warm-start from their predecessor, or None for
            cold starts only (a sweep file's default is its first key; built in code, None).
        seed: The seed of random samples.
        path: The sweep file, or None for a sweep built in code.
        task_path: The base task file, or None.
    """

    base: Mapping
    base_dir: str
    keys: tuple[str, ...]
    values: tuple[tuple, ...]
    combine: str = "grid"
    continuation: str | None = None
    seed: int = 0
    path: str | None = None
    task_path: str | None = None

    def __post_init__(self):
        key = "vary"
        if not isinstance(self.keys, tuple) or not 1 <= len(self.keys) <= limits.SWEEP_KEYS:
            raise TaskError(key, self.keys, f"must name 1 to {limits.SWEEP_KEYS} keys", self.path)
        if len(self.values) != len(self.keys) or not all(len(v) for v in self.values):
            raise TaskError(key, self.values, "must give at least one value for every key", self.path)
        for k in self.keys:
            parse_path(k)
        if self.combine not in COMBINE:
            raise TaskError("combine", self.combine, f"must be one of {', '.join(COMBINE)}", self.path)
        if self.combine == "zip" and len({len(v) for v in self.values}) > 1:
            sizes = {k: len(v) for k, v in zip(self.keys, self.values)}
            raise TaskError("vary", sizes, "combine: zip needs the same number of values for every key", self.path)
        if self.continuation is not None:
            if self.continuation not in self.keys:
                raise TaskError("continuation", self.continuation, f"must be one of the varied keys "
                                f"({', '.join(self.keys)}) or none", self.path)
            if self.combine != "grid":
                raise TaskError("continuation", self.continuation, "needs combine: grid (zipped values have no "
                                "order to continue along); write continuation: none", self.path)
        size = len(self)
        if size > limits.SWEEP_TASKS:
            raise TaskError("vary", {k: len(v) for k, v in zip(self.keys, self.values)},
                            f"gives {size} tasks, more than the limit of {limits.SWEEP_TASKS}", self.path)

    def __len__(self) -> int:
        if self.combine == "zip":
            return len(self.values[0])
        return math.prod(len(v) for v in self.values)

    def replace(self, **changes) -> "Sweep":
        """A copy with the fields named changed (``sweep.replace(continuation=None)``: cold starts)."""
        return replace(self, **changes)

    def combinations(self) -> list[tuple]:
        """The varied values of each task, in task order."""
        if self.combine == "zip":
            return list(zip(*self.values))
        return list(itertools.product(*self.values))

    def tasks(self) -> list[SweepTask]:
        """Every task: the base task with the values of its combination set.  Built once per
        sweep (validation, the fingerprint and the batch read the same list; none changes it)."""
        built = self.__dict__.get("_tasks")
        if built is None:
            built = self._build_tasks()
            object.__setattr__(self, "_tasks", built)  # a cache, not a field: replace() starts afresh
        return built

    def _build_tasks(self) -> list[SweepTask]:
        paths = [parse_path(k) for k in self.keys]
        tasks = []
        for index, combination in enumerate(self.combinations()):
            data = copy.deepcopy(dict(self.base))
            for key, path, value in zip(self.keys, paths, combination):
                assign(data, path, copy.deepcopy(value), key)
            tasks.append(SweepTask(index, combination, data))
        return tasks

    def chains(self) -> list[list[int]]:
        """The continuation chains: task numbers in the order each warm-starts from the one before.
        Along the continuation key, for every combination of the other keys; without one, every
        task is a chain of its own."""
        if self.continuation is None:
            return [[i] for i in range(len(self))]
        along = self.keys.index(self.continuation)
        sizes = [len(v) for v in self.values]
        stride = math.prod(sizes[along + 1:])
        chains = []
        for start in range(len(self)):
            if (start // stride) % sizes[along] == 0:
                chains.append([start + k * stride for k in range(sizes[along])])
        return chains

    def fingerprint(self) -> str:
        """A SHA-256 of the generated tasks (as written) and their chains: ``--resume`` continues
        only the sweep that wrote the directory, also when both were moved elsewhere (each done
        task's result file is then checked against its problem: the robot's model included)."""
        text = json.dumps({"tasks": [t.data for t in self.tasks()], "chains": self.chains()}, sort_keys=True,
                          default=str)
        return hashlib.sha256(text.encode()).hexdigest()


def shown(value: Any) -> str:
    """A swept value as the manifest writes it: a number by repr, a list as JSON."""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, dict, bool)) or value is None:
        return json.dumps(value, default=str)
    return str(value)


def sweep_from_mapping(data: Any, base_dir: str = ".", path: str | None = None) -> Sweep:
    """A sweep from its parsed YAML; ``task`` is resolved against ``base_dir``."""
    from .task import TOP_KEYS, _mapping, read_yaml

    try:
        data = _mapping(data, "", SWEEP_KEYS)
        if "task" not in data:
            raise TaskError("task", MISSING, "is required: the base task file, relative to the sweep file")
        task = data["task"]
        if isinstance(task, Mapping):
            base, task_path, task_dir = _mapping(task, "task", TOP_KEYS), None, base_dir
        elif isinstance(task, str) and task.strip() and "\0" not in task:
            task_path = os.path.normpath(os.path.join(base_dir, task))
            base = read_yaml(task_path)
            task_dir = os.path.dirname(os.path.abspath(task_path))
            base = _mapping(base, "", TOP_KEYS)
        else:
            raise TaskError("task", task, "must be the base task file (relative to the sweep file) or a task mapping")
        seed = data.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= limits.SEED:
            raise TaskError("seed", seed, f"must be an integer in [0, {limits.SEED}]")
        vary = _mapping(data.get("vary"), "vary") if data.get("vary") is not None else None
        if not vary:
            raise TaskError("vary", data.get("vary", MISSING), "must map at least one task-file key path to its values")
        if len(vary) > limits.SWEEP_KEYS:
            raise TaskError("vary", f"{len(vary)} keys", f"must name at most {limits.SWEEP_KEYS} keys")
        keys, values = [], []
        for position, (key, spec) in enumerate(vary.items()):
            parse_path(key, f"vary.{key}" if isinstance(key, str) else "vary")
            keys.append(key)
            values.append(_values(spec, f"vary.{key}", seed, position))
        combine = data.get("combine", "grid")
        if not isinstance(combine, str) or combine not in COMBINE:
            raise TaskError("combine", combine, f"must be one of {', '.join(COMBINE)}")
        if "continuation" in data:
            continuation = data["continuation"]
            if continuation in (None, False, "none"):
                continuation = None
            elif not isinstance(continuation, str):
                raise TaskError("continuation", continuation, "must be a varied key or none")
        else:
            continuation = keys[0] if combine == "grid" else None
        return Sweep(base, task_dir, tuple(keys), tuple(values), combine, continuation, seed, path, task_path)
    except TaskError as e:
        if path is not None and e.path is None and e.key != FILE:
            raise e.in_file(path) from e.__cause__
        raise


def load_sweep(path: str | os.PathLike) -> Sweep:
    """Read a sweep file (its size limited as a task file's); TaskError naming the key and value."""
    from .task import read_yaml

    if not isinstance(path, (str, os.PathLike)):
        raise TaskError(FILE, repr(path), "must be the path of a sweep file")
    path = os.fspath(path)
    data = read_yaml(path, what="sweep file")
    try:
        return sweep_from_mapping(data, os.path.dirname(os.path.abspath(path)), path)
    except RecursionError:
        raise TaskError(FILE, path, "is nested too deeply") from None


def validate(sweep: Sweep, robots=None) -> list[str]:
    """Validate every generated task as a task file, before any work; the problems' fingerprints
    (:meth:`~uaplan.problem.Problem.fingerprint`) in task order.  A bad task is refused with the
    sweep's keys and the values that made it."""
    from .task import RobotCache, task_from_mapping

    robots = RobotCache() if robots is None else robots
    prints = []
    for task in sweep.tasks():
        try:
            built = task_from_mapping(task.data, sweep.base_dir, sweep.task_path, robots=robots)
        except TaskError as e:
            values = {k: v for k, v in zip(sweep.keys, task.values)}
            raise TaskError("vary", values, f"gives task {task.index}, which is invalid: {e}", sweep.path) from e
        prints.append(built.problem.fingerprint())
    return prints
