"""model.lens: the lens of hand-drawn lines when none was given (never 0 as exact)."""

from __future__ import annotations

from sv3dvision.model.lens import apply_lens_estimate, estimate_project_lens, lens_unknown
from sv3dvision.model.project import CameraKnowns, ImageRef, Project

from ..core import chessboard_synthetic as cs
from ..core.test_lens_from_photo import _photo


def _project(lines) -> Project:
    return Project(
        image=ImageRef("/nowhere/board.png", None, *cs.SIZE),
        vanishing_lines={a: [tuple(map(float, s)) for s in v] for a, v in lines.items()},
    )


def test_the_lens_of_drawn_lines_is_measured_on_the_photo():
    gray, lines = _photo(-0.25)
    project = _project(lines)
    assert lens_unknown(project)
    est = estimate_project_lens(project, gray)
    assert project.camera.k_sigma is None  # estimating does not edit the project
    assert abs(est.k1 - -0.25) < max(3 * est.sigma_k1, 0.03) and 0 < est.sigma_k1 < 0.05
    apply_lens_estimate(project, est)
    assert project.camera.k1 == est.k1 and project.camera.k_sigma == (est.sigma_k1, 0.0)
    assert not lens_unknown(project)


def test_a_given_lens_is_not_unknown():
    project = _project({})
    project.camera = CameraKnowns(k1=-0.1)
    assert not lens_unknown(project)
