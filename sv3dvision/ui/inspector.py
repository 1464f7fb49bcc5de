"""The vanishing-line inspector: lines grouped by direction, with each line's residual.

A tree model (groups X, Y, Z and "Outliers", a row per line) over the lines the window
shows; 2000+ lines cost nothing until scrolled into view. Residuals come from the latest
solution: the geometric distance (px) of the line to its direction's vanishing point, and
whether the robust fit rejected it. Lines marked as outliers are not in the solve.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import (
    QAbstractItemModel,
    QItemSelection,
    QItemSelectionModel,
    QModelIndex,
    Qt,
    Signal,
)
from PySide6.QtGui import QBrush, QColor, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QToolButton,
    QTreeView,
    QVBoxLayout,
    QWidget,
)

from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..core import AXES
from .canvas import OUTLIER
from .formatting import UNKNOWN, fixed
from .overlays import AXIS_COLORS, OUTLIER_COLOR

GROUPS = (*AXES, OUTLIER)
COLUMNS = (  # shown as translate("LineInspector", column)
    QT_TRANSLATE_NOOP("LineInspector", "Line"),
    QT_TRANSLATE_NOOP("LineInspector", "Length px"),
    QT_TRANSLATE_NOOP("LineInspector", "Residual px"),
    QT_TRANSLATE_NOOP("LineInspector", "Status"),
)


def _same(a, b) -> bool:
    if a is None or b is None:
        return a is b
    return a.shape == b.shape and bool(np.array_equal(a, b))


class LineTreeModel(QAbstractItemModel):
    """Two levels: a group per direction (internal id 0), a row per line (id = group + 1).

    display_changed : many line rows changed at once; the view should repaint.
    """

    display_changed = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.lines = {g: np.zeros((0, 4)) for g in GROUPS}
        self.residuals: dict[str, np.ndarray | None] = {a: None for a in AXES}
        self.rejected: dict[str, np.ndarray | None] = {a: None for a in AXES}

    def set_lines(self, lines: dict[str, np.ndarray]) -> None:
        new = {g: np.asarray(lines.get(g, ()), float).reshape(-1, 4) for g in GROUPS}
        if any(len(new[g]) != len(self.lines[g]) for g in GROUPS):
            self.beginResetModel()
            self.lines = new
            self.endResetModel()
            return
        old, self.lines = self.lines, new
        # same rows (a drag): tell the view about the rows that changed, not all 2000
        for gi, g in enumerate(GROUPS):
            changed = np.flatnonzero(np.any(old[g] != new[g], axis=1)) if len(new[g]) else ()
            parent = self.index(gi, 0)
            for r in changed[:20]:
                self.dataChanged.emit(self.index(int(r), 1, parent), self.index(int(r), 1, parent))
            if len(changed) > 20:
                self.display_changed.emit()

    def set_residuals(self, residuals: dict, rejected: dict) -> None:
        """Per axis (N,) arrays matching the lines, or None when not known for these lines."""
        changed = False
        for a in AXES:
            n = len(self.lines[a])
            r, j = residuals.get(a), rejected.get(a)
            ok = r is not None and len(r) == n and j is not None and len(j) == n
            r = np.asarray(r, float) if ok else None
            j = np.asarray(j, bool) if ok else None
            if not (_same(r, self.residuals[a]) and _same(j, self.rejected[a])):
                self.residuals[a], self.rejected[a] = r, j
                changed = True
        if changed:
            # group rows via dataChanged; the line rows are many: the view repaints the
            # visible ones (it keeps no copy of the data), instead of a signal per row
            self.dataChanged.emit(self.index(0, 0), self.index(len(GROUPS) - 1, len(COLUMNS) - 1))
            self.display_changed.emit()

    # --- QAbstractItemModel --------------------------------------------------------------
    def index(self, row: int, column: int, parent=QModelIndex()) -> QModelIndex:
        if not parent.isValid():
            return self.createIndex(row, column, 0) if 0 <= row < len(GROUPS) else QModelIndex()
        if parent.internalId() != 0:
            return QModelIndex()
        g = parent.row()
        if not 0 <= row < len(self.lines[GROUPS[g]]):
            return QModelIndex()
        return self.createIndex(row, column, g + 1)

    def parent(self, index: QModelIndex) -> QModelIndex:
        if not index.isValid() or index.internalId() == 0:
            return QModelIndex()
        return self.createIndex(index.internalId() - 1, 0, 0)

    def rowCount(self, parent=QModelIndex()) -> int:
        if not parent.isValid():
            return len(GROUPS)
        if parent.internalId() != 0 or parent.column() != 0:
            return 0
        return len(self.lines[GROUPS[parent.row()]])

    def columnCount(self, parent=QModelIndex()) -> int:
        return len(COLUMNS)

    def headerData(self, section, orientation, role=Qt.DisplayRole):
        if orientation == Qt.Horizontal and role == Qt.DisplayRole:
            return translate("LineInspector", COLUMNS[section])
        return None

    def flags(self, index):
        if not index.isValid():
            return Qt.NoItemFlags
        return Qt.ItemIsEnabled | Qt.ItemIsSelectable

    def ref(self, index: QModelIndex) -> tuple[str, int] | None:
        """(group, row) of a line index; None for a group row."""
        if not index.isValid() or index.internalId() == 0:
            return None
        return GROUPS[index.internalId() - 1], index.row()

    def line_index(self, group: str, row: int, column: int = 0) -> QModelIndex:
        return self.index(row, column, self.index(GROUPS.index(group), 0))

    def _group_data(self, g: str, column: int, role: int):
        n = len(self.lines[g])
        if role == Qt.DisplayRole:
            if column != 0:
                return None  # the group row spans the columns
            name = (
                translate("LineInspector", "Outliers (not in the solve)")
                if g == OUTLIER
                else translate("LineInspector", "Direction {axis}").format(axis=g)
            )
            text = translate("LineInspector", "{name} — %n line(s)", None, n).format(name=name)
            if g in AXES and self.residuals[g] is not None and n:
                used = ~self.rejected[g]
                r = self.residuals[g][used]
                k = int((~used).sum())
                if len(r):
                    text = translate("LineInspector", "{text}, RMS {rms} px").format(
                        text=text, rms=fixed(np.sqrt(np.mean(r**2)), 2)
                    )
                text = (
                    translate("LineInspector", "{text}, %n rejected by the fit", None, k)
                    if k
                    else translate("LineInspector", "{text}, all used")
                ).format(text=text)
            return text
        if role == Qt.ForegroundRole and column == 0:
            return QBrush(AXIS_COLORS.get(g, OUTLIER_COLOR))
        return None

    def data(self, index: QModelIndex, role=Qt.DisplayRole):
        if not index.isValid():
            return None
        column = index.column()
        if index.internalId() == 0:
            return self._group_data(GROUPS[index.row()], column, role)
        g, i = GROUPS[index.internalId() - 1], index.row()
        if role == Qt.DisplayRole:
            if column == 0:
                return f"{g if g != OUTLIER else 'o'}{i + 1}"
            if column == 1:
                s = self.lines[g][i]
                return fixed(np.hypot(s[2] - s[0], s[3] - s[1]), 1)
            if g == OUTLIER:
                return translate("LineInspector", "outlier") if column == 3 else None
            r, j = self.residuals[g], self.rejected[g]
            if column == 2:
                return (
                    UNKNOWN if r is None or not np.isfinite(r[i]) else fixed(r[i], 2, signed=True)
                )
            if column == 3:
                if j is None:
                    return UNKNOWN
                return (
                    translate("LineInspector", "rejected")
                    if j[i]
                    else translate("LineInspector", "used")
                )
        if role == Qt.ToolTipRole and g in AXES:
            r, j = self.residuals[g], self.rejected[g]
            if r is not None and j is not None:
                return (
                    translate(
                        "LineInspector",
                        "{line}: {d} px from the vanishing point of {axis}; "
                        "rejected by the robust fit (not used)",
                    )
                    if j[i]
                    else translate(
                        "LineInspector",
                        "{line}: {d} px from the vanishing point of {axis}; used in the fit",
                    )
                ).format(line=f"{g}{i + 1}", d=fixed(abs(r[i]), 2), axis=g)
        if role == Qt.ForegroundRole:
            if g == OUTLIER or (self.rejected.get(g) is not None and self.rejected[g][i]):
                return QBrush(QColor(150, 150, 150))
            if column == 0:
                return QBrush(AXIS_COLORS[g])
        if role == Qt.TextAlignmentRole and column in (1, 2):
            return int(Qt.AlignRight | Qt.AlignVCenter)
        return None


class LineInspector(QWidget):
    """The tree of lines and the actions on the selection.

    selection_changed(list) : [(group, row), ...] picked in the tree.
    reassign_requested(list, axis), outlier_requested(list), delete_requested(list).
    draw_toggled(bool, axis) : the draw-a-new-line mode was switched.
    """

    selection_changed = Signal(list)
    reassign_requested = Signal(list, str)
    outlier_requested = Signal(list)
    delete_requested = Signal(list)
    draw_toggled = Signal(bool, str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.model = LineTreeModel(self)
        self.tree = QTreeView()
        self.tree.setModel(self.model)
        self.tree.setUniformRowHeights(True)
        self.tree.setSelectionMode(QAbstractItemView.ExtendedSelection)
        self.tree.setSelectionBehavior(QAbstractItemView.SelectRows)
        self.tree.setAlternatingRowColors(True)
        header = self.tree.header()
        header.setSectionResizeMode(QHeaderView.Interactive)
        header.resizeSection(0, 80)
        header.resizeSection(1, 80)
        header.resizeSection(2, 90)
        header.setStretchLastSection(True)
        self._span_groups()
        self.model.modelReset.connect(self._span_groups)
        self.model.display_changed.connect(self.tree.viewport().update)
        self.tree.selectionModel().selectionChanged.connect(self._on_selection)
        self._syncing = False

        self.draw_button = QPushButton(translate("LineInspector", "Draw line"))
        self.draw_button.setCheckable(True)
        self.draw_button.setToolTip(
            translate(
                "LineInspector", "Drag on the photo to draw a new line of the chosen direction (L)"
            )
        )
        self.draw_axis = QComboBox()
        self.draw_axis.addItems(list(AXES))
        self.draw_button.toggled.connect(
            lambda on: self.draw_toggled.emit(on, self.draw_axis.currentText())
        )
        self.draw_axis.currentTextChanged.connect(
            lambda a: self.draw_toggled.emit(self.draw_button.isChecked(), a)
        )
        top = QHBoxLayout()
        top.addWidget(self.draw_button)
        top.addWidget(QLabel(translate("LineInspector", "direction")))
        top.addWidget(self.draw_axis)
        top.addStretch(1)

        actions = QHBoxLayout()
        actions.addWidget(QLabel(translate("LineInspector", "Selection:")))
        self.reassign_buttons = {}
        for a in AXES:
            b = QToolButton()
            b.setText(f"→ {a}")
            b.setToolTip(
                translate("LineInspector", "Assign the selected lines to direction {axis}").format(
                    axis=a
                )
            )
            b.clicked.connect(lambda _=False, a=a: self._emit(self.reassign_requested, a))
            actions.addWidget(b)
            self.reassign_buttons[a] = b
        self.outlier_button = QToolButton()
        self.outlier_button.setText(translate("LineInspector", "Outlier"))
        self.outlier_button.setToolTip(
            translate("LineInspector", "Leave the selected lines out of the solve (kept, grey)")
        )
        self.outlier_button.clicked.connect(lambda: self._emit(self.outlier_requested))
        self.delete_button = QToolButton()
        self.delete_button.setText(translate("LineInspector", "Delete"))
        self.delete_button.setToolTip(translate("LineInspector", "Delete the selected lines (Del)"))
        self.delete_button.clicked.connect(lambda: self._emit(self.delete_requested))
        actions.addWidget(self.outlier_button)
        actions.addWidget(self.delete_button)
        actions.addStretch(1)
        QShortcut(
            QKeySequence.Delete, self.tree, activated=lambda: self._emit(self.delete_requested)
        )

        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(top)
        layout.addWidget(self.tree, 1)
        layout.addLayout(actions)
        self._update_buttons()

    def _span_groups(self) -> None:
        for row in range(len(GROUPS)):
            self.tree.setFirstColumnSpanned(row, QModelIndex(), True)
        self.tree.expandAll()

    def selected_refs(self) -> list[tuple[str, int]]:
        rows = self.tree.selectionModel().selectedRows(0)
        refs = [self.model.ref(i) for i in rows]
        return sorted(r for r in refs if r is not None)

    def _emit(self, signal, *extra) -> None:
        refs = self.selected_refs()
        if refs:
            signal.emit(refs, *extra)

    def _update_buttons(self) -> None:
        refs = self.selected_refs()
        for b in (*self.reassign_buttons.values(), self.outlier_button, self.delete_button):
            b.setEnabled(bool(refs))
        self.outlier_button.setEnabled(any(g != OUTLIER for g, _ in refs))

    def _on_selection(self, *_):
        self._update_buttons()
        if not self._syncing:
            self.selection_changed.emit(self.selected_refs())

    def set_lines(self, lines: dict) -> None:
        """The lines of each group (the axes and the outliers), ``(N, 4)`` pixels."""
        self.model.set_lines(lines)

    def set_residuals(self, residuals: dict, rejected: dict) -> None:
        """Residuals (px) and rejected flags per axis from the last solve."""
        self.model.set_residuals(residuals, rejected)

    @property
    def drawing_axis(self) -> str:
        """The direction a new line is drawn for."""
        return self.draw_axis.currentText()

    def set_drawing(self, on: bool) -> None:
        """Show the draw mode as on or off without emitting draw_toggled (the window's
        action switched it)."""
        self.draw_button.blockSignals(True)
        self.draw_button.setChecked(on)
        self.draw_button.blockSignals(False)

    def select(self, refs: list[tuple[str, int]]) -> None:
        """Select ``refs`` without emitting selection_changed (the canvas picked them)."""
        self._syncing = True
        try:
            sel = QItemSelection()
            for g, i in refs:
                idx = self.model.line_index(g, i)
                if idx.isValid():
                    sel.select(idx, self.model.line_index(g, i, len(COLUMNS) - 1))
            self.tree.selectionModel().select(sel, QItemSelectionModel.ClearAndSelect)
            if refs:
                idx = self.model.line_index(*refs[0])
                if idx.isValid():
                    self.tree.scrollTo(idx)
        finally:
            self._syncing = False
        self._update_buttons()
