"""Lengths typed by people, in any of five units, read the same whatever the locale (no Qt).

The rule for the decimal mark (the same in every language and locale, so that ``0,914``
and ``0.914`` are both 0.914 and never 914):

* a number has at most **one** separator, ``.`` or ``,``, and it is the decimal mark:
  ``0.914``, ``0,914``, ``1,5``, ``.5`` and ``,5`` are all decimals;
* there are no thousands separators: ``1,234.5``, ``1.234,5`` and ``1,234,567`` are refused
  with a message (which mark was meant cannot be known), and so are spaces inside a number;
* ``1,234`` is therefore 1.234 (not 1234): the entry shows the value it understood
  (``= 1.234 m``) before it accepts it.

Units: ``m``, ``cm``, ``mm``, ``ft``, ``in`` (also ``'`` and ``"``, ``′`` and ``″``),
typed after the number with or without a space; a number without a unit is in the
*default* unit (the unit chosen beside the entry). Feet and inches may be combined, feet
first: ``5 ft 3 in``, ``5'3"``. Exponents, signs other than a leading minus and anything
else are refused. Everything is returned in metres, the unit of the project.

>>> parse_length("0,914").metres, parse_length("0.914").metres
(0.914, 0.914)
>>> parse_length("91.4 cm").metres, parse_length("3 ft", "m").metres
(0.914, 0.9144)
>>> round(parse_length("5'3\\"").metres, 6)
1.6002
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .translate import QT_TRANSLATE_NOOP, translate

__all__ = [
    "LENGTH_UNITS",
    "METRES_PER",
    "Length",
    "UnitsError",
    "parse_length",
    "parse_number",
    "to_unit",
    "from_unit",
]

# the units offered, in the order of the unit box; metres per unit (exact by definition)
LENGTH_UNITS = ("m", "cm", "mm", "ft", "in")
METRES_PER = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048, "in": 0.0254}
_ALIASES = {
    "m": "m",
    "cm": "cm",
    "mm": "mm",
    "ft": "ft",
    "'": "ft",
    "′": "ft",
    "in": "in",
    '"': "in",
    "″": "in",
    "”": "in",
    "’": "ft",
}

_NUMBER = r"[0-9]*[.,]?[0-9]*"
_UNIT = r"mm|cm|m|ft|in|['′’\"″”]"
# one or two (number, unit) parts; the numbers are checked by parse_number
_LENGTH = re.compile(
    rf"\s*([0-9.,]+)\s*({_UNIT})?\s*(?:([0-9.,]+)\s*({_UNIT})?\s*)?", re.IGNORECASE
)

_FOR_LUPDATE = [
    QT_TRANSLATE_NOOP("Units", "Type a length, e.g. 0.914 or 91.4 cm."),
    QT_TRANSLATE_NOOP(
        "Units",
        "“{text}” has more than one decimal mark: write it with one (. or ,) "
        "and no thousands separator.",
    ),
    QT_TRANSLATE_NOOP(
        "Units",
        "“{text}” is not a length: use digits, one decimal mark and a unit (m, cm, mm, ft, in).",
    ),
    QT_TRANSLATE_NOOP("Units", "Feet and inches go feet first, as in 5 ft 3 in."),
    QT_TRANSLATE_NOOP("Units", "A length must be greater than zero."),
    QT_TRANSLATE_NOOP("Units", "A standard deviation cannot be negative."),
]


class UnitsError(ValueError):
    """A text that is not a length; ``str(error)`` is one translated sentence for the user."""


@dataclass(frozen=True)
class Length:
    """A length as understood: ``metres``; ``value`` in ``unit`` as typed (for feet and
    inches combined, ``value`` is in inches and ``unit`` is ``"in"``)."""

    metres: float
    value: float
    unit: str


def parse_number(text: str) -> float:
    """A plain number with at most one decimal mark (``.`` or ``,``), optional leading
    minus. Raises :class:`UnitsError` (see the module doc for the rule)."""
    t = text.strip().replace("−", "-")
    sign = 1.0
    if t.startswith("-"):
        sign, t = -1.0, t[1:].lstrip()
    if t.count(".") + t.count(",") > 1:
        raise UnitsError(
            translate(
                "Units",
                "“{text}” has more than one decimal mark: write it with one (. or ,) "
                "and no thousands separator.",
            ).format(text=text.strip())
        )
    if not re.fullmatch(_NUMBER, t) or not any(c.isdigit() for c in t):
        raise UnitsError(_not_a_length(text))
    return sign * float(t.replace(",", "."))


def _not_a_length(text: str) -> str:
    return translate(
        "Units",
        "“{text}” is not a length: use digits, one decimal mark and a unit (m, cm, mm, ft, in).",
    ).format(text=text.strip())


def parse_length(text: str, default_unit: str = "m", allow_zero: bool = False) -> Length:
    """The length typed in ``text``, in metres (see the module doc for the rules).

    default_unit : the unit of a number typed without one (one of :data:`LENGTH_UNITS`).
    allow_zero : accept 0 (a standard deviation); otherwise the length must be > 0.
    Negative numbers are always refused. Raises :class:`UnitsError` with the reason.
    """
    if default_unit not in METRES_PER:
        raise ValueError(f"unknown unit {default_unit!r}")
    t = text.strip().replace("−", "-")
    if not t:
        raise UnitsError(translate("Units", "Type a length, e.g. 0.914 or 91.4 cm."))
    if t.startswith("-"):
        raise UnitsError(
            translate("Units", "A standard deviation cannot be negative.")
            if allow_zero
            else translate("Units", "A length must be greater than zero.")
        )
    m = _LENGTH.fullmatch(t)
    if m is None:
        raise UnitsError(_not_a_length(text))
    n1, u1, n2, u2 = m.groups()
    v1 = parse_number(n1)
    u1 = _ALIASES[u1.lower()] if u1 else None
    if n2 is None:
        unit = u1 or default_unit
        length = Length(v1 * METRES_PER[unit], v1, unit)
    else:
        v2 = parse_number(n2)
        u2 = _ALIASES[u2.lower()] if u2 else None
        if u1 == "in" and u2 == "ft":
            raise UnitsError(translate("Units", "Feet and inches go feet first, as in 5 ft 3 in."))
        if u1 != "ft" or u2 not in ("in", None):
            raise UnitsError(_not_a_length(text))
        inches = v1 * 12.0 + v2
        length = Length(inches * METRES_PER["in"], inches, "in")
    if not math.isfinite(length.metres):
        raise UnitsError(_not_a_length(text))
    if length.metres == 0.0 and not allow_zero:
        raise UnitsError(translate("Units", "A length must be greater than zero."))
    return length


def to_unit(metres: float, unit: str) -> float:
    """``metres`` expressed in ``unit`` (one of :data:`LENGTH_UNITS`)."""
    return metres / METRES_PER[unit]


def from_unit(value: float, unit: str) -> float:
    """``value`` in ``unit``, in metres."""
    return value * METRES_PER[unit]
