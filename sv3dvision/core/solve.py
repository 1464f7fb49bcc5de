"""The whole solve: vanishing lines and clicked points -> camera, 3-D points, measurements.

Stages (each a function of its own module):

1. Vanishing points from the lines of each axis (:mod:`.vanishing`), alternating with the
   undistortion of the lines by k1, k2 (the normalisation needs K, which needs the VPs).
2. Intrinsics and rotation (:mod:`.calibration`, :mod:`.orientation`).
3. Camera position and scale by Gauss–Markov adjustment (:mod:`.position`).
4. Constrained points (:mod:`.points`) and measurements (:mod:`.measurements`).

Uncertainty: one function ``F(theta)`` maps the uncertain inputs ``theta`` — the tangent
parameters of each VP (covariance from its line fit), k1/k2 when their σ is known, every
clicked point (σ = ``point_sigma_px`` per coordinate, distorted pixels), every reference
length and every control-point coordinate — to all outputs, both vectors described by
named layouts (:class:`~sv3dvision.core.uncertainty.InputBlocks`,
:class:`~sv3dvision.core.uncertainty.OutputLayout`). Its Jacobian J, by central
differences, gives ``C_out = J C_in J^T`` (first-order propagation), hence every σ and
95 % interval; J is block-sparse (a click moves its own point, and the others only through
the camera centre) and is never formed whole (:mod:`.uncertainty`), so the cost is linear
in the number of points, references and measurements. Without any scale (no reference, fewer
than two control points) the camera position, points and metric values are unknown (None);
angles are still given, because they do not depend on scale.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from . import AXES
from .auto_uncertainty import with_independence_cap, with_sigma0_floor
from .calibration import camera_from_vps, select_mode
from .camera import Camera
from .distortion import intrinsics_fixed_point
from .frames import intrinsic_matrix
from .horizon import N_EDGE_VALUES, HorizonEdges, edge_values, horizon_edges
from .measurements import N_POINTS, UNITS, measure, measurement_problems
from .orientation import axis_tilt_swing
from .points import dependency_order, reconstruct_points
from .position import Adjustment, adjust_position
from .problems import GeometryError, Problem, Problems
from .propagation import numeric_jacobian
from .scene import SceneInputs
from .statistics import ci95
from .uncertain_inputs import _intrinsics_factor, _k_uncertain, camera_function, input_blocks
from .uncertainty import SceneFunction
from .vanishing import VanishingPoint, vanishing_point_from_segments

MAX_DISTORTION_ITERATIONS = 50


@dataclass
class PointResult:
    id: str
    xyz: np.ndarray | None
    cov: np.ndarray | None
    undistorted_xy: np.ndarray


@dataclass
class MeasurementResult:
    id: str
    kind: str
    points: list[str]
    value: float | None
    sigma: float | None
    unit: str

    @property
    def ci95(self) -> tuple[float, float] | None:
        if self.value is None or self.sigma is None:
            return None
        return ci95(self.value, self.sigma)


@dataclass
class CameraResult:
    f: float
    cx: float
    cy: float
    R: np.ndarray
    k1: float
    k2: float
    mode: str
    cov_intrinsics: np.ndarray
    angles: tuple[float, float, float]
    cov_angles: np.ndarray
    C: np.ndarray | None = None
    cov_C: np.ndarray | None = None
    # the horizon's heights at u = 0 and u = W - 1 with their covariance (core.horizon)
    horizon_edges: HorizonEdges | None = None
    # (σ k1, σ k2) when k1, k2 were estimated (propagated); None when given as exact
    k_sigma: tuple[float, float] | None = None

    @property
    def K(self) -> np.ndarray:
        return intrinsic_matrix(self.f, self.cx, self.cy)

    @property
    def camera(self) -> Camera:
        """The solved :class:`~sv3dvision.core.camera.Camera` (C None without a scale)."""
        return Camera(self.f, self.cx, self.cy, self.R, self.C, self.k1, self.k2)

    @property
    def horizon(self) -> np.ndarray:
        """Horizon ``l = K^-T R e_Z`` (undistorted pixels), scaled so (a, b) is a unit vector."""
        l = np.linalg.solve(self.K.T, self.R[:, 2])
        return l / np.hypot(l[0], l[1])


@dataclass
class Solution:
    """Everything a solve produced, with its problems. ``ok`` means no errors."""

    width: int
    height: int
    vanishing_points: dict[str, VanishingPoint] = field(default_factory=dict)
    camera: CameraResult | None = None
    points: dict[str, PointResult] = field(default_factory=dict)
    measurements: list[MeasurementResult] = field(default_factory=list)
    adjustment: Adjustment | None = None
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not any(p.severity == "error" for p in self.problems)

    def as_dict(self) -> dict:
        from .report_dict import solution_as_dict

        return solution_as_dict(self)


def _undistort_lines(lines: dict[str, np.ndarray], camera: Camera) -> dict[str, np.ndarray]:
    """{axis: (N, 4) segments} in distorted px -> the same in undistorted px."""
    out = {}
    for a, s in lines.items():
        pts = camera.undistort(s.reshape(-1, 2))
        out[a] = pts.reshape(-1, 4)
    return out


def solve_vanishing_and_camera(inp: SceneInputs, probs: Problems):
    """Stage 1–2. Returns ``(vps, VpCamera, sensitivity)`` (:class:`~.calibration.VpCamera`)
    or ``(vps, None, {})`` on failure; ``sensitivity``: see :func:`undistortion_sensitivity`."""
    W, H = inp.width, inp.height
    prior = inp.camera
    lines = {
        a: np.asarray(inp.lines[a], float).reshape(-1, 4)
        for a in AXES
        if a in inp.lines and len(inp.lines[a]) > 0
    }
    for a in AXES:
        n = len(lines.get(a, ()))
        if n == 1:
            probs.error(
                "too_few_lines", f"direction {a} has only one line; a vanishing point needs two", a
            )
            lines.pop(a)
    distorted = prior.k1 != 0.0 or prior.k2 != 0.0
    f = prior.focal_px or 0.9 * max(W, H)
    cx, cy = prior.principal_point or ((W - 1) / 2.0, (H - 1) / 2.0)
    vps: dict[str, VanishingPoint] = {}
    cam = None

    def fit(und, prev, it):
        out = {}
        for a, segs in und.items():
            try:
                out[a] = vanishing_point_from_segments(
                    segs,
                    W,
                    H,
                    weighting=inp.line_weighting,
                    robust=True,
                    sigma_px=inp.line_sigma_px,
                    start=prev[a].v if a in prev else None,
                )
                if a in inp.extracted_axes:  # shared errors of extracted segments
                    if inp.vp_sigma0_floor_px:  # optional, as in core.auto
                        out[a] = with_sigma0_floor(out[a], inp.vp_sigma0_floor_px)
                    out[a] = with_independence_cap(out[a])
            except GeometryError as e:
                if it == 0:
                    probs.add(Problem(e.problem.code, f"direction {a}: {e.problem.message}", a))
        return out

    def calibrated(x):
        """The VPs and camera of the lines undistorted with intrinsics x = (f, cx, cy)."""
        vx = fit(_undistort_lines(lines, Camera(x[0], x[1], x[2], k1=prior.k1, k2=prior.k2)), {}, 1)
        if len(vx) < 2:
            raise GeometryError("too_few_vps", "the lines lost a vanishing point")
        c = camera_from_vps({a: vp.h for a, vp in vx.items()}, W, H, prior, mode)
        return c.camera.f, c.camera.cx, c.camera.cy, vx, c

    x0 = np.array([f, cx, cy])
    converged, fail = not distorted, None
    for it in range(MAX_DISTORTION_ITERATIONS if distorted else 1):
        und = (
            _undistort_lines(lines, Camera(f, cx, cy, k1=prior.k1, k2=prior.k2))
            if distorted
            else lines
        )
        prev, vps = vps, fit(und, vps, it)
        if len(vps) < 2:
            if it == 0:
                probs.error(
                    "too_few_vps",
                    "at least two vanishing directions with two or more lines each "
                    "are needed to calibrate the camera",
                )
                return vps, None, {}
            vps = prev
            break  # the iteration lost a direction: the fixed point below decides
        try:
            hs = {a: vp.h for a, vp in vps.items()}
            if it == 0:
                mode = select_mode(vps, W, H, prior)  # kept through the distortion iterations
            cam = camera_from_vps(hs, W, H, prior, mode)
        except GeometryError as e:
            if it == 0:
                probs.add(e.problem)
                return vps, None, {}
            vps, fail = prev, e.problem
            break  # the iteration left the domain (diverging): the fixed point below decides
        f_new, cx_new, cy_new = cam.camera.f, cam.camera.cx, cam.camera.cy
        delta = abs(f_new - f) / f + (abs(cx_new - cx) + abs(cy_new - cy)) / f
        f, cx, cy = f_new, cx_new, cy_new
        if delta < 1e-11:
            converged = True
            break
    if not converged:
        # a far VP can make the plain iteration K <- h(VP(K)) diverge (a slope beyond 1):
        # the fixed point by Newton steps from the first guess (core.distortion)
        try:
            _, (_, _, _, vps_n, cam_n), ok = intrinsics_fixed_point(calibrated, x0)
        except GeometryError:
            ok = False
        if ok:
            vps, cam = vps_n, cam_n
        elif fail is not None:
            probs.add(fail)
            return vps, None, {}
    # also at k1 = k2 = 0 when they have a σ (an unknown lens's prior): the VPs still move
    # with k, and without it that σ would reach nothing
    uncertain_k = _k_uncertain(prior) or _intrinsics_factor(prior) is not None
    sensitivity = (
        undistortion_sensitivity(vps, lines, inp, cam.camera)
        if (distorted or uncertain_k) and cam is not None
        else {}
    )
    return vps, cam, sensitivity


def undistortion_sensitivity(vps, lines, inp: SceneInputs, cam: Camera) -> dict[str, np.ndarray]:
    """{axis: (2, 5) d(tangent parameters of its VP) / d(f, cx, cy, k1, k2)} at fixed lines.

    With distortion the lines are undistorted with K, so the VPs depend on K; the
    propagation solves the resulting fixed point K = h(VP(lines, K)) to first order."""
    f, cx, cy = cam.f, cam.cx, cam.cy
    out = {}
    x0 = np.array([f, cx, cy, inp.camera.k1, inp.camera.k2])
    steps = np.array([1e-4 * f, 1e-3, 1e-3, 1e-6, 1e-6])
    W, H = inp.width, inp.height
    for a, vp in vps.items():
        B = vp.basis

        def tang(x):
            und = _undistort_lines({a: lines[a]}, Camera(x[0], x[1], x[2], k1=x[3], k2=x[4]))[a]
            v = vanishing_point_from_segments(
                und,
                W,
                H,
                weighting=inp.line_weighting,
                robust=True,
                sigma_px=inp.line_sigma_px,
                start=vp.v,
            ).v
            return B.T @ (v * np.sign(v @ vp.v) - vp.v)

        out[a] = numeric_jacobian(tang, x0, steps)
    return out


def solve_scene(inp: SceneInputs) -> Solution:
    """Solve a scene; never raises for bad input (problems are in the Solution)."""
    probs = Problems()
    sol = Solution(inp.width, inp.height)
    if not (inp.width > 0 and inp.height > 0):
        probs.error("bad_image_size", "the image size must be positive")
        sol.problems = probs.items
        return sol
    vps, cam, sensitivity = solve_vanishing_and_camera(inp, probs)
    sol.vanishing_points = vps
    for a, vp in vps.items():
        if vp.sigma_source == "a-posteriori" and vp.sigma0_px > 3.0 * inp.line_sigma_px / np.sqrt(
            2
        ):
            probs.warn(
                "lines_inconsistent",
                f"the lines of direction {a} disagree by {vp.rms_px:.1f} px RMS around their "
                f"vanishing point; check for lines of another direction",
                a,
            )
        n_out = int(np.sum(~vp.inliers))
        if n_out:
            probs.warn(
                "line_outliers", f"{n_out} line(s) of direction {a} were rejected as outliers", a
            )
    if cam is None:
        sol.problems = probs.items
        return sol
    mode = cam.mode
    if inp.camera.mode == "auto" and mode == "2vp" and len(vps) == 3:
        probs.warn(
            "vp_near_infinity",
            "one vanishing point is at or near infinity: 2-VP calibration with "
            "the principal point assumed on the line of the other two, nearest "
            "the image centre",
        )
    try:
        _propagate_solution(inp, vps, mode, sensitivity, probs, sol)
    except GeometryError as e:  # a construction no check above foresaw: data, not a crash
        probs.add(e.problem)
    xyz = {pid: p.xyz for pid, p in sol.points.items()}
    for p in measurement_problems(inp.points, sol.measurements, xyz):  # degenerate, mixed
        probs.add(p)
    sol.problems = probs.items
    return sol


def _prune_points(inp: SceneInputs, probs: Problems):
    """Drop points whose construction is impossible (and what depends on them)."""
    points = dict(inp.points)
    try:
        order = dependency_order(points)
    except GeometryError as e:
        probs.add(e.problem)
        return {}, []
    for pid in list(points):
        p = points[pid]
        if p.on == "known" and (p.xyz is None or len(p.xyz) != 3):
            probs.error("missing_xyz", f'control point "{pid}" has no known xyz', pid)
            points.pop(pid)
    return points, [q for q in order if q in points]


def _scene_function(
    inp: SceneInputs, vps, mode, sensitivity, points, order, valid_refs, controls, scaled
) -> SceneFunction:
    W = inp.width
    inputs = input_blocks(inp, vps, mode, points, controls)

    def rays_of(cam: Camera, xy):
        und = cam.undistort(xy)
        return und, cam.ray_directions(und)

    def adjust(rays, pts, order_, refs, ctl, cam: Camera, uv):
        return adjust_position(rays, pts, order_, refs, ctl, cam.K, cam.R, inp.point_sigma_px, uv)

    meas = list(inp.measurements)
    fn = SceneFunction(
        inputs,
        points,
        order,
        list(inp.references),
        valid_refs,
        controls,
        meas,
        [_meas_ok(m, points) for m in meas],
        scaled,
        camera_function(inp, vps, mode, sensitivity, inputs.layout),
        rays_of,
        adjust,
        reconstruct_points,
        measure,
        lambda cam: edge_values(cam.f, cam.cx, cam.cy, cam.R, W),
        N_EDGE_VALUES,
    )
    fn.angles = axis_tilt_swing
    return fn


def _propagate_solution(
    inp: SceneInputs,
    vps: dict[str, VanishingPoint],
    mode: str,
    sensitivity: dict[str, np.ndarray],
    probs: Problems,
    sol: Solution,
    dropped: frozenset = frozenset(),
) -> None:
    """Stages 3-4 with the propagation. ``dropped``: points already left out (each with its
    problem); the solve is re-run without them when a construction turns out impossible."""
    W, H = inp.width, inp.height
    prior = inp.camera
    points, order = _prune_points(inp, probs)
    refs = list(inp.references)
    meas = list(inp.measurements)
    controls = [pid for pid in points if points[pid].on == "known"]

    # which references and measurements can be evaluated
    valid_refs = []
    for i, r in enumerate(refs):
        missing = [q for q in r.points if q not in points]
        if missing:
            probs.error(
                *_missing_point_problem(f"reference {i + 1}", missing[0], dropped),
                f"references[{i}]",
            )
        elif r.length <= 0:
            probs.error(
                "zero_reference",
                f"reference {i + 1} has a length of {r.length} m; it must be positive",
                f"references[{i}]",
            )
        else:
            valid_refs.append(i)
    scaled = bool(valid_refs) or len(controls) >= 2
    for m in meas:
        bad = [q for q in m.points if q not in points]
        if bad:
            probs.error(*_missing_point_problem(f'measurement "{m.id}"', bad[0], dropped), m.id)
        elif len(m.points) not in N_POINTS.get(m.kind, ()):
            probs.error(
                "bad_point_count",
                f'measurement "{m.id}" ({m.kind}) has {len(m.points)} points',
                m.id,
            )

    def rerun_without(bad: str) -> None:
        """Solve again without point ``bad`` and the points constructed from it."""
        drop = {bad} | _dependents(bad, points)
        kept = {q: p for q, p in points.items() if q not in drop}
        return _propagate_solution(
            replace(inp, points=kept), vps, mode, sensitivity, probs, sol, dropped | drop
        )

    fn = _scene_function(inp, vps, mode, sensitivity, points, order, valid_refs, controls, scaled)
    theta0 = np.zeros(fn.inputs.layout.size)
    # prune points whose construction fails at the nominal camera
    while True:
        try:
            y0, state0 = fn.evaluate(theta0)
            break
        except GeometryError as e:
            probs.add(e.problem)
            bad = e.problem.where
            if e.problem.code in ("no_scale", "zero_reference") or bad is None or bad not in points:
                if scaled:
                    scaled = fn.scaled = False
                    continue
                sol.camera = None
                return
            return rerun_without(bad)

    try:
        cov = fn.propagate(theta0, state0)
    except GeometryError as e:
        # a tiny step of an input makes a construction impossible: the point is on the edge
        # of its domain (e.g. a floor point at the horizon), so its position is undetermined
        bad = e.problem.where
        if bad is None or bad not in points:
            probs.add(e.problem)
            sol.camera = None
            return
        probs.error(
            "point_undetermined",
            f'point "{bad}" is (almost) at the horizon of its plane or parallel to it: '
            "its position is undetermined and it is left out",
            bad,
        )
        return rerun_without(bad)
    out = fn.out
    c = state0["cam"]
    f, cx, cy, R, k1, k2 = c.f, c.cx, c.cy, c.R, c.k1, c.k2
    ang_vals = tuple(float(a) for a in y0[out[("angles",)]])
    cam = CameraResult(
        f,
        cx,
        cy,
        R,
        k1,
        k2,
        "known" if (prior.focal_px and prior.principal_point) else mode,
        cov.cov_intrinsics,
        ang_vals,
        cov.cov_angles,
    )
    cam.horizon_edges = horizon_edges(y0[out[("horizon",)]], cov.cov_horizon, W, H)
    cam.k_sigma = tuple(prior.k_sigma) if prior.k_sigma else None
    if scaled:
        cam.C, cam.cov_C = y0[out[("C",)]], cov.cov_C
        sol.adjustment = state0["adjustment"]
    else:
        probs.warn(
            "no_scale",
            "no reference distance: the camera position, the points and all lengths, "
            "heights and areas are unknown (angles are still measured)",
        )
    sol.camera = cam
    uv0 = state0["uv"]
    for pid in points:
        sol.points[pid] = PointResult(
            pid,
            y0[out[("point", pid)]] if scaled else None,
            cov.cov_points[pid] if scaled else None,
            uv0[pid],
        )
    for k, m in enumerate(meas):
        if not _meas_ok(m, points):
            sol.measurements.append(
                MeasurementResult(m.id, m.kind, list(m.points), None, None, UNITS.get(m.kind, ""))
            )
            continue
        v, s = float(y0[out[("measurement", k)]][0]), cov.sigma_measurements[k]
        if not scaled and m.kind != "angle":
            v, s = None, None
        sol.measurements.append(
            MeasurementResult(m.id, m.kind, list(m.points), v, s, UNITS[m.kind])
        )


def _missing_point_problem(what: str, pid: str, dropped) -> tuple[str, str]:
    """(code, message) for a reference or measurement whose point is absent."""
    if pid in dropped:
        return "point_left_out", f'{what} uses point "{pid}", which was left out (see its problem)'
    return "missing_point", f'{what} uses unknown point "{pid}"'


def _meas_ok(m, points) -> bool:
    return all(q in points for q in m.points) and len(m.points) in N_POINTS.get(m.kind, ())


def _dependents(pid: str, points) -> set[str]:
    out: set[str] = set()
    changed = True
    while changed:
        changed = False
        for q, p in points.items():
            th = (
                []
                if p.through is None
                else ([p.through] if isinstance(p.through, str) else list(p.through))
            )
            if q not in out and any(t == pid or t in out for t in th):
                out.add(q)
                changed = True
    return out
