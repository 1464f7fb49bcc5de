"""The scale references in the 3-D view: each a thick line between its two solved points,
in the references' colour, with its given length ± σ (display unit) as a callout beside the
model, as the measurements' values are (:func:`sv3dvision.ui.scene3d.build_scene` adds
these items)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from ..model.project import Project
from .reference_overlay import label_text

__all__ = ["REFERENCE_COLOR_3D", "reference_items"]

REFERENCE_COLOR_3D = "#9a1ea0"  # the references' magenta, darker than the highlight


def reference_items(
    project: Project, X: dict[str, np.ndarray], rows: list[Any] | None = None
) -> list[Any]:
    """SceneItems of the references whose two points are solved in ``X`` (id -> (3,) m).
    ``rows``: :class:`~sv3dvision.app.reference_checks.ReferenceRow` list for the labels
    (their warnings add a ⚠); None: built from the project alone."""
    from ..app.reference_checks import ReferenceRow
    from .scene3d import SceneItem

    if rows is None:
        rows = [ReferenceRow(i, r) for i, r in enumerate(project.references)]
    items, anchors, texts = [], [], []
    for row in rows:
        a, b = row.reference.points
        if a not in X or b not in X:
            continue
        P = np.array([X[a], X[b]], float)
        line = pv.PolyData(P, lines=np.array([2, 0, 1]))
        items.append(
            SceneItem(
                f"reference:{row.index}",
                line,
                dict(color=REFERENCE_COLOR_3D, line_width=5, pickable=False),
            )
        )
        anchors.append(P.mean(axis=0))
        texts.append(label_text(row))
    if anchors:
        items.append(
            SceneItem(
                "labels:references",
                pv.PolyData(np.array(anchors)),
                dict(labels=texts, callout=True, highlight=False),
            )
        )
    return items
