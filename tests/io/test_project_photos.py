"""Schema version 3's ``photos`` (issue 19): the golden multi-photo file, what the loader
checks, and that one-photo files are read and written exactly as before."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from sv3dvision.io.project import ProjectError, load_project, project_from_document, save_project
from sv3dvision.model.photos import marks_of, photo_project, photos_of_point

DATA = Path(__file__).parent / "data"
FILES = (
    "project_v3_photos.json",
    "project_v3_photo_a.png",
    "project_v3_photo_b.png",
    "project_v3.json",
    "project_v1.png",
)


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name in FILES:
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def _doc(name: str) -> dict:
    return json.loads((DATA / name).read_text(encoding="utf-8"))


def test_the_golden_multi_photo_file_loads_with_every_photo_verified(workdir):
    loaded = load_project(workdir / "project_v3_photos.json")
    assert loaded.warnings == []
    p = loaded.project
    assert len(p.photos) == 1
    ph = p.photos[0]
    assert ph.image.path == str(workdir / "project_v3_photo_b.png")
    assert ph.camera.k1 == -0.05 and set(ph.vanishing_lines) == {"X", "Y", "Z"}
    assert p.points["T1"].xy is None and "T1" in ph.marks and "A" not in ph.marks
    assert photos_of_point(p, "T1") == [1] and photos_of_point(p, "B") == [0, 1]
    assert marks_of(p, 1) == ph.marks
    view = photo_project(p, 1)
    assert view.image is ph.image and view.points["B"].xy == ph.marks["B"]
    assert view.points["A"].xy is None and view.photos == []


def test_a_multi_photo_project_saves_as_it_was_read(workdir, tmp_path):
    p = load_project(workdir / "project_v3_photos.json").project
    out = workdir / "again.json"
    save_project(p, out)
    again, before = json.loads(out.read_text("utf-8")), _doc("project_v3_photos.json")
    for doc in (again, before):
        doc.pop("generator")
    assert again["photos"] == before["photos"]
    assert again["points"] == before["points"]
    assert load_project(out).warnings == []


def test_a_one_photo_file_is_written_without_photos(workdir):
    p = load_project(workdir / "project_v3.json").project
    assert p.photos == [] and p.shared_camera is False
    out = workdir / "one.json"
    save_project(p, out)
    doc = json.loads(out.read_text("utf-8"))
    assert "photos" not in doc and "shared_camera" not in doc
    before = _doc("project_v3.json")
    for d in (doc, before):
        d.pop("generator")
    assert doc == before


def test_each_photo_s_sha256_is_checked(workdir):
    doc = _doc("project_v3_photos.json")
    doc["photos"][0]["image"]["sha256"] = "0" * 64
    (workdir / "changed.json").write_text(json.dumps(doc), "utf-8")
    warnings = load_project(workdir / "changed.json").warnings
    assert [w.code for w in warnings] == ["image_sha256_mismatch"]
    assert warnings[0].where == "photos[0].image.sha256"
    assert "photo 1" in warnings[0].message


def test_a_missing_photo_is_a_warning_naming_it(workdir):
    (workdir / "project_v3_photo_b.png").unlink()
    warnings = load_project(workdir / "project_v3_photos.json").warnings
    assert [w.where for w in warnings] == ["photos[0].image.path"]


def _refused(doc: dict, tmp_path: Path) -> str:
    with pytest.raises(ProjectError) as err:
        project_from_document(doc, tmp_path)
    return str(err.value)


def test_a_mark_must_name_a_point(tmp_path):
    doc = _doc("project_v3_photos.json")
    doc["photos"][0]["marks"]["Nowhere"] = [10.0, 20.0]
    assert _refused(doc, tmp_path).startswith('photos[0].marks.Nowhere: no point named "Nowhere"')


def test_a_point_marked_nowhere_is_refused(tmp_path):
    doc = _doc("project_v3_photos.json")
    del doc["photos"][0]["marks"]["T1"]
    assert "points.T1.xy: the point is marked in no photo" in _refused(doc, tmp_path)
    one = _doc("project_v3.json")
    one["points"]["A"]["xy"] = None
    assert "points.A.xy" in _refused(one, tmp_path)


def test_a_photo_s_unknown_key_and_bad_marks_are_refused(tmp_path):
    doc = _doc("project_v3_photos.json")
    doc["photos"][0]["colour"] = "red"
    assert "colour" in _refused(doc, tmp_path)
    doc = _doc("project_v3_photos.json")
    doc["photos"][0]["marks"]["B"] = [1.0]
    assert "photos[0].marks.B" in _refused(doc, tmp_path)
    doc = _doc("project_v3_photos.json")
    del doc["photos"][0]["image"]["sha256"]
    doc["photos"][0]["image"]["sha256"] = "XYZ"
    assert "photos[0].image.sha256" in _refused(doc, tmp_path)


def test_shared_camera_takes_no_camera_of_a_photo(tmp_path):
    doc = _doc("project_v3_photos.json")
    doc["shared_camera"] = True
    assert "photos[0].camera: must be absent with shared_camera" in _refused(doc, tmp_path)
    del doc["photos"][0]["camera"]
    project, _ = project_from_document(doc, tmp_path)
    assert project.shared_camera and photo_project(project, 1).camera is project.camera
    one = _doc("project_v3.json")
    one["shared_camera"] = True
    assert "shared_camera: needs photos" in _refused(one, tmp_path)


def test_no_save_over_any_photo(workdir):
    p = load_project(workdir / "project_v3_photos.json").project
    before = (workdir / "project_v3_photo_b.png").read_bytes()
    with pytest.raises(ProjectError, match="over its own image"):
        save_project(p, workdir / "project_v3_photo_b.png")
    assert (workdir / "project_v3_photo_b.png").read_bytes() == before
