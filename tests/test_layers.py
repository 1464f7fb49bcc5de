"""The layer rule ``ui -> io -> model -> core``, proved two ways.

1. At run time: every module of core, model, io (and the command line, which must work on a
   machine with no display) imports in a fresh interpreter in which Qt, pyvista and VTK
   cannot be imported at all.
2. Statically: the imports written in each module (parsed with ast, relative imports
   resolved) point downward only; core imports only the standard library, numpy, scipy and
   OpenCV, and does no file I/O.
"""
from __future__ import annotations

import ast
import subprocess
import sys
import textwrap
from pathlib import Path


REPO = Path(__file__).resolve().parent.parent
PACKAGE = REPO / "sv3dvision"
BLOCKED = ("PySide6", "shiboken6", "PyQt5", "PyQt6", "pyvista", "pyvistaqt", "vtk", "vtkmodules")
GUI_ROOTS = set(BLOCKED) | {"PySide2", "matplotlib", "trimesh"}

# Standard-library modules whose only purpose is touching files: core must not use them.
FILE_IO_MODULES = {"io", "pathlib", "shutil", "tempfile", "glob", "fileinput", "pickle", "shelve"}
CORE_THIRD_PARTY = {"numpy", "scipy", "cv2"}


def _module_name(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules(layer: str) -> list[Path]:
    return sorted((PACKAGE / layer).rglob("*.py"))


def _imports(path: Path, name: str | None = None) -> list[tuple[str, int]]:
    """Absolute names of every module ``path`` (module ``name``) imports, anywhere in the
    file (also inside functions), with their lines."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    name = name or _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
                if not node.module:  # from . import x, y: each is a module or a name
                    out += [(f"{target}.{alias.name}", node.lineno) for alias in node.names]
                    continue
            else:
                target = node.module
            out.append((target, node.lineno))
    return out


def _violations(layer: str, forbidden) -> list[str]:
    bad = []
    for path in _modules(layer):
        for target, line in _imports(path):
            reason = forbidden(target)
            if reason:
                bad.append(f"{path.relative_to(REPO)}:{line}: imports {target} ({reason})")
    return bad


def _within(target: str, *packages: str) -> bool:
    return any(target == p or target.startswith(p + ".") for p in packages)


def test_core_imports_only_stdlib_numpy_scipy_cv2_and_no_file_io():
    def forbidden(target: str) -> str | None:
        root = target.split(".")[0]
        if root == "sv3dvision":
            return None if _within(target, "sv3dvision.core") else "core must not import other layers"
        if root in FILE_IO_MODULES:
            return "core does no file I/O"
        if root in CORE_THIRD_PARTY or root in sys.stdlib_module_names or root == "__future__":
            return None
        return "core may use only numpy, scipy and cv2"
    assert _violations("core", forbidden) == []


def test_core_never_opens_files():
    bad = []
    for path in _modules("core"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call):
                f = node.func
                name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
                if name in ("open", "imread", "imwrite", "imdecode", "imencode", "load", "save",
                            "loadtxt", "savetxt", "savez", "savez_compressed", "fromfile", "tofile"):
                    bad.append(f"{path.relative_to(REPO)}:{node.lineno}: calls {name}()")
    assert bad == []


def test_model_imports_no_io_ui_or_gui():
    def forbidden(target: str) -> str | None:
        if _within(target, "sv3dvision.io", "sv3dvision.ui", "sv3dvision.cli"):
            return "model sits below io and ui"
        if target.split(".")[0] in GUI_ROOTS:
            return "model has no GUI"
        return None
    assert _violations("model", forbidden) == []


def test_io_imports_no_ui_or_gui():
    def forbidden(target: str) -> str | None:
        if _within(target, "sv3dvision.ui", "sv3dvision.cli"):
            return "io sits below ui"
        if target.split(".")[0] in GUI_ROOTS:
            return "io has no GUI"
        return None
    assert _violations("io", forbidden) == []


def test_the_static_check_resolves_and_catches_bad_imports(tmp_path):
    resolved = dict(_imports(PACKAGE / "model" / "controller.py"))
    assert "sv3dvision.core.solve" in resolved and "sv3dvision.model.commands" in resolved
    bad = tmp_path / "bad.py"
    bad.write_text("from ..io import project\nfrom . import frames\n"
                   "def f():\n    import PySide6.QtCore\n")
    assert _imports(bad, "sv3dvision.core.bad") == [
        ("sv3dvision.io", 1), ("sv3dvision.core.frames", 2), ("PySide6.QtCore", 4)]


BLOCKER = textwrap.dedent(f"""
    import importlib, pkgutil, sys

    BLOCKED = {BLOCKED!r}

    class Blocker:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in BLOCKED:
                raise ImportError(f"{{name}} is blocked: the layer must not need it")
            return None

    sys.meta_path.insert(0, Blocker())
    for name in BLOCKED:
        assert name not in sys.modules
    try:
        import PySide6  # the blocker must work, or this test proves nothing
    except ImportError:
        pass
    else:
        raise SystemExit("blocker failed")

    import sv3dvision
    names = []
    for layer in ("core", "model", "io", "app", "cli"):
        pkg = importlib.import_module(f"sv3dvision.{{layer}}")
        names.append(pkg.__name__)
        for info in pkgutil.walk_packages(pkg.__path__, prefix=pkg.__name__ + "."):
            names.append(info.name)
    for name in names:
        importlib.import_module(name)
    import sv3dvision.resources, sv3dvision.version
    loaded = sorted(m for m in sys.modules if m.split(".")[0] in BLOCKED)
    assert not loaded, loaded
    print(len(names))
""")


# The one place the command line uses ui: the report's PDF is laid out by Qt's QTextDocument
# (sv3dvision.ui.report_pdf), imported inside cli.report.run only, after the content was
# built by sv3dvision.app.report without Qt. (``gui`` is the command that starts the GUI.)
CLI_UI_EXCEPTIONS = {("sv3dvision.cli.report", "sv3dvision.ui.report_pdf"),
                     ("sv3dvision.cli.gui", "sv3dvision.ui.app")}


def test_app_imports_no_ui_cli_or_gui():
    def forbidden(target: str) -> str | None:
        if _within(target, "sv3dvision.ui", "sv3dvision.cli"):
            return "app sits below ui and cli"
        if target.split(".")[0] in GUI_ROOTS:
            return "app has no GUI"
        return None
    assert _violations("app", forbidden) == []


def test_cli_imports_ui_only_for_the_report_pdf():
    bad = []
    for path in _modules("cli"):
        name = _module_name(path)
        for target, line in _imports(path):
            if _within(target, "sv3dvision.ui") and (name, target) not in CLI_UI_EXCEPTIONS:
                bad.append(f"{path.relative_to(REPO)}:{line}: imports {target}")
    assert bad == []
    # the exception is real (else this list goes stale) and only inside a function
    tree = ast.parse((PACKAGE / "cli" / "report.py").read_text(encoding="utf-8"))
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    assert not any("ui" in (n.module or "") for n in top if isinstance(n, ast.ImportFrom))
    assert ("sv3dvision.ui.report_pdf" in dict(_imports(PACKAGE / "cli" / "report.py")))


def test_core_model_io_cli_import_with_qt_pyvista_vtk_blocked():
    r = subprocess.run([sys.executable, "-c", BLOCKER], capture_output=True, text=True,
                       cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr
    assert int(r.stdout.strip()) >= 15  # every module was really imported
