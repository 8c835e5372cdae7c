"""Seeing the robot move: meshcat playback and a self-contained HTML animation.

The robot is drawn from the URDF's visual geometry through Pinocchio's meshcat visualizer; the goal
posture is shown as a faded ghost (a frame goal as a red sphere at its target).  Needs the
``meshcat`` package (a dependency) and starts its local server on 127.0.0.1.
"""

from __future__ import annotations

import contextlib
import io
import os
import time
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin

from .collision import package_dirs, scene_of
from .errors import ModelError, shorten, shorten_text, shown_path
from .outputs import check_output_file, write_text_atomically
from .problem import Problem
from .robot import captured_stderr, resolve_urdf

#: Frame rate of the animation [1/s].
FRAME_RATE = 30
#: Opacity of the goal ghost.
GHOST_ALPHA = 0.25
#: Radius of the sphere marking a frame goal's target [m].
TARGET_RADIUS = 0.03
#: The meshcat node that holds the robot, its goal ghost and the target (world coordinates below it).
SCENE = "uaplan"

def _viewer():
    """A meshcat viewer with its own local server (its banner is not printed: callers print the URL)."""
    import meshcat

    with contextlib.redirect_stdout(io.StringIO()):
        return meshcat.Visualizer()


def geometry_models(urdf: str, model=None):
    """The collision and visual geometry of a URDF (Pinocchio's ``GeometryModel`` pair), every
    mesh found and readable, or ModelError naming what is missing.  The command line calls it
    before planning, so that a missing mesh is refused before any file is written.  ``model``:
    the robot's Pinocchio model the geometry is placed on (by link name, so that a robot with
    locked joints gets its links where the locks hold them); None: the URDF's own."""
    path = resolve_urdf(urdf)
    with captured_stderr() as printed:
        try:
            if model is None:
                _, collision_model, visual_model = pin.buildModelsFromUrdf(path, package_dirs=package_dirs())
            else:
                collision_model, visual_model = (
                    pin.buildGeomFromUrdf(model, path, kind, package_dirs=package_dirs())
                    for kind in (pin.GeometryType.COLLISION, pin.GeometryType.VISUAL))
        except Exception as e:
            detail = shorten_text("; ".join(printed[:2]) or str(e))
            raise ModelError(f"visual geometry of {shown_path(urdf)} could not be loaded: {detail}") from e
    for geometry in visual_model.geometryObjects:
        mesh = getattr(geometry, "meshPath", "")
        if mesh and not os.path.isfile(mesh) and not mesh.startswith(("BOX", "SPHERE", "CYLINDER", "CAPSULE")):
            raise ModelError(f"visual geometry of {shown_path(urdf)}: mesh {shown_path(mesh)} of "
                             f"{shorten(geometry.name)} does not exist")
    return collision_model, visual_model


def mesh_geometry(path: str, scale=None):
    """A mesh file as meshcat triangle-mesh geometry, loaded by trimesh (which yourdfpy uses for
    URDF meshes) with the file's scene transforms baked into the vertices.

    meshcat's own Collada loader (three.js) turns a mesh whose file says ``Z_UP`` by -90 degrees
    about x, as three.js is y-up: the ur5's links are then drawn rotated about their joints
    (stack-of-tasks/pinocchio#1475, meshcat-python#84).  A triangle mesh has no up axis to
    misread."""
    import meshcat.geometry as g
    import trimesh

    mesh: Any = trimesh.load(path, force="mesh", process=False)
    vertices = np.asarray(mesh.vertices, dtype=float)
    faces = np.asarray(mesh.faces, dtype=np.uint32)
    if vertices.size == 0 or faces.size == 0:
        raise ModelError(f"mesh {shorten(path)} holds no triangles")
    return g.TriangularMeshGeometry(vertices, faces)


def _visualizer_class():
    """Pinocchio's MeshcatVisualizer, its mesh files read by :func:`mesh_geometry`."""
    from pinocchio.visualize import MeshcatVisualizer

    class Visualizer(MeshcatVisualizer):
        def loadMeshFromFile(self, geometry_object):  # noqa: N802 - Pinocchio's name
            return mesh_geometry(geometry_object.meshPath)

    return Visualizer


def _visualizers(problem: Problem, urdf: str, viewer):
    MeshcatVisualizer = _visualizer_class()  # noqa: N806

    robot = problem.robot
    collision_model, visual_model = geometry_models(urdf, robot.model)
    moving = MeshcatVisualizer(robot.model, collision_model, visual_model)
    moving.initViewer(viewer=viewer)
    moving.loadViewerModel(f"{SCENE}/robot")
    if problem.target.nominal_state() is None:
        return moving, None
    ghost_visual = visual_model.copy()
    for geometry in ghost_visual.geometryObjects:
        color = np.array(geometry.meshColor, dtype=float)
        color[3] = GHOST_ALPHA
        geometry.meshColor = color
        geometry.overrideMaterial = True
    ghost = MeshcatVisualizer(robot.model, collision_model.copy(), ghost_visual)
    ghost.initViewer(viewer=viewer)
    ghost.loadViewerModel(f"{SCENE}/goal")
    return moving, ghost


def _show_goal(viewer, ghost, problem: Problem) -> None:
    """The goal posture as a ghost, or for a frame goal a red sphere at the target point."""
    goal = problem.target.nominal_state()
    if ghost is not None and goal is not None:
        ghost.display(problem.robot.configuration(problem.robot.split(goal)[0]).copy())
    point = problem.target.target_point()
    if point is not None:
        import meshcat.geometry as g

        viewer[f"{SCENE}/target"].set_object(g.Sphere(TARGET_RADIUS),
                                             g.MeshLambertMaterial(color=0xE03030, opacity=0.8))
        viewer[f"{SCENE}/target"].set_transform(pin.SE3(np.eye(3), point[1]).homogeneous)


#: Vertical field of view of the exported camera [deg] (three.js' PerspectiveCamera, meshcat's 75).
FIELD_OF_VIEW = 75.0


class Camera(NamedTuple):
    """Where the viewer's camera is: it looks from ``eye`` at ``target`` (world coordinates [m]),
    world z up, with a vertical field of view ``fov`` [deg]."""

    eye: np.ndarray
    target: np.ndarray
    fov: float


def camera_for(problem: Problem, result) -> Camera:
    """A camera that sees the whole motion, looking across the plane the robot moves in most."""
    robot = problem.robot
    step = max(len(result.x) // 50, 1)
    points = np.concatenate([robot.link_points(robot.split(x)[0])[0] for x in result.x[::step]])
    low, high = points.min(axis=0), points.max(axis=0)
    centre, spread = 0.5 * (low + high), high - low
    normal = np.zeros(3)
    normal[int(np.argmin(spread))] = -1.0 if np.argmin(spread) == 1 else 1.0
    distance = 1.6 * max(spread.max(), 0.2)
    eye = distance * normal + 0.15 * distance * np.array([0.0, 0.0, 1.0]) * (normal[2] == 0)
    return Camera(centre + eye, centre, FIELD_OF_VIEW)


def _frame_camera(viewer, problem: Problem, result) -> Camera:
    """Aim the viewer's camera at the motion (:func:`camera_for`); returns the camera.

    meshcat's camera (three.js OrbitControls) always looks at the viewer's origin, so the scene
    is moved instead: the robot's world point ``camera.target`` is put at the viewer's origin
    (the grid with it), and the camera at ``camera.eye - camera.target`` from there.
    """
    camera = camera_for(problem, result)
    shift = pin.SE3(np.eye(3), -camera.target).homogeneous
    viewer[SCENE].set_transform(shift)
    viewer["/Grid"].set_transform(shift)
    offset = camera.eye - camera.target
    node = viewer["/Cameras/default/rotated/<object>"]
    node.set_property("position", [offset[0], offset[2], -offset[1]])  # the camera's node is y-up
    node.set_property("fov", camera.fov)
    viewer["/Axes"].set_property("visible", False)
    return camera


#: The colour of the obstacles (RGB) and their opacity.
OBSTACLE_COLOR = 0x8C8C8C
OBSTACLE_OPACITY = 0.6


def _show_obstacles(viewer, scene) -> None:
    """The scene's obstacles, grey, under ``SCENE/obstacles``."""
    if scene is None:
        return
    import meshcat.geometry as g

    material = g.MeshLambertMaterial(color=OBSTACLE_COLOR, opacity=OBSTACLE_OPACITY, transparent=True)
    for obstacle in scene.obstacles:
        vertices, faces = obstacle.triangles()
        node = viewer[f"{SCENE}/obstacles/{obstacle.name}"]
        node.set_object(g.TriangularMeshGeometry(vertices, faces), material)
        node.set_transform(pin.SE3(obstacle.rotation, np.array(obstacle.position)).homogeneous)


def _configurations(problem: Problem, result) -> tuple[np.ndarray, list[np.ndarray]]:
    """Frame times and Pinocchio configurations of the motion, resampled at FRAME_RATE."""
    return _motion_configurations(problem, result.t, result.x)


def _motion_configurations(problem: Problem, t: np.ndarray, states: np.ndarray):
    """Frame times and configurations of the states at times t, resampled at FRAME_RATE."""
    robot = problem.robot
    horizon = float(t[-1])  # (a free horizon's: the one planned)
    frames = max(int(round(horizon * FRAME_RATE)), 1) + 1
    times = np.linspace(0.0, horizon, frames)
    x = np.array([np.interp(times, t, states[:, i]) for i in range(states.shape[1])]).T
    return times, [robot.configuration(robot.split(xi)[0]).copy() for xi in x]


def _animation(moving, viewer, configurations, others=()):
    """The animation of ``moving`` along ``configurations`` and of each (visualizer,
    configurations) in ``others`` on the same frames."""
    from meshcat.animation import Animation

    animation = Animation(default_framerate=FRAME_RATE)
    tracks = [(moving, configurations), *others]
    for i in range(len(configurations)):
        with animation.at_frame(viewer, i) as frame:
            for visualizer, qs in tracks:
                visualizer.viewer = frame  # pinocchio's display() writes the transforms into the frame
                visualizer.display(qs[min(i, len(qs) - 1)])
    for visualizer, _ in tracks:
        visualizer.viewer = viewer
    return animation


def _tinted(problem: Problem, urdf: str, viewer, name: str, rgba):
    """Another copy of the robot under ``SCENE/name``, every visual in one colour."""
    MeshcatVisualizer = _visualizer_class()  # noqa: N806

    collision_model, visual_model = geometry_models(urdf, problem.robot.model)
    for geometry in visual_model.geometryObjects:
        geometry.meshColor = np.array(rgba, dtype=float)
        geometry.overrideMaterial = True
    copy = MeshcatVisualizer(problem.robot.model, collision_model, visual_model)
    copy.initViewer(viewer=viewer)
    copy.loadViewerModel(f"{SCENE}/{name}")
    return copy


def _stop_server(viewer) -> None:
    """End the meshcat server subprocess this module started."""
    process = getattr(viewer.window, "server_proc", None)
    if process is not None:
        process.terminate()
        process.wait(timeout=10)


def play(problem: Problem, result, urdf: str, loops: int | None = None, open_browser: bool = False,
         scene=None) -> str:
    """Play the motion in meshcat in real time, looping, with the goal posture as a ghost (or the
    target of a frame goal as a sphere).

    Args:
        problem: The planned problem.
        result: A :class:`~uaplan.result.PlanResult` or :class:`~uaplan.result.SavedResult`.
        urdf: The URDF (path or ``example-robot-data:NAME``) whose visual geometry is drawn.
        loops: Number of times to play the motion; ``None`` loops until interrupted.
        open_browser: Open the viewer in a browser.
        scene: A :class:`~uaplan.collision.Scene` whose obstacles are drawn (a task's
            ``task.scene``; by default those of the problem's clearance bounds).

    Returns:
        The viewer URL.
    """
    viewer = _viewer()
    try:
        moving, ghost = _visualizers(problem, urdf, viewer)
        _show_goal(viewer, ghost, problem)
        _show_obstacles(viewer, scene_of(problem, scene))
        _frame_camera(viewer, problem, result)
        times, configurations = _configurations(problem, result)
        url = viewer.url()
        print(f"meshcat viewer: {url}", flush=True)
        if open_browser:
            viewer.open()
        played = 0
        while loops is None or played < loops:
            start = time.perf_counter()
            for t, q in zip(times, configurations):
                moving.display(q)
                delay = t - (time.perf_counter() - start)
                if delay > 0:
                    time.sleep(delay)
            played += 1
            time.sleep(0.5)
    finally:  # also on Ctrl-C and the command line's SIGTERM: no server is left running
        _stop_server(viewer)
    return url


#: The colour of a closed-loop trial shown beside the plan (RGBA).
TRIAL_COLOR = (0.2, 0.45, 0.9, 0.55)


def export_html(problem: Problem, result, urdf: str, path: str, trial=None, scene=None) -> str:
    """Write a single self-contained HTML file that plays the motion offline, looping.

    The scene and the animation are recorded by a local meshcat server and packed, with meshcat's
    JavaScript, into one page (meshcat's static HTML export).  With ``trial`` (a
    :class:`~uaplan.closed_loop.Trial`: a simulated robot's run) that run plays beside the plan,
    in blue.  The obstacles of ``scene`` (by default those of the clearance bounds) are drawn grey.
    """
    viewer = _viewer()
    try:
        moving, ghost = _visualizers(problem, urdf, viewer)
        _show_goal(viewer, ghost, problem)
        _show_obstacles(viewer, scene_of(problem, scene))
        _frame_camera(viewer, problem, result)
        _, configurations = _configurations(problem, result)
        moving.display(configurations[0])
        others = []
        if trial is not None:
            finite = np.all(np.isfinite(trial.x), axis=1)
            _, trial_configurations = _motion_configurations(problem, trial.t[finite], trial.x[finite])
            others.append((_tinted(problem, urdf, viewer, "trial", TRIAL_COLOR), trial_configurations))
        viewer.set_animation(_animation(moving, viewer, configurations, others), play=True, repetitions=1_000_000)
        html = viewer.static_html()
    finally:
        _stop_server(viewer)
    write_text_atomically(check_output_file("path", path), html)
    return path
