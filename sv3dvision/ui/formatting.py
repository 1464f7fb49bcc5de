"""Numbers for people: never "nan", never "inf"; unknown values are an em dash."""
from __future__ import annotations

import math

UNKNOWN = "—"


def is_number(x) -> bool:
    try:
        return x is not None and math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def num(x, digits: int = 2) -> str:
    """``x`` with ``digits`` decimals, or an em dash when unknown or not finite."""
    return f"{float(x):.{digits}f}" if is_number(x) else UNKNOWN


def with_sigma(x, sigma, digits: int = 2, unit: str = "") -> str:
    """``"1321.33 ± 4.10 px"``; the σ part is left out when σ is unknown."""
    if not is_number(x):
        return UNKNOWN
    text = num(x, digits)
    if is_number(sigma):
        text += f" ± {num(sigma, digits)}"
    return text + (f" {unit}" if unit else "")


def file_size(n: int) -> str:
    for unit, scale in (("GB", 1 << 30), ("MB", 1 << 20), ("kB", 1 << 10)):
        if n >= scale:
            return f"{n / scale:.1f} {unit} ({n:,} bytes)"
    return f"{n} bytes"
