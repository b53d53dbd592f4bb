"""The Meshcat HTML replay is self-contained and renders the robot in a real (headless) browser."""

import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest
from conftest import run_cli

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (Debian package 'chromium')"
)


def screenshot(html: Path, png: Path, attempts: int = 4) -> np.ndarray:
    """Chromium's screenshot; headless Chromium here hangs now and then, so retry on a timeout."""
    from PIL import Image

    for attempt in range(attempts):
        try:
            _chromium_screenshot(html, png)
            break
        except subprocess.TimeoutExpired:
            if attempt == attempts - 1:
                raise
    return np.asarray(Image.open(png).convert("RGB"), dtype=np.int16)


def _chromium_screenshot(html: Path, png: Path) -> None:
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--no-first-run",
                f"--user-data-dir={profile}",
                "--window-size=800,600",
                "--virtual-time-budget=8000",
                f"--screenshot={png}",
                html.resolve().as_uri(),
            ],
            capture_output=True,
            timeout=45,
            check=True,
        )


def test_cli_writes_a_self_contained_replay(tmp_path, repo_root):
    html = tmp_path / "replay.html"
    result = run_cli(
        "aograsp_drake.run", "scenarios/hold_still.yaml", "--duration", "0.05", "--html", str(html)
    )
    assert result.returncode == 0, result.stderr
    assert html.stat().st_size > 100_000
    text = html.read_text()
    assert "<script" in text and 'src="http' not in text
    assert str(html.resolve()) in result.stdout


@needs_chromium
def test_replay_renders_the_robot(tmp_path):
    from pydrake.geometry import Meshcat

    from aograsp_drake.episode import run_episode
    from aograsp_drake.scenario import Scenario

    scenario = Scenario()
    scenario.object.name = ""
    scenario.simulation_duration = 0.05
    meshcat = Meshcat()
    run_episode(scenario, meshcat=meshcat, record=True)
    with_robot = tmp_path / "with_robot.html"
    with_robot.write_text(meshcat.StaticHtml())
    # The same page with the arm and gripper hidden tells which pixels are the robot's.
    for robot in ("panda", "gripper"):
        meshcat.SetProperty(f"/drake/illustration/{robot}", "visible", False)
    without_robot = tmp_path / "without_robot.html"
    without_robot.write_text(meshcat.StaticHtml())
    shown = screenshot(with_robot, tmp_path / "with.png")
    hidden = screenshot(without_robot, tmp_path / "without.png")
    robot_pixels = np.abs(shown - hidden).sum(axis=2) > 60
    # The camera frames the robot: 6 % of the pixels and 60 % of the height here, against 0.3 %
    # and 18 % with the former fixed far camera.
    assert robot_pixels.mean() > 0.04, "the robot covers few pixels of the replay"
    rows, cols = np.nonzero(robot_pixels)
    assert (rows.max() - rows.min()) / shown.shape[0] > 0.4, "the robot is small in the frame"
    # The robot stands in the middle of the view we set, not at an edge artefact.
    assert 0.2 < cols.mean() / shown.shape[1] < 0.8
    assert 0.1 < rows.mean() / shown.shape[0] < 0.9
