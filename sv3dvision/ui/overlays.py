"""Graphics items drawn over the photo on the canvas (scene units = image pixels).

Pixel convention (sv3dvision.core): pixel (i, j) has its centre at (i, j), so the photo
covers ``[-0.5, W-0.5] x [-0.5, H-0.5]`` in the scene. Lines use cosmetic pens (a width in
screen pixels whatever the zoom); markers and labels are drawn in device pixels by mapping
their anchor through the painter's transform, so they keep their size when zooming.

The labels of the points, measurements, VPs and horizon are not painted by
:class:`AnnotationItem` itself: it lists them (:meth:`AnnotationItem.label_requests`) and
:class:`LabelLayer` draws them over the view in device pixels, placed by
:func:`sv3dvision.ui.label_layout.place_labels` so that they do not cover one another, the
point markers or the viewport's edge.

While a point is dragged only what depends on it changes on screen: its marker and the
measurements through it (and the values of every label). Those are drawn by
:class:`LiveAnnotationItem`, uncached, over the rest, which :class:`AnnotationItem` keeps in
its device-pixel cache (redrawn only when something else changes, or on zoom); the labels
of the points whose anchor did not move keep their place (:meth:`LabelLayer.layout`).
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import (
    QColor,
    QFont,
    QFontMetrics,
    QPainter,
    QPainterPath,
    QPen,
    QPixmap,
    QPolygonF,
)
from PySide6.QtWidgets import QGraphicsItem

from ..app.presentation import AXIS_RGB
from ..app.translate import translate
from ..core import image_geometry
from ..core.label_layout import central_box, polyline_boxes
from .formatting import shown
from .label_layout import leader_end, place_labels, replace_labels
from .placement import LETTERS, draw_marker

AXIS_COLORS = {a: QColor(*rgb) for a, rgb in AXIS_RGB.items()}  # app.presentation: one map
OUTLIER_COLOR = QColor(160, 160, 160)
SELECTION_COLOR = QColor(255, 230, 0)
POINT_COLOR = QColor(255, 255, 255)
LABEL_BACKGROUND = QColor(0, 0, 0, 170)
POINT_LABEL_COLOR = QColor(230, 230, 230)
POINT_LABEL_BACKGROUND = QColor(0, 0, 0, 110)
HORIZON_COLOR = QColor(255, 170, 0)
HORIZON_BAND_COLOR = QColor(255, 170, 0, 170)  # the horizon's 95 % band: the same hue, fainter
LABEL_POINT_SIZE = 9.0
POINT_MARKER_PX = 5.0  # half-size of the box labels keep off round a point marker (r 4 + pen)
VP_MARKER_PX = 5.0  # the centre of a VP cross (its arms may be crossed)
CHI2_2DOF_95 = 5.991464547107979  # 95 % quantile of chi-square with 2 dof: the VP ellipse
# label keys of the evidence (measurements, points): placed first, the geometry's round them
EVIDENCE_LABELS = ("m", "p")
# where along the horizon its label may go (fractions of its length on the photo), in
# order of preference: near the edges, away from the subject of the photo
HORIZON_LABEL_AT = (0.125, 0.875, 0.0625, 0.9375, 0.25, 0.75)
HORIZON_CLEARANCE_PX = 60.0  # device px between the horizon's label anchor and any point
ARROW_HALF_WIDTH_PX = 9.0  # half the width of a VP's border arrow head: labels keep off it


def _inside(p, box) -> bool:
    return box[0] <= p[0] <= box[2] and box[1] <= p[1] <= box[3]


def cosmetic_pen(color: QColor, width: float = 1.5, style=Qt.SolidLine) -> QPen:
    pen = QPen(color, width, style)
    pen.setCosmetic(True)
    return pen


def view_scale(painter: QPainter) -> float:
    """Device pixels per scene unit of the painter's current transform."""
    t = painter.worldTransform()
    return math.hypot(t.m11(), t.m12()) or 1.0


def draw_label(
    painter: QPainter,
    anchor: QPointF,
    text: str,
    color: QColor,
    offset=(8, -8),
    background=QColor(0, 0, 0, 170),
) -> None:
    """Text at ``anchor`` (scene) + ``offset`` (device px), on a dark box for legibility."""
    device = painter.worldTransform().map(anchor)
    painter.save()
    painter.resetTransform()
    fm = painter.fontMetrics()
    rect = fm.boundingRect(text).adjusted(-3, -1, 3, 1)
    rect.moveBottomLeft((device + QPointF(*offset)).toPoint())
    paint_label_box(painter, rect, text, color, background)
    painter.restore()


def paint_label_box(painter: QPainter, rect, text: str, color: QColor, background: QColor) -> None:
    """A label: ``text`` centred on a rounded ``background`` box filling ``rect``."""
    painter.setPen(Qt.NoPen)
    painter.setBrush(background)
    painter.drawRoundedRect(rect, 3, 3)
    painter.setPen(color)
    painter.drawText(rect, Qt.AlignCenter, text)


def padded_bounds(segments: np.ndarray, frac: float, px: float) -> QRectF:
    """Bounding rect of segments ``(N, 4)`` (scene px) grown on every side by ``frac`` of
    its diagonal plus ``px``; empty for no segments."""
    if not len(segments):
        return QRectF()
    pts = np.asarray(segments, float).reshape(-1, 2)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    m = frac * float(np.hypot(*(hi - lo))) + px
    return QRectF(lo[0] - m, lo[1] - m, hi[0] - lo[0] + 2 * m, hi[1] - lo[1] + 2 * m)


class SegmentLayer(QGraphicsItem):
    """Many segments as ONE cached QPainterPath stroked with a cosmetic pen.

    Thousands of QGraphicsLineItems would cost a scene-index update each; one path is built
    once per change (~1 µs per segment) and drawn in a single call.
    """

    def __init__(self, color: QColor, width: float = 1.5, z: float = 1.0):
        super().__init__()
        self._pen = cosmetic_pen(color, width)
        self._path = QPainterPath()
        self._rect = QRectF()
        self.segments = np.zeros((0, 4))
        self.setZValue(z)
        # drawn once into a device-pixel cache: while one line is dragged, only its own
        # direction's path is stroked again; the other layers are blitted
        self.setCacheMode(QGraphicsItem.DeviceCoordinateCache)

    def set_segments(self, segments: np.ndarray) -> None:
        """segments : (N, 4) ``(u1, v1, u2, v2)`` scene px."""
        segments = np.asarray(segments, float).reshape(-1, 4)
        self.prepareGeometryChange()
        path = QPainterPath()
        move, line = path.moveTo, path.lineTo
        for u1, v1, u2, v2 in segments.tolist():
            move(u1, v1)
            line(u2, v2)
        self.segments = segments
        self._path = path
        self._rect = padded_bounds(segments, 0.02, 20.0)  # room for the pen at any zoom
        self.update()

    def boundingRect(self) -> QRectF:
        return self._rect

    def paint(self, painter: QPainter, option, widget=None) -> None:
        painter.setPen(self._pen)
        painter.setBrush(Qt.NoBrush)
        painter.drawPath(self._path)


class SelectionItem(QGraphicsItem):
    """The selected line(s), highlighted, with square handles on the endpoints of the
    one that can be dragged."""

    HANDLE = 5.0  # half-size of a handle, device px

    def __init__(self):
        super().__init__()
        self.setZValue(10)
        self.segments = np.zeros((0, 4))
        self.handles = False
        self._rect = QRectF()

    def set_segments(self, segments: np.ndarray, handles: bool) -> None:
        self.prepareGeometryChange()
        self.segments = np.asarray(segments, float).reshape(-1, 4)
        self.handles = handles
        # handles are device-sized; 60 px covers them down to 1/6 zoom
        self._rect = padded_bounds(self.segments, 0.0, 60.0)
        self.update()

    def boundingRect(self) -> QRectF:
        return self._rect

    def paint(self, painter: QPainter, option, widget=None) -> None:
        if not len(self.segments):
            return
        painter.setRenderHint(QPainter.Antialiasing, True)
        halo = cosmetic_pen(QColor(0, 0, 0, 200), 5.0)
        pen = cosmetic_pen(SELECTION_COLOR, 2.5)
        for pen_ in (halo, pen):
            painter.setPen(pen_)
            for u1, v1, u2, v2 in self.segments.tolist():
                painter.drawLine(QPointF(u1, v1), QPointF(u2, v2))
        if self.handles and len(self.segments) == 1:
            u1, v1, u2, v2 = self.segments[0]
            s = self.HANDLE / view_scale(painter)
            painter.setPen(cosmetic_pen(QColor(0, 0, 0), 1.5))
            painter.setBrush(SELECTION_COLOR)
            for u, v in ((u1, v1), (u2, v2)):
                painter.drawRect(QRectF(u - s, v - s, 2 * s, 2 * s))


def _ltrb(rect: QRectF) -> tuple[float, float, float, float]:
    """A QRectF as core.image_geometry's (left, top, right, bottom)."""
    return (rect.left(), rect.top(), rect.right(), rect.bottom())


def _camera(solution):
    return None if solution is None else solution.camera


class AnnotationItem(QGraphicsItem):
    """VPs (marker, 95 % ellipse, border arrow when off the image), horizon, points and
    measurements with their labels, from the latest Solution.

    The points that moved in the last change (a drag) are *live*: they, and the measurements
    through them, are drawn by :attr:`live_item` instead, so the cached drawing of the rest
    stays valid while they move. The labels show the live values of a drag
    (:meth:`set_live_values`) until the points move otherwise or a new solution comes."""

    def __init__(self):
        super().__init__()
        self.setZValue(5)
        self.setCacheMode(QGraphicsItem.DeviceCoordinateCache)
        self.image_rect = QRectF()
        self.vps: dict = {}  # axis -> VanishingPoint
        self.horizon_px: np.ndarray | None = None  # (M, 2) distorted px polyline
        self.horizon_band_px: list = []  # polylines (distorted px) of its 95 % band's edges
        self.points: dict = {}  # name -> (u, v)
        self.point_on: dict = {}  # name -> its constraint (the marker's shape and letter)
        self.measurements: list = []  # (label, [(u, v), ...], closed, point names)
        self.live_points: frozenset = frozenset()  # drawn by live_item, not cached
        self.live_values: dict = {}  # measurement id -> value, while a point is dragged
        self._live_at: dict | None = None  # the points the live values were computed for
        self.show_vps = True
        self.show_horizon = True
        self.show_points = True
        # callables giving more label requests, placed with these (the references' labels)
        self.label_providers: list = []
        self._solution = None
        self._project = None
        self._rect = QRectF()
        self.live_item = LiveAnnotationItem(self)

    def set_image_rect(self, rect: QRectF) -> None:
        self._solution = None  # the horizon is clipped to the photo: recompute it
        self.prepareGeometryChange()
        self.live_item.prepareGeometryChange()
        self.image_rect = QRectF(rect)
        self._rect = rect.adjusted(-rect.width(), -rect.height(), rect.width(), rect.height())
        self.update()
        self.live_item.update()

    def update_all(self) -> None:
        """Redraw everything (after a change of what is shown, e.g. ``show_points``)."""
        self.update()
        self.live_item.update()

    def set_content(self, solution, project) -> None:
        # what each VP needs on screen, computed once per solution (cov_xy costs a Jacobian)
        if solution is not self._solution:
            self._solution = solution
            self._set_vps(solution)
            cam, rect = _camera(solution), _ltrb(self.image_rect)
            self.horizon_px = image_geometry.horizon_polyline(cam, rect)
            self.horizon_band_px = image_geometry.horizon_band_polylines(cam, rect)
            self.live_values, self._live_at = {}, None
            changed = True
        else:
            changed = False
        self._project = project
        old_points, old_geometry = self.points, [m[1:] for m in self.measurements]
        if self._live_at is not None and (
            project is None
            or self._live_at.keys() != project.points.keys()
            or any(p.xy != self._live_at[n] for n, p in project.points.items())
        ):
            # the points moved since the live values were computed (the next move of a
            # drag, whose values follow; an undo after a drag)
            self.live_values, self._live_at = {}, None
        self._set_points(solution, project)
        geometry = [m[1:] for m in self.measurements]
        if (
            changed
            or old_points.keys() != self.points.keys()
            or [g[1:] for g in old_geometry] != [g[1:] for g in geometry]
        ):
            moved = None  # not (only) a move of points: everything is redrawn
        else:
            moved = frozenset(n for n, xy in self.points.items() if old_points[n] != xy)
        if moved is None or (moved and not moved <= self.live_points):
            # a new drag (or another change): the cache is redrawn once without the moving
            # points, which are drawn live from now on (all of it cached again otherwise)
            self.live_points = moved or frozenset()
            self.update()
            self.live_item.update()
        elif moved:
            self.live_item.update()  # the cached drawing of the rest stays valid

    def set_live_values(self, values: dict) -> None:
        """Values ``{measurement id: value}`` of a live re-evaluation for the points as they
        are now; the labels show them (with the σ of the last solve)."""
        self.live_values = dict(values)
        self._live_at = dict(self.points)
        self._set_points(self._solution, self._project)
        self.live_item.update()

    def _set_vps(self, solution) -> None:
        self.vps = {}
        if solution is not None:
            for axis, vp in solution.vanishing_points.items():
                xy = vp.xy
                finite = xy is not None and bool(np.all(np.isfinite(xy)))
                ell = (
                    image_geometry.ellipse_axes(vp.cov_xy, CHI2_2DOF_95)
                    if finite and vp.cov_xy is not None
                    else None
                )
                self.vps[axis] = (
                    np.asarray(xy, float) if finite else None,
                    ell,
                    np.asarray(vp.h, float),
                )

    def _set_points(self, solution, project) -> None:
        self.points = {n: p.xy for n, p in project.points.items()} if project is not None else {}
        self.point_on = {n: p.on for n, p in project.points.items()} if project else {}
        self.measurements = []
        if project is not None:
            results = {m.id: m for m in solution.measurements} if solution is not None else {}
            # a measurement the solve warns about carries the warning sign on its label
            warned = {p.where for p in solution.problems} if solution is not None else set()
            live = self.live_values
            for m in project.measurements:
                names = tuple(n for n in m.points if n in project.points)
                xy = [project.points[n].xy for n in names]
                r = results.get(m.id)
                if r is None:
                    value = "—"
                else:
                    v = live.get(m.id, r.value) if live else r.value
                    value = shown(v, r.sigma, r.unit)  # the display unit
                label = f"{m.label or m.id}: {value}"
                if m.id in warned:
                    label = f"\u26a0 {label}"
                self.measurements.append((label, xy, m.kind == "area", names))

    def boundingRect(self) -> QRectF:
        return self._rect

    def paint(self, painter: QPainter, option, widget=None) -> None:
        painter.setRenderHint(QPainter.Antialiasing, True)
        font = QFont(painter.font())
        font.setPointSizeF(9)
        painter.setFont(font)
        if self.show_horizon and self.horizon_band_px:
            # the 95 % band: thin, fainter dots, clipped to the photo (it is about the photo)
            painter.save()
            painter.setClipRect(self.image_rect)
            painter.setPen(cosmetic_pen(HORIZON_BAND_COLOR, 1.0, Qt.DotLine))
            for line in self.horizon_band_px:
                painter.drawPolyline(QPolygonF([QPointF(u, v) for u, v in line]))
            painter.restore()
        if self.show_horizon and self.horizon_px is not None:
            painter.setPen(cosmetic_pen(HORIZON_COLOR, 2.0, Qt.DashLine))
            painter.drawPolyline(QPolygonF([QPointF(u, v) for u, v in self.horizon_px]))
        if self.show_points:
            self._paint_measurements(painter, live=False)
        if self.show_vps:
            for axis, (xy, ell, h) in self.vps.items():
                self._paint_vp(painter, axis, xy, ell, h)

    def _paint_measurements(self, painter: QPainter, live: bool) -> None:
        """The measurements and point markers: those of the live points (``live``) or the
        others."""
        s = 1.0 / view_scale(painter)
        painter.setPen(cosmetic_pen(QColor(255, 255, 255, 220), 1.5))
        moving = self.live_points
        # the markers of the live measurements' points are drawn over their lines, live
        markers = set(moving)
        for label, xy, closed, names in self.measurements:
            if moving.isdisjoint(names):
                if live or len(xy) < 2:
                    continue
            else:
                markers.update(names)
                if not live or len(xy) < 2:
                    continue
            poly = QPolygonF([QPointF(u, v) for u, v in xy])
            painter.setBrush(Qt.NoBrush)
            if closed:
                painter.drawPolygon(poly)
            else:
                painter.drawPolyline(poly)
        painter.setBrush(QColor(255, 255, 255, 60))
        dark, light, r = cosmetic_pen(QColor(0, 0, 0), 3.0), cosmetic_pen(POINT_COLOR, 1.5), 4 * s
        for name, (u, v) in self.points.items():
            if live != (name in markers):
                continue
            on = self.point_on.get(name, "floor")  # the marker of its constraint
            painter.setPen(dark)
            draw_marker(painter, on, u, v, r)
            painter.setPen(light)
            draw_marker(painter, on, u, v, r)

    def _vp_arrow(self, axis: str, xy, h, s: float):
        """The arrow at the photo's border towards a VP off the photo or at infinity:
        (tip, unit direction, label) in scene px, or None (the VP is on the photo)."""
        rect = self.image_rect
        centre = np.array([rect.center().x(), rect.center().y()])
        if xy is not None:
            if rect.contains(QPointF(*xy)):
                return None
            direction = np.asarray(xy) - centre
            text = translate("Canvas", "VP {axis} off image ({u}, {v})").format(
                axis=axis, u=f"{xy[0]:.0f}", v=f"{xy[1]:.0f}"
            )
        else:
            # at infinity the VP is a direction; point the arrow the way the lines converge
            direction = np.asarray(h[:2], float)
            text = translate("Canvas", "VP {axis} at infinity").format(axis=axis)
        inner = rect.adjusted(12 * s, 12 * s, -12 * s, -12 * s)
        tip = image_geometry.border_point(_ltrb(inner), centre, direction)
        if tip is None:
            return None
        return tip, direction / np.hypot(*direction), text

    def _paint_vp(self, painter: QPainter, axis: str, xy, ell, h) -> None:
        color = AXIS_COLORS.get(axis, OUTLIER_COLOR)
        s = 1.0 / view_scale(painter)
        rect = self.image_rect
        if xy is not None:
            # an ellipse far larger than the photo says "unknown direction", not a place
            if ell is not None and max(ell[0], ell[1]) < 20 * (rect.width() + rect.height()):
                a, b, angle = ell
                painter.save()
                painter.translate(QPointF(*xy))
                painter.rotate(angle)
                painter.setPen(cosmetic_pen(color, 1.5))
                painter.setBrush(QColor(color.red(), color.green(), color.blue(), 50))
                painter.drawEllipse(QPointF(0, 0), max(a, 0.5 * s), max(b, 0.5 * s))
                painter.restore()
            p = QPointF(*xy)
            painter.setPen(cosmetic_pen(color, 2.0))
            r = 7 * s
            painter.drawLine(p - QPointF(r, 0), p + QPointF(r, 0))
            painter.drawLine(p - QPointF(0, r), p + QPointF(0, r))
        arrow = self._vp_arrow(axis, xy, h, s)
        if arrow is None:
            return
        tip, d, _ = arrow
        n = np.array([-d[1], d[0]])
        L, W = 26 * s, 9 * s
        base = tip - L * d
        head = QPolygonF(
            [
                QPointF(*tip),
                QPointF(*(base + 0.45 * L * d + W * n)),
                QPointF(*(base + 0.45 * L * d - W * n)),
            ]
        )
        painter.setPen(cosmetic_pen(QColor(0, 0, 0), 1.0))
        painter.setBrush(color)
        painter.drawPolygon(head)
        painter.setPen(cosmetic_pen(color, 3.0))
        painter.drawLine(QPointF(*base), QPointF(*(base + 0.5 * L * d)))

    # --- labels (drawn by LabelLayer over the view) ------------------------------------------
    def label_requests(self, scale: float) -> list[tuple]:
        """The labels to show at view scale ``scale`` (device px per scene px), most
        important first: ``(u, v, dx, dy, text, color, background, key)`` -- the anchor in
        scene px, moved by ``(dx, dy)`` device px (the base of a VP's border arrow), and
        what the label names (its text may change, e.g. a live value)."""
        if not self.isVisible():
            return []
        out = []
        s = 1.0 / max(scale, 1e-12)
        if self.show_vps:
            for axis, (xy, _, h) in self.vps.items():
                color = AXIS_COLORS.get(axis, OUTLIER_COLOR)
                if xy is not None:
                    out.append(
                        (
                            float(xy[0]),
                            float(xy[1]),
                            0.0,
                            0.0,
                            translate("Canvas", "VP {axis}").format(axis=axis),
                            color,
                            LABEL_BACKGROUND,
                            ("vp", axis),
                        )
                    )
                arrow = self._vp_arrow(axis, xy, h, s)
                if arrow is not None:
                    tip, d, text = arrow
                    out.append(
                        (
                            float(tip[0]),
                            float(tip[1]),
                            -26.0 * d[0],
                            -26.0 * d[1],
                            text,
                            color,
                            LABEL_BACKGROUND,
                            ("arrow", axis),
                        )
                    )
        if self.show_horizon and self.horizon_px is not None:
            u, v = self._horizon_anchor(s)
            out.append(
                (
                    float(u),
                    float(v),
                    0.0,
                    0.0,
                    translate("Canvas", "horizon"),
                    HORIZON_COLOR,
                    LABEL_BACKGROUND,
                    ("horizon",),
                )
            )
        if self.show_points:
            white = QColor(255, 255, 255)
            for k, (label, xy, _, _) in enumerate(self.measurements):
                if len(xy) >= 2:
                    n = len(xy)
                    u = sum(p[0] for p in xy) / n
                    v = sum(p[1] for p in xy) / n
                    out.append(
                        (float(u), float(v), 0.0, 0.0, label, white, LABEL_BACKGROUND, ("m", k))
                    )
            for provider in self.label_providers:
                out += provider()
            for name, (u, v) in self.points.items():
                out.append(
                    (
                        float(u),
                        float(v),
                        0.0,
                        0.0,
                        f"{name} \u00b7 {LETTERS.get(self.point_on.get(name), '?')}",
                        POINT_LABEL_COLOR,
                        POINT_LABEL_BACKGROUND,
                        ("p", name),
                    )
                )
        return out

    def _horizon_anchor(self, s: float) -> tuple[float, float]:
        """Where on the horizon its label goes: the first place of
        :data:`HORIZON_LABEL_AT` at least :data:`HORIZON_CLEARANCE_PX` device px (``s``
        scene px per device px) from every point and measured vertex, else the place
        farthest from them."""
        line = np.asarray(self.horizon_px, float)
        places = [line[min(len(line) - 1, int(f * len(line)))] for f in HORIZON_LABEL_AT]
        taken = [xy for _, pts, _, _ in self.measurements for xy in pts] if self.show_points else []
        if self.show_points:
            taken += list(self.points.values())
        if not taken:
            return float(places[0][0]), float(places[0][1])
        taken_arr = np.asarray(taken, float).reshape(-1, 2)
        clear = [float(np.min(np.hypot(*(taken_arr - p).T))) / s for p in places]
        k = next((k for k, c in enumerate(clear) if c >= HORIZON_CLEARANCE_PX), None)
        if k is None:
            k = int(np.argmax(clear))
        return float(places[k][0]), float(places[k][1])

    def markers(self) -> list[tuple[float, float, float]]:
        """``(u, v, half-size px)`` of the markers drawn (points, VP crosses): labels keep
        off them."""
        if not self.isVisible():
            return []
        out = []
        if self.show_points:
            out += [(float(u), float(v), POINT_MARKER_PX) for u, v in self.points.values()]
        if self.show_vps:
            out += [
                (float(xy[0]), float(xy[1]), VP_MARKER_PX)
                for xy, _, _ in self.vps.values()
                if xy is not None
            ]
        return out


class LiveAnnotationItem(QGraphicsItem):
    """The live points of an :class:`AnnotationItem` (those being dragged) and the
    measurements through them, drawn uncached over its cached drawing on every move."""

    def __init__(self, annotations: AnnotationItem):
        super().__init__()
        self.annotations = annotations
        self.setZValue(annotations.zValue() + 0.5)

    def boundingRect(self) -> QRectF:
        return self.annotations.boundingRect()

    def paint(self, painter: QPainter, option, widget=None) -> None:
        a = self.annotations
        if a.live_points and a.show_points and a.isVisible():
            painter.setRenderHint(QPainter.Antialiasing, True)
            a._paint_measurements(painter, live=True)


class LabelLayer:
    """Draws :meth:`AnnotationItem.label_requests` over an ImageCanvas in device pixels
    (``ImageCanvas.drawForeground``), without overlaps where there is room.

    The placement depends on the view (zoom, scroll, size), so the canvas repaints its whole
    viewport when it scrolls; it is recomputed only when a label, its anchor on screen or
    the viewport changed (a line drag repaints the view without moving any label). Labels
    whose anchor is off the viewport are not drawn.
    """

    def __init__(self, annotations: AnnotationItem):
        self.annotations = annotations
        self.font = QFont()
        self.font.setPointSizeF(LABEL_POINT_SIZE)
        self._metrics = QFontMetrics(self.font)
        self._sizes: dict[str, tuple[float, float]] = {}
        self._pixmaps: dict = {}  # labels drawn, see draw_placed
        self._key = None
        self.placed: list[
            tuple
        ] = []  # (box [4], leader, anchor (2,), text, color, background, key)

    def set_font(self, font: QFont) -> None:
        self.font = QFont(font)
        self.font.setPointSizeF(LABEL_POINT_SIZE)
        self._metrics = QFontMetrics(self.font)
        self._sizes = {}
        self._key = None
        self._pixmaps = {}

    def _size(self, text: str) -> tuple[float, float]:
        size = self._sizes.get(text)
        if size is None:
            if len(self._sizes) > 4096:  # live values make new texts on every move
                self._sizes = {}
            r = self._metrics.boundingRect(text).adjusted(-3, -1, 3, 1)
            size = self._sizes[text] = (float(r.width()), float(r.height()))
        return size

    def layout(self, transform, width: int, height: int) -> bool:
        """Place the labels for the view transform (scene -> viewport px) and viewport size;
        True when the placement changed. Labels whose anchor did not move on screen since
        the last placement keep their place (:func:`~.label_layout.replace_labels`)."""
        scale = math.hypot(transform.m11(), transform.m12()) or 1.0
        requests = self.annotations.label_requests(scale)
        markers = self.annotations.markers()
        m11, m12, m21, m22, dx, dy = (
            transform.m11(),
            transform.m12(),
            transform.m21(),
            transform.m22(),
            transform.dx(),
            transform.dy(),
        )
        kept, anchors = [], []
        for u, v, ox, oy, text, color, background, key in requests:
            x = m11 * u + m21 * v + dx + ox
            y = m12 * u + m22 * v + dy + oy
            if -2.0 <= x <= width + 2.0 and -2.0 <= y <= height + 2.0:
                kept.append((text, color, background, key))
                anchors.append((round(x, 2), round(y, 2)))
        obstacles = []
        for u, v, r in markers:
            x, y = m11 * u + m21 * v + dx, m12 * u + m22 * v + dy
            if -r <= x <= width + r and -r <= y <= height + r:
                obstacles.append(
                    (round(x - r, 2), round(y - r, 2), round(x + r, 2), round(y + r, 2))
                )
        for u, v, ox, oy, _, _, _, key in requests:
            if key[0] == "arrow":  # a VP's border arrow: from its tip to its base (the anchor)
                x, y = m11 * u + m21 * v + dx, m12 * u + m22 * v + dy
                r = ARROW_HALF_WIDTH_PX
                obstacles.append(
                    (
                        round(min(x, x + ox) - r, 2),
                        round(min(y, y + oy) - r, 2),
                        round(max(x, x + ox) + r, 2),
                        round(max(y, y + oy) + r, 2),
                    )
                )
        state = (width, height, tuple(anchors), tuple(k[0] for k in kept), tuple(obstacles))
        if state == self._key:
            return False
        same_view = self._key is not None and self._key[:2] == (width, height)
        self._key = state
        before = {p[6]: p for p in self.placed} if same_view else {}
        self.placed = []
        if kept:
            sizes = [self._size(k[0]) for k in kept]
            previous = []
            for k, a in zip(kept, anchors):
                p = before.get(k[3])
                previous.append((p[0], p[1]) if p is not None and p[2] == a else None)
            boxes, leader = self._place(
                transform, width, height, kept, anchors, sizes, obstacles, previous
            )
            self.placed = [
                (boxes[i].tolist(), bool(leader[i]), anchors[i], *kept[i]) for i in range(len(kept))
            ]
        return True

    def _place(self, transform, width, height, kept, anchors, sizes, obstacles, previous):
        """The evidence first: the labels of points and measurements are placed round the
        markers; then the labels of the scene's geometry (VPs, their border arrows, the
        horizon) round those, off the measured lines and off the middle of the photo (where
        its subject usually is), unless what they name is there."""
        viewport = (1.0, 1.0, width - 1.0, height - 1.0)
        n = len(kept)
        boxes, leader = np.zeros((n, 4)), np.zeros(n, bool)
        evidence = [i for i in range(n) if kept[i][3][0] in EVIDENCE_LABELS]
        geometry = [i for i in range(n) if kept[i][3][0] not in EVIDENCE_LABELS]
        centre = self._centre_box(transform) if geometry else None
        # (labels, keep off the middle of the photo): the geometry's anchored outside the
        # middle keep off it, those of a VP inside it are placed by what they name
        groups = [
            (evidence, False),
            ([i for i in geometry if centre is None or not _inside(anchors[i], centre)], True),
            ([i for i in geometry if centre is not None and _inside(anchors[i], centre)], False),
        ]
        keep_off = list(obstacles)
        for k, (idx, off_centre) in enumerate(groups):
            if k == 1:  # from here on: off the evidence's labels and lines too
                keep_off += boxes[evidence].tolist() + self._geometry_keep_off(transform)
            if not idx:
                continue
            off = keep_off + [centre] if off_centre else keep_off
            b, lead = replace_labels(
                [anchors[i] for i in idx],
                [sizes[i] for i in idx],
                viewport,
                np.asarray(off, float).reshape(-1, 4),
                [previous[i] for i in idx],
            )
            boxes[idx], leader[idx] = b, lead
            if k >= 1:
                keep_off += b.tolist()
        return boxes, leader

    def _centre_box(self, transform):
        """The middle third of the photo in device px, or None without a photo."""
        rect = self.annotations.image_rect
        if rect.isEmpty():
            return None
        r = transform.mapRect(rect)
        return central_box((r.left(), r.top(), r.right(), r.bottom()))

    def _geometry_keep_off(self, transform) -> list:
        """Boxes along the measured lines and polygons in device px (the labels of the
        scene's geometry keep off the evidence)."""
        a = self.annotations
        if not a.show_points:
            return []
        lines = []
        for _, xy, closed, _ in a.measurements:
            if len(xy) < 2:
                continue
            line = [(q.x(), q.y()) for q in (transform.map(QPointF(u, v)) for u, v in xy)]
            if closed:
                line.append(line[0])
            lines.append(line)
        return polyline_boxes(lines).tolist()

    def paint(self, painter: QPainter, exposed: QRectF) -> None:
        """Draw the placed labels that meet ``exposed`` (device px) on a painter in device
        coordinates."""
        draw_placed(painter, self.font, self.placed, exposed, self._pixmaps)

    def place_in(
        self, requests, transform, width: float, height: float, keep_off=()
    ) -> list[tuple]:
        """Labels of ``requests`` (:meth:`AnnotationItem.label_requests`) placed afresh for
        another view of the scene (the loupe): ``transform`` maps scene px to its device
        px, ``width`` x ``height``; ``keep_off`` boxes (device px) stay clear. Returns
        placed labels as :attr:`placed`."""
        kept, anchors = [], []
        for u, v, ox, oy, text, color, background, key in requests:
            pt = transform.map(QPointF(u, v))
            x, y = pt.x() + ox, pt.y() + oy
            if 0.0 <= x <= width and 0.0 <= y <= height:
                kept.append((text, color, background, key))
                anchors.append((x, y))
        if not kept:
            return []
        boxes, leader = place_labels(
            anchors,
            [self._size(k[0]) for k in kept],
            (1.0, 1.0, width - 1.0, height - 1.0),
            list(keep_off),
        )
        return [
            (boxes[i].tolist(), bool(leader[i]), anchors[i], *kept[i]) for i in range(len(kept))
        ]


def _label_pixmap(
    font: QFont, text: str, color: QColor, background: QColor, w: float, h: float, ratio: float
) -> QPixmap:
    """A label's box and text drawn once (over the photo it composites exactly as drawn
    directly: source-over is associative)."""
    pm = QPixmap(math.ceil(w * ratio), math.ceil(h * ratio))
    pm.setDevicePixelRatio(ratio)
    pm.fill(Qt.transparent)
    p = QPainter(pm)
    p.setRenderHint(QPainter.Antialiasing, True)
    p.setFont(font)
    paint_label_box(p, QRectF(0, 0, w, h), text, color, background)
    p.end()
    return pm


def draw_placed(
    painter: QPainter, font: QFont, placed, exposed: QRectF, pixmaps: dict | None = None
) -> None:
    """Draw placed labels (:attr:`LabelLayer.placed`) that meet ``exposed`` on a painter in
    device coordinates: a rounded dark box with the text, a leader line to the anchor of a
    label put away from it.

    pixmaps : a cache of the labels drawn (text, colours -> QPixmap) kept by the caller:
    a label whose text was drawn the previous time too is drawn from it (~10x cheaper than
    laying out its text again); one new on each call (a live value) is drawn directly."""
    painter.setFont(font)
    painter.setRenderHint(QPainter.Antialiasing, True)
    x0, y0, x1, y1 = exposed.left(), exposed.top(), exposed.right(), exposed.bottom()
    if pixmaps is not None:
        seen = pixmaps.setdefault("seen", set())
        now = set()
        ratio = painter.device().devicePixelRatioF() if painter.device() is not None else 1.0
        if len(pixmaps) > 1024:  # long sessions: drop the lot now and then
            pixmaps.clear()
            pixmaps["seen"] = seen
    for box, leader, anchor, text, color, background, _ in placed:
        bx0, by0, bx1, by1 = box
        if leader:
            ex, ey = leader_end(anchor, box)
            bx0, by0 = min(bx0, anchor[0]), min(by0, anchor[1])
            bx1, by1 = max(bx1, anchor[0]), max(by1, anchor[1])
        if bx1 < x0 or bx0 > x1 or by1 < y0 or by0 > y1:
            continue
        if leader:
            pen = QPen(QColor(color.red(), color.green(), color.blue(), 200), 1.0)
            painter.setPen(pen)
            painter.drawLine(QPointF(*anchor), QPointF(ex, ey))
        w, h = box[2] - box[0], box[3] - box[1]
        if pixmaps is not None:
            key = (text, color.rgba(), background.rgba(), w, h, ratio)
            now.add(key)
            pm = pixmaps.get(key)
            if pm is None and key in seen:
                pm = pixmaps[key] = _label_pixmap(font, text, color, background, w, h, ratio)
            if pm is not None:
                # on whole pixels: a blit, never resampled (the view smooths below 1:1)
                painter.drawPixmap(QPointF(round(box[0]), round(box[1])), pm)
                continue
        rect = QRectF(box[0], box[1], w, h)
        painter.setPen(Qt.NoPen)
        painter.setBrush(background)
        painter.drawRoundedRect(rect, 3, 3)
        painter.setPen(color)
        painter.drawText(rect, Qt.AlignCenter, text)
    if pixmaps is not None:
        pixmaps["seen"] = now
