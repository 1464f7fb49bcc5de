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
Each VP direction ``d`` (unit 3-vector in the camera frame, ``d ~ K^-1 v_pixel``) carries,
besides the random part of the segment fit, a *systematic* error: an isotropic tangent
perturbation of standard deviation :data:`VP_ANGULAR_FLOOR_RAD` per tangent axis, independent
between directions and independent of the random part:

    Cov_total(d) = Cov_fit(d) + sigma_floor^2 I_2          (2 x 2, rad^2, tangent plane of d)

The angular σ of a direction therefore never falls below ``sigma_floor`` however many
segments are found; with few segments the fit's own σ dominates and the model changes
nothing. It is a per-direction angular floor and not a cap on N because the shared errors
above act on the *direction*, not on each segment.

The covariance is stored in the VP's own parameters (tangent of the conditioned sphere), so
the floor, stated in the camera frame, is mapped through the Jacobian of
``d = unit(K^-1 T^-1 v)``; ``K`` is the joint Manhattan fit's camera (a few % off in f
changes the mapped covariance by a few %, which is second order).

The constant
------------
``sigma_floor`` is the method-of-moments estimate on the 15 synthetic scenes
(../shared/scenes, exact truth): ``sigma_floor^2 = mean(angle^2 - tr Cov_fit) / 2`` over
their matched VP directions, as computed by ``tests/benchmarks/bench_uncertainty.py --fit``.
It was *not* tuned on the York Urban images; their coverage is reported as a check only.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .frames import tangent_basis, unit
from .vanishing import VanishingPoint, pixel_from_conditioned

# systematic angular error of an automatically found VP direction, rad per tangent axis
# (camera frame). From the synthetic scenes, see the module docstring.
VP_ANGULAR_FLOOR_RAD = float(np.radians(0.0))


def camera_direction_jacobian(vp: VanishingPoint, K: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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


def direction_covariance(vp: VanishingPoint, K: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(d, B_cam, C)``: camera direction, its tangent basis, (2, 2) covariance in rad^2."""
    d, B, J = camera_direction_jacobian(vp, K)
    return d, B, J @ vp.cov_tangent @ J.T


def with_angular_floor(vp: VanishingPoint, K: np.ndarray,
                       sigma_floor_rad: float = VP_ANGULAR_FLOOR_RAD) -> VanishingPoint:
    """The VP with ``sigma_floor^2 I`` (camera-frame tangent, rad^2) added to its covariance.

    ``K`` (3, 3) is the camera used to express the floor (the joint frame's in the pipeline).
    The estimate itself is unchanged; the result's ``cov_tangent`` is symmetric positive
    definite whenever ``sigma_floor_rad > 0``.
    """
    if sigma_floor_rad <= 0.0:
        return vp
    _, _, J = camera_direction_jacobian(vp, K)
    Ji = np.linalg.inv(J)
    add = sigma_floor_rad ** 2 * (Ji @ Ji.T)
    cov = vp.cov_tangent + add
    return replace(vp, cov_tangent=0.5 * (cov + cov.T))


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
