"""Validation of project documents against resources/schema/project-<n>.schema.json.

Errors are turned into one-line messages that name the field in the dotted form used
everywhere (``points.H.xy[1]: expected a number, got "abc"``).
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Iterable
from typing import Any

import jsonschema
from jsonschema import Draft202012Validator

from ..resources import resource_path

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_JSON_TYPES = {
    dict: "an object",
    list: "a list",
    str: "a string",
    bool: "true/false",
    int: "a number",
    float: "a number",
    type(None): "null",
}


def field_path(parts: Iterable[str | int]) -> str:
    """``("points", "H", "xy", 1)`` -> ``points.H.xy[1]``; the root is ``project``."""
    out = ""
    for part in parts:
        if isinstance(part, int):
            out += f"[{part}]"
        elif _IDENT.match(part):
            out += f".{part}" if out else part
        else:
            out += f"[{json.dumps(part, ensure_ascii=False)}]" if out else part
    return out or "project"


@functools.cache
def schema_for(version: int) -> dict[str, Any]:
    with open(resource_path("schema", f"project-{version}.schema.json"), encoding="utf-8") as f:
        schema: dict[str, Any] = json.load(f)
    return schema


@functools.cache
def _validator(version: int) -> Draft202012Validator:
    schema = schema_for(version)
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)


def _show(value: object) -> str:
    text = (
        json.dumps(value, ensure_ascii=False)
        if not isinstance(value, (dict, list))
        else _JSON_TYPES[type(value)]
    )
    return text if len(text) <= 60 else text[:57] + "..."


def _describe_type(value: object) -> str:
    if isinstance(value, bool):
        return json.dumps(value)
    kind = _JSON_TYPES.get(type(value), type(value).__name__)
    if isinstance(value, (dict, list)):
        return kind
    return f"{kind} {_show(value)}" if value is not None else "null"


def _type_names(expected: str | list[str]) -> str:
    names = {
        "object": "an object",
        "array": "a list",
        "string": "a string",
        "number": "a number",
        "integer": "a whole number",
        "boolean": "true/false",
        "null": "null",
    }
    expected = [expected] if isinstance(expected, str) else expected
    return " or ".join(names.get(t, t) for t in expected)


def format_error(error: jsonschema.ValidationError) -> str:
    """One line naming the field and saying what is wrong."""
    path = field_path(error.absolute_path)
    # The validator's own values are plain JSON (Any); the stubs' Unset never reaches here.
    v: Any = error.validator
    val: Any = error.validator_value
    inst: Any = error.instance
    schema: Any = error.schema
    custom = schema.get("x-message") if isinstance(schema, dict) else None
    if v == "additionalProperties" and val is False:
        allowed = set(schema.get("properties", {}))
        extra = sorted(k for k in inst if k not in allowed)
        return f"{path}: unknown key {json.dumps(extra[0], ensure_ascii=False)}" + (
            f" (known keys: {', '.join(sorted(allowed))})" if allowed else ""
        )
    if v == "required":
        missing = [k for k in val if k not in inst]
        return f'{path}: missing key "{missing[0]}"'
    if v == "type":
        return f"{path}: expected {_type_names(val)}, got {_describe_type(inst)}"
    if v == "enum":
        return f"{path}: {_show(inst)} is not one of: {', '.join(map(str, val))}"
    if v == "const":
        return f"{path}: must be {_show(val)}, got {_show(inst)}"
    if v in ("minItems", "maxItems"):
        lo, hi = schema.get("minItems"), schema.get("maxItems")
        want = f"{lo}" if lo == hi else (f"at least {lo}" if v == "minItems" else f"at most {hi}")
        return f"{path}: expected {want} values, got {len(inst)}"
    if v == "pattern":
        # propertyNames errors carry the offending name as instance, the parent as path.
        return f"{path}: {_show(inst)}: {custom or 'does not match ' + val}"
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        op = {"minimum": ">=", "maximum": "<=", "exclusiveMinimum": ">", "exclusiveMaximum": "<"}[v]
        return f"{path}: must be {op} {val:g}, got {inst!r}"
    if v in ("minLength", "maxLength"):
        return f"{path}: {'too short' if v == 'minLength' else 'too long'} ({len(inst)} characters)"
    return f"{path}: {custom or error.message}"


def _error_order(error: jsonschema.ValidationError) -> tuple[int, list[str]]:
    # Report the shallowest problem first: a wrong container explains the errors inside it.
    return (len(error.absolute_path), [str(p) for p in error.absolute_path])


def schema_errors(document: dict[str, Any], version: int) -> list[str]:
    """Every schema violation of ``document`` as a one-line message, shallowest first."""
    errors = sorted(_validator(version).iter_errors(document), key=_error_order)
    return [format_error(e) for e in errors]


@functools.cache
def _named_validator(filename: str) -> Draft202012Validator:
    with open(resource_path("schema", filename), encoding="utf-8") as f:
        schema = json.load(f)
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)


def named_schema_errors(document: Any, filename: str) -> list[str]:
    """Like :func:`schema_errors` for another format's schema (``camera-1.schema.json``)."""
    errors = sorted(_named_validator(filename).iter_errors(document), key=_error_order)
    return [format_error(e) for e in errors]
