"""GUI tests run headless: Qt's offscreen platform, chosen before Qt is imported."""

import os

os.environ["QT_QPA_PLATFORM"] = "offscreen"

import shutil  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"


@pytest.fixture
def sample(tmp_path) -> Path:
    """A copy of the bundled sample project and its photo (saving never touches the repo)."""
    for name in ("room.jpg", "room.project.json"):
        shutil.copy(SAMPLES / name, tmp_path / name)
    return tmp_path / "room.project.json"


@pytest.fixture
def settings(tmp_path):
    from PySide6.QtCore import QSettings

    return QSettings(str(tmp_path / "settings.ini"), QSettings.IniFormat)


@pytest.fixture
def make_window(qtbot, settings):
    """Windows made by the test; at the end each is closed and must leave no thread running
    and no top-level widget behind."""
    from PySide6.QtCore import QCoreApplication, QEvent
    from PySide6.QtWidgets import QApplication

    from sv3dvision.ui.app import create_app
    from sv3dvision.ui.prompts import ScriptedPrompts
    from sv3dvision.ui.window import MainWindow

    create_app()
    made = []

    def make(**kwargs):
        """A shown window; its questions are answered by a ScriptedPrompts (``w.prompts``),
        which declines each one unless the test says otherwise."""
        kwargs.setdefault("auto_extract_on_open", False)
        kwargs.setdefault("prompts", ScriptedPrompts())
        w = MainWindow(settings, **kwargs)
        w.resize(1400, 900)
        w.show()
        made.append(w)
        return w

    yield make
    import shiboken6

    threads = []
    for w in made:
        w.prompts = ScriptedPrompts(unsaved_changes="discard")
        threads.append(w.solver._thread)
        threads += list(w.extractor._threads)
        w.close()
    QCoreApplication.processEvents()
    # check the threads while their C++ objects surely exist: touching a QThread wrapper
    # after deleteLater() has run can crash the interpreter instead of raising
    for t in threads:
        if shiboken6.isValid(t):
            assert not t.isRunning(), "a worker thread was left running"
    for w in made:
        if shiboken6.isValid(w):
            w.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.DeferredDelete)
    QCoreApplication.processEvents()
    left = [w for w in QApplication.topLevelWidgets() if w.isVisible()]
    assert not left, f"widgets left open: {left}"


def settle(window, timeout_s: float = 30.0) -> None:
    """Wait for the automatic extraction and the background solve to finish."""
    assert window.extractor.wait(timeout_s)
    assert window.solver.wait_idle(timeout_s)


@pytest.fixture(autouse=True)
def _collect_qt_garbage():
    """After each test, run Qt's deferred deletes and Python's collector while the
    application is alive, so objects of one test are not finalised in the middle of another
    (a wrapper finalised late can touch a C++ object that is gone)."""
    yield
    import gc

    from PySide6.QtCore import QCoreApplication, QEvent

    if QCoreApplication.instance() is not None:
        QCoreApplication.sendPostedEvents(None, QEvent.DeferredDelete)
        QCoreApplication.processEvents()
    gc.collect()
