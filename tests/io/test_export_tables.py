"""CSV of the measurements and JSON of the whole solution."""

from __future__ import annotations

import csv
import json

import pytest

from sv3dvision.io.export_tables import CSV_COLUMNS, write_csv, write_json

from .sample_scene import solved_sample


def test_csv_has_every_measurement_at_full_precision(tmp_path):
    _, solution, _ = solved_sample()
    write_csv(solution, tmp_path / "m.csv")
    with open(tmp_path / "m.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0].keys()) == CSV_COLUMNS
    assert [r["id"] for r in rows] == [m.id for m in solution.measurements]
    for r, m in zip(rows, solution.measurements):
        assert float(r["value"]) == m.value and float(r["sigma"]) == m.sigma
        assert (float(r["ci95_low"]), float(r["ci95_high"])) == pytest.approx(m.ci95, rel=0, abs=0)
        assert r["points"].split(";") == list(m.points) and r["unit"] == m.unit


def test_json_is_the_solution_with_input(tmp_path):
    _, solution, _ = solved_sample()
    write_json(solution, tmp_path / "s.json", {"image_sha256_found": "abc"})
    doc = json.loads((tmp_path / "s.json").read_text())
    assert doc["camera"]["focal_px"] == pytest.approx(solution.camera.f)
    assert set(doc["points"]) == set(solution.points)
    assert doc["input"]["image_sha256_found"] == "abc" and doc["input"]["program"].startswith(
        "sv3dvision"
    )
    assert doc["measurements"][0]["ci95"] == pytest.approx(list(solution.measurements[0].ci95))


def test_csv_carries_the_labels_the_user_typed(tmp_path):
    _, solution, _ = solved_sample()
    first = solution.measurements[0].id
    write_csv(solution, tmp_path / "m.csv", {first: "door, left leaf"})
    with open(tmp_path / "m.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert rows[0]["label"] == "door, left leaf" and rows[0]["id"] == first
    assert all(r["label"] == "" for r in rows[1:])
