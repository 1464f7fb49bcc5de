"""Several photos of one scene (issue 19): the photos of a project, each as a one-photo view.

Numbering: photo 0 is the project's top-level photo (``image``, ``camera``,
``vanishing_lines``, its marks are the points' ``xy``); photo ``k >= 1`` is
``project.photos[k - 1]``. A project without photos is a one-photo project, and every
function here treats it as the list of its one photo.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from .project import Photo, Project, scene_inputs
from .validate import Finding, _check_numbers, _check_scalars

if TYPE_CHECKING:  # the solver pulls in scipy.optimize: not needed to load a project
    from ..core.multiphoto import MultiPhotoInputs


def photo_count(project: Project) -> int:
    """How many photos the project holds (1 without ``photos``)."""
    return 1 + len(project.photos)


def marks_of(project: Project, k: int) -> dict[str, tuple[float, float]]:
    """Photo ``k``'s marks: point name -> (u, v) distorted pixels of that photo."""
    if k == 0:
        return {n: p.xy for n, p in project.points.items() if p.xy is not None}
    return dict(project.photos[k - 1].marks)


def photos_of_point(project: Project, name: str) -> list[int]:
    """The photos (numbers, see the module doc) in which point ``name`` is marked."""
    return [k for k in range(photo_count(project)) if name in marks_of(project, k)]


def photo_project(project: Project, k: int) -> Project:
    """Photo ``k`` as a one-photo project: its image, camera, lines and settings, the
    points with their constraints and this photo's marks (``xy`` None where unmarked), the
    references and measurements. No photos of its own. With ``shared_camera`` every photo
    takes the top-level camera's knowns. Photo 0's view is the project without its photos.
    """
    if k == 0:
        return replace(project, photos=[], shared_camera=False)
    ph: Photo = project.photos[k - 1]
    points = {n: replace(p, xy=ph.marks.get(n)) for n, p in project.points.items()}
    return replace(
        project,
        image=ph.image,
        camera=project.camera if project.shared_camera else ph.camera,
        point_sigma_px=ph.point_sigma_px,
        line_weighting=ph.line_weighting,
        line_sigma_px=ph.line_sigma_px,
        vanishing_lines=dict(ph.vanishing_lines),
        outlier_lines=list(ph.outlier_lines),
        extracted_axes=list(ph.extracted_axes),
        points=points,
        faces=[],
        photos=[],
        shared_camera=False,
    )


def check_photos(project: Project) -> list[Finding]:
    """What the schema cannot say about the photos: every mark names an existing point
    with finite pixels, a point without ``xy`` is marked in another photo (and only in a
    project with photos), a shared camera means photos of one size and no camera of their
    own, and each photo's own settings pass the one-photo checks."""
    out: list[Finding] = []
    marked: set[str] = set()
    for i, ph in enumerate(project.photos):
        field = f"photos[{i}]"
        view = Project(
            image=ph.image,
            camera=ph.camera,
            point_sigma_px=ph.point_sigma_px,
            line_weighting=ph.line_weighting,
            line_sigma_px=ph.line_sigma_px,
            vanishing_lines=ph.vanishing_lines,
        )
        one: list[Finding] = []
        _check_scalars(view, one)
        out += [Finding(f"{field}.{f.field}", f.message) for f in one]
        if "\x00" in str(ph.image.path):
            out.append(Finding(f"{field}.image.path", "contains a NUL character"))
        for name, xy in ph.marks.items():
            if name not in project.points:
                out.append(Finding(f"{field}.marks.{name}", f'no point named "{name}"'))
                continue
            _check_numbers(out, f"{field}.marks.{name}", xy, 2)
            marked.add(name)
        if project.shared_camera:
            if ph.camera != type(ph.camera)():
                out.append(
                    Finding(
                        f"{field}.camera",
                        "must be absent with shared_camera (the top-level camera took every photo)",
                    )
                )
            size, first = (ph.image.width, ph.image.height), project.image
            if (
                None not in size
                and None not in (first.width, first.height)
                and size
                != (
                    first.width,
                    first.height,
                )
            ):
                out.append(
                    Finding(
                        f"{field}.image",
                        f"is {size[0]}x{size[1]} pixels, photo 0 {first.width}x"
                        f"{first.height}: one camera with a shared calibration takes "
                        "photos of one size",
                    )
                )
    if project.shared_camera and not project.photos:
        out.append(Finding("shared_camera", "needs photos (one camera took which photos?)"))
    for name, p in project.points.items():
        if p.xy is None and name not in marked:
            where = "in no photo" if project.photos else "(xy is null)"
            out.append(
                Finding(
                    f"points.{name}.xy",
                    f"the point is marked {where}: give its position in photo 0 or a photo's marks",
                )
            )
    return out


def multiphoto_inputs(project: Project) -> MultiPhotoInputs:
    """The inputs of :func:`sv3dvision.core.multiphoto.solve_photos` for ``project``: each
    photo's :func:`~sv3dvision.model.project.scene_inputs` (its marks as the points' xy),
    every point's constraint, the references and measurements. Raises ValueError when a
    photo's size is unknown (its image was not read)."""
    from ..core.multiphoto import MultiPhotoInputs

    photos = []
    for k in range(photo_count(project)):
        try:
            photos.append(scene_inputs(photo_project(project, k)))
        except ValueError as err:
            raise ValueError(f"photo {k}: {err}") from None
    # every point's constraint (the xy is unused)
    unplaced = {n: replace(p, xy=(0.0, 0.0)) for n, p in project.points.items()}
    scene = scene_inputs(replace(project, points=unplaced))
    return MultiPhotoInputs(
        photos,
        scene.points,
        scene.references,
        scene.measurements,
        shared_camera=project.shared_camera,
    )
