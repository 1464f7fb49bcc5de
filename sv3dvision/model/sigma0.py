"""The σ of the clicks from the data, where a project has redundancy (several references).

The stated ``point_sigma_px`` is the operator's claim. With two or more references, each
one can be predicted from the others (the camera and the clicks alone): its leave-one-out
standardised residual ``z_i = (d_i - L_i) / sqrt(σ(d_i)² + σ(L_i)²)``, where ``d_i`` is the
distance the solve gives between the reference's points when the other references set the
scale and ``σ(d_i)`` its σ (clicks, camera, the other references). With honest σ the
``z_i`` have unit variance, so ``σ0 = sqrt(mean z_i²)`` is the a-posteriori σ of unit weight
of the clicks. :class:`ClickSigma0Solver` uses it when it is larger than 1: every click's σ
is ``σ0 · point_sigma_px`` and a warning says so (the stated σ is kept when the data agree
with it: σ0 is then not significant evidence for smaller σ).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from ..core.problems import Problem
from ..core.scene import MeasurementSpec, SceneInputs

if TYPE_CHECKING:
    from ..core.solve import Solution

CLICK_SIGMA0 = "click_sigma0"
# leave-one-out costs one solve per reference: beyond this many, the σ0 is not computed
MAX_REFERENCES = 30


def click_sigma0(
    inputs: SceneInputs, solver: Callable[[SceneInputs], Solution]
) -> tuple[float, int] | None:
    """``(σ0, n)``: the a-posteriori σ of unit weight of the clicks from ``n`` references
    predicted by the others (see the module doc), or None with fewer than two usable."""
    refs = list(inputs.references)
    if not 2 <= len(refs) <= MAX_REFERENCES:
        return None
    z = []
    for i, ref in enumerate(refs):
        probe = MeasurementSpec(f"reference {i + 1}", "distance", list(ref.points))
        sol = solver(replace(inputs, references=refs[:i] + refs[i + 1 :], measurements=[probe]))
        res = next((m for m in sol.measurements if m.id == probe.id), None)
        if res is None or res.value is None or not res.sigma or not np.isfinite(res.sigma):
            continue
        z.append((res.value - ref.length) / float(np.hypot(res.sigma, ref.sigma or 0.0)))
    if len(z) < 2:
        return None
    return float(np.sqrt(np.mean(np.square(z)))), len(z)


class ClickSigma0Solver:
    """``SceneInputs -> Solution``: ``solver``'s solution, re-solved with the clicks' σ
    scaled by σ0 when the references say it is larger than stated (with a warning)."""

    def __init__(self, solver: Callable[[SceneInputs], Solution]):
        self._solver = solver

    def __call__(self, inputs: SceneInputs) -> Solution:
        solution = self._solver(inputs)
        if not solution.ok or len(inputs.references) < 2:
            return solution
        est = click_sigma0(inputs, self._solver)
        if est is None or est[0] <= 1.0:
            return solution
        s0, n = est
        sigma = s0 * inputs.point_sigma_px
        solution = self._solver(replace(inputs, point_sigma_px=sigma))
        solution.problems.append(
            Problem(
                CLICK_SIGMA0,
                f"the {n} references disagree more than the stated σ of the clicks allows "
                f"(σ0 = {s0:.2f}, each reference predicted from the others): every point is "
                f"taken with σ {sigma:.2g} px instead of {inputs.point_sigma_px:g} px",
                "point_sigma_px",
                "warning",
            )
        )
        return solution
