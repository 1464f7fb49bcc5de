"""The user's language: Qt's translator for the GUI and the report, chosen at start-up.

Which language: ``--lang es|en`` when given, else the GUI's setting (``language`` in the
user's QSettings: "" follows the system, "en", "es"; it takes effect on the next start),
else the system locale (``LANG``/``LC_ALL`` on Linux, read by QLocale). Anything but a
language we ship falls back to English, the source language.

The translation is ``resources/i18n/sv3dvision_<lang>.ts`` (Qt Linguist's XML, the source in
the repository), compiled to ``.qm`` by PySide6's ``pyside6-lrelease``: a wheel carries it
compiled in ``sv3dvision/i18n/`` (the build backend in ``build_backend/``); a source checkout
or editable install compiles it on first use into the user's cache folder, keyed by the
``.ts``'s SHA-256, so an edited translation is recompiled.

:func:`install` loads it into a QTranslator, adds Qt's own ``qtbase_<lang>.qm`` (the standard
buttons: Cancel, Save...), makes the locale the default (QLocale, for spin boxes) and connects
the Qt-free layers (:func:`sv3dvision.app.translate.set_translator`,
:func:`~sv3dvision.app.translate.set_number_format`).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

from PySide6.QtCore import (
    QCoreApplication,
    QLibraryInfo,
    QLocale,
    QSettings,
    QTranslator,
)
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QMenu, QWidget

from ..app.translate import QT_TRANSLATE_NOOP, set_number_format, set_translator, translate

LANGUAGES = ("en", "es")
SOURCE_LANGUAGE = "en"
SETTINGS_KEY = "language"
# the names in the language menu: each in its own language (a user who cannot read the
# current one still finds theirs)
NATIVE_NAMES = {"en": "English", "es": "Español"}
SYSTEM_CHOICE = QT_TRANSLATE_NOOP("Language", "System language")

_installed: list[QTranslator] = []  # kept alive: Qt does not own them


def system_language() -> str:
    """The system locale's language code ("es" for es_ES.UTF-8), from QLocale."""
    return QLocale.system().name().split("_")[0].lower()


def supported(lang: str | None) -> str | None:
    """``lang`` ("es", "es_ES", "ES") as one of :data:`LANGUAGES`, else None."""
    if not lang:
        return None
    code = lang.replace("-", "_").split("_")[0].split(".")[0].lower()
    return code if code in LANGUAGES else None


def choose_language(explicit: str | None = None, settings: QSettings | None = None) -> str:
    """``explicit`` (``--lang``), else the setting, else the system's language; English
    when none of them is a language we ship."""
    if supported(explicit):
        return str(supported(explicit))
    if settings is not None:
        chosen = supported(str(settings.value(SETTINGS_KEY, "") or ""))
        if chosen:
            return chosen
    return supported(system_language()) or SOURCE_LANGUAGE


def ts_path(lang: str) -> Path | None:
    """The translation source of ``lang`` in the source tree, or None (an installed wheel)."""
    p = Path(__file__).resolve().parents[2] / "resources" / "i18n" / f"sv3dvision_{lang}.ts"
    return p if p.is_file() else None


def lrelease_command() -> list[str] | None:
    """PySide6's lrelease (``pyside6-lrelease`` beside this Python, else on PATH)."""
    here = Path(sys.executable).parent
    for name in ("pyside6-lrelease", "pyside6-lrelease.exe"):
        if (here / name).is_file():
            return [str(here / name)]
    found = shutil.which("pyside6-lrelease")
    return [found] if found else None


def _cache_dir() -> Path:
    from platformdirs import user_cache_dir

    return Path(os.environ.get("SV3DVISION_I18N_CACHE") or user_cache_dir("sv3dvision")) / "i18n"


def compile_ts(ts: Path, qm: Path) -> bool:
    """``pyside6-lrelease ts -qm qm``; False when lrelease is missing or fails."""
    cmd = lrelease_command()
    if cmd is None:
        return False
    qm.parent.mkdir(parents=True, exist_ok=True)
    tmp = qm.with_name(f"{qm.name}.{os.getpid()}.tmp")
    try:
        done = subprocess.run(
            [*cmd, "-silent", str(ts), "-qm", str(tmp)], capture_output=True, timeout=120
        )
        if done.returncode != 0 or not tmp.is_file():
            return False
        os.replace(tmp, qm)  # atomic: two programs starting at once never read half a file
        return True
    except (OSError, subprocess.SubprocessError):
        return False
    finally:
        tmp.unlink(missing_ok=True)


def qm_path(lang: str) -> Path | None:
    """The compiled translation of ``lang``: the source tree's, compiled into the cache when
    its ``.ts`` changed, else the one shipped in the package; None when there is none."""
    ts = ts_path(lang)
    if ts is not None:
        digest = hashlib.sha256(ts.read_bytes()).hexdigest()[:16]
        qm = _cache_dir() / f"sv3dvision_{lang}-{digest}.qm"
        if qm.is_file() or compile_ts(ts, qm):
            return qm
    shipped = Path(__file__).resolve().parent.parent / "i18n" / f"sv3dvision_{lang}.qm"
    return shipped if shipped.is_file() else None


def install(lang: str, app: QCoreApplication | None = None) -> str:
    """Translate the program into ``lang`` from now on (GUI and report); returns the
    language in use ("en" when ``lang`` has no translation or it cannot be loaded)."""
    app = app or QCoreApplication.instance()
    for t in _installed:
        QCoreApplication.removeTranslator(t)
    _installed.clear()
    lang = supported(lang) or SOURCE_LANGUAGE
    if lang != SOURCE_LANGUAGE:
        qm = qm_path(lang)
        ours = QTranslator()
        if qm is None or not ours.load(str(qm)):
            print(
                translate(
                    "Language", "sv3dvision: no {lang} translation found; using English"
                ).format(lang=lang),
                file=sys.stderr,
            )
            lang = SOURCE_LANGUAGE
        else:
            qt = QTranslator()
            qt_dir = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
            for t in (ours, qt) if qt.load(f"qtbase_{lang}", qt_dir) else (ours,):
                QCoreApplication.installTranslator(t)
                _installed.append(t)
    locale = QLocale(lang)
    QLocale.setDefault(locale)
    if lang == SOURCE_LANGUAGE:
        set_translator(None)
        set_number_format(".")
    else:
        set_translator(QCoreApplication.translate)
        set_number_format(locale.decimalPoint())
    return lang


def add_language_menu(menu: QMenu, settings: QSettings, parent: QWidget | None = None) -> QMenu:
    """A "Language" submenu of ``menu``: the system's language or one we ship; the choice
    is saved in ``settings`` and takes effect on the next start (said in the status tip and
    in a message)."""
    sub = menu.addMenu(translate("Language", "&Language"))
    group = QActionGroup(sub)
    current = str(settings.value(SETTINGS_KEY, "") or "")
    note = translate("Language", "The language changes the next time sv3dvision starts.")
    for code, name in (("", translate("Language", SYSTEM_CHOICE)), *NATIVE_NAMES.items()):
        act = QAction(name, sub, checkable=True)
        act.setData(code)
        act.setStatusTip(note)
        act.setChecked(code == current)
        group.addAction(act)
        sub.addAction(act)

    def chosen(act: QAction) -> None:
        settings.setValue(SETTINGS_KEY, act.data())
        status = getattr(parent, "statusBar", None)
        if callable(status):
            status().showMessage(note, 8000)

    group.triggered.connect(chosen)
    return sub
