"""Numbers for people on screen: the one formatter of :mod:`sv3dvision.app.presentation`
(σ to two significant digits, the value at the same decimal; unknown is an em dash, never
"nan" or "inf"), plus file sizes."""

from __future__ import annotations

from ..app.presentation import (
    UNKNOWN,
    fixed,
    interval_text,
    is_number,
    shown,
    unit_symbol,
    value_sigma_texts,
    with_sigma,
)
from ..app.translate import decimal_point, translate

__all__ = [
    "UNKNOWN",
    "fixed",
    "interval_text",
    "is_number",
    "shown",
    "unit_symbol",
    "value_sigma_texts",
    "with_sigma",
    "num",
    "file_size",
]


def num(x, digits: int = 2) -> str:
    """``x`` with ``digits`` decimals (a number without σ), or an em dash when unknown."""
    return fixed(x, digits)


def file_size(n: int) -> str:
    """``"2.4 MB (2,516,582 bytes)"``; in Spanish ``"2,4 MB (2.516.582 bytes)"``."""
    grouped = f"{n:,}".replace(",", "." if decimal_point() == "," else ",")
    for unit, scale in (("GB", 1 << 30), ("MB", 1 << 20), ("kB", 1 << 10)):
        if n >= scale:
            return translate("Units", "{size} {unit} ({n} bytes)").format(
                size=fixed(n / scale, 1), unit=unit, n=grouped
            )
    return translate("Units", "%n bytes", None, n)
