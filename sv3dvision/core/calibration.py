"""Camera self-calibration from vanishing points (the paper's Eq. 1–2).

Three finite, mutually orthogonal VPs ``v1, v2, v3`` (undistorted pixels):
    * the principal point ``p`` is the orthocentre of the VP triangle;
    * ``f^2 = -(v_i - p) . (v_j - p)`` for any pair (orthogonality of ``K^-1 v_i``).
Two finite VPs (the third at or near infinity, e.g. a level camera):
    * ``p`` is given; or, when the third VP is exactly at infinity, the foot of the
      perpendicular from the image centre on the line ``v1 v2`` (``p`` must lie on that
      line); otherwise the image centre;
    * ``f^2 = -(v1 - p) . (v2 - p)``.
Known intrinsics (EXIF, a calibration, the user) replace the estimated values; with ``f``
known and ``p`` unknown in 2-VP mode, ``p`` is the point of the circle
``(v1 - p).(v2 - p) = -f^2`` nearest the image centre.

Degenerate geometry (obtuse triangle, imaginary focal length, VPs too few or at infinity)
raises :class:`~sv3dvision.core.problems.GeometryError`; :func:`calibrate` turns it into data.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .camera import Camera
from .frames import intrinsic_matrix, unit
from .horizon import edge_values
from .orientation import axis_tilt_swing, rotation_from_vanishing_points
from .problems import GeometryError, Problem
from .scene import CameraPrior
from .vanishing import VanishingPoint

# A VP whose camera ray makes less than ~5.7 deg with the image plane is "near infinity":
# the orthocentre construction becomes ill-conditioned (used when no covariance is known).
NEAR_INFINITY_DZ = 0.1
# σ of an *assumed* principal point (image centre) per coordinate, as a fraction of the
# larger image side: real lenses sit within ~1-2 % of the centre. It enters the propagation,
# so 2-VP results carry the uncertainty of their assumption.
ASSUMED_PP_SIGMA_FRACTION = 0.015


# a finite VP farther than this many image sizes from the centre is "near infinity" when a
# construction fails, so the message can name the cause
FAR_VP_FACTOR = 50.0
# two VPs closer than this angle on the pseudo-calibrated sphere are the same direction
COINCIDENT_VP_DEG = 1.0


def check_distinct_vps(hs: dict[str, np.ndarray], width: int, height: int) -> None:
    """Raise GeometryError("vps_coincide") when two VPs are (nearly) the same point, i.e. the
    lines of two directions point the same way (usually lines assigned to the wrong axis)."""
    from .frames import conditioning_matrix

    T = conditioning_matrix(width, height)
    us = {a: unit(T @ h) for a, h in hs.items()}
    axes = list(us)
    for i, a in enumerate(axes):
        for b in axes[i + 1 :]:
            ang = np.degrees(np.arccos(min(1.0, abs(float(us[a] @ us[b])))))
            if ang < COINCIDENT_VP_DEG:
                raise GeometryError(
                    "vps_coincide",
                    f"the {a} and {b} vanishing points (nearly) coincide: the lines of the two "
                    "directions are parallel in the image; check which direction each line "
                    "belongs to",
                )


def assumed_pp_sigma(width: int, height: int) -> float:
    """σ (px) of the principal point assumed at the image centre in 2-VP mode."""
    return ASSUMED_PP_SIGMA_FRACTION * max(width, height)


def principal_point_orthocentre(v1: np.ndarray, v2: np.ndarray, v3: np.ndarray) -> np.ndarray:
    """Orthocentre ``(2,)`` of the triangle of three finite VPs (pixels).

    Solves ``(p - v1).(v2 - v3) = 0`` and ``(p - v2).(v1 - v3) = 0``.

    >>> principal_point_orthocentre(np.array([0., 0.]), np.array([4., 0.]), np.array([1., 3.]))
    array([1., 1.])
    """
    (x1, y1), (x2, y2), (x3, y3) = (map(float, v) for v in (v1, v2, v3))
    # 2x2 system A p = b by Cramer's rule, in plain floats (it runs in every Jacobian column)
    a00, a01, a10, a11 = x2 - x3, y2 - y3, x1 - x3, y1 - y3
    b0, b1 = x1 * a00 + y1 * a01, x2 * a10 + y2 * a11
    det = a00 * a11 - a01 * a10
    if abs(det) < 1e-12 * (a00 * a00 + a01 * a01 + a10 * a10 + a11 * a11 + 1e-300):
        raise GeometryError("collinear_vps", "the three vanishing points are collinear")
    return np.array([(b0 * a11 - a01 * b1) / det, (a00 * b1 - b0 * a10) / det])


def is_acute_triangle(v1: np.ndarray, v2: np.ndarray, v3: np.ndarray) -> bool:
    """True when every angle of the VP triangle is below 90 deg (required for 3 orthogonal VPs)."""
    pts = [tuple(map(float, v)) for v in (v1, v2, v3)]
    for i in range(3):
        (ax, ay), (bx, by), (cx, cy) = pts[i], pts[(i + 1) % 3], pts[(i + 2) % 3]
        if (bx - ax) * (cx - ax) + (by - ay) * (cy - ay) <= 0:
            return False
    return True


def focal_from_vanishing_points(v1: np.ndarray, v2: np.ndarray, pp: np.ndarray) -> float:
    """Focal length (px) from two finite orthogonal VPs and the principal point.

    ``f = sqrt(-(v1 - p).(v2 - p))``; raises GeometryError when the product is not negative
    (the VPs and p are not consistent with orthogonal directions: imaginary focal length).

    >>> round(focal_from_vanishing_points(np.array([-1000., 0.]), np.array([1000., 0.]), np.zeros(2)), 6)
    1000.0
    """
    q = -(np.asarray(v1, float) - pp) @ (np.asarray(v2, float) - pp)
    if not q > 0:
        raise GeometryError(
            "focal_imaginary",
            "the vanishing points give an imaginary focal length "
            "(they are not images of orthogonal directions for this principal point)",
        )
    return float(np.sqrt(q))


def foot_on_line(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Orthogonal projection of point ``p`` on the line through ``a`` and ``b``."""
    d = b - a
    return a + d * ((p - a) @ d) / (d @ d)


def principal_point_on_circle(
    v1: np.ndarray, v2: np.ndarray, f: float, centre: np.ndarray
) -> np.ndarray:
    """Point p nearest ``centre`` with ``(v1 - p).(v2 - p) = -f^2`` (known f, 2 VPs)."""
    m = 0.5 * (v1 + v2)
    rho2 = 0.25 * (v2 - v1) @ (v2 - v1) - f * f
    if rho2 < 0:
        raise GeometryError(
            "focal_inconsistent",
            "the known focal length is too long for these two vanishing points",
        )
    d = centre - m
    n = np.linalg.norm(d)
    u = d / n if n > 1e-12 else unit(np.array([-(v2 - v1)[1], (v2 - v1)[0]]))
    return m + np.sqrt(rho2) * u


@dataclass
class Calibration:
    """Result of a calibration: intrinsics, orientation, the mode used, and problems.

    f : focal length px; cx, cy : principal point px; R : world-to-camera rotation.
    mode : "3vp", "2vp" or "known" (both intrinsics given).
    cov_intrinsics : (3, 3) covariance of (f, cx, cy), zeros for locked values.
    cov_angles : (3, 3) covariance of (axis, tilt, swing) in deg^2.
    used_axes : the VP axes used for the intrinsics.
    horizon_values : (3,) the horizon's edge heights and denominator
        (:func:`~sv3dvision.core.horizon.edge_values`) of this camera, or None;
        cov_horizon : their (3, 3) covariance, propagated with the rest.
    """

    f: float
    cx: float
    cy: float
    R: np.ndarray
    mode: str
    used_axes: tuple[str, ...] = ()
    cov_intrinsics: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    cov_angles: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    problems: list[Problem] = field(default_factory=list)
    horizon_values: np.ndarray | None = None
    cov_horizon: np.ndarray | None = None

    @property
    def K(self) -> np.ndarray:
        return intrinsic_matrix(self.f, self.cx, self.cy)

    @property
    def camera(self) -> Camera:
        """The calibrated :class:`~sv3dvision.core.camera.Camera` (no centre: no scale)."""
        return Camera(self.f, self.cx, self.cy, self.R)

    @property
    def angles_deg(self) -> tuple[float, float, float]:
        return axis_tilt_swing(self.R)


def _pixel(h: np.ndarray) -> np.ndarray | None:
    return None if abs(h[2]) < 1e-12 * np.sqrt(h @ h) else h[:2] / h[2]


def choose_mode(hs: dict[str, np.ndarray], width: int, height: int, prior: CameraPrior) -> str:
    """Decide 3-VP or 2-VP for ``prior.mode == "auto"`` from the VPs' homogeneous pixels."""
    if prior.mode in ("3vp", "2vp"):
        return prior.mode
    if len(hs) < 3 or any(_pixel(h) is None for h in hs.values()):
        return "2vp"
    # rough camera: 2-VP focal with the centre as principal point, or image diagonal
    c = np.array([(width - 1) / 2.0, (height - 1) / 2.0])
    f = prior.focal_px or float(np.hypot(width, height))
    pts = {a: _pixel(h) for a, h in hs.items()}
    if prior.focal_px is None:
        try:
            a, b = _two_most_finite(pts, c)
            f = focal_from_vanishing_points(pts[a], pts[b], c)
        except GeometryError:
            pass
    for a, p in pts.items():
        d = unit(np.array([(p[0] - c[0]) / f, (p[1] - c[1]) / f, 1.0]))
        if abs(d[2]) < NEAR_INFINITY_DZ:
            return "2vp"
    return "3vp"


def intrinsics_from_vps(
    hs: dict[str, np.ndarray],
    width: int,
    height: int,
    prior: CameraPrior,
    mode: str,
    centre_offset=None,
    check: bool = True,
) -> tuple[float, float, float, tuple[str, ...]]:
    """(f, cx, cy, axes used) from homogeneous pixel VPs ``{"X": (3,), ...}``.

    ``centre_offset`` moves the assumed image centre (for propagating its uncertainty).
    ``check=False`` skips :func:`check_distinct_vps` (the propagation's perturbed calls: the
    VPs were checked once, unperturbed). Raises GeometryError for degenerate geometry.
    """
    centre = np.array([(width - 1) / 2.0, (height - 1) / 2.0])
    if centre_offset is not None:
        centre = centre + np.asarray(centre_offset, float)
    f_known, pp_known = prior.focal_px, prior.principal_point
    if f_known is not None and pp_known is not None:
        return float(f_known), float(pp_known[0]), float(pp_known[1]), ()
    if check:
        check_distinct_vps(hs, width, height)
    pix = {a: _pixel(h) for a, h in hs.items()}
    finite = {a: p for a, p in pix.items() if p is not None}
    far = [
        a
        for a, p in finite.items()
        if math.hypot(p[0] - centre[0], p[1] - centre[1]) > FAR_VP_FACTOR * max(width, height)
    ]
    if mode == "3vp":
        at_inf = [a for a in hs if a not in finite]
        if len(finite) < 3:
            raise GeometryError(
                "vp_at_infinity",
                f"the {' and '.join(at_inf) or 'third'} vanishing point is at infinity (its lines "
                "are parallel in the image): 3-VP calibration needs three finite vanishing "
                "points; use 2-VP mode",
            )
        v1, v2, v3 = finite["X"], finite["Y"], finite["Z"]
        if not is_acute_triangle(v1, v2, v3):
            if far:
                raise GeometryError(
                    "vp_at_infinity",
                    f"the {' and '.join(far)} vanishing point is at or near infinity (its lines are "
                    "parallel in the image), so the vanishing-point triangle is degenerate; "
                    "use 2-VP mode",
                )
            raise GeometryError(
                "obtuse_triangle",
                "the vanishing-point triangle is not acute, so the three directions "
                "cannot be orthogonal; check the line assignment",
            )
        if pp_known is not None:
            pp = np.asarray(pp_known, float)
        else:
            pp = principal_point_orthocentre(v1, v2, v3)
        if f_known is not None:
            return float(f_known), float(pp[0]), float(pp[1]), ("X", "Y", "Z")
        if pp_known is None:
            px, py = float(pp[0]), float(pp[1])
            f2 = [
                -(
                    (finite[a][0] - px) * (finite[b][0] - px)
                    + (finite[a][1] - py) * (finite[b][1] - py)
                )
                for a, b in (("X", "Y"), ("Y", "Z"), ("X", "Z"))
            ]
            if min(f2) <= 0:
                raise GeometryError(
                    "focal_imaginary", "the vanishing points give an imaginary focal length"
                )
            return float(np.sqrt(np.mean(f2))), float(pp[0]), float(pp[1]), ("X", "Y", "Z")
        a, b = _two_most_finite(finite, pp)
        return (
            focal_from_vanishing_points(finite[a], finite[b], pp),
            float(pp[0]),
            float(pp[1]),
            (a, b),
        )
    # 2-VP
    if len(finite) < 2:
        at_inf = [a for a in hs if a not in finite]
        raise GeometryError(
            "too_few_finite_vps",
            f"the {' and '.join(at_inf)} vanishing points are at infinity (their lines are "
            "parallel in the image): the focal length needs at least two finite vanishing "
            "points",
        )
    ref = np.asarray(pp_known, float) if pp_known is not None else centre
    a, b = _two_most_finite(finite, ref)
    v1, v2 = finite[a], finite[b]
    if pp_known is not None:
        pp = np.asarray(pp_known, float)
    elif f_known is not None:
        pp = principal_point_on_circle(v1, v2, float(f_known), centre)
        return float(f_known), float(pp[0]), float(pp[1]), (a, b)
    else:
        # p lies on the line v1 v2 only when the third VP is exactly at infinity; a third VP
        # that is merely far (a slightly tilted camera) leaves p off that line, so then the
        # assumed centre itself is used (its σ is propagated)
        others = [x for x in hs if x not in (a, b)]
        third_at_infinity = bool(others) and all(pix[x] is None for x in others)
        pp = foot_on_line(centre, v1, v2) if third_at_infinity else centre
    if f_known is not None:
        return float(f_known), float(pp[0]), float(pp[1]), (a, b)
    try:
        f = focal_from_vanishing_points(v1, v2, pp)
    except GeometryError:
        used_far = [x for x in (a, b) if x in far]
        if used_far:
            raise GeometryError(
                "vp_at_infinity",
                f"the {' and '.join(used_far)} vanishing point is at or near infinity (its lines "
                "are parallel in the image): the focal length cannot be found from it",
            ) from None
        raise GeometryError(
            "focal_imaginary",
            f"the {a} and {b} vanishing points give an imaginary focal length: seen from the "
            "principal point they lie on the same side, which orthogonal directions never do; "
            "usually the lines of one direction are nearly parallel in the image (a vanishing "
            "point near infinity) or assigned to the wrong direction",
        ) from None
    return float(f), float(pp[0]), float(pp[1]), (a, b)


def _two_most_finite(finite: dict[str, np.ndarray], ref: np.ndarray) -> tuple[str, str]:
    order = sorted(finite, key=lambda a: math.hypot(finite[a][0] - ref[0], finite[a][1] - ref[1]))
    a, b = order[0], order[1]
    return tuple(sorted((a, b), key="XYZ".index))  # type: ignore[return-value]


def camera_from_vps(
    hs: dict[str, np.ndarray],
    width: int,
    height: int,
    prior: CameraPrior,
    mode: str | None = None,
    centre_offset=None,
    check: bool = True,
) -> VpCamera:
    """Intrinsics and rotation from homogeneous pixel VPs; the function propagation differentiates.

    Args:
        hs: {axis: (3,) homogeneous undistorted pixel VP}, two or three axes.
        width, height: image size (px). prior: what is known of the camera.
        mode: "3vp", "2vp" or None (chosen by :func:`choose_mode`).
        centre_offset: (2,) shift of the assumed image centre (px), for its propagation.
        check: see :func:`intrinsics_from_vps`.

    Returns:
        :class:`VpCamera`: the camera (f, cx, cy, R; no centre, no distortion), the mode
        ("known" when f and the principal point were given) and the axes used.
        Raises GeometryError.
    """
    mode = mode or choose_mode(hs, width, height, prior)
    f, cx, cy, used = intrinsics_from_vps(hs, width, height, prior, mode, centre_offset, check)
    if not (np.isfinite(f) and f > 0):
        raise GeometryError("focal_invalid", "the focal length is not a positive number")
    Kinv = np.array([[1.0 / f, 0.0, -cx / f], [0.0, 1.0 / f, -cy / f], [0.0, 0.0, 1.0]])
    dirs = {a: unit(Kinv @ h) for a, h in hs.items()}
    R = rotation_from_vanishing_points(dirs)
    if prior.focal_px is not None and prior.principal_point is not None:
        mode = "known"
    return VpCamera(Camera(f, cx, cy, R), mode, used)


@dataclass(frozen=True)
class VpCamera:
    """What :func:`camera_from_vps` returns: ``camera`` (intrinsics and rotation), the
    calibration ``mode`` and the VP axes ``used`` for the intrinsics."""

    camera: Camera
    mode: str
    used: tuple[str, ...]


def pp_is_assumed(prior: CameraPrior, mode: str) -> bool:
    """True when the principal point is neither known nor estimated (2-VP, image centre)."""
    return mode == "2vp" and prior.principal_point is None


def calibration_covariance(
    vps: dict[str, VanishingPoint],
    width: int,
    height: int,
    prior: CameraPrior,
    mode: str,
    with_horizon: bool = False,
):
    """Camera of ``mode`` and the (6, 6) covariance of (f, cx, cy, axis, tilt, swing) by
    first-order propagation of the VP covariances (and of the σ of an assumed principal
    point in 2-VP mode). Returns (:class:`VpCamera`, C). Raises GeometryError.

    ``with_horizon``: C is (9, 9), the last three being the horizon's edge heights and their
    denominator, :func:`~sv3dvision.core.horizon.edge_values` (same Jacobian: no extra solve)."""
    from .propagation import numeric_jacobian  # local: propagation imports nothing from here

    hs = {a: vp.h for a, vp in vps.items()}
    cam = camera_from_vps(hs, width, height, prior, mode)
    R = cam.camera.R
    axes = list(vps)
    assumed = pp_is_assumed(prior, mode)
    n = 2 * len(axes) + (2 if assumed else 0)
    ref_angles = axis_tilt_swing(R)

    h_of = [_perturbed_h(vps[a]) for a in axes]

    def fun(x):
        hh = {a: h_of[k](x[2 * k : 2 * k + 2]) for k, a in enumerate(axes)}
        off = x[-2:] if assumed else None
        c = camera_from_vps(hh, width, height, prior, mode, off, check=False).camera
        out = [c.f, c.cx, c.cy, *_unwrap(axis_tilt_swing(c.R), ref_angles)]
        if with_horizon:
            out.extend(edge_values(c.f, c.cx, c.cy, c.R, width))
        return np.array(out)

    steps = np.array([1e-6] * (2 * len(axes)) + ([1e-3, 1e-3] if assumed else []))
    # forward differences (n + 1 calls, not 2 n): the steps are ~1e-6 of the scale of the VP
    # directions, and this runs twice per automatic analysis (3-VP and 2-VP are compared)
    J = numeric_jacobian(fun, np.zeros(n), steps, central=False)
    S = np.zeros((n, n))
    for k, a in enumerate(axes):
        S[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = vps[a].cov_tangent
    if assumed:
        S[-2:, -2:] = np.eye(2) * assumed_pp_sigma(width, height) ** 2
    return cam, J @ S @ J.T


def focal_sigma(
    vps: dict[str, VanishingPoint], width: int, height: int, prior: CameraPrior, mode: str
) -> float:
    """σ (px) of the focal length of ``mode``. Raises GeometryError when the mode fails."""
    return float(np.sqrt(calibration_covariance(vps, width, height, prior, mode)[1][0, 0]))


def _select(vps, width, height, prior):
    """(mode, its (camera, covariance) or None): the more precise of 3-VP and 2-VP in auto mode."""
    if prior.mode in ("3vp", "2vp"):
        return prior.mode, None
    hs = {a: vp.h for a, vp in vps.items()}
    if len(hs) < 3 or any(_pixel(h) is None for h in hs.values()) or prior.focal_px is not None:
        return choose_mode(hs, width, height, prior), None
    try:
        r3 = calibration_covariance(vps, width, height, prior, "3vp", with_horizon=True)
    except GeometryError:
        return "2vp", None
    try:
        r2 = calibration_covariance(vps, width, height, prior, "2vp", with_horizon=True)
    except GeometryError:
        return "3vp", r3
    return ("3vp", r3) if r3[1][0, 0] <= r2[1][0, 0] else ("2vp", r2)


def select_mode(vps: dict[str, VanishingPoint], width: int, height: int, prior: CameraPrior) -> str:
    """3-VP or 2-VP for ``prior.mode == "auto"``: the mode whose focal length is more precise,
    given the VP covariances and the σ of an assumed principal point. A far (but finite)
    VP makes the orthocentre uncertain, and then 2-VP wins; otherwise 3-VP is preferred."""
    return _select(vps, width, height, prior)[0]


def calibrate(
    vps: dict[str, VanishingPoint], width: int, height: int, prior: CameraPrior | None = None
) -> Calibration | Problem:
    """Calibrate the camera from estimated VPs; covariances by first-order propagation of
    the VP covariances. Returns a :class:`Calibration` or, for degenerate input, a Problem."""
    prior = prior or CameraPrior()
    try:
        mode0, done = _select(vps, width, height, prior)
        vc, C = done or calibration_covariance(vps, width, height, prior, mode0, with_horizon=True)
        c, mode, used = vc.camera, vc.mode, vc.used
        f, cx, cy, R = c.f, c.cx, c.cy, c.R
        cal = Calibration(
            f,
            cx,
            cy,
            R,
            mode,
            used,
            C[:3, :3],
            C[3:6, 3:6],
            horizon_values=edge_values(f, cx, cy, R, width),
            cov_horizon=C[6:9, 6:9],
        )
        if prior.mode == "auto" and mode == "2vp" and len(vps) == 3:
            cal.problems.append(
                Problem(
                    "vp_near_infinity",
                    "one vanishing point is at or near infinity, or too uncertain for the "
                    "3-VP construction; the principal point is assumed (2-VP calibration)",
                    None,
                    "warning",
                )
            )
        return cal
    except GeometryError as e:
        return e.problem


def _perturbed_h(vp: VanishingPoint):
    """``d -> homogeneous_pixel_vp(vp.perturbed(d), vp.T)``, the tangent basis computed once."""
    from .vanishing import homogeneous_pixel_vp

    v, B, T = vp.v, vp.basis, vp.T

    def h_of(d):
        return homogeneous_pixel_vp(unit(v + B @ d), T)

    return h_of


def _unwrap(angles, ref):
    """Angles (deg) moved by multiples of 360 next to ``ref`` (for finite differences)."""
    return [
        a + 360.0 * round((r - a) / 360.0) for a, r in zip(angles, ref)
    ]  # half to even, as np.round
