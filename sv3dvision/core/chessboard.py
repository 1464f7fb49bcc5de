"""Camera calibration from photos of a planar chessboard (Zhang's method, OpenCV).

The camera model is the one the program measures with: square pixels (one focal length
``f``), zero skew, principal point ``(cx, cy)``, radial distortion k1, k2 only (OpenCV's
model with p1 = p2 = k3 = 0), pixels as in :mod:`sv3dvision.core` (origin at the centre of
the top-left pixel). OpenCV puts the origin there too for ``findChessboardCorners``, so no
shift is needed.

The covariance of the intrinsics ``(f, cx, cy, k1, k2)`` is the full one of the bundle
adjustment ``calibrateCamera`` solves: ``σ0² (JᵀJ)⁻¹`` over the intrinsics and every view's
pose, with J the reprojection Jacobian (``cv2.projectPoints``) and σ0 the a-posteriori RMS
of the corners (redundancy-corrected), then the intrinsic block. OpenCV's
``stdDeviationsIntrinsics`` gives the same diagonal but no correlations, and f, k1, k2 are
strongly correlated. No file I/O here: the callers read the photos.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np

from .problems import GeometryError

INTRINSIC_NAMES = ("f", "cx", "cy", "k1", "k2")
# OpenCV's flags for the model above
CALIBRATION_FLAGS = cv2.CALIB_FIX_ASPECT_RATIO | cv2.CALIB_ZERO_TANGENT_DIST | cv2.CALIB_FIX_K3
_SUBPIX_CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 1e-4)


@dataclass
class BoardView:
    """The corners found on one photo: ``corners`` (N, 2) pixels and ``object_points``
    (N, 3) their board coordinates (metres, Z = 0); None for a whole chessboard, whose
    corners are row-major in the board's order (``board_points``)."""

    corners: np.ndarray
    width: int
    height: int
    object_points: np.ndarray | None = None


@dataclass
class CalibrationEstimate:
    """A calibration: ``K`` (3, 3), k1, k2, ``cov`` (5, 5) of :data:`INTRINSIC_NAMES`
    (px², px·1, 1), ``rms_px`` the RMS of the corners' 2-D reprojection errors (OpenCV's),
    ``view_rms_px`` per view, the views' poses ``rvecs``/``tvecs`` (board frame to camera,
    the board's unit is the square's side in metres)."""

    K: np.ndarray
    k1: float
    k2: float
    cov: np.ndarray
    rms_px: float
    view_rms_px: list[float]
    rvecs: list[np.ndarray] = field(default_factory=list)
    tvecs: list[np.ndarray] = field(default_factory=list)
    n_corners: int = 0

    @property
    def f(self) -> float:
        return float(self.K[0, 0])

    @property
    def sigmas(self) -> np.ndarray:
        return np.asarray(np.sqrt(np.clip(np.diag(self.cov), 0.0, None)))


def board_points(pattern: tuple[int, int], square_m: float) -> np.ndarray:
    """Board coordinates (N, 3) metres of the inner corners of a ``(columns, rows)``
    pattern, row-major: corner ``(i, j)`` (column i, row j) is index ``j * columns + i``
    at ``(i * square, j * square, 0)``."""
    cols, rows = pattern
    j, i = np.mgrid[0:rows, 0:cols]
    return np.stack(
        [i.ravel() * square_m, j.ravel() * square_m, np.zeros(cols * rows)], axis=1
    ).astype(np.float64)


def find_chessboard(gray: np.ndarray, pattern: tuple[int, int]) -> BoardView | None:
    """The inner corners of a chessboard of ``pattern = (columns, rows)`` inner corners on
    a grey image (H, W) uint8, refined to subpixel; None when the board is not found whole.

    Corners come in OpenCV's order; it is made row-major from the top-left corner as seen
    on the photo's first detected corner, which is all a calibration needs.
    """
    g = np.asarray(gray)
    if g.ndim != 2 or g.dtype != np.uint8:
        raise ValueError("find_chessboard: expected an (H, W) uint8 grey image")
    flags = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
    ok, corners = cv2.findChessboardCorners(g, pattern, flags=flags)
    if not ok or corners is None or len(corners) != pattern[0] * pattern[1]:
        return None
    corners = cv2.cornerSubPix(g, corners, (11, 11), (-1, -1), _SUBPIX_CRITERIA)
    return BoardView(np.asarray(corners, float).reshape(-1, 2), g.shape[1], g.shape[0])


CHARUCO_MIN_CORNERS = 8


def find_charuco(
    gray: np.ndarray,
    squares: tuple[int, int],
    square_m: float,
    marker_m: float,
    dictionary: str = "DICT_4X4_50",
) -> BoardView | None:
    """The chessboard corners of a ChArUco board (``squares`` = (columns, rows) of squares,
    OpenCV's layout) identified by its ArUco markers, with their board coordinates; a board
    seen in part is fine. None when fewer than :data:`CHARUCO_MIN_CORNERS` corners are found.
    ``dictionary``: an OpenCV predefined dictionary name (``DICT_4X4_50``, ...)."""
    g = np.asarray(gray)
    if g.ndim != 2 or g.dtype != np.uint8:
        raise ValueError("find_charuco: expected an (H, W) uint8 grey image")
    code = getattr(cv2.aruco, dictionary, None)
    if not isinstance(code, int):
        raise ValueError(f"unknown ArUco dictionary {dictionary!r}")
    board = cv2.aruco.CharucoBoard(
        tuple(squares), float(square_m), float(marker_m), cv2.aruco.getPredefinedDictionary(code)
    )
    corners, ids, _, _ = cv2.aruco.CharucoDetector(board).detectBoard(g)
    if corners is None or ids is None or len(ids) < CHARUCO_MIN_CORNERS:
        return None
    corners = cv2.cornerSubPix(g, corners.astype(np.float32), (5, 5), (-1, -1), _SUBPIX_CRITERIA)
    obj = np.asarray(board.getChessboardCorners(), float)[np.asarray(ids).ravel()]
    return BoardView(np.asarray(corners, float).reshape(-1, 2), g.shape[1], g.shape[0], obj)


def _pack(f: float, cx: float, cy: float, k1: float, k2: float) -> tuple[np.ndarray, np.ndarray]:
    K = np.array([[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]])
    return K, np.array([k1, k2, 0.0, 0.0, 0.0])


def calibrate_from_views(
    views: list[BoardView], pattern: tuple[int, int] | None, square_m: float
) -> CalibrationEstimate:
    """Calibrate from two or more views of the same board; raises GeometryError when the
    views cannot determine the camera (too few, different sizes, degenerate). ``pattern``
    and ``square_m`` give the board coordinates of views without ``object_points``."""
    if len(views) < 2:
        raise GeometryError(
            "too_few_views",
            f"a calibration needs the board on at least two photos, got {len(views)}",
        )
    sizes = {(v.width, v.height) for v in views}
    if len(sizes) != 1:
        raise GeometryError(
            "mixed_sizes",
            f"the photos of a calibration must all have one size, got {sorted(sizes)}",
        )
    width, height = sizes.pop()
    if pattern is None and any(v.object_points is None for v in views):
        raise ValueError("calibrate_from_views: a chessboard view needs its pattern")
    objs = [
        (
            v.object_points
            if v.object_points is not None
            else board_points(pattern or (0, 0), square_m)
        ).astype(np.float32)
        for v in views
    ]
    imgs = [v.corners.astype(np.float32).reshape(-1, 1, 2) for v in views]
    f0 = max(width, height)
    K0 = np.array([[f0, 0, (width - 1) / 2], [0, f0, (height - 1) / 2], [0, 0, 1]], float)
    try:
        rms, K, dist, rvecs, tvecs = cv2.calibrateCamera(
            objs,
            imgs,
            (width, height),
            K0,
            np.zeros(5),
            flags=CALIBRATION_FLAGS | cv2.CALIB_USE_INTRINSIC_GUESS,
        )[:5]
    except cv2.error as e:
        raise GeometryError(
            "calibration_failed",
            f"the calibration did not converge ({str(e).strip().splitlines()[-1]})",
        ) from None
    f = 0.5 * (K[0, 0] + K[1, 1])
    dist = np.asarray(dist, float).ravel()
    cov, view_rms, n = intrinsic_covariance(
        objs, [v.corners for v in views], rvecs, tvecs, f, K[0, 2], K[1, 2], dist[0], dist[1]
    )
    Kq, _ = _pack(f, K[0, 2], K[1, 2], 0, 0)
    return CalibrationEstimate(
        Kq,
        float(dist[0]),
        float(dist[1]),
        cov,
        float(rms),
        view_rms,
        [np.asarray(r, float).ravel() for r in rvecs],
        [np.asarray(t, float).ravel() for t in tvecs],
        n,
    )


def intrinsic_covariance(
    objs: list[np.ndarray],
    corners: list[np.ndarray],
    rvecs: Sequence[np.ndarray],
    tvecs: Sequence[np.ndarray],
    f: float,
    cx: float,
    cy: float,
    k1: float,
    k2: float,
) -> tuple[np.ndarray, list[float], int]:
    """``σ0² (JᵀJ)⁻¹`` restricted to ``(f, cx, cy, k1, k2)``, the poses eliminated; also the
    RMS per view and the number of corners. ``σ0² = Σ r² / (2N - p)``; ``objs`` the board
    coordinates (N_i, 3) of each view's corners."""
    K, dist = _pack(f, cx, cy, k1, k2)
    n_views = len(corners)
    p = 5 + 6 * n_views
    rows, res, view_rms = [], [], []
    for k, (obj, c, rv, tv) in enumerate(zip(objs, corners, rvecs, tvecs)):
        proj, jac = cv2.projectPoints(
            np.asarray(obj, np.float64), np.asarray(rv, float), np.asarray(tv, float), K, dist
        )
        r = (np.asarray(c, float).reshape(-1, 2) - proj.reshape(-1, 2)).ravel()
        res.append(r)
        view_rms.append(float(np.sqrt(np.mean(r.reshape(-1, 2) ** 2) * 2)))
        # jac columns: rvec(3) tvec(3) fx fy cx cy k1 k2 p1 p2 k3
        block = np.zeros((jac.shape[0], p))
        block[:, 0] = jac[:, 6] + jac[:, 7]  # square pixels: fx = fy = f
        block[:, 1:3] = jac[:, 8:10]
        block[:, 3:5] = jac[:, 10:12]
        block[:, 5 + 6 * k : 11 + 6 * k] = jac[:, 0:6]
        rows.append(block)
    J = np.vstack(rows)
    r = np.concatenate(res)
    dof = r.size - p
    if dof <= 0:
        raise GeometryError("too_few_corners", "too few corners for the calibration's unknowns")
    s0sq = float(r @ r) / dof
    try:
        cov = s0sq * np.linalg.inv(J.T @ J)[:5, :5]
    except np.linalg.LinAlgError:
        raise GeometryError(
            "calibration_degenerate",
            "the board's poses do not determine the camera (all views alike?)",
        ) from None
    return 0.5 * (cov + cov.T), view_rms, r.size // 2
