"""app.lens: a project that states no lens is solved with the lens of its photo, with σ and a
warning; never k1 = k2 = 0 taken as exact."""

from __future__ import annotations

import cv2

from sv3dvision.app import document
from sv3dvision.app.lens import LENS_ESTIMATED, LENS_UNKNOWN, fill_unknown_lens
from sv3dvision.core.distortion import UNKNOWN_LENS_SIGMA_K1
from sv3dvision.model.project import CameraKnowns

from ..core.test_lens_from_photo import _photo


def _document(tmp_path, k1=-0.25):
    gray, lines = _photo(k1)
    path = tmp_path / "board.png"
    cv2.imwrite(str(path), gray)
    doc = document.open_photo(path)
    doc.project.vanishing_lines = {a: [tuple(map(float, s)) for s in v] for a, v in lines.items()}
    return doc


def test_measure_of_hand_drawn_lines_with_no_lens_measures_it_on_the_photo(tmp_path):
    doc = _document(tmp_path)
    solved = document.solve_document(doc, auto=False)
    codes = [p.code for p in solved.problems]
    assert LENS_ESTIMATED in codes  # a warning, never silent
    cam = doc.project.camera
    assert cam.k_sigma is not None and 0 < cam.k_sigma[0] < 0.05
    assert abs(cam.k1 - -0.25) < max(3 * cam.k_sigma[0], 0.03)
    out = solved.solution.as_dict()
    assert out["camera"]["k1"] == cam.k1  # the solve used it (and propagated its σ)
    message = next(p.message for p in solved.problems if p.code == LENS_ESTIMATED)
    assert message.startswith("lens distortion not known:") and "segments" in message


def test_a_photo_that_cannot_be_read_gets_the_unknown_lens_prior_and_says_so(tmp_path):
    doc = _document(tmp_path)
    problems = fill_unknown_lens(doc.project, None)
    assert [p.code for p in problems] == [LENS_UNKNOWN] and problems[0].severity == "warning"
    assert doc.project.camera.k_sigma == (UNKNOWN_LENS_SIGMA_K1, 0.0)
    assert "cannot be read" in problems[0].message


def test_a_given_lens_is_kept_and_nothing_is_said(tmp_path):
    doc = _document(tmp_path)
    doc.project.camera = CameraKnowns(k1=-0.2)
    assert fill_unknown_lens(doc.project, doc.image) == []
    assert doc.project.camera.k1 == -0.2 and doc.project.camera.k_sigma is None
