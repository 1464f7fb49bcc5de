"""The shipped Spanish translation is complete and well-formed, and the hook behaves.

(a) pyside6-lupdate run over the sources into a copy of the shipped .ts finds no text that is
missing, unfinished or obsolete; every translation keeps its source's {placeholders} (a
translation with a placeholder the code does not fill would raise at display); the .ts
compiles with pyside6-lrelease and the program loads it.
"""

from __future__ import annotations

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
TS = REPO / "resources" / "i18n" / "sv3dvision_es.ts"
sys.path.insert(0, str(REPO / "scripts"))

import update_translations  # noqa: E402


def test_every_source_text_is_translated_in_the_shipped_ts():
    bad = update_translations.check("es")
    assert not bad, "run scripts/update_translations.py and translate:\n" + "\n".join(bad)


def test_the_check_finds_a_new_text(tmp_path, monkeypatch):
    # the check itself can fail: a source file with a text the .ts does not have
    src = tmp_path / "sv3dvision"
    src.mkdir()
    (src / "new.py").write_text('translate("Probe", "A text nobody translated")\n')
    monkeypatch.setattr(update_translations, "REPO", tmp_path)
    monkeypatch.setattr(update_translations, "I18N", tmp_path)
    (tmp_path / TS.name).write_bytes(TS.read_bytes())
    bad = update_translations.check("es")
    assert any("A text nobody translated" in b and "unfinished" in b for b in bad)
    assert any("Measurements" in b and "obsolete" in b for b in bad)  # gone from the code


def _placeholders(text: str) -> set[str]:
    return {m.split(":")[0] for m in re.findall(r"\{(\w+(?::[^{}]*)?)\}", text or "")}


def test_translations_keep_the_placeholders():
    root = ET.parse(TS).getroot()
    checked = 0
    for msg in root.iter("message"):
        src = msg.findtext("source")
        forms = [n.text for n in msg.iter("numerusform")] or [msg.findtext("translation")]
        for t in forms:
            assert _placeholders(t) <= _placeholders(src) | {"month_name"}, (src, t)
            if "%n" in src:
                assert "%n" in t, (src, t)
            checked += 1
    assert checked > 300


def test_spanish_loads_and_translates(tmp_path, monkeypatch):
    from PySide6.QtCore import QCoreApplication

    from sv3dvision.app import translate
    from sv3dvision.app.presentation import interval_text, with_sigma
    from sv3dvision.ui import i18n

    monkeypatch.setenv("SV3DVISION_I18N_CACHE", str(tmp_path))
    QCoreApplication.instance() or QCoreApplication([])
    try:
        assert i18n.install("es") == "es"
        assert list(tmp_path.rglob("sv3dvision_es-*.qm")), "compiled into the cache"
        assert translate.translate("report", "Measurements") == "Mediciones"
        assert translate.long_date(2026, 12, 18) == "18 de diciembre de 2026"
        assert with_sigma(2.4372, 0.2048, "m") == "2,44 ± 0,20 m"
        assert interval_text(2.4372, 0.2048, "m") == "[2,04; 2,84]"
        n = translate.translate("LineInspector", "{name} — %n line(s)", None, 3)
        assert n == "{name} — 3 líneas"
        n = translate.translate("LineInspector", "{name} — %n line(s)", None, 1)
        assert n == "{name} — 1 línea"
    finally:
        assert i18n.install("en") == "en"
    assert translate.translate("report", "Measurements") == "Measurements"
    assert translate.long_date(2026, 12, 18) == "2026-12-18"
    assert with_sigma(2.4372, 0.2048, "m") == "2.44 ± 0.20 m"


def test_english_identity_fills_plurals():
    from sv3dvision.app.translate import translate

    assert translate("X", "%n line(s)", None, 2) == "2 line(s)"
    assert translate("X", "100 %n", None, -1) == "100 %n"  # no n: the text as it is


@pytest.mark.parametrize(
    "lang, expected",
    [("es", "es"), ("es_ES.UTF-8", "es"), ("en", "en"), ("fr", None), ("", None)],
)
def test_supported_languages(lang, expected):
    from sv3dvision.ui import i18n

    assert i18n.supported(lang) == expected


def test_choice_of_language(settings, monkeypatch):
    from sv3dvision.ui import i18n

    monkeypatch.setattr(i18n, "system_language", lambda: "es")
    assert i18n.choose_language(None, settings) == "es"  # the system's
    settings.setValue(i18n.SETTINGS_KEY, "en")
    assert i18n.choose_language(None, settings) == "en"  # the setting
    assert i18n.choose_language("es", settings) == "es"  # --lang
    monkeypatch.setattr(i18n, "system_language", lambda: "fr")
    settings.setValue(i18n.SETTINGS_KEY, "")
    assert i18n.choose_language(None, settings) == "en"  # not shipped: English


def test_problem_messages_are_translated_at_display_and_stay_english_as_data():
    from PySide6.QtCore import QCoreApplication

    from sv3dvision.app.findings import integrity_problem, message_text, problem_text
    from sv3dvision.ui import i18n

    QCoreApplication.instance() or QCoreApplication([])
    p = integrity_problem("room.jpg", "ab" * 32, "cd" * 32)
    english = p.message
    try:
        i18n.install("es")
        assert problem_text(p).startswith("el archivo de imagen no es aquel")
        assert "cd" * 32 in problem_text(p) and "ab" * 32 in problem_text(p)
        assert p.as_dict()["message"] == english  # the data is not translated
        msg = (
            "the lines of direction X disagree by 3.2 px RMS around their vanishing point; "
            "check for lines of another direction"
        )
        assert message_text(msg).startswith("las líneas de la dirección X discrepan 3,2 px")
        assert message_text("an unknown message") == "an unknown message"
    finally:
        i18n.install("en")


def test_csv_neutral_by_default_and_in_the_locale_form_on_request():
    from sv3dvision.io.export_tables import csv_table

    neutral = csv_table(("id", "value"), [("d1", 2.5)])
    assert neutral == "id,value\r\nd1,2.5\r\n"
    local = csv_table(("id", "value"), [("d1", 2.5)], decimal_point=",")
    assert local == "sep=;\r\nid;value\r\nd1;2,5\r\n"
