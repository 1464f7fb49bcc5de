"""The labels of the vanishing points and the horizon keep off the evidence (issue 14 item
6): the points' and measurements' labels are placed first, and the geometry's labels keep
off them, off the measured lines and off the middle of the photo."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QRectF
from PySide6.QtGui import QTransform

from sv3dvision.core.label_layout import central_box, overlap_area, polyline_boxes


def _layer():
    from sv3dvision.ui.app import create_app
    from sv3dvision.ui.overlays import AnnotationItem, LabelLayer

    create_app()
    a = AnnotationItem()
    a.set_image_rect(QRectF(-0.5, -0.5, 800, 600))
    return a, LabelLayer(a)


def _placed(layer, kind):
    return [p for p in layer.placed if p[6][0] == kind]


def test_vp_label_keeps_off_a_measured_line_and_the_measurement_label_keeps_its_place():
    a, layer = _layer()
    # VP Y far to the right at mid-height: its border arrow's label sits at the right edge
    a.vps = {"Y": (np.array([5000.0, 300.0]), None, np.array([5000.0, 300.0, 1.0]))}
    line = [(610.0, 250.0), (780.0, 330.0)]  # a measured line through where it would go
    a.measurements = [("d1: 1.23 ± 0.02 m", line, False, ("P1", "P2"))]
    a.points = {"P1": line[0], "P2": line[1]}
    assert layer.layout(QTransform(), 800, 600)
    arrow = _placed(layer, "arrow")
    assert arrow, layer.placed
    box = np.asarray(arrow[0][0], float)[None, :]
    assert overlap_area(box, polyline_boxes([line]))[0] == 0.0
    others = np.asarray([p[0] for p in layer.placed if p[6][0] in ("m", "p")], float)
    assert overlap_area(box, others)[0] == 0.0
    # the measurement's label is where it would be without the VP: beside its anchor
    m = _placed(layer, "m")[0]
    assert not m[1]  # no leader: it was not pushed away


def test_geometry_labels_keep_off_the_middle_of_the_photo():
    a, layer = _layer()
    # zoomed out: the photo is 240 x 180 device px, a long arrow label at its left edge would
    # reach into its middle
    a.vps = {"X": (np.array([-9000.0, 300.0]), None, np.array([-9000.0, 300.0, 1.0]))}
    t = QTransform.fromScale(0.3, 0.3)
    assert layer.layout(t, 800, 600)
    centre = np.asarray(central_box((0.0, 0.0, 240.0, 180.0)), float)[None, :]
    for p in layer.placed:
        assert p[6][0] in ("arrow", "vp")
        assert overlap_area(np.asarray(p[0], float)[None, :], centre)[0] == 0.0


def test_horizon_label_moves_along_the_horizon_away_from_points():
    a, layer = _layer()
    a.horizon_px = np.column_stack([np.linspace(0, 799, 200), np.full(200, 250.0)])
    first = a.horizon_px[int(0.125 * 200)]
    a.points = {"P1": (float(first[0]) + 5.0, 255.0)}
    requests = {r[7]: r for r in a.label_requests(1.0)}
    u, v = requests[("horizon",)][:2]
    assert np.hypot(u - first[0] - 5.0, v - 255.0) >= 60.0
    a.points = {}
    requests = {r[7]: r for r in a.label_requests(1.0)}
    assert requests[("horizon",)][0] == float(first[0])  # the usual place when it is free


def test_polyline_boxes_cover_the_whole_line():
    boxes = polyline_boxes([[(0.0, 0.0), (100.0, 0.0)]], half=4.0, step=10.0)
    assert len(boxes) == 11 and boxes[:, 0].min() == -4.0 and boxes[:, 2].max() == 104.0
    assert np.allclose(central_box((0, 0, 90, 30)), (30.0, 10.0, 60.0, 20.0))


def test_no_label_covers_a_vp_border_arrow():
    a, layer = _layer()
    a.vps = {"Y": (np.array([-5000.0, 300.0]), None, np.array([-5000.0, 300.0, 1.0]))}
    # a measurement whose label would sit on the arrow at the left edge
    line = [(20.0, 330.0), (60.0, 330.0)]
    a.measurements = [("table_top_area: 0.753 ± 0.025 m²", line, False, ("P1", "P2"))]
    a.points = {"P1": line[0], "P2": line[1]}
    assert layer.layout(QTransform(), 800, 600)
    ((u, v, ox, oy, *_),) = [r for r in a.label_requests(1.0) if r[7][0] == "arrow"]
    arrow = np.array(
        [[min(u, u + ox) - 9, min(v, v + oy) - 9, max(u, u + ox) + 9, max(v, v + oy) + 9]]
    )
    for p in layer.placed:
        assert overlap_area(np.asarray(p[0], float)[None, :], arrow)[0] == 0.0, p[3]
