"""First-order (linearised) propagation of covariances: ``C_y = J C_x J^T``.

Jacobians are taken by central (or forward) differences, so every derived value (camera, points,
measurements) gets its σ from exactly the function that computes it.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable, Iterator
from typing import Any

import numpy as np


def numeric_jacobian(
    fun: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    step: float | np.ndarray = 1e-6,
    central: bool = True,
) -> np.ndarray:
    """Central-difference Jacobian ``(M, N)`` of ``fun: R^N -> R^M`` at ``x0``.

    ``central=False``: forward differences, N + 1 calls instead of 2 N, accuracy ~ step * f''
    (enough for a covariance when the step is ~1e-6 of the scale of x).
    ``step`` is absolute, per parameter when an array. Accuracy ~ step^2 * f'''.

    Args:
        fun: ``(N,) -> (M,)`` the function.
        x0: ``(N,)`` where to differentiate; step: absolute step, scalar or ``(N,)``.
        central: central differences (2 N calls) or forward ones (N + 1).

    Returns:
        ``(M, N)`` the Jacobian, column j the derivative with respect to ``x0[j]``.
    """
    x0 = np.asarray(x0, float)
    steps = np.broadcast_to(np.asarray(step, float), x0.shape)
    f0 = None if central else np.asarray(fun(x0), float)
    cols = []
    for k in range(x0.size):
        dx = np.zeros_like(x0)
        dx[k] = steps[k]
        if central:
            cols.append(
                (np.asarray(fun(x0 + dx), float) - np.asarray(fun(x0 - dx), float))
                / (2.0 * steps[k])
            )
        else:
            cols.append((np.asarray(fun(x0 + dx), float) - f0) / steps[k])
    if not cols:
        return np.zeros((np.asarray(fun(x0)).size, 0))
    return np.stack(cols, axis=1)


def propagate(J: np.ndarray, cov_in: np.ndarray) -> np.ndarray:
    """First-order propagation of a covariance: ``J C J^T``, symmetrised.

    Args:
        J: ``(M, N)`` Jacobian of the outputs with respect to the inputs.
        cov_in: ``(N, N)`` covariance of the inputs.

    Returns:
        ``(M, M)`` covariance of the outputs (units: those of the outputs, squared).
    """
    C = J @ cov_in @ J.T
    out: np.ndarray = 0.5 * (C + C.T)
    return out


def sigmas(cov: np.ndarray) -> np.ndarray:
    """Standard deviations: square roots of the diagonal, negative rounding clipped to 0.

    Args:
        cov: ``(N, N)`` covariance.

    Returns:
        ``(N,)`` σ of each variable (its unit).
    """
    out: np.ndarray = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return out


class Layout:
    """Named blocks of a parameter (or output) vector, so that no code counts offsets.

    Each block has a hashable name (e.g. ``("click", "A")``) and a size; blocks take
    consecutive slices in the order they are added. One layout describes both the vector
    and any matrix indexed by it (a covariance, the rows or columns of a Jacobian).

    >>> lay = Layout()
    >>> lay.add(("vp", "X"), 2), lay.add(("click", "A"), 2), lay.size
    (slice(0, 2, None), slice(2, 4, None), 4)
    >>> float(lay.block(np.arange(4.0), ("click", "A"))[1])
    3.0
    """

    def __init__(self) -> None:
        self.size = 0
        self._slices: dict[Hashable, slice] = {}

    def add(self, name: Hashable, size: int) -> slice:
        """Append block ``name`` of ``size`` entries; returns its slice."""
        if name in self._slices:
            raise ValueError(f"block {name!r} is already in the layout")
        s = slice(self.size, self.size + size)
        self._slices[name] = s
        self.size += size
        return s

    def __getitem__(self, name: Hashable) -> slice:
        return self._slices[name]

    def __contains__(self, name: object) -> bool:
        return name in self._slices

    def __iter__(self) -> Iterator[Any]:
        return iter(self._slices)

    def block(self, vector: np.ndarray, name: Hashable) -> np.ndarray:
        """The entries of block ``name`` of ``vector`` (a view)."""
        out: np.ndarray = vector[self._slices[name]]
        return out

    def indices(self, names: Iterable[Hashable]) -> np.ndarray:
        """Integer indices of the blocks ``names``, concatenated in that order."""
        idx = [np.arange(self._slices[n].start, self._slices[n].stop) for n in names]
        return np.concatenate(idx).astype(int) if idx else np.zeros(0, int)
