"""Automatic line extraction in a worker thread, and its parameter panel.

:func:`sv3dvision.core.auto.analyze_image` runs on a QThread (decoding the photo included),
so the window stays responsive. The core offers no progress callback and no way to stop
it midway, so progress is shown as a busy bar with the elapsed time, and Cancel *abandons*
the run: the window is free at once and the result, when it comes (about a second later),
is dropped. The parameters show the values the last run chose automatically; any of them
can be set by hand and the extraction re-run (semi-automatic mode for cluttered scenes).
"""
from __future__ import annotations

import time
from dataclasses import fields

from PySide6.QtCore import QObject, QThread, QTimer, Signal
from PySide6.QtWidgets import (QCheckBox, QDoubleSpinBox, QFormLayout, QGroupBox, QHBoxLayout,
                               QLabel, QProgressBar, QPushButton, QVBoxLayout, QWidget)

from ..core import AXES
from ..core.auto import AutoParams, analyze_image

# (field, label, decimals, minimum, maximum, tooltip)
PARAMETERS = (
    ("min_length_px", "Minimum segment length", 1, 2.0, 1000.0, "Shorter segments are ignored (px)"),
    ("merge_angle_deg", "Merge: slope tolerance", 2, 0.01, 20.0, "Collinear pieces are joined within this angle (°)"),
    ("merge_dist_px", "Merge: orthogonal distance", 2, 0.01, 50.0, "… and this distance from each other's line (px)"),
    ("merge_gap_px", "Merge: largest gap", 1, 0.0, 1000.0, "… and this gap along the line (px)"),
    ("inlier_sigma_px", "Clustering: endpoint σ", 2, 0.01, 20.0, "Endpoint σ behind the adaptive inlier threshold (px)"),
    ("inlier_min_angle_deg", "Clustering: min. inlier angle", 2, 0.01, 20.0, "Floor of the inlier angle threshold (°)"),
    ("support_length_px", "Direction support length", 1, 1.0, 5000.0, "A direction needs two segments at least this long (px)"),
    ("max_side", "Detection resolution", 0, 200.0, 20000.0, "Segments are detected on the pyramid level whose longer side is at most this (px)"),
    ("n_samples", "Triplet search samples", 0, 10.0, 10000.0, "Minimal samples of the orthogonal-triplet search"),
)
INTEGER_FIELDS = {"max_side", "n_samples"}
# only the ones the core still has (it is being tuned): a renamed field drops out, not the GUI
PARAMETERS = tuple(p for p in PARAMETERS if p[0] in {f.name for f in fields(AutoParams)})


class _AutoThread(QThread):
    """One extraction: decode the photo, analyse it, hand the AutoResult back."""

    result_ready = Signal(int, object)

    def __init__(self, run_id: int, image_file, prior, params, parent=None):
        super().__init__(parent)
        self.run_id, self.image_file, self.prior, self.params = run_id, image_file, prior, params

    def run(self) -> None:
        try:
            gray = self.image_file.gray()
            result = analyze_image(gray, self.prior, self.params)
        except Exception as err:  # reported in the panel, never a crash of the window
            result = err
        self.result_ready.emit(self.run_id, result)


class AutoExtractor(QObject):
    """Runs extractions one at a time; finished(AutoResult | Exception) for the latest run."""

    started = Signal()
    finished = Signal(object)
    cancelled = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self._run_id = 0
        self._active: int | None = None
        self._threads: list[_AutoThread] = []
        self.started_at = 0.0

    @property
    def running(self) -> bool:
        return self._active is not None

    def start(self, image_file, prior, params: AutoParams) -> None:
        self._run_id += 1
        self._active = self._run_id
        self.started_at = time.perf_counter()
        thread = _AutoThread(self._run_id, image_file, prior, params)
        thread.result_ready.connect(self._on_result)
        thread.finished.connect(lambda t=thread: self._reap(t))
        self._threads.append(thread)
        thread.start()
        self.started.emit()

    def cancel(self) -> None:
        if self._active is not None:
            self._active = None  # its result will be dropped
            self.cancelled.emit()

    def _on_result(self, run_id: int, result) -> None:
        if run_id != self._active:
            return
        self._active = None
        self.finished.emit(result)

    def _reap(self, thread: _AutoThread) -> None:
        if thread in self._threads:
            self._threads.remove(thread)
        thread.deleteLater()

    def shutdown(self) -> None:
        """Abandon the current run and wait for every thread to end (closing the window)."""
        self._active = None
        for t in list(self._threads):
            t.wait()
            self._reap(t)

    def wait(self, timeout_s: float = 60.0) -> bool:
        from PySide6.QtCore import QCoreApplication
        end = time.perf_counter() + timeout_s
        while self.running and time.perf_counter() < end:
            QCoreApplication.processEvents()
            QThread.msleep(5)
        return not self.running


class AutoExtractPanel(QWidget):
    """Parameters (automatic values shown, each can be set by hand), Run / Cancel, progress.

    run_requested(AutoParams, list[str]) : extract and replace the lines of these axes.
    """

    run_requested = Signal(object, list)
    cancel_requested = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.spins: dict[str, QDoubleSpinBox] = {}
        self.by_hand: dict[str, QCheckBox] = {}
        box = QGroupBox("Parameters (tick to set by hand)")
        form = QFormLayout(box)
        for name, label, decimals, lo, hi, tip in PARAMETERS:
            spin = QDoubleSpinBox()
            spin.setRange(lo, hi)
            spin.setDecimals(decimals)
            spin.setEnabled(False)
            spin.setSpecialValueText("")
            spin.setToolTip(tip)
            check = QCheckBox()
            check.setToolTip("Set by hand (unticked: chosen automatically)")
            check.toggled.connect(spin.setEnabled)
            row = QHBoxLayout()
            row.addWidget(check)
            row.addWidget(spin, 1)
            form.addRow(label, row)
            self.spins[name], self.by_hand[name] = spin, check
        self.distortion = QCheckBox("Estimate lens distortion (k1, k2)")
        self.distortion.setChecked(True)
        form.addRow(self.distortion)

        axes_row = QHBoxLayout()
        axes_row.addWidget(QLabel("Replace the lines of"))
        self.axes = {}
        for a in AXES:
            c = QCheckBox(a)
            c.setChecked(True)
            axes_row.addWidget(c)
            self.axes[a] = c
        axes_row.addStretch(1)

        self.run_button = QPushButton("Extract lines automatically")
        self.run_button.clicked.connect(self._run)
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel_requested.emit)
        buttons = QHBoxLayout()
        buttons.addWidget(self.run_button, 1)
        buttons.addWidget(self.cancel_button)
        self.progress = QProgressBar()
        self.progress.setRange(0, 1)
        self.progress.setValue(0)
        self.progress.setTextVisible(False)
        self.status = QLabel("Not run yet.")
        self.status.setWordWrap(True)
        self._timer = QTimer(self)
        self._timer.setInterval(100)
        self._timer.timeout.connect(self._tick)
        self._started = 0.0

        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(box)
        layout.addLayout(axes_row)
        layout.addLayout(buttons)
        layout.addWidget(self.progress)
        layout.addWidget(self.status)
        layout.addStretch(1)

    def params(self) -> AutoParams:
        """The parameters to run with: the ticked ones as set, the others automatic."""
        p = AutoParams(distortion=self.distortion.isChecked())
        for name, spin in self.spins.items():
            if self.by_hand[name].isChecked():
                value = spin.value()
                setattr(p, name, int(round(value)) if name in INTEGER_FIELDS else float(value))
        return p

    def _run(self) -> None:
        axes = [a for a, c in self.axes.items() if c.isChecked()]
        if axes:
            self.run_requested.emit(self.params(), axes)

    def set_running(self, running: bool) -> None:
        self.run_button.setEnabled(not running)
        self.cancel_button.setEnabled(running)
        if running:
            self.progress.setRange(0, 0)  # busy: the core reports no fractional progress
            self._started = time.perf_counter()
            self._timer.start()
            self.status.setText("Extracting…")
        else:
            self._timer.stop()
            self.progress.setRange(0, 1)
            self.progress.setValue(0)

    def _tick(self) -> None:
        self.status.setText(f"Extracting… {time.perf_counter() - self._started:.1f} s")

    def show_result(self, result) -> None:
        """Show the automatic values a run used and what it found."""
        self.set_running(False)
        if isinstance(result, Exception):
            self.status.setText(f"The extraction failed unexpectedly: {result}")
            return
        for name, spin in self.spins.items():
            value = result.params.get(name)
            if value is not None and not self.by_hand[name].isChecked():
                spin.setValue(float(value))
        c = result.counts or {}
        per = ", ".join(f"{a} {c.get(a, 0)}" for a in AXES)
        lines = [f"Found {per}; outliers {c.get('outlier', c.get('outliers', 0))} "
                 f"(of {c.get('merged', c.get('raw', 0))} segments) in {result.timings.get('total', 0):.2f} s."]
        for p in result.problems:
            lines.append(("✖ " if p.severity == "error" else "⚠ ") + p.message)
        self.status.setText("\n".join(lines))

    def show_cancelled(self) -> None:
        self.set_running(False)
        self.status.setText("Cancelled; the lines were not changed.")
