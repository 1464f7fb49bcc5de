"""VRML 2.0 export of the sample room, read back with VTK's own VRML importer.

vtkVRMLImporter builds actors from the IndexedFaceSets (with their texture coordinates),
PointSets and IndexedLineSets, applying the top Transform; it ignores Viewpoint and
ImageTexture nodes, so the Viewpoint is read from the file text and turned into a vtkCamera
whose projection is compared with the solved camera's, and the texture files are checked
beside the .wrl.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
import vtk

from sv3dvision.io.export_vrml import texture_file_name, viewpoint_orientation, write_vrml

from .sample_scene import projected, sample_scene, solved_sample


def _import(path):
    ren = vtk.vtkRenderer()
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    imp = vtk.vtkVRMLImporter()
    imp.SetFileName(str(path))
    imp.SetRenderWindow(win)
    imp.Update()
    actors = ren.GetActors()
    actors.InitTraversal()
    out = []
    for _ in range(actors.GetNumberOfItems()):
        a = actors.GetNextActor()
        pd = a.GetMapper().GetInput()
        M = np.array([[a.GetMatrix().GetElement(i, j) for j in range(4)] for i in range(4)])
        P = np.array([pd.GetPoint(k) for k in range(pd.GetNumberOfPoints())])
        tc = pd.GetPointData().GetTCoords()
        T = (
            None
            if tc is None
            else np.array([tc.GetTuple2(k) for k in range(tc.GetNumberOfTuples())])
        )
        out.append(
            {
                "M": M,
                "P": P,
                "polys": pd.GetNumberOfPolys(),
                "lines": pd.GetNumberOfLines(),
                "verts": pd.GetNumberOfVerts(),
                "tcoords": T,
            }
        )
    return out


def _same_set(A, B, tol):
    """Every row of A is within tol of a row of B and vice versa."""
    d = np.linalg.norm(np.asarray(A)[:, None, :] - np.asarray(B)[None, :, :], axis=2)
    return d.min(axis=1).max() < tol and d.min(axis=0).max() < tol


def _viewpoint(text):
    m = re.search(
        r"Viewpoint \{ position (\S+) (\S+) (\S+) orientation (\S+) (\S+) (\S+) (\S+) "
        r"fieldOfView (\S+)",
        text,
    )
    assert m, "no Viewpoint in the file"
    v = [float(x) for x in m.groups()]
    return np.array(v[:3]), np.array(v[3:6]), v[6], v[7]


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("wrl") / "room.wrl"
    scene = sample_scene("textured")
    files = write_vrml(scene, out)
    return scene, out, files


def test_faces_and_texture_coordinates_come_back_where_the_model_says(exported):
    scene, path, files = exported
    actors = _import(path)
    faces = [a for a in actors if a["polys"] > 0]
    assert len(faces) == len(scene.faces) >= 3
    for face, actor in zip(scene.faces, faces):
        # VTK applies the file's Transform as the actor matrix: world Z up -> VRML Y up
        assert np.allclose(actor["M"][:3, :3], [[1, 0, 0], [0, 0, 1], [0, -1, 0]], atol=1e-6)
        assert actor["polys"] == len(face.triangles)
        assert actor["tcoords"] is not None
        # the importer may reorder/duplicate vertices: compare as sets, to the file's 1 µm
        assert _same_set(actor["P"], face.vertices, 2e-6)
        assert _same_set(actor["tcoords"], face.uv, 2e-6)
        assert (path.parent / texture_file_name(path, face.id)).is_file()


def test_points_and_measurement_lines_are_present(exported):
    scene, path, _ = exported
    actors = _import(path)
    verts = [a for a in actors if a["verts"] > 0]
    assert len(verts) == 1 and len(verts[0]["P"]) == len(scene.points)
    assert _same_set(verts[0]["P"], np.array(list(scene.points.values())), 2e-6)
    lines = [a for a in actors if a["lines"] > 0]
    # one outline per face and one set of measurement lines
    assert len(lines) == len(scene.faces) + 1
    assert max(a["lines"] for a in lines) == len(scene.lines)


def test_viewpoint_reproduces_the_photo_in_vtk(exported):
    """The Viewpoint, interpreted by VTK's camera model inside the Transform, projects the
    faces' vertices to the pixels the solved camera gives them (principal point centred)."""
    scene, path, _ = exported
    loaded, solution, _ = solved_sample()
    pos, axis, angle, fov = _viewpoint(path.read_text())
    cam = solution.camera
    assert np.allclose(pos, cam.C, atol=1e-5)
    W, H = solution.width, solution.height
    assert fov == pytest.approx(2 * np.arctan(min(W, H) / (2 * cam.f)), abs=1e-6)
    T = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float)  # the file's top Transform
    rot = vtk.vtkTransform()
    rot.RotateWXYZ(np.degrees(angle), *axis)
    Mv = np.array([[rot.GetMatrix().GetElement(i, j) for j in range(3)] for i in range(3)])
    vc = vtk.vtkCamera()
    p = T @ pos
    vc.SetPosition(*p)
    vc.SetFocalPoint(*(p + T @ Mv @ [0, 0, -1]))
    vc.SetViewUp(*(T @ Mv @ [0, 1, 0]))
    vc.SetViewAngle(np.degrees(fov))  # VTK's view angle is vertical; H is the shorter side
    vc.SetClippingRange(0.01, 100)
    P = np.array(
        [
            [
                vc.GetCompositeProjectionTransformMatrix(W / H, -1, 1).GetElement(i, j)
                for j in range(4)
            ]
            for i in range(4)
        ]
    )
    X = np.vstack([f.vertices for f in scene.faces])
    Xv = np.column_stack([(T @ X.T).T, np.ones(len(X))])
    ndc = P @ Xv.T
    ndc = ndc[:2] / ndc[3]
    px = np.column_stack([(ndc[0] + 1) / 2 * W - 0.5, (1 - ndc[1]) / 2 * H - 0.5])
    want = projected(solution, X)
    # the VRML camera has its principal point at the image centre (W-1)/2, (H-1)/2
    shift = np.array([(W - 1) / 2 - cam.cx, (H - 1) / 2 - cam.cy])
    assert np.abs(shift).max() < 1e-3  # true for the sample (a centred render)
    assert np.abs(px - want).max() < 0.01


def test_viewpoint_orientation_of_a_level_camera_looking_along_plus_x():
    # camera looking along world +X, level: OpenCV axes x = -Y, y = -Z, z = +X
    R = np.array([[0, -1, 0], [0, 0, -1], [1, 0, 0]], float)
    axis, angle = viewpoint_orientation(R)
    from scipy.spatial.transform import Rotation

    M = Rotation.from_rotvec(axis * angle).as_matrix()
    assert np.allclose(M @ [0, 0, -1], [1, 0, 0])  # looks along +X
    assert np.allclose(M @ [0, 1, 0], [0, 0, 1])  # +Y of the view is world up


def test_levels(tmp_path):
    wire = sample_scene("wireframe")
    write_vrml(wire, tmp_path / "w.wrl")
    text = (tmp_path / "w.wrl").read_text()
    assert "IndexedFaceSet" not in text and "ImageTexture" not in text
    assert list(tmp_path.glob("*.png")) == []
    shaded = sample_scene("shaded")
    write_vrml(shaded, tmp_path / "s.wrl")
    text = (tmp_path / "s.wrl").read_text()
    assert text.count("IndexedFaceSet") == len(shaded.faces) and "ImageTexture" not in text
    # shaded colours are the faces' mean photo colours, not the default grey
    assert all(f.color != (0.8, 0.8, 0.8) for f in shaded.faces)
    actors = _import(tmp_path / "s.wrl")
    assert sum(a["polys"] > 0 for a in actors) == len(shaded.faces)
