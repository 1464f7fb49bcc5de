"""The window driven through its real widgets (pytest-qt, offscreen)."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtWidgets import QLabel

from sv3dvision.core import AXES
from sv3dvision.ui.canvas import OUTLIER

from .conftest import settle


def _counts(window):
    m = window.inspector.model
    return {g: len(m.lines[g]) for g in (*AXES, OUTLIER)}


def _all_text(widget) -> str:
    return "\n".join(label.text() for label in widget.findChildren(QLabel))


def open_sample(make_window, sample):
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    return w


def test_open_sample_shows_lines_vps_and_camera(make_window, sample):
    w = open_sample(make_window, sample)
    assert _counts(w) == {"X": 6, "Y": 6, "Z": 6, OUTLIER: 0}
    assert {a: len(w.canvas.layers[a].segments) for a in AXES} == {"X": 6, "Y": 6, "Z": 6}
    sol = w.controller.solution
    assert sol is not None and sol.ok and sol.camera is not None
    assert set(w.canvas.annotations.vps) == set(AXES)
    assert w.canvas.annotations.horizon_px is not None
    band = w.canvas.annotations.horizon_band_px  # the 95 % band: one line above, one below
    assert len(band) == 2 and np.all(band[0][:, 1] < band[1][:, 1])
    # the panel shows the solved focal length with its σ, and never "nan"
    # (by the one formatter: σ to two significant digits, the value at the same decimal)
    from sv3dvision.app.presentation import with_sigma

    f_sigma = float(np.sqrt(sol.camera.cov_intrinsics[0, 0]))
    assert w.camera_panel.focal.text() == with_sigma(sol.camera.f, f_sigma, "px")
    assert " ± " in w.camera_panel.focal.text()
    he = sol.camera.horizon_edges  # and the horizon's heights at both edges, with σ
    assert w.camera_panel.horizon.text() == (
        f"left {with_sigma(he.v[0], he.sigma[0])}, right {with_sigma(he.v[1], he.sigma[1])} px"
    )
    text = _all_text(w).lower()
    assert "nan" not in text and "inf " not in text
    assert "room.jpg" in w.evidence.fields["file"].text()
    assert w.image_file.sha256[:32] in w.evidence.fields["sha256"].text()
    assert not w.isWindowModified() and "room.project.json" in w.windowTitle()
    # residuals reach the inspector, one per line
    assert w.inspector.model.residuals["X"] is not None
    assert len(w.inspector.model.residuals["X"]) == 6


def _view_pos(canvas, u, v) -> QPoint:
    return canvas.mapFromScene(QPointF(u, v))


def test_draw_a_new_line_then_undo_redo(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    w.act_draw.setChecked(True)
    w.inspector.draw_axis.setCurrentText("Z")
    vp = w.canvas.viewport()
    a, b = _view_pos(w.canvas, 300, 300), _view_pos(w.canvas, 310, 700)
    qtbot.mousePress(vp, Qt.LeftButton, pos=a)
    qtbot.mouseMove(vp, pos=b)
    qtbot.mouseRelease(vp, Qt.LeftButton, pos=b)
    assert _counts(w)["Z"] == 7
    new = np.array(w.controller.project.vanishing_lines["Z"][-1])
    expected = np.r_[w.canvas.mapToScene(a).toTuple(), w.canvas.mapToScene(b).toTuple()]
    np.testing.assert_allclose(new, expected)
    assert w.canvas.selected == [("Z", 6)]
    assert w.isWindowModified()
    settle(w)
    assert len(w.controller.solution.vanishing_points["Z"].residuals_px) == 7
    w.act_undo.trigger()
    assert _counts(w)["Z"] == 6 and not w.isWindowModified()
    w.act_redo.trigger()
    assert _counts(w)["Z"] == 7


def test_reassign_a_line_through_the_inspector(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    seg = w.controller.project.vanishing_lines["X"][0]
    w.select([("X", 0)])
    assert w.inspector.selected_refs() == [("X", 0)]
    qtbot.mouseClick(w.inspector.reassign_buttons["Y"], Qt.LeftButton)
    lines = w.controller.project.vanishing_lines
    assert len(lines["X"]) == 5 and len(lines["Y"]) == 7 and lines["Y"][-1] == seg
    assert w.canvas.selected == [("Y", 6)]
    settle(w)
    # an X line among the Y lines: the solve says so, in words
    assert any(p.where == "Y" for p in w.controller.solution.problems)
    w.act_undo.trigger()
    assert w.controller.project.vanishing_lines["X"][0] == seg and _counts(w)["Y"] == 6


def test_canvas_click_selects_and_drag_moves_an_endpoint(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    w.canvas.zoom_1to1()
    u1, v1, u2, v2 = w.controller.project.vanishing_lines["X"][3]
    mid = _view_pos(w.canvas, (u1 + u2) / 2, (v1 + v2) / 2)
    w.canvas.centerOn(QPointF(u1, v1))
    mid = _view_pos(w.canvas, 0.9 * u1 + 0.1 * u2, 0.9 * v1 + 0.1 * v2)
    vp = w.canvas.viewport()
    qtbot.mouseClick(vp, Qt.LeftButton, pos=mid)
    assert w.canvas.selected == [("X", 3)]
    assert w.inspector.selected_refs() == [("X", 3)]
    start = _view_pos(w.canvas, u1, v1)
    end = start + QPoint(15, -9)
    qtbot.mousePress(vp, Qt.LeftButton, pos=start)
    qtbot.mouseMove(vp, pos=start + QPoint(5, -3))
    qtbot.mouseMove(vp, pos=end)
    qtbot.mouseRelease(vp, Qt.LeftButton, pos=end)
    moved = w.controller.project.vanishing_lines["X"][3]
    target = w.canvas.mapToScene(end)
    np.testing.assert_allclose(moved, (target.x(), target.y(), u2, v2))
    w.act_undo.trigger()  # the whole drag is one step
    assert w.controller.project.vanishing_lines["X"][3] == (u1, v1, u2, v2)
    assert not w.controller.stack.can_undo()


def test_mark_outlier_keeps_it_visible_and_undo_restores(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    seg = w.controller.project.vanishing_lines["Z"][2]
    w.select([("Z", 2)])
    qtbot.mouseClick(w.inspector.outlier_button, Qt.LeftButton)
    assert _counts(w)["Z"] == 5 and _counts(w)[OUTLIER] == 1
    assert tuple(w.canvas.segment(OUTLIER, 0)) == seg
    # back into a direction from the outlier group
    w.select([(OUTLIER, 0)])
    qtbot.mouseClick(w.inspector.reassign_buttons["Z"], Qt.LeftButton)
    assert _counts(w)["Z"] == 6 and _counts(w)[OUTLIER] == 0
    w.act_undo.trigger()
    assert _counts(w)["Z"] == 5 and _counts(w)[OUTLIER] == 1
    w.act_undo.trigger()
    assert _counts(w)["Z"] == 6 and _counts(w)[OUTLIER] == 0
    w.select([("Z", 0)])
    qtbot.mouseClick(w.inspector.delete_button, Qt.LeftButton)
    assert _counts(w)["Z"] == 5 and _counts(w)[OUTLIER] == 0


def test_lock_the_focal_length(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    panel = w.camera_panel
    solved = w.controller.solution.camera.f
    qtbot.mouseClick(panel.lock_focal, Qt.LeftButton)
    assert w.controller.project.camera.focal_px == pytest.approx(solved, abs=0.01)
    panel.known_focal.setValue(1400.0)
    assert w.controller.project.camera.focal_px == 1400.0
    settle(w)
    assert w.controller.solution.camera.f == pytest.approx(1400.0)
    assert panel.focal.text() == "1400.0 px"  # given: exact, no "± 0"
    qtbot.mouseClick(panel.lock_focal, Qt.LeftButton)  # unlock: estimated again
    assert w.controller.project.camera.focal_px is None
    settle(w)
    assert w.controller.solution.camera.f == pytest.approx(solved)


def test_a_typed_k1_drops_the_sigma_of_an_estimate(make_window, sample):
    # an estimated k1 carries its σ (propagated); a value the user types is taken as exact
    from sv3dvision.model.commands import set_camera

    w = open_sample(make_window, sample)
    panel = w.camera_panel
    w.controller.apply(set_camera(k1=-0.031, k_sigma=(0.002, 0.0)))
    settle(w)
    assert "(estimated); k2 held at 0" in panel.k_sigma.text()  # σ k2 = 0: k2 not estimated
    w.controller.apply(set_camera(k1=-0.031, k2=0.004, k_sigma=(0.002, 0.001)))
    settle(w)
    assert "0.00200, 0.00100 (estimated)" in panel.k_sigma.text()
    panel.k1.setValue(-0.025)
    assert w.controller.project.camera.k1 == -0.025 and w.controller.project.camera.k_sigma is None
    settle(w)
    assert "entered: exact" in panel.k_sigma.text()
    w.controller.undo()  # one step back: the estimate and its σ again
    assert w.controller.project.camera.k_sigma == (0.002, 0.001)


def test_save_and_reload_gives_the_same_camera(make_window, sample, tmp_path):
    w = open_sample(make_window, sample)
    w.select([("X", 0)])
    w.reassign([("X", 0)], "Y")
    w.reassign([("Y", 6)], "X")  # the line is back, last in X
    w.camera_panel.mode.setCurrentIndex(w.camera_panel.mode.findData("3vp"))
    settle(w)
    cam = w.controller.solution.camera
    out = tmp_path / "saved.project.json"
    assert w.save_to(out)
    assert not w.isWindowModified() and "saved.project.json" in w.windowTitle()
    w2 = make_window()
    assert w2.open_path(out)
    settle(w2)
    cam2 = w2.controller.solution.camera
    assert w2.controller.project.camera.mode == "3vp"
    np.testing.assert_allclose([cam2.f, cam2.cx, cam2.cy], [cam.f, cam.cx, cam.cy], rtol=1e-9)
    np.testing.assert_allclose(cam2.R, cam.R, atol=1e-9)
    np.testing.assert_allclose(cam2.C, cam.C, atol=1e-9)
    assert str(out.resolve()) == w2.recent_files()[0]


def test_close_asks_before_discarding(make_window, sample):
    w = open_sample(make_window, sample)
    w.reassign([("X", 0)], "Z")
    asked = []
    w.prompts.set(unsaved_changes=lambda: asked.append(1) or "cancel")
    assert not w.close() and w.isVisible() and asked
    assert not w.open_path(sample)  # opening another file asks too
    w.prompts.set(unsaved_changes="discard")
    assert w.close()


def test_geometry_view_shows_the_construction(make_window, sample):
    w = open_sample(make_window, sample)
    w.act_geometry.setChecked(True)
    g = w.geometry_item
    assert g.isVisible() and set(g.vps) == set(AXES)
    cam = w.controller.solution.camera
    np.testing.assert_allclose(g.pp, [cam.cx, cam.cy])
    assert g.f == pytest.approx(cam.f)
    sphere = w.geometry_panel.sphere
    assert {a: len(n) for a, n in sphere.normals.items()} == {"X": 6, "Y": 6, "Z": 6}
    # the normals of a direction are orthogonal to it (they lie on its great circle)
    for i, a in enumerate(AXES):
        assert np.max(np.abs(sphere.normals[a] @ cam.R[:, i])) < 1e-3
    w.geometry_panel.steps.setCurrentIndex(3)
    assert g.step == 3


def test_problems_in_plain_words_and_no_nan(make_window, sample):
    w = open_sample(make_window, sample)
    from sv3dvision.model.line_edits import remove_lines

    w.apply(remove_lines([("X", i) for i in range(5)] + [("Y", i) for i in range(5)]))
    settle(w)
    sol = w.controller.solution
    assert not sol.ok and sol.camera is None
    items = [w.camera_panel.problems.item(i).text() for i in range(w.camera_panel.problems.count())]
    assert any("only one line" in t for t in items)
    assert "nan" not in _all_text(w).lower()
    assert w.camera_panel.focal.text() == "—"


def test_open_a_photo_extracts_lines_automatically(make_window, sample):
    w = make_window(auto_extract_on_open=True)
    assert w.open_path(sample.with_name("room.jpg"))
    settle(w)
    counts = _counts(w)
    assert all(counts[a] >= 5 for a in AXES), counts
    assert w.isWindowModified() and w.controller.solution.camera is not None
    assert w.auto_panel.spins["min_length_px"].value() > 0  # the automatic value is shown
    # the extraction's outliers stay visible, grey, in their own group
    auto = w.controller.project.vanishing_lines
    assert counts[OUTLIER] > 0 and len(w.canvas.layers[OUTLIER].segments) >= counts[OUTLIER]
    assert not set(map(tuple, w.canvas._lines[OUTLIER].tolist())) & {
        s for a in AXES for s in auto[a]
    }
    w.act_undo.trigger()
    assert all(_counts(w)[a] == 0 for a in AXES)


def test_cancel_auto_extract_changes_nothing(make_window, sample):
    w = open_sample(make_window, sample)
    before = {a: list(v) for a, v in w.controller.project.vanishing_lines.items()}
    w.run_auto_extract(w.auto_panel.params(), list(AXES))
    assert w.auto_panel.cancel_button.isEnabled()
    w.auto_panel.cancel_button.click()
    assert not w.extractor.running and "Cancelled" in w.auto_panel.status.text()
    for t in list(w.extractor._threads):
        t.wait()
    settle(w)
    assert w.controller.project.vanishing_lines == before


def test_many_segments_on_a_big_image(make_window, tmp_path):
    import cv2

    from sv3dvision.model.commands import set_lines

    rng = np.random.default_rng(1)
    img = (rng.random((2000, 3008, 3)) * 255).astype(np.uint8)
    path = tmp_path / "big.png"
    cv2.imwrite(str(path), img)
    w = make_window()
    assert w.open_path(path)
    segs = {a: [tuple(s) for s in rng.uniform(0, 2000, (700, 4))] for a in AXES}
    for a in AXES:
        w.apply(set_lines(a, segs[a]))
    assert (
        sum(len(w.canvas.layers[a].segments) + 0 for a in AXES)
        + len(w.canvas.layers[OUTLIER].segments)
        == 2100
    )
    u1, v1, u2, v2 = segs["Y"][10]
    hit = w.canvas.hit_line(QPointF((u1 + u2) / 2, (v1 + v2) / 2))
    assert hit is not None and hit[0] in AXES
    settle(w)


@pytest.mark.slow
def test_loupe_and_zoom(make_window, sample, qtbot):
    w = open_sample(make_window, sample)
    w.act_1to1.trigger()
    assert w.canvas.current_scale() == pytest.approx(1.0)
    w.act_loupe.setChecked(True)
    vp = w.canvas.viewport()
    qtbot.mouseMove(vp, pos=QPoint(200, 200))
    assert w.canvas.loupe.isVisible()
    w.canvas.loupe.repaint()
    w.act_fit.trigger()
    assert w.canvas.current_scale() < 1.0
    assert "u " in w.pos_label.text() and "floor X" in w.floor_label.text()


def test_drop_a_file_opens_it(make_window, sample):
    from PySide6.QtCore import QMimeData, QUrl
    from PySide6.QtGui import QDropEvent

    w = make_window()
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(sample))])
    event = QDropEvent(QPointF(10, 10), Qt.CopyAction, mime, Qt.LeftButton, Qt.NoModifier)
    w.dropEvent(event)
    settle(w)
    assert w.controller is not None and _counts(w)["X"] == 6
    assert w.recent_files()[0] == str(sample.resolve())
    assert w.settings.value("last_folder") == str(sample.resolve().parent)


def test_picking_a_row_highlights_the_line(make_window, sample):
    from PySide6.QtCore import QItemSelectionModel

    w = open_sample(make_window, sample)
    tree, model = w.inspector.tree, w.inspector.model
    tree.selectionModel().select(
        model.line_index("Y", 4), QItemSelectionModel.ClearAndSelect | QItemSelectionModel.Rows
    )
    assert w.canvas.selected == [("Y", 4)]
    np.testing.assert_allclose(
        w.canvas.selection_item.segments[0], w.controller.project.vanishing_lines["Y"][4]
    )
    assert w.canvas.selection_item.handles
