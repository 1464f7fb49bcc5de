"""Run by tests/hardening/test_gui_hostile_files.py in a child process: one real main window
(offscreen) opens each hostile file through its own open path (``MainWindow.open_path``,
what File > Open and the command line's ``sv3dvision FILE`` call) and reports, one JSON line
per file as soon as it is done (so a crash names the file that caused it):
``{"name", "opened", "errors", "visible", "has_document", "seconds"}``; then it opens the
sample to show that the window is still usable (``{"name": "<sample>", ...}``). The sample
is opened first too, so that each file is opened from a window with a document.

Usage: python -m tests.hardening.gui_child MANIFEST.json
(MANIFEST: ``{"settings": INI, "sample": PATH, "files": [PATH, ...]}``; a path that is not
valid UTF-8 is given as a list of its bytes.)
"""

from __future__ import annotations

import json
import os
import sys
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def _path(entry: str | list[int]) -> str | bytes:
    return bytes(entry) if isinstance(entry, list) else entry


def main(manifest_path: str) -> None:
    from PySide6.QtCore import QCoreApplication, QSettings

    from sv3dvision.ui.app import create_app
    from sv3dvision.ui.prompts import ScriptedPrompts
    from sv3dvision.ui.window import MainWindow

    with open(manifest_path, encoding="utf-8") as f:
        manifest = json.load(f)
    create_app()
    settings = QSettings(manifest["settings"], QSettings.IniFormat)
    w = MainWindow(settings, prompts=ScriptedPrompts(), auto_extract_on_open=False)
    w.resize(1366, 768)
    w.show()
    QCoreApplication.processEvents()

    def attempt(name: str, path: str | bytes) -> None:
        before = len(w.prompts.errors)
        t0 = time.perf_counter()
        opened = bool(w.open_path(os.fsdecode(path)))
        QCoreApplication.processEvents()
        if opened:  # a solve of what opened runs in the background: let it end or fail
            w.solver.wait_idle(30.0)
            QCoreApplication.processEvents()
        report = {
            "name": name,
            "opened": opened,
            "errors": w.prompts.errors[before:],
            "visible": w.isVisible(),
            "has_document": w.controller is not None,
            "seconds": round(time.perf_counter() - t0, 3),
        }
        print(json.dumps(report), flush=True)
        w.prompts = ScriptedPrompts(unsaved_changes="discard")

    # a document open first: a hostile file opened from a running window (the lone
    # surrogate aborted the application then too) must leave it as it was
    attempt("<sample first>", manifest["sample"])
    for entry in manifest["files"]:
        path = _path(entry)
        attempt(os.path.basename(os.fsdecode(path)), path)
    attempt("<sample>", manifest["sample"])
    w.prompts = ScriptedPrompts(unsaved_changes="discard")
    w.close()
    QCoreApplication.processEvents()
    print(json.dumps({"name": "<closed>"}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
