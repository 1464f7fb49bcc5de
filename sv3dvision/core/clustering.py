"""Three orthogonal directions (a Manhattan frame) from image segments.

Inputs are *undistorted* segments ``(N, 4)`` in pixels. Work happens in the conditioned
frame of :func:`~sv3dvision.core.frames.conditioning_matrix` (centred, scaled by ``s`` =
half the longer image side), where a camera is ``Kc = [[fc, 0, pcx], [0, fc, pcy], [0, 0, 1]]``
with ``fc = f / s``.

1. Hypotheses (exhaustive over minimal samples of the longest segments): two segments fix the
   first direction ``d1 = n_i x n_j`` (``n`` = calibrated line normals ``Kc^T l``), a third
   fixes ``d2 = n_k x d1`` (orthogonality enforced), ``d3 = d1 x d2``. The focal length is
   unknown, so every sample is tried over a grid of focal lengths (principal point at the
   centre); a known focal prior collapses the grid.
2. Score (MSAC, image space, so scores of different focal lengths compare): for segment i
   and VP a, ``e_ia`` = angle at the segment midpoint between the segment and the direction
   to the VP; the per-segment threshold adapts to length, ``t_i = max(t_min, atan(k σ / L_i))``
   (an endpoint error of σ px turns a short segment more). Score = Σ L_i max_a (1 - e²/t²)+.
3. Joint refinement (Manhattan bundle on segments): f, principal point and R minimise the
   geometric residuals (px, endpoint to the line through the midpoint and the VP ``K R e_a``)
   of the assigned segments, robustly (soft-L1), with a Gaussian prior on the principal
   point at the image centre (σ a fraction of the image) and a weak log-normal prior on the
   focal length (60 deg field of view, σ 0.35 in log f) — the priors only matter where the
   VPs do not fix the camera (a VP at infinity, few lines); without the focal prior wrong
   triplets ran to telephoto focal lengths on real photos. Assignments are redone after each
   refinement.
4. Axis labels: Z is the direction nearest the image vertical (largest |d_y| in the camera
   frame); X and Y are the other two, X the one further to the right once both point away
   from the camera.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .frames import conditioning_matrix, unit
from .manhattan_refinement import FC_MAX as FC_MAX  # re-exported (benchmarks, old imports)
from .manhattan_refinement import FC_MIN as FC_MIN
from .manhattan_refinement import FOCAL_PRIOR_FC as FOCAL_PRIOR_FC
from .manhattan_refinement import FOCAL_PRIOR_SIGMA_LOG as FOCAL_PRIOR_SIGMA_LOG
from .manhattan_refinement import MAX_REFINE as MAX_REFINE
from .manhattan_refinement import refine_frame
from .problems import GeometryError
from .vanishing import condition_segments, segment_lines

# (frame, labels, cov, rms) of a refinement (_refine_rounds)
_Refined = tuple[dict[str, Any], np.ndarray, np.ndarray, float]

# focal grid (fc = f / half longer side): horizontal fields of view from ~20 to ~110 deg
FOCAL_GRID_FC = tuple(
    1.0 / np.tan(np.radians(np.array([100, 88, 78, 70, 63, 57, 51, 45, 39, 33])) / 2)
)
SCORE_FOCAL_SIGMA_LOG = 1.0
# refinement rounds of each candidate of the local optimisation (the winner gets the rest)
LO_ROUNDS = 1
# Gauss-Newton iterations of a candidate's refinement (only ranks the candidates; the winner's
# remaining rounds run the full 8)
LO_ITER = 4


@dataclass
class ManhattanFrame:
    """Result of the clustering.

    labels : (N,) int, 0/1/2 for the axes X/Y/Z, -1 for outliers.
    dirs : (3, 3) columns = unit camera-frame directions of X, Y, Z (signs not fixed).
    f, cx, cy : camera of the joint fit, pixels.
    cov_intrinsics : (3, 3) covariance of (f, cx, cy) from the joint fit (px^2).
    threshold_deg : (N,) the inlier angle threshold used per segment.
    score : MSAC score of the best hypothesis.
    n_hypotheses : number of hypotheses scored.
    """

    labels: np.ndarray
    dirs: np.ndarray
    f: float
    cx: float
    cy: float
    cov_intrinsics: np.ndarray = field(default_factory=lambda: np.full((3, 3), np.nan))
    threshold_deg: np.ndarray = field(default_factory=lambda: np.zeros(0))
    score: float = 0.0
    n_hypotheses: int = 0
    rms_px: float = float("nan")

    def vp_h(self, axis: int) -> np.ndarray:
        K = np.array([[self.f, 0, self.cx], [0, self.f, self.cy], [0, 0, 1.0]])
        return unit(K @ self.dirs[:, axis])


def angle_thresholds(lengths: np.ndarray, sigma_px: float, min_deg: float) -> np.ndarray:
    """Per-segment inlier threshold (rad): ``max(min_deg, atan(3 σ / (L / 2)))``.

    An endpoint error σ perpendicular to a segment of length L turns its direction by about
    σ / (L / 2); 3 σ keeps ~all true inliers.
    """
    return np.maximum(  # type: ignore[no-any-return]
        np.radians(min_deg), np.arctan(3.0 * sigma_px / (0.5 * np.maximum(lengths, 1e-9)))
    )


def vp_angle_errors(vps_c: np.ndarray, mids_c: np.ndarray, tdir: np.ndarray) -> np.ndarray:
    """Sine of the angle between each segment and the direction from its midpoint to each VP.

    vps_c : (..., 3, 3) homogeneous conditioned VPs as columns; mids_c : (N, 2) midpoints;
    tdir : (N, 2) unit segment directions. Returns (..., 3, N). Valid for VPs at infinity.

    With ``w = v_xy - m v_w`` (towards the VP), ``t x w = l . v`` where ``l`` is the unit line
    of the segment, and ``|w|^2 = |v_xy|^2 - 2 v_w (m . v_xy) + v_w^2 |m|^2``: two matrix
    products, so thousands of hypotheses score in a few milliseconds.
    """
    V = np.swapaxes(vps_c, -1, -2)  # (..., 3 VPs, 3 coords)
    shp = V.shape[:-1]
    V2 = V.reshape(-1, 3)  # one GEMM for all hypotheses (a batched 3x3 matmul is far slower)
    lin = np.column_stack(
        [-tdir[:, 1], tdir[:, 0], tdir[:, 1] * mids_c[:, 0] - tdir[:, 0] * mids_c[:, 1]]
    )
    cr = np.abs(V2 @ lin.T)
    P = V2[:, :2] @ mids_c.T  # m . v_xy
    vw = V2[:, 2:3]
    a = np.sum(V2[:, :2] ** 2, axis=-1, keepdims=True)
    w2 = a - 2.0 * vw * P + vw**2 * np.sum(mids_c**2, axis=1)
    out = cr / np.sqrt(np.maximum(w2, 1e-30))
    return np.asarray(out.reshape(*shp, len(mids_c)), float)


def _msac(sin_err: np.ndarray, thr: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    inv_t2 = 1.0 / np.sin(thr) ** 2
    q = np.clip(1.0 - sin_err**2 * inv_t2, 0.0, None).max(axis=-2)
    return np.asarray(q @ lengths, float)


def hypotheses(
    n_c: np.ndarray, lengths: np.ndarray, fcs: np.ndarray, n_samples: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Orthogonal triplets ``(H, 3, 3)`` (columns d1, d2, d3, camera frame) and their fc ``(H,)``.

    n_c : (N, 3) unit lines in the conditioned frame (principal point assumed at 0).
    Samples are drawn with probability proportional to length.
    """
    N = len(n_c)
    p = lengths / lengths.sum()
    idx = rng.choice(N, size=(n_samples, 3), p=p)
    ok = (idx[:, 0] != idx[:, 1]) & (idx[:, 0] != idx[:, 2]) & (idx[:, 1] != idx[:, 2])
    idx = idx[ok]
    D, F = [], []
    for fc in fcs:
        n = unit(n_c * np.array([fc, fc, 1.0]))
        d1 = np.cross(n[idx[:, 0]], n[idx[:, 1]])
        d2 = np.cross(n[idx[:, 2]], d1)
        good = (np.linalg.norm(d1, axis=1) > 1e-6) & (np.linalg.norm(d2, axis=1) > 1e-6)
        d1, d2 = unit(d1[good]), unit(d2[good])
        d3 = np.cross(d1, d2)
        D.append(np.stack([d1, d2, d3], axis=2))
        F.append(np.full(len(d1), fc))
    return np.concatenate(D), np.concatenate(F)


def minimal_hypotheses(
    n_c: np.ndarray,
    lengths: np.ndarray,
    vps_score: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
    fcs: np.ndarray,
    *,
    n_pairs: int = 24,
    n_first: int = 8,
    n_peaks: int = 4,
    min_sep_deg: float = 2.0,
    bin_deg: tuple[float, ...] = (2.0,),
) -> tuple[np.ndarray, np.ndarray]:
    """Deterministic orthogonal triplets ``(H, 3, 3)`` and their fc ``(H,)`` (a minimal
    Manhattan search, made affordable for an unknown focal length).

    n_c : (N, 3) unit lines, conditioned frame relative to the assumed principal point,
        longest first; lengths : (N,) their lengths (px). vps_score : callable
        ``(P, 3) VPs -> ((P,) score, (P, N) inlier mask)`` of single VPs in the same frame.

    1. First VP: the intersections of all pairs of the ``n_pairs`` longest lines. In the image
       they do not depend on the focal length, so they are scored alone, once, and the
       ``n_first`` best distinct ones (``min_sep_deg`` apart on the sphere) are kept.
    2. For each kept first VP and each fc of the grid, the other two directions lie on the
       great circle orthogonal to ``d1``, at an angle θ and θ + 90 deg. Every line that is not
       an inlier of the first VP fixes one θ (``d2 = n_k x d1``); folded modulo 90 deg, its
       vote (weight: length x the sine of its angle to ``d1``, which conditions θ) goes to a
       histogram, smoothed over ±1 bin, at each bin width of ``bin_deg`` (fine bins separate
       close directions, coarse ones gather the votes of curved, i.e. distorted, or noisy
       lines; on the benchmarks neither alone was best everywhere). The ``n_peaks`` best peaks
       (the weighted mean θ of their bin and its neighbours) give the triplets
       ``(d1, d2(θ), d1 x d2)``.
    This replaces scoring every (first VP, fc, line) triplet on all lines by one histogram
    per (first VP, fc).
    """
    m = min(n_pairs, len(n_c))
    i, j = np.triu_indices(m, 1)
    v1 = np.cross(n_c[i], n_c[j])
    nv = np.linalg.norm(v1, axis=1)
    ok = nv > 1e-9
    v1 = v1[ok] / nv[ok, None]
    if len(v1) == 0:
        return np.zeros((0, 3, 3)), np.zeros(0)
    sc, inl = vps_score(v1)
    kept: list[int] = []
    cos_sep = np.cos(np.radians(min_sep_deg))
    fmid = float(np.median(fcs))
    dirs = unit(v1 / np.array([fmid, fmid, 1.0]))
    for a in np.argsort(-sc):
        if all(abs(dirs[a] @ dirs[b]) < cos_sep for b in kept):
            kept.append(int(a))
            if len(kept) >= n_first:
                break
    if not kept:
        return np.zeros((0, 3, 3)), np.zeros(0)
    # all (first VP, fc) pairs at once: arrays (A, F, ...) and lines (N)
    A, Fn = len(kept), len(fcs)
    sc_f = np.column_stack([fcs, fcs, np.ones(Fn)])  # (F, 3)
    d1 = unit(v1[kept][:, None, :] / sc_f[None])  # (A, F, 3)
    ref = np.where((np.abs(d1[..., 0]) < 0.9)[..., None], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    e1 = unit(np.cross(d1, ref))
    e2 = np.cross(d1, e1)
    nk = unit(n_c[None] * sc_f[:, None, :])  # (F, N, 3)
    d2 = np.cross(nk[None], d1[:, :, None, :])  # (A, F, N, 3), |d2| = sin(n_k, d1)
    w = lengths[None, None] * np.linalg.norm(d2, axis=-1) * (~inl[kept])[:, None, :]
    th = np.mod(
        np.arctan2(np.einsum("afnk,afk->afn", d2, e2), np.einsum("afnk,afk->afn", d2, e1)),
        np.pi / 2,
    )
    rows = A * Fn
    w, th = w.reshape(rows, -1), th.reshape(rows, -1)
    e1, e2, d1r = e1.reshape(rows, 3), e2.reshape(rows, 3), d1.reshape(rows, 3)
    D, F = [], []
    for nb in [int(round(90.0 / b)) for b in np.atleast_1d(bin_deg)]:
        k = np.minimum((th / (np.pi / 2) * nb).astype(int), nb - 1)
        hist = np.bincount(
            (k + nb * np.arange(rows)[:, None]).ravel(), w.ravel(), rows * nb
        ).reshape(rows, nb)
        sm = hist + np.roll(hist, 1, axis=1) + np.roll(hist, -1, axis=1)
        # peaks: local maxima of the smoothed histogram, strongest first
        is_pk = (sm >= np.roll(sm, 1, axis=1)) & (sm > np.roll(sm, -1, axis=1)) & (sm > 0)
        pk = np.argsort(-np.where(is_pk, sm, -1.0), axis=1)[:, :n_peaks]  # (rows, P)
        valid = np.take_along_axis(is_pk, pk, axis=1)
        # the votes of a peak: its bin and its neighbours (circular); weighted circular mean
        # of theta with period 90 deg
        dk = (
            np.abs(((k[:, None, :] - pk[:, :, None] + nb // 2) % nb) - nb // 2) <= 1
        )  # (rows, P, N)
        z = np.einsum("rpn,rn->rp", dk * w[:, None, :], np.exp(4j * th))
        t = np.angle(z) / 4.0
        c2 = np.cos(t)[..., None] * e1[:, None] + np.sin(t)[..., None] * e2[:, None]  # (rows, P, 3)
        d1p = np.broadcast_to(d1r[:, None], c2.shape)
        Dn = np.stack([d1p, c2, np.cross(d1p, c2)], axis=-1)  # (rows, P, 3, 3) columns d1 d2 d3
        D.append(Dn[valid])
        F.append(np.broadcast_to(np.tile(fcs, A)[:, None], valid.shape)[valid])
    return np.concatenate(D), np.concatenate(F)


def _seg_geometry(segs_c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midpoints (N, 2), unit directions (N, 2) and lengths (N,) of conditioned segments."""
    mids = 0.5 * (segs_c[:, 0:2] + segs_c[:, 2:4])
    d = segs_c[:, 2:4] - segs_c[:, 0:2]
    L = np.hypot(d[:, 0], d[:, 1])
    return mids, d / np.maximum(L, 1e-300)[:, None], L


def find_manhattan_frame(
    segments: np.ndarray,
    width: int,
    height: int,
    *,
    focal_px: float | None = None,
    principal_point: tuple[float, float] | np.ndarray | None = None,
    sigma_px: float = 1.0,
    min_angle_deg: float = 0.5,
    n_samples: int = 160,
    n_score: int = 150,
    pp_sigma_frac: float = 0.1,
    focal_sigma_log: float | None = FOCAL_PRIOR_SIGMA_LOG,
    refine_rounds: int = 3,
    seed: int = 0,
    n_refine: int = 4,
    init: ManhattanFrame | None = None,
) -> ManhattanFrame:
    """Cluster segments ``(N, 4)`` (undistorted px) into three orthogonal directions.

    focal_px, principal_point : known values (fixed) or None (estimated).
    sigma_px : endpoint σ for the adaptive threshold; min_angle_deg : its floor.
    n_samples : random minimal samples (each tried over the focal grid);
    n_score : the longest segments used to score hypotheses (all are assigned at the end).
    pp_sigma_frac : σ of the principal-point prior, fraction of half the longer side.
    init : a frame to start from instead of the hypothesis search (re-fit after undistortion).
    n_refine : the best distinct hypotheses refined; the best refined frame wins.
    focal_sigma_log : σ (log f) of the weak focal prior, None/0 for none.

    Raises GeometryError when there are too few segments or no orthogonal triplet.
    """
    segs = np.asarray(segments, float).reshape(-1, 4)
    if len(segs) < 6:
        raise GeometryError(
            "too_few_lines", f"only {len(segs)} straight segments were found; at least 6 are needed"
        )
    T = conditioning_matrix(width, height)
    s = 1.0 / T[0, 0]
    sc = condition_segments(segs, T)
    mids, tdir, Lc = _seg_geometry(sc)
    L = Lc * s
    thr = angle_thresholds(L, sigma_px, min_angle_deg)
    pp_c = np.zeros(2) if principal_point is None else (T @ np.array([*principal_point, 1.0]))[:2]
    if init is not None:
        # start from a frame found before (e.g. before undistortion): no new search
        pp_i = (T @ np.array([init.cx, init.cy, 1.0]))[:2]
        frame = dict(
            fc=init.f / s, pp=pp_i if principal_point is None else pp_c, R=init.dirs.copy()
        )
        n_hyp, best_score = 0, init.score
    else:
        rng = np.random.default_rng(seed)
        order = np.argsort(-L)[:n_score]
        lines = segment_lines(sc[order] - np.array([pp_c[0], pp_c[1], pp_c[0], pp_c[1]]))
        fcs = np.array([focal_px / s]) if focal_px else np.array(FOCAL_GRID_FC)
        mo, to, tho, Lo = mids[order], tdir[order], thr[order], L[order]
        sin_t = np.sin(tho)

        def vps_score(
            v: np.ndarray,
        ) -> tuple[
            np.ndarray, np.ndarray
        ]:  # single VPs relative to pp -> absolute conditioned coordinates
            va = v + np.outer(v[:, 2], [pp_c[0], pp_c[1], 0.0])
            e = vp_angle_errors(va.T[None], mo, to)[0]  # (P, N)
            return np.clip(1.0 - (e / sin_t) ** 2, 0.0, None) @ Lo, e < sin_t

        Dd, Fd = minimal_hypotheses(lines, Lo, vps_score, fcs)
        D, F = (
            hypotheses(lines, L[order], fcs, n_samples, rng)
            if n_samples > 0
            else (np.zeros((0, 3, 3)), np.zeros(0))
        )
        D, F = np.concatenate([Dd, D]), np.concatenate([Fd, F])
        if len(D) == 0:
            raise GeometryError(
                "no_orthogonal_triplet",
                "no three orthogonal directions could be formed from the segments",
            )
        Kc = np.zeros((len(D), 3, 3))
        Kc[:, 0, 0] = F
        Kc[:, 1, 1] = F
        Kc[:, 0, 2], Kc[:, 1, 2], Kc[:, 2, 2] = pp_c[0], pp_c[1], 1.0
        V = Kc @ D  # (H, 3, 3) VP columns, conditioned homogeneous
        # single precision: the scores only rank hypotheses (errors of ~1e-7 rad do not
        # matter against thresholds >= 0.5 deg) and the arrays are halved
        f32 = np.float32
        err = vp_angle_errors(V.astype(f32), mids[order].astype(f32), tdir[order].astype(f32))
        scores = _msac(err, thr[order].astype(f32), L[order].astype(f32)).astype(float)
        n_hyp = len(D)
    rkw = dict(
        fix_f=focal_px is not None,
        fix_pp=principal_point is not None,
        pp_prior=pp_c,
        pp_sigma=pp_sigma_frac,
        sigma_px=sigma_px,
        f_prior_sigma=focal_sigma_log,
    )
    if init is not None:
        frame, labels, cov, rms = _refine_rounds(
            frame, sc, mids, tdir, thr, Lc, s, refine_rounds, rkw
        )
    else:
        # local optimisation of the few best distinct hypotheses: the best raw score is not
        # always the best frame once refined (on YUD the right triplet is often only second
        # or third before refinement); they are then compared by the score of the refined frame
        best: tuple[float, _Refined] | None = None
        seen: list[dict[str, Any]] = []
        for h in _distinct_best(scores, D, F, n_refine):
            fr0 = dict(fc=float(F[h]), pp=pp_c.copy(), R=D[h])
            cand = _refine_rounds(
                fr0, sc, mids, tdir, thr, Lc, s, LO_ROUNDS, dict(rkw, max_iter=LO_ITER)
            )
            # a candidate that converged into the basin of a better-ranked one adds nothing
            # (and would win only by absorbing a few more outliers)
            if any(_same_frame(cand[0], o) for o in seen):
                continue
            seen.append(cand[0])
            sc_ref = frame_score(cand[0], mids[order], tdir[order], thr[order], L[order])
            if SCORE_FOCAL_SIGMA_LOG and focal_px is None:
                sc_ref *= np.exp(
                    -0.5 * (np.log(cand[0]["fc"] / FOCAL_PRIOR_FC) / SCORE_FOCAL_SIGMA_LOG) ** 2
                )
            if best is None or sc_ref > best[0]:
                best = (sc_ref, cand)
        if best is None:  # no candidate at all (the first one is never a duplicate)
            raise GeometryError(
                "no_orthogonal_triplet",
                "no three orthogonal directions could be formed from the segments",
            )
        best_score, (frame, labels, cov, rms) = best
        if refine_rounds > LO_ROUNDS:  # the winner only: the remaining rounds
            frame, labels, cov, rms = _refine_rounds(
                frame,
                sc,
                mids,
                tdir,
                thr,
                Lc,
                s,
                refine_rounds - LO_ROUNDS,
                rkw,
                labels=labels,
                cov=cov,
                rms=rms,
            )
    counts = np.bincount(labels[labels >= 0], minlength=3)
    if np.sum(counts >= 2) < 2:
        raise GeometryError(
            "no_orthogonal_triplet", "the segments do not show two or more orthogonal directions"
        )
    dirs = frame["R"]
    # axis naming: Z nearest the image vertical, X the more rightward of the rest
    iz = int(np.argmax(np.abs(dirs[1])))
    rest = [i for i in range(3) if i != iz]
    fw = [dirs[:, i] * (1.0 if dirs[2, i] >= 0 else -1.0) for i in rest]
    ix, iy = (rest[0], rest[1]) if fw[0][0] >= fw[1][0] else (rest[1], rest[0])
    perm = [ix, iy, iz]
    remap = {old: new for new, old in enumerate(perm)}
    labels = np.array([remap.get(int(l), -1) for l in labels])
    dirs = dirs[:, perm]
    f = frame["fc"] * s
    cx, cy = frame["pp"] * s + np.array([(width - 1) / 2.0, (height - 1) / 2.0])
    J = np.diag([s, s, s])
    return ManhattanFrame(
        labels=labels,
        dirs=dirs,
        f=float(f),
        cx=float(cx),
        cy=float(cy),
        cov_intrinsics=J @ cov @ J.T,
        threshold_deg=np.degrees(thr),
        score=best_score,
        n_hypotheses=n_hyp,
        rms_px=rms,
    )


def frame_score(
    frame: dict[str, Any], mids: np.ndarray, tdir: np.ndarray, thr: np.ndarray, lengths: np.ndarray
) -> float:
    """MSAC score (length-weighted) of a frame dict (fc, pp, R) on segments."""
    err = vp_angle_errors(_vps_c(frame), mids, tdir)
    return float(_msac(err, thr, lengths))


def _distinct_best(
    scores: np.ndarray,
    D: np.ndarray,
    F: np.ndarray,
    k: int,
    min_deg: float = 3.0,
    min_log_f: float = 0.1,
) -> list[int]:
    """Indices of the ``k`` best-scoring hypotheses that differ (a direction more than
    ``min_deg`` from every direction of a kept one, or the focal length by > 10 %)."""
    out: list[int] = []
    cmin = np.cos(np.radians(min_deg))
    for h in np.argsort(-scores)[: 50 * k]:
        same = False
        for o in out:
            near = np.max(np.abs(D[h].T @ D[o]), axis=1) > cmin  # each axis matches some axis
            if near.all() and abs(np.log(F[h] / F[o])) < min_log_f:
                same = True
                break
        if not same:
            out.append(int(h))
            if len(out) >= k:
                break
    return out


def _same_frame(
    a: dict[str, Any], b: dict[str, Any], max_deg: float = 1.0, max_log_f: float = 0.05
) -> bool:
    """Whether two frame dicts agree (every direction within ``max_deg``, f within 5 %)."""
    near = np.max(np.abs(a["R"].T @ b["R"]), axis=1) > np.cos(np.radians(max_deg))
    return bool(near.all() and abs(np.log(a["fc"] / b["fc"])) < max_log_f)


def _refine_rounds(
    frame: dict[str, Any],
    sc: np.ndarray,
    mids: np.ndarray,
    tdir: np.ndarray,
    thr: np.ndarray,
    Lc: np.ndarray,
    s: float,
    rounds: int,
    rkw: dict[str, Any],
    labels: np.ndarray | None = None,
    cov: np.ndarray | None = None,
    rms: float = float("nan"),
) -> _Refined:
    """Assign, refine, re-assign until the labels settle; returns (frame, labels, cov, rms)."""
    labels = _assign(frame, mids, tdir, thr) if labels is None else labels
    cov = np.full((3, 3), np.nan) if cov is None else cov
    for _ in range(rounds):
        if np.sum(labels >= 0) < 6 or len(set(labels[labels >= 0])) < 2:
            break
        frame, cov, rms = refine_frame(frame, sc, labels, Lc, s, **rkw)
        new = _assign(frame, mids, tdir, thr)
        if np.array_equal(new, labels):
            break
        labels = new
    return frame, labels, cov, rms


def _vps_c(frame: dict[str, Any]) -> np.ndarray:
    K = np.array([[frame["fc"], 0, frame["pp"][0]], [0, frame["fc"], frame["pp"][1]], [0, 0, 1.0]])
    return np.asarray(K @ frame["R"], float)


def _assign(
    frame: dict[str, Any], mids: np.ndarray, tdir: np.ndarray, thr: np.ndarray
) -> np.ndarray:
    err = vp_angle_errors(_vps_c(frame), mids, tdir).T
    a = np.argmin(err, axis=1)
    ok = err[np.arange(len(a)), a] < np.sin(thr)
    return np.where(ok, a, -1)


def assign_segments(
    segments: np.ndarray,
    width: int,
    height: int,
    frame: ManhattanFrame,
    *,
    sigma_px: float = 1.0,
    min_angle_deg: float = 0.5,
) -> np.ndarray:
    """Labels (N,) 0/1/2 or -1 of undistorted segments ``(N, 4)`` against a found frame."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    if len(segs) == 0:
        return np.zeros(0, int)
    T = conditioning_matrix(width, height)
    s = 1.0 / T[0, 0]
    sc = condition_segments(segs, T)
    mids, tdir, Lc = _seg_geometry(sc)
    thr = angle_thresholds(Lc * s, sigma_px, min_angle_deg)
    pp_c = (T @ np.array([frame.cx, frame.cy, 1.0]))[:2]
    return _assign(dict(fc=frame.f / s, pp=pp_c, R=frame.dirs), mids, tdir, thr)
