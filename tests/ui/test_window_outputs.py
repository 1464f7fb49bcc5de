"""The output rule in the window (issue 20, issue 12 D1, D7): exports, reports and Save As
never write over the photo, replace an existing file only after a confirmation naming it
(``prompts.confirm_replace``, scripted here), and the table's Copy CSV is neutralised."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from .test_window_measuring import open_window, wait_job


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _fake_confirm(w, answer: bool) -> list:
    asked = []
    w.prompts.set(
        confirm_replace=lambda paths: (asked.append([Path(p).name for p in paths]), answer)[1]
    )
    return asked


def test_an_export_replaces_an_existing_file_only_after_the_confirmation(
    make_window, sample, tmp_path
):
    w = open_window(make_window, sample)
    out = tmp_path / "scene.csv"
    out.write_text("keep me")
    asked = _fake_confirm(w, False)
    assert not w.export_to(out, "csv")
    assert asked == [["scene.csv"]] and out.read_text() == "keep me" and w.errors == []
    asked = _fake_confirm(w, True)
    assert w.export_to(out, "csv")
    wait_job(w)
    assert asked == [["scene.csv"]] and out.read_text().startswith("id,kind,")


def test_an_existing_texture_is_named_in_the_confirmation(make_window, sample, tmp_path):
    w = open_window(make_window, sample)
    texture = tmp_path / "scene_floor.png"
    texture.write_bytes(b"another file")
    asked = _fake_confirm(w, False)
    assert w.export_to(tmp_path / "scene.wrl", "wrl", "textured")  # OUT itself is new
    wait_job(w)
    assert asked == [["scene_floor.png"]]
    assert texture.read_bytes() == b"another file" and not (tmp_path / "scene.wrl").exists()
    assert "cancelled" in w.statusBar().currentMessage() and w.errors == []


def test_an_export_never_writes_a_texture_over_the_photo(make_window, tmp_path):
    from .conftest import SAMPLES

    photo = tmp_path / "X_floor.png"
    photo.write_bytes((SAMPLES / "room.jpg").read_bytes())
    doc = json.loads((SAMPLES / "room.project.json").read_text(encoding="utf-8"))
    doc["image"]["path"] = photo.name
    project = tmp_path / "X.project.json"
    project.write_text(json.dumps(doc), encoding="utf-8")
    before = _sha(photo)
    w = open_window(make_window, project)
    _fake_confirm(w, True)  # even a "yes" to every question does not reach the photo
    for fmt in ("wrl", "obj"):
        assert w.export_to(tmp_path / f"X.{fmt}", fmt, "textured")
        wait_job(w)
        assert (
            "refusing to overwrite the photo" in w.errors[-1]
            and "Exported" not in w.statusBar().currentMessage()
        )
        assert not (tmp_path / f"X.{fmt}").exists()
    assert _sha(photo) == before


def test_save_as_onto_another_file_asks_and_save_onto_its_own_does_not(
    make_window, sample, tmp_path
):
    w = open_window(make_window, sample)
    other = tmp_path / "other.project.json"
    other.write_text("{}")
    w.prompts.set(save_path=str(other))
    asked = _fake_confirm(w, False)
    assert not w.save_as()
    assert asked == [["other.project.json"]] and other.read_text() == "{}"
    asked = _fake_confirm(w, True)
    assert w.save_as() and asked == [["other.project.json"]]
    assert json.loads(other.read_text())["schema_version"]
    asked = _fake_confirm(w, False)
    assert w.save() and asked == []  # its own file: a normal save


def test_copy_csv_neutralises_formulas(make_window, tmp_path):
    from .conftest import SAMPLES

    doc = json.loads((SAMPLES / "room.project.json").read_text(encoding="utf-8"))
    doc["measurements"][0]["id"] = '=HYPERLINK("http://x")'
    (tmp_path / "room.jpg").write_bytes((SAMPLES / "room.jpg").read_bytes())
    project = tmp_path / "room.project.json"
    project.write_text(json.dumps(doc), encoding="utf-8")
    w = open_window(make_window, project)
    text = w.table.copy_csv()
    assert "'=HYPERLINK" in text and "\n=HYPERLINK" not in text


def test_opening_a_fifo_says_why_at_once_and_does_not_freeze(make_window, tmp_path):
    import os

    import pytest

    if os.name != "posix":
        pytest.skip("FIFOs are POSIX")
    w = make_window()
    errors = w.prompts.errors
    for name in ("photo.jpg", "case.json"):
        fifo = tmp_path / name
        os.mkfifo(fifo)  # no writer: a plain open() would block the GUI thread for ever
        assert not w.open_path(fifo)
        assert "FIFO" in errors[-1] and "\n" not in errors[-1]


def test_a_report_replaces_an_existing_pdf_only_after_the_confirmation(
    make_window, sample, tmp_path
):
    w = open_window(make_window, sample)
    out = tmp_path / "case.pdf"
    out.write_bytes(b"an earlier report")
    asked = _fake_confirm(w, False)
    assert not w.report_to(out, "2024-0173")
    assert asked == [["case.pdf"]] and out.read_bytes() == b"an earlier report"
    asked = _fake_confirm(w, True)
    assert w.report_to(out, "2024-0173")
    wait_job(w)
    assert asked == [["case.pdf"]] and out.read_bytes()[:5] == b"%PDF-" and w.errors == []
