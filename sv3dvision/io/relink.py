"""Locating a moved photo: check a file the user points to against the project's record.

When a project loads with ``image_missing`` (the photo is not where the project says), the
GUI asks the user to locate it. The file chosen is read (sv3dvision.io.image) and compared
with what the project recorded:

- ``match``: same SHA-256 (the same bytes: the photo was only moved or renamed);
- ``unverified``: the project recorded no SHA-256, so the file cannot be checked;
- ``different``: another SHA-256: not the photo the project was made with (a re-export, a
  crop, another photo). The user is warned loudly and must confirm explicitly; the pixel
  positions in the project may not fit it;
- ``size_differs``: other bytes *and* another size: the positions cannot fit; refused.

Re-linking is one undoable edit (:func:`relink_edit`) that changes only the image path (and
the SHA-256/size when the user accepted a different file), so it is saved with the project
and listed in Undo like any other change. Nothing is ever re-linked implicitly.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from pathlib import Path

from ..model.commands import Edit
from ..model.project import ImageRef, Project
from .image import ImageError, ImageFile, read_image


@dataclass
class Candidate:
    """A file checked as the project's photo.

    verdict : "match", "unverified", "different" or "size_differs" (see the module).
    message : one line for the user, naming both SHA-256 when they differ.
    """

    path: Path
    image: ImageFile
    verdict: str
    message: str

    @property
    def acceptable_without_asking(self) -> bool:
        return self.verdict == "match"

    @property
    def refused(self) -> bool:
        return self.verdict == "size_differs"


def check_candidate(project: Project, path: str | os.PathLike[str]) -> Candidate:
    """Read ``path`` and compare it with ``project.image``. Raises ImageError when the file
    is not a usable image."""
    path = Path(os.path.abspath(path))
    image = read_image(path)
    ref = project.image
    same_size = (ref.width, ref.height) in ((None, None), (image.width, image.height))
    if ref.sha256 is not None and image.sha256 == ref.sha256:
        return Candidate(
            path,
            image,
            "match",
            f"{path.name} is the project's photo (SHA-256 {image.sha256} as recorded)",
        )
    if not same_size:
        return Candidate(
            path,
            image,
            "size_differs",
            f"{path.name} is {image.width}x{image.height} pixels but the project's photo "
            f"was {ref.width}x{ref.height}: the positions in the project cannot fit it",
        )
    if ref.sha256 is None:
        return Candidate(
            path,
            image,
            "unverified",
            f"the project recorded no SHA-256, so {path.name} cannot be checked "
            f"(its SHA-256 is {image.sha256})",
        )
    return Candidate(
        path,
        image,
        "different",
        f"{path.name} is NOT the photo the project was made with: its SHA-256 is "
        f"{image.sha256}, the project recorded {ref.sha256}",
    )


def suggest_locations(project: Project, project_path: str | os.PathLike[str] | None) -> list[Path]:
    """Files that may be the moved photo, to offer first: a file of the photo's name beside
    the project file or in its folder's subfolders (one level), existing ones only."""
    if project_path is None:
        return []
    name = Path(project.image.path).name
    folder = Path(os.path.abspath(project_path)).parent
    found = [folder / name] + sorted(p / name for p in folder.iterdir() if p.is_dir())
    return [p for p in found if p.is_file()]


def relink_edit(candidate: Candidate) -> Edit:
    """The undoable edit that points the project at ``candidate``. For a "different" file
    (accepted by the user) the new SHA-256 and size are recorded too, so the project no
    longer claims the old photo's hash; refused candidates raise ValueError."""
    if candidate.refused:
        raise ValueError(candidate.message)
    image = candidate.image

    def relink(project: Project) -> None:
        if candidate.verdict == "match":
            project.image = replace(project.image, path=str(candidate.path))
        else:
            project.image = ImageRef(
                path=str(candidate.path),
                sha256=image.sha256,
                width=image.width,
                height=image.height,
            )

    return Edit(f"Locate the photo ({candidate.path.name})", relink)


__all__ = ["Candidate", "ImageError", "check_candidate", "relink_edit", "suggest_locations"]
