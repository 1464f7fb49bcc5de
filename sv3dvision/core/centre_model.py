"""The camera centre as a function of the position adjustment's inputs, for the
block-sparse propagation (:mod:`.uncertainty`): a change of a few points changes a few
terms of the adjustment, so each column of the Jacobian costs what those points cost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .points import reconstruct_points
from .position import _ref_weight
from .scene import PointSpec, ReferenceSpec


@dataclass
class CentreModel:
    """The camera centre as a function of the adjustment's inputs, at a fixed camera.

    Without control points the adjustment is the closed form of
    :func:`~sv3dvision.core.position.adjust_position` (``C = h (c_x, c_y, 1)``, ``h = sum w L d
    / sum w d^2`` over the references, ``d`` a reference's length in the unit world
    ``C0 = (0, 0, 1)``), so a change of a few points changes a few terms of the two sums:
    each column costs what those points cost. With control points ``adjust(**changes)``
    re-runs the adjustment on the points it uses only.
    """

    points: dict[str, PointSpec]
    order: list[str]
    rays: dict[str, np.ndarray]
    refs: list[ReferenceSpec]
    controls: dict[str, np.ndarray]
    adjust: object  # (rays, refs, controls, uv) -> C, the adjustment on the points it uses
    uv: dict[str, np.ndarray]

    def __post_init__(self):
        self.datum = not self.controls
        if self.datum:
            self.C0 = np.array([0.0, 0.0, 1.0])
            self.X1 = reconstruct_points(self.C0, self.rays, self.points, self.order)
            self.first = self.refs[0].points[0]
            self.terms = [self._terms(r, self.X1) for r in self.refs]
            w = np.array([t[0] for t in self.terms])
            L = np.array([t[1] for t in self.terms])
            d1 = np.array([t[2] for t in self.terms])
            self.A, self.B = float(np.sum(w * L * d1)), float(np.sum(w * d1 * d1))
            self.refs_of: dict[str, list[int]] = {}
            for i, r in enumerate(self.refs):
                for q in set(r.points):
                    self.refs_of.setdefault(q, []).append(i)

    @staticmethod
    def _terms(r: ReferenceSpec, X1) -> tuple[float, float, float]:
        d1 = float(np.linalg.norm(X1[r.points[1]] - X1[r.points[0]]))
        return _ref_weight(r) ** 2, r.length, d1

    def centre(
        self,
        moved_rays: dict | None = None,
        affected: list[str] = (),
        length: tuple[int, float] | None = None,
        controls: dict | None = None,
        uv: dict | None = None,
    ) -> np.ndarray:
        """C with some inputs changed: ``moved_rays`` {id: ray} and the points ``affected``
        by them (in order), a reference ``length`` (index, new length), ``controls`` {id:
        xyz}, ``uv`` {id: undistorted px} of control points."""
        if not self.datum:
            rays = Overlay(self.rays, moved_rays or {})
            refs = list(self.refs)
            if length is not None:
                i, L = length
                refs[i] = ReferenceSpec(refs[i].points, L, refs[i].sigma)
            return self.adjust(
                rays, refs, {**self.controls, **(controls or {})}, {**self.uv, **(uv or {})}
            )
        A, B = self.A, self.B
        X1 = self.X1
        touched: set[int] = set()
        if moved_rays:
            X1 = Overlay(
                self.X1,
                reconstruct_points(
                    self.C0, Overlay(self.rays, moved_rays), self.points, affected, base=self.X1
                ),
            )
            for q in affected:
                touched.update(self.refs_of.get(q, ()))
        if length is not None:
            touched.add(length[0])
        for i in touched:
            r = self.refs[i]
            if length is not None and length[0] == i:
                r = ReferenceSpec(r.points, length[1], r.sigma)
            w0, L0, d0 = self.terms[i]
            w, L, d = self._terms(r, X1)
            A += w * L * d - w0 * L0 * d0
            B += w * d * d - w0 * d0 * d0
        Xf = X1[self.first]
        return (A / B) * np.array([-Xf[0], -Xf[1], 1.0])


class Overlay(dict):
    """``changes`` over ``base`` without copying ``base`` (a column changes a few points of
    thousands). Only ``[]`` falls back to ``base``."""

    def __init__(self, base: dict, changes: dict):
        super().__init__(changes)
        self.base = base

    def __missing__(self, key):
        return self.base[key]
