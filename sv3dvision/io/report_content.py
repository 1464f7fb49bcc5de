"""The court report's content: HTML (the subset Qt's QTextDocument renders) and its figure.

Pure: builds text and an in-memory PNG, writes nothing. :mod:`sv3dvision.ui.report_pdf`
renders it to PDF with Qt (Qt lives in the ui layer only).

Sections: case fields; the evidence image (file name, size, SHA-256 as recorded and as
found, whether they agree); date and program version; the photo with the vanishing lines,
points and measurements drawn; the method in short; the camera with σ, and the horizon's
heights at the photo's edges with σ and 95 % intervals; the reference distances; the
measurements with σ and 95 % intervals; the repeated-measurement statistics
when a measurement has two or more takes; every warning and error of the solve.
"""
from __future__ import annotations

import datetime as _dt
import html
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from ..core.report_dict import k_sigmas
from ..core.solve import CameraResult, Solution, solve_scene
from ..core.statistics import repeat_statistics
from ..model.project import Project, scene_inputs
from ..version import program_version

AXIS_BGR = {"X": (40, 40, 230), "Y": (40, 170, 40), "Z": (230, 90, 30)}
MEASURE_BGR = (0, 200, 255)
POINT_BGR = (255, 255, 0)
FIGURE_NAME = "overlay.png"


@dataclass
class CaseInfo:
    """Free-text case fields printed at the top of the report."""

    case_id: str = ""
    title: str = ""
    examiner: str = ""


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
class ReportContent:
    """``html`` refers to the images in ``images`` ({name: PNG bytes}) by name."""

    html: str
    images: dict[str, bytes] = field(default_factory=dict)
    title: str = ""


def _e(x: object) -> str:
    return html.escape(str(x))


def _num(x: float | None, digits: int = 4) -> str:
    if x is None or not np.isfinite(x):
        return "unknown"
    return f"{x:.{digits}f}"


def overlay_png(image_bgr: np.ndarray, project: Project, solution: Solution | None = None,
                max_width: int = 1600) -> bytes:
    """The photo with the vanishing lines (X red, Y green, Z blue), the measurement segments
    (orange) and the named points (cyan) drawn, as PNG bytes, at most ``max_width`` wide.
    Everything is drawn where the user placed it (distorted pixels of the photo)."""
    s = min(1.0, max_width / image_bgr.shape[1])
    img = cv2.resize(image_bgr, None, fx=s, fy=s, interpolation=cv2.INTER_AREA) if s < 1 else image_bgr.copy()
    thick = max(1, int(round(2 * s * image_bgr.shape[1] / 1600)))

    def P(xy: Sequence[float]) -> tuple[int, int]:
        return (int(round((xy[0] + 0.5) * s - 0.5)), int(round((xy[1] + 0.5) * s - 0.5)))

    for axis, segs in project.vanishing_lines.items():
        for u1, v1, u2, v2 in segs:
            cv2.line(img, P((u1, v1)), P((u2, v2)), AXIS_BGR.get(axis, (200, 200, 200)), thick, cv2.LINE_AA)
    pts = {k: p.xy for k, p in project.points.items()}
    for m in project.measurements:
        ids = [i for i in m.points if i in pts]
        pairs = ([(ids[k], ids[(k + 1) % len(ids)]) for k in range(len(ids))] if m.kind == "area"
                 else [(ids[0], ids[1]), (ids[2], ids[3])] if m.kind == "angle" and len(ids) == 4
                 else list(zip(ids[:-1], ids[1:])))
        for a, b in pairs:
            cv2.line(img, P(pts[a]), P(pts[b]), MEASURE_BGR, thick + 1, cv2.LINE_AA)
        if ids:
            c = np.mean([P(pts[i]) for i in ids], axis=0).astype(int)
            _label(img, m.id, (int(c[0]) + 6, int(c[1])), 0.5 * max(s * image_bgr.shape[1] / 1200, 0.8))
    for k, xy in pts.items():
        cv2.circle(img, P(xy), thick + 3, POINT_BGR, thick, cv2.LINE_AA)
    ok, buf = cv2.imencode(".png", img)
    return buf.tobytes()


def _label(img: np.ndarray, text: str, org: tuple[int, int], scale: float) -> None:
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), 4, cv2.LINE_AA)
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)


def take_values(project: Project, measurement_id: str) -> list[float]:
    """The value of a measurement for each of its repeated takes: the project solved again
    with the take's image positions (a take moves only the points it lists)."""
    m = next(x for x in project.measurements if x.id == measurement_id)
    values = []
    for take in getattr(m, "takes", []) or []:
        p = project.copy()
        for pid, xy in take.xy.items():
            if pid in p.points:
                p.points[pid].xy = tuple(xy)
        sol = solve_scene(scene_inputs(p))
        r = next((x for x in sol.measurements if x.id == measurement_id), None)
        if r is not None and r.value is not None:
            values.append(float(r.value))
    return values


def _table(header: Sequence[object], rows: Iterable[Sequence[object]]) -> str:
    h = "".join(f"<th>{_e(x)}</th>" for x in header)
    body = "".join("<tr>" + "".join(f"<td>{_e(x)}</td>" for x in r) + "</tr>" for r in rows)
    return (f'<table border="1" cellspacing="0" cellpadding="3" width="100%">'
            f"<tr>{h}</tr>{body}</table>")


METHOD = (
    "Single-image photogrammetry. Three families of parallel scene edges give three vanishing "
    "points (weighted least squares on homogeneous lines, robust reweighting); the camera's "
    "focal length and principal point follow from the vanishing points (self-calibration), "
    "its orientation from their directions. The camera position and the scale come from the "
    "reference distance(s) by Gauss–Markov least squares. Each measured point is the "
    "intersection of its image ray with a known plane or line (floor, wall, vertical through "
    "a point). Lens distortion is modelled by OpenCV's radial k1, k2. The standard deviation "
    "σ of every result is propagated to first order from the uncertainties of the vanishing "
    "points, the clicked points (σ = {sigma_px} px) and the reference lengths; the 95 % "
    "interval is value ± 1.96 σ.")


def _k_sigma_text(project: Project, i: int, value: float) -> str:
    """The σ cell of k1 (i = 0) or k2 (i = 1): the σ of an estimate (it is propagated into every
    result), "held at 0" for a k2 not estimated beside an estimated k1, "given (exact)" for a
    typed value, "assumed 0" for no distortion entered (:func:`~sv3dvision.core.report_dict.k_sigmas`)."""
    ks = project.camera.k_sigma
    if ks:
        s = k_sigmas(ks, project.camera.k2)[("k1_sigma", "k2_sigma")[i]]
        return "held at 0" if s is None else _num(s, 4)
    return "given (exact)" if value else "assumed 0"


def horizon_text(cam: CameraResult) -> list[str]:
    """Sentences on the horizon's heights at the photo's edges, with σ and 95 % intervals,
    in plain words (the court report; :class:`~sv3dvision.core.horizon.HorizonEdges`)."""
    he = getattr(cam, "horizon_edges", None)
    out = ["The horizon is the line in the photograph at the height of the camera's eye: scene points "
           "on it are as high above the floor as the camera. Its position shows how the camera was "
           "tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from "
           "the top row of pixels of the photograph (row 0)"
           + (" in the photograph corrected for lens distortion." if (cam.k1 or cam.k2) else ".")]
    if he is None or he.v is None:
        out.append("The horizon's height at the edges of the photograph cannot be given: "
                   + (he.reason if he is not None and he.reason else "the camera is not known") + ".")
        return out
    edges = (("left", he.u[0], he.v[0]), ("right", he.u[1], he.v[1]))
    ci = he.ci95
    for k, (side, u, v) in enumerate(edges):
        if ci is None:
            out.append(f"At the {side} edge (column {u:.0f}) the horizon is at a height of {v:.1f} px.")
        else:
            out.append(f"At the {side} edge (column {u:.0f}) the horizon is at a height of {v:.1f} px, with a "
                       f"standard deviation of {he.sigma[k]:.1f} px: with 95 % confidence it lies between "
                       f"{ci[k, 0]:.1f} px and {ci[k, 1]:.1f} px.")
    if he.position != "crosses the image":
        out.append(f"The horizon lies {he.position}: it is outside the photograph and was found by "
                   "extending the lines of the scene.")
    if ci is None:
        out.append(f"No uncertainty can be given for these heights: {he.reason}.")
    return out


def horizon_html(cam: CameraResult) -> str:
    return "<h3>Horizon</h3><p>" + " ".join(_e(t) for t in horizon_text(cam)) + "</p>"


def report_html(project: Project, solution: Solution, image: ImageInfo, case: CaseInfo,
                when: _dt.datetime | None = None, figure_width_px: int = 680) -> str:
    when = when or _dt.datetime.now().astimezone()
    cam = solution.camera
    title = case.title or "Photogrammetric measurement report"
    parts = [f"<h1>{_e(title)}</h1>"]
    info = [("Case", case.case_id or "—"), ("Examiner", case.examiner or "—"),
            ("Date", when.strftime("%Y-%m-%d %H:%M %Z").strip()),
            ("Program", f"sv3dvision {program_version()}"),
            ("Image file", image.file_name), ("Image size", f"{image.width} × {image.height} px"),
            ("SHA-256 (recorded)", image.sha256_recorded or "not recorded"),
            ("SHA-256 (found)", image.sha256_found or "image not readable"),
            ("Integrity", "the image file is the one the project was made with" if image.verified
             else "WARNING: the image file differs from the one recorded, or cannot be read")]
    parts.append('<table cellspacing="0" cellpadding="2">' + "".join(
        f"<tr><td><b>{_e(k)}</b></td><td>{_e(v)}</td></tr>" for k, v in info) + "</table>")
    parts.append(f'<h2>Photograph with the lines and measurements used</h2>'
                 f'<p><img src="{FIGURE_NAME}" width="{figure_width_px}"></p>'
                 f"<p><small>Vanishing lines: X red, Y green, Z blue; measurements orange; "
                 f"points cyan. Drawn where they were placed on the photograph.</small></p>")
    parts.append(f"<h2>Method</h2><p>{_e(METHOD.format(sigma_px=_num(project.point_sigma_px, 2)))}</p>")
    if cam is not None:
        d = solution.as_dict()["camera"]
        si = d["principal_point_sigma"] or [None, None]
        rows: list[tuple[str, ...]] = [
                ("focal length f", _num(cam.f, 1), _num(d["focal_px_sigma"], 1), "px"),
                ("principal point cx", _num(cam.cx, 1), _num(si[0], 1), "px"),
                ("principal point cy", _num(cam.cy, 1), _num(si[1], 1), "px"),
                ("radial distortion k1", _num(cam.k1, 4), _k_sigma_text(project, 0, cam.k1), ""),
                ("radial distortion k2", _num(cam.k2, 4), _k_sigma_text(project, 1, cam.k2), ""),
                ("axis", _num(d["axis_deg"], 2), _num(d["axis_deg_sigma"], 2), "°"),
                ("tilt", _num(d["tilt_deg"], 2), _num(d["tilt_deg_sigma"], 2), "°"),
                ("swing", _num(d["swing_deg"], 2), _num(d["swing_deg_sigma"], 2), "°")]
        cs = d.get("center_sigma") or [None] * 3
        for k, a in enumerate("XYZ"):
            rows.append((f"camera centre {a}", _num(None if cam.C is None else cam.C[k], 3),
                         _num(cs[k], 3), "m"))
        parts.append(f"<h2>Camera ({_e(cam.mode)} calibration)</h2>"
                     + _table(("parameter", "value", "σ", "unit"), rows))
        parts.append(horizon_html(cam))
    refs = [(f"{r.points[0]} – {r.points[1]}", _num(r.length, 4), _num(r.sigma, 4), "m")
            for r in project.references]
    parts.append("<h2>Reference distances</h2>" + (_table(("between", "length", "σ", "unit"), refs)
                                                     if refs else "<p>None.</p>"))
    rows = []
    for m in solution.measurements:
        lo, hi = m.ci95 if m.ci95 is not None else (None, None)
        nd = 2 if m.unit == "deg" else 4
        rows.append((m.id, m.kind, _num(m.value, nd), _num(m.sigma, nd),
                     f"[{_num(lo, nd)}, {_num(hi, nd)}]", m.unit))
    parts.append("<h2>Measurements</h2>" + (_table(("id", "kind", "value", "σ", "95 % interval", "unit"),
                                                   rows) if rows else "<p>None.</p>"))
    stats_rows = []
    for asked in project.measurements:
        if len(getattr(asked, "takes", []) or []) >= 2:
            vals = take_values(project, asked.id)
            if len(vals) >= 2:
                st = repeat_statistics(vals, getattr(asked, "reference_value", None))
                disc = st.discrepancy
                stats_rows.append((asked.id, st.n, _num(st.mean), _num(st.S), _num(st.t, 4),
                                   f"± {_num(st.half_width)}", "—" if disc is None else _num(disc)))
    if stats_rows:
        parts.append("<h2>Repeated measurements</h2><p>Mean, standard deviation S, Student "
                     "quantile t(n−1, 0.975) and the prediction half-width (1 + 1/n)<sup>½</sup> S t "
                     "of the repeated takes; discrepancy = mean − reference value.</p>"
                     + _table(("id", "n", "mean", "S", "t", "half-width", "discrepancy"), stats_rows))
    probs = [p for p in solution.problems]
    parts.append("<h2>Warnings</h2>" + ("<ul>" + "".join(
        f"<li><b>{_e(p.severity)}</b>: {_e((p.where + ': ') if p.where else '')}{_e(p.message)}</li>"
        for p in probs) + "</ul>" if probs else "<p>None: the solve reported no warnings.</p>"))
    if not image.verified:
        parts.append("<p><b>The evidence image could not be verified against its recorded "
                     "SHA-256; the results above must not be relied on until it is.</b></p>")
    return ("<html><head><style>body { font-family: sans-serif; font-size: 9.5pt; } "
            "h1 { font-size: 16pt; } h2 { font-size: 12pt; margin-top: 12px; } "
            "th { background-color: #e0e0e0; }</style></head><body>" + "".join(parts) + "</body></html>")


def build_report(project: Project, solution: Solution, image_bgr: np.ndarray | None,
                 image: ImageInfo, case: CaseInfo, when: _dt.datetime | None = None,
                 figure_width_px: int = 680) -> ReportContent:
    """The report's HTML and figure. Without the photo (unreadable) the figure is a grey
    placeholder stating so, and the integrity line says the image was not found."""
    if image_bgr is None:
        ph = np.full((300, 533, 3), 200, np.uint8)
        _label(ph, "image not available", (120, 150), 1.0)
        fig = cv2.imencode(".png", ph)[1].tobytes()
    else:
        fig = overlay_png(image_bgr, project, solution)
    text = report_html(project, solution, image, case, when, figure_width_px)
    return ReportContent(text, {FIGURE_NAME: fig}, case.title or Path(image.file_name).name)
