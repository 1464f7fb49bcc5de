"""GUI timings (run by hand; not collected by pytest).

1. Launch: wall time from starting a fresh interpreter to the main window shown (empty),
   and to the window shown with the sample project loaded and solved.
2. Drag redraw: a 3008x2000 photo with 2000 segments shown; one endpoint of a line is
   dragged; each update is the whole chain a mouse move triggers — the move_line command
   through the controller (undo snapshot, validation), the canvas and inspector refresh,
   and a synchronous repaint of the view — timed per update, with the background solver
   running as in real use (and, as a diagnostic, with it paused). Target <= 16 ms per update.
   Wall time depends on what else the machine runs; the GUI thread's CPU time per update
   (printed too) does not.

    python tests/benchmarks/bench_gui.py [--image PATH] [--segments 2000] [--moves 200]

Uses the display if there is one (run under xvfb-run for X11), else Qt's offscreen platform.
"""

from __future__ import annotations

import argparse
import glob
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "resources" / "samples" / "room.project.json"

CHILD = r"""
import sys, time
from PySide6.QtCore import QCoreApplication, QSettings
from sv3dvision.ui.app import create_app
from sv3dvision.ui.prompts import ScriptedPrompts
from sv3dvision.ui.window import MainWindow
app = create_app()
w = MainWindow(QSettings(sys.argv[1], QSettings.IniFormat), auto_extract_on_open=False,
               prompts=ScriptedPrompts(unsaved_changes="discard"))
w.resize(1600, 1000)
w.show()
while not w.windowHandle() or not w.windowHandle().isExposed():
    QCoreApplication.processEvents()
app.processEvents()
t_shown = time.time()
if len(sys.argv) > 2:
    w.open_path(sys.argv[2]); w.solver.wait_idle(60); app.processEvents()
t_loaded = time.time()
w.close()
print(t_shown, t_loaded)
"""


def launch_times(n: int = 3) -> None:
    for label, extra in (("empty window", []), ("sample project loaded and solved", [str(SAMPLE)])):
        shown = []
        for _ in range(n):
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.time()
                out = subprocess.run(
                    [sys.executable, "-c", CHILD, str(Path(tmp) / "s.ini"), *extra],
                    capture_output=True,
                    text=True,
                    check=True,
                    cwd=REPO,
                )
                t_shown, t_loaded = map(float, out.stdout.split()[-2:])
                shown.append((t_shown - t0, t_loaded - t0))
        best = min(shown)
        print(
            f"launch -> window shown ({label}): {best[0] * 1000:.0f} ms shown, "
            f"{best[1] * 1000:.0f} ms loaded (best of {n}; all: "
            + ", ".join(f"{a * 1000:.0f}/{b * 1000:.0f}" for a, b in shown)
            + ")"
        )


def drag_benchmark(image: str | None, n_segments: int, moves: int) -> None:
    import cv2
    import numpy as np
    from PySide6.QtCore import QPointF, QSettings

    from sv3dvision.core import AXES
    from sv3dvision.model.commands import set_lines
    from sv3dvision.ui.app import create_app
    from sv3dvision.ui.prompts import ScriptedPrompts
    from sv3dvision.ui.window import MainWindow

    app = create_app()
    tmp = tempfile.TemporaryDirectory()
    if image is None:
        found = sorted(glob.glob("/work/shared/scenes/*_3008/image.jpg"))
        image = found[0] if found else None
    if image is None:
        rng = np.random.default_rng(0)
        image = str(Path(tmp.name) / "big.jpg")
        cv2.imwrite(image, (rng.random((2000, 3008, 3)) * 255).astype(np.uint8))
    w = MainWindow(
        QSettings(str(Path(tmp.name) / "s.ini"), QSettings.IniFormat),
        auto_extract_on_open=False,
        prompts=ScriptedPrompts(unsaved_changes="discard"),
    )
    w.resize(1600, 1000)
    w.show()
    app.processEvents()
    assert w.open_path(image)
    W, H = w.controller.project.image.width, w.controller.project.image.height
    # 2000 segments in 3 directions converging to 3 VPs (a plausible Manhattan scene)
    rng = np.random.default_rng(1)
    vps = {"X": (4.0 * W, 0.3 * H), "Y": (-3.0 * W, 0.3 * H), "Z": (0.5 * W, 8.0 * H)}
    per = n_segments // 3
    for a in AXES:
        p = rng.uniform([0, 0], [W, H], (per, 2))
        v = np.asarray(vps[a]) - p
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        L = rng.uniform(20, 300, (per, 1))
        segs = np.hstack([p, p + L * v]) + rng.normal(0, 0.5, (per, 4))
        w.apply(set_lines(a, [tuple(s) for s in segs]))
    shown = sum(len(w.canvas.layers[g].segments) for g in w.canvas.layers)
    w.solver.wait_idle(120)
    print(
        f"image {W}x{H} ({Path(image).name}), {shown} segments shown; "
        f"one background solve of them takes {1000 * (w.solver.last_duration_s or 0):.0f} ms"
    )
    live_request = w.solver.request
    for zoom_name, zoom, live in (
        ("fit", w.canvas.fit, True),
        ("1:1", w.canvas.zoom_1to1, True),
        ("fit", w.canvas.fit, False),
        ("1:1", w.canvas.zoom_1to1, False),
    ):
        # live: the background solver runs as in real use (it competes for the CPU and
        # the interpreter); paused: the GUI's own cost alone (a diagnostic)
        w.solver.request = live_request if live else (lambda: None)
        zoom()
        app.processEvents()
        u1, v1, u2, v2 = w.controller.project.vanishing_lines["X"][0]
        w.canvas.centerOn(QPointF(u1, v1))
        w.select([("X", 0)])
        w.canvas._gesture += 1
        w.canvas._drag = ("X", 0, 0)
        app.processEvents()
        times, cpu = [], []
        for k in range(moves):
            t0, c0 = time.perf_counter(), time.thread_time()
            w.canvas.move_endpoint(QPointF(u1 + 40 * np.sin(k / 10), v1 + 40 * np.cos(k / 10)))
            w.canvas.viewport().repaint()
            times.append(time.perf_counter() - t0)
            cpu.append(time.thread_time() - c0)
            app.processEvents()  # lets finished background solves arrive, as in real use
        w.canvas._drag = None
        w.controller.end_gesture()
        t = np.array(times) * 1000
        what = "solving live" if live else "solver paused"
        print(
            f"drag redraw at {zoom_name} zoom, {what} ({moves} updates): median {np.median(t):.1f} ms, "
            f"p95 {np.percentile(t, 95):.1f} ms, max {t.max():.1f} ms (target <= 16 ms); "
            f"GUI-thread CPU median {1000 * np.median(cpu):.1f} ms"
        )
        w.solver.wait_idle(120)
    w.close()
    tmp.cleanup()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--image", help="a big photo (default: ../shared/scenes/*_3008, else generated)"
    )
    ap.add_argument("--segments", type=int, default=2000)
    ap.add_argument("--moves", type=int, default=200)
    ap.add_argument("--no-launch", action="store_true", help="skip the launch timings")
    args = ap.parse_args()
    if not (os.environ.get("DISPLAY") or os.environ.get("QT_QPA_PLATFORM")):
        os.environ["QT_QPA_PLATFORM"] = "offscreen"
    print(
        f"platform: {os.environ.get('QT_QPA_PLATFORM') or 'xcb (DISPLAY=' + os.environ.get('DISPLAY', '') + ')'}"
    )
    if not args.no_launch:
        launch_times()
    drag_benchmark(args.image, args.segments, args.moves)


if __name__ == "__main__":
    main()
