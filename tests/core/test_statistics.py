import numpy as np
import pytest

from sv3dvision.core.statistics import Z95, ci95, prediction_half_width, repeat_statistics


def test_paper_case_n30_S1cm_gives_2cm():
    hw = prediction_half_width(30, 0.01)
    assert hw == pytest.approx(np.sqrt(1 + 1 / 30) * 0.01 * 2.0452, rel=1e-4)
    assert round(hw, 2) == 0.02


def test_repeat_statistics_and_discrepancy():
    vals = [1.79, 1.80, 1.81, 1.805, 1.795]
    st = repeat_statistics(vals, reference=1.80)
    assert st.n == 5 and st.mean == pytest.approx(1.80)
    assert st.S == pytest.approx(np.std(vals, ddof=1))
    assert st.t == pytest.approx(2.7764, rel=1e-4)
    assert st.discrepancy == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError):
        repeat_statistics([1.0])


def test_ci95_is_196_sigma():
    lo, hi = ci95(10.0, 1.0)
    assert hi - 10.0 == pytest.approx(1.959964, rel=1e-6) and Z95 == pytest.approx(
        1.959964, rel=1e-6
    )


def test_z95_constant_is_the_normal_quantile():
    from scipy import stats

    assert Z95 == pytest.approx(stats.norm.ppf(0.975), rel=1e-15)
