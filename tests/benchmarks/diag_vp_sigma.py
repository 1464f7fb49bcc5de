"""Why are the automatic VP direction σ too small in the tails?  Diagnosis on the synthetic scenes.

Run by hand (not collected by pytest):
    python tests/benchmarks/diag_vp_sigma.py [--scenes DIR] [--limit N] [--true-k]
        [--true-camera] [--param name=value ...] [--sigma0-floor PX --n-cand N ...]
        [--png-dir DIR] [--csv OUT]

For every matched VP direction of the 15 synthetic scenes (exact truth; matched as in
``bench_uncertainty.py``, through the TRUE K, sign-free) it prints: the angular error and σ
(deg, σ = sqrt(tr C / 2)), the Mahalanobis distance m (95 % region m <= 2.448), the number of
segments fitted and their Kish n_eff, the cap factor max(1, n_eff / N_INDEPENDENT), the
widening factor of ``auto._consistent_vp`` (and whether the frame's direction replaced the
own fit), the angle of the direction from the optical axis (90 deg = VP at infinity), the
length-weighted mean segment length, k1 estimated vs true, the calibration mode, and the
frame's direction error. The internals are read by wrapping ``auto.with_independence_cap``
and ``auto._consistent_vp`` (the pipeline itself is unchanged).

Per direction also (same segments, same labels, same subset as the pipeline's fit):

* ``rmsT`` / ``rmsF``: the weighted RMS residual (px) of the fitted segments at the TRUE VP
  and at the fit: what the fit absorbs;
* ``nM`` / ``errM``: the segments within 1.5 px and 1 deg of a ground-truth edge of the axis
  (truth.json ``segments_gt``, undistorted) and the error of a fit on those alone;
* ``hmax``: the largest leverage (hat value; they sum to 2) of one segment in the fit.

Options: ``--true-k`` runs the pipeline with the true k1, k2 given (CameraPrior);
``--true-camera`` gives the true f, principal point, k1, k2 (the undistortion is exact);
``--param`` sets AutoParams fields (``--param vp_sigma0_floor=1``: the optional σ0 floor);
``--sigma0-floor PX --n-cand N ...`` evaluates, after the fact, σ0 floored at PX with caps N;
``--png-dir DIR`` runs on lossless renders (``scenegen.py --preset NAME --out DIR/NAME``);
``--influence SCENE AXIS`` prints the segments that carry that direction's error (linearised
at the true VP: each segment's share of the VP step ``-N^-1 J^T W e``, ``e`` its residual at
the truth). Also printed per run: the coverage with the Huber-White (HC) and leave-one-out
(HC3) sandwich covariances in place of the formal one, and with the frame's direction.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys

import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
import sv3dvision.core.auto as auto  # noqa: E402
from sv3dvision.core.auto import AutoParams, analyze_image  # noqa: E402
from sv3dvision.core.auto_uncertainty import angular_error, direction_covariance, effective_number  # noqa: E402
from sv3dvision.core.frames import unit  # noqa: E402
from sv3dvision.core.scene import CameraPrior  # noqa: E402
from sv3dvision.core.vanishing import (  # noqa: E402
    condition_segments,
    geometric_residuals,
    vanishing_point_from_segments,
)

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared"))
EXT = 5.0
FLOOR_S0 = 0.0
N_CAND = (3.0,)
M95 = float(np.sqrt(5.991))

_log: dict = {}


def _install_wrappers():
    cap0, cons0 = auto.with_independence_cap, auto._consistent_vp

    def cap(vp, n):
        out = cap0(vp, n)
        _log.setdefault("formal", {})[id(out)] = vp
        return out

    def cons(vp, frame, ax_i, segs, W, H, probs, ax):
        out = cons0(vp, frame, ax_i, segs, W, H, probs, ax)
        formal = _log.get("formal", {}).get(id(vp))
        _log.setdefault("dirs", {})[ax] = dict(
            capped=vp, formal=formal, out=out, segs=np.array(segs), frame=frame, ax_i=ax_i
        )
        return out

    auto.with_independence_cap, auto._consistent_vp = cap, cons


def scene_items(root, limit, png_dir=None):
    """(name, grey image, truth) per scene; with ``png_dir`` the lossless ``image.png`` that
    ``scenegen.py --preset NAME --out png_dir/NAME`` rebuilds (same truth), where present."""
    for p in sorted(glob.glob(os.path.join(root, "*", "truth.json")))[: limit or None]:
        tr = json.load(open(p))
        name = os.path.basename(os.path.dirname(p))
        src = os.path.join(os.path.dirname(p), "image.jpg")
        if png_dir is not None:
            src = os.path.join(png_dir, name, "image.png")
            if not os.path.exists(src):
                continue
        im = cv2.imread(src, cv2.IMREAD_GRAYSCALE)
        yield os.path.basename(os.path.dirname(p)), im, tr


def sig_deg(vp, K):
    return float(np.degrees(np.sqrt(np.trace(direction_covariance(vp, K)[2]) / 2)))


def with_cov(vp, cov):
    from dataclasses import replace

    return replace(vp, cov_tangent=0.5 * (cov + cov.T))


def ax_name(tr, d):
    """The truth's axis name whose direction is d."""
    best = max(
        "XYZ",
        key=lambda a: abs(unit(np.array(tr["vanishing_points"][a]["direction_cam"], float)) @ d),
    )
    return best


def gt_offsets(segs, gt, max_px=1.5, max_deg=1.0):
    """Signed perpendicular offsets (N, 2) of segment endpoints from the nearest ground-truth
    edge line (undistorted px) whose direction is within max_deg and both endpoints within
    max_px, and the (N,) mask of segments so matched (also within the edge's extent)."""
    off = np.full((len(segs), 2), np.nan)
    ok = np.zeros(len(segs), bool)
    if not gt:
        return off, ok
    G = np.array([g.ravel() for g in gt])
    a, b = G[:, :2], G[:, 2:]
    t = b - a
    Lg = np.linalg.norm(t, axis=1)
    t = t / Lg[:, None]
    nrm = np.column_stack([-t[:, 1], t[:, 0]])
    for i, s in enumerate(segs):
        p1, p2 = s[:2], s[2:]
        d = (p2 - p1) / max(np.linalg.norm(p2 - p1), 1e-12)
        ang = np.degrees(np.arccos(np.clip(np.abs(t @ d), 0, 1)))
        o1, o2 = (p1 - a) @ nrm.T, (p2 - a) @ nrm.T
        o1, o2 = np.einsum("ij,ij->i", p1 - a, nrm), np.einsum("ij,ij->i", p2 - a, nrm)
        u1, u2 = np.einsum("ij,ij->i", p1 - a, t), np.einsum("ij,ij->i", p2 - a, t)
        inside = (np.minimum(u1, u2) > -EXT) & (np.maximum(u1, u2) < Lg + EXT)
        cand = (ang <= max_deg) & (np.abs(o1) <= max_px) & (np.abs(o2) <= max_px) & inside
        if cand.any():
            k = np.argmin(np.where(cand, np.abs(o1) + np.abs(o2), np.inf))
            off[i] = o1[k], o2[k]
            ok[i] = True
    return off, ok


def sandwich_cov(vp, segs, W, H):
    """Heteroscedasticity-consistent (Huber-White, HC1) tangent covariance of a VP fit:
    ``N^-1 (sum_i w_i^2 r_i^2 J_i^T J_i) N^-1 * n / (n - 2)`` with the fit's own weights ``w``
    and residuals ``r``: honest for the estimate whatever the true variance of each segment
    (the formal ``sigma0^2 N^-1`` assumes var r_i = sigma0^2 / w_i, i.e. falling with length)."""
    from sv3dvision.core.vanishing import _SegmentGeometry, conditioning_matrix, tangent_basis

    T = conditioning_matrix(W, H)
    geo = _SegmentGeometry(condition_segments(np.asarray(segs, float), T))
    r, Jv = geo.residuals(vp.v, 1.0 / T[0, 0], with_jacobian=True)
    J = Jv @ tangent_basis(vp.v)
    w = np.asarray(vp.weights, float)
    Ni = np.linalg.inv((J * w[:, None]).T @ J)
    h = w * np.einsum("ij,jk,ik->i", J, Ni, J)  # leverages (hat values), sum = 2
    Jw = J * (w * r)[:, None]
    n = max(float((w > 0).sum()), 3.0)
    C = Ni @ (Jw.T @ Jw) @ Ni * n / (n - 2)
    J3 = J * (w * r / np.maximum(1.0 - h, 1e-3))[:, None]  # HC3: leave-one-out residuals
    C3 = Ni @ (J3.T @ J3) @ Ni
    return 0.5 * (C + C.T), r, w, h, 0.5 * (C3 + C3.T)


def refit(segs, W, H, params, start):
    return vanishing_point_from_segments(
        segs,
        W,
        H,
        weighting="length",
        robust=True,
        sigma_px=params.inlier_sigma_px,
        max_iter=auto.VP_MAX_ITER,
        start=start,
    )


def analyse_scene(name, im, tr, params, true_k):
    cam = tr["camera"]
    K = np.array(cam["K"], float)
    D = np.array([tr["vanishing_points"][ax]["direction_cam"] for ax in "XYZ"], float).T
    D = D / np.linalg.norm(D, axis=0)
    prior = None
    if true_k == "k":
        prior = CameraPrior(k1=cam["k1"], k2=cam["k2"])
    elif true_k == "camera":  # undistortion exact: only the segments' own errors are left
        prior = CameraPrior(
            focal_px=cam["f_px"], principal_point=(cam["cx"], cam["cy"]), k1=cam["k1"], k2=cam["k2"]
        )
    _log.clear()
    r = analyze_image(im, prior=prior, params=params)
    p = auto.resolve_params(params, r.width, r.height)
    rows = []
    vps = list(r.vps.items())
    if not vps:
        return rows
    dirs = np.array([direction_covariance(v, K)[0] for _, v in vps])
    Cang = np.degrees(np.arccos(np.clip(np.abs(dirs @ D), 0, 1)))
    mode = r.calibration.mode if r.calibration is not None else "-"
    fr = r.frame
    for i, j in zip(*linear_sum_assignment(Cang)):
        ax, vp = vps[i]
        info = _log["dirs"][ax]
        ang, m = angular_error(vp, K, D[:, j])
        # frame's own direction (through the true K, as for the VP)
        hf = fr.vp_h(info["ax_i"])
        d_fr = unit(np.linalg.solve(K, hf))
        fr_err = float(np.degrees(np.arccos(min(1.0, abs(d_fr @ D[:, j])))))
        vfr = unit(vp.T @ hf)
        from dataclasses import replace as _r

        _, m_fr = angular_error(_r(vp, v=vfr if vfr @ vp.v >= 0 else -vfr), K, D[:, j])
        segs = info["segs"]
        L = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
        w = np.asarray(info["out"].weights, float)
        wl = float((w * L).sum() / max(w.sum(), 1e-300))
        formal, capped, out = info["formal"], info["capped"], info["out"]
        s_formal, s_cap, s_out = sig_deg(formal, K), sig_deg(capped, K), sig_deg(out, K)
        replaced = not np.allclose(out.v, capped.v)
        # optical-axis angle of the true direction (90 = VP at infinity)
        oa = float(np.degrees(np.arccos(min(1.0, abs(D[2, j])))))
        # residuals of the fitted segments against the TRUE VP (conditioned frame)
        vt = unit(vp.T @ K @ D[:, j])
        sc = condition_segments(segs, vp.T)
        rt = geometric_residuals(vt, sc, 1.0 / vp.T[0, 0])
        rf = geometric_residuals(vp.v if not replaced else capped.v, sc, 1.0 / vp.T[0, 0])
        inl = w > 0
        wn = w / max(w.sum(), 1e-300)
        # match each segment (as the pipeline undistorted it) to a ground-truth edge of the axis
        gt = [np.array(g["undistorted_px"], float) for g in tr["segments_gt"][ax_name(tr, D[:, j])]]
        off, matched = gt_offsets(segs, gt)
        try:
            vpm = refit(segs[matched], r.width, r.height, p, capped.v)
            err_m = float(np.degrees(angular_error(vpm, K, D[:, j])[0]))
        except Exception:
            err_m = np.nan
        row = dict(
            scene=name,
            ax=ax,
            err=np.degrees(ang),
            sig=s_out,
            m=m,
            n=len(segs),
            neff=effective_number(out.weights),
            cap=max(1.0, effective_number(out.weights) / p.vp_independent_segments),
            widen=(s_out / s_cap) ** 2,
            replaced=replaced,
            oa=oa,
            Lw=wl,
            Lmed=float(np.median(L)),
            k1=r.distortion.k1,
            k1t=cam["k1"],
            mode=mode,
            fr_err=fr_err,
            m_fr=m_fr,
            s_formal=s_formal,
            s_cap=s_cap,
            sigma0=out.sigma0_px,
            W=r.width,
            rms_true=float(np.sqrt((wn[inl] * rt[inl] ** 2).sum())),
            rms_fit=float(np.sqrt((wn[inl] * rf[inl] ** 2).sum())),
            f_rel=fr.f / K[0, 0] - 1,
            m_cap=angular_error(capped, K, D[:, j])[1],
            n_match=int(matched.sum()),
            err_matched=err_m,
        )
        Chc, rr, ww, hh, C3 = sandwich_cov(formal, segs, r.width, r.height)
        row["h_max"] = float(hh.max())
        row["n_lev"] = float(
            2.0 / max(hh.max(), 1e-12)
        )  # segments a direction's weakest component rests on
        kcap = max(1.0, effective_number(formal.weights) / p.vp_independent_segments)
        for key, C in (
            ("hc", Chc),
            ("hccap", Chc * kcap),
            ("hc3cap", C3 * kcap),
            (
                "hc3maxcap",
                np.maximum(1, np.linalg.eigvalsh(np.linalg.solve(formal.cov_tangent, C3))[-1])
                * formal.cov_tangent
                * kcap,
            ),
            (
                "maxcap",
                np.maximum(1, np.trace(Chc) / np.trace(formal.cov_tangent))
                * formal.cov_tangent
                * kcap,
            ),
        ):
            v2 = auto._consistent_vp(
                _r(capped, cov_tangent=C),
                fr,
                info["ax_i"],
                segs,
                r.width,
                r.height,
                auto.Problems(),
                ax,
            )
            row["m_" + key] = angular_error(v2, K, D[:, j])[1]
            row["sig_" + key] = sig_deg(v2, K)
        row["hc_ratio"] = float(np.sqrt(np.trace(Chc) / np.trace(formal.cov_tangent)))
        good = (ww > 0) & (np.abs(rr) > 0)
        row["slope_rL"] = (
            float(np.polyfit(np.log(L[good]), np.log(np.abs(rr[good])), 1)[0])
            if good.sum() > 5
            else np.nan
        )
        # candidate: a-posteriori σ0 floored at FLOOR_S0 px, cap at N_CAND independent segments
        kf = (max(formal.sigma0_px, FLOOR_S0) / max(formal.sigma0_px, 1e-300)) ** 2
        row["kfloor"] = kf
        row["ang2"] = float(ang**2)
        row["trC_formal"] = float(np.trace(direction_covariance(formal, K)[2]))
        for nc in N_CAND:
            kc = max(1.0, effective_number(formal.weights) / nc)
            v2 = auto._consistent_vp(
                _r(capped, cov_tangent=formal.cov_tangent * kf * kc),
                fr,
                info["ax_i"],
                segs,
                r.width,
                r.height,
                auto.Problems(),
                ax,
            )
            row[f"m_cand{nc:g}"] = angular_error(v2, K, D[:, j])[1]
        rows.append(row)
    return rows


def print_influence(root, name, axis, png_dir=None):
    """The segments that carry the error of one direction of one scene (module docstring)."""
    from sv3dvision.core.auto_uncertainty import camera_direction_jacobian
    from sv3dvision.core.vanishing import _SegmentGeometry, tangent_basis

    tr = json.load(open(os.path.join(root, name, "truth.json")))
    src = (
        os.path.join(png_dir, name, "image.png")
        if png_dir
        else os.path.join(root, name, "image.jpg")
    )
    K = np.array(tr["camera"]["K"], float)
    D = np.array([tr["vanishing_points"][a]["direction_cam"] for a in "XYZ"], float).T
    D = D / np.linalg.norm(D, axis=0)
    _log.clear()
    analyze_image(cv2.imread(src, cv2.IMREAD_GRAYSCALE))
    info = _log["dirs"][axis]
    vp, segs = info["formal"], info["segs"]
    w = np.asarray(vp.weights, float)
    j = int(np.argmax(np.abs(D.T @ direction_covariance(vp, K)[0])))
    vt = unit(vp.T @ K @ D[:, j])
    vt = vt if vt @ vp.v >= 0 else -vt
    e, Jv = _SegmentGeometry(condition_segments(segs, vp.T)).residuals(
        vt, 1.0 / vp.T[0, 0], with_jacobian=True
    )
    J = Jv @ tangent_basis(vt)
    Ni = np.linalg.inv((J * w[:, None]).T @ J)
    c = -(Ni @ (J * (w * e)[:, None]).T).T  # (N, 2): each segment's part of the step
    tot = c.sum(0)
    share = c @ tot / (tot @ tot)
    h = w * np.einsum("ij,jk,ik->i", J, Ni, J)
    lin = np.degrees(np.linalg.norm(camera_direction_jacobian(vp, K)[2] @ tot))
    print(
        f"{name} {axis} ({os.path.basename(src)}): {len(segs)} segments, error (linearised) {lin:.4f} deg, "
        f"sigma0 {vp.sigma0_px:.2f} px"
    )
    for i in np.argsort(-np.abs(share))[:8]:
        s = segs[i]
        print(
            f"  share {share[i]:+.2f}  leverage {h[i]:.2f}  w {w[i]:.2f}  L {np.hypot(*(s[2:] - s[:2])):5.0f}  "
            f"({s[0]:.0f},{s[1]:.0f})-({s[2]:.0f},{s[3]:.0f})  residual at the truth {e[i]:+.2f} px"
        )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default=os.path.join(SHARED, "scenes"))
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--true-k", action="store_const", const="k", default=None)
    ap.add_argument("--true-camera", dest="true_k", action="store_const", const="camera")
    ap.add_argument("--param", action="append", default=[])
    ap.add_argument("--csv", default=None)
    ap.add_argument(
        "--png-dir", default=None, help="use the lossless renders in DIR/NAME/image.png"
    )
    ap.add_argument("--sigma0-floor", type=float, default=0.0, help="candidate: floor of σ0 (px)")
    ap.add_argument("--n-cand", type=float, action="append", default=None, help="candidate caps N")
    ap.add_argument("--influence", nargs=2, metavar=("SCENE", "AXIS"), default=None)
    a = ap.parse_args()
    if a.influence:
        _install_wrappers()
        print_influence(a.scenes, *a.influence, png_dir=a.png_dir)
        return
    kw = {}
    for s in a.param:
        k, v = s.split("=")
        kw[k] = float(v) if k != "distortion" else v == "1"
    params = AutoParams(**kw)
    global FLOOR_S0, N_CAND
    FLOOR_S0 = a.sigma0_floor
    N_CAND = tuple(a.n_cand or (3.0,))
    _install_wrappers()
    rows = []
    for name, im, tr in scene_items(a.scenes, a.limit, a.png_dir):
        rows.extend(analyse_scene(name, im, tr, params, a.true_k))
    hdr = (
        f"{'scene':22s} ax {'err°':>7s} {'σ°':>7s} {'m':>5s} {'n':>4s} {'neff':>6s} {'cap':>5s} {'widen':>6s} "
        f"{'rep':>3s} {'oa°':>5s} {'Lw':>6s} {'k1':>8s} {'k1true':>7s} {'mode':>4s} {'frErr°':>7s} {'m_fr':>5s} "
        f"{'σ0px':>5s} {'rmsT':>5s} {'rmsF':>5s} {'m_cap':>5s} {'nM':>4s} {'errM°':>7s} {'hmax':>5s}"
    )
    print(hdr)
    for r in sorted(rows, key=lambda r: -r["m"]):
        print(
            f"{r['scene']:22s} {r['ax']:2s} {r['err']:7.4f} {r['sig']:7.4f} {r['m']:5.2f} {r['n']:4d} {r['neff']:6.1f} "
            f"{r['cap']:5.1f} {r['widen']:6.2f} {'Y' if r['replaced'] else '.':>3s} {r['oa']:5.1f} {r['Lw']:6.0f} "
            f"{r['k1']:8.4f} {r['k1t']:7.3f} {r['mode']:>4s} {r['fr_err']:7.4f} {r['m_fr']:5.2f} {r['sigma0']:5.2f} "
            f"{r['rms_true']:5.2f} {r['rms_fit']:5.2f} {r['m_cap']:5.2f} {r['n_match']:4d} {r['err_matched']:7.4f} {r['h_max']:5.2f}"
        )
    m = np.array([r["m"] for r in rows])
    print(
        f"\n{len(m)} directions: inside 95 % {100 * np.mean(m <= M95):.1f} %, median m {np.median(m):.2f}, max {m.max():.2f}"
    )
    print(
        f"  sandwich/formal σ ratio: median {np.median([r['hc_ratio'] for r in rows]):.2f}; slope of log|r| on log L: median {np.nanmedian([r['slope_rL'] for r in rows]):.2f} (model: -0.5)"
    )
    for key, lab in (
        ("m_hc3cap", "HC3 (leave-one-out) sandwich x the same cap"),
        ("m_hc3maxcap", "formal x max(1, largest eigenvalue of HC3 / formal) x the same cap"),
        ("m_hc", "HC sandwich covariance, no cap"),
        ("m_hccap", "HC sandwich x the same cap"),
        ("m_maxcap", "cap x max(1, HC/formal)"),
        ("m_fr", "frame's direction, same σ"),
        ("m_truek", "own fit on the true-k undistortion"),
    ):
        if key in rows[0]:
            x = np.array([r[key] for r in rows], float)
            print(
                f"  {lab}: inside 95 % {100 * np.nanmean(x <= M95):.1f} %, median m {np.nanmedian(x):.2f}, max {np.nanmax(x):.2f}"
            )
    for nc in N_CAND:
        x = np.array([r[f"m_cand{nc:g}"] for r in rows])
        print(
            f"  candidate σ0 floor {FLOOR_S0:g} px, cap N={nc:g}: inside 95 % {100 * np.mean(x <= M95):.1f} %, "
            f"median m {np.median(x):.2f} (chi2_2: 1.18), max {x.max():.2f}"
        )
    # the median rule of bench_uncertainty --fit applied to the floored formal covariance
    from scipy.optimize import brentq

    a2 = np.array([r["ang2"] for r in rows])
    tc = np.array([r["trC_formal"] * r["kfloor"] for r in rows])
    ne = np.array([r["neff"] for r in rows])
    ex = lambda n: float(np.median(a2 / (tc / 2 * np.maximum(1.0, ne / n)))) - 2 * np.log(2)
    if ex(1e6) > 0 and ex(1e-3) < 0:
        print(f"  median rule with this floor: N_independent = {brentq(ex, 1e-3, 1e6):.2f}")
    else:
        print(f"  median rule with this floor: no N in range (excess at N=1e6: {ex(1e6):.2f})")
    if a.csv:
        import csv

        with open(a.csv, "w", newline="") as fh:
            wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
            wr.writeheader()
            wr.writerows(rows)


if __name__ == "__main__":
    main()
