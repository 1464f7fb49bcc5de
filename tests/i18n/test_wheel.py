"""(d) A built wheel carries the compiled translations (sv3dvision/i18n/*.qm, made by
pyside6-lrelease in setup.py's build_py), and what it carries is the shipped .ts compiled:
loaded by QTranslator it translates. The wheel is built from a copy of the sources with the
test environment's setuptools and PySide6 (no download: --no-build-isolation)."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PARTS = ("pyproject.toml", "setup.py", "README.md", "build_backend", "sv3dvision", "resources")


def test_the_wheel_contains_the_compiled_translations(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in PARTS:
        p = REPO / name
        if p.is_dir():
            shutil.copytree(p, src / name, ignore=ignore)
        else:
            shutil.copy(p, src / name)
    out = tmp_path / "dist"
    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation"]
        + ["--no-index", "-w", str(out), str(src)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    (wheel,) = out.glob("sv3dvision-*.whl")
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        assert "sv3dvision/i18n/sv3dvision_es.qm" in names, names
        qm = tmp_path / "es.qm"
        qm.write_bytes(z.read("sv3dvision/i18n/sv3dvision_es.qm"))

    from PySide6.QtCore import QCoreApplication, QTranslator

    QCoreApplication.instance() or QCoreApplication([])
    t = QTranslator()
    assert t.load(str(qm))
    assert t.translate("report", "Measurements") == "Mediciones"
    assert t.translate("Dates", "December") == "diciembre"
