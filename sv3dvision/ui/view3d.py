"""The embedded 3-D view (pyvistaqt.QtInteractor) of the solved scene.

Integration API
---------------
``view = View3D(controller)`` is a QWidget for a QDockWidget; it follows the controller (it
rebuilds the scene after every solve). ``view.set_image(rgb)`` gives it the photo
((H, W, 3) uint8 RGB) for the textured camera frustum and faces. Slots:
``set_highlight(ids)`` (the table's selection), ``select_point(name)``,
``set_live(points, values)`` (positions and values while a point is dragged, from
:class:`sv3dvision.ui.measure_tools.MeasureTools`' ``livePoints``/``liveValues``) and
``set_mode("wireframe" | "shaded" | "textured")``; ``detach()`` before the window closes.
``view.pointPicked(str)`` is emitted when a 3-D point is clicked (select it in the table
and on the canvas). Views: ``look("X" | "Y" | "Z" | "-X" | "-Y" | "camera" | "overview")``.

QtInteractor needs a real (or virtual, Xvfb) X display; it does not render with
``QT_QPA_PLATFORM=offscreen``. The scene itself is built by :mod:`.scene3d`, which renders
anywhere.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QTimer, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QHBoxLayout,
    QLabel,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..model.controller import Change, Controller
from . import scene3d

PICK_TOLERANCE_PX = 12.0  # how near (screen px) a click must be to a point to pick it
# A rebuild costs ~0.7 s on software GL: requests within this delay merge into one, and
# none runs while ``hold()`` says the user is dragging or a solve is in flight.
REBUILD_DELAY_MS = 120


class View3D(QWidget):
    """The 3-D view dock content (see the module doc)."""

    pointPicked = Signal(str)

    def __init__(
        self,
        controller: Controller,
        image: np.ndarray | None = None,
        parent=None,
        *,
        after_solve: bool = True,
    ):
        """``after_solve``: rebuild by itself after each solve (and a new project). The main
        window passes False: its faces step, which runs after every accepted solve, asks for
        the one rebuild with the faces proposed for that solve (two rebuilds otherwise, and a
        third of the scene not solved yet at start-up)."""
        super().__init__(parent)
        from pyvistaqt import QtInteractor  # imported here: needs a display

        self.controller = controller
        self.image = image
        self.mode = "textured"
        self.highlight: set[str] = set()
        self.selected_point: str | None = None
        self.show_faces = True
        self._live_points = None
        self._live_values = None
        self._first = True
        self._view = "overview"
        self._looked = None  # the camera as look() left it (refit while the user has not moved it)
        self.hold = None  # callable -> True while a rebuild must wait (the main window's drag)
        self.faces = "propose"  # or the list of core.faces.Face confirmed by the user
        self._stale = False
        self.after_solve = after_solve
        self.builds = 0  # scenes built (a start-up builds one: tests count them)
        self.items: list = []
        self.actors: dict = {}
        self._point_names: list = []
        self.plotter = QtInteractor(self)
        self.plotter.set_background("white")
        self.plotter.enable_anti_aliasing("fxaa")  # cheap: SSAA costs 0.4 s a frame in software GL

        bar = QHBoxLayout()
        bar.setContentsMargins(2, 2, 2, 2)
        self.mode_box = QComboBox(self)
        for m in scene3d.MODES:  # the text translated, the mode in the item's data
            self.mode_box.addItem(translate("View3D", m), m)
        self.mode_box.setCurrentIndex(scene3d.MODES.index(self.mode))
        self.mode_box.currentIndexChanged.connect(
            lambda i: self.set_mode(scene3d.MODES[i]) if i >= 0 else None
        )
        bar.addWidget(QLabel(translate("View3D", "Mode"), self))
        bar.addWidget(self.mode_box)
        self.buttons = {}
        for name, text, tip in (
            (
                "overview",
                translate("View3D", "Overview"),
                translate("View3D", "From behind the camera"),
            ),
            (
                "camera",
                translate("View3D", "Camera"),
                translate("View3D", "From the camera: the photo lines up with the 3-D scene"),
            ),
            ("X", "X", translate("View3D", "Along X")),
            ("Y", "Y", translate("View3D", "Along Y")),
            ("Z", "Z", translate("View3D", "From above")),
        ):
            b = QToolButton(self)
            b.setText(text)
            b.setToolTip(tip)
            b.clicked.connect(lambda _=False, n=name: self.look(n))
            bar.addWidget(b)
            self.buttons[name] = b
        self.faces_box = QCheckBox(translate("View3D", "Planes"), self)
        self.faces_box.setChecked(self.show_faces)
        self.faces_box.setToolTip(
            translate("View3D", "floor, walls and measured polygons reconstructed from the photo")
        )
        self.faces_box.toggled.connect(self._set_faces)
        bar.addWidget(self.faces_box)
        bar.addStretch(1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addLayout(bar)
        layout.addWidget(self.plotter.interactor, 1)

        self.plotter.track_click_position(self._clicked, side="left", viewport=False)
        self._unsubscribe = controller.subscribe(self._on_change)
        # coalesce bursts of changes (a drag) into one rebuild, after the burst
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(REBUILD_DELAY_MS)
        self._timer.timeout.connect(self._rebuild_when_idle)
        self._first_scene()

    # --- inputs ------------------------------------------------------------------------------
    def request_rebuild(self) -> None:
        """Rebuild soon: merged with other requests, deferred while ``hold()`` is true and
        while the view is hidden (a tabbed-away dock costs nothing)."""
        self._timer.start()

    @property
    def rebuild_pending(self) -> bool:
        """A rebuild is waiting on its timer (merging a burst of requests)."""
        return self._timer.isActive()

    def detach(self) -> None:
        """Stop following the controller and drop a pending rebuild (the window closes)."""
        self._timer.stop()
        self._unsubscribe()

    def _rebuild_when_idle(self) -> None:
        if self.hold is not None and self.hold():
            self._timer.start()
            return
        if not self.isVisible():
            self._stale = True
            return
        self.rebuild()

    def showEvent(self, event) -> None:
        super().showEvent(event)
        if self._stale:
            self._timer.start()

    def _on_change(self, controller: Controller, change: Change) -> None:
        if change.kind in ("solved", "project"):
            self._live_points = self._live_values = None
            if self.after_solve:
                self._timer.start()

    def _first_scene(self) -> None:
        """The scene of a new document: built now when it is solved; else after its solve
        (by the owner when ``after_solve`` is False; the view is empty meanwhile)."""
        if not self.controller.solution_stale:
            self.rebuild()
        elif self.after_solve:
            self._timer.start()
        else:
            self.plotter.clear_actors()
            self.items, self.actors, self._point_names = [], {}, []

    def set_controller(self, controller: Controller, image: np.ndarray | None = None) -> None:
        """Show another document (the main window makes one controller per document)."""
        self._unsubscribe()
        self.controller = controller
        self._unsubscribe = controller.subscribe(self._on_change)
        self.image = image
        self.highlight, self.selected_point = set(), None
        self._live_points = self._live_values = None
        self._first = True
        self._first_scene()

    def set_image(self, image: np.ndarray | None) -> None:
        self.image = image
        self.rebuild()

    def set_mode(self, mode: str) -> None:
        if mode not in scene3d.MODES:
            raise ValueError(f"unknown mode {mode!r}")
        self.mode = mode
        if self.mode_box.currentData() != mode:
            self.mode_box.setCurrentIndex(scene3d.MODES.index(mode))
        self.rebuild()

    def _set_faces(self, on: bool) -> None:
        self.show_faces = bool(on)
        self.rebuild()

    def set_highlight(self, ids) -> None:
        self.highlight = set(ids)
        self._timer.start()

    def select_point(self, name: str | None) -> None:
        self.selected_point = name
        self._timer.start()

    def set_live(self, points: dict | None = None, values: dict | None = None) -> None:
        if points is not None:
            self._live_points = points
        if values is not None:
            self._live_values = values
        self._timer.start()

    # --- scene ---------------------------------------------------------------------------------
    def rebuild(self) -> None:
        """Build the scene anew (textures are cached) and keep the viewpoint."""
        p = self.plotter
        cam_state = None if self._first else p.camera_position
        p.clear_actors()
        p.remove_all_lights() if hasattr(p, "remove_all_lights") else None
        p.enable_lightkit()
        self.builds += 1
        self.items = scene3d.build_scene(
            self.controller.project,
            self.controller.solution,
            self.image,
            self.mode,
            highlight=self.highlight,
            selected_point=self.selected_point,
            faces=self.faces if self.show_faces else None,
            values=self._live_values,
            points_xyz=self._live_points,
        )
        self.actors = scene3d.show_scene(p, self.items, self.mode)
        self._point_names = list(
            self._live_points or scene3d.solved_points(self.controller.solution)
        )
        if cam_state is None:
            self._first = False
            self.look(self._view)
        elif self._untouched_overview():
            self.look("overview")  # frame the scene as it is now (it was built before a solve)
        else:
            p.camera_position = cam_state
            self._camera_overlay()
        self._stale = False
        p.render()

    def _camera_overlay(self) -> None:
        """Seen from the camera, the photo on its image plane is half transparent so the
        3-D points can be checked against it."""
        actor = self.actors.get("camera_image")
        if actor is not None and hasattr(actor, "GetProperty"):
            actor.GetProperty().SetOpacity(0.45 if self._view == "camera" else 1.0)

    def look(self, view: str) -> None:
        """``"overview"``, ``"camera"``, or an axis ``"X"``, ``"Y"``, ``"Z"``, ``"-X"``..."""
        sol = self.controller.solution
        self._view = view
        if view == "camera":
            if sol is None or sol.camera is None or sol.camera.C is None:
                return
            scene3d.view_from_camera(self.plotter, sol)
        elif view == "overview":
            scene3d.view_overview(self.plotter, sol, scene3d.model_points(self.items))
        else:
            scene3d.view_along_axis(self.plotter, view, sol)
        self._camera_overlay()
        self._looked = self._camera_state()
        self.plotter.render()

    def _camera_state(self) -> np.ndarray:
        c = self.plotter.camera
        return np.concatenate([c.position, c.focal_point, c.up, [c.view_angle, c.parallel_scale]])

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        # the dock is laid out after the first view was framed (and resized later): frame
        # the overview again for the new shape, unless the user has moved the camera since
        if self._untouched_overview():
            QTimer.singleShot(0, self._refit_overview)

    def _untouched_overview(self) -> bool:
        """The overview as framed by :meth:`look`, not moved by the user since."""
        looked = self._looked
        return (
            self._view == "overview"
            and looked is not None
            and np.allclose(self._camera_state(), looked)
        )

    def _refit_overview(self) -> None:
        if self._untouched_overview():
            self.look("overview")

    # --- picking -------------------------------------------------------------------------------
    def point_at(self, x: float, y: float) -> str | None:
        """The 3-D point drawn nearest to display position ``(x, y)`` (VTK display
        coordinates: pixels from the bottom-left) within :data:`PICK_TOLERANCE_PX`."""
        X = self._live_points or scene3d.solved_points(self.controller.solution)
        if not X:
            return None
        ren = self.plotter.renderer
        best, best_d = None, PICK_TOLERANCE_PX * self.devicePixelRatioF()
        for name, xyz in X.items():
            ren.SetWorldPoint(*xyz, 1.0)
            ren.WorldToDisplay()
            dx, dy, dz = ren.GetDisplayPoint()
            if not 0.0 <= dz <= 1.0:
                continue  # behind the viewpoint
            d = float(np.hypot(dx - x, dy - y))
            if d < best_d:
                best, best_d = name, d
        return best

    def display_position(self, name: str) -> tuple[float, float] | None:
        """Display coordinates of point ``name`` (for tests and tooltips)."""
        X = self._live_points or scene3d.solved_points(self.controller.solution)
        if name not in X:
            return None
        ren = self.plotter.renderer
        ren.SetWorldPoint(*X[name], 1.0)
        ren.WorldToDisplay()
        x, y, _ = ren.GetDisplayPoint()
        return (x, y)

    def _clicked(self, *_args) -> None:
        x, y = self.plotter.iren.get_event_position()
        name = self.point_at(x, y)
        if name is not None:
            self.selected_point = name
            self.pointPicked.emit(name)
            self._timer.start()

    def closeEvent(self, event) -> None:
        self._unsubscribe()
        self.plotter.close()
        super().closeEvent(event)


# the view modes (scene3d.MODES) as shown in the mode box
_MODE_NAMES = (
    QT_TRANSLATE_NOOP("View3D", "wireframe"),
    QT_TRANSLATE_NOOP("View3D", "shaded"),
    QT_TRANSLATE_NOOP("View3D", "textured"),
)
