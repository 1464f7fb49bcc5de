"""The QtInteractor 3-D view under an X display (Xvfb).

QtInteractor does not render with QT_QPA_PLATFORM=offscreen, and the other GUI tests of this
process already run Qt offscreen, so the view is driven in a child process on the xcb
platform (tests/ui/view3d_child.py): on $DISPLAY when there is one (CI runs the suite under
xvfb-run), else under a private ``xvfb-run -a``. Skipped, with the reason, only when no X
display can be had at all.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CHILD = Path(__file__).with_name("view3d_child.py")


def _command(extra: list[str]) -> list[str]:
    base = [sys.executable, str(CHILD), *extra]
    if os.environ.get("DISPLAY"):
        return base
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        pytest.skip(
            "no X display: $DISPLAY is not set and xvfb-run is not installed "
            "(apt-get install xvfb xauth); the QtInteractor 3-D view needs X"
        )
    return [xvfb, "-a", "-s", "-screen 0 1280x1024x24", *base]


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> dict:
    shot = tmp_path_factory.mktemp("view3d") / "view3d.png"
    env = dict(os.environ, QT_QPA_PLATFORM="xcb")
    # the child imports sv3dvision from this checkout, not from wherever it is installed
    root = str(CHILD.parents[2])
    env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in [env.get("PYTHONPATH")] if p])
    proc = subprocess.run(
        _command([str(shot)]), capture_output=True, text=True, env=env, timeout=300
    )
    if proc.returncode != 0 and "could not connect to display" in proc.stderr.lower():
        pytest.skip(f"no X display could be started: {proc.stderr.strip().splitlines()[-1]}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    data["shot"] = shot
    return data


@pytest.mark.slow
def test_runs_on_a_real_x_display(report):
    assert report["platform"] == "xcb"


def test_camera_frustum_is_textured_with_the_photo(report):
    assert report["textured"]
    for name in (
        "camera_frustum",
        "camera_image",
        "points",
        "floor_grid",
        "axis_Z",
        "measurement:person_height",
    ):
        assert name in report["actors"], name


def test_picking_finds_each_point_and_a_click_emits_its_id(report):
    # points hidden behind others may pick the front one; nearly all are distinct on screen
    assert report["picked_self"] >= report["n_points"] - 2
    assert report["clicked"] == ["person_head"]


def test_views_from_the_axes_and_the_camera(report):
    assert report["z_parallel"]
    assert report["camera_distance"] < 1e-6


def test_follows_the_controller_and_saves_a_screenshot(report):
    assert report["follows"]
    assert not report["rebuilt_at_once"]  # bursts of changes merge into one rebuild


def test_no_rebuild_while_held_then_one_after(report):
    assert not report["rebuilt_while_held"] and report["rebuilt_after_hold"]
    assert report["shot"].stat().st_size > 10_000


@pytest.mark.parametrize("shape", ["short_wide", "tall_narrow"])
def test_the_overview_is_framed_again_when_the_dock_changes_shape(report, shape):
    """The model fills the view whatever the dock's shape (the camera and the floor grid
    need not be seen), with its value labels inside the view, none over another."""
    seen = report[f"overview_{shape}"]
    assert seen["inside"] == 1.0
    assert seen["fill"] > 0.6, seen
    assert seen["n_labels"] >= 6 and seen["labels_inside"] and not seen["labels_overlap"], seen
