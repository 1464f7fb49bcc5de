"""The solver of a document: a project that states no lens is solved with its photo's lens.

:func:`photo_lens_solver` is the one solver ``measure``, ``export``, ``report`` and the
window use (:class:`sv3dvision.model.lens.PhotoLensSolver` over the document's photo), so
they give the same lens, σ and warning for the same project.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..io.image import ImageError, ImageFile
from ..model.lens import PhotoLensSolver


def photo_lens_solver(image: ImageFile | Callable[[], ImageFile | None] | None) -> PhotoLensSolver:
    """The solver of a document whose photo is ``image`` (or a callable returning the
    current one, for a window whose photo may be located later; None: no photo)."""

    def gray() -> np.ndarray | None:
        current = image() if callable(image) else image
        if current is None:
            return None
        try:
            return current.gray()
        except ImageError:
            return None

    return PhotoLensSolver(gray)
