"""Several photos of one scene (issue 19): the solve and its JSON, for ``measure``.

The JSON of a multi-photo project is the one-photo JSON (``camera`` is photo 0's, the points
and measurements those of the whole adjustment) plus:

* ``"cameras"``: one entry per photo (photo 0 first), the keys of ``camera``, and
  ``"photo"`` (its number) and ``"image"`` (its file);
* per point, ``"photos"``: the photos it is marked in;
* ``"multiphoto"``: ``sigma0`` and ``dof`` of the adjustment, ``marks`` (every mark's
  residual in px, observed minus adjusted, with its standardised residuals ``w`` and
  redundancy numbers per coordinate and its test statistic ``T`` with its critical value
  ``T_critical``, 0 when the other observations cannot check the mark) and
  ``blunders`` (the marks left out by data snooping, :mod:`sv3dvision.core.bundle`).
"""

from __future__ import annotations

from typing import Any

from ..core.multiphoto import MultiPhotoSolution, solve_photos
from ..core.report_dict import finite
from ..model.photos import multiphoto_inputs
from ..model.project import Project
from .document import DocumentError


def solve_multiphoto(project: Project) -> MultiPhotoSolution | None:
    """The adjustment of every photo of ``project``; None for a one-photo project.
    Raises DocumentError when a photo's size is unknown (its image could not be read)."""
    if not project.photos:
        return None
    try:
        inputs = multiphoto_inputs(project)
    except ValueError as err:
        raise DocumentError(str(err)) from None
    return solve_photos(inputs)


def _mark(m: Any) -> dict[str, Any]:
    return {
        "photo": m.photo,
        "point": m.point,
        "residual_px": m.residual_px,
        "w": m.w,
        "redundancy": m.redundancy,
        "T": m.T,
        "T_critical": m.T_critical,
    }


def multiphoto_dict(project: Project, sol: MultiPhotoSolution) -> dict[str, Any]:
    """The JSON keys of a multi-photo solve (module doc); ``camera`` and the others null
    when the adjustment failed (its errors are in ``problems``)."""
    images = [project.image.path] + [ph.image.path for ph in project.photos]
    if sol.photos:
        out: dict[str, Any] = sol.photos[0].as_dict()
        cameras = []
        for k, s in enumerate(sol.photos):
            cam = s.as_dict()["camera"]
            cameras.append({"photo": k, "image": images[k], **(cam or {})})
        out["cameras"] = cameras
    else:
        out = {
            "ok": False,
            "camera": None,
            "horizon": None,
            "vanishing_points": {},
            "points": {},
            "measurements": [],
            "adjustment": None,
            "cameras": [],
        }
    for name, p in out["points"].items():
        p["photos"] = sol.marked_in.get(name, [])
    out["multiphoto"] = finite(  # type: ignore[no-untyped-call]
        {
            "photos": len(images),
            "shared_camera": project.shared_camera,
            "sigma0": sol.sigma0,
            "dof": sol.dof,
            "marks": [_mark(m) for m in sol.marks],
            "blunders": [_mark(m) for m in sol.blunders],
        }
    )
    out["ok"] = sol.ok
    out["problems"] = [p.as_dict() for p in sol.problems]
    return out
