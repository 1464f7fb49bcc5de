"""A moved photo: the loader reports it, the file the user locates is checked by SHA-256,
and re-linking is one undoable edit that is saved with the project."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sv3dvision.io.image import ImageError
from sv3dvision.io.project import load_project, save_project
from sv3dvision.io.relink import check_candidate, relink_edit, suggest_locations
from sv3dvision.model.controller import Controller

from .images import encode, scene

DATA = Path(__file__).resolve().parents[1] / "io" / "data"


@pytest.fixture
def moved(tmp_path: Path) -> Path:
    """The golden project whose photo was moved into a subfolder."""
    shutil.copy(DATA / "project_v1.json", tmp_path / "case.json")
    (tmp_path / "photos").mkdir()
    shutil.copy(DATA / "project_v1.png", tmp_path / "photos" / "project_v1.png")
    return tmp_path / "case.json"


def test_moved_photo_is_reported_suggested_checked_and_relinked(moved):
    loaded = load_project(moved)
    assert [w.code for w in loaded.warnings] == ["image_missing"] and loaded.image is None
    (suggestion,) = suggest_locations(loaded.project, moved)
    assert suggestion == moved.parent / "photos" / "project_v1.png"
    candidate = check_candidate(loaded.project, suggestion)
    assert candidate.verdict == "match" and candidate.acceptable_without_asking
    controller = Controller(loaded.project)
    recorded = loaded.project.image.sha256
    controller.apply(relink_edit(candidate))
    assert controller.dirty and Path(controller.project.image.path) == suggestion
    assert controller.project.image.sha256 == recorded
    save_project(controller.project, moved)
    again = load_project(moved)
    assert again.warnings == [] and again.image.sha256 == recorded
    controller.undo()
    assert Path(controller.project.image.path).name == "project_v1.png"
    assert Path(controller.project.image.path).parent == moved.parent


def test_a_different_file_is_flagged_loudly_with_both_hashes(moved):
    loaded = load_project(moved)
    other = moved.parent / "other.png"
    other.write_bytes(encode(scene(480, 640), "PNG"))  # the same size, other pixels
    candidate = check_candidate(loaded.project, other)
    assert candidate.verdict == "different" and not candidate.acceptable_without_asking
    assert "NOT the photo" in candidate.message
    assert (
        loaded.project.image.sha256 in candidate.message
        and candidate.image.sha256 in candidate.message
    )
    # Accepted by the user: the project then records the new file's hash, not the old one.
    controller = Controller(loaded.project)
    controller.apply(relink_edit(candidate))
    assert controller.project.image.sha256 == candidate.image.sha256


def test_a_file_of_another_size_is_refused(moved):
    loaded = load_project(moved)
    small = moved.parent / "small.png"
    small.write_bytes(encode(scene(120, 160), "PNG"))
    candidate = check_candidate(loaded.project, small)
    assert candidate.refused and "cannot fit" in candidate.message
    with pytest.raises(ValueError):
        relink_edit(candidate)


def test_a_project_without_a_hash_is_unverified(moved):
    loaded = load_project(moved)
    loaded.project.image.sha256 = None
    candidate = check_candidate(loaded.project, moved.parent / "photos" / "project_v1.png")
    assert candidate.verdict == "unverified" and "cannot be checked" in candidate.message


def test_a_located_file_that_is_not_an_image_is_an_image_error(moved):
    loaded = load_project(moved)
    bad = moved.parent / "notes.png"
    bad.write_text("not an image")
    with pytest.raises(ImageError, match="not an image file"):
        check_candidate(loaded.project, bad)
