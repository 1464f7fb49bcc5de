"""For educators: "show the geometry" — the construction behind the calibration.

On the photo (:class:`GeometryItem`), step by step: (1) the lines of each direction meet at
its vanishing point; (2) the three VPs form a triangle; (3) its altitudes meet at the
principal point (the orthocentre); (4) the horizon joins the two horizontal VPs; (5) the
focal length is the radius of the sphere of view, ``f^2 = -(v_i - p)·(v_j - p)`` for any
two orthogonal VPs. The construction lives in *undistorted* pixels, like the VPs.

Beside it (:class:`GaussianSphere`): each line's interpretation-plane normal
``n ∝ K^T l`` (camera frame) on the unit sphere, coloured by direction. The normals of one
direction lie on the great circle orthogonal to that direction (its VP), which is what the
clustering finds.
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QPainter, QPainterPath, QPen, QPolygonF
from PySide6.QtWidgets import QCheckBox, QComboBox, QGraphicsItem, QLabel, QVBoxLayout, QWidget

from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..core import AXES
from ..core.frames import undistort_pixels
from .formatting import fixed
from .overlays import AXIS_COLORS, OUTLIER_COLOR, cosmetic_pen, draw_label, view_scale

STEPS = (  # shown as translate("GeometryPanel", step)
    QT_TRANSLATE_NOOP("GeometryPanel", "All steps"),
    QT_TRANSLATE_NOOP("GeometryPanel", "1. Lines of a direction meet at its vanishing point"),
    QT_TRANSLATE_NOOP("GeometryPanel", "2. The vanishing points form a triangle"),
    QT_TRANSLATE_NOOP("GeometryPanel", "3. Its altitudes meet at the principal point"),
    QT_TRANSLATE_NOOP("GeometryPanel", "4. The horizon joins the horizontal vanishing points"),
    QT_TRANSLATE_NOOP("GeometryPanel", "5. The focal length is the radius of the sphere of view"),
)
MAX_RAYS_PER_AXIS = 300  # rays drawn to each VP (the longest lines), to stay legible


def foot_of_altitude(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Foot of the perpendicular from ``a`` onto the line through ``b`` and ``c``."""
    d = c - b
    return b + d * float(np.dot(a - b, d) / max(np.dot(d, d), 1e-300))


class GeometryItem(QGraphicsItem):
    """The construction drawn over the photo for the chosen step (0 = all)."""

    def __init__(self):
        super().__init__()
        self.setZValue(8)
        self.step = 0
        self.vps: dict[str, np.ndarray] = {}
        self.pp: np.ndarray | None = None
        self.f: float | None = None
        self.mode = ""
        self.horizon: np.ndarray | None = None
        self.rays: dict[str, QPainterPath] = {}
        self._rect = QRectF()
        self.hide()

    def set_content(self, solution, lines: dict, image_rect: QRectF) -> None:
        self.prepareGeometryChange()
        r = image_rect
        self._rect = r.adjusted(-3 * r.width(), -3 * r.height(), 3 * r.width(), 3 * r.height())
        self.vps, self.rays, self.pp, self.f, self.horizon = {}, {}, None, None, None
        if solution is None:
            self.update()
            return
        cam = solution.camera
        for a, vp in solution.vanishing_points.items():
            xy = vp.xy
            if xy is not None and np.all(np.isfinite(xy)):
                self.vps[a] = np.asarray(xy, float)
        for a, xy in self.vps.items():
            segs = np.asarray(lines.get(a, ()), float).reshape(-1, 4)
            if cam is not None and (cam.k1 or cam.k2) and len(segs):
                segs = undistort_pixels(
                    segs.reshape(-1, 2), cam.f, cam.cx, cam.cy, cam.k1, cam.k2
                ).reshape(-1, 4)
            if len(segs) > MAX_RAYS_PER_AXIS:
                length = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
                segs = segs[np.argsort(-length)[:MAX_RAYS_PER_AXIS]]
            path = QPainterPath()
            for u1, v1, u2, v2 in segs.tolist():
                # from the endpoint farther from the VP, through the segment, to the VP
                far = (
                    (u1, v1)
                    if math.hypot(u1 - xy[0], v1 - xy[1]) > math.hypot(u2 - xy[0], v2 - xy[1])
                    else (u2, v2)
                )
                path.moveTo(*far)
                path.lineTo(*xy)
            self.rays[a] = path
        if cam is not None:
            self.pp = np.array([cam.cx, cam.cy])
            self.f = cam.f
            self.mode = cam.mode
            self.horizon = np.asarray(cam.horizon, float)
        self.update()

    def construction_rect(self, image_rect: QRectF, limit: float = 6.0) -> QRectF:
        """The photo and the finite VPs within ``limit`` photo sizes of it: what to show."""
        rect = QRectF(image_rect)
        reach = image_rect.adjusted(
            -limit * image_rect.width(),
            -limit * image_rect.height(),
            limit * image_rect.width(),
            limit * image_rect.height(),
        )
        for xy in self.vps.values():
            if reach.contains(QPointF(*xy)):
                rect = rect.united(QRectF(xy[0] - 1, xy[1] - 1, 2, 2))
        if self.pp is not None and self.f is not None and math.isfinite(self.f):
            circle = QRectF(self.pp[0] - self.f, self.pp[1] - self.f, 2 * self.f, 2 * self.f)
            if reach.contains(circle):
                rect = rect.united(circle)
        return rect

    def set_step(self, step: int) -> None:
        self.step = step
        self.update()

    def boundingRect(self) -> QRectF:
        return self._rect

    def _shown(self, k: int) -> bool:
        return self.step == 0 or self.step >= k

    def paint(self, painter: QPainter, option, widget=None) -> None:
        painter.setRenderHint(QPainter.Antialiasing, True)
        s = 1.0 / view_scale(painter)
        white = QColor(255, 255, 255)
        if self._shown(1):
            for a, path in self.rays.items():
                c = QColor(AXIS_COLORS[a])
                c.setAlpha(110)
                painter.setPen(cosmetic_pen(c, 1.0))
                painter.drawPath(path)
        tri = [self.vps[a] for a in AXES if a in self.vps]
        if self._shown(2) and len(tri) == 3:
            painter.setPen(cosmetic_pen(white, 2.0))
            painter.setBrush(Qt.NoBrush)
            painter.drawPolygon(QPolygonF([QPointF(*p) for p in tri]))
        if self._shown(3) and self.pp is not None:
            if len(tri) == 3 and self.mode == "3vp":
                painter.setPen(cosmetic_pen(QColor(255, 0, 255), 1.5, Qt.DashLine))
                for i in range(3):
                    a, b, c = tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]
                    foot = foot_of_altitude(a, b, c)
                    painter.drawLine(QPointF(*a), QPointF(*foot))
                    # extend to the orthocentre when it lies beyond the foot
                    painter.drawLine(QPointF(*foot), QPointF(*self.pp))
            p = QPointF(*self.pp)
            painter.setPen(cosmetic_pen(QColor(255, 0, 255), 2.5))
            r = 9 * s
            painter.drawEllipse(p, r, r)
            painter.drawLine(p - QPointF(r, r), p + QPointF(r, r))
            painter.drawLine(p - QPointF(r, -r), p + QPointF(r, -r))
            what = (
                "principal point (orthocentre)"
                if self.mode == "3vp"
                else "principal point (assumed)"
            )
            draw_label(
                painter, p, f"{what} ({self.pp[0]:.1f}, {self.pp[1]:.1f})", QColor(255, 120, 255)
            )
        if self._shown(4) and self.horizon is not None:
            a, b, c = self.horizon
            rect = self._rect
            if abs(b) >= abs(a):
                p1 = QPointF(rect.left(), -(a * rect.left() + c) / b)
                p2 = QPointF(rect.right(), -(a * rect.right() + c) / b)
            else:
                p1 = QPointF(-(b * rect.top() + c) / a, rect.top())
                p2 = QPointF(-(b * rect.bottom() + c) / a, rect.bottom())
            painter.setPen(cosmetic_pen(QColor(255, 170, 0), 2.0))
            painter.drawLine(p1, p2)
        if self._shown(5) and self.pp is not None and self.f is not None and math.isfinite(self.f):
            painter.setPen(cosmetic_pen(QColor(0, 230, 230), 2.0))
            painter.setBrush(Qt.NoBrush)
            painter.drawEllipse(QPointF(*self.pp), self.f, self.f)
            # the radius up and to the left, away from the principal point's label
            end = self.pp + self.f * np.array([-math.sqrt(0.5), -math.sqrt(0.5)])
            painter.drawLine(QPointF(*self.pp), QPointF(*end))
            draw_label(
                painter,
                QPointF(*end),
                f"radius f = {self.f:.1f} px",
                QColor(0, 230, 230),
                offset=(-60, -6),
            )
        for a, xy in self.vps.items():
            painter.setPen(cosmetic_pen(AXIS_COLORS[a], 2.0))
            painter.setBrush(AXIS_COLORS[a])
            painter.drawEllipse(QPointF(*xy), 5 * s, 5 * s)
            draw_label(painter, QPointF(*xy), f"VP {a}", AXIS_COLORS[a])


def interpretation_normals(segments: np.ndarray, K: np.ndarray) -> np.ndarray:
    """(N, 3) unit normals (camera frame) of the planes through the camera centre and each
    undistorted segment ``(u1, v1, u2, v2)``: ``n ∝ K^T (p1 × p2)``."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    ones = np.ones((len(segs), 1))
    l = np.cross(np.hstack([segs[:, :2], ones]), np.hstack([segs[:, 2:], ones]))
    n = l @ K  # rows: (K^T l)^T
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(norm > 0, norm, 1.0)


class GaussianSphere(QWidget):
    """The unit sphere seen along the optical axis: the normals of the lines, coloured by
    direction, and for each solved direction its great circle (where its normals must lie)."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setMinimumSize(200, 200)
        self.normals: dict[str, np.ndarray] = {}
        self.directions: dict[str, np.ndarray] = {}
        self.note = ""

    def set_content(self, solution, lines: dict, outliers, width: int, height: int) -> None:
        cam = solution.camera if solution is not None else None
        if cam is not None:
            K, k1, k2 = cam.K, cam.k1, cam.k2
            self.directions = {a: cam.R[:, i] for i, a in enumerate(AXES)}
            self.note = translate("GeometryPanel", "f = {f} px (solved)").format(f=fixed(cam.f, 0))
        else:
            f = 0.9 * max(width, height, 1)
            K = np.array([[f, 0, (width - 1) / 2], [0, f, (height - 1) / 2], [0, 0, 1.0]])
            k1 = k2 = 0.0
            self.directions = {}
            self.note = translate(
                "GeometryPanel", "no camera yet: f assumed {factor} × image side"
            ).format(factor=fixed(0.9, 1))
        self.normals = {}
        groups = dict(lines)
        groups["outlier"] = outliers
        for g, segs in groups.items():
            segs = np.asarray(segs, float).reshape(-1, 4)
            if not len(segs):
                continue
            if k1 or k2:
                segs = undistort_pixels(
                    segs.reshape(-1, 2), K[0, 0], K[0, 2], K[1, 2], k1, k2
                ).reshape(-1, 4)
            self.normals[g] = interpretation_normals(segs, K)
        self.update()

    def paintEvent(self, event) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.Antialiasing, True)
        p.fillRect(self.rect(), QColor(35, 35, 38))
        side = min(self.width(), self.height()) - 24
        r = side / 2
        cx, cy = self.width() / 2, self.height() / 2 + 6

        def to_screen(v):  # orthographic, front hemisphere (n_z >= 0), y down like the image
            v = v if v[2] >= 0 else -v
            return QPointF(cx + r * v[0], cy + r * v[1])

        p.setPen(QPen(QColor(120, 120, 120), 1))
        p.setBrush(QColor(50, 50, 55))
        p.drawEllipse(QPointF(cx, cy), r, r)
        for a, d in self.directions.items():
            # great circle {n : n·d = 0}, front half
            b1 = np.cross(d, [1.0, 0, 0] if abs(d[0]) < 0.9 else [0, 1.0, 0])
            b1 /= np.linalg.norm(b1)
            b2 = np.cross(d, b1)
            t = np.linspace(0, 2 * np.pi, 181)
            pts = np.outer(np.cos(t), b1) + np.outer(np.sin(t), b2)
            pts = pts[pts[:, 2] >= 0]
            p.setPen(QPen(AXIS_COLORS[a], 1.2, Qt.DashLine))
            if len(pts) > 1:  # a dotted circle: no ordering of the half needed
                p.drawPoints(QPolygonF([QPointF(cx + r * x, cy + r * y) for x, y, _ in pts]))
        for g, n in self.normals.items():
            color = QColor(AXIS_COLORS.get(g, OUTLIER_COLOR))
            color.setAlpha(200)
            p.setPen(Qt.NoPen)
            p.setBrush(color)
            for v in n[:3000]:
                p.drawEllipse(to_screen(v), 2.5, 2.5)
        for a, d in self.directions.items():
            q = to_screen(d)
            p.setPen(QPen(QColor(0, 0, 0), 1))
            p.setBrush(AXIS_COLORS[a])
            p.drawRect(QRectF(q.x() - 4, q.y() - 4, 8, 8))
            p.setPen(AXIS_COLORS[a])
            p.drawText(q + QPointF(6, -4), a)
        p.setPen(QColor(200, 200, 200))
        p.drawText(
            QRectF(4, 2, self.width() - 8, 16),
            Qt.AlignLeft,
            translate("GeometryPanel", "Gaussian sphere: line normals; ■ directions"),
        )
        p.drawText(QRectF(4, self.height() - 16, self.width() - 8, 16), Qt.AlignLeft, self.note)
        p.end()


class GeometryPanel(QWidget):
    """The switch and the step chooser of the construction, and the Gaussian sphere."""

    shown_changed = Signal(bool)
    step_changed = Signal(int)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.show_box = QCheckBox(translate("GeometryPanel", "Show the geometry on the photo"))
        self.show_box.toggled.connect(self.shown_changed.emit)
        self.steps = QComboBox()
        self.steps.addItems([translate("GeometryPanel", s) for s in STEPS])
        self.steps.currentIndexChanged.connect(self.step_changed.emit)
        self.caption = QLabel("")
        self.caption.setWordWrap(True)
        self.sphere = GaussianSphere()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.show_box)
        layout.addWidget(self.steps)
        layout.addWidget(self.caption)
        layout.addWidget(self.sphere, 1)

    def set_sphere(self, solution, lines: dict, outliers, width: int, height: int) -> None:
        """What the Gaussian sphere shows (:meth:`GaussianSphere.set_content`)."""
        self.sphere.set_content(solution, lines, outliers, width, height)

    def set_shown(self, on: bool) -> None:
        """Tick the switch without emitting shown_changed (the window's action moved)."""
        self.show_box.blockSignals(True)
        self.show_box.setChecked(on)
        self.show_box.blockSignals(False)

    def set_caption(self, solution) -> None:
        cam = solution.camera if solution is not None else None
        if cam is None:
            self.caption.setText(
                translate(
                    "GeometryPanel",
                    "No camera yet: at least two directions with two lines each are needed.",
                )
            )
            return
        how = (
            translate("GeometryPanel", "the orthocentre of the VP triangle")
            if cam.mode == "3vp"
            else translate("GeometryPanel", "assumed (2-VP mode)")
            if cam.mode == "2vp"
            else translate("GeometryPanel", "known (locked)")
        )
        self.caption.setText(
            translate(
                "GeometryPanel",
                "Principal point ({cx}, {cy}) px is {how}; "
                "focal length f = {f} px, the radius of the sphere of view.",
            ).format(cx=fixed(cam.cx, 1), cy=fixed(cam.cy, 1), how=how, f=fixed(cam.f, 1))
        )
