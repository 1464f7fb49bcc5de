"""Makes the golden version-2 files from the golden version-1 project (run once by hand:
``python tests/io/data/make_project_v2.py``; the outputs are committed and must never change).

* ``project_v2.json``: ``project_v1.json`` with version 2's EXIF-prior keys: the true focal
  length 520 px as ``focal_px`` with ``focal_sigma_px`` 3.8 % (the EXIF prior's σ, see
  ``sv3dvision.core.focal_prior``) and ``focal_source`` "exif".
* ``camera_v1.json``: a golden camera profile (schema ``sv3dvision.camera`` 1) of the golden
  scene's camera (f 520 px, principal point at the centre, k1 -0.05) with a covariance of the
  size a 13-photo calibration gives.
* ``project_v2_profile.json``: ``project_v1.json`` naming that profile.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SIGMAS = (1.0, 1.1, 1.2, 0.003, 0.007)
CORR = {(0, 3): 0.4, (0, 4): -0.3, (3, 4): -0.9}


def covariance() -> list[list[float]]:
    cov = [[0.0] * 5 for _ in range(5)]
    for i in range(5):
        cov[i][i] = SIGMAS[i] ** 2
    for (i, j), r in CORR.items():
        cov[i][j] = cov[j][i] = r * SIGMAS[i] * SIGMAS[j]
    return cov


def dump(doc: dict, name: str) -> str:
    text = json.dumps(doc, indent=1) + "\n"
    (HERE / name).write_text(text, encoding="utf-8")
    return text


def main() -> None:
    v1 = json.loads((HERE / "project_v1.json").read_text(encoding="utf-8"))
    exif = json.loads(json.dumps(v1))
    exif["schema_version"] = 2
    exif["generator"] = "tests/io/data/make_project_v2.py"
    exif["camera"] = {
        "focal_px": 520.0,
        "principal_point": None,
        "k1": -0.05,
        "k2": 0.0,
        "k_sigma": None,
        "mode": "auto",
        "focal_sigma_px": 0.038 * 520.0,
        "focal_source": "exif",
    }
    dump(exif, "project_v2.json")
    cov = covariance()
    profile = {
        "schema": "sv3dvision.camera",
        "schema_version": 1,
        "generator": "tests/io/data/make_project_v2.py",
        "created": "2026-12-18T00:00:00+00:00",
        "model": "pinhole, square pixels, zero skew, radial distortion k1, k2",
        "image_size": [640, 480],
        "focal_px": 520.0,
        "principal_point": [319.5, 239.5],
        "k1": -0.05,
        "k2": 0.0,
        "K": [[520.0, 0.0, 319.5], [0.0, 520.0, 239.5], [0.0, 0.0, 1.0]],
        "parameters": ["focal_px", "cx", "cy", "k1", "k2"],
        "covariance": cov,
        "rms_px": 0.3,
        "n_corners": 702,
        "board": {"kind": "chessboard", "inner_corners": [9, 6], "square_m": 0.025},
        "photos": [
            {
                "path": f"/lab/calibration/board{k:02d}.jpg",
                "sha256": hashlib.sha256(f"board{k}".encode()).hexdigest(),
                "used": True,
                "rms_px": 0.3,
                "reason": None,
            }
            for k in range(13)
        ],
    }
    text = dump(profile, "camera_v1.json")
    named = json.loads(json.dumps(v1))
    named["schema_version"] = 2
    named["generator"] = "tests/io/data/make_project_v2.py"
    named["camera"] = {
        "focal_px": None,
        "principal_point": None,
        "k1": 0.0,
        "k2": 0.0,
        "k_sigma": None,
        "mode": "auto",
        "profile": {
            "path": "camera_v1.json",
            "sha256": hashlib.sha256(text.encode()).hexdigest(),
            "image_size": [640, 480],
            "focal_px": 520.0,
            "principal_point": [319.5, 239.5],
            "k1": -0.05,
            "k2": 0.0,
            "covariance": cov,
            "rms_px": 0.3,
        },
    }
    dump(named, "project_v2_profile.json")


if __name__ == "__main__":
    main()
