"""sv3dvision geometry core: pure functions from image measurements to metric 3-D.

This package imports only numpy, scipy and OpenCV. It has no Qt, no pyvista and does no
file I/O, so it runs and is tested with no GUI installed.

Conventions (stated once here; every module follows them)
---------------------------------------------------------
Pixel frame
    ``(u, v)`` in pixels, origin at the *centre* of the top-left pixel (0-based), u to the
    right, v **down**. Pixel (col i, row j) has its centre at (i, j); the image spans
    ``[-0.5, W-0.5] x [-0.5, H-0.5]``. Positions in project files and on the canvas are
    *distorted* pixels (where things appear in the photo). The geometry works in
    *undistorted* pixels (the ideal pinhole image with the same K).
Homogeneous pixel points and lines
    A point ``x = (u, v, 1)``; a vanishing point is a homogeneous 3-vector ``h`` and is at
    infinity when ``h[2] == 0`` (a direction in the image). A line ``l = (a, b, c)`` holds the
    points with ``a u + b v + c = 0``.
Intrinsics
    ``K = [[f, 0, cx], [0, f, cy], [0, 0, 1]]``: square pixels, zero skew, focal length ``f``
    in pixels, principal point ``(cx, cy)`` in pixels.
Radial distortion (OpenCV's k1, k2 model)
    On normalised undistorted coordinates ``x_n = (u - cx) / f``, ``y_n = (v - cy) / f``:
    ``r^2 = x_n^2 + y_n^2``, ``x_d = x_n (1 + k1 r^2 + k2 r^4)`` (same for y),
    ``u_d = f x_d + cx``. Identical to ``cv2.projectPoints(..., distCoeffs=(k1, k2, 0, 0, 0))``.
    ``k1 < 0`` is barrel distortion.
Camera frame
    OpenCV: x right, y down, z forward along the optical axis.
World frame
    Metres, right-handed, **Z up**, the floor is the plane ``Z = 0``. X and Y are the two
    horizontal scene directions given by the X and Y vanishing points. Signs: +Z points up
    (its camera-frame direction has negative y); +X points away from the camera (positive
    camera z, or to the right when its VP is at infinity); ``Y = Z x X``. The world origin is
    chosen by the solver (see :mod:`sv3dvision.core.position`).
Rotation
    ``R`` is world-to-camera: ``X_cam = R (X_world - C)`` with ``C`` the camera centre in the
    world. Column ``a`` of ``R`` is the camera-frame direction of world axis ``a``, so the
    vanishing point of axis a is ``K R e_a``.
Units
    Metres, square metres, degrees in results; radians inside the maths.
Failures
    Solvers return errors and warnings as data (:class:`~sv3dvision.core.problems.Problem`);
    exceptions are for bugs.
"""

AXES = ("X", "Y", "Z")
