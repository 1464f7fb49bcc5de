"""Application setup and the entry point of ``sv3dvision gui``."""

from __future__ import annotations

import gc
import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QEventLoop, QSettings
from PySide6.QtGui import QColor, QPalette, QPixmapCache
from PySide6.QtWidgets import QApplication

from .prompts import ScriptedPrompts
from .window import MainWindow


def dark_palette() -> QPalette:
    """A neutral dark palette: a photo is judged best on grey, not on white."""
    p = QPalette()
    base, window, text = QColor(37, 37, 40), QColor(50, 50, 54), QColor(222, 222, 222)
    for role, color in (
        (QPalette.Window, window),
        (QPalette.WindowText, text),
        (QPalette.Base, base),
        (QPalette.AlternateBase, QColor(44, 44, 48)),
        (QPalette.Text, text),
        (QPalette.Button, window),
        (QPalette.ButtonText, text),
        (QPalette.ToolTipBase, QColor(60, 60, 64)),
        (QPalette.ToolTipText, text),
        (QPalette.Highlight, QColor(60, 110, 180)),
        (QPalette.HighlightedText, QColor(255, 255, 255)),
        (QPalette.PlaceholderText, QColor(140, 140, 140)),
    ):
        p.setColor(role, color)
    for role in (QPalette.WindowText, QPalette.Text, QPalette.ButtonText):
        p.setColor(QPalette.Disabled, role, QColor(120, 120, 120))
    return p


def create_app(argv: list[str] | None = None) -> QApplication:
    app = QApplication.instance()
    if app is None:
        app = QApplication(argv if argv is not None else sys.argv[:1])
    app.setApplicationName("sv3dvision")
    app.setOrganizationName("sv3dvision")
    app.setStyle("Fusion")
    app.setPalette(dark_palette())
    # the canvas caches each segment layer as a viewport-sized pixmap (4 x ~8 MB at 2K)
    QPixmapCache.setCacheLimit(max(QPixmapCache.cacheLimit(), 128 * 1024))
    # The ~10^5 objects of the imported libraries never die; moving them out of the
    # collector's generations keeps full collections (which stall a drag by 30-60 ms with
    # them) short. Objects created later are collected as usual.
    gc.collect()
    gc.freeze()
    return app


def settle(window: MainWindow, timeout_s: float = 120.0) -> None:
    """Process events until the automatic extraction and the solver are done."""
    end = time.perf_counter() + timeout_s
    while time.perf_counter() < end:
        window.extractor.wait(max(0.0, end - time.perf_counter()))
        window.solver.wait_idle(max(0.0, end - time.perf_counter()))
        QCoreApplication.processEvents(QEventLoop.AllEvents, 50)
        if not window.extractor.running and not window.solver.busy:
            break


def main(
    path: str | None = None,
    *,
    screenshot: str | None = None,
    size: tuple[int, int] = (1600, 1000),
    show: str | None = None,
    geometry: bool = False,
    select: str | None = None,
    lang: str | None = None,
) -> int:
    """Run the window. With ``screenshot``: open ``path``, lay out, render, save a PNG of the
    whole window and exit (0 when written). A fresh default layout is used then, so the
    picture does not depend on the user's saved settings. ``lang``: ``--lang`` (else the
    language setting, else the system's; :mod:`.i18n`)."""
    app = create_app()
    from . import i18n

    i18n.install(i18n.choose_language(lang, None if screenshot else QSettings()))
    if screenshot:
        tmp = tempfile.TemporaryDirectory()
        settings = QSettings(str(Path(tmp.name) / "settings.ini"), QSettings.IniFormat)
    else:
        settings = None
    prompts = None
    if screenshot:
        # a screenshot asks nothing: it never saves, never looks for a photo, and each
        # error is one line on stderr
        prompts = ScriptedPrompts(
            unsaved_changes="discard",
            error=lambda message: print(f"sv3dvision gui: error: {message}", file=sys.stderr),
        )
    window = MainWindow(settings, prompts=prompts)
    if screenshot:
        window.resize(*size)
    window.show()
    recovered = 0 if screenshot else window.guard.offer_recovery()
    if path and not recovered:
        window.open_path(path)
    if not screenshot:
        return app.exec()
    settle(window)
    if show in window.docks:  # the names `gui --show` offers (cli.gui.DOCKS)
        window.docks[show].show()
        window.docks[show].raise_()
    if geometry:
        window.act_geometry.setChecked(True)
    if select and window.controller is not None:
        axis, _, index = select.partition(":")
        window.select([(axis, int(index or 0))])
    for _ in range(5):
        app.processEvents(QEventLoop.AllEvents, 50)
    # the faces follow the solve on a timer, and the 3-D view rebuilds on its own: wait for both
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline and window.redraw_pending():
        app.processEvents(QEventLoop.AllEvents, 50)
    if not geometry:
        window.canvas.fit()
    app.processEvents()
    ok = window.grab().save(screenshot) and not prompts.errors
    window.close()
    if screenshot:
        tmp.cleanup()
    return 0 if ok else 2
