"""Issue 12 D3, D4, D10, D11, D14: hostile project files and file names through the real
executable; every refusal is exactly one line of stderr (bytes) with exit 2, and every solve
keeps the invariant of cli_run.assert_honest_result."""

from __future__ import annotations

import copy
import json
import os
import shutil
from pathlib import Path

import pytest

from .cli_run import assert_honest_result, assert_one_line_error, run_cli, strict_json

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text(encoding="utf-8"))


@pytest.fixture
def variant(tmp_path: Path):
    """Writes a changed copy of the golden project beside a copy of its photo."""
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")

    def write(change=None, text: str | None = None, name="case.json") -> Path:
        doc = copy.deepcopy(GOLDEN)
        if change:
            change(doc)
        path = tmp_path / name
        path.write_text(json.dumps(doc) if text is None else text, encoding="utf-8")
        return path

    return write


@pytest.mark.parametrize("depth", [40, 500, 980])
def test_deep_nesting_in_any_field_is_refused_in_one_line(variant, depth):
    # 500-980 levels parsed, then deepcopy in io/migrations.py hit the recursion limit.
    # (The text is built by hand: json.dumps itself cannot nest that deep.)
    for field in ("generator", "measurements"):
        doc = copy.deepcopy(GOLDEN)
        doc[field] = "NEST"
        text = json.dumps(doc).replace('"NEST"', "[" * depth + "1" + "]" * depth)
        r = run_cli("measure", variant(text=text))
        assert_one_line_error(r, f"{field}: nested more than 32")


def test_a_nul_in_the_image_path_is_refused_in_one_line(variant):
    path = variant(lambda d: d["image"].__setitem__("path", "project\x00v1.png"))
    assert_one_line_error(run_cli("measure", path), "image.path", "NUL")


def test_a_lone_surrogate_as_a_point_name_is_refused_in_one_line(variant):
    text = json.dumps(GOLDEN).replace('"A"', '"\\ud800"')
    r = run_cli("measure", variant(text=text))
    assert_one_line_error(r, "points.\\ud800", "lone surrogate")
    assert r.out == b""


@pytest.mark.parametrize("sigma", [1e-160, 1e-200, 1e-300, 5e-324, 1e-10])
def test_an_implausibly_small_reference_sigma_is_refused_naming_the_field(variant, sigma):
    # 1e-160..1e-300: OverflowError in core/position.py; 5e-324: exit 0, "ok": true and
    # every measurement null (D4).
    path = variant(lambda d: d["references"][0].__setitem__("sigma", sigma))
    assert_one_line_error(run_cli("measure", path), "references[0].sigma", "nanometre")


def test_a_reference_sigma_of_a_nanometre_or_zero_still_solves(variant):
    for sigma in (1e-9, 0.0):
        path = variant(lambda d, s=sigma: d["references"][0].__setitem__("sigma", s))
        r = run_cli("measure", path)
        assert r.code == 0, r.err
        result = strict_json(r.out)
        assert_honest_result(result)
        assert all(m["value"] is not None for m in result["measurements"])


@pytest.mark.parametrize("focal", [1e-301, 1e-320, 0.5])
@pytest.mark.parametrize("mode", ["auto", "2vp", "3vp"])
def test_an_implausible_focal_length_is_refused_naming_the_field(variant, focal, mode):
    # <= 1e-300: LinAlgError in core/vanishing.py
    def change(d):
        d["camera"].update(focal_px=focal, mode=mode)

    assert_one_line_error(run_cli("measure", variant(change)), "camera.focal_px")


def test_the_invariant_catches_a_result_ok_with_values_missing_and_no_reason():
    bad = {
        "ok": True,
        "problems": [],
        "measurements": [
            {"id": "m", "kind": "distance", "points": ["A", "B"], "value": None, "sigma": None}
        ],
    }
    with pytest.raises(AssertionError):
        assert_honest_result(bad)
    bad["problems"] = [
        {"code": "x", "message": "m: cannot", "where": "measurements[0]", "severity": "warning"}
    ]
    assert_honest_result(bad)


@pytest.mark.parametrize("space", ["\u00a0", "\u3000", "\u2009"])
def test_a_no_break_or_ideographic_space_in_a_label_is_text(variant, space):
    def change(d):
        d["measurements"][0]["label"] = f"Pole{space}height"
        d["measurements"][0]["takes"] = [{"operator": f"J.{space}Doe", "xy": {}}]

    r = run_cli("measure", variant(change))
    assert r.code == 0, r.err
    assert_honest_result(strict_json(r.out))


def test_a_control_character_in_a_label_is_named(variant):
    path = variant(lambda d: d["measurements"][0].__setitem__("label", "a\u200eb"))
    assert_one_line_error(
        run_cli("measure", path), "measurements[0].label", "U+200E", "LEFT-TO-RIGHT MARK"
    )


# --- D10: file names that are not UTF-8 -----------------------------------------------------


@pytest.fixture
def bytes_names(tmp_path: Path):
    """The golden project as b'\\xfe.json' with its photo b'\\xff.png' (as on seized media)."""
    folder = os.fsencode(tmp_path)
    shutil.copy(DATA / "project_v1.png", os.path.join(folder, b"\xff.png"))
    doc = copy.deepcopy(GOLDEN)
    doc["image"]["path"] = os.fsdecode(b"\xff.png")
    project = os.path.join(folder, b"\xfe.json")
    with open(project, "w", encoding="utf-8") as f:
        json.dump(doc, f)  # the name's bytes as JSON escapes (\udcff), as a save writes them
    return folder, project


def _audit_records(tmp_path_factory_env) -> list[dict]:
    path = Path(os.environ["SV3DVISION_LOG_DIR"]) / "audit.log"
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def test_measure_with_file_names_that_are_not_utf8(bytes_names):
    folder, project = bytes_names
    out = os.path.join(folder, b"\xfd.json")
    for args in (("measure", project), ("measure", project, "--json", out)):
        r = run_cli(*args)
        assert r.code == 0 and r.err == b"", r.err
    printed = strict_json(r.out) if r.out else None
    assert printed is None
    result = strict_json(open(out, "rb").read())
    assert_honest_result(result)
    assert os.fsencode(result["input"]["image"]).endswith(b"/\xff.png")
    assert result["input"]["image_verified"] is True


@pytest.mark.parametrize("fmt", ["obj", "wrl", "glb", "gltf", "ply", "csv", "json"])
def test_export_with_file_names_that_are_not_utf8_writes_and_records(bytes_names, fmt):
    folder, project = bytes_names
    out = os.path.join(folder, b"\xfd." + fmt.encode())
    r = run_cli("export", project, out)
    assert r.code == 0, r.err
    assert os.path.getsize(out) > 0
    records = _audit_records(None)
    assert records[-1]["event"] == "export"
    assert os.fsencode(records[-1]["outputs"][-1]["path"]).endswith(b"\xfd." + fmt.encode())
    if fmt == "obj":  # the model names its material file by the file's own bytes
        assert b"mtllib \xfd.mtl" in open(out, "rb").read()


def test_analyze_with_file_names_that_are_not_utf8(bytes_names):
    folder, _ = bytes_names
    photo = os.path.join(folder, b"\xff.png")
    r = run_cli("analyze", photo, "--project", os.path.join(folder, b"\xfb.json"))
    assert r.code == 0, r.err
    strict_json(r.out)
    r = run_cli("measure", os.path.join(folder, b"\xfb.json"))
    assert r.code == 0, r.err


# --- D11: an output path over 4096 characters -----------------------------------------------


@pytest.mark.parametrize(
    "command,suffix", [("export", ".obj"), ("export", ".csv"), ("report", ".pdf")]
)
def test_an_output_path_over_4096_characters_is_refused_in_one_line(variant, command, suffix):
    path = variant()
    long_out = path.parent / ("/".join(["d" * 200] * 21) + suffix)
    assert len(str(long_out)) > 4096
    r = run_cli(command, path, long_out)
    assert_one_line_error(r)


def test_more_points_than_the_limit_are_refused_at_once(variant):
    # 10,000 points built a 3 GB matrix in the uncertainty propagation
    def change(d):
        for k in range(10_000):
            d["points"][f"P{k}"] = {"xy": [100 + k % 400, 100 + k // 400], "on": "floor"}

    r = run_cli("measure", variant(change), timeout=60)
    assert_one_line_error(r, "points: 10008 points, more than the 5000")


def test_three_thousand_points_solve_under_the_limit_set_from_the_benchmark(variant):
    # MAX_POINTS was a temporary 2,000 while the propagation was dense; the block-sparse one
    # solves 5,000 points with 5,000 distances in 1.5 s of CPU (bench_scale.py --only limit)
    def change(d):
        for k in range(3_000):
            d["points"][f"P{k}"] = {"xy": [100 + k % 400, 300 + (k // 400) * 10], "on": "floor"}
        d["measurements"].append({"id": "far", "kind": "distance", "points": ["P0", "P2999"]})

    r = run_cli("measure", variant(change), timeout=120)
    assert r.code == 0, r.err
    out = strict_json(r.out)
    assert_honest_result(out)
    assert len(out["points"]) == 3_008


# --- D9: analyze on a project whose photo changed -------------------------------------------


def test_analyze_a_project_whose_photo_changed_says_so_in_its_json_and_project(variant):
    path = variant()
    photo = path.parent / "project_v1.png"
    import cv2

    img = cv2.imread(str(photo))
    img[0, 0] = 255 - img[0, 0]  # one pixel: another file
    cv2.imwrite(str(photo), img)
    written = path.parent / "again.json"
    r = run_cli("analyze", path, "--project", written)
    assert r.code in (0, 1), r.err
    out = strict_json(r.out)
    assert out["input"]["image_verified"] is False
    assert out["input"]["image_sha256_recorded"] == GOLDEN["image"]["sha256"]
    assert "image_sha256_mismatch" in [p["code"] for p in out["problems"]]
    # the project written keeps the recorded SHA-256, so every later use warns again
    assert json.loads(written.read_text())["image"]["sha256"] == GOLDEN["image"]["sha256"]
    r = run_cli("measure", written)
    result = strict_json(r.out)
    assert result["input"]["image_verified"] is False
    assert "image_sha256_mismatch" in [p["code"] for p in result["problems"]]


def test_analyze_a_project_whose_photo_is_unchanged_is_verified(variant):
    r = run_cli("analyze", variant())
    assert r.code in (0, 1), r.err
    out = strict_json(r.out)
    assert out["input"]["image_verified"] is True


# --- huge arrays (found by the fuzzer: the JSON Schema took 25-30 s over 100,000 items) -----


def _many_lines(n: int) -> list[list[float]]:
    return [[10.0 + k % 600, 20.0, 30.0 + k % 600, 400.0] for k in range(n)]


@pytest.mark.parametrize("where", ["X", "outlier_lines"])
def test_a_hundred_thousand_plain_segments_load_without_the_item_by_item_schema(where):
    import time

    from sv3dvision.io.project import ProjectError, project_from_document

    doc = copy.deepcopy(GOLDEN)
    if where == "X":
        doc["vanishing_lines"]["X"] = _many_lines(100_000)
    else:
        doc["outlier_lines"] = _many_lines(100_000)
    start = time.process_time()
    project, _ = project_from_document(doc, DATA)
    assert time.process_time() - start < 10  # was 25-30 s in the schema alone
    # a boolean among them is still refused by name (it is not a number)
    bad = doc["vanishing_lines"]["X"] if where == "X" else doc["outlier_lines"]
    bad[77_777] = [1.0, 2.0, True, 4.0]
    with pytest.raises(ProjectError, match=r"\[77777\]\[2\]"):
        project_from_document(doc, DATA)


@pytest.mark.parametrize("where", ["X", "outlier_lines"])
def test_an_upgraded_project_skips_the_item_by_item_schema_of_plain_segments(where, monkeypatch):
    # found by the fuzzer's long tier (52 "hangs" over 30 s on a loaded machine): the golden
    # project is version 1, and after its upgrade every one of 100,000 segments went through
    # the JSON Schema again (10 s of CPU); the upgraded document's lists are judged anew
    from sv3dvision.io import project as io_project

    seen = []
    real = io_project.schema_errors
    monkeypatch.setattr(io_project, "schema_errors", lambda d, v: seen.append(d) or real(d, v))
    doc = copy.deepcopy(GOLDEN)
    assert doc["schema_version"] < io_project.CURRENT_VERSION  # it is upgraded on load
    if where == "X":
        doc["vanishing_lines"]["X"] = _many_lines(100_000)
    else:
        doc["outlier_lines"] = _many_lines(100_000)
    project, migrated = io_project.project_from_document(doc, DATA)
    assert migrated
    checked = seen[0]["vanishing_lines"]["X"] if where == "X" else seen[0]["outlier_lines"]
    assert len(checked) == 1  # the first item stands for the plain list
    kept = project.vanishing_lines["X"] if where == "X" else project.outlier_lines
    assert len(kept) == 100_000


@pytest.mark.parametrize(
    "field,n,words",
    [
        ("lines", 100_001, "vanishing_lines.X: 100001 items, more than the 100000"),
        ("points", 100_000, "points: 100008 points, more than the 5000"),
        ("measurement", 200_000, "measurements[0].points: 200000 items, more than the 10000"),
    ],
)
def test_huge_arrays_are_refused_in_one_line_at_once(variant, field, n, words):
    def change(d):
        if field == "lines":
            d["vanishing_lines"]["X"] = _many_lines(n)
        elif field == "points":
            for k in range(n):
                d["points"][f"F{k}"] = {"xy": [1.0, 2.0], "on": "floor"}
        else:
            d["measurements"][0]["points"] = ["A"] * n

    r = run_cli("measure", variant(change), timeout=30)
    assert_one_line_error(r, words)


def _no_photo_and_no_size(path: str):
    def change(doc):
        doc["image"]["path"] = path
        del doc["image"]["height"]

    return change


@pytest.mark.parametrize("name", ["ideo\u3000graphic.png", "missing.png", "line\nbreak.png"])
def test_a_missing_photo_without_a_recorded_size_is_one_line(variant, name):
    # found by the fuzzer's long tier: the load warning "image file not found" came before
    # the error "nothing can be measured": two lines on exit 2
    r = run_cli("measure", variant(_no_photo_and_no_size(name)))
    assert_one_line_error(r, "image.path", "does not record its size")
    assert r.out == b""


def test_an_export_refused_after_the_load_warnings_is_one_line(variant, tmp_path):
    # the photo is missing (a warning) and the output exists without --force (exit 2)
    path = variant(lambda d: d["image"].__setitem__("path", "elsewhere.png"))
    (tmp_path / "out.csv").write_text("keep\n", encoding="utf-8")
    r = run_cli("export", path, tmp_path / "out.csv")
    assert_one_line_error(r, "out.csv")
    assert (tmp_path / "out.csv").read_text(encoding="utf-8") == "keep\n"


def test_the_warnings_of_a_command_that_ends_well_are_all_given_in_order(variant):
    # the lines are held while the command runs; on exit 0 or 1 every one is given
    r = run_cli("measure", variant(lambda d: d["image"].__setitem__("path", "elsewhere.png")))
    assert r.code in (0, 1), r.err
    lines = r.err_lines()
    assert lines and b"image file not found" in lines[0], r.err
    assert all(ln.startswith(b"sv3dvision measure: ") for ln in lines), r.err
