"""``analyze A.jpg B.jpg --project P.json --together`` (issue 19): one project holding every
photo of a scene, each with its automatic vanishing lines and calibration; the first photo
is photo 0 (the top level), the others its ``photos``, without marks yet (the user marks
the points in each photo). Prints the photos' summaries as ``{"photos": [...]}``."""

from __future__ import annotations

from pathlib import Path

from ..app.analysis import AnalyzeOptions, analyze_document, open_for_analysis
from ..app.document import DocumentError, save_project_file
from ..model.project import Photo
from .common import EXIT_OK, EXIT_SOLVE, CommandError, refuse_overwrite, say_problems, write_json

NAME = "analyze"


def run_together(
    paths: list[Path],
    options: AnalyzeOptions,
    project_out: str | None,
    json_out: str | None,
    force: bool,
) -> int:
    """Analyse every photo of ``paths`` and write them as one project to ``project_out``."""
    if project_out is None:
        raise CommandError("--together writes one project of all the photos: give --project OUT")
    if len(paths) < 2:
        raise CommandError("--together takes two photos or more of one scene")
    try:
        docs = [open_for_analysis(p) for p in paths]
    except DocumentError as err:
        raise CommandError(str(err)) from None
    if any(d.path is not None for d in docs):
        raise CommandError("--together takes photos, not project files")
    for doc in docs:
        image = doc.image.path if doc.image is not None else None
        refuse_overwrite(project_out, "--project", force, keep_projects=False, image=image)
        refuse_overwrite(json_out, "--json", force, image=image)
    analyses = [analyze_document(doc, options) for doc in docs]
    for a in analyses:
        if a.unusable is not None:
            raise CommandError(a.unusable)
    first = docs[0].project
    for doc in docs[1:]:
        p = doc.project
        first.photos.append(
            Photo(
                image=p.image,
                camera=p.camera,
                point_sigma_px=p.point_sigma_px,
                line_weighting=p.line_weighting,
                line_sigma_px=p.line_sigma_px,
                vanishing_lines=p.vanishing_lines,
                outlier_lines=p.outlier_lines,
                extracted_axes=p.extracted_axes,
            )
        )
    try:
        save_project_file(first, project_out, option="--project")
    except DocumentError as err:
        raise CommandError(str(err)) from None
    write_json({"photos": [a.summary for a in analyses]}, json_out)
    failed = [str(path) for path, a in zip(paths, analyses) if not a.ok]
    for a in analyses:
        say_problems(NAME, [p for p in a.problems if p.severity == "warning"])
    if failed:
        say_problems(NAME, [next(p for a in analyses for p in a.problems if p.severity == "error")])
        return EXIT_SOLVE
    return EXIT_OK
