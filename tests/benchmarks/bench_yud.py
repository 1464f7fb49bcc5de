"""Benchmark of the automatic pipeline on the York Urban Database (development half).

Run by hand (not collected by pytest):  python tests/benchmarks/bench_yud.py [YUD_DIR] [--runs N]

Figures exactly as defined in the database's README (../shared/data/yud/README.md):
* focal error |f - 674.918| / 674.918 of the self-calibrated camera (no camera given);
* VP angular error: estimated VPs turned into unit 3-D directions through the *ground-truth*
  K, matched one-to-one to the ground-truth directions (``vp``, y-up frame flipped to the
  y-down pixel frame) by the Hungarian method, sign-invariant; median, mean and AA@3/5/10
  (area under the cumulative error curve up to 3/5/10 deg, %). A missing VP counts as 90 deg;
* horizon error (the headline, the published YUD protocol of Lezama et al. 2014 / Zhai et
  al. 2016, :func:`protocol_horizon`): the true horizon is the line through the two horizontal
  ground-truth VPs (columns 0 and 2 of the non-orthogonal ``vp``) projected with f = 1.08 W and
  YUD's principal point; the error is the larger vertical distance at the left and right edges
  (Matlab x = 1 and x = W, i.e. 0-based u = 0 and W - 1) over H; AUC of its sorted-error curve
  capped at 0.25, divided by 0.25. Two other truths are printed as diagnostics: ``K^-T
  d_vertical`` (true K) and the line through the horizontal GT VPs through the true K;
* time per image (median over runs of analyze_image, image already loaded), wall and CPU
  (process time: the machine is shared).

A diagnostic line compares the VPs with the truth refitted on its hand-labelled segments
undistorted with our k1, k2 (:func:`gt_undistorted`): YUD's truth was fitted on the distorted
photo, so a correct undistortion is otherwise scored as error.

Two fixed halves: the 51 images sorted by name, A = even positions, B = odd positions
(:func:`halves`). Every figure is printed on A, on B and on all. Any constant chosen on these
data is chosen on A and checked on B (``--half A`` runs one half, ``--const MODULE.NAME=V``
sets a module constant of sv3dvision.core for such a choice).

Diagnostics of the horizon (each scored by the published protocol): other horizons of the
same result (:func:`horizon_variants`: the frame's ``K^-T d_Z``, the line through the X and Y
VPs, the fit without the extra directions, a free line through all horizontal VPs, the
reported one carried into the photo's distorted pixels); the share of images whose true
edge heights fall inside the reported 95 % ellipse (``horizon_edges``), and how many of those
outside carry a warning that the frame is not to be trusted (:data:`FLAG_CODES`).

``--given-camera`` gives the program the true f and principal point (the published real-time
method the issue compares with was given them); the focal error is then 0 by construction.

``--oracle`` instead measures what is reachable: YUD's hand-labelled segments
(``NAMELinesAndVP.mat``, 1-based -> 0-based) per ground-truth group through our estimator
``vanishing_point_from_segments``; the horizon from the estimated vertical VP with the TRUE K
(``K^-T K^-1 v_z``) and with the K self-calibrated from those VPs; and two checks of the ground
truth itself (its orthogonalised frame; the line through its two horizontal VPs). It also
checks that the ground truth is the *unweighted algebraic* fit (smallest eigenvector of the
sum of n n^T, n the unit calibrated normals K^T l) of those segments.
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
from bench_common import (  # noqa: E402, F401 (auc, halves, set_constants: for bench_ecd)
    add_tuning_arguments,
    auc,
    halves,
    set_constants,
    tuned_params,
)

from sv3dvision.core.auto import analyze_image, fitted_horizon  # noqa: E402
from sv3dvision.core.scene import CameraPrior  # noqa: E402

# problem codes that say a frame is not to be trusted (sv3dvision.core.auto)
FLAG_CODES = ("frame_inconsistent", "horizon_scatter")
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "yud"))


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


def protocol_horizon(root, name, W):
    """The true horizon of the published YUD protocol (the database README): the line through
    the two horizontal GT VPs (columns 0 and 2 of the non-orthogonal ``vp``) projected with
    f = 1.08 W and YUD's principal point, as (3,) homogeneous line in 0-based pixels (so that
    the protocol's Matlab x = 1 and x = W are u = 0 and W - 1)."""
    cp = sio.loadmat(os.path.join(root, "cameraParameters.mat"))
    pp = cp["pp"].ravel() - 1.0
    f = 1.08 * W
    Kp = np.array([[f, 0, pp[0]], [0, f, pp[1]], [0, 0, 1.0]])
    D = load_gt(root, name)
    return np.cross(Kp @ D[:, 0], Kp @ D[:, 2])


def protocol_horizon_error(h_est, h_true, W, H):
    """Larger vertical distance between two horizons at u = 0 and u = W - 1, over H."""

    def y_at(h, x):
        return -(h[0] * x + h[2]) / h[1] if abs(h[1]) > 1e-12 else np.inf

    if h_est is None:
        return np.inf
    return max(abs(y_at(h_est, x) - y_at(h_true, x)) for x in (0.0, float(W - 1))) / H


def photo_horizon(r, h=None):
    """The horizon ``h`` (default ``r.horizon``, undistorted px) carried into the photo's own
    (distorted) pixels with the result's k1, k2: the line through the points where the curved
    image of the horizon crosses the edge columns u = 0 and W - 1 (the truths were labelled on
    the distorted photos). ``h`` itself when no distortion was applied."""
    from sv3dvision.core.frames import distort_pixels

    h = r.horizon if h is None else h
    if h is None or not (r.k1 or r.k2) or r.frame is None or abs(h[1]) < 1e-12:
        return h
    fr = r.frame
    u = np.linspace(-0.3 * r.width, 1.3 * r.width, 801)
    pts = distort_pixels(
        np.column_stack([u, -(h[0] * u + h[2]) / h[1]]), fr.f, fr.cx, fr.cy, r.k1, r.k2
    )
    ud, vd = pts[:, 0], pts[:, 1]
    if not (np.all(np.diff(ud) > 0) and ud[0] < 0 and ud[-1] > r.width - 1):
        return h  # the model folds over this range: left undistorted
    p0 = np.array([0.0, np.interp(0.0, ud, vd), 1.0])
    p1 = np.array([r.width - 1.0, np.interp(r.width - 1.0, ud, vd), 1.0])
    return np.cross(p0, p1)


def free_line_fit(r):
    """The line through all the horizontal VPs of a result, weighted by their covariances,
    *without* the vertical (slope free): ``argmin sum (l . h)^2 / (l^T C l)`` (diagnostic)."""
    from sv3dvision.core.auto import horizontal_vps

    hv = horizontal_vps(r)
    if len(hv) < 2:
        return None
    H = np.array([v.h for v in hv])
    C = [v.cov_h for v in hv]
    w = np.ones(len(hv))
    l = None
    for _ in range(10):
        M = (H * w[:, None]).T @ H
        l = np.linalg.eigh(M)[1][:, 0]
        w = 1.0 / np.maximum([l @ c @ l for c in C], 1e-300)
    return l


def centre_pp_fit(r):
    """The reported fit with the principal point at the image centre (diagnostic)."""
    from sv3dvision.core.atlanta import fit_horizon
    from sv3dvision.core.auto import horizontal_vps

    hv = horizontal_vps(r)
    if "Z" not in r.vps or not hv:
        return None
    pp = np.array([(r.width - 1) / 2.0, (r.height - 1) / 2.0])
    return fit_horizon(r.vps["Z"].h, pp, [v.h for v in hv], [v.cov_h for v in hv])[0]


def horizon_variants(r):
    """Other horizons of one result (diagnostics: each is scored by the same protocol)."""
    Kf = None
    if r.frame is not None:
        fr = r.frame
        Kf = np.array([[fr.f, 0, fr.cx], [0, fr.f, fr.cy], [0, 0, 1.0]])
    return {
        "frame K^-T d_Z": None if Kf is None else np.linalg.inv(Kf).T @ fr.dirs[:, 2],
        "line X-Y VPs": (
            np.cross(r.vps["X"].h, r.vps["Y"].h) if "X" in r.vps and "Y" in r.vps else None
        ),
        "fit X, Y | Z": fitted_horizon(r, extra=False),
        "fit all horizontal | Z": fitted_horizon(r, extra=True),
        "reported, in photo pixels": photo_horizon(r),
        "free line, all horizontal": free_line_fit(r),
        "fit all | Z, pp at centre": centre_pp_fit(r),
    }


def horizon_mahalanobis(r, h_true, cov_true=None):
    """Squared Mahalanobis distance (2 dof) of the true edge heights from the reported ones
    (``r.horizon_edges``: heights and covariance at u = 0, W - 1), or nan without a covariance.
    ``cov_true``: the truth's own (2, 2) covariance of those heights, added."""
    e = r.horizon_edges
    if e.v is None or e.cov is None or abs(h_true[1]) < 1e-12:
        return float("nan")
    t = np.array([-(h_true[0] * u + h_true[2]) / h_true[1] for u in e.u])
    d = e.v - t
    C = e.cov if cov_true is None else e.cov + cov_true
    try:
        return float(d @ np.linalg.solve(C, d))
    except np.linalg.LinAlgError:
        return float("nan")


def coverage_line(rows, key="m2"):
    """Share of images whose true horizon is inside the reported 95 % ellipse, and the flags
    (``key``: the row's squared Mahalanobis distance)."""
    m2 = np.array([r[key] for r in rows], float)
    ok = np.isfinite(m2)
    flagged = np.array([r.get("flagged", False) for r in rows])
    out = (
        f"horizon 95 % ellipse covers the truth in {100 * np.mean(m2[ok] <= 5.991):.0f} % of "
        f"{ok.sum()} images with a covariance"
    )
    bad = ok & (m2 > 5.991)
    out += (
        f"; outside: {bad.sum()}, of which flagged {int(np.sum(bad & flagged))}; flagged inside: "
        f"{int(np.sum(~bad & flagged))}"
    )
    return out


def load_gt(root, name):
    """Ground-truth unit directions (3, 3) in the y-down camera frame (columns; vertical = 1)."""
    gt = sio.loadmat(os.path.join(root, name, name + "GroundTruthVP_CamParams.mat"))["vp"]
    D = np.diag([1.0, -1.0, 1.0]) @ gt  # y-up -> y-down camera frame
    return D / np.linalg.norm(D, axis=0)


def gt_undistorted(root, name, K, cam, k1, k2):
    """The ground-truth directions (3, 3) refitted as YUD fits them (unweighted algebraic fit
    of the calibrated normals through the true K) on its hand-labelled segments *undistorted
    with our estimate* (k1, k2 on our camera ``cam`` = (f, cx, cy), as the pipeline undistorts
    its own segments). YUD's truth was fitted on the distorted photo, so a correct undistortion
    moves our directions away from it; this version of the truth is in our frame. Diagnostic
    only: it uses our k1."""
    from sv3dvision.core.frames import undistort_pixels

    m = sio.loadmat(os.path.join(root, name, name + "LinesAndVP.mat"))
    L = m["lines"] - 1.0
    a = undistort_pixels(L[0::2], *cam, k1, k2)
    b = undistort_pixels(L[1::2], *cam, k1, k2)
    grp = m["vp_association"].ravel()
    D = load_gt(root, name).copy()
    for g in (1, 2, 3):
        sel = grp == g
        if sel.sum() < 2:
            continue
        nrm = (
            K.T @ np.cross(np.c_[a[sel], np.ones(sel.sum())], np.c_[b[sel], np.ones(sel.sum())]).T
        ).T
        nrm /= np.linalg.norm(nrm, axis=1)[:, None]
        D[:, g - 1] = np.linalg.eigh(nrm.T @ nrm)[1][:, 0]
    return D


def matched_errors(est, D):
    """Angles (deg) of unit directions ``est`` (list of (3,)) matched to the columns of D
    (Hungarian, sign-free); a missing direction counts 90 deg."""
    out = [90.0, 90.0, 90.0]
    if est:
        C = np.degrees(np.arccos(np.clip(np.abs(np.array(est) @ D), 0, 1)))
        for i, j in zip(*linear_sum_assignment(C)):
            out[j] = C[i, j]
    return out


def oracle(root, names):
    from sv3dvision.core.calibration import calibrate
    from sv3dvision.core.scene import CameraPrior
    from sv3dvision.core.vanishing import vanishing_point_from_segments

    K = true_camera(root)
    Ki = np.linalg.inv(K)
    keys = ("true_K", "self_K", "self_K_R", "xy_line", "gt_orthogonal", "gt_xy_line")
    he = {k: [] for k in keys}
    vp_err, alg_err, fe = [], [], []
    for n in names:
        m = sio.loadmat(os.path.join(root, n, n + "LinesAndVP.mat"))
        L = m["lines"] - 1.0  # Matlab 1-based -> 0-based pixel centres
        segs = np.column_stack([L[0::2], L[1::2]])
        grp = m["vp_association"].ravel()
        D = load_gt(root, n)
        go = sio.loadmat(os.path.join(root, n, n + "GroundTruthVP_Orthogonal_CamParams.mat"))[
            "vp_orthogonal"
        ]
        Do = np.diag([1.0, -1.0, 1.0]) @ go
        ht = Ki.T @ D[:, 1]
        vps = {}
        for g in (1, 2, 3):
            sel = grp == g
            if sel.sum() < 2:
                continue
            vps[g] = vanishing_point_from_segments(
                segs[sel], 640, 480, weighting="length", robust=True, sigma_px=1.0
            )
            d = unit3(Ki @ vps[g].h)
            vp_err.append(np.degrees(np.arccos(min(1.0, abs(d @ D[:, g - 1])))))
            p1 = np.column_stack([segs[sel, :2], np.ones(sel.sum())])
            p2 = np.column_stack([segs[sel, 2:], np.ones(sel.sum())])
            nrm = (K.T @ np.cross(p1, p2).T).T
            nrm /= np.linalg.norm(nrm, axis=1)[:, None]
            d_alg = np.linalg.eigh(nrm.T @ nrm)[1][:, 0]
            alg_err.append(np.degrees(np.arccos(min(1.0, abs(d_alg @ D[:, g - 1])))))
        vz = vps[2].h if 2 in vps else None
        he["true_K"].append(horizon_error(None if vz is None else Ki.T @ Ki @ vz, ht, 640, 480))
        he["xy_line"].append(
            horizon_error(
                np.cross(vps[1].h, vps[3].h) if 1 in vps and 3 in vps else None, ht, 640, 480
            )
        )
        he["gt_orthogonal"].append(horizon_error(Ki.T @ Do[:, 1], ht, 640, 480))
        he["gt_xy_line"].append(horizon_error(np.cross(K @ D[:, 0], K @ D[:, 2]), ht, 640, 480))
        cal = calibrate(
            {ax: vps[g] for ax, g in (("X", 1), ("Z", 2), ("Y", 3)) if g in vps},
            640,
            480,
            CameraPrior(),
        )
        if hasattr(cal, "K") and vz is not None:
            Kei = np.linalg.inv(cal.K)
            he["self_K"].append(horizon_error(Kei.T @ Kei @ vz, ht, 640, 480))
            he["self_K_R"].append(horizon_error(Kei.T @ cal.R[:, 2], ht, 640, 480))
            fe.append(abs(cal.f - K[0, 0]) / K[0, 0])
        else:
            he["self_K"].append(np.inf)
            he["self_K_R"].append(np.inf)
            fe.append(np.inf)
    print(f"oracle over {len(names)} images (hand-labelled segments, our VP estimator)")
    print(
        f"  ground truth = unweighted algebraic fit: median / max deviation "
        f"{np.median(alg_err):.4f} / {np.max(alg_err):.3f} deg"
    )
    print(
        f"  VP error median / mean {np.median(vp_err):.3f} / {np.mean(vp_err):.3f} deg; "
        f"AA@3/5/10 {auc(vp_err, 3):.1f} / {auc(vp_err, 5):.1f} / {auc(vp_err, 10):.1f} %"
    )
    print(
        f"  self-calibrated focal error median / mean {100 * np.median(fe):.2f} / "
        f"{100 * np.mean(np.array(fe)[np.isfinite(fe)]):.2f} %"
    )
    labels = {
        "true_K": "vertical VP, TRUE K (K^-T K^-1 v_z)",
        "self_K": "vertical VP, self-calibrated K",
        "self_K_R": "self-calibrated K^-T R e_Z",
        "xy_line": "line through the two horizontal VPs",
        "gt_orthogonal": "GT's own orthogonalised frame",
        "gt_xy_line": "GT's own two horizontal VPs",
    }
    for k in keys:
        print(
            f"  horizon AUC {auc(he[k], 0.25):6.2f} %  median {np.median(he[k]):.4f}  {labels[k]}"
        )


def unit3(v):
    return v / np.linalg.norm(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--oracle", action="store_true", help="what is reachable (see the docstring)")
    ap.add_argument(
        "--given-camera",
        action="store_true",
        help="give the program the TRUE focal length and principal point (as the "
        "published real-time method was given them): a like-for-like comparison",
    )
    ap.add_argument("--save", metavar="JSON", help="write the per-image figures to this file")
    add_tuning_arguments(ap)
    a = ap.parse_args()
    params = tuned_params(a)
    K = true_camera(a.root)
    f_true = K[0, 0]
    Kinv = np.linalg.inv(K)
    prior = (
        CameraPrior(focal_px=f_true, principal_point=(K[0, 2], K[1, 2]))
        if a.given_camera
        else CameraPrior()
    )
    if a.given_camera:
        print("camera GIVEN: f and principal point of the database's calibration")
    names = sorted(os.path.basename(d) for d in glob.glob(os.path.join(a.root, "P*")))
    if a.limit:
        names = names[: a.limit]
    A, B = halves(names)
    if a.half:
        names = A if a.half == "A" else B
    if a.oracle:
        oracle(a.root, names)
        return
    rows = []
    print(
        f"{'image':10s} {'f':>7s} {'f_err%':>7s} {'vp_err_deg (matched)':>22s} {'hor_pub':>8s} {'ms':>6s} {'cpu_ms':>6s} notes"
    )
    for n in names:
        im = cv2.imread(os.path.join(a.root, n, n + ".jpg"), cv2.IMREAD_GRAYSCALE)
        D = load_gt(a.root, n)
        times, cpu = [], []
        for _ in range(a.runs):
            t, c = time.perf_counter(), time.process_time()
            r = analyze_image(im, prior, params=params)
            times.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        est = [Kinv @ vp.h for vp in r.vps.values()]
        est = [e / np.linalg.norm(e) for e in est]
        vp_err = matched_errors(est, D)
        vp_err_joint = [90.0] * 3
        if r.frame is not None:
            vp_err_joint = matched_errors([unit3(Kinv @ r.frame.vp_h(i)) for i in range(3)], D)
        h_true = Kinv.T @ D[:, 1]
        h_true = h_true / np.hypot(h_true[0], h_true[1])
        he = horizon_error(r.horizon, h_true, r.width, r.height)
        # the horizon as the vanishing line through the two horizontal GT VPs (K-free)
        he_xy = horizon_error(r.horizon, np.cross(K @ D[:, 0], K @ D[:, 2]), r.width, r.height)
        cal = r.calibration
        f = cal.f if cal is not None else np.nan
        fe = abs(f - f_true) / f_true if cal is not None else np.inf
        notes = ";".join(p.code for p in r.problems)
        mode = cal.mode if cal is not None else "-"
        vp_und = vp_err
        if (r.k1 or r.k2) and r.frame is not None:
            Du = gt_undistorted(a.root, n, K, (r.frame.f, r.frame.cx, r.frame.cy), r.k1, r.k2)
            vp_und = matched_errors(est, Du)
        h_pub = protocol_horizon(a.root, n, r.width)
        hp = protocol_horizon_error(r.horizon, h_pub, r.width, r.height)
        m2 = horizon_mahalanobis(r, h_pub)
        variants = {
            k: protocol_horizon_error(h, h_pub, r.width, r.height)
            for k, h in horizon_variants(r).items()
        }
        flagged = any(p.code in FLAG_CODES for p in r.problems)
        rows.append(
            dict(
                name=n,
                hp=hp,
                hv=variants,
                m2=m2,
                flagged=flagged,
                n_extra=len(r.extra_vps),
                fe=fe,
                vp=vp_err,
                vpj=vp_err_joint,
                he=he,
                t=statistics.median(times),
                cpu=statistics.median(cpu),
                fm=abs(r.frame.f - f_true) / f_true if r.frame else np.inf,
                vpu=vp_und,
                he_xy=he_xy,
            )
        )
        print(
            f"{n:10s} {f:7.1f} {100 * fe:7.2f} {np.array2string(np.array(vp_err), precision=2):>22s} "
            f"{hp:8.4f} m2={m2:7.1f} {1000 * statistics.median(times):6.1f} {1000 * statistics.median(cpu):6.1f} {mode} k1={r.k1:+.3f} "
            f"fjoint_err={100 * rows[-1]['fm']:.2f}% "
            f"joint={np.array2string(np.array(vp_err_joint), precision=2)} {notes}"
        )
    if a.save:
        import json

        with open(a.save, "w") as fh:
            json.dump(
                [
                    {
                        k: (np.asarray(v).tolist() if k in ("vp", "vpj", "vpu") else v)
                        for k, v in r.items()
                    }
                    for r in rows
                ],
                fh,
                indent=1,
                default=float,
            )
    for label, part in (("half A", set(A)), ("half B", set(B)), ("all", set(names))):
        summary([r for r in rows if r["name"] in part], label)


def summary(rows, label):
    """The figures over ``rows`` (one per image), headed by ``label``."""
    if not rows:
        return
    fe = np.array([r["fe"] for r in rows])
    fm = np.array([r["fm"] for r in rows])
    vp = np.concatenate([r["vp"] for r in rows])
    he = np.array([r["he"] for r in rows])
    hp = np.array([r["hp"] for r in rows])
    ts = np.array([r["t"] for r in rows])
    print()
    print(f"== {label}: {len(rows)} images")
    print(
        f"focal error median / mean    {100 * np.median(fe):.2f} % / {100 * np.mean(fe[np.isfinite(fe)]):.2f} % "
        f"(failed: {np.sum(~np.isfinite(fe))})"
    )
    print(f"  joint-fit focal median     {100 * np.median(fm):.2f} %")
    print(f"VP error median / mean       {np.median(vp):.3f} / {np.mean(vp):.3f} deg")
    vpj = np.concatenate([r["vpj"] for r in rows])
    print(
        f"  joint-fit VP median / mean {np.median(vpj):.3f} / {np.mean(vpj):.3f} deg; AA@10 {auc(vpj, 10):.1f} %"
    )
    print(f"AA@3 / AA@5 / AA@10          {auc(vp, 3):.1f} / {auc(vp, 5):.1f} / {auc(vp, 10):.1f} %")
    vpu = np.concatenate([r["vpu"] for r in rows])
    n_und = sum(1 for r in rows if r["vpu"] is not r["vp"])
    print(
        f"  vs the truth refitted on its labelled segments undistorted with our k1, k2 ({n_und} images "
        f"with k1 != 0; diagnostic): VP median / mean {np.median(vpu):.3f} / {np.mean(vpu):.3f} deg, "
        f"AA@3/5/10 {auc(vpu, 3):.1f} / {auc(vpu, 5):.1f} / {auc(vpu, 10):.1f} %"
    )
    print(
        f"horizon AUC (0.25), published protocol  {auc(hp, 0.25):.2f} %  (median error {np.median(hp):.4f})"
    )
    print(
        f"  diagnostic truths: K^-T d_vertical {auc(he, 0.25):.2f} %; line through the two horizontal "
        f"GT VPs, true K {auc(np.array([r['he_xy'] for r in rows]), 0.25):.2f} %"
    )
    for k in rows[0]["hv"]:
        e = np.array([r["hv"][k] for r in rows])
        print(f"  variant {k:24s} {auc(e, 0.25):6.2f} %  (median {np.median(e):.4f})")
    print("  " + coverage_line(rows))
    print(
        f"  extra horizontal directions found: {sum(r['n_extra'] for r in rows)} in "
        f"{sum(1 for r in rows if r['n_extra'])} images"
    )
    print(
        f"time per image median / max  {1000 * np.median(ts):.1f} / {1000 * ts.max():.1f} ms (wall)"
    )
    cs = np.array([r["cpu"] for r in rows])
    print(
        f"CPU time per image median    {1000 * np.median(cs):.1f} ms (process time; the machine is shared)"
    )


if __name__ == "__main__":
    main()
