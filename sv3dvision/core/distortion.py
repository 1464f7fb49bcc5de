"""Radial distortion (OpenCV k1, k2) from straight scene edges (plumb-line + vanishing points).

Evidence: the sub-pixel edge points of segments already assigned to a direction, in
*distorted* pixels. For a trial ``(k1, k2)`` the points are undistorted with the current
camera ``(f, cx, cy)`` (:func:`~sv3dvision.core.frames.undistort_pixels`); then

* each segment's points should be collinear (the plumb-line condition: a straight edge is
  straight once undistorted), and
* the lines of one direction should meet in one vanishing point.

Both are measured by a single residual: the distance (px) of every edge point to the line
through its segment's centroid and the direction's VP, the VP itself re-fitted (linear
least squares on the segments' lines) for each trial — a variable-projection problem in one
or two unknowns, solved robustly (soft-L1, 1 px) by Newton steps (:func:`_robust_newton`).
σ of k1, k2 comes from the Jacobian and the a-posteriori residual σ.

The estimate is *applied* only when the data support it: at least ``min_lines`` segments in
at least two directions, ``|k1| > 5 σ(k1)`` and a plausible size (see the constants below);
otherwise k1 = k2 = 0 with the reason. k2
is estimated only when asked and when at least ``min_lines_k2`` segments are available; it is
dropped when not significant.

:func:`estimate_plumb_line` is the same fit with the straightness term alone, on the longest
segments and without labels: weaker evidence (no VP), but it needs no Manhattan frame, so it
can seed the frame search when the distortion is too strong for a first search on the
uncorrected lines. The caller tests its result (see ``auto``): it is a hypothesis, not an
estimate to apply as it stands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .frames import undistort_pixels

MAX_POINTS_PER_SEGMENT = 10
MAX_SEGMENTS = 300
# k1 is applied when |k1| > SIGNIFICANCE sigma (the residuals of real edges are correlated, so
# the formal sigma is optimistic: 5, not 3) and its radial displacement at the farthest edge
# point stays below a fraction of the radius: wide-angle lenses show strong barrel
# distortion, pincushion of more than a few % is rare in photographs (and is what wrongly
# assigned segments tend to fake).
SIGNIFICANCE = 5.0
MAX_EDGE_BARREL = 0.25
MAX_EDGE_PINCUSHION = 0.08
# the label-free plumb-line seed (estimate_plumb_line): the longest segments, at least this
# fraction of the longer image side (curvature shows on long edges only)
PLUMB_MAX_SEGMENTS = 100
PLUMB_MIN_LENGTH_FRAC = 0.1
PLUMB_MIN_LINES = 8
PLUMB_SIGNIFICANCE = 3.0
# the curvature of one segment is all the plumb line sees: more of its points than the full
# fit takes (corridor_640, k1 = -0.05: -0.036 +- 0.017 from 10 points, -0.053 +- 0.011 from 20)
PLUMB_POINTS_PER_SEGMENT = 20


@dataclass
class DistortionEstimate:
    """k1, k2 applied (0 when not supported), their σ, the unconstrained fit, and why."""

    k1: float = 0.0
    k2: float = 0.0
    sigma_k1: float = float("nan")
    sigma_k2: float = float("nan")
    k1_fit: float = 0.0
    k2_fit: float = 0.0
    applied: bool = False
    n_segments: int = 0
    reason: str = ""
    # σ of k1 as the fit measured it (sigma_k1 also allows for a k2 held at 0): how precisely
    # the lines fix k1, for tests of significance and of settling
    sigma_k1_fit: float = float("nan")


def _subsample(points: np.ndarray, m: int) -> np.ndarray:
    """``m`` points evenly spread over ``points`` (all when fewer): the indices
    ``round(i (n - 1) / (m - 1))``, as ``np.linspace(0, n - 1, m).round()`` without its
    overhead (called once per segment)."""
    n = len(points)
    if n <= m:
        return points
    return points[np.rint(np.arange(m) * ((n - 1) / (m - 1))).astype(np.intp)]


def _segment_scatter(U: np.ndarray, sid: np.ndarray, n: int, cnt: np.ndarray):
    """Per segment: centroid ``c`` (n, 2), each point's offset ``d`` from it (M, 2), the
    scatter sums ``sxx``, ``syy`` (n,) and the TLS axis angle ``ang`` (n,), for points ``U``
    (M, 2) of segment ``sid`` (M,), ``cnt`` (n,) points per segment."""
    c = np.column_stack([np.bincount(sid, U[:, 0], n), np.bincount(sid, U[:, 1], n)]) / cnt[:, None]
    d = U - c[sid]
    sxx = np.bincount(sid, d[:, 0] ** 2, n)
    syy = np.bincount(sid, d[:, 1] ** 2, n)
    sxy = np.bincount(sid, d[:, 0] * d[:, 1], n)
    return c, d, sxx, syy, 0.5 * np.arctan2(2 * sxy, sxx - syy)


def _oriented(v: np.ndarray, ref: dict, key: str) -> np.ndarray:
    """Rows of ``v`` with the sign of the first call's rows (stored in ``ref[key]``).

    A TLS normal (``arctan2`` of the scatter jumps by 180 deg for a vertical segment) and an
    SVD null vector (the VP of a direction) have no sign of their own; a sign that flips
    between two nearby trial k flips the residuals of a whole segment or direction, and the
    finite-difference Jacobian then sees a jump of 2 r / h (bedroom_1920: one flip gave
    σ(k1) = 4e-6 instead of 6e-4, and a wrong k1). Rows whose reference is zero are kept."""
    if key not in ref:
        ref[key] = v.copy()
        return v
    flip = np.sum(v * ref[key], axis=1) < 0
    return np.where(flip[:, None], -v, v)


def _normals(ang: np.ndarray, ref: dict) -> np.ndarray:
    """(n, 2) unit normals of the TLS lines at angles ``ang``, signed as at the first call."""
    return _oriented(np.column_stack([-np.sin(ang), np.cos(ang)]), ref, "nrm")


def estimate_radial_distortion(
    point_sets: list,
    labels: np.ndarray,
    f: float,
    cx: float,
    cy: float,
    *,
    lengths: np.ndarray | None = None,
    with_k2: bool = False,
    min_lines: int = 12,
    min_lines_k2: int = 40,
    significance: float | None = None,
) -> DistortionEstimate:
    """k1 (and k2) from edge points of direction-labelled segments.

    point_sets : list of N arrays (M_i, 2), distorted px, the edge points of each segment.
    labels : (N,) 0/1/2 direction, -1 for outliers (ignored).
    f, cx, cy : current camera (px); k1, k2 are on coordinates normalised by it.
    lengths : (N,) segment lengths; when given, only the longest MAX_SEGMENTS are used.
    significance : |k1| / σ(k1) needed to apply k1 (default SIGNIFICANCE).
    """
    labels = np.asarray(labels)
    cand = np.flatnonzero(labels >= 0)
    if lengths is not None and len(cand) > MAX_SEGMENTS:  # the longest (most evidence) first
        cand = cand[np.argsort(-np.asarray(lengths)[cand])[:MAX_SEGMENTS]]
    sets = {i: point_sets[i] for i in cand}
    cand = [i for i in cand if len(sets[i]) >= 4][:MAX_SEGMENTS]
    out = DistortionEstimate(n_segments=len(cand))
    axes_used = {int(labels[i]) for i in cand}
    if len(cand) < min_lines or len(axes_used) < 2:
        out.reason = (
            f"too little evidence: {len(cand)} segments with edge points in "
            f"{len(axes_used)} direction(s) (need {min_lines} in 2)"
        )
        return out
    pts = [_subsample(sets[i], MAX_POINTS_PER_SEGMENT) for i in cand]
    P = np.vstack(pts)
    sid = np.repeat(np.arange(len(pts)), [len(p) for p in pts])
    lab = labels[cand]
    s = 0.5 * max(np.ptp(P[:, 0]), np.ptp(P[:, 1]), 1.0)
    scale = (f / s) ** 2  # k in units where the normalised radius of the image edge ~ 1

    n = len(pts)
    cnt = np.bincount(sid, minlength=n).astype(float)
    axis_sel = [np.flatnonzero(lab == a) for a in range(3)]
    lone = np.concatenate([ia for ia in axis_sel if len(ia) < 2] or [np.zeros(0, int)])
    lone_pt = np.isin(sid, lone)
    ones = np.ones(len(P))

    ref = {}  # signs of the first evaluation (see _oriented)

    def resid(x):
        k1 = x[0] * scale
        k2 = (x[1] * scale**2) if len(x) > 1 else 0.0
        U = undistort_pixels(P, f, cx, cy, k1, k2)
        Uc = (U - np.array([cx, cy])) / s
        c, d, sxx, syy, ang = _segment_scatter(Uc, sid, n, cnt)
        nrm = _normals(ang, ref)
        # each segment's line scaled by its extent: long segments weigh more in the VP
        la = np.column_stack([nrm, -np.sum(nrm * c, axis=1)]) * np.sqrt(sxx + syy + 1e-300)[:, None]
        vps = np.zeros((n, 3))
        for ia in axis_sel:
            if len(ia) >= 2:
                _, _, Vt = np.linalg.svd(la[ia], full_matrices=False)
                vps[ia] = Vt[-1]
        vps = _oriented(vps, ref, "vps")
        # line through each point's segment centroid and its direction's VP: g = (c, 1) x v
        v = vps[sid]
        cs = c[sid]
        g = np.column_stack(
            [
                cs[:, 1] * v[:, 2] - v[:, 1],
                v[:, 0] - cs[:, 0] * v[:, 2],
                cs[:, 0] * v[:, 1] - cs[:, 1] * v[:, 0],
            ]
        )
        gn = np.maximum(np.hypot(g[:, 0], g[:, 1]), 1e-300)
        r = (g[:, 0] * Uc[:, 0] + g[:, 1] * Uc[:, 1] + g[:, 2] * ones) / gn * s
        if lone_pt.any():  # a lone segment of its direction: straightness only
            r[lone_pt] = np.sum(d[lone_pt] * nrm[sid[lone_pt]], axis=1) * s
        return r

    def solve(n_par, x0=None):
        """Robust (soft-L1, 1 px) fit in the scaled k; |k| <= 0.25 (a guard: ~25 % radial
        displacement at the image edge, far beyond real lenses)."""
        x, r, J = _robust_newton(resid, n_par, x0=x0)
        rho_w = 1.0 / np.sqrt(1.0 + r**2)
        dof = max(len(r) - n_par - 2 * len(pts), 1)
        sigma0 = np.sqrt(np.sum(rho_w * r**2) / dof)
        cov = sigma0**2 * np.linalg.pinv((J * rho_w[:, None]).T @ J)
        return x, cov

    x, cov = solve(1)
    k1, sk1 = x[0] * scale, np.sqrt(cov[0, 0]) * scale
    k2, sk2, k2_held, sk1_held = 0.0, float("nan"), 0.0, None
    nsig = SIGNIFICANCE if significance is None else significance
    if with_k2 and len(cand) >= min_lines_k2 and abs(k1) > nsig * sk1:
        x2, cov2 = solve(2, x0=[x[0], 0.0])  # from the k1-only fit
        sk2_ = np.sqrt(cov2[1, 1]) * scale**2
        if abs(x2[1] * scale**2) > 3 * sk2_:
            k1, sk1 = x2[0] * scale, np.sqrt(cov2[0, 0]) * scale
            k2, sk2 = x2[1] * scale**2, sk2_
        else:
            # k2 is not told apart from 0: it is held at 0, but not as exact. The σ of the
            # values kept is their root-mean-square error as estimates of the two-term fit's:
            # its σ and the offset holding k2 at 0 makes (crime_scene_3008, true k2 = 0.005
            # held at 0 as exact: 88 % of its measurements inside the camera-only interval)
            # (the significance test below keeps the σ of the one-term fit: whether there is
            # distortion at all is that fit's question)
            k2_held = x2[1] * scale**2
            sk1_held = float(np.hypot(np.sqrt(cov2[0, 0]) * scale, k1 - x2[0] * scale))
            sk2 = float(np.hypot(sk2_, k2_held))
    out.k1_fit, out.k2_fit, out.sigma_k2 = float(k1), float(k2), float(sk2)
    out.sigma_k1 = float(sk1 if sk1_held is None else sk1_held)
    out.sigma_k1_fit = float(sk1)
    r2_max = ((np.max(np.abs(P - np.array([cx, cy])), axis=0) ** 2).sum()) / f**2
    bound = MAX_EDGE_BARREL if k1 < 0 else MAX_EDGE_PINCUSHION
    if abs(k1) > nsig * sk1 and abs(k1) * r2_max <= bound:
        out.k1, out.k2, out.applied = float(k1), float(k2), True
        out.reason = "estimated"
        if k2 == 0.0 and np.isfinite(sk2):
            out.reason += (
                f"; k2 = {k2_held:.2g} is not significant: held at 0, with sigma {sk2:.2g}"
            )
    else:
        out.reason = (
            f"k1 = {k1:.4g} (sigma {sk1:.2g}) is not significant or implausible "
            f"({100 * abs(k1) * r2_max:.1f} % at the image corner); left at 0"
        )
    return out


def _robust_newton(
    resid,
    n_par: int,
    bound: float = 0.25,
    h: float = 1e-4,
    max_iter: int = 12,
    xtol: float = 1e-5,
    x0=None,
):
    """Minimise the soft-L1 cost (scale 1) of ``resid(x)`` over ``x`` (n_par,), |x_i| <= bound.

    The residuals are nearly linear in the (scaled) distortion coefficients: Newton steps on
    the robust cost with the Gauss-Newton model of ``r`` (forward-difference derivatives,
    step ``h``), halved while the cost grows, converge in 2-4 steps. ``xtol`` (1e-5 in the
    scaled k, i.e. 1e-5 of radial displacement at the image edge) is a small fraction of the
    σ of any k1 that is applied (significance 5 at |k| >= ~0.005 means σ >= 1e-3).
    ``x0`` : start (default 0). Returns ``(x, r, J)``: the solution, its residuals and the
    Jacobian of the last step.
    """
    x = np.zeros(n_par) if x0 is None else np.clip(np.asarray(x0, float), -bound, bound)

    def cost(res):  # soft-L1: sum 2 (sqrt(1 + r^2) - 1); NaN (a diverged undistortion) = inf
        c = float(np.sum(np.sqrt(1.0 + res**2)))
        return c if np.isfinite(c) else np.inf

    r = resid(x)
    c0 = cost(r)
    J = np.zeros((len(r), n_par))
    for _ in range(max_iter):
        for j in range(n_par):
            xj = x.copy()
            xj[j] += h
            J[:, j] = (resid(xj) - r) / h
        # Newton on the soft-L1 cost with the Gauss-Newton model of r: gradient sum w r J,
        # curvature sum w^3 J J^T (rho'' / 2 = w^3 with w = 1 / sqrt(1 + r^2)); quadratic
        # convergence where plain reweighting (curvature sum w J J^T) gains a digit a step
        w = 1.0 / np.sqrt(1.0 + r**2)
        try:
            step = -np.linalg.solve(
                (J * (w**3)[:, None]).T @ J + 1e-300 * np.eye(n_par), (J * w[:, None]).T @ r
            )
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(step)):
            break
        # step halving: the weights change with x, and a far step can leave the region where
        # the undistortion converges; the cost must not grow
        # (a step below xtol is convergence: the cost is flat there to rounding, and halving
        # it further only spent residual evaluations, ~8 a fit on YUD)
        for _ in range(8):
            if np.max(np.abs(step)) < xtol:
                return x, r, J
            x_new = np.clip(x + step, -bound, bound)
            r_new = resid(x_new)
            c_new = cost(r_new)
            if c_new <= c0 * (1 + 1e-12):
                break
            step = 0.5 * step
        else:
            break
        done = np.max(np.abs(x_new - x)) < xtol
        x, r, c0 = x_new, r_new, c_new
        if done:
            break
    return x, r, J


def estimate_plumb_line(
    point_sets: list,
    lengths: np.ndarray,
    f: float,
    cx: float,
    cy: float,
    longer_side: float,
    *,
    max_segments: int = PLUMB_MAX_SEGMENTS,
    min_length_frac: float = PLUMB_MIN_LENGTH_FRAC,
    significance: float = PLUMB_SIGNIFICANCE,
) -> DistortionEstimate:
    """k1 from the straightness of the longest segments alone (no directions needed).

    point_sets : list of N arrays (M_i, 2), distorted px; lengths : (N,) segment lengths (px);
    f, cx, cy : camera for the normalisation of k1; longer_side : of the image (px).
    Uses the ``max_segments`` longest segments of at least ``min_length_frac`` x longer_side
    (a short segment shows no curvature). Unlike :func:`estimate_radial_distortion` it needs
    no Manhattan frame, so it can seed the frame search when the distortion is too strong
    for a first search on uncorrected lines (curved edges break into pieces that point to no
    common VP). Its evidence is weaker (no VP), so the estimate is a hypothesis for the
    caller to test (``significance`` defaults to 3, not 5), not a result to apply blindly.
    """
    L = np.asarray(lengths, float)
    order = np.argsort(-L)[:max_segments]
    order = [i for i in order[L[order] >= min_length_frac * longer_side] if len(point_sets[i]) >= 4]
    out = DistortionEstimate(n_segments=len(order))
    if len(order) < PLUMB_MIN_LINES:
        out.reason = (
            f"too little evidence: {len(order)} long segments with edge points "
            f"(need {PLUMB_MIN_LINES})"
        )
        return out
    pts = [_subsample(point_sets[i], PLUMB_POINTS_PER_SEGMENT) for i in order]
    P = np.vstack(pts)
    n = len(pts)
    sid = np.repeat(np.arange(n), [len(q) for q in pts])
    cnt = np.bincount(sid, minlength=n).astype(float)
    s = 0.5 * max(np.ptp(P[:, 0]), np.ptp(P[:, 1]), 1.0)
    scale = (f / s) ** 2  # x = k1 / scale: the radial displacement at the edge of the points ~ x

    ref = {}  # signs of the first evaluation (see _oriented)

    def resid(x):
        """Distance (px) of each point to its own segment's TLS line, once undistorted."""
        x = float(x[0])
        U = undistort_pixels(P, f, cx, cy, x * scale, 0.0) if x else P
        _, d, _, _, ang = _segment_scatter(U, sid, n, cnt)
        nrm = _normals(ang, ref)
        return np.sum(d * nrm[sid], axis=1)

    x, r, J = _robust_newton(resid, 1)
    x, J = float(x[0]), J[:, 0]
    w = 1.0 / np.sqrt(1.0 + r**2)
    dof = max(len(r) - 1 - 2 * n, 1)
    sigma0 = np.sqrt(np.sum(w * r**2) / dof)
    k1 = x * scale
    sk1 = sigma0 / np.sqrt(max(np.sum(w * J * J), 1e-300)) * scale
    out.k1_fit, out.sigma_k1, out.sigma_k1_fit = float(k1), float(sk1), float(sk1)
    r2_max = ((np.max(np.abs(P - np.array([cx, cy])), axis=0) ** 2).sum()) / f**2
    bound = MAX_EDGE_BARREL if k1 < 0 else MAX_EDGE_PINCUSHION
    if abs(k1) > significance * sk1 and abs(k1) * r2_max <= bound:
        out.k1, out.applied = float(k1), True
        out.reason = "estimated from the straightness of the longest edges alone"
    else:
        out.reason = (
            f"k1 = {k1:.4g} (sigma {sk1:.2g}) from the straightness of the longest edges "
            f"is not significant or implausible ({100 * abs(k1) * r2_max:.1f} % at the "
            f"image corner); left at 0"
        )
    return out


def intrinsics_fixed_point(
    g, x0: np.ndarray, *, tol: float = 1e-11, max_iter: int = 50, first: np.ndarray | None = None
):
    """Solve ``x = g(x)`` for the intrinsics ``x = (f, cx, cy)`` (px) when the lines are
    undistorted with the K they calibrate (given k1, k2): ``g`` undistorts with ``x``, fits
    the VPs and calibrates.

    Plain iteration first, as long as it contracts; its convergence test is the relative
    change ``|Δf| / f + (|Δcx| + |Δcy|) / f < tol``. A far vanishing point can make
    ``g``'s slope exceed 1 in size (chessboard photos with k1 = -0.28: f 500 -> 781 -> 386
    -> ...), and then the iteration diverges: Newton steps on ``r(x) = g(x) - x`` with a
    forward-difference Jacobian take over from the best iterate, halved while ``g`` fails
    (raises) or ``|r|`` grows. ``first``: ``g(x0)`` when already computed.

    Returns ``(x, gx, converged)`` with ``gx = g(x)`` the last calibration (whatever ``g``
    returns; ``g(x)[0]`` must be ``(f, cx, cy)``-like: indexable by 0, 1, 2). Exceptions of
    ``g`` at ``x0`` propagate.
    """

    def xs(out) -> np.ndarray:
        return np.array([out[0], out[1], out[2]], float)

    def change(a, b) -> float:
        return abs(a[0] - b[0]) / abs(a[0]) + (abs(a[1] - b[1]) + abs(a[2] - b[2])) / abs(a[0])

    x = np.asarray(x0, float)
    out = g(x) if first is None else first
    best = (change(xs(out), x), x, out)
    prev_delta = np.inf
    for _ in range(max_iter):
        nxt = xs(out)
        delta = change(nxt, x)
        if delta < best[0]:
            best = (delta, x, out)
        if delta < tol:
            return nxt, out, True
        if delta > 0.9 * prev_delta:  # not contracting: Newton from the best iterate
            break
        prev_delta = delta
        x = nxt
        try:
            out = g(x)
        except Exception:  # noqa: BLE001 - a step out of the domain of g: Newton decides
            break
    return _newton_fixed_point(g, best[1], best[2], tol, max_iter)


def _newton_fixed_point(g, x, out, tol: float, max_iter: int):
    x = np.asarray(x, float)

    def xs(o) -> np.ndarray:
        return np.array([o[0], o[1], o[2]], float)

    r = xs(out) - x
    for _ in range(max_iter):
        scale = abs(x[0])
        if (abs(r[0]) + abs(r[1]) + abs(r[2])) / scale < tol:
            return x + r, out, True
        h = np.array([1e-6 * scale, 1e-4, 1e-4])
        J = np.empty((3, 3))
        try:
            for k in range(3):
                dx = np.zeros(3)
                dx[k] = h[k]
                J[:, k] = (xs(g(x + dx)) - (x + dx) - r) / h[k]
            step = -np.linalg.lstsq(J, r, rcond=None)[0]
        except Exception:  # noqa: BLE001 - g fails next to x: stop at the best point
            return x + r, out, False
        t = 1.0
        while t > 1e-4:
            try:
                o_new = g(x + t * step)
                r_new = xs(o_new) - (x + t * step)
                if np.abs(r_new).sum() < np.abs(r).sum():
                    x, out, r = x + t * step, o_new, r_new
                    break
            except Exception:  # noqa: BLE001 - out of g's domain: a shorter step
                pass
            t *= 0.5
        else:
            return x + r, out, False
    return x + r, out, False


# The prior of an unknown lens when the photo cannot tell k1 (lens_for_drawn_lines): k1 = 0
# ± this. Lenses of photographs span k1 ~ -0.4 (wide-angle surveillance and action cameras:
# the chessboard camera of the benchmark is -0.28) to +0.05 (mild pincushion of long zooms);
# phones correct theirs in the camera to |k1| < 0.05. A stated assumption, not a fit.
UNKNOWN_LENS_SIGMA_K1 = 0.1


# segments of the photo along a drawn line: midpoint within this fraction of the image's
# longer side of the line, direction within PHOTO_LINE_ANGLE_DEG of it, inside its extent
PHOTO_LINE_DISTANCE_FRAC = 0.012
PHOTO_LINE_ANGLE_DEG = 4.0
PHOTO_MIN_SEGMENT_PX = 6.0


def segments_along_drawn_lines(
    segments: np.ndarray, lines: dict, axes: list, max_side: int
) -> np.ndarray:
    """The label (index into ``axes``, -1 for none) of each detected segment (N, 4),
    distorted px: the axis of the drawn line it runs along (see the constants above)."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    labels = np.full(len(segs), -1)
    if not len(segs):
        return labels
    mid = 0.5 * (segs[:, :2] + segs[:, 2:])
    d = segs[:, 2:] - segs[:, :2]
    ang = np.arctan2(d[:, 1], d[:, 0])
    tol = PHOTO_LINE_DISTANCE_FRAC * max_side
    best = np.full(len(segs), np.inf)
    for k, a in enumerate(axes):
        for u1, v1, u2, v2 in np.asarray(lines[a], float).reshape(-1, 4):
            e = np.array([u2 - u1, v2 - v1])
            L = np.hypot(*e)
            if L <= 0:
                continue
            e /= L
            rel = mid - [u1, v1]
            along = rel @ e
            dist = np.abs(rel @ np.array([-e[1], e[0]]))
            dang = np.abs((ang - np.arctan2(e[1], e[0]) + np.pi / 2) % np.pi - np.pi / 2)
            ok = (
                (dist < tol)
                & (along > -tol)
                & (along < L + tol)
                & (dang < np.radians(PHOTO_LINE_ANGLE_DEG))
                & (dist < best)
            )
            labels[ok], best[ok] = k, dist[ok]
    return labels


# k2 of the photo-segment fit needs at least this many segments (drawn lines included)
PHOTO_MIN_LINES_K2 = 20


PHOTO_MAX_LINES_PER_AXIS = 100


def _spread(lines: np.ndarray) -> np.ndarray:
    """At most PHOTO_MAX_LINES_PER_AXIS rows of ``lines`` (N, 4), evenly spread."""
    if len(lines) <= PHOTO_MAX_LINES_PER_AXIS:
        return lines
    return lines[np.linspace(0, len(lines) - 1, PHOTO_MAX_LINES_PER_AXIS).round().astype(int)]


def _drawn_line_sets(lines: dict, axes: list) -> tuple[list, list]:
    """The drawn lines as evidence of the fit: each line's two ends (distorted px), each
    twice (the fit takes segments of at least 4 points), labelled with its axis' index.

    A two-point line has no curvature of its own, but its ends must meet the direction's
    VP once undistorted: the concurrence of the drawn lines, which reach farther out than
    the short segments of the photo and are the lines the solve uses (chessboard right14:
    k1 alone from the segments, -0.30, made the drawn lines' VPs inconsistent, no focal)."""
    sets, labels = [], []
    for k, a in enumerate(axes):
        for u1, v1, u2, v2 in np.asarray(lines[a], float).reshape(-1, 4):
            sets.append(np.array([[u1, v1], [u1, v1], [u2, v2], [u2, v2]]))
            labels.append(k)
    return sets, labels


def lens_from_photo_segments(
    segments: np.ndarray, points: list, lines: dict, f: float, cx: float, cy: float, max_side: int
) -> DistortionEstimate:
    """k1, k2 of an unknown lens from the photo's own segments along the hand-drawn lines
    (``segments`` (N, 4) and their sub-pixel edge ``points``, from
    :func:`sv3dvision.core.segments.detect_segments`) and from the drawn lines themselves
    (their ends, :func:`_drawn_line_sets`): the plumb-line and vanishing-point fit of
    :func:`estimate_radial_distortion`, k1 applied whatever its significance when plausible
    (the user's lines pick the segments, so the wrong assignments the significance test
    guards the automatic path against are not the risk here); k2 when significant, else
    held at 0 with the σ that holding it costs.
    ``lines``: {axis: (n, 4)} drawn lines, distorted px; ``f, cx, cy`` the current camera.
    """
    # at most PHOTO_MAX_LINES_PER_AXIS lines of a direction, evenly spread (the fit keeps
    # MAX_SEGMENTS anyway; a project of 100,000 lines must not take minutes)
    lines = {a: _spread(np.asarray(v, float).reshape(-1, 4)) for a, v in lines.items()}
    axes = [a for a in lines if len(lines[a]) >= 2]
    segs = np.asarray(segments, float).reshape(-1, 4)
    labels = segments_along_drawn_lines(segs, lines, axes, max_side)
    lengths = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    labels[lengths < PHOTO_MIN_SEGMENT_PX] = -1
    drawn, drawn_labels = _drawn_line_sets(lines, axes)
    # the drawn lines first among the longest (MAX_SEGMENTS keeps the longest)
    return estimate_radial_distortion(
        [*points, *drawn],
        np.concatenate([labels, np.asarray(drawn_labels, int)]),
        f,
        cx,
        cy,
        lengths=np.concatenate([lengths, np.full(len(drawn), np.inf)]),
        with_k2=True,
        min_lines_k2=PHOTO_MIN_LINES_K2,
        significance=0.0,
    )


def lens_for_drawn_lines(
    segments: np.ndarray, points: list, lines: dict, f: float, cx: float, cy: float, max_side: int
) -> DistortionEstimate:
    """The lens to solve hand-drawn lines with when the user gave none: never 0 as exact.

    The estimate of :func:`lens_from_photo_segments` with its σ, or, when the photo cannot
    tell k1 (too little evidence, an implausible fit, or a σ larger than the prior's),
    k1 = 0 ± :data:`UNKNOWN_LENS_SIGMA_K1`, the prior of an unknown lens, k2 = 0 ± 0.
    ``reason`` says which, for the report; ``sigma_k1`` and ``sigma_k2`` are always finite
    (a k2 the fit could not try, too few segments, is 0 ± 0: the one-term lens).
    """
    est = lens_from_photo_segments(segments, points, lines, f, cx, cy, max_side)
    if est.applied and est.k2 == 0.0:
        # k2 held at 0: k1 is the one-term fit, the lens the lines' part of the photo sees,
        # with that fit's σ (the σ of holding k2, taken with k1 and k2 as independent,
        # would forget their strong correlation and count the same error twice)
        est.sigma_k1, est.sigma_k2 = est.sigma_k1_fit, 0.0
    sk1 = est.sigma_k1
    if est.applied and np.isfinite(sk1) and sk1 < UNKNOWN_LENS_SIGMA_K1:
        told = "significant" if abs(est.k1) > 3.0 * sk1 else "not told apart from 0"
        if not np.isfinite(est.sigma_k2):
            est.sigma_k2 = 0.0
        k2 = (
            f"k2 = {est.k2:.4g} ± {est.sigma_k2:.2g}"
            if est.k2 != 0.0
            else "k2 = 0 (not told apart from 0)"
        )
        est.reason = (
            f"k1 = {est.k1:.4g} ± {sk1:.2g} ({told}), {k2}, from {est.n_segments} "
            "segments of the photo along the drawn lines and the drawn lines"
        )
        return est
    why = est.reason if not est.applied else f"k1 = {est.k1:.4g} ± {sk1:.2g}"
    return DistortionEstimate(
        0.0,
        0.0,
        UNKNOWN_LENS_SIGMA_K1,
        0.0,
        est.k1_fit,
        0.0,
        True,
        est.n_segments,
        f"the lens is unknown and the photo cannot tell it ({why}): k1 = 0 "
        f"with the sigma {UNKNOWN_LENS_SIGMA_K1:g} of an unknown lens",
        sk1,
    )
