"""The command line: `sv3dvision measure`, exit codes, messages, the fixed JSON keys."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sv3dvision.cli import main

DATA = Path(__file__).parent / "io" / "data"
TRUTH = json.loads((DATA / "project_v1.truth.json").read_text())
REPO = Path(__file__).resolve().parent.parent


def _strict_json(text: str):
    def refuse(name):
        raise AssertionError(f"{name} in the output")

    return json.loads(text, parse_constant=refuse)


@pytest.fixture
def case(tmp_path: Path) -> Path:
    shutil.copy(DATA / "project_v1.json", tmp_path / "case.json")
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    return tmp_path / "case.json"


def _edit(path: Path, change) -> Path:
    doc = json.loads(path.read_text())
    change(doc)
    path.write_text(json.dumps(doc))
    return path


def test_measure_prints_the_fixed_keys_and_true_values(case, capsys):
    assert main(["measure", str(case)]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    out = _strict_json(captured.out)
    cam = out["camera"]
    for key in (
        "focal_px",
        "focal_px_sigma",
        "principal_point",
        "principal_point_sigma",
        "k1",
        "k2",
        "R",
        "axis_deg",
        "tilt_deg",
        "swing_deg",
        "center",
        "center_sigma",
    ):
        assert key in cam, key
    assert cam["focal_px"] == pytest.approx(TRUTH["camera"]["focal_px"], rel=1e-6)
    assert cam["principal_point"] == pytest.approx(TRUTH["camera"]["principal_point"], rel=1e-6)
    assert cam["center"] == pytest.approx(TRUTH["camera"]["center"], rel=1e-6)
    assert len(cam["R"]) == 3 and all(len(row) == 3 for row in cam["R"])
    assert set(out["vanishing_points"]) == {"X", "Y", "Z"}
    for vp in out["vanishing_points"].values():
        assert len(vp["h"]) == 3 and len(vp["xy"]) == 2 and len(vp["cov"]) >= 2
    assert len(out["horizon"]) == 3
    assert out["points"]["H"]["xyz"] == pytest.approx(TRUTH["points"]["H"], abs=1e-6)
    assert len(out["points"]["H"]["sigma"]) == 3
    assert [m["id"] for m in out["measurements"]] == list(TRUTH["measurements"])
    for m in out["measurements"]:
        assert set(m) >= {"id", "kind", "value", "sigma", "ci95", "unit"}
        assert m["value"] == pytest.approx(TRUTH["measurements"][m["id"]], rel=1e-6)
        lo, hi = m["ci95"]
        assert lo < m["value"] < hi and m["sigma"] > 0
        assert (
            m["unit"] == {"distance": "m", "height": "m", "area": "m^2", "angle": "deg"}[m["kind"]]
        )
    assert out["ok"] is True and out["problems"] == []
    assert out["input"]["image_verified"] is True


def test_measure_json_out_writes_the_file_and_prints_nothing(case, tmp_path, capsys):
    target = tmp_path / "out" / "result.json"
    target.parent.mkdir()
    assert main(["measure", str(case), "--json", str(target)]) == 0
    assert capsys.readouterr().out == ""
    assert _strict_json(target.read_text())["ok"] is True


def test_bad_project_is_one_line_exit_2(case, capsys):
    _edit(case, lambda d: d["points"]["H"].update(through="Z"))
    assert main(["measure", str(case)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert (
        captured.err == f'sv3dvision measure: error: {case}: points.H.through: no point named "Z"\n'
    )


def test_changed_image_warns_and_strict_refuses(case, capsys):
    image = case.parent / "project_v1.png"
    image.write_bytes(image.read_bytes() + b"\0")
    assert main(["measure", str(case)]) == 0
    captured = capsys.readouterr()
    assert (
        "warning: image.sha256: the image file is not the one the project was made with"
        in captured.err
    )
    out = _strict_json(captured.out)
    assert [p["code"] for p in out["problems"]] == ["image_sha256_mismatch"]
    assert out["input"]["image_verified"] is False
    assert main(["measure", str(case), "--strict"]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "error: --strict: image.sha256" in captured.err


def test_missing_image_with_recorded_size_still_measures(case, capsys):
    (case.parent / "project_v1.png").unlink()
    assert main(["measure", str(case)]) == 0
    captured = capsys.readouterr()
    assert "warning: image.path:" in captured.err and "image file not found" in captured.err
    assert _strict_json(captured.out)["problems"][0]["code"] == "image_missing"


def test_missing_image_without_size_is_exit_2(case, capsys):
    (case.parent / "project_v1.png").unlink()
    _edit(case, lambda d: d["image"].update(width=None, height=None))
    assert main(["measure", str(case)]) == 2
    assert "does not record its size" in capsys.readouterr().err


def test_lines_only_gives_camera_and_unknown_position(case, capsys):
    def lines_only(doc):
        doc["points"], doc["references"], doc["measurements"] = {}, [], []

    _edit(case, lines_only)
    assert main(["measure", str(case)]) == 0
    out = _strict_json(capsys.readouterr().out)
    assert out["camera"]["focal_px"] == pytest.approx(TRUTH["camera"]["focal_px"], rel=1e-6)
    assert out["camera"]["center"] is None
    assert out["measurements"] == []


def test_solve_failure_writes_the_json_and_exits_1(case, capsys):
    def one_line_each(doc):
        doc["vanishing_lines"] = {a: segs[:1] for a, segs in doc["vanishing_lines"].items()}

    _edit(case, one_line_each)
    assert main(["measure", str(case)]) == 1
    captured = capsys.readouterr()
    out = _strict_json(captured.out)
    assert out["ok"] is False and any(p["severity"] == "error" for p in out["problems"])
    err_lines = captured.err.strip().splitlines()
    assert len(err_lines) == 1 and err_lines[0].startswith("sv3dvision measure: error:")


def test_no_command_prints_help_exit_2(capsys):
    assert main([]) == 2
    assert "measure" in capsys.readouterr().err


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sv3dvision", *args],
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=120,
    )


def test_python_m_version_and_user_errors_without_traceback(tmp_path):
    r = _run("--version")
    assert r.returncode == 0 and r.stdout.startswith("sv3dvision ")
    for bad in ("missing.json", str(tmp_path)):
        r = _run("measure", bad)
        assert r.returncode == 2 and "Traceback" not in r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
    (tmp_path / "junk.json").write_text("{ not json")
    r = _run("measure", str(tmp_path / "junk.json"))
    assert r.returncode == 2 and "Traceback" not in r.stderr and "not valid JSON" in r.stderr
    r = _run("measure")
    assert r.returncode == 2 and "Traceback" not in r.stderr


# --- analyze -----------------------------------------------------------------------------

BOX = REPO / "tests" / "fixtures" / "box_640"


def test_analyze_image_writes_a_project_that_measure_solves(tmp_path, capsys):
    shutil.copy(BOX / "image.jpg", tmp_path / "room.jpg")
    project = tmp_path / "room.json"
    assert main(["analyze", str(tmp_path / "room.jpg"), "--project", str(project)]) == 0
    summary = _strict_json(capsys.readouterr().out)
    truth = json.loads((BOX / "truth.json").read_text())
    assert summary["ok"] is True and sorted(summary["axes_filled"]) == ["X", "Y", "Z"]
    assert summary["camera"]["focal_px"] == pytest.approx(truth["camera"]["f_px"], rel=0.05)
    doc = json.loads(project.read_text())
    assert doc["image"]["path"] == "room.jpg" and doc["line_weighting"] == "length"
    assert all(len(doc["vanishing_lines"][a]) >= 2 for a in "XYZ")
    assert main(["measure", str(project)]) == 0
    out = _strict_json(capsys.readouterr().out)
    # `analyze` fits each VP to its 150 longest lines (bounded time) and may fall back on the
    # joint frame; `measure` fits every line written to the project. The two cameras must
    # agree far inside the reported uncertainty.
    sigma_f = out["camera"]["focal_px_sigma"]
    assert abs(out["camera"]["focal_px"] - summary["camera"]["focal_px"]) <= 0.2 * sigma_f
    assert out["camera"]["center"] is None  # no reference yet: position unknown


def test_analyze_project_keeps_the_drawn_lines(case, tmp_path, capsys):
    _edit(case, lambda d: d["vanishing_lines"].pop("Y"))
    out = tmp_path / "filled.json"
    assert main(["analyze", str(case), "--project", str(out)]) == 0
    captured = capsys.readouterr()
    summary = _strict_json(captured.out)
    assert summary["axes_filled"] == ["Y"]
    assert "X, Z keep the lines of the project" in captured.err
    original = json.loads(case.read_text())
    doc = json.loads(out.read_text())
    assert doc["vanishing_lines"]["X"] == original["vanishing_lines"]["X"]
    assert len(doc["vanishing_lines"]["Y"]) >= 2
    assert doc["line_weighting"] == "uniform" and doc["points"] == original["points"]


def test_analyze_errors(tmp_path, capsys):
    assert main(["analyze", str(tmp_path / "none.jpg")]) == 2
    assert "image file not found" in capsys.readouterr().err
    blank = tmp_path / "blank.png"
    import cv2
    import numpy as np

    cv2.imwrite(str(blank), np.full((100, 120), 128, np.uint8))
    assert main(["analyze", str(blank)]) == 1
    captured = capsys.readouterr()
    assert _strict_json(captured.out)["ok"] is False
    assert "error: image: the image is (nearly) uniform" in captured.err
    assert main(["analyze", str(BOX / "image.jpg"), "--focal-px", "-5"]) == 2
    assert "--focal-px: must be a positive number" in capsys.readouterr().err
    assert main(["analyze", str(BOX / "image.jpg"), "--exif-focal"]) == 2
    assert "gives no focal length" in capsys.readouterr().err


def test_measure_extracts_absent_axes_automatically(case, capsys):
    _edit(case, lambda d: d.pop("vanishing_lines"))
    assert main(["measure", str(case)]) == 0
    out = _strict_json(capsys.readouterr().out)
    assert sorted(out["input"]["automatic_axes"]) == ["X", "Y", "Z"]
    # The line drawing of the fixture is rendered with anti-aliased 1 px lines: the
    # automatic lines are good to a few tenths of a per cent, not exact.
    assert out["camera"]["focal_px"] == pytest.approx(TRUTH["camera"]["focal_px"], rel=0.01)
    values = {m["id"]: m["value"] for m in out["measurements"]}
    assert values["pole"] == pytest.approx(TRUTH["measurements"]["pole"], rel=0.01)
    assert main(["measure", str(case), "--no-auto"]) == 1
    captured = capsys.readouterr()
    assert _strict_json(captured.out)["input"]["automatic_axes"] == []


def test_outputs_never_overwrite_the_inputs(case, capsys):
    original = case.read_bytes()
    image = case.parent / "project_v1.png"
    assert main(["measure", str(case), "--json", str(case)]) == 2
    assert "refusing to overwrite the project file" in capsys.readouterr().err
    assert main(["measure", str(case), "--json", str(image)]) == 2
    assert main(["analyze", str(image), "--project", str(image)]) == 2
    assert "refusing to overwrite the image" in capsys.readouterr().err
    assert (
        case.read_bytes() == original
        and image.read_bytes() == (DATA / "project_v1.png").read_bytes()
    )


def test_analyze_exif_focal_writes_a_prior_with_its_sigma(tmp_path, capsys):
    """--exif-focal: the project gets the EXIF focal length with focal_sigma_px, not as exact."""
    from PIL import Image

    exif = Image.Exif()
    exif.get_ifd(0x8769)[0xA405] = 28  # FocalLengthIn35mmFilm
    photo = tmp_path / "box_exif.jpg"
    Image.open(BOX / "image.jpg").save(photo, "JPEG", exif=exif.tobytes(), quality=95)
    out = tmp_path / "p.json"
    assert main(["analyze", str(photo), "--exif-focal", "--project", str(out)]) in (0, 1)
    capsys.readouterr()
    cam = json.loads(out.read_text())["camera"]
    assert cam["focal_source"] == "exif"
    assert cam["focal_sigma_px"] == pytest.approx(0.0333 * cam["focal_px"], rel=0.05)
