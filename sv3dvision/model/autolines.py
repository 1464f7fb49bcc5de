"""Automatic vanishing lines (core.auto) into a project: only where the user gave none.

An axis absent from ``project.vanishing_lines`` means "extract automatically"; lines the
user drew are never replaced.
"""

from __future__ import annotations

import numpy as np

from ..core import AXES
from ..core.auto import AutoResult
from ..core.distortion import UNKNOWN_LENS_SIGMA_K1
from .lens import lens_unknown
from .project import Project, as_segment


def missing_axes(project: Project) -> list[str]:
    """Axes whose lines are left to the automatic extraction."""
    return [a for a in AXES if a not in project.vanishing_lines]


def apply_auto_lines(project: Project, result: AutoResult) -> list[str]:
    """Fill the axes ``project`` leaves out with the automatic lines; returns those axes.

    Only the merged segments labelled with an axis are used (the mini-segments are evidence
    for the distortion only); positions are distorted pixels, like every project position.
    When every axis came from the extraction, the lines are weighted by length (extracted
    segments); when the user drew some, the project's weighting is kept for all. A k1/k2
    estimated by the extraction is taken (with its σ) only if the project has none.
    """
    if not result.ok:
        return []
    segments = np.asarray(result.segments, float).reshape(-1, 4)
    labels = np.asarray(result.labels, dtype=object)
    mini = (
        np.asarray(result.is_mini, bool)
        if len(result.is_mini) == len(segments)
        else np.zeros(len(segments), bool)
    )
    filled = []
    for axis in missing_axes(project):
        if axis not in result.vps:
            continue
        sel = (labels == axis) & ~mini
        project.vanishing_lines[axis] = [as_segment(s) for s in segments[sel]]
        filled.append(axis)
    if filled and len(filled) == len(AXES):
        project.line_weighting = "length"
    # the solve caps these axes' VP covariance (their segments share errors)
    project.extracted_axes = [a for a in AXES if a in filled or a in project.extracted_axes]
    d = result.distortion
    cam = project.camera
    if filled and d.applied and not (cam.k1 or cam.k2):
        cam.k1, cam.k2 = float(d.k1), float(d.k2)
        if np.isfinite(d.sigma_k1):
            # k2 not estimated (too little evidence) is held at 0: no σ of its own
            sk2 = float(d.sigma_k2) if np.isfinite(d.sigma_k2) else 0.0
            cam.k_sigma = (float(d.sigma_k1), sk2)
    elif filled and lens_unknown(project):
        # a k1 the lines did not tell apart from 0 (or could not measure) is 0 with a σ,
        # never 0 as exact: the fit's value and σ together, or the prior of an unknown lens
        sk1 = float(np.hypot(d.k1_fit, d.sigma_k1_fit))
        if not (np.isfinite(sk1) and 0.0 < sk1 < UNKNOWN_LENS_SIGMA_K1):
            sk1 = UNKNOWN_LENS_SIGMA_K1
        cam.k_sigma = (sk1, 0.0)
    return filled
