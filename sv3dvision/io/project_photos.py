"""The ``photos`` of a project file (schema version 3, issue 19): read, write, check.

Each entry of ``photos`` holds what a one-photo project holds for its photo (``image`` with
its SHA-256, ``camera``, ``vanishing_lines``, the line settings) and its ``marks``; the
top-level photo is photo 0 (see :mod:`sv3dvision.model.photos`). A file without ``photos``
is read and written exactly as before. The photos' images are read to check their SHA-256,
never written.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..core.problems import Problem
from ..model.project import (
    DEFAULT_LINE_SIGMA_PX,
    DEFAULT_POINT_SIGMA_PX,
    Photo,
    Project,
    as_segment,
)


def photos_from_document(doc: dict[str, Any], base_dir: Path) -> list[Photo]:
    """The ``photos`` of a schema-checked document (empty when absent)."""
    from .project import camera_from_document, image_from_document

    out = []
    for ph in doc.get("photos", []):
        out.append(
            Photo(
                image=image_from_document(ph["image"], base_dir),
                camera=camera_from_document(ph.get("camera", {}), base_dir),
                point_sigma_px=float(ph.get("point_sigma_px", DEFAULT_POINT_SIGMA_PX)),
                line_weighting=ph.get("line_weighting", "uniform"),
                line_sigma_px=float(ph.get("line_sigma_px", DEFAULT_LINE_SIGMA_PX)),
                vanishing_lines={
                    axis: [as_segment(seg) for seg in segs]
                    for axis, segs in ph.get("vanishing_lines", {}).items()
                },
                outlier_lines=[as_segment(seg) for seg in ph.get("outlier_lines", [])],
                extracted_axes=list(ph.get("extracted_axes", [])),
                marks={
                    name: (float(xy[0]), float(xy[1])) for name, xy in ph.get("marks", {}).items()
                },
            )
        )
    return out


def photos_document(project: Project, project_path: Path) -> list[dict[str, Any]]:
    """The ``photos`` list of ``project`` saved at ``project_path``; optional keys only
    when set, and no camera block with ``shared_camera`` (the top-level camera is used)."""
    from .project import camera_document, image_document

    out = []
    for ph in project.photos:
        doc: dict[str, Any] = {"image": image_document(ph.image, project_path)}
        if not project.shared_camera:
            doc["camera"] = camera_document(ph.camera, project_path)
        doc["point_sigma_px"] = ph.point_sigma_px
        doc["line_weighting"] = ph.line_weighting
        doc["line_sigma_px"] = ph.line_sigma_px
        doc["vanishing_lines"] = {
            axis: [list(seg) for seg in segs] for axis, segs in ph.vanishing_lines.items()
        }
        if ph.extracted_axes:
            doc["extracted_axes"] = list(ph.extracted_axes)
        if ph.outlier_lines:
            doc["outlier_lines"] = [list(seg) for seg in ph.outlier_lines]
        doc["marks"] = {name: list(xy) for name, xy in ph.marks.items()}
        out.append(doc)
    return out


def photo_camera_errors(
    doc: dict[str, Any], camera_errors: Callable[[dict[str, Any]], list[str]]
) -> list[str]:
    """The one-photo camera checks (a profile excludes typed values, its size is the
    photo's) applied to every photo, the field names prefixed with ``photos[i].``."""
    out = []
    for i, ph in enumerate(doc.get("photos", [])):
        out += [f"photos[{i}].{e}" for e in camera_errors(ph)]
    return out


def check_photo_images(project: Project) -> list[Problem]:
    """Every photo's image read and compared with what the project recorded, and its camera
    profile checked, as :func:`sv3dvision.io.project.check_image` and ``check_profile`` do
    for photo 0 (an unrecorded size is filled in); the warnings name the photo
    (``photos[1].image.sha256``)."""
    from .project import check_image, check_profile

    out: list[Problem] = []
    for i, ph in enumerate(project.photos):
        view = Project(image=ph.image, camera=ph.camera)
        _, warnings = check_image(view)
        warnings += check_profile(view)
        for w in warnings:
            out.append(
                replace(
                    w,
                    message=f"photo {i + 1} ({Path(ph.image.path).name}): {w.message}",
                    where=f"photos[{i}].{w.where}" if w.where else f"photos[{i}]",
                )
            )
    return out
