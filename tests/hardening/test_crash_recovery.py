"""No lost work: a process killed (SIGKILL) in the middle of a save leaves the old project
file intact; a process killed after an autosave leaves a snapshot the next session finds
and recovers; a running session's snapshot is not offered; a normal close cleans up."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from sv3dvision.io.autosave import Autosaver, discard_recovery, find_recoveries, recovery_edit
from sv3dvision.io.project import load_project, save_project
from sv3dvision.model.commands import move_point
from sv3dvision.model.controller import Controller

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
CHILD = Path(__file__).with_name("crash_child.py")
NEW_XY = (300.25, 370.5)  # what crash_child.py moves point A to

posix_only = pytest.mark.skipif(os.name != "posix", reason="SIGKILL and /proc are POSIX")


@pytest.fixture
def project(tmp_path: Path) -> Path:
    shutil.copy(DATA / "project_v1.json", tmp_path / "case.json")
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    return tmp_path / "case.json"


def _start(*args) -> subprocess.Popen:
    proc = subprocess.Popen(
        [sys.executable, str(CHILD), *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    line = proc.stdout.readline().strip()
    if not line:
        proc.kill()
        raise AssertionError(f"the child ended early: {proc.stderr.read()}")
    return proc, line


def _kill(proc: subprocess.Popen) -> None:
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL


@posix_only
@pytest.mark.parametrize("stage", ["write", "replace"])
def test_a_save_killed_midway_leaves_the_old_file_intact(project, stage):
    before = project.read_bytes()
    proc, line = _start("save", project, stage)
    assert line == "paused"
    temps = list(project.parent.glob(".case.json.*.tmp"))
    assert len(temps) == 1  # the new content is in a temporary file beside it
    _kill(proc)
    assert project.read_bytes() == before
    loaded = load_project(project)
    assert loaded.project.points["A"].xy != NEW_XY and not loaded.warnings


@posix_only
def test_autosave_survives_a_kill_and_is_recovered_by_the_next_session(project, tmp_path):
    folder = tmp_path / "autosave"
    proc, line = _start("autosave", project, folder)
    assert line == "autosaved"
    try:
        assert find_recoveries(folder) == []  # the session is alive: its snapshot is its own
    finally:
        _kill(proc)
    recoveries = find_recoveries(folder)
    assert len(recoveries) == 1
    rec = recoveries[0]
    assert rec.error is None and rec.project_path == str(project.resolve())
    assert rec.title == "case.json" and not rec.project_newer
    # The new session opens the project file (still as saved) and applies the recovery.
    loaded = load_project(rec.project_path)
    assert loaded.project.points["A"].xy != NEW_XY
    controller = Controller(loaded.project)
    controller.apply(recovery_edit(rec.project))
    assert controller.project.points["A"].xy == NEW_XY and controller.dirty
    assert controller.solution.ok
    controller.undo()  # Undo goes back to the file as saved
    assert controller.project.points["A"].xy == loaded.project.copy().points["A"].xy
    controller.redo()
    save_project(controller.project, project)
    controller.mark_saved()
    discard_recovery(rec)
    assert find_recoveries(folder) == [] and list(folder.iterdir()) == []
    assert load_project(project).project.points["A"].xy == NEW_XY


def test_normal_save_and_close_leave_nothing_to_recover(project, tmp_path):
    folder = tmp_path / "autosave"
    controller = Controller(load_project(project).project)
    saver = Autosaver(folder)
    controller.apply(move_point("A", NEW_XY))
    assert saver.snapshot(controller.project, project, controller.revision)
    assert not saver.snapshot(controller.project, project, controller.revision)  # same revision
    save_project(controller.project, project)
    saver.discard()
    assert not saver.path.exists()
    controller.apply(move_point("A", (10.0, 400.0)))
    assert saver.snapshot(controller.project, project, controller.revision)
    saver.close()
    assert list(folder.iterdir()) == [] and find_recoveries(folder) == []


def test_an_unsaved_new_project_is_recovered_with_its_image(tmp_path):
    from sv3dvision.io.project import new_project

    shutil.copy(DATA / "project_v1.png", tmp_path / "photo.png")
    project, _ = new_project(tmp_path / "photo.png")
    project.vanishing_lines["X"] = [(10.0, 10.0, 200.0, 30.0), (10.0, 300.0, 200.0, 280.0)]
    saver = Autosaver(tmp_path / "autosave")
    assert saver.snapshot(project, None)
    saver._lock.release()  # as if the process had died
    saver._locked = False
    (rec,) = find_recoveries(tmp_path / "autosave")
    assert rec.project_path is None and rec.title == "unsaved project on photo.png"
    assert rec.project.vanishing_lines["X"] == project.vanishing_lines["X"]
    assert rec.project.image.sha256 == project.image.sha256
    assert Path(rec.project.image.path) == (tmp_path / "photo.png").resolve()


def test_a_damaged_snapshot_is_listed_with_the_reason_not_hidden(tmp_path):
    folder = tmp_path / "autosave"
    folder.mkdir()
    (folder / "dead.autosave.json").write_text('{"format": "sv3dvision.autosave", "format_vers')
    (rec,) = find_recoveries(folder)
    assert rec.project is None and "not valid JSON" in rec.error
    discard_recovery(rec)
    assert list(folder.iterdir()) == []


def test_a_snapshot_older_than_the_project_file_is_flagged(project, tmp_path):
    folder = tmp_path / "autosave"
    saver = Autosaver(folder)
    loaded = load_project(project)
    saver.snapshot(loaded.project, project)
    saver._lock.release()
    saver._locked = False
    doc = json.loads(saver.path.read_text())
    doc["saved_at"] = "2020-01-01T00:00:00+00:00"
    saver.path.write_text(json.dumps(doc))
    (rec,) = find_recoveries(folder)
    assert rec.project_newer


def test_autosave_failure_is_reported_not_raised(project, tmp_path):
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("a file where the folder should be")
    saver = Autosaver(blocker / "autosave")
    assert not saver.snapshot(load_project(project).project, project)
    assert saver.last_error and "save the project" in saver.last_error
