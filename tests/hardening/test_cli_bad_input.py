"""End to end through the command line (`measure`, `analyze`): bad images, bad projects and
degenerate geometry each end with a one-line message on stderr (no traceback), the exit
code of cli/__init__.py (2 unusable input, 1 the solve failed), and, where JSON is written,
no NaN or infinity in it and problems in plain words."""

from __future__ import annotations

import copy
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sv3dvision.cli import main

from .images import encode, jpeg, png_bomb, scene

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
REPO = Path(__file__).resolve().parents[2]
GOLDEN = json.loads((DATA / "project_v1.json").read_text(encoding="utf-8"))


def _strict(text: str):
    def refuse(name):
        raise AssertionError(f"{name} in the output")

    return json.loads(text, parse_constant=refuse)


def _cli(capsys, *args) -> tuple[int, str, list[str]]:
    code = main([str(a) for a in args])
    captured = capsys.readouterr()
    lines = [ln for ln in captured.err.splitlines() if ln.strip()]
    for ln in lines:
        assert ln.startswith("sv3dvision "), ln
        assert "Traceback" not in ln
    return code, captured.out, lines


def _plain_words(problems: list[dict]) -> None:
    for p in problems:
        words = p["message"].lower().replace(",", " ").replace(";", " ").split()
        assert p["message"] and "\n" not in p["message"]
        assert not {"nan", "inf", "-inf", "none"} & set(words), p["message"]
        assert "array(" not in p["message"] and "Traceback" not in p["message"]


@pytest.fixture
def case(tmp_path: Path):
    """A copy of the golden project and its photo; returns a function writing a variant."""
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")

    def variant(change=None, name="case.json") -> Path:
        doc = copy.deepcopy(GOLDEN)
        if change:
            change(doc)
        path = tmp_path / name
        path.write_text(json.dumps(doc))
        return path

    return variant


# --- bad images -----------------------------------------------------------------------------

BAD_IMAGES = {
    "empty.jpg": (b"", "the file is empty"),
    "truncated.jpg": (jpeg(scene(300, 400))[:3000], "truncated or corrupt"),
    "text.jpg": (b"not a photo, a text file renamed\n" * 10, "not an image file"),
    "bomb.png": (png_bomb(40_000, 40_000, real_data=False), "megapixels"),
}


@pytest.mark.parametrize("name", sorted(BAD_IMAGES))
def test_analyze_refuses_a_bad_image_in_one_line(tmp_path, capsys, name):
    data, words = BAD_IMAGES[name]
    path = tmp_path / name
    path.write_bytes(data)
    code, out, err = _cli(capsys, "analyze", path)
    assert code == 2 and out == "" and len(err) == 1
    assert words in err[0] and str(path) in err[0]


def test_analyze_batch_reports_each_bad_image_and_goes_on(tmp_path, capsys):
    folder = tmp_path / "photos"
    folder.mkdir()
    for name, (data, _) in BAD_IMAGES.items():
        (folder / name).write_bytes(data)
    code, out, _ = _cli(capsys, "analyze", folder, "--out-dir", tmp_path / "out")
    assert code == 2
    lines = out.splitlines()
    assert len(lines) == len(BAD_IMAGES) and all(": unusable: " in ln for ln in lines)
    for name, (_, words) in BAD_IMAGES.items():
        result = _strict((tmp_path / "out" / f"{Path(name).stem}.json").read_text())
        assert result["ok"] is False and words in result["problems"][0]["message"]


@pytest.mark.parametrize("kind", ["png16", "grey", "rgba", "cmyk", "tiff", "rotated"])
def test_analyze_accepts_unusual_but_valid_images(tmp_path, capsys, kind):
    rgb = scene(240, 320)
    data, size = {
        "png16": (lambda: (encode((rgb[:, :, 0].astype("uint16") * 257), "PNG"), (320, 240))),
        "grey": (lambda: (encode(rgb[:, :, 1], "PNG"), (320, 240))),
        "rgba": (lambda: (encode(rgb, "PNG", mode="RGBA"), (320, 240))),
        "cmyk": (lambda: (encode(rgb, "JPEG", mode="CMYK"), (320, 240))),
        "tiff": (lambda: (encode(rgb, "TIFF"), (320, 240))),
        "rotated": (lambda: (jpeg(rgb, orientation=6), (240, 320))),
    }[kind]()
    path = tmp_path / f"{kind}.img"
    path.write_bytes(data)
    code, out, err = _cli(capsys, "analyze", path)
    result = _strict(out)
    # A synthetic pattern is no room: the analysis may fail (exit 1), but the image is used.
    assert code in (0, 1)
    assert (result["image"]["width"], result["image"]["height"]) == size
    _plain_words(result["problems"])


def test_measure_with_a_truncated_image_warns_and_measures_from_the_drawn_lines(case, capsys):
    project = case()
    png = project.parent / "project_v1.png"
    png.write_bytes(png.read_bytes()[:2000])
    code, out, err = _cli(capsys, "measure", project)
    assert code == 0  # every axis has drawn lines and the size is recorded
    assert any("truncated or corrupt" in ln for ln in err)
    result = _strict(out)
    assert result["input"]["image_verified"] is False
    assert "image_unreadable" in [p["code"] for p in result["problems"]]
    code, _, err = _cli(capsys, "measure", project, "--strict")
    assert code == 2 and "truncated or corrupt" in err[-1]


# --- bad projects ---------------------------------------------------------------------------


def test_truncated_project_file(case, capsys):
    path = case()
    path.write_text(path.read_text()[:500])
    code, out, err = _cli(capsys, "measure", path)
    assert code == 2 and out == "" and len(err) == 1
    assert "not valid JSON" in err[0] and "line 1" in err[0] and str(path) in err[0]


@pytest.mark.parametrize(
    "version, words",
    [(4, "newer than this program"), (0, "not a valid version"), ("1", "expected a whole number")],
)
def test_wrong_schema_version_is_refused_clearly(case, capsys, version, words):
    path = case(lambda d: d.__setitem__("schema_version", version))
    code, out, err = _cli(capsys, "measure", path)
    assert code == 2 and out == "" and len(err) == 1 and words in err[0]


def test_moved_image_is_reported_and_measure_still_uses_the_recorded_size(case, capsys):
    path = case()
    (path.parent / "project_v1.png").rename(path.parent / "elsewhere.png")
    code, out, err = _cli(capsys, "measure", path)
    assert code == 0 and any("image file not found" in ln for ln in err)
    result = _strict(out)
    assert "image_missing" in [p["code"] for p in result["problems"]]
    assert (
        result["input"]["image_verified"] is False and result["input"]["image_sha256_found"] is None
    )


def test_changed_image_is_a_loud_warning_with_both_hashes(case, capsys):
    path = case()
    png = path.parent / "project_v1.png"
    png.write_bytes(encode(scene(480, 640), "PNG"))
    code, out, err = _cli(capsys, "measure", path)
    warning = next(ln for ln in err if "not the one the project was made with" in ln)
    assert GOLDEN["image"]["sha256"] in warning
    result = _strict(out)
    assert result["input"]["image_verified"] is False
    assert result["input"]["image_sha256_found"] != result["input"]["image_sha256_recorded"]


@pytest.mark.parametrize(
    "text",
    [
        '{"schema": "sv3dvision.project", "schema_version": 1, "x": NaN}',
        '{"schema": "sv3dvision.project", "schema_version": 1e400}',
        "[" * 100_000,
    ],
)
def test_hostile_json_is_one_line(tmp_path, capsys, text):
    path = tmp_path / "hostile.json"
    path.write_text(text)
    code, out, err = _cli(capsys, "measure", path)
    assert code == 2 and out == "" and len(err) == 1


def test_constraint_cycle_is_named_on_the_command_line(case, capsys):
    def cycle(d):
        d["points"]["H"]["through"] = (
            "T"  # H is on the vertical through T, T on the horizontal through H
        )

    code, out, err = _cli(capsys, "measure", case(cycle))
    assert code == 2 and len(err) == 1 and "constraint cycle" in err[0]


# --- degenerate geometry --------------------------------------------------------------------


def _parallel_x(d):
    d["vanishing_lines"]["X"] = [[100, 100 + 40 * i, 500, 100 + 40 * i] for i in range(4)]


def _parallel_xy(d):
    _parallel_x(d)
    d["vanishing_lines"]["Y"] = [[100 + 40 * i, 100, 100 + 40 * i, 400] for i in range(4)]


def _near_parallel_vps(d):  # the Y lines almost on the X lines: two VPs nearly coincide
    d["vanishing_lines"]["Y"] = [
        [a + 0.3, b, c + 0.3, e + 0.2] for a, b, c, e in d["vanishing_lines"]["X"]
    ]


def _auto(change):
    def both(d):
        change(d)
        d["camera"]["mode"] = "auto"

    return both


def _degenerate_run(case, capsys, change, *extra):
    code, out, err = _cli(capsys, "measure", case(change), "--no-auto", *extra)
    result = _strict(out)
    _plain_words(result["problems"])
    return code, result, err


def test_vp_at_infinity_in_auto_mode_falls_back_to_2vp_with_a_warning(case, capsys):
    code, result, err = _degenerate_run(case, capsys, _auto(_parallel_x))
    assert code == 0 and result["ok"]
    assert any("infinity" in ln for ln in err)
    assert result["camera"]["calibration_mode"] == "2vp"


@pytest.mark.parametrize(
    "change",
    [_parallel_x, _parallel_xy, _near_parallel_vps, _auto(_parallel_xy), _auto(_near_parallel_vps)],
    ids=[
        "3vp-one-at-infinity",
        "3vp-two-at-infinity",
        "3vp-near-parallel",
        "auto-two-at-infinity",
        "auto-near-parallel",
    ],
)
def test_degenerate_vps_fail_in_plain_words_without_nan(case, capsys, change):
    code, result, err = _degenerate_run(case, capsys, change)
    assert code == 1 and not result["ok"] and result["camera"] is None
    assert result["measurements"] == [] and len([ln for ln in err if ": error: " in ln]) == 1


def test_one_line_in_a_direction(case, capsys):
    code, result, err = _degenerate_run(
        case, capsys, lambda d: d["vanishing_lines"].__setitem__("X", d["vanishing_lines"]["X"][:1])
    )
    assert code == 1 and "only one line" in err[-1]
    assert "too_few_lines" in [p["code"] for p in result["problems"]]


def test_no_line_in_a_direction_without_auto(case, capsys):
    code, result, err = _degenerate_run(case, capsys, lambda d: d["vanishing_lines"].pop("X"))
    assert code == 1 and not result["ok"]


def test_zero_length_reference_is_refused_by_the_loader(case, capsys):
    code, out, err = _cli(
        capsys, "measure", case(lambda d: d["references"][0].__setitem__("length", 0))
    )
    assert code == 2 and "references[0].length" in err[0]


def test_reference_between_coincident_image_points(case, capsys):
    code, result, err = _degenerate_run(
        case, capsys, lambda d: d["points"]["B"].__setitem__("xy", d["points"]["A"]["xy"])
    )
    assert code == 1
    assert "zero_reference" in [p["code"] for p in result["problems"]]


def test_no_reference_measures_angles_only_and_says_so(case, capsys):
    code, result, err = _degenerate_run(case, capsys, lambda d: d.__setitem__("references", []))
    assert code == 0 and any("no reference distance" in ln for ln in err)
    values = {m["id"]: m["value"] for m in result["measurements"]}
    assert values["corner"] is not None and values["pole"] is None


# The reason given names the cause (a VP at infinity, coincident VPs), not only its symptom.
def test_3vp_with_a_vp_at_infinity_names_it(case, capsys):
    code, result, err = _degenerate_run(case, capsys, _parallel_x)
    assert "infinity" in err[-1]


@pytest.mark.parametrize("change", [_auto(_parallel_xy), _auto(_near_parallel_vps)])
def test_unusable_vp_pairs_are_named(case, capsys, change):
    code, result, err = _degenerate_run(case, capsys, change)
    assert "infinity" in err[-1] or "coincide" in err[-1] or "parallel" in err[-1]


def test_real_process_prints_no_traceback(tmp_path):
    bad = tmp_path / "truncated.jpg"
    bad.write_bytes(BAD_IMAGES["truncated.jpg"][0])
    broken = tmp_path / "broken.json"
    broken.write_text('{"schema": ')
    for args in (["analyze", str(bad)], ["measure", str(broken)]):
        proc = subprocess.run(
            [sys.executable, "-m", "sv3dvision", *args],
            capture_output=True,
            text=True,
            cwd=REPO,
            timeout=120,
        )
        assert proc.returncode == 2 and "Traceback" not in proc.stderr
        assert len([ln for ln in proc.stderr.splitlines() if ln.startswith("sv3dvision")]) == 1
