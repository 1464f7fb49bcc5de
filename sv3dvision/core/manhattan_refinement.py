"""The joint refinement of a Manhattan frame (step 3 of :mod:`.clustering`): the focal length,
principal point and rotation that minimise the geometric residuals of the assigned segments
(px: endpoint to the line through the midpoint and the VP ``K R e_a``), robustly (soft-L1),
with a Gaussian prior on the principal point at the image centre and a weak log-normal prior
on the focal length; Gauss-Newton with each step's rotation folded into ``R0`` (so that
``dR/dw_j = [e_j]x R`` exactly).

Conditioned frame of :mod:`.clustering`: ``fc = f / s``, ``s`` half the longer image side,
principal point relative to the image centre over ``s``. Pure numpy.
"""

from __future__ import annotations

from typing import Any

import numpy as np

# range of the focal length in the joint refinement (fc = f / half longer side: fields of
# view of ~170 deg down to ~1 deg), a guard against divergence, not a prior
FC_MIN, FC_MAX = 0.1, 100.0
# the joint refinement uses at most this many (the longest) assigned segments
MAX_REFINE = 300
# weak log-normal prior on the focal length (consumer cameras): centre at a 60 deg field of
# view along the longer side, sigma 0.35 in log f (+-42 %); it decides only where the lines
# do not (a VP at infinity, few lines), and keeps wrong triplets from running to telephoto.
FOCAL_PRIOR_FC = 1.0 / np.tan(np.radians(30.0))
FOCAL_PRIOR_SIGMA_LOG = 0.35


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (n, 3) arrays (np.cross is slow on small arrays)."""
    return np.column_stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ]
    )


# [e_j]x for j = x, y, z: d exp([w]x) / dw_j at w = 0
_GENERATORS = np.array(
    [
        [[0, 0, 0], [0, 0, -1], [0, 1, 0]],
        [[0, 0, 1], [0, 0, 0], [-1, 0, 0]],
        [[0, -1, 0], [1, 0, 0], [0, 0, 0]],
    ],
    float,
)


def _rodrigues(w: np.ndarray) -> np.ndarray:
    """The rotation ``exp([w]x)`` (Rodrigues' formula), (3,) -> (3, 3)."""
    th = float(np.linalg.norm(w))
    if th < 1e-15:
        return np.eye(3)
    k = w / th
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.asarray(np.eye(3) + np.sin(th) * Kx + (1 - np.cos(th)) * Kx @ Kx, float)


def refine_frame(
    frame: dict[str, Any],
    sc: np.ndarray,
    labels: np.ndarray,
    Lc: np.ndarray,
    s: float,
    *,
    fix_f: bool,
    fix_pp: bool,
    pp_prior: np.ndarray,
    pp_sigma: float,
    sigma_px: float,
    f_prior_sigma: float = FOCAL_PRIOR_SIGMA_LOG,
    max_iter: int = 8,
) -> tuple[dict[str, Any], np.ndarray, float]:
    """Joint robust fit of (log fc, pp, rotation) to the assigned segments; returns the new
    frame, the covariance of (fc, pcx, pcy) in conditioned units, and the residual RMS (px).

    frame : ``{"fc", "pp" (2,), "R" (3, 3) columns = directions}`` (conditioned); sc : (N, 4)
    conditioned segments; labels : (N,) direction 0..2 or -1; Lc : (N,) their lengths
    (conditioned); s : the conditioning scale (px per unit); pp_prior, pp_sigma : the
    principal point's Gaussian prior (conditioned); sigma_px : the residual σ (px)."""
    m = labels >= 0
    if m.sum() > MAX_REFINE:
        m &= Lc >= np.sort(Lc[m])[-MAX_REFINE]
    S = sc[m]
    lab = labels[m]
    w = np.sqrt(Lc[m] / Lc[m].mean())
    p1 = np.column_stack([S[:, 0:2], np.ones(len(S))])
    mid = np.column_stack([0.5 * (S[:, 0:2] + S[:, 2:4]), np.ones(len(S))])
    # the rotation is R = exp([w]x) R0 with w = 0 at every linearisation: each step's rotation
    # is folded into R0, so dR/dw_j = [e_j]x R0 exactly (no finite difference)
    R0 = np.array(frame["R"], float)

    # segment geometry for the analytic residual derivative w.r.t. each VP (see
    # vanishing.geometric_residuals: r = (p1 x m) . V / |g_xy|, homogeneous of degree 0 in V)
    nvec = _cross(p1, mid)
    n_prior = (0 if fix_pp else 2) + (1 if (not fix_f and f_prior_sigma) else 0)
    k = w * s / sigma_px
    mx, my = mid[:, 0], mid[:, 1]
    rows_n = np.arange(len(S))

    def priors(fc: float, pp: np.ndarray) -> np.ndarray:
        out = []
        if not fix_pp:
            out.extend((pp - pp_prior) / pp_sigma)
        if not fix_f and f_prior_sigma:
            out.append((np.log(fc) - np.log(FOCAL_PRIOR_FC)) / f_prior_sigma)
        return np.asarray(out, float)

    def resid_jac(
        x: np.ndarray, R: np.ndarray, with_jac: bool = True
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Residuals (segments then priors) and, optionally, their Jacobian (len, 6) at
        (log fc, pp) = x[:3] and rotation R (the rotation parameters are 0 there).

        Segment rows by the chain rule: analytic dr/dV times dV/dx, all analytic (V = K R, K
        linear in log f's exponential and the principal point, dR/dw_j = [e_j]x R); the
        priors' rows are analytic."""
        fc = frame["fc"] if fix_f else np.exp(x[0])
        pp = frame["pp"] if fix_pp else x[1:3]
        K = np.array([[fc, 0, pp[0]], [0, fc, pp[1]], [0, 0, 1.0]])
        Vr = (K @ R)[:, lab].T  # (n, 3) the VP of each segment's direction
        a = np.sum(nvec * Vr, axis=1)
        g1 = my * Vr[:, 2] - Vr[:, 1]
        g2 = Vr[:, 0] - mx * Vr[:, 2]
        b = np.maximum(np.sqrt(g1 * g1 + g2 * g2), 1e-300)
        r = np.concatenate([a / b * k, priors(fc, pp)])
        if not with_jac:
            return r, None
        # dr/dV (n, 3): n / b - a / b^3 (g1 dg1 + g2 dg2)
        db = np.column_stack([g2, -g1, g1 * my - g2 * mx]) / b[:, None]
        dr_dV = (nvec / b[:, None] - (a / (b * b))[:, None] * db) * k[:, None]
        dV = np.zeros((6, 3, 3))  # dV / dx_j
        if not fix_f:
            dV[0, :2] = fc * R[:2]  # d K / d log fc = diag(fc, fc, 0)
        if not fix_pp:
            dV[1, 0] = R[2]  # K[0, 2] = pcx: row 0 of V gains pcx R[2]
            dV[2, 1] = R[2]
        dV[3:] = K @ (_GENERATORS @ R)
        J = np.zeros((len(r), 6))
        # J[i, j] = dr_dV[i] . dV[j, :, lab_i]: one product for all (j, axis), then each row's axis
        G = (dr_dV @ dV.transpose(1, 0, 2).reshape(3, 18)).reshape(-1, 6, 3)
        J[:n] = G[rows_n, :, lab]
        if n_prior:
            row = n
            if not fix_pp:
                J[row, 1] = J[row + 1, 2] = 1.0 / pp_sigma
                row += 2
            if not fix_f and f_prior_sigma:
                J[row, 0] = 1.0 / f_prior_sigma
        J[:, ~free] = 0.0
        return r, J

    x = np.concatenate([[np.log(frame["fc"])], frame["pp"], np.zeros(3)])
    free = np.array([not fix_f, not fix_pp, not fix_pp, True, True, True])
    n = int(np.sum(m))
    # Gauss-Newton, iteratively reweighted with soft-L1 weights (c = 2.5 sigma) on the
    # segment residuals; the prior rows keep weight 1.
    J = np.zeros((0, 6))
    wr = np.ones(0)
    for _ in range(max_iter):
        r, Jo = resid_jac(x, R0)
        assert Jo is not None  # with_jac
        J = Jo
        wr = np.ones(len(r))
        wr[:n] = 1.0 / np.sqrt(1.0 + (r[:n] / 2.5) ** 2)
        Jf = J[:, free]
        Jw = Jf * wr[:, None]
        N = Jw.T @ Jf
        g = Jw.T @ r
        try:
            step = -np.linalg.solve(N + 1e-12 * np.eye(len(N)), g)
        except np.linalg.LinAlgError:
            break
        # damping: at most 0.3 in log f, 0.3 in pp and ~17 deg of rotation per step
        step = step * min(1.0, 0.3 / max(np.max(np.abs(step)), 1e-300))
        x[free] += step
        x[0] = min(max(x[0], np.log(FC_MIN)), np.log(FC_MAX))
        R0 = _rodrigues(x[3:6]) @ R0
        x[3:6] = 0.0
        if np.max(np.abs(step)) < 1e-7:  # 1e-7 rad ~ 6e-6 deg, 1e-7 relative in f
            break

    fun = resid_jac(x, R0, with_jac=False)[0]
    fc = frame["fc"] if fix_f else float(np.exp(x[0]))
    pp = frame["pp"] if fix_pp else x[1:3]
    U, _, Vt = np.linalg.svd(R0)
    R = U @ Vt
    J = J * np.sqrt(wr)[:, None]
    r = fun[:n]
    dof = max(n - 6, 1)
    sigma0 = np.sqrt(np.sum(np.minimum(r**2, 25.0)) / dof)
    try:
        C = sigma0**2 * np.linalg.pinv(J.T @ J)
    except np.linalg.LinAlgError:
        C = np.full((6, 6), np.nan)
    Jf = np.diag([fc, 1.0, 1.0])  # d fc / d log fc
    cov = Jf @ C[:3, :3] @ Jf.T
    if fix_f:
        cov[0, :] = cov[:, 0] = 0.0
    if fix_pp:
        cov[1:, :] = 0.0
        cov[:, 1:] = 0.0
    rms = float(np.sqrt(np.mean(np.minimum(r, 5.0) ** 2)) * sigma_px)
    return dict(fc=float(fc), pp=np.asarray(pp, float), R=R), cov, rms
