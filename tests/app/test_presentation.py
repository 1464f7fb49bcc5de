"""The one number formatter: σ to two significant digits, the value at the same decimal,
unknown as an em dash, unit symbols and words, one axis-colour map, the 95 % factor."""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import pytest

from sv3dvision.app import presentation as pr
from sv3dvision.core.statistics import Z95

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    "value, sigma, unit, text",
    [
        (2.4372, 0.2048, "m", "2.44 ± 0.20 m"),  # the example
        (1.86431, 0.01234, "m", "1.864 ± 0.012 m"),
        (1321.334, 4.1, "px", "1321.3 ± 4.1 px"),
        (1321.334, 12.3, "px", "1321 ± 12 px"),
        (15234.0, 123.0, "px", "15230 ± 120 px"),
        (0.5, 0.0996, "m", "0.50 ± 0.10 m"),  # σ rounding up to 0.10 keeps 2 digits
        (89.9712, 0.3456, "deg", "89.97 ± 0.35°"),
        (3.2, 0.04, "m^2", "3.200 ± 0.040 m²"),
        (-0.0004, 0.002, "m", "-0.0004 ± 0.0020 m"),
    ],
)
def test_sigma_drives_the_digits(value, sigma, unit, text):
    assert pr.with_sigma(value, sigma, unit) == text


def test_without_sigma_the_unit_default_and_never_nan_or_inf():
    assert pr.with_sigma(2.43721, None, "m") == "2.437 m"
    assert pr.with_sigma(2.43721, 0.0, "m") == "2.437 m"  # exact: no "± 0"
    assert pr.with_sigma(12.0, None, "deg") == "12.0°"
    for bad in (None, math.nan, math.inf, -math.inf, "x"):
        assert pr.with_sigma(bad, 0.1, "m") == pr.UNKNOWN
        assert pr.fixed(bad, 2) == pr.UNKNOWN
        assert pr.interval_text(1.0, bad) == pr.UNKNOWN
    assert pr.with_sigma(1.0, math.nan, "m") == "1.000 m"
    assert pr.value_sigma_texts(1.0, math.inf, "m") == ("1.000", pr.UNKNOWN)
    assert pr.fixed(-0.0001, 2) == "0.00" and pr.fixed(0.25, 2, signed=True) == "+0.25"


def test_interval_uses_z95_at_the_sigma_decimals():
    lo, hi = 2.4372 - Z95 * 0.2048, 2.4372 + Z95 * 0.2048
    assert pr.interval_text(2.4372, 0.2048, "m") == f"[{lo:.2f}, {hi:.2f}]" == "[2.04, 2.84]"
    assert pr.Z95 is Z95 and pr.ci95(1.0, 1.0) == (1.0 - Z95, 1.0 + Z95)


def test_value_and_sigma_columns():
    assert pr.value_sigma_texts(2.4372, 0.2048, "m") == ("2.44", "0.20")
    assert pr.value_sigma_texts(0.031, 0.0, "") == ("0.0310", "0")
    # a σ below the finest decimal shown (0.1 mm) is exact, not 14 decimals
    assert pr.value_sigma_texts(1.0e-15, 2.6e-11, "m") == ("0.000", "0")
    assert pr.with_sigma(2.0, 3e-12, "m") == "2.000 m" and pr.is_exact(3e-12, "m")
    assert pr.with_sigma(2.0, 4e-5, "m") == "2.000 m"  # 0.0000 at 0.1 mm: exact
    assert pr.with_sigma(2.0, 6e-5, "m") == "2.0000 ± 0.0001 m"  # at the finest decimal
    assert pr.value_sigma_texts(0.012, 0.004, "m", signed=True) == ("+0.0120", "0.0040")


def test_unit_symbols_and_words_on_first_use():
    symbols = [pr.unit_symbol(u) for u in ("m", "m^2", "deg", "px", "")]
    assert symbols == ["m", "m²", "°", "px", ""]
    say = pr.UnitIntroducer()
    assert [say(u) for u in ("m", "m", "m^2", "deg", "deg", "px")] == [
        "m (metres)",
        "m",
        "m² (square metres)",
        "° (degrees)",
        "°",
        "px (pixels)",
    ]


def test_one_axis_colour_map():
    assert pr.axis_hex("X") == "#eb322d" and pr.axis_bgr("X") == (45, 50, 235)
    assert set(pr.AXIS_RGB) == {"X", "Y", "Z"} and pr.axis_hex("?") == "#a0a0a0"


def test_the_95_factor_is_typed_once():
    # 1.959964 (the 95 % factor) is written out only in core.statistics
    r = subprocess.run(
        ["grep", "-rln", "--include=*.py", "1.95996", "sv3dvision"],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert r.stdout.split() == ["sv3dvision/core/statistics.py"]


@pytest.fixture
def display_unit():
    """Set the display unit for one test and put metres back."""
    yield pr.set_display_unit
    pr.set_display_unit("m")


@pytest.mark.parametrize(
    "unit, length, area",
    [
        ("m", "2.44 ± 0.20 m", "3.200 ± 0.040 m²"),
        ("cm", "244 ± 20 cm", "32000 ± 400 cm²"),
        ("mm", "2440 ± 200 mm", "3200000 ± 40000 mm²"),
        ("ft", "8.00 ± 0.67 ft", "34.44 ± 0.43 ft²"),
        ("in", "96.0 ± 8.1 in", "4960 ± 62 in²"),
    ],
)
def test_the_display_unit_converts_lengths_and_areas_only(display_unit, unit, length, area):
    display_unit(unit)
    assert pr.shown(2.4372, 0.2048, "m") == length
    assert pr.shown(3.2, 0.04, "m^2") == area
    assert pr.shown(89.9712, 0.3456, "deg") == "89.97 ± 0.35°"  # angles never converted
    assert pr.shown(1321.334, 4.1, "px") == "1321.3 ± 4.1 px"
    assert pr.shown_unit("m") == unit and pr.shown_unit("m^2") == f"{unit}²"
    # the report's functions stay in metres whatever the screen shows
    assert pr.with_sigma(2.4372, 0.2048, "m") == "2.44 ± 0.20 m"


def test_the_display_unit_in_words_and_unknown_units_refused(display_unit):
    display_unit("ft")
    intro = pr.UnitIntroducer()
    assert intro(pr.to_display(1.0, None, "m")[2]) == "ft (feet)"
    assert pr.unit_words("in^2") == "square inches"
    with pytest.raises(ValueError):
        pr.set_display_unit("furlong")
    assert pr.display_unit() == "ft"
