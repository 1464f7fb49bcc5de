"""The window's references: the References dock (beside the measurement table), their
drawing on the photo, and the display unit (View ▸ Length unit, a setting).

Functions of the window rather than a mixin, called from the shell
(:func:`install_references`, while it builds the window, before the saved layout is
restored) and from the measuring docks (:func:`attach_references`, with each document).

The display unit is kept in the window's QSettings under :data:`DISPLAY_UNIT_KEY`; the
project stays in metres, and so does the report (see :mod:`sv3dvision.app.presentation`).
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QDockWidget

from ...app import presentation
from ...app.translate import translate
from ...app.units import LENGTH_UNITS

__all__ = ["install_references", "attach_references", "set_display_unit", "DISPLAY_UNIT_KEY"]

DISPLAY_UNIT_KEY = "display/length_unit"


def install_references(window: Any) -> None:
    """The References dock (empty until a document is open, tabbed with the measurement
    table) and the View ▸ Length unit menu, with the unit of the settings applied."""
    from .measuring import MeasuringMixin

    dock = QDockWidget(translate("MainWindow", "References"), window)
    dock.setObjectName("dock_references")
    placeholder = MeasuringMixin._placeholder(
        translate("MainWindow", "Open a photo or a project to enter its scale references.")
    )
    placeholder.setAutoFillBackground(True)
    dock.setWidget(placeholder)
    window.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, dock)
    if "measurements" in window.docks:
        window.tabifyDockWidget(window.docks["measurements"], dock)
        window.docks["measurements"].raise_()
    window.docks["references"] = dock
    window.references_table = None
    window.reference_overlay = None

    view = _view_menu(window)
    if view is not None:
        view.addAction(dock.toggleViewAction())
        menu = view.addMenu(translate("MainWindow", "Length &unit"))
    else:
        menu = window.menuBar().addMenu(translate("MainWindow", "Length &unit"))
    group = QActionGroup(window)
    group.setExclusive(True)
    window.unit_actions = {}
    for unit in LENGTH_UNITS:
        act = QAction(unit, window, checkable=True)
        act.setToolTip(
            translate("MainWindow", "Show lengths in {unit} (the project stays in metres)").format(
                unit=unit
            )
        )
        act.triggered.connect(lambda _on=False, u=unit: set_display_unit(window, u))
        group.addAction(act)
        menu.addAction(act)
        window.unit_actions[unit] = act
    saved = str(window.settings.value(DISPLAY_UNIT_KEY, "m") or "m")
    set_display_unit(window, saved if saved in LENGTH_UNITS else "m", save=False)


def _view_menu(window: Any) -> Any:
    for action in window.menuBar().actions():
        if action.menu() is not None and action.text().replace("&", "") in (
            "View",
            translate("MainWindow", "View"),
        ):
            return action.menu()
    return None


def set_display_unit(window: Any, unit: str, save: bool = True) -> None:
    """Show lengths in ``unit`` everywhere on screen (table, references, canvas, 3-D view,
    camera panel) and remember it in the settings. Nothing of the project changes."""
    presentation.set_display_unit(unit)
    if unit in getattr(window, "unit_actions", {}):
        window.unit_actions[unit].setChecked(True)
    if save:
        window.settings.setValue(DISPLAY_UNIT_KEY, unit)
    if window.controller is None:
        return
    if window.table is not None:
        window.table.model.refresh()
    if window.references_table is not None:
        window.references_table.refresh()
    window._refresh_solution()  # the canvas labels and the camera panel
    if window.view3d is not None:
        window.view3d.rebuild()


def attach_references(window: Any) -> None:
    """Point the References dock and the overlay at the window's controller (made with the
    first document)."""
    from ..reference_overlay import ReferenceOverlay
    from ..references_table import ReferencesTable

    c = window.controller
    window._reference_doubts = set()
    if window.references_table is not None:
        window.references_table.set_controller(c)
        window.reference_overlay.set_controller(c)
        window.references_table.refresh()
        return
    table = ReferencesTable(c, lambda: window.prompts)
    table.setAutoFillBackground(True)
    overlay = ReferenceOverlay(c)
    window.canvas.scene().addItem(overlay)
    window.canvas.annotations.label_providers.append(overlay.label_requests)
    table.rowsChanged.connect(overlay.set_rows)
    table.referenceSelected.connect(overlay.set_selected)
    table.message.connect(lambda text: window.statusBar().showMessage(text, 8000))
    table.rowsChanged.connect(lambda rows: _announce_doubts(window, rows))
    overlay.set_rows(table.model.rows)
    window.references_table, window.reference_overlay = table, overlay
    dock = window.docks["references"]
    old = dock.widget()
    dock.setWidget(table)
    if old is not None:
        old.deleteLater()


def _announce_doubts(window: Any, rows: list[Any]) -> None:
    """A reference newly doubted by a plausibility check is said in the status bar, and the
    References dock comes to the front: a scale typed wrong must not pass unseen."""
    doubts = {(row.index, text) for row in rows for text in row.warnings}
    new = doubts - getattr(window, "_reference_doubts", set())
    window._reference_doubts = doubts
    if not new:
        return
    index, text = min(new)
    a, b = rows[index].reference.points if index < len(rows) else ("?", "?")
    window.statusBar().showMessage(
        translate("MainWindow", "Check the reference {a} – {b}: {why}").format(a=a, b=b, why=text),
        15000,
    )
    window.docks["references"].raise_()
