"""The scenes whose solve output is pinned as golden data (``tests/fixtures/golden_solve``).

Each case is a :class:`~sv3dvision.core.scene.SceneInputs` built from files shipped in the
repository (the sample project, the box_640 fixture, the v1 project of ``tests/io/data``) or
from :mod:`tests.core.synthetic`, chosen to run every path of the propagation: 3-VP and
2-VP (assumed principal point), distortion known and estimated (k with σ), redundant
references, control points, no scale, a point left out, extracted axes.

``python -m tests.core.golden_cases`` rewrites the golden files from the current code (do
it only when a change of the figures is the point, and say so in the commit).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from sv3dvision.core.scene import CameraPrior, MeasurementSpec, PointSpec, ReferenceSpec
from sv3dvision.core.solve import solve_scene

from .synthetic import WORLD, default_camera, make_scene

REPO = Path(__file__).resolve().parents[2]
GOLDEN = REPO / "tests" / "fixtures" / "golden_solve"


def _project_inputs(path: Path):
    from sv3dvision.io.project import load_project
    from sv3dvision.model.project import scene_inputs

    return scene_inputs(load_project(path).project)


def _box_640():
    sys.path.insert(0, str(REPO / "tests" / "benchmarks"))
    import truth_to_project as t2p

    from sv3dvision.io.project import project_from_document
    from sv3dvision.model.project import scene_inputs

    box = REPO / "tests" / "fixtures" / "box_640"
    conv = t2p.truth_to_project(
        t2p.load_truth(box / "truth.json"), "image.jpg", noise_px=1.0, seed=3
    )
    project, _ = project_from_document(conv.project, box)
    return scene_inputs(project)


def _noisy(**kw):
    return make_scene(
        default_camera(**kw.pop("cam", {})),
        rng=np.random.default_rng(7),
        line_noise=0.5,
        point_noise=0.7,
        ref_sigma=0.003,
        **kw,
    )


def _distorted_k_sigma():
    cam = default_camera(k1=-0.06, k2=0.008)
    return make_scene(
        cam,
        rng=np.random.default_rng(8),
        line_noise=0.5,
        point_noise=0.7,
        prior=CameraPrior(k1=-0.06, k2=0.008, k_sigma=(0.003, 0.001)),
    )


def _two_vp():
    return _noisy(cam=dict(pitch=0.0, roll=0.0, cx=799.5, cy=599.5), prior=CameraPrior(mode="2vp"))


def _redundant_references():
    inp = _noisy()
    d = float(np.linalg.norm(np.subtract(WORLD["T1"], WORLD["P"])))
    inp.references.append(ReferenceSpec(("T1", "P"), d + 0.004, 0.002))
    inp.references.append(ReferenceSpec(("W1", "W2"), 1.2, 0.0))
    return inp


def _controls():
    inp = _noisy()
    for pid in ("A", "W1", "T1"):
        p = inp.points[pid]
        inp.points[pid] = PointSpec(
            pid, p.xy, on="known", xyz=WORLD[pid], sigma_xyz=(0.002, 0.003, 0.001)
        )
    return inp


def _no_scale():
    inp = _noisy()
    inp.references = []
    return inp


def _left_out():
    inp = _noisy()
    # a floor point clicked above the horizon: left out with its problem, the rest solved
    inp.points["sky"] = PointSpec("sky", (800.0, 5.0), on="floor")
    inp.points["sky_top"] = PointSpec("sky_top", (800.0, 2.0), on="vertical_line", through="sky")
    inp.measurements.append(MeasurementSpec("sky_d", "distance", ["A", "sky"]))
    return inp


def _extracted():
    inp = _noisy()
    inp.line_weighting = "length"
    inp.extracted_axes = ("X", "Z")
    return inp


CASES = {
    "room_sample": lambda: _project_inputs(REPO / "resources" / "samples" / "room.project.json"),
    "project_v1": lambda: _project_inputs(REPO / "tests" / "io" / "data" / "project_v1.json"),
    "box_640_noisy": _box_640,
    "synthetic_noisy": _noisy,
    "synthetic_distorted_k_sigma": _distorted_k_sigma,
    "synthetic_2vp": _two_vp,
    "synthetic_redundant_references": _redundant_references,
    "synthetic_controls": _controls,
    "synthetic_no_scale": _no_scale,
    "synthetic_left_out": _left_out,
    "synthetic_extracted": _extracted,
}


def solve_case(name: str) -> dict:
    """The JSON-ready solve output (``Solution.as_dict``) of case ``name``."""
    return solve_scene(CASES[name]()).as_dict()


def main() -> int:
    GOLDEN.mkdir(parents=True, exist_ok=True)
    for name in CASES:
        out = solve_case(name)
        (GOLDEN / f"{name}.json").write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
        print(
            name,
            "ok" if out["ok"] else "errors",
            len(out["points"]),
            "points",
            len(out["measurements"]),
            "measurements",
            [p["code"] for p in out["problems"]],
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
