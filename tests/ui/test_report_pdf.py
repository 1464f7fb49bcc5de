"""The court report: a PDF is produced with Qt (offscreen), has the expected text and its
pages render."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "resources" / "samples" / "room.project.json"


def _run_report(tmp_path, *extra):
    """The report command run as a user would (a fresh interpreter, no display)."""
    out = tmp_path / "report.pdf"
    code = ("import sys, argparse; from sv3dvision.cli import report; from sv3dvision.cli.common "
            "import CommandError\np = argparse.ArgumentParser(); report.add_arguments(p)\n"
            "a = p.parse_args(sys.argv[1:])\ntry:\n    sys.exit(report.run(a))\n"
            "except CommandError as e:\n    print(e, file=sys.stderr); sys.exit(e.exit_code)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    r = subprocess.run([sys.executable, "-c", code, str(SAMPLE), str(out), *extra],
                       capture_output=True, text=True, cwd=REPO, env=env, timeout=300)
    return r, out


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    r, out = _run_report(tmp, "--case", "CASE-2026-0042", "--title", "Sample room report",
                         "--examiner", "J. Doe")
    assert r.returncode == 0, r.stderr
    return out


def test_pdf_is_a_pdf(report):
    data = report.read_bytes()
    assert data.startswith(b"%PDF-") and b"%%EOF" in data[-1024:]


@pytest.mark.skipif(shutil.which("pdftotext") is None,
                    reason="pdftotext (poppler-utils) is not installed: the text check needs it")
def test_pdf_has_the_expected_text(report):
    from sv3dvision.io.image import sha256_file
    text = subprocess.run(["pdftotext", "-layout", str(report), "-"], capture_output=True,
                          text=True, check=True).stdout
    for needle in ("Sample room report", "CASE-2026-0042", "J. Doe", "room.jpg", "1920 × 1080",
                   sha256_file(REPO / "resources" / "samples" / "room.jpg"),
                   "the image file is the one the project was made with".replace("fi", "\ufb01"),
                   "Method", "focal length", "Reference distances", "door_open_BL – door_open_BR",
                   "Measurements", "person_height", "1.8643", "95 % interval", "Warnings",
                   "page 1 of"):
        assert needle in text or needle.replace("\ufb01", "fi") in text.replace("\ufb01", "fi"), needle


@pytest.mark.skipif(shutil.which("pdftoppm") is None,
                    reason="pdftoppm (poppler-utils) is not installed: page rendering needs it")
def test_pages_render(report, tmp_path):
    subprocess.run(["pdftoppm", "-png", "-r", "40", str(report), str(tmp_path / "page")], check=True)
    pages = sorted(tmp_path.glob("page*.png"))
    assert len(pages) >= 2
    import cv2
    first = cv2.imread(str(pages[0]))
    assert first is not None and first.shape[0] > first.shape[1]  # A4 portrait
    assert first.std() > 20  # not blank: text and the photo are on it


def test_unreadable_project_is_one_line_no_traceback(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    out = tmp_path / "r.pdf"
    code = ("import sys, argparse; from sv3dvision.cli import report; from sv3dvision.cli.common "
            "import CommandError\np = argparse.ArgumentParser(); report.add_arguments(p)\n"
            "a = p.parse_args(sys.argv[1:])\ntry:\n    sys.exit(report.run(a))\n"
            "except CommandError as e:\n    print(e, file=sys.stderr); sys.exit(e.exit_code)\n")
    r = subprocess.run([sys.executable, "-c", code, str(bad), str(out)], capture_output=True,
                       text=True, cwd=REPO, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr and not out.exists()


def test_report_html_is_pure_and_names_the_figure():
    from sv3dvision.io.report_content import FIGURE_NAME, CaseInfo, ImageInfo, build_report
    from sv3dvision.io.project import load_project
    from sv3dvision.model.controller import Controller
    loaded = load_project(SAMPLE)
    sol = Controller(loaded.project).solution
    info = ImageInfo("room.jpg", 1920, 1080, loaded.project.image.sha256, "0" * 64)
    content = build_report(loaded.project, sol, loaded.image.bgr(), info, CaseInfo("C1"))
    assert f'src="{FIGURE_NAME}"' in content.html and content.images[FIGURE_NAME][:4] == b"\x89PNG"
    assert "WARNING: the image file differs" in content.html  # a wrong hash is said loudly
    # the horizon's heights at both edges, with σ and the 95 % interval, in words
    he = sol.camera.horizon_edges
    for k, side in enumerate(("left", "right")):
        lo, hi = he.ci95[k]
        assert (f"At the {side} edge (column {he.u[k]:.0f}) the horizon is at a height of {he.v[k]:.1f} px, "
                f"with a standard deviation of {he.sigma[k]:.1f} px: with 95 % confidence it lies between "
                f"{lo:.1f} px and {hi:.1f} px.") in content.html


def test_report_says_how_k1_k2_are_known():
    # an estimated k1 is reported with its σ (it is propagated); a k2 not estimated beside it
    # is "held at 0"; typed values are "given (exact)"; nothing entered is "assumed 0"
    from dataclasses import replace
    from sv3dvision.io.report_content import _k_sigma_text
    from sv3dvision.io.project import load_project
    p = load_project(SAMPLE).project
    est = replace(p, camera=replace(p.camera, k1=-0.03, k2=0.0, k_sigma=(0.0012, 0.0)))
    assert _k_sigma_text(est, 0, -0.03) == "0.0012" and _k_sigma_text(est, 1, 0.0) == "held at 0"
    typed = replace(p, camera=replace(p.camera, k1=-0.03, k2=0.0, k_sigma=None))
    assert _k_sigma_text(typed, 0, -0.03) == "given (exact)" and _k_sigma_text(typed, 1, 0.0) == "assumed 0"


def test_report_says_why_the_horizon_has_no_heights():
    from types import SimpleNamespace

    from sv3dvision.core.horizon import horizon_edges
    from sv3dvision.io.report_content import horizon_text
    he = horizon_edges(np.array([np.nan, np.nan, 0.0]), None, 640, 480)
    text = " ".join(horizon_text(SimpleNamespace(horizon_edges=he, k1=0.0, k2=0.0)))
    assert "cannot be given" in text and "vertical" in text
    he = horizon_edges(np.array([-900.0, -800.0, -0.5]), None, 640, 480, "no covariance is known")
    text = " ".join(horizon_text(SimpleNamespace(horizon_edges=he, k1=-0.1, k2=0.0)))
    assert "above the image" in text and "No uncertainty can be given" in text and "lens distortion" in text
