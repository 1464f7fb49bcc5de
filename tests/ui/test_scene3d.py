"""The 3-D scene builder (pure pyvista, rendered off screen: no X needed)."""
from __future__ import annotations

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

from sv3dvision.core.points import project_points  # noqa: E402
from sv3dvision.io.project import load_project  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402
from sv3dvision.resources import resource_path  # noqa: E402
from sv3dvision.ui import scene3d  # noqa: E402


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
    for name in ("axis_X", "axis_Y", "axis_Z", "floor_grid", "camera_frustum", "camera_image",
                 "points", "labels:measurements"):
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


@pytest.mark.parametrize("value, sigma, unit, text", [
    (1.86431, 0.02737, "m", "1.864 ± 0.027 m"), (108.78, 0.63, "deg", "108.8 ± 0.6 °"),
    (0.7531, None, "m^2", "0.753 m²"), (None, None, "m", "—")])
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
        assert np.all(xy >= 0.02 * np.array([W, H])) and np.all(xy <= 0.98 * np.array([W, H])), \
            (xy.min(axis=0), xy.max(axis=0))
        extent = (xy.max(axis=0) - xy.min(axis=0)) / np.array([W, H])
        assert extent.max() > 0.8, extent  # framed, not lost in the middle
    finally:
        plotter.close()
