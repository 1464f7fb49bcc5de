"""Where the 3-D view looks from: the solved camera's own view, a view along a world axis,
and the overview framing the model (:func:`view_overview`, fitted by :func:`fit_view`).

Frames: world metres, Z up (see :mod:`sv3dvision.core`); the plotter's camera is VTK's
(position, focal point, up vector, vertical view angle in degrees).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.solve import Solution
from .callouts import CALLOUT_GAP_PX

if TYPE_CHECKING:
    from .scene3d import SceneItem

# the overview's eye: behind the solved camera (in units of the model's size), a little aside
OVERVIEW_BACK, OVERVIEW_SIDE = 1.1, 0.35
# the overview keeps room beside the model for the values unless that makes it this much smaller
MAX_SHRINK_FOR_LABELS = 1.6


def solved_points(solution: Solution | None) -> dict[str, np.ndarray]:
    """``{id: (3,) world}`` of the points the solution placed in 3-D."""
    if solution is None:
        return {}
    return {
        pid: np.asarray(p.xyz, float) for pid, p in solution.points.items() if p.xyz is not None
    }


def scene_extent(solution: Solution | None) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper world corners (m) of the points and the camera centre."""
    pts = list(solved_points(solution).values())
    if solution is not None and solution.camera is not None and solution.camera.C is not None:
        pts.append(np.asarray(solution.camera.C, float))
    if not pts:
        return np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 1.0])
    P = np.array(pts)
    return P.min(axis=0), P.max(axis=0)


def view_from_camera(plotter: Any, solution: Solution) -> None:
    """Put the plotter's camera at the solved camera: same centre, optical axis, image up
    and vertical field of view, so the 3-D scene lines up with the photo."""
    cam = solution.camera
    assert cam is not None, "the camera's view needs a solved camera"
    C = np.asarray(cam.C, float)
    forward = cam.R.T @ np.array([0.0, 0.0, 1.0])
    up = -(cam.R.T @ np.array([0.0, 1.0, 0.0]))  # image y is down
    plotter.camera.parallel_projection = False
    plotter.camera.position = tuple(C)
    plotter.camera.focal_point = tuple(C + forward)
    plotter.camera.up = tuple(up)
    plotter.camera.view_angle = float(np.degrees(2 * np.arctan(0.5 * solution.height / cam.f)))
    plotter.camera.clipping_range = (0.01, 1000.0)


def view_along_axis(plotter: Any, axis: str, solution: Solution | None) -> None:
    """Look along world ``axis`` ("X", "Y", "Z" from above, or "-X" ... from the other side)
    at the whole scene, in parallel projection (true proportions, verticals stay vertical)."""
    sign = -1.0 if axis.startswith("-") else 1.0
    k = "XYZ".index(axis[-1])
    lo, hi = scene_extent(solution)
    centre = 0.5 * (lo + hi)
    dist = 3.0 * max(float(np.max(hi - lo)), 1.0)
    d = np.zeros(3)
    d[k] = sign
    plotter.camera.focal_point = tuple(centre)
    plotter.camera.position = tuple(centre - dist * d) if k != 2 else tuple(centre + dist * d)
    plotter.camera.up = (0.0, 1.0, 0.0) if k == 2 else (0.0, 0.0, 1.0)
    plotter.camera.parallel_projection = True
    plotter.reset_camera(bounds=(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]))


MODEL_ITEMS = ("points", "measurement:", "face:")  # what the photo shows, reconstructed


def model_points(items: list[SceneItem]) -> np.ndarray:
    """Every point of the reconstructed model ``(N, 3)``: the solved points, the measured
    segments and polygons, the faces. Not the floor grid, the axes or the camera: the
    overview frames the model so it fills the view (the camera is shown by its own view).
    All of :func:`scene_points` when the scene has no model."""
    pts = [
        np.asarray(data.points, float).reshape(-1, 3)
        for name, data, _ in items
        if name.startswith(MODEL_ITEMS) and data is not None and data.n_points
    ]
    return np.vstack(pts) if pts else scene_points(items)


def scene_points(items: list[SceneItem]) -> np.ndarray:
    """Every point of the scene's objects ``(N, 3)`` (vertices of the meshes and lines, the
    anchors of the labels): what a view of the whole scene must show."""
    pts = [
        np.asarray(data.points, float).reshape(-1, 3)
        for _, data, _ in items
        if data is not None and data.n_points
    ]
    return np.vstack(pts) if pts else np.zeros((0, 3))


def fit_view(
    plotter: Any,
    points: np.ndarray,
    margin: float = 0.08,
    reserve_px: tuple[float, float] = (0.0, 0.0),
) -> float:
    """Move the plotter's (perspective) camera along and across its viewing direction, the
    direction and the up vector kept, so that every one of ``points`` (N, 3) is seen inside
    the render window with ``margin`` (a fraction of the half-width and half-height) to
    spare, whatever the window's aspect ratio, and the scene is centred.

    VTK's reset_camera fits a bounding sphere, which leaves a short wide window (the dock)
    cropped or mostly empty; this fits the points themselves. The distance is solved in
    closed form for a given centre (each point must satisfy |x| <= (D + z) tan(half-angle)),
    the centre is moved so the extreme points are symmetric on screen, and the distance is
    solved again, so the last step always leaves every point inside. Returns the distance
    from the camera to the new focal point (the smaller, the larger the scene on screen).
    ``reserve_px`` (x, y): pixels kept free besides the margin at the left and right, and at
    the top and bottom (room for :class:`Callouts`)."""
    P = np.asarray(points, float).reshape(-1, 3)
    P = P[np.all(np.isfinite(P), axis=1)]
    if not len(P):
        return float("nan")
    cam = plotter.camera
    pos, fp = np.asarray(cam.position, float), np.asarray(cam.focal_point, float)
    d = fp - pos
    d = d / (np.linalg.norm(d) or 1.0)
    up = np.asarray(cam.up, float)
    up = up - (up @ d) * d
    up = up / (np.linalg.norm(up) or 1.0)
    right = np.cross(d, up)
    aspect = float(plotter.renderer.GetTiledAspectRatio()) or 1.0
    W, H = plotter.renderer.GetSize()
    keep_x = max(1.0 - 2.0 * reserve_px[0] / W, 0.05) if W else 1.0
    keep_y = max(1.0 - 2.0 * reserve_px[1] / H, 0.05) if H else 1.0
    ty = np.tan(0.5 * np.radians(cam.view_angle)) * (1.0 - margin) * keep_y
    tx = np.tan(0.5 * np.radians(cam.view_angle)) * aspect * (1.0 - margin) * keep_x
    c = 0.5 * (P.min(axis=0) + P.max(axis=0))

    def distance(c: np.ndarray) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
        rel = P - c
        x, y, z = rel @ right, rel @ up, rel @ d
        return float(max(np.max(np.abs(x) / tx - z), np.max(np.abs(y) / ty - z))), x, y, z

    def centred_shift(a: np.ndarray, depth: np.ndarray) -> float:
        # s such that the extreme points of (a - s) / depth are symmetric about 0 (bisection:
        # max((a - s) / depth) + min((a - s) / depth) decreases with s)
        lo, hi = float(a.min()), float(a.max())
        for _ in range(40):
            s = 0.5 * (lo + hi)
            t = (a - s) / depth
            if t.max() + t.min() > 0:
                lo = s
            else:
                hi = s
        return 0.5 * (lo + hi)

    for _ in range(3):
        D, x, y, z = distance(c)
        depth = np.maximum(D + z, 1e-9)
        c = c + centred_shift(x, depth) * right + centred_shift(y, depth) * up
    D, _, _, z = distance(c)
    D = max(D, 1e-3 - float(z.min()))  # every point in front of the camera
    cam.focal_point = tuple(c)
    cam.position = tuple(c - D * d)
    cam.up = tuple(up)
    plotter.renderer.ResetCameraClippingRange()
    return float(D)


def view_overview(
    plotter: Any, solution: Solution | None, points: np.ndarray | None = None
) -> None:
    """An oblique view from behind and above the solved camera, framing the whole scene:
    where the photo was taken from and what it shows, at a glance. ``points`` (N, 3) are
    what must be seen (:func:`scene_points` of the scene shown); by default the solved
    points and the camera centre.

    In a short wide window (the dock at the bottom) a view from high above is limited by
    the height; a lower one shows the scene larger: the highest of a few elevations that
    shows it within 10 % of the largest is taken."""
    plotter.camera.parallel_projection = False
    if points is None or not len(points):
        lo, hi = scene_extent(solution)
        points = np.array(
            [[a, b, c] for a in (lo[0], hi[0]) for b in (lo[1], hi[1]) for c in (lo[2], hi[2])]
        )
    points = np.asarray(points, float).reshape(-1, 3)
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    span = max(float(np.linalg.norm(np.ptp(points, axis=0))), 1.0)
    cam = solution.camera if solution is not None else None
    if cam is not None and cam.C is not None:
        back = np.asarray(cam.C, float) - centre
        back[2] = 0.0
        back = back / (np.linalg.norm(back) or 1.0)
        side = np.cross([0.0, 0.0, 1.0], back)
        eyes = [
            centre + span * (OVERVIEW_BACK * back + OVERVIEW_SIDE * side + np.array([0.0, 0.0, up]))
            for up in (0.9, 0.6, 0.4)
        ]
    else:
        eyes = [centre + span * np.array([-1.0, -1.0, 1.0])]

    def fits(reserve: tuple[float, float]) -> list[float]:
        out = []
        for eye in eyes:
            plotter.camera.focal_point = tuple(centre)
            plotter.camera.position = tuple(eye)
            plotter.camera.up = (0.0, 0.0, 1.0)
            out.append(fit_view(plotter, points, reserve_px=reserve))
        return out

    # room for the callouts beside the model (two columns) or above and below it (two
    # stacks), whichever leaves the model larger; none when either would shrink it too much
    reserves = [(0.0, 0.0)]
    callouts = getattr(plotter.renderer, "_sv3d_callouts", None)
    if callouts is not None and callouts.texts:
        size = callouts.sizes()
        rows = int(np.ceil(len(size) / 2))
        reserves += [
            (float(size[:, 0].max()) + CALLOUT_GAP_PX, 0.0),
            (0.0, rows * float(size[:, 1].max() + 2.0) + CALLOUT_GAP_PX),
        ]
    tried = [(reserve, fits(reserve)) for reserve in reserves]
    best_free = min(tried[0][1])
    roomy = [t for t in tried[1:] if min(t[1]) <= MAX_SHRINK_FOR_LABELS * best_free]
    reserve, D = min(roomy, key=lambda t: min(t[1])) if roomy else tried[0]
    best = min(D)
    chosen = next(k for k, d in enumerate(D) if d <= 1.1 * best)
    plotter.camera.focal_point = tuple(centre)
    plotter.camera.position = tuple(eyes[chosen])
    plotter.camera.up = (0.0, 0.0, 1.0)
    fit_view(plotter, points, reserve_px=reserve)
