"""References through the MAIN WINDOW (issue 14 item 3, issue 15 "a reference's source";
pytest-qt, offscreen): the References dock lists each reference with its length, σ, unit,
source, computed length and residual; length, σ and source are edited in place or with
the dialog, a reference is deleted with the Delete key, each one undo step; the reference
is drawn on the photo; the display unit (View > Length unit) is a setting that changes
what the table, the canvas and the references show and nothing of the project."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest

from sv3dvision.app import presentation
from sv3dvision.model.project import Reference
from sv3dvision.resources import resource_path
from sv3dvision.ui.measurement_table import COL as MCOL
from sv3dvision.ui.references_table import COL

from .conftest import settle

TRUTH = json.loads(resource_path("samples", "room.truth.json").read_text(encoding="utf-8"))


@pytest.fixture(autouse=True)
def _metres_after():
    yield
    presentation.set_display_unit("m")


def open_sample(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    return w


def cell(table, row: int, key: str) -> str:
    return table.model.index(row, COL[key]).data()


def true_length(a, b) -> float:
    pa, pb = (np.array(TRUTH["points"][n]["world"]) for n in (a, b))
    return float(np.linalg.norm(pa - pb))


def test_the_reference_is_listed_and_edited_in_place_one_undo_step_each(make_window, sample):
    w = open_sample(make_window, sample)
    t = w.references_table
    assert w.docks["references"].widget() is t and t.model.rowCount() == 1
    assert cell(t, 0, "points") == "door_open_BL – door_open_BR"
    assert (cell(t, 0, "length"), cell(t, 0, "sigma"), cell(t, 0, "unit")) == (
        "0.8647",
        "0.0020",
        "m",
    )
    assert cell(t, 0, "check") == "OK" and cell(t, 0, "residual") in ("0.0000", "-0.0000")
    height = w.table.model.rows[[r.id for r in w.table.model.rows].index("person_height")]
    before = height.value

    # the length typed with a comma (any locale), then σ in mm, then the source
    assert t.model.setData(t.model.index(0, COL["length"]), "0,9")
    settle(w)
    ref = w.controller.project.references[0]
    assert ref.length == pytest.approx(0.9) and cell(t, 0, "length") == "0.9000"
    after = next(r for r in w.table.model.rows if r.id == "person_height").value
    assert after == pytest.approx(before * 0.9 / 0.8647, rel=1e-6)  # the scale followed
    assert t.model.setData(t.model.index(0, COL["sigma"]), "5 mm")
    assert t.model.setData(t.model.index(0, COL["source"]), "tape measure on site")
    settle(w)
    assert w.controller.project.references[0] == Reference(
        ("door_open_BL", "door_open_BR"), 0.9, 0.005, "tape measure on site"
    )
    # a text that is not a length changes nothing and says why
    messages = []
    t.message.connect(messages.append)
    assert not t.model.setData(t.model.index(0, COL["length"]), "1,234.5")
    assert "more than one decimal mark" in messages[-1]
    # three edits, three undo steps back to the file's reference
    for _ in range(3):
        w.act_undo.trigger()
    settle(w)
    assert w.controller.project.references[0] == Reference(
        ("door_open_BL", "door_open_BR"), 0.8647, 0.002, ""
    )
    assert cell(t, 0, "length") == "0.8647"


def test_delete_key_and_edit_dialog_each_one_step(make_window, sample):
    w = open_sample(make_window, sample)
    t = w.references_table
    t.select(0)
    asked = []

    def answer(names, a, b, current):
        asked.append((a, b, current))
        return Reference((a, b), 0.86, 0.001, "manufacturer's specification")

    w.prompts.set(reference=answer)
    assert t.edit_button.isEnabled() and t.edit_selected()
    assert asked[0][2] == Reference(("door_open_BL", "door_open_BR"), 0.8647, 0.002, "")
    assert w.controller.project.references[0].source == "manufacturer's specification"
    t.select(0)
    t.view.setFocus()
    QTest.keyClick(t.view, Qt.Key_Delete)
    settle(w)
    assert w.controller.project.references == [] and t.model.rowCount() == 0
    assert t.hint.isVisibleTo(t)
    w.act_undo.trigger()
    settle(w)
    assert w.controller.project.references[0].length == 0.86
    w.act_undo.trigger()
    settle(w)
    assert w.controller.project.references[0].length == 0.8647


def test_several_references_show_residuals_and_a_unit_slip_is_flagged(make_window, sample):
    w = open_sample(make_window, sample)
    rug = true_length("rug_0", "rug_1")
    cab = true_length("cabinet_front_BL", "cabinet_front_BR")
    w.prompts.set(reference=lambda names, a, b: Reference((a, b), rug, 0.002, "tape"))
    assert w.measure_tools.open_reference_dialog("rug_0", "rug_1")
    # the cabinet's width typed in cm into a metre field
    w.prompts.set(reference=lambda names, a, b: Reference((a, b), 100 * cab, 0.002, ""))
    assert w.measure_tools.open_reference_dialog("cabinet_front_BL", "cabinet_front_BR")
    settle(w)
    t = w.references_table
    assert t.model.rowCount() == 3
    rows = t.model.rows
    assert [bool(r.warnings) for r in rows] == [False, False, True]
    assert cell(t, 2, "check").startswith("⚠ ")
    assert "times that of the other references" in t.model.index(2, COL["check"]).data(
        Qt.ToolTipRole
    )
    for k in (0, 1):
        assert cell(t, k, "computed") != "—" and cell(t, k, "residual") != "—"
    # said in the status bar, the References dock brought to the front
    assert (
        w.statusBar()
        .currentMessage()
        .startswith("Check the reference cabinet_front_BL – cabinet_front_BR: Its scale is")
    )
    assert not w.docks["references"].visibleRegion().isEmpty()
    # the doubtful reference is drawn in its warning style on the photo
    overlay = w.reference_overlay
    assert [i for i, _, _ in overlay.segments()] == [0, 1, 2]
    from sv3dvision.ui.reference_overlay import label_text

    assert label_text(rows[2]).startswith("⚠ ref ")


def test_the_reference_is_drawn_on_the_photo_as_a_dimension_line(make_window, sample):
    w = open_sample(make_window, sample)
    overlay = w.reference_overlay
    ((index, a, b),) = overlay.segments()
    assert index == 0
    assert (a.x(), a.y()) == tuple(w.controller.project.points["door_open_BL"].xy)
    # render the canvas and find the references' magenta near the middle of the segment
    w.canvas.fit()
    img = w.canvas.grab().toImage()
    mid = w.canvas.mapFromScene((a + b) / 2)
    found = 0
    for dx in range(-3, 4):
        for dy in range(-3, 4):
            c = img.pixelColor(mid.x() + dx, mid.y() + dy)
            found += c.red() > 180 and c.blue() > 180 and c.green() < 110
    assert found > 0


def test_the_display_unit_is_a_setting_that_changes_only_what_is_shown(
    make_window, sample, settings
):
    w = open_sample(make_window, sample)
    project_before = json.dumps(w.controller.project.references[0].__dict__, default=str)
    values_before = [(r.value, r.sigma) for r in w.table.model.rows]
    w.unit_actions["cm"].trigger()
    assert settings.value("display/length_unit") == "cm"
    t = w.references_table
    assert (cell(t, 0, "length"), cell(t, 0, "sigma"), cell(t, 0, "unit")) == (
        "86.47",
        "0.20",
        "cm",
    )
    rows = {r.id: r for r in w.table.model.rows}
    row = w.table.model.row_of("person_height")
    assert w.table.model.index(row, MCOL["unit"]).data() == "cm"
    value_text = w.table.model.index(row, MCOL["value"]).data()
    assert float(value_text) == pytest.approx(100 * rows["person_height"].value, abs=0.5)
    area_row = next(r.id for r in w.table.model.rows if r.kind == "area")
    assert w.table.model.index(w.table.model.row_of(area_row), MCOL["unit"]).data() == "cm²"
    angle = [r.id for r in w.table.model.rows if r.kind == "angle"]
    for mid in angle:
        assert w.table.model.index(w.table.model.row_of(mid), MCOL["unit"]).data() == "°"
    labels = [text for text, *_ in w.canvas.annotations.measurements]
    assert any(text.endswith(" cm") for text in labels), labels
    # an entry typed now without a unit is in cm; the project keeps metres
    assert t.model.setData(t.model.index(0, COL["length"]), "86,5")
    assert w.controller.project.references[0].length == pytest.approx(0.865)
    w.act_undo.trigger()
    settle(w)
    assert json.dumps(w.controller.project.references[0].__dict__, default=str) == project_before
    assert [(r.value, r.sigma) for r in w.table.model.rows] == values_before
    w.close()
    # a new window starts in the unit of the settings
    presentation.set_display_unit("m")
    w2 = open_sample(make_window, sample)
    assert w2.unit_actions["cm"].isChecked() and presentation.display_unit() == "cm"
    assert cell(w2.references_table, 0, "unit") == "cm"
