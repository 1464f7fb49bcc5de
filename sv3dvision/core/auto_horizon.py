"""The horizon of an automatic result (:class:`~sv3dvision.core.auto.AutoResult`): which
horizontal VPs it rests on, the line fitted to them given the vertical VP and the principal
point (:func:`~sv3dvision.core.atlanta.fit_horizon`), its edge heights' covariance, and the
frame check that compares it with the camera's horizon (``confidence``, the warnings
``frame_inconsistent`` and ``horizon_scatter``).

Pixels are undistorted, origin at the centre of the top-left pixel, v down; lines are
homogeneous ``(a, b, c)`` with ``(a, b)`` unit and ``b <= 0``. Pure numpy; no file I/O.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .atlanta import HorizontalDirection, fit_horizon, heights_agreement, horizon_scatter
from .calibration import assumed_pp_sigma
from .frames import unit
from .horizon import HorizonEdges, edge_values, horizon_edges, line_edge_heights
from .problems import GeometryError, Problems
from .propagation import numeric_jacobian
from .vanishing import VanishingPoint, pixel_from_conditioned

if TYPE_CHECKING:
    from .auto_result import AutoResult

# an extra horizontal direction is kept when its VP is within this many σ of the horizon of
# X and Y given Z (chosen on YUD's and ECD's half A among 2 and 3: 95.63 / 87.33 % against
# 95.63 / 87.25 %, a small margin; tests/benchmarks/bench_yud.py --half A --const ...)
EXTRA_ON_HORIZON_SIGMA = 2.0
# below this agreement of the camera's horizon and the fitted one, the frame is flagged
# (AutoResult.confidence; a significance level, 1 %, not fitted on data)
MIN_CONFIDENCE = 0.01
# Model errors of the horizon (deg), in its covariance only (not in the fit's weights: that
# moved ECD's half A horizon AUC from 87.52 to 87.50 %). A horizontal direction is level only
# to HORIZONTAL_ELEVATION_SIGMA_DEG (streets and pavements slope, courses of brick and rows of
# windows are level to the builder's care, a direction is fitted to several buildings' edges);
# the vertical one is plumb only to VERTICAL_SIGMA_DEG about any axis (it alone sets the
# horizon's slope). Chosen on ECD's half A among (0.25 .. 2) x (0.1 .. 1): the smallest pair
# whose 95 % ellipse holds the true horizon, with the truth's own σ added, on about 95 % of
# the photos (96 %; without them 73 %; 81 % against the truth as is, whose labelled VPs
# scatter 30 px about it; 19 % without them); checked on ECD's and YUD's halves B
# (tests/benchmarks/bench_ecd.py, bench_yud.py). On YUD's half A the ellipse then holds the
# truth on 100 % of the photos (65 % without): conservative on indoor Manhattan scenes.
HORIZONTAL_ELEVATION_SIGMA_DEG = 1.0
VERTICAL_SIGMA_DEG = 0.5


def extra_on_horizon(
    extra: list[HorizontalDirection], vps: dict[str, VanishingPoint], pp: np.ndarray
) -> list[HorizontalDirection]:
    """The extra directions whose VP lies on the horizon of X and Y given Z within
    :data:`EXTRA_ON_HORIZON_SIGMA` of its σ (VP and that horizon's): the others are not
    horizontal (sloping roofs, stairs, clutter; on YUD, Manhattan scenes, such spurious
    directions moved the fitted horizon by up to 4 % of the height)."""
    base = [vps[a] for a in ("X", "Y") if a in vps]
    if not extra or not base:
        return extra
    try:
        l, _ = fit_horizon(vps["Z"].h, pp, [v.h for v in base], [v.cov_h for v in base])
    except GeometryError:
        return extra
    # the base horizon's own variance along the normal, from its VPs (offset only)
    var_c = 1.0 / sum((v.h[2] ** 2) / max(float(l @ v.cov_h @ l), 1e-300) for v in base)
    keep = []
    for e in extra:
        h = unit(e.vp.h)
        var = float(l @ e.vp.cov_h @ l) + var_c * h[2] ** 2
        if abs(float(l @ h)) <= EXTRA_ON_HORIZON_SIGMA * np.sqrt(max(var, 1e-300)):
            keep.append(e)
    return keep


def horizontal_vps(res: AutoResult, extra: bool = True) -> list[VanishingPoint]:
    """The horizontal VPs of a result: X, Y (those found) and, with ``extra``, the Atlanta
    world's other directions."""
    out = [res.vps[a] for a in ("X", "Y") if a in res.vps]
    return out + ([e.vp for e in res.extra_vps] if extra else [])


def fit_principal_point(res: AutoResult) -> tuple[np.ndarray, np.ndarray] | None:
    """The principal point the horizon is fitted with, and its (2, 2) covariance: a known one
    (the calibration's, held exact) or the image centre with the σ the 2-VP calibration
    assumes. Not the 3-VP calibration's estimate: on YUD's and ECD's half A the centre gave
    95.73 / 87.52 % against 95.63 / 87.33 % (the orthocentre is the least certain part of a
    3-VP calibration; the fit needs only the direction from it to the vertical VP)."""
    cal = res.calibration
    if cal is not None and not np.any(np.asarray(cal.cov_intrinsics, float)[1:3, 1:3]):
        return np.array([cal.cx, cal.cy]), np.zeros((2, 2))  # given, or locked
    if cal is None and res.frame is None:
        return None
    s = assumed_pp_sigma(res.width, res.height)
    return np.array([(res.width - 1) / 2.0, (res.height - 1) / 2.0]), np.eye(2) * s * s


def fit_focal(res: AutoResult) -> float | None:
    """The focal length (px) that turns VPs into directions for the horizon's model error: the
    calibration's, else the joint frame's, else None."""
    if res.calibration is not None:
        return float(res.calibration.f)
    return float(res.frame.f) if res.frame is not None else None


def elevation_jacobians(
    res: AutoResult, vps: list[VanishingPoint], pp: np.ndarray
) -> list[np.ndarray]:
    """(3,) derivative of each horizontal VP's unit homogeneous ``h`` with respect to its
    direction's elevation (rad) towards the vertical, ``d -> d + e d_Z`` through the camera
    ``K(f, pp)`` (:func:`fit_focal`); zeros without a focal length or a vertical VP."""
    f = fit_focal(res)
    if f is None or "Z" not in res.vps or not np.isfinite(f) or f <= 0:
        return [np.zeros(3) for _ in vps]
    K = np.array([[f, 0.0, pp[0]], [0.0, f, pp[1]], [0.0, 0.0, 1.0]])
    Ki = np.linalg.inv(K)
    q = K @ unit(Ki @ res.vps["Z"].h)
    out = []
    for v in vps:
        h = unit(v.h)
        p = K @ unit(Ki @ h)
        g = unit(p)
        J = (q - (g @ q) * g) / np.linalg.norm(p)
        out.append(J if g @ h >= 0 else -J)
    return out


def lean_jacobians(res: AutoResult, pp: np.ndarray) -> np.ndarray:
    """(3, 2) derivative of the vertical VP's unit homogeneous ``h`` with respect to the lean
    (rad) of the vertical direction about two axes orthogonal to it, through ``K(f, pp)``
    (:func:`fit_focal`); zeros without a focal length or a vertical VP."""
    f = fit_focal(res)
    if f is None or "Z" not in res.vps or not np.isfinite(f) or f <= 0:
        return np.zeros((3, 2))
    K = np.array([[f, 0.0, pp[0]], [0.0, f, pp[1]], [0.0, 0.0, 1.0]])
    h = unit(res.vps["Z"].h)
    d = unit(np.linalg.inv(K) @ h)
    e1 = unit(np.cross(d, [0.0, 0.0, 1.0] if abs(d[2]) < 0.9 else [1.0, 0.0, 0.0]))
    e2 = np.cross(d, e1)
    p = K @ d
    g = unit(p)
    J = np.column_stack([(q - (g @ q) * g) / np.linalg.norm(p) for q in (K @ e1, K @ e2)])
    return J if g @ h >= 0 else -J


def horizontal_covs(res: AutoResult, vps: list[VanishingPoint], pp: np.ndarray) -> list[np.ndarray]:
    """(3, 3) covariances of the horizontal VPs' ``h`` with the elevation model error
    (:data:`HORIZONTAL_ELEVATION_SIGMA_DEG`) added."""
    s2 = np.radians(HORIZONTAL_ELEVATION_SIGMA_DEG) ** 2
    if not s2:
        return [v.cov_h for v in vps]
    return [v.cov_h + s2 * np.outer(J, J) for v, J in zip(vps, elevation_jacobians(res, vps, pp))]


def fitted_horizon(res: AutoResult, extra: bool = True) -> np.ndarray | None:
    """The horizon fitted to the horizontal VPs given the vertical one and the principal point
    (:func:`~sv3dvision.core.atlanta.fit_horizon`; px, (a, b) unit, b <= 0), or None without
    a vertical VP, a principal point or a horizontal VP that fixes its height."""
    hv = horizontal_vps(res, extra)
    pp = fit_principal_point(res)
    if "Z" not in res.vps or pp is None or not hv:
        return None
    try:
        covs = [v.cov_h for v in hv]
        return fit_horizon(res.vps["Z"].h, pp[0], [v.h for v in hv], covs)[0]
    except GeometryError:
        return None


def reported_horizon(res: AutoResult) -> np.ndarray | None:
    """The horizon (px, (a, b) unit, b <= 0): the line that best fits all the horizontal VPs
    (X, Y and the Atlanta world's others) given the vertical VP and the principal point,
    weighted by their covariances (:func:`fitted_horizon`).

    Chosen on YUD's and ECD's half A against the published truths (the line through the
    horizontal VPs): horizon AUC 95.7 / 87.5 % against 94.0 / 86.9 % for the joint Manhattan
    frame's ``K^-T d_Z``, whose height rests on f, i.e. on X and Y being orthogonal; checked
    on the halves B: 97.5 / 87.6 % against 96.9 / 87.4 % (tests/benchmarks/bench_yud.py,
    bench_ecd.py). Falls back to ``K^-T d_Z`` of
    the frame, of the calibration, or the line through the X and Y VPs when the fit has no
    vertical VP or no horizontal VP that fixes its height.
    """
    h = fitted_horizon(res)
    if h is not None:
        return h
    if res.frame is not None:
        fr = res.frame
        K = np.array([[fr.f, 0, fr.cx], [0, fr.f, fr.cy], [0, 0, 1.0]])
        h = np.linalg.inv(K).T @ fr.dirs[:, 2]
    elif res.calibration is not None:
        h = np.linalg.inv(res.calibration.K).T @ res.calibration.R[:, 2]
    elif "X" in res.vps and "Y" in res.vps:
        h = np.cross(res.vps["X"].h, res.vps["Y"].h)
    else:
        return None
    n = np.hypot(h[0], h[1])
    if n < 1e-300:
        return None
    h = np.asarray(h / n, float)
    return h if h[1] <= 0 else -h


def fitted_edges_cov(res: AutoResult) -> np.ndarray | None:
    """(2, 2) covariance of the fitted horizon's edge heights, first order, from the VP
    covariances (vertical and horizontal, as capped and widened by the pipeline) and the
    principal point's (the calibration's: estimated, assumed in 2-VP mode, 0 when given)."""
    hv = horizontal_vps(res)
    pp_cov = fit_principal_point(res)
    if "Z" not in res.vps or pp_cov is None or not hv:
        return None
    pp, cov_pp = pp_cov
    vz = res.vps["Z"]
    covs = [v.cov_h for v in hv]
    try:
        _, w = fit_horizon(vz.h, pp, [v.h for v in hv], covs)
    except GeometryError:
        return None
    vps = [vz] + hv
    # parameters: 2 tangent ones per VP, the elevation of each horizontal one, the lean of
    # the vertical (2), the pp (2)
    n_t, n_e = 2 * len(vps), len(hv)
    n = n_t + n_e + 4
    Je = elevation_jacobians(res, hv, pp)
    Jz = lean_jacobians(res, pp)

    def heights(x: np.ndarray) -> np.ndarray:
        hs = [
            pixel_from_conditioned(v.perturbed(x[2 * k : 2 * k + 2]), v.T)
            for k, v in enumerate(vps)
        ]
        hs[1:] = [unit(h) + x[n_t + k] * J for k, (h, J) in enumerate(zip(hs[1:], Je))]
        hs[0] = unit(hs[0]) + Jz @ x[n_t + n_e : n_t + n_e + 2]
        line, _ = fit_horizon(hs[0], pp + x[-2:], hs[1:], covs, weights=w)
        v = line_edge_heights(line, res.width)
        return np.full(2, np.nan) if v is None else v

    steps = np.r_[np.full(n - 2, 1e-7), 1e-3, 1e-3]
    # forward differences (n + 1 fits, not 2 n): the heights are smooth at these steps
    J = numeric_jacobian(heights, np.zeros(n), steps, central=False)
    S = np.zeros((n, n))
    for k, v in enumerate(vps):
        S[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = v.cov_tangent
    S[n_t : n_t + n_e, n_t : n_t + n_e] = (
        np.eye(n_e) * np.radians(HORIZONTAL_ELEVATION_SIGMA_DEG) ** 2
    )
    S[n_t + n_e : n_t + n_e + 2, n_t + n_e : n_t + n_e + 2] = (
        np.eye(2) * np.radians(VERTICAL_SIGMA_DEG) ** 2
    )
    S[-2:, -2:] = cov_pp if np.all(np.isfinite(cov_pp)) else 0.0
    C = J @ S @ J.T
    return C if np.all(np.isfinite(C)) else None


def frame_check(res: AutoResult, probs: Problems) -> None:
    """``res.confidence``, ``res.horizon_widen`` and the warnings ``frame_inconsistent`` and
    ``horizon_scatter`` (AutoResult docstring).

    The sum of the two covariances ignores that both horizons share VPs (positively
    correlated errors make the difference's true variance smaller): the test errs towards
    not flagging."""
    cal = res.calibration
    if cal is None or cal.horizon_values is None or cal.cov_horizon is None or res.horizon is None:
        return
    v_cam = np.asarray(cal.horizon_values, float)[:2]
    v_fit = line_edge_heights(res.horizon, res.width)
    c_fit = fitted_edges_cov(res)
    if v_fit is None or c_fit is None or not np.all(np.isfinite(v_cam)):
        return
    d = v_fit - v_cam
    try:
        c_cam = np.asarray(cal.cov_horizon, float)[:2, :2]
        m2, p_frame = heights_agreement(v_fit, c_fit, v_cam, c_cam)
    except np.linalg.LinAlgError:
        return
    if not np.isfinite(m2):
        return
    # the horizontal VPs' scatter about the fitted line (it has one free parameter given
    # the vertical): a VP off it (a sloping road's markings, a wrong direction) shows here
    # even when the camera's horizon agrees
    hv = horizontal_vps(res)
    pp = fit_principal_point(res)
    covs = [v.cov_h for v in hv] if pp is None else horizontal_covs(res, hv, pp[0])
    z2, dof, p_fit = horizon_scatter(res.horizon, [v.h for v in hv], covs)
    res.confidence = min(p_frame, p_fit)
    res.horizon_widen = max(1.0, m2 / 2.0, z2.sum() / dof if dof > 0 else 1.0)
    if p_fit < MIN_CONFIDENCE:
        worst = int(np.argmax(z2))
        names = [a for a in ("X", "Y") if a in res.vps] + [
            f"H{k + 1}" for k in range(len(res.extra_vps))
        ]
        name = names[worst]
        probs.warn(
            "horizon_scatter",
            f"the horizontal vanishing points do not lie on one horizon within their σ "
            f"(confidence {p_fit:.2g}; the furthest, {name}, is {np.sqrt(z2[worst]):.0f} σ "
            f"off): some lines taken as horizontal are not (a sloping road or roof, a "
            f"wrong direction); the horizon's interval has been widened to cover the "
            f"scatter",
        )
    if p_frame < MIN_CONFIDENCE:
        probs.warn(
            "frame_inconsistent",
            f"the camera's horizon (from its focal length, which assumes X and Y are "
            f"orthogonal) and the line through the horizontal vanishing points given the "
            f"vertical disagree by {np.max(np.abs(d)):.0f} px at the photo's edges "
            f"(confidence {res.confidence:.2g}): the streets or walls taken as X and Y may "
            f"not be at right angles, or a direction is wrong; the focal length and the "
            f"camera angles rest on that assumption, and the horizon's interval has been "
            f"widened to cover the disagreement",
        )


def result_horizon_edges(res: AutoResult) -> HorizonEdges:
    """Heights of ``res.horizon`` at u = 0 and u = W - 1 with their covariance.

    The heights are those of the reported horizon (the joint frame's, or its fallbacks in
    :func:`_horizon`). Their covariance is the one the calibration propagated from the VP
    covariances (``Calibration.cov_horizon``: the same Jacobian as σ f, tilt and swing, so
    the horizon and the camera angles tell one story). Why this source:

    * the frame's own ``cov_intrinsics`` is the formal covariance of the joint fit, which
      treats the hundreds of extracted segments as independent (on YUD such σ were ~10x too
      small, see :mod:`.auto_uncertainty`) and has no rotation part;
    * the VP covariances are capped at the independent evidence and widened to cover the
      frame / own-fit disagreement (:func:`_consistent_vp`);
    * the frame's horizon is the line through its X and Y VPs, but those are tied to Z and
      K by orthogonality; the line through the X and Y VPs alone, with their covariances,
      leaves that out, and its σ were far too small on YUD (median 2.3 px against 6.1 px
      here; 22 % against 58 % of true heights inside the 95 % intervals, same coverage as
      this one on the synthetic scenes; ``tests/benchmarks/bench_uncertainty.py``).
    In 2-VP mode the covariance holds the σ of the assumed principal point (1.5 % of the
    side): on level cameras, whose horizon passes through the two VPs whatever K, it is
    conservative (synthetic room_2vp_*: σ 14-23 px, errors below 1 px). The σ of k1, k2 is
    not included (the segments are undistorted with the estimate, as for σ f). Without a
    calibration there is no covariance (reason given).
    """
    W, H = res.width, res.height
    cal = res.calibration
    no_cal = (
        "the camera could not be calibrated from the vanishing points, so no covariance is known"
    )
    if res.horizon is None:
        return horizon_edges(None, None, W, H, "the horizon is unknown (too few directions found)")
    values: np.ndarray | None
    if res.frame is not None:
        fr = res.frame
        values = edge_values(fr.f, fr.cx, fr.cy, fr.dirs, W)
    elif cal is not None:
        values = cal.horizon_values
    else:  # the line through the X and Y VPs: heights only
        v = line_edge_heights(res.horizon, W)  # None: vertical (d_y = 0 for horizon_edges)
        values = np.array([np.nan, np.nan, 0.0]) if v is None else np.r_[v, 1.0]
    if cal is None:
        return horizon_edges(values, None, W, H, no_cal)
    cov = cal.cov_horizon
    v_fit = line_edge_heights(res.horizon, W)
    c_fit = fitted_edges_cov(res) if v_fit is not None else None
    if c_fit is not None and cov is not None and values is not None:
        # the fitted horizon's heights and covariance; d_y (the check that the horizon is
        # not vertical or at infinity within its σ) stays the calibration's
        values = np.r_[v_fit, values[2]]
        cov = np.array(cov, float)
        # widened to cover a disagreement with the camera's horizon (frame_check)
        cov[:2, :2], cov[:2, 2], cov[2, :2] = c_fit * res.horizon_widen, 0.0, 0.0
    return horizon_edges(values, cov, W, H)
