"""Signed distances between the robot's links and the world, with their gradients.

A :class:`Scene` holds the robot's collision geometry, read from the URDF's ``<collision>``
elements by Pinocchio (``buildGeomFromUrdf``; a mesh is replaced by its convex hull), and the
obstacles of :mod:`uaplan.obstacles`, fixed to the world.  :meth:`Scene.pairs` turns a clearance
bound's two names (a link, an obstacle, or ``all``) into pairs of geometries, and a
:class:`SceneData` evaluates them:

    d(q)     = coal's signed distance (negative in penetration: minus the depth),
    dd/dq    = n . (J_2(p_2) - J_1(p_1)),

with the witness points p_1, p_2 and the normal n (from geometry 1 towards geometry 2) of coal's
result, and J_i(p) the Jacobian of the point p fixed to geometry i's joint (Pinocchio's joint
Jacobian moved to p).  For convex geometries with unique witness points this is the exact
gradient: the witness points move, but along the surfaces, which n is normal to.
"""

from __future__ import annotations

import os
import warnings
from typing import Any, Sequence

import numpy as np
import pinocchio as pin

from . import limits
from .errors import ModelError, listing, shorten, shown_path
from .obstacles import Obstacle
from .robot import Robot, captured_stderr, resolve_urdf

#: GJK and EPA tolerances of coal: well below the planner's tolerances, so that distances and
#: their gradients agree with finite differences to about 1e-7 (EPA, in penetration, 1e-5).
#: EPA at 1e-10 gives up on some cylinder pairs (coal then returns -DBL_MAX); where the first
#: tolerance fails the distance is asked again at the second.
GJK_TOLERANCE = 1e-10
EPA_TOLERANCES = (1e-8, 1e-5)


def package_dirs() -> list[str]:
    """Where ``package://`` meshes are looked for: example-robot-data's share directory (its
    meshes are package://example-robot-data/robots/...)."""
    try:
        import example_robot_data

        robots = example_robot_data.getModelPath("")
        return [os.path.dirname(os.path.dirname(os.path.normpath(robots)))]
    except Exception:  # pragma: no cover - example-robot-data is a dependency
        return []


def robot_geometry(robot: Robot, urdf: str) -> "pin.GeometryModel":
    """The URDF's collision geometry for ``robot``'s model, each mesh replaced by its convex hull."""
    path = resolve_urdf(urdf)
    with captured_stderr() as printed:
        try:
            geometry = pin.buildGeomFromUrdf(robot.model, path, pin.GeometryType.COLLISION,
                                             package_dirs=package_dirs())
        except Exception as e:
            detail = "; ".join(printed[:2]) or str(e)
            raise ModelError(f"collision geometry of {shown_path(urdf)} could not be loaded: {shorten(detail)}") \
                from None
    for g in geometry.geometryObjects:
        mesh = getattr(g, "meshPath", "")
        if type(g.geometry).__name__.startswith("BVHModel"):
            if g.geometry.num_vertices > limits.MESH_VERTICES:
                raise ModelError(f"collision mesh {shown_path(mesh)} of {shorten(g.name)} has "
                                 f"{g.geometry.num_vertices} vertices, more than the limit of {limits.MESH_VERTICES}")
            g.geometry = _hull(g.geometry, mesh)
    return geometry


def _hull(mesh, name: str):
    mesh.buildConvexHull(True, "Qt")
    if mesh.convex is None:
        raise ModelError(f"collision mesh {shown_path(name)} has no convex hull")
    return mesh.convex


class Scene:
    """The robot's collision geometry and the obstacles, in one Pinocchio ``GeometryModel``.

    Args:
        robot: The robot.
        urdf: Its URDF (a path or ``example-robot-data:NAME``), whose ``<collision>`` elements are read.
        obstacles: The world's :class:`~uaplan.obstacles.Obstacle` s (their names must differ from
            each other and from the URDF's links).
    """

    def __init__(self, robot: Robot, urdf: str, obstacles: Sequence[Obstacle] = ()):
        if not isinstance(robot, Robot):
            raise ModelError.of("robot", robot, "must be a uaplan.Robot")
        if not isinstance(urdf, (str, os.PathLike)):
            raise ModelError.of("urdf", urdf, "must be the robot's URDF (a path or example-robot-data:NAME)")
        self.robot = robot
        self.urdf = os.fspath(urdf)
        if isinstance(obstacles, Obstacle) or not isinstance(obstacles, Sequence):
            raise ModelError.of("obstacles", obstacles, "must be a list of obstacles")
        if len(obstacles) > limits.OBSTACLES:
            raise ModelError.of("obstacles", f"<{len(obstacles)} obstacles>", f"more than the limit of "
                                                                             f"{limits.OBSTACLES}")
        self.obstacles = tuple(obstacles)
        model = robot.model
        self.links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
        seen: dict[str, int] = {}
        for i, o in enumerate(self.obstacles):
            if not isinstance(o, Obstacle):
                raise ModelError.of(f"obstacles[{i}]", o, "must be a uaplan Obstacle (such as Sphere)")
            if o.name in self.links:
                raise ModelError(f"obstacle {shorten(o.name)} has the name of a link of {shown_path(urdf)}: give it "
                                 "another", f"obstacles[{i}].name", o.name)
            if o.name in seen:
                raise ModelError(f"obstacles[{i}] repeats the name {shorten(o.name)} of obstacles[{seen[o.name]}]",
                                 f"obstacles[{i}].name", o.name)
            seen[o.name] = i
        self.geometry = robot_geometry(robot, self.urdf)
        #: The robot's geometries: (link name, joint id) per geometry index.
        self.owner: list[tuple[str, int]] = [(model.frames[g.parentFrame].name, int(g.parentJoint))
                                             for g in self.geometry.geometryObjects]
        self._robot_count = len(self.owner)
        for o in self.obstacles:
            placement = pin.SE3(o.rotation, np.array(o.position))
            self.geometry.addGeometryObject(pin.GeometryObject(o.name, 0, 0, placement, o.geometry()))
            self.owner.append((o.name, 0))
        self._obstacle_index = {o.name: self._robot_count + i for i, o in enumerate(self.obstacles)}
        self._names = [g.name for g in self.geometry.geometryObjects]

    def __reduce__(self):
        return type(self), (self.robot, self.urdf, self.obstacles)

    def scaled(self, factor: float) -> "Scene":
        """The scene with every obstacle shrunk by ``factor`` about its centre
        (:meth:`Obstacle.scaled`)."""
        return Scene(self.robot, self.urdf, [o.scaled(factor) for o in self.obstacles])

    def __repr__(self) -> str:
        return f"Scene({self.urdf!r}, obstacles=[{', '.join(o.name for o in self.obstacles)}])"

    # ------------------------------------------------------------------------------------------
    def link_geometries(self, link: str) -> list[int]:
        """The geometry indices of a link's collision elements."""
        return [i for i in range(self._robot_count) if self.owner[i][0] == link]

    @property
    def collision_links(self) -> list[str]:
        """The links that have collision geometry, in model order."""
        return list(dict.fromkeys(self.owner[i][0] for i in range(self._robot_count)))

    def _moving(self, link: str) -> bool:
        return self.owner[self.link_geometries(link)[0]][1] != 0

    def _adjacent(self, a: str, b: str) -> bool:
        """Links on one body or on bodies joined by one joint (they touch at the joint)."""
        ja, jb = self.owner[self.link_geometries(a)[0]][1], self.owner[self.link_geometries(b)[0]][1]
        parents = self.robot.model.parents
        return ja == jb or parents[ja] == jb or parents[jb] == ja

    def _link(self, name: str, key: str) -> str:
        if name in self.collision_links:
            return name
        if name in self.links:
            raise ModelError(f"link {shorten(name)} of {shown_path(self.urdf)} has no <collision> geometry (links "
                             f"with collision geometry: {listing(self.collision_links) or 'none'})", key, name)
        raise ModelError(f"{shorten(name)} is no link of {shown_path(self.urdf)} with collision geometry "
                         f"(links: {listing(self.collision_links) or 'none'}; or all)", key, name)

    def pairs(self, first: Any, second: Any) -> list[tuple[int, int]]:
        """Geometry pairs (i, j) of a clearance bound between ``first`` (a link, or ``all``: every
        link that has collision geometry and moves) and ``second`` (an obstacle, ``all`` obstacles,
        or another link: then ``all`` skips the links adjacent to it)."""
        for key, name in (("distance[0]", first), ("distance[1]", second)):
            if not isinstance(name, str):
                raise ModelError.of(key, name, "must be the name of a link, an obstacle or all")
        if first in self._obstacle_index:
            raise ModelError(f"the first name of a clearance bound is a link (or all), got the obstacle "
                             f"{shorten(first)}: write [link, {shorten(first)}]", "distance[0]", first)
        if second == "all" or second in self._obstacle_index:
            obstacles = list(self._obstacle_index) if second == "all" else [second]
            if not obstacles:
                raise ModelError("distance[1] = 'all': the task has no obstacles", "distance[1]", second)
            links = ([link for link in self.collision_links if self._moving(link)] if first == "all"
                     else [self._link(first, "distance[0]")])
            pairs = [(i, self._obstacle_index[o]) for link in links for i in self.link_geometries(link)
                     for o in obstacles]
        elif second in self.links:
            other = self._link(second, "distance[1]")
            if first == "all":
                links = [link for link in self.collision_links if link != other and self._moving(link)
                         and not self._adjacent(link, other)]
            else:
                links = [self._link(first, "distance[0]")]
                if links[0] == other:
                    raise ModelError(f"a clearance bound between {shorten(other)} and itself", "distance[1]", second)
            pairs = [(i, j) for link in links for i in self.link_geometries(link) for j in self.link_geometries(other)]
        else:
            known = listing(list(self._obstacle_index)) or "none"
            raise ModelError(f"{shorten(second)} is neither an obstacle ({known})"
                             f" nor a link of {shown_path(self.urdf)} (links with collision geometry: "
                             f"{listing(self.collision_links) or 'none'}), nor all", "distance[1]", second)
        if not pairs:
            raise ModelError(f"the clearance bound [{shorten(first)}, {shorten(second)}] has no pair of geometries "
                             "(all skips links without collision geometry, fixed to the world or adjacent)",
                             "distance", [first, second])
        if len(pairs) > limits.PAIRS:
            raise ModelError(f"the clearance bound [{shorten(first)}, {shorten(second)}] makes {len(pairs)} pairs, "
                             f"more than the limit of {limits.PAIRS}", "distance", [first, second])
        return pairs

    def label(self, pair: tuple[int, int]) -> str:
        """A pair's name: ``link-obstacle`` (a geometry's own name where its link has several)."""
        def name(i: int) -> str:
            owner = self.owner[i][0]
            return owner if i >= self._robot_count or len(self.link_geometries(owner)) == 1 else self._names[i]
        return f"{name(pair[0])}-{name(pair[1])}"

    def describe(self, i: int) -> tuple:
        """What identifies geometry i (for fingerprints): its name, kind and placement."""
        g = self.geometry.geometryObjects[i]
        if i >= self._robot_count:
            spec = self.obstacles[i - self._robot_count].spec()
            return tuple(sorted((k, str(v)) for k, v in spec.items()))
        shape = g.geometry
        numbers = [getattr(shape, a) for a in ("radius", "halfLength") if hasattr(shape, a)]
        if hasattr(shape, "halfSide"):
            numbers += list(np.asarray(shape.halfSide).ravel())
        if hasattr(shape, "num_points"):
            numbers += list(np.asarray(shape.points()).ravel()[:30])
        return (g.name, type(shape).__name__, tuple(np.round(np.asarray(g.placement.homogeneous).ravel(), 12).tolist()),
                tuple(np.round(np.asarray(numbers, float), 12).tolist()))

    def create_data(self) -> "SceneData":
        return SceneData(self)


def scene_of(problem, scene: "Scene | None" = None) -> "Scene | None":
    """The scene whose obstacles figures and animations draw: ``scene`` where given, else the
    scene of the problem's first clearance bound, else None."""
    if scene is not None:
        return scene
    return next((b.scene for b in problem.bounds if isinstance(getattr(b, "scene", None), Scene)), None)


class SceneData:
    """The buffers of a scene's evaluations: Pinocchio's Data and, per set of pairs asked for, a
    GeometryModel of the scene's geometries (sharing their shapes) with just those pairs as its
    collision pairs, so that ``pin.computeDistances`` measures them all in one C++ call (6-8x
    faster than a coal call per pair from Python: 73 against 363 us for the ur5's 14 pairs)."""

    def __init__(self, scene: Scene):
        import coal

        self.scene = scene
        self.data = scene.robot.model.createData()
        self.request = coal.DistanceRequest()  # (for a pair measured again, _retry)
        self.request.gjk_tolerance = GJK_TOLERANCE
        self._shapes = [g.geometry for g in scene.geometry.geometryObjects]
        self._names = [g.name for g in scene.geometry.geometryObjects]
        self._coal = coal
        self._models: dict[tuple[tuple[int, int], ...], tuple[Any, Any, list[Any]]] = {}
        self._last: tuple[Any, Any] = (None, None)  # (the pairs last asked for, their model)

    def _model(self, pairs: Sequence[tuple[int, int]]):
        """(GeometryModel, GeometryData, its distance results) whose collision pairs are
        ``pairs``, in their order; the results are references that each computation updates."""
        # a clearance asks with its own tuple, thousands of times a pass (a list could have changed)
        if pairs is self._last[0] and isinstance(pairs, tuple):
            return self._last[1]
        key = tuple((int(i), int(j)) for i, j in pairs)
        if key not in self._models:
            model = pin.GeometryModel()
            for g in self.scene.geometry.geometryObjects:
                model.addGeometryObject(pin.GeometryObject(g))  # (the shape is shared, not copied)
            for i, j in key:
                model.addCollisionPair(pin.CollisionPair(i, j))
            assert [(p.first, p.second) for p in model.collisionPairs] == list(key), "pairs kept in their order"
            data = pin.GeometryData(model)
            for request in data.distanceRequests:
                request.gjk_tolerance = GJK_TOLERANCE
                request.epa_tolerance = EPA_TOLERANCES[0]
                # GeometryData starts GJK from the last call's answer: the distance then depends on
                # the history by up to 4e-10, which finite differences see (coal's own default
                # starts afresh; the flag is deprecated, and gjk_initial_guess reads the same
                # either way)
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", DeprecationWarning)
                    request.enable_cached_gjk_guess = False
            # (indexing the results copies nothing; listing them copies each: 29 against 4 us)
            self._models[key] = (model, data, [data.distanceResults[k] for k in range(len(key))])
        self._last = (pairs, self._models[key])
        return self._last[1]

    def _measure(self, theta: np.ndarray, pairs: Sequence[tuple[int, int]], jacobians: bool):
        """Place the geometries at theta and measure the pairs: (distances, coal's results), a
        pair where EPA gave up (coal's -DBL_MAX) measured again at a looser tolerance."""
        robot, model = self.scene.robot, self.scene.robot.model
        q = robot.configuration(theta)
        geometry, data, references = self._model(pairs)
        if jacobians:
            pin.computeJointJacobians(model, self.data, q)  # (and the joints' placements)
        else:
            pin.forwardKinematics(model, self.data, q)
        pin.updateGeometryPlacements(model, self.data, geometry, data)
        pin.computeDistances(geometry, data)
        values = [r.min_distance for r in references]
        d = np.array(values)
        if all(-1e300 < v < 1e300 for v in values):  # (the builtin: np.all costs more than the distances)
            return d, references
        results = list(references)
        for row in np.flatnonzero(~(np.abs(d) < 1e300)):
            d[row], results[row] = self._retry(data, *pairs[int(row)])
        return d, results

    def _retry(self, data, i: int, j: int):
        """(distance, coal's result) of pair (i, j) at the placements of ``data``, by coal with
        EPA at the looser tolerances of ``EPA_TOLERANCES``; ModelError where every one fails."""
        coal, placements = self._coal, data.oMg
        a, b = placements[i], placements[j]
        ta, tb = coal.Transform3s(a.rotation, a.translation), coal.Transform3s(b.rotation, b.translation)
        for tolerance in EPA_TOLERANCES[1:]:  # EPA gave up: a looser tolerance
            self.request.epa_tolerance = tolerance
            result = coal.DistanceResult()
            d = coal.distance(self._shapes[i], ta, self._shapes[j], tb, self.request, result)
            if abs(d) < 1e300:
                return d, result
        raise ModelError(f"coal could not measure the penetration of {self._names[i]} and {self._names[j]}")

    def distances(self, theta: np.ndarray, pairs: Sequence[tuple[int, int]]) -> np.ndarray:
        """Signed distances of the pairs at planning coordinates theta (v order) (len(pairs),)."""
        return self._measure(theta, pairs, False)[0]

    def distances_and_jacobians(self, theta: np.ndarray, pairs: Sequence[tuple[int, int]]):
        """(d (P,), dd/dtheta (P, nv)) at planning coordinates theta."""
        d, results = self._measure(theta, pairs, True)
        model, owner = self.scene.robot.model, self.scene.owner
        jac = np.zeros((len(pairs), model.nv))
        joint_jacobians: dict[int, np.ndarray] = {}  # a link's joint serves all its pairs
        for row, ((i, j), result) in enumerate(zip(pairs, results)):
            n0, n1, n2 = result.normal
            for geometry, point, sign in ((i, result.getNearestPoint1(), -1.0),
                                          (j, result.getNearestPoint2(), 1.0)):
                joint = owner[geometry][1]
                if joint == 0:
                    continue
                J = joint_jacobians.get(joint)
                if J is None:
                    J = joint_jacobians[joint] = pin.getJointJacobian(model, self.data, joint,
                                                                      pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
                l0, l1, l2 = point - self.data.oMi[joint].translation
                # the point's velocity: v + omega x lever; n . (omega x lever) = (lever x n) . omega
                row_n = np.array([n0, n1, n2, l1 * n2 - l2 * n1, l2 * n0 - l0 * n2, l0 * n1 - l1 * n0])
                jac[row] += sign * (row_n @ J)
        return d, jac
