"""The planar faces: proposed from each accepted solve (merged over a burst, never each
move of a drag), ticked in the Faces panel, recorded in the project as one undoable edit,
and handed to the 3-D view.

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`.
"""

from __future__ import annotations

import numpy as np


class FacesMixin:
    """Proposed and recorded faces, and the Faces panel."""

    def _schedule_scene(self) -> None:
        self._scene_timer.start()

    def _scene_idle(self) -> None:
        """After an accepted solve (merged over a burst): the proposed faces, then the 3-D
        view (which waits the same way on its own timer)."""
        if self._interaction_busy():
            self._scene_timer.start()
            return
        proposals, why = self._proposed_faces()
        self.faces_panel.set_faces(proposals, why, recorded=self._recorded_faces(proposals))

    def _recorded_faces(self, proposals: list | None = None) -> list:
        """The project's own faces as core Faces (empty without a metric solution);
        ``proposals``: today's, when already computed."""
        c = self.controller
        sol = c.solution if c is not None else None
        if sol is None or not sol.ok or not c.project.faces:
            return []
        from ...io.export_scene import project_faces

        return project_faces(c.project, sol, proposals)

    def _face_specs(self, faces: list) -> list:
        """FaceSpecs recording core Faces of the Faces panel: a recorded face as it is, a
        polygon of points as its points, the floor or a wall as a proposal kept by its id."""
        from ...model.project import FaceSpec

        old = {f.id: f for f in self.controller.project.faces}
        return [
            old.get(f.id)
            or (FaceSpec(f.id, tuple(f.points)) if f.points else FaceSpec(f.id, (), proposal=True))
            for f in faces
        ]

    def _record_faces(self, faces: list) -> None:
        """Record the faces the user ticked in the project (one undoable edit)."""
        from ...model.commands import ModelError, confirm_faces

        c = self.controller
        specs = self._face_specs(faces)
        label = "Confirm faces" if specs else "Clear recorded faces"
        try:
            c.apply(confirm_faces(specs, label))
        except ModelError as err:
            self.prompts.error(f"Cannot record the faces: {err}")
        self._schedule_scene()

    def _proposed_faces(self) -> tuple[list, str]:
        c = self.controller
        sol = c.solution if c is not None else None
        if sol is None or not sol.ok:
            return [], "no solution yet" if sol is None else "the project does not solve"
        if sol.camera is None or sol.camera.C is None:
            return [], "no camera position yet: add a reference distance"
        from ...core.problems import GeometryError
        from ...io.export_scene import default_faces

        try:
            return default_faces(c.project, sol), ""
        except (GeometryError, ValueError, np.linalg.LinAlgError) as err:
            return [], f"no face can be proposed: {err}"

    def _faces_changed(self) -> None:
        if self.view3d is not None:
            self.view3d.faces = self.faces_panel.confirmed()
            self.view3d.request_rebuild()
