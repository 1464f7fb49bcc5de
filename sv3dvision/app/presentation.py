"""How numbers, units and axes are shown to people, on screen and in the report (no Qt).

Numbers: a value with a standard deviation σ is shown with σ to two significant digits
and the value rounded to the same decimal (``2.4372 ± 0.2048`` -> ``2.44 ± 0.20``; GUM
7.2.6). A value without σ (unknown, or exactly given) gets the unit's default decimals.
Unknown or non-finite numbers are an em dash, never "nan" or "inf". Exports (CSV, JSON)
keep full precision and do not use this module.

Units: the solver's unit codes (``m``, ``m^2``, ``deg``, ``px``) are shown as the symbols
m, m², °, px; :class:`UnitIntroducer` adds the unit's name in words the first time a
document uses it ("m (metres)").

Display unit: the screen may show lengths in m, cm, mm, ft or in (areas in the square of
it), a setting of the GUI (:func:`set_display_unit`; the window reads it from QSettings).
Only the ``shown*`` functions use it; the project, the exports and the **report stay in
metres** (SI), so that two reports of one project are the same whoever's screen settings
made them. Angles and pixels are never converted.

Axes: one colour per scene axis (X red, Y green, Z blue), as RGB 0-255, for the canvas,
the 3-D view and the report figures.

The 95 % factor is :data:`sv3dvision.core.statistics.Z95` (re-exported here as ``Z95``).
"""

from __future__ import annotations

import math
from typing import Any

from ..core.statistics import Z95, ci95
from .translate import decimal_text, translate

__all__ = [
    "UNKNOWN",
    "Z95",
    "ci95",
    "AXIS_RGB",
    "is_number",
    "sigma_decimals",
    "fixed",
    "value_sigma_texts",
    "with_sigma",
    "interval_text",
    "unit_symbol",
    "unit_words",
    "UnitIntroducer",
    "axis_hex",
    "axis_bgr",
    "set_display_unit",
    "display_unit",
    "to_display",
    "shown",
    "shown_texts",
    "shown_interval",
    "shown_unit",
]

UNKNOWN = "—"

# the solver's unit codes -> the symbols shown
UNIT_SYMBOLS = {
    "m": "m",
    "m^2": "m²",
    "m2": "m²",
    "m²": "m²",
    "deg": "°",
    "°": "°",
    "px": "px",
    "": "",
    "cm": "cm",
    "mm": "mm",
    "ft": "ft",
    "in": "in",
    "cm^2": "cm²",
    "mm^2": "mm²",
    "ft^2": "ft²",
    "in^2": "in²",
}
# decimals for a value shown without σ (unknown or exact), by symbol
DEFAULT_DECIMALS = {
    "m": 3,
    "m²": 3,
    "°": 1,
    "px": 1,
    "": 4,
    "cm": 1,
    "mm": 0,
    "ft": 3,
    "in": 2,
    "cm²": 0,
    "mm²": 0,
    "ft²": 2,
    "in²": 1,
}
# the finest decimal shown, by symbol (0.1 mm, 0.001°, 0.01 px): a σ far below it (a point
# fixed by its construction, σ ~ 1e-12 m) says "exact", not 14 decimals
# (about 0.1 mm and 1 cm² in every length and area unit)
MAX_DECIMALS = {
    "m": 4,
    "m²": 4,
    "°": 3,
    "px": 2,
    "": 6,
    "cm": 2,
    "mm": 1,
    "ft": 4,
    "in": 3,
    "cm²": 0,
    "mm²": -2,
    "ft²": 3,
    "in²": 1,
}
# metres per display unit (app.units.METRES_PER, repeated: presentation imports nothing of
# the entry side); a test checks that the two agree
_METRES_PER = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048, "in": 0.0254}
_display = {"length": "m"}
SIGNIFICANT_DIGITS = 2  # of σ

# X red, Y green, Z blue (the canvas' colours; light enough on a dark photo)
AXIS_RGB = {"X": (235, 50, 45), "Y": (40, 200, 70), "Z": (60, 120, 255)}
OTHER_RGB = (160, 160, 160)  # lines of no axis (outliers)


def _unit_names() -> dict[str, tuple[str, str]]:
    """symbol -> (singular, plural) in words, translated at call time."""
    return {
        "m": (translate("units", "metre"), translate("units", "metres")),
        "m²": (translate("units", "square metre"), translate("units", "square metres")),
        "°": (translate("units", "degree"), translate("units", "degrees")),
        "px": (translate("units", "pixel"), translate("units", "pixels")),
        "cm": (translate("units", "centimetre"), translate("units", "centimetres")),
        "mm": (translate("units", "millimetre"), translate("units", "millimetres")),
        "ft": (translate("units", "foot"), translate("units", "feet")),
        "in": (translate("units", "inch"), translate("units", "inches")),
        "cm²": (
            translate("units", "square centimetre"),
            translate("units", "square centimetres"),
        ),
        "mm²": (
            translate("units", "square millimetre"),
            translate("units", "square millimetres"),
        ),
        "ft²": (translate("units", "square foot"), translate("units", "square feet")),
        "in²": (translate("units", "square inch"), translate("units", "square inches")),
    }


def is_number(x: Any) -> bool:
    """True for a finite real number (not None, nan, inf, or text)."""
    try:
        return x is not None and not isinstance(x, bool) and math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def sigma_decimals(sigma: Any) -> int | None:
    """The decimal place at which ``sigma`` has two significant digits: 2 for 0.2048
    (0.20), 1 for 4.1, 0 for 12.3, -1 for 123 (120). None for an unknown or zero σ.

    >>> [sigma_decimals(s) for s in (0.2048, 4.1, 12.3, 123.0, 0.00996)]
    [2, 1, 0, -1, 3]
    """
    if not is_number(sigma) or float(sigma) == 0.0:
        return None
    s = abs(float(sigma))
    d = SIGNIFICANT_DIGITS - 1 - math.floor(math.log10(s))
    if round(s, d) >= 10.0 ** (SIGNIFICANT_DIGITS - d):  # 0.0996 rounds up to 0.10
        d -= 1
    return d


def fixed(x: Any, decimals: int, signed: bool = False) -> str:
    """``x`` rounded at ``decimals`` (negative: tens, hundreds...), or an em dash.
    ``signed`` writes a + before positive numbers (a discrepancy); "-0.00" is "0.00"."""
    if not is_number(x):
        return UNKNOWN
    x = round(float(x), decimals) + 0.0  # + 0.0: no "-0"
    text = f"{x:.{max(decimals, 0)}f}"
    if text.lstrip("-").strip("0.") == "":
        text = text.lstrip("-")
    # the user's decimal separator (a comma in Spanish; app.translate.set_number_format)
    return decimal_text(("+" + text) if signed and x > 0 else text)


def is_exact(sigma: Any, unit: str = "") -> bool:
    """σ is 0, or so small that it rounds to 0 at the finest decimal shown for the unit
    (a coordinate fixed by its construction, σ ~ 1e-12 m): the value is shown as exact."""
    if not is_number(sigma):
        return False
    return round(abs(float(sigma)), MAX_DECIMALS.get(unit_symbol(unit), MAX_DECIMALS[""])) == 0.0


def _decimals(sigma: Any, unit: str, digits: int | None) -> int:
    if not is_exact(sigma, unit):
        d = sigma_decimals(sigma)
        if d is not None:
            return min(d, MAX_DECIMALS.get(unit_symbol(unit), MAX_DECIMALS[""]))
    if digits is not None:
        return digits
    return DEFAULT_DECIMALS.get(unit_symbol(unit), DEFAULT_DECIMALS[""])


def value_sigma_texts(
    value: Any, sigma: Any, unit: str = "", digits: int | None = None, signed: bool = False
) -> tuple[str, str]:
    """The value and σ as two texts for two table columns: σ to two significant
    digits, the value at the same decimal. Without σ the value has ``digits``
    decimals (default: the unit's) and the σ text is an em dash; an exact σ
    (:func:`is_exact`) is "0"."""
    d = _decimals(sigma, unit, digits)
    if not is_number(sigma):
        s = UNKNOWN
    elif is_exact(sigma, unit):
        s = "0"
    else:
        s = fixed(sigma, d)
    return fixed(value, d, signed), s


def _join_unit(text: str, unit: str) -> str:
    sym = unit_symbol(unit)
    if not sym or text == UNKNOWN:
        return text
    return f"{text}{sym}" if sym == "°" else f"{text} {sym}"


def with_sigma(value: Any, sigma: Any = None, unit: str = "", digits: int | None = None) -> str:
    """``"2.44 ± 0.20 m"``; without a known σ just the value (``digits`` decimals, by
    default the unit's); an unknown value is an em dash."""
    if not is_number(value):
        return UNKNOWN
    v, s = value_sigma_texts(value, sigma, unit, digits)
    exact = not is_number(sigma) or is_exact(sigma, unit)
    return _join_unit(v if exact else f"{v} ± {s}", unit)


def interval_text(value: Any, sigma: Any, unit: str = "", digits: int | None = None) -> str:
    """The 95 % interval ``[value − Z95 σ, value + Z95 σ]`` at σ's decimals, e.g.
    ``"[2.04, 2.84]"``; an em dash when value or σ is unknown."""
    if not (is_number(value) and is_number(sigma)):
        return UNKNOWN
    lo, hi = ci95(float(value), float(sigma))
    d = _decimals(sigma, unit, digits)
    # "[2,04; 2,84]" where the comma is the decimal separator
    return translate("units", "[{lo}, {hi}]").format(lo=fixed(lo, d), hi=fixed(hi, d))


def unit_symbol(unit: str | None) -> str:
    """The symbol shown for a unit code: ``m^2`` -> m², ``deg`` -> °."""
    if not unit:
        return ""
    return UNIT_SYMBOLS.get(unit, unit)


def unit_words(unit: str | None) -> str:
    """The unit's name in words, plural ("metres"); the symbol itself when unnamed."""
    sym = unit_symbol(unit)
    return _unit_names().get(sym, (sym, sym))[1]


class UnitIntroducer:
    """Says each unit in words the first time a document uses it: ``m (metres)``, then
    ``m``. One per document (report, table), in reading order."""

    def __init__(self) -> None:
        self.seen: set[str] = set()

    def __call__(self, unit: str | None) -> str:
        sym = unit_symbol(unit)
        if not sym or sym in self.seen:
            return sym
        self.seen.add(sym)
        words = unit_words(sym)
        return sym if words == sym else f"{sym} ({words})"


def axis_hex(axis: str) -> str:
    """``"#eb322d"`` for X; grey for anything else."""
    r, g, b = AXIS_RGB.get(axis, OTHER_RGB)
    return f"#{r:02x}{g:02x}{b:02x}"


def axis_bgr(axis: str) -> tuple[int, int, int]:
    """The axis colour in OpenCV's BGR order."""
    r, g, b = AXIS_RGB.get(axis, OTHER_RGB)
    return (b, g, r)


def set_display_unit(unit: str) -> None:
    """Show lengths on screen in ``unit`` (m, cm, mm, ft, in) and areas in its square.
    An unknown unit is refused (ValueError); the report is not affected."""
    if unit not in _METRES_PER:
        raise ValueError(f"unknown length unit {unit!r}")
    _display["length"] = unit


def display_unit() -> str:
    """The length unit the screen shows (``"m"`` unless :func:`set_display_unit` said)."""
    return _display["length"]


def to_display(
    value: Any, sigma: Any, unit: str, display: str | None = None
) -> tuple[Any, Any, str]:
    """``(value, sigma, unit)`` in the display unit (``display``, or the setting): metres
    become ``display``, square metres its square; other units and unknowns pass through.

    >>> to_display(0.914, 0.002, "m", "cm")
    (91.4, 0.2, 'cm')
    """
    d = display or _display["length"]
    sym = unit_symbol(unit)
    if d == "m" or sym not in ("m", "m²"):
        return value, sigma, unit
    f = _METRES_PER[d] ** (2 if sym == "m²" else 1)

    def conv(x: Any) -> Any:
        return float(f"{float(x) / f:.12g}") if is_number(x) else x

    return conv(value), conv(sigma), d if sym == "m" else f"{d}^2"


def shown(value: Any, sigma: Any = None, unit: str = "", digits: int | None = None) -> str:
    """:func:`with_sigma` in the display unit (the screen: table, canvas, 3-D labels)."""
    v, s, u = to_display(value, sigma, unit)
    return with_sigma(v, s, u, None if u != unit else digits)


def shown_texts(
    value: Any, sigma: Any, unit: str = "", digits: int | None = None, signed: bool = False
) -> tuple[str, str]:
    """:func:`value_sigma_texts` in the display unit."""
    v, s, u = to_display(value, sigma, unit)
    return value_sigma_texts(v, s, u, None if u != unit else digits, signed)


def shown_interval(value: Any, sigma: Any, unit: str = "", digits: int | None = None) -> str:
    """:func:`interval_text` in the display unit."""
    v, s, u = to_display(value, sigma, unit)
    return interval_text(v, s, u, None if u != unit else digits)


def shown_unit(unit: str | None) -> str:
    """The symbol of ``unit`` in the display unit (``m`` -> ``ft``, ``m^2`` -> ``ft²``)."""
    return unit_symbol(to_display(None, None, unit or "")[2])
