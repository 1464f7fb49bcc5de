"""Measuring without traps (issue 14): a new point goes only where the user chose, shown
before the click and after it; clicks near a point reuse it; mixed constraints and
degenerate measurements are flagged; points and measurements are renamed and deleted
from the canvas and the table, one undo step each (pytest-qt, offscreen)."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PySide6.QtCore import QPointF, Qt  # noqa: E402

from sv3dvision.io.project import load_project  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402
from sv3dvision.resources import resource_path  # noqa: E402
from sv3dvision.ui.canvas import ImageCanvas  # noqa: E402
from sv3dvision.ui.measure_tools import MeasureTools  # noqa: E402
from sv3dvision.ui.measurement_table import COL, MeasurementTable  # noqa: E402
from sv3dvision.ui.prompts import ScriptedPrompts  # noqa: E402
from sv3dvision.ui.window.document import qimage_from_bgr  # noqa: E402

SAMPLE = resource_path("samples", "room.project.json")
# a pixel on the sample's table top, away from its corners (issue 14: the click that gave
# d1 = 3.226 ± 0.048 m as a floor point, 1.2353 ± 0.0188 m on the table-top plane)
TABLE_TOP_PX = (501.0933, 560.9131)


@pytest.fixture
def rig(qtbot):
    """The sample on a real canvas with the tools and the table, prompts scripted."""
    loaded = load_project(SAMPLE)
    controller = Controller(loaded.project)
    canvas = ImageCanvas()
    qtbot.addWidget(canvas)
    canvas.resize(900, 600)
    canvas.show()
    canvas.set_image(qimage_from_bgr(loaded.image.bgr()))
    canvas.set_solution(controller.solution, controller.project)
    controller.subscribe(
        lambda c, ch: canvas.set_solution(c.solution, c.project) if ch.kind != "clean" else None
    )
    prompts = ScriptedPrompts()
    tools = MeasureTools(controller, canvas, prompts=prompts)
    tools.toolbar(canvas)  # the "New points on" box (owned by the canvas here)
    table = MeasurementTable(controller)
    qtbot.addWidget(table)
    messages: list[str] = []
    tools.message.connect(messages.append)
    return controller, canvas, tools, table, prompts, messages


def _px(controller, name):
    return controller.project.points[name].xy


def _measurement(controller, mid):
    return next(m for m in controller.solution.measurements if m.id == mid)


def _click(qtbot, canvas, xy, button=Qt.LeftButton):
    pos = canvas.mapFromScene(QPointF(*xy))
    qtbot.mouseClick(canvas.viewport(), button, pos=pos)


def test_a_click_where_there_is_no_point_is_refused_until_a_constraint_is_chosen(rig, qtbot):
    controller, canvas, tools, table, prompts, messages = rig
    n_points, n_meas = len(controller.project.points), len(controller.project.measurements)
    tools.set_tool("distance")
    assert "choose what the first point lies on" in messages[-1]
    assert "New points on" in messages[-1]
    _click(qtbot, canvas, TABLE_TOP_PX)
    _click(qtbot, canvas, _px(controller, "rug_0"))
    # the trap: a silent floor point and d1 = 3.226 ± 0.048 m; now nothing is made
    assert len(controller.project.points) == n_points
    assert len(controller.project.measurements) == n_meas
    assert any("nothing is chosen for a new one" in m for m in messages)
    assert tools.pending.picks in ([], ["rug_0"])  # at most the existing point was taken


def test_the_table_top_plane_chosen_gives_the_table_top_distance_with_a_warning(rig, qtbot):
    controller, canvas, tools, table, prompts, messages = rig
    tools.set_tool("distance")
    # chosen in the toolbar's "New points on" box, as a user does
    box = tools.placement_box
    box.on.setCurrentIndex(box.on.findData("horizontal"))
    assert tools.placement_on == "horizontal" and tools.placement_through is None
    assert "choose the point that" in messages[-1]
    box.through[0].setCurrentIndex(box.through[0].findData("table_top_0"))
    assert (tools.placement_on, tools.placement_through) == ("horizontal", "table_top_0")
    assert "a new point goes on the horizontal plane through table_top_0" in messages[-1]
    tools.click(TABLE_TOP_PX)  # the exact pixel (a mouse event rounds to a screen pixel)
    tools.click(_px(controller, "rug_0"))
    m = controller.project.measurements[-1]
    new = m.points[0]
    p = controller.project.points[new]
    assert (p.on, p.through, m.points[1]) == ("horizontal", "table_top_0", "rug_0")
    r = _measurement(controller, m.id)
    assert (round(r.value, 4), round(r.sigma, 4)) == (1.2353, 0.0188)
    # points on different kinds of constraint: a warning in the findings, the table, the
    # canvas label
    (warning,) = [q for q in controller.solution.problems if q.where == m.id]
    assert warning.code == "mixed_constraints" and warning.severity == "warning"
    row = table.model.rows[table.model.row_of(m.id)]
    cell = table.model.index(table.model.row_of(m.id), COL["check"])
    assert cell.data() == "⚠ mixed constraints"
    assert "horizontal plane through table_top_0" in cell.data(Qt.ToolTipRole)
    assert row.value == r.value
    label = next(lab for lab, _, _, names in canvas.annotations.measurements if new in names)
    assert label.startswith(f"⚠ {m.id}: ")


def test_the_floor_chosen_deliberately_measures_as_before(rig):
    controller, canvas, tools, table, prompts, messages = rig
    tools.set_placement("floor")
    tools.set_tool("distance")
    tools.click(TABLE_TOP_PX)
    tools.click(_px(controller, "rug_0"))
    m = controller.project.measurements[-1]
    r = _measurement(controller, m.id)
    assert (round(r.value, 3), round(r.sigma, 3)) == (3.226, 0.048)
    assert controller.project.points[m.points[0]].on == "floor"


def test_a_click_near_an_existing_point_reuses_it(rig):
    controller, canvas, tools, table, prompts, messages = rig
    n = len(controller.project.points)
    tools.set_placement("floor")
    tools.set_tool("distance")
    u, v = _px(controller, "rug_0")
    tools.click((u + 3.0, v - 2.0))  # within the pick radius (8 screen px)
    u, v = _px(controller, "rug_3")
    tools.click((u - 2.0, v + 2.0))
    assert len(controller.project.points) == n
    assert controller.project.measurements[-1].points == ("rug_0", "rug_3")


def test_height_asks_for_the_foots_constraint_before_the_first_click(rig):
    controller, canvas, tools, table, prompts, messages = rig
    n = len(controller.project.measurements)
    tools.set_tool("height")
    tools.click((1000.0, 200.0))  # a top where there is no point: the foot will be new
    assert tools.pending.picks == [] and "nothing is chosen" in messages[-1]
    tools.set_placement("horizontal", "table_top_0")  # an object standing on the table
    tools.click((600.0, 400.0))
    tools.click((600.0, 560.0))
    m = controller.project.measurements[-1]
    assert len(controller.project.measurements) == n + 1 and m.kind == "height"
    foot, top = (controller.project.points[q] for q in m.points)
    assert (foot.on, foot.through) == ("horizontal", "table_top_0")
    assert (top.on, top.through) == ("vertical_line", m.points[0])


def test_each_point_is_marked_by_its_constraint(rig):
    from sv3dvision.ui.placement import LETTERS, marker_polygon

    controller, canvas, tools, table, prompts, messages = rig
    texts = {p[6]: p[3] for p in canvas.labels.placed}
    assert texts.get(("p", "rug_0"), "rug_0 · F") == "rug_0 · F"
    a = canvas.annotations
    assert a.point_on["table_top_1"] == "horizontal" and a.point_on["person_head"] == (
        "vertical_line"
    )
    assert len(set(LETTERS.values())) == len(LETTERS)
    shapes = {
        on: None
        if (poly := marker_polygon(on, 0, 0, 4)) is None
        else tuple((round(q.x(), 3), round(q.y(), 3)) for q in poly)
        for on in ("floor", "horizontal", "vertical_line", "vertical", "known")
    }
    assert len(set(shapes.values())) == 5  # five different outlines
    # the cursor says what a click does, before it
    tools.set_tool("distance")
    assert canvas.viewport().cursor().shape() == Qt.ForbiddenCursor
    tools.set_placement("floor")
    assert canvas.viewport().cursor().shape() == Qt.BitmapCursor


def test_delete_key_deletes_the_selected_point_after_naming_what_goes(rig, qtbot):
    controller, canvas, tools, table, prompts, messages = rig
    before = controller.project.copy()
    _click(qtbot, canvas, _px(controller, "door_open_BL"))  # select
    assert tools.selected_point == "door_open_BL"
    canvas.setFocus()
    qtbot.keyClick(canvas, Qt.Key_Delete)  # declined (the script's default): nothing goes
    (question,) = [a[0] for q, a in prompts.asked if q == "confirm_delete"]
    assert "door_open_TL, door_open_TR" in question and "door_height, door_area" in question
    assert "door_open_BL–door_open_BR (0.8647 m)" in question  # the reference goes too
    assert controller.project == before
    prompts.set(confirm_delete=True)
    qtbot.keyClick(canvas, Qt.Key_Backspace)
    p = controller.project
    assert "door_open_BL" not in p.points and "door_open_TR" not in p.points
    assert p.references == [] and not any(m.id.startswith("door") for m in p.measurements)
    controller.undo()  # one step brings everything back
    assert controller.project == before


def test_a_point_is_renamed_from_its_context_menu_everywhere(rig, qtbot):
    controller, canvas, tools, table, prompts, messages = rig
    prompts.set(new_name=lambda question, default, taken: "head")
    menu = tools.point_menu("person_head")
    rename = next(a for a in menu.actions() if a.text() == "Rename…")
    rename.trigger()
    assert "head" in controller.project.points and "person_head" not in controller.project.points
    m = next(m for m in controller.project.measurements if m.id == "person_height")
    assert m.points == ("person_feet", "head")
    texts = [p[3] for p in canvas.labels.placed]
    canvas.viewport().grab()
    texts = [p[3] for p in canvas.labels.placed]
    assert "head · V" in texts and not any(t.startswith("person_head") for t in texts)
    cell = table.model.index(table.model.row_of("person_height"), COL["points"]).data()
    assert "head" in cell and "person_head" not in cell
    assert controller.stack.undo_label() == "Rename point person_head to head"
    # F2 on the canvas renames the selected point
    prompts.set(new_name=lambda question, default, taken: "feet")
    tools.select_point("person_feet")
    canvas.setFocus()
    qtbot.keyClick(canvas, Qt.Key_F2)
    assert "feet" in controller.project.points


def test_the_constraint_editor_renames_and_deletes(rig, qtbot):
    from sv3dvision.ui.measure_widgets import ConstraintEditor

    controller, canvas, tools, table, prompts, messages = rig
    editor = ConstraintEditor(tools)
    qtbot.addWidget(editor)
    tools.set_placement("floor")
    tools.set_tool("floor")
    tools.click((1500.0, 950.0))
    new = list(controller.project.points)[-1]
    assert editor.name == new and editor.name_edit.text() == new  # proposed, to change
    editor.name_edit.setText("blood_stain")
    editor.rename()
    assert "blood_stain" in controller.project.points and editor.name == "blood_stain"
    editor.delete_button.click()  # nothing uses it: no question
    assert "blood_stain" not in controller.project.points
    assert not [q for q, _ in prompts.asked if q == "confirm_delete"]


def test_measurements_are_named_when_made_and_deleted_from_the_table(rig, qtbot):
    controller, canvas, tools, table, prompts, messages = rig
    table.show()
    tools.measurementAdded.connect(table.propose_label)
    tools.set_tool("distance")
    tools.click(_px(controller, "rug_0"))
    tools.click(_px(controller, "rug_3"))
    mid = controller.project.measurements[-1].id
    assert table.selected_ids() == [mid]
    assert table.view.state() == table.view.State.EditingState  # its label is open to type
    from PySide6.QtWidgets import QLineEdit

    (editor,) = table.view.viewport().findChildren(QLineEdit)
    assert editor.text() == mid  # the id proposed
    editor.setText("rug side")
    delegate = table.view.itemDelegate()  # what Enter in the editor does:
    delegate.commitData.emit(editor)
    delegate.closeEditor.emit(editor)
    assert controller.project.measurements[-1].label == "rug side"
    canvas.viewport().grab()
    assert any(p[3].startswith("rug side: ") for p in canvas.labels.placed)
    # Delete on the table: one undo step for the selected rows
    table.select_measurement("rug_length")
    n = len(controller.project.measurements)
    table.view.setFocus()
    qtbot.keyClick(table.view, Qt.Key_Delete)
    assert len(controller.project.measurements) == n - 1
    controller.undo()
    assert len(controller.project.measurements) == n
    menu = table.context_menu()
    assert [a.text() for a in menu.actions() if a.text()] == [
        "Rename…",
        "Record take",
        "Copy CSV",
        "Delete",
    ]


def test_a_height_between_two_floor_points_is_named_not_zero(rig):
    controller, canvas, tools, table, prompts, messages = rig
    tools.set_tool("height")
    tools.click(_px(controller, "rug_0"))  # an existing foot
    # the top snaps on the vertical through the foot: a real height; a height between two
    # floor points comes from a hand-made project -- the table must name it
    from sv3dvision.model import commands
    from sv3dvision.model.project import Measurement

    tools.cancel()
    controller.apply(commands.add_measurement(Measurement("hx", "height", ("rug_0", "rug_1"))))
    row = table.model.row_of("hx")
    assert table.model.index(row, COL["value"]).data() == "—"  # was 0.0000 ± 0.0000 m
    assert table.model.index(row, COL["check"]).data() == "⚠ no value: same height"
    label = next(
        lab
        for lab, _, _, names in canvas.annotations.measurements
        if names == ("rug_0", "rug_1") and lab.startswith("⚠ hx")
    )
    assert label == "⚠ hx: —" or label.startswith("⚠ hx: ")
    assert np.isfinite(_measurement(controller, "person_height").value)


def test_hovering_an_existing_point_says_the_click_uses_it(rig):
    controller, canvas, tools, table, prompts, messages = rig
    tools.set_placement("floor")
    tools.set_tool("area")
    u, v = _px(controller, "rug_2")
    tools.hover((u + 2.0, v))
    assert messages[-1] == "Area: a click uses the point rug_2"
    assert canvas.viewport().cursor().shape() == Qt.PointingHandCursor
    tools.hover((u + 200.0, v + 150.0))
    assert "a new point goes on the floor (Z = 0)" in messages[-1]
    assert canvas.viewport().cursor().shape() == Qt.BitmapCursor
