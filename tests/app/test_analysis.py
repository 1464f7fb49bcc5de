"""app.analysis: one photo analysed per call, with picklable inputs and result (a process
pool can run it), a bad input as data; app.audit: the records of both shells."""

from __future__ import annotations

import pickle

import pytest

from sv3dvision.app import audit
from sv3dvision.app.analysis import Analysis, AnalyzeOptions, analyze_photo
from sv3dvision.app.document import open_project, solve_document
from sv3dvision.io import audit_log

from .golden import GOLDEN


def test_a_photo_is_analysed_recorded_and_the_result_pickles(case, tmp_path):
    options = AnalyzeOptions(focal_px=None, seed=0)
    analysis = analyze_photo(
        case.parent / "project_v1.png", options, project_out=str(tmp_path / "auto.json")
    )
    assert analysis.unusable is None and analysis.ok and analysis.notes == []
    assert analysis.summary["image"]["sha256"] == GOLDEN["image"]["sha256"]
    assert set(analysis.summary["axes_filled"]) == {"X", "Y", "Z"}
    assert open_project(tmp_path / "auto.json").project.vanishing_lines.keys() == {"X", "Y", "Z"}
    (rec,) = audit_log.read_records()
    assert rec["event"] == "analyze" and rec["outputs"][0]["path"].endswith("auto.json")
    again = pickle.loads(pickle.dumps(analysis))
    assert again.summary == analysis.summary and again.ok
    assert pickle.loads(pickle.dumps(options)) == options


def test_a_known_focal_length_is_kept_in_the_project(case, tmp_path):
    analysis = analyze_photo(
        case.parent / "project_v1.png",
        AnalyzeOptions(focal_mm=35.0, sensor_mm=36.0),
        project_out=str(tmp_path / "auto.json"),
    )
    assert analysis.unusable is None
    width, height = GOLDEN["image"]["width"], GOLDEN["image"]["height"]
    saved = open_project(tmp_path / "auto.json").project
    assert saved.camera.focal_px == pytest.approx(35.0 / 36.0 * max(width, height))


def test_an_unusable_input_is_data_and_keeps_the_notes_gathered(case):
    photo = case.parent / "project_v1.png"
    photo.write_bytes(photo.read_bytes() + b"\0")  # still decodes; the SHA-256 differs
    analysis = analyze_photo(case, AnalyzeOptions(exif_focal=True))  # the PNG has no EXIF
    assert analysis.summary is None and not analysis.ok
    assert "--exif-focal: the image's EXIF gives no focal length" in analysis.unusable
    assert any("SHA-256" in note for note in analysis.notes)
    assert audit_log.log_path().exists() is False  # nothing computed, nothing recorded


def test_the_halves_open_then_analyse(case):
    from sv3dvision.app.analysis import analyze_document, open_for_analysis

    doc = open_for_analysis(case)
    del doc.project.vanishing_lines["Z"]
    analysis = analyze_document(doc, AnalyzeOptions())
    assert analysis.ok and analysis.summary["axes_filled"] == ["Z"]
    assert analysis.notes == ["axes X, Y keep the lines of the project; Z are automatic"]
    (rec,) = audit_log.read_records()
    assert rec["project_file"]["path"] == str(case.resolve())


def test_a_project_whose_photo_is_missing_cannot_be_analysed(case):
    (case.parent / "project_v1.png").unlink()
    analysis = analyze_photo(case, AnalyzeOptions())
    assert analysis.unusable.startswith("image.path: ") and "not found" in analysis.unusable


def test_a_missing_file_is_unusable(tmp_path):
    analysis = analyze_photo(tmp_path / "nothing.jpg", AnalyzeOptions())
    assert isinstance(analysis, Analysis) and "nothing.jpg" in analysis.unusable


def test_the_window_record_says_what_left_it(case, tmp_path):
    solved = solve_document(open_project(case))
    out = tmp_path / "table.csv"
    out.write_text("x")
    assert (
        audit.record_window(
            "export",
            solved.loaded.project,
            solved.solution,
            project_path=case.resolve(),
            unsaved_changes=True,
            outputs=[out],
            format="csv",
        )
        is None
    )
    (rec,) = audit_log.read_records()
    assert rec["event"] == "export" and rec["source"] == "gui" and rec["format"] == "csv"
    assert rec["outputs"] == [str(out.resolve())] and rec["project_file"] == str(case.resolve())
    assert rec["unsaved_changes"] is True and rec["results"]["ok"] is True
    assert rec["inputs"]["lines"] == {"X": 4, "Y": 4, "Z": 4}


def test_the_command_record_holds_the_command_line(case):
    assert audit.record_command("measure", argv=["measure", "x"], loaded=open_project(case)) is None
    (rec,) = audit_log.read_records()
    assert rec["argv"] == ["measure", "x"] and rec["image_verified"] is True
