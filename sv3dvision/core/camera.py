"""The camera: intrinsics K (f, cx, cy), orientation R, centre C and radial distortion k1, k2.

One type for every camera the core computes or is given (conventions of
:mod:`sv3dvision.core`, stated once there):

Convention:
    * world frame: metres, right-handed, Z up; camera frame: OpenCV (x right, y down,
      z forward);
    * ``R`` (3, 3) is world-to-camera and ``C`` (3,) the centre in the world:
      ``X_cam = R (X_world - C)``;
    * ``K = [[f, 0, cx], [0, f, cy], [0, 0, 1]]`` (square pixels, zero skew), pixels with the
      origin at the centre of the top-left pixel, v down;
    * k1, k2: OpenCV's radial model on normalised undistorted coordinates; *distorted*
      pixels are where things appear in the photo, *undistorted* ones the ideal pinhole
      image with the same K.

Conversions are named ``Y_from_X`` after the frames they go between (OpenSfM's habit).
The camera is immutable: :meth:`Camera.with_centre` and :func:`dataclasses.replace` make
changed copies.

>>> cam = Camera(f=1000.0, cx=640.0, cy=360.0, C=np.array([0.0, -5.0, 1.5]),
...              R=np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]))  # level, looking along +Y
>>> cam.camera_from_world(np.array([[0.0, 0.0, 1.5]]))  # a point 5 m ahead at eye height
array([[0., 0., 5.]])
>>> cam.project(np.array([[0.0, 0.0, 1.5], [1.0, 0.0, 0.5]]))
array([[640., 360.],
       [840., 560.]])
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .frames import distort_pixels, intrinsic_matrix, undistort_pixels
from .points import ray_directions


@dataclass(frozen=True, eq=False)
class Camera:
    """A pinhole camera with radial distortion.

    Attributes:
        f: focal length (px).
        cx, cy: principal point (px).
        R: (3, 3) world-to-camera rotation.
        C: (3,) camera centre in the world (m), or None when the scale is unknown.
        k1, k2: radial distortion (OpenCV's model; ``k1 < 0`` is barrel distortion).
        width, height: the image size in pixels, or None when not known.
    """

    f: float
    cx: float
    cy: float
    R: np.ndarray = field(default_factory=lambda: np.eye(3))
    C: np.ndarray | None = None
    k1: float = 0.0
    k2: float = 0.0
    width: int | None = None
    height: int | None = None

    @property
    def K(self) -> np.ndarray:
        """(3, 3) intrinsic matrix ``[[f, 0, cx], [0, f, cy], [0, 0, 1]]``."""
        return intrinsic_matrix(self.f, self.cx, self.cy)

    @property
    def t(self) -> np.ndarray:
        """(3,) translation ``t = -R C`` of ``X_cam = R X_world + t``.

        >>> Camera(1.0, 0.0, 0.0, C=np.array([1.0, 2.0, 3.0])).t
        array([-1., -2., -3.])
        """
        out: np.ndarray = -self.R @ self._centre()
        return out

    @property
    def distorted(self) -> bool:
        """True when k1 or k2 is not zero."""
        return self.k1 != 0.0 or self.k2 != 0.0

    def with_centre(self, C: np.ndarray | None) -> Camera:
        """A copy with the centre ``C`` (3,) in the world (m)."""
        return replace(self, C=None if C is None else np.asarray(C, float))

    def _centre(self) -> np.ndarray:
        if self.C is None:
            raise ValueError("the camera centre is unknown (no scale)")
        return np.asarray(self.C, float)

    # --- world <-> camera frame
    def camera_from_world(self, X: np.ndarray) -> np.ndarray:
        """Camera-frame coordinates of world points.

        Args:
            X: (N, 3) world points (m).

        Returns:
            (N, 3) ``R (X - C)``, camera frame (m).

        >>> Camera(1.0, 0.0, 0.0, C=np.array([0.0, 0.0, 2.0])).camera_from_world(np.zeros((1, 3)))
        array([[ 0.,  0., -2.]])
        """
        X = np.atleast_2d(np.asarray(X, float))
        out: np.ndarray = (self.R @ (X - self._centre()).T).T
        return out

    def world_from_camera(self, X_cam: np.ndarray) -> np.ndarray:
        """World coordinates of camera-frame points, the inverse of :meth:`camera_from_world`.

        Args:
            X_cam: (N, 3) camera-frame points (m).

        Returns:
            (N, 3) ``R^T X_cam + C``, world frame (m).

        >>> cam = Camera(1.0, 0.0, 0.0, C=np.array([1.0, 2.0, 3.0]))
        >>> cam.world_from_camera(cam.camera_from_world(np.array([[4.0, 5.0, 6.0]])))
        array([[4., 5., 6.]])
        """
        X_cam = np.atleast_2d(np.asarray(X_cam, float))
        out: np.ndarray = X_cam @ self.R + self._centre()
        return out

    # --- camera frame <-> pixels
    def pixel_from_camera(self, X_cam: np.ndarray, distorted: bool = True) -> np.ndarray:
        """Pixels of camera-frame points (in front of the camera, ``z > 0``).

        Args:
            X_cam: (N, 3) camera-frame points.
            distorted: return distorted pixels (where they appear in the photo); else
                undistorted ones.

        Returns:
            (N, 2) pixels ``(u, v)``.

        >>> Camera(100.0, 50.0, 40.0).pixel_from_camera(np.array([[1.0, 2.0, 10.0]]))
        array([[60., 60.]])
        """
        X_cam = np.atleast_2d(np.asarray(X_cam, float))
        x = self.K @ X_cam.T
        uv = (x[:2] / x[2]).T
        return self.distort(uv) if distorted else uv

    def project(self, X: np.ndarray, distorted: bool = True) -> np.ndarray:
        """Pixels of world points: :meth:`pixel_from_camera` of :meth:`camera_from_world`.

        Args:
            X: (N, 3) world points (m).
            distorted: distorted pixels (as in the photo, default) or undistorted ones.

        Returns:
            (N, 2) pixels ``(u, v)``.
        """
        return self.pixel_from_camera(self.camera_from_world(X), distorted)

    def undistort(self, uv: np.ndarray) -> np.ndarray:
        """Undistorted pixels of distorted ones (same K).

        Args:
            uv: (N, 2) distorted pixels, as in the photo.

        Returns:
            (N, 2) undistorted pixels.

        >>> cam = Camera(1000.0, 500.0, 400.0, k1=-0.1, k2=0.01)
        >>> uv = np.array([[900.0, 100.0]])
        >>> bool(np.allclose(cam.distort(cam.undistort(uv)), uv, atol=1e-9))
        True
        """
        return undistort_pixels(uv, self.f, self.cx, self.cy, self.k1, self.k2)

    def distort(self, uv: np.ndarray) -> np.ndarray:
        """Distorted pixels (where they appear in the photo) of undistorted ones.

        Args:
            uv: (N, 2) undistorted pixels.

        Returns:
            (N, 2) distorted pixels.
        """
        return distort_pixels(uv, self.f, self.cx, self.cy, self.k1, self.k2)

    def ray_directions(self, uv: np.ndarray) -> np.ndarray:
        """World-frame unit directions of the rays through undistorted pixels.

        Args:
            uv: (N, 2) undistorted pixels.

        Returns:
            (N, 3) unit vectors ``R^T K^-1 (u, v, 1)`` normalised, world frame.

        >>> Camera(100.0, 50.0, 40.0).ray_directions(np.array([[50.0, 40.0]]))
        array([[0., 0., 1.]])
        """
        return ray_directions(uv, self.K, self.R)

    def vanishing_point(self, axis: str) -> np.ndarray:
        """Homogeneous undistorted pixel ``K R e_a`` (3,) of world axis ``"X"``, ``"Y"`` or
        ``"Z"`` (not normalised; at infinity when its third component is 0)."""
        out: np.ndarray = self.K @ self.R[:, "XYZ".index(axis)]
        return out
