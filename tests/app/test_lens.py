"""The lens of a project that states none: measured on its photo, with σ and a warning, the
same in measure and the window's controller; never k1 = k2 = 0 taken as exact."""

from __future__ import annotations

import cv2
import numpy as np

from sv3dvision.app import document
from sv3dvision.app.lens import document_solver
from sv3dvision.core.distortion import UNKNOWN_LENS_SIGMA_K1
from sv3dvision.model.controller import Controller
from sv3dvision.model.lens import LENS_ESTIMATED, LENS_UNKNOWN, PhotoLensSolver
from sv3dvision.model.project import CameraKnowns, scene_inputs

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
    lens = [p for p in solved.solution.problems if p.code == LENS_ESTIMATED]
    assert len(lens) == 1 and lens[0].severity == "warning"  # said, never silent
    assert lens[0].message.startswith("lens distortion not known:")
    cam = solved.solution.as_dict()["camera"]
    sk1 = cam["k1_sigma"]
    assert 0 < sk1 < 0.05 and abs(cam["k1"] - -0.25) < 3 * sk1, (cam["k1"], sk1)
    assert doc.project.camera.k_sigma is None  # the project is not edited
    # the window's solver gives the same numbers for the same project
    window = Controller(doc.project, solver=document_solver(lambda: doc.image)).solution
    assert window.as_dict() == solved.solution.as_dict()


def test_no_photo_gets_the_unknown_lens_prior_and_says_so(tmp_path):
    doc = _document(tmp_path)
    inputs = scene_inputs(doc.project)
    solution = PhotoLensSolver(lambda: None)(inputs)
    assert solution.problems[0].code == LENS_UNKNOWN
    assert "cannot be read" in solution.problems[0].message
    assert solution.camera is not None and solution.camera.k_sigma == (UNKNOWN_LENS_SIGMA_K1, 0.0)


def test_the_prior_widens_the_sigma_of_k1_0_taken_as_exact(tmp_path):
    doc = _document(tmp_path, k1=0.0)
    exact = scene_inputs(doc.project)
    assert PhotoLensSolver(lambda: None)(exact).measurements == []  # no measurement asked
    c_exact = Controller(doc.project).solution.camera
    c_prior = PhotoLensSolver(lambda: None)(exact).camera
    assert c_exact is not None and c_prior is not None
    assert np.sqrt(c_prior.cov_intrinsics[0, 0]) > np.sqrt(c_exact.cov_intrinsics[0, 0])


def test_a_given_lens_is_kept_and_nothing_is_said(tmp_path):
    doc = _document(tmp_path)
    doc.project.camera = CameraKnowns(k1=-0.2)
    solution = document.solve(doc.project, doc.image)
    assert not [p for p in solution.problems if p.code in (LENS_ESTIMATED, LENS_UNKNOWN)]
    assert solution.camera is not None and solution.camera.k1 == -0.2
