"""Camera orientation from vanishing-point directions, and the photogrammetric angles.

``R`` is world-to-camera (:mod:`sv3dvision.core` conventions); its columns are the camera-frame
directions of the world axes X, Y, Z.

Axis assignment (right-handed, Z up), applied to the unsigned VP directions:
    * Z points up: its camera-frame direction has ``y < 0`` (image y is down);
    * X points away from the camera (``z > 0``), or right (``x > 0``) when its VP is at
      infinity; when X is not observed, the same rule picks the sign of Y;
    * the remaining axis follows from ``X x Y = Z``.

Axis (azimuth), tilt and swing (the tilt–swing–azimuth system of terrestrial
photogrammetry, the paper's Eq. 4–5):
    * tilt ``t`` in [0, 180]: angle between the optical axis and the downward vertical (nadir);
      90 deg is a level camera, < 90 looks down;
    * axis ``a`` in [0, 360): azimuth of the optical axis' horizontal projection, clockwise
      from world +Y towards +X (undefined for t = 0 or 180; then 0);
    * swing ``s`` in [0, 360): angle in the image plane, clockwise from the photo's +y axis
      (up in the picture) to the direction of the nadir; 180 deg is an upright photo.
"""

from __future__ import annotations

import numpy as np

from .frames import cross3
from .problems import GeometryError

_SMALL = 1e-12


def _sign_forward(d: np.ndarray) -> np.ndarray:
    """Sign a direction so that it points away from the camera (z > 0), else right, else down."""
    for k in (2, 0, 1):
        if abs(d[k]) > 1e-9:
            return d if d[k] > 0 else -d
    return d


def signed_axis_directions(dirs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Apply the axis-sign rules above to unit camera-frame directions ``{"X": (3,), ...}``.

    Needs at least two axes. Returns unit directions with consistent signs.
    """
    d = {a: np.asarray(v, float) / np.sqrt(np.dot(v, v)) for a, v in dirs.items() if v is not None}
    if len(d) < 2:
        raise GeometryError("too_few_vps", "the orientation needs at least two vanishing points")
    if "Z" in d and d["Z"][1] > 0:
        d["Z"] = -d["Z"]
    if "X" in d:
        d["X"] = _sign_forward(d["X"])
        if "Z" in d:
            y = cross3(d["Z"], d["X"])
            if "Y" in d and d["Y"] @ y < 0:
                d["Y"] = -d["Y"]
        else:  # X, Y: choose Y so that Z = X x Y points up
            if cross3(d["X"], d["Y"])[1] > 0:
                d["Y"] = -d["Y"]
    else:  # Y, Z
        d["Y"] = _sign_forward(d["Y"])
    return d


def rotation_from_vanishing_points(dirs: dict[str, np.ndarray]) -> np.ndarray:
    """World-to-camera rotation from unit camera-frame VP directions (2 or 3 axes).

    The directions are signed by :func:`signed_axis_directions`, then the nearest rotation
    is found by orthogonal Procrustes (SVD), which also fills in a missing axis.
    """
    d = signed_axis_directions(dirs)
    M = np.zeros((3, 3))
    for k, a in enumerate("XYZ"):
        if a in d:
            M[:, k] = d[a]
    U, _, Vt = np.linalg.svd(M)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt)) or 1.0])
    out: np.ndarray = U @ D @ Vt
    return out


def axis_tilt_swing(R: np.ndarray) -> tuple[float, float, float]:
    """(axis, tilt, swing) in degrees of a world-to-camera rotation (ranges in the module doc)."""
    R = np.asarray(R, float)
    forward = R.T @ np.array([0.0, 0.0, 1.0])  # optical axis in the world
    tilt = np.degrees(np.arccos(np.clip(-forward[2], -1.0, 1.0)))
    if np.hypot(forward[0], forward[1]) < _SMALL:
        axis = 0.0
    else:
        axis = np.degrees(np.arctan2(forward[0], forward[1])) % 360.0
    down = R @ np.array([0.0, 0.0, -1.0])  # nadir direction in the camera frame
    # photo axes: x right, y up  -> (down_x, -down_y); clockwise from +y
    swing = np.degrees(np.arctan2(down[0], -down[1])) % 360.0
    return float(axis), float(tilt), float(swing)


def rotation_from_axis_tilt_swing(axis_deg: float, tilt_deg: float, swing_deg: float) -> np.ndarray:
    """Inverse of :func:`axis_tilt_swing` (world-to-camera rotation)."""
    a, t, s = np.radians([axis_deg, tilt_deg, swing_deg])
    # optical axis in the world: azimuth a clockwise from +Y, tilt t from the nadir
    forward = np.array([np.sin(t) * np.sin(a), np.sin(t) * np.cos(a), -np.cos(t)])
    # the nadir, seen in the camera: (x, y_down) = (sin s, -cos s) scaled, plus its z part
    # Build the camera frame of a zero-swing camera, then rotate about the optical axis.
    if np.sin(t) > _SMALL:
        horiz = np.array([np.sin(a), np.cos(a), 0.0])
        # "down" in the image of an upright camera (swing 180) is the projection of the nadir
        down_img = np.array([0.0, 0.0, -1.0]) - forward * (-forward[2])
        down_img = (
            down_img / np.linalg.norm(down_img) if np.linalg.norm(down_img) > _SMALL else -horiz
        )
    else:
        down_img = np.array([-np.sin(a), -np.cos(a), 0.0])
    y_cam = down_img  # image y (down) for swing = 180
    x_cam = np.cross(y_cam, forward)  # right-handed: x = y x z
    R_upright = np.stack([x_cam, y_cam, forward])  # rows: camera axes in the world
    # rotating the upright camera about its z axis by phi gives swing = 180 deg - phi
    phi = np.pi - s
    c, sn = np.cos(phi), np.sin(phi)
    Rz = np.array([[c, sn, 0.0], [-sn, c, 0.0], [0.0, 0.0, 1.0]])
    out: np.ndarray = Rz @ R_upright
    return out
