"""(d) A built wheel carries the compiled translations (sv3dvision/i18n/*.qm, made by
pyside6-lrelease in setup.py's build_py), and what it carries is the shipped .ts compiled:
loaded by QTranslator it translates. The wheel is built from a copy of the sources with the
test environment's setuptools and PySide6 (no download: --no-build-isolation)."""

from __future__ import annotations

import os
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

    # installed, the program finds the .qm it carries (no source tree, nothing compiled)
    target = tmp_path / "site"
    done = subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-index"]
        + ["--target", str(target), str(wheel)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    code = (
        "from PySide6.QtCore import QCoreApplication; app = QCoreApplication([])\n"
        "from sv3dvision.ui import i18n\nfrom sv3dvision.app.translate import translate\n"
        "print(i18n.ts_path('es'), i18n.qm_path('es').name, i18n.install('es'), "
        "translate('report', 'Measurements'))\n"
    )
    env = dict(os.environ, PYTHONPATH=str(target), SV3DVISION_I18N_CACHE=str(tmp_path / "c"))
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path
    )
    assert done.stdout.split() == ["None", "sv3dvision_es.qm", "es", "Mediciones"], done.stderr
    assert not (tmp_path / "c").exists()
