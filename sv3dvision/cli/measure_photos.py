"""``measure`` on a project with several photos (issue 19): the keys of
:mod:`sv3dvision.app.multiphoto` in place of the one-photo solve's."""

from __future__ import annotations

from typing import Any

from ..app.document import Solved
from ..app.multiphoto import multiphoto_dict, solve_multiphoto
from .common import app_errors


def with_photos(solved: Solved, solution: Any, out: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    """``(solution, out)`` unchanged for a one-photo project; else the adjustment of every
    photo and its JSON (photo 0's automatic lines, filled by the one-photo solve, kept)."""
    project = solved.loaded.project
    if not project.photos:
        return solution, out
    with app_errors():
        multi = solve_multiphoto(project)
    assert multi is not None
    return multi, multiphoto_dict(project, multi)
