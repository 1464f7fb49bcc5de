"""The horizon's heights at the photo's left and right edges, with their covariance.

Convention (stated once here)
-----------------------------
The horizon is the image of the horizontal planes' line at infinity, ``l = K^-T d`` with
``d`` the camera-frame direction of world +Z (column 2 of the world-to-camera R, see
:mod:`sv3dvision.core`). Its uncertainty is given as the heights ``v_L, v_R`` where it crosses
the columns ``u = 0`` and ``u = W - 1`` -- the centres of the first and last pixel columns:
undistorted pixels, origin at the centre of the top-left pixel, v down -- and their 2 x 2
covariance (px^2). Two heights hold both things the horizon tells: where it is (the camera's
tilt) and how it slopes (the roll); a height at any column u between them is the linear
interpolation ``v(u) = (1 - t) v_L + t v_R``, ``t = u / (W - 1)``, and so is its variance
``[1 - t, t] C [1 - t, t]^T`` -- exactly, the horizon being a straight line.

From a camera, ``d = (d_x, d_y, d_z)``: the horizon holds ``d_x (u - cx) + d_y (v - cy) +
f d_z = 0``, so ``v(u) = cy - (d_x (u - cx) + f d_z) / d_y``. The heights are ratios with the
denominator ``d_y``, the cosine of the angle between world up and the image's vertical axis:
it vanishes when the horizon is vertical (camera rolled by 90 deg) or at infinity (camera
looking straight up or down). The solvers propagate ``(v_L, v_R, d_y)`` together
(:func:`edge_values`), and the first-order σ of the heights is given only while ``d_y`` is
known to better than :data:`MAX_RELATIVE_SIGMA_DY` of itself: closer to that singularity
the heights are not normally distributed (a ratio near a pole) and a σ would mislead.

Pure numpy; nothing here raises for degenerate geometry: what cannot be given is None with a
reason (:class:`HorizonEdges`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .statistics import Z95

# the first-order σ of the heights needs σ(d_y) below this fraction of |d_y|: then the ratio's
# 95 % interval differs from the linear one by at most ~4 % of its width (1 / (1 +- 1.96 x 0.1))
MAX_RELATIVE_SIGMA_DY = 0.1
# |d_y| below this: the horizon is vertical or at infinity (angle ~ 6e-5 deg)
MIN_DY = 1e-6
# number of values :func:`edge_values` returns (v_L, v_R, d_y)
N_EDGE_VALUES = 3


def edge_columns(width: int) -> tuple[float, float]:
    """The columns ``u`` of the two edge heights: 0 and ``W - 1`` (pixel centres)."""
    return 0.0, float(width - 1)


def edge_values(f: float, cx: float, cy: float, R: np.ndarray, width: int) -> np.ndarray:
    """``(v_L, v_R, d_y)``: the horizon's heights at ``u = 0`` and ``u = W - 1`` (undistorted
    px) and the denominator ``d_y = R[1, 2]`` (module docstring), for the solvers to propagate.

    The heights are ``nan`` when ``|d_y| < MIN_DY`` (vertical horizon or at infinity); never
    raises. Plain floats: this runs in every column of the solvers' Jacobians.
    """
    dx, dy, dz = float(R[0, 2]), float(R[1, 2]), float(R[2, 2])
    if not abs(dy) >= MIN_DY:
        return np.array([math.nan, math.nan, dy])
    u0, u1 = edge_columns(width)
    return np.array([cy - (dx * (u0 - cx) + f * dz) / dy, cy - (dx * (u1 - cx) + f * dz) / dy, dy])


def line_edge_heights(line: np.ndarray, width: int) -> np.ndarray | None:
    """Heights ``(v_L, v_R)`` of a homogeneous line ``a u + b v + c = 0`` at the edge
    columns, or None when it is (nearly) vertical (``|b| < MIN_DY |(a, b)|``)."""
    a, b, c = (float(x) for x in line)
    n = math.hypot(a, b)
    if not (n > 0 and abs(b) >= MIN_DY * n):
        return None
    return np.array([-(a * u + c) / b for u in edge_columns(width)])


@dataclass
class HorizonEdges:
    """The horizon's heights at the left and right edges of the photo, with uncertainty.

    u : (2,) the columns, ``(0, W - 1)``. v : (2,) heights (undistorted px, v down) or None
    when the horizon does not cross those columns at a defined height. cov : (2, 2)
    covariance of ``v`` (px^2) or None when it is unknown or not meaningful. reason : why
    ``v`` or ``cov`` is None (plain words), else None. position : "crosses the image",
    "above the image", "below the image" (of the undistorted image, rows -0.5 .. H - 0.5)
    or None without heights.
    """

    u: tuple[float, float]
    v: np.ndarray | None = None
    cov: np.ndarray | None = None
    reason: str | None = None
    position: str | None = None

    @property
    def sigma(self) -> np.ndarray | None:
        """(2,) standard deviations of the heights (px), or None."""
        if self.cov is None:
            return None
        return np.asarray(np.sqrt(np.clip(np.diag(self.cov), 0.0, None)), float)

    @property
    def ci95(self) -> np.ndarray | None:
        """(2, 2) rows ``[low, high]`` of each height's 95 % interval (v ± 1.96 σ), or None."""
        s = self.sigma
        if s is None or self.v is None:
            return None
        return np.column_stack([self.v - Z95 * s, self.v + Z95 * s])

    def band(self, u: np.ndarray, z: float = Z95) -> tuple[np.ndarray, np.ndarray] | None:
        """``(v(u), z σ(u))`` along columns ``u`` (the straight line and its pointwise band
        half-width, exact by linearity; module docstring), or None without v and cov."""
        if self.v is None or self.cov is None:
            return None
        u0, u1 = self.u
        t = (np.asarray(u, float) - u0) / (u1 - u0)
        w = np.stack([1.0 - t, t], axis=-1)
        var = np.einsum("...i,ij,...j->...", w, self.cov, w)
        return w @ self.v, z * np.sqrt(np.clip(var, 0.0, None))

    def as_dict(self) -> dict[str, Any]:
        """The JSON form (``horizon_edges_px`` of ``measure`` and ``analyze``)."""
        ci = self.ci95
        return {
            "u": list(self.u),
            "v": None if self.v is None else list(self.v),
            "cov": self.cov,
            "sigma": self.sigma,
            "ci95": ci,
            "position": self.position,
            "reason": self.reason,
            "pixels": "undistorted, origin at the centre of the top-left pixel, v down",
        }


def horizon_edges(
    values: np.ndarray | None,
    cov: np.ndarray | None,
    width: int,
    height: int,
    no_cov_reason: str | None = None,
) -> HorizonEdges:
    """:class:`HorizonEdges` from ``(v_L, v_R, d_y)`` (:func:`edge_values`) and their (3, 3)
    covariance (None when unknown: ``no_cov_reason`` says why).

    The σ is dropped, with a reason, when the covariance is not finite or when the horizon
    could be vertical or at infinity within its uncertainty (``σ(d_y) > MAX_RELATIVE_SIGMA_DY
    |d_y|``). Never raises.
    """
    u = edge_columns(width)
    if values is None:
        return HorizonEdges(u, reason=no_cov_reason or "the horizon is unknown")
    values = np.asarray(values, float)
    v, dy = values[:2], float(values[2])
    if not (np.all(np.isfinite(v)) and abs(dy) >= MIN_DY):
        return HorizonEdges(
            u,
            reason="the horizon is (nearly) vertical in the photo or at infinity (the camera "
            "is rolled by about 90 degrees or looks straight up or down): it does not "
            "cross the left and right edges at a defined height",
        )
    lo, hi = float(np.min(v)), float(np.max(v))
    position = (
        "above the image"
        if hi < -0.5
        else "below the image"
        if lo > height - 0.5
        else "crosses the image"
    )
    out = HorizonEdges(u, v=v.copy(), position=position)
    if cov is None:
        out.reason = no_cov_reason or "no covariance is known"
        return out
    cov = np.asarray(cov, float)
    if not np.all(np.isfinite(cov)):
        out.reason = "the propagated covariance is not finite"
        return out
    s_dy = math.sqrt(max(float(cov[2, 2]), 0.0))
    if s_dy > MAX_RELATIVE_SIGMA_DY * abs(dy):
        out.reason = (
            f"within its uncertainty the horizon could be vertical in the photo or at infinity "
            f"(σ of the cosine between the image's vertical and the scene's is {100 * s_dy / abs(dy):.0f} % "
            f"of its value): a first-order σ of its heights would mislead"
        )
        return out
    c = cov[:2, :2]
    out.cov = 0.5 * (c + c.T)
    return out
