"""Bring the translation sources up to date with the code: ``pyside6-lupdate`` over every
Python file of ``sv3dvision/`` into ``resources/i18n/sv3dvision_<lang>.ts``.

    python scripts/update_translations.py [--check]

New texts come in as unfinished (translate them in Qt Linguist, ``pyside6-linguist``, or in
the XML); texts no longer in the code are dropped (``-no-obsolete``). Locations are not
recorded, so that the file changes only when a text does. ``--check`` writes to a temporary
copy and exits 1, naming them, when a text is missing from the shipped file, unfinished or
obsolete (what ``tests/i18n/test_translations.py`` checks).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
I18N = REPO / "resources" / "i18n"
LANGUAGES = ("es",)


def lupdate_command() -> list[str]:
    here = Path(sys.executable).parent
    for name in ("pyside6-lupdate", "pyside6-lupdate.exe"):
        if (here / name).is_file():
            return [str(here / name)]
    found = shutil.which("pyside6-lupdate")
    if not found:
        raise SystemExit("pyside6-lupdate not found: pip install PySide6-Essentials")
    return [found]


def sources() -> list[str]:
    return sorted(str(p.relative_to(REPO)) for p in (REPO / "sv3dvision").rglob("*.py"))


def lupdate(ts: Path, lang: str) -> str:
    cmd = [
        *lupdate_command(),
        "-no-obsolete",
        "-locations",
        "none",
        "-source-language",
        "en",
        "-target-language",
        lang,
        *sources(),
        "-ts",
        str(ts),
    ]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, check=True)
    return done.stdout + done.stderr


def untranslated(ts: Path) -> list[str]:
    """The messages of ``ts`` that are unfinished, obsolete or vanished ("context: text")."""
    out = []
    for ctx in ET.parse(ts).getroot().iter("context"):
        name = ctx.findtext("name")
        for msg in ctx.iter("message"):
            t = msg.find("translation")
            kind = "" if t is None else t.get("type", "")
            empty = t is None or not (
                (t.text or "").strip() or any((n.text or "").strip() for n in t.iter("numerusform"))
            )
            if kind in ("unfinished", "obsolete", "vanished") or empty:
                out.append(f"{name}: {msg.findtext('source')!r} ({kind or 'empty'})")
    return out


def messages(ts: Path) -> set[tuple[str, str, str]]:
    """(context, source, disambiguation) of every message of ``ts``."""
    return {
        (ctx.findtext("name") or "", m.findtext("source") or "", m.findtext("comment") or "")
        for ctx in ET.parse(ts).getroot().iter("context")
        for m in ctx.iter("message")
    }


def check(lang: str) -> list[str]:
    """What is wrong with the shipped translation of ``lang``: texts of the code it lacks or
    has unfinished, texts it has that the code no longer uses (obsolete)."""
    shipped = I18N / f"sv3dvision_{lang}.ts"
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / shipped.name
        shutil.copy(shipped, copy)
        lupdate(copy, lang)
        gone = messages(shipped) - messages(copy)
        return (
            untranslated(shipped)
            + untranslated(copy)
            + [f"{c}: {s!r} (obsolete: no longer in the code)" for c, s, _ in sorted(gone)]
        )


def main(argv: list[str]) -> int:
    if "--check" in argv:
        bad = [f"{lang}: {m}" for lang in LANGUAGES for m in check(lang)]
        print("\n".join(bad) or "every text is translated")
        return 1 if bad else 0
    for lang in LANGUAGES:
        print(lupdate(I18N / f"sv3dvision_{lang}.ts", lang).strip())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
