"""Make resources/docs/report-page1.png and report-page2.png: the first two pages of the
sample's court report, rendered by poppler's pdftoppm at 80 dpi.

    python resources/docs/make_report_pages.py
"""

import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "resources" / "docs"

with tempfile.TemporaryDirectory() as tmp:
    pdf = Path(tmp) / "report.pdf"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "sv3dvision",
            "report",
            str(REPO / "resources" / "samples" / "room.project.json"),
            str(pdf),
            "--case",
            "CASE-2026-0042",
            "--title",
            "Sample room report",
            "--examiner",
            "J. Doe",
            "--organisation",
            "Forensic Lab",
        ],
        check=True,
        cwd=REPO,
    )
    subprocess.run(
        ["pdftoppm", "-png", "-r", "80", "-f", "1", "-l", "2", str(pdf), str(Path(tmp) / "page")],
        check=True,
    )
    # pdftoppm pads the page number to the width of the page count (page-1 or page-01)
    for k, png in enumerate(sorted(Path(tmp).glob("page-*.png")), start=1):
        (DOCS / f"report-page{k}.png").write_bytes(png.read_bytes())
        print(DOCS / f"report-page{k}.png")
