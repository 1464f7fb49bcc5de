"""The canvas while a point is dragged: only what depends on the point is drawn live, the
rest from the cache, and nothing shown is stale after zoom, scroll, undo/redo, moves and
deletions (the drawn pixels and the placed labels are compared with a canvas built afresh
on the same state)."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPointF, Qt
from PySide6.QtGui import QImage

from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.model.project import Point
from sv3dvision.resources import resource_path
from sv3dvision.ui.canvas import ImageCanvas
from sv3dvision.ui.label_layout import place_labels, replace_labels
from sv3dvision.ui.measure_tools import MeasureTools
from sv3dvision.ui.window.document import qimage_from_bgr


def _intersect(a, b) -> bool:
    return min(a[2], b[2]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[1], b[1])


@pytest.fixture
def rig(qtbot):
    loaded = load_project(resource_path("samples", "room.project.json"))
    controller = Controller(loaded.project)
    image = qimage_from_bgr(loaded.image.bgr())

    def make():
        canvas = ImageCanvas()
        qtbot.addWidget(canvas)
        canvas.resize(900, 600)
        canvas.show()
        canvas.set_image(image)
        canvas.set_solution(controller.solution, controller.project)
        return canvas

    canvas = make()
    controller.subscribe(
        lambda c, ch: (
            canvas.set_solution(c.solution, c.project)
            if ch.kind in ("project", "edit", "undo", "redo", "solved")
            else None
        )
    )
    tools = MeasureTools(controller, canvas)
    tools.liveValues.connect(canvas.set_live_values)
    return controller, canvas, tools, make


def _frame(canvas) -> QImage:
    return canvas.viewport().grab().toImage().convertToFormat(QImage.Format_RGB32)


def _labels(canvas) -> dict:
    return {p[6]: p[3] for p in canvas.labels.placed}


def _same_as_fresh(canvas, make, tools=None) -> None:
    """The canvas shows what a new canvas on the same state shows (labels' texts; pixels
    where the labels are not, their places may differ after a drag)."""
    fresh = make()
    if tools is not None:  # the same tool feedback (the selected point's ring)
        twin = MeasureTools(tools.controller, fresh)
        twin.select_point(tools.selected_point)
    fresh.setTransform(canvas.transform())
    fresh.horizontalScrollBar().setValue(canvas.horizontalScrollBar().value())
    fresh.verticalScrollBar().setValue(canvas.verticalScrollBar().value())
    a = canvas.annotations
    fresh.annotations.live_values = dict(a.live_values)
    fresh.annotations._live_at = a._live_at
    fresh.annotations._set_points(a._solution, a._project)
    img, ref = _frame(canvas), _frame(fresh)
    assert _labels(canvas) == _labels(fresh)
    # the overlays (markers and lines), away from every label box of either canvas
    x = np.frombuffer(img.constBits(), np.uint8).reshape(img.height(), -1, 4)[:, : img.width()]
    y = np.frombuffer(ref.constBits(), np.uint8).reshape(ref.height(), -1, 4)[:, : ref.width()]
    mask = np.ones(x.shape[:2], bool)
    for c in (canvas, fresh):
        for box, _leader, anchor, *_ in c.labels.placed:
            x0, y0 = int(min(box[0], anchor[0])) - 2, int(min(box[1], anchor[1])) - 2
            x1, y1 = int(max(box[2], anchor[0])) + 3, int(max(box[3], anchor[1])) + 3
            mask[max(y0, 0) : max(y1, 0), max(x0, 0) : max(x1, 0)] = False
    diff = np.abs(x.astype(int) - y.astype(int)).max(axis=2)
    assert mask.mean() > 0.5
    bad = np.argwhere((diff > 40) & mask)
    if len(bad) >= 20:
        canvas.viewport().grab().save("/tmp/t_canvas.png")
        fresh.viewport().grab().save("/tmp/t_fresh.png")
    assert len(bad) < 20, (len(bad), bad[:10].tolist(), bad.max(axis=0).tolist())


def test_a_drag_draws_the_moving_point_live_and_keeps_the_rest_cached(rig):
    controller, canvas, tools, make = rig
    project = controller.project
    name = project.references[0].points[1]
    through = {m.id for m in project.measurements if name in m.points}
    assert through and len(through) < len(project.measurements)
    canvas.viewport().repaint()
    x0, y0 = project.points[name].xy
    tools.drag_start(name)
    values = tools.drag_move((x0 + 4.0, y0 - 3.0))
    canvas.viewport().repaint()
    a = canvas.annotations
    assert a.live_points == {name}
    # the labels show the live values of the drag (σ of the last solve), not the solve's
    texts = _labels(canvas)
    solved = {m.id: m.value for m in controller.solution.measurements}
    for k, (label, _, _, _names) in enumerate(a.measurements):
        mid = label.split(":")[0]
        if values.get(mid) is not None and abs(values[mid] - solved[mid]) > 1e-3:
            assert f"{values[mid]:.3f}"[:4] in texts[("m", k)]
    _same_as_fresh(canvas, make, tools)
    # a later move: only the live item changes; the static labels keep their boxes
    static = {
        p[6]: p[0]
        for p in canvas.labels.placed
        if p[6] != ("p", name) and not (p[6][0] == "m" and set(a.measurements[p[6][1]][3]) & {name})
    }
    tools.drag_move((x0 + 9.0, y0 + 5.0))
    canvas.viewport().repaint()
    moved = {p[6]: p[0] for p in canvas.labels.placed if p[6] in static}
    same = sum(np.allclose(static[k][1::2], moved[k][1::2]) for k in static)
    assert same >= 0.8 * len(static)
    boxes = [p[0] for p in canvas.labels.placed]
    assert not any(
        _intersect(boxes[i], boxes[j]) for i in range(len(boxes)) for j in range(i + 1, len(boxes))
    )
    _same_as_fresh(canvas, make, tools)
    tools.drag_end()  # re-solves: everything drawn again, cached, from the new solution
    canvas.viewport().repaint()
    assert not a.live_values
    _same_as_fresh(canvas, make, tools)


def test_undo_redo_delete_zoom_and_scroll_after_a_drag_show_the_new_state(rig):
    controller, canvas, tools, make = rig
    controller.auto_solve = False  # the live values stay until something else moves
    project = controller.project
    name = next(n for n in project.points if any(n in m.points for m in project.measurements))
    x0, y0 = project.points[name].xy
    tools.drag_start(name)
    tools.drag_move((x0 + 6.0, y0 + 2.0))
    tools.drag_end()
    canvas.viewport().repaint()
    assert canvas.annotations.live_values
    _same_as_fresh(canvas, make, tools)
    controller.undo()  # the point goes back: the live values are stale, the solve's shown
    canvas.viewport().repaint()
    assert not canvas.annotations.live_values
    assert project.points[name].xy == (x0, y0)
    _same_as_fresh(canvas, make, tools)
    controller.redo()
    canvas.viewport().repaint()
    _same_as_fresh(canvas, make, tools)
    # a plain move (not a drag) of another point, then a deletion
    other = next(n for n in project.points if n != name)
    u, v = project.points[other].xy
    controller.apply(commands.move_point(other, (u + 3.0, v - 2.0)))
    canvas.viewport().repaint()
    _same_as_fresh(canvas, make, tools)
    mid = project.measurements[0].id
    controller.apply(commands.remove_measurement(mid))
    canvas.viewport().repaint()
    assert all(not p[3].startswith(f"{mid}:") for p in canvas.labels.placed)
    _same_as_fresh(canvas, make, tools)
    # a point added, then deleted: its marker and label come and go
    controller.apply(commands.add_point("P_new", Point(xy=(u + 40.0, v + 30.0), on="floor")))
    canvas.viewport().repaint()
    assert ("p", "P_new") in _labels(canvas)
    _same_as_fresh(canvas, make, tools)
    controller.apply(commands.remove_point("P_new"))
    canvas.viewport().repaint()
    assert ("p", "P_new") not in _labels(canvas)
    _same_as_fresh(canvas, make, tools)
    canvas.zoom_by(2.0)
    canvas.viewport().repaint()
    _same_as_fresh(canvas, make, tools)
    canvas.horizontalScrollBar().setValue(canvas.horizontalScrollBar().value() + 120)
    canvas.verticalScrollBar().setValue(canvas.verticalScrollBar().value() - 60)
    canvas.viewport().repaint()
    _same_as_fresh(canvas, make, tools)


def test_replace_labels_keeps_unmoved_labels_and_places_the_moved_round_them():
    viewport = (0.0, 0.0, 600.0, 400.0)
    anchors = np.array([(100, 100), (300, 200), (310, 205), (500, 300)], float)
    sizes = np.array([(80, 16), (120, 16), (90, 16), (60, 16)], float)
    boxes, leader = place_labels(anchors, sizes, viewport)
    # label 2 moves next to label 0; label 1 gets longer text
    anchors2 = anchors.copy()
    anchors2[2] = (104, 104)
    sizes2 = sizes.copy()
    sizes2[1, 0] = 140
    previous = [(boxes[i], leader[i]) if i != 2 else None for i in range(4)]
    boxes2, _ = replace_labels(anchors2, sizes2, viewport, None, previous)
    np.testing.assert_allclose(boxes2[[0, 3]], boxes[[0, 3]])
    assert boxes2[1][1] == boxes[1][1] and boxes2[1][2] - boxes2[1][0] == 140
    assert (boxes2[1][0] == boxes[1][0]) or (boxes2[1][2] == boxes[1][2])  # same side
    assert not any(_intersect(boxes2[i], boxes2[j]) for i in range(4) for j in range(i + 1, 4))
    # a kept box that now covers an obstacle (the dragged marker) is placed again
    marker = np.array([[boxes[3][0] + 5, boxes[3][1] + 2, boxes[3][0] + 15, boxes[3][1] + 12]])
    boxes3, _ = replace_labels(
        anchors, sizes, viewport, marker, [(boxes[i], leader[i]) for i in range(4)]
    )
    assert not _intersect(boxes3[3], marker[0])
    np.testing.assert_allclose(boxes3[:3], boxes[:3])


def test_the_loupe_shows_the_labels_of_what_it_magnifies(rig):
    from PySide6.QtCore import QPoint

    controller, canvas, tools, make = rig
    name, point = next(iter(controller.project.points.items()))
    u, v = point.xy
    canvas.loupe.show()
    canvas.loupe.follow(QPointF(u + 2.0, v + 1.0), QPoint(5, 500))
    canvas.loupe.grab()
    placed = canvas.loupe.placed
    texts = [p[3] for p in placed]
    assert f"{name} \u00b7 F" in texts  # the point's name and its constraint's letter
    size, c = canvas.loupe.SIZE, canvas.loupe.SIZE / 2
    for box, *_ in placed:
        assert 0 <= box[0] and box[2] <= size and 0 <= box[1] and box[3] <= size
        assert not _intersect(box, (c - 14, c - 14, c + 14, c + 14))
    # far from every point and measurement: no label
    canvas.loupe.follow(QPointF(-2000.0, -2000.0), QPoint(5, 500))
    canvas.loupe.grab()
    assert not [p for p in canvas.loupe.placed if p[6][0] in ("p", "m")]


def test_detached_tools_let_go_of_the_canvas_and_the_controller(rig, qtbot):
    controller, canvas, tools, _ = rig
    forwarded = []
    tools.projectChanged.connect(forwarded.append)
    assert tools.overlay.scene() is canvas.scene()
    tools.detach()
    assert tools.overlay.scene() is None
    controller.apply(commands.move_point("person_head", (1000.0, 300.0)))
    assert forwarded == []  # no longer subscribed
    # a press on a point is the canvas's own again (the tools no longer filter it)
    tools.set_tool("floor")
    n = len(controller.project.points)
    xy = controller.project.points["rug_0"].xy
    qtbot.mouseClick(canvas.viewport(), Qt.LeftButton, pos=canvas.mapFromScene(QPointF(*xy)))
    assert len(controller.project.points) == n and not tools.dragging
