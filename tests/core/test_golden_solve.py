"""The solve's values and σ are those of the golden data (``tests/fixtures/golden_solve``).

The golden files were written by ``python -m tests.core.golden_cases`` before the
propagation was rewritten (block-sparse Jacobian, issue 12); every number of the ``measure``
JSON -- camera, vanishing points, points, measurements, adjustment -- must agree to 1e-9
relative. For an array (a matrix, a vector) the tolerance is 1e-9 of its largest entry, so
entries that are zero up to rounding compare as zero. A covariance that is zero by
construction (the datum point's, at the world origin) is rounding noise in both codes, so
covariances are compared at 1e-9 of the largest entry of that key over all points (or all
vanishing points), and a point's σ through its square, σ², on the same footing.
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


# keys of the per-point (per-VP) entries compared on the scale of all points (VPs)
SECTION_KEYS = ("cov", "cov_xy", "sigma")


def _section_scales(entries: dict) -> dict[str, float]:
    """{key: largest |number| of that key over the entries} (σ: of σ²)."""
    scales: dict[str, float] = {}
    for e in entries.values():
        for k in SECTION_KEYS:
            if isinstance(e, dict) and k in e:
                nums = _numbers(e[k])
                if k == "sigma":
                    nums = [x * x for x in nums]
                scales[k] = max(nums + [scales.get(k, 0.0)])
    return scales


def _compare(got, want, path: str, scale: float, errors: list[str]) -> None:
    if isinstance(want, dict):
        if not isinstance(got, dict) or set(got) != set(want):
            errors.append(
                f"{path}: keys {sorted(got) if isinstance(got, dict) else got!r} != {sorted(want)}"
            )
            return
        for k in want:
            if path.count(".") == 0 and k in ("points", "vanishing_points"):
                _compare_section(got[k], want[k], f"{path}.{k}", errors)
            else:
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
            rel = abs(got - want) / (abs(want) or 1)
            errors.append(f"{path}: {got!r} != {want!r} (relative {rel:.1e})")


def _square(x):
    return None if x is None or isinstance(x, (bool, str, list)) else x * x


def _compare_section(got, want, path: str, errors: list[str]) -> None:
    if not isinstance(got, dict) or set(got) != set(want):
        shown = sorted(got) if isinstance(got, dict) else got
        errors.append(f"{path}: {shown!r} != {sorted(want)}")
        return
    scales = _section_scales(want)
    for pid, w in want.items():
        g = got[pid]
        if not isinstance(w, dict) or not isinstance(g, dict) or set(g) != set(w):
            _compare(g, w, f"{path}.{pid}", 0.0, errors)
            continue
        for k in w:
            where = f"{path}.{pid}.{k}"
            if k == "sigma" and isinstance(w[k], list) and isinstance(g[k], list):
                _compare(
                    [_square(x) for x in g[k]],
                    [_square(x) for x in w[k]],
                    where + "^2",
                    scales.get(k, 0.0),
                    errors,
                )
            else:
                _compare(g[k], w[k], where, scales.get(k, 0.0), errors)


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
    got["points"]["P"]["cov"][0][1] += 1e-6 * want["points"]["P"]["cov"][0][0]
    assert compare(got, want)
