"""The window's first layout, chosen for the size it opens at, so that nothing is cut on a
small laptop (1366 x 768) nor wasted on a large screen (1920 x 1080).

* **Wide** (at least :data:`WIDE_WIDTH` x :data:`WIDE_HEIGHT`): the camera and evidence
  panels on the left, the lines' panels on the right, the measurement table beside the 3-D
  view at the bottom.
* **Compact** (smaller): narrower side columns, and the measurements, the references and
  the 3-D view as tabs at the bottom, so that each gets the whole width (every column of
  the table, the Faces list uncut). On a 16:9 screen the photo is limited by the height
  left above the bottom docks, not by the columns: one column of six tabs was tried and
  gave the photo 36 % instead of 34 % at 1366 x 768, with every tab's title cut.
Table rows are as tall as their text in both.

A layout the user saved is restored instead (``window/state``); this only decides the first
one. :func:`fit_window_to_screen` keeps a new window inside the screen it opens on.
Functions of the window (a :class:`~.shell.MainWindow`, typed ``Any`` here: its attributes
come from its mixins) rather than a mixin: they read ``window.docks`` (any dock added there
is placed with its area's group) and ``window.view3d_split``.
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import QDockWidget, QFrame, QMainWindow, QScrollArea, QWidget

WIDE_WIDTH, WIDE_HEIGHT = 1500, 900  # below either: the compact layout
DEFAULT_SIZE = (1500, 920)
SIDE_COLUMN_PX = 380  # the width of a side column of panels (their numbers need it)
LEFT_COLUMN_PX = 340
SIDE_COLUMN_COMPACT_PX, LEFT_COLUMN_COMPACT_PX = 360, 340
BOTTOM_SHARE_WIDE = 0.27  # of the window's height, for the table and the 3-D view
BOTTOM_SHARE_COMPACT = 0.34
FACES_SHARE = 0.28  # of the 3-D dock's width, for the Faces list beside the view

# the first layout's groups (keys of window.docks); a dock not named here stays where
# it was added
LEFT = ("camera", "evidence", "constraint")
RIGHT = ("lines", "auto", "geometry")
BOTTOM = ("measurements", "references", "view3d")  # tabs on a small screen


def is_compact(width: int, height: int) -> bool:
    return width < WIDE_WIDTH or height < WIDE_HEIGHT


def fit_window_to_screen(window: QMainWindow) -> None:
    """The default size, or the screen's available area when that is smaller (a window
    larger than the screen hides its status bar and its bottom docks)."""
    screen = window.screen() or QGuiApplication.primaryScreen()
    w, h = DEFAULT_SIZE
    if screen is None:
        window.resize(w, h)
        return
    area = screen.availableGeometry()
    window.resize(min(w, area.width()), min(h, area.height()))


def _tab(window: Any, keys: tuple[str, ...], area: Qt.DockWidgetArea) -> list[QDockWidget]:
    docks = [window.docks[k] for k in keys if k in window.docks]
    for dock in docks:
        # taken out and put back: tabifying a dock already in a tab group leaves it there
        window.removeDockWidget(dock)
        window.addDockWidget(area, dock)
        dock.show()
    for dock in docks[1:]:
        window.tabifyDockWidget(docks[0], dock)  # all in the first one's tab group
    return docks


def first_layout(window: Any) -> str:
    """Arrange the docks for the window's size now; returns "compact" or "wide"."""
    width, height = window.width(), window.height()
    docks = window.docks
    compact = is_compact(width, height)
    if compact:
        # the photo is limited by the height left above the bottom docks, so narrower side
        # columns would not enlarge it; the bottom docks share the width as tabs instead
        bottom = _tab(window, BOTTOM, Qt.DockWidgetArea.BottomDockWidgetArea)
        window.resizeDocks(
            bottom[:1], [max(200, int(BOTTOM_SHARE_COMPACT * height))], Qt.Orientation.Vertical
        )
        left, right = LEFT_COLUMN_COMPACT_PX, SIDE_COLUMN_COMPACT_PX
        split_width = width
    else:
        # the table's numbers need the width more than the 3-D view does
        half = max(300, width // 2)
        window.resizeDocks(
            [docks["measurements"], docks["view3d"]], [half, half], Qt.Orientation.Horizontal
        )
        window.resizeDocks(
            [docks["measurements"]], [int(BOTTOM_SHARE_WIDE * height)], Qt.Orientation.Vertical
        )
        left, right = LEFT_COLUMN_PX, SIDE_COLUMN_PX
        split_width = half
    window.resizeDocks([docks["camera"], docks["lines"]], [left, right], Qt.Orientation.Horizontal)
    docks["lines"].raise_()
    docks["camera"].raise_()
    docks["measurements"].raise_()
    compact_rows(window)
    kind = "compact" if compact else "wide"
    faces = max(230, int(FACES_SHARE * split_width))
    window.view3d_split.setSizes([max(200, split_width - faces), faces])
    return kind


def compact_rows(window: Any) -> None:
    """Table rows as tall as a line of text (the style's default is ~30 px: 3.5 rows at
    768 px); applied again when the table is made with the first document."""
    table = getattr(window, "table", None)
    view = getattr(table, "view", None)
    if view is not None:
        view.verticalHeader().setDefaultSectionSize(view.fontMetrics().height() + 8)


def scrolled(widget: QWidget) -> QScrollArea:
    """``widget`` in a vertical scroll area as wide as the dock (a panel taller than the
    column of a small screen scrolls rather than pushing the window past the screen)."""
    area = QScrollArea()
    area.setWidgetResizable(True)
    area.setFrameShape(QFrame.Shape.NoFrame)
    area.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    area.setWidget(widget)
    return area
