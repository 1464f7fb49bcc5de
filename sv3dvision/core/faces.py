"""Planar faces of the scene and their textures by rectification.

A *face* is a planar polygon of the scene (floor, a wall X = c or Y = c, another vertical
plane, a table top, a door) given by an ordered list of named points (their solved world
positions) or by explicit world vertices. Conventions are those of :mod:`sv3dvision.core`
(world Z up, metres; OpenCV camera; R world-to-camera; k1, k2 radial model).

Plane frame
    Each face gets an orthonormal frame ``(origin, e_u, e_v, n)``: ``n`` the unit normal
    turned towards the camera (the side the photo saw), ``e_u x e_v = n``. On a vertical
    plane ``e_v`` is world +Z (texture "up" is up); on a horizontal plane ``e_u`` is world +X.
    Plane coordinates ``(u, v)`` are metres: ``X = origin + u e_u + v e_v``.
Homography
    ``H = K R [e_u | e_v | origin - C]`` maps plane coordinates ``(u, v, 1)`` to homogeneous
    *undistorted* pixels; its third component is the depth along the optical axis (m).
Texture
    A rectified texture is an ``(h, w, 3)`` uint8 image of the face seen square-on: column
    ``i``, row ``j`` is the plane point ``u = u0 + (i + 0.5) / s``, ``v = v1 - (j + 0.5) / s``
    (rows go down the image, v goes up the plane) with ``s`` pixels per metre. Texture
    coordinates are OpenGL/VRML style: ``(0, 0)`` the bottom-left corner of the texture image,
    ``(1, 1)`` the top-right.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from .frames import distort_pixels, undistort_pixels
from .problems import GeometryError

# a face whose vertices leave its best plane by more than this share of its size is refused
PLANARITY_TOL = 1e-3
# normals within this angle (sine) of an axis are called axis-aligned (wall X/Y, horizontal)
AXIS_SINE = np.sin(np.radians(2.0))
# faces must stay this far in front of the camera (m), where the homography is well behaved
NEAR_M = 0.05
DEFAULT_MAX_TEXTURE_SIDE = 2048


@dataclass
class Face:
    """A planar polygon of the scene.

    id : name (unique within a scene). kind : "floor", "wall_X", "wall_Y", "vertical",
        "horizontal" or "plane" (informative; see :func:`classify_normal`).
    points : ordered point ids (their solved positions are the vertices), or empty when
        ``vertices`` gives the polygon directly (a proposed floor clipped to the photo).
    vertices : (N, 3) world vertices (m) when ``points`` is empty.
    texture : texture the face from the photo; else it is drawn in ``color``.
    color : (r, g, b) in [0, 1]; ``transparency`` in [0, 1] (VRML Material semantics).
    """

    id: str
    kind: str = "plane"
    points: tuple[str, ...] = ()
    vertices: np.ndarray | None = None
    texture: bool = True
    color: tuple[float, float, float] = (0.8, 0.8, 0.8)
    transparency: float = 0.0


@dataclass(frozen=True)
class PlaneFrame:
    """Orthonormal frame of a plane (see the module doc). All world, metres."""

    origin: np.ndarray
    e_u: np.ndarray
    e_v: np.ndarray
    n: np.ndarray

    def to_plane(self, X: np.ndarray) -> np.ndarray:
        """World points ``(N, 3)`` -> plane coordinates ``(N, 2)`` (orthogonal projection)."""
        d = np.atleast_2d(X) - self.origin
        return np.column_stack([d @ self.e_u, d @ self.e_v])

    def to_world(self, uv: np.ndarray) -> np.ndarray:
        """Plane coordinates ``(N, 2)`` -> world points ``(N, 3)``."""
        uv = np.atleast_2d(uv)
        return self.origin + uv[:, :1] * self.e_u + uv[:, 1:2] * self.e_v


@dataclass
class RectifiedFace:
    """A face's texture.

    texture : (h, w, 3) uint8 (same channel order as the photo given).
    valid : (h, w) bool, texels whose source pixel lies inside the photo.
    uv : (N, 2) texture coordinates of the polygon's vertices (see module doc).
    px_per_m : texels per metre. frame : the plane frame. H : plane-to-image homography.
    """

    texture: np.ndarray
    valid: np.ndarray
    uv: np.ndarray
    px_per_m: float
    frame: PlaneFrame
    H: np.ndarray
    extent: tuple[float, float, float, float] = field(
        default=(0.0, 0.0, 0.0, 0.0)
    )  # u0, u1, v0, v1


def _unit(v):
    return v / np.linalg.norm(v)


def fit_plane(X: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Least-squares plane of ``(N, 3)`` points: (centroid, unit normal, largest distance of
    a point from the plane in metres)."""
    X = np.asarray(X, float)
    c = X.mean(axis=0)
    _, _, vt = np.linalg.svd(X - c)
    n = vt[2]
    return c, n, float(np.max(np.abs((X - c) @ n)))


def planarity(X: np.ndarray) -> tuple[str, float]:
    """Whether the ``(N, 3)`` points (m, N >= 3) make a face: ``("collinear", 0.0)`` when
    they are on one line (or one point), ``("not_planar", dev)`` when a point is more than
    :data:`PLANARITY_TOL` of the face's size (largest distance from the centroid) off their
    best plane, else ``("planar", dev)``; ``dev`` is that largest distance, metres.

    >>> planarity([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.01]])[0]
    'not_planar'
    >>> planarity([[0, 0, 0], [1, 0, 0], [2, 0, 0]])
    ('collinear', 0.0)
    """
    X = np.asarray(X, float)
    size = float(np.max(np.linalg.norm(X - X.mean(axis=0), axis=1)))
    sv = np.linalg.svd(X - X.mean(axis=0), compute_uv=False)
    if size <= 0 or sv[1] < 1e-9 * max(sv[0], 1e-12):
        return "collinear", 0.0
    _, _, dev = fit_plane(X)
    return ("not_planar" if dev > PLANARITY_TOL * size else "planar"), dev


def plane_frame(
    X: np.ndarray, C: np.ndarray | None = None, *, check: bool = True, name: str = "face"
) -> PlaneFrame:
    """The plane frame of the polygon ``X`` (N >= 3, (N, 3) world); origin at ``X[0]``.

    ``n`` is turned towards the camera centre ``C`` when given (else up / towards +X).
    Raises GeometryError when the points are not planar or are degenerate.
    """
    X = np.asarray(X, float)
    if len(X) < 3:
        raise GeometryError("face_too_small", f'face "{name}" needs at least 3 vertices', name)
    c, n, _ = fit_plane(X)
    shape, dev = planarity(X)
    if shape == "collinear":
        raise GeometryError("face_degenerate", f'face "{name}": its vertices are collinear', name)
    if check and shape == "not_planar":
        raise GeometryError(
            "face_not_planar",
            f'face "{name}": its vertices are not on one plane '
            f"(a vertex is {dev * 1000:.1f} mm off the best plane)",
            name,
        )
    if C is not None:
        if n @ (np.asarray(C, float) - c) < 0:
            n = -n
    elif abs(n[2]) > AXIS_SINE:
        n = n * np.sign(n[2])
    elif n[0] < 0:
        n = -n
    z = np.array([0.0, 0.0, 1.0])
    if abs(n[2]) > np.cos(np.radians(45.0)):  # horizontal-ish: e_u along +X (or +Y)
        a = np.array([1.0, 0.0, 0.0])
        if np.linalg.norm(a - (a @ n) * n) < 0.5:
            a = np.array([0.0, 1.0, 0.0])
        e_u = _unit(a - (a @ n) * n)
        e_v = np.cross(n, e_u)
    else:  # vertical-ish: e_v is up
        e_v = _unit(z - (z @ n) * n)
        e_u = np.cross(e_v, n)
    return PlaneFrame(X[0].copy(), e_u, e_v, n)


def classify_normal(n: np.ndarray, offset: float | None = None) -> str:
    """Kind of plane with unit normal ``n``: "horizontal" ("floor" when ``offset`` ~ 0, the
    plane Z = offset), "wall_X" (a plane X = c), "wall_Y", "vertical" or "plane"."""
    n = np.abs(np.asarray(n, float))
    if n[2] > np.cos(AXIS_SINE):
        return "floor" if offset is not None and abs(offset) < 1e-6 else "horizontal"
    if n[2] < AXIS_SINE:
        if n[0] > np.cos(AXIS_SINE):
            return "wall_X"
        if n[1] > np.cos(AXIS_SINE):
            return "wall_Y"
        return "vertical"
    return "plane"


def face_polygon(face: Face, points_xyz: dict[str, np.ndarray]) -> np.ndarray:
    """World vertices ``(N, 3)`` of ``face``: its explicit vertices or its points' positions.

    Raises GeometryError naming the face for unknown or unsolved points.
    """
    if not face.points:
        if face.vertices is None:
            raise GeometryError("face_empty", f'face "{face.id}" has no points', face.id)
        return np.asarray(face.vertices, float).reshape(-1, 3)
    out = []
    for pid in face.points:
        X = points_xyz.get(pid)
        if X is None:
            raise GeometryError(
                "face_point_unknown",
                f'face "{face.id}": point "{pid}" has no 3-D position',
                face.id,
            )
        out.append(np.asarray(X, float))
    return np.array(out)


def plane_homography(frame: PlaneFrame, K: np.ndarray, R: np.ndarray, C: np.ndarray) -> np.ndarray:
    """``H = K R [e_u | e_v | origin - C]``: plane (u, v, 1) -> homogeneous undistorted pixels."""
    return K @ R @ np.column_stack([frame.e_u, frame.e_v, frame.origin - np.asarray(C, float)])


def apply_homography(H: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """``(N, 2)`` plane points -> ``(N, 2)`` pixels (requires a positive third component)."""
    uv = np.atleast_2d(uv)
    p = H @ np.vstack([uv.T, np.ones(len(uv))])
    return (p[:2] / p[2]).T


def homography_scale(H: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Pixels per metre ``(N,)`` of the plane's image at ``uv``: the largest singular value
    of the 2x2 Jacobian of the homography (the finest direction)."""
    out = []
    for u, v in np.atleast_2d(uv):
        p = H @ np.array([u, v, 1.0])
        J = (H[:2, :2] * p[2] - np.outer(p[:2], H[2, :2])) / p[2] ** 2
        out.append(np.linalg.svd(J, compute_uv=False)[0])
    return np.array(out)


def rectify_face(
    image: np.ndarray,
    polygon: np.ndarray,
    K: np.ndarray,
    R: np.ndarray,
    C: np.ndarray,
    k1: float = 0.0,
    k2: float = 0.0,
    px_per_m: float | str | None = "auto",
    max_side: int = DEFAULT_MAX_TEXTURE_SIDE,
    name: str = "face",
) -> RectifiedFace:
    """The texture of the planar ``polygon`` ((N, 3) world) seen square-on, sampled from the
    photo ``image`` ((H, W, 3) uint8, distorted as taken) through the camera (K, R, C, k1, k2).

    px_per_m : texels per metre, or "auto"/None: the photo's finest resolution on the face
        (largest scale of the homography over its vertices and centroid), so no detail of
        the photo is lost; then reduced, if needed, so the longer side is <= ``max_side``.
    Each texel is mapped plane -> undistorted pixel (the homography) -> distorted pixel (the
    k1, k2 model) and sampled bilinearly (cv2.remap); texels outside the photo are black
    and False in ``valid``. Raises GeometryError when the face is not in front of the camera.
    """
    image = np.asarray(image)
    if image.ndim != 3 or image.dtype != np.uint8:
        raise ValueError("image must be (H, W, C) uint8")
    frame = plane_frame(polygon, C, name=name)
    H = plane_homography(frame, K, R, C)
    uv_poly = frame.to_plane(polygon)
    depth = (H @ np.vstack([uv_poly.T, np.ones(len(uv_poly))]))[2]
    if np.any(depth < NEAR_M):
        raise GeometryError(
            "face_behind_camera", f'face "{name}" is not entirely in front of the camera', name
        )
    u0, v0 = uv_poly.min(axis=0)
    u1, v1 = uv_poly.max(axis=0)
    if px_per_m in (None, "auto"):
        probe = np.vstack([uv_poly, uv_poly.mean(axis=0)])
        s = float(np.max(homography_scale(H, probe)))
    else:
        s = float(px_per_m)
    if not np.isfinite(s) or s <= 0:
        raise ValueError("px_per_m must be positive")
    s = min(s, max_side / max(u1 - u0, v1 - v0))
    w = max(1, int(np.ceil((u1 - u0) * s)))
    h = max(1, int(np.ceil((v1 - v0) * s)))
    ii, jj = np.meshgrid(np.arange(w), np.arange(h))
    uu = u0 + (ii + 0.5) / s
    vv = v1 - (jj + 0.5) / s
    p = np.tensordot(H, np.stack([uu, vv, np.ones_like(uu)]), axes=1)
    und = np.stack([p[0] / p[2], p[1] / p[2]], axis=-1).reshape(-1, 2)
    f, cx, cy = K[0, 0], K[0, 2], K[1, 2]
    dist = distort_pixels(und, f, cx, cy, k1, k2).reshape(h, w, 2).astype(np.float32)
    mx, my = dist[..., 0], dist[..., 1]
    tex = cv2.remap(
        image, mx, my, interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0
    )
    Hh, Ww = image.shape[:2]
    valid = (mx >= -0.5) & (mx <= Ww - 0.5) & (my >= -0.5) & (my <= Hh - 0.5)
    uv = np.column_stack([(uv_poly[:, 0] - u0) * s / w, (uv_poly[:, 1] - (v1 - h / s)) * s / h])
    return RectifiedFace(tex, valid, uv, s, frame, H, (u0, u1, v0, v1))


# --- triangulation ----------------------------------------------------------------------


def triangulate_polygon(uv: np.ndarray) -> np.ndarray:
    """Triangles ``(N - 2, 3)`` (vertex indices, counter-clockwise in ``uv``) of a simple
    polygon ``(N, 2)`` by ear clipping; works for non-convex polygons such as an L-shaped
    floor."""
    uv = np.asarray(uv, float)
    n = len(uv)
    idx = list(range(n))
    area = 0.5 * np.sum(uv[:, 0] * np.roll(uv[:, 1], -1) - np.roll(uv[:, 0], -1) * uv[:, 1])
    if area < 0:
        idx.reverse()

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    tris = []
    guard = 0
    while len(idx) > 3 and guard < 10 * n * n:
        guard += 1
        m = len(idx)
        for k in range(m):
            i, j, l = idx[k - 1], idx[k], idx[(k + 1) % m]
            a, b, c = uv[i], uv[j], uv[l]
            if cross(a, b, c) <= 1e-15:
                continue  # reflex or flat vertex: not an ear
            inside = False
            for q in idx:
                if q in (i, j, l):
                    continue
                p = uv[q]
                if cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0:
                    inside = True
                    break
            if not inside:
                tris.append((i, j, l))
                idx.pop(k)
                break
        else:  # no ear found (self-intersecting or degenerate): fan the rest
            break
    for k in range(1, len(idx) - 1):
        tris.append((idx[0], idx[k], idx[k + 1]))
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


# --- clipping a plane to what the photo shows -------------------------------------------


def clip_polygon(poly: np.ndarray, a: np.ndarray, b: float) -> np.ndarray:
    """Sutherland–Hodgman: the part of the polygon ``(N, 2)`` where ``a . x + b >= 0``."""
    out = []
    n = len(poly)
    for k in range(n):
        p, q = poly[k], poly[(k + 1) % n]
        fp, fq = a @ p + b, a @ q + b
        if fp >= 0:
            out.append(p)
        if (fp >= 0) != (fq >= 0):
            t = fp / (fp - fq)
            out.append(p + t * (q - p))
    return np.array(out).reshape(-1, 2)


def visible_polygon(
    frame: PlaneFrame,
    bounds_uv: np.ndarray,
    K: np.ndarray,
    R: np.ndarray,
    C: np.ndarray,
    width: int,
    height: int,
    k1: float = 0.0,
    k2: float = 0.0,
    near: float = NEAR_M,
) -> np.ndarray:
    """The part of the convex region ``bounds_uv`` ((N, 2) plane coordinates) of a plane that
    is in front of the camera and inside the photo; ``(M, 2)`` plane coordinates (M may be 0).

    Each image edge is a line in undistorted pixels; with the depth positive, its side is
    a half-plane in plane coordinates (``l . H x >= 0``), so the clipping stays linear. With
    radial distortion the undistorted frame is not a rectangle; the edges are taken through
    the undistorted midpoints of the frame's sides (for barrel distortion, the innermost
    points of each side), so the region stays inside the photo.
    """
    H = plane_homography(frame, K, R, C)
    poly = np.asarray(bounds_uv, float)
    poly = clip_polygon(poly, H[2, :2], H[2, 2] - near)  # depth >= near
    f, cx, cy = K[0, 0], K[0, 2], K[1, 2]
    mids = np.array([[-0.5, cy], [width - 0.5, cy], [cx, -0.5], [cx, height - 0.5]])
    m = undistort_pixels(mids, f, cx, cy, k1, k2)
    lines = [
        np.array([1.0, 0.0, -m[0, 0]]),
        np.array([-1.0, 0.0, m[1, 0]]),
        np.array([0.0, 1.0, -m[2, 1]]),
        np.array([0.0, -1.0, m[3, 1]]),
    ]
    for l in lines:
        if len(poly) == 0:
            break
        g = l @ H
        poly = clip_polygon(poly, g[:2], g[2])
    return poly


# --- proposals ----------------------------------------------------------------------------


def _vertical_planes(specs, xyz) -> list[tuple[np.ndarray, float, list[str]]]:
    """Vertical planes the user's constraints name: (unit horizontal normal, offset, ids)."""
    planes = []
    for pid, p in specs.items():
        if pid not in xyz:
            continue
        through = (
            []
            if p.through is None
            else ([p.through] if isinstance(p.through, str) else list(p.through))
        )
        if any(q not in xyz for q in through):
            continue
        if p.on == "vertical":
            a, b = xyz[through[0]], xyz[through[1]]
            e = b[:2] - a[:2]
            if np.hypot(*e) < 1e-9:
                continue
            n = np.array([-e[1], e[0], 0.0]) / np.hypot(*e)
            planes.append((n, float(n @ a), [through[0], through[1], pid]))
        elif p.on in ("X", "Y"):
            n = np.array([1.0, 0.0, 0.0]) if p.on == "X" else np.array([0.0, 1.0, 0.0])
            planes.append((n, float(n @ xyz[through[0]]), [through[0], pid]))
    return planes


def _merge_planes(planes, tol_sine=AXIS_SINE, tol_m=0.02):
    merged: list[tuple[np.ndarray, float, list[str]]] = []
    for n, d, ids in planes:
        for k, (n2, d2, ids2) in enumerate(merged):
            s = 1.0 if n @ n2 > 0 else -1.0
            if abs(np.cross(n, n2)[2]) < tol_sine and abs(s * d - d2) < tol_m:
                merged[k] = (n2, d2, ids2 + [i for i in ids if i not in ids2])
                break
        else:
            merged.append((n, d, list(ids)))
    return merged


def _line_in_box(p: np.ndarray, t: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """End points of the part of the 2-D line ``p + s t`` inside the box [lo, hi], or None."""
    s0, s1 = -np.inf, np.inf
    for k in range(2):
        if abs(t[k]) < 1e-12:
            if not lo[k] - 1e-9 <= p[k] <= hi[k] + 1e-9:
                return None
            continue
        a, b = sorted(((lo[k] - p[k]) / t[k], (hi[k] - p[k]) / t[k]))
        s0, s1 = max(s0, a), min(s1, b)
    if not s1 - s0 > 1e-6:
        return None
    return p + s0 * t, p + s1 * t


def propose_faces(
    points_xyz: dict[str, np.ndarray],
    specs: dict,
    K: np.ndarray,
    R: np.ndarray,
    C: np.ndarray,
    width: int,
    height: int,
    k1: float = 0.0,
    k2: float = 0.0,
    polygons: dict[str, list[str]] | None = None,
) -> list[Face]:
    """Proposed faces for the user to confirm: the floor, the main walls and the planar
    polygons the user already measured (area measurements), from the solved points.

    points_xyz : {id: (3,) world} solved points. specs : {id: PointSpec} their constraints.
    polygons : {id: [point ids]} planar polygons (e.g. area measurements) to offer as faces.

    * Extent: the horizontal box spanned by the solved points and the camera's foot point;
      the scene beyond the outermost points is not known to be floor or wall.
    * Floor: that box on Z = 0, clipped to what the photo shows (below the horizon, inside
      the frame) — :func:`visible_polygon`.
    * Walls: the vertical planes named by the constraints ("vertical" through two points,
      "X"/"Y" through a point), merged when coincident; for each direction of normal only
      the plane farthest from the camera is a wall (nearer parallel planes are furniture
      fronts). A wall spans the box horizontally and Z from 0 to the highest solved point
      (the camera height when no point is above the floor), clipped to the photo.
    * Polygons: offered as their own faces unless coplanar with a floor or wall proposed.
    Everything proposed is a convex polygon in front of the camera; nothing is invented
    outside the photo.
    """
    xyz = {k: np.asarray(v, float) for k, v in points_xyz.items() if v is not None}
    C = np.asarray(C, float)
    faces: list[Face] = []
    if not xyz:
        return faces
    P = np.array(list(xyz.values()))
    lo = np.minimum(P[:, :2].min(axis=0), C[:2])
    hi = np.maximum(P[:, :2].max(axis=0), C[:2])
    z_top = float(P[:, 2].max())
    if z_top < 1e-6:
        z_top = float(C[2])
    box = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    planes_done: list[tuple[np.ndarray, float]] = []

    floor_pts = [k for k, s in specs.items() if getattr(s, "on", None) == "floor" and k in xyz]
    if floor_pts and C[2] > 0:
        frame = PlaneFrame(
            np.array([lo[0], lo[1], 0.0]),
            np.array([1.0, 0, 0]),
            np.array([0, 1.0, 0]),
            np.array([0, 0, 1.0]),
        )
        poly = visible_polygon(frame, box - lo, K, R, C, width, height, k1, k2)
        if len(poly) >= 3:
            faces.append(Face("floor", "floor", vertices=frame.to_world(poly)))
            planes_done.append((np.array([0, 0, 1.0]), 0.0))

    walls = []
    for n, d, ids in _merge_planes(_vertical_planes(specs, xyz)):
        if n @ C > d:  # orient n away from the camera: its distance d - n.C is positive
            n, d = -n, -d
        walls.append((n, d, d - n @ C))
    for i, (n, d, dist) in enumerate(walls):
        if any(n2 @ n > np.cos(AXIS_SINE) and dist2 > dist + 1e-9 for n2, _, dist2 in walls):
            continue  # a farther parallel plane is the wall; this one is furniture
        span = _line_in_box(n[:2] * d, np.array([-n[1], n[0]]), lo, hi)
        if span is None:
            continue
        a, b = span
        n_face = -n  # towards the camera
        e_v = np.array([0.0, 0.0, 1.0])
        e_u = np.cross(e_v, n_face)
        origin = np.array([a[0], a[1], 0.0])
        frame = PlaneFrame(origin, e_u, e_v, n_face)
        ub = float((np.array([b[0], b[1], 0.0]) - origin) @ e_u)
        u_lo, u_hi = min(0.0, ub), max(0.0, ub)
        rect = np.array([[u_lo, 0.0], [u_hi, 0.0], [u_hi, z_top], [u_lo, z_top]])
        poly = visible_polygon(frame, rect, K, R, C, width, height, k1, k2)
        if len(poly) < 3:
            continue
        kind = classify_normal(n)
        if kind == "wall_X":
            fid = f"wall_X={round(d / n[0], 3) + 0.0:+.3f}"
        elif kind == "wall_Y":
            fid = f"wall_Y={round(d / n[1], 3) + 0.0:+.3f}"
        else:
            kind, fid = "vertical", f"wall_{i}"
        faces.append(Face(fid, kind, vertices=frame.to_world(poly)))
        planes_done.append((n, d))

    for pid, ids in (polygons or {}).items():
        if len(ids) < 3 or any(q not in xyz for q in ids):
            continue
        X = np.array([xyz[q] for q in ids])
        c, n, dev = fit_plane(X)
        size = float(np.max(np.linalg.norm(X - c, axis=1)))
        if size <= 0 or dev > PLANARITY_TOL * size:
            continue
        d = float(n @ c)
        if any(
            abs(n @ n2) > np.cos(AXIS_SINE) and abs(np.sign(n @ n2) * d - d2) < 0.02
            for n2, d2 in planes_done
        ):
            continue  # already part of a floor or wall face
        faces.append(
            Face(pid, classify_normal(n, d if abs(n[2]) > 0.9 else None), points=tuple(ids))
        )
    return faces
