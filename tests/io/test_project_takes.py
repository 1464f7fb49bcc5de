"""Labels, reference values and repeated takes of measurements (issue 5) in the project file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sv3dvision.io.project import ProjectError, load_project, save_project
from sv3dvision.model.project import Take
from sv3dvision.resources import resource_path

SAMPLE = resource_path("samples", "room.project.json")


def _sample_document() -> dict:
    return json.loads(Path(SAMPLE).read_text(encoding="utf-8"))


def test_label_reference_value_and_takes_survive_save_and_reload(tmp_path: Path):
    project = load_project(SAMPLE, with_image=False).project
    m = project.measurements[0]
    m.label = "door height (left)"
    m.reference_value = 2.0333
    m.takes = [
        Take(xy={m.points[1]: (1107.0, 71.5)}, operator="op1"),
        Take(xy={m.points[0]: (1093.0, 574.0), m.points[1]: (1107.3, 70.9)}),
    ]
    out = tmp_path / "p.json"
    save_project(project, out)
    again = load_project(out, with_image=False).project
    assert again.measurements[0] == m
    # measurements without the new keys are written without them (plain version 1)
    doc = json.loads(out.read_text())
    assert set(doc["measurements"][1]) == {"id", "kind", "points"}


def test_a_take_naming_a_point_outside_its_measurement_is_refused(tmp_path: Path):
    doc = _sample_document()
    doc["image"]["path"] = str(Path(SAMPLE).parent / doc["image"]["path"])
    doc["measurements"][0]["takes"] = [{"xy": {"rug_0": [1.0, 2.0]}}]
    path = tmp_path / "p.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(ProjectError, match=r"measurements\[0\]\.takes\[0\]\.xy\.rug_0"):
        load_project(path, with_image=False)


@pytest.mark.parametrize(
    "key, value",
    [("label", "two\nlines"), ("reference_value", "tall"), ("takes", [{"operator": "x"}])],
)
def test_bad_optional_measurement_keys_are_refused_naming_the_field(tmp_path: Path, key, value):
    doc = _sample_document()
    doc["measurements"][0][key] = value
    path = tmp_path / "p.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(ProjectError, match=r"measurements"):
        load_project(path, with_image=False)
