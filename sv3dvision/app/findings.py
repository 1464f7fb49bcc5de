"""The one list of warnings and problems a solve leaves for the user, built once and shown
the same way by the report, the GUI and ``measure``.

Order: the evidence-integrity findings first (the photo missing, unreadable, or not the file
the project was made with: nothing else can be relied on until that is settled), then the
other errors, then the other warnings, each group in the order found. Duplicates (same code,
place and message) are dropped.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import cache

from ..core.problems import Problem
from .translate import QT_TRANSLATE_NOOP, translate

# the image is not the one recorded, or cannot be checked against it
INTEGRITY_CODES = (
    "image_sha256_mismatch",
    "image_missing",
    "image_unreadable",
    "image_sha256_missing",
    "image_size_mismatch",
)


IMAGE_UNREADABLE = QT_TRANSLATE_NOOP(
    "Problems",
    "{file}: the image file cannot be read, so the measurements cannot be checked against "
    "the photo",
)
SHA256_MISSING = QT_TRANSLATE_NOOP(
    "Problems",
    "no SHA-256 is recorded for the image, so it cannot be verified (the file's SHA-256 "
    "is {found})",
)
SHA256_MISMATCH = QT_TRANSLATE_NOOP(
    "Problems",
    "the image file is not the one the project was made with: SHA-256 {found} found, "
    "{recorded} recorded",
)


def integrity_problem(file_name: str, recorded: str | None, found: str | None) -> Problem | None:
    """The integrity finding from the two hashes alone (for callers that have no load
    warnings, e.g. a report of the GUI's state), or None when they agree."""
    # the message in English (JSON, the audit log); shown translated by problem_text()
    if found is None:
        text = IMAGE_UNREADABLE.format(file=file_name)
        return Problem("image_unreadable", text, "image.path", "warning")
    if recorded is None:
        text = SHA256_MISSING.format(found=found)
        return Problem("image_sha256_missing", text, "image.sha256", "warning")
    if recorded != found:
        text = SHA256_MISMATCH.format(found=found, recorded=recorded)
        return Problem("image_sha256_mismatch", text, "image.sha256", "warning")
    return None


def is_integrity(p: Problem) -> bool:
    return p.code in INTEGRITY_CODES


def warning_list(*groups: Iterable[Problem], integrity: Problem | None = None) -> list[Problem]:
    """The findings of ``groups`` (load warnings, automatic-line problems, the solve's
    problems, ...) in the one order: integrity first, then errors, then warnings.
    ``integrity`` is added when no group already reports the image's integrity."""
    items: list[Problem] = []
    seen: set[tuple[str, str | None, str]] = set()
    for p in [p for g in groups for p in g]:
        key = (p.code, p.where, p.message)
        if key not in seen:
            seen.add(key)
            items.append(p)
    if integrity is not None and not any(is_integrity(p) for p in items):
        items.insert(0, integrity)
    first = [p for p in items if is_integrity(p)]
    errors = [p for p in items if not is_integrity(p) and p.severity == "error"]
    rest = [p for p in items if not is_integrity(p) and p.severity != "error"]
    return first + errors + rest


def integrity_failures(items: Iterable[Problem]) -> list[Problem]:
    """The integrity findings of a warning list (empty: the photo is verified)."""
    return [p for p in items if is_integrity(p)]


# --- the messages in the user's language ------------------------------------------------------
# A problem's message is English data (JSON, the audit log, the project's tools); it is
# translated where it is shown. The messages are sentences with values in them, made in the
# core from the templates below: a message is matched against each template, the values are
# taken out of it and put into the translated template. A message that matches none is shown
# as it is (English): translate it by adding its template here.
MESSAGES = (
    IMAGE_UNREADABLE,
    SHA256_MISSING,
    SHA256_MISMATCH,
)


@cache
def _pattern(template: str) -> re.Pattern[str]:
    parts = re.split(r"(\{\w+\})", template)
    rx = "".join(
        f"(?P<{p[1:-1]}>.+?)" if re.fullmatch(r"\{\w+\}", p) else re.escape(p) for p in parts
    )
    return re.compile(rx + r"\Z", re.S)


def message_text(message: str) -> str:
    """An English message of the core or the io layer in the user's language (see
    :data:`MESSAGES`); unchanged when no template matches or no translator is set."""
    for template in MESSAGES:
        m = _pattern(template).match(message)
        if m is not None:
            try:
                return translate("Problems", template).format(**m.groupdict())
            except (KeyError, IndexError, ValueError):
                return message
    return translate("Problems", message)


def problem_text(p: Problem) -> str:
    """The message of ``p`` as shown to the user (translated; the code stays)."""
    return message_text(p.message)
