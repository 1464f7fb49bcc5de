"""A calibrated camera (a profile) and an EXIF focal length are propagated with their σ, not
taken as exact (issue 16 items 2-3): the golden version-2 projects through `measure`."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from sv3dvision.cli import main

DATA = Path(__file__).parent / "io" / "data"


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    for name in ("project_v1.png", "project_v2.json", "project_v2_profile.json", "camera_v1.json"):
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def _measure(path: Path, capsys) -> dict:
    assert main(["measure", str(path)]) == 0
    return json.loads(capsys.readouterr().out)


def _exact_copy(workdir: Path, name: str, change) -> Path:
    doc = json.loads((workdir / name).read_text())
    change(doc["camera"])
    out = workdir / f"exact_{name}"
    out.write_text(json.dumps(doc))
    return out


def test_the_profile_s_covariance_is_propagated(workdir, capsys):
    out = _measure(workdir / "project_v2_profile.json", capsys)
    cam = out["camera"]
    assert cam["focal_px"] == pytest.approx(520.0)
    # the profile's σ of f (1.0 px) and of the principal point (1.1, 1.2 px), not 0
    assert cam["focal_px_sigma"] == pytest.approx(1.0, rel=0.05)
    assert cam["principal_point_sigma"] == pytest.approx([1.1, 1.2], rel=0.05)

    def exact(c):
        p = c.pop("profile")
        c.update(
            focal_px=p["focal_px"], principal_point=p["principal_point"], k1=p["k1"], k2=p["k2"]
        )

    same = _measure(_exact_copy(workdir, "project_v2_profile.json", exact), capsys)
    assert same["camera"]["focal_px_sigma"] == pytest.approx(0.0, abs=1e-9)
    s_profile = np.array([m["sigma"] for m in out["measurements"]])
    s_exact = np.array([m["sigma"] for m in same["measurements"]])
    # larger, if only a little: the clicks (1 px) dominate these measurements
    assert np.all(s_profile >= s_exact * (1 - 1e-9)) and np.any(s_profile > 1.001 * s_exact)


def test_an_exif_focal_length_is_a_prior_with_its_sigma(workdir, capsys):
    out = _measure(workdir / "project_v2.json", capsys)
    assert out["camera"]["focal_px_sigma"] == pytest.approx(0.038 * 520.0, rel=0.05)
    exact = _measure(
        _exact_copy(workdir, "project_v2.json", lambda c: c.update(focal_sigma_px=None)), capsys
    )
    assert exact["camera"]["focal_px_sigma"] < 0.5 * out["camera"]["focal_px_sigma"]
