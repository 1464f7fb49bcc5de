"""Find user-visible string literals not wrapped for translation (an AST scan).

GUI modules: a text literal (or f-string) passed to a Qt call that shows text to the user
(``setText``, ``setToolTip``, ``QLabel(...)``, ``showMessage``, ``addAction``, a message
box...) or to the window's prompts (``error``), and not inside ``translate(...)`` /
``QT_TRANSLATE_NOOP(...)``. Report modules: any literal with two words or more of prose
(after removing HTML tags, entities, ``{placeholders}`` and CSS) that is not a docstring and
not inside a translation call.

``python -m tests.i18n.scan`` lists the findings as ``file:line: text``.
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
UI = REPO / "sv3dvision" / "ui"
REPORT_MODULES = [
    REPO / "sv3dvision" / "app" / name
    for name in (
        "report.py",
        "report_html.py",
        "report_text.py",
        "report_tables.py",
        "report_figures.py",
        "findings.py",
    )
]

# translate() and the report's one-argument shorthands for it (_t, _c: their texts are listed
# for lupdate in each module's _FOR_LUPDATE, which tests/app/test_report.py keeps complete)
WRAPPERS = {"translate", "QT_TRANSLATE_NOOP", "QT_TR_NOOP", "tr", "_t", "_c"}

# methods and constructors whose string arguments the user reads
TEXT_SINKS = {
    # widgets and actions
    "setText",
    "setToolTip",
    "setStatusTip",
    "setWhatsThis",
    "setWindowTitle",
    "setPlaceholderText",
    "setSuffix",
    "setPrefix",
    "setSpecialValueText",
    "setTitle",
    "setLabelText",
    "setHorizontalHeaderLabels",
    "setVerticalHeaderLabels",
    "setHeaderLabels",
    "setTabText",
    "setItemText",
    "setInformativeText",
    "setDetailedText",
    "setButtonText",
    "addMenu",
    "addAction",
    "addItem",
    "addItems",
    "addTab",
    "insertItem",
    "addButton",
    "addRow",
    "setWindowIconText",
    "setAccessibleName",
    "setAccessibleDescription",
    "showMessage",
    "setFormat",
    "setCancelButtonText",
    "setNameFilter",
    "setNameFilters",
    "QLabel",
    "QPushButton",
    "QCheckBox",
    "QRadioButton",
    "QGroupBox",
    "QAction",
    "QToolButton",
    "QDockWidget",
    "QMenu",
    "QTableWidgetItem",
    "QTreeWidgetItem",
    "QListWidgetItem",
    "QStandardItem",
    "QProgressDialog",
    "QMessageBox",
    "QCommandLinkButton",
    # static dialogs
    "critical",
    "warning",
    "information",
    "question",
    "about",
    "getText",
    "getItem",
    "getDouble",
    "getInt",
    "getOpenFileName",
    "getSaveFileName",
    "getExistingDirectory",
    "getOpenFileNames",
    # the window's own message helpers
    "error",
    "status",
    "set_status",
    "show_status",
    "notify",
    "banner",
    "set_banner",
    # painting text on the canvas and in the 3-D view
    "drawText",
    "add_text",
    "add_point_labels",
    "addText",
    # a signal carrying a message for the status bar (MeasureTools.message)
    "emit",
}
# keyword arguments that are not text for people
NOT_TEXT_KEYWORDS = {"shortcut", "objectName", "name", "key", "icon", "font_family", "color"}

# literals that are not prose: formats, symbols, file filters' patterns, object names
_PROSE = re.compile(r"[A-Za-z]{2,}")


# the program's name, the same in every language; unit codes and symbols
NOT_PROSE = {"sv3dvision", "px", "mm", "deg", "m"}


def _is_prose(text: str) -> bool:
    if text.strip() in NOT_PROSE:
        return False
    t = re.sub(r"\{[^{}]*\}", " ", text)  # placeholders
    t = re.sub(r"%[0-9a-zA-Z]", " ", t)
    return bool(_PROSE.search(t))


def _call_name(node: ast.Call) -> str:
    f = node.func
    if isinstance(f, ast.Attribute):
        return f.attr
    if isinstance(f, ast.Name):
        return f.id
    return ""


def _is_message_signal(node: ast.Call) -> bool:
    """``self.message.emit(...)``, ``tools.status.emit(...)``: a signal named for text."""
    f = node.func
    return (
        isinstance(f, ast.Attribute)
        and isinstance(f.value, ast.Attribute)
        and f.value.attr in ("message", "status", "status_message", "error")
    )


def _literals(node: ast.AST):
    """String literals in ``node`` that are not inside a translation call (nor inside a
    lambda: the slot of an action, not its text)."""
    if isinstance(node, ast.Call) and _call_name(node) in WRAPPERS:
        return
    if isinstance(node, ast.Lambda | ast.Subscript):  # an action's slot; a key
        return
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        yield node, node.value
        return
    if isinstance(node, ast.JoinedStr):
        parts = [v.value for v in node.values if isinstance(v, ast.Constant)]
        yield node, "".join(str(p) for p in parts)
        for v in node.values:
            if isinstance(v, ast.FormattedValue):
                yield from _literals(v.value)
        return
    if (
        isinstance(node, ast.Call)
        and _call_name(node) in ("format", "join")
        and isinstance(node.func, ast.Attribute)
    ):
        # "...".format(x): the template is text, its arguments may carry more
        yield from _literals(node.func.value)
        for a in [*node.args, *(k.value for k in node.keywords)]:
            yield from _literals(a)
        return
    for child in ast.iter_child_nodes(node):
        yield from _literals(child)


def _translates_name(node: ast.AST) -> bool:
    """``node`` contains a translation call of a variable (``_c(name)``)."""
    return any(
        isinstance(n, ast.Call)
        and _call_name(n) in WRAPPERS
        and any(isinstance(a, ast.Name) for a in n.args)
        for n in ast.walk(node)
    )


def _docstring_nodes(tree: ast.AST) -> set[int]:
    out = set()
    for n in ast.walk(tree):
        if isinstance(n, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = n.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def gui_findings(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call) or _call_name(node) not in TEXT_SINKS:
            continue
        if _call_name(node) == "emit" and not _is_message_signal(node):
            continue  # a signal of data (an id, a key), not of a message
        args = list(node.args) + [k.value for k in node.keywords if k.arg not in NOT_TEXT_KEYWORDS]
        for a in args:
            for lit, text in _literals(a):
                if _is_prose(text):
                    found.append((lit.lineno, text))
    return sorted(set(found))


_TAGS = re.compile(r"<[^>]*>|&[a-z]+;|&#\d+;")
_CSS = re.compile(r"[\w-]+\s*:\s*[^;]+;")


def report_findings(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = _docstring_nodes(tree)
    inside: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and _call_name(node) in WRAPPERS:
            inside.update(id(n) for n in ast.walk(node))
        elif isinstance(node, ast.Compare | ast.Subscript):  # values compared, keys
            inside.update(id(n) for n in ast.walk(node))
        elif isinstance(node, ast.Dict):
            inside.update(id(k) for k in node.keys if k is not None)
        elif isinstance(node, ast.Call) and _call_name(node) in ("get", "startswith", "join"):
            inside.update(id(n) for n in node.args)
        elif isinstance(node, ast.GeneratorExp | ast.ListComp) and _translates_name(node.elt):
            # tuple(_c(h) for h in ("label", "id", ...)): each text translated in turn
            inside.update(id(n) for g in node.generators for n in ast.walk(g.iter))
        elif isinstance(node, ast.For) and any(_translates_name(b) for b in node.body):
            inside.update(id(n) for n in ast.walk(node.iter))
    found = []
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Constant) and isinstance(node.value, str)):
            continue
        if id(node) in docs or id(node) in inside:
            continue
        # HTML markup between translated texts: whole tags, a tag cut by a placeholder
        text = _CSS.sub(" ", _TAGS.sub(" ", node.value))
        text = re.sub(r"<[^>]*$|^[^<]*>", " ", text)
        if "<style" in node.value or text.strip().startswith("<"):
            continue
        text = re.sub(r"\{[^{}]*\}", " ", text)
        if len(re.findall(r"[A-Za-z]{2,}", text)) >= 2 and " " in text.strip():
            found.append((node.lineno, node.value))
    return sorted(set(found))


def all_findings(allow: dict[str, set[str]] | None = None) -> list[str]:
    allow = allow or {}
    out = []
    for path in sorted(UI.rglob("*.py")):
        rel = str(path.relative_to(REPO))
        out += [f"{rel}:{n}: {t!r}" for n, t in gui_findings(path) if t not in allow.get(rel, ())]
    for path in REPORT_MODULES:
        rel = str(path.relative_to(REPO))
        out += [
            f"{rel}:{n}: {t!r}" for n, t in report_findings(path) if t not in allow.get(rel, ())
        ]
    return out


if __name__ == "__main__":
    from tests.i18n.test_wrapped import ALLOWED

    lines = all_findings(ALLOWED)
    print("\n".join(lines))
    print(f"{len(lines)} unwrapped", file=sys.stderr)
