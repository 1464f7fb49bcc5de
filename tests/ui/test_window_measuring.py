"""Issues 5 and 6 through the MAIN WINDOW (pytest-qt, offscreen): measuring on the sample and
reading the table, undo/redo, save/reload of measurements and outlier lines, File > Export
and File > Report, the shortcuts, the View menu and the saved layout."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QCoreApplication, QEventLoop, QPointF, Qt
from PySide6.QtGui import QKeySequence

from sv3dvision.app.presentation import value_sigma_texts
from sv3dvision.core.measurements import polygon_area
from sv3dvision.io.project import load_project, save_project
from sv3dvision.ui.canvas import OUTLIER
from sv3dvision.ui.measurement_table import COL

from .conftest import settle
from .test_measure_workflow import (
    place_reference_height_and_area,
    truth_value,
    typed_reference,
    world,
)


@pytest.fixture
def blank_sample(sample) -> Path:
    """The sample with no points, references or measurements (the lines and camera kept)."""
    project = load_project(sample, with_image=False).project
    project.points, project.references, project.measurements = {}, [], []
    out = sample.with_name("blank.project.json")
    save_project(project, out)
    return out


def open_window(make_window, path):
    w = make_window()
    w.errors = w.prompts.errors
    assert w.open_path(path)
    settle(w)
    w.prompts.set(reference=typed_reference)
    return w


def wait_job(w, timeout_s: float = 120.0) -> None:
    assert w._export_job is not None and w._export_job.wait(timeout_s)
    for _ in range(5):  # the result is delivered through the event loop
        QCoreApplication.processEvents(QEventLoop.AllEvents, 50)


def rows_by_kind(w) -> dict:
    return {r.kind: r for r in w.table.model.rows}


def test_reference_height_and_area_measured_in_the_window_read_from_its_table(
    make_window, blank_sample, qtbot
):
    w = open_window(make_window, blank_sample)
    assert w.table.model.rowCount() == 0
    place_reference_height_and_area(w.measure_tools)
    settle(w)  # the window solves in the background: the table shows the accepted solve
    rows = rows_by_kind(w)
    assert set(rows) == {"height", "area"} and len(w.controller.project.references) == 1
    true_area = polygon_area(np.array([world(f"rug_{k}") for k in range(4)]))
    for row, truth in ((rows["height"], truth_value("person height")), (rows["area"], true_area)):
        assert row.sigma is not None and row.sigma > 0
        assert abs(row.value - truth) <= row.sigma, (row.id, row.value, truth, row.sigma)
        # what the user reads in the table's cells is the value
        col = COL["value"]
        text = w.table.model.index(w.table.model.row_of(row.id), col).data()
        # (σ to two significant digits, the value at the same decimal: app.presentation)
        assert text == value_sigma_texts(row.value, row.sigma, row.unit)[0]
    assert w.isWindowModified()

    # undo/redo from the window's Edit menu, one step per measuring action
    n_points = len(w.controller.project.points)
    w.act_undo.trigger()  # the area
    settle(w)
    assert set(rows_by_kind(w)) == {"height"} and len(w.controller.project.points) == n_points - 4
    w.act_undo.trigger()  # the height
    w.act_undo.trigger()  # the reference
    settle(w)
    assert w.table.model.rowCount() == 0 and not w.controller.project.references
    for _ in range(3):
        w.act_redo.trigger()
    settle(w)
    assert (
        set(rows_by_kind(w)) == {"height", "area"} and len(w.controller.project.points) == n_points
    )


def test_a_real_click_with_the_floor_key_adds_a_point_and_selecting_a_row_highlights(
    make_window, sample, qtbot
):
    w = open_window(make_window, sample)
    n = len(w.controller.project.points)
    w.canvas.setFocus()
    qtbot.keyClick(w.canvas, Qt.Key_F)  # the floor-point tool (no longer "fit")
    assert w.measure_tools.tool == "floor"
    xy = (1500.0, 1800.0)
    pos = w.canvas.mapFromScene(QPointF(*xy))
    qtbot.mouseClick(w.canvas.viewport(), Qt.LeftButton, pos=pos)
    assert len(w.controller.project.points) == n + 1
    new = list(w.controller.project.points)[-1]
    assert np.hypot(*np.subtract(w.controller.project.points[new].xy, xy)) < 3.0
    title = w.constraint_editor.title.text()  # the editor names the point and its constraint
    assert title == "no point selected" or title.startswith(f"point {new} (F)")
    qtbot.keyClick(w.canvas, Qt.Key_Escape)
    assert w.measure_tools.tool == "select"
    w.table.select_measurement(w.controller.project.measurements[0].id)
    assert w.measure_tools.highlighted == {w.controller.project.measurements[0].id}


def test_save_and_reload_keeps_measurements_and_outlier_lines(make_window, sample, tmp_path):
    w = open_window(make_window, sample)
    n_x = len(w.controller.project.vanishing_lines["X"])
    seg = tuple(w.controller.project.vanishing_lines["X"][2])
    w.mark_outliers([("X", 2)])
    settle(w)
    assert w.shown_outliers() == [seg]
    assert [tuple(x) for x in np.asarray(w.inspector.model.lines[OUTLIER]).tolist()] == [seg]
    measurements = [(m.id, m.kind, m.points) for m in w.controller.project.measurements]
    out = tmp_path / "saved.project.json"
    assert w.save_to(out)
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["outlier_lines"] == [list(seg)]
    values = {m.id: m.value for m in w.controller.solution.measurements}

    w2 = open_window(make_window, out)
    assert w2.shown_outliers() == [seg]
    assert len(w2.controller.project.vanishing_lines["X"]) == n_x - 1
    assert [(m.id, m.kind, m.points) for m in w2.controller.project.measurements] == measurements
    assert {r.id: r.value for r in w2.table.model.rows} == pytest.approx(values)
    # an outlier given a direction again leaves the outliers; undo brings it back
    ref = (OUTLIER, 0)
    w2.reassign([ref], "X")
    assert w2.shown_outliers() == [] and seg in w2.controller.project.vanishing_lines["X"]
    w2.act_undo.trigger()
    assert w2.shown_outliers() == [seg]
    # deleting an outlier is an undoable edit too
    w2.delete_lines([ref])
    assert w2.controller.project.outlier_lines == []
    w2.act_undo.trigger()
    assert w2.controller.project.outlier_lines == [seg]


@pytest.mark.slow
@pytest.mark.parametrize(
    "label_start,suffix",
    [
        ("VRML 2.0, textured", ".wrl"),
        ("glTF binary", ".glb"),
        ("Measurements as CSV", ".csv"),
        ("PLY", ".ply"),
    ],
)
def test_export_from_the_file_menu_writes_the_files(
    make_window, sample, tmp_path, label_start, suffix
):
    w = open_window(make_window, sample)
    asked = []
    out = tmp_path / f"scene{suffix}"
    w.prompts.set(
        save_path=lambda caption, suggestion, filt: (asked.append(suggestion), str(out))[1]
    )
    action = next(a for a in w.export_menu.actions() if a.text().startswith(label_start))
    assert action.isEnabled()
    action.trigger()
    wait_job(w)
    assert w.errors == [] and out.exists() and out.stat().st_size > 100
    assert "Exported" in w.statusBar().currentMessage()
    assert Path(asked[0]).name.startswith("room")
    if suffix == ".csv":
        text = out.read_text(encoding="utf-8")
        assert all(m.id in text for m in w.controller.project.measurements)
    if suffix == ".glb":
        import trimesh

        scene = trimesh.load(out)
        assert len(scene.geometry) >= 1 and scene.camera is not None


@pytest.mark.slow
def test_unticked_faces_are_left_out_of_the_export(make_window, sample, tmp_path, qtbot):
    import trimesh

    from sv3dvision.io.project import load_project

    w = open_window(make_window, sample)
    _faces_settled(w, qtbot)
    ids = [f.id for f in w.faces_panel.faces]
    assert "floor" in ids and any(f.points for f in w.faces_panel.faces)  # a polygon of points too
    poly = next(f.id for f in w.faces_panel.faces if f.points)
    counts = {}
    for name, untick in (("all", []), ("no_floor", ["floor"]), ("no_polygon", [poly])):
        for fid in ids:
            w.faces_panel.set_ticked(fid, fid not in untick)
        _faces_settled(w, qtbot)  # the project records the ticks, solves again; the panel follows
        assert sorted(f.id for f in w.faces_panel.confirmed()) == sorted(
            i for i in ids if i not in untick
        )
        out = tmp_path / f"{name}.glb"
        assert w.export_to(out, "glb", "textured")
        wait_job(w)
        counts[name] = list(trimesh.load(out).geometry)
    assert any("floor" in n for n in counts["all"])
    assert not any("floor" in n for n in counts["no_floor"])
    # unticking a polygon of points keeps the floor and the walls (they are recorded too)
    assert any("floor" in n for n in counts["no_polygon"]) and not any(
        poly in n for n in counts["no_polygon"]
    )
    assert sum("wall" in n for n in counts["no_polygon"]) == sum("wall" in n for n in counts["all"])
    # the choice is the project's: saved with it, and undoable
    saved = tmp_path / "faces.project.json"
    assert w.save_to(saved)
    rec = load_project(saved).project.faces
    assert {f.id for f in rec} == {i for i in ids if i != poly} and any(f.proposal for f in rec)
    # undo reverts the loop's last tick: it re-ticks the polygon or unticks the floor,
    # whichever of the two comes last in the panel
    w.controller.undo()
    _faces_settled(w, qtbot)
    last = [i for i in ids if i in ("floor", poly)][-1]
    assert (last in {f.id for f in w.faces_panel.confirmed()}) == (last == poly)


def test_report_from_the_file_menu_writes_a_pdf_with_the_case_fields(make_window, sample, tmp_path):
    w = open_window(make_window, sample)
    out = tmp_path / "case.report.pdf"
    w.prompts.set(
        report_fields=("2024-0173", "Height in photo 12", "A. Examiner"), save_path=str(out)
    )
    w.act_report.trigger()
    wait_job(w)
    assert w.errors == [] and out.read_bytes()[:5] == b"%PDF-"
    import shutil
    import subprocess

    if shutil.which("pdftotext"):
        text = subprocess.run(["pdftotext", str(out), "-"], capture_output=True, text=True).stdout
        assert (
            "2024-0173" in text
            and "A. Examiner" in text
            and w.image_file.sha256[:16] in text.replace("\n", "")
        )


def test_export_failures_are_one_message(make_window, blank_sample, tmp_path):
    w = open_window(make_window, blank_sample)  # no reference: no camera position, no scale
    assert not w.export_to(tmp_path / "x.glb", "glb", "textured")
    assert len(w.errors) == 1 and "reference distance" in w.errors[0]
    assert not (tmp_path / "x.glb").exists()
    # never over the photo
    photo = Path(w.controller.project.image.path)
    before = photo.read_bytes()
    assert not w.export_to(photo, "csv")
    assert "photo" in w.errors[-1] and photo.read_bytes() == before
    # a folder that does not exist
    assert not w.report_to(tmp_path / "missing" / "r.pdf")
    assert "does not exist" in w.errors[-1]


def test_tool_shortcuts_do_not_clash_with_the_windows(make_window, sample):
    w = open_window(make_window, sample)
    seen = {}
    actions = list(w.actions()) + list(w.measure_tools.actions.actions())
    for a in actions:
        for key in a.shortcuts():
            text = key.toString(QKeySequence.PortableText)
            assert text not in seen or seen[text] is a, (
                f"{text}: {seen.get(text).text()} and {a.text()}"
            )
            seen[text] = a
    for key in (
        "F",
        "H",
        "V",
        "W",
        "T",
        "D",
        "A",
        "G",
        "R",
        "P",
        "Shift+X",
        "Shift+Y",
        "Shift+Z",
        "Esc",
    ):
        assert key in seen, key


def test_new_docks_are_in_the_view_menu_and_the_saved_layout(make_window, sample, settings):
    w = open_window(make_window, sample)
    view_menu = next(m.menu() for m in w.menuBar().actions() if m.text() == "&View")
    titles = [a.text() for a in view_menu.actions()]
    for title in ("Measurements", "3-D view", "Point constraint"):
        assert title in titles
    assert w.docks["measurements"].widget() is w.table
    assert w.docks["constraint"].widget() is w.constraint_editor
    # offscreen: no QtInteractor, a label that says why
    assert w.view3d is None
    assert "offscreen" in w.view3d_holder.findChildren(type(w.hint))[0].text()
    w.docks["measurements"].hide()
    w.prompts.set(unsaved_changes="discard")
    w.close()
    w2 = make_window()
    assert w2.docks["measurements"].isHidden()
    w2.open_path(sample)
    settle(w2)
    assert w2.docks["measurements"].isHidden() and w2.measure_toolbar is not None


def _faces_settled(w, qtbot) -> None:
    """Wait for the solve, then for the faces panel, which follows an accepted solve on a
    150 ms timer (started before the solver reports idle)."""
    settle(w)
    qtbot.waitUntil(lambda: not w._scene_timer.isActive(), timeout=10000)
    settle(w)


@pytest.mark.slow
def test_a_ticked_face_is_recorded_in_the_project_and_survives_save_and_reload(
    make_window, sample, tmp_path, qtbot
):
    w = open_window(make_window, sample)
    _faces_settled(w, qtbot)
    assert w.controller.project.faces == []
    polygons = [f.id for f in w.faces_panel.faces if f.points]
    assert len(polygons) >= 2, polygons  # the sample's area measurements are proposed
    everything = [f.id for f in w.faces_panel.faces]
    assert "floor" in everything
    dropped = polygons[0]
    kept = [i for i in everything if i != dropped]
    w.faces_panel.set_ticked(dropped, False)  # the user's choice: recorded, undoable
    _faces_settled(w, qtbot)
    assert [f.id for f in w.controller.project.faces] == kept  # the floor and walls too
    assert sorted(f.id for f in w.faces_panel.confirmed()) == sorted(kept)
    assert w.isWindowModified()
    w.faces_panel.set_ticked(dropped, True)
    _faces_settled(w, qtbot)
    assert sorted(f.id for f in w.controller.project.faces) == sorted(everything)
    w.act_undo.trigger()
    _faces_settled(w, qtbot)
    assert [f.id for f in w.controller.project.faces] == kept

    out = tmp_path / "faces.project.json"
    assert w.save_to(out)
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert [f["id"] for f in doc["faces"]] == kept
    assert {"id": "floor", "proposal": True} in doc["faces"]  # an outline kept by its id
    w2 = open_window(make_window, out)
    _faces_settled(w2, qtbot)
    assert [f.id for f in w2.controller.project.faces] == kept
    assert sorted(f.id for f in w2.faces_panel.confirmed()) == sorted(kept)  # ticked as saved
    floor = next(
        w2.faces_panel.list.item(i)
        for i in range(w2.faces_panel.list.count())
        if w2.faces_panel.list.item(i).data(Qt.UserRole) == "floor"
    )
    assert floor.checkState() == Qt.Checked and floor.flags() & Qt.ItemIsUserCheckable
    # the window's export writes exactly the recorded faces, as the command line does
    import trimesh

    glb = tmp_path / "recorded.glb"
    assert w2.export_to(glb, "glb", "textured")
    wait_job(w2)
    names = [n for n, g in trimesh.load(glb).geometry.items() if isinstance(g, trimesh.Trimesh)]
    assert all(any(k in n for n in names) for k in kept), names
    assert len(names) == len(kept) and not any(dropped in n for n in names)


def _click_points(w, qtbot, names) -> None:
    for name in names:
        pos = w.canvas.mapFromScene(QPointF(*w.controller.project.points[name].xy))
        qtbot.mouseClick(w.canvas.viewport(), Qt.LeftButton, pos=pos)


DOOR = ["door_open_BL", "door_open_BR", "door_open_TR", "door_open_TL"]


@pytest.mark.slow
def test_the_face_tool_records_a_polygon_of_points_with_the_proposals_undoably(
    make_window, sample, tmp_path, qtbot
):
    import trimesh

    w = open_window(make_window, sample)
    _faces_settled(w, qtbot)
    assert w.controller.project.faces == []
    before = sorted(f.id for f in w.faces_panel.confirmed())  # the proposals, exported now
    assert "floor" in before
    asked = []
    w.prompts.set(
        face_name=lambda default, taken: (asked.append((default, set(taken))), default)[1]
    )
    w.canvas.setFocus()
    qtbot.keyClick(w.canvas, Qt.Key_P)
    assert w.measure_tools.tool == "face"
    n_points = len(w.controller.project.points)
    # a click off every point adds nothing (a face's corners are existing points)
    qtbot.mouseClick(
        w.canvas.viewport(), Qt.LeftButton, pos=w.canvas.mapFromScene(QPointF(40.0, 40.0))
    )
    assert (
        w.measure_tools.pending.picks == []
        and "points of the project" in w.statusBar().currentMessage()
    )
    _click_points(w, qtbot, DOOR + DOOR[:1])  # back on the first corner closes it
    assert len(w.controller.project.points) == n_points
    assert asked and asked[0][0] == "face_1" and "floor" in asked[0][1]
    faces = {f.id: f for f in w.controller.project.faces}
    assert faces["face_1"].points == tuple(DOOR) and not faces["face_1"].proposal
    # the faces exported until now are recorded with it: none disappears
    assert sorted(faces) == sorted(before + ["face_1"])
    assert "face_1 recorded" in w.statusBar().currentMessage()
    _faces_settled(w, qtbot)
    item = next(
        w.faces_panel.list.item(i)
        for i in range(w.faces_panel.list.count())
        if w.faces_panel.list.item(i).data(Qt.UserRole) == "face_1"
    )
    assert item.checkState() == Qt.Checked and "recorded" in item.text()
    # the 3-D view draws the ticked faces (View3D.faces): the new one is among them
    from sv3dvision.ui import scene3d

    items = scene3d.build_scene(
        w.controller.project, w.controller.solution, None, "shaded", faces=w.faces_panel.confirmed()
    )
    assert "face:face_1" in [n for n, _, _ in items]
    out = tmp_path / "with_face.glb"
    assert w.export_to(out, "glb", "textured")
    wait_job(w)
    names = list(trimesh.load(out).geometry)
    assert any("face_1" in n for n in names) and any("floor" in n for n in names), names
    # one undo step: back to no recorded face, the proposals exported again
    w.act_undo.trigger()
    _faces_settled(w, qtbot)
    assert w.controller.project.faces == []
    assert sorted(f.id for f in w.faces_panel.confirmed()) == before


def test_a_face_off_one_plane_is_recorded_with_a_warning_and_closes_with_enter(
    make_window, sample, qtbot
):
    w = open_window(make_window, sample)
    _faces_settled(w, qtbot)
    w.prompts.set(face_name="slanted")
    w.measure_tools.set_tool("face")
    w.canvas.setFocus()
    _click_points(w, qtbot, ["rug_0", "rug_1", "person_head"])
    assert w.controller.project.faces == []  # not closed yet
    _click_points(w, qtbot, ["table_top_1"])
    qtbot.keyClick(w.canvas, Qt.Key_Return)
    faces = {f.id: f for f in w.controller.project.faces}
    assert faces["slanted"].points == ("rug_0", "rug_1", "person_head", "table_top_1")
    assert "not on one plane" in w.statusBar().currentMessage()
    # a second face is added to the recorded ones; a double-click closes it; names are unique
    w.prompts.set(face_name=lambda default, taken: default)
    _click_points(w, qtbot, ["cabinet_front_BL", "cabinet_front_BR"])
    pos = w.canvas.mapFromScene(QPointF(*w.controller.project.points["cabinet_front_TR"].xy))
    qtbot.mouseDClick(w.canvas.viewport(), Qt.LeftButton, pos=pos)
    new = [f for f in w.controller.project.faces if f.id not in faces]
    assert [f.points for f in new] == [("cabinet_front_BL", "cabinet_front_BR", "cabinet_front_TR")]
    assert "not on one plane" not in w.statusBar().currentMessage()
    w.act_undo.trigger()
    assert sorted(f.id for f in w.controller.project.faces) == sorted(faces)
