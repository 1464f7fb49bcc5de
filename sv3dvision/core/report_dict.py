"""The Solution as plain JSON-ready data (the fixed keys of ``sv3dvision measure``).

Only finite numbers leave this module: anything unknown or non-finite becomes None.
"""

from __future__ import annotations

import math

import numpy as np

from .propagation import sigmas


def finite(x):
    """JSON-ready copy of ``x``: numpy types -> Python, NaN/inf -> None, dict keys -> str.

    Raises TypeError for anything JSON cannot hold (the one implementation; io writes
    files with it too)."""
    if x is None or isinstance(x, str):
        return x
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.ndarray):
        return finite(x.tolist())
    if isinstance(x, dict):
        return {str(k): finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [finite(v) for v in x]
    raise TypeError(f"cannot write {type(x).__name__} as JSON")


def vp_as_dict(vp) -> dict:
    """One vanishing point as `measure` and `analyze` print it. ``independent_segments``: the
    number of independent segments its covariance is capped at (extracted lines, see
    :mod:`.auto_uncertainty`), null for the formal covariance of independent lines."""
    return {
        "h": vp.h,
        "xy": vp.xy,
        "cov": vp.cov_h,
        "cov_xy": vp.cov_xy,
        "n_lines": int(len(vp.residuals_px)),
        "n_inliers": int(np.sum(vp.inliers)),
        "residuals_px": vp.residuals_px,
        "rms_px": vp.rms_px,
        "sigma0_px": vp.sigma0_px,
        "sigma_source": vp.sigma_source,
        "independent_segments": vp.n_independent,
    }


def horizon_edges_as_dict(edges) -> dict | None:
    """``horizon_edges_px`` of the camera, as `measure` and `analyze` print it: the horizon's
    heights ``v`` at the columns ``u = [0, W - 1]`` (undistorted px, origin at the centre of the
    top-left pixel, v down), their covariance ``cov`` (px^2), ``sigma``, 95 % intervals
    ``ci95`` (one [low, high] per edge), ``position`` relative to the image and ``reason``
    when v or cov is null (:class:`~sv3dvision.core.horizon.HorizonEdges`)."""
    return None if edges is None else edges.as_dict()


def k_sigmas(k_sigma, k2: float) -> dict:
    """``k1_sigma``, ``k2_sigma`` of the camera dict: the σ of estimated k1, k2, null when a
    value is exact (typed, or no distortion) or, for k2, held at 0 beside an estimated k1."""
    if not k_sigma:
        return {"k1_sigma": None, "k2_sigma": None}
    s1, s2 = (float(x) for x in k_sigma)
    return {
        "k1_sigma": s1,
        "k2_sigma": None if (s2 == 0.0 and k2 == 0.0) or not np.isfinite(s2) else s2,
    }


def solution_as_dict(sol) -> dict:
    out: dict = {"ok": sol.ok, "image_size": [sol.width, sol.height]}
    cam = sol.camera
    if cam is not None:
        si = sigmas(cam.cov_intrinsics)
        sa = sigmas(cam.cov_angles)
        out["camera"] = {
            "focal_px": cam.f,
            "focal_px_sigma": si[0],
            "principal_point": [cam.cx, cam.cy],
            "principal_point_sigma": [si[1], si[2]],
            "k1": cam.k1,
            "k2": cam.k2,
            **k_sigmas(cam.k_sigma, cam.k2),
            "R": cam.R,
            "axis_deg": cam.angles[0],
            "tilt_deg": cam.angles[1],
            "swing_deg": cam.angles[2],
            "axis_deg_sigma": sa[0],
            "tilt_deg_sigma": sa[1],
            "swing_deg_sigma": sa[2],
            "center": cam.C,
            "center_sigma": None if cam.cov_C is None else sigmas(cam.cov_C),
            "center_cov": cam.cov_C,
            "calibration_mode": cam.mode,
            "K": cam.K,
            "cov_intrinsics": cam.cov_intrinsics,
            "horizon_edges_px": horizon_edges_as_dict(cam.horizon_edges),
        }
        out["horizon"] = cam.horizon
    else:
        out["camera"] = None
        out["horizon"] = None
    out["vanishing_points"] = {a: vp_as_dict(vp) for a, vp in sol.vanishing_points.items()}
    out["points"] = {
        pid: {
            "xyz": p.xyz,
            "sigma": None if p.cov is None else sigmas(p.cov),
            "cov": p.cov,
            "undistorted_xy": p.undistorted_xy,
        }
        for pid, p in sol.points.items()
    }
    out["measurements"] = [
        {
            "id": m.id,
            "kind": m.kind,
            "points": m.points,
            "value": m.value,
            "sigma": m.sigma,
            "ci95": None if m.ci95 is None else list(m.ci95),
            "unit": m.unit,
        }
        for m in sol.measurements
    ]
    adj = sol.adjustment
    out["adjustment"] = (
        None if adj is None else {"residuals": adj.residuals, "sigma0": adj.sigma0, "dof": adj.dof}
    )
    out["problems"] = [p.as_dict() for p in sol.problems]
    return finite(out)
