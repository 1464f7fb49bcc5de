"""The bundled sample and the box_640 fixture, end to end against their rendered truth.

* ``resources/samples/room.project.json`` (what README's first command measures) loads with
  a matching SHA-256, and with its exact ground-truth clicks the solve reproduces every true
  measurement, with a σ and an interval that contains it.
* The truth -> project converter of the benchmarks (``tests/benchmarks/truth_to_project.py``)
  only writes constraints that hold exactly in the truth's 3-D points, and the project it
  makes from the box_640 fixture solves to the truth (exact points: 1e-6 relative).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from sv3dvision.io.project import load_project, project_from_document
from sv3dvision.model.controller import Controller

REPO = Path(__file__).resolve().parent.parent
SAMPLES = REPO / "resources" / "samples"
BOX = REPO / "tests" / "fixtures" / "box_640"
sys.path.insert(0, str(REPO / "tests" / "benchmarks"))
import truth_to_project as t2p  # noqa: E402

# Sample measurement ids -> the truth's descriptions (see resources/samples/make_sample.py).
SAMPLE_TRUTH = {
    "person_height": "person height",
    "door_height": "door opening height (left)",
    "door_area": "door opening area",
    "rug_length": "rug length",
    "rug_diagonals_angle": "angle between rug diagonals",
    "table_top_area": "table top area",
    "cabinet_front_area": "cabinet front face area",
}


def _solve(project):
    controller = Controller(project, auto_solve=False)
    solution = controller.solve()
    assert solution is not None, controller.input_problems
    return solution.as_dict()


def _check_against_truth(out: dict, truth_values: dict[str, float]) -> None:
    got = {m["id"]: m for m in out["measurements"]}
    assert set(got) == set(truth_values)
    for mid, tv in truth_values.items():
        m = got[mid]
        assert m["value"] == pytest.approx(tv, rel=1e-6), mid
        assert m["sigma"] is not None and m["sigma"] >= 0, mid
        lo, hi = m["ci95"]
        assert lo <= tv <= hi, mid


def test_sample_project_loads_with_matching_image_and_measures_the_truth():
    loaded = load_project(SAMPLES / "room.project.json")
    assert loaded.warnings == []  # the image is found and its SHA-256 matches
    assert loaded.image is not None and (loaded.image.width, loaded.image.height) == (1920, 1080)
    truth = json.loads((SAMPLES / "room.truth.json").read_text())
    by_desc = {m["description"]: m["value"] for m in truth["measurements"]}
    out = _solve(loaded.project)
    assert out["ok"], out["problems"]
    assert out["camera"]["calibration_mode"] == "3vp"
    assert out["camera"]["focal_px"] == pytest.approx(truth["camera"]["f_px"], rel=1e-6)
    _check_against_truth(out, {mid: by_desc[d] for mid, d in SAMPLE_TRUTH.items()})


def test_sample_project_uses_every_kind_of_user_constraint():
    doc = json.loads((SAMPLES / "room.project.json").read_text())
    kinds = {p["on"] for p in doc["points"].values()}
    assert {"floor", "vertical_line", "vertical", "horizontal", "X"} <= kinds
    assert {m["kind"] for m in doc["measurements"]} == {"distance", "height", "area", "angle"}
    assert all(4 <= len(doc["vanishing_lines"][a]) <= 8 for a in "XYZ")


@pytest.fixture(scope="module")
def box_truth() -> dict:
    return t2p.load_truth(BOX / "truth.json")


def _world(truth, name):
    return np.array(truth["points"][name]["world"])


def test_converter_constraints_hold_in_the_truth(box_truth):
    conv = t2p.truth_to_project(box_truth, "image.jpg")
    pts = conv.project["points"]
    order = list(pts)
    for name, p in pts.items():
        X = _world(box_truth, name)
        through = p.get("through")
        refs = [through] if isinstance(through, str) else list(through or [])
        # dependencies come first, so the file has no forward references and no cycles
        assert all(order.index(r) < order.index(name) for r in refs), name
        Q = [_world(box_truth, r) for r in refs]
        if p["on"] == "floor":
            assert abs(X[2]) < 1e-9, name
        elif p["on"] == "vertical_line":
            assert np.allclose(X[:2], Q[0][:2], atol=1e-9), name
        elif p["on"] == "horizontal":
            assert abs(X[2] - Q[0][2]) < 1e-9, name
        elif p["on"] in ("X", "Y", "Z"):
            i = "XYZ".index(p["on"])
            assert abs(X[i] - Q[0][i]) < 1e-9, name
        elif p["on"] == "vertical":
            d = Q[1][:2] - Q[0][:2]
            assert abs(d[0] * (X[1] - Q[0][1]) - d[1] * (X[0] - Q[0][0])) < 1e-9, name
        else:
            pytest.fail(f"unexpected constraint {p['on']} for {name}")
    # every kept measurement names only points of the project
    for m in conv.project["measurements"]:
        assert set(m["points"]) <= set(pts)
    assert len(conv.project["measurements"]) + len(conv.skipped) == len(box_truth["measurements"])


def test_converter_project_of_the_fixture_solves_to_the_truth(box_truth):
    conv = t2p.truth_to_project(box_truth, "image.jpg", t2p.sha256_file(BOX / "image.jpg"))
    assert len(conv.truth_values) >= 8
    project, _ = project_from_document(conv.project, BOX)
    out = _solve(project)
    assert out["ok"], out["problems"]
    assert out["camera"]["focal_px"] == pytest.approx(box_truth["camera"]["f_px"], rel=1e-6)
    _check_against_truth(out, conv.truth_values)


def test_converter_noise_is_seeded_and_moves_only_the_points(box_truth):
    a = t2p.truth_to_project(box_truth, "image.jpg", noise_px=1.0, seed=5).project
    b = t2p.truth_to_project(box_truth, "image.jpg", noise_px=1.0, seed=5).project
    c = t2p.truth_to_project(box_truth, "image.jpg").project
    assert a == b
    assert a["vanishing_lines"] == c["vanishing_lines"]
    d = np.array([np.subtract(a["points"][n]["xy"], c["points"][n]["xy"]) for n in c["points"]])
    assert 0.5 < d.std() < 1.5 and np.all(np.abs(d) > 0)
