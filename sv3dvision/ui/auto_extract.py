"""Automatic line extraction in a worker thread, and its parameter panel.

:func:`sv3dvision.core.auto.analyze_image` runs on a QThread (decoding the photo included),
so the window stays responsive. The core reports each finished stage through its
``progress`` callback; the panel shows the fraction and what runs next. Cancel sets a flag
the callback returns, so the worker stops at the next stage boundary (the longest stage,
segment detection on a 3008x2000 photo, takes ~0.1 s) and its thread ends; its result is
never applied, and the window is free at once. The parameters show the values the last run chose automatically; any of them
can be set by hand and the extraction re-run (semi-automatic mode for cluttered scenes).
"""

from __future__ import annotations

import time
from dataclasses import fields

from PySide6.QtCore import QObject, QThread, QTimer, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from ..app.findings import problem_text
from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..core import AXES
from ..core.auto import STAGE_DONE, AutoParams, analyze_image
from .quantity_entry import DecimalSpinBox

# what runs once a stage has finished (the core names the finished stage)
NEXT_STEP = {
    "segments": QT_TRANSLATE_NOOP("AutoExtract", "Merging collinear segments"),
    "merging": QT_TRANSLATE_NOOP("AutoExtract", "Finding the three directions"),
    "clustering": QT_TRANSLATE_NOOP("AutoExtract", "Estimating the lens distortion"),
    "distortion": QT_TRANSLATE_NOOP("AutoExtract", "Fitting the vanishing points"),
    "vps": QT_TRANSLATE_NOOP("AutoExtract", "Calibrating the camera"),
    "calibration": QT_TRANSLATE_NOOP("AutoExtract", "Finishing"),
    "done": QT_TRANSLATE_NOOP("AutoExtract", "Done"),
}

# (field, label, decimals, minimum, maximum, tooltip)
PARAMETERS = (
    (
        "min_length_px",
        QT_TRANSLATE_NOOP("AutoExtract", "Minimum segment length"),
        1,
        2.0,
        1000.0,
        QT_TRANSLATE_NOOP("AutoExtract", "Shorter segments are ignored (px)"),
    ),
    (
        "merge_angle_deg",
        QT_TRANSLATE_NOOP("AutoExtract", "Merge: slope tolerance"),
        2,
        0.01,
        20.0,
        QT_TRANSLATE_NOOP("AutoExtract", "Collinear pieces are joined within this angle (°)"),
    ),
    (
        "merge_dist_px",
        QT_TRANSLATE_NOOP("AutoExtract", "Merge: orthogonal distance"),
        2,
        0.01,
        50.0,
        QT_TRANSLATE_NOOP("AutoExtract", "… and this distance from each other's line (px)"),
    ),
    (
        "merge_gap_px",
        QT_TRANSLATE_NOOP("AutoExtract", "Merge: largest gap"),
        1,
        0.0,
        1000.0,
        QT_TRANSLATE_NOOP("AutoExtract", "… and this gap along the line (px)"),
    ),
    (
        "inlier_sigma_px",
        QT_TRANSLATE_NOOP("AutoExtract", "Clustering: endpoint σ"),
        2,
        0.01,
        20.0,
        QT_TRANSLATE_NOOP("AutoExtract", "Endpoint σ behind the adaptive inlier threshold (px)"),
    ),
    (
        "inlier_min_angle_deg",
        QT_TRANSLATE_NOOP("AutoExtract", "Clustering: min. inlier angle"),
        2,
        0.01,
        20.0,
        QT_TRANSLATE_NOOP("AutoExtract", "Floor of the inlier angle threshold (°)"),
    ),
    (
        "support_length_px",
        QT_TRANSLATE_NOOP("AutoExtract", "Direction support length"),
        1,
        1.0,
        5000.0,
        QT_TRANSLATE_NOOP("AutoExtract", "A direction needs two segments at least this long (px)"),
    ),
    (
        "max_side",
        QT_TRANSLATE_NOOP("AutoExtract", "Detection resolution"),
        0,
        200.0,
        20000.0,
        QT_TRANSLATE_NOOP(
            "AutoExtract",
            "Segments are detected on the pyramid level whose longer side is at most this (px)",
        ),
    ),
    (
        "n_samples",
        QT_TRANSLATE_NOOP("AutoExtract", "Triplet search samples"),
        0,
        10.0,
        10000.0,
        QT_TRANSLATE_NOOP("AutoExtract", "Minimal samples of the orthogonal-triplet search"),
    ),
)
INTEGER_FIELDS = {"max_side", "n_samples"}
PROGRESS_STEPS = 1000  # the bar's range: fraction done x this
# only the ones the core still has (it is being tuned): a renamed field drops out, not the GUI
PARAMETERS = tuple(p for p in PARAMETERS if p[0] in {f.name for f in fields(AutoParams)})


class _AutoThread(QThread):
    """One extraction: decode the photo, analyse it, hand the AutoResult back.

    request_stop() may be called from the GUI thread: the core's progress callback returns
    False at its next stage boundary and the run ends with the problem ``cancelled``.
    """

    result_ready = Signal(int, object)
    progress_changed = Signal(int, str, float)

    def __init__(self, run_id: int, image_file, prior, params, parent=None):
        super().__init__(parent)
        self.run_id, self.image_file, self.prior, self.params = run_id, image_file, prior, params
        # a plain attribute: written by the GUI thread, read by the worker (atomic under the GIL)
        self.stop_requested = False
        self.last_stage: str | None = None

    def request_stop(self) -> None:
        self.stop_requested = True

    def _progress(self, stage: str, fraction: float) -> bool:
        self.last_stage = stage
        self.progress_changed.emit(self.run_id, stage, float(fraction))
        return not self.stop_requested

    def run(self) -> None:
        try:
            gray = self.image_file.gray()
            if self.stop_requested:  # cancelled while the photo was decoded
                return
            result = analyze_image(gray, self.prior, self.params, progress=self._progress)
        except Exception as err:  # reported in the panel, never a crash of the window
            result = err
        self.result_ready.emit(self.run_id, result)


class AutoExtractor(QObject):
    """Runs extractions one at a time; finished(AutoResult | Exception) for the latest run,
    progress(stage, fraction) while it runs (stage: the one just finished, see the core)."""

    started = Signal()
    finished = Signal(object)
    cancelled = Signal()
    progress = Signal(str, float)

    def __init__(self, parent=None):
        super().__init__(parent)
        self._run_id = 0
        self._active: int | None = None
        self._threads: list[_AutoThread] = []
        self.started_at = 0.0
        # the window builds its panel before the extractor: show this one's progress there
        # (until the window calls panel.follow(extractor) itself)
        panel = getattr(parent, "auto_panel", None)
        if isinstance(panel, AutoExtractPanel):
            panel.follow(self)

    @property
    def running(self) -> bool:
        return self._active is not None

    def start(self, image_file, prior, params: AutoParams) -> None:
        self._run_id += 1
        self._active = self._run_id
        self.started_at = time.perf_counter()
        thread = _AutoThread(self._run_id, image_file, prior, params)
        thread.result_ready.connect(self._on_result)
        thread.progress_changed.connect(self._on_progress)
        thread.finished.connect(lambda t=thread: self._reap(t))
        self._threads.append(thread)
        thread.start()
        self.started.emit()

    def cancel(self) -> None:
        """Stop the current run at its next stage boundary; its result is never delivered."""
        if self._active is not None:
            for t in self._threads:
                if t.run_id == self._active:
                    t.request_stop()
            self._active = None  # a result still in flight is dropped
            self.cancelled.emit()

    def _on_progress(self, run_id: int, stage: str, fraction: float) -> None:
        if run_id == self._active:
            self.progress.emit(stage, fraction)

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
        """Stop every run and wait for its thread to end (closing the window)."""
        self._active = None
        for t in list(self._threads):
            t.request_stop()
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
        box = QGroupBox(translate("AutoExtract", "Parameters (tick to set by hand)"))
        form = QFormLayout(box)
        for name, label, decimals, lo, hi, tip in PARAMETERS:
            spin = DecimalSpinBox()  # . or , whatever the locale
            spin.setRange(lo, hi)
            spin.setDecimals(decimals)
            spin.setEnabled(False)
            spin.setSpecialValueText("")
            spin.setToolTip(translate("AutoExtract", tip))
            check = QCheckBox()
            check.setToolTip(
                translate("AutoExtract", "Set by hand (unticked: chosen automatically)")
            )
            check.toggled.connect(spin.setEnabled)
            row = QHBoxLayout()
            row.addWidget(check)
            row.addWidget(spin, 1)
            form.addRow(translate("AutoExtract", label), row)
            self.spins[name], self.by_hand[name] = spin, check
        self.distortion = QCheckBox(translate("AutoExtract", "Estimate lens distortion (k1, k2)"))
        self.distortion.setChecked(True)
        form.addRow(self.distortion)

        axes_row = QHBoxLayout()
        axes_row.addWidget(QLabel(translate("AutoExtract", "Replace the lines of")))
        self.axes = {}
        for a in AXES:
            c = QCheckBox(a)
            c.setChecked(True)
            axes_row.addWidget(c)
            self.axes[a] = c
        axes_row.addStretch(1)

        self.run_button = QPushButton(translate("AutoExtract", "Extract lines automatically"))
        self.run_button.clicked.connect(self.run)
        self.cancel_button = QPushButton(translate("AutoExtract", "Cancel"))
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel_requested.emit)
        buttons = QHBoxLayout()
        buttons.addWidget(self.run_button, 1)
        buttons.addWidget(self.cancel_button)
        self.progress = QProgressBar()
        self.progress.setRange(0, PROGRESS_STEPS)
        self.progress.setValue(0)
        self.progress.setTextVisible(False)
        self.progress.setFormat("%p %")
        self._step = ""
        self._followed: set[int] = set()
        self.status = QLabel(translate("AutoExtract", "Not run yet."))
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

    def follow(self, extractor: AutoExtractor) -> None:
        """Show ``extractor``'s progress (once per extractor)."""
        if id(extractor) not in self._followed:
            self._followed.add(id(extractor))
            extractor.progress.connect(self.show_progress)

    def show_progress(self, stage: str, fraction: float) -> None:
        """A stage has finished: the bar at ``fraction``, the label names what runs next."""
        if not self.cancel_button.isEnabled():
            return  # not running (a late report)
        self.progress.setValue(int(round(PROGRESS_STEPS * min(1.0, max(0.0, fraction)))))
        # the distortion stage reports each of its rounds, then its end
        running_distortion = stage == "distortion" and fraction < STAGE_DONE["distortion"]
        self._step = translate(
            "AutoExtract", NEXT_STEP["clustering" if running_distortion else stage]
        )
        self._tick()

    def params(self) -> AutoParams:
        """The parameters to run with: the ticked ones as set, the others automatic."""
        p = AutoParams(distortion=self.distortion.isChecked())
        for name, spin in self.spins.items():
            if self.by_hand[name].isChecked():
                value = spin.value()
                setattr(p, name, int(round(value)) if name in INTEGER_FIELDS else float(value))
        return p

    def run(self) -> None:
        """Ask for a run with the chosen directions and parameters (the Run button; the
        window's Lines > Auto-extract)."""
        axes = [a for a, c in self.axes.items() if c.isChecked()]
        if axes:
            self.run_requested.emit(self.params(), axes)

    def set_running(self, running: bool) -> None:
        self.run_button.setEnabled(not running)
        self.cancel_button.setEnabled(running)
        self.progress.setValue(0)
        self.progress.setTextVisible(running)
        if running:
            self._started = time.perf_counter()
            self._step = translate("AutoExtract", "Reading the photo and detecting segments")
            self._timer.start()
            self._tick()
        else:
            self._timer.stop()

    def _tick(self) -> None:
        self.status.setText(
            translate("AutoExtract", "{step}… {seconds} s").format(
                step=self._step, seconds=f"{time.perf_counter() - self._started:.1f}"
            )
        )

    def show_result(self, result) -> None:
        """Show the automatic values a run used and what it found."""
        self.set_running(False)
        if isinstance(result, Exception):
            self.status.setText(
                translate("AutoExtract", "The extraction failed unexpectedly: {error}").format(
                    error=result
                )
            )
            return
        for name, spin in self.spins.items():
            value = result.params.get(name)
            if value is not None and not self.by_hand[name].isChecked():
                spin.setValue(float(value))
        c = result.counts or {}
        per = ", ".join(f"{a} {c.get(a, 0)}" for a in AXES)
        lines = [
            translate(
                "AutoExtract", "Found {per}; outliers {outliers} (of {segments} segments) in {s} s."
            ).format(
                per=per,
                outliers=c.get("outlier", c.get("outliers", 0)),
                segments=c.get("merged", c.get("raw", 0)),
                s=f"{result.timings.get('total', 0):.2f}",
            )
        ]
        for p in result.problems:
            icon = "✖" if p.severity == "error" else "⚠"
            lines.append(
                translate("AutoExtract", "{icon} {message}").format(
                    icon=icon, message=problem_text(p)
                )
            )
        self.status.setText("\n".join(lines))

    def show_cancelled(self) -> None:
        self.set_running(False)
        self.status.setText(translate("AutoExtract", "Cancelled; the lines were not changed."))
