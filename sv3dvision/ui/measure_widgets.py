"""The widgets of the measuring tools (:class:`~sv3dvision.ui.measure_tools.MeasureTools`
drives them): the tool feedback drawn on the canvas, the reference distance dialog and the
point constraint editor."""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QPointF, QRectF, QSize, Qt
from PySide6.QtGui import QColor, QPainter, QPen, QPolygonF
from PySide6.QtWidgets import (
    QComboBox,
    QFormLayout,
    QGraphicsObject,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QWidget,
)

from ..app.translate import translate
from .placement import LETTERS, PLACEMENTS, constraint_icon, constraint_text, legend_text
from .reference_dialog import ReferenceDialog  # noqa: F401 - the dialog moved there

if TYPE_CHECKING:
    from .measure_tools import MeasureTools

HIGHLIGHT = QColor(224, 32, 224)
PREVIEW = QColor(255, 255, 255)


class MeasureOverlay(QGraphicsObject):
    """Tool feedback on the canvas: highlighted measurements, the constraint of the selected
    point (dashed to the point(s) it hangs off) and the preview of the tool in progress.

    A QGraphicsObject, not a plain QGraphicsItem: the scene deletes its items, and only a
    QObject tells Python so; a plain item's wrapper, collected later, crashed the process."""

    def __init__(self, tools: MeasureTools):
        super().__init__()
        self.tools = tools
        self.setZValue(15)
        self.setAcceptedMouseButtons(Qt.NoButton)

    def boundingRect(self) -> QRectF:
        img = self.tools.controller.project.image
        w, h = (img.width or 1), (img.height or 1)
        return QRectF(-w, -h, 3 * w, 3 * h)

    def paint(self, painter: QPainter, option, widget=None) -> None:
        project = self.tools.controller.project
        painter.setRenderHint(QPainter.Antialiasing, True)

        def pen(color, width, style=Qt.SolidLine):
            p = QPen(color, width, style)
            p.setCosmetic(True)
            return p

        scale = painter.worldTransform().m11() or 1.0
        for m in project.measurements:
            if m.id not in self.tools.highlighted:
                continue
            xy = [project.points[n].xy for n in m.points if n in project.points]
            poly = QPolygonF([QPointF(u, v) for u, v in xy])
            painter.setPen(pen(HIGHLIGHT, 4.0))
            painter.setBrush(Qt.NoBrush)
            painter.drawPolygon(poly) if m.kind == "area" else painter.drawPolyline(poly)
        sel = self.tools.selected_point
        if sel in project.points:
            p = project.points[sel]
            painter.setPen(pen(HIGHLIGHT, 2.0, Qt.DashLine))
            for q in p.through_ids():
                if q in project.points:
                    painter.drawLine(QPointF(*p.xy), QPointF(*project.points[q].xy))
            painter.setPen(pen(HIGHLIGHT, 2.5))
            r = 7.0 / scale
            painter.drawEllipse(QPointF(*p.xy), r, r)
        preview = self.tools.preview
        if preview:
            painter.setPen(pen(PREVIEW, 1.5, Qt.DashLine))
            painter.drawPolyline(QPolygonF([QPointF(u, v) for u, v in preview]))
            painter.setPen(pen(HIGHLIGHT, 2.0))
            r = 4.0 / scale
            u, v = preview[-1]
            painter.drawEllipse(QPointF(u, v), r, r)


class ConstraintEditor(QWidget):
    """Shows and edits one point: its name (rename: Enter), what it lies on and the point(s)
    it hangs off, and deletes it. Follow the selection with ``set_point(name)``; edits go
    through :class:`MeasureTools` (each one undo step; an inconsistent choice is refused
    and the editor shows why)."""

    def __init__(self, tools: MeasureTools, parent: QWidget | None = None):
        super().__init__(parent)
        self.tools = tools
        self.name: str | None = None
        self.title = QLabel(translate("ConstraintEditor", "no point selected"), self)
        self.name_edit = QLineEdit(self)
        self.name_edit.setToolTip(
            translate(
                "ConstraintEditor",
                "The point's name, shown on the photo, in 3-D, in the tables and the report; "
                "type a new one and press Enter",
            )
        )
        self.name_edit.returnPressed.connect(self.rename)
        self.on = QComboBox(self)
        self.on.setIconSize(QSize(32, 16))  # the marker and its letter (constraint_icon)
        for on in (*PLACEMENTS, "known"):
            self.on.addItem(constraint_icon(on), constraint_text(on, ("…", "…")), on)
        self.through = [QComboBox(self), QComboBox(self)]
        self.apply_button = QPushButton(translate("ConstraintEditor", "Apply"), self)
        self.apply_button.clicked.connect(self.apply)
        self.delete_button = QPushButton(translate("ConstraintEditor", "Delete point…"), self)
        self.delete_button.setToolTip(
            translate(
                "ConstraintEditor",
                "Delete this point (Delete key on the photo); what uses it is named first",
            )
        )
        self.delete_button.clicked.connect(lambda: self.name and tools.delete_point(self.name))
        self.error = QLabel(self)
        self.error.setStyleSheet("color: #b00")
        self.error.setWordWrap(True)
        form = QFormLayout(self)
        form.addRow(self.title)
        form.addRow(translate("ConstraintEditor", "name"), self.name_edit)
        form.addRow(translate("ConstraintEditor", "lies on"), self.on)
        form.addRow(translate("ConstraintEditor", "through"), self.through[0])
        form.addRow(translate("ConstraintEditor", "and"), self.through[1])
        buttons = QHBoxLayout()
        buttons.addWidget(self.apply_button)
        buttons.addWidget(self.delete_button)
        form.addRow(buttons)
        form.addRow(self.error)
        # the legend of the markers and letters drawn on the photo
        self.legend = QLabel(legend_text(), self)
        self.legend.setWordWrap(True)
        self.legend.setStyleSheet("color: #999; font-size: 9pt;")
        form.addRow(self.legend)
        self.on.currentIndexChanged.connect(lambda _: self._enable(self._on()))
        tools.pointSelected.connect(self.set_point)
        tools.projectChanged.connect(
            lambda kind: self.set_point(self.name) if kind in ("undo", "redo", "project") else None
        )
        self.set_point(None)

    def _on(self) -> str:
        return self.on.currentData() or "floor"

    def _enable(self, on: str) -> None:
        n = {"floor": 0, "known": 0, "vertical": 2}.get(on, 1)
        self.through[0].setEnabled(n >= 1)
        self.through[1].setEnabled(n >= 2)

    def set_point(self, name: str | None) -> None:
        project = self.tools.controller.project
        self.name = name if name in project.points else None
        self.error.clear()
        enabled = self.name is not None
        for w in (self.name_edit, self.on, *self.through, self.apply_button, self.delete_button):
            w.setEnabled(enabled)
        if not enabled:
            self.title.setText(translate("ConstraintEditor", "no point selected"))
            self.name_edit.clear()
            return
        p = project.points[self.name]
        self.title.setText(
            translate("ConstraintEditor", "point {name} ({letter}): on {where}").format(
                name=self.name,
                letter=LETTERS.get(p.on, "?"),
                where=constraint_text(p.on, p.through),
            )
        )
        self.name_edit.setText(self.name)
        others = [n for n in project.points if n != self.name]
        ids = p.through_ids()
        for k, box in enumerate(self.through):
            box.blockSignals(True)
            box.clear()
            box.addItems(others)
            if k < len(ids):
                box.setCurrentText(ids[k])
            box.blockSignals(False)
        self.on.setCurrentIndex(max(self.on.findData(p.on), 0))
        self._enable(p.on)

    def rename(self) -> bool:
        """Rename the point to the name typed (one undo step)."""
        if self.name is None:
            return False
        new = self.name_edit.text().strip()
        messages: list[str] = []
        self.tools.message.connect(messages.append)
        try:
            ok = self.tools.rename_point(self.name, new)
        finally:
            self.tools.message.disconnect(messages.append)
        if ok:
            self.set_point(new)
        else:
            self.error.setText(messages[-1] if messages else "")
        return ok

    def apply(self) -> bool:
        if self.name is None:
            return False
        on = self._on()
        n = {"floor": 0, "known": 0, "vertical": 2}.get(on, 1)
        through = (
            None
            if n == 0
            else self.through[0].currentText()
            if n == 1
            else (self.through[0].currentText(), self.through[1].currentText())
        )
        messages = []
        self.tools.message.connect(messages.append)
        try:
            ok = self.tools.set_constraint(self.name, on, through)
        finally:
            self.tools.message.disconnect(messages.append)
        if ok:
            self.set_point(self.name)
        self.error.setText(
            "" if ok else (messages[-1] if messages else translate("ConstraintEditor", "refused"))
        )
        return ok
