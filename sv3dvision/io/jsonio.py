"""Strict JSON in, finite JSON out.

Reading rejects what Python's json module would otherwise let through silently: NaN and
Infinity literals, numbers that overflow to infinity, duplicate keys (the second value would
win without a word) and absurd nesting. Writing emits finite numbers only: NaN/inf become
null (unknown), numpy types become plain Python, and ``allow_nan=False`` makes any miss an
error rather than an invalid file.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable
from typing import Any, NoReturn

from ..core.report_dict import finite


class JSONInputError(ValueError):
    """The text is not acceptable JSON; the message is one line."""


def _no_constants(name: str) -> NoReturn:
    raise JSONInputError(f"{name} is not allowed (numbers must be finite)")


def _pairs_no_duplicates(pairs: Iterable[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise JSONInputError(f'duplicate key "{key}"')
        out[key] = value
    return out


def _parse_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise JSONInputError(f"number {text} is too large")
    return value


def _parse_int(text: str) -> int:
    # Python ints are unbounded; anything this long is garbage and would overflow floats.
    if len(text.lstrip("-")) > 18:
        raise JSONInputError(f"number {text[:24]}... is too large")
    return int(text)


def loads_strict(text: str) -> Any:
    """Parse JSON text; raises JSONInputError with a one-line message (line and column)."""
    try:
        return json.loads(
            text,
            parse_constant=_no_constants,
            object_pairs_hook=_pairs_no_duplicates,
            parse_float=_parse_float,
            parse_int=_parse_int,
        )
    except json.JSONDecodeError as err:
        raise JSONInputError(
            f"not valid JSON: {err.msg} (line {err.lineno}, column {err.colno})"
        ) from None
    except RecursionError:
        raise JSONInputError("nested too deeply") from None


# numpy types converted, every non-finite float replaced by None (one implementation, in core)
finite_json: Callable[[object], Any] = finite


def _scalar(x: object) -> str:
    return json.dumps(x, allow_nan=False, ensure_ascii=False)


def _emit(obj: object, indent: int, level: int) -> str:
    """Indented JSON, with lists of plain values (coordinates, matrix rows) on one line."""
    pad, inner = " " * (indent * level), " " * (indent * (level + 1))
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        items = [f"{inner}{_scalar(k)}: {_emit(v, indent, level + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list):
        if all(not isinstance(v, (dict, list)) for v in obj):
            return "[" + ", ".join(_scalar(v) for v in obj) + "]"
        items = [inner + _emit(v, indent, level + 1) for v in obj]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return _scalar(obj)


def dumps_finite(obj: object, indent: int | None = 2) -> str:
    """JSON text of ``obj`` with finite numbers only (see :func:`finite_json`); lists of
    plain values are kept on one line so coordinates and matrices stay readable."""
    data = finite_json(obj)
    if indent is None:
        text = json.dumps(data, allow_nan=False, ensure_ascii=False) + "\n"
    else:
        text = _emit(data, indent, 0) + "\n"
    # A lone surrogate (a file name that is not UTF-8, decoded by Python as \udcff) can only
    # sit inside a JSON string: written as its escape it stays valid JSON and valid UTF-8.
    return text.encode("utf-8", "backslashreplace").decode("utf-8")
