"""The label placer, now pure geometry in :mod:`sv3dvision.core.label_layout` (shared with
the report's figures); re-exported here for the canvas and the 3-D view."""

from ..core.label_layout import (
    DIRECTIONS,
    RINGS_PX,
    candidate_boxes,
    leader_end,
    overlap_area,
    place_labels,
    replace_labels,
)

__all__ = [
    "DIRECTIONS",
    "RINGS_PX",
    "candidate_boxes",
    "leader_end",
    "overlap_area",
    "place_labels",
    "replace_labels",
]
