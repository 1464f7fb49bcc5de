"""A scene or a solution without a camera is refused with the module's own error, not an
AttributeError on None (found when typing io/ for mypy --strict)."""

import pytest

from sv3dvision.core.solve import Solution
from sv3dvision.io.export_gltf import gltf_document
from sv3dvision.io.export_scene import ExportError, ExportScene, default_faces
from sv3dvision.io.export_vrml import vrml_text
from sv3dvision.model.project import ImageRef, Project


def test_vrml_and_gltf_of_a_scene_without_camera_raise_export_error():
    with pytest.raises(ExportError, match="no camera"):
        vrml_text(ExportScene(), {})
    with pytest.raises(ExportError, match="no camera"):
        gltf_document(ExportScene())


def test_default_faces_without_a_camera_position_raise_value_error():
    project = Project(image=ImageRef(path="photo.jpg", width=640, height=480))
    with pytest.raises(ValueError, match="no camera position"):
        default_faces(project, Solution(640, 480))
