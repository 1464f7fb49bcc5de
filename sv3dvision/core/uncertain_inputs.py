"""The uncertain inputs of a solve and the camera as a function of them.

A solve's first-order propagation (:mod:`.solve`, :mod:`.uncertainty`) differentiates the
outputs with respect to ``theta``: the tangent parameters of each vanishing point, k1/k2 with
their σ, a given camera's (f, cx, cy, k1, k2), a focal length prior, an assumed principal
point, every click, reference length and control point. :func:`input_blocks` lays ``theta``
out with its covariance; :func:`camera_function` maps it to the camera (intrinsics and
rotation), which every output depends on.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from .calibration import assumed_pp_sigma, camera_from_vps, pp_is_assumed
from .camera import Camera
from .propagation import Layout
from .scene import CameraPrior, PointSpec, SceneInputs
from .uncertainty import CAMERA_BLOCKS, InputBlocks
from .vanishing import VanishingPoint, homogeneous_pixel_vp


def input_blocks(
    inp: SceneInputs,
    vps: dict[str, VanishingPoint],
    mode: str,
    points: dict[str, PointSpec],
    controls: list[str],
) -> InputBlocks:
    """The uncertain inputs theta of a solve, with their covariances and steps.

    Args:
        inp: the scene (image size in px, clicks σ in px, references in m).
        vps: the fitted vanishing points by axis; each gives a 2-parameter tangent block.
        mode: the calibration mode ("3vp", "2vp" or "known").
        points: the points kept for the solve, by id.
        controls: ids of the control points (known xyz, world m, Z up).

    Returns:
        :class:`~sv3dvision.core.uncertainty.InputBlocks`: camera blocks first (VPs,
        k1/k2 with σ, a whitened given camera, a focal prior, an assumed principal point),
        then each click (2, distorted px), each reference length (1, m) and each control
        point's xyz (3, m).
    """
    prior = inp.camera
    blocks = InputBlocks()
    for a in vps:
        blocks.add(("vp", a), vps[a].cov_tangent, 1e-7)
    if _intrinsics_factor(prior) is not None:
        # a calibrated camera (a profile): (f, cx, cy, k1, k2) with their full covariance,
        # whitened (theta = L^-1 delta, cov I) so that one step suits px and k alike
        blocks.add(("intrinsics",), np.eye(5), 1e-3)
    elif prior.k_sigma is not None and _k_uncertain(prior):
        blocks.add(("k",), np.diag(np.square(prior.k_sigma)), 1e-7)
    f, sf = prior.focal_px, prior.focal_sigma_px
    if _focal_uncertain(prior) and f is not None and sf is not None:  # a prior (EXIF), its σ
        blocks.add(("focal",), np.array([[sf**2]]), 1e-4 * f)
    if pp_is_assumed(prior, mode):
        blocks.add(("pp",), np.eye(2) * assumed_pp_sigma(inp.width, inp.height) ** 2, 1e-3)
    for pid in points:
        blocks.add(("click", pid), np.eye(2) * inp.point_sigma_px**2, 1e-4)
    for i, r in enumerate(inp.references):
        blocks.add(("length", i), np.array([[r.sigma**2]]), 1e-6 * max(abs(r.length), 1e-3))
    for pid in controls:
        sx = points[pid].sigma_xyz or (0.0, 0.0, 0.0)
        blocks.add(("control", pid), np.diag(np.square(sx)), 1e-6)
    return blocks


def _k_uncertain(prior: CameraPrior) -> bool:
    return prior.k_sigma is not None and any(s > 0 for s in prior.k_sigma)


def _focal_uncertain(prior: CameraPrior) -> bool:
    return (
        prior.intrinsics_cov is None and prior.focal_px is not None and bool(prior.focal_sigma_px)
    )


def _intrinsics_factor(prior: CameraPrior) -> np.ndarray | None:
    """L with L L^T = the given camera's (5, 5) covariance of (f, cx, cy, k1, k2) (a
    profile's), or None. A symmetric square root: it also takes a singular covariance."""
    if prior.intrinsics_cov is None or prior.focal_px is None or prior.principal_point is None:
        return None
    C = np.asarray(prior.intrinsics_cov, float)
    w, V = np.linalg.eigh(0.5 * (C + C.T))
    L: np.ndarray = (V * np.sqrt(np.clip(w, 0.0, None))) @ V.T
    return L


def _given_camera(
    prior: CameraPrior, lay: Layout, theta: np.ndarray
) -> tuple[CameraPrior, np.ndarray]:
    """The prior with the given camera's values moved by the ``("intrinsics",)`` or
    ``("focal",)`` block of ``theta``, and the shift of (k1, k2) (zero without a profile)."""
    dk = np.zeros(2)
    if ("intrinsics",) in lay:
        L = _intrinsics_factor(prior)
        # the block is in theta only when the prior has its factor (input_blocks)
        assert L is not None and prior.focal_px is not None and prior.principal_point is not None
        d = L @ lay.block(theta, ("intrinsics",))
        cx, cy = prior.principal_point
        return replace(
            prior, focal_px=prior.focal_px + d[0], principal_point=(cx + d[1], cy + d[2])
        ), d[3:5]
    if ("focal",) in lay:
        assert prior.focal_px is not None
        return replace(prior, focal_px=prior.focal_px + lay.block(theta, ("focal",))[0]), dk
    return prior, dk


def camera_function(
    inp: SceneInputs,
    vps: dict[str, VanishingPoint],
    mode: str,
    sensitivity: dict[str, np.ndarray],
    lay: Layout,
) -> Callable[[np.ndarray], Camera]:
    """The camera as a function of the uncertain inputs.

    Args:
        inp: the scene (image size in px, the camera prior).
        vps: the fitted vanishing points by axis (``theta``'s ``("vp", axis)`` blocks move
            them along their tangent basis).
        mode: the calibration mode ("3vp", "2vp" or "known").
        sensitivity: by axis, the (2, 5) change of a VP's tangent parameters per change of
            (f, cx, cy, k1, k2) that undistorted its lines (:func:`undistortion_sensitivity`).
        lay: the layout of ``theta`` (:func:`input_blocks`).

    Returns:
        ``theta (lay.size,) -> Camera`` (f, cx, cy in px, R world-to-camera, k1, k2; no
        centre), cached on the camera blocks of ``theta``: the other inputs' columns reuse
        it.
    """
    W, H, prior = inp.width, inp.height, inp.camera
    axes = list(vps)
    c0 = camera_from_vps({a: vps[a].h for a in axes}, W, H, prior, mode).camera
    K0 = np.array([c0.f, c0.cx, c0.cy])
    cam_index = lay.indices([n for n in lay if n[0] in CAMERA_BLOCKS])
    cache: dict[bytes, Camera] = {}

    def camera(theta: np.ndarray) -> Camera:
        given, dk = _given_camera(prior, lay, theta)
        if ("k",) in lay:
            dk = lay.block(theta, ("k",))
        k1, k2 = prior.k1 + dk[0], prior.k2 + dk[1]
        dK = np.zeros(3)
        for _ in range(8):  # fixed point K = h(VP(K)) when lines were undistorted with K
            hs: dict[str, np.ndarray] = {}
            for a in axes:
                d = lay.block(theta, ("vp", a))
                G = sensitivity.get(a)
                if G is not None:
                    d = d + G[:, :3] @ dK + G[:, 3:] @ dk
                hs[a] = homogeneous_pixel_vp(vps[a].perturbed(d), vps[a].T)
            off = lay.block(theta, ("pp",)) if ("pp",) in lay else None
            c = camera_from_vps(hs, W, H, given, mode, off).camera
            new = np.array([c.f, c.cx, c.cy]) - K0
            if not sensitivity or np.max(np.abs(new - dK)) < 1e-12 * K0[0]:
                break
            dK = new
        return replace(c, k1=k1, k2=k2)

    def camera_of(theta: np.ndarray) -> Camera:
        key = theta[cam_index].tobytes()
        if key not in cache:
            if len(cache) > 4:
                cache.clear()
            cache[key] = camera(theta)
        return cache[key]

    return camera_of
