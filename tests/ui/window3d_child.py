"""Run by tests/ui/test_view3d_startup.py in a child process with a real (Xvfb) X display:
the main window with its QtInteractor 3-D view opens the sample, and the scenes built are
counted (``scene3d.build_scene`` calls) at start-up and after one edit; prints a JSON report
on the last line.

Usage: python window3d_child.py PROJECT SETTINGS.ini
"""

from __future__ import annotations

import json
import sys

from PySide6.QtCore import QSettings
from PySide6.QtTest import QTest

from sv3dvision.model import commands
from sv3dvision.ui import scene3d
from sv3dvision.ui.app import create_app
from sv3dvision.ui.prompts import ScriptedPrompts
from sv3dvision.ui.window import MainWindow

BUILDS: list[int] = []
_real = scene3d.build_scene


def _counting(*args, **kwargs):
    BUILDS.append(1)
    return _real(*args, **kwargs)


scene3d.build_scene = _counting  # the view calls it through the module


def _settle(w, ms: int = 2000) -> None:
    """Until the solve, the faces and the 3-D view have followed, then ``ms`` more (a
    late timer would build again)."""
    assert w.solver.wait_idle(120.0)
    for _ in range(600):
        if not w.redraw_pending():
            break
        QTest.qWait(20)
    QTest.qWait(ms)


def main(project: str, settings: str) -> None:
    create_app()
    w = MainWindow(
        QSettings(settings, QSettings.IniFormat),
        prompts=ScriptedPrompts(),
        auto_extract_on_open=False,
    )
    w.resize(1366, 768)
    w.show()
    QTest.qWaitForWindowExposed(w)
    assert w.open_path(project)
    _settle(w)
    out: dict = {"has_view": w.view3d is not None}  # made with the first document
    out["startup_builds"] = len(BUILDS)
    out["view_builds"] = w.view3d.builds if w.view3d is not None else None
    out["items"] = len(w.view3d.items) if w.view3d is not None else 0
    out["faces_shown"] = any(n.startswith("face:") for n, _, _ in w.view3d.items)
    name, p = next(iter(w.controller.project.points.items()))
    w.controller.apply(commands.move_point(name, (p.xy[0] + 3.0, p.xy[1])))
    _settle(w)
    out["builds_after_edit"] = len(BUILDS) - out["startup_builds"]
    w.prompts = ScriptedPrompts(unsaved_changes="discard")
    w.close()
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
