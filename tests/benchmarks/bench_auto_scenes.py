"""Benchmark of the automatic pipeline on the synthetic scenes (exact truth in truth.json).

Run by hand (not collected by pytest):  python tests/benchmarks/bench_auto_scenes.py [SCENES_DIR] [--runs N]

Per scene: VP angular error (deg; estimated VPs as 3-D directions through the TRUE K, matched
to the true directions by the Hungarian method, sign-invariant; a missing VP counts 90 deg),
focal relative error, principal-point error (px), k1 error, horizon error (max vertical
distance at u = 0 and u = W between estimated and true horizon, over H), time per image
(median over runs, image already loaded). Nothing about the camera is given to the program.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import statistics
import sys
import time

import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
from sv3dvision.core.auto import analyze_image  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "scenes"))


def horizon_error(h_est, h_true, W, H):
    def y_at(h, x):
        return -(h[0] * x + h[2]) / h[1] if abs(h[1]) > 1e-12 else np.inf

    if h_est is None:
        return np.inf
    return max(abs(y_at(h_est, x) - y_at(h_true, x)) for x in (0.0, float(W - 1))) / H


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    rows = []
    print(
        f"{'scene':24s} {'size':>10s} {'vp_err_deg X/Y/Z':>20s} {'f_err%':>7s} {'pp_err':>7s} "
        f"{'k1':>7s} {'k1_true':>7s} {'hor_err':>8s} {'ms':>7s} mode/problems"
    )
    for d in sorted(glob.glob(os.path.join(a.root, "*", "truth.json"))):
        name = os.path.basename(os.path.dirname(d))
        tr = json.load(open(d))
        cam = tr["camera"]
        K = np.array(cam["K"], float)
        Kinv = np.linalg.inv(K)
        im = cv2.imread(os.path.join(os.path.dirname(d), "image.jpg"), cv2.IMREAD_GRAYSCALE)
        H, W = im.shape
        times, cpu = [], []
        for _ in range(a.runs):
            t, c = time.perf_counter(), time.process_time()
            r = analyze_image(im)
            times.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        D = np.array([tr["vanishing_points"][ax]["direction_cam"] for ax in "XYZ"]).T
        est = [Kinv @ vp.h for vp in r.vps.values()]
        est = [e / np.linalg.norm(e) for e in est]
        vp_err = [90.0] * 3
        if est:
            C = np.degrees(np.arccos(np.clip(np.abs(np.array(est) @ D), 0, 1)))
            ri, ci = linear_sum_assignment(C)
            for i, j in zip(ri, ci):
                vp_err[j] = C[i, j]
        cal = r.calibration
        fe = abs(cal.f - cam["f_px"]) / cam["f_px"] if cal else np.inf
        pe = float(np.hypot(cal.cx - cam["cx"], cal.cy - cam["cy"])) if cal else np.inf
        he = horizon_error(r.horizon, np.array(tr["horizon_line"]["homogeneous"], float), W, H)
        ke = abs(r.k1 - cam["k1"])
        rows.append(
            dict(
                size=f"{W}x{H}",
                vp=vp_err,
                fe=fe,
                pe=pe,
                he=he,
                ke=ke,
                t=statistics.median(times),
                cpu=statistics.median(cpu),
            )
        )
        notes = (cal.mode if cal else "-") + " " + ";".join(p.code for p in r.problems)
        print(
            f"{name:24s} {W:>5d}x{H:<4d} {np.array2string(np.array(vp_err), precision=3):>20s} "
            f"{100 * fe:7.3f} {pe:7.2f} {r.k1:+7.4f} {cam['k1']:+7.4f} {he:8.5f} "
            f"{1000 * statistics.median(times):7.1f} {notes}"
        )
    vp = np.concatenate([r["vp"] for r in rows])
    col = lambda k: np.array([r[k] for r in rows])  # noqa: E731
    print()
    print(f"scenes {len(rows)}")
    print(
        f"VP error median / mean / max   {np.median(vp):.4f} / {np.mean(vp):.4f} / {np.max(vp):.4f} deg"
    )
    print(
        f"focal error median / max      {100 * np.median(col('fe')):.3f} / {100 * np.max(col('fe')):.3f} %"
    )
    print(f"principal point err median    {np.median(col('pe')):.2f} px")
    print(f"k1 error median / max         {np.median(col('ke')):.4f} / {np.max(col('ke')):.4f}")
    print(
        f"horizon error median / max    {np.median(col('he')):.5f} / {np.max(col('he')):.5f} (fraction of H)"
    )
    print(
        f"time median / max             {1000 * np.median(col('t')):.1f} / {1000 * np.max(col('t')):.1f} ms (wall)"
    )
    print(
        f"CPU time median / max         {1000 * np.median(col('cpu')):.1f} / {1000 * np.max(col('cpu')):.1f} ms"
    )
    for size in sorted({r["size"] for r in rows}):
        sel = [r for r in rows if r["size"] == size]
        print(
            f"  {size:>10s}: wall median {1000 * np.median([r['t'] for r in sel]):.1f} ms, "
            f"CPU median {1000 * np.median([r['cpu'] for r in sel]):.1f} ms ({len(sel)} scenes)"
        )


if __name__ == "__main__":
    main()
