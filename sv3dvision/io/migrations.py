"""Upgrades of older project files, one schema version at a time.

``MIGRATIONS[n]`` turns a version-n document into a version-(n+1) document. A file is
upgraded in memory on load (the file on disk is untouched until the user saves), so every
file ever written keeps loading: ``tests/io/data/project_v1.json`` is the golden file of
version 1, ``project_v2.json`` (and ``project_v2_profile.json``) those of version 2,
``project_v3.json`` that of version 3. To
change the format: write ``project-<n+1>.schema.json``, add
``MIGRATIONS[n]``, bump :data:`CURRENT_VERSION`, and add a golden file of the new version.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

SCHEMA_NAME = "sv3dvision.project"
CURRENT_VERSION = 3

Migration = Callable[[dict[str, Any]], dict[str, Any]]


def _v1_to_v2(doc: dict[str, Any]) -> dict[str, Any]:
    """Version 2 adds optional camera keys (``focal_sigma_px``, ``focal_source``,
    ``profile``); their absence means what version 1 meant (a given focal length is exact,
    no profile), so a version-1 document only changes its number."""
    doc["schema_version"] = 2
    return doc


def _v2_to_v3(doc: dict[str, Any]) -> dict[str, Any]:
    """Version 3 adds the optional ``source`` of a reference (where its length comes from,
    for the report); its absence means "not stated", so a version-2 document only changes
    its number."""
    doc["schema_version"] = 3
    return doc


MIGRATIONS: dict[int, Migration] = {1: _v1_to_v2, 2: _v2_to_v3}


class MigrationError(ValueError):
    """The document cannot be brought to the current version (message is one line)."""


def document_version(document: object) -> int:
    """The ``schema_version`` of a raw document, after checking its ``schema`` name."""
    if not isinstance(document, dict):
        raise MigrationError("project: expected a JSON object at the top level")
    name = document.get("schema")
    if name != SCHEMA_NAME:
        raise MigrationError(
            f'schema: expected "{SCHEMA_NAME}", got {name!r} '
            "(this is not an sv3dvision project file)"
        )
    version = document.get("schema_version")
    if isinstance(version, bool) or not isinstance(version, int):
        raise MigrationError(f"schema_version: expected a whole number, got {version!r}")
    return version


def migrate(
    document: dict[str, Any],
    *,
    current: int = CURRENT_VERSION,
    registry: dict[int, Migration] | None = None,
) -> tuple[dict[str, Any], list[int]]:
    """``document`` brought to version ``current``; also the versions it passed through.

    Never modifies its argument. Raises MigrationError for a version that is newer than this
    program or has no upgrade path.
    """
    registry = MIGRATIONS if registry is None else registry
    version = document_version(document)
    if version > current:
        raise MigrationError(
            f"schema_version: this file is version {version}, newer than this "
            f"program understands ({current}); install a newer sv3dvision"
        )
    if version < 1:
        raise MigrationError(
            f"schema_version: {version} is not a valid version (versions start at 1)"
        )
    doc = copy.deepcopy(document)
    passed = []
    while version < current:
        step = registry.get(version)
        if step is None:
            raise MigrationError(
                f"schema_version: no upgrade from version {version} to {version + 1}"
            )
        doc = step(doc)
        passed.append(version)
        version += 1
        if doc.get("schema_version") != version:
            raise AssertionError(f"migration {version - 1} -> {version} did not set schema_version")
    return doc, passed
