"""Live update time while a point is dragged, with 50 measurements (target <= 16 ms).

Run by hand (not collected by pytest):
    QT_QPA_PLATFORM=offscreen python tests/benchmarks/bench_measure_gui.py [--moves 200]

The sample project gets measurements up to 50 (distances, heights, areas and angles over its
points). One update is what the GUI does per mouse move of a drag of a *reference* point (so
the camera position and every value change): the undoable move command, the live
re-evaluation (sv3dvision.model.live), the table's model update and the repaint of the
table view (processEvents), and the canvas: the photo with its overlays (point markers,
measurement polygons, VPs, horizon) and their labels placed so they do not overlap, as
the main window refreshes it on each move (``ImageCanvas.set_solution`` and a synchronous
repaint of its viewport, 1400x900, the photo fitted). Printed: per-stage and total times
(median, 95th percentile, max), and the time of the full solve run once on release.
"""
from __future__ import annotations

import argparse
import itertools
import os
import sys
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))  # this checkout's package

import numpy as np  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from sv3dvision.io.project import load_project  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402
from sv3dvision.model.project import Measurement  # noqa: E402
from sv3dvision.resources import resource_path  # noqa: E402
from sv3dvision.ui.canvas import ImageCanvas  # noqa: E402
from sv3dvision.ui.main_window import qimage_from_bgr  # noqa: E402
from sv3dvision.ui.measure_tools import MeasureTools  # noqa: E402
from sv3dvision.ui.measurement_table import MeasurementTable  # noqa: E402

N_MEASUREMENTS = 50


def with_fifty_measurements(project) -> None:
    names = list(project.points)
    floor = [n for n in names if project.points[n].on == "floor"]
    tops = [n for n in names if project.points[n].on == "vertical_line"]
    extra = []
    for a, b in itertools.combinations(names, 2):
        extra.append(Measurement(f"d_{a}_{b}", "distance", (a, b)))
    for t in tops:
        extra.append(Measurement(f"h_{t}", "height", (project.points[t].through, t)))
    for k in range(0, len(floor) - 2, 1):
        extra.append(Measurement(f"area_{k}", "area", tuple(floor[k:k + 3])))
        extra.append(Measurement(f"angle_{k}", "angle", tuple(floor[k:k + 3])))
    extra = extra[::3] + extra[1::3]
    while len(project.measurements) < N_MEASUREMENTS and extra:
        project.measurements.append(extra.pop())


def stats(ms: list[float]) -> str:
    a = np.array(ms)
    return f"median {np.median(a):6.2f}  p95 {np.percentile(a, 95):6.2f}  max {a.max():6.2f} ms"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=200)
    args = ap.parse_args(argv)
    app = QApplication.instance() or QApplication([])
    loaded = load_project(resource_path("samples", "room.project.json"))
    project = loaded.project
    with_fifty_measurements(project)
    controller = Controller(project)
    table = MeasurementTable(controller)
    table.resize(1400, 900)
    table.show()
    canvas = ImageCanvas()
    canvas.resize(1400, 900)
    canvas.show()
    canvas.set_image(qimage_from_bgr(loaded.image.bgr()))
    canvas.set_solution(controller.solution, project)
    tools = MeasureTools(controller, canvas)
    tools.liveValues.connect(table.model.set_live_values)
    app.processEvents()
    canvas.fit()
    canvas.viewport().repaint()
    name = project.references[0].points[1]
    x0, y0 = project.points[name].xy
    print(f"{len(project.measurements)} measurements, {len(project.points)} points; dragging "
          f"reference point {name} over {args.moves} moves")
    tools.drag_start(name)
    t_move, t_eval, t_canvas, t_total, cpu_canvas, cpu_total = [], [], [], [], [], []
    for k in range(args.moves):
        xy = (x0 + 3.0 * np.sin(k / 10.0), y0 + 2.0 * np.cos(k / 13.0))
        t0, c0 = time.perf_counter(), time.thread_time()
        tools.drag_move(xy)
        t1 = time.perf_counter()
        app.processEvents()  # the table repaints its changed cells
        t2, c2 = time.perf_counter(), time.thread_time()
        canvas.set_solution(controller.solution, project)  # what MainWindow._on_change does
        canvas.viewport().repaint()
        t3, c3 = time.perf_counter(), time.thread_time()
        cpu_canvas.append(1e3 * (c3 - c2))
        cpu_total.append(1e3 * (c3 - c0))
        t_move.append(1e3 * (t1 - t0))
        t_eval.append(1e3 * (t2 - t1))
        t_canvas.append(1e3 * (t3 - t2))
        t_total.append(1e3 * (t3 - t0))
    t0 = time.perf_counter()
    tools.drag_end()
    t_solve = 1e3 * (time.perf_counter() - t0)
    assert not table.model.live and len(table.model.rows) == len(project.measurements)
    print(f"  move + live re-evaluation + table model: {stats(t_move)}")
    print(f"  table repaint (processEvents):           {stats(t_eval)}")
    print(f"  canvas overlays and labels repaint:      {stats(t_canvas)}")
    print(f"  total per update:                        {stats(t_total)}   (target <= 16 ms)")
    print(f"  GUI-thread CPU per update: canvas median {np.median(cpu_canvas):6.2f} ms, "
          f"total median {np.median(cpu_total):6.2f} ms (less noisy than wall time)")
    print(f"  full solve with σ on release:            {t_solve:8.1f} ms (once per drag)")
    return 0 if np.median(t_total) <= 16.0 else 1


if __name__ == "__main__":
    sys.exit(main())
