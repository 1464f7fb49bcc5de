"""Makes the golden multi-photo file of version 3 (run once by hand:
``python tests/io/data/make_project_v3_photos.py``; the outputs are committed and must never
change).

The synthetic room of ``tests/core/synthetic.py`` seen by two cameras that differ in focal
length, principal point, distortion and position: ``project_v3_photo_a.png`` (photo 0, the
top-level image) and ``project_v3_photo_b.png`` (photo 1, in ``photos``), drawings of the
room's edges. Marks carry seeded 0.7 px noise, lines 0.5 px. Point ``T1`` (a table foot) is
not marked in photo 0 (``"xy": null``), only in photo 1; ``A``, the reference's first point,
only in photo 0. ``project_v3_photos.truth.json`` holds the true values of the measurements.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import cv2
import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))

from tests.core.synthetic import (  # noqa: E402
    MEASUREMENTS,
    POINT_SPECS,
    WORLD,
    default_camera,
    make_lines,
    truth_value,
)

CAMERAS = (
    dict(),
    dict(
        f=1100.0, cx=805.0, cy=596.0, yaw=125.0, pitch=17.0, roll=-1.0, C=(4.6, 0.5, 1.5), k1=-0.05
    ),
)
HIDDEN = ({"T1"}, {"A"})  # not marked in photo 0 / photo 1


def _png(cam, lines, name: str) -> str:
    img = np.full((cam.height, cam.width, 3), 200, np.uint8)
    for segs in lines.values():
        for u1, v1, u2, v2 in segs:
            cv2.line(img, (int(u1), int(v1)), (int(u2), int(v2)), (40, 40, 40), 2)
    cv2.imwrite(str(HERE / name), img)
    return hashlib.sha256((HERE / name).read_bytes()).hexdigest()


def main() -> None:
    rng = np.random.default_rng(19)
    photos = []
    for k, opts in enumerate(CAMERAS):
        cam = default_camera(**opts)
        lines = make_lines(cam, 8, np.random.default_rng(100 + k), 0.5)
        name = f"project_v3_photo_{'ab'[k]}.png"
        marks = {}
        for pid in POINT_SPECS:
            if pid in HIDDEN[k]:
                continue
            uv = cam.project(np.array(WORLD[pid], float))[0] + rng.normal(0.0, 0.7, 2)
            marks[pid] = [round(float(uv[0]), 3), round(float(uv[1]), 3)]
        photos.append(
            {
                "image": {
                    "path": name,
                    "sha256": _png(cam, lines, name),
                    "width": cam.width,
                    "height": cam.height,
                },
                "camera": {
                    "focal_px": None,
                    "principal_point": None,
                    "k1": cam.k1,
                    "k2": 0.0,
                    "k_sigma": None,
                    "mode": "auto",
                },
                "point_sigma_px": 1.0,
                "line_weighting": "uniform",
                "line_sigma_px": 1.0,
                "vanishing_lines": {
                    a: [[round(float(x), 3) for x in s] for s in segs] for a, segs in lines.items()
                },
                "marks": marks,
            }
        )
    first = photos[0]
    points = {}
    for pid, spec in POINT_SPECS.items():
        p = {"xy": first["marks"].get(pid), **spec}
        points[pid] = p
    doc = {
        "schema": "sv3dvision.project",
        "schema_version": 3,
        "generator": "tests/io/data/make_project_v3_photos.py",
        "image": first["image"],
        "camera": first["camera"],
        "point_sigma_px": 1.0,
        "line_weighting": "uniform",
        "line_sigma_px": 1.0,
        "vanishing_lines": first["vanishing_lines"],
        "points": points,
        "references": [
            {"points": ["A", "B"], "length": 0.9, "sigma": 0.001, "source": "synthetic truth"}
        ],
        "measurements": [{"id": i, "kind": kind, "points": pts} for i, kind, pts in MEASUREMENTS],
        "photos": photos[1:],
    }
    (HERE / "project_v3_photos.json").write_text(json.dumps(doc, indent=1) + "\n", "utf-8")
    truth = {i: truth_value(kind, pts) for i, kind, pts in MEASUREMENTS}
    (HERE / "project_v3_photos.truth.json").write_text(json.dumps(truth, indent=1) + "\n", "utf-8")


if __name__ == "__main__":
    main()
