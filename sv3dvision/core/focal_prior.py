"""The σ of a focal length taken from EXIF or a datasheet: a prior, not a fact.

An EXIF focal length is a designation, not a measurement of the camera that took the photo.
Its relative error is budgeted from four independent sources (each a uniform distribution of
the stated width, σ = width / √12), combined in quadrature:

* **Rounding.** ``FocalLengthIn35mmFilm`` is a whole number of millimetres (1 mm steps);
  ``FocalLength`` is usually written to 0.1 mm. σ = step / √12 / f.
* **Designation.** The focal length a maker engraves or writes is the design's nominal
  value; the lens in hand differs from it. We take ±5 % as the bound (an assumption, the
  order of the tolerances makers and standards allow for marked focal lengths): σ 2.9 %.
* **The 35 mm equivalence** (only for ``FocalLengthIn35mmFilm``): it is meant on the
  diagonal, but makers convert with the width or the diagonal; for a 4:3 sensor against the
  3:2 frame the two differ by 4 %: ±2 %, σ 1.2 %.
* **Sensor width** (only when f_mm is turned into pixels with a typed sensor width): a
  sensor "type" (1/2.3", APS-C) covers active widths that differ by up to ±2.5 % between
  models: σ 1.4 %. The focal-plane resolution tags, when present, are the maker's own and
  get the same σ.
* **Focus.** Focused at a distance d the image distance is f d / (d - f), up to +1 % for the
  short lenses of phones and compacts at 0.5-1 m: σ 0.3 %.

Checked against the one calibrated camera with EXIF in the data we have (York Urban
Database, Panasonic DMC-LC80: ``FocalLengthIn35mmFilm`` 35 mm gives 647.1 px at 640 x 480,
the laboratory calibration 674.9 px, -4.1 %): the budget gives σ 3.2 %, so that error is at
1.3 σ, inside its 95 % interval. One camera cannot show that the budget is not too wide;
a calibration (``sv3dvision calibrate``) replaces it whenever the camera is available.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SQRT12 = math.sqrt(12.0)
DESIGNATION_BOUND = 0.05  # ± relative
EQUIVALENCE_BOUND = 0.02  # ± relative, 35 mm equivalent only
SENSOR_WIDTH_BOUND = 0.025  # ± relative, typed sensor width or focal-plane tags
FOCUS_WIDTH = 0.01  # 0 .. +1 % (a width, not a ± bound)
STEP_35MM = 1.0  # mm
STEP_FOCAL_MM = 0.1  # mm


@dataclass(frozen=True)
class FocalPrior:
    """A focal length in pixels with its σ (pixels) and where it came from (words)."""

    focal_px: float
    sigma_px: float
    source: str

    @property
    def relative_sigma(self) -> float:
        return self.sigma_px / self.focal_px


def focal_relative_sigma(
    *, focal_35mm: float | None = None, focal_mm: float | None = None
) -> float:
    """Relative σ of a focal length from the 35 mm equivalent ``focal_35mm`` (mm), or from
    ``focal_mm`` with a sensor width (typed, or EXIF focal-plane tags); see the module text.

    >>> round(focal_relative_sigma(focal_35mm=35.0), 4)
    0.0323
    """
    parts = [2 * DESIGNATION_BOUND / SQRT12, FOCUS_WIDTH / SQRT12]
    if focal_35mm is not None:
        if not focal_35mm > 0:
            raise ValueError("focal_35mm must be positive")
        parts += [STEP_35MM / SQRT12 / focal_35mm, 2 * EQUIVALENCE_BOUND / SQRT12]
    elif focal_mm is not None:
        if not focal_mm > 0:
            raise ValueError("focal_mm must be positive")
        parts += [STEP_FOCAL_MM / SQRT12 / focal_mm, 2 * SENSOR_WIDTH_BOUND / SQRT12]
    else:
        raise ValueError("give focal_35mm or focal_mm")
    return math.sqrt(sum(p * p for p in parts))


def focal_prior_35mm(focal_35mm: float, width: int, height: int) -> FocalPrior:
    """The prior from a 35 mm-equivalent focal length (on the diagonal, 43.27 mm)."""
    f = focal_35mm / math.hypot(36.0, 24.0) * math.hypot(width, height)
    return FocalPrior(
        f,
        f * focal_relative_sigma(focal_35mm=focal_35mm),
        f"EXIF 35 mm-equivalent focal length {focal_35mm:g} mm",
    )


def focal_prior_mm(focal_mm: float, px_per_mm: float, source: str) -> FocalPrior:
    """The prior from a focal length in mm and a sensor resolution (px/mm)."""
    f = focal_mm * px_per_mm
    return FocalPrior(f, f * focal_relative_sigma(focal_mm=focal_mm), source)
