"""The σ budget of an EXIF focal length (core.focal_prior)."""

from __future__ import annotations

import math

import pytest

from sv3dvision.core.focal_prior import focal_prior_35mm, focal_prior_mm, focal_relative_sigma

YUD_TRUE_F = 674.918  # the York Urban Database's laboratory calibration, 640 x 480


def test_the_budget_adds_its_parts_in_quadrature():
    s = focal_relative_sigma(focal_35mm=35.0)
    parts = [
        0.1 / math.sqrt(12),
        0.01 / math.sqrt(12),
        (1 / 35) / math.sqrt(12),
        0.04 / math.sqrt(12),
    ]
    assert s == pytest.approx(math.sqrt(sum(p * p for p in parts)))
    # the rounding of a short 35 mm equivalent weighs more
    assert focal_relative_sigma(focal_35mm=14.0) > s


def test_the_one_calibrated_exif_camera_is_inside_its_interval():
    """YUD's Panasonic DMC-LC80 writes 35 mm (35 mm equivalent): 647.2 px against 674.9."""
    prior = focal_prior_35mm(35.0, 640, 480)
    assert prior.focal_px == pytest.approx(35 / math.hypot(36, 24) * 800)
    z = (prior.focal_px - YUD_TRUE_F) / prior.sigma_px
    assert 1.0 < abs(z) < 1.96


def test_focal_mm_path_and_bad_input():
    p = focal_prior_mm(4.0, 250.0, "test")
    assert p.focal_px == 1000.0
    assert p.sigma_px == pytest.approx(1000 * focal_relative_sigma(focal_mm=4.0))
    with pytest.raises(ValueError):
        focal_relative_sigma()
    with pytest.raises(ValueError):
        focal_relative_sigma(focal_35mm=0.0)
