"""Synthetic photos of a chessboard seen by a known camera with radial distortion.

``render_board`` draws the board (``pattern`` inner corners, white border) as the camera
``K``, k1, k2 sees it from the pose (rvec, tvec): the board's texture is warped to the
undistorted photo by its homography, then resampled at the undistorted position of every
distorted pixel (Newton on the radial model, computed once per camera).
"""

from __future__ import annotations

import cv2
import numpy as np

K_TRUE = np.array([[520.0, 0.0, 322.0], [0.0, 520.0, 236.0], [0.0, 0.0, 1.0]])
K1_TRUE, K2_TRUE = -0.25, 0.07
SIZE = (640, 480)
PATTERN = (9, 6)
SQUARE = 0.025


def poses(n: int, seed: int = 1) -> list[tuple[np.ndarray, np.ndarray]]:
    """``n`` varied poses of the board (board frame to camera), the whole board in view."""
    rng = np.random.default_rng(seed)
    out = []
    centre = np.array([(PATTERN[0] - 1) * SQUARE / 2, (PATTERN[1] - 1) * SQUARE / 2, 0.0])
    for _ in range(n):
        angles = rng.uniform(-0.55, 0.55, 3) * np.array([1.0, 1.0, 0.4])
        R, _ = cv2.Rodrigues(angles)
        t = np.array([rng.uniform(-0.03, 0.03), rng.uniform(-0.02, 0.02), rng.uniform(0.38, 0.5)])
        out.append((cv2.Rodrigues(R)[0].ravel(), t - R @ centre))
    return out


_MAPS: dict = {}
TEXTURE_PX = 40  # texture pixels per square


def _undistorted_positions(K, k1, k2, size) -> np.ndarray:
    """(H, W, 2) undistorted pixel position of every distorted pixel (cached per camera)."""
    key = (K.tobytes(), k1, k2, size)
    if key not in _MAPS:
        W, H = size
        f, cx, cy = K[0, 0], K[0, 2], K[1, 2]
        u, v = np.meshgrid(np.arange(W, dtype=float), np.arange(H, dtype=float))
        xd, yd = (u - cx) / f, (v - cy) / f
        rd = np.hypot(xd, yd)
        ru = rd.copy()
        for _ in range(50):  # Newton on ru (1 + k1 ru² + k2 ru⁴) = rd; radial: direction kept
            g = ru * (1 + k1 * ru**2 + k2 * ru**4) - rd
            ru = ru - g / (1 + 3 * k1 * ru**2 + 5 * k2 * ru**4)
        scale = np.divide(ru, rd, out=np.ones_like(rd), where=rd > 0)
        pos = np.stack([cx + f * xd * scale, cy + f * yd * scale], axis=-1)
        _MAPS[key] = pos.astype(np.float32)
    return _MAPS[key]


def _texture() -> tuple[np.ndarray, float]:
    """The board with a one-and-a-half-square white margin; (image, board x of texel 0)."""
    n = TEXTURE_PX
    cols, rows = PATTERN[0] + 1, PATTERN[1] + 1  # squares
    margin = int(1.5 * n)
    tex = np.full((rows * n + 2 * margin, cols * n + 2 * margin), 225, np.uint8)
    for j in range(rows):
        for i in range(cols):
            if (i + j) % 2 == 0:
                tex[
                    margin + j * n : margin + (j + 1) * n, margin + i * n : margin + (i + 1) * n
                ] = 30
    return tex, -(SQUARE + margin * SQUARE / n)


def render_board(rvec, tvec, K=K_TRUE, k1=K1_TRUE, k2=K2_TRUE, size=SIZE) -> np.ndarray:
    """The (H, W) uint8 photo of the board from pose (rvec, tvec) on a grey background."""
    tex, x0 = _texture()
    return render_plane(tex, SQUARE / TEXTURE_PX, x0, rvec, tvec, K, k1, k2, size)


def charuco_texture(
    squares=(7, 5), square_m=0.03, marker_m=0.022, dictionary=cv2.aruco.DICT_4X4_50
) -> tuple[np.ndarray, float, float]:
    """OpenCV's ChArUco board image with a one-square white margin: (image, metres per
    texel, board x (= y) of texel 0's edge)."""
    board = cv2.aruco.CharucoBoard(
        squares, square_m, marker_m, cv2.aruco.getPredefinedDictionary(dictionary)
    )
    n = TEXTURE_PX
    img = board.generateImage((squares[0] * n, squares[1] * n), marginSize=0)
    return (
        cv2.copyMakeBorder(img, n, n, n, n, cv2.BORDER_CONSTANT, value=255),
        square_m / n,
        -square_m,
    )


def render_plane(
    tex, texel_m, x0, rvec, tvec, K=K_TRUE, k1=K1_TRUE, k2=K2_TRUE, size=SIZE
) -> np.ndarray:
    """The photo of the planar texture ``tex`` (texel (a, b) covers board x in
    [x0 + a texel_m, x0 + (a + 1) texel_m], likewise y) seen from pose (rvec, tvec)."""
    R, _ = cv2.Rodrigues(np.asarray(rvec, float))
    s = texel_m
    A = np.array([[s, 0, x0 + 0.5 * s], [0, s, x0 + 0.5 * s], [0, 0, 1.0]])
    Hm = K @ np.column_stack([R[:, 0], R[:, 1], np.asarray(tvec, float)]) @ A
    W, H = size
    und = cv2.warpPerspective(tex, Hm, (W, H), flags=cv2.INTER_AREA, borderValue=120)
    pos = _undistorted_positions(np.asarray(K, float), k1, k2, size)
    return cv2.remap(und, pos[..., 0], pos[..., 1], cv2.INTER_LINEAR, borderValue=120)
