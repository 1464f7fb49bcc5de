"""Make the Spanish pictures of the README: resources/docs/screenshot-main-es.png (the main
window on the sample, ``gui --lang es --screenshot``; run it under ``xvfb-run -a`` so that the
3-D view renders) and resources/docs/report-page1-es.png (page 1 of the sample's report with
``report --lang es``, rendered by poppler's pdftoppm at 80 dpi).

    xvfb-run -a python resources/docs/make_spanish_pictures.py
"""

import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "resources" / "docs"
SAMPLE = REPO / "resources" / "samples" / "room.project.json"


def run(*args: str) -> None:
    subprocess.run([sys.executable, "-m", "sv3dvision", *args], check=True, cwd=REPO)


with tempfile.TemporaryDirectory() as tmp:
    shot = Path(tmp) / "main.png"
    run("gui", str(SAMPLE), "--lang", "es", "--screenshot", str(shot))
    (DOCS / "screenshot-main-es.png").write_bytes(shot.read_bytes())
    print(DOCS / "screenshot-main-es.png")
    pdf = Path(tmp) / "informe.pdf"
    run(
        "report",
        str(SAMPLE),
        str(pdf),
        "--lang",
        "es",
        "--case",
        "CASO-2026-0042",
        "--title",
        "Informe de la sala de ejemplo",
        "--examiner",
        "J. Pérez",
        "--organisation",
        "Laboratorio de Criminalística",
    )
    subprocess.run(
        ["pdftoppm", "-png", "-r", "80", "-f", "1", "-l", "1", str(pdf), str(Path(tmp) / "page")],
        check=True,
    )
    (png,) = Path(tmp).glob("page-*.png")
    (DOCS / "report-page1-es.png").write_bytes(png.read_bytes())
    print(DOCS / "report-page1-es.png")
