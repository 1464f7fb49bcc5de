"""The scale references on the photo, in a style of their own: a dimension line (the
segment with a tick across each end) in magenta, the colour the report's figure uses for
references, and the given length ± σ in the display unit beside its middle. A reference
the plausibility checks doubt is drawn in orange with a ⚠; the selected one is thicker.

It reads the point positions from the controller at paint time (so it follows a drag) and
the rows (length, warnings) from :class:`~sv3dvision.ui.references_table.ReferencesTable`
(``rowsChanged``). The labels are not drawn here: :meth:`ReferenceOverlay.label_requests`
hands them to the canvas's label placer (``AnnotationItem.label_providers``), which keeps
them off the measurements' and points' labels.
"""

from __future__ import annotations

import math
from typing import Any

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QPainter, QPen
from PySide6.QtWidgets import QGraphicsObject

from ..app.presentation import shown
from ..app.reference_checks import ReferenceRow
from ..app.translate import translate

__all__ = ["ReferenceOverlay", "REFERENCE_COLOR", "DOUBTFUL_COLOR", "label_text"]

REFERENCE_COLOR = QColor(220, 40, 220)  # app.report_figures.REFERENCE_BGR, in RGB
DOUBTFUL_COLOR = QColor(255, 150, 0)
LABEL_BACKGROUND = QColor(0, 0, 0, 170)  # the canvas labels' box
TICK_PX = 7.0  # half-length of the end ticks, screen pixels


def label_text(row: ReferenceRow) -> str:
    """``ref 0.8647 ± 0.0020 m`` (the display unit), with ⚠ when a check doubts it."""
    r = row.reference
    text = translate("ReferenceOverlay", "ref {length}").format(
        length=shown(r.length, r.sigma or None, "m", digits=4)
    )
    return f"⚠ {text}" if row.warnings else text


class ReferenceOverlay(QGraphicsObject):
    """The references of ``controller``'s project on the canvas (see the module doc).
    A QGraphicsObject, as MeasureOverlay, so that Python knows when the scene deletes it."""

    def __init__(self, controller: Any) -> None:
        super().__init__()
        self.controller = controller
        self.rows: list[ReferenceRow] = []
        self.selected = -1
        self.setZValue(14)
        self.setAcceptedMouseButtons(Qt.MouseButton.NoButton)

    def set_controller(self, controller: Any) -> None:
        self.controller = controller
        self.rows, self.selected = [], -1
        self.update()

    def set_rows(self, rows: list[ReferenceRow]) -> None:
        self.rows = list(rows)
        self.update()
        if self.scene() is not None:  # the labels are drawn by the view, over the scene
            for view in self.scene().views():
                view.viewport().update()

    def set_selected(self, index: int) -> None:
        self.selected = index
        self.update()

    def boundingRect(self) -> QRectF:
        img = self.controller.project.image if self.controller is not None else None
        w, h = ((img.width or 1), (img.height or 1)) if img is not None else (1, 1)
        return QRectF(-w, -h, 3 * w, 3 * h)

    def segments(self) -> list[tuple[int, QPointF, QPointF]]:
        """``(index, a, b)`` in image pixels of each reference whose points exist."""
        if self.controller is None:
            return []
        points = self.controller.project.points
        out = []
        for row in self.rows:
            a, b = row.reference.points
            if a in points and b in points:
                out.append((row.index, QPointF(*points[a].xy), QPointF(*points[b].xy)))
        return out

    def paint(self, painter: QPainter, option: Any, widget: Any = None) -> None:
        if not self.rows:
            return
        painter.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        scale = painter.worldTransform().m11() or 1.0
        rows = {row.index: row for row in self.rows}
        for index, a, b in self.segments():
            row = rows[index]
            color = DOUBTFUL_COLOR if row.warnings else REFERENCE_COLOR
            width = 4.0 if index == self.selected else 2.0
            d = b - a
            n = math.hypot(d.x(), d.y())
            if n < 1e-9:
                continue
            ux, uy = d.x() / n, d.y() / n
            tick = QPointF(-uy, ux) * (TICK_PX / scale)
            # a dark halo under the line: it must read on a light wall and on a dark floor
            for pen_color, w in ((QColor(0, 0, 0, 160), width + 2.0), (color, width)):
                pen = QPen(pen_color, w)
                pen.setCosmetic(True)
                pen.setCapStyle(Qt.PenCapStyle.FlatCap)
                painter.setPen(pen)
                painter.drawLine(a, b)
                painter.drawLine(a - tick, a + tick)
                painter.drawLine(b - tick, b + tick)

    def label_requests(self) -> list[tuple[Any, ...]]:
        """The labels for the canvas's placer, ``(u, v, dx, dy, text, color, background,
        key)`` as ``AnnotationItem.label_requests``: each at the middle of its line."""
        if not self.isVisible():
            return []
        rows = {row.index: row for row in self.rows}
        out = []
        for index, a, b in self.segments():
            row = rows[index]
            color = DOUBTFUL_COLOR if row.warnings else REFERENCE_COLOR.lighter(135)
            mid = (a + b) / 2.0
            key = ("reference", index)
            out.append((mid.x(), mid.y(), 0.0, 0.0, label_text(row), color, LABEL_BACKGROUND, key))
        return out
