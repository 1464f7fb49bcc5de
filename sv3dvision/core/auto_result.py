"""The result of the automatic analysis of one photo (:func:`~sv3dvision.core.auto.analyze_image`):
segments, their directions, VPs, lens, frame, calibration, the Atlanta world's extra
directions and the horizon with its interval. Pixels are as in :mod:`sv3dvision.core.auto`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .atlanta import HorizontalDirection
from .auto_horizon import result_horizon_edges
from .calibration import Calibration
from .clustering import ManhattanFrame
from .distortion import DistortionEstimate
from .horizon import HorizonEdges
from .problems import Problem
from .vanishing import VanishingPoint


@dataclass
class AutoResult:
    """Everything found in one image.

    width, height : image size px.
    segments : (N, 4) all segments (merged ones, then mini-segments), distorted px.
    labels : (N,) "X", "Y", "Z" or "outlier".
    is_mini : (N,) bool, mini-segments (kept apart from merging, used for distortion).
    vps : {"X"|"Y"|"Z": VanishingPoint} of the undistorted segments of each direction.
    distortion : DistortionEstimate (k1, k2 applied and their σ).
    frame : ManhattanFrame of the joint fit (f, principal point, directions) or None.
    calibration : Calibration from ``vps`` (:func:`~sv3dvision.core.calibration.calibrate`) or None.
    extra_vps : [HorizontalDirection] the horizontal directions besides X and Y (an Atlanta
        world's other streets, :mod:`.atlanta`), strongest first; ``segments`` index
        ``segments`` above (merged ones come first).
    horizon : (3,) homogeneous line (a, b, c), ``a u + b v + c = 0``, undistorted px,
        ``(a, b)`` unit; None when unknown. ``horizon_edges`` (a property): its heights at
        the left and right edges with their covariance (:mod:`.horizon`,
        :func:`~.auto_horizon.result_horizon_edges`).
    confidence : how far the frame can be trusted within its σ (0..1), the smaller of two
        chi-square probabilities (:func:`~.auto_horizon.frame_check`): (1) the agreement of
        two horizons that rest on different assumptions, the camera's ``K^-T d_Z`` (its f
        from X and Y being orthogonal) and the one fitted to the horizontal VPs given the
        vertical (no orthogonality); below :data:`~.auto_horizon.MIN_CONFIDENCE` the warning
        ``frame_inconsistent``;
        (2) the scatter of the horizontal VPs about the fitted horizon; below it the warning
        ``horizon_scatter``. The horizon's covariance is widened to cover either
        (``horizon_widen``). None when unknown (no calibration or no fitted horizon).
    timings : seconds per stage and ``total``.
    counts : numbers of segments (raw, merged, mini, per direction, outliers).
    params : the parameter values actually used.
    problems : list of Problem (errors and warnings).
    """

    width: int
    height: int
    segments: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    labels: list[str] = field(default_factory=list)
    is_mini: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    vps: dict[str, VanishingPoint] = field(default_factory=dict)
    distortion: DistortionEstimate = field(default_factory=DistortionEstimate)
    frame: ManhattanFrame | None = None
    calibration: Calibration | None = None
    extra_vps: list[HorizontalDirection] = field(default_factory=list)
    horizon: np.ndarray | None = None
    confidence: float | None = None
    # factor (>= 1) on the fitted horizon's covariance covering that disagreement
    horizon_widen: float = 1.0
    timings: dict[str, float] = field(default_factory=dict)
    counts: dict[str, Any] = field(default_factory=dict)
    params: dict[str, Any] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not any(p.severity == "error" for p in self.problems)

    @property
    def horizon_edges(self) -> HorizonEdges:
        """The horizon's heights at u = 0 and u = W - 1 with their covariance (or the reason
        there is none); computed when asked (a few µs), from the same sources as ``horizon``."""
        return result_horizon_edges(self)

    @property
    def k1(self) -> float:
        return self.distortion.k1

    @property
    def k2(self) -> float:
        return self.distortion.k2
