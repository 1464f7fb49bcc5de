"""(c) The report in Spanish: ``report --lang es`` and ``LANG=es_ES.UTF-8`` give the whole
report in Spanish (title, sections, method, attestation, the date as "18 de diciembre de
2026"), numbers with a decimal comma; ``--lang en`` under a Spanish locale stays English."""

from __future__ import annotations

import re

from tests.ui.test_report_pdf import SAMPLE, _run_report, _text, needs_poppler

SPANISH = (
    "Informe pericial de medición fotogramétrica",
    "Avisos y problemas",
    "Mediciones",
    "Distancias de referencia",
    "Método e hipótesis",
    "Reproducibilidad",
    "Declaración del perito",
    "Firma",
    "intervalo de confianza del 95 %",
    "punto de fuga",
)


def _report(tmp_path, *args, lang_env=None, monkeypatch=None):
    if lang_env is not None:
        monkeypatch.setenv("LANG", lang_env)
        monkeypatch.delenv("LC_ALL", raising=False)
        monkeypatch.delenv("LANGUAGE", raising=False)
    out = tmp_path / "report.pdf"
    done = _run_report(SAMPLE, out, "--case", "2026-0042", *args)
    assert done.returncode == 0, done.stderr
    return " ".join(_text(out).split())


@needs_poppler
def test_report_lang_es_is_in_spanish_with_decimal_commas(tmp_path, monkeypatch):
    text = _report(tmp_path, "--lang", "es", lang_env="C.UTF-8", monkeypatch=monkeypatch)
    for s in SPANISH:
        assert s in text, s
    assert re.search(
        r"\b\d{1,2} de (enero|febrero|marzo|abril|mayo|junio|julio|agosto|"
        r"septiembre|octubre|noviembre|diciembre) de \d{4}\b",
        text,
    )
    assert "página 1 de" in text
    assert re.search(r"person_height altura 1,86\d 0,02\d \[1,8\d\d; 1,9\d\d\]", text), text[:3000]
    for english in ("Measurements", "Warnings and problems", "Attestation", "page 1 of"):
        assert english not in text, english
    assert not re.search(r"\b\d+\.\d+ ± ", text)  # no decimal point left in a value ± σ


@needs_poppler
def test_report_follows_a_spanish_locale_and_lang_en_overrides_it(tmp_path, monkeypatch):
    text = _report(tmp_path, lang_env="es_ES.UTF-8", monkeypatch=monkeypatch)
    assert "Informe pericial de medición fotogramétrica" in text and "Mediciones" in text
    (tmp_path / "report.pdf").unlink()
    text = _report(
        tmp_path, "--lang", "en", "--force", lang_env="es_ES.UTF-8", monkeypatch=monkeypatch
    )
    assert "Photogrammetric measurement report" in text and "Mediciones" not in text
    assert re.search(r"person_height height 1\.86\d 0\.02\d", text)


def test_lang_refuses_a_language_not_shipped(tmp_path):
    done = _run_report(SAMPLE, tmp_path / "r.pdf", "--lang", "fr")
    assert done.returncode == 2 and "invalid choice: 'fr'" in done.stderr
    assert not (tmp_path / "r.pdf").exists()
