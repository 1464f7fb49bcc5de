"""The lens of a project that states none: measured on its photo, never 0 as exact.

``k1 = k2 = 0`` without a σ and no camera profile says nothing of the lens. Taken as exact,
on a wide-angle photo it biases every measurement with no warning (the chessboard benchmark:
2-3 % median, 40-60 % of the 95 % intervals holding the truth). :class:`PhotoLensSolver`
is the solver (``SceneInputs -> Solution``) the window's controller and ``measure`` use: for
inputs that state no lens it measures k1 (k2) with σ from the photo's own segments along the
lines and the lines' concurrence (:func:`sv3dvision.core.distortion.lens_for_drawn_lines`),
or takes k1 = 0 with the stated σ of an unknown lens when the photo cannot tell it or cannot
be read, solves with that lens (its σ propagated into every result) and says so in a
warning. The project is not edited: the lens is re-measured for the lines the project has,
so the window, ``measure`` and a saved project give the same numbers.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from ..core.distortion import UNKNOWN_LENS_SIGMA_K1, DistortionEstimate, lens_for_drawn_lines
from ..core.problems import Problem
from ..core.scene import CameraPrior, SceneInputs
from ..core.segments import detect_segments
from .project import Project, scene_inputs

if TYPE_CHECKING:
    from ..core.solve import Solution

# rounds of (solve for f with the current lens, estimate the lens with that f): k1 is on
# coordinates normalised by f, and f depends on the lens
ROUNDS = 2
LENS_ESTIMATED = "lens_estimated"
LENS_UNKNOWN = "lens_unknown"
WHERE = "camera.k1"
ADVICE = "give k1, k2 (with camera.k_sigma) or a camera profile from 'sv3dvision calibrate'"


def _solve_scene() -> Callable[[SceneInputs], Solution]:
    # imported when needed: the solver pulls in scipy.stats (~0.7 s), which need not delay
    # the window's start
    from ..core.solve import solve_scene

    return solve_scene


def prior_lens_unknown(prior: CameraPrior) -> bool:
    """True when the solver's camera states nothing of the lens: k1 = k2 = 0 without a σ,
    no calibrated covariance."""
    return (
        prior.k1 == 0.0
        and prior.k2 == 0.0
        and prior.k_sigma is None
        and prior.intrinsics_cov is None
        and prior.profile is None
    )


def lens_unknown(project: Project) -> bool:
    """True when nothing is known of the lens: k1 = k2 = 0 without a σ and no profile."""
    cam = project.camera
    return (
        cam.k1 == 0.0
        and cam.k2 == 0.0
        and cam.k_sigma is None
        and getattr(cam, "profile", None) is None
    )


def with_lens(inputs: SceneInputs, est: DistortionEstimate) -> SceneInputs:
    """``inputs`` solved with the lens ``est`` (k1, k2 and their σ, propagated)."""
    camera = replace(
        inputs.camera,
        k1=float(est.k1),
        k2=float(est.k2),
        k_sigma=(float(est.sigma_k1), float(est.sigma_k2)),
    )
    return replace(inputs, camera=camera)


def unknown_lens_prior(why: str) -> DistortionEstimate:
    """k1 = 0 ± the σ of an unknown lens, k2 = 0 ± 0, with the reason."""
    return DistortionEstimate(
        0.0,
        0.0,
        UNKNOWN_LENS_SIGMA_K1,
        0.0,
        applied=True,
        reason=f"{why}: k1 = 0 ± {UNKNOWN_LENS_SIGMA_K1:g}, the prior of an unknown lens",
    )


def estimate_lens(
    inputs: SceneInputs,
    segments: np.ndarray,
    points: list[np.ndarray],
    solver: Callable[[SceneInputs], Solution] | None = None,
) -> DistortionEstimate:
    """The lens of ``inputs``' lines from the photo's ``segments`` (N, 4) and their edge
    ``points`` (:func:`~sv3dvision.core.segments.detect_segments`); see the module doc."""
    solve = solver or _solve_scene()
    W, H = int(inputs.width), int(inputs.height)
    lines = {a: np.asarray(s, float).reshape(-1, 4) for a, s in inputs.lines.items() if len(s) >= 2}
    est = DistortionEstimate()
    work = inputs
    for _ in range(ROUNDS):
        cam = solve(work).camera
        f = cam.f if cam is not None else 0.9 * max(W, H)
        cx, cy = (cam.cx, cam.cy) if cam is not None else ((W - 1) / 2.0, (H - 1) / 2.0)
        est = lens_for_drawn_lines(segments, points, lines, f, cx, cy, max(W, H))
        work = with_lens(inputs, est)
    return est


def lens_warning(est: DistortionEstimate) -> Problem:
    """The warning that says which lens a project stating none was solved with."""
    prior = est.k1 == 0.0 and est.sigma_k1 == UNKNOWN_LENS_SIGMA_K1
    return Problem(
        LENS_UNKNOWN if prior else LENS_ESTIMATED,
        f"lens distortion not known: {est.reason}; propagated into every sigma; {ADVICE}",
        WHERE,
        "warning",
    )


class PhotoLensSolver:
    """``SceneInputs -> Solution``: inputs that state no lens (:func:`prior_lens_unknown`)
    are solved with the lens measured on the photo, with its σ and :func:`lens_warning`
    first among the problems; other inputs as ``solver`` solves them.

    photo : () -> (H, W) grey image of the photo as displayed, or None when it cannot be
        read (called when a lens is needed; the window's photo may be located later).
    The photo's segments are detected once; the estimate is kept for the last lines and
    camera (a click does not re-measure the lens). Safe to call from one worker thread at a
    time (a lock guards the caches).
    """

    def __init__(
        self,
        photo: Callable[[], np.ndarray | None],
        solver: Callable[[SceneInputs], Solution] | None = None,
    ):
        self._photo = photo
        self._solver: Callable[[SceneInputs], Solution] = solver or _solve_scene()
        self._lock = threading.Lock()
        self._segments: tuple[int, np.ndarray, list[np.ndarray]] | None = None
        self._last: tuple[bytes, DistortionEstimate] | None = None

    def lens(self, inputs: SceneInputs) -> DistortionEstimate:
        """The lens :meth:`__call__` solves ``inputs`` with (see the class doc)."""
        with self._lock:
            key = repr((inputs.width, inputs.height, inputs.camera)).encode() + b"".join(
                a.encode() + np.ascontiguousarray(v, float).tobytes()
                for a, v in sorted(inputs.lines.items())
            )
            if self._last is not None and self._last[0] == key:
                return self._last[1]
            directions = sum(len(v) >= 2 for v in inputs.lines.values())
            gray = self._photo() if directions >= 2 else None
            if directions < 2:  # nothing to solve yet: no need to read the photo's segments
                est = unknown_lens_prior("fewer than two directions have two lines")
            elif gray is None:
                est = unknown_lens_prior("the photo cannot be read")
            else:
                if self._segments is None or self._segments[0] != id(gray):
                    ss = detect_segments(np.asarray(gray), min_length=4.0)
                    self._segments = (id(gray), ss.segments, ss.points)
                _, segs, pts = self._segments
                est = estimate_lens(inputs, segs, pts, self._solver)
            self._last = (key, est)
            return est

    def __call__(self, inputs: SceneInputs) -> Solution:
        if not prior_lens_unknown(inputs.camera):
            return self._solver(inputs)
        est = self.lens(inputs)
        solution = self._solver(with_lens(inputs, est))
        solution.problems.insert(0, lens_warning(est))
        return solution


def estimate_project_lens(project: Project, gray: np.ndarray) -> DistortionEstimate:
    """The lens of ``project``'s lines from the photo ``gray`` ((H, W) grey image of the
    photo as displayed). Does not change ``project``."""
    ss = detect_segments(np.asarray(gray), min_length=4.0)
    return estimate_lens(scene_inputs(project), ss.segments, ss.points)


def apply_lens_estimate(project: Project, est: DistortionEstimate) -> None:
    """k1, k2 and their σ of ``est`` as the project's lens (propagated by the solve)."""
    cam = project.camera
    cam.k1, cam.k2 = float(est.k1), float(est.k2)
    cam.k_sigma = (float(est.sigma_k1), float(est.sigma_k2))
