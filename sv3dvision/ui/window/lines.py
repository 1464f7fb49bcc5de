"""The vanishing lines: what the canvas and the line inspector show (with the residuals
and the rejections of the last solve), the edits on them, and the automatic extraction.

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`; every edit is an undoable
command through :meth:`~sv3dvision.ui.window.shell.MainWindow.apply`.
"""

from __future__ import annotations

import numpy as np

from ...app.translate import translate
from ...core import AXES
from ...model import commands, line_edits
from ...model.project import camera_prior
from ..canvas import OUTLIER


class LinesMixin:
    """Lines on the canvas and in the inspector; their edits; auto-extraction."""

    def current_lines(self) -> dict[str, list]:
        p = self.controller.project
        return {a: list(p.vanishing_lines.get(a, [])) for a in AXES}

    def line_arrays(self) -> dict[str, np.ndarray]:
        """(N, 4) array of the lines of each axis; converted again only when they changed
        (comparing tuples is ~20x cheaper than converting 700 of them on every mouse move)."""
        out = {}
        for a, segs in self.current_lines().items():
            cached = self._line_cache.get(a)
            if cached is None or cached[0] != segs:
                cached = (segs, np.asarray(segs, float).reshape(-1, 4))
                self._line_cache[a] = cached
            out[a] = cached[1]
        return out

    def shown_outliers(self) -> list[tuple]:
        """Session outliers not back in the project (an undo may have restored them)."""
        if not self.session_outliers:
            return []
        present = {tuple(s) for segs in self.current_lines().values() for s in segs}
        seen, out = set(), []
        for s in self.session_outliers:
            if s not in present and s not in seen:
                seen.add(s)
                out.append(s)
        return out

    def _rejected(self) -> tuple[dict, dict]:
        """Residuals and rejected flags per axis from the current solution (when they match
        the lines shown)."""
        sol = self.controller.solution if self.controller else None
        residuals, rejected = {}, {}
        if sol is not None:
            lines = self.controller.project.vanishing_lines
            for a, vp in sol.vanishing_points.items():
                if len(vp.residuals_px) == len(lines.get(a, ())):
                    residuals[a] = np.asarray(vp.residuals_px, float)
                    rejected[a] = ~np.asarray(vp.inliers, bool)
        return residuals, rejected

    def _refresh_lines(self) -> None:
        if self.controller is None:
            return
        lines = self.line_arrays()
        outliers = self.shown_outliers()
        residuals, rejected = self._rejected()
        self.canvas.set_lines(lines, outliers, rejected)
        group_lines = dict(lines)
        group_lines[OUTLIER] = outliers
        self.inspector.set_lines(group_lines)
        self.inspector.set_residuals(residuals, rejected)
        if self.inspector.selected_refs() != sorted(self.canvas.selected):
            self.inspector.select(self.canvas.selected)

    def _refresh_solution(self) -> None:
        c = self.controller
        if c is None:
            return
        sol = c.solution
        residuals, rejected = self._rejected()
        self.canvas.set_lines(self.line_arrays(), self.shown_outliers(), rejected)
        self.inspector.set_residuals(residuals, rejected)
        self.canvas.set_solution(sol, c.project)
        self.camera_panel.update_from(c.project, sol, c.input_problems)
        self.geometry_item.set_content(sol, self.current_lines(), self.canvas.image_rect)
        self.geometry_panel.set_caption(sol)
        if self.docks["geometry"].isVisible():
            self._update_sphere()

    def _update_sphere(self) -> None:
        c = self.controller
        if c is None:
            return
        img = c.project.image
        self.geometry_panel.set_sphere(
            c.solution, self.current_lines(), self.shown_outliers(), img.width or 0, img.height or 0
        )

    def _split(self, refs):
        in_project = [(g, i) for g, i in refs if g in AXES]
        outliers = [self.canvas.segment(g, i) for g, i in refs if g == OUTLIER]
        return in_project, [tuple(float(x) for x in s) for s in outliers]

    def reassign(self, refs, axis: str) -> None:
        in_project, outliers = self._split(refs)
        n_before = len(self.controller.project.vanishing_lines.get(axis, []))
        moving = [r for r in in_project if r[0] != axis]
        if moving:
            self.apply(line_edits.reassign_lines(moving, axis))
        if outliers:
            self.apply(
                line_edits.use_outliers(
                    axis,
                    outliers,
                    translate("MainWindow", "Use {n} outlier line(s) as {axis}").format(
                        n=len(outliers), axis=axis
                    ),
                )
            )
        n_after = len(self.controller.project.vanishing_lines.get(axis, []))
        keep = [r for r in in_project if r[0] == axis]
        self.select(keep + [(axis, i) for i in range(n_before, n_after)])

    def mark_outliers(self, refs) -> None:
        in_project, _ = self._split(refs)
        if not in_project:
            return
        n = len(in_project)
        label = (
            translate("MainWindow", "Mark {n} lines as outliers").format(n=n)
            if n > 1
            else translate("MainWindow", "Mark 1 line as outlier")
        )
        self.apply(line_edits.mark_outliers(in_project, label))
        self.select([])

    def delete_lines(self, refs) -> None:
        in_project, outliers = self._split(refs)
        edits = []
        if outliers:
            edits.append(line_edits.forget_outliers(outliers))
        if in_project:
            edits.append(line_edits.remove_lines(in_project))
        if len(edits) == 1:
            self.apply(edits[0])
        elif edits:
            label = translate("MainWindow", "Delete {n} lines").format(
                n=len(in_project) + len(outliers)
            )
            self.apply(commands.compound(label, edits))
        self.select([])

    def select(self, refs) -> None:
        self.canvas.select(refs)
        self.inspector.select(self.canvas.selected)

    def _canvas_clicked(self, group: str, index: int) -> None:
        self.select([(group, index)] if group else [])

    def _endpoint_dragged(self, axis, index, segment, gesture) -> None:
        self.apply(commands.move_line(axis, index, segment, gesture=gesture))

    def _drag_finished(self) -> None:
        if self.controller is not None:
            self.controller.end_gesture()

    def _line_drawn(self, axis: str, segment) -> None:
        if self.apply(commands.add_line(axis, segment)):
            self.select([(axis, len(self.controller.project.vanishing_lines[axis]) - 1)])

    def _camera_change(self, changes: dict) -> None:
        self.apply(commands.set_camera(**changes))

    def _auto_run_from_menu(self) -> None:
        self.docks["auto"].show()
        self.docks["auto"].raise_()
        self.auto_panel.run()

    def run_auto_extract(self, params, axes) -> None:
        if self.controller is None or self.image_file is None:
            return
        self._auto_axes = list(axes)
        self.auto_panel.set_running(True)
        self.extractor.start(self.image_file, camera_prior(self.controller.project), params)

    def _auto_finished(self, result) -> None:
        self.auto_panel.show_result(result)
        if isinstance(result, Exception) or self.controller is None or not result.ok:
            return
        labels = np.asarray(result.labels, dtype=object)
        segs = np.asarray(result.segments, float).reshape(-1, 4)
        mini = (
            np.asarray(result.is_mini, bool)
            if len(result.is_mini) == len(segs)
            else np.zeros(len(segs), bool)
        )
        use = line_edits.use_auto_lines(result, self._auto_axes)
        rejected = segs[(labels == "outlier") & ~mini]
        if len(rejected):  # one undo step: the lines and the outliers the extraction found
            use = commands.compound(use.label, [use, line_edits.add_outliers(rejected)])
        if self.apply(use):
            self._refresh_lines()
