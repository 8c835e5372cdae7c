"""The offline HTML animation, opened by a real headless browser.

The browser is Debian's chromium (``.ci/run`` installs it).  Without it the test is skipped,
unless UAPLAN_REQUIRE_BROWSER is set, as CI does.
"""

import os
import shutil
import subprocess
import tempfile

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
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
             "--window-size=800,600", "--virtual-time-budget=4000", f"--screenshot={png}", url],
            check=True, capture_output=True, timeout=120,
        )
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
