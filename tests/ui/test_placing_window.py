"""Deliberate placement in the real window (issue 14): the "New points on" box leads the
measuring toolbar, a click with nothing chosen is refused on the status line, the choice
made, the measurement is named in the table while the background solve lands."""

from __future__ import annotations

from PySide6.QtCore import QPointF, Qt
from PySide6.QtWidgets import QLineEdit

from .conftest import settle
from .test_placing import TABLE_TOP_PX


def test_the_window_refuses_a_point_on_no_plane_then_measures_on_the_chosen_one(
    make_window, sample, qtbot
):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    tools = w.measure_tools
    bar = w.measure_toolbar
    first = bar.widgetForAction(bar.actions()[0])
    assert first is tools.placement_box  # first, never pushed off a narrow toolbar
    n = len(w.controller.project.points)
    w.canvas.setFocus()
    qtbot.keyClick(w.canvas, Qt.Key_D)
    assert tools.tool == "distance"
    assert "choose what the first point lies on" in w.statusBar().currentMessage()
    pos = w.canvas.mapFromScene(QPointF(*TABLE_TOP_PX))
    qtbot.mouseClick(w.canvas.viewport(), Qt.LeftButton, pos=pos)
    assert len(w.controller.project.points) == n
    assert "nothing is chosen for a new one" in w.statusBar().currentMessage()

    box = tools.placement_box
    box.on.setCurrentIndex(box.on.findData("horizontal"))
    box.through[0].setCurrentIndex(box.through[0].findData("table_top_0"))
    assert "horizontal plane through table_top_0" in w.statusBar().currentMessage()
    tools.click(TABLE_TOP_PX)
    tools.click(w.controller.project.points["rug_0"].xy)
    mid = w.controller.project.measurements[-1].id
    # the label opens for the name at once, and stays open while the solve arrives
    (editor,) = w.table.view.viewport().findChildren(QLineEdit)
    editor.setText("table to rug")
    settle(w)
    assert w.table.view.state() == w.table.view.State.EditingState
    (still,) = w.table.view.viewport().findChildren(QLineEdit)
    assert still is editor and still.text() == "table to rug"
    delegate = w.table.view.itemDelegate()
    delegate.commitData.emit(editor)
    delegate.closeEditor.emit(editor)
    settle(w)
    r = next(m for m in w.controller.solution.measurements if m.id == mid)
    assert round(r.value, 4) == 1.2353
    assert w.controller.project.measurements[-1].label == "table to rug"
    # undo: the label, then the measurement with its new point
    w.act_undo.trigger()
    w.act_undo.trigger()
    settle(w)
    assert len(w.controller.project.points) == n


def test_a_recorded_face_is_renamed_and_deleted_from_the_faces_panel(make_window, sample):
    from sv3dvision.model import commands
    from sv3dvision.model.project import FaceSpec

    w = make_window()
    assert w.open_path(sample)
    settle(w)
    rug = ("rug_0", "rug_2", "rug_1", "rug_3")
    w.controller.apply(commands.add_face(FaceSpec("face_1", rug)))
    settle(w)
    assert w.face_menu("floor") is None  # a proposal is ticked or unticked, not renamed
    menu = w.face_menu("face_1")
    assert [a.text() for a in menu.actions() if a.text() and not a.isSeparator()][-2:] == [
        "Rename…",
        "Delete",
    ]
    w.prompts.set(new_name=lambda question, default, taken: "rug")
    next(a for a in menu.actions() if a.text() == "Rename…").trigger()
    assert [f.id for f in w.controller.project.faces] == ["rug"]
    assert w.controller.stack.undo_label() == "Rename face face_1 to rug"
    assert w.delete_face("rug") and w.controller.project.faces == []
    w.act_undo.trigger()
    assert [f.id for f in w.controller.project.faces] == ["rug"]


def test_every_tool_is_on_screen_at_1366_px(make_window, sample, qtbot):
    """A police laptop's 1366 px: the measuring tools sit beside the main toolbar and the
    placement ones on their own row, so no tool hides behind Qt's » button (Angle, Reference
    distance, Face and the point σ did when they shared one row)."""
    from PySide6.QtWidgets import QApplication

    w = make_window()
    w.resize(1366, 768)
    assert w.open_path(sample)
    settle(w)
    QApplication.processEvents()
    bars = (w.measure_toolbar, w.measure_tools.measurement_bar)
    hidden = [
        a.text() or a.objectName()
        for bar in bars
        for a in bar.actions()
        if bar.widgetForAction(a) is not None and not bar.widgetForAction(a).isVisible()
    ]
    assert hidden == []
    assert w.measure_tools.measurement_bar.isVisible()
