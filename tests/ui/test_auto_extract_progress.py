"""Auto-extract on the sample with a determinate progress bar, and Cancel that stops the
worker thread at the next stage boundary (pytest-qt, offscreen)."""

from __future__ import annotations

import threading
from dataclasses import asdict

from PySide6.QtCore import QCoreApplication

from sv3dvision.core import AXES
from sv3dvision.ui import auto_extract

from .conftest import settle


def _open(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    return w


def _snapshot(w):
    """The whole project, the undo stack's length and position, and the modified flag."""
    c = w.controller
    return repr(asdict(c.project)), len(c.stack), c.stack.index, w.isWindowModified()


def test_progress_bar_follows_the_stages(make_window, sample, qtbot):
    w = _open(make_window, sample)
    seen, bar = [], []
    w.extractor.progress.connect(
        lambda s, f: (seen.append((s, f)), bar.append(w.auto_panel.progress.value()))
    )
    w.run_auto_extract(w.auto_panel.params(), list(AXES))
    assert w.auto_panel.progress.maximum() > w.auto_panel.progress.minimum()  # determinate
    settle(w)
    stages = [s for s, _ in seen]
    assert stages[0] == "segments" and stages[-1] == "done"
    assert [f for _, f in seen] == sorted(f for _, f in seen)
    assert bar == sorted(bar)
    assert bar[-1] == auto_extract.PROGRESS_STEPS  # the bar reached its end before the result
    assert "Found" in w.auto_panel.status.text()


def test_cancel_stops_the_worker_at_the_next_boundary(make_window, sample, qtbot, monkeypatch):
    w = _open(make_window, sample)
    before = _snapshot(w)
    # hold the worker at its first boundary until Cancel has been clicked: on a photo this
    # small the whole run is shorter than the trip of one signal to the GUI thread
    clicked = threading.Event()
    original = auto_extract._AutoThread._progress

    def held(self, stage, fraction):
        answer_now = original(self, stage, fraction)
        if stage == "segments":
            assert clicked.wait(10.0)
            return not self.stop_requested
        return answer_now

    monkeypatch.setattr(auto_extract._AutoThread, "_progress", held)
    w.run_auto_extract(w.auto_panel.params(), list(AXES))
    (thread,) = w.extractor._threads
    results = []
    thread.result_ready.connect(lambda run_id, r: results.append(r))
    qtbot.waitUntil(lambda: w.auto_panel.progress.value() > 0, timeout=10000)
    assert "Merging" in w.auto_panel.status.text()
    assert w.auto_panel.cancel_button.isEnabled()
    w.auto_panel.cancel_button.click()
    clicked.set()
    # the window is free at once, and the thread really ends (not left running in the background)
    assert not w.extractor.running and w.auto_panel.run_button.isEnabled()
    assert "Cancelled" in w.auto_panel.status.text()
    assert thread.wait(10000)
    assert thread.last_stage == "segments"  # stopped at the boundary after the cancel
    qtbot.waitUntil(lambda: not w.extractor._threads, timeout=5000)  # reaped
    assert len(results) == 1 and [p.code for p in results[0].problems] == ["cancelled"]
    assert len(results[0].segments) == 0
    settle(w)
    assert _snapshot(w) == before  # nothing applied, nothing marked modified
    assert not w.isWindowModified()
    # the window stays usable: a new run goes through and is applied
    monkeypatch.setattr(auto_extract._AutoThread, "_progress", original)
    w.run_auto_extract(w.auto_panel.params(), list(AXES))
    settle(w)
    assert w.isWindowModified() and "Found" in w.auto_panel.status.text()


def test_cancel_right_after_start_leaves_the_project_unchanged(make_window, sample, qtbot):
    w = _open(make_window, sample)
    before = _snapshot(w)
    w.run_auto_extract(w.auto_panel.params(), list(AXES))
    threads = list(w.extractor._threads)
    w.auto_panel.cancel_button.click()
    assert not w.extractor.running
    for t in threads:
        assert t.wait(10000)
        assert t.stop_requested and t.last_stage != "done"
    settle(w)
    # the threads have ended: any result they queued for the GUI thread is posted already;
    # deliver it now (it must be dropped)
    QCoreApplication.sendPostedEvents()
    QCoreApplication.processEvents()
    assert _snapshot(w) == before and not w.isWindowModified()
