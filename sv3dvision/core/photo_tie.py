"""Tying the scene frames of photos solved one at a time (issue 19), before the adjustment.

Each photo solved alone (:func:`sv3dvision.core.solve.solve_scene`) has its own world frame:
Z up from its vertical vanishing point, X and Y from its horizontal ones, the origin at its
first reference point and the scale from its reference. Two such frames of one scene differ
by a similarity ``x_0 = s P x_k + t`` (``x_0``: the frame tied to, ``x_k``: the photo's),
where ``P`` is a rotation about Z by a multiple of 90° (the horizontal axes may be labelled
the other way round and their signs follow each camera's position; Z is up in both), ``s``
the scale (> 0) and ``t`` (3,) metres. ``P`` is the candidate that fits the shared points
best; ``s`` and ``t`` are its least-squares fit (Umeyama's closed form with the rotation
given).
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
class FrameTie:
    """``x_0 = scale * P @ x_k + t``; ``rms_m``: RMS misfit of the shared points (m);
    ``shared``: their names; ``runner_up_rms_m``: misfit of the second best rotation."""

    P: np.ndarray
    scale: float
    t: np.ndarray
    rms_m: float
    shared: list[str]
    runner_up_rms_m: float

    def point(self, x: np.ndarray) -> np.ndarray:
        """A point (3,) or points (N, 3) of the photo's frame in the frame tied to."""
        out: np.ndarray = self.scale * np.asarray(x, float) @ self.P.T + self.t
        return out

    def rotation(self, R_k: np.ndarray) -> np.ndarray:
        """The photo's world-to-camera rotation re-expressed in the frame tied to."""
        out: np.ndarray = np.asarray(R_k, float) @ self.P.T
        return out

    def axis_of(self, axis: int) -> int:
        """The axis (0, 1, 2) of the frame tied to that the photo's ``axis`` is parallel to."""
        return int(np.argmax(np.abs(self.P[:, axis])))


def tie_frames(tied: dict[str, np.ndarray], photo: dict[str, np.ndarray]) -> FrameTie:
    """The similarity taking the ``photo``'s points (name -> (3,) m) onto the ``tied``
    ones, through the points both hold. Raises GeometryError with fewer than two shared
    points (or two at one place), or when the scale comes out not positive."""
    shared = [n for n in photo if n in tied]
    if len(shared) < 2:
        raise GeometryError(
            "photo_not_tied",
            f"{len(shared)} point(s) shared with the photos already tied; two or more are "
            "needed to place a photo in the scene",
        )
    A = np.array([photo[n] for n in shared], float)
    B = np.array([tied[n] for n in shared], float)
    a0, b0 = A.mean(axis=0), B.mean(axis=0)
    Ac, Bc = A - a0, B - b0
    norm = float(np.sum(Ac * Ac))
    if norm < 1e-18:
        raise GeometryError("photo_not_tied", "the shared points are all at one place")
    fits = []
    for P in QUARTER_TURNS:
        s = float(np.sum(Bc * (Ac @ P.T))) / norm
        if s <= 0:
            fits.append((np.inf, P, s))
            continue
        r = Bc - s * Ac @ P.T
        fits.append((float(np.sqrt(np.mean(np.sum(r * r, axis=1)))), P, s))
    fits.sort(key=lambda x: x[0])
    rms, P, s = fits[0]
    if not np.isfinite(rms):
        raise GeometryError(
            "photo_not_tied", "no rotation about the vertical fits the shared points"
        )
    return FrameTie(P, s, b0 - s * P @ a0, rms, shared, fits[1][0])
