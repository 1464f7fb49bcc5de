"""The main window lives in :mod:`sv3dvision.ui.window` (a shell and one module per concern);
this name is kept for the imports that use it."""

from .window import APP_NAME, MainWindow

__all__ = ["APP_NAME", "MainWindow"]
