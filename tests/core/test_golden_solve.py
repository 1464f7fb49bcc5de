"""The solve's values and σ are those of the golden data (``tests/fixtures/golden_solve``).

The golden files were written by ``python -m tests.core.golden_cases`` before the
propagation was rewritten (block-sparse Jacobian, issue 12); every number of the ``measure``
JSON -- camera, vanishing points, points, measurements, adjustment -- must agree to 1e-9
relative. For an array (a covariance, a matrix) the tolerance is 1e-9 of its largest entry,
so entries that are zero up to rounding compare as zero.
"""
from __future__ import annotations

import json
import math

import pytest

from .golden_cases import CASES, GOLDEN, solve_case

RTOL = 1e-9


def _numbers(x) -> list[float]:
    if isinstance(x, bool) or x is None or isinstance(x, str):
        return []
    if isinstance(x, (int, float)):
        return [abs(float(x))]
    if isinstance(x, list):
        return [v for item in x for v in _numbers(item)]
    return []


def _compare(got, want, path: str, scale: float, errors: list[str]) -> None:
    if isinstance(want, dict):
        if not isinstance(got, dict) or set(got) != set(want):
            errors.append(f"{path}: keys {sorted(got) if isinstance(got, dict) else got!r} "
                          f"!= {sorted(want)}")
            return
        for k in want:
            _compare(got[k], want[k], f"{path}.{k}", 0.0, errors)
    elif isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            errors.append(f"{path}: {got!r} != {want!r}")
            return
        inner = max(_numbers(want) + [scale])
        for i, (g, w) in enumerate(zip(got, want)):
            _compare(g, w, f"{path}[{i}]", inner, errors)
    elif isinstance(want, bool) or want is None or isinstance(want, str):
        if got != want:
            errors.append(f"{path}: {got!r} != {want!r}")
    else:
        if isinstance(got, bool) or not isinstance(got, (int, float)):
            errors.append(f"{path}: {got!r} != {want!r}")
            return
        tol = RTOL * max(abs(want), scale) + 1e-300
        if not math.isclose(got, want, rel_tol=0.0, abs_tol=tol):
            errors.append(f"{path}: {got!r} != {want!r} (relative {abs(got - want) / (abs(want) or 1):.1e})")


def compare(got: dict, want: dict) -> list[str]:
    """Paths where ``got`` differs from ``want`` (empty when they agree)."""
    errors: list[str] = []
    _compare(got, want, "", 0.0, errors)
    return errors


@pytest.mark.parametrize("name", list(CASES))
def test_solve_matches_golden_data(name):
    want = json.loads((GOLDEN / f"{name}.json").read_text())
    errors = compare(solve_case(name), want)
    assert not errors, f"{len(errors)} differences, first: " + "; ".join(errors[:5])


def test_the_comparison_sees_a_change_of_one_sigma():
    want = json.loads((GOLDEN / "synthetic_noisy.json").read_text())
    got = json.loads(json.dumps(want))
    got["measurements"][0]["sigma"] *= 1 + 3 * RTOL
    assert compare(got, want) and not compare(want, want)
    got = json.loads(json.dumps(want))
    got["points"]["A"]["cov"][0][1] += 1e-6 * want["points"]["A"]["cov"][0][0]
    assert compare(got, want)
