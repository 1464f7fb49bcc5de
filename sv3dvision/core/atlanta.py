"""Atlanta world: the vertical and *every* well-supported horizontal direction, and the
horizon that best fits all the horizontal vanishing points given the vertical.

Streets that meet at other angles than 90 deg have several horizontal vanishing points (VPs)
besides the Manhattan pair X, Y; all of them lie on the horizon, the image of the plane
orthogonal to the vertical. Inputs are *undistorted* segments ``(N, 4)`` in pixels and a
:class:`~sv3dvision.core.clustering.ManhattanFrame` (its K and vertical direction Z).

1. Extra directions (:func:`find_horizontal_directions`): each segment the frame leaves as an
   outlier fixes the one horizontal direction whose VP lies on its line, ``d = n x d_Z``
   (``n`` the calibrated normal ``K^T l``), i.e. an angle θ on the horizontal plane (mod 180
   deg, 0 at X). Length-weighted votes in 1-deg bins, smoothed over ±1 bin; each peak far
   enough from X, Y and the peaks taken before gives the inliers of the VP ``K d(θ)`` (the
   adaptive threshold of :mod:`.clustering`); a direction is kept when enough segments
   support it, and its VP is then refitted on them *without* the horizontal constraint
   (:func:`~sv3dvision.core.vanishing.vanishing_point_from_segments`), so that its covariance
   is its own evidence.
2. Horizon (:func:`fit_horizon`): with square pixels the horizon ``K^-T K^-1 v_Z`` is
   orthogonal to the image line from the principal point to the vertical VP ``v_Z``, whatever
   f; so given the vertical the horizon has one free parameter, its offset ``c`` along that
   normal. ``c`` minimises ``sum_i (l . h_i)^2 / (l^T C_i l)`` over the horizontal VPs ``h_i``
   (unit homogeneous, covariance ``C_i``), iteratively reweighted (Huber, 2 σ) so that one
   VP off the horizon does not drag it. A VP at infinity along the horizon adds nothing to
   ``c`` (its ``l . h`` does not depend on ``c``), as it should.

Pure numpy; no file I/O.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.special import gammaincc

from .clustering import ManhattanFrame, angle_thresholds, vp_angle_errors
from .frames import conditioning_matrix, intrinsic_matrix, unit
from .problems import GeometryError
from .propagation import numeric_jacobian
from .report_dict import vp_as_dict
from .vanishing import VanishingPoint, condition_segments, vanishing_point_from_segments

# an extra direction must lie at least this far (deg, on the horizontal plane) from X, Y and
# every direction kept before: closer peaks are the same street edges seen with noise
MIN_SEPARATION_DEG = 6.0
# a segment within this angle (deg) of the direction to the vertical VP votes for no
# horizontal direction (a vertical edge's line meets the horizon anywhere)
VERTICAL_EXCLUSION_DEG = 3.0
# support of an extra direction: at least this many inlier segments, of which at least two
# are support-long (AutoParams.support_length_px) ...
MIN_SEGMENTS = 5
# ... and their total length at least this fraction of the weaker Manhattan direction's
# (the constants of this module are set a priori; only 0.3 was also tried here, on YUD's and
# ECD's half A: horizon AUC 95.58 / 87.19 % against 95.63 / 87.33 %)
MIN_LENGTH_FRACTION = 0.15
# at most this many extra directions
MAX_EXTRA = 4
# Huber threshold (in σ of a VP's distance from the line) of the horizon's reweighting
HUBER_K = 2.0


@dataclass
class HorizontalDirection:
    """A horizontal direction besides X and Y (an Atlanta world's other streets).

    vp : its vanishing point, fitted on its own segments (undistorted px, with covariance).
    segments : (M,) indices of its inlier segments in the segment array given.
    angle_deg : its angle on the horizontal plane from X towards Y (0..180, through the
        frame's K), sigma_angle_deg : the σ of that angle from the VP's covariance.
    length_px : total length of its segments.
    """

    vp: VanishingPoint
    segments: np.ndarray
    angle_deg: float
    sigma_angle_deg: float
    length_px: float

    def as_dict(self) -> dict[str, Any]:
        """The JSON form (``extra_horizontal_vps`` of ``analyze``): the VP's keys of
        ``vanishing_points`` plus ``angle_deg``, ``angle_deg_sigma``, ``length_px`` and
        ``segments`` (indices into ``segments``)."""
        return {
            **vp_as_dict(self.vp),
            "angle_deg": self.angle_deg,
            "angle_deg_sigma": self.sigma_angle_deg,
            "length_px": self.length_px,
            "segments": [int(i) for i in self.segments],
        }


def _plane_basis(frame: ManhattanFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(d_Z, e1, e2): the vertical and an orthonormal basis of the horizontal plane, e1 along
    X made orthogonal to Z, e2 = d_Z x e1 (camera frame)."""
    dz = unit(frame.dirs[:, 2])
    e1 = unit(frame.dirs[:, 0] - (frame.dirs[:, 0] @ dz) * dz)
    return dz, e1, np.cross(dz, e1)


def plane_angle_deg(d: np.ndarray, frame: ManhattanFrame) -> float:
    """Angle (deg, 0..180) of camera-frame direction ``d`` on the horizontal plane from X."""
    _, e1, e2 = _plane_basis(frame)
    return float(np.degrees(np.arctan2(d @ e2, d @ e1)) % 180.0)


def _angle_sigma(vp: VanishingPoint, frame: ManhattanFrame) -> float:
    K = intrinsic_matrix(frame.f, frame.cx, frame.cy)
    Ki = np.linalg.inv(K)

    def ang(t: np.ndarray) -> float:
        h = np.linalg.inv(vp.T) @ vp.perturbed(t)
        return float(np.radians(plane_angle_deg(unit(Ki @ h), frame)))

    a0 = ang(np.zeros(2))
    J = numeric_jacobian(
        lambda t: np.array([(ang(t) - a0 + np.pi / 2) % np.pi - np.pi / 2]), np.zeros(2), 1e-7
    )
    return float(np.degrees(np.sqrt(max(float((J @ vp.cov_tangent @ J.T)[0, 0]), 0.0))))


# a function applied to each fitted VP (the pipeline's independence cap)
_Cap = Callable[[VanishingPoint], VanishingPoint]


def _circ_dist(a: np.ndarray | float, b: np.ndarray | float) -> np.ndarray:
    return np.abs((np.asarray(a) - b + 90.0) % 180.0 - 90.0)


def find_horizontal_directions(
    segments: np.ndarray,
    width: int,
    height: int,
    frame: ManhattanFrame,
    labels: np.ndarray,
    *,
    sigma_px: float,
    min_angle_deg: float,
    support_length_px: float,
    independent_cap: _Cap | None = None,
) -> list[HorizontalDirection]:
    """The horizontal directions besides X and Y that the outlier segments support.

    segments : (N, 4) undistorted px; labels : (N,) the frame's labels (0, 1, 2, -1 outlier).
    sigma_px, min_angle_deg : the inlier threshold of :func:`~.clustering.angle_thresholds`.
    support_length_px : see :data:`MIN_SEGMENTS`. independent_cap : optional function applied
    to each fitted VP (the pipeline caps its independent evidence, :mod:`.auto_uncertainty`).
    Returns them strongest first (at most :data:`MAX_EXTRA`). Never raises for geometry.
    """
    segs = np.asarray(segments, float).reshape(-1, 4)
    labels = np.asarray(labels)
    if len(segs) == 0 or frame is None:
        return []
    K = intrinsic_matrix(frame.f, frame.cx, frame.cy)
    dz, e1, e2 = _plane_basis(frame)
    L = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    thr = angle_thresholds(L, sigma_px, min_angle_deg)
    T = conditioning_matrix(width, height)
    sc = condition_segments(segs, T)
    mids = 0.5 * (sc[:, :2] + sc[:, 2:])
    tdir = sc[:, 2:] - sc[:, :2]
    tdir = tdir / np.maximum(np.linalg.norm(tdir, axis=1), 1e-300)[:, None]
    Kc = T @ K

    def errors(
        d: np.ndarray,
    ) -> np.ndarray:  # sine of the angle between each segment and the direction to K d
        e: np.ndarray = vp_angle_errors((Kc @ d)[:, None], mids, tdir)[0]
        return e

    manh_len = [float(L[labels == i].sum()) for i in (0, 1)]
    min_len = MIN_LENGTH_FRACTION * max(min(manh_len), 1e-9)
    free = (labels < 0) & (errors(dz) > np.sin(np.radians(VERTICAL_EXCLUSION_DEG)))
    p1 = np.column_stack([segs[:, :2], np.ones(len(segs))])
    p2 = np.column_stack([segs[:, 2:], np.ones(len(segs))])
    n = unit(np.cross(p1, p2) @ K)  # calibrated normals K^T l, one per row
    d = np.cross(n, dz)
    s = np.linalg.norm(d, axis=1)
    theta = np.degrees(np.arctan2(d @ e2, d @ e1)) % 180.0
    taken = [0.0, plane_angle_deg(frame.dirs[:, 1], frame)]
    out: list[HorizontalDirection] = []
    for _ in range(MAX_EXTRA):
        w = np.where(free, L * s, 0.0)
        hist = np.bincount(np.minimum(theta.astype(int), 179), w, 180)
        sm = hist + np.roll(hist, 1) + np.roll(hist, -1)
        gap = _circ_dist(np.arange(180) + 0.5, np.array(taken)[:, None]).min(axis=0)
        far = gap >= MIN_SEPARATION_DEG
        sm = np.where(far, sm, 0.0)
        if not sm.max() > 0:
            break
        pk = int(np.argmax(sm))
        near = free & (_circ_dist(theta, pk + 0.5) <= 1.5)
        z = np.sum(w[near] * np.exp(2j * np.radians(theta[near])))  # mean of an axis, mod 180
        th = float(np.degrees(np.angle(z)) / 2.0) % 180.0
        dh = np.cos(np.radians(th)) * e1 + np.sin(np.radians(th)) * e2
        inl = free & (errors(dh) < np.sin(thr))
        taken.append(th)  # tried: never proposed again, kept or not
        if (
            inl.sum() < MIN_SEGMENTS
            or np.sum(inl & (L >= support_length_px)) < 2
            or L[inl].sum() < min_len
        ):
            continue
        idx = np.flatnonzero(inl)
        try:
            start = unit(Kc @ dh)
            vp = vanishing_point_from_segments(
                segs[idx],
                width,
                height,
                weighting="length",
                robust=True,
                sigma_px=sigma_px,
                start=start,
            )
        except GeometryError:
            continue
        if independent_cap is not None:
            vp = independent_cap(vp)
        d_fit = unit(np.linalg.solve(K, vp.h))
        ang = plane_angle_deg(d_fit, frame)
        if _circ_dist(ang, np.array(taken[:-1])).min() < MIN_SEPARATION_DEG:
            continue  # the free fit slid onto a direction already taken
        free &= ~inl
        out.append(
            HorizontalDirection(
                vp=vp,
                segments=idx,
                angle_deg=ang,
                sigma_angle_deg=_angle_sigma(vp, frame),
                length_px=float(L[idx].sum()),
            )
        )
    return out


def _vertical_normal(vz_h: np.ndarray, pp: np.ndarray) -> np.ndarray:
    """Unit (a, b) of the horizon given the vertical VP (homogeneous) and the principal point:
    along ``v_Z - pp`` (``K^-T K^-1 v_Z`` with square pixels), pointing so that b <= 0."""
    nv = np.array([vz_h[0] - pp[0] * vz_h[2], vz_h[1] - pp[1] * vz_h[2]])
    nv = unit(nv)
    return nv if nv[1] <= 0 else -nv


def fit_horizon(
    vz_h: np.ndarray,
    pp: np.ndarray,
    vps_h: list[np.ndarray],
    covs_h: list[np.ndarray],
    *,
    robust: bool = True,
    weights: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The horizon ``(a, b, c)`` (px, (a, b) unit, b <= 0) that best fits the horizontal VPs
    ``vps_h`` (unit homogeneous (3,) each, covariance ``covs_h`` (3, 3)) given the vertical VP
    ``vz_h`` and the principal point ``pp``, and the final weights of the VPs (0..1, Huber).

    Module docstring, step 2. ``weights``: fixed robust weights (e.g. those of an earlier fit,
    to differentiate the fit without its reweighting jumping). Raises GeometryError when the
    VPs do not fix the offset (all at infinity along the horizon).
    """
    nrm = _vertical_normal(np.asarray(vz_h, float), np.asarray(pp, float))
    H = np.array([unit(np.asarray(h, float)) for h in vps_h])
    C = np.array(covs_h, float)
    a = H[:, :2] @ nrm  # l . h = a_i + c h3_i
    b = H[:, 2]
    if not np.any(np.abs(b) > 1e-12):
        raise GeometryError(
            "horizon_undetermined",
            "every horizontal vanishing point is at "
            "infinity along the horizon: its height is not fixed",
        )
    # first guess: unweighted fit of the finite ones
    c = -float(a @ b / (b @ b))
    hub = np.ones(len(H)) if weights is None else np.asarray(weights, float)
    robust = robust and weights is None
    for _ in range(10):
        l = np.r_[nrm, c]
        var = np.maximum(np.einsum("i,nij,j->n", l, C, l), 1e-300)
        w = hub / var
        if not np.sum(w * b * b) > 0:
            break
        c_new = -float(np.sum(w * a * b) / np.sum(w * b * b))
        z = np.abs(a + c_new * b) / np.sqrt(var)
        hub = np.where(z <= HUBER_K, 1.0, HUBER_K / np.maximum(z, 1e-300)) if robust else hub
        done = abs(c_new - c) < 1e-9 * max(1.0, abs(c))
        c = c_new
        if done:
            break
    return np.r_[nrm, c], hub


def chi2_sf(x: float, dof: int) -> float:
    """P(chi-square with ``dof`` degrees of freedom > x)."""
    return float(gammaincc(0.5 * dof, 0.5 * x)) if dof > 0 else 1.0


def horizon_scatter(
    line: np.ndarray, vps_h: list[np.ndarray], covs_h: list[np.ndarray]
) -> tuple[np.ndarray, int, float]:
    """How well horizontal VPs lie on a horizon fitted to them given the vertical (one free
    parameter): ``(z2, dof, p)``, the squared normalised distance of each VP from ``line``,
    ``n - 1`` and the chi-square probability of their sum (1.0 with a single VP)."""
    l = np.asarray(line, float)
    z2 = np.array(
        [
            float(l @ unit(np.asarray(h, float))) ** 2 / max(float(l @ C @ l), 1e-300)
            for h, C in zip(vps_h, covs_h)
        ]
    )
    dof = len(z2) - 1
    return z2, dof, chi2_sf(float(z2.sum()), dof)


def heights_agreement(
    v1: np.ndarray, c1: np.ndarray, v2: np.ndarray, c2: np.ndarray
) -> tuple[float, float]:
    """``(m2, p)``: squared Mahalanobis distance of two horizons' edge heights (2,) under the
    sum of their (2, 2) covariances, and its chi-square (2 dof) probability."""
    d = np.asarray(v1, float) - np.asarray(v2, float)
    m2 = float(d @ np.linalg.solve(np.asarray(c1, float) + np.asarray(c2, float), d))
    return m2, chi2_sf(m2, 2)
