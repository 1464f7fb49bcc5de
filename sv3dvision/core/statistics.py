"""Confidence intervals and the validation statistics of repeated measurements (paper Eq. 12)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

# norm.ppf(0.975); written out because importing scipy.stats costs ~0.7 s at start-up
Z95 = 1.959963984540054


def _t975(dof: int) -> float:
    from scipy import stats  # lazy: see Z95

    return float(stats.t.ppf(0.975, dof))


def ci95(value: float, sigma: float) -> tuple[float, float]:
    """Two-sided 95 % interval of a normally distributed estimate: value ± 1.96 σ.

    Args:
        value: the estimate; sigma: its standard deviation (same unit).

    Returns:
        ``(low, high)`` in the unit of ``value``.

    >>> [round(x, 4) for x in ci95(2.0, 0.1)]
    [1.804, 2.196]
    """
    return (value - Z95 * sigma, value + Z95 * sigma)


@dataclass(frozen=True)
class RepeatStatistics:
    """Statistics of n repeated measurements of one quantity.

    mean, S : sample mean and standard deviation (n - 1 in the denominator).
    t : Student quantile t(n-1, 0.975).
    half_width : prediction half-width ``(1 + 1/n)^(1/2) S t`` (paper Eq. 12): where a
        further single measurement falls with 95 % probability.
    discrepancy : mean - reference, when a reference value is given.
    """

    n: int
    mean: float
    S: float
    t: float
    half_width: float
    reference: float | None = None

    @property
    def discrepancy(self) -> float | None:
        return None if self.reference is None else self.mean - self.reference

    @property
    def interval(self) -> tuple[float, float]:
        return (self.mean - self.half_width, self.mean + self.half_width)


def repeat_statistics(
    values: Iterable[float] | np.ndarray, reference: float | None = None
) -> RepeatStatistics:
    """Validation statistics of repeated measurements (needs n >= 2).

    Args:
        values: ``(n,)`` the repeated takes of one quantity (one unit).
        reference: its known value in that unit, or None (no discrepancy then).

    Returns:
        :class:`RepeatStatistics`: n, mean, standard deviation S, Student quantile
        t(n-1, 0.975), the prediction half-width and the discrepancy mean - reference.

    >>> round(prediction_half_width(30, 0.01), 4)
    0.0208
    """
    x = np.asarray(values, float)
    n = x.size
    if n < 2:
        raise ValueError("repeated-measurement statistics need at least 2 values")
    S = float(np.std(x, ddof=1))
    t = _t975(n - 1)
    return RepeatStatistics(n, float(x.mean()), S, t, prediction_half_width(n, S), reference)


def prediction_half_width(n: int, S: float) -> float:
    """``(1 + 1/n)^(1/2) · S · t(n−1, 0.975)``."""
    return float(np.sqrt(1.0 + 1.0 / n) * S * _t975(n - 1))
