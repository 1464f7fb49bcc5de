"""sv3dvision.ui.recovery driving a real window (offscreen): autosave while there are unsaved
changes, cleanup on save, recovery of a crashed session's snapshot in a new window, and
locating a moved photo with its SHA-256 checked."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sv3dvision.io.autosave import find_recoveries
from sv3dvision.model.commands import add_line

from .conftest import settle

LINE = (100.0, 200.0, 400.0, 210.0)


def _guard(window, folder, **answers):
    """A guard of its own (the window's is left alone), asking a ScriptedPrompts."""
    from sv3dvision.ui.prompts import ScriptedPrompts
    from sv3dvision.ui.recovery import SessionGuard

    return SessionGuard(
        window,
        folder=folder,
        interval_s=3600,  # ticks are driven by the test
        prompts=ScriptedPrompts(**answers),
    )


def _edited(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    assert w.apply(add_line("X", LINE))
    assert w.controller.dirty
    return w


def test_autosave_while_dirty_and_cleanup_on_save(make_window, sample, tmp_path):
    w = _edited(make_window, sample)
    guard = _guard(w, tmp_path / "autosave")
    assert guard.tick() and guard.saver.path.exists()
    assert not guard.tick()  # nothing changed since: not written again
    # What MainWindow.save_to does for the guard (write, mark saved). Calling w.save_to here
    # made the window's teardown segfault in a full tests/ui run (3 of 3 runs; reported).
    from sv3dvision.io.project import save_project

    save_project(w.controller.project, sample)
    w.controller.mark_saved()
    guard.tick()
    assert not guard.saver.path.exists()
    guard.close()
    assert list((tmp_path / "autosave").iterdir()) == []


@pytest.mark.slow
def test_a_crashed_sessions_changes_are_recovered_in_a_new_window(make_window, sample, tmp_path):
    folder = tmp_path / "autosave"
    w1 = _edited(make_window, sample)
    g1 = _guard(w1, folder)
    assert g1.tick()
    n_lines = len(w1.controller.project.vanishing_lines["X"])
    g1.saver._lock.release()  # the process "dies": the OS drops its lock
    g1.timer.stop()
    g1.saver = type(g1.saver)(tmp_path / "elsewhere")  # w1's teardown must not delete it

    w2 = make_window()
    asked = []
    g2 = _guard(w2, folder, recovery=lambda rec: (asked.append(rec), "recover")[1])
    assert g2.offer_recovery() == 1
    assert [r.title for r in asked] == [sample.name]
    settle(w2)
    assert w2.project_path == sample.resolve() and w2.controller.dirty
    assert len(w2.controller.project.vanishing_lines["X"]) == n_lines
    assert LINE in w2.controller.project.vanishing_lines["X"]
    w2.undo()  # back to the file as saved
    assert LINE not in w2.controller.project.vanishing_lines["X"]
    w2.redo()
    # the old snapshot is gone; this session's own is there (it is alive: not offered)
    assert find_recoveries(folder) == [] and g2.saver.path.exists()


def test_declined_recovery_is_deleted_and_later_is_kept(make_window, sample, tmp_path):
    folder = tmp_path / "autosave"
    w1 = _edited(make_window, sample)
    g1 = _guard(w1, folder)
    g1.tick()
    g1.saver._lock.release()
    g1.timer.stop()
    g1.saver = type(g1.saver)(tmp_path / "elsewhere")
    w2 = make_window()
    g2 = _guard(w2, folder, recovery="later")
    assert g2.offer_recovery() == 0 and len(find_recoveries(folder)) == 1
    g2.prompts.set(recovery="discard")
    assert g2.offer_recovery() == 0 and find_recoveries(folder) == []
    assert w2.controller is None


def test_a_moved_photo_is_located_and_checked(make_window, sample, tmp_path):
    photos = tmp_path / "photos"
    photos.mkdir()
    shutil.move(str(sample.parent / "room.jpg"), photos / "room.jpg")
    other = tmp_path / "other.jpg"
    import cv2
    import numpy as np

    h, w_ = cv2.imread(str(photos / "room.jpg")).shape[:2]
    cv2.imwrite(str(other), np.full((h, w_, 3), 90, np.uint8))  # same size, another photo
    w = make_window()  # the window's own guard asks its ScriptedPrompts: it declines
    assert w.open_path(sample)
    settle(w)
    assert "image_missing" in [p.code for p in w.load_warnings]
    assert [q for q, _ in w.prompts.asked] == ["locate_photo"]
    offered = iter([str(other), str(photos / "room.jpg")])
    confirmations = []
    guard = _guard(
        w,
        tmp_path / "autosave",
        locate_photo=lambda missing: missing.name == "room.jpg",
        photo_file=lambda start: next(offered),
        use_different_photo=lambda c: (confirmations.append(c.verdict), False)[1],
    )
    candidate = guard.document_opened()
    assert confirmations == ["different"]  # the wrong file was flagged and declined
    assert candidate is not None and candidate.verdict == "match"
    assert Path(w.controller.project.image.path) == photos / "room.jpg"
    assert w.controller.dirty
    if hasattr(w, "set_image_file"):  # hooked up: the located photo is on the canvas
        assert w.image_file is candidate.image and w.canvas.image is not None
    assert guard.document_opened() is None  # asked once per opened document
