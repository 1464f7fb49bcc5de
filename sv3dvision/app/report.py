"""The court report's content, assembled once for ``sv3dvision report`` and the GUI (no Qt).

:func:`build_report` returns a :class:`ReportContent`: HTML in the subset Qt's QTextDocument
renders, the figures as PNG bytes, the PDF metadata and the page-footer text.
:mod:`sv3dvision.ui.report_pdf` lays it out on A4 pages with Qt.

Order (what a reader must see first comes first): title; a boxed warning on page 1 when the
photo's integrity check failed; case and evidence fields; every warning and problem, the
integrity findings first (:mod:`sv3dvision.app.findings`); the measurements; the photo with
what was used; a zoomed crop per measurement; references, 3-D points, camera, horizon,
vanishing points, repeated-measurement statistics; the method and this photo's assumptions;
the reproducibility block; the attestation with a signature line; an appendix figure and
residual table per vanishing direction.

Every user-visible string goes through :func:`sv3dvision.app.translate.translate` (context
``"report"``), sentences with ``{placeholders}``; numbers through
:mod:`sv3dvision.app.presentation`.
"""

from __future__ import annotations

import datetime as _dt
import shlex
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..core.problems import Problem
from ..core.solve import Solution, solve_scene
from ..model.project import Project, scene_inputs
from ..version import program_version
from . import report_figures as figures
from . import report_tables as tables
from .findings import integrity_failures, integrity_problem, problem_text, warning_list
from .presentation import UnitIntroducer, fixed, with_sigma
from .reference_checks import reference_problems
from .report_html import NEW_PAGE
from .report_html import escape as _e
from .report_html import figure as _figure
from .report_html import integrity_box as _integrity_box
from .report_html import legend as _legend
from .report_html import para as _para
from .report_html import problem_item as _problem_html
from .report_html import section as _section
from .report_html import table as _table
from .report_text import (
    ATTESTATION,
    CROPS_NOTE,
    METHOD,
    NO_WARNINGS,
    POINTS_NOTE,
    REPEATS_NOTE,
    VP_NOTE,
    assumptions,
    horizon_text,
)
from .translate import QT_TRANSLATE_NOOP, long_date, translate

if TYPE_CHECKING:
    from ..io.project import LoadedProject
    from .document import Document

FIGURE_NAME = "overview.png"
DEFAULT_FIGURE_WIDTH_PX = 680
PAGE_BUDGET_PX = 900  # of the ~980 layout pixels of an A4 page's text area, kept for figures


def _t(text: str) -> str:
    return translate("report", text)


@dataclass
class CaseInfo:
    """Free-text case fields printed at the top of the report and in the attestation."""

    case_id: str = ""
    title: str = ""
    examiner: str = ""
    organisation: str = ""


@dataclass
class ImageInfo:
    """The evidence image as found when the report was made."""

    file_name: str
    width: int
    height: int
    sha256_recorded: str | None
    sha256_found: str | None

    @property
    def verified(self) -> bool:
        return self.sha256_found is not None and self.sha256_found == self.sha256_recorded


@dataclass
class Reproduction:
    """What a second examiner needs to reproduce the numbers: the project file as reported
    (name and SHA-256), the command, and the audit-log entry of this report."""

    project_file: str = ""
    project_sha256: str | None = None
    no_auto: bool = False
    automatic_axes: tuple[str, ...] = ()
    audit_entry_id: str | None = None

    @property
    def command(self) -> str:
        args = ["sv3dvision", "measure", self.project_file or "PROJECT"]
        if self.no_auto:
            args.append("--no-auto")
        return shlex.join(args)


@dataclass
class ReportContent:
    """``html`` refers to the images in ``images`` ({name: PNG bytes}) by name.
    ``page_text`` is the footer with ``{n}`` and ``{total}`` to fill per page."""

    html: str
    images: dict[str, bytes] = field(default_factory=dict)
    title: str = ""
    author: str = ""
    subject: str = ""
    creator: str = ""
    page_text: str = QT_TRANSLATE_NOOP("report", "page {n} of {total}")  # English by default


# The texts this module translates at run time through _t(...),
# written out for pyside6-lupdate, which sees only literal calls (tests/app/test_report.py
# checks that this list is complete).
_FOR_LUPDATE = (
    QT_TRANSLATE_NOOP("report", "Photogrammetric measurement report"),
    QT_TRANSLATE_NOOP("report", "the image file is the one the project was made with"),
    QT_TRANSLATE_NOOP("report", "FAILED: see the box above and the warnings"),
    QT_TRANSLATE_NOOP("report", "Signature"),
    QT_TRANSLATE_NOOP("report", "Date"),
    QT_TRANSLATE_NOOP("report", "page {n} of {total}"),
    QT_TRANSLATE_NOOP("report", "Case"),
    QT_TRANSLATE_NOOP("report", "Examiner"),
    QT_TRANSLATE_NOOP("report", "Organisation"),
    QT_TRANSLATE_NOOP("report", "Date and time"),
    QT_TRANSLATE_NOOP("report", "Program"),
    QT_TRANSLATE_NOOP("report", "Image file"),
    QT_TRANSLATE_NOOP("report", "Image size"),
    QT_TRANSLATE_NOOP("report", "SHA-256 (recorded)"),
    QT_TRANSLATE_NOOP("report", "SHA-256 (found)"),
    QT_TRANSLATE_NOOP("report", "Integrity"),
    QT_TRANSLATE_NOOP("report", "Warnings and problems"),
    QT_TRANSLATE_NOOP("report", "Measurements"),
    QT_TRANSLATE_NOOP("report", "image not available"),
    QT_TRANSLATE_NOOP("report", "Figure 1. The photograph with what was used"),
    QT_TRANSLATE_NOOP("report", "Reference distances"),
    QT_TRANSLATE_NOOP("report", "3-D points"),
    QT_TRANSLATE_NOOP("report", "Method and assumptions"),
    QT_TRANSLATE_NOOP("report", "Reproducibility"),
    QT_TRANSLATE_NOOP("report", "Project file"),
    QT_TRANSLATE_NOOP("report", "SHA-256 of the project file"),
    QT_TRANSLATE_NOOP("report", "Command that reproduces the numbers"),
    QT_TRANSLATE_NOOP("report", "Audit-log entry"),
    QT_TRANSLATE_NOOP("report", "Attestation"),
    QT_TRANSLATE_NOOP("report", "not recorded"),
    QT_TRANSLATE_NOOP("report", "image not readable"),
    QT_TRANSLATE_NOOP("report", "Figure 2. The points of each measurement, zoomed"),
    QT_TRANSLATE_NOOP("report", "Vanishing points"),
    QT_TRANSLATE_NOOP("report", "Repeated measurements"),
    QT_TRANSLATE_NOOP("report", "not known"),
    QT_TRANSLATE_NOOP("report", "Lines extracted automatically"),
    QT_TRANSLATE_NOOP("report", "Appendix. Vanishing directions"),
    QT_TRANSLATE_NOOP("report", "3-VP"),
    QT_TRANSLATE_NOOP("report", "2-VP"),
    QT_TRANSLATE_NOOP("report", "known intrinsics"),
    QT_TRANSLATE_NOOP("report", "Horizon"),
)


def audit_entry_id(when: _dt.datetime) -> str:
    """The id under which the report's audit-log record is written: its UTC time to the
    millisecond (the log also records host and process), e.g. ``report-20261218T145615.123Z``."""
    t = when.astimezone(_dt.UTC)
    return f"report-{t:%Y%m%dT%H%M%S}.{t.microsecond // 1000:03d}Z"


def format_when(when: _dt.datetime) -> str:
    """``2026-12-18 15:56:15 CET (UTC+01:00)``: local time with its zone and offset, the
    date as the user's language writes it (``18 de diciembre de 2026, 15:56:15 CET ...``)."""
    off = when.utcoffset() or _dt.timedelta(0)
    sign = "+" if off >= _dt.timedelta(0) else "-"
    minutes = abs(int(off.total_seconds())) // 60
    zone = when.tzname() or ""
    offset = f"UTC{sign}{minutes // 60:02d}:{minutes % 60:02d}"
    text = translate("report", "{date} {time} {zone} ({offset})").format(
        date=long_date(when.year, when.month, when.day),
        time=f"{when:%H:%M:%S}",
        zone=zone,
        offset=offset,
    )
    return text.replace("  ", " ")


def take_values(project: Project, measurement_id: str) -> list[float]:
    """The value of a measurement for each of its repeated takes: the project solved again
    with the take's image positions (a take moves only the points it lists)."""
    m = next(x for x in project.measurements if x.id == measurement_id)
    values = []
    for take in m.takes or []:
        p = project.copy()
        for pid, xy in take.xy.items():
            if pid in p.points:
                p.points[pid].xy = (float(xy[0]), float(xy[1]))
        sol = solve_scene(scene_inputs(p))
        r = next((x for x in sol.measurements if x.id == measurement_id), None)
        if r is not None and r.value is not None:
            values.append(float(r.value))
    return values


def build_report(
    project: Project,
    solution: Solution,
    image_bgr: np.ndarray | None,
    image: ImageInfo,
    case: CaseInfo,
    *,
    problems: list[Problem] | None = None,
    reproduction: Reproduction | None = None,
    when: _dt.datetime | None = None,
    figure_width_px: int = DEFAULT_FIGURE_WIDTH_PX,
) -> ReportContent:
    """The report's HTML, figures and metadata.

    problems : the load and automatic-line findings to put with the solve's (the one list of
        :func:`~sv3dvision.app.findings.warning_list`; the integrity finding is added from
        ``image`` when they do not carry one).
    reproduction : the project file and command for the reproducibility block.
    when : the report's date and time (default now, local time with its zone).
    figure_width_px : the printable width of the page in layout pixels.
    Without the photo (unreadable) the figures are grey placeholders that say so.
    """
    when = when or _dt.datetime.now().astimezone()
    rep = reproduction or Reproduction()
    if rep.audit_entry_id is None:
        rep = Reproduction(
            rep.project_file,
            rep.project_sha256,
            rep.no_auto,
            rep.automatic_axes,
            audit_entry_id(when),
        )
    findings = warning_list(
        problems or [],
        solution.problems,
        reference_problems(project, solution),  # a reference typed in the wrong unit
        integrity=integrity_problem(image.file_name, image.sha256_recorded, image.sha256_found),
    )
    failures = integrity_failures(findings)
    units = UnitIntroducer()
    title = case.title or _t("Photogrammetric measurement report")
    images: dict[str, bytes] = {}
    parts = [f"<h1>{_e(title)}</h1>"]
    if failures:
        parts.append(_integrity_box(failures))
    integrity = (
        _t("the image file is the one the project was made with")
        if not failures
        else _t("FAILED: see the box above and the warnings")
    )
    info = [
        (_t("Case"), case.case_id or "—"),
        (_t("Examiner"), case.examiner or "—"),
        (_t("Organisation"), case.organisation or "—"),
        (_t("Date and time"), format_when(when)),
        (_t("Program"), f"sv3dvision {program_version()}"),
        (_t("Image file"), image.file_name),
        (
            _t("Image size"),
            translate("report", "{w} × {h} px").format(w=image.width, h=image.height),
        ),
        (_t("SHA-256 (recorded)"), image.sha256_recorded or _t("not recorded")),
        (_t("SHA-256 (found)"), image.sha256_found or _t("image not readable")),
        (_t("Integrity"), integrity),
    ]
    parts.append(
        '<table cellspacing="0" cellpadding="2">'
        + "".join(f"<tr><td><b>{_e(k)}</b></td><td>{_e(v)}</td></tr>" for k, v in info)
        + "</table>"
    )

    parts.append(_section(_t("Warnings and problems")))
    if findings:
        parts.append("<ul>" + "".join(_problem_html(p) for p in findings) + "</ul>")
    else:
        parts.append(_para(NO_WARNINGS))

    parts.append(_section(_t("Measurements")))
    h, rows = tables.measurements_table(project, solution, findings)
    parts.append(_table(h, rows, units, tables.WIDTHS["measurements"]) if rows else _para("None."))

    kept = {a: np.asarray(vp.inliers, bool) for a, vp in solution.vanishing_points.items()}
    ref_labels = [
        translate("report", "reference {length}").format(length=with_sigma(r.length, r.sigma, "m"))
        for r in project.references
    ]
    if image_bgr is None:
        images[FIGURE_NAME] = figures.placeholder_png(_t("image not available"))
        left_out: list[str] = []
    else:
        images[FIGURE_NAME], left_out = figures.overview_png(
            image_bgr, project, kept, tables.measurement_label_text(project, solution), ref_labels
        )
    parts.append(_section(_t("Figure 1. The photograph with what was used"), new_page=True))
    parts.append(_legend())
    n_lines = sum(len(s) for s in project.vanishing_lines.values())
    n_kept = sum(int(np.sum(k)) for k in kept.values())
    caption = translate(
        "report",
        "Drawn where they were placed on the photograph. Only the vanishing "
        "lines kept by the fit are drawn ({kept} of {total}); every line, with its "
        "residual, is in the appendix.",
    ).format(kept=n_kept, total=n_lines)
    if 0 < len(left_out) <= 12:
        caption += " " + translate("report", "Labels left out to avoid overlaps: {names}.").format(
            names=", ".join(left_out)
        )
    elif left_out:
        caption += " " + translate(
            "report",
            "{n} labels were left out to avoid overlaps; every name and value is in the tables.",
        ).format(n=len(left_out))
    parts.append(_figure(FIGURE_NAME, figure_width_px, caption))

    if image_bgr is not None and project.measurements:
        # on pages of their own, packed so that no image straddles a page break (Qt would
        # draw its first rows at the bottom of the page before)
        # Figure 1's page: its heading, legend and caption, and the photo at the page's width
        used = 130.0 + figure_width_px * image_bgr.shape[0] / image_bgr.shape[1]
        tile_px = 150  # each point's tile on the page (layout pixels)
        new_page = used + 90.0 + tile_px + 40 > PAGE_BUDGET_PX
        parts.append(_section(_t("Figure 2. The points of each measurement, zoomed"), new_page))
        parts.append(_para(CROPS_NOTE, small=True))
        label_text = tables.measurement_label_text(project, solution)
        used = (0.0 if new_page else used) + 90.0  # the heading and the note
        for m in project.measurements:
            crop = figures.crop_png(image_bgr, project, m.id)
            if crop is None:
                continue
            png, n = crop
            name = f"crop_{len(images)}.png"  # not the id: any text may be an id
            images[name] = png
            width = min(figure_width_px, n * tile_px + (n - 1) * 2)
            height = width / (n * tile_px + (n - 1) * 2) * tile_px + 40  # + the caption
            if used + height > PAGE_BUDGET_PX:
                parts.append(NEW_PAGE)
                used = 0.0
            used += height
            parts.append(
                f'<p><b>{_e(label_text[m.id])}</b><br><img src="{_e(name)}" width="{width}"></p>'
            )

    parts.append(_section(_t("Reference distances")))
    h, rows = tables.references_table(project, solution)
    widths = tables.references_widths(len(h))
    parts.append(_table(h, rows, units, widths) if rows else _para("None."))

    parts.append(_section(_t("3-D points")))
    h, rows = tables.points_table(project, solution)
    parts.append(_para(POINTS_NOTE, small=True))
    parts.append(_table(h, rows, None, tables.WIDTHS["points"]) if rows else _para("None."))

    cam = solution.camera
    if cam is not None:
        mode = {"3vp": _t("3-VP"), "2vp": _t("2-VP"), "known": _t("known intrinsics")}.get(
            cam.mode, cam.mode
        )
        parts.append(_section(translate("report", "Camera ({mode} calibration)").format(mode=mode)))
        h, rows = tables.camera_table(project, solution)
        parts.append(_table(h, rows, units, tables.WIDTHS["camera"]))
        parts.append(
            f"<h3>{_e(_t('Horizon'))}</h3><p>" + " ".join(_e(t) for t in horizon_text(cam)) + "</p>"
        )
    if solution.vanishing_points:
        parts.append(_section(_t("Vanishing points")))
        h, rows = tables.vanishing_points_table(solution)
        parts.append(_table(h, rows))
        cov = tables.vanishing_point_covariance_text(solution)
        parts.append(
            f"<p><small>{_e(_t(VP_NOTE))}<br>" + "<br>".join(_e(c) for c in cov) + "</small></p>"
        )
    h, rows = tables.repeats_table(project, take_values)
    if rows:
        parts.append(_section(_t("Repeated measurements")))
        parts.append(_para(REPEATS_NOTE))
        parts.append(_table(h, rows))

    parts.append(_section(_t("Method and assumptions")))
    parts.append(f"<p>{_e(_t(METHOD).format(sigma_px=fixed(project.point_sigma_px, 2)))}</p>")
    parts.append(
        "<ul>" + "".join(f"<li>{_e(a)}</li>" for a in assumptions(project, solution)) + "</ul>"
    )

    parts.append(_section(_t("Reproducibility"), new_page=True))  # with the attestation
    repro = [
        (_t("Program"), f"sv3dvision {program_version()}"),
        (_t("Project file"), rep.project_file or "—"),
        (_t("SHA-256 of the project file"), rep.project_sha256 or _t("not known")),
        (_t("Command that reproduces the numbers"), rep.command),
        (_t("Audit-log entry"), rep.audit_entry_id or "—"),
    ]
    if rep.automatic_axes:
        repro.append(
            (
                _t("Lines extracted automatically"),
                translate("report", "{axes} (the same on every run: fixed seed)").format(
                    axes=", ".join(rep.automatic_axes)
                ),
            )
        )
    parts.append(
        '<table cellspacing="0" cellpadding="2">'
        + "".join(f"<tr><td><b>{_e(k)}</b></td><td>{_e(v)}</td></tr>" for k, v in repro)
        + "</table>"
    )

    parts.append(_section(_t("Attestation")))
    parts.append(_para(ATTESTATION))
    att = [
        (_t("Examiner"), case.examiner or "—"),
        (_t("Organisation"), case.organisation or "—"),
        (_t("Case"), case.case_id or "—"),
        (_t("Date and time"), format_when(when)),
    ]
    parts.append(
        '<table cellspacing="0" cellpadding="3">'
        + "".join(f"<tr><td><b>{_e(k)}</b></td><td>{_e(v)}</td></tr>" for k, v in att)
        + "</table>"
    )
    sig, date = _t("Signature"), _t("Date")
    parts.append(
        f"<p><br><br>{_e(sig)}: ________________________________"
        f"&nbsp;&nbsp;&nbsp;&nbsp;{_e(date)}: ________________</p>"
    )

    if project.vanishing_lines and image_bgr is not None:
        parts.append(_section(_t("Appendix. Vanishing directions"), new_page=True))
        for a in sorted(project.vanishing_lines):
            segs = project.vanishing_lines[a]
            vp = solution.vanishing_points.get(a)
            name = f"direction_{a}.png"
            images[name] = figures.direction_png(
                image_bgr, segs, a, None if vp is None else vp.inliers
            )
            brk = NEW_PAGE if a != sorted(project.vanishing_lines)[0] else ""
            heading = translate("report", "Direction {axis}").format(axis=a)
            parts.append(f"{brk}<h3>{_e(heading)}</h3>")
            parts.append(
                _figure(
                    name,
                    figure_width_px,
                    translate(
                        "report",
                        "All {n} lines of direction {axis}, numbered as in the table; kept "
                        "lines in colour, rejected ones dashed grey. Lengths and residuals "
                        "(the distance of a line from the vanishing point's direction) in "
                        "pixels; the weight is the line's weight in the final fit.",
                    ).format(n=len(segs), axis=a),
                )
            )
            h, rows = tables.residuals_table(segs, vp)
            parts.append(
                _table(
                    h,
                    rows,
                    None,
                    tables.WIDTHS["residuals"]
                    if len(h) == len(tables.WIDTHS["residuals"])
                    else None,
                )
            )

    style = (
        "<style>body { font-family: sans-serif; font-size: 9.5pt; } "
        "h1 { font-size: 16pt; } h2 { font-size: 12pt; margin-top: 12px; } "
        "h3 { font-size: 10pt; } th { background-color: #e0e0e0; }</style>"
    )
    footer = case.case_id or image.file_name
    page_text = (
        translate("report", "{footer} · page {n} of {total}").replace("{footer}", footer)
        if footer
        else _t("page {n} of {total}")
    )
    return ReportContent(
        f"<html><head>{style}</head><body>{''.join(parts)}</body></html>",
        images,
        title,
        case.examiner,
        case.case_id,
        f"sv3dvision {program_version()}",
        page_text,
    )


def strict_refusal(problems: list[Problem]) -> str | None:
    """The one line ``report --strict`` (like ``measure --strict``) refuses with when the
    photo's integrity is not established, else None."""
    failures = integrity_failures(warning_list(problems))
    if not failures:
        return None
    p = failures[0]
    return translate("report", "--strict: {where}: {message}").format(
        where=p.where or "image", message=problem_text(p)
    )


def report_of_loaded(
    loaded: LoadedProject | Document,
    solution: Solution,
    case: CaseInfo,
    *,
    problems: Iterable[Problem] = (),
    no_auto: bool = False,
    automatic_axes: Iterable[str] = (),
    when: _dt.datetime | None = None,
    figure_width_px: int = DEFAULT_FIGURE_WIDTH_PX,
) -> ReportContent:
    """The report of a project loaded from its file and solved
    (:class:`~sv3dvision.io.project.LoadedProject` or :class:`~sv3dvision.app.document.Document`):
    the image's hashes, the project file's SHA-256 and the reproducing command are taken from
    it. ``problems``: the load and automatic-line findings."""
    from pathlib import Path

    from ..io.audit_log import file_sha256

    if loaded.path is None:  # a photo not saved as a project yet: nothing to reproduce from
        raise ValueError("the report of a loaded project needs the project file's path")
    project, img = loaded.project, loaded.image
    info = ImageInfo(
        Path(project.image.path).name,
        int(project.image.width or 0),
        int(project.image.height or 0),
        project.image.sha256,
        None if img is None else img.sha256,
    )
    when = when or _dt.datetime.now().astimezone()
    rep = Reproduction(
        Path(loaded.path).name,
        file_sha256(loaded.path),
        no_auto,
        tuple(automatic_axes),
        audit_entry_id(when),
    )
    return build_report(
        project,
        solution,
        None if img is None else img.bgr(),
        info,
        case,
        problems=list(problems),
        reproduction=rep,
        when=when,
        figure_width_px=figure_width_px,
    )
