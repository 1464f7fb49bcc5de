"""Camera panel: "Use calibration…" (a camera profile) and "Use EXIF focal" (a prior with
its σ), each one undo step."""

from __future__ import annotations

from PySide6.QtCore import Qt

from sv3dvision.core.focal_prior import FocalPrior
from sv3dvision.io.camera_profile import save_camera_profile
from sv3dvision.io.image import sha256_file

from ..io.test_camera_profile import _profile
from .conftest import settle


def _open(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    return w


def test_use_calibration_names_the_profile_and_is_one_undo_step(make_window, sample, qtbot):
    w = _open(make_window, sample)
    img = w.controller.project.image
    profile = _profile()
    profile.width, profile.height = img.width, img.height
    path = sample.parent / "camera.json"
    save_camera_profile(profile, path)
    before = w.controller.project.camera
    w.prompts.set(open_path=str(path))
    qtbot.mouseClick(w.camera_panel.use_calibration, Qt.LeftButton)
    cam = w.controller.project.camera
    assert cam.profile is not None and cam.profile.sha256 == sha256_file(path)
    settle(w)
    assert w.controller.solution.camera.k1 == profile.k1  # the profile's lens is used
    assert str(path) in w.camera_panel.use_calibration.toolTip()
    w.controller.undo()
    assert w.controller.project.camera == before


def test_a_profile_for_another_photo_size_is_refused_in_words(make_window, sample, qtbot):
    w = _open(make_window, sample)
    profile = _profile()
    profile.width, profile.height = 17, 13
    path = sample.parent / "camera.json"
    save_camera_profile(profile, path)
    before = w.controller.project.camera
    w.prompts.set(open_path=str(path))
    qtbot.mouseClick(w.camera_panel.use_calibration, Qt.LeftButton)
    assert w.controller.project.camera == before
    assert w.prompts.errors and "camera profile" in w.prompts.errors[-1]


class _Exif:
    focal_plane_px_per_mm = None

    def focal_prior(self, width, height):
        return FocalPrior(1234.5, 40.0, "EXIF 35 mm-equivalent focal length 28 mm")


def test_use_exif_focal_is_a_prior_with_its_sigma_in_one_undo_step(make_window, sample, qtbot):
    w = _open(make_window, sample)
    panel = w.camera_panel
    assert not panel.use_exif.isEnabled()  # the sample has no EXIF focal length
    img = w.controller.project.image
    panel.set_exif(_Exif(), img.width, img.height)
    assert panel.use_exif.isEnabled() and "1234.5 ± 40.0 px" in panel.use_exif.toolTip()
    before = w.controller.project.camera
    qtbot.mouseClick(panel.use_exif, Qt.LeftButton)
    cam = w.controller.project.camera
    assert (cam.focal_px, cam.focal_sigma_px, cam.focal_source) == (1234.5, 40.0, "exif")
    w.controller.undo()
    assert w.controller.project.camera == before


def test_no_lens_given_the_window_measures_it_on_the_photo(make_window, sample):
    # the window solves with the same solver as measure: never k1 = 0 taken as exact
    from sv3dvision.model.commands import set_camera

    w = _open(make_window, sample)
    w.controller.apply(set_camera(k1=0.0, k2=0.0, k_sigma=None))
    settle(w)
    sol = w.controller.solution
    assert sol.camera.k_sigma is not None and sol.camera.k_sigma[0] > 0
    assert sol.problems[0].code == "lens_estimated"
    assert "measured on the photo" in w.camera_panel.k_sigma.text()
