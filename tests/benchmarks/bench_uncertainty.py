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

The horizon (:mod:`sv3dvision.core.horizon`): its heights at u = 0 and u = W - 1 (undistorted
px) against the truth's, ``h = K^-T d_vertical`` with the TRUE K and vertical direction (YUD:
its README; scenes: truth.json), per edge z = (v - v_true) / σ and the joint Mahalanobis
distance of both heights (chi2, 2 dof); the share of true heights inside the 95 % intervals.
The horizon as reported (``AutoResult.horizon_edges``: the joint frame's heights with the
calibration's covariance, ``Calibration.cov_horizon``) and, as diagnostics, the same heights
with the covariance of the line through the X and Y VPs (K-free, :func:`xy_line_edge_covariance`:
the alternative ``auto._horizon_edges`` was chosen against) and the calibration's own horizon
with its covariance. On YUD also with the truth's own σ added (its vertical direction's
covariance propagated to the heights through the true K). And the CPU time the horizon's σ
adds to an analysis (best of 5, A/B against the calibration without it).

``--fit`` prints the robust moment estimate, from the synthetic scenes' formal run, of the
number of independent segments per direction: the N for which the median over directions of
``angle^2 / (tr C / 2 * max(1, n_eff / N))`` is 2 ln 2 (the median of chi2, 2 dof) — how
the constant ``N_INDEPENDENT`` was chosen (YUD is not used for it).
"""

from __future__ import annotations

import argparse
import glob
import json
import math
import os
import sys
import time

import cv2
import numpy as np
from scipy.optimize import brentq, linear_sum_assignment

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(__file__))
from bench_yud import load_gt, true_camera  # noqa: E402

from sv3dvision.core.auto import AutoParams, analyze_image  # noqa: E402
from sv3dvision.core.auto_uncertainty import (  # noqa: E402
    N_INDEPENDENT,
    angular_error,
    direction_covariance,
    effective_number,
)
from sv3dvision.core.calibration import calibration_covariance  # noqa: E402
from sv3dvision.core.frames import cross3  # noqa: E402
from sv3dvision.core.horizon import (  # noqa: E402
    MIN_DY,
    edge_columns,
    edge_values,
    horizon_edges,
    line_edge_heights,
)
from sv3dvision.core.scene import CameraPrior  # noqa: E402
from sv3dvision.core.statistics import Z95  # noqa: E402
from sv3dvision.core.vanishing import pixel_from_conditioned  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared"))
CHI2_2_95 = 5.991  # chi2 quantile, 2 dof, 0.95


def yud_items(root, limit):
    K = true_camera(root)
    names = sorted(os.path.basename(d) for d in glob.glob(os.path.join(root, "P*")))
    for n in names[: limit or None]:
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
        vp = vanishing_point_from_segments(
            segs[sel], 640, 480, weighting="length", robust=True, sigma_px=1.0
        )
        _, B, C = direction_covariance(vp, K)
        out[j] = B @ C @ B.T
    return out


def scene_items(root, limit):
    paths = sorted(glob.glob(os.path.join(root, "*", "truth.json")))
    for p in paths[: limit or None]:
        tr = json.load(open(p))
        K = np.array(tr["camera"]["K"], float)
        D = np.array([tr["vanishing_points"][ax]["direction_cam"] for ax in "XYZ"], float).T
        im = cv2.imread(os.path.join(os.path.dirname(p), "image.jpg"), cv2.IMREAD_GRAYSCALE)
        yield (
            os.path.basename(os.path.dirname(p)),
            im,
            K,
            D / np.linalg.norm(D, axis=0),
        )  # exact truth


def line_edge_values(line: np.ndarray, K: np.ndarray, width: int) -> np.ndarray:
    """:func:`edge_values` of a homogeneous pixel line ``a u + b v + c = 0``: its heights at
    the edge columns and ``d_y`` of the direction ``K^T l`` it is the horizon of (``K`` only
    sets ``d_y``, for the check near the pole; the heights do not depend on it)."""
    a, b, c = (float(x) for x in line)
    d = np.asarray(K, float).T @ np.array([a, b, c])
    dy = float(d[1] / math.sqrt(float(d @ d)))
    if not abs(dy) >= MIN_DY:
        return np.array([math.nan, math.nan, dy])
    u0, u1 = edge_columns(width)
    return np.array([-(a * u0 + c) / b, -(a * u1 + c) / b, dy])


def xy_line_edge_covariance(vp_x, vp_y, K: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray]:
    """``(values, cov)``: :func:`line_edge_values` of the line through two vanishing points
    (:class:`~sv3dvision.core.vanishing.VanishingPoint` of the X and Y directions) and their
    (3, 3) covariance, propagated to first order from the VPs' tangent covariances: the
    alternative to the calibration's covariance that ``auto._horizon_edges`` compares with.

    For an orthogonal frame this line *is* the horizon, whatever K: ``K^-T (d_X x d_Y)`` is
    proportional to ``(K d_X) x (K d_Y) = h_X x h_Y`` (since ``(M a) x (M b) = det(M) M^-T (a x b)``).
    Analytic Jacobian: the line ``l = h_X x h_Y`` is linear in
    each VP's tangent step, ``h = T^-1 (v + B t)``, and the values are ratios of ``l``.
    """
    hx, hy = pixel_from_conditioned(vp_x.v, vp_x.T), pixel_from_conditioned(vp_y.v, vp_y.T)
    Ax = np.column_stack([pixel_from_conditioned(b, vp_x.T) for b in vp_x.basis.T])  # T^-1 B
    Ay = np.column_stack([pixel_from_conditioned(b, vp_y.T) for b in vp_y.basis.T])
    l = cross3(hx, hy)
    L = np.column_stack(
        [cross3(Ax[:, 0], hy), cross3(Ax[:, 1], hy), cross3(hx, Ay[:, 0]), cross3(hx, Ay[:, 1])]
    )  # dl / dt, (3, 4)
    values = line_edge_values(l, K, width)
    if not np.all(np.isfinite(values)):
        return values, np.full((3, 3), np.nan)
    a, b, c = l
    d = np.asarray(K, float).T @ l
    nd = math.sqrt(float(d @ d))
    G = np.zeros((3, 3))  # d values / d l
    for k, u in enumerate(edge_columns(width)):
        G[k] = [-u / b, (a * u + c) / (b * b), -1.0 / b]
    G[2] = ((np.eye(3)[1] - d[1] * d / (nd * nd)) / nd) @ np.asarray(K, float).T
    J = G @ L
    S = np.zeros((4, 4))
    S[:2, :2], S[2:, 2:] = vp_x.cov_tangent, vp_y.cov_tangent
    C = J @ S @ J.T
    return values, 0.5 * (C + C.T)


def true_edge_heights(K, d, W):
    """(v_L, v_R) of the horizon ``K^-T d`` at u = 0 and u = W - 1 (d: the vertical direction)."""
    M = np.zeros((3, 3))
    M[:, 2] = d
    return edge_values(K[0, 0], K[0, 2], K[1, 2], M, W)[:2]


def truth_edge_covariance(K, d, C_d, W):
    """(2, 2) covariance of the true edge heights from the covariance ``C_d`` (3, 3) of the
    true vertical direction (first order, central differences)."""
    J = np.zeros((2, 3))
    for k in range(3):
        e = np.zeros(3)
        e[k] = 1e-7
        J[:, k] = (true_edge_heights(K, d + e, W) - true_edge_heights(K, d - e, W)) / 2e-7
    return J @ C_d @ J.T


def horizon_errors(he, v_true, out, key, C_true=None):
    """Append the horizon's normalised errors to ``out[key + ...]``; count those without σ."""
    if he.v is None or he.cov is None:
        out[key + "_none"].append(he.reason or "?")
        return
    d = he.v - v_true
    out[key + "_z"].extend(d / he.sigma)
    out[key + "_px"].extend(np.abs(d))
    out[key + "_sig"].extend(he.sigma)
    out[key + "_m"].append(float(np.sqrt(d @ np.linalg.solve(he.cov, d))))
    if C_true is not None:
        C = he.cov + C_true
        out[key + "_m_tc"].append(float(np.sqrt(d @ np.linalg.solve(C, d))))
        out[key + "_z_tc"].extend(d / np.sqrt(np.diag(C)))


def horizon_added_time(r, reps=10, best_of=5):
    """CPU seconds the horizon's σ adds to one analysis: the calibration's covariance with the
    horizon's outputs minus without (the modes calibrate() tries), plus the property
    ``horizon_edges``, which analyze asks for once."""
    cal = r.calibration
    if cal is None:
        return None
    finite = all(abs(vp.h[2]) > 1e-12 * np.linalg.norm(vp.h) for vp in r.vps.values())
    modes = ("3vp", "2vp") if len(r.vps) == 3 and finite else (cal.mode,)
    best = {False: np.inf, True: np.inf}
    for _ in range(best_of):
        for wh in (False, True):  # back to back, A then B
            t = time.process_time()
            for _ in range(reps):
                for m in modes:
                    try:
                        calibration_covariance(
                            r.vps, r.width, r.height, CameraPrior(), m, with_horizon=wh
                        )
                    except Exception:  # a mode that fails fails in both
                        pass
                if wh:
                    r.horizon_edges
            best[wh] = min(best[wh], (time.process_time() - t) / reps)
    return best[True] - best[False]


def measure(im, K, D, params, C_truth=None, vertical=2, timing=False):
    """Normalised errors of one image: dict of lists (f, cx, cy, vp_z, vp_m, vp_ang2, vp_trC;
    vp_m_tc: the Mahalanobis distance with the truth's own covariance ``C_truth`` added;
    hz_* / hzcal_*: the reported / the calibration's horizon, see the module docstring).
    ``vertical``: the column of D that is the vertical direction."""
    r = analyze_image(im, params=params)
    out = {
        k: []
        for k in (
            "f",
            "cx",
            "cy",
            "vp_z",
            "vp_m",
            "vp_ang2",
            "vp_trC",
            "vp_neff",
            "vp_m_tc",
            "time",
        )
    }
    out["truths_px"] = []
    for key in ("hz", "hzxyline", "hzcal", "hzxy"):
        for k in ("_z", "_px", "_sig", "_m", "_m_tc", "_z_tc", "_none"):
            out[key + k] = []
    W = r.width
    v_true = true_edge_heights(K, D[:, vertical], W)
    C_hz_true = None
    if C_truth is not None and np.all(np.isfinite(C_truth[vertical])):
        C_hz_true = truth_edge_covariance(K, D[:, vertical], C_truth[vertical], W)
    horizon_errors(r.horizon_edges, v_true, out, "hz", C_hz_true)
    if vertical == 1:
        # YUD's other usual truth: the line through its two horizontal VPs (free of K; YUD's
        # directions are not orthogonal, so the two truths differ, see bench_yud.py)
        v_alt = line_edge_heights(np.cross(K @ D[:, 0], K @ D[:, 2]), W)
        if v_alt is not None:
            horizon_errors(r.horizon_edges, v_alt, out, "hzxy")
            out["truths_px"].extend(np.abs(v_alt - v_true))
    if r.frame is not None and "X" in r.vps and "Y" in r.vps:
        fr = r.frame
        Kf = np.array([[fr.f, 0, fr.cx], [0, fr.f, fr.cy], [0, 0, 1.0]])
        cov = xy_line_edge_covariance(r.vps["X"], r.vps["Y"], Kf, W)[1]
        horizon_errors(
            horizon_edges(edge_values(fr.f, fr.cx, fr.cy, fr.dirs, W), cov, W, r.height),
            v_true,
            out,
            "hzxyline",
            C_hz_true,
        )
    if r.calibration is not None:
        cal = r.calibration
        horizon_errors(
            horizon_edges(cal.horizon_values, cal.cov_horizon, W, r.height),
            v_true,
            out,
            "hzcal",
            C_hz_true,
        )
    if timing:
        dt = horizon_added_time(r)
        if dt is not None:
            out["time"].append(dt)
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
            out["vp_ang2"].append(ang**2)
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
        print(
            f"    {k:10s} {len(z):4d} {np.median(z):10.2f} {100 * np.mean(z <= 1.96):11.1f}% {z.max():9.1f}"
        )
    m = np.concatenate([r["vp_m"] for r in rows])
    print(
        f"    {'vp_mahal':10s} {len(m):4d} {np.median(m):10.2f} {100 * np.mean(m**2 <= CHI2_2_95):11.1f}% "
        f"{m.max():9.1f}   (95 % region: m^2 <= 5.99)"
    )
    mt = np.concatenate([r["vp_m_tc"] for r in rows])
    if len(mt):
        print(
            f"    {'vp_mahal+':10s} {len(mt):4d} {np.median(mt):10.2f} {100 * np.mean(mt**2 <= CHI2_2_95):11.1f}% "
            f"{mt.max():9.1f}   (with the truth's own σ added: hand-labelled YUD directions)"
        )
    tp = np.array([x for r in rows for x in r["truths_px"]])
    if len(tp):
        print(
            f"    the two YUD horizon truths (K^-T d_vertical; line through the horizontal VPs) differ by "
            f"a median {np.median(tp):.2f} px per edge (p90 {np.percentile(tp, 90):.1f} px)"
        )
    for key, what in (
        ("hz", "horizon as reported (frame heights, calibration's covariance)"),
        ("hzxyline", "frame heights with the covariance of the X-Y VP line (K-free; diagnostic)"),
        ("hzcal", "calibration's own horizon with its covariance (diagnostic)"),
        ("hzxy", "horizon as reported, against the line through the two horizontal truth VPs"),
    ):
        z = np.abs(np.concatenate([r[key + "_z"] for r in rows]))
        m = np.array([x for r in rows for x in r[key + "_m"]])
        none = [x for r in rows for x in r[key + "_none"]]
        if len(z) == 0:
            continue
        px = np.concatenate([r[key + "_px"] for r in rows])
        sg = np.concatenate([r[key + "_sig"] for r in rows])
        print(
            f"    {what}: {len(m)} images, {len(none)} without σ; |error| median {np.median(px):.2f} px, "
            f"σ median {np.median(sg):.2f} px"
        )
        print(
            f"      {'edge z':10s} {len(z):4d} {np.median(z):10.2f} {100 * np.mean(z <= Z95):11.1f}% {z.max():9.1f}"
            f"   (true heights inside the 95 % intervals)"
        )
        print(
            f"      {'joint m':10s} {len(m):4d} {np.median(m):10.2f} {100 * np.mean(m**2 <= CHI2_2_95):11.1f}% "
            f"{m.max():9.1f}   (both heights, 95 % region m^2 <= 5.99)"
        )
        zt = np.abs(np.concatenate([r[key + "_z_tc"] for r in rows]))
        mt = np.array([x for r in rows for x in r[key + "_m_tc"]])
        if len(zt):
            print(
                f"      {'edge z+':10s} {len(zt):4d} {np.median(zt):10.2f} {100 * np.mean(zt <= Z95):11.1f}% "
                f"{zt.max():9.1f}   (with the truth's own σ added)"
            )
            print(
                f"      {'joint m+':10s} {len(mt):4d} {np.median(mt):10.2f} {100 * np.mean(mt**2 <= CHI2_2_95):11.1f}% "
                f"{mt.max():9.1f}"
            )
        if none:
            print(f"      without σ: {sorted(set(none))}")
    t = np.array([x for r in rows for x in r["time"]])
    if len(t):
        print(
            f"    added CPU time of the horizon's σ per image: median {1e3 * np.median(t):.3f} ms, "
            f"max {1e3 * t.max():.3f} ms (best of 5, A/B)"
        )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--yud", default=os.path.join(SHARED, "data", "yud"))
    ap.add_argument("--scenes", default=os.path.join(SHARED, "scenes"))
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--fit", action="store_true", help="estimate the angular floor from the scenes")
    ap.add_argument("--verbose", action="store_true")
    ap.add_argument(
        "--timing", action="store_true", help="measure the CPU time the horizon's σ adds"
    )
    a = ap.parse_args()
    runs_model = AutoParams()
    runs = {
        "formal (segment fit only)": AutoParams(vp_independent_segments=float("inf")),
        f"model (at most {N_INDEPENDENT:g} independent segments per direction)": runs_model,
    }
    for label, items in (
        ("synthetic scenes (15)", scene_items(a.scenes, a.limit)),
        (
            "YUD development half (51) -- check only, not used for the constants",
            yud_items(a.yud, a.limit),
        ),
    ):
        res = {k: [] for k in runs}
        vertical = 2 if label.startswith("synthetic") else 1  # YUD's vertical is its column 1
        for name, im, K, D, *rest in items:
            for k, p in runs.items():
                o, r = measure(
                    im, K, D, p, *rest, vertical=vertical, timing=a.timing and p is runs_model
                )
                res[k].append(o)
                if a.verbose and r.horizon_edges.sigma is not None:
                    he = r.horizon_edges
                    vt = true_edge_heights(K, D[:, vertical], r.width)
                    print(
                        f"    {name:22s} {k[:6]} horizon v={he.v.round(1)} ± {he.sigma.round(1)} "
                        f"(true {vt.round(1)}) z={((he.v - vt) / he.sigma).round(2)}"
                    )
                if a.verbose:
                    cal = r.calibration
                    sf = np.sqrt(cal.cov_intrinsics[0, 0]) if cal else np.nan
                    print(
                        f"    {name:22s} {k[:6]} f={cal.f if cal else np.nan:8.1f} ± {sf:6.1f} "
                        f"(true {K[0, 0]:.1f}) vp_deg={np.degrees(np.sqrt(o['vp_ang2'])).round(2)} "
                        f"vp_sig_deg={np.degrees(np.sqrt(np.array(o['vp_trC']) / 2)).round(3)}"
                    )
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
                print(
                    f"  fit: N_independent = {n:.2f} over {len(a2)} directions "
                    f"(median angle {np.degrees(np.median(np.sqrt(a2))):.4f} deg)"
                )


if __name__ == "__main__":
    main()
