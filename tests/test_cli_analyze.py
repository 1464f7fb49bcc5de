"""`sv3dvision analyze`: batches (folders, --out-dir), the known-camera options, --segments,
the keys shared with `measure`, and that every image ends with a result or a reason."""

from __future__ import annotations

import contextlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from sv3dvision.cli import main

REPO = Path(__file__).resolve().parent.parent
BOX = REPO / "tests" / "fixtures" / "box_640"
TRUTH = json.loads((BOX / "truth.json").read_text())


def _strict_json(text: str):
    def refuse(name):
        raise AssertionError(f"{name} in the output")

    return json.loads(text, parse_constant=refuse)


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """A folder: the rendered room, a blank image, a file that is not an image, a text file."""
    d = tmp_path_factory.mktemp("photos")
    shutil.copy(BOX / "image.jpg", d / "room.jpg")
    cv2.imwrite(str(d / "blank.png"), np.full((100, 120), 128, np.uint8))
    (d / "junk.jpg").write_text("not an image")
    (d / "notes.txt").write_text("ignored: not an image suffix")
    return d


def test_batch_over_a_folder_gives_one_json_and_one_line_per_image(folder, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["analyze", str(folder), "--out-dir", str(out)])
    lines = capsys.readouterr().out.splitlines()
    assert code == 2  # the worst image: junk.jpg is unusable input
    assert sorted(p.name for p in out.iterdir()) == ["blank.json", "junk.json", "room.json"]
    by_name = {ln.split(":")[0]: ln for ln in lines}
    assert sorted(by_name) == ["blank.png", "junk.jpg", "room.jpg"]
    assert by_name["room.jpg"].startswith("room.jpg: ok f ")
    assert "failed: the image is (nearly) uniform" in by_name["blank.png"]
    assert "unusable:" in by_name["junk.jpg"] and "not an image file" in by_name["junk.jpg"]
    room = _strict_json((out / "room.json").read_text())
    assert room["ok"] is True and room["image_size"] == [640, 480]
    assert room["camera"]["focal_px"] == pytest.approx(TRUTH["camera"]["f_px"], rel=0.05)
    junk = _strict_json((out / "junk.json").read_text())
    assert junk["ok"] is False and junk["problems"][0]["code"] == "input_unusable"
    blank = _strict_json((out / "blank.json").read_text())
    assert blank["ok"] is False and blank["problems"][0]["code"] == "blank_image"


def test_same_keys_as_measure_for_camera_vps_and_horizon(tmp_path, capsys):
    shutil.copy(BOX / "image.jpg", tmp_path / "room.jpg")
    project = tmp_path / "room.json"
    assert main(["analyze", str(tmp_path / "room.jpg"), "--project", str(project)]) == 0
    a = _strict_json(capsys.readouterr().out)
    assert main(["measure", str(project)]) == 0
    m = _strict_json(capsys.readouterr().out)
    assert set(a["camera"]) == set(m["camera"])
    assert set(a["vanishing_points"]) == set(m["vanishing_points"]) == {"X", "Y", "Z"}
    for axis in "XYZ":
        assert set(a["vanishing_points"][axis]) == set(m["vanishing_points"][axis])
    assert len(a["horizon"]) == 3 and a["image_size"] == m["image_size"]
    # the horizon's edge heights: same keys, heights of "horizon" itself, finite σ
    ha, hm = a["camera"]["horizon_edges_px"], m["camera"]["horizon_edges_px"]
    assert set(ha) == set(hm) and ha["u"] == hm["u"] == [0.0, 639.0]
    l = a["horizon"]
    assert ha["v"] == pytest.approx([-(l[0] * u + l[2]) / l[1] for u in ha["u"]], abs=1e-6)
    assert all(0 < s < 50 for s in ha["sigma"]) and ha["reason"] is None
    assert ha["ci95"][0][0] < ha["v"][0] < ha["ci95"][0][1]
    # k1, k2: the σ of an estimate (the project carries it into measure); a k1 not told
    # apart from 0 is 0 with a σ, never exact (changed: it was null, k1 = 0 taken as exact)
    d = a["distortion"]
    ks = (a["camera"]["k1_sigma"], a["camera"]["k2_sigma"])
    if d["applied"]:
        assert ks == (d["sigma_k1"], None if d["k2"] == 0.0 else d["sigma_k2"])
    else:
        assert a["camera"]["k1"] == 0.0 and 0 < ks[0] <= 0.1
    assert (m["camera"]["k1_sigma"], m["camera"]["k2_sigma"]) == pytest.approx(ks)
    assert a["image"]["sha256"] == TRUTH["image"]["sha256_jpeg"]
    for stage in ("segments", "merging", "clustering", "distortion", "vps", "calibration", "total"):
        assert a["timings_s"][stage] >= 0
    c = a["counts"]
    assert c["X"] + c["Y"] + c["Z"] + c["outlier"] == c["merged"] + c["mini"]


def test_known_focal_in_mm_and_principal_point_are_used(capsys):
    f_px = TRUTH["camera"]["f_px"]
    sensor_mm = 6.4
    f_mm = f_px * sensor_mm / 640  # the sensor's longer side maps to the image's (640 px)
    assert (
        main(
            [
                "analyze",
                str(BOX / "image.jpg"),
                "--focal-mm",
                str(f_mm),
                "--sensor-mm",
                str(sensor_mm),
                "--principal-point",
                "319.5",
                "239.5",
            ]
        )
        == 0
    )
    cam = _strict_json(capsys.readouterr().out)["camera"]
    assert cam["focal_px"] == pytest.approx(f_px, rel=1e-9)
    assert cam["principal_point"] == pytest.approx([319.5, 239.5], abs=1e-9)
    assert cam["calibration_mode"] == "known" and cam["focal_px_sigma"] == 0.0


def test_segments_option_lists_the_assigned_segments(capsys):
    assert main(["analyze", str(BOX / "image.jpg"), "--segments"]) == 0
    out = _strict_json(capsys.readouterr().out)
    segs = out["segments"]
    assert len(segs) == out["counts"]["merged"] + out["counts"]["mini"]
    for axis in ("X", "Y", "Z", "outlier"):
        assert sum(s["axis"] == axis for s in segs) == out["counts"][axis]
    assert all(len(s["xy"]) == 4 and isinstance(s["mini"], bool) for s in segs)
    assert main(["analyze", str(BOX / "image.jpg")]) == 0
    assert "segments" not in _strict_json(capsys.readouterr().out)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--focal-mm", "5"], "--focal-mm and --sensor-mm go together"),
        (["--focal-mm", "5", "--sensor-mm", "0"], "--sensor-mm: must be a positive number"),
        (["--focal-px", "500", "--focal-mm", "5"], "not allowed with argument"),
        (["--principal-point", "nan", "3"], "--principal-point: must be two finite numbers"),
    ],
)
def test_option_errors_are_one_line(args, message, capsys):
    with pytest.raises(SystemExit) if "not allowed" in message else contextlib.nullcontext():
        code = main(["analyze", str(BOX / "image.jpg"), *args])
        assert code == 2
    assert message in capsys.readouterr().err


def test_several_images_need_out_dir_and_refuse_single_outputs(folder, tmp_path, capsys):
    room = str(folder / "room.jpg")
    assert main(["analyze", room, room]) == 2
    assert "give --out-dir DIR" in capsys.readouterr().err
    assert main(["analyze", room, room, "--out-dir", str(tmp_path / "o"), "--json", "x.json"]) == 2
    assert "--json takes one image; 2 were given" in capsys.readouterr().err
    # the same name twice: the second JSON does not overwrite the first
    assert main(["analyze", room, room, "--out-dir", str(tmp_path / "o")]) == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["room-2.json", "room.json"]
    assert len(capsys.readouterr().out.splitlines()) == 2


def test_no_traceback_from_the_real_command(folder, tmp_path):
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sv3dvision",
            "analyze",
            str(folder / "junk.jpg"),
            str(folder / "blank.png"),
            str(tmp_path / "missing.jpg"),
            "--out-dir",
            str(tmp_path / "o"),
        ],
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=120,
    )
    assert r.returncode == 2 and "Traceback" not in r.stderr + r.stdout
    assert len(r.stdout.splitlines()) == 3
    assert "image file not found" in r.stdout


def test_jobs_give_the_same_results_with_progress_and_a_summary(folder, tmp_path, capsys):
    """--jobs 2 (a process pool) and --jobs 1 write the same JSON and the same lines, in the
    inputs' order; each image is reported on stderr as it finishes, then a summary."""
    outs = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}"
        code = main(["analyze", str(folder), "--out-dir", str(out), "--jobs", jobs])
        cap = capsys.readouterr()
        assert code == 2
        err = cap.err.splitlines()
        progress = [ln for ln in err if ln.startswith("sv3dvision analyze: [")]
        assert sorted(ln.split("] ")[1] for ln in progress) == ["blank.png", "junk.jpg", "room.jpg"]
        assert [ln.split("]")[0] for ln in progress] == [
            f"sv3dvision analyze: [{k}/3" for k in (1, 2, 3)
        ]
        summary = [ln for ln in err if ln.startswith("sv3dvision analyze: 3 images in ")]
        assert len(summary) == 1 and summary[0].endswith("ok 1, not ok 2")
        names = [ln.split(":")[0] for ln in cap.out.splitlines()]
        assert names == ["blank.png", "junk.jpg", "room.jpg"]
        room = _strict_json((out / "room.json").read_text())
        room.pop("timings_s")
        outs[jobs] = room
    assert outs["1"] == outs["2"]
    assert main(["analyze", str(folder), "--out-dir", str(tmp_path / "o0"), "--jobs", "0"]) == 2
    assert "--jobs 0" in capsys.readouterr().err


def _close(a, b, rel=1e-9, path="") -> None:
    """``a`` equals ``b`` (nested JSON), numbers to ``rel`` of the larger size."""
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            _close(a[k], b[k], rel, f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _close(x, y, rel, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), (path, a, b)
    else:
        assert a == b, path


def test_one_sigma_path_analyze_equals_measure_on_the_project_it_wrote(tmp_path, capsys):
    # the camera with its σ (tilt, focal, the lens's σ in them) and the VPs with their
    # covariances: the same numbers from analyze and from measure (before: analyze gave the
    # extraction's calibration, without the σ of k1, k2)
    shutil.copy(BOX / "image.jpg", tmp_path / "room.jpg")
    project = tmp_path / "room.json"
    assert main(["analyze", str(tmp_path / "room.jpg"), "--project", str(project)]) == 0
    a = _strict_json(capsys.readouterr().out)
    assert main(["measure", str(project)]) == 0
    m = _strict_json(capsys.readouterr().out)
    # the horizon of analyze is the extraction's, fitted to all horizontal VPs (documented)
    ca = {k: v for k, v in a["camera"].items() if k != "horizon_edges_px"}
    cm = {k: v for k, v in m["camera"].items() if k != "horizon_edges_px"}
    _close(ca, cm)
    _close(a["vanishing_points"], m["vanishing_points"])
