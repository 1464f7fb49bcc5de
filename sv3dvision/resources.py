"""Locate the program's read-only resources (JSON Schemas, docs, samples).

In a source checkout or an editable install they live in the repository's top-level
``resources/`` folder, beside the ``sv3dvision`` package. An installed copy (wheel, installer)
puts them under ``<sys.prefix>/share/sv3dvision``. The first folder that exists wins.
"""

from __future__ import annotations

import sys
from pathlib import Path


class ResourceError(Exception):
    """A resource the program ships is missing: the installation is broken."""


def resource_roots() -> list[Path]:
    """Candidate resource folders, in the order they are tried."""
    package_dir = Path(__file__).resolve().parent
    return [package_dir.parent / "resources", Path(sys.prefix) / "share" / "sv3dvision"]


def resource_path(*parts: str) -> Path:
    """Path of the resource ``parts`` (e.g. ``("schema", "project-1.schema.json")``).

    Raises ResourceError naming every place looked in when it is found nowhere.
    """
    tried = []
    for root in resource_roots():
        candidate = root.joinpath(*parts)
        if candidate.exists():
            return candidate
        tried.append(str(candidate))
    raise ResourceError(
        f"resource {'/'.join(parts)} not found (looked in: {', '.join(tried)}); "
        "the installation is incomplete"
    )
