"""Vanishing point of a group of image segments, with its covariance.

Segments are arrays of shape ``(N, 4)``: ``(u1, v1, u2, v2)`` in *undistorted* pixels.

The vanishing point (VP) is estimated on a pseudo-calibrated Gaussian sphere: pixels are
first mapped by the conditioning similarity T (:func:`~sv3dvision.core.frames.conditioning_matrix`),
where the VP is a unit 3-vector ``v``. A VP at infinity is simply ``v[2] == 0``, so no step
divides by a small number.

1. Linear start: each segment gives the homogeneous line ``l = p1 x p2``; the VP minimises
   ``sum w_i (n_i . v)^2`` over unit ``v`` with ``n_i = l_i / |l_i|`` (smallest eigenvector;
   weights by segment length).
2. Refinement: Gauss–Newton on the *geometric* residual ``r_i`` = distance in pixels from an
   endpoint to the line through the segment's midpoint and the VP. Iteratively reweighted
   with the modified Danish M-estimator (:func:`danish_weight`) so that outliers fade out.
3. Covariance: ``sigma0^2 (J^T W J)^-1`` on the two tangent parameters of ``v``; ``sigma0``
   is the a-posteriori value when there are at least :data:`MIN_DOF_POSTERIORI` degrees of
   freedom, else the a-priori residual σ of the segments.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .frames import conditioning_matrix, tangent_basis, unit
from .problems import GeometryError
from .propagation import numeric_jacobian

MIN_DOF_POSTERIORI = 5
DANISH_C = 2.5
# |v[2]| / |v| below this in the conditioned frame: the VP is treated as at infinity
# (more than ~1e9 half-image-widths away).
INFINITY_EPS = 1e-9


@dataclass
class VanishingPoint:
    """A vanishing point with its uncertainty.

    Attributes
    ----------
    v : (3,) unit vector in the conditioned frame (the Gaussian-sphere point).
    T : (3, 3) conditioning matrix of the image (pixel -> conditioned).
    cov_tangent : (2, 2) covariance of the tangent parameters ``d`` in ``unit(v + B d)``.
    residuals_px : (N,) geometric residual of each segment, pixels.
    weights : (N,) final weights (length weight x robust weight), 0 for rejected segments.
    inliers : (N,) bool, segments kept by the M-estimator.
    sigma0_px : residual σ used for the covariance, pixels.
    sigma_source : ``"a-posteriori"`` or ``"a-priori"``.
    dof : degrees of freedom of the fit (effective segments - 2).
    rms_px : weighted RMS of the inlier residuals, pixels.
    """

    v: np.ndarray
    T: np.ndarray
    cov_tangent: np.ndarray
    residuals_px: np.ndarray = field(default_factory=lambda: np.zeros(0))
    weights: np.ndarray = field(default_factory=lambda: np.zeros(0))
    inliers: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    sigma0_px: float = 0.0
    sigma_source: str = "a-priori"
    dof: int = 0
    rms_px: float = 0.0
    # independent segments the covariance is capped at (auto_uncertainty), None: the formal one
    n_independent: float | None = None

    @property
    def basis(self) -> np.ndarray:
        return tangent_basis(self.v)

    @property
    def h(self) -> np.ndarray:
        """Homogeneous pixel position, unit norm (sign: third component >= 0)."""
        return homogeneous_pixel_vp(self.v, self.T)

    @property
    def finite(self) -> bool:
        return bool(abs(self.v[2]) > INFINITY_EPS)

    @property
    def xy(self) -> np.ndarray | None:
        """Pixel position, or None when the VP is at infinity."""
        if not self.finite:
            return None
        h = pixel_from_conditioned(self.v, self.T)
        return np.asarray(h[:2] / h[2], float)

    @property
    def cov_h(self) -> np.ndarray:
        """(3, 3) covariance of :attr:`h` (rank 2)."""
        J = numeric_jacobian(
            lambda d: homogeneous_pixel_vp(self.perturbed(d), self.T), np.zeros(2), 1e-7
        )
        return np.asarray(J @ self.cov_tangent @ J.T, float)

    @property
    def cov_xy(self) -> np.ndarray | None:
        """(2, 2) covariance of :attr:`xy`, or None at infinity."""
        if not self.finite:
            return None

        def xy_of(d: np.ndarray) -> np.ndarray:
            h = pixel_from_conditioned(self.perturbed(d), self.T)
            return np.asarray(h[:2] / h[2], float)

        J = numeric_jacobian(xy_of, np.zeros(2), 1e-7)
        return np.asarray(J @ self.cov_tangent @ J.T, float)

    def perturbed(self, d: np.ndarray) -> np.ndarray:
        """Conditioned unit vector moved by tangent parameters ``d`` (for propagation)."""
        return unit(self.v + self.basis @ np.asarray(d, float))


def pixel_from_conditioned(v_cond: np.ndarray, T: np.ndarray) -> np.ndarray:
    """``T^-1 v`` for the conditioning similarity T (written out: it is called very often)."""
    s = 1.0 / T[0, 0]
    return np.array(
        [
            s * v_cond[0] - T[0, 2] * s * v_cond[2],
            s * v_cond[1] - T[1, 2] * s * v_cond[2],
            v_cond[2],
        ]
    )


def homogeneous_pixel_vp(v_cond: np.ndarray, T: np.ndarray) -> np.ndarray:
    """Conditioned unit vector -> unit homogeneous pixel vector with ``h[2] >= 0``."""
    h = pixel_from_conditioned(v_cond, T)
    h = h / np.sqrt(h @ h)
    if h[2] < 0 or (h[2] == 0 and (h[0] < 0 or (h[0] == 0 and h[1] < 0))):
        h = -h
    return np.asarray(h, float)


def danish_weight(u: np.ndarray, c: float = DANISH_C) -> np.ndarray:
    """Modified Danish M-estimator weight of standardised residuals ``u``.

    ``1`` for ``|u| <= c``, ``exp(1 - (u / c)^2)`` beyond (continuous at c, falls off fast,
    so gross outliers get weight ~0 after a few iterations).
    """
    a = np.abs(np.asarray(u, float))
    return np.where(a <= c, 1.0, np.exp(1.0 - (a / c) ** 2))


def segment_lines(segments_cond: np.ndarray) -> np.ndarray:
    """Unit homogeneous lines (Gaussian-sphere normals) ``(N, 3)`` of conditioned segments."""
    p1 = np.column_stack([segments_cond[:, 0:2], np.ones(len(segments_cond))])
    p2 = np.column_stack([segments_cond[:, 2:4], np.ones(len(segments_cond))])
    return unit(np.cross(p1, p2))


def condition_segments(segments: np.ndarray, T: np.ndarray) -> np.ndarray:
    s = np.asarray(segments, float).reshape(-1, 4)
    a = s[:, 0:2] * T[0, 0] + T[:2, 2]
    b = s[:, 2:4] * T[0, 0] + T[:2, 2]
    return np.column_stack([a, b])


def geometric_residuals(
    v_cond: np.ndarray, segments_cond: np.ndarray, scale_px: float, with_jacobian: bool = False
) -> Any:
    """Signed distance (pixels) from each segment's first endpoint to the line joining its
    midpoint and the VP. Works unchanged for a VP at infinity (``v[2] == 0``).

    With ``with_jacobian`` also returns ``dr/dv`` ``(N, 3)``. Uses
    ``(m x v) . p1 = v . (p1 x m)``; the line ``g = m x v`` has normal ``(g1, g2)``.
    """
    return _SegmentGeometry(segments_cond).residuals(v_cond, scale_px, with_jacobian)


class _SegmentGeometry:
    """What :func:`geometric_residuals` needs of conditioned segments ``(N, 4)``, computed once
    (the iterations of a fit only change ``v``)."""

    def __init__(self, segments_cond: np.ndarray):
        x1, y1 = segments_cond[:, 0], segments_cond[:, 1]
        self.mx = 0.5 * (segments_cond[:, 0] + segments_cond[:, 2])
        self.my = 0.5 * (segments_cond[:, 1] + segments_cond[:, 3])
        # n = p1 x m with p1 = (x1, y1, 1), m = (mx, my, 1)
        self.n = np.column_stack([y1 - self.my, self.mx - x1, x1 * self.my - y1 * self.mx])

    def residuals(
        self, v_cond: np.ndarray, scale_px: float, with_jacobian: bool = False
    ) -> Any:  # r (N,), or (r, dr/dv (N, 3)) with_jacobian
        mx, my, n = self.mx, self.my, self.n
        a = n @ v_cond
        g1 = my * v_cond[2] - v_cond[1]
        g2 = v_cond[0] - mx * v_cond[2]
        b = np.sqrt(g1 * g1 + g2 * g2)
        b = np.where(b < 1e-300, 1e-300, b)
        r = a / b * scale_px
        if not with_jacobian:
            return r
        # db/dv = (g1 dg1 + g2 dg2) / b with dg1 = (0, -1, my), dg2 = (1, 0, -mx)
        db = np.column_stack([g2, -g1, g1 * my - g2 * mx]) / b[:, None]
        J = (n / b[:, None] - (a / (b * b))[:, None] * db) * scale_px
        return r, J


def _solve2(N: np.ndarray, g: np.ndarray) -> np.ndarray:
    """``N^-1 g`` for a 2x2 ``N`` (Cramer's rule; np.linalg.solve costs ~10x more here).
    Raises LinAlgError when N is singular."""
    det = N[0, 0] * N[1, 1] - N[0, 1] * N[1, 0]
    if det == 0.0 or not np.isfinite(det):
        raise np.linalg.LinAlgError("singular matrix")
    return np.array([N[1, 1] * g[0] - N[0, 1] * g[1], N[0, 0] * g[1] - N[1, 0] * g[0]]) / float(det)


def _median(a: np.ndarray) -> float:
    """Median of a non-empty 1-D array (as np.median, without its generic overhead)."""
    n = len(a)
    h = n // 2
    if n % 2:
        return float(np.partition(a, h)[h])
    p = np.partition(a, (h - 1, h))
    return float((p[h - 1] + p[h]) / 2.0)


def vanishing_point_linear(
    segments: np.ndarray, width: int, height: int, weights: np.ndarray | None = None
) -> np.ndarray:
    """Weighted linear least-squares VP (conditioned unit vector) of segments ``(N, 4)``.

    Minimises ``sum w_i (n_i . v)^2``, ``|v| = 1``; weights default to segment length.

    Raises GeometryError when fewer than two segments are given or they are all collinear.
    """
    segs = np.asarray(segments, float).reshape(-1, 4)
    if len(segs) < 2:
        raise GeometryError(
            "too_few_lines", f"a vanishing point needs at least 2 lines, got {len(segs)}"
        )
    T = conditioning_matrix(width, height)
    sc = condition_segments(segs, T)
    lengths = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    if np.any(lengths < 1e-9):
        raise GeometryError(
            "zero_length_line", "a line has zero length (both endpoints at the same place)"
        )
    n = segment_lines(sc)
    w = lengths / lengths.mean() if weights is None else np.asarray(weights, float)
    M = (n * w[:, None]).T @ n
    evals, evecs = np.linalg.eigh(M)
    if evals[1] < 1e-10 * max(evals[2], 1e-300):
        raise GeometryError(
            "collinear_lines",
            "all lines of this direction lie on one image line; the vanishing point is undetermined",
        )
    return unit(evecs[:, 0])


def vanishing_point_from_segments(
    segments: np.ndarray,
    width: int,
    height: int,
    *,
    weighting: str = "length",
    robust: bool = True,
    sigma_px: float = 1.0,
    max_iter: int = 30,
    start: np.ndarray | None = None,
) -> VanishingPoint:
    """Vanishing point of segments ``(N, 4)`` (undistorted px) with its covariance.

    ``start``: optional conditioned unit vector to start from (skips the linear solution).

    Parameters
    ----------
    weighting : ``"length"`` (extracted segments: endpoint variance falls with length) or
        ``"uniform"`` (hand-drawn lines: every endpoint has the same σ).
    robust : reweight with the modified Danish M-estimator (outliers get weight ~0).
    sigma_px : a-priori σ of an endpoint perpendicular to the segment, pixels; the residual
        a-priori σ is ``sigma_px / sqrt(2)`` (endpoint relative to the midpoint).

    Raises GeometryError (``too_few_lines``, ``collinear_lines``, ``zero_length_line``).
    """
    segs = np.asarray(segments, float).reshape(-1, 4)
    T = conditioning_matrix(width, height)
    scale_px = 1.0 / T[0, 0]
    lengths = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    if weighting == "length":
        w_base = lengths / max(lengths.mean(), 1e-300)
    elif weighting == "uniform":
        w_base = np.ones(len(segs))
    else:
        raise ValueError(f"unknown weighting {weighting!r}")
    v = vanishing_point_linear(segs, width, height, w_base)
    if start is not None and abs(np.asarray(start) @ v) > 0.99:
        v = unit(np.asarray(start, float)) * np.sign(np.asarray(start) @ v)
    geo = _SegmentGeometry(condition_segments(segs, T))
    sigma_prior = sigma_px / np.sqrt(2.0)
    psi = np.ones(len(segs))
    for it in range(max_iter):
        W = w_base * psi
        B = tangent_basis(v)
        r0, Jv = geo.residuals(v, scale_px, with_jacobian=True)
        J = Jv @ B
        JW = (J * W[:, None]).T
        N = JW @ J
        g = JW @ r0
        try:
            step = -_solve2(N, g)
        except np.linalg.LinAlgError:
            raise GeometryError(
                "collinear_lines",
                "the lines do not fix a vanishing point (singular normal equations)",
            )
        v_new = unit(v + B @ step)
        if v_new @ v < 0:
            v_new = -v_new
        moved = np.linalg.norm(v_new - v)
        v = v_new
        if robust and len(segs) > 3:
            r = geo.residuals(v, scale_px)
            z = r * np.sqrt(w_base)
            inl = psi > 0.5
            mad = _median(np.abs(z[inl])) * 1.4826 if inl.sum() >= 3 else sigma_prior
            scale = max(mad, 0.25 * sigma_prior, 1e-12)
            psi_new = danish_weight(z / scale)
            changed = np.max(np.abs(psi_new - psi))
            psi = psi_new
            if moved < 1e-12 and changed < 1e-6 and it > 1:
                break
        elif moved < 1e-12:
            break
    B = tangent_basis(v)
    r, Jv = geo.residuals(v, scale_px, with_jacobian=True)
    W = w_base * psi
    J = Jv @ B
    N = (J * W[:, None]).T @ J
    inliers = psi > 0.05
    n_eff = int(round(psi.sum()))
    dof = n_eff - 2
    wsum = max(W[inliers].sum(), 1e-300)
    rms = float(np.sqrt(np.sum(W[inliers] * r[inliers] ** 2) / wsum))
    if dof >= MIN_DOF_POSTERIORI:
        sigma0 = float(np.sqrt(np.sum(W * r**2) / dof))
        source = "a-posteriori"
    else:
        # base weights are normalised to mean 1, so sigma_prior is the σ of a mean segment
        sigma0 = sigma_prior
        source = "a-priori"
    try:
        cov = sigma0**2 * np.linalg.inv(N)
    except np.linalg.LinAlgError:
        raise GeometryError("collinear_lines", "the lines do not fix a vanishing point")
    return VanishingPoint(
        v=v,
        T=T,
        cov_tangent=cov,
        residuals_px=r,
        weights=W,
        inliers=inliers,
        sigma0_px=sigma0,
        sigma_source=source,
        dof=max(dof, 0),
        rms_px=rms,
    )
