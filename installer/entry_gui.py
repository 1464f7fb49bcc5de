"""Entry point of ``sv3dvision-gui``: the desktop application without a console window
(Windows and macOS shortcuts, file associations). ``sv3dvision-gui [IMAGE|PROJECT]`` is
``sv3dvision gui [IMAGE|PROJECT]``; errors before the window opens go to a message box."""

import multiprocessing
import sys

from sv3dvision.cli import main


def _message_box(text: str) -> None:
    try:
        from PySide6.QtWidgets import QApplication, QMessageBox

        app = QApplication.instance() or QApplication(sys.argv[:1])  # noqa: F841 - kept alive
        QMessageBox.critical(None, "sv3dvision", text)
    except Exception:  # noqa: BLE001 - nothing else can show it
        pass


if __name__ == "__main__":
    multiprocessing.freeze_support()
    import contextlib
    import io

    captured = io.StringIO()
    # A windowed program has no console: keep what the command would print on stderr.
    with contextlib.redirect_stderr(captured) if sys.stderr is None else contextlib.nullcontext():
        code = main(["gui", *sys.argv[1:]])
    if code and captured.getvalue().strip():
        _message_box(captured.getvalue().strip())
    sys.exit(code)
