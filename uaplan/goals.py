"""What the end point must reach: the output map y = k(x(T)) and its Jacobian.

The endogenous-configuration method drives any output of the end point to its target: the
iteration (19) works on e = k(x(T)) - y_d with J = dk/dx dx(T)/dlambda.

* :class:`StateGoal` - the paper's goal, a full state x_d: k(x) = x.
* :class:`FrameGoal` - a point of a URDF frame at a world position (some or all of x, y, z),
  optionally with joints at rest: k(x) = (p(q)[axes], dq[rest]).  p and dp/dq come from
  Pinocchio's frame kinematics and frame Jacobian.
"""

from __future__ import annotations

import abc
from typing import Sequence

import numpy as np
import numpy.typing as npt

from .errors import ModelError, listing, shorten, shown_path
from .robot import Robot

AXES = "xyz"


class Goal(abc.ABC):
    """An output map y = k(x) with its target; e = k(x) - y_d."""

    @property
    @abc.abstractmethod
    def dim(self) -> int:
        """Number of rows of e."""

    @abc.abstractmethod
    def error(self, x: np.ndarray) -> np.ndarray:
        """e = k(x) - y_d."""

    @abc.abstractmethod
    def jacobian(self, x: np.ndarray) -> np.ndarray:
        """dk/dx (dim, 2n)."""

    @property
    @abc.abstractmethod
    def labels(self) -> list[str]:
        """A name per row of e."""

    def nominal_state(self) -> np.ndarray | None:
        """The one state that reaches the goal, where there is one (a state goal), else None:
        multiple shooting starts its nodes towards it, playback draws it as a ghost."""
        return None

    def target_point(self) -> tuple[str, np.ndarray] | None:
        """(name, world position [m]) of a point the goal brings somewhere, where it does (a frame
        goal), else None: plots and playback mark it."""
        return None

    def describe(self) -> str:
        """The goal in words, for a terminal."""
        return f"{self!r}; rows of e: {', '.join(self.labels)}"


class StateGoal(Goal):
    """The end point must be the state x_d (the paper's goal)."""

    def __init__(self, robot: Robot, state: npt.ArrayLike):
        self.robot = robot
        self.state = np.array(state, dtype=float)
        self.state.setflags(write=False)

    @property
    def dim(self) -> int:
        return self.state.size

    def nominal_state(self) -> np.ndarray:
        return self.state

    def describe(self) -> str:
        return "the state " + np.array2string(self.state, precision=4)

    def __repr__(self) -> str:
        return f"StateGoal({self.state.tolist()})"

    def error(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(x, float) - self.state

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        return np.eye(self.state.size)

    @property
    def labels(self) -> list[str]:
        return list(self.robot.state_labels)


def _vector(name: str, value) -> np.ndarray:
    """Three finite numbers [m], or ModelError naming the argument."""
    try:
        v = np.array(value, dtype=float)
    except (TypeError, ValueError):
        v = np.zeros(0)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ModelError.of(name, value, "must be three finite numbers [x, y, z] [m]")
    return v


class FrameGoal(Goal):
    """A point of a frame at a world position at t = T, some joints optionally at rest.

    Args:
        robot: The robot.
        frame: Name of a frame of the model (a URDF link or joint).
        position: Target world position [m] (3,); only the ``axes`` entries are used.
        point: The point in the frame's coordinates [m] (default its origin).
        axes: World axes the target constrains, e.g. ``"xz"`` for a robot moving in the x-z plane.
        rest: Joints whose velocity must be 0 at T.
    """

    def __init__(self, robot: Robot, frame: str, position: npt.ArrayLike, point: npt.ArrayLike = (0.0, 0.0, 0.0),
                 axes: str = AXES, rest: Sequence[str] = ()):
        if not isinstance(robot, Robot):
            raise ModelError.of("robot", robot, "must be a uaplan.Robot")
        model = robot.model
        if not isinstance(frame, str):
            raise ModelError.of("frame", frame, "must be the name of a frame (a URDF link or joint)")
        if not model.existFrame(frame):
            names = sorted({f.name for f in model.frames if f.name != "universe"})
            raise ModelError(f"{shown_path(robot.source)}: no frame {shorten(frame)} (frames: {listing(names)})",
                             "frame", frame)
        if not isinstance(axes, str) or not axes or any(a not in AXES for a in axes) or len(set(axes)) != len(axes):
            raise ModelError(f"axes must be distinct world axes among x, y, z (e.g. 'xz'), got {shorten(axes)}",
                             "axes", axes)
        if isinstance(rest, str):
            rest = [rest]
        for i, name in enumerate(rest):
            if name not in robot.joint_names:
                raise ModelError(f"{shown_path(robot.source)}: joint {shorten(name)} to be at rest is not in the model "
                                 f"(joints: {', '.join(robot.joint_names)})", f"rest[{i}]", name)
        self.robot = robot
        self.frame = frame
        self.frame_id = model.getFrameId(frame)
        self.position = _vector("position", position)
        self.point = _vector("point", point)
        self.axes = axes
        self._rows = [AXES.index(a) for a in axes]
        self.rest = tuple(rest)
        self._rest_index = [robot.state_index(name, "velocity") for name in self.rest]
        self._data = model.createData()

    @property
    def dim(self) -> int:
        return len(self._rows) + len(self._rest_index)

    @property
    def labels(self) -> list[str]:
        return [f"{self.frame}.{a}" for a in self.axes] + [f"{name}.velocity" for name in self.rest]

    def target_point(self) -> tuple[str, np.ndarray]:
        return self.frame, self.position

    def point_position(self, x: np.ndarray) -> np.ndarray:
        """World position (3,) of the goal's point at state x."""
        import pinocchio as pin

        robot = self.robot
        q = robot.configuration(robot.split(np.asarray(x, float))[0])
        pin.framesForwardKinematics(robot.model, self._data, q)
        return np.array(self._data.oMf[self.frame_id].act(self.point))

    def error(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, float)
        p = self.point_position(x)
        return np.concatenate(((p - self.position)[self._rows], x[self._rest_index]))

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        import pinocchio as pin

        robot = self.robot
        x = np.asarray(x, float)
        q = robot.configuration(robot.split(x)[0])
        J6 = pin.computeFrameJacobian(robot.model, self._data, q, self.frame_id, pin.LOCAL_WORLD_ALIGNED)
        offset = self._data.oMf[self.frame_id].rotation @ self.point
        # the point moves with the frame's origin plus omega x offset
        J = J6[:3] - pin.skew(offset) @ J6[3:]
        out = np.zeros((self.dim, robot.state_dim))
        out[: len(self._rows), robot.pos_in_x] = J[self._rows]  # d/dtheta: tangent = unwrapped angle
        for row, index in enumerate(self._rest_index, start=len(self._rows)):
            out[row, index] = 1.0
        return out

    def reach(self, x: np.ndarray) -> tuple[float, float] | None:
        """(how far the goal's point is from the chain's first joint on the goal's axes, the most
        any posture reaches) for a chain of revolute and continuous joints, or None where another
        joint (a prismatic one, say) moves the point: its reach is not fixed by the links.

        Each joint's origin is fixed in its parent's link, so the distances between successive
        origins along the chain to the frame, and from the last one to the point, do not change
        with the angles: their sum bounds the point's distance from the first joint's origin."""
        import pinocchio as pin

        robot, model = self.robot, self.robot.model
        q = robot.configuration(robot.split(np.asarray(x, float))[0])
        pin.framesForwardKinematics(model, self._data, q)
        chain, joint = [], model.frames[self.frame_id].parentJoint
        while joint > 0:
            chain.append(joint)
            joint = model.parents[joint]
        chain.reverse()
        if not chain or not all(model.joints[j].shortname().startswith("JointModelR") for j in chain):
            return None
        origins = [np.array(self._data.oMi[j].translation) for j in chain]
        point = np.array(self._data.oMf[self.frame_id].act(self.point))
        reach = sum(float(np.linalg.norm(b - a)) for a, b in zip(origins, origins[1:]))
        reach += float(np.linalg.norm(point - origins[-1]))
        distance = float(np.linalg.norm((self.position - origins[0])[self._rows]))
        return distance, reach

    def __repr__(self) -> str:
        return (f"FrameGoal({self.frame!r}, position={self.position.tolist()}, point={self.point.tolist()}, "
                f"axes={self.axes!r}, rest={list(self.rest)})")
