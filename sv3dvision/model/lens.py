"""The lens of a project whose lines were drawn by hand and whose lens was not given.

``k1 = k2 = 0`` taken as exact is what a user who does not know the lens silently gets, and on
a wide-angle photo it biases every measurement (the chessboard benchmark: 2-3 % median, 40-60 %
of the 95 % intervals holding the truth). :func:`estimate_project_lens` measures k1 with its σ
from the photo's own segments along the drawn lines
(:func:`sv3dvision.core.distortion.lens_for_drawn_lines`), or, when the photo cannot tell it,
gives k1 = 0 with the stated σ of an unknown lens; :func:`apply_lens_estimate` writes it to
the project as k1, k2 with ``k_sigma``, so the solve propagates it and the project says it.
The caller reads the photo (no file I/O here) and decides when to run it (a project without
``k1``, ``k2``, ``k_sigma`` or a profile).
"""

from __future__ import annotations

import numpy as np

from ..core.distortion import DistortionEstimate, lens_for_drawn_lines
from ..core.segments import detect_segments
from ..core.solve import solve_scene
from .project import Project, scene_inputs

# rounds of (solve for f with the current lens, estimate the lens with that f): k1 is on
# coordinates normalised by f, and f depends on the lens
ROUNDS = 2


def lens_unknown(project: Project) -> bool:
    """True when nothing is known of the lens: k1 = k2 = 0 without a σ and no profile."""
    cam = project.camera
    return (
        cam.k1 == 0.0
        and cam.k2 == 0.0
        and cam.k_sigma is None
        and getattr(cam, "profile", None) is None
    )


def estimate_project_lens(project: Project, gray: np.ndarray) -> DistortionEstimate:
    """The lens of ``project``'s hand-drawn lines from the photo ``gray`` ((H, W) grey
    image of the photo as displayed). Does not change ``project``."""
    work = project.copy()
    W, H = int(work.image.width or 0), int(work.image.height or 0)
    lines = {
        a: np.asarray(s, float).reshape(-1, 4)
        for a, s in work.vanishing_lines.items()
        if len(s) >= 2
    }
    ss = detect_segments(gray, min_length=4.0)
    est = DistortionEstimate()
    for _ in range(ROUNDS):
        sol = solve_scene(scene_inputs(work))
        cam = sol.camera
        f = cam.f if cam is not None else 0.9 * max(W, H)
        cx, cy = (cam.cx, cam.cy) if cam is not None else ((W - 1) / 2.0, (H - 1) / 2.0)
        est = lens_for_drawn_lines(ss.segments, ss.points, lines, f, cx, cy, max(W, H))
        apply_lens_estimate(work, est)
    return est


def apply_lens_estimate(project: Project, est: DistortionEstimate) -> None:
    """k1, k2 and their σ of ``est`` as the project's lens (propagated by the solve)."""
    cam = project.camera
    cam.k1, cam.k2 = float(est.k1), float(est.k2)
    cam.k_sigma = (float(est.sigma_k1), float(est.sigma_k2))
