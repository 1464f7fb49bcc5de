"""The court report as PDF (Qt, offscreen): the text layer (pdftotext) carries every table,
the labels, the hashes exactly (no ligatures), the integrity box, "page n of N"; the
metadata (pdfinfo); a tampered photo gives the box and no "no warnings" line; --strict
refuses; two reports of one project differ only in their date; pages render."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

REPO = Path(__file__).resolve().parents[2]
SAMPLES = REPO / "resources" / "samples"
SAMPLE = SAMPLES / "room.project.json"
POPPLER = shutil.which("pdftotext") is not None and shutil.which("pdfinfo") is not None
needs_poppler = pytest.mark.skipif(
    not POPPLER,
    reason="poppler-utils (pdftotext, pdfinfo) is not installed: the text-layer checks need it",
)
CODE = (
    "import sys, argparse; from sv3dvision.cli import report; from sv3dvision.cli.common "
    "import CommandError\np = argparse.ArgumentParser(); report.add_arguments(p)\n"
    "a = p.parse_args(sys.argv[1:])\ntry:\n    sys.exit(report.run(a))\n"
    "except CommandError as e:\n    print(e, file=sys.stderr); sys.exit(e.exit_code)\n"
)


def _run_report(project, out, *extra):
    """The report command run as a user would (a fresh interpreter, no display); its audit
    log goes to ``log/`` beside ``out``."""
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")
    }
    env["SV3DVISION_LOG_DIR"] = str(Path(out).parent / "log")
    return subprocess.run(
        [sys.executable, "-c", CODE, str(project), str(out), *extra],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=env,
        timeout=300,
    )


def _text(pdf) -> str:
    return subprocess.run(
        ["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout


CASE = (
    "--case",
    "CASE-2026-0042",
    "--title",
    "Sample room report",
    "--examiner",
    "J. Doe",
    "--organisation",
    "Forensic Lab",
)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "report.pdf"
    r = _run_report(SAMPLE, out, *CASE)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture
def tampered(tmp_path):
    """The sample project beside a photo that is not the one it was made with."""
    shutil.copy(SAMPLE, tmp_path / SAMPLE.name)
    (tmp_path / "room.jpg").write_bytes((SAMPLES / "room.jpg").read_bytes() + b"tampered")
    return tmp_path / SAMPLE.name


def test_pdf_is_a_pdf(report):
    data = report.read_bytes()
    assert data.startswith(b"%PDF-") and b"%%EOF" in data[-1024:]


@needs_poppler
def test_pdf_has_the_expected_text(report):
    from sv3dvision.io.image import sha256_file

    text = _text(report)
    assert "\ufb00" not in text and "\ufb01" not in text and "\ufb02" not in text  # no ligatures
    for needle in (
        "Sample room report",
        "CASE-2026-0042",
        "J. Doe",
        "Forensic Lab",
        "room.jpg",
        "1920 × 1080",
        sha256_file(SAMPLES / "room.jpg"),
        "the image file is the one the project was made with",
        "Warnings and problems",
        "None: the photograph was verified",
        "Measurements",
        "95 % interval",
        "person_height",
        "1.864",
        "0.027",
        "m (metres)",
        "Reference distances",
        "door_open_BL – door_open_BR",
        "3-D points",
        "X ± σ (m)",
        "Camera (3-VP calibration)",
        "how obtained",
        "focal length",
        "Vanishing points",
        "correlation",
        "Method and assumptions",
        "Reproducibility",
        "sv3dvision measure room.project.json",
        "Attestation",
        "Signature:",
        "Appendix. Vanishing directions",
        "residual",
        "page 1 of",
    ):
        assert needle in text, needle
    n = int(re.search(r"page 1 of (\d+)", text).group(1))
    assert f"page {n} of {n}" in text and n >= 4
    first = text.split("\f")[0]  # page 1: the case, the warnings and the measurements
    assert "CASE-2026-0042" in first and "Warnings and problems" in first
    assert "person_height" in first


@needs_poppler
def test_the_audit_log_entry_named_in_the_report_exists(report):
    from sv3dvision.io.audit_log import read_records

    entry = re.search(r"Audit-log entry +(report-\d{8}T\d{6}\.\d{3}Z)", _text(report)).group(1)
    records = read_records(report.parent / "log" / "audit.log")
    rec = next(r for r in records if r.get("entry_id") == entry)
    assert rec["event"] == "report" and rec["outputs"][0]["path"] == str(report.resolve())


@needs_poppler
def test_pdf_metadata(report):
    info = subprocess.run(
        ["pdfinfo", str(report)], capture_output=True, text=True, check=True
    ).stdout
    fields = dict(re.findall(r"^(\w+):\s+(.*)$", info, re.M))
    from sv3dvision.version import program_version

    assert fields["Title"] == "Sample room report" and fields["Author"] == "J. Doe"
    assert fields["Subject"] == "CASE-2026-0042"
    assert fields["Creator"] == f"sv3dvision {program_version()}" and fields["CreationDate"]
    meta = subprocess.run(
        ["pdfinfo", "-meta", str(report)], capture_output=True, text=True, check=True
    ).stdout
    assert 'pdfaid:part="1"' in meta and "CASE-2026-0042" in meta  # PDF/A-1b, XMP = Info


@needs_poppler
def test_hashes_and_words_are_in_the_text_layer_exactly(tmp_path):
    """Qt would draw "ff", "fi", "fl" as one ligature glyph (U+FB00-FB02) in the text layer."""
    from sv3dvision.app.report import CaseInfo, ImageInfo, build_report
    from sv3dvision.io.project import load_project
    from sv3dvision.model.controller import Controller
    from sv3dvision.ui.report_pdf import write_pdf

    loaded = load_project(SAMPLE)
    sol = Controller(loaded.project).solution
    recorded = "0ff1" + "ab" * 28 + "ffff"
    found = "ff00" + "cd" * 28 + "99ff"
    case = CaseInfo("fi-fl-ffi-ffl", "Office affidavit", "Fiona Flynn", "Offices of fluff")
    content = build_report(
        loaded.project,
        sol,
        loaded.image.bgr(),
        ImageInfo("room.jpg", 1920, 1080, recorded, found),
        case,
    )
    text = _text(write_pdf(content, tmp_path / "r.pdf"))
    for needle in (
        recorded,
        found,
        "fi-fl-ffi-ffl",
        "Office affidavit",
        "Fiona Flynn",
        "Offices of fluff",
        "the image file is not the one",
    ):
        assert needle in text, needle


@needs_poppler
def test_a_tampered_photo_gives_the_box_and_no_no_warnings_line(tampered, tmp_path):
    out = tmp_path / "r.pdf"
    r = _run_report(tampered, out, "--case", "C1")
    assert r.returncode == 0, r.stderr
    text = _text(out)
    first = text.split("\f")[0]
    assert "INTEGRITY CHECK FAILED" in first and "must not be relied on" in first
    assert first.index("INTEGRITY CHECK FAILED") < first.index("Warnings and problems")
    warnings = first[first.index("Warnings and problems") :]
    assert "integrity: image.sha256: the image file is not the one" in warnings
    assert "no warnings" not in text and "None: the photograph" not in text


def test_strict_refuses_a_tampered_photo(tampered, tmp_path):
    out = tmp_path / "r.pdf"
    r = _run_report(tampered, out, "--strict")
    assert r.returncode == 2 and not out.exists() and "Traceback" not in r.stderr
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("--strict: image.sha256: the image file is not the one")
    r = _run_report(SAMPLE, out, "--strict")  # a verified photo is reported
    assert r.returncode == 0 and out.exists(), r.stderr


@needs_poppler
def test_two_reports_of_one_project_differ_only_in_their_date(report, tmp_path):
    again = tmp_path / "again.pdf"
    assert _run_report(SAMPLE, again, *CASE).returncode == 0

    def undated(text):
        stamp = r"\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2} \S+ \(UTC[+-]\d{2}:\d{2}\)"
        text = re.sub(stamp, "DATE", text)
        return re.sub(r"report-\d{8}T\d{6}\.\d{3}Z", "DATE", text)  # the audit entry: a time

    a, b = _text(report), _text(again)
    assert undated(a) == undated(b)


@pytest.mark.skipif(
    shutil.which("pdftoppm") is None,
    reason="pdftoppm (poppler-utils) is not installed: page rendering needs it",
)
def test_pages_render(report, tmp_path):
    subprocess.run(
        ["pdftoppm", "-png", "-r", "40", str(report), str(tmp_path / "page")], check=True
    )
    pages = sorted(tmp_path.glob("page*.png"))
    assert len(pages) >= 4
    import cv2

    for p in pages:
        img = cv2.imread(str(p))
        assert img is not None and img.shape[0] > img.shape[1]  # A4 portrait
        assert img.std() > 10  # not blank


def test_unreadable_project_is_one_line_no_traceback(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    out = tmp_path / "r.pdf"
    r = _run_report(bad, out)
    assert r.returncode == 2 and "Traceback" not in r.stderr and not out.exists()


def test_add_subject_is_a_valid_incremental_update():
    from sv3dvision.app.report import ReportContent
    from sv3dvision.ui.report_pdf import add_subject, pdf_bytes

    pdf = pdf_bytes(ReportContent("<p>x</p>", title="T", author="A", creator="C"))
    out = add_subject(pdf, "Case (1) \\ é")
    assert out.startswith(pdf) and out.rstrip().endswith(b"%%EOF")  # Qt's bytes kept
    xref = int(re.findall(rb"startxref\s+(\d+)", out)[-1])
    assert out[xref : xref + 4] == b"xref"
    assert b"/Prev" in out[xref:] and b"dc:description" in out[len(pdf) :]
    assert add_subject(b"not a pdf", "x") == b"not a pdf"


def _big_project(n_points: int = 200, n_measurements: int = 60):
    """The sample with ``n_points`` more floor points on a grid and ``n_measurements``
    distances between them."""
    from sv3dvision.io.project import load_project
    from sv3dvision.model.project import Measurement, Point

    loaded = load_project(SAMPLE)
    p = loaded.project
    us, vs = np.linspace(300, 1800, 20), np.linspace(700, 1040, n_points // 20)
    names = []
    for i, (u, v) in enumerate((u, v) for v in vs for u in us):
        name = f"grid_{i:03d}"
        p.points[name] = Point((float(u), float(v)), "floor")
        names.append(name)
    for k in range(n_measurements):
        p.measurements.append(
            Measurement(
                f"d{k:02d}", "distance", (names[k], names[-1 - k]), label=f"grid distance {k}"
            )
        )
    return loaded


@needs_poppler
def test_a_report_of_60_measurements_and_200_points_breaks_tables_with_headers(tmp_path, capsys):
    from sv3dvision.app.report import CaseInfo, report_of_loaded
    from sv3dvision.model.controller import Controller
    from sv3dvision.ui.report_pdf import printable_width_px, write_pdf

    loaded = _big_project()
    t0 = time.perf_counter()
    sol = Controller(loaded.project).solution
    t1 = time.perf_counter()
    content = report_of_loaded(loaded, sol, CaseInfo("BIG"), figure_width_px=printable_width_px())
    t2 = time.perf_counter()
    out = write_pdf(content, tmp_path / "big.pdf")
    t3 = time.perf_counter()
    with capsys.disabled():
        print(
            f"\n60 measurements, 219 points: solve {t1 - t0:.2f} s, content {t2 - t1:.2f} s, "
            f"PDF {t3 - t2:.2f} s, total {t3 - t0:.2f} s (target < 10 s), "
            f"{out.stat().st_size / 1e6:.1f} MB"
        )
    text = _text(out)
    pages = text.split("\f")
    measurement_pages = [i for i, pg in enumerate(pages) if re.search(r"\bd\d\d +distanc", pg)]
    point_pages = [i for i, pg in enumerate(pages) if re.search(r"grid_\d{3} +floor", pg)]
    assert len(measurement_pages) >= 2 and len(point_pages) >= 2  # the tables span pages
    for i in measurement_pages:  # each page of the measurements table has its header
        assert "95 % interval" in pages[i], i
    for i in point_pages:
        assert "X ± σ (m)" in pages[i], i
    assert all(f"grid distance {k}" in text for k in range(60))
    assert all(f"grid_{k:03d}" in text for k in range(200))
