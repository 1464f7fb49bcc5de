"""First-order (linearised) propagation of covariances: ``C_y = J C_x J^T``.

Jacobians are taken by central (or forward) differences, so every derived value (camera, points,
measurements) gets its σ from exactly the function that computes it.
"""
from __future__ import annotations

from typing import Callable

import numpy as np


def numeric_jacobian(fun: Callable[[np.ndarray], np.ndarray], x0: np.ndarray,
                     step: float | np.ndarray = 1e-6, central: bool = True) -> np.ndarray:
    """Central-difference Jacobian ``(M, N)`` of ``fun: R^N -> R^M`` at ``x0``.

    ``central=False``: forward differences, N + 1 calls instead of 2 N, accuracy ~ step * f''
    (enough for a covariance when the step is ~1e-6 of the scale of x).
    ``step`` is absolute, per parameter when an array. Accuracy ~ step^2 * f'''.
    """
    x0 = np.asarray(x0, float)
    steps = np.broadcast_to(np.asarray(step, float), x0.shape)
    f0 = None if central else np.asarray(fun(x0), float)
    cols = []
    for k in range(x0.size):
        dx = np.zeros_like(x0)
        dx[k] = steps[k]
        if central:
            cols.append((np.asarray(fun(x0 + dx), float) - np.asarray(fun(x0 - dx), float)) / (2.0 * steps[k]))
        else:
            cols.append((np.asarray(fun(x0 + dx), float) - f0) / steps[k])
    if not cols:
        return np.zeros((np.asarray(fun(x0)).size, 0))
    return np.stack(cols, axis=1)


def propagate(J: np.ndarray, cov_in: np.ndarray) -> np.ndarray:
    """``J C J^T``, symmetrised."""
    C = J @ cov_in @ J.T
    return 0.5 * (C + C.T)


def sigmas(cov: np.ndarray) -> np.ndarray:
    """Standard deviations: square roots of the (clipped) diagonal."""
    return np.sqrt(np.clip(np.diag(cov), 0.0, None))
