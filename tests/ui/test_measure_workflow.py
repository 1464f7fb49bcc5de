"""The measurement workflow on the shipped sample: tools, reference, table, undo/redo,
save/reload, repeated takes (pytest-qt, QT_QPA_PLATFORM=offscreen)."""

from __future__ import annotations

import json
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PySide6.QtCore import QPoint, Qt  # noqa: E402
from PySide6.QtGui import QGuiApplication  # noqa: E402
from PySide6.QtWidgets import QGraphicsScene, QGraphicsView  # noqa: E402

from sv3dvision.app.presentation import value_sigma_texts  # noqa: E402
from sv3dvision.core.measurements import polygon_area  # noqa: E402
from sv3dvision.core.statistics import repeat_statistics  # noqa: E402
from sv3dvision.io.project import load_project, save_project  # noqa: E402
from sv3dvision.model import commands  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402
from sv3dvision.resources import resource_path  # noqa: E402
from sv3dvision.ui.measure_tools import MeasureTools, ReferenceDialog, vertical_snap  # noqa: E402
from sv3dvision.ui.measurement_table import COL, SORT_ROLE, MeasurementTable  # noqa: E402
from sv3dvision.ui.prompts import ScriptedPrompts  # noqa: E402

SAMPLE = resource_path("samples", "room.project.json")
TRUTH = json.loads(resource_path("samples", "room.truth.json").read_text(encoding="utf-8"))
DOOR_WIDTH = TRUTH["reference"]["value"]  # 0.8647 m, door_open_BL - door_open_BR


def px(name: str) -> tuple[float, float]:
    return tuple(TRUTH["points"][name]["distorted_px"])


def world(name: str) -> np.ndarray:
    return np.array(TRUTH["points"][name]["world"])


def truth_value(description: str) -> float:
    return next(m["value"] for m in TRUTH["measurements"] if m["description"] == description)


class TypedReference(ReferenceDialog):
    """The reference dialog as a user fills it in: the door width, σ 2 mm, then OK."""

    def __init__(self, names, first=None, second=None, parent=None):
        super().__init__(names, first, second, DOOR_WIDTH, 0.002, parent)

    def exec(self):
        return 1


def typed_reference(names, first=None, second=None):
    """The answer of :class:`~sv3dvision.ui.prompts.Prompts.reference` a user gives:
    the reference dialog filled in as :class:`TypedReference` fills it."""
    return TypedReference(names, first, second).reference()


@pytest.fixture
def blank(qtbot):
    """The sample's photo, lines and camera knowns, with no points, references or
    measurements: the technician's starting point."""
    project = load_project(SAMPLE, with_image=False).project
    project.points, project.references, project.measurements = {}, [], []
    controller = Controller(project)
    tools = MeasureTools(controller, prompts=ScriptedPrompts(reference=typed_reference))
    tools.set_placement("floor")  # new points on the floor: the user's choice (issue 14)
    table = MeasurementTable(controller)
    qtbot.addWidget(table)
    return controller, tools, table


def place_reference_height_and_area(tools: MeasureTools):
    tools.set_placement("floor")  # the door, the feet and the rug are on the floor
    tools.set_tool("reference")
    tools.click(px("door_open_BL"))
    tools.click(px("door_open_BR"))
    tools.set_tool("height")
    tools.click(px("person_head"))
    u, v = px("person_feet")
    tools.click((u + 4.0, v - 1.0))  # a sloppy click: the foot snaps below the head
    tools.set_tool("area")
    for k in (0, 1, 2, 3):  # corners in order round the rug (0-2 and 1-3 are its diagonals)
        tools.click(px(f"rug_{k}"))
    tools.finish()


def rows_by_kind(table: MeasurementTable) -> dict:
    return {r.kind: r for r in table.model.rows}


def test_reference_height_and_area_read_from_the_table_match_the_truth(blank):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    assert len(controller.project.references) == 1
    rows = rows_by_kind(table)
    height, area = rows["height"], rows["area"]
    true_height = truth_value("person height")
    rug = [world(f"rug_{k}") for k in (0, 1, 2, 3)]
    true_area = polygon_area(np.array(rug))
    assert abs(true_area - truth_value("rug area")) < 1e-9
    for row, truth in ((height, true_height), (area, true_area)):
        assert row.sigma is not None and row.sigma > 0
        assert abs(row.value - truth) <= row.sigma, (row.id, row.value, truth, row.sigma)
        lo, hi = row.ci95
        assert lo < truth < hi
        # what the user reads is what the model holds
        text = table.model.index(table.model.row_of(row.id), COL["value"]).data()
        # (σ to two significant digits, the value at the same decimal: app.presentation)
        assert text == value_sigma_texts(row.value, row.sigma, row.unit)[0]
    # the foot snapped onto the image of the vertical through the head (the truth foot is
    # on it); only the along-line part of the sloppy click remains
    foot = np.array(controller.project.points[controller.project.measurements[0].points[0]].xy)
    head, feet = np.array(px("person_head")), np.array(px("person_feet"))
    d = (feet - head) / np.linalg.norm(feet - head)
    off = foot - feet
    assert abs(off[0] * d[1] - off[1] * d[0]) < 0.2  # across the line, px
    assert abs(off @ d) < 2.0


def test_vertical_snap_lands_on_the_image_of_the_vertical_line(blank):
    controller, tools, _ = blank
    sol = controller.solution
    head, feet = px("person_head"), px("person_feet")
    snapped = vertical_snap(head, (feet[0] + 30, feet[1]), sol)
    # the truth foot is on that image line: the snapped point and the foot differ along it
    assert abs(snapped[0] - feet[0]) < 30 and np.hypot(*np.subtract(snapped, feet)) < 30 * 0.2


@pytest.mark.slow
def test_every_measurement_action_undoes_and_redoes(blank):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    project = controller.project

    def snapshot():
        return load_json(controller)

    actions = []

    def act(label, fn):
        before = snapshot()
        fn()
        after = snapshot()
        assert after != before, label
        actions.append((label, before, after))

    act("floor point", lambda: (tools.set_tool("floor"), tools.click((700.0, 900.0))))
    act(
        "vertical line",
        lambda: (
            tools.set_tool("vertical_line"),
            tools.click(px("rug_0")),
            tools.click((919.0, 700.0)),
        ),
    )
    act(
        "wall",
        lambda: (
            tools.set_tool("vertical"),
            tools.click(px("door_open_BL")),
            tools.click(px("door_open_BR")),
            tools.click(px("door_open_TR")),
        ),
    )
    act(
        "horizontal",
        lambda: (
            tools.set_tool("horizontal"),
            tools.click((919.0, 700.0)),
            tools.click((980.0, 690.0)),
        ),
    )
    act(
        "X plane",
        lambda: (
            tools.set_tool("X"),
            tools.click(px("door_open_BL")),
            tools.click(px("door_open_TL")),
        ),
    )
    act(
        "distance",
        lambda: (tools.set_tool("distance"), tools.click(px("rug_0")), tools.click(px("rug_1"))),
    )
    act(
        "angle",
        lambda: (
            tools.set_tool("angle"),
            tools.click(px("rug_0")),
            tools.click(px("rug_2")),
            tools.click(px("rug_1")),
        ),
    )
    act(
        "reference",
        lambda: (tools.set_tool("reference"), tools.click(px("rug_0")), tools.click(px("rug_1"))),
    )
    mid = project.measurements[0].id
    act("label", lambda: table.model.setData(table.model.index(0, COL["label"]), "person"))
    act(
        "reference value",
        lambda: table.model.setData(table.model.index(0, COL["reference"]), "1.8643"),
    )
    act("take", lambda: (table.select_measurement(mid), table.record_take("op1")))
    act("point sigma", lambda: tools.set_point_sigma(0.5))
    floor = next(n for n, p in project.points.items() if p.on == "floor")
    base = next(n for n in project.points if n != floor and project.points[n].on == "floor")
    act("constraint", lambda: tools.set_constraint(floor, "horizontal", base))

    def drag():
        name = next(iter(project.points))
        x, y = project.points[name].xy
        tools.drag_start(name)
        for k in range(5):
            tools.drag_move((x + k, y + 0.5 * k))
        tools.drag_end()

    act("drag (one step)", drag)

    for label, before, _after in reversed(actions):
        controller.undo()
        assert snapshot() == before, f"undo {label}"
    for label, _before, after in actions:
        controller.redo()
        assert snapshot() == after, f"redo {label}"
    # the table follows undo: after undoing everything added, its values are back
    assert table.model.rows[0].label == "person"


def load_json(controller) -> str:
    from pathlib import Path

    from sv3dvision.io.project import document_from_project

    return json.dumps(document_from_project(controller.project, Path(SAMPLE)), sort_keys=True)


def test_save_and_reload_keeps_every_measurement(blank, tmp_path):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    tools.set_tool("angle")
    for name in ("rug_0", "rug_2", "rug_1"):
        tools.click(px(name))
    table.model.setData(table.model.index(0, COL["label"]), "person height")
    table.model.setData(table.model.index(0, COL["reference"]), "1.8643")
    table.select_measurement(table.model.rows[0].id)
    assert table.record_take("op1")
    before = [
        (r.id, r.label, r.kind, r.points, r.value, r.sigma, r.reference) for r in table.model.rows
    ]
    path = tmp_path / "room.project.json"
    save_project(controller.project, path)
    loaded = load_project(path, with_image=False).project
    again = Controller(loaded)
    table2 = MeasurementTable(again)
    after = [
        (r.id, r.label, r.kind, r.points, r.value, r.sigma, r.reference) for r in table2.model.rows
    ]
    assert [a[:4] + (a[6],) for a in after] == [b[:4] + (b[6],) for b in before]
    np.testing.assert_allclose([a[4] for a in after], [b[4] for b in before], rtol=1e-9)
    np.testing.assert_allclose([a[5] for a in after], [b[5] for b in before], rtol=1e-6)
    assert loaded.measurements[0].takes == controller.project.measurements[0].takes


@pytest.mark.slow
def test_repeated_takes_give_mean_S_student_t_and_discrepancy(blank):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    h = controller.project.measurements[0]
    foot, top = h.points
    table.select_measurement(h.id)
    rng = np.random.default_rng(5)
    for k in range(5):  # five operators each click the head again (1 px scatter)
        xy = np.add(px("person_head"), rng.normal(0.0, 1.0, 2))
        controller.apply(commands.move_point(top, tuple(xy)))
        assert table.record_take(f"op{k + 1}")
    table.model.setData(table.model.index(table.model.row_of(h.id), COL["reference"]), "1.8643")
    row = table.model.rows[table.model.row_of(h.id)]
    values = row.takes.values
    assert len(values) == 5 and len(set(np.round(values, 9))) == 5
    expect = repeat_statistics(values, 1.8643)
    st = row.takes.statistics
    assert (st.mean, st.S, st.half_width) == pytest.approx(
        (expect.mean, expect.S, expect.half_width)
    )
    assert row.discrepancy == pytest.approx(expect.mean - 1.8643)
    # each take is the value the full solve gives for that take's positions
    for take, value in zip(controller.project.measurements[0].takes, values):
        controller.apply(commands.move_point(top, take.xy[top]))
        full = next(m for m in controller.solution.measurements if m.id == h.id).value
        assert value == pytest.approx(full, abs=1e-9)
    text = table.model.index(table.model.row_of(h.id), COL["t_interval"]).data()
    from sv3dvision.app.presentation import value_sigma_texts

    hw = value_sigma_texts(expect.half_width, expect.half_width, "m")[0]
    assert text.startswith(f"±{hw}  [") and len(hw.split(".")[1]) >= 2  # 2 significant digits
    # the discrepancy is small against the prediction interval (the paper's validation)
    assert abs(row.discrepancy) < 3 * st.half_width + 3 * row.sigma


def test_sorting_csv_copy_and_selection_signal(blank, qtbot):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    tools.set_tool("distance")
    tools.click(px("rug_0"))
    tools.click(px("rug_1"))
    table.view.sortByColumn(COL["value"], Qt.DescendingOrder)
    values = [
        table.proxy.index(r, COL["value"]).data(SORT_ROLE) for r in range(table.proxy.rowCount())
    ]
    assert values == sorted(values, reverse=True)
    with qtbot.waitSignal(table.measurementsSelected) as sig:
        table.select_measurement("area1")
    assert sig.args == [["area1"]]
    text = table.copy_csv()
    assert QGuiApplication.clipboard().text() == text
    lines = text.strip().splitlines()
    assert lines[0].startswith("id,label,kind,points,value,sigma")
    assert len(lines) == 2 and lines[1].startswith("area1,,area,")
    table.view.clearSelection()
    assert len(table.copy_csv().strip().splitlines()) == 4  # header + all 3 rows
    rug0 = controller.project.measurements[2].points[0]  # a corner of the area, end of d1
    assert table.select_measurements_using(rug0) == ["area1", "d1"]
    assert sorted(table.selected_ids()) == ["area1", "d1"]


def test_dragging_a_reference_point_updates_every_value_live(blank):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    tools.liveValues.connect(table.model.set_live_values)
    start = {r.id: r.value for r in table.model.rows}
    name = controller.project.references[0].points[1]  # changes the scale of everything
    x, y = controller.project.points[name].xy
    tools.drag_start(name)
    live = tools.drag_move((x + 6.0, y))
    assert controller.solution_stale and table.model.live
    assert all(abs(live[mid] - start[mid]) > 1e-6 for mid in start)
    assert [r.value for r in table.model.rows] == [live[r.id] for r in table.model.rows]
    tools.drag_end()
    assert not table.model.live and not controller.solution_stale
    solved = {r.id: r.value for r in table.model.rows}
    for mid in start:  # the camera did not change: the live values were the solve's
        assert solved[mid] == pytest.approx(live[mid], rel=1e-9)
    controller.undo()
    assert {r.id: r.value for r in table.model.rows} == pytest.approx(start)


def test_tools_on_a_graphics_view_with_real_mouse_events(qtbot):
    project = load_project(SAMPLE, with_image=False).project
    controller = Controller(project)
    scene = QGraphicsScene(0, 0, project.image.width, project.image.height)
    view = QGraphicsView(scene)
    view.resize(960, 540)
    qtbot.addWidget(view)
    view.show()
    view.fitInView(scene.sceneRect())
    tools = MeasureTools(controller, view)
    n_points = len(project.points)

    def vp(xy):
        return view.mapFromScene(*xy)

    tools.set_tool("floor")
    qtbot.mouseClick(view.viewport(), Qt.LeftButton, pos=vp((700.0, 900.0)))
    assert len(controller.project.points) == n_points + 1
    new = list(controller.project.points)[-1]
    assert np.hypot(*np.subtract(controller.project.points[new].xy, (700.0, 900.0))) < 2.0
    # drag an existing point with the select tool
    tools.set_tool("select")
    start = vp(px("rug_0"))
    qtbot.mousePress(view.viewport(), Qt.LeftButton, pos=start)
    qtbot.mouseMove(view.viewport(), pos=start + QPoint(10, 0))
    qtbot.mouseRelease(view.viewport(), Qt.LeftButton, pos=start + QPoint(10, 0))
    assert controller.project.points["rug_0"].xy[0] > px("rug_0")[0] + 5
    controller.undo()
    assert controller.project.points["rug_0"].xy == pytest.approx(px("rug_0"), abs=1e-9)


def test_constraint_editor_shows_and_changes_a_points_constraint(blank, qtbot):
    from sv3dvision.ui.measure_tools import ConstraintEditor

    controller, tools, table = blank
    place_reference_height_and_area(tools)
    editor = ConstraintEditor(tools)
    qtbot.addWidget(editor)
    foot, top = controller.project.measurements[0].points
    tools.set_tool("select")
    tools.click(controller.project.points[top].xy)
    # the combo shows the constraint in words; its data is the project's "on"
    assert editor.name == top and editor.on.currentData() == "vertical_line"
    assert editor.through[0].currentText() == foot
    # a cycle is refused with a message, nothing changes
    tools.click(controller.project.points[foot].xy)
    editor.on.setCurrentIndex(editor.on.findData("horizontal"))
    editor.through[0].setCurrentText(top)
    assert not editor.apply() and "cycle" in editor.error.text()
    assert controller.project.points[foot].on == "floor"
    rug = next(n for n in controller.project.points if n.startswith("P") and n not in (foot, top))
    editor.through[0].setCurrentText(rug)
    assert editor.apply()
    assert controller.project.points[foot].on == "horizontal"
    controller.undo()
    assert controller.project.points[foot].on == "floor" and editor.on.currentData() == "floor"


def test_table_and_tools_follow_a_new_controller(blank):
    controller, tools, table = blank
    place_reference_height_and_area(tools)
    other = Controller(load_project(SAMPLE, with_image=False).project)
    table.set_controller(other)
    tools.set_controller(other)
    assert [r.id for r in table.model.rows] == [m.id for m in other.project.measurements]
    tools.set_tool("floor")
    tools.click((700.0, 900.0))
    assert len(other.project.points) == 20 and len(controller.project.points) == 8
    controller.undo()  # the old controller no longer drives the table
    assert [r.id for r in table.model.rows] == [m.id for m in other.project.measurements]
