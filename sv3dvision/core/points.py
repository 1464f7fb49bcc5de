"""Constrained 3-D points from image points (collinearity, the paper's Eq. 7).

A clicked image point defines the ray ``X(t) = C + t d`` with ``d = R^T K^-1 x`` (world
frame, ``x`` the undistorted homogeneous pixel). One constraint picks the point on the ray:

========================  ==============================================================
``floor``                  plane Z = 0
``known``                  a control point: the world position is given (not on the ray)
``vertical_line`` (Q)      the vertical line through Q: the ray point horizontally nearest
                           to it, lifted onto the line (heights above Q)
``vertical`` (A, B)        the vertical plane through A and B (a wall)
``horizontal`` / ``Z`` (Q) the plane Z = Q_z (a table top)
``X`` / ``Y`` (Q)          the plane X = Q_x / Y = Q_y
========================  ==============================================================
"""

from __future__ import annotations

import math
from collections import ChainMap
from collections.abc import Iterable, MutableMapping

import numpy as np

from .problems import GeometryError
from .scene import PointSpec

# a ray closer than this (sine of the angle) to being parallel to its plane is refused
PARALLEL_EPS = 1e-6
# the normals of the planes X, Y, Z = const (shared: never written to)
_EX, _EY, _EZ = np.eye(3)


def ray_directions(uv_undistorted: np.ndarray, K: np.ndarray, R: np.ndarray) -> np.ndarray:
    """The world-frame directions of the rays through pixels: ``d = unit(R^T K^-1 (u, v, 1))``.

    Args:
        uv_undistorted: ``(N, 2)`` undistorted pixels.
        K: ``(3, 3)`` intrinsic matrix (pixels).
        R: ``(3, 3)`` rotation world -> camera (``X_cam = R (X_world - C)``).

    Returns:
        ``(N, 3)`` unit directions in the world frame (Z up), from the camera centre.
    """
    uv = np.atleast_2d(np.asarray(uv_undistorted, float))
    xh = np.column_stack([uv, np.ones(len(uv))])
    d = (R.T @ np.linalg.solve(K, xh.T)).T
    out: np.ndarray = d / np.linalg.norm(d, axis=1, keepdims=True)
    return out


def dependency_order(points: dict[str, PointSpec]) -> list[str]:
    """Point ids ordered so every point comes after the points it is constructed from.

    Raises GeometryError naming the point for missing references and cycles.
    """
    order: list[str] = []
    state: dict[str, int] = {}

    def visit(pid: str, chain: list[str]) -> None:
        if state.get(pid) == 2:
            return
        if state.get(pid) == 1:
            cyc = " -> ".join(chain[chain.index(pid) :] + [pid])
            raise GeometryError(
                "constraint_cycle", f"the point constraints form a cycle: {cyc}", pid
            )
        state[pid] = 1
        for q in _through(points[pid]):
            if q not in points:
                raise GeometryError(
                    "missing_point", f'point "{pid}" refers to an unknown point "{q}"', pid
                )
            visit(q, chain + [pid])
        state[pid] = 2
        order.append(pid)

    for pid in points:
        visit(pid, [])
    return order


def descendants(points: dict[str, PointSpec], order: list[str]) -> dict[str, list[str]]:
    """{id: the id and every point constructed from it, directly or not, in ``order``}."""
    children: dict[str, list[str]] = {pid: [] for pid in points}
    for pid in order:
        for q in _through(points[pid]):
            children[q].append(pid)
    rank = {pid: i for i, pid in enumerate(order)}
    out = {}
    for pid in order:
        seen, stack = {pid}, [pid]
        while stack:
            for c in children[stack.pop()]:
                if c not in seen:
                    seen.add(c)
                    stack.append(c)
        out[pid] = sorted(seen, key=rank.__getitem__)
    return out


def ancestors(points: dict[str, PointSpec], ids: Iterable[str]) -> set[str]:
    """``ids`` and every point they are constructed from, directly or not."""
    out: set[str] = set()
    stack = list(ids)
    while stack:
        q = stack.pop()
        if q not in out:
            out.add(q)
            stack.extend(_through(points[q]))
    return out


def _through(p: PointSpec) -> list[str]:
    if p.through is None:
        return []
    return [p.through] if isinstance(p.through, str) else list(p.through)


def intersect_plane(
    C: np.ndarray, d: np.ndarray, n: np.ndarray, offset: float, pid: str
) -> np.ndarray:
    """Where the ray ``C + t d`` meets the plane ``n . X = offset``.

    Args:
        C: ``(3,)`` camera centre, world metres; d: ``(3,)`` world ray direction.
        n: ``(3,)`` plane normal (world); offset: the plane's ``n . X`` (metres when ``n`` is
            a unit vector); pid: the point's id, named in a refusal.

    Returns:
        ``(3,)`` world position (metres).

    Raises:
        GeometryError: the ray is parallel to the plane, or meets it behind the camera.
    """
    den = n @ d
    if abs(den) < PARALLEL_EPS * math.sqrt(n @ n):
        raise GeometryError(
            "ray_parallel", f'the ray of point "{pid}" is parallel to its plane', pid
        )
    t = (offset - n @ C) / den
    if t <= 0:
        raise GeometryError(
            "behind_camera",
            f'point "{pid}" would lie behind the camera on its plane '
            "(for a floor point: it is above the horizon)",
            pid,
        )
    out: np.ndarray = C + t * d
    return out


def point_on_vertical_line(C: np.ndarray, d: np.ndarray, q: np.ndarray, pid: str) -> np.ndarray:
    """The point of the vertical line through ``q`` nearest the ray, horizontally (a height).

    Args:
        C: ``(3,)`` camera centre, world metres; d: ``(3,)`` world ray direction.
        q: ``(3,)`` a world point of the vertical line (its foot); pid: named in a refusal.

    Returns:
        ``(3,)`` world position ``(q_x, q_y, C_z + t d_z)``, metres, Z up.

    Raises:
        GeometryError: the ray is vertical, or the point would lie behind the camera.
    """
    dh = d[:2]
    nh = dh @ dh
    if nh < PARALLEL_EPS**2:
        raise GeometryError(
            "ray_parallel", f'the ray of point "{pid}" is vertical: no height can be read', pid
        )
    t = ((q[:2] - C[:2]) @ dh) / nh
    if t <= 0:
        raise GeometryError("behind_camera", f'point "{pid}" would lie behind the camera', pid)
    return np.array([q[0], q[1], C[2] + t * d[2]])


def reconstruct_points(
    C: np.ndarray,
    rays: dict[str, np.ndarray],
    points: dict[str, PointSpec],
    order: list[str],
    known_xyz: dict[str, np.ndarray] | None = None,
    base: dict[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """World positions of the points ``order`` for a camera centre ``C``.

    Args:
        C: ``(3,)`` camera centre, world metres (Z up, floor Z = 0).
        rays: ``{id: (3,)}`` world ray direction of each point's click.
        points: the point specs (constraints) by id.
        order: the ids to build, each after those it is constructed from
            (:func:`dependency_order`).
        known_xyz: ``{id: (3,)}`` positions of ``known`` points (default: their spec).
        base: positions of the points those in ``order`` are constructed from, when
            ``order`` rebuilds a few points only (not copied).

    Returns:
        ``{id: (3,)}`` world positions in metres of the points of ``order`` (only those,
        also with ``base``).

    Raises:
        GeometryError: an impossible construction (parallel ray, behind the camera, an
            unknown constraint), naming the point.
    """
    known_xyz = known_xyz or {}
    built: dict[str, np.ndarray] = {}  # what this call constructs (writes land here)
    X: MutableMapping[str, np.ndarray] = built if base is None else ChainMap(built, base)
    for pid in order:
        p = points[pid]
        d = rays[pid]
        on = p.on
        if on == "floor":
            X[pid] = intersect_plane(C, d, _EZ, 0.0, pid)
        elif on == "known":
            X[pid] = np.asarray(known_xyz.get(pid, p.xyz), float)
        elif on == "vertical_line":
            X[pid] = point_on_vertical_line(C, d, X[_through(p)[0]], pid)
        elif on == "vertical":
            a, b = (X[q] for q in _through(p))
            e = b[:2] - a[:2]
            if np.hypot(*e) < 1e-12:
                raise GeometryError(
                    "degenerate_wall",
                    f'point "{pid}": the two points of its wall are on one vertical line',
                    pid,
                )
            n = np.array([-e[1], e[0], 0.0])
            X[pid] = intersect_plane(C, d, n, n @ a, pid)
        elif on in ("horizontal", "Z"):
            q = X[_through(p)[0]]
            X[pid] = intersect_plane(C, d, _EZ, q[2], pid)
        elif on == "X":
            q = X[_through(p)[0]]
            X[pid] = intersect_plane(C, d, _EX, q[0], pid)
        elif on == "Y":
            q = X[_through(p)[0]]
            X[pid] = intersect_plane(C, d, _EY, q[1], pid)
        else:
            raise GeometryError("bad_constraint", f'point "{pid}": unknown constraint "{on}"', pid)
    return built


def project_points(X: np.ndarray, K: np.ndarray, R: np.ndarray, C: np.ndarray) -> np.ndarray:
    """Pinhole projection of world points: ``x ~ K R (X - C)``.

    Args:
        X: ``(N, 3)`` world points, metres; K: ``(3, 3)`` intrinsics (pixels);
        R: ``(3, 3)`` rotation world -> camera; C: ``(3,)`` camera centre, world metres.

    Returns:
        ``(N, 2)`` undistorted pixels (u right, v down).
    """
    Xc = R @ (np.atleast_2d(X) - C).T
    x = K @ Xc
    out: np.ndarray = (x[:2] / x[2]).T
    return out
