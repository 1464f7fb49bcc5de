"""Are the automatic pipeline's reported σ honest?  Normalised errors on data with truth.

Run by hand (not collected by pytest):
    python tests/benchmarks/bench_uncertainty.py [--yud DIR] [--scenes DIR] [--fit] [--limit N]

For every image of the York Urban DB development half (truth: f = 674.918 px, pp and the
ground-truth VP directions, see its README) and of the synthetic scenes (truth.json), the
pipeline runs twice: with the formal segment-fit covariance only
(``vp_independent_segments=inf``, "formal") and with the default model of :mod:`sv3dvision.core.auto_uncertainty` ("model").
Per quantity it prints the distribution of the normalised error

* f, cx, cy :  z = (estimate - truth) / σ  (σ from ``calibration.cov_intrinsics``);
* VP directions (matched to the truth by the Hungarian method, through the TRUE K,
  sign-free):  z = angle / σ_ang with σ_ang = sqrt(tr C / 2) (C the 2x2 angular covariance),
  and the Mahalanobis distance m (chi2, 2 dof: 95 % region m <= 2.448);

as median |z| and the share within 1.96 (95 % if σ were honest and errors Gaussian).

``--fit`` prints the robust moment estimate, from the synthetic scenes' formal run, of the
number of independent segments per direction: the N for which the median over directions of
``angle^2 / (tr C / 2 * max(1, n_eff / N))`` is 2 ln 2 (the median of chi2, 2 dof) — how
the constant ``N_INDEPENDENT`` was chosen (YUD is not used for it).
"""
from __future__ import annotations

import argparse
import glob
import json
import os
import sys

import cv2
import numpy as np
from scipy.optimize import brentq, linear_sum_assignment

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(__file__))
from bench_yud import load_gt, true_camera  # noqa: E402
from sv3dvision.core.auto import AutoParams, analyze_image  # noqa: E402
from sv3dvision.core.auto_uncertainty import N_INDEPENDENT, angular_error, direction_covariance, effective_number  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared"))
CHI2_2_95 = 5.991  # chi2 quantile, 2 dof, 0.95


def yud_items(root, limit):
    K = true_camera(root)
    names = sorted(os.path.basename(d) for d in glob.glob(os.path.join(root, "P*")))
    for n in names[:limit or None]:
        im = cv2.imread(os.path.join(root, n, n + ".jpg"), cv2.IMREAD_GRAYSCALE)
        yield n, im, K, load_gt(root, n), truth_covariances(root, n, K)


def truth_covariances(root, name, K):
    """(3, 3, 3): per ground-truth direction j, its own covariance (camera frame, rad^2).

    YUD's directions are fits to hand-labelled segments, so they carry an error of their own
    (our estimator and YUD's on the same segments differ by a median 0.35 deg, see
    ``bench_yud.py --oracle``). An honest check compares an estimate with the truth through the
    sum of both covariances. Here: the formal covariance of our estimator on the labelled
    segments of each group (independent hand-drawn lines: no cap), lifted to 3-D as B C B^T.
    """
    import scipy.io as sio
    from sv3dvision.core.vanishing import vanishing_point_from_segments
    m = sio.loadmat(os.path.join(root, name, name + "LinesAndVP.mat"))
    L = m["lines"] - 1.0
    segs = np.column_stack([L[0::2], L[1::2]])
    grp = m["vp_association"].ravel()
    out = np.full((3, 3, 3), np.nan)
    for j in range(3):
        sel = grp == j + 1
        if sel.sum() < 3:
            continue
        vp = vanishing_point_from_segments(segs[sel], 640, 480, weighting="length", robust=True, sigma_px=1.0)
        _, B, C = direction_covariance(vp, K)
        out[j] = B @ C @ B.T
    return out


def scene_items(root, limit):
    paths = sorted(glob.glob(os.path.join(root, "*", "truth.json")))
    for p in paths[:limit or None]:
        tr = json.load(open(p))
        K = np.array(tr["camera"]["K"], float)
        D = np.array([tr["vanishing_points"][ax]["direction_cam"] for ax in "XYZ"], float).T
        im = cv2.imread(os.path.join(os.path.dirname(p), "image.jpg"), cv2.IMREAD_GRAYSCALE)
        yield os.path.basename(os.path.dirname(p)), im, K, D / np.linalg.norm(D, axis=0)  # exact truth


def measure(im, K, D, params, C_truth=None):
    """Normalised errors of one image: dict of lists (f, cx, cy, vp_z, vp_m, vp_ang2, vp_trC;
    vp_m_tc: the Mahalanobis distance with the truth's own covariance ``C_truth`` added)."""
    r = analyze_image(im, params=params)
    out = {k: [] for k in ("f", "cx", "cy", "vp_z", "vp_m", "vp_ang2", "vp_trC", "vp_neff", "vp_m_tc")}
    cal = r.calibration
    if cal is not None:
        truth = (K[0, 0], K[0, 2], K[1, 2])
        for i, (k, est) in enumerate(zip(("f", "cx", "cy"), (cal.f, cal.cx, cal.cy))):
            s = float(np.sqrt(cal.cov_intrinsics[i, i]))
            if s > 0:
                out[k].append((est - truth[i]) / s)
    vps = list(r.vps.values())
    if vps:
        dirs = np.array([direction_covariance(v, K)[0] for v in vps])
        C = np.degrees(np.arccos(np.clip(np.abs(dirs @ D), 0, 1)))
        for i, j in zip(*linear_sum_assignment(C)):
            ang, m = angular_error(vps[i], K, D[:, j])
            Cd = direction_covariance(vps[i], K)[2]
            out["vp_z"].append(ang / np.sqrt(np.trace(Cd) / 2))
            out["vp_m"].append(m)
            out["vp_ang2"].append(ang ** 2)
            out["vp_trC"].append(float(np.trace(Cd)))
            out["vp_neff"].append(effective_number(vps[i].weights))
            if C_truth is not None and np.all(np.isfinite(C_truth[j])):
                d, B, _ = direction_covariance(vps[i], K)
                t = D[:, j] if D[:, j] @ d >= 0 else -D[:, j]
                e = B.T @ (t - d)
                e = e / max(np.linalg.norm(e), 1e-300) * ang
                Ct = Cd + B.T @ C_truth[j] @ B
                out["vp_m_tc"].append(float(np.sqrt(e @ np.linalg.solve(Ct, e))))
    return out, r


def summary(rows, title):
    print(f"  {title}")
    print(f"    {'quantity':10s} {'n':>4s} {'median|z|':>10s} {'within 1.96':>12s} {'max|z|':>9s}")
    for k in ("f", "cx", "cy", "vp_z"):
        z = np.abs(np.concatenate([r[k] for r in rows])) if rows else np.zeros(0)
        if len(z) == 0:
            continue
        print(f"    {k:10s} {len(z):4d} {np.median(z):10.2f} {100 * np.mean(z <= 1.96):11.1f}% {z.max():9.1f}")
    m = np.concatenate([r["vp_m"] for r in rows])
    print(f"    {'vp_mahal':10s} {len(m):4d} {np.median(m):10.2f} {100 * np.mean(m ** 2 <= CHI2_2_95):11.1f}% "
          f"{m.max():9.1f}   (95 % region: m^2 <= 5.99)")
    mt = np.concatenate([r["vp_m_tc"] for r in rows])
    if len(mt):
        print(f"    {'vp_mahal+':10s} {len(mt):4d} {np.median(mt):10.2f} {100 * np.mean(mt ** 2 <= CHI2_2_95):11.1f}% "
              f"{mt.max():9.1f}   (with the truth's own σ added: hand-labelled YUD directions)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--yud", default=os.path.join(SHARED, "data", "yud"))
    ap.add_argument("--scenes", default=os.path.join(SHARED, "scenes"))
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--fit", action="store_true", help="estimate the angular floor from the scenes")
    ap.add_argument("--verbose", action="store_true")
    a = ap.parse_args()
    runs = {"formal (segment fit only)": AutoParams(vp_independent_segments=float("inf")),
            f"model (at most {N_INDEPENDENT:g} independent segments per direction)": AutoParams()}
    for label, items in (("synthetic scenes (15)", scene_items(a.scenes, a.limit)),
                         ("YUD development half (51) -- check only, not used for the constants",
                          yud_items(a.yud, a.limit))):
        res = {k: [] for k in runs}
        for name, im, K, D, *rest in items:
            for k, p in runs.items():
                o, r = measure(im, K, D, p, *rest)
                res[k].append(o)
                if a.verbose:
                    cal = r.calibration
                    sf = np.sqrt(cal.cov_intrinsics[0, 0]) if cal else np.nan
                    print(f"    {name:22s} {k[:6]} f={cal.f if cal else np.nan:8.1f} ± {sf:6.1f} "
                          f"(true {K[0, 0]:.1f}) vp_deg={np.degrees(np.sqrt(o['vp_ang2'])).round(2)} "
                          f"vp_sig_deg={np.degrees(np.sqrt(np.array(o['vp_trC']) / 2)).round(3)}")
        print(label)
        for k in runs:
            summary(res[k], k)
        if a.fit and label.startswith("synthetic"):
            formal = res[next(iter(runs))]
            a2 = np.concatenate([r["vp_ang2"] for r in formal])
            tc = np.concatenate([r["vp_trC"] for r in formal])
            ne = np.concatenate([r["vp_neff"] for r in formal])

            def excess(n):  # median of the squared Mahalanobis error minus chi2_2's median
                return float(np.median(a2 / (tc / 2 * np.maximum(1.0, ne / n)))) - 2 * np.log(2)
            if excess(1e6) <= 0:
                print("  fit: the formal covariance already reaches the chi2 median; no cap")
            else:
                n = brentq(excess, 1e-3, 1e6)
                print(f"  fit: N_independent = {n:.2f} over {len(a2)} directions "
                      f"(median angle {np.degrees(np.median(np.sqrt(a2))):.4f} deg)")

if __name__ == "__main__":
    main()
