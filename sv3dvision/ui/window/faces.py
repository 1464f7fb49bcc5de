"""The planar faces: proposed from each accepted solve (merged over a burst, never each
move of a drag), ticked in the Faces panel, recorded in the project as one undoable edit,
and handed to the 3-D view.

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

from ...app.translate import translate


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
            self.prompts.error(
                translate("MainWindow", "Cannot record the faces: {reason}").format(reason=err)
            )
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

    # --- renaming and deleting a recorded face (the Faces panel's context menu) ---------------
    def _faces_context_menu(self, pos) -> None:
        item = self.faces_panel.list.itemAt(pos)
        if item is None:
            return
        menu = self.face_menu(item.data(Qt.UserRole))
        if menu is not None:
            self._faces_menu = menu  # kept alive while it shows
            menu.popup(self.faces_panel.list.viewport().mapToGlobal(pos))

    def face_menu(self, fid: str):
        """The context menu of face ``fid`` (None for a proposal, which is only ticked or
        unticked: its id names what it is built from)."""
        from PySide6.QtWidgets import QMenu

        recorded = {f.id: f for f in self.controller.project.faces}
        face = recorded.get(fid)
        if face is None or face.proposal:
            return None
        menu = QMenu(self.faces_panel)
        menu.addSection(fid)
        menu.addAction(translate("FacesPanel", "Rename…"), lambda: self.rename_face(fid))
        menu.addAction(translate("FacesPanel", "Delete"), lambda: self.delete_face(fid))
        return menu

    def rename_face(self, fid: str, new: str | None = None) -> bool:
        """Rename recorded face ``fid`` (asked when ``new`` is None): one undo step."""
        from ...model.commands import ModelError, rename_face

        taken = {f.id for f in self.controller.project.faces} | {
            f.id for f in self.faces_panel.faces
        }
        if new is None:
            new = self.prompts.new_name(
                translate("FacesPanel", "Name of face {name}:").format(name=fid),
                fid,
                taken - {fid},
            )
        new = (new or "").strip()
        if not new or new == fid:
            return False
        if new in taken:
            self.prompts.error(
                translate("FacesPanel", 'There is already a face "{name}".').format(name=new)
            )
            return False
        try:
            self.controller.apply(rename_face(fid, new))
        except ModelError as err:
            self.prompts.error(str(err))
            return False
        self._schedule_scene()
        return True

    def delete_face(self, fid: str) -> bool:
        """Delete recorded face ``fid`` (one undo step; its points stay)."""
        from ...model.commands import ModelError, remove_face

        try:
            self.controller.apply(remove_face(fid))
        except ModelError as err:
            self.prompts.error(str(err))
            return False
        self.statusBar().showMessage(
            translate("FacesPanel", "face {name} deleted (Undo brings it back)").format(name=fid),
            8000,
        )
        self._schedule_scene()
        return True
