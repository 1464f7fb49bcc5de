"""Without the `gui` extra (no PySide6, pyvista, VTK) the command line still measures, and
the commands that need the desktop stack say in one line what to install (issue 21)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from sv3dvision.cli import missing_desktop_library

SAMPLE = Path(__file__).resolve().parent.parent / "resources" / "samples" / "room.project.json"
WITHOUT_DESKTOP = """
import sys
for m in ("PySide6", "shiboken6", "pyvista", "pyvistaqt", "vtk", "vtkmodules"):
    sys.modules[m] = None   # as if not installed: importing them raises ModuleNotFoundError
from sv3dvision.cli import main
sys.exit(main(sys.argv[1:]))
"""


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", WITHOUT_DESKTOP, *args], capture_output=True, text=True, timeout=120
    )


def test_measure_works_without_the_desktop_stack(tmp_path):
    out = tmp_path / "m.json"
    r = _run("measure", str(SAMPLE), "--json", str(out))
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text())["ok"] is True


def test_report_and_gui_name_the_extra_in_one_line(tmp_path):
    for args in (
        ("report", str(SAMPLE), str(tmp_path / "r.pdf")),
        ("gui", str(SAMPLE), "--screenshot", str(tmp_path / "s.png")),
    ):
        r = _run(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert r.stderr.count("\n") == 1 and "sv3dvision[gui]" in r.stderr, r.stderr
        assert "Traceback" not in r.stderr
    assert not any(tmp_path.iterdir())


def test_missing_system_library_names_the_script():
    err = ImportError("libEGL.so.1: cannot open shared object file: No such file or directory")
    assert "libEGL.so.1" in missing_desktop_library(err)
    assert "install-system-packages.sh --gui" in missing_desktop_library(err)
    missing = ModuleNotFoundError("No module named 'pyvista'", name="pyvista")
    assert "sv3dvision[gui]" in missing_desktop_library(missing)


def test_other_import_errors_are_not_disguised():
    assert missing_desktop_library(ModuleNotFoundError("x", name="numpy")) is None
    assert missing_desktop_library(ImportError("cannot import name 'f' from 'g'")) is None
