"""The camera panel: the solved camera with σ, the locks for known intrinsics, the
calibration mode, and the solver's warnings in plain words.

Values come from the latest Solution (camera frame and angles as in sv3dvision.core:
axis/tilt/swing in degrees, centre in world metres, Z up). A lock turns an estimated value
into a known one (``set_camera``), e.g. the focal length of a calibrated camera.
"""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from ..app.findings import problem_text
from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..core.propagation import sigmas
from ..core.report_dict import k_sigmas
from .formatting import UNKNOWN, is_number, num, shown, with_sigma
from .quantity_entry import DecimalSpinBox

MODES = (
    (
        "auto",
        QT_TRANSLATE_NOOP("CameraPanel", "Automatic"),
        QT_TRANSLATE_NOOP(
            "CameraPanel", "3-VP when the three VPs are finite and well conditioned, else 2-VP"
        ),
    ),
    (
        "3vp",
        QT_TRANSLATE_NOOP("CameraPanel", "3-VP"),
        QT_TRANSLATE_NOOP("CameraPanel", "Principal point = orthocentre of the VP triangle"),
    ),
    (
        "2vp",
        QT_TRANSLATE_NOOP("CameraPanel", "2-VP"),
        QT_TRANSLATE_NOOP(
            "CameraPanel",
            "Principal point at the image centre (or the locked one); focal from two VPs",
        ),
    ),
)
PROBLEMS_MIN_PX, PROBLEMS_MAX_PX = 40, 180  # the solver messages' box
MODE_USED = {
    "3vp": QT_TRANSLATE_NOOP("CameraPanel", "3-VP (orthocentre of the VP triangle)"),
    "2vp": QT_TRANSLATE_NOOP("CameraPanel", "2-VP (principal point assumed)"),
    "known": QT_TRANSLATE_NOOP("CameraPanel", "known intrinsics (locked)"),
}
ANGLE_NAMES = {
    "axis": QT_TRANSLATE_NOOP("CameraPanel", "Axis"),
    "tilt": QT_TRANSLATE_NOOP("CameraPanel", "Tilt"),
    "swing": QT_TRANSLATE_NOOP("CameraPanel", "Swing"),
}


def _spin(lo: float, hi: float, decimals: int, step: float) -> QDoubleSpinBox:
    s = DecimalSpinBox()  # . or , whatever the locale (a QDoubleSpinBox: 1.5 -> 15)
    s.setRange(lo, hi)
    s.setDecimals(decimals)
    s.setSingleStep(step)
    s.setKeyboardTracking(False)  # one command per finished edit, not per keystroke
    s.setAlignment(Qt.AlignRight)
    s.setMinimumWidth(70)  # below the size hint of the widest value: the dock may be narrow
    return s


def _value_label() -> QLabel:
    label = QLabel(UNKNOWN)
    label.setTextInteractionFlags(Qt.TextSelectableByMouse)
    label.setWordWrap(True)
    return label


def horizon_text(edges) -> str:
    """``"left 231.4 ± 3.2, right 235.0 ± 3.0 px"`` (heights at the photo's edges), or why not."""
    if edges is None or edges.v is None:
        if edges is not None and edges.reason:
            return translate("CameraPanel", "{unknown} ({reason})").format(
                unknown=UNKNOWN, reason=edges.reason
            )
        return UNKNOWN
    sig = edges.sigma if edges.sigma is not None else (None, None)
    left, right = (with_sigma(edges.v[k], sig[k], digits=1) for k in (0, 1))
    text = translate("CameraPanel", "left {left}, right {right} px").format(left=left, right=right)
    if edges.position != "crosses the image":
        text = translate("CameraPanel", "{text} ({position})").format(
            text=text, position=edges.position
        )
    return text


class CameraPanel(QWidget):
    """camera_change_requested(dict) : keyword arguments for ``commands.set_camera``."""

    camera_change_requested = Signal(dict)
    # "Use calibration…": the window asks for a camera profile and applies it (one undo step)
    use_calibration_requested = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self._updating = False
        self._solved_f = None
        self._solved_pp = None
        self._width = 0
        self._px_per_mm_exif = None
        self._exif_focal = None  # the EXIF focal length as a prior (core.focal_prior)

        self.mode = QComboBox()
        self.mode.setMinimumWidth(80)
        for i, (key, text, tip) in enumerate(MODES):
            self.mode.addItem(translate("CameraPanel", text), key)
            self.mode.setItemData(i, translate("CameraPanel", tip), Qt.ToolTipRole)
        self.mode.currentIndexChanged.connect(self._mode_changed)
        self.mode_used = QLabel(UNKNOWN)
        self.mode_used.setWordWrap(True)  # "3-VP (orthocentre of the VP triangle)": narrow docks

        self.focal = _value_label()
        self.focal_mm = _value_label()
        self.sensor_mm = _spin(0.0, 100.0, 2, 0.1)
        self.sensor_mm.setSpecialValueText(translate("CameraPanel", "unknown"))
        self.sensor_mm.setSuffix(" mm")
        self.sensor_mm.setToolTip(
            translate("CameraPanel", "Sensor width, to give the focal length in mm (0 = unknown)")
        )
        self.sensor_mm.valueChanged.connect(lambda _: self._show_focal_mm())
        self.lock_focal = QCheckBox(translate("CameraPanel", "known"))
        self.known_focal = _spin(1.0, 1e6, 2, 1.0)
        self.known_focal.setSuffix(" px")
        self.known_focal.setMinimumWidth(110)
        self.lock_focal.toggled.connect(self._focal_lock_toggled)
        self.known_focal.valueChanged.connect(self._focal_edited)

        self.pp = _value_label()
        self.lock_pp = QCheckBox(translate("CameraPanel", "known"))
        self.known_cx = _spin(-1e6, 1e6, 2, 1.0)
        self.known_cy = _spin(-1e6, 1e6, 2, 1.0)
        self.lock_pp.toggled.connect(self._pp_lock_toggled)
        self.known_cx.valueChanged.connect(self._pp_edited)
        self.known_cy.valueChanged.connect(self._pp_edited)

        self.k1 = _spin(-2.0, 2.0, 5, 0.001)
        self.k2 = _spin(-2.0, 2.0, 5, 0.001)
        self.k_sigma = QLabel(UNKNOWN)
        # a typed value is taken as exact: the σ of an estimate no longer applies
        self.k1.valueChanged.connect(lambda v: self._emit(k1=float(v), k_sigma=None))
        self.k2.valueChanged.connect(lambda v: self._emit(k2=float(v), k_sigma=None))

        self.angles = {k: _value_label() for k in ("axis", "tilt", "swing")}
        self.horizon = _value_label()
        self.horizon.setToolTip(
            translate(
                "CameraPanel",
                "Height of the horizon (the camera's eye level) where it crosses the "
                "photo's left and right edges, in undistorted pixels from the top "
                "row, with σ; the dotted lines on the photo are its 95 % band",
            )
        )
        self.centre = {k: _value_label() for k in "XYZ"}

        # the camera as a whole from a calibration, or the focal length from EXIF as a prior
        self.use_calibration = QPushButton(translate("CameraPanel", "Use calibration…"))
        self._calibration_tip = translate(
            "CameraPanel",
            "Use a camera profile written by 'sv3dvision calibrate': its focal length, "
            "principal point, k1 and k2 with their covariance, propagated",
        )
        self.use_calibration.setToolTip(self._calibration_tip)
        self.use_calibration.clicked.connect(self.use_calibration_requested)
        self.use_exif = QPushButton(translate("CameraPanel", "Use EXIF focal"))
        self.use_exif.setEnabled(False)
        self.use_exif.clicked.connect(self._use_exif_focal)

        intr = QGroupBox(translate("CameraPanel", "Intrinsics"))
        f = QFormLayout(intr)
        row = QHBoxLayout()
        row.addWidget(self.use_calibration)
        row.addWidget(self.use_exif)
        f.addRow(row)
        f.addRow(translate("CameraPanel", "Mode"), self.mode)
        f.addRow(translate("CameraPanel", "Used"), self.mode_used)
        f.addRow(translate("CameraPanel", "Focal length"), self.focal)
        f.addRow(translate("CameraPanel", "… in mm"), self.focal_mm)
        f.addRow(translate("CameraPanel", "Sensor width"), self.sensor_mm)
        row = QHBoxLayout()
        row.addWidget(self.lock_focal)
        row.addWidget(self.known_focal, 1)
        f.addRow(translate("CameraPanel", "Lock focal"), row)
        f.addRow(translate("CameraPanel", "Principal point"), self.pp)
        row = QHBoxLayout()
        row.addWidget(self.lock_pp)
        row.addWidget(self.known_cx, 1)
        row.addWidget(self.known_cy, 1)
        f.addRow(translate("CameraPanel", "Lock point"), row)
        f.addRow("k1", self.k1)
        f.addRow("k2", self.k2)
        f.addRow(translate("CameraPanel", "σ k1, k2"), self.k_sigma)

        orient = QGroupBox(translate("CameraPanel", "Orientation (degrees)"))
        f = QFormLayout(orient)
        for k, label in self.angles.items():
            f.addRow(translate("CameraPanel", ANGLE_NAMES[k]), label)
        f.addRow(translate("CameraPanel", "Horizon"), self.horizon)
        pos = QGroupBox(translate("CameraPanel", "Camera position (world frame, Z up)"))
        f = QFormLayout(pos)
        for k, label in self.centre.items():
            f.addRow(k, label)
        self.position_note = QLabel("")
        self.position_note.setWordWrap(True)
        f.addRow(self.position_note)

        probs = QGroupBox(translate("CameraPanel", "Solver messages"))
        v = QVBoxLayout(probs)
        self.problems = QListWidget()
        self.problems.setWordWrap(True)
        self.problems.setMinimumHeight(PROBLEMS_MIN_PX)
        # as tall as its messages (up to a limit, then it scrolls): an empty box must not
        # push the camera's values below the fold of a small screen
        self.problems.setSizePolicy(QSizePolicy.Preferred, QSizePolicy.Fixed)
        v.addWidget(self.problems)

        body = QWidget()
        layout = QVBoxLayout(body)
        layout.setContentsMargins(4, 4, 4, 4)
        # the solver's messages first: on a short screen they must not be below the fold
        for box in (probs, intr, orient, pos):
            layout.addWidget(box)
        layout.addStretch(1)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        scroll.setFrameShape(QScrollArea.NoFrame)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        outer = QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        outer.addWidget(scroll)

    # --- requests ------------------------------------------------------------------------
    def _emit(self, **changes) -> None:
        if not self._updating:
            self.camera_change_requested.emit(changes)

    def _use_exif_focal(self) -> None:
        prior = self._exif_focal
        if prior is not None:  # a prior with its σ, not a fact; replaces a profile
            self._emit(
                focal_px=float(prior.focal_px),
                focal_sigma_px=float(prior.sigma_px),
                focal_source="exif",
                profile=None,
            )

    def _mode_changed(self, _):
        self._emit(mode=self.mode.currentData())

    def _focal_lock_toggled(self, on: bool) -> None:
        self.known_focal.setEnabled(on)
        if self._updating:
            return
        if on:
            value = self.known_focal.value()
            if is_number(self._solved_f) and self._solved_f > 0:
                value = float(self._solved_f)
                self._set_quietly(self.known_focal, value)
            self._emit(focal_px=value)
        else:
            self._emit(focal_px=None)

    def _focal_edited(self, value: float) -> None:
        if self.lock_focal.isChecked():
            self._emit(focal_px=float(value))

    def _pp_lock_toggled(self, on: bool) -> None:
        self.known_cx.setEnabled(on)
        self.known_cy.setEnabled(on)
        if self._updating:
            return
        if on:
            if self._solved_pp is not None:
                self._set_quietly(self.known_cx, self._solved_pp[0])
                self._set_quietly(self.known_cy, self._solved_pp[1])
            self._emit(principal_point=(self.known_cx.value(), self.known_cy.value()))
        else:
            self._emit(principal_point=None)

    def _pp_edited(self, _):
        if self.lock_pp.isChecked():
            self._emit(principal_point=(self.known_cx.value(), self.known_cy.value()))

    def _set_quietly(self, widget, value) -> None:
        was = self._updating
        self._updating = True
        try:
            widget.setValue(value)
        finally:
            self._updating = was

    # --- display -------------------------------------------------------------------------
    def set_exif(self, exif, width: int, height: int = 0) -> None:
        """EXIF of the photo: its focal-plane resolution gives the focal length in mm, its
        focal length (with the photo's ``height``) a prior for "Use EXIF focal"."""
        self._width = width
        self._px_per_mm_exif = None
        if exif is not None and exif.focal_plane_px_per_mm:
            self._px_per_mm_exif = exif.focal_plane_px_per_mm[0]
        self._exif_focal = exif.focal_prior(width, height) if exif and width and height else None
        self.use_exif.setEnabled(self._exif_focal is not None)
        if self._exif_focal is not None:
            prior = self._exif_focal
            self.use_exif.setToolTip(
                translate(
                    "CameraPanel",
                    "Use the focal length of the photo's EXIF, {f} ± {s} px ({source}), as a "
                    "prior with its σ",
                ).format(f=num(prior.focal_px, 1), s=num(prior.sigma_px, 1), source=prior.source)
            )
        else:
            self.use_exif.setToolTip(
                translate("CameraPanel", "The photo's EXIF gives no focal length")
            )
        self._show_focal_mm()

    def _show_focal_mm(self) -> None:
        f = self._solved_f
        if not is_number(f):
            self.focal_mm.setText(UNKNOWN)
            return
        if self.sensor_mm.value() > 0 and self._width:
            self.focal_mm.setText(
                translate("CameraPanel", "{mm} mm (sensor width)").format(
                    mm=f"{f * self.sensor_mm.value() / self._width:.2f}"
                )
            )
        elif self._px_per_mm_exif:
            self.focal_mm.setText(
                translate("CameraPanel", "{mm} mm (EXIF focal plane)").format(
                    mm=f"{f / self._px_per_mm_exif:.2f}"
                )
            )
        else:
            self.focal_mm.setText(
                translate("CameraPanel", "{unknown} (needs the sensor width)").format(
                    unknown=UNKNOWN
                )
            )

    def update_from(self, project, solution, input_problems=()) -> None:
        """Show ``project``'s knowns and ``solution``'s camera (either may be None)."""
        self._updating = True
        try:
            self._update(project, solution, list(input_problems))
        finally:
            self._updating = False

    def _update(self, project, solution, input_problems) -> None:
        cam_known = project.camera if project is not None else None
        cam = solution.camera if solution is not None else None
        if cam_known is not None:
            self.mode.setCurrentIndex(max(0, self.mode.findData(cam_known.mode)))
            self.lock_focal.setChecked(cam_known.focal_px is not None)
            if cam_known.focal_px is not None:
                self.known_focal.setValue(cam_known.focal_px)
            self.lock_pp.setChecked(cam_known.principal_point is not None)
            if cam_known.principal_point is not None:
                self.known_cx.setValue(cam_known.principal_point[0])
                self.known_cy.setValue(cam_known.principal_point[1])
            self.k1.setValue(cam_known.k1)
            self.k2.setValue(cam_known.k2)
            ks = cam_known.k_sigma
            # a σ means the values were estimated (from the lines) and are propagated; typed
            # values have none and are taken as exact
            if ks and k_sigmas(ks, cam_known.k2)["k2_sigma"] is None:
                # k2 was not estimated but held at 0 (too little evidence)
                self.k_sigma.setText(
                    translate("CameraPanel", "{s1} (estimated); k2 held at 0").format(
                        s1=num(ks[0], 5)
                    )
                )
            elif ks:
                self.k_sigma.setText(
                    translate("CameraPanel", "{s1}, {s2} (estimated)").format(
                        s1=num(ks[0], 5), s2=num(ks[1], 5)
                    )
                )
            elif cam is not None and cam.k_sigma and not (cam_known.k1 or cam_known.k2):
                # no lens given: the solver measured it on the photo (model.lens)
                self.k_sigma.setText(
                    translate(
                        "CameraPanel", "k1 {k1} ± {s1}, k2 {k2} ± {s2} (measured on the photo)"
                    ).format(
                        k1=num(cam.k1, 4),
                        s1=num(cam.k_sigma[0], 4),
                        k2=num(cam.k2, 4),
                        s2=num(cam.k_sigma[1], 4),
                    )
                )
            else:
                self.k_sigma.setText(
                    translate("CameraPanel", "— (entered: exact)")
                    if (cam_known.k1 or cam_known.k2)
                    else translate("CameraPanel", "— (no distortion)")
                )
            self.k_sigma.setToolTip(
                translate(
                    "CameraPanel",
                    "σ of k1, k2 when they were estimated from the lines (propagated into "
                    "every result); values typed in are taken as exact",
                )
            )
            profile = cam_known.profile
            self.use_calibration.setToolTip(
                translate(
                    "CameraPanel", "In use: the camera profile {path} (SHA-256 {sha})"
                ).format(path=profile.path, sha=profile.sha256)
                if profile is not None
                else self._calibration_tip
            )
        self.known_focal.setEnabled(self.lock_focal.isChecked())
        self.known_cx.setEnabled(self.lock_pp.isChecked())
        self.known_cy.setEnabled(self.lock_pp.isChecked())
        if cam is not None:
            si = sigmas(cam.cov_intrinsics)
            sa = sigmas(cam.cov_angles)
            self._solved_f = cam.f
            self._solved_pp = (cam.cx, cam.cy)
            used = MODE_USED.get(cam.mode)
            self.mode_used.setText(translate("CameraPanel", used) if used else cam.mode)
            self.focal.setText(with_sigma(cam.f, si[0], "px"))
            cx, cy = with_sigma(cam.cx, si[1], digits=1), with_sigma(cam.cy, si[2], digits=1)
            self.pp.setText(translate("CameraPanel", "{cx}, {cy} px").format(cx=cx, cy=cy))
            for (k, label), value, s in zip(self.angles.items(), cam.angles, sa):
                label.setText(with_sigma(value, s, "deg"))
            self.horizon.setText(horizon_text(cam.horizon_edges))
            if cam.C is not None:
                sc = sigmas(cam.cov_C) if cam.cov_C is not None else [None] * 3
                for (k, label), value, s in zip(self.centre.items(), cam.C, sc):
                    label.setText(shown(value, s, "m"))
                self.position_note.setText("")
            else:
                for label in self.centre.values():
                    label.setText(UNKNOWN)
                self.position_note.setText(
                    translate(
                        "CameraPanel",
                        "Unknown until a reference distance (or two known points) gives the scale.",
                    )
                )
        else:
            self._solved_f = self._solved_pp = None
            self.mode_used.setText(UNKNOWN)
            for label in (
                self.focal,
                self.pp,
                *self.angles.values(),
                *self.centre.values(),
                self.horizon,
            ):
                label.setText(UNKNOWN)
            self.position_note.setText("")
        # unlocked fields show the solved values, so a lock starts from them
        if cam is not None and not self.lock_focal.isChecked():
            self.known_focal.setValue(cam.f)
        if cam is not None and not self.lock_pp.isChecked():
            self.known_cx.setValue(cam.cx)
            self.known_cy.setValue(cam.cy)
        self._show_focal_mm()
        self.problems.clear()
        problems = list(input_problems) + (list(solution.problems) if solution is not None else [])
        if not problems and cam is not None:
            item = QListWidgetItem(
                translate("CameraPanel", "✓ The camera is calibrated; no warnings.")
            )
            item.setForeground(QColor(60, 160, 60))
            self.problems.addItem(item)
        for p in problems:
            icon = "✖" if p.severity == "error" else "⚠"
            item = QListWidgetItem(
                translate("CameraPanel", "{icon} {message}").format(
                    icon=icon, message=problem_text(p)
                )
            )
            item.setForeground(
                QColor(210, 60, 50) if p.severity == "error" else QColor(200, 140, 0)
            )
            item.setToolTip(f"{p.code}" + (f" ({p.where})" if p.where else ""))
            self.problems.addItem(item)
        self._fit_problems()

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        self._fit_problems()  # the messages wrap again at the new width

    def _fit_problems(self) -> None:
        """The messages' box as tall as its rows (word-wrapped at its width), between
        :data:`PROBLEMS_MIN_PX` and :data:`PROBLEMS_MAX_PX`."""
        rows = sum(max(self.problems.sizeHintForRow(i), 0) for i in range(self.problems.count()))
        frame = 2 * self.problems.frameWidth() + 6
        self.problems.setFixedHeight(max(PROBLEMS_MIN_PX, min(PROBLEMS_MAX_PX, rows + frame)))
