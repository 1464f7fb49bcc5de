"""The audit log: one JSON line per computation with the files' SHA-256, the inputs, the
results and the program version; rotating; a log that cannot be written never stops work."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import pytest

from sv3dvision.cli import main
from sv3dvision.io import audit_log
from sv3dvision.version import program_version

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text())


@pytest.fixture
def case(tmp_path: Path) -> Path:
    shutil.copy(DATA / "project_v1.json", tmp_path / "case.json")
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    return tmp_path / "case.json"


def test_the_default_folder_is_the_platform_log_folder(monkeypatch):
    import platformdirs

    monkeypatch.delenv("SV3DVISION_LOG_DIR")
    assert audit_log.log_path() == Path(platformdirs.user_log_dir("sv3dvision")) / "audit.log"


def test_measure_records_files_inputs_results_and_version(case, tmp_path, capsys):
    assert main(["measure", str(case), "--json", str(tmp_path / "out.json")]) == 0
    (rec,) = audit_log.read_records()
    assert rec["event"] == "measure" and rec["program"] == f"sv3dvision {program_version()}"
    assert rec["project_file"] == {
        "path": str(case.resolve()),
        "sha256": hashlib.sha256(case.read_bytes()).hexdigest(),
    }
    assert rec["image_found"]["sha256"] == GOLDEN["image"]["sha256"] and rec["image_verified"]
    assert rec["inputs"]["lines"] == {"X": 4, "Y": 4, "Z": 4}
    assert rec["inputs"]["references"] == [{"points": ["A", "B"], "length": 2.0, "sigma": 0.002}]
    out = json.loads((tmp_path / "out.json").read_text())
    assert rec["results"]["ok"] is True
    assert rec["results"]["camera"]["focal_px"] == out["camera"]["focal_px"]
    assert [(m["id"], m["value"], m["sigma"]) for m in rec["results"]["measurements"]] == [
        (m["id"], m["value"], m["sigma"]) for m in out["measurements"]
    ]
    assert (
        rec["outputs"][0]["sha256"]
        == hashlib.sha256((tmp_path / "out.json").read_bytes()).hexdigest()
    )
    assert rec["time"].endswith("+00:00") and rec["pid"] == os.getpid()


def test_a_changed_image_and_a_failed_solve_are_recorded(case, capsys):
    (case.parent / "project_v1.png").write_bytes((DATA / "project_v1.png").read_bytes()[:-1] + b"x")
    doc = dict(GOLDEN, vanishing_lines={"X": GOLDEN["vanishing_lines"]["X"][:1]})
    case.write_text(json.dumps(doc))
    main(["measure", str(case), "--no-auto"])
    (rec,) = audit_log.read_records()
    assert rec["image_verified"] is False or rec["image_found"] is None
    assert rec["results"]["ok"] is False
    assert "too_few_lines" in [p["code"] for p in rec["results"]["problems"]]
    codes = [w["code"] for w in rec["load_warnings"]]
    assert codes and codes[0] in ("image_sha256_mismatch", "image_unreadable")


def test_analyze_records_each_image(tmp_path, capsys):
    folder = tmp_path / "photos"
    folder.mkdir()
    shutil.copy(DATA / "project_v1.png", folder / "a.png")
    shutil.copy(DATA / "project_v1.png", folder / "b.png")
    main(["analyze", str(folder), "--out-dir", str(tmp_path / "out")])
    recs = audit_log.read_records()
    assert [r["event"] for r in recs] == ["analyze", "analyze"]
    assert {Path(r["image_found"]["path"]).name for r in recs} == {"a.png", "b.png"}
    assert all(r["image_found"]["sha256"] == GOLDEN["image"]["sha256"] for r in recs)


def test_the_log_rotates_and_keeps_a_bounded_number_of_files():
    for i in range(60):
        assert audit_log.record("test", i=i, padding="x" * 200, max_bytes=2000, backups=3) is None
    files = sorted(p.name for p in audit_log.log_folder().iterdir())
    assert files == ["audit.log", "audit.log.1", "audit.log.2", "audit.log.3"]
    newest = audit_log.read_records()
    assert newest[-1]["i"] == 59
    assert all(os.path.getsize(audit_log.log_folder() / f) <= 2000 + 400 for f in files)


def test_an_unwritable_log_is_a_warning_and_the_command_still_works(
    case, tmp_path, monkeypatch, capsys
):
    blocker = tmp_path / "blocked"
    blocker.write_text("a file where the log folder should be")
    monkeypatch.setenv("SV3DVISION_LOG_DIR", str(blocker / "log"))
    assert main(["measure", str(case)]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["ok"] is True
    assert "warning: cannot write the audit log" in captured.err


def test_non_finite_values_are_written_as_null():
    assert audit_log.record("test", value=float("nan"), big=float("inf")) is None
    (rec,) = audit_log.read_records()
    assert rec["value"] is None and rec["big"] is None


def test_record_computation_for_the_gui_without_the_command_line(case):
    from sv3dvision.io.project import load_project
    from sv3dvision.model.controller import Controller

    loaded = load_project(case)
    solution = Controller(loaded.project).solution.as_dict()
    assert (
        audit_log.record_computation("gui_save", loaded=loaded, solution=solution, outputs=[case])
        is None
    )
    (rec,) = audit_log.read_records()
    assert rec["event"] == "gui_save" and "argv" not in rec
    assert rec["image_verified"] and rec["results"]["ok"]
    assert rec["outputs"][0]["sha256"] == rec["project_file"]["sha256"]
