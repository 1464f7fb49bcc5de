"""Automatic analysis of one photo: segments -> directions -> distortion -> VPs -> camera.

:func:`analyze_image` is a pure function of the pixel array (the caller loads the file). Every
image ends with an :class:`AutoResult`; what went wrong is in ``result.problems`` (codes such
as ``image_too_small``, ``blank_image``, ``too_few_lines``, ``no_orthogonal_triplet``,
``calibration_failed``), never an exception.

Stages (timings in ``result.timings`` under these names):

``segments``   LSD on a pyramid level (two overlapping bands in two threads, stitched) +
               sub-pixel refinement (:mod:`.segments`).
``merging``    collinear pieces joined; mini-segments kept apart (:mod:`.merging`).
``clustering`` orthogonal triplet search + joint refinement (:mod:`.clustering`).
``distortion`` k1 (k2) from the assigned edges (:mod:`.distortion`); when applied, the
               segments are undistorted and the clustering runs again (alternation). A
               correction is kept only if the new frame's score beats the old one's; when the
               first frame's edges give no k1, the straightness of the longest edges alone
               seeds one, kept only if the full estimate on the new frame confirms it.
``vps``        robust VP of each direction with covariance (:mod:`.vanishing`).
``calibration`` camera from the VPs (:mod:`.calibration`) and the horizon.

Progress and cancelling: ``analyze_image(..., progress=cb)`` calls ``cb(stage, fraction)``
when each stage above has finished (``distortion`` also after each round of the
alternation), then ``cb("done", 1.0)``; ``fraction`` in [0, 1] grows at every call (fixed
shares of a typical run, see ``STAGE_DONE``). When ``cb`` returns False the run stops at that
boundary and returns an AutoResult without lines, VPs or camera whose problems hold the error
``cancelled`` -- never an exception. The callback runs on the caller's thread; it is a plain
function (no Qt here), so a GUI passes one that reads a flag its Cancel button sets.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, replace
from typing import Any, cast

import numpy as np

from . import AXES
from .atlanta import find_horizontal_directions
from .auto_horizon import (
    extra_on_horizon,
    frame_check,
    reported_horizon,
)
from .auto_horizon import fitted_horizon as fitted_horizon  # public, re-exported
from .auto_horizon import horizontal_vps as horizontal_vps  # public, re-exported
from .auto_params import AutoParams as AutoParams  # public, re-exported
from .auto_params import resolve_params as resolve_params  # public, re-exported
from .auto_result import AutoResult as AutoResult  # public, re-exported
from .auto_uncertainty import with_independence_cap, with_sigma0_floor
from .calibration import calibrate
from .clustering import ManhattanFrame, assign_segments, find_manhattan_frame
from .distortion import DistortionEstimate, estimate_plumb_line, estimate_radial_distortion
from .frames import conditioning_matrix, undistort_pixels, unit
from .manhattan_refinement import FOCAL_PRIOR_FC
from .merging import merge_collinear
from .problems import GeometryError, Problem, Problems
from .scene import CameraPrior
from .segments import detect_segments, segment_lengths, to_gray_float
from .vanishing import (
    VanishingPoint,
    condition_segments,
    geometric_residuals,
    vanishing_point_from_segments,
)

MIN_IMAGE_SIDE = 32
# the final VP fit of a direction uses at most this many (the longest) segments
MAX_VP_SEGMENTS = 150
# Gauss-Newton / reweighting iterations of the final VP fits (converged well before on the
# benchmarks; the default 30 costs 3x the time for no change)
VP_MAX_ITER = 10
# a direction's own VP further than this from the joint frame's is replaced by the latter
MAX_FRAME_DEVIATION_DEG = 2.0
# the distortion step labels segments with the inlier threshold widened by this factor
DISTORTION_LABEL_WIDEN = 2.0
# rounds of the distortion / directions alternation (each stops early once settled or when the
# score does not improve; small_room_640, k1 -0.12, needs three: the first, fitted with the f
# of the distorted lines (+16 %), overshoots)
DISTORTION_ROUNDS = 3
# given k1, k2 with an unknown camera: re-undistort with the found camera at most this many
# times, until f changes by less than GIVEN_K_SETTLED (in log f)
GIVEN_K_ROUNDS = 3
GIVEN_K_SETTLED = 0.002
# when the first frame's labels give no k1, try the label-free plumb-line estimate
PLUMB_SEED = True
# |k1| / σ the full estimate needs on the seeded frame's lines to corroborate the seed
PLUMB_CORROBORATION = 3.0
# fraction of the run done when a stage has finished: rough shares of the wall time on the
# synthetic scenes (640x480 .. 3008x2000: LSD ~40 %, distortion rounds up to 30 %)
STAGE_DONE = {
    "segments": 0.40,
    "merging": 0.45,
    "clustering": 0.55,
    "distortion": 0.85,
    "vps": 0.90,
    "calibration": 0.97,
    "done": 1.0,
}
# (stage, fraction done) -> keep going?  (False stops the run at that stage boundary)
ProgressCallback = Callable[[str, float], bool]


def _check_image(gray: np.ndarray) -> tuple[np.ndarray | None, Problem | None]:
    a = np.asarray(gray)
    if a.ndim not in (2, 3) or a.size == 0:
        return None, Problem(
            "bad_image", f"expected a (H, W) grey image, got an array of shape {a.shape}", "image"
        )
    g = to_gray_float(a)
    H, W = g.shape
    if min(H, W) < MIN_IMAGE_SIDE:
        return None, Problem(
            "image_too_small",
            f"the image is {W}x{H} px; at least {MIN_IMAGE_SIDE} px a side is needed",
            "image",
        )
    if float(g.std()) < 1.0:
        return None, Problem(
            "blank_image", "the image is (nearly) uniform: there are no edges to find", "image"
        )
    return g, None


class _Cancelled(Exception):
    """Raised inside the pipeline when the progress callback asks to stop; never escapes."""


class _Progress:
    """Reports finished stages to the caller's callback; raises _Cancelled when told to stop."""

    def __init__(self, callback: ProgressCallback | None):
        self.callback = callback

    def __call__(self, stage: str, fraction: float | None = None) -> None:
        if self.callback is None:
            return
        keep_going = self.callback(stage, STAGE_DONE[stage] if fraction is None else fraction)
        # only an explicit False stops: a callback that returns nothing means "go on"
        if keep_going is not None and not keep_going:
            raise _Cancelled(stage)


def analyze_image(
    gray: np.ndarray,
    prior: CameraPrior | None = None,
    params: AutoParams | None = None,
    *,
    progress: ProgressCallback | None = None,
) -> AutoResult:
    """Find the vanishing lines of a photo and calibrate the camera from them.

    gray : (H, W) uint8 or float grey image (colour (H, W, 3) BGR is converted).
    prior : what is known of the camera (focal px, principal point); None = nothing.
    params : thresholds; None fields are chosen automatically (reported in ``params``).
    progress : ``progress(stage, fraction) -> bool`` called at each stage boundary (see the
        module docstring); returning False cancels (error problem ``cancelled``).
    """
    t_all = time.perf_counter()
    prior = prior or CameraPrior()
    a = np.asarray(gray)
    H, W = a.shape[:2] if a.ndim >= 2 else (0, 0)
    res = AutoResult(width=int(W), height=int(H))
    probs = Problems()
    report = _Progress(progress)
    try:
        _run(a, prior, params, res, probs, report)
    except _Cancelled:
        # a stopped run hands back nothing half-made: no lines, directions or camera
        res = AutoResult(width=int(W), height=int(H), params=res.params, timings=res.timings)
        probs = Problems()
        probs.error("cancelled", "the extraction was cancelled")
    except GeometryError as e:  # degenerate geometry found by a stage: data, not a trace
        probs.items.append(e.problem)
    except (np.linalg.LinAlgError, ValueError, FloatingPointError, ZeroDivisionError) as e:
        # numerical breakdown on a pathological image: reported, never a trace
        probs.error(
            "numerical_failure", f"the analysis broke down numerically ({type(e).__name__}: {e})"
        )
    res.problems = probs.items
    res.timings["total"] = time.perf_counter() - t_all
    if progress is not None and not any(p.code == "cancelled" for p in res.problems):
        progress("done", STAGE_DONE["done"])  # nothing is left to stop: the answer is not used
    return res


def _tick(res: AutoResult, name: str, t0: float) -> float:
    res.timings[name] = time.perf_counter() - t0
    return time.perf_counter()


def _run(
    a: np.ndarray,
    prior: CameraPrior,
    params: AutoParams | None,
    res: AutoResult,
    probs: Problems,
    report: _Progress,
) -> None:
    g, bad = _check_image(a)
    if bad is not None or g is None:
        probs.items.append(bad or Problem("bad_image", "the image could not be read", "image"))
        return
    H, W = g.shape
    p = resolve_params(params, W, H)
    res.params = asdict(p)
    t = time.perf_counter()
    # detect down to half the mini-segment length: the short pieces are distortion evidence
    ss = detect_segments(
        g, min_length=max(4.0, 0.5 * min(p.mini_length_px, p.min_length_px)), max_side=p.max_side
    )
    t = _tick(res, "segments", t)
    report("segments")
    mr = merge_collinear(
        ss.segments,
        angle_tol_deg=p.merge_angle_deg,
        dist_tol_px=p.merge_dist_px,
        gap_tol_px=p.merge_gap_px,
        mini_length_px=p.mini_length_px,
    )
    keep = segment_lengths(mr.segments) >= p.min_length_px
    merged = mr.segments[keep]
    groups = [gr for gr, k in zip(mr.groups, keep) if k]
    # a lazy sequence: the distortion fits only count and index it
    pts = cast(list[np.ndarray], _LazyPoints(ss.points, groups))
    mini = ss.segments[mr.mini]
    t = _tick(res, "merging", t)
    report("merging")
    res.counts = {
        "raw": len(ss),
        "merged": int(len(merged)),
        "mini": int(len(mini)),
        "pyramid_scale": ss.scale,
    }
    res.segments = np.vstack([merged, mini]) if len(mini) else merged
    res.is_mini = np.r_[np.zeros(len(merged), bool), np.ones(len(mini), bool)]
    res.labels = ["outlier"] * len(res.segments)
    if len(merged) < 6:
        probs.error(
            "too_few_lines",
            f"only {len(merged)} straight segments longer than "
            f"{p.min_length_px:.0f} px were found; at least 6 are needed",
            "segments",
        )
        return
    kw: dict[str, Any] = dict(
        focal_px=prior.focal_px,
        principal_point=prior.principal_point,
        sigma_px=p.inlier_sigma_px,
        min_angle_deg=p.inlier_min_angle_deg,
        n_samples=p.n_samples,
        pp_sigma_frac=p.pp_sigma_frac,
        seed=p.seed,
    )
    k1, k2 = float(prior.k1), float(prior.k2)
    und = _undistort_segments(merged, W, H, _camera_guess(prior, W, H), k1, k2)
    frame = find_manhattan_frame(und, W, H, **kw)
    if (k1 or k2) and not (prior.focal_px and prior.principal_point):
        # given k1, k2 are on coordinates normalised by the TRUE camera: the first
        # undistortion used a guess of it; undistort again with the camera found and re-fit
        # that frame until f settles (small_room_640 with its true k given: f +9 % before).
        # A re-fit, not a new search: on room_2vp_3008 new searches jumped between f = 1.0x
        # and 1.5x the truth (a k1 2 % weaker already flips the search there)
        for _ in range(GIVEN_K_ROUNDS):
            und_g = _undistort_segments(merged, W, H, frame, k1, k2)
            frame_g = find_manhattan_frame(und_g, W, H, init=frame, **kw)
            settled = abs(np.log(frame_g.f / frame.f)) < GIVEN_K_SETTLED
            und, frame = und_g, frame_g
            if settled:
                break
    t = _tick(res, "clustering", t)
    report("clustering")
    dist = DistortionEstimate(k1=k1, k2=k2, reason="given" if (k1 or k2) else "not estimated")
    if p.distortion and not (k1 or k2):
        # alternation: distortion from the current assignment, then the directions again
        L_merged = segment_lengths(merged)
        und0, frame0 = und, frame  # before any correction
        seeded = False  # the current correction is the plumb-line seed, not yet corroborated
        for round_i in range(DISTORTION_ROUNDS):
            # labels with a wider threshold: edges curved by a strong distortion are what
            # measures it, and the frame's own threshold tends to leave them out
            lab_d = assign_segments(
                und,
                W,
                H,
                frame,
                sigma_px=DISTORTION_LABEL_WIDEN * p.inlier_sigma_px,
                min_angle_deg=DISTORTION_LABEL_WIDEN * p.inlier_min_angle_deg,
            )
            d = estimate_radial_distortion(
                pts,
                lab_d,
                frame.f,
                frame.cx,
                frame.cy,
                lengths=L_merged,
                with_k2=bool(p.k2) if p.k2 is not None else True,
                significance=PLUMB_CORROBORATION if seeded else None,
            )
            if seeded and not d.applied:
                break  # not corroborated: dropped below
            confirming, seeded, seeded_now = seeded, False, False  # corroborated (or no seed)
            if not d.applied and round_i == 0 and PLUMB_SEED:
                # a strong distortion can spoil the first search (curved edges point to no common
                # VP: room_unfavorable_3008, f +15 %), and then its labels cannot measure k1;
                # the straightness of the longest edges needs no frame: a hypothesis to test
                # Barrel only: a distortion strong enough to spoil the search is a wide-angle
                # lens's; mild pincushion is left to the full estimate (on YUD, a barrel lens,
                # every pincushion seed lost the score test: 6 searches for nothing)
                dp = estimate_plumb_line(pts, L_merged, frame.f, frame.cx, frame.cy, max(W, H))
                if dp.applied and dp.k1 < 0:
                    d, seeded_now = dp, True
            if not d.applied:
                if dist.reason == "not estimated":
                    dist = d
                break
            if (
                dist.applied
                and abs(d.k1 - dist.k1) <= dist.sigma_k1_fit
                and abs(d.k2 - dist.k2) <= (dist.sigma_k2 if np.isfinite(dist.sigma_k2) else 0.0)
            ):
                if confirming:
                    dist = replace(dist, reason=dist.reason + ", confirmed by the frame's lines")
                break  # settled: the same correction again (within its σ) would not change the frame
            und_d = _undistort_segments(merged, W, H, frame, d.k1, d.k2)
            # a new search, not a re-fit from the current frame: on YUD the re-fit kept a
            # wrong triplet once the distortion had been fitted to it (P1080032: f +50 %)
            frame_d = find_manhattan_frame(und_d, W, H, **kw)
            # keep the correction only if the lines agree better with a Manhattan frame (the
            # search's score: explained length, same priors); a k1 fitted to wrongly assigned
            # segments makes them agree less (YUD P1020845: k1 = +0.13, score -7 %)
            if not frame_d.score > frame.score:
                if confirming:
                    dist = replace(dist, reason=dist.reason + ", confirmed by the frame's lines")
                if not dist.applied:
                    dist = replace(
                        d,
                        k1=0.0,
                        k2=0.0,
                        applied=False,
                        reason=f"k1 = {d.k1:.4g} (sigma {d.sigma_k1:.2g}) left at 0: the lines "
                        f"agree less with a Manhattan frame once corrected (score "
                        f"{frame.score:.4g} -> {frame_d.score:.4g})",
                    )
                break
            dist, und, frame, seeded = d, und_d, frame_d, seeded_now
            # each round is a new triplet search (the dearest part): a boundary of its own
            lo, hi = STAGE_DONE["clustering"], STAGE_DONE["distortion"]
            report("distortion", lo + (hi - lo) * (round_i + 1) / (DISTORTION_ROUNDS + 1))
        if seeded:
            # the frame the seed made possible does not show the distortion in its own lines
            # (straightness and VP convergence together): the seed alone is too weak, dropped
            # (YUD P1080023: a plumb-line k1 = -0.05 moved the search to a wrong triplet)
            dist = replace(
                dist,
                k1=0.0,
                k2=0.0,
                applied=False,
                reason=f"the straightness of the longest edges suggested k1 = {dist.k1:.4g} "
                f"(sigma {dist.sigma_k1:.2g}), but the lines of the frame found after "
                f"that correction do not confirm it; left at 0",
            )
            und, frame = und0, frame0
    t = _tick(res, "distortion", t)
    report("distortion")
    res.distortion, res.frame = dist, frame
    mini_und = _undistort_segments(mini, W, H, frame, dist.k1, dist.k2)
    mini_lab = assign_segments(
        mini_und, W, H, frame, sigma_px=p.inlier_sigma_px, min_angle_deg=p.inlier_min_angle_deg
    )
    labels = np.r_[frame.labels, mini_lab]
    res.labels = [AXES[l] if l >= 0 else "outlier" for l in labels]
    L_all = segment_lengths(merged)
    supported = [
        int(np.sum((frame.labels == i) & (L_all >= p.support_length_px))) >= 2 for i in range(3)
    ]
    if sum(supported) < 2:
        probs.error(
            "no_orthogonal_triplet",
            f"fewer than two directions are supported by at least 2 segments of "
            f"{p.support_length_px:.0f} px or more; the lines found do not fix a camera",
        )
        return
    vps = {}
    for ax_i, ax in enumerate(AXES):
        sel = frame.labels == ax_i
        if sel.sum() < 2 or not supported[ax_i]:
            probs.warn("direction_missing", f"no lines found for direction {ax}", ax)
            continue
        try:
            s_ax = und[sel]
            if len(s_ax) > MAX_VP_SEGMENTS:  # the longest carry the information; bounded time
                s_ax = s_ax[np.argsort(-segment_lengths(s_ax))[:MAX_VP_SEGMENTS]]
            # start from the joint fit's VP (conditioned frame): converges in a few steps
            start = conditioning_matrix(W, H) @ frame.vp_h(ax_i)
            vp = vanishing_point_from_segments(
                s_ax,
                W,
                H,
                weighting="length",
                robust=True,
                sigma_px=p.inlier_sigma_px,
                max_iter=VP_MAX_ITER,
                start=start / np.linalg.norm(start),
            )
            # extracted segments share errors the fit's σ0 cannot see: cap the independent
            # evidence (auto_uncertainty) before the frame check, which widens σ from it
            if p.vp_sigma0_floor:  # the scatter about the fit cannot beat the detector's σ
                vp = with_sigma0_floor(vp, p.inlier_sigma_px / np.sqrt(2.0))
            vp = with_independence_cap(vp, p.vp_independent_segments)
            vps[ax] = _consistent_vp(vp, frame, ax_i, s_ax, W, H, probs, ax)
        except GeometryError as e:
            probs.warn(e.problem.code, e.problem.message, ax)
    res.vps = vps
    if "Z" in vps:
        extra = find_horizontal_directions(
            und,
            W,
            H,
            frame,
            frame.labels,
            sigma_px=p.inlier_sigma_px,
            min_angle_deg=p.inlier_min_angle_deg,
            support_length_px=p.support_length_px,
            independent_cap=lambda v: with_independence_cap(v, p.vp_independent_segments),
        )
        # the principal point of the horizon's fit (fit_principal_point): known, or the centre
        pp_h = prior.principal_point or ((W - 1) / 2.0, (H - 1) / 2.0)
        res.extra_vps = extra_on_horizon(extra, vps, np.asarray(pp_h, float))
    res.counts.update({ax: int(np.sum(labels == i)) for i, ax in enumerate(AXES)})
    res.counts["outlier"] = int(np.sum(labels < 0))
    t = _tick(res, "vps", t)
    report("vps")
    if len(vps) >= 2:
        cal = calibrate(vps, W, H, prior)
        if isinstance(cal, Problem):
            probs.error(
                "calibration_failed",
                f"calibration from the vanishing points failed: {cal.message}",
                cal.where,
            )
        else:
            res.calibration = cal
            for pr in cal.problems:
                probs.items.append(pr)
    else:
        probs.error(
            "too_few_directions",
            "fewer than two directions were found; the camera cannot be calibrated",
        )
    res.horizon = reported_horizon(res)
    frame_check(res, probs)
    _tick(res, "calibration", t)
    report("calibration")


def _consistent_vp(
    vp: VanishingPoint,
    frame: ManhattanFrame,
    ax_i: int,
    segs: np.ndarray,
    W: int,
    H: int,
    probs: Problems,
    ax: str,
) -> VanishingPoint:
    """The direction's own VP, or the joint frame's when the two disagree by more than
    ``MAX_FRAME_DEVIATION_DEG`` (through the frame's K).

    A direction's own fit is free of the orthogonality constraint; when its segments do not
    pin it down (short or few lines: on YUD P1040815, P1080033, P1040811 it drifted 3-5 deg
    while the joint frame, held by the two other directions, stayed within ~1 deg) the frame's
    direction is taken instead, with the covariance inflated so that its σ covers the
    disagreement (an honest σ, not the optimistic one of either fit).

    Below that limit the own fit is kept, but its σ is widened in the same way to cover the
    disagreement: two estimates of one direction that differ by more than their σ show an
    error the segment fit cannot see (on YUD this moved the share of true directions inside
    the 95 % region from 63 % to 66 %, on the synthetic scenes the median normalised error from
    1.48 to 1.24; ``tests/benchmarks/bench_uncertainty.py``).
    """
    Ki = np.linalg.inv(np.array([[frame.f, 0, frame.cx], [0, frame.f, frame.cy], [0, 0, 1.0]]))
    a, b = unit(Ki @ vp.h), unit(Ki @ frame.vp_h(ax_i))
    dev = float(np.degrees(np.arccos(min(1.0, abs(a @ b)))))
    vj = unit(vp.T @ frame.vp_h(ax_i))
    vj = vj if vj @ vp.v >= 0 else -vj
    dev_c = float(np.arccos(min(1.0, abs(vj @ vp.v))))
    sig_c = float(np.sqrt(max(np.linalg.eigvalsh(vp.cov_tangent)[-1], 1e-300)))
    cov = vp.cov_tangent * max(1.0, (dev_c / sig_c) ** 2)
    if dev <= MAX_FRAME_DEVIATION_DEG:
        return replace(vp, cov_tangent=cov)
    res = geometric_residuals(
        vj, condition_segments(np.asarray(segs, float), vp.T), 1.0 / vp.T[0, 0]
    )
    probs.warn(
        "vp_from_frame",
        f"the lines of {ax} alone put its vanishing point {dev:.1f} deg away from "
        f"the direction orthogonal to the other two; the latter is used, with its σ widened",
        ax,
    )
    return replace(vp, v=vj, cov_tangent=cov, residuals_px=res)


class _LazyPoints:
    """Edge points of merged segments, stacked from their pieces only when asked for."""

    def __init__(self, points: list[np.ndarray], groups: list[np.ndarray]):
        self.points, self.groups = points, groups

    def __len__(self) -> int:
        return len(self.groups)

    def __getitem__(self, i: int) -> np.ndarray:
        gr = self.groups[i]
        return self.points[gr[0]] if len(gr) == 1 else np.vstack([self.points[j] for j in gr])


def _camera_guess(prior: CameraPrior, W: int, H: int) -> tuple[float, float, float]:
    """(f, cx, cy) before any search: the known values, else the clustering's focal prior
    (a 60 deg field of view along the longer side) and the image centre."""
    f = prior.focal_px or FOCAL_PRIOR_FC * 0.5 * max(W, H)
    cx, cy = prior.principal_point or ((W - 1) / 2.0, (H - 1) / 2.0)
    return float(f), float(cx), float(cy)


def _undistort_segments(
    segs: np.ndarray,
    W: int,
    H: int,
    cam: ManhattanFrame | tuple[float, float, float],
    k1: float,
    k2: float,
) -> np.ndarray:
    """Segments (N, 4) undistorted by k1, k2 on the camera of a frame or (f, cx, cy)."""
    if not (k1 or k2) or len(segs) == 0:
        return np.asarray(segs, float).copy()
    f, cx, cy = (cam.f, cam.cx, cam.cy) if isinstance(cam, ManhattanFrame) else cam
    a = undistort_pixels(segs[:, 0:2], f, cx, cy, k1, k2)
    b = undistort_pixels(segs[:, 2:4], f, cx, cy, k1, k2)
    return np.column_stack([a, b])
