"""The thresholds of the automatic pipeline (:func:`~sv3dvision.core.auto.analyze_image`) and
their automatic choice for an image size (:func:`resolve_params`). Lengths in pixels of the
image analysed, angles in degrees."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from . import auto_uncertainty
from .auto_uncertainty import N_INDEPENDENT
from .calibration import ASSUMED_PP_SIGMA_FRACTION
from .merging import default_tolerances


@dataclass
class AutoParams:
    """Thresholds of the pipeline; ``None`` = choose automatically (see ``AutoResult.params``).

    min_length_px : shortest segment kept (default 1 % of the image diagonal, >= 10 px).
    max_side : LSD runs on the pyramid level whose longer side is <= this (default 1600).
    merge_angle_deg, merge_dist_px, merge_gap_px, mini_length_px : merging tolerances
        (default :func:`~sv3dvision.core.merging.default_tolerances`).
    inlier_sigma_px : endpoint σ behind the adaptive inlier threshold (default 0.5 px).
    inlier_min_angle_deg : floor of the inlier angle threshold (default 0.5 deg).
    n_samples : random minimal samples added to the deterministic triplet search (default 0;
        each is tried over the 10 focal lengths of the grid).
    pp_sigma_frac : σ of the principal-point prior, fraction of half the longer side (default
        0.03, i.e. the 1.5 % of the longer side that the 2-VP calibration assumes, see
        ``calibration.ASSUMED_PP_SIGMA_FRACTION``: one assumption about lenses, not two).
    support_length_px : a direction counts only with >= 2 segments at least this long
        (default 3 x min_length_px): short segments agree with any direction by chance.
    distortion : estimate k1 (default True); k2 : also k2 (default: when >= 40 lines).
    seed : random seed of the extra samples (the default search is deterministic).
    vp_independent_segments : independent segments a VP direction's covariance is capped at
        (default :data:`~sv3dvision.core.auto_uncertainty.N_INDEPENDENT`; ``inf`` = the formal
        fit covariance only; see :mod:`.auto_uncertainty`).
    vp_sigma0_floor : floor each VP fit's a-posteriori σ0 at its a-priori residual σ,
        ``inlier_sigma_px / sqrt(2)``, before the cap (default
        :data:`~sv3dvision.core.auto_uncertainty.SIGMA0_FLOOR`, False; see
        :mod:`.auto_uncertainty`).
    """

    min_length_px: float | None = None
    max_side: int | None = None
    merge_angle_deg: float | None = None
    merge_dist_px: float | None = None
    merge_gap_px: float | None = None
    mini_length_px: float | None = None
    inlier_sigma_px: float | None = None
    inlier_min_angle_deg: float | None = None
    n_samples: int | None = None
    pp_sigma_frac: float | None = None
    support_length_px: float | None = None
    distortion: bool | None = None
    k2: bool | None = None
    seed: int = 0
    vp_independent_segments: float | None = None
    vp_sigma0_floor: bool | None = None


@dataclass
class ResolvedParams:
    """:class:`AutoParams` with every automatic choice made (:func:`resolve_params`): the
    same fields, none left ``None`` but ``k2`` (decided by the number of lines)."""

    min_length_px: float
    max_side: int
    merge_angle_deg: float
    merge_dist_px: float
    merge_gap_px: float
    mini_length_px: float
    inlier_sigma_px: float
    inlier_min_angle_deg: float
    n_samples: int
    pp_sigma_frac: float
    support_length_px: float
    distortion: bool
    k2: bool | None
    seed: int
    vp_independent_segments: float
    vp_sigma0_floor: bool


def resolve_params(params: AutoParams | None, width: int, height: int) -> ResolvedParams:
    """Fill the ``None`` fields of ``params`` with the automatic choices for this image size."""
    p = AutoParams(**asdict(params)) if params is not None else AutoParams()
    diag = float(np.hypot(width, height))
    tol = default_tolerances(width, height)
    p.min_length_px = p.min_length_px if p.min_length_px is not None else max(10.0, 0.01 * diag)
    p.max_side = p.max_side if p.max_side is not None else 1600
    p.merge_angle_deg = p.merge_angle_deg if p.merge_angle_deg is not None else tol["angle_tol_deg"]
    p.merge_dist_px = p.merge_dist_px if p.merge_dist_px is not None else tol["dist_tol_px"]
    p.merge_gap_px = p.merge_gap_px if p.merge_gap_px is not None else tol["gap_tol_px"]
    p.mini_length_px = p.mini_length_px if p.mini_length_px is not None else tol["mini_length_px"]
    p.inlier_sigma_px = p.inlier_sigma_px if p.inlier_sigma_px is not None else 0.5
    p.inlier_min_angle_deg = p.inlier_min_angle_deg if p.inlier_min_angle_deg is not None else 0.5
    p.n_samples = p.n_samples if p.n_samples is not None else 0
    p.pp_sigma_frac = (
        p.pp_sigma_frac if p.pp_sigma_frac is not None else 2.0 * ASSUMED_PP_SIGMA_FRACTION
    )
    p.distortion = True if p.distortion is None else p.distortion
    p.support_length_px = (
        p.support_length_px if p.support_length_px is not None else 3.0 * p.min_length_px
    )
    p.vp_independent_segments = (
        p.vp_independent_segments if p.vp_independent_segments is not None else N_INDEPENDENT
    )
    # read at call time: a benchmark may switch the module default
    p.vp_sigma0_floor = (
        bool(p.vp_sigma0_floor)
        if p.vp_sigma0_floor is not None
        else bool(auto_uncertainty.SIGMA0_FLOOR)
    )
    return ResolvedParams(**asdict(p))
