"""Schema version 2: the migration from 1, the golden files of both versions, the camera
profile a project names and the focal length prior (``focal_sigma_px``)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from sv3dvision.io.migrations import CURRENT_VERSION, migrate
from sv3dvision.io.project import ProjectError, load_project, project_from_document, save_project
from sv3dvision.io.schema import schema_errors
from sv3dvision.model.project import CameraKnowns, camera_prior

DATA = Path(__file__).parent / "data"


def _doc(name: str) -> dict:
    return json.loads((DATA / name).read_text(encoding="utf-8"))


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name in (
        "project_v1.json",
        "project_v1.png",
        "project_v2.json",
        "project_v2_profile.json",
        "project_v3.json",
        "camera_v1.json",
    ):
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def test_current_version_is_3():
    assert CURRENT_VERSION == 3


@pytest.mark.parametrize("name", ["project_v1.json", "project_v2.json"])
def test_the_migrations_only_change_the_number(name):
    old = _doc(name)
    version = old["schema_version"]
    doc, passed = migrate(old)
    assert passed == list(range(version, 3)) and doc["schema_version"] == 3
    assert old["schema_version"] == version
    doc["schema_version"] = version
    assert doc == old
    assert schema_errors(migrate(old)[0], 3) == []


def test_a_v1_file_loads_unchanged():
    """Every version-1 field keeps its meaning: the new keys take their defaults (a given
    focal length is exact, no profile)."""
    loaded = load_project(DATA / "project_v1.json")
    cam = loaded.project.camera
    assert loaded.migrated_from == [1, 2] and loaded.warnings == []
    assert cam == CameraKnowns(k1=-0.05, mode="3vp")
    prior = camera_prior(loaded.project)
    assert prior.focal_sigma_px is None and prior.intrinsics_cov is None


@pytest.mark.parametrize("name", ["project_v2.json", "project_v2_profile.json", "project_v3.json"])
def test_golden_files_are_valid_and_resave_as_themselves(workdir, name):
    """A version-2 file resaves as itself but for its number (version 3 only adds an
    optional key); the version-3 golden file resaves exactly."""
    golden = _doc(name)
    version = golden["schema_version"]
    assert schema_errors(golden, version) == []
    loaded = load_project(workdir / name)
    assert loaded.migrated_from == list(range(version, 3)) and loaded.warnings == []
    save_project(loaded.project, workdir / "again.json")
    again = json.loads((workdir / "again.json").read_text(encoding="utf-8"))
    again.pop("generator"), golden.pop("generator")
    golden["schema_version"] = 3
    assert again == golden


def test_a_reference_keeps_its_source(workdir):
    project = load_project(workdir / "project_v3.json").project
    assert project.references[0].source.startswith("tape measure on site")
    # an unsourced reference is written without the key (its version-2 form)
    assert load_project(workdir / "project_v2.json").project.references[0].source == ""


def test_the_exif_prior_golden_file():
    cam = load_project(DATA / "project_v2.json").project.camera
    assert (cam.focal_px, cam.focal_source) == (520.0, "exif")
    assert cam.focal_sigma_px == pytest.approx(0.038 * 520.0)
    assert camera_prior(
        load_project(DATA / "project_v2.json").project
    ).focal_sigma_px == pytest.approx(19.76)


def test_a_named_profile_gives_the_prior_its_values_and_covariance():
    project = load_project(DATA / "project_v2_profile.json").project
    ref = project.camera.profile
    assert Path(ref.path) == (DATA / "camera_v1.json").resolve()
    prior = camera_prior(project)
    assert prior.focal_px == 520.0 and prior.principal_point == (319.5, 239.5)
    assert (prior.k1, prior.k2) == (-0.05, 0.0)
    assert prior.k_sigma == pytest.approx((0.003, 0.007))
    cov = np.array(prior.intrinsics_cov)
    assert cov.shape == (5, 5) and cov[3, 4] == pytest.approx(-0.9 * 0.003 * 0.007)


def test_a_changed_or_missing_profile_is_a_warning_and_the_recorded_values_are_used(workdir):
    path = workdir / "project_v2_profile.json"
    (workdir / "camera_v1.json").write_text("{}", encoding="utf-8")
    loaded = load_project(path)
    assert [w.code for w in loaded.warnings] == ["camera_profile_changed"]
    assert loaded.project.camera.profile.focal_px == 520.0
    (workdir / "camera_v1.json").unlink()
    assert [w.code for w in load_project(path).warnings] == ["camera_profile_missing"]


def _with_camera(change) -> dict:
    doc = _doc("project_v2_profile.json")
    change(doc["camera"])
    return doc


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda c: c.update(focal_px=500.0), "camera.focal_px: must be null when camera.profile"),
        (lambda c: c.update(k1=-0.1), "camera.k1: must be 0 when camera.profile"),
        (lambda c: c["profile"].update(image_size=[480, 640]), "the profile is for 480x640 photos"),
        (lambda c: c["profile"]["covariance"][0].__setitem__(1, 3.0), "must be symmetric"),
        (lambda c: c["profile"].pop("covariance"), 'camera.profile: missing key "covariance"'),
        (
            lambda c: (c.pop("profile"), c.update(focal_sigma_px=3.0)),
            "camera.focal_sigma_px: needs camera.focal_px",
        ),
        (lambda c: c.update(focal_source="guess"), "camera.focal_source"),
    ],
)
def test_inconsistent_camera_blocks_are_refused(change, message):
    with pytest.raises(ProjectError, match=message):
        project_from_document(_with_camera(change), DATA)
