"""Camera profiles (io.camera_profile): round trip, validation messages, atomic save."""

from __future__ import annotations

import json

import numpy as np
import pytest

from sv3dvision.io.camera_profile import (
    CameraProfile,
    CameraProfileError,
    ProfilePhoto,
    document_from_profile,
    load_camera_profile,
    profile_from_document,
    save_camera_profile,
    turned_profile,
    use_camera_profile,
)


def _profile() -> CameraProfile:
    A = np.array(
        [
            [1.0, 0.2, 0.1, 1e-3, -2e-3],
            [0.2, 1.2, 0.0, 0.0, 0.0],
            [0.1, 0.0, 1.1, 0.0, 0.0],
            [1e-3, 0.0, 0.0, 1e-5, -2e-5],
            [-2e-3, 0.0, 0.0, -2e-5, 5e-5],
        ]
    )
    return CameraProfile(
        640,
        480,
        541.0,
        (327.3, 247.2),
        -0.28,
        0.09,
        A,
        0.46,
        {"kind": "chessboard", "inner_corners": [9, 6], "square_m": 0.025},
        [
            ProfilePhoto("/x/a.jpg", "a" * 64, True, 0.4),
            ProfilePhoto("/x/b.jpg", "b" * 64, False, None, "no board"),
        ],
        n_corners=54,
    )


def test_round_trip(tmp_path):
    path = tmp_path / "cam.json"
    save_camera_profile(_profile(), path)
    back = load_camera_profile(path)
    assert back.focal_px == 541.0 and back.principal_point == (327.3, 247.2)
    assert np.array_equal(back.cov, _profile().cov)
    assert [p.used for p in back.photos] == [True, False] and back.photos[1].reason == "no board"
    assert json.loads(path.read_text())["schema"] == "sv3dvision.camera"
    assert not list(tmp_path.glob(".*.tmp"))  # atomic: no temporary left behind


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d: d.update(schema="sv3dvision.project"), "not a camera profile"),
        (lambda d: d.update(schema_version=2), "newer than this program"),
        (lambda d: d.pop("covariance"), 'missing key "covariance"'),
        (lambda d: d["covariance"][0].__setitem__(1, 5.0), "symmetric"),
        (lambda d: d["covariance"][3].__setitem__(3, -1.0), "positive semi-definite"),
        (lambda d: d["K"][0].__setitem__(0, 500.0), "K: does not agree"),
        (lambda d: d.update(focal_px=-3.0), "focal_px: must be > 0"),
        (lambda d: d.update(extra=1), 'unknown key "extra"'),
        (lambda d: [p.update(used=False) for p in d["photos"]], "no photo is marked as used"),
    ],
)
def test_bad_profiles_are_one_line_errors(change, message):
    doc = json.loads(json.dumps(document_from_profile(_profile())))
    change(doc)
    with pytest.raises(CameraProfileError, match=message) as err:
        profile_from_document(doc)
    assert "\n" not in str(err.value)


def test_unreadable_files_name_the_file(tmp_path):
    with pytest.raises(CameraProfileError, match="no such camera profile"):
        load_camera_profile(tmp_path / "none.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"schema": NaN}')
    with pytest.raises(CameraProfileError, match="bad.json"):
        load_camera_profile(bad)


def test_size_problem():
    p = _profile()
    assert p.size_problem(640, 480) is None
    assert "640x480" in p.size_problem(480, 640)


def test_a_turned_profile_moves_the_principal_point_and_its_covariance():
    p = _profile()
    t = turned_profile(p, 1)
    assert (t.width, t.height) == (480, 640)
    assert t.principal_point == (247.2, 640 - 1 - 327.3)
    assert t.cov[1, 1] == p.cov[2, 2] and t.cov[2, 2] == p.cov[1, 1]
    assert t.cov[0, 2] == -p.cov[0, 1]  # cy' = W - 1 - cx
    back = turned_profile(t, 3)
    assert back.principal_point == pytest.approx(p.principal_point)
    assert np.allclose(back.cov, p.cov)


def test_use_camera_profile_replaces_the_typed_camera(tmp_path):
    from sv3dvision.io.image import sha256_file
    from sv3dvision.model.project import CameraKnowns, ImageRef, Project, camera_prior

    path = tmp_path / "cam.json"
    save_camera_profile(_profile(), path)
    project = Project(
        image=ImageRef("/x/photo.jpg", None, 640, 480),
        camera=CameraKnowns(focal_px=700.0, k1=-0.1, mode="2vp"),
    )
    use_camera_profile(project, path)
    cam = project.camera
    assert cam.focal_px is None and cam.k1 == 0.0 and cam.mode == "2vp"
    assert cam.profile.sha256 == sha256_file(path) and cam.profile.focal_px == 541.0
    prior = camera_prior(project)
    assert prior.focal_px == 541.0 and prior.k_sigma == pytest.approx(
        (np.sqrt(1e-5), np.sqrt(5e-5))
    )
    project.image.width, project.image.height = 480, 640
    with pytest.raises(CameraProfileError, match="640x480 photos"):
        use_camera_profile(project, path)
