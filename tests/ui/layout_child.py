"""Run by tests/ui/test_layouts.py in a child process on a real (Xvfb) X display: opens the
sample in the real window at one size, with a fresh layout, and prints on its last line a
JSON report of what fits: each visible dock's contents against its size, the tabs' titles,
the table's rows, the Faces list, the solver messages, the photo's zoom. Saves a
screenshot when a path is given.

Usage: python layout_child.py WIDTHxHEIGHT [SCREENSHOT.png]
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtCore import QEventLoop, QSettings
from PySide6.QtWidgets import QAbstractScrollArea, QApplication, QScrollArea, QTabBar

from sv3dvision.resources import resource_path
from sv3dvision.ui.app import create_app, settle
from sv3dvision.ui.prompts import ScriptedPrompts
from sv3dvision.ui.window import MainWindow


def pump(app, seconds: float = 0.3) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents(QEventLoop.AllEvents, 20)


def dock_fit(dock) -> dict:
    """Does the dock's content fit? A widget that scrolls itself fits when its viewport
    is not empty; any other fits when its minimum size hint is inside its geometry."""
    w = dock.widget()
    size = w.size()
    if isinstance(w, QAbstractScrollArea):
        vp = w.viewport().size()
        inner = w.widget() if isinstance(w, QScrollArea) else None
        wide = inner is None or inner.minimumSizeHint().width() <= vp.width() + 1
        return {"fits": vp.width() > 0 and vp.height() > 0 and wide, "scrolls": True}
    hint = w.minimumSizeHint()
    fits = hint.width() <= size.width() + 1 and hint.height() <= size.height() + 1
    return {
        "fits": fits,
        "min": [hint.width(), hint.height()],
        "size": [size.width(), size.height()],
    }


def elided_tabs(window) -> list[str]:
    out = []
    for bar in window.findChildren(QTabBar):
        if not bar.isVisible():
            continue
        fm = bar.fontMetrics()
        for i in range(bar.count()):
            text = bar.tabText(i)
            if bar.tabRect(i).width() < fm.horizontalAdvance(text) + 8:
                out.append(text)
    return out


def main() -> int:
    width, height = (int(v) for v in sys.argv[1].split("x"))
    shot = sys.argv[2] if len(sys.argv) > 2 else None
    app = create_app()
    tmp = tempfile.TemporaryDirectory()
    settings = QSettings(str(Path(tmp.name) / "settings.ini"), QSettings.IniFormat)
    w = MainWindow(settings, prompts=ScriptedPrompts(unsaved_changes="discard"))
    w.resize(width, height)
    w.show()
    assert w.open_path(resource_path("samples", "room.project.json"))
    settle(w)
    pump(app, 1.0)
    w.canvas.fit()
    pump(app)
    report = {
        "platform": QApplication.platformName(),
        "window": [w.width(), w.height()],
        "layout": w.layout_kind,
        "zoom": w.canvas.current_scale(),
        "docks": {},
    }
    for key, dock in w.docks.items():
        if dock.isVisible() and not dock.visibleRegion().isEmpty():
            report["docks"][key] = dock_fit(dock)
    report["elided_tabs"] = elided_tabs(w)
    view = w.table.view
    row = max(1, view.verticalHeader().defaultSectionSize())
    report["table_rows"] = view.viewport().height() / row
    report["table_rows_needed"] = view.model().rowCount()
    # the camera panel's messages: inside the part of its scroll area on screen
    probs = w.camera_panel.problems
    scroll = w.camera_panel.findChild(QScrollArea)
    top = probs.mapTo(scroll.viewport(), probs.rect().topLeft()).y()
    report["messages_visible"] = top >= 0 and top + probs.height() <= scroll.viewport().height()
    if shot:
        w.grab().save(shot)
    # the 3-D dock in front (a tab of its own on a small screen): the Faces list uncut
    w.docks["view3d"].raise_()
    pump(app, 0.5)
    lst = w.faces_panel.list
    fm = lst.fontMetrics()
    room = lst.viewport().width() - 30  # the tick box and the margins
    report["faces_cut"] = [
        lst.item(i).text()
        for i in range(lst.count())
        if max(fm.horizontalAdvance(t) for t in lst.item(i).text().split("\n")) > room
    ]
    w.close()
    tmp.cleanup()
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
