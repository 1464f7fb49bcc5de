"""core.faces.planarity: the one test of a face's plane (the Face tool's note and the
export's refusal use it)."""

import numpy as np
import pytest

from sv3dvision.core.faces import PLANARITY_TOL, planarity, plane_frame
from sv3dvision.core.problems import GeometryError


def _square(lift: float) -> np.ndarray:
    return np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, lift]], float)


def test_planarity_of_a_flat_a_bent_and_a_collinear_polygon():
    size = np.sqrt(2.0)  # largest distance from the centroid of the 2 m square
    shape, dev = planarity(_square(0.0))
    assert (shape, dev) == ("planar", pytest.approx(0.0, abs=1e-12))
    # one corner lifted by h: the best plane leaves each corner h / 4 off it
    shape, dev = planarity(_square(8 * PLANARITY_TOL * size))
    assert shape == "not_planar" and dev == pytest.approx(2 * PLANARITY_TOL * size, rel=1e-4)
    assert planarity(_square(0.5 * PLANARITY_TOL * size))[0] == "planar"
    assert planarity([[0, 0, 0], [1, 1, 1], [3, 3, 3]]) == ("collinear", 0.0)
    assert planarity([[1, 1, 1]] * 3) == ("collinear", 0.0)


def test_plane_frame_refuses_what_planarity_rejects():
    with pytest.raises(GeometryError, match="collinear"):
        plane_frame(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float))
    with pytest.raises(GeometryError, match="not on one plane"):
        plane_frame(_square(0.05))
    plane_frame(_square(0.05), check=False)
