"""Layouts that fit (issue 14 item 8): the real window on the sample at 1366 x 768 (a police
laptop), 1600 x 1000 and 1920 x 1080, on a real X display (tests/ui/layout_child.py, in a
child process: this process runs Qt offscreen). Nothing is clipped: each dock's contents
fit it or scroll, no tab title is cut, the table shows its rows, the Faces list is whole,
the solver's messages are on screen, and the window is the size asked for."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CHILD = Path(__file__).with_name("layout_child.py")
SIZES = ("1366x768", "1600x1000", "1920x1080")


def _command(extra: list[str]) -> list[str]:
    base = [sys.executable, str(CHILD), *extra]
    if os.environ.get("DISPLAY"):
        return base
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        pytest.skip("no X display: $DISPLAY is not set and xvfb-run is not installed")
    return [xvfb, "-a", "-s", "-screen 0 1920x1080x24", *base]


@pytest.fixture(scope="module", params=SIZES)
def report(request, tmp_path_factory) -> dict:
    shot = tmp_path_factory.mktemp("layout") / f"window-{request.param}.png"
    env = dict(os.environ, QT_QPA_PLATFORM="xcb")
    root = str(CHILD.parents[2])
    env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in [env.get("PYTHONPATH")] if p])
    proc = subprocess.run(
        _command([request.param, str(shot)]), capture_output=True, text=True, env=env, timeout=300
    )
    if proc.returncode != 0 and "could not connect to display" in proc.stderr.lower():
        pytest.skip(f"no X display could be started: {proc.stderr.strip().splitlines()[-1]}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    data["size"] = [int(v) for v in request.param.split("x")]
    data["shot"] = shot
    return data


def test_the_window_is_the_size_asked_for(report):
    assert report["platform"] == "xcb"
    # a minimum size larger than the screen made the window 1009 px tall on a 768 px screen
    assert report["window"] == report["size"]
    assert report["shot"].exists()


def test_every_dock_fits_or_scrolls(report):
    assert report["docks"], report
    cut = {k: v for k, v in report["docks"].items() if not v["fits"]}
    assert not cut, cut


def test_no_tab_title_is_cut(report):
    assert report["elided_tabs"] == []


def test_the_table_shows_its_rows(report):
    # the sample's 7 measurements: all of them, or at least 6 rows on the small screen
    assert report["table_rows"] >= min(report["table_rows_needed"], 6.0), report["table_rows"]


def test_the_faces_list_is_whole(report):
    assert report["faces_cut"] == []


def test_the_solver_messages_are_on_screen(report):
    assert report["messages_visible"]


def test_the_photo_gets_the_room_there_is(report):
    width, _ = report["size"]
    # 1366 x 768: 33 % before (the photo is 1920 x 1080); the wide layouts more
    assert report["zoom"] >= (0.34 if width < 1500 else 0.44)
    assert report["layout"] == ("compact" if width < 1500 else "wide")
