"""Several photos of one scene in one adjustment (issue 19): the whole solve.

1. Each photo is solved alone with :func:`sv3dvision.core.solve.solve_scene`, from its own
   vanishing lines and the points it marks (those whose constraint chain it marks whole),
   with the references among them (a photo without one has a camera and no scale).
2. The photos' frames are tied (:mod:`.photo_tie`): the first photo scaled alone places
   the scene; every other photo is placed by resection from two or more points placed
   already: its rotation is its own (from its vanishing points) turned about Z by the
   quarter turn that the shared points choose (axis labels and signs may differ between
   photos), its centre the point nearest to the rays of their marks; then it places the
   points it marks (its ray on their constraints).
3. One adjustment over every camera, point, VP and reference (:mod:`.bundle`); a mark
   whose test statistic exceeds its 0.1 % level (:func:`~.bundle.mark_test`) is reported
   as a blunder and left out (the largest first, one at a time, Baarda's data snooping), never
   averaged in.

Photo numbers are positions in :attr:`MultiPhotoInputs.photos` (photo 0 first). The world
frame is that of the single-photo solve (:mod:`sv3dvision.core`): Z up, floor Z = 0, the
origin at the first reference's first point (without control points). Every output
carries its covariance by first-order propagation of the adjustment's ``(J^T J)^-1``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from . import AXES
from .bundle import (
    BundleModel,
    BundlePhoto,
    BundleProblem,
    BundleResult,
    IntrinsicsGroup,
    MarkResidual,
    adjust,
    measurement_values,
    output_jacobian,
)
from .calibration import assumed_pp_sigma
from .camera import Camera
from .horizon import N_EDGE_VALUES, edge_values, horizon_edges
from .measurements import UNITS, measurement_gradient
from .orientation import axis_tilt_swing
from .photo_tie import Resection, resect_centre
from .points import dependency_order, intersect_plane, point_on_vertical_line
from .position import Adjustment
from .problems import GeometryError, Problem, Problems
from .scene import CameraPrior, MeasurementSpec, PointSpec, ReferenceSpec, SceneInputs
from .solve import (
    CameraResult,
    MeasurementResult,
    PointResult,
    Solution,
    solve_scene,
    solve_vanishing_and_camera,
)

# at most this share of the marks is rejected as blunders (beyond it the data are not
# a few blunders among good marks, and the user must look)
MAX_BLUNDER_SHARE = 0.2


@dataclass
class MultiPhotoInputs:
    """Inputs of a multi-photo solve.

    photos : one :class:`SceneInputs` per photo: its size, lines, camera knowns, line and
        point σ, and in ``points`` the points it marks (``xy``: the mark, distorted px of
        that photo) with their constraints; its references and measurements are unused.
    points : every point's constraint (``xy`` unused).
    references, measurements : of the scene (metres).
    shared_camera : one camera took every photo: one f, principal point, k1, k2 (the knowns
        of photo 0's camera).
    """

    photos: list[SceneInputs]
    points: dict[str, PointSpec]
    references: list[ReferenceSpec] = field(default_factory=list)
    measurements: list[MeasurementSpec] = field(default_factory=list)
    shared_camera: bool = False


@dataclass
class MultiPhotoSolution:
    """What the adjustment gives.

    photos : per photo a :class:`Solution` (its adjusted camera with covariance, its VPs,
        every point and measurement, ``adjustment.residuals`` its marks' residuals), so
        each reads like a single-photo solve. solo : the photos with a reference solved
        alone (step 1), up to the first that placed the scene; every photo's camera from
        its own vanishing points is the start of its resection.
    points, measurements : the adjusted scene. marked_in : point -> photos marking it.
    marks : every mark's residual and standardised residual; blunders : marks left out.
    sigma0, dof : of the adjustment (σ0 about 1 when the a-priori σ are right).
    """

    photos: list[Solution] = field(default_factory=list)
    solo: list[Solution] = field(default_factory=list)
    points: dict[str, PointResult] = field(default_factory=dict)
    measurements: list[MeasurementResult] = field(default_factory=list)
    marked_in: dict[str, list[int]] = field(default_factory=dict)
    marks: list[MarkResidual] = field(default_factory=list)
    blunders: list[MarkResidual] = field(default_factory=list)
    sigma0: float | None = None
    dof: int = 0
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not any(p.severity == "error" for p in self.problems)


def _through(p: PointSpec) -> list[str]:
    if p.through is None:
        return []
    return [p.through] if isinstance(p.through, str) else list(p.through)


def solvable_points(
    marked: dict[str, PointSpec], points: dict[str, PointSpec]
) -> dict[str, PointSpec]:
    """The marked points whose whole constraint chain is marked too (one photo can build
    them), as given in ``marked``."""
    ok: dict[str, bool] = {}

    def good(pid: str, depth: int = 0) -> bool:
        if pid in ok:
            return ok[pid]
        ok[pid] = False  # a cycle (refused on load) is not solvable
        res = (
            pid in marked
            and depth < 10_000
            and all(good(q, depth + 1) for q in _through(points[pid]))
        )
        ok[pid] = res
        return res

    return {pid: marked[pid] for pid in marked if pid in points and good(pid)}


def _solo_inputs(
    ph: SceneInputs, pts: dict[str, PointSpec], refs: list[ReferenceSpec]
) -> SceneInputs:
    return replace(ph, points=pts, references=refs, measurements=[])


# what steps 1 and 2 give: the solo solutions, the placed photos, the VP fits, the positions
Alone = tuple[list[Solution], list[Resection], list[Any], dict[str, np.ndarray]]


def _centre(cam: Camera | CameraResult) -> np.ndarray:
    """The centre of a camera known to have one (a scaled solve)."""
    if cam.C is None:
        raise GeometryError("no_scale", "a photo was solved without a scale")
    return cam.C


def _vp_camera(inp: SceneInputs, fit: Any) -> Camera:
    """The camera a photo's vanishing points give (no centre), with its known k1, k2."""
    c = fit[1].camera
    return Camera(c.f, c.cx, c.cy, c.R, None, inp.camera.k1, inp.camera.k2, inp.width, inp.height)


def _place(
    inp: MultiPhotoInputs,
    order: list[str],
    placed: dict[str, np.ndarray],
    k: int,
    cam: Camera,
) -> None:
    """Add to ``placed`` the points photo ``k`` marks whose constraint chain is placed:
    its ray on their constraint (a point that cannot be built so is left for another)."""
    for pid in order:
        p = inp.points[pid]
        if pid in placed or pid not in inp.photos[k].points:
            continue
        if not all(q in placed for q in _through(p)):
            continue
        try:
            placed[pid] = _on_constraint(p, cam, inp.photos[k].points[pid].xy, placed)
        except GeometryError:
            continue


def _solve_alone(inp: MultiPhotoInputs, probs: Problems) -> Alone | None:
    """Steps 1 and 2: each photo alone; the first photo scaled alone places the scene,
    every other photo is placed by resection from the points already placed (its rotation
    from its own vanishing points up to a quarter turn about Z, its centre from the rays of
    its marks), and then places the points it marks. Returns None after an error."""
    n = len(inp.photos)
    order = dependency_order(inp.points)
    solvable = [solvable_points(ph.points, inp.points) for ph in inp.photos]
    fits = [solve_vanishing_and_camera(ph, Problems()) for ph in inp.photos]
    for k, (_, vpcam, _) in enumerate(fits):
        if vpcam is None:
            probs.error(
                "photo_not_calibrated",
                f"photo {k}: its vanishing lines give no camera (two directions with two "
                "lines or more are needed)",
                f"photo {k}",
            )
    if probs.errors:
        return None
    own_refs = [
        [r for r in inp.references if all(q in solvable[k] for q in r.points)] for k in range(n)
    ]
    solo: list[Solution] = []
    placed_at: list[Resection | None] = [None] * n
    placed: dict[str, np.ndarray] = {}
    for k in range(n):  # the anchor: the first photo that is scaled alone
        if not own_refs[k]:
            continue
        solo.append(solve_scene(_solo_inputs(inp.photos[k], solvable[k], own_refs[k])))
        c = solo[-1].camera
        if c is not None and c.C is not None:
            placed_at[k] = Resection(np.eye(3), c.R, c.C, 0.0, [], np.inf)
            placed = {p: r.xyz for p, r in solo[-1].points.items() if r.xyz is not None}
            break
    if not placed:
        probs.error(
            "no_scale",
            "no photo can be scaled alone: a reference needs both its points marked in one "
            "photo (with the points they are constructed from)",
        )
        return None
    progress = True
    while progress:
        progress = False
        for k in range(n):
            if placed_at[k] is not None:
                continue
            cam = _vp_camera(inp.photos[k], fits[k])
            marks = {
                p: cam.undistort(np.array([s.xy], float))[0]
                for p, s in inp.photos[k].points.items()
                if p in placed
            }
            if len(marks) < 2:
                continue
            try:
                res = resect_centre(placed, marks, cam.K, cam.R)
            except GeometryError as e:
                probs.add(Problem(e.problem.code, f"photo {k}: {e.problem.message}", f"photo {k}"))
                return None
            placed_at[k] = res
            _place(inp, order, placed, k, replace(cam, R=res.R, C=res.C))
            progress = True
    for k in range(n):
        if placed_at[k] is None:
            probs.error(
                "photo_not_tied",
                f"photo {k} marks fewer than two points the other photos place; it cannot be "
                "placed in the scene",
                f"photo {k}",
            )
    if probs.errors:
        return None
    before = -1
    while len(placed) != before:  # the remaining points, from any photo that builds them
        before = len(placed)
        for k in range(n):
            r = placed_at[k]
            if r is not None:
                cam = replace(_vp_camera(inp.photos[k], fits[k]), R=r.R, C=r.C)
                _place(inp, order, placed, k, cam)
    return solo, [r for r in placed_at if r is not None], fits, placed


def _group(prior: CameraPrior, x0: np.ndarray, all_2vp: bool, W: int, H: int) -> IntrinsicsGroup:
    """What is free and what is a prior among (f, cx, cy, k1, k2) of one camera."""
    free = np.ones(5, bool)
    rows: list[np.ndarray] = []
    if prior.intrinsics_cov is not None:  # a calibrated camera: all five with its covariance
        C = np.asarray(prior.intrinsics_cov, float)
        w, V = np.linalg.eigh(0.5 * (C + C.T))
        keep = w > 1e-18 * max(float(np.max(w)), 1e-300)
        info = (V[:, keep] / np.sqrt(w[keep])).T
        free[:] = True
        return IntrinsicsGroup(x0, free, info)
    if prior.focal_px is not None:
        if prior.focal_sigma_px:
            e = np.zeros(5)
            e[0] = 1.0 / prior.focal_sigma_px
            rows.append(e)
        else:
            free[0] = False
    if prior.principal_point is not None:
        free[1:3] = False
    elif all_2vp:  # not observable from two VPs: the assumed image centre with its σ
        x0[1:3] = ((W - 1) / 2.0, (H - 1) / 2.0)
        for i in (1, 2):
            e = np.zeros(5)
            e[i] = 1.0 / assumed_pp_sigma(W, H)
            rows.append(e)
    ks = prior.k_sigma or (0.0, 0.0)
    for i, s in ((3, ks[0]), (4, ks[1])):
        if s and s > 0:
            e = np.zeros(5)
            e[i] = 1.0 / s
            rows.append(e)
        else:
            free[i] = False
    return IntrinsicsGroup(x0, free, np.array(rows) if rows else np.zeros((0, 5)))


def _prior_means(prior: CameraPrior, x_solo: np.ndarray) -> np.ndarray:
    """Where the priors are centred: the given values, else the solo estimate (an assumed
    principal point: the image centre, set by :func:`_group`)."""
    x = x_solo.copy()
    if prior.focal_px is not None:
        x[0] = prior.focal_px
    if prior.principal_point is not None:
        x[1:3] = prior.principal_point
    x[3:5] = (prior.k1, prior.k2)
    return x


def _on_constraint(
    p: PointSpec, cam: Camera, xy: tuple[float, float], X: dict[str, np.ndarray]
) -> np.ndarray:
    """A point's position from one mark: the ray of its pixel ``xy`` (distorted) in
    ``cam`` (with a centre) on its constraint, through the positions ``X`` of its chain."""
    if p.on == "known":
        return np.asarray(p.xyz, float)
    ex, ey, ez = np.eye(3)
    und = cam.undistort(np.array([xy], float))
    d = cam.ray_directions(und)[0]
    th = [X[q] for q in _through(p)]
    C = _centre(cam)
    if p.on == "floor":
        return intersect_plane(C, d, ez, 0.0, p.id)
    if p.on == "vertical_line":
        return point_on_vertical_line(C, d, th[0], p.id)
    if p.on in ("horizontal", "Z"):
        return intersect_plane(C, d, ez, th[0][2], p.id)
    if p.on == "X":
        return intersect_plane(C, d, ex, th[0][0], p.id)
    if p.on == "Y":
        return intersect_plane(C, d, ey, th[0][1], p.id)
    e = th[1][:2] - th[0][:2]
    nrm = np.array([-e[1], e[0], 0.0])
    return intersect_plane(C, d, nrm, float(nrm @ th[0]), p.id)


def _bundle_problem(
    inp: MultiPhotoInputs,
    placed_at: list[Resection],
    fits: list[Any],
    start: dict[str, np.ndarray],
) -> BundleProblem:
    n = len(inp.photos)
    cams0: list[Camera] = []
    photos: list[BundlePhoto] = []
    x_solo = []
    for k in range(n):
        c = _vp_camera(inp.photos[k], fits[k])
        cams0.append(replace(c, R=placed_at[k].R, C=placed_at[k].C))
        x_solo.append(np.array([c.f, c.cx, c.cy, c.k1, c.k2]))
    groups: list[IntrinsicsGroup] = []
    members = [list(range(n))] if inp.shared_camera else [[k] for k in range(n)]
    for ks in members:
        k0 = ks[0]
        ph = inp.photos[k0]
        prior = ph.camera
        all_2vp = all(fits[k][1].mode == "2vp" for k in ks)
        x0 = np.mean([x_solo[k] for k in ks], axis=0)
        means = _prior_means(prior, x0)
        groups.append(_group(prior, means, all_2vp, ph.width, ph.height))
    group_of = {k: g for g, ks in enumerate(members) for k in ks}
    for k in range(n):
        vps, _, sens = fits[k]
        tie = placed_at[k]
        c0 = cams0[k]
        g = groups[group_of[k]]
        f, cx, cy, k1, k2 = (float(v) for v in g.x0)
        cams0[k] = Camera(f, cx, cy, c0.R, c0.C, k1, k2, c0.width, c0.height)
        by_axis = {tie.axis_of(AXES.index(a)): vp for a, vp in vps.items()}
        sens_axis = {tie.axis_of(AXES.index(a)): G for a, G in sens.items()}
        ph = inp.photos[k]
        photos.append(
            BundlePhoto(
                ph.width,
                ph.height,
                cams0[k],
                group_of[k],
                {p: (s.xy[0], s.xy[1]) for p, s in ph.points.items() if p in inp.points},
                ph.point_sigma_px,
                by_axis,
                sens_axis,
                x_solo[k],
            )
        )
    order = dependency_order(inp.points)
    missing = [p for p in order if p not in start]
    if missing:
        raise GeometryError(
            "point_not_placed",
            f'point "{missing[0]}" cannot be built from any photo (its constraint chain is '
            "not marked in the photos that mark it)",
            missing[0],
        )
    controls = [p for p in inp.points.values() if p.on == "known"]
    datum = None if controls or not inp.references else inp.references[0].points[0]
    if datum is not None:  # start where the datum holds, so only the gauge condition moves
        shift = np.array([start[datum][0], start[datum][1], 0.0])
        start = {p: X - shift for p, X in start.items()}
        for bp in photos:
            bp.camera = bp.camera.with_centre(_centre(bp.camera) - shift)
    return BundleProblem(
        groups, photos, dict(inp.points), order, start, list(inp.references), datum
    )


def _snoop(prob: BundleProblem, probs: Problems) -> tuple[BundleResult, list[MarkResidual]]:
    """Adjust, then leave out the worst mark while its test statistic exceeds its critical
    value (:func:`~.bundle.mark_test`)."""
    res = adjust(prob)
    blunders: list[MarkResidual] = []
    n_marks = sum(len(ph.marks) for ph in prob.photos)
    while len(blunders) < max(1, int(MAX_BLUNDER_SHARE * n_marks)):
        worst = max(res.marks, key=lambda m: m.test_ratio, default=None)
        if worst is None or worst.test_ratio <= 1.0:
            break
        blunders.append(worst)
        marks = prob.photos[worst.photo].marks
        uv = marks.pop(worst.point)
        probs.warn(
            "mark_blunder",
            f'the mark of point "{worst.point}" in photo {worst.photo} disagrees with the '
            f"other observations (test statistic {worst.T:.1f} > {worst.T_critical:.1f}, the 0.1 % "
            f"level; residual {np.hypot(*worst.residual_px):.1f} px); it is left out: check it",
            worst.point,
        )
        try:
            res = adjust(prob, res.x)
        except GeometryError:  # the mark was needed after all: kept, and still flagged
            marks[worst.point] = uv
            res = adjust(prob, res.x)
            break
    return res, blunders


def solve_photos(inp: MultiPhotoInputs) -> MultiPhotoSolution:
    """Solve several photos of one scene together (module doc); never raises for bad input."""
    probs = Problems()
    out = MultiPhotoSolution()
    out.marked_in = {
        pid: [k for k, ph in enumerate(inp.photos) if pid in ph.points] for pid in inp.points
    }
    try:
        first = _solve_alone(inp, probs)
        if first is None:
            out.problems = probs.items
            return out
        solo, placed_at, fits, placed = first
        out.solo = list(solo)
        prob = _bundle_problem(inp, placed_at, fits, placed)
        res, out.blunders = _snoop(prob, probs)
    except GeometryError as e:
        probs.add(e.problem)
        out.problems = probs.items
        return out
    out.marks, out.sigma0, out.dof = res.marks, res.sigma0, res.dof
    _outputs(inp, prob, res, fits, out)
    out.problems = probs.items
    for sol in out.photos:
        sol.problems = probs.items
    return out


def _outputs(
    inp: MultiPhotoInputs,
    prob: BundleProblem,
    res: BundleResult,
    fits: list[Any],
    out: MultiPhotoSolution,
) -> None:
    """Values and covariances of every point, camera and measurement (first order)."""
    model = BundleModel(prob)
    names = list(prob.order)
    n = len(prob.photos)
    cam_size = 3 + 3 + 3 + N_EDGE_VALUES
    datum = prob.datum

    def outputs(x: np.ndarray) -> np.ndarray:
        X = model.positions(x)
        cams = model.cameras(x)
        o = np.zeros(3) if datum is None else np.array([X[datum][0], X[datum][1], 0.0])
        y = [X[p] - o for p in names]
        for k, c in enumerate(cams):
            y += [
                _centre(c) - o,
                np.array([c.f, c.cx, c.cy]),
                np.array(axis_tilt_swing(c.R)),
                edge_values(c.f, c.cx, c.cy, c.R, prob.photos[k].width),
            ]
        return np.concatenate(y)

    y_geo = outputs(res.x)
    wrap = np.zeros(len(y_geo), bool)
    for k in range(n):
        i = 3 * len(names) + k * cam_size + 6
        wrap[i : i + 3] = True
    J_geo = np.nan_to_num(output_jacobian(model, res.x, outputs, wrap))
    # the measurements by the chain rule: their analytic gradients times the points' rows
    index = {p: 3 * i for i, p in enumerate(names)}
    X0 = {p: y_geo[3 * i : 3 * i + 3] for i, p in enumerate(names)}
    vals = measurement_values(inp.measurements, X0)
    J_m = np.zeros((len(vals), J_geo.shape[1]))
    for j, m in enumerate(inp.measurements):
        if vals[j] is None:
            continue
        grads = measurement_gradient(m.kind, [X0[q] for q in m.points])
        for q, g in zip(m.points, grads):
            J_m[j] += g @ J_geo[index[q] : index[q] + 3]
    y0 = np.concatenate([y_geo, [np.nan if v is None else v for v in vals]])
    J = np.vstack([J_geo, J_m])
    cov = J @ res.cov_x @ J.T
    cov = 0.5 * (cov + cov.T)
    for i, p in enumerate(names):
        s = slice(3 * i, 3 * i + 3)
        out.points[p] = PointResult(p, y0[s], cov[s, s], np.zeros(2))
    base = 3 * len(names)
    m0 = base + n * cam_size
    for j, m in enumerate(inp.measurements):
        v = y0[m0 + j]
        ok = np.isfinite(v)
        out.measurements.append(
            MeasurementResult(
                m.id,
                m.kind,
                list(m.points),
                float(v) if ok else None,
                float(np.sqrt(max(cov[m0 + j, m0 + j], 0.0))) if ok else None,
                UNITS.get(m.kind, ""),
            )
        )
    for k in range(n):
        i = base + k * cam_size
        c = res.cameras[k]
        C_, K_, ang, hor = (slice(i + a, i + b) for a, b in ((0, 3), (3, 6), (6, 9), (9, 12)))
        vps, vpcam, _ = fits[k]
        ph = prob.photos[k]
        grp = prob.groups[ph.group]
        ks = _k_sigma(model, res, ph.group, grp)
        cam = CameraResult(
            c.f,
            c.cx,
            c.cy,
            c.R,
            c.k1,
            c.k2,
            "known" if not grp.free[0] and not grp.free[1] else vpcam.mode,
            cov[K_, K_],
            (float(y0[ang][0]), float(y0[ang][1]), float(y0[ang][2])),
            cov[ang, ang],
            y0[C_],
            cov[C_, C_],
        )
        cam.horizon_edges = horizon_edges(y0[hor], cov[hor, hor], ph.width, ph.height)
        cam.k_sigma = ks
        sol = Solution(ph.width, ph.height)
        sol.camera = cam
        # the VPs fitted in this photo, named by the scene's axes
        sol.vanishing_points = {AXES[a]: vp for a, vp in sorted(ph.vps.items())}
        cam_obj = c.with_centre(y0[C_])
        for p, r in out.points.items():
            und = cam_obj.project(np.asarray(r.xyz)[None, :], distorted=False)[0]
            sol.points[p] = PointResult(p, r.xyz, r.cov, und)
        sol.measurements = list(out.measurements)
        sol.adjustment = Adjustment(
            y0[C_],
            [
                {
                    "kind": "mark",
                    "point": m.point,
                    "photo": m.photo,
                    "residual_px": m.residual_px,
                    "w": m.w,
                    "redundancy": m.redundancy,
                }
                for m in res.marks
                if m.photo == k
            ],
            res.sigma0,
            res.dof,
        )
        out.photos.append(sol)


def _k_sigma(
    model: BundleModel, res: BundleResult, g: int, grp: IntrinsicsGroup
) -> tuple[float, float] | None:
    """(σ k1, σ k2) from the adjustment when they are free, None when both are exact."""
    if not grp.free[3] and not grp.free[4]:
        return None
    cols = model.cols[("intr", g)]
    idx = np.flatnonzero(grp.free)
    out = []
    for i in (3, 4):
        if grp.free[i]:
            j = cols[int(np.flatnonzero(idx == i)[0])]
            out.append(float(np.sqrt(max(res.cov_x[j, j], 0.0))))
        else:
            out.append(0.0)
    return (out[0], out[1])
