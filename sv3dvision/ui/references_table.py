"""The references table: every scale reference with its points, length, σ, source and, once
solved, the length the solution computes for it, its residual and the plausibility checks of
:mod:`sv3dvision.app.reference_checks`.

Integration API
---------------
``table = ReferencesTable(controller, prompts)`` is a QWidget (put it in a QDockWidget); it
follows the controller by itself. Length, σ and source are edited in place (double-click;
a length is read by :func:`sv3dvision.app.units.parse_length`, ``.`` or ``,``, a unit
suffix, else the display unit); *Edit…* opens the reference dialog, *Delete* (or the Delete
key) removes the selected reference. Each change is one undoable command through the
controller. Signals: ``referenceSelected(int)`` (-1: none), ``rowsChanged(list)`` (the
:class:`~sv3dvision.app.reference_checks.ReferenceRow` list, for the canvas overlay),
``message(str)`` (an edit refused, for the status bar).

Lengths are shown in the display unit (:func:`sv3dvision.app.presentation.shown_texts`).
"""

from __future__ import annotations

import dataclasses
from typing import Any

from PySide6.QtCore import QAbstractTableModel, QEvent, QModelIndex, QObject, Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from ..app.presentation import UNKNOWN, display_unit, shown_texts, to_display
from ..app.reference_checks import ReferenceRow, reference_rows
from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..app.units import UnitsError, parse_length
from ..model import commands
from ..model.commands import ModelError
from ..model.controller import Change, Controller

__all__ = ["ReferencesTable", "ReferencesModel", "COLUMNS", "COL"]

# (key, header, tooltip), translated at display time in the context "ReferencesTable"
COLUMNS = (
    (
        "points",
        QT_TRANSLATE_NOOP("ReferencesTable", "Between"),
        QT_TRANSLATE_NOOP("ReferencesTable", "The two points of the known distance"),
    ),
    (
        "length",
        QT_TRANSLATE_NOOP("ReferencesTable", "Length"),
        QT_TRANSLATE_NOOP(
            "ReferencesTable", "The known length (double-click to edit; 0.914, 0,914 or 91.4 cm)"
        ),
    ),
    (
        "sigma",
        QT_TRANSLATE_NOOP("ReferencesTable", "σ"),
        QT_TRANSLATE_NOOP("ReferencesTable", "Standard deviation of the length (double-click)"),
    ),
    ("unit", QT_TRANSLATE_NOOP("ReferencesTable", "Unit"), ""),
    (
        "source",
        QT_TRANSLATE_NOOP("ReferencesTable", "Source"),
        QT_TRANSLATE_NOOP("ReferencesTable", "Where the length comes from (double-click)"),
    ),
    (
        "computed",
        QT_TRANSLATE_NOOP("ReferencesTable", "Computed"),
        QT_TRANSLATE_NOOP("ReferencesTable", "The length between the two points in the solution"),
    ),
    (
        "residual",
        QT_TRANSLATE_NOOP("ReferencesTable", "Residual"),
        QT_TRANSLATE_NOOP(
            "ReferencesTable",
            "Computed − given: how far the solution is from this reference (0 with one "
            "reference, which fixes the scale)",
        ),
    ),
    (
        "check",
        QT_TRANSLATE_NOOP("ReferencesTable", "Check"),
        QT_TRANSLATE_NOOP(
            "ReferencesTable",
            "Plausibility: 1 mm – 1 km, the scale of the other references, the camera height",
        ),
    ),
)
KEYS = tuple(c[0] for c in COLUMNS)
COL = {k: i for i, k in enumerate(KEYS)}
EDITABLE = {"length", "sigma", "source"}
_WARN_BRUSH = QBrush(QColor("#b35c00"))
_RIGHT = int((Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter).value)


def _t(text: str) -> str:
    return translate("ReferencesTable", text)


class ReferencesModel(QAbstractTableModel):
    """The references of one controller as table rows (:class:`ReferenceRow`)."""

    rowsChanged = Signal(list)
    message = Signal(str)

    def __init__(self, controller: Controller, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.controller = controller
        self.rows: list[ReferenceRow] = []
        self._unsubscribe = controller.subscribe(self._on_change)
        self.refresh()

    def _on_change(self, controller: Controller, change: Change) -> None:
        if change.kind != "clean":
            self.refresh()

    def set_controller(self, controller: Controller) -> None:
        self._unsubscribe()
        self.controller = controller
        self._unsubscribe = controller.subscribe(self._on_change)
        self.refresh()

    def detach(self) -> None:
        self._unsubscribe()

    def refresh(self) -> None:
        """Rebuild the rows from the project and the latest solution (also after a change
        of the display unit)."""
        c = self.controller
        self.beginResetModel()
        self.rows = reference_rows(c.project, c.solution)
        self.endResetModel()
        self.rowsChanged.emit(self.rows)

    # --- Qt model ------------------------------------------------------------------------
    def rowCount(self, parent: Any = QModelIndex()) -> int:  # noqa: B008 - Qt's signature
        return 0 if parent.isValid() else len(self.rows)

    def columnCount(self, parent: Any = QModelIndex()) -> int:  # noqa: B008
        return 0 if parent.isValid() else len(COLUMNS)

    def headerData(
        self, section: int, orientation: Any, role: Any = Qt.ItemDataRole.DisplayRole
    ) -> Any:
        if orientation != Qt.Orientation.Horizontal or not 0 <= section < len(COLUMNS):
            return None
        if role == Qt.ItemDataRole.DisplayRole:
            return _t(COLUMNS[section][1])
        if role == Qt.ItemDataRole.ToolTipRole and COLUMNS[section][2]:
            return _t(COLUMNS[section][2])
        return None

    def flags(self, index: Any) -> Any:
        f = Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable
        if KEYS[index.column()] in EDITABLE:
            f |= Qt.ItemFlag.ItemIsEditable
        return f

    def text(self, row: ReferenceRow, key: str) -> str:
        """What the cell shows (lengths in the display unit, σ to two significant digits
        and the length at the same decimal)."""
        r = row.reference
        if key == "points":
            return f"{r.points[0]} – {r.points[1]}"
        if key in ("length", "sigma"):
            if not r.sigma:  # exact: the length as typed, every digit
                v = to_display(r.length, None, "m")[0]
                return f"{v:.10g}" if key == "length" else "0"
            return shown_texts(r.length, r.sigma, "m")[0 if key == "length" else 1]
        if key == "unit":
            return display_unit()
        if key == "source":
            return r.source
        sigma = r.sigma or None
        if key == "computed":
            return UNKNOWN if row.computed is None else shown_texts(row.computed, sigma, "m")[0]
        if key == "residual":
            if row.residual is None:
                return UNKNOWN
            return shown_texts(row.residual, sigma, "m", signed=True)[0]
        if key == "check":
            if not row.warnings:
                return translate("ReferencesTable", "OK") if row.computed is not None else ""
            return "⚠ " + row.warnings[0]
        return ""

    def data(self, index: Any, role: Any = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid() or not 0 <= index.row() < len(self.rows):
            return None
        row, key = self.rows[index.row()], KEYS[index.column()]
        if role == Qt.ItemDataRole.DisplayRole:
            return self.text(row, key)
        if role == Qt.ItemDataRole.EditRole:
            if key == "source":
                return row.reference.source
            if key == "length":
                return f"{to_display(row.reference.length, None, 'm')[0]:.10g}"
            if key == "sigma":
                return f"{to_display(row.reference.sigma, None, 'm')[0]:.10g}"
            return None
        if role == Qt.ItemDataRole.ToolTipRole:
            if key == "check" and row.warnings:
                return "\n".join(row.warnings)
            if key == "source" and not row.reference.source:
                return translate(
                    "ReferencesTable", "Not stated: double-click to say where the length comes from"
                )
            return None
        if role == Qt.ItemDataRole.ForegroundRole and row.warnings and key in ("check", "length"):
            return _WARN_BRUSH
        if role == Qt.ItemDataRole.TextAlignmentRole and key in (
            "length",
            "sigma",
            "computed",
            "residual",
        ):
            return _RIGHT
        return None

    def setData(self, index: Any, value: Any, role: Any = Qt.ItemDataRole.EditRole) -> bool:
        if role != Qt.ItemDataRole.EditRole or not index.isValid():
            return False
        row, key = self.rows[index.row()], KEYS[index.column()]
        return self.edit(row.index, key, str(value))

    def edit(self, index: int, key: str, text: str) -> bool:
        """Change the length, σ or source of reference ``index`` from the text typed (a
        length in the display unit unless a unit is typed); one undoable command. A text
        that is not a length is refused with the reason (``message``)."""
        ref = self.controller.project.references[index]
        try:
            if key == "length":
                new = dataclasses.replace(ref, length=parse_length(text, display_unit()).metres)
            elif key == "sigma":
                metres = parse_length(text, display_unit(), allow_zero=True).metres
                new = dataclasses.replace(ref, sigma=metres)
            elif key == "source":
                new = dataclasses.replace(ref, source=text.strip()[:500])
            else:
                return False
        except UnitsError as e:
            self.message.emit(translate("ReferencesTable", "Not changed: {why}").format(why=str(e)))
            return False
        if new == ref:
            return False
        try:
            self.controller.apply(commands.set_reference(index, new))
        except ModelError as e:
            self.message.emit(translate("ReferencesTable", "Not changed: {why}").format(why=str(e)))
            return False
        return True


class ReferencesTable(QWidget):
    """The references dock's widget: the table, *Edit…* and *Delete* (see the module doc).
    ``prompts``: a :class:`~sv3dvision.ui.prompts.Prompts`, or a callable giving the current
    one (the window's can be replaced), for *Edit…*."""

    referenceSelected = Signal(int)
    rowsChanged = Signal(list)
    message = Signal(str)

    def __init__(
        self, controller: Controller, prompts: Any = None, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.prompts = prompts
        self.model = ReferencesModel(controller, self)
        self.view = QTableView(self)
        self.view.setModel(self.model)
        self.view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.view.setEditTriggers(
            QAbstractItemView.EditTrigger.DoubleClicked
            | QAbstractItemView.EditTrigger.EditKeyPressed
        )
        self.view.verticalHeader().hide()
        header = self.view.horizontalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        header.setStretchLastSection(True)
        self.hint = QLabel(
            translate(
                "ReferencesTable",
                "No reference yet: the Reference tool (R) gives the photo its scale.",
            ),
            self,
        )
        self.hint.setStyleSheet("color: #888;")
        self.edit_button = QPushButton(translate("ReferencesTable", "Edit…"), self)
        self.delete_button = QPushButton(translate("ReferencesTable", "Delete"), self)
        self.edit_button.clicked.connect(self.edit_selected)
        self.delete_button.clicked.connect(self.delete_selected)
        buttons = QHBoxLayout()
        buttons.addWidget(self.hint, 1)
        buttons.addWidget(self.edit_button)
        buttons.addWidget(self.delete_button)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(self.view, 1)
        lay.addLayout(buttons)
        # Delete / Backspace on the table (an event filter: the window's own shortcuts,
        # e.g. the measuring tools', must not take the key from the table)
        self.view.installEventFilter(self)
        self.view.selectionModel().selectionChanged.connect(self._selection_changed)
        self._keep = -1  # the selection, kept across the resets of each solve
        self.model.modelAboutToBeReset.connect(self._about_to_reset)
        self.model.modelReset.connect(self._reset)
        self.model.rowsChanged.connect(self.rowsChanged)
        self.model.message.connect(self.message)
        self._reset()

    def eventFilter(self, obj: Any, event: Any) -> bool:
        if (
            obj is self.view
            and event.type() in (QEvent.Type.ShortcutOverride, QEvent.Type.KeyPress)
            and event.key() in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace)
            and self.view.state() != QAbstractItemView.State.EditingState
        ):
            # the override is accepted so that a window-wide Delete shortcut (the line
            # inspector's) does not take the key from the table that has the focus
            event.accept()
            if event.type() == QEvent.Type.KeyPress:
                self.delete_selected()
            return True
        return super().eventFilter(obj, event)

    @property
    def controller(self) -> Controller:
        return self.model.controller

    def set_controller(self, controller: Controller) -> None:
        self.model.set_controller(controller)
        self.view.selectionModel().selectionChanged.connect(self._selection_changed)

    def refresh(self) -> None:
        self.model.refresh()

    def selected(self) -> int:
        """The index of the selected reference, or -1."""
        rows = self.view.selectionModel().selectedRows()
        return rows[0].row() if rows else -1

    def select(self, index: int) -> None:
        if 0 <= index < self.model.rowCount():
            self.view.selectRow(index)
        else:
            self.view.clearSelection()

    def _about_to_reset(self) -> None:
        self._keep = self.selected()

    def _reset(self) -> None:
        n = self.model.rowCount()
        self.hint.setVisible(n == 0)
        if 0 <= self._keep < n:
            self.view.selectRow(self._keep)
        self._keep = -1
        self._enable()

    def _enable(self) -> None:
        has = self.selected() >= 0
        self.edit_button.setEnabled(has and self.prompts is not None)
        self.delete_button.setEnabled(has)

    def _selection_changed(self, *_args: object) -> None:
        self._enable()
        self.referenceSelected.emit(self.selected())

    def delete_selected(self) -> bool:
        """Remove the selected reference (one undoable command)."""
        i = self.selected()
        if i < 0:
            return False
        try:
            self.controller.apply(commands.remove_reference(i))
        except ModelError as e:
            self.message.emit(translate("ReferencesTable", "Not changed: {why}").format(why=str(e)))
            return False
        self.referenceSelected.emit(-1)
        return True

    def edit_selected(self) -> bool:
        """Open the reference dialog on the selected reference; OK changes it (one step)."""
        i = self.selected()
        prompts = self.prompts() if callable(self.prompts) else self.prompts
        if i < 0 or prompts is None:
            return False
        project = self.controller.project
        ref = project.references[i]
        new = prompts.reference(list(project.points), ref.points[0], ref.points[1], ref)
        if new is None or new == ref:
            return False
        try:
            self.controller.apply(commands.set_reference(i, new))
        except ModelError as e:
            self.message.emit(translate("ReferencesTable", "Not changed: {why}").format(why=str(e)))
            return False
        self.select(i)
        return True
