"""Tying the scene frames of photos solved one at a time (issue 19), before the adjustment.

Each photo solved alone (:func:`sv3dvision.core.solve.solve_scene`) has its own world frame:
Z up from its vertical vanishing point, X and Y from its horizontal ones. Two such frames of
one scene differ by a rotation ``P`` about Z by a multiple of 90° (the horizontal axes may
be labelled the other way round, and their signs follow each camera's position; Z is up in
both), a translation and a scale. A photo is placed in the frame of the photos placed
before it by resection (:func:`resect_centre`): with its intrinsics and rotation known from
its own vanishing points, two or more marks of points placed already fix its centre, and
the quarter turn that reprojects them best fixes ``P``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .problems import GeometryError

# the four rotations about Z that map the horizontal axes onto each other
QUARTER_TURNS = tuple(
    np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    for c, s in ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))
)


@dataclass
class Resection:
    """A photo placed in the frame tied to from points already placed there: its
    world-to-camera rotation ``R`` (the photo's own, turned by ``P``, a rotation about Z by
    a multiple of 90°), its centre ``C`` (m), the RMS reprojection misfit (undistorted px)
    of the ``shared`` points, and that of the second best turn."""

    P: np.ndarray
    R: np.ndarray
    C: np.ndarray
    rms_px: float
    shared: list[str]
    runner_up_rms_px: float

    def axis_of(self, axis: int) -> int:
        """The axis (0, 1, 2) of the frame tied to that the photo's ``axis`` is parallel to."""
        return int(np.argmax(np.abs(self.P[:, axis])))


def resect_centre(
    tied: dict[str, np.ndarray], marks_und: dict[str, np.ndarray], K: np.ndarray, R: np.ndarray
) -> Resection:
    """Place a photo whose intrinsics ``K`` and rotation ``R`` (its own scene frame, from
    its vanishing points) are known, from its undistorted marks ``marks_und`` (name -> (2,)
    px) of points placed already (``tied``, name -> (3,) m): for each quarter turn ``P``
    about Z, the centre nearest to every ray (linear least squares: ``sum (I - d d^T)
    (C - X) = 0``, ``d`` the ray of a mark in the tied frame), then the turn whose
    centre reprojects the points best with all of them in front. Raises GeometryError
    with fewer than two such points or when no turn puts them in front of the camera."""
    shared = [n for n in marks_und if n in tied]
    if len(shared) < 2:
        raise GeometryError(
            "photo_not_tied",
            f"{len(shared)} of its marks are of points placed by the other photos; two or "
            "more are needed to place a photo in the scene",
        )
    X = np.array([tied[n] for n in shared], float)
    uv = np.array([marks_und[n] for n in shared], float)
    rays_cam = np.linalg.solve(K, np.column_stack([uv, np.ones(len(uv))]).T).T
    fits: list[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = []
    for P in QUARTER_TURNS:
        Rg = np.asarray(R, float) @ P.T
        d = rays_cam @ Rg  # rows: R_g^T x, the rays in the tied frame
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        A = np.zeros((3, 3))
        b = np.zeros(3)
        for dj, Xj in zip(d, X):
            M = np.eye(3) - np.outer(dj, dj)
            A += M
            b += M @ Xj
        if np.linalg.cond(A) > 1e12:
            fits.append((np.inf, P, Rg, np.zeros(3)))
            continue
        C = np.linalg.solve(A, b)
        Xc = (X - C) @ Rg.T
        if np.any(Xc[:, 2] <= 0):
            fits.append((np.inf, P, Rg, C))
            continue
        proj = Xc @ K.T
        err = proj[:, :2] / proj[:, 2:3] - uv
        fits.append((float(np.sqrt(np.mean(np.sum(err * err, axis=1)))), P, Rg, C))
    fits.sort(key=lambda f: f[0])
    rms, P, Rg, C = fits[0]
    if not np.isfinite(rms):
        raise GeometryError(
            "photo_not_tied", "no turn about the vertical puts the shared points in front"
        )
    return Resection(P, Rg, C, rms, shared, fits[1][0])
