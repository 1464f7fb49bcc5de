"""Run by tests/ui/test_view3d.py in a child process with a real (Xvfb) X display: drives the
QtInteractor-based View3D on the sample and prints a JSON report on the last line.

Usage: python view3d_child.py [SCREENSHOT.png]
"""

from __future__ import annotations

import json
import sys

import numpy as np
from PySide6.QtCore import QPoint, Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.resources import resource_path
from sv3dvision.ui.view3d import REBUILD_DELAY_MS, View3D


def _wait_for(condition, timeout_ms: int = 10 * REBUILD_DELAY_MS + 5000) -> bool:
    """Process events until ``condition()`` holds (True) or the time is up (False)."""
    waited = 0
    while not condition() and waited < timeout_ms:
        QTest.qWait(20)
        waited += 20
    return bool(condition())


def _overview(view) -> dict:
    """How the overview shows the model (the solved points, measurements and faces; the
    camera and the floor grid may be cut off): the share of its points inside the render
    window, the largest share of the window's width or height it spans, and whether the
    value labels lie inside the window without overlapping one another."""
    from sv3dvision.ui import scene3d

    ren = view.plotter.renderer
    w, h = view.plotter.render_window.GetSize()
    inside, xy = [], []
    for X in scene3d.model_points(view.items):
        ren.SetWorldPoint(*X, 1.0)
        ren.WorldToDisplay()
        x, y, z = ren.GetDisplayPoint()
        inside.append(0.0 <= x <= w and 0.0 <= y <= h and 0.0 < z < 1.0)
        xy.append((x, y))
    xy = np.array(xy)
    fill = float(np.max((xy.max(axis=0) - xy.min(axis=0)) / np.array([w, h])))
    callouts = view.actors["labels:measurements"]
    view.plotter.render()  # the labels are laid out before each render
    b = callouts.boxes
    labels_inside = bool(np.all(b[:, :2] >= 0) and np.all(b[:, 2] <= w) and np.all(b[:, 3] <= h))
    ow = np.minimum(b[:, None, 2], b[None, :, 2]) - np.maximum(b[:, None, 0], b[None, :, 0])
    oh = np.minimum(b[:, None, 3], b[None, :, 3]) - np.maximum(b[:, None, 1], b[None, :, 1])
    overlap = (ow > 0) & (oh > 0)
    np.fill_diagonal(overlap, False)
    return {
        "inside": float(np.mean(inside)),
        "fill": fill,
        "n_labels": len(b),
        "labels_inside": labels_inside,
        "labels_overlap": bool(overlap.any()),
    }


def main() -> None:
    app = QApplication([])
    loaded = load_project(resource_path("samples", "room.project.json"))
    controller = Controller(loaded.project)
    rgb = np.ascontiguousarray(loaded.image.bgr()[..., ::-1])
    view = View3D(controller, rgb)
    view.resize(1000, 700)
    view.show()
    QTest.qWaitForWindowExposed(view)
    app.processEvents()
    out: dict = {"platform": app.platformName()}
    out["textured"] = "texture" in dict((n, k) for n, _, k in view.items)["camera_image"]
    out["actors"] = sorted(view.actors)

    # picking: each visible point is found at its own display position; a real click too
    names = list(controller.solution.points)
    found = {}
    for name in names:
        x, y = view.display_position(name)
        found[name] = view.point_at(x, y)
    out["picked_self"] = sum(found[n] == n for n in names)
    out["n_points"] = len(names)
    picked = []
    view.pointPicked.connect(picked.append)
    target = "person_head"
    x, y = view.display_position(target)
    widget = view.plotter.interactor
    ratio = widget.devicePixelRatioF()
    pos = QPoint(round(x / ratio), round(widget.height() - y / ratio))
    QTest.mouseClick(widget, Qt.LeftButton, Qt.NoModifier, pos)
    app.processEvents()
    out["clicked"] = picked

    # views
    view.look("Z")
    out["z_parallel"] = bool(view.plotter.camera.parallel_projection)
    view.look("camera")
    out["camera_distance"] = float(
        np.linalg.norm(np.subtract(view.plotter.camera.position, controller.solution.camera.C))
    )
    view.look("overview")
    for mode in ("wireframe", "shaded", "textured"):
        view.set_mode(mode)
        app.processEvents()
    # follows the controller: a new measurement appears after the solve
    controller.apply(
        commands.add_measurement(
            type(controller.project.measurements[0])("extra", "distance", ("rug_0", "person_feet"))
        )
    )
    out["rebuilt_at_once"] = "measurement:extra" in view.actors  # merged: not before the delay
    out["follows"] = _wait_for(lambda: "measurement:extra" in view.actors)
    # held (a drag in the main window): no rebuild until released
    view.hold = lambda: True
    controller.apply(
        commands.add_measurement(
            type(controller.project.measurements[0])("held", "distance", ("rug_1", "person_feet"))
        )
    )
    QTest.qWait(REBUILD_DELAY_MS + 300)
    out["rebuilt_while_held"] = "measurement:held" in view.actors
    view.hold = None
    out["rebuilt_after_hold"] = _wait_for(lambda: "measurement:held" in view.actors)
    # the dock at the bottom is short and wide: the overview is framed again for its shape
    view.look("overview")
    view.resize(900, 240)
    QTest.qWait(300)
    app.processEvents()
    out["overview_short_wide"] = _overview(view)
    view.resize(320, 700)  # narrower: without framing again its sides would be cut off
    QTest.qWait(300)
    app.processEvents()
    out["overview_tall_narrow"] = _overview(view)
    view.resize(1000, 700)
    QTest.qWait(300)
    view.set_highlight(["person_height"])
    QTest.qWait(REBUILD_DELAY_MS + 300)
    if len(sys.argv) > 1:
        view.grab().save(sys.argv[1])
    view.close()
    print(json.dumps(out))


if __name__ == "__main__":
    main()
