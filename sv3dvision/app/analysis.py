"""The automatic analysis of one photo (``analyze``): vanishing lines and camera from the
photo alone, or from a project's photo with what the project knows of the camera.

:func:`analyze_photo` is one call per image whose inputs (a path, :class:`AnalyzeOptions`,
the project to write) and result (:class:`Analysis`) are plain picklable data, so a process
pool can run it; it never raises for a bad input: the reason is :attr:`Analysis.unusable`.
A shell that must check its outputs against the opened inputs first (the photo a project
names) calls its two halves, :func:`open_for_analysis` and :func:`analyze_document`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core import AXES
from ..core.auto import AutoParams, AutoResult, analyze_image
from ..core.problems import Problem
from ..core.report_dict import finite, horizon_edges_as_dict, k_sigmas, vp_as_dict
from ..core.scene import CameraPrior
from ..io.image import ImageError, ImageFile
from ..model.autolines import apply_auto_lines
from ..model.project import Project, camera_prior
from ..version import program_version
from . import audit
from .document import (
    Document,
    DocumentError,
    input_block,
    open_document,
    save_project_file,
    solve,
)

if TYPE_CHECKING:
    from ..core.solve import Solution


@dataclass(frozen=True)
class AnalyzeOptions:
    """What the user knows of the camera, and how to search (checked by the caller).

    focal_px : known focal length, pixels (wins over the project's).
    focal_mm, sensor_mm : known focal length and the sensor width along the image's longer
        side, both mm; given together, instead of ``focal_px``.
    principal_point : known (x, y), pixels (0-based, centre of the top-left pixel).
    exif_focal : use the focal length estimated from the photo's EXIF as a prior with σ.
    seed : random seed of the search.
    with_segments : put the assigned segments (distorted px) in the summary.
    """

    focal_px: float | None = None
    focal_mm: float | None = None
    sensor_mm: float | None = None
    principal_point: tuple[float, float] | None = None
    exif_focal: bool = False
    seed: int = 0
    with_segments: bool = False


@dataclass
class Analysis:
    """The outcome of :func:`analyze_photo` for one input.

    summary : the JSON summary (:func:`summary`), None when the input is unusable.
    ok : the analysis found a camera (False also when unusable).
    problems : the extraction's problems (errors and warnings).
    notes : warnings for the user, in order (the photo changed or missing; which axes kept
        the project's lines).
    unusable : why the input cannot be used (one line), or None.
    audit_problem : why the audit log could not be written, or None.
    """

    summary: dict[str, Any] | None = None
    ok: bool = False
    problems: list[Problem] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    unusable: str | None = None
    audit_problem: str | None = None


def _camera_dict(result: AutoResult) -> dict[str, Any] | None:
    """The keys of `measure`'s camera; the position is unknown here (no reference)."""
    cal, d = result.calibration, result.distortion
    if cal is None:
        return None
    sd = np.sqrt(np.clip(np.diag(cal.cov_intrinsics), 0.0, None))
    sa = np.sqrt(np.clip(np.diag(cal.cov_angles), 0.0, None))
    axis, tilt, swing = cal.angles_deg
    return {
        "focal_px": cal.f,
        "focal_px_sigma": sd[0],
        "principal_point": [cal.cx, cal.cy],
        "principal_point_sigma": [sd[1], sd[2]],
        "k1": result.k1,
        "k2": result.k2,
        **k_sigmas((d.sigma_k1, d.sigma_k2) if d.applied else None, result.k2),
        "R": cal.R,
        "axis_deg": axis,
        "tilt_deg": tilt,
        "swing_deg": swing,
        "axis_deg_sigma": sa[0],
        "tilt_deg_sigma": sa[1],
        "swing_deg_sigma": sa[2],
        "center": None,
        "center_sigma": None,
        "center_cov": None,
        "calibration_mode": cal.mode,
        "K": cal.K,
        "cov_intrinsics": cal.cov_intrinsics,
        # the heights of "horizon" (fitted to all horizontal VPs) with their covariance
        "horizon_edges_px": horizon_edges_as_dict(result.horizon_edges),
    }


def _segments_dict(result: AutoResult) -> list[dict[str, Any]]:
    segs = np.asarray(result.segments, float).reshape(-1, 4)
    mini = np.asarray(result.is_mini, bool)
    return [
        {"xy": seg, "axis": lab, "mini": bool(m)} for seg, lab, m in zip(segs, result.labels, mini)
    ]


def summary(
    result: AutoResult, image: ImageFile, filled: list[str], with_segments: bool = False
) -> dict[str, Any]:
    """The JSON summary of an analysis (finite numbers are enforced by the writer)."""
    d = result.distortion
    exif = image.exif
    estimate = exif.focal_px_estimate(image.width, image.height)
    out = {
        "ok": result.ok,
        "image_size": [image.width, image.height],
        "image": {
            "path": str(image.path),
            "sha256": image.sha256,
            "width": image.width,
            "height": image.height,
        },
        "exif": {
            "camera_model": exif.camera_model,
            "lens_model": exif.lens_model,
            "focal_length_mm": exif.focal_length_mm,
            "focal_length_35mm": exif.focal_length_35mm,
            "focal_px_estimate": None if estimate is None else estimate[0],
            "focal_px_estimate_source": None if estimate is None else estimate[1],
        },
        "camera": _camera_dict(result),
        "distortion": {
            "k1": d.k1,
            "k2": d.k2,
            "sigma_k1": d.sigma_k1,
            "sigma_k2": d.sigma_k2,
            "applied": d.applied,
            "reason": d.reason,
        },
        "vanishing_points": {a: vp_as_dict(vp) for a, vp in result.vps.items()},
        # an Atlanta world's other horizontal directions (core.atlanta), strongest first
        "extra_horizontal_vps": [e.as_dict() for e in result.extra_vps],
        # agreement of the camera's horizon and the fitted one (AutoResult.confidence)
        "frame_confidence": result.confidence,
        "horizon": result.horizon,
        "counts": result.counts,
        "axes_filled": filled,
        "timings_s": result.timings,
        "params": result.params,
        "problems": [p.as_dict() for p in result.problems],
        "program": f"sv3dvision {program_version()}",
    }
    if with_segments:
        out["segments"] = _segments_dict(result)
    json_ready: dict[str, Any] = finite(out)  # type: ignore[no-untyped-call]
    return json_ready


# problems of the solve that analyze reports beside the extraction's (the lens it assumed)
SOLVE_CODES = ("lens_estimated", "lens_unknown")


def _as_measure_solves_it(out: dict[str, Any], project: Project, image: ImageFile) -> None:
    """The camera and VPs of ``out`` (a :func:`summary`) as ``measure`` solves the project
    analyze writes (the one σ path: the same lines, lens and σ give the same numbers; the
    lens's σ is in every σ). ``horizon`` and ``camera.horizon_edges_px`` stay the
    extraction's, fitted to all horizontal VPs. When that solve finds no camera, ``out``
    keeps the extraction's and says so."""
    if out.get("camera") is None:
        return
    solution: Solution | None = None
    try:
        solution = solve(project, image)
    except DocumentError as err:
        why = str(err)
    else:
        why = "; ".join(p.message for p in solution.problems if p.severity == "error")
    if solution is None or solution.camera is None:
        out["problems"].append(
            Problem(
                "camera_not_resolved",
                f"the project's lines solved alone give no camera ({why}): the camera is "
                "the extraction's, without the lens's σ",
                "camera",
                "warning",
            ).as_dict()
        )
        return
    solved = solution.as_dict()
    camera = dict(solved["camera"])
    camera["horizon_edges_px"] = out["camera"]["horizon_edges_px"]
    out["camera"] = camera
    out["vanishing_points"] = solved["vanishing_points"]
    out["problems"] += [p for p in solved["problems"] if p["code"] in SOLVE_CODES]


def open_for_analysis(path: str | os.PathLike[str]) -> Document:
    """The photo or project file at ``path`` (:func:`~.document.open_document`), which must
    have a readable photo. Raises DocumentError: unusable, or a project whose photo cannot
    be read (the first load warning says why)."""
    doc = open_document(path)
    if doc.image is None:
        notes = [f"{w.where}: {w.message}" for w in doc.warnings]
        raise DocumentError(notes[0] if notes else f"{path}: the image cannot be read")
    return doc


def _set_known_focal(prior: CameraPrior, options: AnalyzeOptions, image: ImageFile) -> bool:
    """Put the focal length the options make known into ``prior`` (pixels); True when they
    make one known. An EXIF focal length is a prior with its σ (``prior.focal_sigma_px``,
    :mod:`sv3dvision.core.focal_prior`), a typed one exact."""
    if options.exif_focal:
        estimate = image.exif.focal_prior(image.width, image.height)
        if estimate is None:
            raise DocumentError(
                f"{image.path}: --exif-focal: the image's EXIF gives no focal length"
            )
        prior.focal_px, prior.focal_sigma_px = estimate.focal_px, estimate.sigma_px
    focal = options.focal_px
    if options.focal_mm is not None and options.sensor_mm is not None:
        # the sensor width is taken along the image's longer side (the usual datasheet value)
        focal = options.focal_mm / options.sensor_mm * max(image.width, image.height)
    if focal is not None:
        prior.focal_px, prior.focal_sigma_px = float(focal), None
    return focal is not None or options.exif_focal


def analyze_photo(
    path: str | os.PathLike[str], options: AnalyzeOptions, *, project_out: str | None = None
) -> Analysis:
    """:func:`open_for_analysis` then :func:`analyze_document`: one input, start to end, for
    a batch or a process pool. Never raises for a bad input (``Analysis.unusable``)."""
    try:
        doc = open_for_analysis(path)
    except DocumentError as err:
        return Analysis(unusable=str(err))
    return analyze_document(doc, options, project_out=project_out)


def analyze_document(
    document: Document, options: AnalyzeOptions, *, project_out: str | None = None
) -> Analysis:
    """Find the vanishing lines and camera of an opened document (:func:`open_for_analysis`;
    core.auto with ``options``), fill the axes its project leaves out (lines the user drew
    are kept), write the project with them to ``project_out`` when given (the caller has
    checked that path by the output rule), and record the computation in the audit log.

    Never raises for a bad input: the reason is ``Analysis.unusable``, with the notes
    gathered until then (the document's warnings first)."""
    analysis = Analysis(notes=[f"{w.where}: {w.message}" for w in document.warnings])
    try:
        _analyze(document, options, project_out, analysis)
    except DocumentError as err:
        analysis.summary, analysis.ok, analysis.unusable = None, False, str(err)
    return analysis


def _analyze(
    doc: Document, options: AnalyzeOptions, project_out: str | None, analysis: Analysis
) -> None:
    project, image = doc.project, doc.image
    if image is None:  # not opened by open_for_analysis
        raise DocumentError(f"{project.image.path}: the image cannot be read")
    prior = camera_prior(project)
    known_focal = _set_known_focal(prior, options, image)
    if options.principal_point is not None:
        prior.principal_point = options.principal_point
    try:
        gray = image.gray()
    except ImageError as err:
        raise DocumentError(str(err)) from None
    result = analyze_image(gray, prior, AutoParams(seed=options.seed))
    drawn = [a for a in AXES if a in project.vanishing_lines]
    filled = apply_auto_lines(project, result)
    if filled and drawn:
        analysis.notes.append(
            f"axes {', '.join(drawn)} keep the lines of the project; "
            f"{', '.join(filled)} are automatic"
        )
    if known_focal:
        project.camera.focal_px = prior.focal_px
        project.camera.focal_sigma_px = prior.focal_sigma_px
        project.camera.focal_source = "typed" if prior.focal_sigma_px is None else "exif"
    if options.principal_point is not None:
        project.camera.principal_point = options.principal_point
    out = summary(result, image, filled, with_segments=options.with_segments)
    _as_measure_solves_it(out, project, image)
    if doc.path is not None:  # a project: whether its photo is the one it was made with, as
        # measure says it (issue 12 D9): the load warnings in the problems, the input block
        out["problems"] = [w.as_dict() for w in doc.warnings] + out["problems"]
        out["input"] = input_block(project, image, doc.path)
    if project_out:
        save_project_file(project, project_out, option="--project")
    analysis.summary, analysis.ok, analysis.problems = out, result.ok, list(result.problems)
    analysis.audit_problem = audit.record_command(
        "analyze",
        project_file=doc.path,
        image=image,
        project=project,
        solution=out,
        automatic_axes=filled,
        seed=options.seed,
        outputs=[project_out] if project_out else [],
    )
