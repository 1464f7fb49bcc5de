"""The one list of warnings and problems a solve leaves for the user, built once and shown
the same way by the report, the GUI and ``measure``.

Order: the evidence-integrity findings first (the photo missing, unreadable, or not the file
the project was made with: nothing else can be relied on until that is settled), then the
other errors, then the other warnings, each group in the order found. Duplicates (same code,
place and message) are dropped.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import cache

from ..core.problems import Problem
from .translate import QT_TRANSLATE_NOOP, decimal_text, translate

# the image is not the one recorded, or cannot be checked against it
INTEGRITY_CODES = (
    "image_sha256_mismatch",
    "image_missing",
    "image_unreadable",
    "image_sha256_missing",
    "image_size_mismatch",
)


IMAGE_UNREADABLE = QT_TRANSLATE_NOOP(
    "Problems",
    "{file}: the image file cannot be read, so the measurements cannot be checked against "
    "the photo",
)
SHA256_MISSING = QT_TRANSLATE_NOOP(
    "Problems",
    "no SHA-256 is recorded for the image, so it cannot be verified (the file's SHA-256 "
    "is {found})",
)
SHA256_MISMATCH = QT_TRANSLATE_NOOP(
    "Problems",
    "the image file is not the one the project was made with: SHA-256 {found} found, "
    "{recorded} recorded",
)


def integrity_problem(file_name: str, recorded: str | None, found: str | None) -> Problem | None:
    """The integrity finding from the two hashes alone (for callers that have no load
    warnings, e.g. a report of the GUI's state), or None when they agree."""
    # the message in English (JSON, the audit log); shown translated by problem_text()
    if found is None:
        text = IMAGE_UNREADABLE.format(file=file_name)
        return Problem("image_unreadable", text, "image.path", "warning")
    if recorded is None:
        text = SHA256_MISSING.format(found=found)
        return Problem("image_sha256_missing", text, "image.sha256", "warning")
    if recorded != found:
        text = SHA256_MISMATCH.format(found=found, recorded=recorded)
        return Problem("image_sha256_mismatch", text, "image.sha256", "warning")
    return None


def is_integrity(p: Problem) -> bool:
    return p.code in INTEGRITY_CODES


def warning_list(*groups: Iterable[Problem], integrity: Problem | None = None) -> list[Problem]:
    """The findings of ``groups`` (load warnings, automatic-line problems, the solve's
    problems, ...) in the one order: integrity first, then errors, then warnings.
    ``integrity`` is added when no group already reports the image's integrity."""
    items: list[Problem] = []
    seen: set[tuple[str, str | None, str]] = set()
    for p in [p for g in groups for p in g]:
        key = (p.code, p.where, p.message)
        if key not in seen:
            seen.add(key)
            items.append(p)
    if integrity is not None and not any(is_integrity(p) for p in items):
        items.insert(0, integrity)
    first = [p for p in items if is_integrity(p)]
    errors = [p for p in items if not is_integrity(p) and p.severity == "error"]
    rest = [p for p in items if not is_integrity(p) and p.severity != "error"]
    return first + errors + rest


def integrity_failures(items: Iterable[Problem]) -> list[Problem]:
    """The integrity findings of a warning list (empty: the photo is verified)."""
    return [p for p in items if is_integrity(p)]


# --- the messages in the user's language ------------------------------------------------------
# A problem's message is English data (JSON, the audit log, the project's tools); it is
# translated where it is shown. The messages are sentences with values in them, made in the
# core from the templates below: a message is matched against each template, the values are
# taken out of it and put into the translated template. A message that matches none is shown
# as it is (English): translate it by adding its template here.
MESSAGES = (
    IMAGE_UNREADABLE,
    SHA256_MISSING,
    SHA256_MISMATCH,
    # the core's and the io layer's messages (values in braces), and the horizon's positions
    QT_TRANSLATE_NOOP(
        "Problems",
        "the project's lines solved alone give no camera ({why}): the camera is the "
        "extraction's, without the lens's σ",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the image could not be read",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the photos and their marks do not fix every unknown (add shared points, a reference "
        "or a floor point)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "k1 = {k1} ± {sk1} ({told}), {k2}, from {n_segments} segments of the photo along the "
        "drawn lines and the drawn lines",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "a photo was solved without a scale",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no photo can be scaled alone: a reference needs both its points marked in one photo "
        "(with the points they are constructed from)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{value}" cannot be built from any photo (its constraint chain is not marked '
        "in the photos that mark it)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'the mark of point "{point}" in photo {photo} disagrees with the other observations '
        "(test statistic {T} > {T_critical}, the 0.1 % level; residual {value} px); it is "
        "left out: check it",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "photo {k}: its vanishing lines give no camera (two directions with two lines or more"
        " are needed)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "photo {k} marks fewer than two points the other photos place; it cannot be placed in"
        " the scene",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "{value} of its marks are of points placed by the other photos; two or more are "
        "needed to place a photo in the scene",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no turn about the vertical puts the shared points in front",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "{why}: k1 = 0 ± {sigma}, the prior of an unknown lens",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "lens distortion not known: {reason}; propagated into every sigma; give k1, k2 (with "
        "camera.k_sigma) or a camera profile from 'sv3dvision calibrate'",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the {n} references disagree more than the stated σ of the clicks allows (σ0 = {s0}, "
        "each reference predicted from the others): every point is taken with σ {sigma} px "
        "instead of {point_sigma_px} px",
    ),
    QT_TRANSLATE_NOOP("Problems", "{err}; the measurements cannot be checked against the photo"),
    QT_TRANSLATE_NOOP("Problems", "{path}: image file not found"),
    QT_TRANSLATE_NOOP("Problems", "{path}: is a folder, not an image file"),
    QT_TRANSLATE_NOOP("Problems", "{path}: the file is empty"),
    QT_TRANSLATE_NOOP("Problems", "{path}: the image has no pixels"),
    QT_TRANSLATE_NOOP("Problems", "{path}: not an image file (or a format that cannot be read)"),
    QT_TRANSLATE_NOOP(
        "Problems",
        "{path}: the image data cannot be decoded: the file is truncated or corrupt, or its "
        "pixel format is not supported (e.g. floating-point TIFF)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "a line has zero length (both endpoints at the same place)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "a reference distance joins two coincident points",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "a vanishing point needs at least 2 lines, got {value}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "all lines of this direction lie on one image line; the vanishing point is undetermined",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "an angle needs two segments of non-zero length",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "an angle takes 3 points (vertex in the middle) or 4 (two segments)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "an area needs at least 3 points",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "at least two vanishing directions with two or more lines each are needed to calibrate "
        "the camera",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "automatic lines: {message}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'control point "{pid}" has no known xyz',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "direction {a} has only one line; a vanishing point needs two",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "estimated from the straightness of the longest edges alone",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "every horizontal vanishing point is at infinity along the horizon: its height is not "
        "fixed",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{id}" has no points',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{id}": point "{pid}" has no 3-D position',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{name}" is not entirely in front of the camera',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{name}" needs at least 3 vertices',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{name}": its vertices are collinear',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face "{name}": its vertices are not on one plane (a vertex is {value} mm off the '
        "best plane)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'face skipped: the recorded face "{fid}" is no longer proposed by the solution (its '
        "points moved or were removed)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "face skipped: {err}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "fewer than two directions are supported by at least 2 segments of {support_length_px} "
        "px or more; the lines found do not fix a camera",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "fewer than two directions were found; the camera cannot be calibrated",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "k1 = {k1} (sigma {sigma_k1}) left at 0: the lines agree less with a Manhattan frame "
        "once corrected (score {score} -> {score2})",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "k1 = {k1} (sigma {sk1}) from the straightness of the longest edges is not significant "
        "or implausible ({value} % at the image corner); left at 0",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "k1 = {k1} (sigma {sk1}) is not significant or implausible ({value} % at the image "
        "corner); left at 0",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "k1 = {k1} ± {sk1} ({told}) from {n_segments} segments of the photo along the drawn "
        "lines; k2 = 0",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'measurement "{id}" ({kind}) has {value} points',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no covariance is known",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no lines for {value} and the image cannot be read to extract them",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no lines found automatically for {value}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no lines found for direction {ax}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no reference distance (or two control points): position and scale are unknown",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no reference distance: the camera position, the points and all lengths, heights and "
        "areas are unknown (angles are still measured)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "no three orthogonal directions could be formed from the segments",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "only {value} straight segments longer than {min_length_px} px were found; at least 6 "
        "are needed",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "only {value} straight segments were found; at least 6 are needed",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{bad}" is (almost) at the horizon of its plane or parallel to it: its '
        "position is undetermined and it is left out",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{pid}" refers to an unknown point "{q}"',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{pid}" would lie behind the camera',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{pid}" would lie behind the camera on its plane (for a floor point: it is '
        "above the horizon)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{pid}": the two points of its wall are on one vertical line',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'point "{pid}": unknown constraint "{on}"',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "reference {value} has a length of {length} m; it must be positive",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the analysis broke down numerically ({name}: {e})",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the camera profile {path} is not found; the values recorded in the project are used",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the camera profile {path} is not the one the project was made with (SHA-256 {found} "
        "found, {sha256} recorded); the values recorded in the project are used",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the camera's horizon (from its focal length, which assumes X and Y are orthogonal) and"
        " the line through the horizontal vanishing points given the vertical disagree by "
        "{value} px at the photo's edges (confidence {confidence}): the streets or walls taken "
        "as X and Y may not be at right angles, or a direction is wrong; the focal length and "
        "the camera angles rest on that assumption, and the horizon's interval has been widened"
        " to cover the disagreement",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the extraction was cancelled",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the horizon is (nearly) vertical in the photo or at infinity (the camera is rolled by "
        "about 90 degrees or looks straight up or down): it does not cross the left and right "
        "edges at a defined height",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the horizontal vanishing points do not lie on one horizon within their σ (confidence "
        "{p_fit}; the furthest, {name}, is {value} σ off): some lines taken as horizontal are "
        "not (a sloping road or roof, a wrong direction); the horizon's interval has been "
        "widened to cover the scatter",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the image is (nearly) uniform: there are no edges to find",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the image is {W}x{H} px; at least {MIN_IMAGE_SIDE} px a side is needed",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the image is {width}x{height} pixels but the project recorded {width2}x{height2}; the "
        "recorded size is used",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the image size must be positive",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the lines do not fix a vanishing point",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the lines do not fix a vanishing point (singular normal equations)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the lines lost a vanishing point",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the lines of direction {a} disagree by {rms_px} px RMS around their vanishing point; "
        "check for lines of another direction",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the lines of {ax} alone put its vanishing point {dev} deg away from the direction "
        "orthogonal to the other two; the latter is used, with its σ widened",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the orientation needs at least two vanishing points",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the point constraints form a cycle: {cyc}",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the propagated covariance is not finite",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'the ray of point "{pid}" is parallel to its plane',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        'the ray of point "{pid}" is vertical: no height can be read',
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the references and control points do not fix the camera position",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the segments do not show two or more orthogonal directions",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "the straightness of the longest edges suggested k1 = {k1} (sigma {sigma_k1}), but the "
        "lines of the frame found after that correction do not confirm it; left at 0",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "too little evidence: {value} long segments with edge points (need {PLUMB_MIN_LINES})",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "too little evidence: {value} segments with edge points in {value2} direction(s) (need "
        "{min_lines} in 2)",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "within its uncertainty the horizon could be vertical in the photo or at infinity (σ of"
        " the cosine between the image's vertical and the scene's is {value} % of its value): a"
        " first-order σ of its heights would mislead",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "{n_out} line(s) of direction {a} were rejected as outliers",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "above the image",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "below the image",
    ),
    QT_TRANSLATE_NOOP(
        "Problems",
        "crosses the image",
    ),
)


_NUMBER = re.compile(r"[-+]?\d+\.\d+")


@cache
def _pattern(template: str) -> re.Pattern[str]:
    parts = re.split(r"(\{\w+\})", template)
    rx = "".join(
        f"(?P<{p[1:-1]}>.+?)" if re.fullmatch(r"\{\w+\}", p) else re.escape(p) for p in parts
    )
    return re.compile(rx + r"\Z", re.S)


def message_text(message: str) -> str:
    """An English message of the core or the io layer in the user's language (see
    :data:`MESSAGES`); unchanged when no template matches or no translator is set."""
    for template in MESSAGES:
        m = _pattern(template).match(message)
        if m is not None:
            # a number in the user's form; a value that is itself a message (an image error
            # inside a load warning) translated too
            values = {
                k: decimal_text(v) if _NUMBER.fullmatch(v) else message_text(v)
                for k, v in m.groupdict().items()
            }
            try:
                return translate("Problems", template).format(**values)
            except (KeyError, IndexError, ValueError):
                return message
    return translate("Problems", message)


def problem_text(p: Problem) -> str:
    """The message of ``p`` as shown to the user (translated; the code stays)."""
    return message_text(p.message)
