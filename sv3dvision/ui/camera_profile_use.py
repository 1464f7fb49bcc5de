"""Camera panel → "Use calibration…": the project takes a camera profile written by
``sv3dvision calibrate`` (K, k1, k2 and their covariance, propagated), as one undo step."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path
from typing import Any

from ..app.translate import translate
from ..io.camera_profile import CameraProfileError, use_camera_profile
from ..model import commands

PROFILE_FILTER = "Camera profiles (*.json);;All files (*)"


def use_calibration(window: Any) -> bool:
    """Ask ``window`` (its ``prompts``, ``controller`` and ``apply``) for a camera profile
    and make the project use it; an unusable profile (wrong photo size, not a profile) is
    an error message and nothing changes. True when the profile was applied."""
    if window.controller is None:
        return False
    project = window.controller.project
    start = str(Path(project.image.path).parent) if project.image.path else ""
    caption = translate("CameraPanel", "Use a camera profile")
    path = window.prompts.open_path(caption, start, PROFILE_FILTER)
    if not path:
        return False
    trial = project.copy()
    try:
        use_camera_profile(trial, path)  # checks the profile and the photo's size
    except (CameraProfileError, OSError) as err:
        window.prompts.error(
            translate("CameraPanel", "Cannot use the camera profile: {error}").format(error=err)
        )
        return False
    camera = trial.camera
    changes = {f.name: getattr(camera, f.name) for f in fields(camera)}
    applied: bool = window.apply(commands.set_camera(**changes))
    return applied
