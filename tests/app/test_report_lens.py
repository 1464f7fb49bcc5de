"""The report says which lens the numbers used: a camera profile by file and SHA-256, a lens
measured on the photo with its σ (never "assumed free of distortion" when it was not)."""

from __future__ import annotations

import numpy as np

from sv3dvision.app import document
from sv3dvision.app.report import assumptions
from sv3dvision.core.scene import CameraProfileRef
from sv3dvision.model.project import CameraKnowns

from .test_lens import _document


def test_a_lens_measured_on_the_photo_is_stated_with_its_sigma(tmp_path):
    doc = _document(tmp_path)
    solution = document.solve(doc.project, doc.image)
    text = " ".join(assumptions(doc.project, solution))
    assert "measured on the photograph" in text and "±" in text
    assert "assumed free of distortion" not in text


def test_the_camera_profile_is_named_by_file_and_sha256(tmp_path):
    doc = _document(tmp_path)
    cov = np.diag([4.0, 1.0, 1.0, 1e-4, 1e-4])
    ref = CameraProfileRef(
        str(tmp_path / "camera.json"),
        "ab" * 32,
        (640, 480),
        520.0,
        (322.0, 236.0),
        -0.25,
        0.0,
        tuple(tuple(float(x) for x in row) for row in cov),
    )
    doc.project.camera = CameraKnowns(profile=ref)
    solution = document.solve(doc.project, doc.image)
    text = " ".join(assumptions(doc.project, solution))
    assert str(tmp_path / "camera.json") in text and "ab" * 32 in text
