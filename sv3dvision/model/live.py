"""Fast re-evaluation of points and measurements with the camera held fixed.

A full solve (:func:`sv3dvision.core.solve.solve_scene`) re-fits the vanishing points and
propagates every covariance by a numerical Jacobian: hundreds of milliseconds. While the
user drags a clicked point, the vanishing lines do not change, so the intrinsics, the
rotation and k1, k2 of the last full solve still hold; only the rays of the points change,
and with them the camera position (when the point is in a reference), the 3-D points and
the measured values. :class:`LiveEvaluator` recomputes exactly those with the core's own
functions (same datum, same adjustment), in a few milliseconds. The σ shown meanwhile are
those of the last full solve; the caller re-solves when the gesture ends.

The same evaluation gives the value of every repeated *take* of a measurement (the take's
image positions substituted for the current ones) and their validation statistics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..core.frames import undistort_pixels
from ..core.measurements import N_POINTS, measure
from ..core.points import dependency_order, ray_directions, reconstruct_points
from ..core.position import adjust_position
from ..core.problems import GeometryError
from ..core.scene import PointSpec, ReferenceSpec
from ..core.solve import Solution
from ..core.statistics import RepeatStatistics, repeat_statistics
from .project import Measurement, Project, as_pair

XY = tuple[float, float]


@dataclass
class LiveResult:
    """World positions (m) of the points and values of the measurements (None where they
    cannot be formed, e.g. no scale or a ray that misses its plane). ``C`` is the camera
    centre (None without scale)."""

    C: np.ndarray | None
    points: dict[str, np.ndarray] = field(default_factory=dict)
    values: dict[str, float | None] = field(default_factory=dict)
    error: str | None = None


@dataclass
class TakeSummary:
    """The takes of one measurement: each take's value (None if it cannot be evaluated) and,
    with two or more values, the statistics of :func:`repeat_statistics` (with the
    measurement's reference value, when typed)."""

    values: list[float | None]
    statistics: RepeatStatistics | None


def _point_specs(project: Project, overrides: dict[str, XY] | None) -> dict[str, PointSpec]:
    specs = {}
    for name, p in project.points.items():
        xy = overrides.get(name, p.xy) if overrides else p.xy
        if xy is None:  # not seen in photo 0 (a multi-photo project), as in scene_inputs
            continue
        through = (
            p.through if (p.through is None or isinstance(p.through, str)) else list(p.through)
        )
        specs[name] = PointSpec(
            name, (float(xy[0]), float(xy[1])), p.on, through, p.xyz, p.sigma_xyz
        )
    return specs


class LiveEvaluator:
    """Points and measurements for new image positions, with the camera of ``solution``.

    ``solution`` must have a camera (K, R, k1, k2); :attr:`usable` is False otherwise and
    :meth:`evaluate` then returns no values.
    """

    def __init__(self, solution: Solution | None):
        cam = solution.camera if solution is not None else None
        self.usable = cam is not None
        if cam is not None:
            self.f, self.cx, self.cy = cam.f, cam.cx, cam.cy
            self.k1, self.k2 = cam.k1, cam.k2
            self.R = np.asarray(cam.R, float)
            self.K = cam.K

    def evaluate(
        self,
        project: Project,
        overrides: dict[str, XY] | None = None,
        measurements: list[Measurement] | None = None,
    ) -> LiveResult:
        """Evaluate ``measurements`` (default: all of the project) with the image positions
        of ``project`` except those in ``overrides`` (name -> distorted pixel)."""
        measurements = project.measurements if measurements is None else measurements
        empty: dict[str, float | None] = {m.id: None for m in measurements}
        if not self.usable:
            return LiveResult(None, {}, empty, "the camera is not calibrated")
        specs = _point_specs(project, overrides)
        try:
            order = dependency_order(specs)
        except GeometryError as err:
            return LiveResult(None, {}, empty, err.problem.message)
        names = list(specs)
        rays, uv = {}, {}
        if names:
            xy = np.array([specs[n].xy for n in names], float)
            und = undistort_pixels(xy, self.f, self.cx, self.cy, self.k1, self.k2)
            dirs = ray_directions(und, self.K, self.R)
            rays, uv = dict(zip(names, dirs)), dict(zip(names, und))
        refs = [
            ReferenceSpec(as_pair(r.points), r.length, r.sigma)
            for r in project.references
            if all(q in specs for q in r.points) and r.length > 0
        ]
        controls = {
            n: np.asarray(s.xyz, float)
            for n, s in specs.items()
            if s.on == "known" and s.xyz is not None
        }
        if not refs and len(controls) < 2:
            return LiveResult(None, {}, empty, "no reference distance: no scale")
        try:
            C = adjust_position(
                rays, specs, order, refs, controls, self.K, self.R, project.point_sigma_px, uv
            ).C
            X = reconstruct_points(C, rays, specs, order, controls)
        except GeometryError as err:
            return LiveResult(None, {}, empty, err.problem.message)
        values: dict[str, float | None] = {}
        for m in measurements:
            if len(m.points) in N_POINTS.get(m.kind, ()) and all(q in X for q in m.points):
                try:
                    v = measure(m.kind, [X[q] for q in m.points])
                    values[m.id] = v if math.isfinite(v) else None  # NaN: coincident points
                except GeometryError:
                    values[m.id] = None
            else:
                values[m.id] = None
        return LiveResult(C, X, values)

    def take_values(self, project: Project, measurement: Measurement) -> list[float | None]:
        """The value of each take of ``measurement`` (its positions substituted)."""
        out = []
        for take in measurement.takes:
            res = self.evaluate(project, take.xy, [measurement])
            out.append(res.values.get(measurement.id))
        return out

    def take_summary(self, project: Project, measurement: Measurement) -> TakeSummary | None:
        """Values and statistics of the takes of ``measurement``; None when it has none."""
        if not measurement.takes:
            return None
        values = self.take_values(project, measurement)
        finite = [v for v in values if v is not None]
        stats = repeat_statistics(finite, measurement.reference_value) if len(finite) >= 2 else None
        return TakeSummary(values, stats)
