"""Compile the translations (resources/i18n/*.ts -> sv3dvision/i18n/*.qm) when a wheel is
built; the rest of the build is declared in pyproject.toml (see build_backend/)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


def _lrelease() -> list[str]:
    here = Path(sys.executable).parent
    for name in ("pyside6-lrelease", "pyside6-lrelease.exe"):
        if (here / name).is_file():
            return [str(here / name)]
    found = shutil.which("pyside6-lrelease")
    if found:
        return [found]
    raise SystemExit(
        "building a wheel needs pyside6-lrelease (pip install PySide6-Essentials) to compile "
        "the translations"
    )


class BuildWithTranslations(build_py):
    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install compiles them on first use (sv3dvision.ui.i18n)
        out = Path(self.build_lib) / "sv3dvision" / "i18n"
        out.mkdir(parents=True, exist_ok=True)
        for ts in sorted((HERE / "resources" / "i18n").glob("*.ts")):
            qm = out / (ts.stem + ".qm")
            subprocess.run([*_lrelease(), "-silent", str(ts), "-qm", str(qm)], check=True)


setup(cmdclass={"build_py": BuildWithTranslations})
