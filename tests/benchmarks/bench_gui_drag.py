"""Time per frame of a point drag in the real window with many points (issue 12: "a GUI
drag with 1,000 points still <= 16 ms per frame").

Run by hand (pytest does not collect tests/benchmarks), from the repository root::

    python tests/benchmarks/bench_gui_drag.py                # 1,000 points, 60 moves
    python tests/benchmarks/bench_gui_drag.py --points 2000 --moves 100

The bundled sample with ``--points`` extra floor points and as many distances between
consecutive ones is opened in the main window (Qt offscreen, 1366 x 768, the 3-D dock as
the window makes it), solved, and then the reference point ``door_open_BR`` (it changes the
scale, hence every value) is dragged with real mouse events on the canvas. A frame is one
mouse move handled (the live re-evaluation of every point and value with the last camera,
the table's live values, the overlays) plus a synchronous repaint of the canvas and the
events that follow; the background solve after the release is not part of a frame. Prints
the median, 95th percentile and worst frame, and the time of the solve after the release.
Timings are noisy on a shared machine: compare runs made together.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

SAMPLES = ROOT / "resources" / "samples"
DRAGGED = "door_open_BR"


def project_with_points(folder: Path, n: int) -> Path:
    """The sample project with ``n`` more floor points (the floor in front of the camera,
    pixels (200..1700, 700..1040)) and a distance between each consecutive pair."""
    doc = json.loads((SAMPLES / "room.project.json").read_text(encoding="utf-8"))
    rng = np.random.default_rng(7)
    for k in range(n):
        xy = [float(rng.uniform(200, 1700)), float(rng.uniform(700, 1040))]
        doc["points"][f"F{k}"] = {"xy": xy, "on": "floor"}
    doc["measurements"] += [
        {"id": f"d{k}", "kind": "distance", "points": [f"F{k}", f"F{(k + 1) % n}"]}
        for k in range(n)
    ]
    (folder / "room.jpg").write_bytes((SAMPLES / "room.jpg").read_bytes())
    path = folder / "room.project.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", type=int, default=1000, help="extra floor points")
    ap.add_argument("--moves", type=int, default=60, help="mouse moves in the drag")
    ap.add_argument("--profile", action="store_true", help="print where the frames' time goes")
    args = ap.parse_args(argv)

    from PySide6.QtCore import QCoreApplication, QPoint, QPointF, QSettings, Qt
    from PySide6.QtTest import QTest

    from sv3dvision.ui.app import create_app
    from sv3dvision.ui.prompts import ScriptedPrompts
    from sv3dvision.ui.window import MainWindow

    create_app()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        path = project_with_points(folder, args.points)
        settings = QSettings(str(folder / "settings.ini"), QSettings.IniFormat)
        w = MainWindow(settings, prompts=ScriptedPrompts(), auto_extract_on_open=False)
        w.resize(1366, 768)
        w.show()
        QCoreApplication.processEvents()
        t0 = time.perf_counter()
        assert w.open_path(path), w.prompts.errors
        assert w.solver.wait_idle(300.0)
        QCoreApplication.processEvents()
        opened = time.perf_counter() - t0
        sol = w.controller.solution
        assert sol is not None and sol.ok, sol.problems[:3] if sol else None
        canvas, vp = w.canvas, w.canvas.viewport()
        x, y = w.controller.project.points[DRAGGED].xy
        canvas.zoom_1to1()
        canvas.centerOn(QPointF(x, y))
        QCoreApplication.processEvents()
        start = canvas.mapFromScene(QPointF(x, y))
        QTest.mousePress(vp, Qt.LeftButton, Qt.NoModifier, start)
        assert w.measure_tools.dragging, "the press did not start a drag of the point"
        frames, cpu = [], []
        profiler = None
        if args.profile:
            import cProfile

            profiler = cProfile.Profile()
            profiler.enable()
        for k in range(1, args.moves + 1):
            pos = start + QPoint(k % 7, k % 5)
            t, c = time.perf_counter(), time.process_time()
            QTest.mouseMove(vp, pos)
            vp.repaint()
            QCoreApplication.processEvents()
            frames.append(1e3 * (time.perf_counter() - t))
            cpu.append(1e3 * (time.process_time() - c))
        if profiler is not None:
            import pstats

            profiler.disable()
            pstats.Stats(profiler).sort_stats("cumulative").print_stats(40)
        t = time.perf_counter()
        QTest.mouseRelease(vp, Qt.LeftButton, Qt.NoModifier, pos)
        QCoreApplication.processEvents()
        assert w.solver.wait_idle(300.0)
        solve_after = time.perf_counter() - t
        moved = w.controller.project.points[DRAGGED].xy
        assert abs(moved[0] - x) > 0.5 or abs(moved[1] - y) > 0.5, "the point did not move"
        n = len(w.controller.project.points)
        w.prompts = ScriptedPrompts(unsaved_changes="discard")
        w.close()
        QCoreApplication.processEvents()
    f, c = np.array(frames), np.array(cpu)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"{n} points, {len(sol.measurements)} measurements; opened and solved in {opened:.1f} s")
    print(
        f"drag of {DRAGGED}, {len(f)} frames: median {np.median(f):.1f} ms, "
        f"95th percentile {np.percentile(f, 95):.1f} ms, worst {f.max():.1f} ms "
        "(target <= 16 ms)"
    )
    print(
        f"CPU per frame (steadier on a loaded machine; Qt's threads included): median "
        f"{np.median(c):.1f} ms, 95th percentile {np.percentile(c, 95):.1f} ms"
    )
    print(f"solve after the release (background): {solve_after:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
