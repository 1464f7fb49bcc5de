"""The one list of warnings and problems a solve leaves for the user, built once and shown
the same way by the report, the GUI and ``measure``.

Order: the evidence-integrity findings first (the photo missing, unreadable, or not the file
the project was made with: nothing else can be relied on until that is settled), then the
other errors, then the other warnings, each group in the order found. Duplicates (same code,
place and message) are dropped.
"""

from __future__ import annotations

from collections.abc import Iterable

from ..core.problems import Problem

# the image is not the one recorded, or cannot be checked against it
INTEGRITY_CODES = (
    "image_sha256_mismatch",
    "image_missing",
    "image_unreadable",
    "image_sha256_missing",
    "image_size_mismatch",
)


def integrity_problem(file_name: str, recorded: str | None, found: str | None) -> Problem | None:
    """The integrity finding from the two hashes alone (for callers that have no load
    warnings, e.g. a report of the GUI's state), or None when they agree."""
    if found is None:
        return Problem(
            "image_unreadable",
            f"{file_name}: the image file cannot be read, so the "
            "measurements cannot be checked against the photo",
            "image.path",
            "warning",
        )
    if recorded is None:
        return Problem(
            "image_sha256_missing",
            "no SHA-256 is recorded for the image, so it "
            f"cannot be verified (the file's SHA-256 is {found})",
            "image.sha256",
            "warning",
        )
    if recorded != found:
        return Problem(
            "image_sha256_mismatch",
            "the image file is not the one the project was "
            f"made with: SHA-256 {found} found, {recorded} recorded",
            "image.sha256",
            "warning",
        )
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
