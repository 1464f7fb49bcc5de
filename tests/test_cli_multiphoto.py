"""``measure`` on a multi-photo project and ``analyze --together`` (issue 19)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).parent / "io" / "data"
FILES = ("project_v3_photos.json", "project_v3_photo_a.png", "project_v3_photo_b.png")


def run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sv3dvision", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name in FILES:
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def test_measure_gives_every_camera_and_the_photos_of_each_point(workdir):
    r = run("measure", "project_v3_photos.json", cwd=workdir)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    truth = json.loads((DATA / "project_v3_photos.truth.json").read_text("utf-8"))
    assert out["ok"] and len(out["cameras"]) == 2
    assert set(out["cameras"][1]) >= set(out["camera"])
    assert out["cameras"][0]["focal_px"] == out["camera"]["focal_px"]
    assert [c["photo"] for c in out["cameras"]] == [0, 1]
    assert out["points"]["T1"]["photos"] == [1] and out["points"]["B"]["photos"] == [0, 1]
    mp = out["multiphoto"]
    assert mp["photos"] == 2 and mp["dof"] > 0 and 0.3 < mp["sigma0"] < 2.0
    assert mp["blunders"] == [] and len(mp["marks"]) == 24
    for m in out["measurements"]:
        lo, hi = m["ci95"]
        assert lo - 2 * m["sigma"] < truth[m["id"]] < hi + 2 * m["sigma"], m["id"]
    assert out["input"]["image"]


def test_analyze_together_seeds_one_project_of_every_photo(workdir):
    r = run(
        "analyze",
        "project_v3_photo_a.png",
        "project_v3_photo_b.png",
        "--project",
        "P.json",
        "--together",
        "--json",
        "S.json",
        cwd=workdir,
    )
    assert r.returncode in (0, 1), r.stderr
    doc = json.loads((workdir / "P.json").read_text("utf-8"))
    assert doc["image"]["path"] == "project_v3_photo_a.png"
    assert [p["image"]["path"] for p in doc["photos"]] == ["project_v3_photo_b.png"]
    assert (
        doc["photos"][0]["image"]["sha256"]
        == json.loads((DATA / "project_v3_photos.json").read_text("utf-8"))["photos"][0]["image"][
            "sha256"
        ]
    )
    assert doc["photos"][0]["marks"] == {}
    assert len(json.loads((workdir / "S.json").read_text("utf-8"))["photos"]) == 2


def test_analyze_together_needs_a_project_and_two_photos(workdir):
    r = run(
        "analyze", "project_v3_photo_a.png", "project_v3_photo_b.png", "--together", cwd=workdir
    )
    assert r.returncode == 2 and "--project" in r.stderr and "Traceback" not in r.stderr
    r = run("analyze", "project_v3_photo_a.png", "--together", "--project", "P.json", cwd=workdir)
    assert r.returncode == 2 and "two photos" in r.stderr
