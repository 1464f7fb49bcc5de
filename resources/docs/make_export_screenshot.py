"""Make resources/docs/screenshot-export.png: the sample's textured export (faces, points,
measurement lines, the solved camera as a frustum) seen from a new viewpoint with pyvista.

    python resources/docs/make_export_screenshot.py [OUT.png]
"""

import sys
from pathlib import Path

import numpy as np
import pyvista as pv

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tests.io.sample_scene import sample_scene

sc = sample_scene("textured", 150.0)
pv.OFF_SCREEN = True
pl = pv.Plotter(off_screen=True, window_size=(1200, 800))
pl.set_background("white")
for f in sc.faces:
    faces = np.hstack([[3, *t] for t in f.triangles])
    m = pv.PolyData(f.vertices, faces)
    m.active_texture_coordinates = f.uv
    pl.add_mesh(m, texture=pv.numpy_to_texture(f.texture), show_edges=False, lighting=False)
    pl.add_mesh(
        pv.lines_from_points(np.vstack([f.vertices, f.vertices[:1]])),
        color="royalblue",
        line_width=2,
    )
P = np.array(list(sc.points.values()))
pl.add_points(P, color="gold", point_size=10, render_points_as_spheres=True)
for label, a, b in sc.lines:
    pl.add_mesh(pv.Line(a, b), color="red", line_width=3)
# the solved camera as a small frustum
cam = sc.camera
M = cam.cam_to_world_gl()
C = cam.C
w, h = cam.width / (2 * cam.f) * 0.6, cam.height / (2 * cam.f) * 0.6
corners = [
    C + M @ np.array([sx * w, sy * h, -0.6]) for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))
]
for c in corners:
    pl.add_mesh(pv.Line(C, c), color="black", line_width=2)
pl.add_mesh(pv.lines_from_points(np.vstack(corners + corners[:1])), color="black", line_width=2)
pl.add_axes()
centre = np.vstack([f.vertices for f in sc.faces]).mean(axis=0)
pl.camera.position = (-6.5, 2.5, 4.0)
pl.camera.focal_point = tuple(centre)
pl.camera.up = (0, 0, 1)
pl.camera.view_angle = 45
pl.show(
    screenshot=sys.argv[1]
    if len(sys.argv) > 1
    else str(Path(__file__).with_name("screenshot-export.png"))
)
