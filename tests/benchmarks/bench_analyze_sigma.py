"""Are ``analyze``'s σ honest? The share of truths inside its 95 % intervals, on YUD.

Run by hand (not collected by pytest), from the repository root::

    python tests/benchmarks/bench_analyze_sigma.py [--yud DIR] [--limit N] [--verbose]

For every photo of the York Urban DB development half (truth: f = 674.918 px and the
ground-truth VP directions, see its README), split into halves A / B (sorted names at even /
odd positions, as ``bench_yud.py``): the camera and VPs as ``sv3dvision analyze`` prints them
(``app.analysis``: the extraction, then the solve of the project it writes, the lens's σ
included) and, in the same run, as the extraction alone gives them (``core.auto``: what
``analyze`` printed before). Figures: the share of photos whose true f is inside f ± 1.96 σ,
and of VP directions (matched through the true K by the Hungarian method) inside their 95 %
region, with and without the truth's own covariance added (``bench_uncertainty.py``).
Nothing is tuned here: both halves are reports.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np
from scipy.optimize import linear_sum_assignment

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from bench_uncertainty import SHARED, yud_items  # noqa: E402

from sv3dvision.app import document  # noqa: E402
from sv3dvision.app.analysis import AnalyzeOptions, analyze_document  # noqa: E402
from sv3dvision.core.auto import AutoParams, analyze_image  # noqa: E402
from sv3dvision.core.auto_uncertainty import angular_error, direction_covariance  # noqa: E402
from sv3dvision.core.statistics import Z95  # noqa: E402

M95 = float(np.sqrt(5.991))  # Mahalanobis radius of the 95 % region, 2 dof


def vp_figures(vps: list, K: np.ndarray, D: np.ndarray, C_truth) -> tuple[list, list, list]:
    """(inside, inside with the truth's σ, that Mahalanobis distance) per matched direction."""
    if not vps:
        return [], [], []
    dirs = np.array([direction_covariance(v, K)[0] for v in vps])
    cost = np.degrees(np.arccos(np.clip(np.abs(dirs @ D), 0, 1)))
    ins, ins_tc, m_tc = [], [], []
    for i, j in zip(*linear_sum_assignment(cost)):
        ang, m = angular_error(vps[i], K, D[:, j])
        ins.append(m <= M95)
        if C_truth is not None and np.all(np.isfinite(C_truth[j])):
            d, B, Cd = direction_covariance(vps[i], K)
            t = D[:, j] if D[:, j] @ d >= 0 else -D[:, j]
            e = B.T @ (t - d)
            e = e / max(np.linalg.norm(e), 1e-300) * ang
            m_tc.append(float(np.sqrt(e @ np.linalg.solve(Cd + B.T @ C_truth[j] @ B, e))))
            ins_tc.append(m_tc[-1] <= M95)
    return ins, ins_tc, m_tc


def one_photo(path: str, gray, K, D, C_truth) -> dict:
    f_true = K[0, 0]
    out = {}
    # before: the extraction's own calibration and VPs
    r = analyze_image(gray, params=AutoParams(seed=0))
    if r.calibration is not None:
        s = float(np.sqrt(r.calibration.cov_intrinsics[0, 0]))
        out["core_f"] = (r.calibration.f, s, abs(r.calibration.f - f_true) <= Z95 * s)
    out["core_vp"] = vp_figures(list(r.vps.values()), K, D, C_truth)
    # now: what analyze prints (the solve of the project it writes)
    doc = document.open_photo(path)
    analysis = analyze_document(doc, AnalyzeOptions())
    cam = (analysis.summary or {}).get("camera")
    if cam is not None:
        f, s = cam["focal_px"], cam["focal_px_sigma"]
        out["app_f"] = (f, s, abs(f - f_true) <= Z95 * s)
    solution = document.solve(doc.project, doc.image)  # the same numbers as the JSON
    out["app_vp"] = vp_figures(list(solution.vanishing_points.values()), K, D, C_truth)
    return out


def share(xs) -> str:
    return "—" if not len(xs) else f"{100 * np.mean(xs):.1f} % of {len(xs)}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    # beside the repository (../shared) or beside the worktrees' folder (../../shared)
    yud = next(
        (
            d
            for d in (
                os.path.join(SHARED, "data", "yud"),
                os.path.join(HERE, *[".."] * 4, "shared", "data", "yud"),
            )
            if os.path.isdir(d)
        ),
        os.path.join(SHARED, "data", "yud"),
    )
    ap.add_argument("--yud", default=os.path.normpath(yud))
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--verbose", "-v", action="store_true")
    a = ap.parse_args(argv)
    rows = []
    for k, (name, im, K, D, C_truth) in enumerate(yud_items(a.yud, a.limit)):
        path = os.path.join(a.yud, name, name + ".jpg")
        row = one_photo(path, im, K, D, C_truth)
        row["half"] = "A" if k % 2 == 0 else "B"
        rows.append(row)
        if a.verbose:
            cf, af = row.get("core_f"), row.get("app_f")
            print(
                f"  {name}: f core {cf[0]:.1f} ± {cf[1]:.1f}" if cf else f"  {name}: f core —",
                f"| analyze {af[0]:.1f} ± {af[1]:.1f}" if af else "| analyze —",
                f"(true {K[0, 0]:.1f})",
            )
    for half in ("A", "B", "all"):
        sel = [r for r in rows if half == "all" or r["half"] == half]
        print(f"== YUD {half} ({len(sel)} photos)")
        for key, label in (("core", "extraction alone (before)"), ("app", "analyze (now)")):
            f_in = [r[f"{key}_f"][2] for r in sel if f"{key}_f" in r]
            vp_in = [b for r in sel for b in r[f"{key}_vp"][0]]
            vp_tc = [b for r in sel for b in r[f"{key}_vp"][1]]
            print(
                f"  {label:26s} f inside {share(f_in)}; VP directions inside {share(vp_in)},"
                f" with the truth's σ {share(vp_tc)}"
            )
    # diagnostic: the factor on the VP σ that would put 95 % of half A's directions inside
    # (with the truth's σ; the truth's share is not scaled, so it is a slight overestimate),
    # and what that factor gives on half B: an empirical inflation learnt on A, checked on B
    m_a = np.array([m for r in rows if r["half"] == "A" for m in r["app_vp"][2]])
    m_b = np.array([m for r in rows if r["half"] == "B" for m in r["app_vp"][2]])
    if len(m_a) and len(m_b):
        c = float(np.quantile(m_a, 0.95)) / M95
        print(
            f"diagnostic: a factor {c:.2f} on the VP σ (learnt on A) would put"
            f" {100 * np.mean(m_b <= c * M95):.1f} % of B's directions inside (not applied)"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
