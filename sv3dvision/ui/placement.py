"""Where a new point goes: the constraint the user chooses *before* clicking, and how a
point's constraint is shown on the canvas.

A click of Distance, Area, Angle, Height or Reference where there is no point makes a new
point; it lies on the constraint chosen in the toolbar's "New points on" box (the floor, the
horizontal plane through a point, the vertical line through a point, the wall through two
points, the plane X, Y or Z = const through a point). No constraint chosen: the click is
refused with a message saying what to choose; there is no default plane.

Every point is drawn with the marker of its constraint (:func:`marker_polygon`) and the
letter of :data:`LETTERS` after its name; the box's items show the same markers, so the
box is the legend (its tooltip lists them too).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from PySide6.QtCore import QPointF, QSize, Qt, Signal
from PySide6.QtGui import QColor, QCursor, QIcon, QPainter, QPen, QPixmap, QPolygonF
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QWidget

from ..app.translate import QT_TRANSLATE_NOOP, translate

# constraint -> (words, points it goes through); the order of the "New points on" box
PLACEMENTS = {
    "floor": (QT_TRANSLATE_NOOP("Placement", "the floor (Z = 0)"), 0),
    "horizontal": (QT_TRANSLATE_NOOP("Placement", "the horizontal plane through {a}"), 1),
    "vertical_line": (QT_TRANSLATE_NOOP("Placement", "the vertical line through {a}"), 1),
    "vertical": (QT_TRANSLATE_NOOP("Placement", "the wall through {a} and {b}"), 2),
    "X": (QT_TRANSLATE_NOOP("Placement", "the plane X = const through {a}"), 1),
    "Y": (QT_TRANSLATE_NOOP("Placement", "the plane Y = const through {a}"), 1),
    "Z": (QT_TRANSLATE_NOOP("Placement", "the plane Z = const through {a}"), 1),
}
KNOWN_WORDS = QT_TRANSLATE_NOOP("Placement", "a known position (control point)")
# the letter after a point's name on the canvas
LETTERS = {
    "floor": "F",
    "horizontal": "H",
    "vertical_line": "V",
    "vertical": "W",
    "X": "X",
    "Y": "Y",
    "Z": "Z",
    "known": "K",
}
# the marker of each constraint: circle (floor), square (horizontal planes), triangle
# (vertical line), diamond (walls and X/Y planes), star (known)
SHAPES = {
    "floor": "circle",
    "horizontal": "square",
    "Z": "square",
    "vertical_line": "triangle",
    "vertical": "diamond",
    "X": "diamond",
    "Y": "diamond",
    "known": "star",
}
PICK_COLOR = QColor(255, 210, 60)


def through_count(on: str | None) -> int:
    """How many points the constraint ``on`` goes through (0 for the floor and known)."""
    return PLACEMENTS[on][1] if on in PLACEMENTS else 0


def constraint_text(on: str | None, through: str | Sequence[str] | None = None) -> str:
    """The constraint in words ("the horizontal plane through table_top_0"), translated."""
    if on is None:
        return translate("Placement", "nothing chosen")
    if on == "known":
        return translate("Placement", KNOWN_WORDS)
    if on not in PLACEMENTS:
        return on
    ids = () if through is None else (through,) if isinstance(through, str) else tuple(through)
    ids = tuple(ids) + ("?", "?")
    return translate("Placement", PLACEMENTS[on][0]).format(a=ids[0], b=ids[1])


def marker_polygon(on: str, u: float, v: float, r: float) -> QPolygonF | None:
    """The marker outline of constraint ``on`` centred at (u, v), half-size ``r`` (in the
    painter's units); None for a circle (draw an ellipse)."""
    shape = SHAPES.get(on, "circle")
    if shape == "circle":
        return None
    if shape == "square":
        k = r * 0.9
        pts = [(-k, -k), (k, -k), (k, k), (-k, k)]
    elif shape == "triangle":
        pts = [(0.0, -1.2 * r), (1.1 * r, 0.8 * r), (-1.1 * r, 0.8 * r)]
    elif shape == "diamond":
        pts = [(0.0, -1.25 * r), (1.25 * r, 0.0), (0.0, 1.25 * r), (-1.25 * r, 0.0)]
    else:  # star
        pts = []
        for k in range(10):
            a = math.pi / 2 + k * math.pi / 5
            rr = 1.3 * r if k % 2 == 0 else 0.55 * r
            pts.append((rr * math.cos(a), -rr * math.sin(a)))
    return QPolygonF([QPointF(u + x, v + y) for x, y in pts])


def draw_marker(painter: QPainter, on: str, u: float, v: float, r: float) -> None:
    """Draw the marker of ``on`` with the painter's pen and brush."""
    poly = marker_polygon(on, u, v, r)
    if poly is None:
        painter.drawEllipse(QPointF(u, v), r, r)
    else:
        painter.drawPolygon(poly)


def constraint_icon(on: str | None, size: int = 16) -> QIcon:
    """The marker of ``on`` (and its letter) as an icon: the legend of the box."""
    pm = QPixmap(size * 2, size)
    pm.fill(Qt.GlobalColor.transparent)
    if on is not None:
        p = QPainter(pm)
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setPen(QPen(QColor(20, 20, 20), 1.5))
        p.setBrush(QColor(255, 255, 255, 200))
        draw_marker(p, on, size / 2, size / 2, size * 0.3)
        p.setPen(QColor(20, 20, 20))
        font = p.font()
        font.setPixelSize(int(size * 0.75))
        font.setBold(True)
        p.setFont(font)
        p.drawText(size, 0, size, size, Qt.AlignmentFlag.AlignCenter, LETTERS.get(on, "?"))
        p.end()
    return QIcon(pm)


def placement_cursor(on: str | None) -> QCursor:
    """The cursor of a tool that may place a new point: a cross with the marker and letter
    of the chosen constraint; a "forbidden" cursor when none is chosen."""
    if on is None:
        return QCursor(Qt.CursorShape.ForbiddenCursor)
    pm = QPixmap(32, 32)
    pm.fill(Qt.GlobalColor.transparent)
    p = QPainter(pm)
    p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
    for color, width in ((QColor(0, 0, 0), 3.0), (QColor(255, 255, 255), 1.0)):
        p.setPen(QPen(color, width))
        p.drawLine(10, 0, 10, 8)
        p.drawLine(10, 12, 10, 20)
        p.drawLine(0, 10, 8, 10)
        p.drawLine(12, 10, 20, 10)
    p.setPen(QPen(QColor(0, 0, 0), 1.5))
    p.setBrush(PICK_COLOR)
    draw_marker(p, on, 24, 24, 5)
    font = p.font()
    font.setPixelSize(10)
    font.setBold(True)
    p.setFont(font)
    p.setPen(QColor(255, 255, 255))
    p.drawText(14, 0, 18, 14, Qt.AlignmentFlag.AlignCenter, LETTERS.get(on, "?"))
    p.end()
    return QCursor(pm, 10, 10)


def legend_text() -> str:
    """The markers and letters, one per line (the box's tooltip)."""
    shapes = {
        "circle": translate("Placement", "circle"),
        "square": translate("Placement", "square"),
        "triangle": translate("Placement", "triangle"),
        "diamond": translate("Placement", "diamond"),
        "star": translate("Placement", "star"),
    }
    lines = [
        translate(
            "Placement",
            "Where a new point goes when you click where there is no point. A click on an "
            "existing point uses it. Markers on the photo:",
        )
    ]
    for on in (*PLACEMENTS, "known"):
        lines.append(
            translate("Placement", "{letter} {shape}: on {where}").format(
                letter=LETTERS[on],
                shape=shapes[SHAPES.get(on, "circle")],
                where=constraint_text(on, ("…", "…")),
            )
        )
    return "\n".join(lines)


class PlacementBox(QWidget):
    """The toolbar's "New points on" box: the constraint, then the point(s) it goes
    through. ``changed(on, through)`` on every complete or incomplete choice (``on`` "" for
    none; ``through`` a name, a pair, or None)."""

    changed = Signal(str, object)

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(4, 0, 4, 0)
        lay.setSpacing(3)
        self.label = QLabel(translate("Placement", "New points on"), self)
        self.on = QComboBox(self)
        self.on.setIconSize(QSize(32, 16))
        self.on.addItem(translate("Placement", "— choose —"), "")
        for on in PLACEMENTS:
            self.on.addItem(constraint_icon(on), constraint_text(on, ("…", "…")), on)
        self.on.setToolTip(legend_text())
        self.through = [QComboBox(self), QComboBox(self)]
        for box in self.through:
            box.setMinimumContentsLength(10)
            box.setSizeAdjustPolicy(
                QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon
            )
            box.setToolTip(translate("Placement", "The point the plane or line goes through"))
        lay.addWidget(self.label)
        lay.addWidget(self.on)
        for box in self.through:
            lay.addWidget(box)
        self._names: list[str] = []
        self.on.currentIndexChanged.connect(self._emit)
        for box in self.through:
            box.currentIndexChanged.connect(self._emit)
        self._enable()

    def set_point_names(self, names: list[str]) -> None:
        """The points a plane can go through (the project's), keeping the choice."""
        if list(names) == self._names:
            return
        self._names = list(names)
        for box in self.through:
            keep = box.currentText()
            box.blockSignals(True)
            box.clear()
            box.addItem(translate("Placement", "— point —"), "")
            for n in names:
                box.addItem(n, n)
            box.setCurrentIndex(max(box.findData(keep), 0))
            box.blockSignals(False)
        self._emit()

    def set_choice(self, on: str | None, through: str | Sequence[str] | None = None) -> None:
        """Show ``on`` / ``through`` (without emitting)."""
        ids = () if through is None else (through,) if isinstance(through, str) else through
        self.blockSignals(True)
        try:
            self.on.setCurrentIndex(max(self.on.findData(on or ""), 0))
            for box, name in zip(self.through, (*ids, None, None)):
                box.setCurrentIndex(max(box.findData(name or ""), 0))
        finally:
            self.blockSignals(False)
        self._enable()

    def choice(self) -> tuple[str | None, str | tuple[str, str] | None]:
        on: str | None = self.on.currentData() or None
        n = through_count(on)
        ids: list[str] = [box.currentData() or "" for box in self.through[:n]]
        if n == 0 or not all(ids):
            return on, None
        return on, ids[0] if n == 1 else (ids[0], ids[1])

    def _enable(self) -> None:
        n = through_count(self.on.currentData() or None)
        for k, box in enumerate(self.through):
            box.setVisible(k < n)

    def _emit(self, *_: object) -> None:
        self._enable()
        on, through = self.choice()
        self.changed.emit(on or "", through)
