"""The measurement table: every measurement with its value, σ, 95 % interval and, for
repeated takes, the validation statistics (paper Eq. 12) and the discrepancy to a typed
reference value.

Integration API
---------------
``table = MeasurementTable(controller)`` is a QWidget (put it in a QDockWidget). It follows
the controller by itself (subscribes to its changes). Signals and slots:

* ``table.measurementsSelected(list[str])``: the ids selected in the table (highlight them on
  the canvas and in 3-D).
* ``table.select_measurement(mid)``: select a row from outside (a pick in 3-D or on canvas).
* ``table.model.set_live_values({mid: value})``: values computed while a point is dragged
  (:class:`sv3dvision.model.live.LiveEvaluator`); shown until the next full solve, their σ
  in grey (it is the σ of the last full solve).
* ``table.copy_csv()``: the table as CSV on the clipboard (also Ctrl+C on the table).

Labels and reference values are edited in place (double-click) and go through the
controller as undoable commands.
"""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import (
    QAbstractTableModel,
    QItemSelectionModel,
    QModelIndex,
    QRect,
    QSortFilterProxyModel,
    Qt,
    Signal,
)
from PySide6.QtGui import QBrush, QColor, QFont, QGuiApplication, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QInputDialog,
    QLabel,
    QMenu,
    QPushButton,
    QStyledItemDelegate,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from ..app.findings import problem_text
from ..app.presentation import ci95, fixed
from ..app.presentation import shown_interval as interval_text  # in the display unit
from ..app.presentation import shown_texts as value_sigma_texts
from ..app.presentation import shown_unit as unit_symbol
from ..app.translate import QT_TRANSLATE_NOOP, decimal_text, translate
from ..io.export_tables import csv_table
from ..model import commands
from ..model.commands import ModelError
from ..model.controller import Change, Controller
from ..model.live import LiveEvaluator, TakeSummary

# (key, header, tooltip); shown as translate("MeasurementTable", text)
COLUMNS = (
    (
        "label",
        QT_TRANSLATE_NOOP("MeasurementTable", "Measurement"),
        QT_TRANSLATE_NOOP(
            "MeasurementTable", "Label (double-click to edit); the id when no label is set"
        ),
    ),
    (
        "kind",
        QT_TRANSLATE_NOOP("MeasurementTable", "Kind"),
        QT_TRANSLATE_NOOP("MeasurementTable", "distance, height, area or angle"),
    ),
    (
        "points",
        QT_TRANSLATE_NOOP("MeasurementTable", "Points"),
        QT_TRANSLATE_NOOP("MeasurementTable", "The points measured, in order"),
    ),
    (
        "value",
        QT_TRANSLATE_NOOP("MeasurementTable", "Value"),
        QT_TRANSLATE_NOOP(
            "MeasurementTable", "Value from the solve (live while a point is dragged)"
        ),
    ),
    (
        "sigma",
        QT_TRANSLATE_NOOP("MeasurementTable", "σ"),
        QT_TRANSLATE_NOOP("MeasurementTable", "Standard deviation by first-order propagation"),
    ),
    (
        "ci95",
        QT_TRANSLATE_NOOP("MeasurementTable", "95 % interval"),
        QT_TRANSLATE_NOOP("MeasurementTable", "value ± 1.96 σ (σ to two significant digits)"),
    ),
    ("unit", QT_TRANSLATE_NOOP("MeasurementTable", "Unit"), ""),
    (
        "check",
        "\u26a0",
        QT_TRANSLATE_NOOP(
            "MeasurementTable",
            "What the solve says about this measurement (hover for the whole warning)",
        ),
    ),
    (
        "n",
        QT_TRANSLATE_NOOP("MeasurementTable", "Takes"),
        QT_TRANSLATE_NOOP("MeasurementTable", "Number of repeated takes of this measurement"),
    ),
    (
        "mean",
        QT_TRANSLATE_NOOP("MeasurementTable", "Mean"),
        QT_TRANSLATE_NOOP("MeasurementTable", "Mean of the takes"),
    ),
    (
        "S",
        QT_TRANSLATE_NOOP("MeasurementTable", "S"),
        QT_TRANSLATE_NOOP("MeasurementTable", "Standard deviation of the takes (n − 1)"),
    ),
    (
        "t_interval",
        QT_TRANSLATE_NOOP("MeasurementTable", "Student-t 95 %"),
        QT_TRANSLATE_NOOP(
            "MeasurementTable", "mean ± (1 + 1/n)^½ · S · t(n−1, 0.975), paper Eq. 12"
        ),
    ),
    (
        "reference",
        QT_TRANSLATE_NOOP("MeasurementTable", "Reference"),
        QT_TRANSLATE_NOOP("MeasurementTable", "The true value, typed (double-click to edit)"),
    ),
    (
        "discrepancy",
        QT_TRANSLATE_NOOP("MeasurementTable", "Discrepancy"),
        QT_TRANSLATE_NOOP("MeasurementTable", "mean of the takes (or the value) − reference"),
    ),
)
KEYS = tuple(c[0] for c in COLUMNS)
COL = {k: i for i, k in enumerate(KEYS)}
EDITABLE = {"label", "reference"}
SORT_ROLE = int(Qt.UserRole.value) + 1
ID_ROLE = int(Qt.UserRole.value) + 2
_DISPLAY = int(Qt.DisplayRole.value)
_TEXT_KEYS = frozenset(("label", "check", "kind", "points", "unit"))
# the short words of the check column, by problem code (the tooltip gives the message)
CHECK_WORDS = {
    "height_zero": QT_TRANSLATE_NOOP("MeasurementTable", "no value: same height"),
    "area_collinear": QT_TRANSLATE_NOOP("MeasurementTable", "no value: collinear"),
    "angle_coincident_points": QT_TRANSLATE_NOOP("MeasurementTable", "no value: coincident points"),
    "mixed_constraints": QT_TRANSLATE_NOOP("MeasurementTable", "mixed constraints"),
}
_LIVE_KEYS = ("value", "ci95", "discrepancy")  # the columns live values change
_RIGHT = int((Qt.AlignRight | Qt.AlignVCenter).value)


@dataclass
class Row:
    """One measurement as the table shows it (numbers in the measurement's unit)."""

    id: str
    label: str | None
    kind: str
    points: tuple[str, ...]
    value: float | None
    sigma: float | None
    ci95: tuple[float, float] | None
    unit: str
    takes: TakeSummary | None
    reference: float | None
    live: bool = False
    texts: list | None = None  # display texts, cached (None: to be formatted)
    problems: tuple = ()  # the solve's problems about this measurement (core Problems)

    @property
    def discrepancy(self) -> float | None:
        if self.reference is None:
            return None
        if self.takes is not None and self.takes.statistics is not None:
            return self.takes.statistics.discrepancy
        return None if self.value is None else self.value - self.reference

    def cell(self, key: str):
        """The raw value of column ``key`` (numbers for sorting, text otherwise)."""
        st = self.takes.statistics if self.takes else None
        return {
            "label": self.label or self.id,
            "check": self.check_text(),
            "kind": self.kind,
            "points": " – ".join(self.points),
            "value": self.value,
            "sigma": self.sigma,
            "ci95": None if self.ci95 is None else self.ci95[0],
            "unit": unit_symbol(self.unit),
            "n": len(self.takes.values) if self.takes else 0,
            "mean": st.mean if st else None,
            "S": st.S if st else None,
            "t_interval": st.half_width if st else None,
            "reference": self.reference,
            "discrepancy": self.discrepancy,
        }[key]

    def check_text(self) -> str:
        """The check column: the problems' short words ("" when none)."""
        words = [
            translate("MeasurementTable", CHECK_WORDS[p.code])
            if p.code in CHECK_WORDS
            else p.code.replace("_", " ")
            for p in self.problems
        ]
        return ("\u26a0 " + "; ".join(words)) if words else ""

    def text(self, key: str) -> str:
        """The cell's text by the one formatter (:mod:`sv3dvision.app.presentation`): σ to two
        significant digits and the value, interval and discrepancy at σ's decimal."""
        v = self.cell(key)
        u = self.unit
        if key in ("value", "sigma"):
            return value_sigma_texts(self.value, self.sigma, u)[0 if key == "value" else 1]
        if key == "ci95":
            return "" if self.ci95 is None else interval_text(self.value, self.sigma, u)
        st = self.takes.statistics if self.takes else None
        if key in ("mean", "S"):
            return (
                "" if st is None else value_sigma_texts(st.mean, st.S, u)[0 if key == "mean" else 1]
            )
        if key == "t_interval":
            if st is None:
                return ""
            hw = value_sigma_texts(st.half_width, st.half_width, u)[0]
            lo, hi = (value_sigma_texts(x, st.half_width, u)[0] for x in st.interval)
            return "±" + hw + "  " + translate("units", "[{lo}, {hi}]").format(lo=lo, hi=hi)
        if key == "n":
            return str(v) if v else ""
        if key == "label" and self.problems:
            return f"\u26a0 {v}"  # the warning in sight whatever the columns shown
        if key == "reference":
            return "" if v is None else decimal_text(f"{v:.10g}")  # as typed
        if key == "kind":
            return translate("MeasurementTable", v)  # _KINDS
        if key == "discrepancy":
            if v is None:
                return ""
            sigma = st.half_width if st is not None else self.sigma
            return value_sigma_texts(v, sigma, u, signed=True)[0]
        if isinstance(v, float):
            return fixed(v, 4)
        return "" if v is None else str(v)


# the kinds of measurement, shown as translate("MeasurementTable", kind)
_KINDS = (
    QT_TRANSLATE_NOOP("MeasurementTable", "distance"),
    QT_TRANSLATE_NOOP("MeasurementTable", "height"),
    QT_TRANSLATE_NOOP("MeasurementTable", "area"),
    QT_TRANSLATE_NOOP("MeasurementTable", "angle"),
)

_GREY = QBrush(QColor("#888888"))
_RED = QBrush(QColor("#aa3333"))
_ITALIC: list = []  # the italic font, made once a QGuiApplication exists


class _TableView(QTableView):
    """A QTableView that repaints only the column a one-column dataChanged names (a live
    value while a point is dragged): QAbstractItemView repaints its whole viewport for any
    range, every cell of it costing its data() calls. Delete or Backspace (not while a
    cell is edited) asks to delete the selected rows (``deleteRequested``)."""

    deleteRequested = Signal()

    def keyPressEvent(self, event) -> None:
        if (
            event.key() in (Qt.Key_Delete, Qt.Key_Backspace)
            and self.state() != QAbstractItemView.EditingState
        ):
            self.deleteRequested.emit()
            event.accept()
            return
        super().keyPressEvent(event)

    def dataChanged(self, top_left, bottom_right, roles=()) -> None:
        if (
            top_left.isValid()
            and bottom_right.isValid()
            and top_left != bottom_right
            and top_left.column() == bottom_right.column()
        ):
            c = top_left.column()
            vp = self.viewport()
            vp.update(QRect(self.columnViewportPosition(c), 0, self.columnWidth(c), vp.height()))
            return
        super().dataChanged(top_left, bottom_right, roles)


class _KeepTypingDelegate(QStyledItemDelegate):
    """Fills an editor once: a refresh of the model while a label is typed (a background
    solve landing) must not put the old text back into it."""

    def setEditorData(self, editor, index) -> None:
        if editor.property("sv3d_filled"):
            return
        super().setEditorData(editor, index)
        editor.setProperty("sv3d_filled", True)


class MeasurementTableModel(QAbstractTableModel):
    """Rows of :class:`Row`, one per measurement of the controller's project, in project
    order (sort with a proxy; :data:`SORT_ROLE` gives numbers)."""

    def __init__(self, controller: Controller, parent=None):
        super().__init__(parent)
        self.controller = controller
        self.rows: list[Row] = []
        self.live = False  # a drag is in progress: values are live, structure unchanged
        self._roles = {
            _DISPLAY: self._display,
            int(Qt.EditRole.value): self._edit,
            SORT_ROLE: self._sort,
            ID_ROLE: lambda row, col: row.id,
            int(Qt.TextAlignmentRole.value): self._align,
            int(Qt.ForegroundRole.value): self._foreground,
            int(Qt.FontRole.value): self._font,
            int(Qt.ToolTipRole.value): self._tooltip,
        }
        self._unsubscribe = controller.subscribe(self._on_change)
        self.refresh()

    # --- following the controller ----------------------------------------------------------
    def _on_change(self, controller: Controller, change: Change) -> None:
        if change.kind == "clean":
            return
        if self.live and change.kind == "edit":
            return  # moves of a drag: live values come through set_live_values
        self.refresh()

    def detach(self) -> None:
        self._unsubscribe()

    def set_controller(self, controller: Controller) -> None:
        """Follow another controller (a new document was opened)."""
        self._unsubscribe()
        self.controller = controller
        self._unsubscribe = controller.subscribe(self._on_change)
        self.refresh()

    def refresh(self) -> None:
        """Rebuild every row from the project and the latest solution."""
        project, solution = self.controller.project, self.controller.solution
        results = {m.id: m for m in solution.measurements} if solution is not None else {}
        about: dict[str, list] = {}
        for p in solution.problems if solution is not None else ():
            about.setdefault(p.where, []).append(p)
        evaluator = LiveEvaluator(solution) if any(m.takes for m in project.measurements) else None
        rows = []
        for m in project.measurements:
            r = results.get(m.id)
            summary = evaluator.take_summary(project, m) if (evaluator and m.takes) else None
            rows.append(
                Row(
                    m.id,
                    m.label,
                    m.kind,
                    tuple(m.points),
                    r.value if r else None,
                    r.sigma if r else None,
                    r.ci95 if r else None,
                    r.unit if r else "",
                    summary,
                    m.reference_value,
                    problems=tuple(about.get(m.id, ())),
                )
            )
        if rows and [r.id for r in rows] == [r.id for r in self.rows]:
            # the same measurements (a new solve, a label typed): the cells change in place,
            # so an open editor (a label being typed) and the selection stay
            self.rows = rows
            self.live = False
            last = len(rows) - 1
            self.dataChanged.emit(self.index(0, 0), self.index(last, len(COLUMNS) - 1))
            return
        self.beginResetModel()
        self.rows = rows
        self.live = False
        self.endResetModel()

    def set_live_values(self, values: dict[str, float | None]) -> None:
        """Show ``values`` (measurement id -> value) from a live re-evaluation; the 95 %
        interval is recentred on them with the last σ. Emits one dataChanged."""
        self.live = True
        first = False  # the σ turn grey on the first live values
        for row in self.rows:
            if row.id in values:
                row.value = values[row.id]
                first = first or not row.live
                row.live = True
                row.ci95 = (
                    None if row.value is None or row.sigma is None else ci95(row.value, row.sigma)
                )
                if row.texts is not None:  # only the texts of the columns a drag changes
                    for key in _LIVE_KEYS:
                        row.texts[COL[key]] = row.text(key)
        if self.rows:
            # only the columns a drag changes: every cell repainted costs its data() calls
            last = len(self.rows) - 1
            if first:
                self.dataChanged.emit(self.index(0, COL["value"]), self.index(last, COL["ci95"]))
            else:
                for key in ("value", "ci95"):
                    self.dataChanged.emit(self.index(0, COL[key]), self.index(last, COL[key]))
            if any(r.reference is not None for r in self.rows):
                self.dataChanged.emit(
                    self.index(0, COL["discrepancy"]), self.index(last, COL["discrepancy"])
                )

    def row_of(self, mid: str) -> int:
        for i, r in enumerate(self.rows):
            if r.id == mid:
                return i
        return -1

    # --- Qt model ----------------------------------------------------------------------------
    def rowCount(self, parent=QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.rows)

    def columnCount(self, parent=QModelIndex()) -> int:
        return 0 if parent.isValid() else len(COLUMNS)

    def headerData(self, section, orientation, role=Qt.DisplayRole):
        if orientation != Qt.Horizontal:
            return None
        if role == Qt.DisplayRole:
            return translate("MeasurementTable", COLUMNS[section][1])
        if role == Qt.ToolTipRole:
            tip = COLUMNS[section][2]
            return translate("MeasurementTable", tip) if tip else None
        return None

    def data(self, index: QModelIndex, role=_DISPLAY):
        # called thousands of times per repaint: plain-int roles, texts cached per row
        # (comparing PySide6 enums costs ~20 µs a call)
        role = int(role) if not isinstance(role, int) else role
        handler = self._roles.get(role)
        if handler is None or not index.isValid():
            return None
        return handler(self.rows[index.row()], index.column())

    def _display(self, row: Row, col: int):
        texts = row.texts
        if texts is None:
            texts = row.texts = [row.text(k) for k in KEYS]
        return texts[col]

    def _edit(self, row: Row, col: int):
        key = KEYS[col]
        if key == "label":
            return row.label or row.id  # the id is the proposal, kept by Enter
        if key == "reference":
            return "" if row.reference is None else repr(row.reference)
        return None

    def _sort(self, row: Row, col: int):
        key = KEYS[col]
        v = row.cell(key)
        return float("-inf") if v is None and key not in _TEXT_KEYS else v

    def _align(self, row: Row, col: int):
        return None if KEYS[col] in _TEXT_KEYS else _RIGHT

    def _foreground(self, row: Row, col: int):
        key = KEYS[col]
        if key == "check" and row.problems:
            return _RED
        if row.live and key in ("sigma", "ci95"):
            return _GREY
        if key == "value" and row.value is None:
            return _RED
        return None

    def _font(self, row: Row, col: int):
        if not (row.live and KEYS[col] == "value"):
            return None
        if not _ITALIC:
            font = QFont()
            font.setItalic(True)
            _ITALIC.append(font)
        return _ITALIC[0]

    def _tooltip(self, row: Row, col: int):
        key = KEYS[col]
        if key in ("check", "label", "value") and row.problems:
            return "\n".join(problem_text(p) for p in row.problems)
        if row.live and key in ("value", "sigma", "ci95"):
            return "live value while dragging; σ from the last full solve"
        if key == "n" and row.takes is not None:
            st = row.takes.statistics
            s = st.S if st is not None else row.sigma
            return "takes: " + ", ".join(
                value_sigma_texts(v, s, row.unit)[0] for v in row.takes.values
            )
        return None

    def flags(self, index: QModelIndex):
        base = super().flags(index)
        if index.isValid() and KEYS[index.column()] in EDITABLE:
            return base | Qt.ItemIsEditable
        return base

    def setData(self, index: QModelIndex, value, role=Qt.EditRole) -> bool:
        if role != Qt.EditRole or not index.isValid():
            return False
        row, key = self.rows[index.row()], KEYS[index.column()]
        text = str(value).strip()
        try:
            if key == "label":
                if (row.label or row.id) == text or (row.label is None and text == ""):
                    return False
                self.controller.apply(commands.set_measurement_label(row.id, text or None))
            elif key == "reference":
                number = None if text == "" else float(text.replace(",", "."))
                if number == row.reference:
                    return False
                self.controller.apply(commands.set_reference_value(row.id, number))
            else:
                return False
        except (ValueError, ModelError):
            return False  # not a number / refused by the model: the cell keeps its value
        return True

    # --- export --------------------------------------------------------------------------------
    def csv_text(self, rows: list[int] | None = None) -> str:
        """The rows (all by default) as CSV with a header, numbers unrounded, the id first;
        text cells neutralised against formula injection (io.export_tables.csv_table)."""
        header = [
            "id",
            "label",
            "kind",
            "points",
            "value",
            "sigma",
            "ci95_low",
            "ci95_high",
            "unit",
            "takes",
            "mean",
            "S",
            "t_half_width",
            "reference",
            "discrepancy",
        ]

        def num(x):
            return None if x is None else float(x)

        table = []
        for i in range(len(self.rows)) if rows is None else rows:
            r = self.rows[i]
            st = r.takes.statistics if r.takes else None
            table.append(
                [
                    r.id,
                    r.label or "",
                    r.kind,
                    " ".join(r.points),
                    num(r.value),
                    num(r.sigma),
                    num(r.ci95[0] if r.ci95 else None),
                    num(r.ci95[1] if r.ci95 else None),
                    r.unit,
                    len(r.takes.values) if r.takes else 0,
                    num(st.mean if st else None),
                    num(st.S if st else None),
                    num(st.half_width if st else None),
                    num(r.reference),
                    num(r.discrepancy),
                ]
            )
        return csv_table(header, table, lineterminator="\n")


class MeasurementTable(QWidget):
    """The table view with sorting, CSV copy and repeated-take buttons (see module doc)."""

    measurementsSelected = Signal(list)

    def __init__(self, controller: Controller, parent=None):
        super().__init__(parent)
        self.controller = controller
        self.model = MeasurementTableModel(controller, self)
        self.proxy = QSortFilterProxyModel(self)
        self.proxy.setSourceModel(self.model)
        self.proxy.setSortRole(SORT_ROLE)
        self.view = _TableView(self)
        self.view.setModel(self.proxy)
        self.view.setItemDelegate(_KeepTypingDelegate(self.view))
        self.view.setSortingEnabled(True)
        self.view.sortByColumn(-1, Qt.AscendingOrder)  # project order until a header is clicked
        self.view.setSelectionBehavior(QAbstractItemView.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.ExtendedSelection)
        self.view.setEditTriggers(
            QAbstractItemView.DoubleClicked | QAbstractItemView.EditKeyPressed
        )
        self.view.setAlternatingRowColors(True)
        self.view.verticalHeader().setVisible(False)
        # columns are fitted to their contents on a full refresh only: ResizeToContents
        # would measure every cell on each live update of a drag (~150 ms for 50 rows)
        self.view.horizontalHeader().setSectionResizeMode(QHeaderView.Interactive)
        self.view.horizontalHeader().setStretchLastSection(False)
        self.view.setWordWrap(False)
        self.model.modelReset.connect(self._fit_columns)
        # a refresh in place (a new solve) spans every column; a drag's live values one
        self.model.dataChanged.connect(
            lambda tl, br, *_: self._fit_columns() if br.column() - tl.column() > 1 else None
        )
        self._fit_columns()
        self.view.selectionModel().selectionChanged.connect(self._selection_changed)
        self.model.modelReset.connect(self._restore_selection)
        self._selected: list[str] = []

        self.copy_button = QPushButton(translate("MeasurementTable", "Copy CSV"), self)
        self.copy_button.clicked.connect(self.copy_csv)
        self.take_button = QPushButton(translate("MeasurementTable", "Record take"), self)
        self.take_button.setToolTip(
            translate(
                "MeasurementTable",
                "Record the current positions of the selected measurement's "
                "points as one more take (e.g. another operator's)",
            )
        )
        self.take_button.clicked.connect(self.record_take)
        self.status = QLabel(self)
        buttons = QHBoxLayout()
        buttons.addWidget(self.copy_button)
        buttons.addWidget(self.take_button)
        buttons.addStretch(1)
        buttons.addWidget(self.status)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(self.view)
        layout.addLayout(buttons)
        QShortcut(QKeySequence.Copy, self.view, self.copy_csv, context=Qt.WidgetShortcut)
        self.view.deleteRequested.connect(self.delete_selected)
        self.view.setContextMenuPolicy(Qt.CustomContextMenu)
        self.view.customContextMenuRequested.connect(
            lambda pos: self._popup(self.view.viewport().mapToGlobal(pos))
        )

    # the point list of an area can be long: it is elided (the column stays resizable) so
    # that value, σ and the 95 % interval stay in sight
    POINTS_COLUMN_MAX_PX = 200

    def _fit_columns(self) -> None:
        self.view.resizeColumnsToContents()
        c = COL["points"]
        if self.view.columnWidth(c) > self.POINTS_COLUMN_MAX_PX:
            self.view.setColumnWidth(c, self.POINTS_COLUMN_MAX_PX)

    def set_controller(self, controller: Controller) -> None:
        """Follow another controller (the main window makes one per opened document)."""
        self.controller = controller
        self._selected = []
        self.model.set_controller(controller)

    def detach(self) -> None:
        """Stop following the controller (the window is closing)."""
        self.model.detach()

    def set_live_values(self, values: dict) -> None:
        """Values shown while a point is dragged (:meth:`MeasurementTableModel.set_live_values`)."""
        self.model.set_live_values(values)

    # --- selection -----------------------------------------------------------------------------
    def selected_ids(self) -> list[str]:
        rows = sorted({i.row() for i in self.view.selectionModel().selectedRows()})
        return [self.proxy.index(r, 0).data(ID_ROLE) for r in rows]

    def _selection_changed(self, *_):
        ids = self.selected_ids()
        if ids != self._selected:
            self._selected = ids
            self.measurementsSelected.emit(ids)

    def _restore_selection(self):
        keep = [mid for mid in self._selected if self.model.row_of(mid) >= 0]
        self._selected = []
        sm = self.view.selectionModel()
        for mid in keep:
            src = self.model.index(self.model.row_of(mid), 0)
            sm.select(
                self.proxy.mapFromSource(src), QItemSelectionModel.Select | QItemSelectionModel.Rows
            )
        self._selection_changed()

    def select_measurement(self, mid: str | None) -> None:
        """Select the row of ``mid`` only (None clears the selection)."""
        sm = self.view.selectionModel()
        row = self.model.row_of(mid) if mid is not None else -1
        if row < 0:
            sm.clearSelection()
            return
        idx = self.proxy.mapFromSource(self.model.index(row, 0))
        sm.select(idx, QItemSelectionModel.ClearAndSelect | QItemSelectionModel.Rows)
        self.view.scrollTo(idx)

    def select_measurements_using(self, point: str | None) -> list[str]:
        """Select every measurement that uses ``point`` (a point picked in 3-D or on the
        canvas); returns their ids."""
        ids = [m.id for m in self.controller.project.measurements if point in m.points]
        sm = self.view.selectionModel()
        sm.clearSelection()
        for mid in ids:
            idx = self.proxy.mapFromSource(self.model.index(self.model.row_of(mid), 0))
            sm.select(idx, QItemSelectionModel.Select | QItemSelectionModel.Rows)
        return ids

    # --- naming and deleting --------------------------------------------------------------------
    def _label_index(self, mid: str):
        row = self.model.row_of(mid)
        return None if row < 0 else self.proxy.mapFromSource(self.model.index(row, COL["label"]))

    def rename(self, mid: str | None = None) -> bool:
        """Open the label of ``mid`` (the selected measurement) for typing, in place."""
        ids = [mid] if mid else self.selected_ids()
        idx = self._label_index(ids[0]) if len(ids) == 1 else None
        if idx is None:
            self.status.setText(translate("MeasurementTable", "select one measurement"))
            return False
        self.select_measurement(ids[0])
        self.view.setCurrentIndex(idx)
        self.view.edit(idx)
        return True

    def propose_label(self, mid: str) -> None:
        """A new measurement: select it and open its label, the id proposed, so the user
        names it at once (Enter keeps the proposal, typing replaces it)."""
        if self.rename(mid):
            self.status.setText(
                translate(
                    "MeasurementTable", "{mid} added: type its name, or press Enter to keep it"
                ).format(mid=mid)
            )

    def delete_selected(self) -> bool:
        """Delete the selected measurements (one undo step)."""
        ids = self.selected_ids()
        if not ids:
            self.status.setText(translate("MeasurementTable", "select the measurements to delete"))
            return False
        try:
            self.controller.apply(commands.remove_measurements(ids))
        except ModelError as err:
            self.status.setText(str(err))
            return False
        self.status.setText(
            translate("MeasurementTable", "deleted {names} (Undo brings them back)").format(
                names=", ".join(ids)
            )
        )
        return True

    def _popup(self, global_pos) -> None:
        self._menu = self.context_menu()  # kept alive while it shows
        self._menu.popup(global_pos)

    def context_menu(self) -> QMenu:
        """The table's context menu (for the selected rows)."""
        menu = QMenu(self)
        ids = self.selected_ids()
        rename = menu.addAction(translate("MeasurementTable", "Rename…"), self.rename)
        rename.setEnabled(len(ids) == 1)
        menu.addAction(translate("MeasurementTable", "Record take"), self.record_take).setEnabled(
            len(ids) == 1
        )
        menu.addAction(translate("MeasurementTable", "Copy CSV"), self.copy_csv)
        menu.addSeparator()
        delete = menu.addAction(translate("MeasurementTable", "Delete"), self.delete_selected)
        delete.setEnabled(bool(ids))
        return menu

    # --- actions -------------------------------------------------------------------------------
    def copy_csv(self) -> str:
        """Copy the selected rows (all when none is selected) as CSV; returns the text."""
        rows = [self.model.row_of(mid) for mid in self.selected_ids()] or None
        text = self.model.csv_text(rows)
        QGuiApplication.clipboard().setText(text)
        n = len(rows) if rows else len(self.model.rows)
        self.status.setText(translate("MeasurementTable", "copied %n row(s)", None, n))
        return text

    def record_take(self, operator: str | None = None) -> bool:
        """Record a take of the (single) selected measurement; asks for the operator's name
        when not given. Returns True when recorded."""
        ids = self.selected_ids()
        if len(ids) != 1:
            self.status.setText(
                translate("MeasurementTable", "select one measurement to record a take")
            )
            return False
        if operator is None:
            operator, ok = QInputDialog.getText(
                self,
                translate("MeasurementTable", "Record take"),
                translate("MeasurementTable", "Operator (optional):"),
            )
            if not ok:
                return False
        try:
            self.controller.apply(commands.add_take(ids[0], operator=operator or None))
        except ModelError as err:
            self.status.setText(str(err))
            return False
        return True
