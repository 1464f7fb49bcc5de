"""`analyze IMG --project P --out-dir D` (one input with a batch folder) and the image path an
analysed project stores: relative below the project's folder, absolute and normalised
otherwise (issue 14, items 9 and 10)."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from sv3dvision.cli import main
from sv3dvision.io.project import load_project

REPO = Path(__file__).resolve().parent.parent
BOX = REPO / "tests" / "fixtures" / "box_640"


@pytest.fixture()
def photo(tmp_path) -> Path:
    d = tmp_path / "photos"
    d.mkdir()
    shutil.copy(BOX / "image.jpg", d / "room.jpg")
    return d / "room.jpg"


def test_one_image_with_project_and_out_dir_writes_both(photo, tmp_path, capsys):
    project, out = tmp_path / "case" / "room.project.json", tmp_path / "out"
    project.parent.mkdir()
    code = main(["analyze", str(photo), "--project", str(project), "--out-dir", str(out)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert "take one input" not in captured.err
    summary = json.loads((out / "room.json").read_text())
    assert summary["ok"] is True
    assert captured.out.startswith("room.jpg: ok f ")  # the batch's summary line
    assert load_project(project).project.vanishing_lines  # the project holds the lines


def test_several_inputs_with_project_are_refused_naming_the_count(photo, tmp_path, capsys):
    args = ["analyze", str(photo), str(photo), "--out-dir", str(tmp_path / "o")]
    assert main([*args, "--project", str(tmp_path / "p.json")]) == 2
    err = capsys.readouterr().err
    assert "--project takes one image; 2 were given" in err
    assert len(err.strip().splitlines()) == 1


def test_json_and_out_dir_together_are_refused(photo, tmp_path, capsys):
    args = ["analyze", str(photo), "--json", str(tmp_path / "s.json")]
    assert main([*args, "--out-dir", str(tmp_path / "o")]) == 2
    assert "--json and --out-dir both say where the summary goes" in capsys.readouterr().err


def test_project_beside_the_out_dir_summary_is_refused(photo, tmp_path, capsys):
    out = tmp_path / "o"
    args = ["analyze", str(photo), "--out-dir", str(out), "--project", str(out / "room.json")]
    assert main(args) == 2
    assert "--project" in capsys.readouterr().err
    assert not out.joinpath("room.json").exists()


def _stored(project: Path) -> str:
    return json.loads(project.read_text())["image"]["path"]


def test_image_below_the_project_folder_is_stored_relative(photo, tmp_path):
    project = tmp_path / "room.project.json"
    assert main(["analyze", str(photo), "--project", str(project)]) == 0
    assert _stored(project) == "photos/room.jpg"


def test_image_outside_the_project_folder_is_stored_absolute_and_normalised(photo, tmp_path):
    project = tmp_path / "a" / "b" / "c" / "room.project.json"
    project.parent.mkdir(parents=True)
    # the photo named through the project's folder and back: .. segments are not kept
    roundabout = project.parent / ".." / ".." / ".." / "photos" / "room.jpg"
    assert main(["analyze", str(roundabout), "--project", str(project)]) == 0
    stored = _stored(project)
    assert stored == photo.resolve().as_posix()
    assert ".." not in stored
    assert load_project(project).image is not None  # and it opens again


def test_relative_image_given_from_another_working_folder(photo, tmp_path, monkeypatch):
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    project = tmp_path / "room.project.json"
    assert (
        main(["analyze", os.path.join("..", "photos", "room.jpg"), "--project", str(project)]) == 0
    )
    assert _stored(project) == "photos/room.jpg"
