"""The 3-D scene builder (pure pyvista, rendered off screen: no X needed)."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from sv3dvision.core.points import project_points
from sv3dvision.io.project import load_project
from sv3dvision.model.controller import Controller
from sv3dvision.resources import resource_path
from sv3dvision.ui import scene3d


@pytest.fixture(scope="module")
def solved():
    loaded = load_project(resource_path("samples", "room.project.json"))
    controller = Controller(loaded.project)
    rgb = np.ascontiguousarray(loaded.image.bgr()[..., ::-1])
    return controller.project, controller.solution, rgb


def _items(items):
    return {name: (data, kwargs) for name, data, kwargs in items}


def test_textured_scene_has_axes_grid_frustum_photo_points_and_labels(solved):
    project, solution, rgb = solved
    items = _items(scene3d.build_scene(project, solution, rgb, "textured"))
    for name in (
        "axis_X",
        "axis_Y",
        "axis_Z",
        "floor_grid",
        "camera_frustum",
        "camera_image",
        "points",
        "labels:measurements",
    ):
        assert name in items, name
    photo, kw = items["camera_image"]
    assert isinstance(kw["texture"], pv.Texture)
    assert photo.active_texture_coordinates.shape == (4, 2)
    cloud, _ = items["points"]
    assert cloud.n_points == sum(p.xyz is not None for p in solution.points.values())
    labels = items["labels:measurements"][1]["labels"]
    person = next(m for m in solution.measurements if m.id == "person_height")
    assert any(t.startswith("person_height: ") and f"{person.value:.3f}" in t for t in labels)


def test_frustum_apex_is_the_camera_centre_and_its_corners_are_the_photo_corners(solved):
    project, solution, rgb = solved
    cam = solution.camera
    frustum = _items(scene3d.build_scene(project, solution, rgb))["camera_frustum"][0]
    assert np.min(np.linalg.norm(frustum.points - cam.C, axis=1)) < 1e-12
    corners = scene3d.frustum_corners(solution, 0.7)
    uv = project_points(corners, cam.K, cam.R, cam.C)
    W, H = solution.width, solution.height
    expected = [[-0.5, -0.5], [W - 0.5, -0.5], [W - 0.5, H - 0.5], [-0.5, H - 0.5]]
    np.testing.assert_allclose(uv, expected, atol=1e-6)
    depth = (cam.R @ (corners - cam.C).T)[2]
    np.testing.assert_allclose(depth, 0.7)


def test_wireframe_mode_has_no_texture_and_no_filled_polygons(solved):
    project, solution, rgb = solved
    items = scene3d.build_scene(project, solution, rgb, "wireframe", faces="propose")
    for name, data, kwargs in items:
        assert "texture" not in kwargs, name
        if name.startswith(("measurement:", "face:", "camera")):
            assert data.GetNumberOfPolys() == 0, name


def test_highlighted_measurement_is_drawn_in_the_highlight_colour(solved):
    project, solution, rgb = solved
    items = _items(scene3d.build_scene(project, solution, None, "shaded", highlight=["rug_length"]))
    assert items["measurement:rug_length"][1]["color"] == scene3d.HIGHLIGHT_COLOR
    assert items["measurement:door_height"][1]["color"] == scene3d.MEASURE_COLOR
    assert items["labels:highlight"][1]["labels"][0].startswith("rug_length:")


def test_proposed_faces_are_textured_from_the_photo(solved):
    project, solution, rgb = solved
    items = _items(scene3d.build_scene(project, solution, rgb, "textured", faces="propose"))
    faces = [n for n in items if n.startswith("face:")]
    assert "face:floor" in faces
    assert all("texture" in items[n][1] for n in faces)


def test_without_scale_only_the_axes_are_shown(solved):
    project, solution, rgb = solved
    unscaled = project.copy()
    unscaled.references = []
    sol = Controller(unscaled).solution
    names = [n for n, _, _ in scene3d.build_scene(unscaled, sol, rgb)]
    assert set(names) == {"axis_X", "axis_Y", "axis_Z", "labels:axes"}


def test_bad_mode_is_refused(solved):
    project, solution, _ = solved
    with pytest.raises(ValueError, match="mode"):
        scene3d.build_scene(project, solution, None, "hologram")


def test_view_from_the_camera_renders_every_point_where_the_photo_shows_it(solved):
    """Off-screen render at half the photo's size: each 3-D point lands on its undistorted
    pixel (halved), so the 3-D view from the camera overlays the photo exactly."""
    project, solution, rgb = solved
    W, H = solution.width // 2, solution.height // 2
    plotter = pv.Plotter(off_screen=True, window_size=(W, H))
    try:
        scene3d.show_scene(plotter, scene3d.build_scene(project, solution, rgb, "textured"))
        scene3d.view_from_camera(plotter, solution)
        image = plotter.screenshot(return_img=True)
        assert image.shape[:2] == (H, W) and image.std() > 10  # something was drawn
        ren = plotter.renderer
        for pid, p in solution.points.items():
            ren.SetWorldPoint(*p.xyz, 1.0)
            ren.WorldToDisplay()
            x, y, _ = ren.GetDisplayPoint()
            u, v = p.undistorted_xy
            # display y is up from the bottom; pixel centres at (i + 0.5) in display units
            assert abs(x - (u + 0.5) / 2) < 0.75 and abs((H - y) - (v + 0.5) / 2) < 0.75, pid
    finally:
        plotter.close()


def test_views_along_the_axes_use_parallel_projection(solved):
    project, solution, _ = solved
    plotter = pv.Plotter(off_screen=True, window_size=(400, 300))
    try:
        scene3d.show_scene(plotter, scene3d.build_scene(project, solution, None, "wireframe"))
        scene3d.view_along_axis(plotter, "Z", solution)
        assert plotter.camera.parallel_projection
        d = np.subtract(plotter.camera.focal_point, plotter.camera.position)
        assert abs(d[2]) / np.linalg.norm(d) > 0.999 and d[2] < 0  # looking down
        scene3d.view_overview(plotter, solution)
        assert not plotter.camera.parallel_projection
    finally:
        plotter.close()


@pytest.mark.parametrize(
    "value, sigma, unit, text",
    [
        (1.86431, 0.02737, "m", "1.864 ± 0.027 m"),
        (108.78, 0.63, "deg", "108.78 ± 0.63°"),
        (0.7531, None, "m^2", "0.753 m²"),
        (None, None, "m", "—"),
    ],
)
def test_format_value(value, sigma, unit, text):
    assert scene3d.format_value(value, sigma, unit) == text


@pytest.mark.parametrize("size", [(900, 220), (300, 600), (640, 480)])
def test_overview_shows_the_whole_scene_in_any_window_shape(solved, size):
    """The 3-D dock is short and wide at start: the overview must still show every point,
    face and the camera frustum, with a margin, and fill the window along one side."""
    project, solution, rgb = solved
    W, H = size
    plotter = pv.Plotter(off_screen=True, window_size=(W, H))
    try:
        items = scene3d.build_scene(project, solution, rgb, "textured", faces="propose")
        assert any(n.startswith("face:") for n, _, _ in items)
        scene3d.show_scene(plotter, items)
        points = scene3d.scene_points(items)
        assert len(points) > len(solution.points)
        scene3d.view_overview(plotter, solution, points)
        ren = plotter.renderer
        xy = []
        for X in points:
            ren.SetWorldPoint(*X, 1.0)
            ren.WorldToDisplay()
            x, y, z = ren.GetDisplayPoint()
            assert 0.0 < z < 1.0  # in front of the viewpoint, inside the clipping range
            xy.append((x, y))
        xy = np.array(xy)
        assert np.all(xy >= 0.02 * np.array([W, H])) and np.all(xy <= 0.98 * np.array([W, H])), (
            xy.min(axis=0),
            xy.max(axis=0),
        )
        extent = (xy.max(axis=0) - xy.min(axis=0)) / np.array([W, H])
        assert extent.max() > 0.8, extent  # framed, not lost in the middle
    finally:
        plotter.close()


def _overlaps(a, b):
    """Area (px²) shared by rectangles ``a`` (N, 4) and ``b`` (M, 4), (N, M)."""
    w = np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0])
    h = np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1])
    return np.clip(w, 0, None) * np.clip(h, 0, None)


def test_callouts_are_columns_beside_the_model_in_a_wide_window():
    model = (200.0, 20.0, 400.0, 180.0)
    anchors = np.array([[220, 50], [380, 60], [390, 70], [230, 150], [300, 100], [385, 160]])
    sizes = np.full((6, 2), (120.0, 30.0))
    boxes = scene3d.callout_boxes(anchors, sizes, (0, 0, 600, 200), model)
    assert np.allclose(boxes[:, 2:] - boxes[:, :2], sizes)
    assert not _overlaps(boxes, np.array([model])).any()  # nothing over the model
    over = _overlaps(boxes, boxes)
    np.fill_diagonal(over, 0)
    assert not over.any()
    assert np.all(boxes[:, :2] >= 0) and np.all(boxes[:, 2] <= 600) and np.all(boxes[:, 3] <= 200)
    left = boxes[:, 2] <= model[0]
    assert list(left) == [True, False, False, True, False, False]  # each on its anchor's side
    for side in (left, ~left):  # the vertical order of the anchors is kept: leaders do not cross
        assert np.all(np.diff(boxes[side][np.argsort(anchors[side, 1]), 1]) > 0)
    end = scene3d.leader_end(anchors[1], boxes[1])
    assert end[0] == boxes[1, 0] and boxes[1, 1] <= end[1] <= boxes[1, 3]


def test_callouts_move_to_the_other_column_when_one_is_full():
    model = (200.0, 0.0, 400.0, 200.0)
    anchors = np.array([[390, 20 + 30 * k] for k in range(6)], float)  # all on the right
    anchors[2, 0] = 310  # the one nearest the middle moves first
    boxes = scene3d.callout_boxes(anchors, np.full((6, 2), (120.0, 40.0)), (0, 0, 600, 200), model)
    left = boxes[:, 2] <= model[0]
    assert left.sum() == 2 and left[2]
    assert np.all(boxes[:, 3] <= 200) and not _overlaps(boxes, np.array([model])).any()


def test_callouts_are_stacked_above_and_below_the_model_in_a_tall_window():
    model = (10.0, 200.0, 310.0, 400.0)
    anchors = np.array([[50, 220], [250, 230], [100, 390], [200, 380]], float)
    boxes = scene3d.callout_boxes(anchors, np.full((4, 2), (140.0, 30.0)), (0, 0, 320, 600), model)
    assert not _overlaps(boxes, np.array([model])).any()
    assert np.all(boxes[:2, 3] <= model[1]) and np.all(boxes[2:, 1] >= model[3])
    over = _overlaps(boxes, boxes)
    np.fill_diagonal(over, 0)
    assert not over.any()


@pytest.mark.parametrize(
    "size, fill", [((567, 200), 0.85), ((900, 220), 0.85), ((1000, 700), 0.65), ((320, 600), 0.85)]
)
def test_overview_fills_the_view_with_the_model_and_keeps_its_values_off_it(solved, size, fill):
    """The dock at the default window size (567 x 200 px of view) and resized: the model
    (points, measurements, faces) spans most of the view along one side (framing the camera
    and the floor grid too left it at 0.6 of the short wide dock), and every value label is
    inside the view, beside the model's outline on screen, none over another."""
    project, solution, rgb = solved
    W, H = size
    plotter = pv.Plotter(off_screen=True, window_size=size)
    try:
        items = scene3d.build_scene(project, solution, rgb, "textured", faces="propose")
        actors = scene3d.show_scene(plotter, items)
        model = scene3d.model_points(items)
        scene3d.view_overview(plotter, solution, model)
        plotter.screenshot(return_img=True)  # the labels are laid out before each render
        xy, front = scene3d.to_display(plotter.renderer, model)
        assert front.all()
        assert np.all(xy >= 0) and np.all(xy <= [W, H])
        extent = np.ptp(xy, axis=0) / np.array([W, H])
        assert extent.max() > fill, extent
        boxes = actors["labels:measurements"].boxes
        assert len(boxes) == len(project.measurements) + len(project.references)  # callouts
        # the model's outline on screen, y down as the label boxes
        outline = np.array(
            [[xy[:, 0].min(), H - xy[:, 1].max(), xy[:, 0].max(), H - xy[:, 1].min()]]
        )
        assert not _overlaps(boxes, outline).any()
        over = _overlaps(boxes, boxes)
        np.fill_diagonal(over, 0)
        assert not over.any()
        assert np.all(boxes[:, :2] >= 0) and np.all(boxes[:, 2] <= W) and np.all(boxes[:, 3] <= H)
    finally:
        plotter.close()
