"""Issue 17: the window's start-up builds the 3-D scene once (it built it three times: an
empty scene before the first solve, the solved scene, then again with the proposed faces),
and one edit rebuilds it once. The QtInteractor needs X: the window runs in a child process
on the xcb platform (tests/ui/window3d_child.py), as in test_view3d.py."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CHILD = Path(__file__).with_name("window3d_child.py")


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> dict:
    folder = tmp_path_factory.mktemp("window3d")
    samples = CHILD.parents[2] / "resources" / "samples"
    for name in ("room.jpg", "room.project.json"):
        shutil.copy(samples / name, folder / name)
    base = [sys.executable, str(CHILD), str(folder / "room.project.json"), str(folder / "s.ini")]
    if not os.environ.get("DISPLAY"):
        xvfb = shutil.which("xvfb-run")
        if xvfb is None:
            pytest.skip("no X display and no xvfb-run: the QtInteractor 3-D view needs X")
        base = [xvfb, "-a", "-s", "-screen 0 1400x1000x24", *base]
    env = dict(os.environ, QT_QPA_PLATFORM="xcb")
    root = str(CHILD.parents[2])
    env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in [env.get("PYTHONPATH")] if p])
    proc = subprocess.run(base, capture_output=True, text=True, env=env, timeout=600)
    if proc.returncode != 0 and "could not connect to display" in proc.stderr.lower():
        pytest.skip(f"no X display could be started: {proc.stderr.strip().splitlines()[-1]}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_the_start_up_builds_the_3d_scene_once_with_its_faces(report):
    assert report["has_view"]
    assert report["startup_builds"] == 1, report
    assert report["view_builds"] == 1, report
    assert report["items"] > 5 and report["faces_shown"], report


def test_an_edit_rebuilds_the_3d_scene_once(report):
    assert report["builds_after_edit"] == 1, report
