"""Makes the golden version-1 project ``project_v1.json`` with its image and truth.

Run once by hand (``python tests/io/data/make_project_v1.py``); the outputs are committed and
must never change: ``project_v1.json`` has to load in every future version of the program.

The scene: a 2 x 1.5 m floor rectangle A B C D with a 2.4 m high box around it, seen by a
known camera (640 x 480, f = 520 px, k1 = -0.05) looking down into the corner, so all three
vanishing points are finite. Image positions are exact projections (cv2.projectPoints, the
OpenCV k1/k2 model the program uses); ``project_v1.truth.json`` holds the camera and the
true value of every measurement.
"""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import cv2
import numpy as np

HERE = Path(__file__).resolve().parent
W, H = 640, 480
F, CX, CY, K1, K2 = 520.0, 319.5, 239.5, -0.05, 0.0
C = np.array([-2.6, -3.1, 2.6])
TARGET = np.array([1.2, 0.9, 0.7])


def camera_rotation() -> np.ndarray:
    """World-to-camera R of a camera at C looking at TARGET, image y pointing down."""
    z = TARGET - C
    z /= np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0])
    y = -(up - z * (up @ z))
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return np.vstack([x, y, z])


R = camera_rotation()
K = np.array([[F, 0, CX], [0, F, CY], [0, 0, 1.0]])


def project(X: np.ndarray) -> np.ndarray:
    X = np.atleast_2d(np.asarray(X, float))
    rvec, _ = cv2.Rodrigues(R)
    tvec = -R @ C
    uv, _ = cv2.projectPoints(X, rvec, tvec, K, np.array([K1, K2, 0.0, 0.0, 0.0]))
    return uv.reshape(-1, 2)


WORLD = {
    "A": (0.0, 0.0, 0.0),
    "B": (2.0, 0.0, 0.0),
    "C": (2.0, 1.5, 0.0),
    "D": (0.0, 1.5, 0.0),
    "H": (0.0, 0.0, 1.8),  # top of a pole standing on A
    "W": (1.0, 0.0, 1.2),  # on the wall through A and B
    "T": (0.6, 0.9, 1.8),  # on the horizontal plane through H
    "Q": (0.0, 1.0, 0.7),  # on the plane X = 0 through A
}
SPECS = {
    "A": {"on": "floor"},
    "B": {"on": "floor"},
    "C": {"on": "floor"},
    "D": {"on": "floor"},
    "H": {"on": "vertical_line", "through": "A"},
    "W": {"on": "vertical", "through": ["A", "B"]},
    "T": {"on": "horizontal", "through": "H"},
    "Q": {"on": "X", "through": "A"},
}
MEASUREMENTS = [
    {"id": "pole", "kind": "height", "points": ["A", "H"]},
    {"id": "diagonal", "kind": "distance", "points": ["A", "C"]},
    {"id": "floor_area", "kind": "area", "points": ["A", "B", "C", "D"]},
    {"id": "corner", "kind": "angle", "points": ["D", "A", "B"]},
    {"id": "wall_slope", "kind": "angle", "points": ["A", "B", "A", "W"]},
    {"id": "table_reach", "kind": "distance", "points": ["H", "T"]},
    {"id": "q_height", "kind": "height", "points": ["A", "Q"]},
]
TRUTH = {
    "pole": 1.8,
    "diagonal": 2.5,
    "floor_area": 3.0,
    "corner": 90.0,
    "wall_slope": math.degrees(math.atan2(1.2, 1.0)),
    "table_reach": math.hypot(0.6, 0.9),
    "q_height": 0.7,
}


def box_edges() -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """3-D segments parallel to each axis on the box 0..2 x 0..1.5 x 0..2.4 (visible ones)."""
    xs, ys, zs = (0.0, 2.0), (0.0, 1.5), (0.0, 2.4)
    edges = {"X": [], "Y": [], "Z": []}
    for y in ys:
        for z in zs:
            edges["X"].append((np.array([0.2, y, z]), np.array([1.8, y, z])))
    for x in xs:
        for z in zs:
            edges["Y"].append((np.array([x, 0.2, z]), np.array([x, 1.3, z])))
    for x in xs:
        for y in ys:
            edges["Z"].append((np.array([x, y, 0.2]), np.array([x, y, 2.2])))
    return edges


def main() -> None:
    lines = {}
    for axis, segs in box_edges().items():
        out = []
        for a, b in segs:
            (u1, v1), (u2, v2) = project(np.vstack([a, b]))
            assert 0 <= u1 < W and 0 <= u2 < W and 0 <= v1 < H and 0 <= v2 < H, (axis, a, b)
            out.append([round(float(c), 6) for c in (u1, v1, u2, v2)])
        lines[axis] = out
    image = np.full((H, W), 235, np.uint8)
    for segs in lines.values():
        for u1, v1, u2, v2 in segs:
            cv2.line(image, (round(u1), round(v1)), (round(u2), round(v2)), 40, 1, cv2.LINE_AA)
    ok, png = cv2.imencode(".png", image)
    assert ok
    (HERE / "project_v1.png").write_bytes(png.tobytes())
    sha = hashlib.sha256(png.tobytes()).hexdigest()
    points = {}
    for name, spec in SPECS.items():
        u, v = project(np.array(WORLD[name]))[0]
        points[name] = {"xy": [round(float(u), 6), round(float(v), 6)], **spec}
    doc = {
        "schema": "sv3dvision.project",
        "schema_version": 1,
        "generator": "tests/io/data/make_project_v1.py",
        "image": {"path": "project_v1.png", "sha256": sha, "width": W, "height": H},
        "camera": {
            "focal_px": None,
            "principal_point": None,
            "k1": K1,
            "k2": K2,
            "k_sigma": None,
            "mode": "3vp",
        },
        "point_sigma_px": 1.0,
        "line_weighting": "uniform",
        "line_sigma_px": 1.0,
        "vanishing_lines": lines,
        "points": points,
        "references": [{"points": ["A", "B"], "length": 2.0, "sigma": 0.002}],
        "measurements": MEASUREMENTS,
    }
    (HERE / "project_v1.json").write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    truth = {
        "camera": {
            "focal_px": F,
            "principal_point": [CX, CY],
            "k1": K1,
            "k2": K2,
            "R": R.tolist(),
            "center": C.tolist(),
        },
        "points": {k: list(v) for k, v in WORLD.items()},
        "measurements": TRUTH,
        "note": "6 decimal rounding of the image positions limits agreement to ~1e-6 px",
    }
    (HERE / "project_v1.truth.json").write_text(
        json.dumps(truth, indent=2) + "\n", encoding="utf-8"
    )


if __name__ == "__main__":
    main()
