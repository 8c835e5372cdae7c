"""The offline HTML animation, opened by a real headless browser.

The browser is Debian's chromium (``.ci/run`` installs it).  Without it the test is skipped,
unless UAPLAN_REQUIRE_BROWSER is set, as CI does.
"""

import os
import shutil
import subprocess
import tempfile
import time

import numpy as np
import pytest

from uaplan import load_task, plan
from uaplan.playback import export_html
from conftest import EXAMPLES

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def screenshot(url: str, png: str) -> np.ndarray:
    from PIL import Image

    if CHROMIUM is None:
        if os.environ.get("UAPLAN_REQUIRE_BROWSER"):
            pytest.fail("chromium is required (UAPLAN_REQUIRE_BROWSER is set) but not installed")
        pytest.skip("chromium not installed")
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    try:
        subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
             "--window-size=800,600", "--virtual-time-budget=4000", f"--screenshot={png}", url],
            check=True, capture_output=True, timeout=120,
        )
    finally:
        # chromium's helper processes can still write the profile after the browser has exited
        # (a CI run failed on "Directory not empty: 'Default'"): remove it once they are done
        for _ in range(50):
            try:
                shutil.rmtree(profile)
                break
            except FileNotFoundError:
                break
            except OSError:
                time.sleep(0.1)
        shutil.rmtree(profile, ignore_errors=True)
    with Image.open(png) as image:
        return np.asarray(image.convert("RGB")).astype(int)


@pytest.fixture(scope="module")
def html(tmp_path_factory):
    task = load_task(os.path.join(EXAMPLES, "pr_friction.yaml"))
    problem = task.problem.with_settings(steps=100, max_iterations=3)
    result = plan(problem)
    path = str(tmp_path_factory.mktemp("html") / "motion.html")
    export_html(problem, result, task.urdf, path)
    return path


def test_html_is_self_contained(html):
    text = open(html, encoding="utf-8").read()
    assert text.lstrip().lower().startswith("<!doctype html") or "<html" in text[:200].lower()
    assert "127.0.0.1" not in text and "http://" not in text.split("<script")[0]
    assert "animation" in text and len(text) > 100_000  # meshcat's JavaScript is inlined


def test_browser_shows_the_robot(html, tmp_path):
    blank = tmp_path / "blank.html"
    blank.write_text("<html><body></body></html>")
    empty = screenshot(f"file://{blank}", str(tmp_path / "blank.png"))
    shown = screenshot(f"file://{html}", str(tmp_path / "motion.png"))
    assert np.abs(shown - empty).mean() > 30, "the page renders like a blank page"
    # the robot's red bob (URDF material 0.7 0.1 0.1) is drawn: red pixels exist only on the robot,
    # the scene's background being a blue gradient
    red = (shown[..., 0] > 110) & (shown[..., 1] < 70) & (shown[..., 2] < 70)
    assert red.sum() > 20, "no robot pixels in the screenshot"


# ------------------------------------------------------------------------------------------------
# The ur5 (Collada meshes, Z_UP): the animation must show the arm whole, where its kinematics put it.
def _project(points: np.ndarray, camera, width: int, height: int) -> np.ndarray:
    """Pixel coordinates of world points seen by ``camera`` (three.js' perspective camera: vertical
    field of view, square pixels, world z up)."""
    forward = camera.target - camera.eye
    forward = forward / np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    relative = np.asarray(points) - camera.eye
    depth = relative @ forward
    scale = np.tan(np.radians(camera.fov) / 2)
    x = (relative @ right) / depth / (scale * width / height)
    y = (relative @ up) / depth / scale
    return np.stack([width / 2 * (1 + x), height / 2 * (1 - y)], axis=1)


@pytest.fixture(scope="module")
def ur5_renders(tmp_path_factory):
    """The ur5 at its example's start posture, exported and rendered, and the same scene without
    the robot: (robot image, empty image, problem, camera)."""
    from collections import namedtuple

    from uaplan import Problem, playback

    if CHROMIUM is None:
        screenshot("", "")  # skips, or fails where the browser is required
    task = load_task(os.path.join(EXAMPLES, "ur5_passive_wrist.yaml"))
    problem = Problem(task.problem.robot, task.problem.start, task.problem.start, task.problem.basis,
                      settings={"kernel": "python"})
    still = namedtuple("Still", "t x")(np.linspace(0.0, problem.horizon, 5), np.tile(problem.start, (5, 1)))
    directory = tmp_path_factory.mktemp("ur5")
    export_html(problem, still, task.urdf, str(directory / "robot.html"))
    original = playback._animation

    def without_robot(moving, viewer, configurations, others=()):
        animation = original(moving, viewer, configurations, others)
        viewer[playback.SCENE].set_property("visible", False)
        return animation

    playback._animation = without_robot
    try:
        export_html(problem, still, task.urdf, str(directory / "empty.html"))
    finally:
        playback._animation = original
    robot = screenshot(f"file://{directory / 'robot.html'}", str(directory / "robot.png"))
    empty = screenshot(f"file://{directory / 'empty.html'}", str(directory / "empty.png"))
    return robot, empty, problem, task.urdf, playback.camera_for(problem, still)


def test_ur5_renders_whole_along_its_kinematics(ur5_renders):
    import pinocchio as pin
    import trimesh
    from PIL import Image, ImageDraw

    from uaplan.playback import geometry_models

    robot_image, empty_image, problem, urdf, camera = ur5_renders
    height, width = robot_image.shape[:2]
    silhouette = np.abs(robot_image - empty_image).sum(axis=2) > 30
    assert silhouette.sum() > 2000, "the robot is not drawn"
    # every link's segment between its joints (forward kinematics) lies on the robot's pixels
    robot = problem.robot
    points, segments = robot.link_points(robot.split(problem.start)[0])
    pixels = _project(points, camera, width, height)
    grown = np.asarray(Image.fromarray(silhouette).filter(__import__("PIL.ImageFilter").ImageFilter.MaxFilter(9)))
    for parent, child in segments[:-1]:  # the last is the heuristic end effector, not a joint
        a, b = pixels[parent], pixels[child]
        if np.linalg.norm(b - a) < 3:
            continue
        samples = a + np.linspace(0, 1, 50)[:, None] * (b - a)
        inside = [grown[int(round(y)), int(round(x))] for x, y in samples if 0 <= x < width and 0 <= y < height]
        assert len(inside) > 40 and np.mean(inside) > 0.9, (parent, child, np.mean(inside))
    # the silhouette is the projection of the meshes' triangles, placed by Pinocchio
    _, visual = geometry_models(urdf)
    data = visual.createData()
    q = robot.configuration(robot.split(problem.start)[0])
    pin.forwardKinematics(robot.model, robot.data, q)
    pin.updateGeometryPlacements(robot.model, robot.data, visual, data)
    mask = Image.new("1", (width, height), 0)
    draw = ImageDraw.Draw(mask)
    for geometry, placement in zip(visual.geometryObjects, data.oMg):
        mesh = trimesh.load(geometry.meshPath, force="mesh", process=False)
        world = (np.asarray(mesh.vertices) * np.asarray(geometry.meshScale)) @ placement.rotation.T + placement.translation
        projected = _project(world, camera, width, height)
        for face in np.asarray(mesh.faces):
            draw.polygon([tuple(p) for p in projected[face]], fill=1)
    expected = np.asarray(mask, dtype=bool)
    iou = (expected & silhouette).sum() / (expected | silhouette).sum()
    assert iou >= 0.8, f"intersection over union {iou:.2f} of the rendered and the projected meshes"


def test_a_closed_loop_trial_plays_beside_the_plan(html, tmp_path):
    """uaplan track --html: the same page with a simulated robot's run in blue beside the plan."""
    from uaplan.closed_loop import ModelUncertainty, draw, simulate

    task = load_task(os.path.join(EXAMPLES, "pr_friction.yaml"))
    problem = task.problem.with_settings(steps=100, max_iterations=3)
    result = plan(problem)
    plant, x0 = draw(problem.robot, problem.start, ModelUncertainty(0.3, 0.5, 0.3), np.random.default_rng(0))
    trial = simulate(problem, result.lam, result.horizon, plant, x0, rate=200.0)
    both = str(tmp_path / "both.html")
    export_html(problem, result, task.urdf, both, trial)
    plan_only = screenshot(f"file://{html}", str(tmp_path / "plan.png"))
    shown = screenshot(f"file://{both}", str(tmp_path / "both.png"))
    blue = (shown[..., 2] > shown[..., 0] + 60) & (shown[..., 2] > shown[..., 1] + 30)
    blue_before = (plan_only[..., 2] > plan_only[..., 0] + 60) & (plan_only[..., 2] > plan_only[..., 1] + 30)
    assert (np.abs(shown - plan_only).sum(axis=2) > 60).sum() > 50, "the trial's robot is not drawn"
    assert blue.sum() > blue_before.sum(), "no blue robot beside the plan"
