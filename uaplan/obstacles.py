"""World geometry: the obstacles a clearance bound keeps the links away from, one class per shape.

An :class:`Obstacle` is a named solid fixed in the world: :class:`Sphere`, :class:`Box`,
:class:`Capsule`, :class:`Cylinder`, :class:`Halfspace` and :class:`Mesh` (its convex hull).
Each gives its collision geometry for coal (:meth:`~Obstacle.geometry`), its placement in the
world, its description for a task file (:meth:`~Obstacle.spec`) and points on its surface for
the figures (:meth:`~Obstacle.outline`).  coal's conventions hold: a capsule's and a cylinder's
axis is its local z and ``length`` is the length of its straight part; a half-space is solid
where n . p <= offset; ``rpy`` is URDF's (roll, pitch, yaw about the fixed X, Y, Z axes).

The signed distances between these and the robot's links are :mod:`uaplan.collision`'s.
"""

from __future__ import annotations

import math
import os
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from . import limits
from .errors import ModelError, shorten, shown_path


def _number(name: str, value: Any, low: float, high: float, open_low: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ModelError.of(name, value, "must be a number")
    value = float(value)
    if not (math.isfinite(value) and (value > low if open_low else value >= low) and value <= high):
        side = "(" if open_low else "["
        raise ModelError.of(name, value, f"must be in {side}{low:g}, {high:g}]")
    return value


def _vector(name: str, value: Any, low: float = -limits.WORLD_SIZE, high: float = limits.WORLD_SIZE,
            open_low: bool = False) -> np.ndarray:
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ModelError.of(name, value, "must be three numbers")
    return np.array([_number(f"{name}[{i}]", v, low, high, open_low) for i, v in enumerate(value)])


def rotation(rpy: np.ndarray) -> np.ndarray:
    """URDF's rotation of roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    (cr, cp, cy), (sr, sp, sy) = np.cos(rpy), np.sin(rpy)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


class Obstacle(ABC):
    """A named solid fixed in the world.

    Subclasses set ``shape`` (the task file's name) and ``keys`` (their task-file keys besides
    ``name`` and ``shape``, in the constructor's order) and implement :meth:`_geometry`,
    :meth:`_local_outline` and :meth:`_spec`.
    """

    shape: ClassVar[str] = ""
    keys: ClassVar[tuple[str, ...]] = ()
    _SHAPES: ClassVar[dict[str, type["Obstacle"]]] = {}

    name: str
    position: np.ndarray
    rpy: np.ndarray

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if cls.shape:  # (not a shared base such as _Axial)
            Obstacle._SHAPES[cls.shape] = cls

    def _place(self, name: str, position: Any = (0.0, 0.0, 0.0), rpy: Any = (0.0, 0.0, 0.0)) -> None:
        if not isinstance(name, str) or not name or len(name) > limits.NAME_LENGTH or not name.isprintable() \
                or name == "all" or "/" in name:
            raise ModelError.of("name", name, f"an obstacle's name must be 1 to {limits.NAME_LENGTH} printable "
                                              "characters, not 'all', without '/'")
        self.name = name
        self.position = _vector("position", position)
        self.rpy = _vector("rpy", rpy, -limits.ANGLE, limits.ANGLE)
        self.position.setflags(write=False)
        self.rpy.setflags(write=False)

    @property
    def rotation(self) -> np.ndarray:
        """Orientation in the world (3, 3)."""
        return rotation(self.rpy)

    def geometry(self):
        """The coal collision geometry, in the obstacle's own frame."""
        return self._geometry()

    @abstractmethod
    def _geometry(self):
        ...

    @abstractmethod
    def _local_outline(self) -> np.ndarray:
        """Points on the surface (or the hull's vertices) in the obstacle's frame (K, 3)."""

    @abstractmethod
    def _spec(self) -> dict[str, Any]:
        """The shape's own keys for :meth:`spec`."""

    def triangles(self) -> tuple[np.ndarray, np.ndarray]:
        """A triangle mesh of the obstacle in its own frame, for the animations: (vertices
        (V, 3), faces (F, 3))."""
        mesh = self._mesh()
        return np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.uint32)

    def _mesh(self):
        """A trimesh of the shape in its frame (by default the hull of its outline)."""
        import trimesh

        return trimesh.Trimesh(self._local_outline(), process=False).convex_hull

    def scaled(self, factor: float) -> "Obstacle":
        """The obstacle shrunk by ``factor`` in (0, 1] about its centre, which lies inside it:
        a convex solid inside this one, that grows into it as the factor goes to 1
        (:mod:`uaplan.obstacle_growth`).  A half-space has no size and is itself."""
        factor = _number("factor", factor, 0.0, 1.0)
        spec = self.spec()
        spec.pop("shape")
        return type(self)(**self._scaled_keys(spec, factor))

    def _scaled_keys(self, spec: dict[str, Any], factor: float) -> dict[str, Any]:
        """The constructor's keywords of the obstacle scaled by ``factor`` (its size keys times it)."""
        for key in self.keys:
            spec[key] = (np.asarray(spec[key], float) * factor).tolist()
        return spec

    def outline(self) -> np.ndarray:
        """Points of the obstacle's surface in the world (K, 3), for the figures."""
        return self._local_outline() @ self.rotation.T + self.position

    def spec(self) -> dict[str, Any]:
        """The obstacle as a task file's ``obstacles`` entry."""
        return {"name": self.name, "shape": self.shape, **self._spec(),
                "position": self.position.tolist(), "rpy": self.rpy.tolist()}

    def __eq__(self, other):
        return type(other) is type(self) and self.spec() == other.spec()

    def __hash__(self):
        return hash(repr(self))

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self.spec().items() if k != "shape")
        return f"{type(self).__name__}({args})"

    def __reduce__(self):
        spec = self.spec()
        return type(self), tuple(spec[k] for k in ("name", *self.keys, "position", "rpy") if k in spec)


def _sphere_points(radius: float, count: int = 24) -> np.ndarray:
    a = np.linspace(0.0, 2 * np.pi, count, endpoint=False)
    ring = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)
    return radius * np.concatenate([ring, ring[:, [0, 2, 1]], ring[:, [2, 0, 1]]])


class Sphere(Obstacle):
    """A ball of ``radius`` [m] centred at ``position``."""

    shape = "sphere"
    keys = ("radius",)

    def __init__(self, name: str, radius: float, position: Any = (0.0, 0.0, 0.0), rpy: Any = (0.0, 0.0, 0.0)):
        self._place(name, position, rpy)
        self.radius = _number("radius", radius, 0.0, limits.WORLD_SIZE)

    def _geometry(self):
        import coal

        return coal.Sphere(self.radius)

    def _mesh(self):
        import trimesh

        return trimesh.creation.icosphere(subdivisions=3, radius=self.radius)

    def _local_outline(self):
        return _sphere_points(self.radius)

    def _spec(self):
        return {"radius": self.radius}


class Box(Obstacle):
    """A box of edge lengths ``size`` [m] (along its local x, y, z) centred at ``position``."""

    shape = "box"
    keys = ("size",)

    def __init__(self, name: str, size: Any, position: Any = (0.0, 0.0, 0.0), rpy: Any = (0.0, 0.0, 0.0)):
        self._place(name, position, rpy)
        self.size = _vector("size", size, 0.0, limits.WORLD_SIZE, open_low=True)
        self.size.setflags(write=False)

    def _geometry(self):
        import coal

        return coal.Box(*self.size)

    def _mesh(self):
        import trimesh

        return trimesh.creation.box(extents=self.size)

    def _local_outline(self):
        corners = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=float)
        return 0.5 * corners * self.size

    def _spec(self):
        return {"size": self.size.tolist()}


class _Axial(Obstacle):
    """A solid of revolution about the local z: ``radius`` and the ``length`` of its straight part."""

    keys = ("radius", "length")
    #: Whether a length of 0 is a solid (a capsule's is a ball).
    _zero_length = False

    def __init__(self, name: str, radius: float, length: float, position: Any = (0.0, 0.0, 0.0),
                 rpy: Any = (0.0, 0.0, 0.0)):
        self._place(name, position, rpy)
        self.radius = _number("radius", radius, 0.0, limits.WORLD_SIZE)
        self.length = _number("length", length, 0.0, limits.WORLD_SIZE, open_low=not self._zero_length)

    def _spec(self):
        return {"radius": self.radius, "length": self.length}


class Capsule(_Axial):
    """A capsule: the points within ``radius`` of a segment of ``length`` along the local z."""

    shape = "capsule"
    _zero_length = True

    def _geometry(self):
        import coal

        return coal.Capsule(self.radius, self.length)

    def _mesh(self):
        import trimesh

        return trimesh.creation.capsule(height=self.length, radius=self.radius)

    def _local_outline(self):
        ball = _sphere_points(self.radius)
        half = np.array([0.0, 0.0, 0.5 * self.length])
        return np.concatenate([ball + half, ball - half])


class Cylinder(_Axial):
    """A solid cylinder of ``radius`` and ``length`` along its local z, centred at ``position``."""

    shape = "cylinder"

    def _geometry(self):
        import coal

        return coal.Cylinder(self.radius, self.length)

    def _mesh(self):
        import trimesh

        return trimesh.creation.cylinder(radius=self.radius, height=self.length)

    def _local_outline(self):
        a = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
        ring = np.stack([self.radius * np.cos(a), self.radius * np.sin(a), np.zeros_like(a)], axis=1)
        half = np.array([0.0, 0.0, 0.5 * self.length])
        return np.concatenate([ring + half, ring - half])


class Halfspace(Obstacle):
    """The solid n . p <= offset (a floor: ``normal [0, 0, 1], offset 0``); ``normal`` is
    normalized (and ``offset`` with it)."""

    shape = "halfspace"
    keys = ("normal", "offset")

    def __init__(self, name: str, normal: Any, offset: float = 0.0, position: Any = (0.0, 0.0, 0.0),
                 rpy: Any = (0.0, 0.0, 0.0)):
        self._place(name)
        if np.any(np.asarray(position, dtype=object) != 0) or np.any(np.asarray(rpy, dtype=object) != 0):
            raise ModelError.of("position", position, "a half-space is placed by its normal and offset alone")
        n = _vector("normal", normal)
        length = float(np.linalg.norm(n))
        if not length > 1e-9:
            raise ModelError.of("normal", normal, "must not be zero")
        offset = _number("offset", offset, -limits.WORLD_SIZE, limits.WORLD_SIZE, open_low=False)
        self.normal = n / length
        self.offset = offset / length
        self.normal.setflags(write=False)

    def _geometry(self):
        import coal

        return coal.Halfspace(np.array(self.normal), self.offset)

    #: Edge length and thickness of the slab an animation draws for a half-space [m].
    SLAB = (4.0, 0.01)

    def _mesh(self):
        # a thin slab under the boundary plane (a half-space's frame is the world's)
        import trimesh

        side, thickness = self.SLAB
        slab = trimesh.creation.box(extents=[side, side, thickness])
        n = self.normal
        e1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        frame = np.eye(4)
        frame[:3, :3] = np.column_stack([e1, np.cross(n, e1), n])
        frame[:3, 3] = (self.offset - 0.5 * thickness) * n
        slab.apply_transform(frame)
        return slab

    def _local_outline(self):
        # a square of the boundary plane around its point nearest the origin
        n = self.normal
        e1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        side = 2.0
        return self.offset * n + side * np.array([e1 + e2, e1 - e2, -e1 - e2, -e1 + e2])

    def _spec(self):
        return {"normal": self.normal.tolist(), "offset": self.offset}

    def spec(self):
        return {"name": self.name, "shape": self.shape, **self._spec()}

    def scaled(self, factor: float) -> "Halfspace":
        _number("factor", factor, 0.0, 1.0)
        return self

    def __reduce__(self):
        return type(self), (self.name, self.normal.tolist(), self.offset)


class Mesh(Obstacle):
    """The convex hull of a mesh file (STL, OBJ, DAE, ... as coal's loader reads them), scaled by
    ``scale`` along its local axes; a non-convex part is planned around as its hull."""

    shape = "mesh"
    keys = ("file", "scale")

    def __init__(self, name: str, file: str, scale: Any = (1.0, 1.0, 1.0), position: Any = (0.0, 0.0, 0.0),
                 rpy: Any = (0.0, 0.0, 0.0)):
        self._place(name, position, rpy)
        if not isinstance(file, (str, os.PathLike)) or not os.fspath(file) or "\0" in os.fspath(file):
            raise ModelError.of("file", file, "must be the path of a mesh file")
        file = os.fspath(file)
        if not os.path.isfile(file):
            raise ModelError(f"mesh file {shown_path(file)} of obstacle {shorten(name)} does not exist", "file", file)
        size = os.path.getsize(file)
        if size > limits.MESH_FILE_BYTES:
            raise ModelError.of("file", file, f"is {size} bytes, more than the limit of {limits.MESH_FILE_BYTES}")
        self.file = os.path.abspath(file)
        self.scale = _vector("scale", scale, 0.0, limits.WORLD_SIZE, open_low=True)
        self.scale.setflags(write=False)
        self._hull = convex_hull(self.file, self.scale)

    def _geometry(self):
        return self._hull

    def _local_outline(self):
        return np.array(self._hull.points(), dtype=float).reshape(-1, 3)

    def _spec(self):
        return {"file": self.file, "scale": self.scale.tolist()}

    def _scaled_keys(self, spec, factor):
        # about the mean of the hull's vertices (inside the hull), not the file's origin, which
        # may lie outside it
        centre = self._local_outline().mean(axis=0)
        spec["scale"] = (self.scale * factor).tolist()
        spec["position"] = (self.position + self.rotation @ centre * (1.0 - factor)).tolist()
        return spec


def convex_hull(path: str, scale: Any = (1.0, 1.0, 1.0)):
    """The convex hull (coal ``Convex``) of a mesh file, or ModelError naming the file."""
    import coal

    from .robot import captured_stderr

    with captured_stderr():
        try:
            mesh = coal.MeshLoader().load(path, np.asarray(scale, float))
        except Exception as e:
            lines = [line for line in str(e).splitlines() if line.strip()]
            detail = next((line for line in lines if line.startswith("message:")), lines[-1] if lines else
                          type(e).__name__)
            raise ModelError(f"mesh file {shown_path(path)} could not be read: {shorten(detail)}", "file",
                             path) from None
    if mesh.num_vertices > limits.MESH_VERTICES:
        raise ModelError(f"mesh file {shown_path(path)} has {mesh.num_vertices} vertices, more than the limit of "
                         f"{limits.MESH_VERTICES}", "file", path)
    vertices = np.asarray(mesh.vertices(), dtype=float).reshape(-1, 3) if mesh.num_vertices else np.zeros((0, 3))
    if vertices.shape[0] < 4 or np.linalg.matrix_rank(vertices - vertices.mean(axis=0), tol=1e-9) < 3:
        raise ModelError(f"mesh file {shown_path(path)} does not enclose a volume (its convex hull is flat)",
                         "file", path)
    mesh.buildConvexHull(True, "Qt")
    return mesh.convex


#: The shapes by their task-file names.
SHAPES: dict[str, type[Obstacle]] = Obstacle._SHAPES
