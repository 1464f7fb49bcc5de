"""The image canvas: the photo with its overlays, zoom/pan/fit, a loupe, line editing.

Scene units are image pixels (centre of the top-left pixel at (0, 0), y down). The photo
is painted in ``drawBackground`` with the view's background cache, so while a line is
dragged only the overlays are redrawn over a cached bitmap of the photo. Segments are drawn
per direction as one cached path each (:class:`~.overlays.SegmentLayer`). The labels of
points, measurements, VPs and the horizon are drawn last, in viewport pixels, placed so
they do not overlap (:class:`~.overlays.LabelLayer`).

Mouse: wheel zooms about the cursor; left-drag on an endpoint handle of the selected line
moves it; left-click selects the nearest line; left-drag elsewhere (or middle-drag) pans.
In draw mode a left-drag draws a new line of the current direction.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPoint, QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QImage, QPainter, QPen, QTransform
from PySide6.QtWidgets import QFrame, QGraphicsLineItem, QGraphicsScene, QGraphicsView, QWidget

from ..app.presentation import fixed
from ..app.translate import translate
from ..core import AXES
from .overlays import (
    AXIS_COLORS,
    OUTLIER_COLOR,
    AnnotationItem,
    LabelLayer,
    SegmentLayer,
    SelectionItem,
    cosmetic_pen,
    draw_placed,
)

OUTLIER = "outlier"  # the group of lines left out of the solve
HIT_TOLERANCE_PX = 6.0  # how near (screen px) a click must be to pick a line or a handle
MAX_SCALE = 64.0


def point_segment_distance(p: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """Distance from point ``p`` (2,) to each segment of ``segs`` (N, 4)."""
    a, b = segs[:, 0:2], segs[:, 2:4]
    ab = b - a
    t = np.clip(
        np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1
    )
    return np.hypot(*(a + t[:, None] * ab - p).T)


class Loupe(QWidget):
    """A magnifier in the corner of the view: the pixels round the cursor, enlarged without
    smoothing (the pixel grid stays visible) with the overlays and a crosshair on the exact
    sub-pixel position. The scene's render has no labels (the view draws them in its
    foreground, placed for the whole viewport), so the loupe places the labels of what it
    shows afresh in its own box, off the crosshair."""

    SIZE = 176

    def __init__(self, canvas: ImageCanvas):
        super().__init__(canvas.viewport())
        self.canvas = canvas
        self.zoom = 8.0
        self.centre = QPointF(0, 0)
        self.placed: list[tuple] = []
        self.resize(self.SIZE, self.SIZE)
        self.setAttribute(Qt.WA_TransparentForMouseEvents)
        self.hide()

    def follow(self, scene_pos: QPointF, view_pos: QPoint) -> None:
        self.centre = scene_pos
        vp = self.parentWidget().rect()
        # keep out from under the cursor: top-right corner, or top-left when the cursor is there
        x = (
            vp.width() - self.SIZE - 8
            if view_pos.x() < vp.width() - self.SIZE - 40 or view_pos.y() > self.SIZE + 40
            else 8
        )
        self.move(x, 8)
        self.update()

    def _paint_labels(self, painter: QPainter, scale: float, source: QRectF) -> None:
        labels = self.canvas.labels
        # scene px -> loupe px (the same mapping as scene().render(target, source) above)
        t = QTransform(scale, 0, 0, scale, -source.left() * scale, -source.top() * scale)
        c = self.SIZE / 2
        placed = labels.place_in(
            labels.annotations.label_requests(scale),
            t,
            self.SIZE,
            self.SIZE - 20,
            keep_off=[(c - 14, c - 14, c + 14, c + 14)],
        )
        self.placed = placed  # (as LabelLayer.placed; the tests read it)
        draw_placed(painter, labels.font, placed, QRectF(0, 0, self.SIZE, self.SIZE))

    def paintEvent(self, event) -> None:
        image = self.canvas.image
        if image is None:
            return
        scale = max(self.zoom, self.canvas.current_scale() * 4)
        half = self.SIZE / (2 * scale)
        source = QRectF(self.centre.x() - half, self.centre.y() - half, 2 * half, 2 * half)
        target = QRectF(0, 0, self.SIZE, self.SIZE)
        p = QPainter(self)
        p.fillRect(target, QColor(30, 30, 30))
        p.setRenderHint(QPainter.SmoothPixmapTransform, False)
        # image pixel (i, j) covers [i-0.5, i+0.5]: the image rect is the scene rect + 0.5
        p.drawImage(target, image, source.translated(0.5, 0.5))
        self.canvas.scene().render(p, target, source)
        self._paint_labels(p, scale, source)
        p.setPen(QPen(QColor(255, 255, 255, 200), 1))
        c = self.SIZE / 2
        p.drawLine(QPointF(c - 12, c), QPointF(c - 3, c))
        p.drawLine(QPointF(c + 3, c), QPointF(c + 12, c))
        p.drawLine(QPointF(c, c - 12), QPointF(c, c - 3))
        p.drawLine(QPointF(c, c + 3), QPointF(c, c + 12))
        p.setPen(QColor(255, 255, 255))
        p.drawText(
            QRectF(4, self.SIZE - 18, self.SIZE - 8, 16),
            Qt.AlignLeft,
            translate("Loupe", "{x}, {y} px  ×{zoom}").format(
                x=fixed(self.centre.x(), 1), y=fixed(self.centre.y(), 1), zoom=fixed(scale, 0)
            ),
        )
        p.setPen(QPen(QColor(0, 0, 0), 2))
        p.setBrush(Qt.NoBrush)
        p.drawRect(target.adjusted(1, 1, -1, -1))
        p.end()


class ImageCanvas(QGraphicsView):
    """The photo and its overlays. Emits what the user did; the window turns it into commands.

    line_clicked(group, index) : a line was picked (group "" and index -1: nothing).
    endpoint_dragged(axis, index, segment, gesture) : a handle moved; ``gesture`` counts presses.
    drag_finished() : the mouse was released after a drag.
    line_drawn(axis, segment) : a new line was drawn in draw mode.
    cursor_moved(u, v) : the cursor is over image position (u, v) px.
    """

    line_clicked = Signal(str, int)
    endpoint_dragged = Signal(str, int, tuple, int)
    drag_finished = Signal()
    line_drawn = Signal(str, tuple)
    cursor_moved = Signal(float, float)
    files_dropped = Signal(list)
    zoom_changed = Signal(float)

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        self.setScene(QGraphicsScene(self))
        self.setFrameShape(QFrame.NoFrame)
        self.setBackgroundBrush(QColor(45, 45, 48))
        self.setCacheMode(QGraphicsView.CacheBackground)
        self.setViewportUpdateMode(QGraphicsView.MinimalViewportUpdate)
        self.setOptimizationFlag(QGraphicsView.DontSavePainterState, True)
        self.setRenderHint(QPainter.Antialiasing, False)
        self.setTransformationAnchor(QGraphicsView.AnchorUnderMouse)
        self.setResizeAnchor(QGraphicsView.AnchorViewCenter)
        self.setMouseTracking(True)
        self.setAcceptDrops(True)
        # the scene reaches past the photo (to VPs just outside it); scroll bars would show
        # even when the photo fits, so panning is by dragging instead
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.setVerticalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.scene().setItemIndexMethod(QGraphicsScene.NoIndex)  # few, large items
        self.image: QImage | None = None
        self.image_rect = QRectF()
        self.layers = {a: SegmentLayer(AXIS_COLORS[a], 1.5, 2.0) for a in AXES}
        self.layers[OUTLIER] = SegmentLayer(OUTLIER_COLOR, 1.0, 1.0)
        for item in self.layers.values():
            self.scene().addItem(item)
        self.annotations = AnnotationItem()
        self.scene().addItem(self.annotations)
        self.scene().addItem(self.annotations.live_item)
        self.labels = LabelLayer(self.annotations)
        self.labels.set_font(self.font())
        self.selection_item = SelectionItem()
        self.scene().addItem(self.selection_item)
        self.rubber = QGraphicsLineItem()
        self.rubber.setPen(cosmetic_pen(QColor(255, 255, 255), 2.0))
        self.rubber.setZValue(20)
        self.rubber.hide()
        self.scene().addItem(self.rubber)
        self.loupe = Loupe(self)
        # line data as shown: group -> (N, 4), and which rows of each axis the fit rejected
        self._lines: dict[str, np.ndarray] = {g: np.zeros((0, 4)) for g in (*AXES, OUTLIER)}
        self._rejected: dict[str, np.ndarray] = {a: np.zeros(0, bool) for a in AXES}
        self.selected: list[tuple[str, int]] = []
        self.draw_mode = False
        self.draw_axis = "X"
        self._drag: tuple[str, int, int] | None = None
        self._draw_start: QPointF | None = None
        self._pan_from: QPoint | None = None
        self._press_pos: QPoint | None = None
        self._gesture = 0
        self._fitted = True

    @property
    def dragging(self) -> bool:
        """True while a line's endpoint is being dragged."""
        return self._drag is not None

    def show_annotations(self, **shown: bool) -> None:
        """Switch parts of the annotations on or off (``show_points``, ``show_vps``,
        ``show_horizon``) and redraw them."""
        for name, on in shown.items():
            if not hasattr(self.annotations, name):
                raise AttributeError(f"the annotations have no {name!r}")
            setattr(self.annotations, name, on)
        self.annotations.update_all()

    def set_loupe_visible(self, on: bool) -> None:
        self.loupe.setVisible(on)

    # --- content -------------------------------------------------------------------------
    def set_image(self, image: QImage | None) -> None:
        """The photo (never modified); None clears the canvas."""
        self.image = image
        if image is None:
            self.image_rect = QRectF()
        else:
            self.image_rect = QRectF(-0.5, -0.5, image.width(), image.height())
        r = self.image_rect
        # room round the photo to zoom out to VPs just outside it
        self.scene().setSceneRect(r.adjusted(-r.width(), -r.height(), r.width(), r.height()))
        self.annotations.set_image_rect(r)
        self.set_lines({}, [], {})
        self.select([])
        self.resetCachedContent()
        self.fit()

    def set_lines(self, lines: dict, outliers: list, rejected: dict) -> None:
        """lines : {axis: [(u1, v1, u2, v2), ...]}; outliers : segments left out of the solve;
        rejected : {axis: (N,) bool} lines the robust fit rejected (drawn grey)."""
        new = {a: np.asarray(lines.get(a, []), float).reshape(-1, 4) for a in AXES}
        new[OUTLIER] = np.asarray(outliers, float).reshape(-1, 4)
        rej = {}
        for a in AXES:
            r = np.asarray(rejected.get(a, ()), bool)
            rej[a] = r if len(r) == len(new[a]) else np.zeros(len(new[a]), bool)
        changed = [g for g in new if not np.array_equal(new[g], self._lines[g])]
        changed += [
            a for a in AXES if a not in changed and not np.array_equal(rej[a], self._rejected[a])
        ]
        self._lines, self._rejected = new, rej
        for a in AXES:
            if a in changed:
                self.layers[a].set_segments(new[a][~rej[a]])
        if changed:
            grey = [new[OUTLIER]] + [new[a][rej[a]] for a in AXES]
            self.layers[OUTLIER].set_segments(np.vstack(grey))
        self.selected = [(g, i) for g, i in self.selected if 0 <= i < len(self._lines.get(g, ()))]
        self._update_selection_item()

    def set_solution(self, solution, project) -> None:
        self.annotations.set_content(solution, project)

    def set_live_values(self, values: dict) -> None:
        """Measurement values of a live re-evaluation while a point is dragged
        (``MeasureTools.liveValues``): the labels show them until the next solve."""
        self.annotations.set_live_values(values)

    def segment(self, group: str, index: int) -> np.ndarray:
        return self._lines[group][index]

    def select(self, refs: list[tuple[str, int]]) -> None:
        self.selected = [(g, i) for g, i in refs if 0 <= i < len(self._lines.get(g, ()))]
        self._update_selection_item()

    def _update_selection_item(self) -> None:
        segs = [self._lines[g][i] for g, i in self.selected]
        draggable = len(self.selected) == 1 and self.selected[0][0] in AXES
        self.selection_item.set_segments(np.asarray(segs).reshape(-1, 4), draggable)

    # --- zoom ----------------------------------------------------------------------------
    def current_scale(self) -> float:
        t = self.transform()
        return float(np.hypot(t.m11(), t.m12()))

    def _apply_scale(self, scale: float, centre: QPointF | None = None) -> None:
        fit = self._fit_scale()
        scale = float(np.clip(scale, min(fit / 4, 1.0), MAX_SCALE))
        self.setTransform(QTransform.fromScale(scale, scale))
        if centre is not None:
            self.centerOn(centre)
        self._set_smoothing()
        self.zoom_changed.emit(scale)

    def _fit_scale(self) -> float:
        if self.image_rect.isEmpty():
            return 1.0
        vp = self.viewport().rect()
        return min(vp.width() / self.image_rect.width(), vp.height() / self.image_rect.height())

    def fit(self) -> None:
        self._fitted = True
        if self.image_rect.isEmpty():
            return
        self._apply_scale(self._fit_scale(), self.image_rect.center())

    def fit_rect(self, rect: QRectF) -> None:
        """Show ``rect`` (scene px) whole, e.g. the VP triangle of the geometry view."""
        if rect.isEmpty():
            return self.fit()
        self._fitted = False
        vp = self.viewport().rect()
        scale = min(vp.width() / rect.width(), vp.height() / rect.height()) * 0.95
        # let the view scroll to the construction even when it reaches far off the photo
        self.scene().setSceneRect(
            self.scene()
            .sceneRect()
            .united(
                rect.adjusted(
                    -0.1 * rect.width(),
                    -0.1 * rect.height(),
                    0.1 * rect.width(),
                    0.1 * rect.height(),
                )
            )
        )
        self.setTransform(QTransform.fromScale(scale, scale))
        self.centerOn(rect.center())
        self._set_smoothing()
        self.zoom_changed.emit(scale)

    def zoom_1to1(self) -> None:
        self._fitted = False
        self._apply_scale(1.0, self.mapToScene(self.viewport().rect().center()))

    def zoom_by(self, factor: float) -> None:
        self._fitted = False
        self._apply_scale(
            self.current_scale() * factor, self.mapToScene(self.viewport().rect().center())
        )

    def _set_smoothing(self) -> None:
        # below 1:1 smooth the photo; at 1:1 and beyond show the real pixels
        self.setRenderHint(QPainter.SmoothPixmapTransform, self.current_scale() < 1.0)
        self.resetCachedContent()

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if self._fitted:
            self.fit()

    def wheelEvent(self, event) -> None:
        steps = event.angleDelta().y() / 120.0
        if steps == 0:
            return
        self._fitted = False
        old = self.current_scale()
        new = float(np.clip(old * 1.25**steps, min(self._fit_scale() / 4, 1.0), MAX_SCALE))
        # snap to 1:1 when crossing it, so the real pixels are one wheel step away
        if (old < 1.0 < new) or (old > 1.0 > new):
            new = 1.0
        f = new / old
        self.scale(f, f)  # anchored under the mouse
        self._set_smoothing()
        self.zoom_changed.emit(new)

    # --- painting ------------------------------------------------------------------------
    def drawBackground(self, painter: QPainter, rect: QRectF) -> None:
        super().drawBackground(painter, rect)
        if self.image is not None:
            painter.setRenderHint(QPainter.SmoothPixmapTransform, self.current_scale() < 1.0)
            painter.drawImage(self.image_rect, self.image)

    def drawForeground(self, painter: QPainter, rect: QRectF) -> None:
        super().drawForeground(painter, rect)
        vt = self.viewportTransform()
        vp = self.viewport().rect()
        exposed = vt.mapRect(rect)
        if self.labels.layout(vt, vp.width(), vp.height()) and not exposed.contains(QRectF(vp)):
            # labels moved: those outside this partial repaint must move too
            self.viewport().update()
        painter.save()
        painter.resetTransform()
        self.labels.paint(painter, exposed)
        painter.restore()

    def scrollContentsBy(self, dx: int, dy: int) -> None:
        # the labels stay inside the viewport: a scroll moves them differently from the photo,
        # so the scrolled pixels cannot be reused
        super().scrollContentsBy(dx, dy)
        self.viewport().update()

    # --- mouse ---------------------------------------------------------------------------
    def scene_point(self, view_pos: QPointF) -> QPointF:
        """Exact scene position of a (possibly fractional) viewport position: at high zoom a
        screen pixel is a fraction of an image pixel, so mapToScene(QPoint) would round."""
        inverse, _ = self.viewportTransform().inverted()
        return inverse.map(QPointF(view_pos))

    def _device_tolerance(self) -> float:
        return HIT_TOLERANCE_PX / max(self.current_scale(), 1e-9)

    def hit_handle(self, view_pos: QPointF) -> int | None:
        """Endpoint (0 or 1) of the selected line under ``view_pos``, if any."""
        if len(self.selected) != 1 or self.selected[0][0] not in AXES:
            return None
        seg = self.segment(*self.selected[0])
        best = None
        for k in (0, 1):
            p = self.mapFromScene(QPointF(seg[2 * k], seg[2 * k + 1]))
            d = np.hypot(p.x() - view_pos.x(), p.y() - view_pos.y())
            if d <= HIT_TOLERANCE_PX + 2 and (best is None or d < best[1]):
                best = (k, d)
        return None if best is None else best[0]

    def hit_line(self, scene_pos: QPointF) -> tuple[str, int] | None:
        """The line nearest ``scene_pos`` within the click tolerance (colours before grey)."""
        p = np.array([scene_pos.x(), scene_pos.y()])
        best = None
        for g in (*AXES, OUTLIER):
            segs = self._lines[g]
            if not len(segs) or not self.layers[g].isVisible():  # hidden (View menu): not picked
                continue
            d = point_segment_distance(p, segs)
            i = int(np.argmin(d))
            if d[i] <= self._device_tolerance() and (best is None or d[i] < best[2]):
                best = (g, i, d[i])
        return None if best is None else (best[0], best[1])

    def mousePressEvent(self, event) -> None:
        pos = event.position()
        scene_pos = self.scene_point(pos)
        if event.button() == Qt.MiddleButton:
            self._pan_from = pos.toPoint()
            return
        if event.button() != Qt.LeftButton or self.image is None:
            return super().mousePressEvent(event)
        self._press_pos = pos.toPoint()
        if self.draw_mode:
            self._draw_start = scene_pos
            self.rubber.setLine(scene_pos.x(), scene_pos.y(), scene_pos.x(), scene_pos.y())
            self.rubber.setPen(cosmetic_pen(AXIS_COLORS[self.draw_axis], 2.0))
            self.rubber.show()
            return
        k = self.hit_handle(pos)
        if k is not None:
            group, index = self.selected[0]
            self._gesture += 1
            self._drag = (group, index, k)
            self.setCursor(Qt.ClosedHandCursor)
            return
        self._pan_from = pos.toPoint()

    def mouseMoveEvent(self, event) -> None:
        pos = event.position()
        scene_pos = self.scene_point(pos)
        if self.image_rect.contains(scene_pos):
            self.cursor_moved.emit(scene_pos.x(), scene_pos.y())
        if self.loupe.isVisible():
            self.loupe.follow(scene_pos, pos.toPoint())
        if self._drag is not None:
            self.move_endpoint(scene_pos)
            return
        if self._draw_start is not None:
            a = self._draw_start
            self.rubber.setLine(a.x(), a.y(), scene_pos.x(), scene_pos.y())
            return
        if self._pan_from is not None:
            d = pos.toPoint() - self._pan_from
            self._pan_from = pos.toPoint()
            self.horizontalScrollBar().setValue(self.horizontalScrollBar().value() - d.x())
            self.verticalScrollBar().setValue(self.verticalScrollBar().value() - d.y())
            self._fitted = False
            return
        hover = self.hit_handle(pos) is not None
        self.viewport().setCursor(
            Qt.OpenHandCursor if hover else (Qt.CrossCursor if self.draw_mode else Qt.ArrowCursor)
        )

    def move_endpoint(self, scene_pos: QPointF) -> None:
        """Move the dragged endpoint to ``scene_pos`` (emits endpoint_dragged)."""
        group, index, k = self._drag
        seg = self.segment(group, index).copy()
        seg[2 * k], seg[2 * k + 1] = scene_pos.x(), scene_pos.y()
        if seg[0] == seg[2] and seg[1] == seg[3]:
            return  # a segment needs a length
        self.endpoint_dragged.emit(group, index, tuple(float(x) for x in seg), self._gesture)

    def mouseReleaseEvent(self, event) -> None:
        pos = event.position()
        scene_pos = self.scene_point(pos)
        if self._drag is not None:
            self._drag = None
            self.unsetCursor()
            self.drag_finished.emit()
            return
        if self._draw_start is not None:
            a = self._draw_start
            self._draw_start = None
            self.rubber.hide()
            if np.hypot(a.x() - scene_pos.x(), a.y() - scene_pos.y()) * self.current_scale() >= 4:
                self.line_drawn.emit(self.draw_axis, (a.x(), a.y(), scene_pos.x(), scene_pos.y()))
            return
        clicked = (
            self._press_pos is not None and (pos.toPoint() - self._press_pos).manhattanLength() < 4
        )
        self._pan_from = None
        self._press_pos = None
        if clicked and event.button() == Qt.LeftButton:
            hit = self.hit_line(scene_pos)
            self.line_clicked.emit(*(hit if hit else ("", -1)))
            return
        super().mouseReleaseEvent(event)

    # --- drag and drop of files ------------------------------------------------------------
    def dragEnterEvent(self, event) -> None:
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dragMoveEvent(self, event) -> None:
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        paths = [u.toLocalFile() for u in event.mimeData().urls() if u.isLocalFile()]
        if paths:
            event.acceptProposedAction()
            self.files_dropped.emit(paths)
