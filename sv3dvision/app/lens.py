"""The lens of a project that does not give one: measured on the photo, never 0 as exact.

A project whose camera has k1 = k2 = 0 without a σ and no camera profile says nothing of
its lens (:func:`sv3dvision.model.lens.lens_unknown`). Solved as it stands, k1 = k2 = 0
would be taken as exact, and a wide-angle lens then biases every measurement with no
warning (the chessboard benchmark: 2-3 % median error, 40-60 % of the 95 % intervals
holding the truth). :func:`fill_unknown_lens` gives such a project the lens measured on
its photo, with σ (:func:`sv3dvision.model.lens.estimate_project_lens`), or, when the
photo cannot be read, k1 = 0 with the σ of an unknown lens; either way a warning says so,
and the solve propagates the σ into every result.
"""

from __future__ import annotations

from ..core.distortion import UNKNOWN_LENS_SIGMA_K1, DistortionEstimate
from ..core.problems import GeometryError, Problem
from ..io.image import ImageError, ImageFile
from ..model.lens import apply_lens_estimate, estimate_project_lens, lens_unknown
from ..model.project import Project

LENS_ESTIMATED = "lens_estimated"
LENS_UNKNOWN = "lens_unknown"
WHERE = "camera.k1"
ADVICE = "give k1, k2 (camera.k_sigma) or a camera profile from 'sv3dvision calibrate'"


def _prior(why: str) -> DistortionEstimate:
    """k1 = 0 ± the σ of an unknown lens, k2 = 0 ± 0, with the reason."""
    return DistortionEstimate(
        0.0,
        0.0,
        UNKNOWN_LENS_SIGMA_K1,
        0.0,
        applied=True,
        reason=f"{why}: k1 = 0 ± {UNKNOWN_LENS_SIGMA_K1:g}, the prior of an unknown lens",
    )


def fill_unknown_lens(project: Project, image: ImageFile | None) -> list[Problem]:
    """Give ``project`` (edited in place) a lens with σ when it has none; returns the
    warning that says what was assumed (empty: the project gives its lens)."""
    if not lens_unknown(project):
        return []
    gray = None
    why = "the photo cannot be read"
    if image is not None:
        try:
            gray = image.gray()
        except ImageError as err:
            why = f"the photo cannot be read ({err})"
    if gray is None:
        est = _prior(why)
        apply_lens_estimate(project, est)
        message = f"lens distortion not known: {est.reason}; propagated into every sigma; {ADVICE}"
        return [Problem(LENS_UNKNOWN, message, WHERE, "warning")]
    try:
        est = estimate_project_lens(project, gray)
    except GeometryError as err:  # lines the solver cannot use: the prior, said so
        est = _prior(f"the lines do not solve ({err})")
    apply_lens_estimate(project, est)
    prior = est.k1 == 0.0 and est.sigma_k1 == UNKNOWN_LENS_SIGMA_K1
    code = LENS_UNKNOWN if prior else LENS_ESTIMATED
    return [
        Problem(
            code,
            f"lens distortion not known: {est.reason}; propagated into every sigma; {ADVICE}",
            WHERE,
            "warning",
        )
    ]
