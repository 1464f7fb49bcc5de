"""Benchmark of the automatic horizon on the Eurasian Cities Dataset (development half).

Run by hand (not collected by pytest):  python tests/benchmarks/bench_ecd.py [ECD_DIR] [--limit N]

The figure as defined in the dataset's README (../shared/data/ecd/README.md): the horizon
error of a photo is the larger vertical distance between the estimated and the true horizon
(``NNNhor.mat``, Matlab 1-based pixels, moved to 0-based: ``c' = c + a + b``) at the photo's
left and right edges (0-based u = 0 and W - 1), over the photo's height; the horizon AUC is
the area under its sorted-error curve capped at 0.25, divided by 0.25 (%), with the median
error. No camera is given (none is known). A failed photo counts as an infinite error.

Two fixed halves: the photos sorted by name, A = even positions, B = odd positions (as in
``bench_yud.py``). Every figure is printed on A, on B and on all. Any constant chosen on these
data is chosen on A and checked on B.

Per photo: the error, the number of horizontal directions the result reports (the Manhattan
pair plus the extra ones of an Atlanta world) against the ground truth's count, the time.
``--save JSON`` writes the per-photo figures (to compare two runs photo by photo).
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys
import time

import cv2
import numpy as np
import scipy.io as sio

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
from bench_common import add_tuning_arguments, auc, halves, tuned_params  # noqa: E402
from bench_yud import (  # noqa: E402
    FLAG_CODES,
    coverage_line,
    horizon_mahalanobis,
    horizon_variants,
    protocol_horizon_error,
)

from sv3dvision.core.auto import analyze_image  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "ecd"))


def true_horizon(root, name):
    """(3,) the ground-truth horizon ``a u + b v + c = 0`` in 0-based pixels."""
    a, b, c = sio.loadmat(os.path.join(root, name + "hor.mat"))["horizon"].ravel()
    return np.array([a, b, c + a + b])


def truth_points(root, name):
    """((m-1, 2) the ground-truth horizontal VPs in 0-based pixels."""
    return sio.loadmat(os.path.join(root, name + "VP.mat"))["hor_points"] - 1.0


def truth_scatter(rows_points, lines):
    """Pooled variance (px^2) of the ground-truth horizontal VPs about their horizons, over
    the photos with at least three (m - 3 dof each: the truth is their total-least-squares
    line, README)."""
    ss, dof = 0.0, 0
    for P, h in zip(rows_points, lines):
        if len(P) >= 3:
            r = (P @ h[:2] + h[2]) / np.hypot(h[0], h[1])
            ss, dof = ss + float(r @ r), dof + len(P) - 2
    return ss / dof if dof else float("nan")


def truth_edges_cov(P, h, W, s2):
    """(2, 2) covariance of the true horizon's heights at u = 0, W - 1: the least-squares line
    through the hand-labelled VPs ``P`` (the README: the horizon is estimated from them) with
    their scatter ``s2`` (px^2) about it: ``s2 (1/m + (u - u_mean)^2 / S_uu) / cos^2`` along
    the line. ``s2`` is pooled over the photos (:func:`truth_scatter`): a photo's own has one
    degree of freedom with three VPs and none with two."""
    t = np.array([-h[1], h[0]]) / np.hypot(h[0], h[1])
    t = t if t[0] >= 0 else -t
    c = P.mean(axis=0)
    s = (P - c) @ t
    s_uu = max(float(s @ s), 1e-9)
    # along-line coordinate of the edge columns, and the normal's vertical component
    cos = abs(t[0])
    X = np.array([[1.0, (u - c[0]) / cos] for u in (0.0, W - 1.0)])
    return s2 * X @ np.diag([1.0 / len(P), 1.0 / s_uu]) @ X.T / cos**2


def n_true_horizontal(root, name):
    return len(sio.loadmat(os.path.join(root, name + "VP.mat"))["hor_points"])


def summary(rows, label):
    if not rows:
        return
    he = np.array([r["he"] for r in rows])
    ts = np.array([r["t"] for r in rows])
    print(
        f"== {label}: {len(rows)} photos: horizon AUC (0.25) {auc(he, 0.25):.2f} %, median error "
        f"{np.median(he):.4f}, failed {int(np.sum(~np.isfinite(he)))}; time median "
        f"{1000 * np.median(ts):.0f} ms"
    )
    print("     " + coverage_line(rows))
    print("     with the truth's own σ added: " + coverage_line(rows, "m2t"))
    for k in rows[0]["hv"]:
        e = np.array([r["hv"][k] for r in rows])
        print(f"     variant {k:24s} {auc(e, 0.25):6.2f} %  (median {np.median(e):.4f})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--save", metavar="JSON", help="write the per-photo figures to this file")
    add_tuning_arguments(ap)
    a = ap.parse_args()
    params = tuned_params(a)
    names = sorted(os.path.basename(p)[:-4] for p in glob.glob(os.path.join(a.root, "[0-9]*.jpg")))
    if a.limit:
        names = names[: a.limit]
    A, B = halves(names)
    if a.half:
        names = A if a.half == "A" else B
    # the truth's scatter, pooled over each half (a property of the labels, the same whether
    # one half or both are run)
    s2_half = {}
    for half, part in (("A", A), ("B", B)):
        s2 = truth_scatter(
            [truth_points(a.root, n) for n in part], [true_horizon(a.root, n) for n in part]
        )
        s2_half.update({n: s2 for n in part})
        print(
            f"truth, half {half}: its labelled VPs scatter {np.sqrt(s2):.1f} px about its horizon"
        )
    rows = []
    print(
        f"{'photo':6s} {'WxH':>9s} {'hor_err':>8s} {'m2':>10s} {'n_hor':>5s} {'gt':>3s} "
        f"{'f':>7s} {'ms':>6s} notes"
    )
    for n in names:
        im = cv2.imread(os.path.join(a.root, n + ".jpg"), cv2.IMREAD_GRAYSCALE)
        t = time.perf_counter()
        r = analyze_image(im, params=params)
        dt = time.perf_counter() - t
        he = protocol_horizon_error(r.horizon, true_horizon(a.root, n), r.width, r.height)
        n_hor = sum(1 for ax in ("X", "Y") if ax in r.vps) + len(r.extra_vps)
        f = r.frame.f if r.frame is not None else float("nan")
        notes = ";".join(p.code for p in r.problems)
        h_true = true_horizon(a.root, n)
        hv = {
            k: protocol_horizon_error(h, h_true, r.width, r.height)
            for k, h in horizon_variants(r).items()
        }
        m2 = horizon_mahalanobis(r, h_true)
        P = truth_points(a.root, n)
        m2t = horizon_mahalanobis(r, h_true, truth_edges_cov(P, h_true, r.width, s2_half[n]))
        flagged = any(p.code in FLAG_CODES for p in r.problems)
        rows.append(
            dict(name=n, he=he, t=dt, n_hor=n_hor, f=f, hv=hv, m2=m2, m2t=m2t, flagged=flagged)
        )
        print(
            f"{n:6s} {r.width:4d}x{r.height:<4d} {he:8.4f} m2={m2:7.1f} m2t={m2t:6.1f} {n_hor:5d} "
            f"{n_true_horizontal(a.root, n):3d} "
            f"{f:7.1f} {1000 * dt:6.0f} {notes}"
        )
    if a.save:
        with open(a.save, "w") as fh:
            json.dump(rows, fh, indent=1, default=float)
    print()
    for label, part in (("half A", set(A)), ("half B", set(B)), ("all", set(names))):
        summary([r for r in rows if r["name"] in part], label)


if __name__ == "__main__":
    main()
