"""The output rule in process: plan_outputs, write_files (all or nothing), unique names from
ids, CSV formula injection, regular-file reads with limits, autosave by the rule.

The device nodes are made in the test's folder (never /dev/null by path)."""

from __future__ import annotations

import csv
import errno
import io
import os
import stat
import threading
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from sv3dvision.app.outputs import FILE, NEW, STREAM, OutputExists, OutputRefused, plan_outputs
from sv3dvision.io import atomic
from sv3dvision.io.atomic import output_kind, write_files
from sv3dvision.io.export_mesh import obj_texts
from sv3dvision.io.export_scene import ExportCamera, ExportFace, ExportScene
from sv3dvision.io.export_tables import csv_table, measurements_csv, neutralise_cell
from sv3dvision.io.export_vrml import texture_file_names, unique_names, vrml_files
from sv3dvision.io.image import ImageError, read_image
from sv3dvision.io.reading import ReadRefused, read_regular_file

posix_only = pytest.mark.skipif(os.name != "posix", reason="device nodes and FIFOs are POSIX")


def null_node(path: Path) -> Path:
    try:
        os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    except (PermissionError, OSError) as err:
        pytest.skip(f"this test cannot make a character device node ({err})")
    return path


# --- plan_outputs ----------------------------------------------------------------------------


def test_plan_kinds_and_existing_files(tmp_path):
    new, old = tmp_path / "new.json", tmp_path / "old.json"
    old.write_text("x")
    assert [o.kind for o in plan_outputs([new])] == [NEW]
    with pytest.raises(OutputExists) as info:
        plan_outputs([new, old])
    assert [o.path for o in info.value.outputs] == [old] and "--force" in str(info.value)
    assert [o.kind for o in plan_outputs([new, old], force=True)] == [NEW, FILE]
    with pytest.raises(OutputRefused, match="folder does not exist"):
        plan_outputs([tmp_path / "nope" / "x.json"])
    with pytest.raises(OutputRefused, match="is a folder"):
        plan_outputs([tmp_path])


def test_plan_refuses_the_protected_inputs_even_with_force_and_through_links(tmp_path):
    photo = tmp_path / "photo.jpg"
    photo.write_bytes(b"evidence")
    hard = tmp_path / "hard.png"
    os.link(photo, hard)
    for path in (photo, hard):
        with pytest.raises(OutputRefused, match="refusing to overwrite the photo"):
            plan_outputs([path], {"photo": photo}, force=True)
    if os.name == "posix":
        soft = tmp_path / "soft.png"
        soft.symlink_to(photo)
        with pytest.raises(OutputRefused, match="refusing to overwrite the photo"):
            plan_outputs([soft], {"photo": photo}, force=True)
    assert photo.read_bytes() == b"evidence"


def test_plan_refuses_one_file_written_twice(tmp_path):
    a = tmp_path / "a.json"
    with pytest.raises(OutputRefused, match="written twice"):
        plan_outputs([a, tmp_path / "." / "a.json"])


def test_plan_keeps_project_files_when_asked(tmp_path):
    from shutil import copyfile

    samples = Path(__file__).resolve().parents[2] / "resources" / "samples"
    project = tmp_path / "p.json"
    copyfile(samples / "room.project.json", project)
    assert plan_outputs([project], force=True)[0].kind == FILE  # a save may replace it
    with pytest.raises(OutputRefused, match="is a project file"):
        plan_outputs([project], force=True, keep_projects=True)


@posix_only
def test_devices_and_fifos_are_streams_never_existing_files(tmp_path):
    node = null_node(tmp_path / "null")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    assert [o.kind for o in plan_outputs([node, fifo])] == [STREAM, STREAM]
    assert output_kind("/dev/stdout") == STREAM  # whatever stdout is redirected to


# --- write_files -----------------------------------------------------------------------------


@posix_only
def test_write_files_writes_a_device_in_place_and_a_fifo_to_its_reader(tmp_path):
    node = null_node(tmp_path / "null")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    got = {}

    def read():
        with open(fifo, "rb") as f:
            got["data"] = f.read()

    t = threading.Thread(target=read, daemon=True)
    t.start()
    write_files([(node, b"gone"), (tmp_path / "a.txt", b"A"), (fifo, b"through the pipe")])
    t.join(10)
    assert got.get("data") == b"through the pipe"
    assert stat.S_ISCHR(os.lstat(node).st_mode) and stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert (tmp_path / "a.txt").read_bytes() == b"A"


def test_a_set_that_fails_midway_leaves_every_destination_as_it_was(tmp_path, monkeypatch):
    kept = tmp_path / "scene_floor.png"
    kept.write_bytes(b"old floor")
    calls = []
    real = atomic._write_new

    def disk_full_on_the_second(tmp, data, mode, exists_ok=False):
        calls.append(tmp)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, "No space left on device")
        real(tmp, data, mode, exists_ok)

    monkeypatch.setattr(atomic, "_write_new", disk_full_on_the_second)
    files = [
        (tmp_path / "scene_wall.png", b"wall"),
        (kept, b"new floor"),
        (tmp_path / "scene.wrl", b"#VRML"),
    ]
    with pytest.raises(OSError, match="No space"):
        write_files(files)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene_floor.png"]  # no stray folder
    assert kept.read_bytes() == b"old floor"
    monkeypatch.setattr(atomic, "_write_new", real)
    write_files(files)
    assert [p.read_bytes() for p, _ in files] == [b"wall", b"new floor", b"#VRML"]


@posix_only
def test_a_replaced_file_keeps_its_permissions(tmp_path):
    path = tmp_path / "m.json"
    path.write_text("old")
    os.chmod(path, 0o640)
    write_files([(path, b"new")])
    assert stat.S_IMODE(os.stat(path).st_mode) == 0o640 and path.read_bytes() == b"new"


@posix_only
def test_autosave_follows_the_rule(tmp_path):
    from sv3dvision.io.autosave import Autosaver
    from sv3dvision.model.project import ImageRef, Project

    saver = Autosaver(tmp_path / "autosave", session_id="s")
    saver.folder.mkdir()
    null_node(saver.path)
    assert saver.snapshot(Project(image=ImageRef(path=str(tmp_path / "p.jpg"))), None)
    assert stat.S_ISCHR(os.lstat(saver.path).st_mode)
    saver._lock.release()


# --- D16: unique names -----------------------------------------------------------------------


def test_names_from_ids_are_unique_also_without_case():
    names = unique_names(["face-A", "face_A", "Face_a", "face_A_2", "1st"])
    assert names == ["face_A", "face_A_2", "Face_a_3", "face_A_2_2", "_1st"]
    assert len({n.casefold() for n in names}) == len(names)
    assert texture_file_names(Path("x/out.obj"), ["face-A", "face_A"]) == [
        "out_face_A.png",
        "out_face_A_2.png",
    ]


def _scene(ids) -> ExportScene:
    faces = []
    for k, fid in enumerate(ids):
        V = np.array([[0, 0, k], [1, 0, k], [1, 1, k]], float)
        tex = np.full((2, 2, 3), 40 * (k + 1), np.uint8)
        faces.append(
            ExportFace(
                fid,
                "floor",
                V,
                np.array([[0, 1, 2]]),
                np.array([0, 0, 1.0]),
                uv=np.array([[0, 0], [1, 0], [1, 1]], float),
                texture=tex,
            )
        )
    cam = ExportCamera(np.eye(3), np.array([0, 0, 5.0]), 1000.0, 320.0, 240.0, 640, 480)
    return ExportScene(faces=faces, camera=cam, level="textured")


def test_vrml_and_obj_of_colliding_ids_have_one_texture_and_name_each(tmp_path):
    scene = _scene(["face-A", "face_A"])
    files = vrml_files(scene, tmp_path / "s.wrl")
    assert [p.name for p, _ in files] == ["s_face_A.png", "s_face_A_2.png", "s.wrl"]
    assert files[0][1] != files[1][1]
    wrl = files[-1][1].decode()
    assert wrl.count("DEF face_face_A ") == 1 and wrl.count("DEF face_face_A_2 ") == 1
    obj, mtl = obj_texts(scene, "s.mtl", ["s_face_A.png", "s_face_A_2.png"])
    assert mtl.count("newmtl face_A\n") == 1 and mtl.count("newmtl face_A_2\n") == 1
    assert "map_Kd s_face_A_2.png" in mtl and "usemtl face_A_2" in obj


# --- D7: CSV formula injection ---------------------------------------------------------------


@pytest.mark.parametrize("start", ["=", "+", "-", "@", "\t", "\r"])
def test_a_text_cell_starting_a_formula_is_neutralised(start):
    text = start + 'HYPERLINK("http://x")'
    assert neutralise_cell(text) == "'" + text
    m = SimpleNamespace(
        id=text,
        kind="distance",
        points=(start + "p", "q"),
        value=-1.5,
        sigma=0.01,
        ci95=(-1.52, -1.48),
        unit="m",
    )
    text_csv = measurements_csv(SimpleNamespace(measurements=[m]), {text: start + "label"})
    row = list(csv.reader(io.StringIO(text_csv, newline="")))[1]
    assert row[0] == "'" + text and row[2] == "'" + start + "p;q"
    assert row[3:8] == ["-1.5", "0.01", "-1.52", "-1.48", "m"]  # numbers stay numbers
    assert row[8] == "'" + start + "label"  # the user's label, last (issue 14)


def test_csv_table_keeps_numbers_and_plain_text():
    rows = [["a-b", -2], ["x", np.float64(-0.25)], ["y", None], ["z", np.int64(3)]]
    assert csv_table(["id", "v"], rows, "\n") == "id,v\na-b,-2\nx,-0.25\ny,\nz,3\n"


# --- D2: reads of regular files only, limits while reading --------------------------------------


def test_reads_are_limited_in_size(tmp_path):
    big = tmp_path / "big.jpg"
    big.write_bytes(b"\xff" * 5000)
    with pytest.raises(ReadRefused, match="more than the limit"):
        read_regular_file(big, 4096)
    assert len(read_regular_file(big, 5000)) == 5000
    with pytest.raises(ImageError, match="more than the limit"):
        read_image(big, max_bytes=4096)


@posix_only
def test_a_fifo_or_device_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "photo.jpg"
    os.mkfifo(fifo)
    with pytest.raises(ImageError, match="FIFO"):
        read_image(fifo)  # no writer: a plain open() would block for ever
    node = null_node(tmp_path / "null.jpg")
    with pytest.raises(ImageError, match="character device"):
        read_image(node)


def test_inputs_and_outputs_name_a_special_file_in_the_same_words(tmp_path):
    # one helper (io.reading.file_kind) for the input rule and the output rule
    import socket

    from sv3dvision.io.reading import file_kind

    assert file_kind(stat.S_IFDIR) == "a folder"
    assert file_kind(stat.S_IFIFO) == "a FIFO (named pipe)"
    assert file_kind(stat.S_IFCHR) == "a character device"
    assert file_kind(stat.S_IFBLK) == "a block device"
    assert file_kind(stat.S_IFSOCK) == "a socket"
    path = tmp_path / "s.sock"
    with socket.socket(socket.AF_UNIX) as s:
        s.bind(str(path))
        with pytest.raises(OutputRefused, match="is a socket;"):
            output_kind(path)
    with pytest.raises(OutputRefused, match="is a folder;"):
        output_kind(tmp_path)
    with pytest.raises(ReadRefused, match="is a folder, not a regular file"):
        read_regular_file(tmp_path, 100)
