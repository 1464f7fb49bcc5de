"""Inputs of a solve: what the user gave (lines, points, references, known camera values).

All image positions are *distorted* pixels, as they appear in the photo (see the
conventions in :mod:`sv3dvision.core`); the solver undistorts them with k1, k2.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Point constraints: what plane/line a clicked image point lies on.
#   floor          Z = 0                                   (no 'through')
#   known          a control point with known world xyz     (xyz, sigma_xyz)
#   vertical_line  on the vertical line through a point     (through: id)   -> heights
#   vertical       on the vertical plane through two points (through: [id, id]) -> a wall
#   horizontal     on the plane Z = const through a point   (through: id)   -> a table top
#   X | Y | Z      on the plane X|Y|Z = const through a point (through: id)
CONSTRAINTS = ("floor", "known", "vertical_line", "vertical", "horizontal", "X", "Y", "Z")
MEASUREMENT_KINDS = ("distance", "height", "area", "angle")
CALIBRATION_MODES = ("auto", "3vp", "2vp")


@dataclass
class CameraProfileRef:
    """A camera profile a project uses (``sv3dvision calibrate``): its file (absolute in
    memory) and SHA-256, and a copy of its values: the photo size it is for, f and the
    principal point (px), k1, k2 and the (5, 5) covariance of (f, cx, cy, k1, k2) as nested
    tuples (px², px, 1)."""

    path: str
    sha256: str
    image_size: tuple[int, int]
    focal_px: float
    principal_point: tuple[float, float]
    k1: float
    k2: float
    covariance: tuple[tuple[float, ...], ...]
    rms_px: float | None = None


@dataclass
class CameraPrior:
    """What is known of the camera before the solve. ``None`` means "estimate it".

    focal_px : known focal length in pixels (EXIF, calibration) or None.
    principal_point : known (cx, cy) in pixels or None. In 2-VP mode an unknown principal
        point is taken as the image centre.
    k1, k2 : radial distortion (OpenCV model); known values, 0 when unknown.
    k_sigma : optional (σk1, σk2) of k1, k2 when they were estimated; propagated.
    mode : "auto" (3-VP when the three VPs are finite and well conditioned, else 2-VP),
        "3vp" or "2vp".
    focal_sigma_px : σ of a known ``focal_px`` that is a prior (EXIF); None: exact.
    focal_source : "typed", "exif" or None: where ``focal_px`` comes from (the report).
    profile : a camera profile the project uses (:class:`CameraProfileRef`); in a project
        its values replace focal_px, principal_point, k1, k2, k_sigma (None / 0 there);
        ``model.project.camera_prior`` expands it for the solve.
    intrinsics_cov : (5, 5) covariance (nested tuples) of (f, cx, cy, k1, k2) of a
        calibrated camera (a profile expanded: focal_px, principal_point, k1, k2 are its
        values); None: none.
    """

    focal_px: float | None = None
    principal_point: tuple[float, float] | None = None
    k1: float = 0.0
    k2: float = 0.0
    k_sigma: tuple[float, float] | None = None
    mode: str = "auto"
    focal_sigma_px: float | None = None
    intrinsics_cov: tuple[tuple[float, ...], ...] | None = None
    focal_source: str | None = None
    profile: CameraProfileRef | None = None


@dataclass
class PointSpec:
    """A named image point and the constraint that makes it 3-D.

    xy : (u, v) distorted pixels.
    on : one of :data:`CONSTRAINTS`.
    through : id (or two ids for ``vertical``) of the point(s) the constraint refers to.
    xyz, sigma_xyz : for ``on == "known"``: world coordinates (m) and their σ (m).
    """

    id: str
    xy: tuple[float, float]
    on: str = "floor"
    through: str | list[str] | None = None
    xyz: tuple[float, float, float] | None = None
    sigma_xyz: tuple[float, float, float] | None = None


@dataclass
class ReferenceSpec:
    """A known distance between two points: ``length`` ± ``sigma`` metres."""

    points: tuple[str, str]
    length: float
    sigma: float = 0.0


@dataclass
class MeasurementSpec:
    """A measurement asked for.

    kind : distance (2 points), height (2 points: foot, top; Z difference), area (>= 3
        points, a planar polygon in order), angle (3 points P, Q, R: angle at Q; or 4 points:
        angle between segments P1P2 and P3P4), degrees in [0, 180].
    """

    id: str
    kind: str
    points: list[str]


@dataclass
class SceneInputs:
    """Everything a solve needs; built by the model layer from a project.

    lines : {"X"|"Y"|"Z": (N, 4) array of (u1, v1, u2, v2)} in distorted pixels.
    line_weighting : "uniform" (hand-drawn, every endpoint has σ = line_sigma_px) or
        "length" (extracted segments).
    extracted_axes : axes whose lines came from the automatic extraction: their VP covariance
        is capped at the information of ``auto_uncertainty.N_INDEPENDENT`` segments (extracted
        segments share errors; hand-drawn lines are independent and keep the formal one).
    point_sigma_px : σ of a clicked point, pixels, each coordinate.
    vp_sigma0_floor_px : optional floor (px) of the residual σ0 of the extracted axes' VP
        fits (``auto_uncertainty.with_sigma0_floor``; e.g. ``SIGMA0_FLOOR_PX``), None: none.
    """

    width: int
    height: int
    lines: dict[str, np.ndarray] = field(default_factory=dict)
    line_weighting: str = "uniform"
    line_sigma_px: float = 1.0
    extracted_axes: tuple[str, ...] = ()
    camera: CameraPrior = field(default_factory=CameraPrior)
    point_sigma_px: float = 1.0
    points: dict[str, PointSpec] = field(default_factory=dict)
    references: list[ReferenceSpec] = field(default_factory=list)
    measurements: list[MeasurementSpec] = field(default_factory=list)
    vp_sigma0_floor_px: float | None = None
