"""First-order uncertainty of a solved scene by a block-sparse Jacobian (issue 12).

The solve is one function ``F(theta)`` of the uncertain inputs ``theta`` (see
:mod:`sv3dvision.core.solve`) with the outputs laid out by :class:`OutputLayout`. Its
Jacobian is sparse, and this module never forms it whole:

* the **camera inputs** (the VPs' tangent parameters, k1/k2 with σ, an assumed principal
  point) move everything: their few columns are central differences of the whole ``F``
  (matrix ``T``, all outputs by these inputs);
* a **click** moves the ray of its point, hence that point and the points constructed from
  it (its *descendants*) at a fixed camera centre ``C``; a **control point's xyz** moves
  that point and its descendants; a **reference length** moves nothing directly;
* the clicks of the points the position adjustment uses (the references' points, the
  control points and what they are constructed from: the set ``S``), the control xyz and
  the reference lengths also move ``C``, and ``C`` moves every point: ``dX/dC`` (3 x 3 a
  point) times ``dC/dtheta_b`` (3 x size of block b).

So ``dX_p/dtheta = T_p`` on the camera inputs, ``D_p J_C`` through the centre, ``L_pb`` on
the blocks b of p's own construction; a measurement's row is the chain rule through the
gradients of its value with respect to its points. Each covariance asked for (camera, C,
each point's 3 x 3, each measurement's σ) is assembled from these blocks and the
block-diagonal input covariance, at a cost proportional to its own inputs: the whole
propagation is linear in points, references, area vertices and measurements.

Steps and the central differences are those the dense Jacobian used, so values and σ agree
with it to rounding (``tests/core/test_golden_solve.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .centre_model import CentreModel, Overlay
from .measurements import measurement_gradient
from .points import ancestors, descendants
from .propagation import Layout
from .scene import PointSpec, ReferenceSpec

# measurements of at most this many points get direct columns (SceneFunction.propagate)
DIRECT_MAX_POINTS = 4
# the block names of the camera inputs (their columns of T are central differences of F)
CAMERA_BLOCKS = ("vp", "k", "pp", "intrinsics", "focal")


@dataclass
class InputBlocks:
    """The propagation's inputs: layout, block-diagonal covariance and difference steps.

    layout : :class:`~sv3dvision.core.propagation.Layout` of ``theta``; block names are
        ``("vp", axis)`` (2), ``("k",)`` (2), ``("pp",)`` (2), ``("click", id)`` (2, distorted
        px), ``("length", i)`` (1, m, reference i), ``("control", id)`` (3, m),
        ``("intrinsics",)`` (5, a given camera's whitened (f, cx, cy, k1, k2)), ``("focal",)``
        (1, px, a focal length prior).
    cov : {block name: (size, size) covariance}; the blocks are independent.
    steps : (layout.size,) central-difference step of every parameter.
    """

    layout: Layout = field(default_factory=Layout)
    cov: dict = field(default_factory=dict)
    steps: list = field(default_factory=list)

    def add(self, name, cov: np.ndarray, step: float) -> None:
        cov = np.atleast_2d(np.asarray(cov, float))
        self.layout.add(name, len(cov))
        self.cov[name] = cov
        self.steps.extend([step] * len(cov))

    @property
    def camera_names(self) -> list:
        return [n for n in self.layout if n[0] in CAMERA_BLOCKS]

    def camera_cov(self) -> np.ndarray:
        """Covariance of the camera inputs, stacked in the order of :attr:`camera_names`."""
        names = self.camera_names
        n = sum(len(self.cov[b]) for b in names)
        out, k = np.zeros((n, n)), 0
        for b in names:
            m = len(self.cov[b])
            out[k : k + m, k : k + m] = self.cov[b]
            k += m
        return out


class OutputLayout(Layout):
    """Layout of ``F``'s outputs: ``("intrinsics",)`` f, cx, cy (px); ``("angles",)`` axis,
    tilt, swing (deg); ``("C",)`` the camera centre (m); ``("point", id)`` each point's
    XYZ (m); ``("measurement", k)`` measurement k's value; ``("horizon",)`` the horizon's
    edge values (:func:`~sv3dvision.core.horizon.edge_values`)."""

    def __init__(self, point_ids, n_measurements: int, n_horizon: int):
        super().__init__()
        self.add(("intrinsics",), 3)
        self.add(("angles",), 3)
        self.add(("C",), 3)
        for pid in point_ids:
            self.add(("point", pid), 3)
        for k in range(n_measurements):
            self.add(("measurement", k), 1)
        self.add(("horizon",), n_horizon)


def symmetric(C: np.ndarray) -> np.ndarray:
    return 0.5 * (C + C.T)


@dataclass
class Propagated:
    """The covariances a solve reports (first order).

    cov_intrinsics : (3, 3) of f, cx, cy (px^2). cov_angles : (3, 3) of axis, tilt, swing
    (deg^2). cov_horizon : (3, 3) of the horizon's edge values. cov_C : (3, 3) of the
    camera centre (m^2). cov_points : {id: (3, 3)} (m^2). sigma_measurements : σ of each
    measurement, in the order asked for (0 for one that cannot be evaluated).
    """

    cov_intrinsics: np.ndarray
    cov_angles: np.ndarray
    cov_horizon: np.ndarray
    cov_C: np.ndarray
    cov_points: dict[str, np.ndarray]
    sigma_measurements: list[float]


class SceneFunction:
    """``F(theta)``: the uncertain inputs to camera, centre, points and measurements, in
    stages (camera, rays, adjustment, constructions, measurements) that the block-sparse
    Jacobian differentiates separately (module docstring).

    camera_of : ``theta -> Camera`` (:class:`~sv3dvision.core.camera.Camera`, no centre),
        depending on the camera inputs only. rays_of : ``(camera, distorted px (N, 2)) ->
        (undistorted px, world rays)``. adjust : ``(rays, points, order, references,
        controls, camera, uv) -> Adjustment``.
    """

    def __init__(
        self,
        inputs: InputBlocks,
        points: dict[str, PointSpec],
        order: list[str],
        refs: list[ReferenceSpec],
        valid_refs: list[int],
        controls: list[str],
        measurements: list,
        measurable: list[bool],
        scaled: bool,
        camera_of,
        rays_of,
        adjust,
        constructions,
        measure_fn,
        edge_values_fn,
        n_horizon: int,
    ):
        self.inputs, self.points, self.order = inputs, points, order
        self.pids = list(points)
        self.refs, self.valid_refs, self.controls = refs, valid_refs, controls
        self.measurements, self.measurable, self.scaled = measurements, measurable, scaled
        self.camera_of, self.rays_of, self.adjust = camera_of, rays_of, adjust
        self.reconstruct, self.measure, self.edge_values = constructions, measure_fn, edge_values_fn
        self.out = OutputLayout(self.pids, len(measurements), n_horizon)
        lay = inputs.layout
        self.click_index = lay.indices([("click", p) for p in self.pids])
        self.xy = np.array([points[p].xy for p in self.pids], float).reshape(-1, 2)
        # the points the position adjustment uses: references' points, control points and
        # what they are constructed from
        used = [q for i in valid_refs for q in refs[i].points] + list(controls)
        self.adjusted = ancestors(points, used)
        self.adjusted_order = [q for q in order if q in self.adjusted]
        self.adjusted_points = {q: points[q] for q in self.adjusted_order}

    # --- stages
    def _rays(self, cam, xy):
        if not self.pids:
            return {}, {}
        und, dirs = self.rays_of(cam, xy)
        return dict(zip(self.pids, und)), dict(zip(self.pids, dirs))

    def _references(self, theta) -> list[ReferenceSpec]:
        lay = self.inputs.layout
        return [
            ReferenceSpec(
                self.refs[i].points,
                self.refs[i].length + lay.block(theta, ("length", i))[0],
                self.refs[i].sigma,
            )
            for i in self.valid_refs
        ]

    def _controls(self, theta) -> dict[str, np.ndarray]:
        lay = self.inputs.layout
        return {
            pid: np.asarray(self.points[pid].xyz, float) + lay.block(theta, ("control", pid))
            for pid in self.controls
        }

    def evaluate(self, theta: np.ndarray, *, restricted: bool = False):
        """``(y, state)``: the outputs (:class:`OutputLayout`) and what they were made of
        (camera, uv, rays, references, controls, adjustment, X). ``restricted``: adjust on
        the points the adjustment uses only (same C; a perturbed column need not rebuild
        the others twice)."""
        cam = self.camera_of(theta)
        xy = self.xy + theta[self.click_index].reshape(-1, 2)
        uv, rays = self._rays(cam, xy)
        rr, ctl = self._references(theta), self._controls(theta)
        adj = None
        if self.scaled:
            if restricted:
                adj = self.adjust(rays, self.adjusted_points, self.adjusted_order, rr, ctl, cam, uv)
            else:
                adj = self.adjust(rays, self.points, self.order, rr, ctl, cam, uv)
            C = adj.C
        else:
            C = np.array([0.0, 0.0, 1.0])
        X = self.reconstruct(C, rays, self.points, self.order, ctl)
        out = self.out
        y = np.zeros(out.size)
        y[out[("intrinsics",)]] = (cam.f, cam.cx, cam.cy)
        y[out[("angles",)]] = self.angles(cam.R)
        y[out[("C",)]] = C
        for pid in self.pids:
            y[out[("point", pid)]] = X[pid]
        for k, m in enumerate(self.measurements):
            y[out[("measurement", k)]] = (
                self.measure(m.kind, [X[q] for q in m.points]) if self.measurable[k] else 0.0
            )
        y[out[("horizon",)]] = self.edge_values(cam)
        state = dict(
            cam=cam, uv=uv, rays=rays, refs=rr, controls=ctl, adjustment=adj, C=C, X=X, xy=xy
        )
        return y, state

    angles = None  # set by the solver: R -> (axis, tilt, swing)

    # --- the block-sparse Jacobian and the covariances
    def propagate(self, theta0: np.ndarray, state0: dict) -> Propagated:
        inputs, lay, out = self.inputs, self.inputs.layout, self.out
        steps = np.asarray(inputs.steps, float)
        cam_idx = lay.indices(inputs.camera_names)
        T = np.zeros((out.size, len(cam_idx)))
        for j, k in enumerate(cam_idx):
            dx = np.zeros(lay.size)
            dx[k] = steps[k]
            T[:, j] = (
                self.evaluate(theta0 + dx, restricted=True)[0]
                - self.evaluate(theta0 - dx, restricted=True)[0]
            ) / (2.0 * steps[k])
        S_cam = inputs.camera_cov()

        def cam_cov(name):
            Tr = T[out[name], :]
            return symmetric(Tr @ S_cam @ Tr.T)

        cam, X0, C0 = state0["cam"], state0["X"], state0["C"]
        rays0, uv0, ctl0 = state0["rays"], state0["uv"], state0["controls"]
        desc = descendants(self.points, self.order)
        L: dict[str, list] = {pid: [] for pid in self.pids}  # id -> [(block, (3, size))]
        JC: dict = {}  # block -> (3, size): dC / d block
        D: dict[str, np.ndarray] = {}
        # block -> [(step, (C, rays, xyz) +, (C, rays, xyz) -)]: each perturbation of the
        # clicks and control points, with the centre it gives (C0 outside the adjustment)
        self.moves: dict = {}
        if self.scaled:
            centre = CentreModel(
                self.adjusted_points,
                self.adjusted_order,
                rays0,
                state0["refs"],
                ctl0,
                self._centre_of_adjustment(cam),
                uv0,
            )
            h = 1e-5 * max(1.0, float(np.max(np.abs(C0))))
            for i in range(3):
                e = np.zeros(3)
                e[i] = h
                Xp = self.reconstruct(C0 + e, rays0, self.points, self.order, ctl0)
                Xm = self.reconstruct(C0 - e, rays0, self.points, self.order, ctl0)
                for pid in self.pids:
                    D.setdefault(pid, np.zeros((3, 3)))[:, i] = (Xp[pid] - Xm[pid]) / (2.0 * h)
        self._click_columns(theta0, state0, steps, desc, L, JC, centre if self.scaled else None)
        if self.scaled:
            self._other_columns(steps, desc, X0, C0, rays0, ctl0, L, JC, centre)
        self.blocks = dict(T=T, L=L, JC=JC, D=D)  # the Jacobian's blocks (for tests)
        S_C = np.zeros((3, 3))
        for b, J in JC.items():
            S_C += J @ inputs.cov[b] @ J.T

        rank = {pid: k for k, pid in enumerate(self.order)}

        def block_cov(T_row, D_row, local: dict, ids, value, direct: bool):
            """Covariance of outputs ``value(X)`` of the points ``ids``: rows T_row (camera
            inputs), D_row (d/dC) and the local blocks {block: J at fixed C, by the chain
            rule}. With ``direct`` (and always for a block that also moves C) a block's
            column is taken directly instead, as the dense Jacobian did: central
            differences of the output with the points rebuilt at the perturbed input and
            centre. The parts through C and through the points nearly cancel for what the
            references fix (a reference's own points), where a sum of separately rounded
            differences would lose digits; a direct column costs what the output's points
            cost, so it is used for measurements of at most 4 points."""
            c = T_row @ S_cam @ T_row.T
            chain = None
            if D_row is not None:
                S_out = S_C.copy()
                for b in local:
                    if b in JC:
                        S_out -= JC[b] @ inputs.cov[b] @ JC[b].T
                c = c + D_row @ S_out @ D_row.T
            for b, J in local.items():
                if b in self.moves and (direct or (D_row is not None and b in JC)):
                    if chain is None:
                        chain = sorted(ancestors(self.points, ids), key=rank.__getitem__)
                    J = self._total_column(b, chain, value, rays0, ctl0, X0)
                c = c + J @ inputs.cov[b] @ J.T
            return symmetric(c)

        cov_points = {}
        for pid in self.pids:
            # a point's column at fixed C is its direct difference already (L)
            cov_points[pid] = block_cov(
                T[out[("point", pid)], :],
                D.get(pid),
                dict(L[pid]),
                [pid],
                lambda X, pid=pid: X[pid],
                direct=False,
            )
        sig = []
        for k, m in enumerate(self.measurements):
            if not self.measurable[k] or (not self.scaled and m.kind != "angle"):
                sig.append(0.0)
                continue
            grads = measurement_gradient(m.kind, [X0[q] for q in m.points])
            g: dict[str, np.ndarray] = {}
            for q, gq in zip(m.points, grads):
                g[q] = g[q] + gq if q in g else gq
            D_row = sum(gq @ D[q] for q, gq in g.items())[None, :] if self.scaled else None
            local: dict = {}
            for q, gq in g.items():
                for b, J in L[q]:
                    row = gq[None, :] @ J
                    local[b] = local[b] + row if b in local else row
            if D_row is not None:  # support blocks that move C only (a control's click)
                for q in g:
                    if ("click", q) in JC and ("click", q) not in local:
                        local[("click", q)] = np.zeros((1, 2))

            def value(X, m=m):
                return np.array([self.measure(m.kind, [X[q] for q in m.points])])

            var = block_cov(
                T[out[("measurement", k)], :],
                D_row,
                local,
                list(g),
                value,
                direct=len(m.points) <= DIRECT_MAX_POINTS,
            )
            sig.append(float(np.sqrt(max(var[0, 0], 0.0))))
        cov_C = cam_cov(("C",)) + symmetric(S_C)
        return Propagated(
            cam_cov(("intrinsics",)),
            cam_cov(("angles",)),
            cam_cov(("horizon",)),
            cov_C,
            cov_points,
            sig,
        )

    def _total_column(self, b, chain, value, rays0, ctl0, X0) -> np.ndarray:
        """d value / d block ``b`` by central differences of ``value`` of the points
        ``chain`` rebuilt at the perturbed input and centre (for a block that leaves C
        alone, the points its column rebuilt already)."""
        cols = []
        for h, plus, minus in self.moves[b]:
            v = []
            for C, rays, xyz, local in (plus, minus):
                if local is not None:
                    X = Overlay(X0, local)
                else:
                    X = self.reconstruct(
                        C,
                        Overlay(rays0, rays),
                        self.points,
                        chain,
                        {**ctl0, **xyz} if xyz else ctl0,
                    )
                v.append(np.asarray(value(X), float))
            cols.append((v[0] - v[1]) / (2.0 * h))
        return np.stack(cols, axis=1)

    def _centre_of_adjustment(self, cam):
        def adjust(rays, refs, controls, uv):
            return self.adjust(
                rays, self.adjusted_points, self.adjusted_order, refs, controls, cam, uv
            ).C

        return adjust

    def _click_columns(self, theta0, state0, steps, desc, L, JC, centre) -> None:
        """Columns of the clicks: their points and descendants at fixed C (L), and C (JC)
        for the points the adjustment uses. The perturbed rays of all points are made in one
        vectorised call per coordinate and sign (each point moved by its own step)."""
        if not self.pids:
            return
        lay = self.inputs.layout
        cam, X0, C0 = state0["cam"], state0["X"], state0["C"]
        rays0, ctl0, xy0 = state0["rays"], state0["controls"], state0["xy"]
        st = steps[self.click_index].reshape(-1, 2)
        moved = {}
        for c in (0, 1):
            for sign in (1.0, -1.0):
                xy = xy0.copy()
                xy[:, c] += sign * st[:, c]
                moved[c, sign] = self._rays(cam, xy)
        for i, pid in enumerate(self.pids):
            b = ("click", pid)
            known = self.points[pid].on == "known"
            aff = [] if known else desc[pid]
            in_adj = centre is not None and pid in self.adjusted
            Lb = {q: np.zeros((3, 2)) for q in aff}
            Jb = np.zeros((3, 2))
            for c in (0, 1):
                res = {}
                for sign in (1.0, -1.0):
                    uv_s, rays_s = moved[c, sign]
                    ray = {pid: rays_s[pid]}
                    Xs = {}
                    if aff:
                        Xs = self.reconstruct(
                            C0, Overlay(rays0, ray), self.points, aff, ctl0, base=X0
                        )
                    Cs = None
                    if in_adj:
                        Cs = centre.centre(
                            moved_rays=ray,
                            affected=[q for q in aff if q in self.adjusted],
                            uv={pid: uv_s[pid]},
                        )
                    res[sign] = (Xs, Cs, ray)
                h2 = 2.0 * st[i, c]
                for q in aff:
                    Lb[q][:, c] = (res[1.0][0][q] - res[-1.0][0][q]) / h2
                if in_adj:
                    Jb[:, c] = (res[1.0][1] - res[-1.0][1]) / h2
                Cp, Cm = (res[1.0][1], res[-1.0][1]) if in_adj else (C0, C0)
                local = (None, None) if in_adj else (res[1.0][0], res[-1.0][0])
                self.moves.setdefault(b, []).append(
                    (st[i, c], (Cp, res[1.0][2], {}, local[0]), (Cm, res[-1.0][2], {}, local[1]))
                )
            for q in aff:
                L[q].append((b, Lb[q]))
            if in_adj:
                JC[b] = Jb
        del lay, theta0

    def _other_columns(self, steps, desc, X0, C0, rays0, ctl0, L, JC, centre) -> None:
        """Columns of the reference lengths (C only) and the control points' xyz."""
        lay = self.inputs.layout
        for j, i in enumerate(self.valid_refs):
            b = ("length", i)
            h = steps[lay[b]][0]
            L0 = self.refs[i].length
            Cp = centre.centre(length=(j, L0 + h))
            Cm = centre.centre(length=(j, L0 - h))
            JC[b] = ((Cp - Cm) / (2.0 * h))[:, None]
        for pid in self.controls:
            b = ("control", pid)
            hs = steps[lay[b]]
            aff = desc[pid]
            Lb = {q: np.zeros((3, 3)) for q in aff}
            Jb = np.zeros((3, 3))
            for c in range(3):
                res = {}
                for sign in (1.0, -1.0):
                    xyz = ctl0[pid].copy()
                    xyz[c] += sign * hs[c]
                    ctl = {**ctl0, pid: xyz}
                    Xs = self.reconstruct(C0, rays0, self.points, aff, ctl, base=X0)
                    res[sign] = (Xs, centre.centre(controls={pid: xyz}), xyz)
                for q in aff:
                    Lb[q][:, c] = (res[1.0][0][q] - res[-1.0][0][q]) / (2.0 * hs[c])
                Jb[:, c] = (res[1.0][1] - res[-1.0][1]) / (2.0 * hs[c])
                self.moves.setdefault(b, []).append(
                    (
                        hs[c],
                        (res[1.0][1], {}, {pid: res[1.0][2]}, None),
                        (res[-1.0][1], {}, {pid: res[-1.0][2]}, None),
                    )
                )
            for q in aff:
                L[q].append((b, Lb[q]))
            JC[b] = Jb
