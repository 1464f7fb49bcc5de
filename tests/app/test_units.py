"""app.units: a typed length means the same in every locale: one separator is the decimal
mark, thousands separators are refused, units m, cm, mm, ft, in, the result in metres."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from sv3dvision.app import presentation
from sv3dvision.app.units import METRES_PER, UnitsError, parse_length

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    "text, metres",
    [
        ("0.914", 0.914),
        ("0,914", 0.914),  # the issue: 914 m in an English locale
        ("1,5", 1.5),
        (".5", 0.5),
        (",5", 0.5),
        ("  2  ", 2.0),
        ("91.4 cm", 0.914),
        ("91,4cm", 0.914),
        ("914 mm", 0.914),
        ("914MM", 0.914),
        ("3 ft", 0.9144),
        ("36 in", 0.9144),
        ('36"', 0.9144),
        ("5 ft 3 in", 1.6002),
        ("5'3\"", 1.6002),
        ("5′ 3″", 1.6002),
        ("1,234", 1.234),  # one separator is the decimal mark: shown as "= 1.234 m"
    ],
)
def test_lengths_typed_in_every_form_give_metres(text, metres):
    assert parse_length(text).metres == pytest.approx(metres, rel=1e-12)


def test_the_default_unit_is_used_only_when_none_is_typed():
    assert parse_length("91.4", "cm").metres == pytest.approx(0.914)
    assert parse_length("3", "ft").metres == pytest.approx(0.9144)
    assert parse_length("0.914 m", "cm").metres == pytest.approx(0.914)  # typed unit wins
    length = parse_length("91,4", "cm")
    assert (length.value, length.unit) == (91.4, "cm")


@pytest.mark.parametrize(
    "text, why",
    [
        ("1,234.5", "more than one decimal mark"),
        ("1.234,5", "more than one decimal mark"),
        ("1.234.567", "more than one decimal mark"),
        ("1,234,567 mm", "more than one decimal mark"),
        ("1 234", "not a length"),
        ("1e3", "not a length"),
        ("abc", "not a length"),
        ("m", "not a length"),
        ("2 km", "not a length"),
        ("3 in 2 ft", "feet first"),
        ("2 m 3 cm", "not a length"),
        ("", "Type a length"),
        ("0", "greater than zero"),
        ("-1", "greater than zero"),
        ("−0.5 m", "greater than zero"),
    ],
)
def test_ambiguous_or_wrong_text_is_refused_with_the_reason(text, why):
    with pytest.raises(UnitsError, match=why):
        parse_length(text)


def test_a_standard_deviation_may_be_zero_but_not_negative():
    assert parse_length("0", allow_zero=True).metres == 0.0
    assert parse_length("2 mm", allow_zero=True).metres == pytest.approx(0.002)
    with pytest.raises(UnitsError, match="cannot be negative"):
        parse_length("-2 mm", allow_zero=True)


def test_the_formatter_and_the_parser_agree_on_the_units():
    assert presentation._METRES_PER == METRES_PER


SCRIPT = (
    "import locale; locale.setlocale(locale.LC_ALL, '');"
    "from sv3dvision.app.units import parse_length;"
    "print(parse_length('0,914').metres, parse_length('0.914').metres)"
)


@pytest.mark.parametrize("lang", ["es_ES.UTF-8", "C.UTF-8", "en_US.UTF-8"])
def test_the_parser_ignores_the_system_locale(lang):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LC_")}
    env.update(LANG=lang, PYTHONPATH=str(REPO))
    # setlocale("") may fail for a locale the system lacks: then LANG is still set
    script = SCRIPT.replace(
        "locale.setlocale(locale.LC_ALL, '');",
        "\ntry:\n    locale.setlocale(locale.LC_ALL, '')\nexcept locale.Error:\n    pass\n",
    )
    out = subprocess.run(
        [sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True
    )
    assert out.stdout.split() == ["0.914", "0.914"]
