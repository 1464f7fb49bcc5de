"""Benchmark of the automatic pipeline on the York Urban Database (development half).

Run by hand (not collected by pytest):  python tests/benchmarks/bench_yud.py [YUD_DIR] [--runs N]

Figures exactly as defined in the database's README (../shared/data/yud/README.md):
* focal error |f - 674.918| / 674.918 of the self-calibrated camera (no camera given);
* VP angular error: estimated VPs turned into unit 3-D directions through the *ground-truth*
  K, matched one-to-one to the ground-truth directions (``vp``, y-up frame flipped to the
  y-down pixel frame) by the Hungarian method, sign-invariant; median, mean and AA@3/5/10
  (area under the cumulative error curve up to 3/5/10 deg, %). A missing VP counts as 90 deg;
* horizon error: max vertical distance at x = 0 and x = W between estimated and true horizon
  (``h = K^-T d_vertical``, true K and direction) over H; AUC of its cumulative curve to 0.25;
* time per image (median over runs of analyze_image, image already loaded).
"""
from __future__ import annotations

import argparse
import glob
import os
import statistics
import sys
import time

import cv2
import numpy as np
import scipy.io as sio
from scipy.optimize import linear_sum_assignment

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
from sv3dvision.core.auto import analyze_image  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "yud"))


def auc(errors, limit):
    """Area under the cumulative error curve on [0, limit], normalised to 1 (in %)."""
    e = np.sort(np.minimum(np.asarray(errors, float), limit))
    n = len(e)
    xs = np.concatenate([[0.0], e, [limit]])
    ys = np.concatenate([[0.0], np.arange(1, n + 1) / n, [1.0]])
    area = np.sum(np.diff(xs) * ys[:-1])
    return 100.0 * area / limit


def true_camera(root):
    cp = sio.loadmat(os.path.join(root, "cameraParameters.mat"))
    f = float(cp["focal"][0, 0] / cp["pixelSize"][0, 0])
    pp = cp["pp"].ravel() - 1.0  # Matlab 1-based -> 0-based pixel centres
    return np.array([[f, 0, pp[0]], [0, f, pp[1]], [0, 0, 1.0]])


def horizon_error(h_est, h_true, W, H):
    def y_at(h, x):
        return -(h[0] * x + h[2]) / h[1] if abs(h[1]) > 1e-12 else np.inf
    if h_est is None:
        return np.inf
    return max(abs(y_at(h_est, x) - y_at(h_true, x)) for x in (0.0, float(W))) / H


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--limit", type=int, default=0)
    a = ap.parse_args()
    K = true_camera(a.root)
    f_true = K[0, 0]
    Kinv = np.linalg.inv(K)
    names = sorted(os.path.basename(d) for d in glob.glob(os.path.join(a.root, "P*")))
    if a.limit:
        names = names[:a.limit]
    rows = []
    print(f"{'image':10s} {'f':>7s} {'f_err%':>7s} {'vp_err_deg (matched)':>22s} {'hor_err':>8s} {'ms':>6s} notes")
    for n in names:
        im = cv2.imread(os.path.join(a.root, n, n + ".jpg"), cv2.IMREAD_GRAYSCALE)
        gt = sio.loadmat(os.path.join(a.root, n, n + "GroundTruthVP_CamParams.mat"))["vp"]
        D = np.diag([1.0, -1.0, 1.0]) @ gt  # y-up -> y-down camera frame
        D = D / np.linalg.norm(D, axis=0)
        times, cpu = [], []
        for _ in range(a.runs):
            t, c = time.perf_counter(), time.process_time()
            r = analyze_image(im)
            times.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        est = [Kinv @ vp.h for vp in r.vps.values()]
        est = [e / np.linalg.norm(e) for e in est]
        vp_err = [90.0, 90.0, 90.0]
        if est:
            C = np.degrees(np.arccos(np.clip(np.abs(np.array(est) @ D), 0, 1)))
            ri, ci = linear_sum_assignment(C)
            for i, j in zip(ri, ci):
                vp_err[j] = C[i, j]
        vp_err_joint = [90.0] * 3
        if r.frame is not None:
            C = np.degrees(np.arccos(np.clip(np.abs((Kinv @ np.array([r.frame.vp_h(i) for i in range(3)]).T
                                                      / np.linalg.norm(Kinv @ np.array([r.frame.vp_h(i) for i in range(3)]).T, axis=0)).T @ D), 0, 1)))
            ri, ci = linear_sum_assignment(C)
            vp_err_joint = [C[i, j] for i, j in zip(ri, ci)]
        h_true = Kinv.T @ D[:, 1]
        h_true = h_true / np.hypot(h_true[0], h_true[1])
        he = horizon_error(r.horizon, h_true, r.width, r.height)
        cal = r.calibration
        f = cal.f if cal is not None else np.nan
        fe = abs(f - f_true) / f_true if cal is not None else np.inf
        notes = ";".join(p.code for p in r.problems)
        mode = cal.mode if cal is not None else "-"
        rows.append(dict(fe=fe, vp=vp_err, vpj=vp_err_joint, he=he, t=statistics.median(times), cpu=statistics.median(cpu),
                         fm=abs(r.frame.f - f_true) / f_true if r.frame else np.inf))
        print(f"{n:10s} {f:7.1f} {100 * fe:7.2f} {np.array2string(np.array(vp_err), precision=2):>22s} "
              f"{he:8.4f} {1000 * statistics.median(times):6.1f} {mode} k1={r.k1:+.3f} "
              f"fjoint_err={100 * rows[-1]['fm']:.2f}% {notes}")
    fe = np.array([r["fe"] for r in rows])
    fm = np.array([r["fm"] for r in rows])
    vp = np.concatenate([r["vp"] for r in rows])
    he = np.array([r["he"] for r in rows])
    ts = np.array([r["t"] for r in rows])
    print()
    print(f"images                       {len(rows)}")
    print(f"focal error median / mean    {100 * np.median(fe):.2f} % / {100 * np.mean(fe[np.isfinite(fe)]):.2f} % "
          f"(failed: {np.sum(~np.isfinite(fe))})")
    print(f"  joint-fit focal median     {100 * np.median(fm):.2f} %")
    print(f"VP error median / mean       {np.median(vp):.3f} / {np.mean(vp):.3f} deg")
    vpj = np.concatenate([r["vpj"] for r in rows])
    print(f"  joint-fit VP median / mean {np.median(vpj):.3f} / {np.mean(vpj):.3f} deg; AA@10 {auc(vpj, 10):.1f} %")
    print(f"AA@3 / AA@5 / AA@10          {auc(vp, 3):.1f} / {auc(vp, 5):.1f} / {auc(vp, 10):.1f} %")
    print(f"horizon AUC (0.25)           {auc(he, 0.25):.2f} %")
    print(f"time per image median / max  {1000 * np.median(ts):.1f} / {1000 * ts.max():.1f} ms (wall)")
    cs = np.array([r["cpu"] for r in rows])
    print(f"CPU time per image median    {1000 * np.median(cs):.1f} ms (process time; the machine is shared)")


if __name__ == "__main__":
    main()
