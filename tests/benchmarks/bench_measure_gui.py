"""Live update time while a point is dragged, with 50 measurements (target <= 16 ms).

Run by hand (not collected by pytest):
    xvfb-run -a python tests/benchmarks/bench_measure_gui.py [--moves 200] [--measurements 50] [--point NAME]

The sample project gets measurements up to ``--measurements`` (distances, heights, areas and
angles over its points; 7 = the sample's own). One update is what the GUI thread does per
mouse move of a drag of a *reference* point (so the camera position and every value
change; ``--point NAME`` drags another, whose move changes only the values through it;
the first move, which redraws the cached overlays without the dragged point, is the max): the undoable move command, the live re-evaluation (sv3dvision.model.live), the
table's model update and the canvas's content, as the main window does them on the change
(``ImageCanvas.set_solution`` on the controller's notification, ``set_live_values`` on
the tools' signal); then one pass of the event loop (processEvents) paints what changed,
as after a real mouse move: the table's changed cells and the canvas (1400x900, the photo
fitted): the photo with its overlays (point markers, measurement polygons, VPs, horizon)
and their labels placed so they do not overlap. The canvas's share is timed inside its
paintEvent. Printed: per-stage and total times (median, 95th percentile, max), wall and
GUI-thread CPU, and the time of the full solve run once on release.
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
from sv3dvision.ui.measure_tools import MeasureTools  # noqa: E402
from sv3dvision.ui.measurement_table import MeasurementTable  # noqa: E402
from sv3dvision.ui.window.document import qimage_from_bgr  # noqa: E402

N_MEASUREMENTS = 50


def with_measurements(project, n: int) -> None:
    names = list(project.points)
    floor = [n for n in names if project.points[n].on == "floor"]
    tops = [n for n in names if project.points[n].on == "vertical_line"]
    extra = []
    for a, b in itertools.combinations(names, 2):
        extra.append(Measurement(f"d_{a}_{b}", "distance", (a, b)))
    for t in tops:
        extra.append(Measurement(f"h_{t}", "height", (project.points[t].through, t)))
    for k in range(0, len(floor) - 2, 1):
        extra.append(Measurement(f"area_{k}", "area", tuple(floor[k : k + 3])))
        extra.append(Measurement(f"angle_{k}", "angle", tuple(floor[k : k + 3])))
    extra = extra[::3] + extra[1::3]
    while len(project.measurements) < n and extra:
        project.measurements.append(extra.pop())


class TimedCanvas(ImageCanvas):
    """The canvas, timing its paint events (wall and thread CPU, ms, summed per update)."""

    def __init__(self):
        super().__init__()
        self.wall = self.cpu = 0.0

    def paintEvent(self, event) -> None:
        t, c = time.perf_counter(), time.thread_time()
        super().paintEvent(event)
        self.wall += 1e3 * (time.perf_counter() - t)
        self.cpu += 1e3 * (time.thread_time() - c)


def stats(ms: list[float]) -> str:
    a = np.array(ms)
    return f"median {np.median(a):6.2f}  p95 {np.percentile(a, 95):6.2f}  max {a.max():6.2f} ms"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=200)
    ap.add_argument("--measurements", type=int, default=N_MEASUREMENTS)
    ap.add_argument(
        "--point",
        help="the point dragged (default: one of the first reference, "
        "so every value changes; another point changes only the values through it)",
    )
    args = ap.parse_args(argv)
    app = QApplication.instance() or QApplication([])
    loaded = load_project(resource_path("samples", "room.project.json"))
    project = loaded.project
    with_measurements(project, args.measurements)
    controller = Controller(project)
    table = MeasurementTable(controller)
    table.resize(1400, 900)
    table.show()
    canvas = TimedCanvas()
    canvas.resize(1400, 900)
    canvas.show()
    canvas.set_image(qimage_from_bgr(loaded.image.bgr()))
    canvas.set_solution(controller.solution, project)

    def on_change(c, change):  # what MainWindow._on_change does for the canvas
        if change.kind in ("project", "edit", "undo", "redo"):
            canvas.set_solution(c.solution, c.project)

    controller.subscribe(on_change)
    tools = MeasureTools(controller, canvas)
    tools.liveValues.connect(table.model.set_live_values)
    if hasattr(canvas, "set_live_values"):
        tools.liveValues.connect(canvas.set_live_values)
    app.processEvents()
    canvas.fit()
    app.processEvents()
    name = args.point or project.references[0].points[1]
    x0, y0 = project.points[name].xy
    kind = "reference point" if any(name in r.points for r in project.references) else "point"
    print(
        f"{len(project.measurements)} measurements, {len(project.points)} points; dragging "
        f"{kind} {name} over {args.moves} moves"
    )
    tools.drag_start(name)
    app.processEvents()
    t_move, t_table, t_canvas, t_total = [], [], [], []
    c_move, c_table, c_canvas, c_total = [], [], [], []
    for k in range(args.moves):
        xy = (x0 + 3.0 * np.sin(k / 10.0), y0 + 2.0 * np.cos(k / 13.0))
        canvas.wall = canvas.cpu = 0.0
        t0, c0 = time.perf_counter(), time.thread_time()
        tools.drag_move(xy)
        t1, c1 = time.perf_counter(), time.thread_time()
        app.processEvents()  # paints the table's changed cells and the canvas
        t2, c2 = time.perf_counter(), time.thread_time()
        t_move.append(1e3 * (t1 - t0))
        c_move.append(1e3 * (c1 - c0))
        t_canvas.append(canvas.wall)
        c_canvas.append(canvas.cpu)
        t_table.append(1e3 * (t2 - t1) - canvas.wall)
        c_table.append(1e3 * (c2 - c1) - canvas.cpu)
        t_total.append(1e3 * (t2 - t0))
        c_total.append(1e3 * (c2 - c0))
    t0 = time.perf_counter()
    tools.drag_end()
    t_solve = 1e3 * (time.perf_counter() - t0)
    assert not table.model.live and len(table.model.rows) == len(project.measurements)
    for title, wall, cpu in (
        ("move + live values + table model + canvas content", t_move, c_move),
        ("table repaint (rest of the event loop)", t_table, c_table),
        ("canvas repaint (overlays and labels)", t_canvas, c_canvas),
        ("total per update (target <= 16 ms)", t_total, c_total),
    ):
        print(f"  {title}")
        print(f"      wall {stats(wall)}")
        print(f"      CPU  {stats(cpu)}")
    print(f"  full solve with σ on release: {t_solve:8.1f} ms (once per drag)")
    return 0 if np.median(c_total) <= 16.0 else 1


if __name__ == "__main__":
    sys.exit(main())
