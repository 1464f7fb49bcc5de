"""The window's shell (issue 14 items 6 and 9, issue 15 leftovers): the Help menu (shortcuts
made from the actions, the offline manual, About with the libraries' licences, the sample),
the auto-extraction setting, the line families of the View menu, normalised paths in the
Evidence panel, the banner from the one list of findings, the GUI report's project file
and SHA-256."""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
from pathlib import Path

import pytest
from PySide6.QtGui import QAction, QKeySequence

from sv3dvision.core import AXES

from .conftest import SAMPLES, settle


def _menu_titles(w) -> list[str]:
    return [a.text().replace("&", "") for a in w.menuBar().actions()]


def test_help_menu_lists_shortcuts_made_from_the_actions(make_window):
    w = make_window()
    assert "Help" in _menu_titles(w)
    dialog = w.show_shortcuts()
    texts = {row[0]: row[1] for row in dialog.rows}
    assert texts["Open…"] == QKeySequence(QKeySequence.Open).toString(QKeySequence.NativeText)
    assert texts["Redo"] == "Ctrl+Shift+Z or Ctrl+Y"
    assert dialog.table.rowCount() == len(dialog.rows)
    # an action added later, anywhere under the window, is listed the next time
    extra = QAction("Count the bricks", w)
    extra.setShortcut(QKeySequence("Ctrl+Alt+B"))
    w.addAction(extra)
    again = w.show_shortcuts()
    assert ("Count the bricks", "Ctrl+Alt+B", "") in again.rows
    assert "Count the bricks" not in {row[0] for row in dialog.rows}  # made afresh, not patched


def test_the_measuring_tools_keys_are_listed(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    keys = {row[0]: row[1] for row in w.show_shortcuts().rows}
    assert keys.get("Floor point") == "F" and keys.get("Distance") == "D"


def test_manual_is_shipped_and_shown_offline(make_window, monkeypatch):
    from sv3dvision.ui import help as help_module

    w = make_window()
    fetched = []
    monkeypatch.setattr(
        help_module.QTextBrowser,
        "loadResource",
        lambda self, kind, url: fetched.append(url.toString()),
    )
    dialog = w.show_manual()
    assert dialog.path is not None and dialog.path.name == "manual.md"
    text = dialog.browser.toPlainText()
    assert "Vanishing lines" in text and "Keyboard shortcuts" in text
    assert dialog.browser.openLinks() is False  # links go through the offline handler
    assert dialog.browser.loadResource(0, help_module.QUrl("https://example.org/x.png")) is None
    assert fetched == []  # the web address never reached Qt's loader


def test_the_wheel_ships_the_manual():
    import tomllib

    root = Path(__file__).resolve().parents[2]
    config = tomllib.loads((root / "pyproject.toml").read_text())
    docs = config["tool"]["setuptools"]["data-files"]["share/sv3dvision/docs"]
    shipped = [f.name for pattern in docs for f in root.glob(pattern)]
    assert "manual.md" in shipped, docs
    assert (root / "resources" / "docs" / "manual.md").is_file()


def test_about_names_version_and_licences_from_the_installed_metadata(make_window):
    from importlib import metadata

    from sv3dvision.version import program_version

    w = make_window()
    dialog = w.show_about()
    rows = {
        name.lower().replace("_", "-"): (version, licence) for name, version, licence in dialog.rows
    }
    for name in ("numpy", "scipy", "opencv-python-headless", "pyvista", "vtk", "trimesh", "qt"):
        assert name in rows, sorted(rows)
    assert rows["numpy"][0] == metadata.version("numpy")
    assert "LGPL" in rows["qt"][1] and "LGPL" in rows["pyside6-essentials"][1]
    assert all(lic for _, lic in rows.values())
    from PySide6.QtWidgets import QLabel

    text = " ".join(label.text() for label in dialog.findChildren(QLabel))
    assert program_version() in text and "GPL-3.0-or-later" in text


def test_open_the_sample_opens_a_copy(make_window):
    w = make_window()
    assert w.open_sample()
    settle(w)
    assert w.project_path is not None and w.project_path.name == "room.project.json"
    assert w.project_path.parent != SAMPLES.resolve()
    original = (SAMPLES / "room.project.json").read_bytes()
    assert w.project_path.read_bytes() == original
    assert w.controller.solution is not None and w.controller.solution.ok
    assert not w.banner.isVisible()  # the copy's photo is the one the project records
    shutil.rmtree(w.project_path.parent)


# --- clutter control -------------------------------------------------------------------


def test_auto_extraction_on_open_is_a_setting(make_window, sample, settings):
    photo = sample.with_name("room.jpg")
    w = make_window(auto_extract_on_open=None)  # the settings decide
    assert w.act_auto_photo.isChecked() and not w.act_auto_project.isChecked()
    w.act_auto_photo.setChecked(False)  # Lines > Extract... when a photo is opened
    assert w.open_path(photo)
    settle(w)
    assert all(not w.controller.project.vanishing_lines.get(a) for a in AXES)
    settings.sync()
    again = make_window(auto_extract_on_open=None)  # the choice is kept
    assert not again.act_auto_photo.isChecked()
    again.act_auto_photo.setChecked(True)
    assert again.open_path(photo)
    settle(again)
    assert all(again.controller.project.vanishing_lines.get(a) for a in AXES)


def test_a_project_with_lines_is_not_extracted_on_open_by_default(make_window, sample):
    doc = json.loads(sample.read_text())
    del doc["vanishing_lines"]["Y"]  # a direction missing, the others drawn
    sample.write_text(json.dumps(doc))
    w = make_window(auto_extract_on_open=None)
    assert w.open_path(sample)
    settle(w)
    assert not w.controller.project.vanishing_lines.get("Y")
    assert not w.isWindowModified()
    w.act_auto_project.setChecked(True)
    assert w.open_path(sample)
    settle(w)
    assert w.controller.project.vanishing_lines.get("Y")  # filled, the others kept
    kept = [tuple(s) for s in w.controller.project.vanishing_lines["X"]]
    assert kept == [tuple(s) for s in doc["vanishing_lines"]["X"]]


def test_view_menu_hides_each_family_of_lines(make_window, sample, qtbot):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    assert set(w.line_family_actions) == {*AXES, "outlier"}
    before = w.controller.solution.camera.f
    for family, action in w.line_family_actions.items():
        assert action.isChecked() and w.canvas.layers[family].isVisible()
        action.trigger()
        assert not w.canvas.layers[family].isVisible()
    # hidden lines cannot be picked by a click either
    seg = w.controller.project.vanishing_lines["X"][0]
    from PySide6.QtCore import QPointF

    middle = QPointF((seg[0] + seg[2]) / 2, (seg[1] + seg[3]) / 2)
    assert w.canvas.hit_line(middle) is None
    w.line_family_actions["X"].trigger()
    assert w.canvas.hit_line(middle) == ("X", 0)
    assert w.controller.solution.camera.f == before and not w.isWindowModified()


# --- evidence, banner, report ----------------------------------------------------------


def test_evidence_panel_shows_normalised_absolute_paths(make_window, tmp_path):
    deep = tmp_path / "case" / "a" / "b"
    deep.mkdir(parents=True)
    photos = tmp_path / "photos"
    photos.mkdir()
    shutil.copy(SAMPLES / "room.jpg", photos / "room.jpg")
    doc = json.loads((SAMPLES / "room.project.json").read_text())
    doc["image"]["path"] = "../../../photos/room.jpg"  # as older versions wrote it
    (deep / "p.json").write_text(json.dumps(doc))
    w = make_window()
    assert w.open_path(deep / "p.json")
    settle(w)
    assert w.evidence.fields["folder"].text() == str(photos.resolve())
    assert ".." not in w.evidence.fields["project"].text()
    assert w.evidence.fields["project"].text() == str((deep / "p.json").resolve())


def test_banner_is_the_one_list_of_findings(make_window, sample):
    from sv3dvision.app import findings

    photo = sample.with_name("room.jpg")
    data = bytearray(photo.read_bytes())
    data[-3] ^= 0xFF  # the same pixels' file, not the same bytes: a changed photo
    photo.write_bytes(bytes(data))
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    shown = w.banner_findings()
    assert shown and findings.is_integrity(shown[0])
    assert w.banner.isVisible() and shown[0].message in w.banner.text()
    assert w.banner.text().count("⚠") == len(shown)


POPPLER = shutil.which("pdftotext") is not None


@pytest.mark.skipif(not POPPLER, reason="pdftotext (poppler-utils) is not installed")
def test_gui_report_names_the_project_file_and_its_sha256(make_window, sample, tmp_path):
    from .test_window_measuring import wait_job

    w = make_window()
    assert w.open_path(sample)
    settle(w)
    out = tmp_path / "r.pdf"
    assert w.report_to(out, "2024-0173")
    wait_job(w)
    text = subprocess.run(
        ["pdftotext", "-raw", str(out), "-"], capture_output=True, text=True, check=True
    ).stdout
    flat = "".join(text.split())
    assert hashlib.sha256(sample.read_bytes()).hexdigest() in flat
    assert "".join(str(sample.resolve()).split()) in flat
    # with unsaved changes the hash would name another file: none, and a warning says so
    w.apply(_any_edit(w))
    assert w.isWindowModified()
    out2 = tmp_path / "r2.pdf"
    assert w.report_to(out2, "2024-0173")
    wait_job(w)
    text2 = subprocess.run(
        ["pdftotext", "-raw", str(out2), "-"], capture_output=True, text=True, check=True
    ).stdout
    assert hashlib.sha256(sample.read_bytes()).hexdigest() not in "".join(text2.split())
    assert "changes not saved" in " ".join(text2.split())


def _any_edit(w):
    from sv3dvision.model import commands

    seg = w.controller.project.vanishing_lines["X"][0]
    moved = (seg[0] + 0.5, seg[1], seg[2], seg[3])
    return commands.move_line("X", 0, moved)


def test_gui_show_offers_exactly_the_windows_panels(make_window, sample):
    """`gui --show` names panels from the command line's list (Qt-free); the window's docks
    are the truth it is checked against (ui.app kept a copy of the list before)."""
    from sv3dvision.cli.gui import DOCKS

    w = make_window()
    assert w.open_path(sample)
    assert set(DOCKS) == set(w.docks)
