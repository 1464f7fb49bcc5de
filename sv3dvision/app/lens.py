"""The solver of a document: what ``measure``, ``export``, ``report`` and the window solve with.

:func:`document_solver` is the one solver (so they give the same lens, σ and warnings
for the same project): a project that states no lens is solved with its photo's lens
(:class:`sv3dvision.model.lens.PhotoLensSolver`), and the clicks' σ is the one the
references imply when it is larger than stated (:class:`sv3dvision.model.sigma0
.ClickSigma0Solver`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..io.image import ImageError, ImageFile
from ..model.lens import PhotoLensSolver
from ..model.sigma0 import ClickSigma0Solver


def document_solver(
    image: ImageFile | Callable[[], ImageFile | None] | None,
) -> ClickSigma0Solver:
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

    return ClickSigma0Solver(PhotoLensSolver(gray))
