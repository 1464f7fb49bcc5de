"""core.distortion.intrinsics_fixed_point: the fixed point K = g(K) of undistorting with K."""

from __future__ import annotations

import numpy as np
import pytest

from sv3dvision.core.distortion import intrinsics_fixed_point

X0 = np.array([576.0, 319.5, 239.5])


def _counted(g):
    calls = []

    def wrapped(x):
        calls.append(np.array(x))
        return g(x)

    return wrapped, calls


def test_a_contracting_map_is_plain_iteration():
    def h(x):
        return (567.0 + 0.3 * (x[0] - 567.0), 320.0 + 0.1 * (x[1] - 320.0), 239.5)

    g, calls = _counted(h)
    x, out, ok = intrinsics_fixed_point(g, X0)
    assert ok and x == pytest.approx([567.0, 320.0, 239.5], rel=1e-10)
    # every call is at the previous call's output: no Newton probes
    assert all(np.allclose(calls[k + 1], h(calls[k])) for k in range(len(calls) - 1))
    assert len(calls) < 30


def test_an_expanding_map_converges_by_newton():
    """Slope -3.7, as a far VP gives on the chessboard photos (plain iteration diverges)."""
    g, calls = _counted(
        lambda x: (567.0 - 3.7 * (x[0] - 567.0) + 1e-3 * (x[0] - 567.0) ** 2, 319.5, 239.5)
    )
    x, out, ok = intrinsics_fixed_point(g, X0)
    assert ok and x[0] == pytest.approx(567.0, rel=1e-10) and out[0] == pytest.approx(x[0])


def test_a_map_that_fails_out_of_its_domain_is_handled():
    def g(x):
        if abs(x[0] - 567.0) > 30:
            raise ValueError("imaginary focal length")
        return (567.0 - 2.5 * (x[0] - 567.0), 319.5, 239.5)

    x, _, ok = intrinsics_fixed_point(g, X0)
    assert ok and x[0] == pytest.approx(567.0, rel=1e-10)
