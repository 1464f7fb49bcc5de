"""The report's tables as text: a header and rows of cells, every number through the one
formatter (:mod:`sv3dvision.app.presentation`), every word through :func:`tr`.

Each function returns ``(header, rows)``; the caller lays them out (HTML for the PDF).
Units in the cells are symbols; the report says each unit in words the first time.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

import numpy as np

from ..core.problems import Problem
from ..core.report_dict import k_sigmas
from ..core.solve import Solution
from ..core.statistics import repeat_statistics
from ..model.project import Project
from .findings import problem_text
from .presentation import (
    UNKNOWN,
    fixed,
    interval_text,
    is_number,
    unit_symbol,
    value_sigma_texts,
    with_sigma,
)
from .translate import QT_TRANSLATE_NOOP, decimal_text, translate

Table = tuple[tuple[str, ...], list[tuple[str, ...]]]


def _c(text: str) -> str:
    return translate("report", text)


def display_label(label: str | None, ident: str) -> str:
    """What the user typed, else the id."""
    return label.strip() if label and label.strip() else ident


def measurement_label_text(project: Project, solution: Solution) -> dict[str, str]:
    """{id: "label: value ± σ unit"} for the figures."""
    results = {m.id: m for m in solution.measurements}
    out = {}
    for m in project.measurements:
        r = results.get(m.id)
        value = UNKNOWN if r is None else with_sigma(r.value, r.sigma, r.unit)
        out[m.id] = f"{display_label(m.label, m.id)}: {value}"
    return out


def _sigma_of(cov: object, i: int) -> float | None:
    if cov is None:
        return None
    c = np.asarray(cov, float)
    return float(np.sqrt(max(c[i, i], 0.0))) if np.isfinite(c[i, i]) else None


def problems_about(problems: list[Problem], ids: Iterable[str]) -> list[Problem]:
    wanted = set(ids)
    return [p for p in problems if p.where in wanted]


def measurements_table(project: Project, solution: Solution, problems: list[Problem]) -> Table:
    header = tuple(
        _c(h) for h in ("label", "id", "kind", "value", "σ", "95 % interval", "unit", "warnings")
    )
    results = {m.id: m for m in solution.measurements}
    rows: list[tuple[str, ...]] = []
    for m in project.measurements:
        r = results.get(m.id)
        unit = r.unit if r is not None else ""
        value, sigma = (None, None) if r is None else (r.value, r.sigma)
        v, s = value_sigma_texts(value, sigma, unit)
        ci = interval_text(value, sigma, unit)
        notes = "; ".join(problem_text(p) for p in problems_about(problems, (m.id, *m.points)))
        if r is None and not notes:
            notes = _c("not computed (see the warnings)")
        rows.append(
            (display_label(m.label, m.id), m.id, _c(m.kind), v, s, ci, unit_symbol(unit), notes)
        )
    return header, rows


CONSTRAINT_TEXT = {
    "floor": QT_TRANSLATE_NOOP("report", "floor (Z = 0)"),
    "known": QT_TRANSLATE_NOOP("report", "known coordinates"),
    "vertical_line": QT_TRANSLATE_NOOP("report", "vertical through {through}"),
    "vertical": QT_TRANSLATE_NOOP("report", "vertical plane through {through}"),
    "horizontal": QT_TRANSLATE_NOOP("report", "horizontal plane through {through}"),
    "X": QT_TRANSLATE_NOOP("report", "X as {through}"),
    "Y": QT_TRANSLATE_NOOP("report", "Y as {through}"),
    "Z": QT_TRANSLATE_NOOP("report", "Z as {through}"),
}
# relative column widths (%) of the wide tables
WIDTHS = {
    "measurements": (15, 15, 11, 8, 7, 19, 13, 12),  # kind: "distancia"; the interval whole
    "points": (14, 17, 15, 18, 18, 18),
    "references": (34, 12, 10, 8, 36),
    "camera": (26, 16, 14, 16, 28),
    "residuals": (6, 10, 11, 10, 13) * 2,
}


KIND_TEXT = {
    "floor": QT_TRANSLATE_NOOP("report", "on the floor"),
    "known": QT_TRANSLATE_NOOP("report", "at known coordinates"),
    "vertical_line": QT_TRANSLATE_NOOP("report", "on a vertical line through another point"),
    "vertical": QT_TRANSLATE_NOOP("report", "on a vertical plane through two points"),
    "horizontal": QT_TRANSLATE_NOOP("report", "on a horizontal plane through another point"),
    "X": QT_TRANSLATE_NOOP("report", "at the X of another point"),
    "Y": QT_TRANSLATE_NOOP("report", "at the Y of another point"),
    "Z": QT_TRANSLATE_NOOP("report", "at the height Z of another point"),
}


# The words this module translates at run time through _c(...) and the dictionaries above,
# written out for pyside6-lupdate, which sees only literal calls (tests/app/test_report.py
# checks that this list is complete).
_FOR_LUPDATE = (
    QT_TRANSLATE_NOOP("report", "principal point cx"),
    QT_TRANSLATE_NOOP("report", "principal point cy"),
    QT_TRANSLATE_NOOP("report", "radial distortion k1"),
    QT_TRANSLATE_NOOP("report", "radial distortion k2"),
    QT_TRANSLATE_NOOP("report", "axis"),
    QT_TRANSLATE_NOOP("report", "tilt"),
    QT_TRANSLATE_NOOP("report", "swing"),
    QT_TRANSLATE_NOOP("report", "label"),
    QT_TRANSLATE_NOOP("report", "id"),
    QT_TRANSLATE_NOOP("report", "kind"),
    QT_TRANSLATE_NOOP("report", "value"),
    QT_TRANSLATE_NOOP("report", "σ"),
    QT_TRANSLATE_NOOP("report", "95 % interval"),
    QT_TRANSLATE_NOOP("report", "unit"),
    QT_TRANSLATE_NOOP("report", "warnings"),
    QT_TRANSLATE_NOOP("report", "point"),
    QT_TRANSLATE_NOOP("report", "constraint"),
    QT_TRANSLATE_NOOP("report", "image u, v (px)"),
    QT_TRANSLATE_NOOP("report", "X ± σ (m)"),
    QT_TRANSLATE_NOOP("report", "Y ± σ (m)"),
    QT_TRANSLATE_NOOP("report", "Z ± σ (m)"),
    QT_TRANSLATE_NOOP("report", "between"),
    QT_TRANSLATE_NOOP("report", "length"),
    QT_TRANSLATE_NOOP("report", "source"),
    QT_TRANSLATE_NOOP("report", "given"),
    QT_TRANSLATE_NOOP("report", "computed"),
    QT_TRANSLATE_NOOP("report", "check"),
    QT_TRANSLATE_NOOP("report", "OK"),
    QT_TRANSLATE_NOOP("report", "parameter"),
    QT_TRANSLATE_NOOP("report", "how obtained"),
    QT_TRANSLATE_NOOP("report", "direction"),
    QT_TRANSLATE_NOOP("report", "x"),
    QT_TRANSLATE_NOOP("report", "y"),
    QT_TRANSLATE_NOOP("report", "σ x"),
    QT_TRANSLATE_NOOP("report", "σ y"),
    QT_TRANSLATE_NOOP("report", "correlation"),
    QT_TRANSLATE_NOOP("report", "lines kept"),
    QT_TRANSLATE_NOOP("report", "σ₀ (px)"),
    QT_TRANSLATE_NOOP("report", "line"),
    QT_TRANSLATE_NOOP("report", "residual"),
    QT_TRANSLATE_NOOP("report", "weight"),
    QT_TRANSLATE_NOOP("report", "used"),
    QT_TRANSLATE_NOOP("report", "measurement"),
    QT_TRANSLATE_NOOP("report", "n"),
    QT_TRANSLATE_NOOP("report", "mean"),
    QT_TRANSLATE_NOOP("report", "S"),
    QT_TRANSLATE_NOOP("report", "t"),
    QT_TRANSLATE_NOOP("report", "half-width"),
    QT_TRANSLATE_NOOP("report", "discrepancy"),
    QT_TRANSLATE_NOOP("report", "not computed (see the warnings)"),
    QT_TRANSLATE_NOOP("report", "not recorded in the project"),
    QT_TRANSLATE_NOOP("report", "held"),
    QT_TRANSLATE_NOOP("report", "estimated"),
    QT_TRANSLATE_NOOP("report", "focal length f"),
    QT_TRANSLATE_NOOP("report", "held at the image centre"),
    QT_TRANSLATE_NOOP("report", "unknown: no scale"),
    QT_TRANSLATE_NOOP("report", "at infinity"),
    QT_TRANSLATE_NOOP("report", "held at 0"),
    QT_TRANSLATE_NOOP("report", "given (exact)"),
    QT_TRANSLATE_NOOP("report", "assumed 0"),
    QT_TRANSLATE_NOOP("report", "yes"),
    QT_TRANSLATE_NOOP("report", "rejected"),
    QT_TRANSLATE_NOOP("report", "floor (Z = 0)"),
    QT_TRANSLATE_NOOP("report", "known coordinates"),
    QT_TRANSLATE_NOOP("report", "vertical through {through}"),
    QT_TRANSLATE_NOOP("report", "vertical plane through {through}"),
    QT_TRANSLATE_NOOP("report", "horizontal plane through {through}"),
    QT_TRANSLATE_NOOP("report", "X as {through}"),
    QT_TRANSLATE_NOOP("report", "Y as {through}"),
    QT_TRANSLATE_NOOP("report", "Z as {through}"),
    QT_TRANSLATE_NOOP("report", "on the floor"),
    QT_TRANSLATE_NOOP("report", "at known coordinates"),
    QT_TRANSLATE_NOOP("report", "on a vertical line through another point"),
    QT_TRANSLATE_NOOP("report", "on a vertical plane through two points"),
    QT_TRANSLATE_NOOP("report", "on a horizontal plane through another point"),
    QT_TRANSLATE_NOOP("report", "at the X of another point"),
    QT_TRANSLATE_NOOP("report", "at the Y of another point"),
    QT_TRANSLATE_NOOP("report", "at the height Z of another point"),
    QT_TRANSLATE_NOOP("report", "distance"),
    QT_TRANSLATE_NOOP("report", "height"),
    QT_TRANSLATE_NOOP("report", "area"),
    QT_TRANSLATE_NOOP("report", "angle"),
)


def constraint_text(on: str, through: str | Sequence[str] | None) -> str:
    names = " – ".join(through) if isinstance(through, (tuple, list)) else (through or "")
    return translate("report", CONSTRAINT_TEXT.get(on, on)).format(through=names)


def points_table(project: Project, solution: Solution) -> Table:
    """Each point: its constraint, image position and world X, Y, Z each with its σ."""
    header = tuple(
        _c(h)
        for h in ("point", "constraint", "image u, v (px)", "X ± σ (m)", "Y ± σ (m)", "Z ± σ (m)")
    )
    rows: list[tuple[str, ...]] = []
    for pid, p in project.points.items():
        r = solution.points.get(pid)
        cells = []
        for k in range(3):
            x = None if r is None or r.xyz is None else float(r.xyz[k])
            sig = _sigma_of(None if r is None else r.cov, k)
            v, sv = value_sigma_texts(x, sig, "m")
            exact = sv == "0"  # fixed by its construction (σ below 0.1 mm)
            cells.append(f"{v} ± {sv}" if x is not None and is_number(sig) and not exact else v)
        rows.append(
            (
                pid,
                constraint_text(p.on, p.through),
                ""
                if p.xy is None
                else translate("report", "{u}, {v}").format(
                    u=fixed(p.xy[0], 1), v=fixed(p.xy[1], 1)
                ),
                *cells,
            )
        )
    return header, rows


def references_table(project: Project, solution: Solution | None = None) -> Table:
    """Each scale reference: its points, given length, σ, unit and source; with two or more
    references and a solution, the length computed between its points and the residual
    (computed − given, m); a "check" column when a plausibility check
    (:mod:`sv3dvision.app.reference_checks`) doubts one. Metres, whatever the screen shows.
    """
    from .reference_checks import reference_rows

    checked = reference_rows(project, solution)
    several = len(checked) >= 2 and any(r.computed is not None for r in checked)
    doubtful = any(r.warnings for r in checked)
    names = ["between", "length", "σ", "unit", "source"]
    names += ["computed", "residual"] if several else []
    names += ["check"] if doubtful else []
    header = tuple(_c(h) for h in names)
    rows: list[tuple[str, ...]] = []
    for row in checked:
        r = row.reference
        v, s = value_sigma_texts(r.length, r.sigma, "m")
        source = getattr(r, "source", None) or _c("not recorded in the project")
        cells = [f"{r.points[0]} – {r.points[1]}", v, s, "m", source]
        if several:
            sigma = r.sigma or None
            cells.append(value_sigma_texts(row.computed, sigma, "m")[0])
            cells.append(value_sigma_texts(row.residual, sigma, "m", signed=True)[0])
        if doubtful:
            cells.append(" ".join(row.warnings) or _c("OK"))
        rows.append(tuple(cells))
    return header, rows


def references_widths(n_columns: int) -> tuple[int, ...]:
    """Relative column widths (%) of :func:`references_table` with ``n_columns`` columns."""
    return {
        5: WIDTHS["references"],
        6: (18, 10, 8, 6, 24, 34),
        7: (20, 11, 9, 6, 28, 13, 13),
        8: (14, 9, 8, 5, 18, 10, 10, 26),
    }[n_columns]


def _how(given: bool, held: bool = False) -> str:
    return _c("given") if given else (_c("held") if held else _c("estimated"))


def camera_table(project: Project, solution: Solution) -> Table:
    """f, principal point, k1, k2, axis/tilt/swing, centre: value, σ, unit and how obtained
    (estimated from the photo, given by the user, or held at an assumed value)."""
    cam = solution.camera
    header = tuple(_c(h) for h in ("parameter", "value", "σ", "unit", "how obtained"))
    if cam is None:
        return header, []
    d = solution.as_dict()["camera"]
    known = project.camera
    pp_given = known.principal_point is not None
    pp_held = not pp_given and cam.mode == "2vp"
    f_given = known.focal_px is not None
    si = d.get("principal_point_sigma") or [None, None]
    f_sigma = 0.0 if f_given else d["focal_px_sigma"]
    rows: list[tuple[str, ...]] = [
        (_c("focal length f"), *value_sigma_texts(cam.f, f_sigma, "px"), "px", _how(f_given))
    ]
    for k, name in enumerate(("principal point cx", "principal point cy")):
        value = cam.cx if k == 0 else cam.cy
        sig = 0.0 if pp_given else si[k]
        how = _how(pp_given, pp_held)
        if pp_held:
            how = _c("held at the image centre")
        rows.append((_c(name), *value_sigma_texts(value, sig, "px"), "px", how))
    ks = known.k_sigma
    for i, name in enumerate(("radial distortion k1", "radial distortion k2")):
        value = cam.k1 if i == 0 else cam.k2
        if ks:
            s = k_sigmas(ks, known.k2)[("k1_sigma", "k2_sigma")[i]]
            how = _c("held at 0") if s is None else _c("estimated")
            v_text, s_text = value_sigma_texts(value, s, "", digits=4)
            if s is None:
                s_text = UNKNOWN
        else:
            how = _c("given (exact)") if value else _c("assumed 0")
            v_text, s_text = fixed(value, 4), UNKNOWN
        rows.append((_c(name), v_text, s_text, "", how))
    for key, name in (("axis_deg", "axis"), ("tilt_deg", "tilt"), ("swing_deg", "swing")):
        rows.append(
            (_c(name), *value_sigma_texts(d[key], d[f"{key}_sigma"], "deg"), "°", _c("estimated"))
        )
    cs = d.get("center_sigma") or [None] * 3
    for k, a in enumerate("XYZ"):
        centre = None if cam.C is None else float(cam.C[k])
        how = _c("estimated") if centre is not None else _c("unknown: no scale")
        rows.append(
            (
                translate("report", "camera centre {axis}").format(axis=a),
                *value_sigma_texts(centre, cs[k], "m"),
                "m",
                how,
            )
        )
    return header, rows


def vanishing_points_table(solution: Solution) -> Table:
    """Each VP's pixel position (undistorted) with its 2 × 2 covariance, the lines kept
    and the residual σ₀."""
    header = tuple(
        _c(h) for h in ("direction", "x", "y", "σ x", "σ y", "correlation", "lines kept", "σ₀ (px)")
    )
    rows: list[tuple[str, ...]] = []
    for a, vp in sorted(solution.vanishing_points.items()):
        xy, cov = vp.xy, vp.cov_xy
        if xy is None or cov is None or not np.all(np.isfinite(xy)):
            x = y = sx = sy = corr = _c("at infinity")
        else:
            c = np.asarray(cov, float)
            sxv, syv = float(np.sqrt(max(c[0, 0], 0))), float(np.sqrt(max(c[1, 1], 0)))
            x, sx = value_sigma_texts(xy[0], sxv, "px")
            y, sy = value_sigma_texts(xy[1], syv, "px")
            corr = fixed(c[0, 1] / (sxv * syv), 2) if sxv > 0 and syv > 0 else UNKNOWN
        n_in = int(np.sum(vp.inliers))
        rows.append(
            (a, x, y, sx, sy, corr, f"{n_in} / {len(vp.residuals_px)}", fixed(vp.sigma0_px, 2))
        )
    return header, rows


def vanishing_point_covariance_text(solution: Solution) -> list[str]:
    """The full 3 × 3 covariance of each VP's homogeneous unit vector, one line each."""
    out = []
    for a, vp in sorted(solution.vanishing_points.items()):
        cov = getattr(vp, "cov_h", None)
        if cov is None:
            continue
        c = np.asarray(cov, float)
        cells = "; ".join(" ".join(decimal_text(f"{x:.3e}") for x in row) for row in c)
        out.append(translate("report", "{axis}: [{cells}]").format(axis=a, cells=cells))
    return out


def residuals_table(segments: Sequence[Sequence[float]], vp: object, blocks: int = 2) -> Table:
    """Each line of a direction: number, length, residual, weight, used; ``blocks`` lines
    side by side per row (line k in block k // rows), so hundreds of lines take few pages."""
    one = tuple(_c(h) for h in ("line", "length", "residual", "weight", "used"))
    res = getattr(vp, "residuals_px", None)
    w = getattr(vp, "weights", None)
    inl = getattr(vp, "inliers", None)
    cells = []
    for k, (u1, v1, u2, v2) in enumerate(segments):
        r = res[k] if res is not None and k < len(res) else None
        cells.append(
            (
                str(k + 1),
                fixed(np.hypot(u2 - u1, v2 - v1), 1),
                fixed(r, 2, signed=True) if is_number(r) else UNKNOWN,
                fixed(w[k], 2) if w is not None and k < len(w) else UNKNOWN,
                (_c("yes") if inl[k] else _c("rejected"))
                if inl is not None and k < len(inl)
                else UNKNOWN,
            )
        )
    blocks = max(1, min(blocks, len(cells)))
    n_rows = -(-len(cells) // blocks)
    rows: list[tuple[str, ...]] = []
    for i in range(n_rows):
        row: tuple[str, ...] = ()
        for b in range(blocks):
            k = b * n_rows + i
            row += cells[k] if k < len(cells) else ("",) * len(one)
        rows.append(row)
    return one * blocks, rows


def repeats_table(project: Project, take_values: Callable[[Project, str], list[float]]) -> Table:
    """Mean, S, t, prediction half-width and discrepancy of each measurement with two or
    more takes; ``take_values(project, id)`` gives the values of the takes."""
    header = tuple(
        _c(h) for h in ("measurement", "n", "mean", "S", "t", "half-width", "discrepancy")
    )
    rows: list[tuple[str, ...]] = []
    for m in project.measurements:
        if len(m.takes or []) < 2:
            continue
        vals = take_values(project, m.id)
        if len(vals) < 2:
            continue
        st = repeat_statistics(vals, m.reference_value)
        mean, S = value_sigma_texts(st.mean, st.S)
        hw = value_sigma_texts(st.half_width, st.half_width)[0]
        disc = st.discrepancy
        rows.append(
            (
                display_label(m.label, m.id),
                str(st.n),
                mean,
                S,
                fixed(st.t, 3),
                f"± {hw}",
                UNKNOWN if disc is None else value_sigma_texts(disc, st.S, signed=True)[0],
            )
        )
    return header, rows
