"""The main window, cut by concern (see :mod:`.shell`); :class:`MainWindow` is the window."""

from .shell import APP_NAME, MainWindow

__all__ = ["APP_NAME", "MainWindow"]
