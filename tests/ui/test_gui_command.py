"""`sv3dvision gui` from the command line: the screenshot mode, and user errors."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from PySide6.QtGui import QImage


def _run(*args, env_extra=None):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", **(env_extra or {}))
    return subprocess.run(
        [sys.executable, "-m", "sv3dvision", "gui", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )


def test_screenshot_of_the_sample(sample, tmp_path):
    out = tmp_path / "shot.png"
    r = _run(str(sample), "--screenshot", str(out), "--size", "1200x800", "--select", "X:0")
    assert r.returncode == 0, r.stderr
    image = QImage(str(out))
    assert (image.width(), image.height()) == (1200, 800)
    # not a blank window: the photo and the panels give many different colours
    colours = {image.pixel(x, y) for x in range(0, 1200, 37) for y in range(0, 800, 29)}
    assert len(colours) > 50
    assert "Traceback" not in r.stderr


def test_an_existing_screenshot_is_replaced_only_with_force(sample, tmp_path):
    """The refusal names --force, so the command must have it (it had not)."""
    out = tmp_path / "shot.png"
    out.write_bytes(b"keep me")
    r = _run(str(sample), "--screenshot", str(out), "--size", "1000x700")
    assert r.returncode == 2 and "--force" in r.stderr and out.read_bytes() == b"keep me"
    r = _run(str(sample), "--screenshot", str(out), "--size", "1000x700", "--force")
    assert r.returncode == 0, r.stderr
    assert QImage(str(out)).width() == 1000


def test_user_errors_are_one_line(tmp_path):
    r = _run(str(tmp_path / "missing.json"), "--screenshot", str(tmp_path / "x.png"))
    assert r.returncode == 2 and "no such file" in r.stderr and "Traceback" not in r.stderr
    r = _run("--screenshot", str(tmp_path / "x.jpg"))
    assert r.returncode == 2 and ".png" in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    r = _run(str(bad), "--screenshot", str(tmp_path / "y.png"))
    assert r.returncode == 2 and "Traceback" not in r.stderr and "bad.json" in r.stderr


@pytest.mark.slow
def test_a_file_without_a_command_opens_the_gui(sample, tmp_path):
    """`sv3dvision PROJECT` is `sv3dvision gui PROJECT` (issue 4); --help and --version stay."""
    from sv3dvision.cli import default_to_gui

    assert default_to_gui([str(sample)]) == ["gui", str(sample)]
    assert default_to_gui(["photo.jpg", "--screenshot", "x.png"]) == [
        "gui",
        "photo.jpg",
        "--screenshot",
        "x.png",
    ]
    for argv in (["--help"], ["--version"], ["export", "p.json", "o.glb"], ["gui"], []):
        assert default_to_gui(argv) == argv
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    out = tmp_path / "shot.png"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sv3dvision",
            str(sample),
            "--screenshot",
            str(out),
            "--size",
            "1000x700",
            "--show",
            "measurements",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert QImage(str(out)).width() == 1000
    r = subprocess.run(
        [sys.executable, "-m", "sv3dvision", "--version"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 0 and r.stdout.startswith("sv3dvision ")
    r = subprocess.run(
        [sys.executable, "-m", "sv3dvision", "--help"], capture_output=True, text=True, timeout=60
    )
    assert r.returncode == 0 and "export" in r.stdout
    # a missing file is still one line, now through the gui command
    r = subprocess.run(
        [sys.executable, "-m", "sv3dvision", str(tmp_path / "missing.json")],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert r.returncode == 2 and "no such file" in r.stderr and "Traceback" not in r.stderr
