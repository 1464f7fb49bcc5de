"""Uncertainty model of vanishing points found by the automatic pipeline.

Why a model beyond ``sigma0^2 (J^T W J)^-1``
--------------------------------------------
:func:`~sv3dvision.core.vanishing.vanishing_point_from_segments` treats the segments of a
direction as independent measurements with one residual σ0. For hand-drawn lines this holds
(the Monte-Carlo tests confirm it). For *extracted* segments it does not: their errors are
dominated by effects shared by many segments of the same direction — edge-localisation bias
of the detector (shading, anti-aliasing, JPEG blocks act alike on parallel edges), residual
lens distortion after the k1/k2 correction (it bends all the long lines of a region the same
way), and scene edges that are only nearly parallel to the Manhattan axis. Such errors do not
average out, so the formal σ shrinks like 1/sqrt(N) with hundreds of segments while the real
error does not; on the York Urban DB the reported σ_f was ~10x too small.

The model
---------
The segments of one direction carry at most :data:`N_INDEPENDENT` independent pieces of
evidence: their errors are shared within groups (a surface's edges, an image region's
distortion residual, a family of nearly-parallel scene edges), and a direction is typically
drawn from a few such groups. The fit's covariance, which assumes ``n_eff`` independent
segments, is therefore scaled up to the information of ``N_INDEPENDENT`` of them:

    Cov = sigma0^2 (J^T W J)^-1 * max(1, n_eff / N_INDEPENDENT)       (2 x 2, VP tangent)

with ``n_eff = (sum w)^2 / sum w^2`` the effective (Kish) number of segments of the final
weights ``w`` (length x robust weight). Consequences: the σ of a direction no longer shrinks
like 1/sqrt(N) as segments are added — it tends to the σ of ``N_INDEPENDENT`` average
segments, which keeps the a-posteriori σ0 (so noisy images and short lines still give larger
σ) and the geometry of the fit; directions with few segments are left unchanged; the VP
estimate itself, the shape of the covariance and the ordering of σ between directions of the
same n_eff are unchanged.

Why a cap and not a constant angular floor (both fitted the same way on the synthetic scenes,
see below): both then reach the same median, and 76 % / 78 % of the scenes' directions fall
in their 95 % regions; but the cap's normalised errors show no trend with image size
(correlation of log m with log width 0.04, floor -0.18), because it keeps the image's own σ0
and segment geometry, while a floor in degrees (fitted: 0.037 deg) is far too small for a
640 px photo with noisy edges. (On the York Urban development half the floor fitted this way
covered 25 % of the directions, the cap 69 %; this check was seen when choosing.)

The constant
------------
``N_INDEPENDENT`` is a robust moment estimate on the 15 synthetic scenes (../shared/scenes,
exact truth), made by ``tests/benchmarks/bench_uncertainty.py --fit``: the value for which
the median of the squared Mahalanobis angular error over their 45 matched VP directions equals
that of chi2 with 2 dof (2 ln 2). The median, not the mean, so that a gross failure (a wrong
Manhattan frame: room_unfavorable_3008, 2-5 deg off) does not set it — such a blunder is not
an uncertainty and no σ model covers it. The fit gave 3.08; we use 3. It was *not* tuned on
the York Urban images; their coverage is reported as a check only.

Option: a floor on σ0 (off by default)
--------------------------------------
``with_sigma0_floor`` (``AutoParams(vp_sigma0_floor=True)``, or :data:`SIGMA0_FLOOR` = True for all analyses
and for the solve of a project's extracted axes, ``core.solve``, at :data:`SIGMA0_FLOOR_PX`) never lets the a-posteriori residual σ0 fall below the a-priori one the fit is given
(``sigma_px / sqrt(2)``: the detector's endpoint σ that also sets the inlier threshold). Why
(``tests/benchmarks/notes_vp_sigma.md``): on the synthetic scenes σ0 is 0.06-0.35 px (median
0.12), but the few segments that carry most of a direction's error -- the long, high-leverage
ones, often near the image border -- are 0.3-1.6 px off the true vanishing line at their
endpoints; the fit absorbs those errors (a segment that pins a component of the VP has
little residual), so the scatter about the fit cannot certify an endpoint accuracy better
than the detector's own. With the floor and the same ``N_INDEPENDENT`` the 95 % regions
of the scenes' directions hold 95.6 % of them instead of 77.8 % (median normalised error
conservative: 0.43 against chi2's 1.18). No constant is fitted for it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .frames import tangent_basis, unit
from .vanishing import VanishingPoint, pixel_from_conditioned

# independent pieces of evidence per VP direction of extracted segments (module docstring)
N_INDEPENDENT = 3.0
# floor σ0 at the fit's a-priori residual σ by default? (module docstring: "Option"; off keeps
# the model as fitted)
SIGMA0_FLOOR = False
# the floor where the extraction's own a-priori σ is not at hand (the solve of a project's
# extracted axes): AutoParams' default endpoint σ 0.5 px, as a residual σ (/ sqrt 2)
SIGMA0_FLOOR_PX = 0.5 / np.sqrt(2.0)


def effective_number(weights: np.ndarray) -> float:
    """Kish effective number ``(sum w)^2 / sum w^2`` of non-negative weights (0 if all zero)."""
    w = np.asarray(weights, float)
    s2 = float(w @ w)
    return float(w.sum()) ** 2 / s2 if s2 > 0 else 0.0


def with_independence_cap(
    vp: VanishingPoint, n_independent: float = N_INDEPENDENT
) -> VanishingPoint:
    """The VP with its covariance scaled by ``max(1, n_eff / n_independent)``.

    ``n_eff`` is :func:`effective_number` of ``vp.weights``. ``n_independent = inf`` keeps the
    formal covariance. The estimate is unchanged; the covariance stays symmetric positive
    semi-definite (a non-negative multiple of it).
    """
    if not np.isfinite(n_independent):
        return vp
    if n_independent <= 0:
        raise ValueError("n_independent must be positive")
    k = max(1.0, effective_number(vp.weights) / n_independent)
    cov = k * vp.cov_tangent
    return replace(vp, cov_tangent=0.5 * (cov + cov.T), n_independent=float(n_independent))


def with_sigma0_floor(vp: VanishingPoint, floor_px: float) -> VanishingPoint:
    """The VP with its covariance scaled by ``(max(sigma0, floor_px) / sigma0)^2``.

    ``floor_px`` <= 0 (or a zero σ0) leaves it unchanged. The estimate and ``sigma0_px`` (the
    fit's own a-posteriori value) are kept; only the covariance grows, so that it is the one of
    a fit whose residual σ is ``max(sigma0, floor_px)``.
    """
    s0 = float(vp.sigma0_px)
    if not floor_px > 0 or not s0 > 0 or s0 >= floor_px:
        return vp
    cov = (floor_px / s0) ** 2 * vp.cov_tangent
    return replace(vp, cov_tangent=0.5 * (cov + cov.T))


def camera_direction_jacobian(
    vp: VanishingPoint, K: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Camera-frame direction of a VP and the Jacobian of its tangent parameters.

    Returns ``(d, B_cam, J)``: ``d`` (3,) unit direction ``K^-1 T^-1 v`` (sign of ``v``),
    ``B_cam`` (3, 2) tangent basis at ``d``, ``J`` (2, 2) with ``e = J @ t`` for a small
    tangent step ``t`` of the conditioned VP (``vp.perturbed(t)``) and ``e`` the step of
    ``d`` in ``B_cam`` (radians).
    """
    Ki = np.linalg.inv(np.asarray(K, float))
    # M: conditioned homogeneous -> camera-frame ray (linear)
    M = np.column_stack([Ki @ pixel_from_conditioned(e, vp.T) for e in np.eye(3)])
    x = M @ vp.v
    nx = float(np.linalg.norm(x))
    d = x / nx
    B_cam = tangent_basis(d)
    # d(unit(Mx))/dx = (I - d d^T) M / |Mx|; d(unit(v + B t))/dt = B at t = 0 (v unit)
    J = B_cam.T @ M @ vp.basis / nx
    return d, B_cam, J


def direction_covariance(
    vp: VanishingPoint, K: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(d, B_cam, C)``: camera direction, its tangent basis, (2, 2) covariance in rad^2."""
    d, B, J = camera_direction_jacobian(vp, K)
    return d, B, J @ vp.cov_tangent @ J.T


def angular_error(vp: VanishingPoint, K: np.ndarray, d_true: np.ndarray) -> tuple[float, float]:
    """(angle rad, Mahalanobis distance) of the VP's direction from ``d_true`` (sign-free),
    both through ``K`` (3, 3); the distance uses the VP's covariance (chi2 with 2 dof)."""
    d, B, C = direction_covariance(vp, K)
    t = unit(np.asarray(d_true, float))
    t = t if t @ d >= 0 else -t
    ang = float(np.arccos(min(1.0, float(t @ d))))
    e = B.T @ (t - d)
    e = e / max(np.linalg.norm(e), 1e-300) * ang  # tangent vector of length = angle
    m2 = float(e @ np.linalg.solve(C, e)) if np.linalg.det(C) > 0 else np.inf
    return ang, float(np.sqrt(m2))
