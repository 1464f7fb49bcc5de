"""The layer rule ``ui, cli -> app -> io -> model -> core``, proved two ways.

1. At run time: every module of core, model, io, app (and the command line, which must work
   on a machine with no display) imports in a fresh interpreter in which Qt, pyvista and VTK
   cannot be imported at all.
2. Statically: the imports written in each module (parsed with ast, relative imports
   resolved) point downward only; core imports only the standard library, numpy, scipy and
   OpenCV, and does no file I/O; the two shells, ui and cli, do not import each other (but
   for the named exceptions below).
"""

from __future__ import annotations

import ast
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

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
            return (
                None if _within(target, "sv3dvision.core") else "core must not import other layers"
            )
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
                name = (
                    f.id
                    if isinstance(f, ast.Name)
                    else f.attr
                    if isinstance(f, ast.Attribute)
                    else ""
                )
                if name in (
                    "open",
                    "imread",
                    "imwrite",
                    "imdecode",
                    "imencode",
                    "load",
                    "save",
                    "loadtxt",
                    "savetxt",
                    "savez",
                    "savez_compressed",
                    "fromfile",
                    "tofile",
                ):
                    bad.append(f"{path.relative_to(REPO)}:{node.lineno}: calls {name}()")
    assert bad == []


# The layers each layer sits below, which it must not import (core: the stricter test above).
ABOVE = {"model": ("io", "app", "ui", "cli"), "io": ("app", "ui", "cli"), "app": ("ui", "cli")}


@pytest.mark.parametrize("layer", ABOVE)
def test_a_layer_imports_nothing_above_it_and_no_gui(layer):
    above = tuple(f"sv3dvision.{name}" for name in ABOVE[layer])

    def forbidden(target: str) -> str | None:
        if _within(target, *above):
            return f"{layer} sits below {', '.join(ABOVE[layer])}"
        if target.split(".")[0] in GUI_ROOTS:
            return f"{layer} has no GUI"
        return None

    assert _violations(layer, forbidden) == []


# The command line reaches into ui only here, each for a reason; an entry whose import is gone
# must be removed (test_the_shell_exceptions_are_all_still_needed), so the list only shrinks.
CLI_UI_EXCEPTIONS = {
    ("sv3dvision/cli/gui.py", "sv3dvision.ui.app"),  # the `gui` command starts the window
    ("sv3dvision/cli/report.py", "sv3dvision.ui.report_pdf"),  # the PDF is laid out by Qt
}


def _shell_imports(layer: str, other: str) -> set[tuple[str, str]]:
    return {
        (path.relative_to(REPO).as_posix(), target)
        for path in _modules(layer)
        for target, _ in _imports(path)
        if _within(target, f"sv3dvision.{other}")
    }


def test_the_shells_do_not_import_each_other():
    assert _shell_imports("ui", "cli") == set()
    assert _shell_imports("cli", "ui") <= CLI_UI_EXCEPTIONS


def test_the_shell_exceptions_are_all_still_needed():
    assert CLI_UI_EXCEPTIONS <= _shell_imports("cli", "ui")


def test_the_static_check_resolves_and_catches_bad_imports(tmp_path):
    resolved = dict(_imports(PACKAGE / "model" / "controller.py"))
    assert "sv3dvision.core.solve" in resolved and "sv3dvision.model.commands" in resolved
    bad = tmp_path / "bad.py"
    bad.write_text(
        "from ..io import project\nfrom . import frames\ndef f():\n    import PySide6.QtCore\n"
    )
    assert _imports(bad, "sv3dvision.core.bad") == [
        ("sv3dvision.io", 1),
        ("sv3dvision.core.frames", 2),
        ("PySide6.QtCore", 4),
    ]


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


def test_core_model_io_app_cli_import_with_qt_pyvista_vtk_blocked():
    r = subprocess.run(
        [sys.executable, "-c", BLOCKER], capture_output=True, text=True, cwd=REPO, timeout=300
    )
    assert r.returncode == 0, r.stderr
    assert int(r.stdout.strip()) >= 15  # every module was really imported
