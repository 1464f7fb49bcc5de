"""Faces and rectification against a synthetic textured plane with known truth."""

from __future__ import annotations

import numpy as np
import pytest

from sv3dvision.core.faces import (
    Face,
    apply_homography,
    face_polygon,
    plane_frame,
    plane_homography,
    propose_faces,
    rectify_face,
    triangulate_polygon,
    visible_polygon,
)
from sv3dvision.core.frames import distort_pixels, intrinsic_matrix, undistort_pixels
from sv3dvision.core.points import project_points
from sv3dvision.core.problems import GeometryError
from sv3dvision.core.scene import PointSpec

W, H = 960, 640
K = intrinsic_matrix(700.0, 479.5, 319.5)
K1, K2 = -0.08, 0.01


def look_at(C, target):
    """World-to-camera R (OpenCV) of a level-ish camera at C looking at target."""
    z = target - C
    z = z / np.linalg.norm(z)
    x = np.cross(z, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.vstack([x, y, z])


C = np.array([0.6, -0.8, 1.3])
R = look_at(C, np.array([0.6, 0.6, 0.0]))
PPM = 200.0  # texture resolution of the tests, below the photo's (~300-500 px/m on the board)
SQUARE = 0.1  # checker square, metres
BOARD = np.array([[0, 0, 0], [1.2, 0, 0], [1.2, 1.2, 0], [0, 1.2, 0]], float)  # on the floor


def render_checkerboard():
    """Photo of a 12x12 checkerboard of 0.1 m squares on the floor, taken through the
    distorting lens: each photo pixel is traced back (undistort, ray, floor) at 3x3
    sub-pixel samples and averaged (an anti-aliased, exact rendering)."""
    v, u = np.mgrid[0:H, 0:W]
    acc = np.zeros(H * W)
    offsets = (-1 / 3, 0.0, 1 / 3)
    for du in offsets:
        for dv in offsets:
            uv = np.column_stack([u.ravel() + du, v.ravel() + dv]).astype(float)
            und = undistort_pixels(uv, K[0, 0], K[0, 2], K[1, 2], K1, K2)
            rays = (R.T @ np.linalg.solve(K, np.column_stack([und, np.ones(len(und))]).T)).T
            t = -C[2] / rays[:, 2]
            X = C + t[:, None] * rays
            inside = (t > 0) & (X[:, 0] >= 0) & (X[:, 0] < 1.2) & (X[:, 1] >= 0) & (X[:, 1] < 1.2)
            black = (np.floor(X[:, 0] / SQUARE) + np.floor(X[:, 1] / SQUARE)) % 2 == 0
            acc += np.where(inside, np.where(black, 20.0, 235.0), 128.0)
    img = np.round(acc / 9).astype(np.uint8).reshape(H, W)
    return np.dstack([img, img, img])


def grid_error(tex: np.ndarray) -> float:
    """Largest distance (texels) of the checker edges from the 20-texel grid, along every
    row and column through the middle of a square (edges found as 127.5 crossings);
    infinity when a line has the wrong number of edges."""
    worst = 0.0
    for line in [tex[20 * k + 10] for k in range(12)] + [tex[:, 20 * k + 10] for k in range(12)]:
        x = line.astype(float) - 127.5
        k = np.flatnonzero(np.sign(x[:-1]) != np.sign(x[1:]))
        crossings = k + x[k] / (x[k] - x[k + 1]) + 0.5  # texel-edge coordinates
        if len(crossings) != 11:
            return np.inf
        worst = max(worst, float(np.abs(crossings - 20 * np.arange(1, 12)).max()))
    return worst


def test_homography_maps_the_corners_to_their_pixels():
    frame = plane_frame(BOARD, C)
    Hm = plane_homography(frame, K, R, C)
    got = apply_homography(Hm, frame.to_plane(BOARD))
    assert np.allclose(got, project_points(BOARD, K, R, C), atol=1e-9)
    # and the frame is right-handed with its normal towards the camera
    assert np.allclose(np.cross(frame.e_u, frame.e_v), frame.n)
    assert frame.n @ (C - BOARD[0]) > 0


def test_rectified_checkerboard_comes_out_square():
    img = render_checkerboard()
    assert img[..., 0].min() < 60 and img[..., 0].max() > 200  # the board is in the photo
    rect = rectify_face(img, BOARD, K, R, C, K1, K2, px_per_m=PPM)
    tex = rect.texture[..., 0]
    n = 240
    assert tex.shape == (n, n)  # 1.2 m at 200 px/m
    assert rect.valid.all()
    # every texel centre maps to a known board position; compare with the truth pattern
    j, i = np.mgrid[0:n, 0:n]
    u = (i + 0.5) / PPM
    v = 1.2 - (j + 0.5) / PPM
    X = rect.frame.to_world(np.column_stack([u.ravel(), v.ravel()]))
    truth_black = ((np.floor(X[:, 0] / SQUARE) + np.floor(X[:, 1] / SQUARE)) % 2 == 0).reshape(n, n)
    # away from the square edges (bilinear blur of a pixel), the colours agree exactly
    fx, fy = (X[:, 0] / SQUARE) % 1, (X[:, 1] / SQUARE) % 1
    interior = ((np.minimum(fx, 1 - fx) > 0.1) & (np.minimum(fy, 1 - fy) > 0.1)).reshape(n, n)
    assert np.mean((tex < 128)[interior] == truth_black[interior]) == 1.0
    # squares are square: the black/white edges sit on a regular 20-texel grid
    assert grid_error(tex) < 0.35
    # texture coordinates of the corners span the texture
    assert np.allclose(sorted(map(tuple, rect.uv)), [(0, 0), (0, 1), (1, 0), (1, 1)], atol=1e-9)


def test_without_the_distortion_model_the_lines_bend():
    """The k1, k2 remap matters: rectifying the same photo as if undistorted moves the
    board's edges off the grid by more than a texel somewhere."""
    img = render_checkerboard()
    good = rectify_face(img, BOARD, K, R, C, K1, K2, px_per_m=PPM).texture[..., 0].astype(int)
    bad = rectify_face(img, BOARD, K, R, C, 0.0, 0.0, px_per_m=PPM).texture[..., 0].astype(int)
    assert grid_error(good) < 0.35
    assert grid_error(bad) > 1.0


def test_auto_resolution_matches_the_photo():
    img = render_checkerboard()
    rect = rectify_face(img, BOARD, K, R, C, K1, K2)  # auto
    # the nearest corner of the board is the finest: no more texels than photo pixels there
    from sv3dvision.core.faces import homography_scale

    s = homography_scale(rect.H, rect.frame.to_plane(BOARD))
    assert rect.px_per_m == pytest.approx(
        max(
            s.max(),
            homography_scale(rect.H, rect.frame.to_plane(BOARD).mean(axis=0, keepdims=True))[0],
        )
    )
    assert 100 < rect.px_per_m < 2000


def test_non_planar_and_behind_camera_faces_are_refused():
    bent = BOARD.copy()
    bent[2, 2] = 0.2
    with pytest.raises(GeometryError, match="not on one plane"):
        plane_frame(bent, C)
    behind = BOARD - np.array([0, 4.0, 0])
    with pytest.raises(GeometryError, match="in front of the camera"):
        rectify_face(render_checkerboard(), behind, K, R, C)


def test_face_polygon_names_missing_points():
    with pytest.raises(GeometryError, match='"q"'):
        face_polygon(Face("f", points=("a", "q", "b")), {"a": np.zeros(3), "b": np.ones(3)})


def test_ear_clipping_an_l_shape():
    L = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], float)
    tris = triangulate_polygon(L)
    assert len(tris) == 4
    d = lambda p, q: p[0] * q[1] - p[1] * q[0]  # noqa: E731
    area = sum(0.5 * abs(d(L[b] - L[a], L[c] - L[a])) for a, b, c in tris)
    assert area == pytest.approx(3.0)


def test_visible_polygon_stays_inside_the_photo():
    frame = plane_frame(BOARD, C)
    big = np.array([[-20, -20], [20, -20], [20, 20], [-20, 20]], float)
    poly = visible_polygon(frame, big, K, R, C, W, H, K1, K2)
    assert len(poly) >= 3
    px = distort_pixels(
        apply_homography(plane_homography(frame, K, R, C), poly), K[0, 0], K[0, 2], K[1, 2], K1, K2
    )
    assert np.all(px >= -0.5 - 1e-6) and np.all(px[:, 0] <= W - 0.5 + 1e-6)
    assert np.all(px[:, 1] <= H - 0.5 + 1e-6)


def test_proposals_floor_wall_and_polygons():
    """A room corner: floor points, a wall X = 2 named by a vertical constraint, a nearer
    parallel cabinet front X = 1.5, and a table-top polygon."""
    pts = {
        "A": [2.0, 0.0, 0.0],
        "B": [2.0, 1.0, 0.0],
        "T": [2.0, 1.0, 1.8],
        "c": [1.5, 0.4, 0.0],
        "ct": [1.5, 0.4, 0.8],
        "t0": [0.5, 0.5, 0.7],
        "t1": [1.0, 0.5, 0.7],
        "t2": [1.0, 1.0, 0.7],
        "t3": [0.5, 1.0, 0.7],
    }
    pts = {k: np.array(v) for k, v in pts.items()}
    specs = {
        "A": PointSpec("A", (0, 0), "floor"),
        "B": PointSpec("B", (0, 0), "floor"),
        "T": PointSpec("T", (0, 0), "vertical", ["A", "B"]),
        "c": PointSpec("c", (0, 0), "floor"),
        "ct": PointSpec("ct", (0, 0), "X", "c"),
        **{k: PointSpec(k, (0, 0), "horizontal", "t0") for k in ("t0", "t1", "t2", "t3")},
    }
    Cr = np.array([-1.0, 0.5, 1.5])
    Rr = look_at(Cr, np.array([2.0, 0.5, 0.8]))
    faces = propose_faces(
        pts,
        specs,
        K,
        Rr,
        Cr,
        W,
        H,
        0.0,
        0.0,
        {"table": ["t0", "t1", "t2", "t3"], "door": ["A", "B", "T"]},
    )
    ids = [f.id for f in faces]
    assert ids[0] == "floor" and "wall_X=+2.000" in ids and "table" in ids
    assert "door" not in ids  # coplanar with the wall proposed
    assert not any("1.500" in i for i in ids)  # the cabinet front is not a wall
    floor = faces[0].vertices
    assert np.allclose(floor[:, 2], 0) and floor[:, 0].max() == pytest.approx(2.0)
    wall = next(f for f in faces if f.id == "wall_X=+2.000").vertices
    assert np.allclose(wall[:, 0], 2.0) and wall[:, 2].max() <= 1.8 + 1e-9
