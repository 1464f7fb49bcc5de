"""The report's prose (no Qt): the method, this photo's assumptions and the horizon in
sentences, and the notes printed under the tables (:mod:`sv3dvision.app.report`).

Every sentence goes through :func:`sv3dvision.app.translate.translate` (context
``"report"``) with ``{placeholders}``; numbers through :mod:`sv3dvision.app.presentation`.
"""

from __future__ import annotations

from typing import Any

from ..core.solve import Solution
from ..model.project import Project
from . import report_tables as tables
from .findings import message_text
from .presentation import fixed
from .translate import QT_TRANSLATE_NOOP, translate


def _t(text: str) -> str:
    return translate("report", text)


# The texts this module translates at run time through _t(...), written out for
# pyside6-lupdate (tests/app/test_report.py checks that this list is complete).
_FOR_LUPDATE = (
    QT_TRANSLATE_NOOP(
        "report",
        "The scene's three edge directions X, Y (horizontal) and Z (vertical) "
        "are taken as mutually perpendicular (a Manhattan scene); the floor is "
        "the plane Z = 0.",
    ),
    QT_TRANSLATE_NOOP("report", "The principal point was given by the user and held fixed."),
    QT_TRANSLATE_NOOP("report", "the camera is not known"),
    QT_TRANSLATE_NOOP("report", "left"),
    QT_TRANSLATE_NOOP("report", "right"),
    QT_TRANSLATE_NOOP(
        "report",
        "Only two vanishing points were usable: the principal point is assumed "
        "at the centre of the image.",
    ),
    QT_TRANSLATE_NOOP(
        "report",
        "The principal point was estimated as the orthocentre of the "
        "vanishing-point triangle; the pixels are assumed square, without skew.",
    ),
    QT_TRANSLATE_NOOP(
        "report",
        "No lens distortion was entered: the lens is assumed free of distortion (k1 = k2 = 0).",
    ),
)


CROPS_NOTE = QT_TRANSLATE_NOOP(
    "report",
    "Each point of a measurement in a window of 96 × 96 pixels of the photograph, "
    "enlarged three times without smoothing: the thin cross is the exact position "
    "where the point was placed, the orange lines the measurement's segments.",
)

NO_WARNINGS = QT_TRANSLATE_NOOP(
    "report", "None: the photograph was verified and the solve reported no warnings or problems."
)
POINTS_NOTE = QT_TRANSLATE_NOOP(
    "report",
    "u, v: image position in pixels; X, Y, Z and their σ in metres (world frame, "
    "Z up, floor Z = 0).",
)
VP_NOTE = QT_TRANSLATE_NOOP(
    "report",
    "Position in undistorted pixels with the σ and correlation of its 2 × 2 covariance. "
    "Covariance of each homogeneous unit vector (3 × 3, rows):",
)
REPEATS_NOTE = QT_TRANSLATE_NOOP(
    "report",
    "Mean, standard deviation S, Student quantile t(n−1, 0.975) and the prediction "
    "half-width (1 + 1/n)^½ S t of the repeated takes; discrepancy = mean − "
    "reference value.",
)
ATTESTATION = QT_TRANSLATE_NOOP(
    "report",
    "I made the measurements in this report with the program, the photograph and the "
    "project file identified above, by the method and under the assumptions stated. "
    "The numbers can be reproduced with the command above.",
)

METHOD = QT_TRANSLATE_NOOP(
    "report",
    "Single-image photogrammetry. Three families of parallel scene edges give three vanishing "
    "points (weighted least squares on homogeneous lines, robust reweighting); the camera's "
    "focal length and principal point follow from the vanishing points (self-calibration), "
    "its orientation from their directions. The camera position and the scale come from the "
    "reference distance(s) by Gauss–Markov least squares. Each measured point is the "
    "intersection of its image ray with a known plane or line (floor, wall, vertical through "
    "a point). Lens distortion is modelled by OpenCV's radial k1, k2. The standard deviation "
    "σ of every result is propagated to first order from the uncertainties of the vanishing "
    "points, the clicked points (σ = {sigma_px} px) and the reference lengths; the 95 % "
    "interval is value ± 1.96 σ. Values are given with σ to two significant digits and "
    "rounded to the same decimal.",
)


def assumptions(project: Project, solution: Solution) -> list[str]:
    """This photo's assumptions, in sentences: directions, planes, lens, principal point."""
    out = [
        _t(
            "The scene's three edge directions X, Y (horizontal) and Z (vertical) are taken "
            "as mutually perpendicular (a Manhattan scene); the floor is the plane Z = 0."
        )
    ]
    kinds = sorted({p.on for p in project.points.values()})
    if kinds:
        names = "; ".join(_t(tables.KIND_TEXT.get(k, k)) for k in kinds)
        out.append(
            translate(
                "report",
                "The points are constrained as: {kinds}. Each constraint is an "
                "assumption about the scene (for example that a point lies on the floor).",
            ).format(kinds=names)
        )
    cam, known = solution.camera, project.camera
    if known.principal_point is not None:
        out.append(_t("The principal point was given by the user and held fixed."))
    elif cam is not None and cam.mode == "2vp":
        out.append(
            _t(
                "Only two vanishing points were usable: the principal point is assumed "
                "at the centre of the image."
            )
        )
    else:
        out.append(
            _t(
                "The principal point was estimated as the orthocentre of the "
                "vanishing-point triangle; the pixels are assumed square, without skew."
            )
        )
    if known.focal_px is not None:
        out.append(
            translate("report", "The focal length was given: {f} px.").format(
                f=fixed(known.focal_px, 1)
            )
        )
    if known.profile is not None:
        out.append(
            translate(
                "report",
                "The camera is the calibration in the camera profile {file} (SHA-256 {sha}): "
                "its focal length, principal point, k1 and k2 with their covariance, "
                "propagated into every result.",
            ).format(file=known.profile.path, sha=known.profile.sha256)
        )
    elif known.k_sigma:
        out.append(
            translate(
                "report",
                "The radial distortion was estimated from the lines: k1 = {k1}, k2 = {k2}.",
            ).format(k1=fixed(known.k1, 4), k2=fixed(known.k2, 4))
        )
    elif known.k1 or known.k2:
        out.append(
            translate(
                "report",
                "The radial distortion was given and taken as exact: k1 = {k1}, k2 = {k2}.",
            ).format(k1=fixed(known.k1, 4), k2=fixed(known.k2, 4))
        )
    elif cam is not None and cam.k_sigma:  # the solver measured it (model.lens)
        out.append(
            translate(
                "report",
                "No lens distortion was entered: it was measured on the photograph "
                "(k1 = {k1} ± {s1}, k2 = {k2} ± {s2}) and its uncertainty is propagated "
                "into every result.",
            ).format(
                k1=fixed(cam.k1, 4),
                s1=fixed(cam.k_sigma[0], 4),
                k2=fixed(cam.k2, 4),
                s2=fixed(cam.k_sigma[1], 4),
            )
        )
    else:
        out.append(
            _t(
                "No lens distortion was entered: the lens is assumed free of distortion "
                "(k1 = k2 = 0)."
            )
        )
    return out


HORIZON = QT_TRANSLATE_NOOP(
    "report",
    "The horizon is the line in the photograph at the height of the camera's eye: scene points "
    "on it are as high above the floor as the camera. Its position shows how the camera was "
    "tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from "
    "the top row of pixels of the photograph (row 0).",
)
HORIZON_CORRECTED = QT_TRANSLATE_NOOP(
    "report",
    "The horizon is the line in the photograph at the height of the camera's eye: scene points "
    "on it are as high above the floor as the camera. Its position shows how the camera was "
    "tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from "
    "the top row of pixels of the photograph (row 0) in the photograph corrected for lens "
    "distortion.",
)


def horizon_text(cam: Any) -> list[str]:
    """Sentences on the horizon's heights at the photo's edges, with σ and 95 % intervals,
    in plain words (:class:`~sv3dvision.core.horizon.HorizonEdges`)."""
    he = getattr(cam, "horizon_edges", None)
    corrected = bool(cam.k1 or cam.k2)
    out = [_t(HORIZON_CORRECTED if corrected else HORIZON)]
    if he is None or he.v is None:
        reason = (
            message_text(he.reason)
            if he is not None and he.reason
            else _t("the camera is not known")
        )
        out.append(
            translate(
                "report",
                "The horizon's height at the edges of the photograph cannot be given: {reason}.",
            ).format(reason=reason)
        )
        return out
    ci = he.ci95
    for k, side in enumerate((_t("left"), _t("right"))):
        u, v = he.u[k], he.v[k]
        if ci is None:
            out.append(
                translate(
                    "report",
                    "At the {side} edge (column {u}) the horizon is at a height of {v} px.",
                ).format(side=side, u=fixed(u, 0), v=fixed(v, 1))
            )
        else:
            out.append(
                translate(
                    "report",
                    "At the {side} edge (column {u}) the horizon is at a height "
                    "of {v} px, with a standard deviation of {s} px: with 95 % confidence "
                    "it lies between {lo} px and {hi} px.",
                ).format(
                    side=side,
                    u=fixed(u, 0),
                    v=fixed(v, 1),
                    s=fixed(he.sigma[k], 1),
                    lo=fixed(ci[k, 0], 1),
                    hi=fixed(ci[k, 1], 1),
                )
            )
    if he.position != "crosses the image":
        out.append(
            translate(
                "report",
                "The horizon lies {position}: it is outside the photograph and "
                "was found by extending the lines of the scene.",
            ).format(position=message_text(he.position))
        )
    if ci is None:
        out.append(
            translate("report", "No uncertainty can be given for these heights: {reason}.").format(
                reason=message_text(he.reason)
            )
        )
    return out
