# PyInstaller spec: one-folder build of sv3dvision (GUI and command line in one program).
# Build with installer/build_linux.sh, build_macos.sh or build_windows.ps1, which run
#   pyinstaller --noconfirm --clean installer/sv3dvision.spec
# from the repository root. The result is dist/sv3dvision/ (dist/sv3dvision.app on macOS).
import sys
from pathlib import Path
import tomllib

from PyInstaller.utils.hooks import collect_data_files, collect_submodules, copy_metadata

ROOT = Path(SPECPATH).resolve().parent  # the repository (SPECPATH is this file's folder)
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]

# sv3dvision.resources looks for <package>/../resources: in the bundle, <_MEIPASS>/resources.
datas = [(str(ROOT / "resources" / d), f"resources/{d}") for d in ("schema", "samples")]
datas += [(str(ROOT / "resources" / "docs" / "project-file.md"), "resources/docs")]
datas += copy_metadata("sv3dvision")  # program_version() reads the distribution's metadata
datas += copy_metadata("platformdirs")
# the compiled translations the wheel carries (sv3dvision/i18n/*.qm, setup.py's build_py)
datas += collect_data_files("sv3dvision", includes=["i18n/*.qm"])

# The CLI imports its commands by name (importlib), which PyInstaller cannot see.
hiddenimports = collect_submodules("sv3dvision")

# Not used by the program; leaving them out keeps the bundle smaller. (matplotlib stays:
# pyvista.plotting imports it for its colours, and the 3-D view needs pyvista.plotting.)
excludes = ["tkinter", "IPython", "pytest", "hypothesis", "PySide6.QtWebEngineCore",
            "PySide6.Qt3DCore", "PySide6.QtQuick", "PySide6.QtQml", "PySide6.QtMultimedia"]

# Two programs sharing one folder: `sv3dvision` (console: the command line, and `gui`) and
# `sv3dvision-gui` (no console window: shortcuts and file associations on Windows/macOS).
a = Analysis([str(ROOT / "installer" / "entry.py"), str(ROOT / "installer" / "entry_gui.py")],
             pathex=[str(ROOT)], datas=datas, hiddenimports=hiddenimports, excludes=excludes,
             noarchive=False)
pyz = PYZ(a.pure)
cli_script = [s for s in a.scripts if s[0] not in ("entry_gui",)]
gui_script = [s for s in a.scripts if s[0] not in ("entry",)]
exe = EXE(pyz, cli_script, [], exclude_binaries=True, name="sv3dvision", console=True,
          upx=False, icon=None)
exe_gui = EXE(pyz, gui_script, [], exclude_binaries=True, name="sv3dvision-gui", console=False,
              upx=False, icon=None)
coll = COLLECT(exe, exe_gui, a.binaries, a.datas, strip=False, upx=False, name="sv3dvision")
if sys.platform == "darwin":
    app = BUNDLE(coll, name="sv3dvision.app", bundle_identifier="org.sv3dvision.app",
                 info_plist={"NSHighResolutionCapable": True, "CFBundleExecutable": "sv3dvision-gui",
                             "CFBundleShortVersionString": VERSION})
