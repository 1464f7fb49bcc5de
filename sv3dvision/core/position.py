"""Camera position and scale by Gauss–Markov least squares (the paper's Eq. 6).

With K and R known, every constrained point is a function of the camera centre ``C``
(:func:`sv3dvision.core.points.reconstruct_points`). The observations are

* reference distances ``L_i ± σ_i`` between two reconstructed points, and
* control points (``known``): their clicked pixel, compared with the projection of the
  known world position (collinearity), ± σ of a clicked point.

Datum: without control points the horizontal position is free; the world origin is then
put at the first point of the first reference, moved onto the floor plane (X = Y = 0
there), so ``C = h · (c_x, c_y, 1)`` with the camera height ``h`` the only unknown. With
control points all three coordinates of ``C`` are adjusted.

The adjustment is solved by Gauss–Newton with numerical derivatives (3 unknowns at most),
and reports residuals, the a-posteriori ``σ0`` (unit weight) and the redundancy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .points import project_points, reconstruct_points
from .problems import GeometryError
from .propagation import numeric_jacobian
from .scene import PointSpec, ReferenceSpec


@dataclass
class Adjustment:
    """Outcome of the position adjustment.

    C : camera centre (m). residuals : per observation (reference: m; control: px).
    sigma0 : a-posteriori σ of unit weight (None without redundancy). dof : redundancy.
    """

    C: np.ndarray
    residuals: list[dict[str, Any]] = field(default_factory=list)
    sigma0: float | None = None
    dof: int = 0


def _ref_weight(ref: ReferenceSpec) -> float:
    s = ref.sigma if ref.sigma and ref.sigma > 0 else 1e-4 * max(ref.length, 1e-9)
    return 1.0 / s


def adjust_position(
    rays: dict[str, np.ndarray],
    points: dict[str, PointSpec],
    order: list[str],
    references: list[ReferenceSpec],
    controls: dict[str, np.ndarray],
    K: np.ndarray,
    R: np.ndarray,
    point_sigma_px: float,
    control_uv: dict[str, np.ndarray],
) -> Adjustment:
    """Camera centre from references and control points (see module doc)."""
    if not references and len(controls) < 2:
        raise GeometryError(
            "no_scale",
            "no reference distance (or two control points): position and scale are unknown",
        )
    if controls:

        def camera(p: np.ndarray) -> np.ndarray:
            return np.asarray(p, float)

        p0 = _initial_centre(rays, points, order, references, controls, K, R)
    else:
        # datum: first reference's first point at X = Y = 0
        first = references[0].points[0]
        X1 = reconstruct_points(np.array([0.0, 0.0, 1.0]), rays, points, order)
        c_tilde = np.array([-X1[first][0], -X1[first][1], 1.0])

        def camera(p: np.ndarray) -> np.ndarray:
            out: np.ndarray = p[0] * c_tilde
            return out

        # closed form in the unit world: distance scales with the height
        d1 = np.array([np.linalg.norm(X1[r.points[1]] - X1[r.points[0]]) for r in references])
        w = np.array([_ref_weight(r) ** 2 for r in references])
        L = np.array([r.length for r in references])
        if np.any(d1 < 1e-12):
            raise GeometryError(
                "zero_reference", "a reference distance joins two coincident points"
            )
        p0 = np.array([np.sum(w * L * d1) / np.sum(w * d1 * d1)])

    def residuals(p: np.ndarray) -> np.ndarray:
        C = camera(p)
        X = reconstruct_points(C, rays, points, order, controls)
        res = [
            (np.linalg.norm(X[r.points[1]] - X[r.points[0]]) - r.length) * _ref_weight(r)
            for r in references
        ]
        for pid, xyz in controls.items():
            uv = project_points(xyz[None, :], K, R, C)[0]
            res.extend((uv - control_uv[pid]) / point_sigma_px)
        return np.array(res)

    p = p0.astype(float)
    # without control points the weighted closed form above is already the LS solution
    for _ in range(20 if controls else 0):
        r = residuals(p)
        J = numeric_jacobian(residuals, p, 1e-7 * max(1.0, float(np.abs(p).max())))
        step, *_ = np.linalg.lstsq(J, -r, rcond=None)
        p = p + step
        if np.linalg.norm(step) < 1e-12 * max(1.0, float(np.linalg.norm(p))):
            break
    if controls and np.linalg.matrix_rank(J, tol=1e-9 * max(1.0, float(np.abs(J).max()))) < len(p):
        raise GeometryError(
            "no_scale", "the references and control points do not fix the camera position"
        )
    C = camera(p)
    r = residuals(p)
    n, u = len(r), len(p)
    dof = n - u
    X = reconstruct_points(C, rays, points, order, controls)
    out: list[dict[str, Any]] = []
    for ref in references:
        comp = float(np.linalg.norm(X[ref.points[1]] - X[ref.points[0]]))
        out.append(
            {
                "kind": "reference",
                "points": list(ref.points),
                "given": ref.length,
                "computed": comp,
                "residual": comp - ref.length,
            }
        )
    for pid, xyz in controls.items():
        uv = project_points(xyz[None, :], K, R, C)[0]
        out.append(
            {"kind": "control", "point": pid, "residual_px": (uv - control_uv[pid]).tolist()}
        )
    sigma0 = float(np.sqrt(r @ r / dof)) if dof > 0 else None
    return Adjustment(C=C, residuals=out, sigma0=sigma0, dof=dof)


def _initial_centre(
    rays: dict[str, np.ndarray],
    points: dict[str, PointSpec],
    order: list[str],
    references: list[ReferenceSpec],
    controls: dict[str, np.ndarray],
    K: np.ndarray,
    R: np.ndarray,
) -> np.ndarray:
    """Start for the control-point adjustment: scale from references (or two controls),
    translation from the first control point."""
    X1 = (
        reconstruct_points(np.array([0.0, 0.0, 1.0]), rays, points, order, {})
        if not _uses_controls(points)
        else None
    )
    ids = list(controls)
    d0 = rays[ids[0]]
    if references and X1 is not None:
        r = references[0]
        h = r.length / max(float(np.linalg.norm(X1[r.points[1]] - X1[r.points[0]])), 1e-12)
    elif len(ids) >= 2:
        # two rays from one centre through two known points: depth along the first ray
        a, b = controls[ids[0]], controls[ids[1]]
        d1 = rays[ids[1]]
        ang = np.arccos(np.clip(d0 @ d1, -1, 1))
        h = float(np.linalg.norm(b - a)) / max(float(np.sin(ang)), 1e-9)  # rough range
        start: np.ndarray = a - h * d0
        return start
    else:
        h = 1.5
    xyz = controls[ids[0]]
    if abs(d0[2]) > 1e-6 and xyz[2] < h:
        t = (xyz[2] - h) / d0[2]
        return np.array([xyz[0] - t * d0[0], xyz[1] - t * d0[1], h])
    return xyz - 3.0 * d0


def _uses_controls(points: dict[str, PointSpec]) -> bool:
    return any(p.on == "known" for p in points.values())
