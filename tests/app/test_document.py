"""app.document: open a photo or a project, fill the missing lines, solve, the input block,
save -- the use cases both shells call, tested without either shell."""

from __future__ import annotations

from pathlib import Path

import pytest

from sv3dvision.app import document
from sv3dvision.app.document import DocumentError
from sv3dvision.core.problems import GeometryError

from .golden import GOLDEN


def test_open_document_tells_a_project_from_a_photo(case):
    project_doc = document.open_document(case)
    assert project_doc.path == case and project_doc.warnings == []
    assert project_doc.image.sha256 == GOLDEN["image"]["sha256"]
    photo_doc = document.open_document(case.parent / "project_v1.png")
    assert photo_doc.path is None and photo_doc.warnings == []
    assert photo_doc.project.image.sha256 == GOLDEN["image"]["sha256"]
    assert photo_doc.project.vanishing_lines == {}


@pytest.mark.parametrize(
    "name, content",
    [
        ("bad.json", "{ not json"),
        ("bad.png", "not a png"),
        ("missing.json", None),
        ("missing.jpg", None),
    ],
)
def test_an_unusable_file_is_one_line_naming_it(tmp_path, name, content):
    path = tmp_path / name
    if content is not None:
        path.write_text(content + "\n\nsecond line")
    with pytest.raises(DocumentError) as err:
        document.open_document(path)
    assert err.value.kind == document.INPUT
    assert "\n" not in str(err.value) and name in str(err.value)


def test_a_changed_photo_is_a_warning_not_an_error(case):
    photo = case.parent / "project_v1.png"
    photo.write_bytes(photo.read_bytes()[:-1] + b"x")
    doc = document.open_project(case)
    assert next(w.code for w in doc.warnings) in ("image_sha256_mismatch", "image_unreadable")


def test_solve_document_fills_only_the_missing_axes(case):
    doc = document.open_project(case)
    drawn = {a: list(v) for a, v in doc.project.vanishing_lines.items() if a != "Z"}
    del doc.project.vanishing_lines["Z"]
    solved = document.solve_document(doc)
    assert solved.automatic_axes == ["Z"] and solved.solution.ok
    assert {a: doc.project.vanishing_lines[a] for a in drawn} == drawn
    assert len(doc.project.vanishing_lines["Z"]) >= 2


def test_solve_document_without_auto_leaves_the_axis_empty(case):
    doc = document.open_project(case)
    del doc.project.vanishing_lines["Z"]
    solved = document.solve_document(doc, auto=False)
    assert solved.automatic_axes == [] and "Z" not in doc.project.vanishing_lines
    assert not solved.solution.ok


def test_fill_missing_lines_without_a_photo_is_a_warning(case):
    doc = document.open_project(case)
    del doc.project.vanishing_lines["Y"]
    filled, problems = document.fill_missing_lines(doc.project, None)
    assert filled == [] and [(p.code, p.severity) for p in problems] == [
        ("auto_lines_unavailable", "warning")
    ]


def test_no_photo_and_no_recorded_size_cannot_be_measured(case):
    doc = document.open_project(case)
    doc.project.image.width = None
    with pytest.raises(DocumentError, match="does not record its size") as err:
        document.solve_document(doc)
    assert err.value.kind == document.INPUT


class _BrokenController:
    """A controller whose solver lets a geometry error escape (a program error)."""

    def __init__(self, project, **kwargs):
        raise GeometryError("degenerate", "three collinear vanishing points")


def test_a_geometry_error_escaping_the_solver_is_a_solve_error(case, monkeypatch):
    from sv3dvision.model import controller

    monkeypatch.setattr(controller, "Controller", _BrokenController)
    with pytest.raises(DocumentError, match="Please report this") as err:
        document.solve(document.open_project(case).project)
    assert err.value.kind == document.SOLVE and "\n" not in str(err.value)


def test_measure_says_a_solver_that_stopped_in_one_line_exit_1(case, monkeypatch, capsys):
    from sv3dvision.cli import main
    from sv3dvision.model import controller

    monkeypatch.setattr(controller, "Controller", _BrokenController)
    assert main(["measure", str(case)]) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1
    assert "error: the solver stopped on a case it does not handle" in captured.err


def test_the_input_block_has_its_keys_in_order(case):
    doc = document.open_project(case)
    block = document.input_block(
        doc.project, doc.image, doc.path, migrated_from=[], automatic_axes=["Z"]
    )
    assert list(block) == [
        "project",
        "image",
        "image_sha256_recorded",
        "image_sha256_found",
        "image_verified",
        "migrated_from_schema_versions",
        "automatic_axes",
        "program",
    ]
    assert block["image_verified"] and block["project"] == str(case)
    unsaved = document.input_block(doc.project, None, None, unsaved_changes=True)
    assert list(unsaved) == [
        "project",
        "image",
        "image_sha256_recorded",
        "image_sha256_found",
        "image_verified",
        "unsaved_changes",
        "program",
    ]
    assert unsaved["project"] is None and unsaved["image_sha256_found"] is None
    assert unsaved["image_verified"] is False


def test_save_writes_a_project_that_opens_again(case, tmp_path):
    doc = document.open_project(case)
    out = document.save_project_file(doc.project, tmp_path / "again.json")
    again = document.open_project(out)
    assert again.project.vanishing_lines == doc.project.vanishing_lines
    assert again.image.sha256 == doc.image.sha256


def test_save_never_writes_over_the_photo(case):
    doc = document.open_project(case)
    photo = Path(doc.project.image.path)
    before = photo.read_bytes()
    with pytest.raises(DocumentError, match="--project .*refusing to overwrite the image"):
        document.save_project_file(doc.project, photo, option="--project")
    link = case.parent / "link.png"
    link.symlink_to(photo)  # the same file under another name
    with pytest.raises(DocumentError, match="refusing to overwrite the image"):
        document.save_project_file(doc.project, link)
    assert photo.read_bytes() == before


def test_a_save_that_cannot_be_written_is_one_line(case, tmp_path):
    doc = document.open_project(case)
    with pytest.raises(DocumentError, match="cannot write|does not exist") as err:
        document.save_project_file(doc.project, tmp_path / "no folder" / "p.json")
    assert "\n" not in str(err.value)


def test_gui_screenshot_never_replaces_the_input(case, capsys):
    from sv3dvision.cli import main

    photo = case.parent / "project_v1.png"
    before = photo.read_bytes()
    assert main(["gui", str(photo), "--screenshot", str(photo)]) == 2
    err = capsys.readouterr().err
    assert (
        err.startswith(
            f"sv3dvision gui: error: --screenshot {photo}: refusing to overwrite the input"
        )
        and err.count("\n") == 1
    )
    assert photo.read_bytes() == before


def test_solve_without_an_image_size_is_one_line(case):
    project = document.open_project(case).project
    project.image.height = None
    with pytest.raises(DocumentError, match="^image") as err:
        document.solve(project)
    assert err.value.kind == document.INPUT
