"""The Help menu's windows: the keyboard shortcuts, the offline manual and About.

* :func:`shortcut_rows` reads the shortcuts from the window's own ``QAction`` objects (and
  the ``QShortcut`` objects that carry a ``whatsThis`` text), so the list cannot go stale:
  an action added anywhere under the window, with a shortcut, is listed.
* :func:`manual_path` is the manual shipped with the program (``resources/docs/manual.md``,
  ``manual.LANG.md`` first when there is one for the language); :class:`ManualDialog`
  shows it in a QTextBrowser that never goes to the network.
* :func:`library_rows` gives the version and licence of each library the program is built
  on, read from the installed distributions' metadata (``importlib.metadata``), not typed
  in here.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

from PySide6.QtCore import Qt, QUrl, qVersion
from PySide6.QtGui import QAction, QDesktopServices, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QHeaderView,
    QLabel,
    QMenu,
    QTableWidget,
    QTableWidgetItem,
    QTextBrowser,
    QToolBar,
    QVBoxLayout,
    QWidget,
)

from ..app.translate import translate
from ..resources import ResourceError, resource_path
from ..version import program_version

# libraries the window loads at run time without naming them as our own requirements
# (pulled in by PySide6-Essentials and pyvista): listed too, their licences matter as much
INDIRECT = ("shiboken6", "vtk")


def _plain(text: str) -> str:
    """A menu text without its mnemonic ampersand ("&Open…" -> "Open…", "&&" -> "&")."""
    return text.replace("&&", "\0").replace("&", "").replace("\0", "&")


def _where(action: QAction) -> str:
    """The menus and toolbars that hold ``action``, by their titles."""
    names = []
    for obj in action.associatedObjects():
        if isinstance(obj, QMenu):
            names.append(_plain(obj.title()))
        elif isinstance(obj, QToolBar):
            names.append(obj.windowTitle())
    return ", ".join(dict.fromkeys(n for n in names if n))


def shortcut_rows(window: QWidget) -> list[tuple[str, str, str]]:
    """``(what, keys, where)`` for every action under ``window`` that has a shortcut (each
    sequence in the platform's native text, several joined by " or ") and every QShortcut
    that says what it does (``whatsThis``), sorted by where, then what. An action in several
    places is listed once."""
    rows, seen = [], set()
    for action in window.findChildren(QAction):
        keys = [k for k in action.shortcuts() if not k.isEmpty()]
        if not keys or id(action) in seen:
            continue
        seen.add(id(action))
        what = _plain(action.text()) or action.toolTip()
        text = translate("Help", " or ").join(
            k.toString(QKeySequence.SequenceFormat.NativeText) for k in keys
        )
        rows.append((what, text, _where(action)))
    for shortcut in window.findChildren(QShortcut):
        if shortcut.whatsThis() and not shortcut.key().isEmpty():
            parent = shortcut.parent()
            where = parent.windowTitle() if isinstance(parent, QWidget) else ""
            rows.append(
                (
                    shortcut.whatsThis(),
                    shortcut.key().toString(QKeySequence.SequenceFormat.NativeText),
                    where,
                )
            )
    return sorted(rows, key=lambda r: (r[2].lower(), r[0].lower()))


def _table(headers: list[str], rows: Sequence[tuple[str, ...]]) -> QTableWidget:
    table = QTableWidget(len(rows), len(headers))
    table.setHorizontalHeaderLabels(headers)
    table.verticalHeader().hide()
    table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
    table.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
    for r, row in enumerate(rows):
        for c, text in enumerate(row):
            table.setItem(r, c, QTableWidgetItem(text))
    table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    table.horizontalHeader().setStretchLastSection(True)
    return table


class ShortcutsDialog(QDialog):
    """Help > Keyboard shortcuts: a table made from the window's actions when it opens."""

    def __init__(self, window: QWidget) -> None:
        super().__init__(window)
        self.setWindowTitle(translate("Help", "Keyboard shortcuts"))
        self.rows = shortcut_rows(window)
        self.table = _table(
            [
                translate("Help", "Command"),
                translate("Help", "Keys"),
                translate("Help", "Menu or toolbar"),
            ],
            self.rows,
        )
        lay = QVBoxLayout(self)
        lay.addWidget(self.table)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.resize(560, 560)


def manual_path(language: str | None = None) -> Path:
    """The manual shipped with the program: ``docs/manual.LANG.md`` when there is one for
    ``language`` ("es", "es_ES"), else ``docs/manual.md``. Raises ResourceError when the
    installation lacks it."""
    if language:
        for code in dict.fromkeys((language, language.split("_")[0])):
            try:
                return resource_path("docs", f"manual.{code}.md")
            except ResourceError:
                pass
    return resource_path("docs", "manual.md")


class OfflineBrowser(QTextBrowser):
    """A QTextBrowser that loads nothing from the network: links inside the manual are
    followed, a web link is handed to the desktop's browser only when the user clicks it,
    and remote images are never fetched."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setOpenLinks(False)
        self.anchorClicked.connect(self._follow)

    def _follow(self, url: QUrl) -> None:
        if url.scheme() in ("http", "https", "mailto"):
            QDesktopServices.openUrl(url)  # the user asked for it, outside the program
        elif url.hasFragment() and not url.path():
            self.scrollToAnchor(url.fragment())
        else:
            self.setSource(url)

    def loadResource(self, kind: int, url: QUrl | str) -> Any:  # noqa: N802 - Qt's name
        if QUrl(url).scheme() in ("http", "https", "ftp"):
            return None  # offline: never fetched
        return super().loadResource(kind, url)


class ManualDialog(QDialog):
    """Help > Manual: the shipped manual (Markdown) in an offline browser."""

    def __init__(self, parent: QWidget | None = None, language: str | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(translate("Help", "sv3dvision manual"))
        self.browser = OfflineBrowser(self)
        try:
            path = manual_path(language)
        except ResourceError as err:
            self.browser.setPlainText(str(err))
            self.path = None
        else:
            self.path = path
            self.browser.setSearchPaths([str(path.parent)])
            self.browser.setMarkdown(path.read_text(encoding="utf-8"))
        lay = QVBoxLayout(self)
        lay.addWidget(self.browser)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.resize(760, 640)


def _requirement_names() -> list[str]:
    """Our own requirements (the base and the ``gui`` extra) as the installed metadata
    states them, in order, without versions or markers."""
    try:
        requires = metadata.requires("sv3dvision") or []
    except metadata.PackageNotFoundError:
        return []
    names = []
    for req in requires:
        spec, _, marker = req.partition(";")
        if "extra" in marker and "gui" not in marker:
            continue  # the test and dev tools are not part of the program
        name = re.split(r"[\s<>=!~\[(]", spec.strip(), maxsplit=1)[0]
        if name and name.lower() != "sv3dvision":
            names.append(name)
    return names


def licence_of(dist: metadata.Distribution) -> str:
    """A distribution's licence in a few words: its SPDX ``License-Expression``, a short
    ``License`` field, or the licence classifiers (a field holding a whole licence text is
    summed up by its first line)."""
    m: Any = dist.metadata  # an email.message.Message at run time (get, get_all)
    expression = m.get("License-Expression")
    if expression:
        return str(expression).strip()
    classifiers = [
        c.split("::")[-1].strip() for c in (m.get_all("Classifier") or []) if c.startswith("Lic")
    ]
    text = (m.get("License") or "").strip()
    if text and "\n" not in text and len(text) <= 60:
        return text
    if classifiers:
        return ", ".join(dict.fromkeys(classifiers))
    return text.splitlines()[0][:60] if text else translate("Help", "not stated")


def library_rows() -> list[tuple[str, str, str]]:
    """``(library, version, licence)`` of Qt and of each library installed that the
    program is built on, from the installed metadata; a library not installed is left out
    (the command-line install has no Qt)."""
    rows = []
    for name in (*_requirement_names(), *INDIRECT):
        try:
            dist = metadata.distribution(name)
        except metadata.PackageNotFoundError:
            continue
        rows.append((dist.metadata["Name"], dist.version, licence_of(dist)))
        if name.lower().startswith("pyside6"):
            # Qt itself, through PySide6: the same licence terms (LGPL-3.0 for this use)
            rows.append(("Qt", qVersion(), licence_of(dist)))
    return rows


def about_text() -> str:
    """The About box's text (HTML): version, what the program is, its licence."""
    try:
        own = licence_of(metadata.distribution("sv3dvision"))
    except metadata.PackageNotFoundError:
        own = "GPL-3.0-or-later"
    return translate(
        "Help",
        "<h3>sv3dvision {version}</h3>"
        "<p>Metric analysis of a scene from a single photograph (forensic single-image "
        "photogrammetry), each number with its standard deviation.</p>"
        "<p>Licence: {licence}. The libraries below are used under their own licences; "
        "Qt is used through PySide6 under the LGPL (version 3): it may be replaced by a "
        "compatible build.</p>",
    ).format(version=program_version(), licence=own)


class AboutDialog(QDialog):
    """Help > About: the version and the licences of the libraries used."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(translate("Help", "About sv3dvision"))
        text = QLabel(about_text())
        text.setWordWrap(True)
        text.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.rows = library_rows()
        self.table = _table(
            [
                translate("Help", "Library"),
                translate("Help", "Version"),
                translate("Help", "Licence"),
            ],
            self.rows,
        )
        lay = QVBoxLayout(self)
        lay.addWidget(text)
        lay.addWidget(self.table, 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.resize(560, 480)
