"""The constraint family: what must stay inside limits along a motion (6), one class per kind.

A :class:`Constraint` is a vector quantity z(x, u, tau) with limits ``lower <= z <= upper`` for
all t in [0, T], where x = (q_a, dq_a, q_b, dq_b) is the state, u the control (the active
joints' accelerations) and tau the actuator torques of the feedback law (3).  A member says what
z is and how it changes (:meth:`~Constraint.values`, :meth:`~Constraint.jacobians`); everything
else - the penalty (10) in :mod:`uaplan.penalty`, both kernels' integration, the dense
re-simulation's :class:`~uaplan.verification.BoundReport`, the progress margin - asks only this
interface.  The members here are the box bounds on one component of x, u or tau
(:class:`StateBound`, :class:`ControlBound`, :class:`TorqueBound`, all a :class:`Bound`) and the
clearance between links and obstacles (:class:`Clearance`, signed distances from
:mod:`uaplan.collision`); a new kind is one more subclass of :class:`Constraint` plus its
task-file entry in :mod:`uaplan.task`.

The compiled kernel integrates a member whose :meth:`~Constraint.compiled_spec` names a kind it
knows (``_kernel.BOUND_KINDS``); a problem with any other member runs on the Python kernel.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from . import validation
from .errors import ProblemError, shorten


class Constraint(ABC):
    """z(x, u, tau) within [lower, upper] row by row, for all t in [0, T].

    Subclasses set ``kind`` (the name in messages and, where the compiled kernel has it, its
    code), ``needs_torque``, ``state_only`` and the attributes ``labels`` (one per row),
    ``lower`` and ``upper`` (floats or arrays of ``size``; +-inf for no limit on that side), and
    implement :meth:`values` and :meth:`jacobians`.
    """

    #: Name of the kind (``state``, ``control``, ``torque``, ...).
    kind: ClassVar[str] = ""
    #: Whether z depends on the actuator torques tau(x, u) of (3).
    needs_torque: ClassVar[bool] = False
    #: Whether z depends on the state alone (then the start and a goal state must be inside).
    state_only: ClassVar[bool] = False
    #: The figure panel the rows share (their unit), or None for one panel per row.
    panel: ClassVar[str | None] = None

    labels: tuple[str, ...]
    lower: Any
    upper: Any

    @property
    def size(self) -> int:
        """Number of rows of z."""
        return len(self.labels)

    @property
    def label(self) -> str:
        """The rows' labels in one string."""
        return ", ".join(self.labels)

    @property
    def limits(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower (size,), upper (size,)) as arrays."""
        shape = (self.size,)
        return (np.broadcast_to(np.asarray(self.lower, float), shape),
                np.broadcast_to(np.asarray(self.upper, float), shape))

    @abstractmethod
    def values(self, x: np.ndarray, u: np.ndarray | None, tau: np.ndarray | None = None) -> np.ndarray:
        """z at states x (..., 2n), controls u (..., m) and torques tau (..., m): (..., size).

        ``u`` may be None for a state-only member, ``tau`` is None unless ``needs_torque``."""

    @abstractmethod
    def jacobians(self, x: np.ndarray, u: np.ndarray | None,
                  tau: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """(dz/dx (size, 2n), dz/du (size, m), dz/dtau (size, m) or None) at one state.

        The penalty chains dz/dtau through tau(x, u); it is None when z does not use tau."""

    def values_and_jacobians(self, x: np.ndarray, u: np.ndarray | None, tau: np.ndarray | None = None):
        """(z (size,), (dz/dx, dz/du, dz/dtau or None)) at one state: what the penalty's gradient
        needs at each stage.  A member whose values and Jacobians share their work (a distance
        and its witness points) computes both at once."""
        return self.values(x, u, tau), self.jacobians(x, u, tau)

    def check(self, state_dim: int, control_dim: int) -> str | None:
        """Why this member cannot be used on a problem of these dimensions, or None."""
        return None

    def compiled_spec(self) -> tuple[str, int] | None:
        """(the compiled kernel's kind name, its index) for a member the kernel integrates, or
        None (then the Python kernel runs the problem)."""
        return None

    def fingerprint_items(self) -> tuple:
        """What identifies the member in :meth:`Problem.fingerprint <uaplan.problem.Problem.fingerprint>`."""
        return (self.kind, repr(self))

    def violation(self, values: np.ndarray) -> float:
        """Largest amount by which ``values`` (..., size) leave the limits (<= 0 when held)."""
        values = np.asarray(values, float).reshape(-1, self.size)
        lower, upper = self.limits
        return float(max(np.max(values - upper), np.max(lower - values)))

    def margin(self, values: np.ndarray) -> float:
        """Smallest distance of ``values`` to a limit (negative when violated)."""
        return -self.violation(values)


#: Where a box bound's quantity is: 0 the state x, 1 the control u, 2 the torques tau.
SOURCES = {"state": 0, "control": 1, "torque": 2}


class Bound(Constraint):
    """``lower <= z(t) <= upper`` on one component z of x, u or tau (either side may be infinite).

    ``Bound(index, lower, upper, label, kind)`` makes the member of that kind:
    :class:`StateBound` (``kind="state"``, the default), :class:`ControlBound` or
    :class:`TorqueBound`.

    Attributes:
        index: For a state bound the component of x = (q_a, dq_a, q_b, dq_b); for control and
            torque bounds the active joint's position k among the active joints.
        lower: Lower limit (``-inf``, or None, for none).
        upper: Upper limit (``+inf``, or None, for none).
        label: Human-readable name, e.g. ``cart.position`` or ``shoulder.torque``.
    """

    _KINDS: ClassVar[dict[str, type["Bound"]]] = {}

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        Bound._KINDS[cls.kind] = cls

    def __new__(cls, index: int, lower: float | None = None, upper: float | None = None, label: str = "",
                kind: str | None = None):
        if cls is Bound:
            kind = "state" if kind is None else kind
            if not isinstance(kind, str) or kind not in Bound._KINDS:
                reason = f"must be one of {', '.join(Bound._KINDS)}"
                raise ProblemError(f"bound {shorten(label)}: kind {reason}, got {shorten(kind)}", "kind", kind,
                                   reason)
            cls = Bound._KINDS[kind]
        return super().__new__(cls)

    def __init__(self, index: int, lower: float | None = None, upper: float | None = None, label: str = "",
                 kind: str | None = None):
        if kind is not None and kind != self.kind:
            raise ProblemError.of("kind", kind, f"a {type(self).__name__} has kind {self.kind!r}")
        validation.integer("index", index, 0, 2**31 - 1)
        if not isinstance(label, str):
            raise ProblemError.of("label", label, "must be a string")
        limits = {}
        for name, value, none in (("lower", lower, -math.inf), ("upper", upper, math.inf)):
            if value is None:  # no limit on that side
                value = none
            if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ProblemError.of(name, value, f"bound {shorten(label)}: must be a number (or None for no limit)")
            if math.isnan(value):
                raise ProblemError.of(name, value, f"bound {shorten(label)}: NaN limit")
            limits[name] = float(value)
        lower, upper = limits["lower"], limits["upper"]
        if lower == -math.inf and upper == math.inf:
            raise ProblemError.of("lower", lower, f"bound {shorten(label)}: needs a lower or an upper limit")
        if not lower < upper:
            raise ProblemError.of("lower", lower, f"bound {shorten(label)}: lower must be < upper, got "
                                                  f"lower={lower}, upper={upper}")
        object.__setattr__(self, "index", int(index))
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)
        object.__setattr__(self, "label", label)
        object.__setattr__(self, "labels", (label,))

    index: int
    lower: float
    upper: float
    label: str = ""  # an attribute of each bound, in place of the base's joined row labels

    def __setattr__(self, name, value):
        raise AttributeError(f"a {type(self).__name__} is immutable")

    def __reduce__(self):
        return type(self), (self.index, self.lower, self.upper, self.label)

    def __eq__(self, other):
        return (type(other) is type(self) and (self.index, self.lower, self.upper, self.label)
                == (other.index, other.lower, other.upper, other.label))

    def __hash__(self):
        return hash((type(self), self.index, self.lower, self.upper, self.label))

    def __repr__(self):
        return (f"{type(self).__name__}(index={self.index}, lower={self.lower}, upper={self.upper}, "
                f"label={self.label!r})")

    def _source(self, x, u, tau) -> np.ndarray:
        return np.asarray(x)

    def values(self, x, u, tau=None) -> np.ndarray:
        return self._source(x, u, tau)[..., self.index: self.index + 1]

    def jacobians(self, x, u, tau=None):
        dx, du = np.zeros((1, np.shape(x)[-1])), np.zeros((1, 0 if u is None else np.shape(u)[-1]))
        dtau = np.zeros((1, du.shape[1])) if self.needs_torque else None
        (dx, du, dtau)[SOURCES[self.kind]][0, self.index] = 1.0
        return dx, du, dtau

    def check(self, state_dim: int, control_dim: int) -> str | None:
        size = state_dim if self.kind == "state" else control_dim
        if not self.index < size:
            what = "state index" if self.kind == "state" else f"{self.kind} bound: active joint index"
            return f"{what} must be in [0, {size})"
        return None

    def compiled_spec(self) -> tuple[str, int]:
        return self.kind, self.index

    def fingerprint_items(self) -> tuple:
        return (self.kind, self.label, [self.index, self.lower, self.upper])


class StateBound(Bound):
    """A bound on the state component x[index] (a joint's position or velocity)."""

    kind = "state"
    state_only = True


class ControlBound(Bound):
    """A bound on the control u[index]: the acceleration of the index-th active joint."""

    kind = "control"

    def _source(self, x, u, tau):
        if u is None:
            raise ProblemError.of("u", u, f"bound {shorten(self.label)} needs the controls")
        return np.asarray(u)


class TorqueBound(Bound):
    """A bound on tau[index], the index-th active joint's torque (or force) of the law (3)."""

    kind = "torque"
    needs_torque = True

    def _source(self, x, u, tau):
        if tau is None:
            raise ProblemError.of("tau", tau, f"bound {shorten(self.label)} needs the torques")
        return np.asarray(tau)


#: The box bounds' kinds, for messages (``Bound(..., kind=...)`` takes one of these).
KINDS = tuple(Bound._KINDS)



class Clearance(Constraint):
    """Signed distances between the robot's links and the world (or each other) at least ``lower``.

    One row per pair of geometries that ``Scene.pairs(first, second)`` makes: ``first`` a link
    or ``all``, ``second`` an obstacle, ``all`` obstacles or another link (self-collision).  The
    distances and their gradients are :mod:`uaplan.collision`'s (coal's signed distance, exact
    gradients from the witness points for convex geometry); the compiled kernel has no such
    member, so a problem with one runs on the Python kernel.

    Args:
        scene: The :class:`~uaplan.collision.Scene`: the robot's collision geometry and the obstacles.
        distance: The two names ``(first, second)``.
        lower: The least distance [m] (0: touching is the limit; negative: that much penetration allowed).
    """

    kind = "distance"
    state_only = True
    #: A figure draws every clearance row in one panel.
    panel = "distance [m]"

    def __init__(self, scene, distance: Any, lower: float = 0.0):
        from .collision import Scene

        if not isinstance(scene, Scene):
            raise ProblemError.of("scene", scene, "must be a uaplan Scene (the robot's collision geometry and the "
                                                  "obstacles)")
        if isinstance(distance, str) or not isinstance(distance, (list, tuple)) or len(distance) != 2:
            raise ProblemError.of("distance", distance, "must be two names [link or all, obstacle, link or all]")
        if isinstance(lower, bool) or not isinstance(lower, (int, float, np.integer, np.floating)) or \
                not math.isfinite(lower) or abs(lower) > 10.0:
            raise ProblemError.of("lower", lower, "must be a distance in [-10, 10] m")
        self.scene = scene
        self.names = (distance[0], distance[1])
        self.pairs = tuple(scene.pairs(*self.names))
        self.lower = float(lower)
        self.upper = math.inf
        self.labels = tuple(scene.label(p) for p in self.pairs)
        self._data = scene.create_data()

    def __reduce__(self):
        return type(self), (self.scene, list(self.names), self.lower)

    def scaled(self, factor: float) -> "Clearance":
        """The same bound against the obstacles shrunk by ``factor`` in (0, 1] about their
        centres (:meth:`Scene.scaled`; the same pairs): a stage of :mod:`uaplan.obstacle_growth`."""
        return Clearance(self.scene.scaled(factor), list(self.names), self.lower)

    def __repr__(self):
        return f"Clearance({self.scene!r}, distance={list(self.names)}, lower={self.lower})"

    def __eq__(self, other):
        return type(other) is type(self) and self.fingerprint_items() == other.fingerprint_items()

    def __hash__(self):
        return hash(self.labels)

    def values(self, x, u=None, tau=None) -> np.ndarray:
        x = np.asarray(x, float)
        flat = x.reshape(-1, x.shape[-1])
        robot = self.scene.robot
        out = np.array([self._data.distances(robot.split(xk)[0], self.pairs) for xk in flat])
        return out.reshape(*x.shape[:-1], self.size)

    def jacobians(self, x, u=None, tau=None):
        return self.values_and_jacobians(x, u, tau)[1]

    def values_and_jacobians(self, x, u=None, tau=None):
        x = np.asarray(x, float)
        robot = self.scene.robot
        d, jac = self._data.distances_and_jacobians(robot.split(x)[0], self.pairs)
        dx = np.zeros((self.size, x.shape[-1]))
        dx[:, robot.pos_in_x] = jac  # d/dtheta: the tangent of a continuous joint is its unwrapped angle
        return d, (dx, np.zeros((self.size, 0 if u is None else np.shape(u)[-1])), None)

    def check(self, state_dim: int, control_dim: int) -> str | None:
        if self.scene.robot.state_dim != state_dim:
            return f"its scene's robot has {self.scene.robot.state_dim} states, the problem's {state_dim}"
        return None

    def fingerprint_items(self) -> tuple:
        geometries = sorted({i for pair in self.pairs for i in pair})
        return (self.kind, "\n".join(self.labels), [self.lower],
                repr(tuple(self.scene.describe(i) for i in geometries)))
