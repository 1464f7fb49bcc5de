"""Synthetic ground truth for core tests: a box room seen by a known camera.

Conventions as in :mod:`sv3dvision.core`. Nothing here reads files.
"""

from __future__ import annotations

import numpy as np

from sv3dvision.core.camera import Camera
from sv3dvision.core.scene import (
    CameraPrior,
    MeasurementSpec,
    PointSpec,
    ReferenceSpec,
    SceneInputs,
)


def look_rotation(yaw_deg: float, pitch_deg: float, roll_deg: float = 0.0) -> np.ndarray:
    """World-to-camera R: yaw about +Z from +X towards +Y, pitch > 0 looks down, roll."""
    y, p, r = np.radians([yaw_deg, pitch_deg, roll_deg])
    fwd = np.array([np.cos(p) * np.cos(y), np.cos(p) * np.sin(y), -np.sin(p)])
    right = np.array([np.sin(y), -np.cos(y), 0.0])
    down = np.cross(fwd, right)
    R0 = np.stack([right, down, fwd])
    Rr = np.array([[np.cos(r), np.sin(r), 0], [-np.sin(r), np.cos(r), 0], [0, 0, 1]])
    return Rr @ R0


def default_camera(**kw) -> Camera:
    opts = dict(
        f=1400.0,
        cx=812.0,
        cy=590.0,
        yaw=40.0,
        pitch=15.0,
        roll=2.0,
        C=(0.6, 0.5, 1.6),
        k1=0.0,
        k2=0.0,
        width=1600,
        height=1200,
    )
    opts.update(kw)
    R = look_rotation(opts["yaw"], opts["pitch"], opts["roll"])
    return Camera(
        opts["f"],
        opts["cx"],
        opts["cy"],
        R,
        np.asarray(opts["C"], float),
        opts["k1"],
        opts["k2"],
        opts["width"],
        opts["height"],
    )


# A room 5 x 4 x 2.6 m; scene points (world, metres)
WORLD = {
    "A": (2.0, 3.0, 0.0),  # door bottom-left (on wall Y = 4? no: floor point)
    "B": (2.9, 3.0, 0.0),  # reference: A-B = 0.9 m on the floor
    "P": (3.5, 1.5, 0.0),  # person's feet
    "Ph": (3.5, 1.5, 1.8),  # person's head
    "T1": (1.5, 2.0, 0.0),  # table leg foot
    "T1t": (1.5, 2.0, 0.75),  # table top corner above it
    "T2": (2.7, 2.0, 0.75),  # table top corners
    "T3": (2.7, 2.8, 0.75),
    "T4": (1.5, 2.8, 0.75),
    "W1": (4.2, 3.4, 0.0),  # wall X = 4.2 floor points
    "W2": (4.2, 2.2, 0.0),
    "Wp": (4.2, 2.9, 1.4),  # picture corner on that wall
    "Wq": (4.2, 2.4, 1.9),
}


def make_lines(
    cam: Camera, n_per_axis: int = 8, rng=None, noise_px: float = 0.0, length_m=(1.0, 2.5)
):
    """Image segments (distorted px) of 3-D lines parallel to each axis inside the room.

    Sampled so they are in front of the camera and inside the image. Noise is added to each
    endpoint (isotropic Gaussian, σ = noise_px)."""
    rng = rng or np.random.default_rng(1)
    lines = {}
    for k, a in enumerate("XYZ"):
        segs = []
        tries = 0
        while len(segs) < n_per_axis and tries < 10000:
            tries += 1
            P = np.array([rng.uniform(1.0, 5.0), rng.uniform(1.0, 4.0), rng.uniform(0.0, 2.6)])
            d = np.eye(3)[k] * rng.uniform(*length_m)
            Q = P + d
            if k == 2 and Q[2] > 2.6:
                continue
            Xc = (cam.R @ (np.stack([P, Q]) - cam.C).T).T
            if np.any(Xc[:, 2] < 0.5):
                continue
            uv = cam.project(np.stack([P, Q]))
            if (
                np.any(uv < 5)
                or np.any(uv[:, 0] > cam.width - 5)
                or np.any(uv[:, 1] > cam.height - 5)
            ):
                continue
            if np.linalg.norm(uv[1] - uv[0]) < 80:
                continue
            segs.append(uv.ravel())
        s = np.array(segs)
        if noise_px:
            s = s + rng.normal(0.0, noise_px, s.shape)
        lines[a] = s
    return lines


POINT_SPECS = {
    "A": dict(on="floor"),
    "B": dict(on="floor"),
    "P": dict(on="floor"),
    "Ph": dict(on="vertical_line", through="P"),
    "T1": dict(on="floor"),
    "T1t": dict(on="vertical_line", through="T1"),
    "T2": dict(on="horizontal", through="T1t"),
    "T3": dict(on="horizontal", through="T1t"),
    "T4": dict(on="Z", through="T1t"),
    "W1": dict(on="floor"),
    "W2": dict(on="floor"),
    "Wp": dict(on="vertical", through=["W1", "W2"]),
    "Wq": dict(on="X", through="W1"),
}

MEASUREMENTS = [
    ("person", "height", ["P", "Ph"]),
    ("table_h", "height", ["T1", "T1t"]),
    ("table_area", "area", ["T1t", "T2", "T3", "T4"]),
    ("table_diag", "distance", ["T1t", "T3"]),
    ("floor_d", "distance", ["A", "P"]),
    ("wall_d", "distance", ["Wp", "Wq"]),
    ("corner", "angle", ["T2", "T1t", "T4"]),
    ("diag_angle", "angle", ["T1t", "T3", "T1t", "T2"]),
]


def truth_value(kind, pts):
    from sv3dvision.core.measurements import measure

    return measure(kind, [np.array(WORLD[p], float) for p in pts])


def make_scene(
    cam: Camera | None = None,
    rng=None,
    line_noise=0.0,
    point_noise=0.0,
    n_lines=8,
    prior: CameraPrior | None = None,
    ref_sigma=0.0,
    point_sigma_px=1.0,
    line_sigma_px=1.0,
    measurements=MEASUREMENTS,
    point_specs=POINT_SPECS,
) -> SceneInputs:
    cam = cam or default_camera()
    rng = rng or np.random.default_rng(0)
    lines = make_lines(cam, n_lines, np.random.default_rng(12345), 0.0)
    if line_noise:
        lines = {a: s + rng.normal(0, line_noise, s.shape) for a, s in lines.items()}
    pts = {}
    for pid, spec in point_specs.items():
        uv = cam.project(np.array(WORLD[pid], float))[0]
        if point_noise:
            uv = uv + rng.normal(0, point_noise, 2)
        pts[pid] = PointSpec(pid, (float(uv[0]), float(uv[1])), **spec)
    prior = prior or CameraPrior(k1=cam.k1, k2=cam.k2)
    return SceneInputs(
        cam.width,
        cam.height,
        lines=lines,
        line_weighting="uniform",
        line_sigma_px=line_sigma_px,
        camera=prior,
        point_sigma_px=point_sigma_px,
        points=pts,
        references=[ReferenceSpec(("A", "B"), 0.9, ref_sigma)],
        measurements=[MeasurementSpec(i, k, p) for i, k, p in measurements],
    )
