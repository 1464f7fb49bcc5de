"""One least-squares adjustment of several photos of a scene (a constrained bundle, issue 19).

Unknowns (the parameter vector ``x``, blocks in this order):

* per camera group (one per photo, or one for all when one camera took them): the free
  ones of ``(f, cx, cy, k1, k2)`` (px, px, px, 1, 1);
* per photo: a rotation increment ``w`` (3, rad; ``R = Rodrigues(w) R0``, world-to-camera
  as everywhere in :mod:`sv3dvision.core`) and the centre ``C`` (3, m);
* per point, the coordinates its constraint leaves free (:data:`POINT_PARAMS`): a floor
  point its (X, Y), a point on the vertical line through Q its Z, a wall point (A, B) its
  fraction ``t`` along A->B and Z, a point of the plane Z = Q_z its (X, Y), of X = Q_x its
  (Y, Z), of Y = Q_y its (X, Z), a control point (X, Y, Z). So the constraints hold
  exactly and are not observations.

Observations, each whitened by its a-priori σ (so the adjustment's residuals are in units
of σ and the a-posteriori σ0 should be about 1):

* every mark of a point in a photo: its distorted pixel ``(u, v)`` against the projection
  (collinearity with k1, k2), σ = the photo's ``point_sigma_px``;
* every vanishing point fitted in a photo alone: its two tangent coordinates (those of
  :class:`~sv3dvision.core.vanishing.VanishingPoint`, covariance ``cov_tangent``) against
  ``K R e_a``, moved to first order by the sensitivity of the fit to (f, cx, cy, k1, k2)
  when the lines were undistorted with them;
* every reference length, σ its own (an exact one 1e-4 of its length, as in
  :mod:`.position`); the priors: a calibrated camera's covariance, an EXIF focal length,
  k1, k2 with their σ, an assumed principal point, control points with ``sigma_xyz``;
* without control points, the datum: the horizontal position of the first reference's
  first point is 0 (the single-photo solve's datum, :mod:`.position`); it is a gauge
  condition (it changes no residual), and every output is taken relative to it.

Solved by :func:`scipy.optimize.least_squares` (trust region, the Jacobian by central
differences over its sparsity pattern); covariance ``(J^T J)^-1`` (a priori, as the
single-photo σ are), outputs by first-order propagation. Blunders: Baarda's data snooping
on every mark, its two coordinates tested together, ``T = v^T Q_vv^-1 v`` (whitened
residuals ``v``, ``Q_vv = I - J (J^T J)^-1 J^T`` their cofactor block) against the 0.1 %
level of χ²(2), :data:`T_CRITICAL`; each coordinate's standardised residual
``w = v / sqrt(r)`` (``r`` its redundancy number, Baarda's :data:`W_CRITICAL`) is reported
too. Testing the mark whole matters: a wrong mark of a point on a vertical line moves it
sideways, which its one free coordinate cannot absorb, and the per-coordinate ``w`` then
points at the mark of its foot as often as at itself.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from scipy.optimize import least_squares
from scipy.sparse import lil_matrix

from .camera import Camera
from .measurements import measure
from .problems import GeometryError
from .scene import MeasurementSpec, PointSpec, ReferenceSpec
from .vanishing import VanishingPoint

POINT_PARAMS = {
    "floor": 2,
    "known": 3,
    "vertical_line": 1,
    "vertical": 2,
    "horizontal": 2,
    "Z": 2,
    "X": 2,
    "Y": 2,
}
# the datum condition's σ (m): any value gives the same solution and the same covariance
# of the outputs (taken relative to the datum), a small one lets Gauss-Newton meet it at
# once (a loose one leaves the trust region crawling along the gauge freedom)
DATUM_SIGMA_M = 1e-4
# Baarda's critical value of |w| (alpha0 = 0.1 %, two-sided, one observation)
W_CRITICAL = 3.29
# the same level for a mark's two coordinates together: the 99.9 % quantile of χ²(2)
T_CRITICAL = 13.8155
# ... and for a mark of which the others check one direction only: that of χ²(1)
T_CRITICAL_1 = 10.8276
# a direction of a mark with a redundancy below this is not checked by the others (a point
# marked once has none: its mark decides it alone, and a test would divide 0 by 0)
MIN_REDUNDANCY = 0.01


def mark_test(v: np.ndarray, Jm: np.ndarray, cov: np.ndarray) -> tuple[float, float]:
    """``(T, critical value)`` of one mark: its whitened residuals ``v`` (2,), their rows
    ``Jm`` (2, n) of the whitened Jacobian and the parameters' covariance ``(J^T J)^-1``.
    ``T = v^T Q_vv^+ v`` over the directions whose redundancy is at least
    :data:`MIN_REDUNDANCY`; the critical value is that of χ² with as many degrees of
    freedom (0 when the mark cannot be checked)."""
    Qvv = np.eye(len(v)) - Jm @ cov @ Jm.T
    lam, E = np.linalg.eigh(0.5 * (Qvv + Qvv.T))
    keep = lam >= MIN_REDUNDANCY
    if not np.any(keep):
        return 0.0, 0.0
    proj = E[:, keep].T @ v
    T = float(np.sum(proj * proj / lam[keep]))
    return T, (T_CRITICAL if int(np.sum(keep)) >= 2 else T_CRITICAL_1)


INTRINSICS = ("f", "cx", "cy", "k1", "k2")


@dataclass
class IntrinsicsGroup:
    """The intrinsics ``x0 = (f, cx, cy, k1, k2)`` one camera gives its photos; ``free``:
    which of them are adjusted; the prior ``sqrt_info @ (x - x0)`` (rows of a square root
    of the information over the free entries, an empty (0, 5) array for none)."""

    x0: np.ndarray
    free: np.ndarray
    sqrt_info: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))


@dataclass
class BundlePhoto:
    """One photo in the adjustment: its size, first camera (global frame), intrinsics
    group, marks (name -> distorted (u, v)), their σ, and its vanishing points by global
    axis (0, 1, 2) with the (2, 5) sensitivity of each to (f, cx, cy, k1, k2) (absent: 0)
    about ``x_ref``, the intrinsics its lines were undistorted with."""

    width: int
    height: int
    camera: Camera
    group: int
    marks: dict[str, tuple[float, float]]
    sigma_px: float
    vps: dict[int, VanishingPoint] = field(default_factory=dict)
    sensitivity: dict[int, np.ndarray] = field(default_factory=dict)
    x_ref: np.ndarray = field(default_factory=lambda: np.zeros(5))


@dataclass
class BundleProblem:
    groups: list[IntrinsicsGroup]
    photos: list[BundlePhoto]
    points: dict[str, PointSpec]
    order: list[str]
    start: dict[str, np.ndarray]  # first positions of the points (m)
    references: list[ReferenceSpec]
    datum: str | None  # the point held at X = Y = 0 (None with control points)


@dataclass
class MarkResidual:
    """A mark's residual ``(u, v)`` px (observed minus adjusted), its standardised
    residuals ``w`` and redundancy numbers ``r`` per coordinate, and the test statistic of
    the mark as a whole ``T = v^T Q_vv^-1 v`` (whitened; χ² with 2 degrees of freedom when
    the mark is good) with its critical value ``T_critical`` (:data:`T_CRITICAL`; that of
    χ²(1) when only one direction of the mark is checked by the others, 0 for none)."""

    photo: int
    point: str
    residual_px: np.ndarray
    w: np.ndarray
    redundancy: np.ndarray
    T: float = 0.0
    T_critical: float = 0.0

    @property
    def test_ratio(self) -> float:
        """``T / T_critical``: above 1 the mark is a blunder at the 0.1 % level; 0 for a
        mark the other observations cannot check (no redundancy)."""
        return self.T / self.T_critical if self.T_critical > 0 else 0.0


@dataclass
class BundleResult:
    x: np.ndarray
    cov_x: np.ndarray
    sigma0: float | None
    dof: int
    cameras: list[Camera]
    positions: dict[str, np.ndarray]
    marks: list[MarkResidual]
    reference_residuals_m: list[float]
    iterations: int


# an observation block: (what, number of rows, the parameter columns it depends on)
Row = tuple[tuple[Any, ...], int, np.ndarray]


def _through(p: PointSpec) -> list[str]:
    if p.through is None:
        return []
    return [p.through] if isinstance(p.through, str) else list(p.through)


class BundleModel:
    """Parameter layout, the residual function and its sparsity for a :class:`BundleProblem`."""

    def __init__(self, prob: BundleProblem):
        self.prob = prob
        self.cols: dict[tuple[Any, ...], np.ndarray] = {}
        n = 0
        for g, grp in enumerate(prob.groups):
            k = int(np.sum(grp.free))
            self.cols[("intr", g)] = np.arange(n, n + k)
            n += k
        for k in range(len(prob.photos)):
            self.cols[("rot", k)] = np.arange(n, n + 3)
            self.cols[("C", k)] = np.arange(n + 3, n + 6)
            n += 6
        for pid in prob.order:
            m = POINT_PARAMS[prob.points[pid].on]
            self.cols[("point", pid)] = np.arange(n, n + m)
            n += m
        self.n = n
        self.R0 = [ph.camera.R for ph in prob.photos]
        self.vpc = {
            (k, a): _vp_constants(vp)
            for k, ph in enumerate(prob.photos)
            for a, vp in ph.vps.items()
        }
        # columns a point's position depends on: its own and those of its ancestors
        self.anc: dict[str, np.ndarray] = {}
        for pid in prob.order:
            parts = [self.cols[("point", pid)]]
            parts += [self.anc[q] for q in _through(prob.points[pid])]
            self.anc[pid] = np.unique(np.concatenate(parts))

    # ---- parameters <-> cameras and points -------------------------------------------

    def x0(self) -> np.ndarray:
        prob = self.prob
        x = np.zeros(self.n)
        for g, grp in enumerate(prob.groups):
            x[self.cols[("intr", g)]] = grp.x0[grp.free]
        for k, ph in enumerate(prob.photos):
            x[self.cols[("C", k)]] = ph.camera.C
        for pid in prob.order:
            x[self.cols[("point", pid)]] = self._params_of(pid, prob.start)
        return x

    def _params_of(self, pid: str, X: dict[str, np.ndarray]) -> np.ndarray:
        p = self.prob.points[pid]
        P = X[pid]
        on = p.on
        if on in ("floor", "horizontal", "Z"):
            return P[:2].copy()
        if on == "known":
            return P.copy()
        if on == "vertical_line":
            return P[2:3].copy()
        if on == "X":
            return P[[1, 2]].copy()
        if on == "Y":
            return P[[0, 2]].copy()
        a, b = (X[q] for q in _through(p))
        e = b[:2] - a[:2]
        return np.array([float((P[:2] - a[:2]) @ e / (e @ e)), P[2]])

    def intrinsics(self, x: np.ndarray, g: int) -> np.ndarray:
        grp = self.prob.groups[g]
        v = grp.x0.copy()
        v[grp.free] = x[self.cols[("intr", g)]]
        return v

    def cameras(self, x: np.ndarray) -> list[Camera]:
        out = []
        for k, ph in enumerate(self.prob.photos):
            f, cx, cy, k1, k2 = self.intrinsics(x, ph.group)
            dR, _ = cv2.Rodrigues(x[self.cols[("rot", k)]].reshape(3, 1))
            out.append(
                Camera(
                    f,
                    cx,
                    cy,
                    dR @ self.R0[k],
                    x[self.cols[("C", k)]].copy(),
                    k1,
                    k2,
                    ph.width,
                    ph.height,
                )
            )
        return out

    def positions(self, x: np.ndarray) -> dict[str, np.ndarray]:
        X: dict[str, np.ndarray] = {}
        for pid in self.prob.order:
            p = self.prob.points[pid]
            q = x[self.cols[("point", pid)]]
            on = p.on
            if on == "floor":
                X[pid] = np.array([q[0], q[1], 0.0])
            elif on == "known":
                X[pid] = q.copy()
            elif on == "vertical_line":
                Q = X[_through(p)[0]]
                X[pid] = np.array([Q[0], Q[1], q[0]])
            elif on in ("horizontal", "Z"):
                X[pid] = np.array([q[0], q[1], X[_through(p)[0]][2]])
            elif on == "X":
                X[pid] = np.array([X[_through(p)[0]][0], q[0], q[1]])
            elif on == "Y":
                X[pid] = np.array([q[0], X[_through(p)[0]][1], q[1]])
            else:  # vertical: on the wall through A and B
                a, b = (X[t] for t in _through(p))
                xy = a[:2] + q[0] * (b[:2] - a[:2])
                X[pid] = np.array([xy[0], xy[1], q[1]])
        return X

    # ---- observations ------------------------------------------------------------------

    def residual_rows(self) -> list[Row]:
        """(what, number of rows, columns it depends on) of every observation block."""
        prob = self.prob
        rows: list[Row] = []
        for k, ph in enumerate(prob.photos):
            cam_cols = np.concatenate(
                [self.cols[("intr", ph.group)], self.cols[("rot", k)], self.cols[("C", k)]]
            )
            for pid in ph.marks:
                rows.append((("mark", k, pid), 2, np.concatenate([cam_cols, self.anc[pid]])))
            for a in ph.vps:
                rows.append(
                    (
                        ("vp", k, a),
                        2,
                        np.concatenate([self.cols[("intr", ph.group)], self.cols[("rot", k)]]),
                    )
                )
        for i, r in enumerate(prob.references):
            rows.append((("ref", i), 1, np.union1d(self.anc[r.points[0]], self.anc[r.points[1]])))
        for g, grp in enumerate(prob.groups):
            if len(grp.sqrt_info):
                rows.append((("prior", g), len(grp.sqrt_info), self.cols[("intr", g)]))
        for pid in prob.order:
            p = prob.points[pid]
            if p.on == "known":
                rows.append((("control", pid), 3, self.cols[("point", pid)]))
        if prob.datum is not None:
            rows.append((("datum",), 2, self.anc[prob.datum]))
        return rows

    def sparsity(self, rows: list[Row]) -> lil_matrix:
        m = sum(n for _, n, _ in rows)
        S = lil_matrix((m, self.n), dtype=int)
        i = 0
        for _, n, cols in rows:
            for j in range(n):
                S.rows[i + j] = sorted(set(int(c) for c in cols))
                S.data[i + j] = [1] * len(S.rows[i + j])
            i += n
        return S

    def residuals(self, x: np.ndarray, rows: list[Row]) -> np.ndarray:
        """The whitened residuals of ``rows`` (their order); the marks of one photo in
        a row are projected together."""
        prob = self.prob
        cams = self.cameras(x)
        X = self.positions(x)
        out = []
        i, n_rows = 0, len(rows)
        while i < n_rows:
            what = rows[i][0]
            kind = what[0]
            if kind == "mark":
                k = what[1]
                j = i
                while j < n_rows and rows[j][0][0] == "mark" and rows[j][0][1] == k:
                    j += 1
                names = [rows[q][0][2] for q in range(i, j)]
                P = np.array([X[p] for p in names])
                uv = np.array([prob.photos[k].marks[p] for p in names], float)
                out.append((_mark_residuals(cams[k], P, uv) / prob.photos[k].sigma_px).ravel())
                i = j
                continue
            if kind == "vp":
                k, a = what[1], what[2]
                ph = prob.photos[k]
                out.append(
                    _vp_residual(cams[k], ph, a, self.intrinsics(x, ph.group), self.vpc[(k, a)])
                )
            elif kind == "ref":
                r = prob.references[what[1]]
                d = float(np.linalg.norm(X[r.points[0]] - X[r.points[1]]))
                s = r.sigma if r.sigma > 0 else 1e-4 * max(r.length, 1e-9)
                out.append(np.array([(d - r.length) / s]))
            elif kind == "prior":
                grp = prob.groups[what[1]]
                out.append(grp.sqrt_info @ (self.intrinsics(x, what[1]) - grp.x0))
            elif kind == "control":
                p = prob.points[what[1]]
                s = np.maximum(np.asarray(p.sigma_xyz or (0.0, 0.0, 0.0), float), 1e-6)
                out.append((X[what[1]] - np.asarray(p.xyz, float)) / s)
            elif prob.datum is not None:  # the datum (a gauge condition)
                out.append(X[prob.datum][:2] / DATUM_SIGMA_M)
            i += 1
        return np.concatenate(out) if out else np.zeros(0)


def _mark_residuals(cam: Camera, X: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """(N, 2) observed minus projected distorted pixels of points ``X`` (N, 3); a point
    behind the camera gets a large residual (the trust region steps back)."""
    Xc = (X - cam.C) @ cam.R.T
    z = Xc[:, 2]
    behind = z <= 1e-9
    xn = Xc[:, :2] / np.where(behind, 1.0, z)[:, None]
    r2 = np.sum(xn * xn, axis=1, keepdims=True)
    xd = xn * (1.0 + cam.k1 * r2 + cam.k2 * r2 * r2)
    pred = xd * cam.f + np.array([cam.cx, cam.cy])
    res: np.ndarray = uv - pred
    res[behind] = 1e6
    return res


VpConstants = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _vp_constants(vp: VanishingPoint) -> VpConstants:
    """(T, v, B^T, L^-1) of a fitted VP: conditioning, unit vector, tangent basis and the
    whitening of its tangent covariance ``L L^T``."""
    w, V = np.linalg.eigh(0.5 * (vp.cov_tangent + vp.cov_tangent.T))
    Linv = (V / np.sqrt(np.maximum(w, 1e-300))).T
    return vp.T, vp.v, vp.basis.T, Linv


def _vp_residual(
    cam: Camera, ph: BundlePhoto, axis: int, intr: np.ndarray, const: VpConstants
) -> np.ndarray:
    """Whitened tangent misfit of the VP fitted in the photo against ``K R e_axis``."""
    T, v0, Bt, Linv = const
    r = cam.R[:, axis]
    h = np.array([cam.f * r[0] + cam.cx * r[2], cam.f * r[1] + cam.cy * r[2], r[2]])
    v = T @ h
    v = v / np.sqrt(v @ v)
    if v @ v0 < 0:
        v = -v
    d = Bt @ (v - v0)
    G = ph.sensitivity.get(axis)
    if G is not None:  # the fitted VP moves with the intrinsics its lines were undistorted by
        d = d - G @ (intr - ph.x_ref)
    out: np.ndarray = Linv @ d
    return out


def adjust(prob: BundleProblem, x0: np.ndarray | None = None) -> BundleResult:
    """Solve the adjustment; raises GeometryError when it has no unique solution."""
    model = BundleModel(prob)
    rows = model.residual_rows()
    S = model.sparsity(rows)
    start = model.x0() if x0 is None else x0
    res = least_squares(
        lambda x: model.residuals(x, rows),
        start,
        jac="3-point",
        jac_sparsity=S,
        x_scale="jac",
        method="trf",
        xtol=1e-8,
        ftol=1e-8,
        gtol=1e-8,
        max_nfev=200,
        verbose=0,
    )
    x = res.x
    J = res.jac.toarray() if hasattr(res.jac, "toarray") else np.asarray(res.jac)
    N = J.T @ J
    # Jacobi-scaled normal matrix: its condition number does not depend on the units
    d = np.sqrt(np.maximum(np.diag(N), 1e-300))
    Ns = N / np.outer(d, d)
    try:
        lam = np.linalg.eigvalsh(Ns)
        cond = float(lam[-1] / lam[0]) if lam[0] > 0 else np.inf
    except np.linalg.LinAlgError:
        cond = np.inf
    if not np.isfinite(cond) or cond > 1e13:
        raise GeometryError(
            "adjustment_singular",
            "the photos and their marks do not fix every unknown (add shared points, a "
            "reference or a floor point)",
        )
    cov = np.linalg.inv(Ns) / np.outer(d, d)
    cov = 0.5 * (cov + cov.T)
    v = res.fun
    m = len(v)
    dof = m - model.n
    sigma0 = float(np.sqrt(v @ v / dof)) if dof > 0 else None
    # redundancy numbers of every observation: diag(I - J (J^T J)^-1 J^T)
    red = 1.0 - np.einsum("ij,jk,ik->i", J, cov, J)
    marks, refs = [], []
    i = 0
    for what, n, _ in rows:
        if what[0] == "mark":
            k, pid = what[1], what[2]
            s = prob.photos[k].sigma_px
            r = np.clip(red[i : i + n], 0.0, 1.0)
            w = np.where(r > 1e-9, v[i : i + n] / np.sqrt(np.maximum(r, 1e-300)), 0.0)
            T, crit = mark_test(v[i : i + n], J[i : i + n], cov)
            marks.append(MarkResidual(k, pid, v[i : i + n] * s, w, r, T, crit))
        elif what[0] == "ref":
            r_ = prob.references[what[1]]
            s = r_.sigma if r_.sigma > 0 else 1e-4 * max(r_.length, 1e-9)
            refs.append(float(v[i] * s))
        i += n
    return BundleResult(
        x, cov, sigma0, dof, model.cameras(x), model.positions(x), marks, refs, int(res.nfev)
    )


def output_jacobian(
    model: BundleModel,
    x: np.ndarray,
    fun: Callable[[np.ndarray], np.ndarray],
    wrap: np.ndarray | None = None,
) -> np.ndarray:
    """Forward-difference Jacobian of ``fun`` (outputs of the parameters; steps 1e-6 of
    each parameter's size, enough for a covariance); ``wrap``: mask of outputs that are
    angles in degrees (differences taken modulo 360)."""
    steps = 1e-6 * np.maximum(np.abs(x), 1.0)
    f0 = fun(x)
    cols = []
    for j in range(len(x)):
        e = np.zeros_like(x)
        e[j] = steps[j]
        d = fun(x + e) - f0
        if wrap is not None:
            d[wrap] = (d[wrap] + 180.0) % 360.0 - 180.0
        cols.append(d / steps[j])
    return np.stack(cols, axis=1)


def measurement_values(meas: list[MeasurementSpec], X: dict[str, np.ndarray]) -> list[float | None]:
    """The value of each measurement whose points all have a position (None otherwise)."""
    out: list[float | None] = []
    for m in meas:
        if all(q in X for q in m.points):
            out.append(float(measure(m.kind, [X[q] for q in m.points])))
        else:
            out.append(None)
    return out
