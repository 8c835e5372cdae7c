"""Task files: a YAML description of a planning problem, validated before any work starts.

Every mistake raises :class:`~uaplan.errors.TaskError` naming the file, the key path and the
value.  See the README for the format; numbers may be written as ``pi`` expressions (``-pi/2``,
``3*pi/4``), and ``1e-6`` is read as a number even though YAML reads it as a string.
"""

from __future__ import annotations

import ast
import math
import operator
import os
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np

from .bases import BASES, ControlBasis, FourierBasis
from .constraints import Bound, Constraint
from . import limits
from .errors import FILE, MISSING, ModelError, ProblemError, TaskError, shorten, shorten_text
from .goals import FrameGoal
from .integrators import INTEGRATORS
from .kernel import KERNELS
from .horizon import FreeHorizon
from .objective import TERMS, Objective
from .problem import Problem, SolverSettings
from .robot import EXAMPLE_ROBOT_DATA_PREFIX, Robot
from .tracking import INPUTS, TrackingSettings, TrackingWeights

TOP_KEYS = ("robot", "horizon", "start", "goal", "obstacles", "bounds", "control", "objective", "solver",
            "tracking")
#: The keys of the ``tracking`` section (the feedback gains of uaplan track).
TRACKING_KEYS = ("state", "control", "final", "rate", "input")
ROBOT_KEYS = ("urdf", "passive", "friction", "gravity", "mass_scale", "locked")
FRAME_GOAL_KEYS = ("frame", "position", "point", "axes", "rest")
BOUND_KEYS = ("joint", "quantity", "lower", "upper", "urdf_limit")
#: The keys of a clearance bound (``bounds: - {distance: [link, obstacle], lower: 0.02}``).
DISTANCE_KEYS = ("distance", "lower")
#: Bounded quantities: state components, and the active joints' accelerations u and torques tau.
QUANTITIES = {"position": "state", "velocity": "state", "acceleration": "control", "torque": "torque"}
CONTROL_KEYS = ("basis", *(cls.size_key for cls in BASES.values()), "initial")
SOLVER_KEYS = tuple(SolverSettings.__dataclass_fields__)
INTEGER_SOLVER_KEYS = ("max_iterations", "steps", "segments")

_OPERATORS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
    ast.USub: operator.neg,
    ast.UAdd: operator.pos,
}


def _evaluate(node: ast.AST) -> float:
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id == "pi":
        return math.pi
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        left, right = _evaluate(node.left), _evaluate(node.right)
        if isinstance(node.op, ast.Pow) and left < 0 and not float(right).is_integer():
            raise ValueError("a negative number to a fractional power is not real")
        return _OPERATORS[type(node.op)](left, right)
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_evaluate(node.operand))
    raise ValueError("not a number or pi expression")


def _expression(text: str, key: str) -> float:
    """The value of a pi expression, refused past the documented length and size."""
    if len(text) > limits.EXPRESSION_LENGTH:
        raise TaskError(key, text, f"is longer than {limits.EXPRESSION_LENGTH} characters; "
                                   "write a number or a short expression in pi such as -pi/2")
    try:
        tree = ast.parse(text.strip(), mode="eval").body
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        raise TaskError(key, text, "must be a number or an expression in pi such as -pi/2") from None
    if sum(1 for _ in ast.walk(tree)) > limits.EXPRESSION_NODES:
        raise TaskError(key, text, f"has more than {limits.EXPRESSION_NODES} terms; write a number or a short "
                                   "expression in pi such as -pi/2")
    try:
        return _evaluate(tree)
    except OverflowError:
        raise TaskError(key, text, "overflows: its value is too large for a floating-point number") from None
    except ZeroDivisionError:
        raise TaskError(key, text, "divides by zero") from None
    except ValueError as e:
        reason = str(e) if "real" in str(e) else "must be a number or an expression in pi such as -pi/2"
        raise TaskError(key, text, reason) from None


def parse_number(value: Any, key: str) -> float:
    """A finite float from a YAML number or a string such as ``-pi/2`` or ``1e-6``."""
    if isinstance(value, bool):
        raise TaskError(key, value, "must be a number, not a boolean")
    if isinstance(value, int):
        try:
            number = float(value)
        except OverflowError:
            raise TaskError(key, value, "is too large for a floating-point number") from None
    elif isinstance(value, float):
        number = value
    elif isinstance(value, str):
        number = _expression(value, key)
    else:
        raise TaskError(key, value, "must be a number")
    if not math.isfinite(number):
        raise TaskError(key, value, "must be finite")
    return number


def _did_you_mean(word: str, choices) -> str:
    """``; did you mean 'x'?`` for the name among ``choices`` closest to ``word``, or nothing."""
    import difflib  # only for a message (2 ms of a solve's import otherwise)

    close = difflib.get_close_matches(word, list(choices), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


def _name(value: Any, key: str, choices, what: str | None = None) -> str:
    """One of the names ``choices`` (a list, a number or a mapping is refused as such)."""
    if not isinstance(value, str) or value not in choices:
        hint = _did_you_mean(value, choices) if isinstance(value, str) else ""
        reason = f"must be one of {', '.join(choices)}" if what is None else f"{what} (available: {', '.join(choices)})"
        raise TaskError(key, value, reason + hint)
    return value


def _list(value: Any, key: str, what: str) -> list:
    if not isinstance(value, list):
        raise TaskError(key, value, f"must be a list of {what}")
    if len(value) > limits.LIST_LENGTH:
        raise TaskError(key, f"<a list of {len(value)} entries>", f"has more than {limits.LIST_LENGTH} entries")
    return value


def _positive(value: Any, key: str, integer: bool = False) -> float | int:
    """A positive number (or integer) as written; its range is checked where it is used."""
    if integer:
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
            raise TaskError(key, value, "must be a positive integer")
        return value
    number = parse_number(value, key)
    if number <= 0:
        raise TaskError(key, value, "must be > 0")
    return number


def _mapping(value: Any, key: str, allowed: tuple[str, ...] | None = None) -> Mapping:
    if not isinstance(value, Mapping):
        raise TaskError(key, value, "must be a mapping (key: value)")
    if allowed is not None:
        for k in value:
            if k not in allowed:
                hint = _did_you_mean(str(k), allowed)
                prefix = f"{key}." if key else ""
                raise TaskError(f"{prefix}{k}", value[k], f"unknown key (valid: {', '.join(allowed)}){hint}")
    return value


def _required(mapping: Mapping, name: str, key: str) -> Any:
    if name not in mapping:
        raise TaskError(key, MISSING, "is required")
    return mapping[name]


@dataclass(frozen=True)
class Task:
    """A loaded task: the problem plus where it came from.

    Attributes:
        problem: The planning problem.
        path: The task file (``None`` when built from a mapping without a file).
        urdf: The URDF as given (path resolved against the task file, or ``example-robot-data:NAME``).
        tracking: The feedback gains' settings of ``uaplan track`` (the ``tracking`` section).
        scene: The robot's collision geometry and the ``obstacles`` (a
            :class:`~uaplan.collision.Scene`), or None for a task with neither obstacles nor
            clearance bounds.
    """

    problem: Problem
    path: str | None
    urdf: str
    tracking: TrackingSettings = TrackingSettings()
    scene: Any = None


def _yaml_loader():
    """PyYAML's safe loader that refuses a key given twice in one mapping (PyYAML keeps the last),
    on libyaml's parser where PyYAML was built with it (a task file in 1 ms instead of 15)."""
    import yaml

    class Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
        def construct_mapping(self, node, deep=False):
            seen = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    duplicate = key in seen
                except TypeError:  # an unhashable key: PyYAML's own error follows
                    break
                if duplicate:
                    raise yaml.constructor.ConstructorError(
                        "while constructing a mapping", node.start_mark,
                        f"found the key {shorten(key)} twice (first {seen[key]})", key_node.start_mark)
                seen[key] = str(key_node.start_mark).strip()
            return super().construct_mapping(node, deep=deep)

    return Loader


def read_yaml(path: str, what: str = "task file", limit: int = limits.TASK_FILE_BYTES) -> Any:
    """The parsed YAML of a regular file of at most ``limit`` bytes; TaskError with key ``errors.FILE``."""
    import stat

    import yaml

    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise TaskError(FILE, path, f"{what} does not exist") from None
    except OSError as e:
        raise TaskError(FILE, path, f"{what} cannot be read: {e.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else "not a regular file"
        raise TaskError(FILE, path, f"{what} is {kind}")
    if info.st_size > limit:
        raise TaskError(FILE, path, f"{what} has {info.st_size} bytes, more than the limit of {limit}")
    try:
        with open(path, "rb") as f:
            text = f.read(limit + 1).decode("utf-8")
        data = yaml.load(text, Loader=_yaml_loader())
    except yaml.YAMLError as e:
        raise TaskError(FILE, path, "is not valid YAML: "
                        + shorten_text(str(e).replace('"<unicode string>"', repr(path)))) from None
    except UnicodeDecodeError:
        raise TaskError(FILE, path, f"{what} is not UTF-8 text") from None
    except OSError as e:
        raise TaskError(FILE, path, f"{what} cannot be read: {e.strerror}") from None
    except RecursionError:
        raise TaskError(FILE, path, "is nested too deeply") from None
    except (ValueError, OverflowError, MemoryError) as e:  # e.g. an integer of more than 4300 digits
        raise TaskError(FILE, path, f"holds a value YAML cannot read: {shorten_text(str(e))}") from None
    if data is None:
        raise TaskError(FILE, path, f"{what} is empty")
    return data


def rewritten_task(path: str, output: str, robot: Mapping[str, Any] | None = None,
                   initial: np.ndarray | None = None, horizon: float | None = None) -> str:
    """The YAML text of the task file ``path`` changed for a file at ``output``: ``robot`` keys
    replaced (e.g. an identified ``mass_scale`` and ``friction``), ``control.initial`` set to
    ``initial`` and a free horizon's ``initial`` to ``horizon``, a relative URDF path (and a mesh
    obstacle's file) rebased on ``output``'s folder; the text is validated as a task before it is returned."""
    import yaml

    data = read_yaml(path)
    _mapping(data, "", TOP_KEYS)
    base, target = os.path.dirname(os.path.abspath(path)), os.path.dirname(os.path.abspath(output))
    robot_spec = dict(_mapping(data.get("robot"), "robot", ROBOT_KEYS))
    urdf = robot_spec.get("urdf")
    if isinstance(urdf, str) and not urdf.startswith(EXAMPLE_ROBOT_DATA_PREFIX) and not os.path.isabs(urdf):
        robot_spec["urdf"] = os.path.relpath(os.path.join(base, urdf), target)
    robot_spec.update(robot or {})
    data["robot"] = robot_spec
    if isinstance(data.get("obstacles"), list):  # a mesh obstacle's relative file, rebased too
        data["obstacles"] = [
            {**item, "file": os.path.relpath(os.path.join(base, item["file"]), target)}
            if isinstance(item, Mapping) and isinstance(item.get("file"), str) and not os.path.isabs(item["file"])
            else item for item in data["obstacles"]]
    if initial is not None:
        data["control"] = {**_mapping(data.get("control"), "control"), "initial": [float(v) for v in initial]}
    if horizon is not None and isinstance(data.get("horizon"), Mapping):
        data["horizon"] = {**data["horizon"], "initial": float(horizon)}
    text = (f"# {os.path.basename(output)}: {os.path.basename(path)} rewritten by uaplan\n"
            + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100))
    task_from_mapping(yaml.load(text, Loader=_yaml_loader()), target, output)
    return text


def load_task(path: str | os.PathLike) -> Task:
    """Read and validate a YAML task file."""
    if not isinstance(path, (str, os.PathLike)):
        raise ProblemError.of("path", path, "must be the path of a task file")
    path = os.fspath(path)
    data = read_yaml(path)
    try:
        return task_from_mapping(data, base_dir=os.path.dirname(os.path.abspath(path)), path=path)
    except TaskError as e:
        raise e.in_file(path) from e.__cause__
    except RecursionError:
        raise TaskError(FILE, path, "is nested too deeply").in_file(path) from None


def task_from_mapping(data: Any, base_dir: str = ".", path: str | None = None,
                      robots: "RobotCache | None" = None) -> Task:
    """Validate a task given as a mapping (the parsed YAML) and build its problem.

    ``robots``: a :class:`RobotCache` to take the robot from when the same one was built before
    (a sweep's tasks share their robots: the model and its compiled kernel are built once)."""
    data = _mapping(data, "", TOP_KEYS)

    robot_spec = _mapping(_required(data, "robot", "robot"), "robot", ROBOT_KEYS)
    urdf = _required(robot_spec, "urdf", "robot.urdf")
    if not isinstance(urdf, str) or not urdf.strip() or "\0" in urdf:
        raise TaskError("robot.urdf", urdf, f"must be a file path or {EXAMPLE_ROBOT_DATA_PREFIX}NAME")
    if not urdf.startswith(EXAMPLE_ROBOT_DATA_PREFIX) and not os.path.isabs(urdf):
        urdf = os.path.normpath(os.path.join(base_dir, urdf))
    passive = _required(robot_spec, "passive", "robot.passive")
    if isinstance(passive, str):
        passive = [passive]
    if not isinstance(passive, list) or not all(isinstance(p, str) for p in passive):
        raise TaskError("robot.passive", passive, "must be a list of joint names")
    friction = _joint_numbers(robot_spec, "friction", "coefficients")
    mass_scale = _joint_numbers(robot_spec, "mass_scale", "factors")
    locked = _joint_numbers(robot_spec, "locked", "values [rad or m]")
    gravity = None
    if robot_spec.get("gravity") is not None:
        g = robot_spec["gravity"]
        if not isinstance(g, list) or len(g) != 3:
            raise TaskError("robot.gravity", g, "must be a list of three numbers [m/s^2]")
        gravity = [parse_number(v, f"robot.gravity[{i}]") for i, v in enumerate(g)]

    if robots is None:
        robot = _load_robot(urdf, passive, friction, gravity, mass_scale, locked)
    else:
        robot = robots.get(urdf, passive, friction, gravity, mass_scale, locked)

    horizon, free_horizon = _horizon(_required(data, "horizon", "horizon"))

    start = _state(robot, _required(data, "start", "start"), "start")
    goal = _goal(robot, _required(data, "goal", "goal"))

    settings = _settings(data.get("solver"))
    obstacles = _obstacles(data.get("obstacles"), base_dir)
    scene = None
    entries = data.get("bounds") if isinstance(data.get("bounds"), list) else []
    if obstacles or any(isinstance(item, Mapping) and "distance" in item for item in entries):
        scene = _scene(robot, urdf, obstacles)
    bounds, origins = _bounds(robot, data.get("bounds"), scene)
    basis, initial = _control(robot, _required(data, "control", "control"), horizon)
    objective = _objective(robot, data.get("objective"), free_horizon is not None)
    try:
        problem = Problem(robot, start, goal, basis, bounds, initial, settings, objective=objective,
                          free_horizon=free_horizon)
    except ProblemError as e:
        raise _problem_task_error(e, origins, passive) from e
    return Task(problem, path, urdf, _tracking(robot, data.get("tracking")), scene)


def _obstacles(spec: Any, base_dir: str) -> list:
    """The ``obstacles`` section: a list of ``{name, shape, ...}`` (:mod:`uaplan.obstacles`)."""
    from .obstacles import SHAPES

    if spec is None:
        return []
    spec = _list(spec, "obstacles", "{name, shape, ...}")
    if len(spec) > limits.OBSTACLES:
        raise TaskError("obstacles", f"<{len(spec)} entries>", f"has more than {limits.OBSTACLES} obstacles")
    made = []
    for i, item in enumerate(spec):
        key = f"obstacles[{i}]"
        item = _mapping(item, key)
        shape = _name(_required(item, "shape", f"{key}.shape"), f"{key}.shape", tuple(SHAPES))
        cls = SHAPES[shape]
        allowed = ("name", "shape", *cls.keys) + (() if shape == "halfspace" else ("position", "rpy"))
        _mapping(item, key, allowed)
        arguments: dict[str, Any] = {"name": _required(item, "name", f"{key}.name")}
        for name in allowed[2:]:
            if name not in item:
                continue
            value = item[name]
            if name == "file":
                if not isinstance(value, str) or not value.strip() or "\0" in value:
                    raise TaskError(f"{key}.file", value, "must be the path of a mesh file")
                value = os.path.normpath(os.path.join(base_dir, value))
            elif isinstance(value, list):
                if len(value) != 3:
                    raise TaskError(f"{key}.{name}", value, "must be a list of three numbers")
                value = [parse_number(v, f"{key}.{name}[{j}]") for j, v in enumerate(value)]
            else:
                value = parse_number(value, f"{key}.{name}")
            arguments[name] = value
        try:
            made.append(cls(**arguments))
        except ModelError as e:
            raise TaskError(f"{key}.{e.argument}" if e.argument else key, e.value, e.reason) from e
        except TypeError:  # a required key of the shape is missing
            missing = [k for k in cls.keys if k not in arguments and k != "scale" and k != "offset"]
            raise TaskError(f"{key}.{missing[0] if missing else 'shape'}", MISSING,
                            f"is required for a {shape}") from None
    return made


def _scene(robot: Robot, urdf: str, obstacles: list):
    from .collision import Scene

    try:
        return Scene(robot, urdf, obstacles)
    except ModelError as e:
        if e.argument is not None and e.argument.startswith("obstacles["):
            raise TaskError(e.argument, e.value, e.reason) from e
        raise TaskError("robot.urdf", urdf, str(e)) from e


def _tracking(robot: Robot, spec: Any) -> TrackingSettings:
    """``tracking``: the LQR weights (``state``: one number or 2n, ``control``: one or m,
    ``final``: one or 2n), the control ``rate`` [Hz] and the ``input`` (torque or acceleration)."""
    if spec is None:
        return TrackingSettings()
    spec = _mapping(spec, "tracking", TRACKING_KEYS)
    values: dict[str, Any] = {}
    for name, size in (("state", robot.state_dim), ("control", robot.m), ("final", robot.state_dim)):
        if name not in spec:
            continue
        value = spec[name]
        key = f"tracking.{name}"
        if isinstance(value, list):
            if len(value) != size:
                raise TaskError(key, value, f"must be one number or {size} numbers")
            values[name] = [parse_number(v, f"{key}[{i}]") for i, v in enumerate(value)]
        else:
            values[name] = parse_number(value, key)
    weights = TrackingWeights(**values)
    try:
        weights.matrices(robot.state_dim, robot.m)
    except ProblemError as e:
        raise TaskError(e.argument or "tracking", e.value, e.reason) from None
    rate = 1000.0
    if "rate" in spec:
        rate = parse_number(spec["rate"], "tracking.rate")
        if not 1.0 <= rate <= limits.CONTROL_RATE:
            raise TaskError("tracking.rate", spec["rate"], f"must be in [1, {limits.CONTROL_RATE:g}] Hz")
    kind = _name(spec.get("input", INPUTS[0]), "tracking.input", INPUTS)
    return TrackingSettings(weights, rate, kind)


def _problem_task_error(error: ProblemError, origins: list[int], passive: list[str]) -> TaskError:
    """A :class:`ProblemError` of the Problem at the task key of the argument it names."""
    argument = error.argument or ""
    if argument.startswith("bounds[") and "]" in argument:
        index = int(argument[len("bounds["): argument.index("]")])
        key = f"bounds[{origins[index]}]" + argument[argument.index("]") + 1:]
    elif argument.startswith("settings."):
        key = "solver." + argument[len("settings."):]
    elif argument == "initial":
        key = "control.initial"
    elif argument in ("start", "goal"):
        key = argument
    else:  # the robot's inertia at the start: a matter of the passive joints
        return TaskError("robot.passive", passive, str(error))
    return TaskError(key, error.value, error.reason)


def _joint_numbers(robot_spec: Mapping, key: str, what: str) -> dict[str, float] | None:
    """``robot.friction``, ``robot.mass_scale`` or ``robot.locked``: joint names to numbers
    (checked by Robot)."""
    if robot_spec.get(key) is None:
        return None
    spec = _mapping(robot_spec[key], f"robot.{key}")
    numbers = {}
    for name, value in spec.items():
        if not isinstance(name, str):
            raise TaskError(f"robot.{key}", name, f"must map joint names to {what}")
        numbers[name] = parse_number(value, f"robot.{key}.{name}")
    return numbers


class RobotCache:
    """The robots of recent tasks, by what builds them (URDF, passive joints, friction, gravity,
    mass scales), at most ``size`` of them (the least recently used is dropped)."""

    def __init__(self, size: int = 32):
        from collections import OrderedDict

        self.size = size
        self._robots: "OrderedDict[tuple, Robot]" = OrderedDict()

    def get(self, urdf, passive, friction, gravity, mass_scale=None, locked=None) -> Robot:
        def frozen(numbers):
            return None if not numbers else tuple(sorted(numbers.items()))

        key = (urdf, tuple(passive), frozen(friction), None if gravity is None else tuple(gravity),
               frozen(mass_scale), frozen(locked))
        if key in self._robots:
            self._robots.move_to_end(key)
            return self._robots[key]
        robot = _load_robot(urdf, passive, friction, gravity, mass_scale, locked)
        self._robots[key] = robot
        if len(self._robots) > self.size:
            self._robots.popitem(last=False)
        return robot

    def __len__(self) -> int:
        return len(self._robots)


def _load_robot(urdf, passive, friction, gravity, mass_scale=None, locked=None) -> Robot:
    try:
        return Robot.from_urdf(urdf, passive, friction=friction, gravity=gravity, mass_scale=mass_scale,
                               locked=locked)
    except ModelError as e:  # (a URDF that does not parse names no argument: robot.urdf)
        raise _task_error(e, "robot", "robot.urdf", urdf) from e


def _task_error(error: ModelError, section: str, key: str, value: Any) -> TaskError:
    """A :class:`ModelError` as a TaskError at the task key of the argument it names (the
    ``passive[1]`` of Robot is ``robot.passive[1]``), else at ``key`` with ``value``."""
    if error.argument is None:
        return TaskError(key, value, error.reason)
    return TaskError(f"{section}.{error.argument}", error.value, error.reason)


def _state(robot: Robot, spec: Any, key: str) -> np.ndarray:
    spec = _mapping(spec, key)
    names = robot.joint_names
    for name in spec:
        if name not in names:
            raise TaskError(f"{key}.{name}", spec[name], f"joint not in the URDF (joints: {', '.join(names)})")
    x = np.zeros(robot.state_dim)
    for name in names:
        if name not in spec:
            raise TaskError(f"{key}.{name}", MISSING, "every joint needs [position, velocity]")
        pair = spec[name]
        if not isinstance(pair, list) or len(pair) != 2:
            raise TaskError(f"{key}.{name}", pair, "must be [position, velocity]")
        x[robot.state_index(name, "position")] = parse_number(pair[0], f"{key}.{name}[0]")
        x[robot.state_index(name, "velocity")] = parse_number(pair[1], f"{key}.{name}[1]")
    return x


def _goal(robot: Robot, spec: Any) -> np.ndarray | FrameGoal:
    """A state (every joint's [position, velocity]) or a frame goal (``frame:`` key)."""
    if not (isinstance(spec, Mapping) and "frame" in spec):
        return _state(robot, spec, "goal")
    spec = _mapping(spec, "goal", FRAME_GOAL_KEYS)
    frame = spec["frame"]
    if not isinstance(frame, str):
        raise TaskError("goal.frame", frame, "must be the name of a frame (link or joint) of the URDF")

    def vector(name, default=None):
        value = spec.get(name, default)
        if value is None:
            raise TaskError(f"goal.{name}", MISSING, "is required: the target [x, y, z] in the world [m]")
        if not isinstance(value, list) or len(value) != 3:
            raise TaskError(f"goal.{name}", value, "must be three numbers [x, y, z] [m]")
        return [parse_number(v, f"goal.{name}[{i}]") for i, v in enumerate(value)]

    position = vector("position")
    point = vector("point", [0, 0, 0])
    axes = spec.get("axes", "xyz")
    if isinstance(axes, list) and all(isinstance(a, str) for a in axes):
        axes = "".join(axes)
    if not isinstance(axes, str):
        raise TaskError("goal.axes", axes, "must be distinct world axes among x, y, z, e.g. [x, z]")
    rest = spec.get("rest", "none")
    if rest == "none":
        rest = []
    elif rest == "passive":
        rest = [j.name for j in robot.passive_joints]
    elif rest == "all":
        rest = robot.joint_names
    elif not (isinstance(rest, list) and all(isinstance(r, str) for r in rest)):
        raise TaskError("goal.rest", rest, "must be none, passive, all or a list of joint names")
    try:
        return FrameGoal(robot, frame, position, point, axes, rest)
    except ModelError as e:
        raise _task_error(e, "goal", "goal", spec) from e


def _bounds(robot: Robot, spec: Any, scene: Any = None) -> tuple[list[Constraint], list[int]]:
    """The constraints, and for each the index of the task-file entry it came from (one entry may
    expand into several, e.g. ``joint: all``).  An entry's kind is told by its first key, one of
    :data:`BOUND_ENTRIES`."""
    if spec is None:
        return [], []
    spec = _list(spec, "bounds", "{joint, quantity, lower, upper}")
    bounds: list[Constraint] = []
    origins: list[int] = []
    seen: dict[tuple, int] = {}
    for i, item in enumerate(spec):
        key = f"bounds[{i}]"
        if not isinstance(item, dict):
            item = _mapping(item, key, BOUND_KEYS)  # raises: not a mapping
        kinds = [entry for entry in BOUND_ENTRIES if entry in item]
        entry = kinds[0] if kinds else "joint"  # the joint entry names what is missing
        for c in BOUND_ENTRIES[entry](robot, item, key, scene):
            identity = (c.kind, c.label, *map(tuple, c.limits))
            if identity in seen:
                raise TaskError(key, dict(item), f"repeats bounds[{seen[identity]}] on {c.label}: "
                                                 "give each bound once")
            seen[identity] = i
            if len(bounds) == limits.BOUNDS:
                raise TaskError("bounds", f"<{len(spec)} entries>",
                                f"expands to more than {limits.BOUNDS} bounds")
            bounds.append(c)
            origins.append(i)
    return bounds, origins


def _joint_bounds(robot: Robot, item: Any, key: str, scene: Any = None) -> list[Constraint]:
    """``{joint, quantity, lower, upper}`` or ``{joint, quantity, urdf_limit: true}``: a bound
    on a joint's position, velocity, acceleration (its control) or torque; ``joint: all`` makes
    one per joint that has the quantity."""
    item = _mapping(item, key, BOUND_KEYS)
    joint = _required(item, "joint", f"{key}.joint")
    quantity = _name(_required(item, "quantity", f"{key}.quantity"), f"{key}.quantity", tuple(QUANTITIES))
    kind = QUANTITIES[quantity]
    if not isinstance(joint, str):
        raise TaskError(f"{key}.joint", joint, f"must be a joint name (joints: {', '.join(robot.joint_names)}; "
                                               "or 'all')")
    if joint == "all" and "all" not in robot.joint_names:
        joints = robot.active_joints if kind != "state" else robot.joints
    elif joint in robot.joint_names:
        joints = (robot.joint(joint),)
        if kind != "state" and joints[0].passive:
            raise TaskError(f"{key}.joint", joint, f"is passive: only active joints have {_article(quantity)} "
                            f"to bound (active: {', '.join(j.name for j in robot.active_joints)})")
    else:
        raise TaskError(f"{key}.joint", joint,
                        f"joint not in the URDF (joints: {', '.join(robot.joint_names)}; or 'all')")
    from_urdf = item.get("urdf_limit", False)
    if not isinstance(from_urdf, bool):
        raise TaskError(f"{key}.urdf_limit", from_urdf, "must be true or false")
    if from_urdf and ("lower" in item or "upper" in item):
        raise TaskError(f"{key}.urdf_limit", from_urdf,
                        "takes the limits from the URDF: give it or lower/upper, not both")
    if not from_urdf and item.get("lower") is None and item.get("upper") is None:
        raise TaskError(key, dict(item), "needs 'lower', 'upper' or both (or urdf_limit: true)")
    made: list[Constraint] = []
    for j in joints:
        if from_urdf:
            lower, upper = _urdf_limits(robot, j, quantity, f"{key}.urdf_limit")
        else:
            lower = parse_number(item["lower"], f"{key}.lower") if item.get("lower") is not None else -math.inf
            upper = parse_number(item["upper"], f"{key}.upper") if item.get("upper") is not None else math.inf
            if not lower < upper:
                raise TaskError(f"{key}.lower", item.get("lower"), f"must be < upper = {item.get('upper')}")
        if len(made) == limits.BOUNDS:
            raise TaskError("bounds", f"<{key}>", f"expands to more than {limits.BOUNDS} bounds")
        index = robot.state_index(j.name, quantity) if kind == "state" else robot.active_joints.index(j)
        made.append(Bound(index, lower, upper, f"{j.name}.{quantity}", kind))
    return made


def _distance_bounds(robot: Robot, item: Any, key: str, scene: Any = None) -> list[Constraint]:
    """``{distance: [LINK or all, OBSTACLE, LINK or all], lower: 0.02}``: a clearance bound, one
    row per pair of geometries (:class:`~uaplan.constraints.Clearance`)."""
    from .constraints import Clearance

    item = _mapping(item, key, DISTANCE_KEYS)
    names = _required(item, "distance", f"{key}.distance")
    if not isinstance(names, list) or len(names) != 2 or not all(isinstance(n, str) for n in names):
        raise TaskError(f"{key}.distance", names, "must be two names [link or all, obstacle or link or all]")
    lower = parse_number(item.get("lower", 0.0), f"{key}.lower")
    try:
        return [Clearance(scene, names, lower)]
    except ProblemError as e:  # (a ModelError of the scene names distance[0] or distance[1])
        raise TaskError(f"{key}.{e.argument or 'distance'}", e.value, e.reason) from e


#: The kinds of ``bounds`` entries, by the key that tells them apart, and their parsers
#: (robot, entry, its key, the scene or None) -> constraints.  A new constraint kind adds its
#: entry here.
BOUND_ENTRIES: dict[str, Callable[[Robot, Any, str, Any], list[Constraint]]] = {
    "joint": _joint_bounds, "distance": _distance_bounds}


def _article(word: str) -> str:
    return ("an " if word[0] in "aeiou" else "a ") + word


def _urdf_limits(robot: Robot, joint, quantity: str, key: str) -> tuple[float, float]:
    """The URDF's <limit> of a joint: lower/upper for positions, +-velocity, +-effort."""
    tree = robot.tree
    if quantity == "position":
        if joint.kind == "continuous":
            raise TaskError(key, True, f"joint {joint.name!r} is continuous: its URDF has no position limits")
        lower, upper = float(tree.lower[joint.idx_q]), float(tree.upper[joint.idx_q])
    elif quantity == "acceleration":
        raise TaskError(key, True, "a URDF has no acceleration limits; give lower/upper")
    else:
        limit = float((tree.velocity if quantity == "velocity" else tree.effort)[joint.idx_v])
        lower, upper = -limit, limit
    if not (math.isfinite(lower) and math.isfinite(upper) and lower < upper):
        tag = {"position": "lower/upper", "velocity": "velocity", "torque": "effort"}[quantity]
        raise TaskError(key, True, f"joint {joint.name!r} has no usable <limit {tag}> in the URDF "
                                   f"(read [{lower:g}, {upper:g}])")
    return lower, upper


def _control(robot: Robot, spec: Any, horizon: float) -> tuple[ControlBasis, np.ndarray | None]:
    spec = _mapping(spec, "control", CONTROL_KEYS)
    name = _name(spec.get("basis", FourierBasis.name), "control.basis", tuple(sorted(BASES)), "unknown basis")
    cls = BASES[name]
    for other in BASES.values():
        if other.size_key != cls.size_key and other.size_key in spec:
            raise TaskError(f"control.{other.size_key}", spec[other.size_key],
                            f"belongs to the {other.name} basis; the {name} basis takes control.{cls.size_key}")
    key = f"control.{cls.size_key}"
    size = _required(spec, cls.size_key, key)
    if isinstance(size, float) and size.is_integer():
        size = int(size)
    try:  # each basis checks its own size (Legendre takes degree 0, B-splines need 2 knots)
        basis = cls(size, horizon)
    except ProblemError as e:
        raise TaskError(key, size, e.reason) from None
    parameters = basis.parameter_size(robot.m)
    if parameters > limits.PARAMETERS:
        raise TaskError(key, size, f"gives {parameters} control parameters ({basis.n_functions} per active joint x "
                                   f"{robot.m}), more than the limit of {limits.PARAMETERS}")
    initial = spec.get("initial")
    if initial is not None:
        # its length is checked by the Problem, against the basis and the active joints
        initial = _list(initial, "control.initial", f"{parameters} numbers")
        initial = np.array([parse_number(v, f"control.initial[{i}]") for i, v in enumerate(initial)])
    return basis, initial


#: The keys of a free horizon.
HORIZON_KEYS = ("min", "max", "initial")


def _horizon(spec: Any) -> tuple[float, FreeHorizon | None]:
    """``horizon``: a number of seconds, or a free horizon ``{min, max, initial}`` (initial
    defaults to the middle of [min, max]); (the horizon the basis is built on, the free horizon)."""
    low, high = limits.HORIZON
    if not isinstance(spec, Mapping):
        horizon = _positive(spec, "horizon")
        if not low <= horizon <= high:
            raise TaskError("horizon", spec, f"must be in [{low:g}, {high:g}] s")
        return horizon, None
    spec = _mapping(spec, "horizon", HORIZON_KEYS)
    values = {}
    for name in HORIZON_KEYS[:2]:
        value = parse_number(_required(spec, name, f"horizon.{name}"), f"horizon.{name}")
        if not low <= value <= high:
            raise TaskError(f"horizon.{name}", spec[name], f"must be in [{low:g}, {high:g}] s")
        values[name] = value
    if not values["min"] < values["max"]:
        raise TaskError("horizon.max", spec["max"], f"must exceed horizon.min = {values['min']:g}")
    initial = 0.5 * (values["min"] + values["max"])
    if "initial" in spec:
        initial = parse_number(spec["initial"], "horizon.initial")
        if not values["min"] <= initial <= values["max"]:
            raise TaskError("horizon.initial", spec["initial"],
                            f"must be inside [horizon.min, horizon.max] = [{values['min']:g}, {values['max']:g}] s")
    return initial, FreeHorizon(values["min"], values["max"], initial)


#: The keys of an objective term given as a mapping.
OBJECTIVE_TERM_KEYS = ("weight", "weights")


def _objective(robot: Robot, spec: Any, free: bool = False) -> Objective | None:
    """``objective``: none (the default), a term's name, or a mapping of terms to weights or to
    ``{weight, weights: {joint: w}}``, e.g. ``{control_effort: 1, torque_effort: 0.1}``."""
    names = (*TERMS, "none")
    if spec is None or spec == "none":
        return None
    if isinstance(spec, str):
        spec = {_name(spec, "objective", names): 1.0}
    spec = _mapping(spec, "objective", names[:-1])
    if not spec:
        raise TaskError("objective", dict(spec), "names no term (terms: " + ", ".join(TERMS) + "; or none)")
    if "duration" in spec and not free:
        raise TaskError("objective.duration", spec["duration"], "needs a free horizon (horizon: {min: ..., "
                        "max: ..., initial: ...}): with a fixed horizon the duration is a constant")
    terms = []
    for name, value in spec.items():
        key = f"objective.{name}"
        weight, weights = value, None
        if isinstance(value, Mapping):
            value = _mapping(value, key, OBJECTIVE_TERM_KEYS)
            weight = value.get("weight", 1.0)
            if "weights" in value:
                if name == "duration":
                    raise TaskError(f"{key}.weights", value["weights"], "a duration has no per-joint weights")
                weights = {joint: parse_number(w, f"{key}.weights.{joint}")
                           for joint, w in _mapping(value["weights"], f"{key}.weights").items()}
        weight = parse_number(weight, f"{key}.weight" if isinstance(spec[name], Mapping) else key)
        if not 0 < weight <= limits.WEIGHT:
            raise TaskError(f"{key}.weight" if isinstance(spec[name], Mapping) else key, weight,
                            f"must be a number in (0, {limits.WEIGHT:g}]")
        try:
            cost = TERMS[name]() if weights is None else TERMS[name].by_joint(robot, weights)  # type: ignore[attr-defined]
        except ProblemError as e:
            raise TaskError(f"{key}.{e.argument}", e.value, e.reason) from None
        terms.append((weight, cost))
    return Objective(terms)


def _settings(spec: Any) -> SolverSettings:
    if spec is None:
        return SolverSettings()
    spec = _mapping(spec, "solver", SOLVER_KEYS)
    values: dict[str, Any] = {}
    for name, value in spec.items():
        key = f"solver.{name}"
        if name in ("integrator", "kernel"):
            values[name] = _name(value, key, INTEGRATORS if name == "integrator" else KERNELS)
        elif name in ("refinements", "grow_obstacles"):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise TaskError(key, value, "must be an integer >= 0")
            values[name] = value
        else:
            values[name] = _positive(value, key, integer=name in INTEGER_SOLVER_KEYS)
    try:
        return SolverSettings(**values)
    except ProblemError as e:
        raise TaskError("solver." + (e.argument or ""), e.value, e.reason) from None
