"""The output rule on the real executable (issue 20, issue 12 D1, D2, D6, D15, D16).

Every case runs ``python -m sv3dvision`` in a subprocess with a timeout, on a copy of the
sample in the test's own folder, and checks the photo's SHA-256 before and after. The
device nodes are made by the test in its folder (``mknod``, the null device's numbers): no
test writes to the real /dev/null, nor anything outside its temporary folder.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import socket
import stat
import subprocess
import sys
import threading
from pathlib import Path

import pytest

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"
posix_only = pytest.mark.skipif(os.name != "posix", reason="device nodes and FIFOs are POSIX")
NULL_DEV = (1, 3)


def sv3dvision(*args, cwd=None, timeout=180, preexec_fn=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sv3dvision", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        timeout=timeout,
        preexec_fn=preexec_fn,
    )


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def one_line_error(r: subprocess.CompletedProcess, *words: str) -> str:
    err = r.stderr.decode("utf-8", "replace")
    assert r.returncode == 2, (r.returncode, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


class Case:
    """A copy of the sample: the photo room.jpg and the project room.project.json."""

    def __init__(self, folder: Path, photo_name: str = "room.jpg", faces=None):
        folder.mkdir(parents=True, exist_ok=True)
        self.folder = folder
        self.photo = folder / photo_name
        shutil.copyfile(SAMPLES / "room.jpg", self.photo)
        doc = json.loads((SAMPLES / "room.project.json").read_text(encoding="utf-8"))
        doc["image"]["path"] = photo_name
        if faces is not None:
            doc["faces"] = faces
        self.project = folder / "room.project.json"
        self.project.write_text(json.dumps(doc), encoding="utf-8")
        self.photo_sha = sha256(self.photo)
        self.project_sha = sha256(self.project)

    def inputs_intact(self) -> bool:
        return sha256(self.photo) == self.photo_sha and sha256(self.project) == self.project_sha

    def listing(self) -> dict[str, str]:
        return {p.name: sha256(p) for p in self.folder.iterdir() if p.is_file()}


@pytest.fixture
def case(tmp_path) -> Case:
    return Case(tmp_path / "case")


def make_null_node(path: Path) -> Path:
    try:
        os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(*NULL_DEV))
    except (PermissionError, OSError) as err:
        pytest.skip(
            f"this test cannot make a character device node ({err}); needs root or CAP_MKNOD"
        )
    return path


def is_null_node(path: Path) -> bool:
    st = os.lstat(path)
    return stat.S_ISCHR(st.st_mode) and st.st_rdev == os.makedev(*NULL_DEV)


class FifoReader:
    """Reads a FIFO to its end in a thread (the command's output arrives there)."""

    def __init__(self, path: Path):
        os.mkfifo(path)
        self.path, self.data = path, None
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def _read(self):
        with open(self.path, "rb") as f:
            self.data = f.read()

    def result(self) -> bytes | None:
        self.thread.join(10)
        if self.thread.is_alive():  # no writer ever came: release the reader, no hang
            os.close(os.open(self.path, os.O_WRONLY | os.O_NONBLOCK))
            self.thread.join(10)
        return self.data


# command, its arguments (OUT last or in place), what the output starts with
COMMANDS = {
    "measure": (lambda c, out: ["measure", c.project, "--json", out], b"{"),
    "export-csv": (lambda c, out: ["export", c.project, out, "--format", "csv"], b"id,kind,"),
    "export-json": (lambda c, out: ["export", c.project, out, "--format", "json"], b"{"),
    "export-glb": (lambda c, out: ["export", c.project, out, "--format", "glb"], b"glTF"),
    "report": (lambda c, out: ["report", c.project, out], b"%PDF-"),
    "analyze": (lambda c, out: ["analyze", c.photo, "--json", out], b"{"),
}


# --- issue 20: devices and FIFOs are written in place, never replaced ------------------------


@posix_only
@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_device_node_as_output_is_written_in_place(case, tmp_path, command):
    node = make_null_node(tmp_path / "null")
    args, _ = COMMANDS[command]
    r = sv3dvision(*args(case, node))
    assert r.returncode == 0, r.stderr.decode()
    assert is_null_node(node), "the device node was replaced"
    assert case.inputs_intact()


@posix_only
@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_fifo_as_output_receives_the_output_and_stays_a_fifo(case, tmp_path, command):
    fifo = tmp_path / "pipe"
    reader = FifoReader(fifo)
    args, head = COMMANDS[command]
    r = sv3dvision(*args(case, fifo))
    data = reader.result()
    assert r.returncode == 0, r.stderr.decode()
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode), "the FIFO was replaced"
    assert data is not None and data.startswith(head), data[:40] if data else data
    if head == b"{":
        assert json.loads(data)  # the whole document arrived
    assert case.inputs_intact()


@posix_only
def test_an_export_with_side_files_to_a_device_is_refused(case, tmp_path):
    node = make_null_node(tmp_path / "null.obj")
    r = sv3dvision("export", case.project, node)
    one_line_error(r, "device or FIFO")
    assert is_null_node(node) and not (tmp_path / "null.mtl").exists()
    assert not list(tmp_path.glob("null_*.png")) and case.inputs_intact()


@posix_only
@pytest.mark.parametrize("kind", ["folder", "socket", "block device"])
def test_a_folder_socket_or_block_device_is_refused_in_one_line(case, tmp_path, kind):
    target = tmp_path / "target"
    if kind == "folder":
        target.mkdir()
    elif kind == "socket":
        with socket.socket(socket.AF_UNIX) as s:
            try:
                s.bind(str(target))
            except OSError as err:  # AF_UNIX paths are at most ~107 bytes
                pytest.skip(f"cannot bind a socket at {target} ({err})")
    else:
        try:
            os.mknod(target, stat.S_IFBLK | 0o600, os.makedev(7, 0))
        except (PermissionError, OSError) as err:
            pytest.skip(f"this test cannot make a block device node ({err})")
    before = os.lstat(target)
    r = sv3dvision("measure", case.project, "--json", target)
    one_line_error(r, "is a " + kind)
    after = os.lstat(target)
    assert stat.S_IFMT(after.st_mode) == stat.S_IFMT(before.st_mode)
    assert after.st_ino == before.st_ino and case.inputs_intact()


@posix_only
def test_a_symlink_is_followed_and_stays_a_link(case, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    node = make_null_node(elsewhere / "null")
    to_node = tmp_path / "to_node.json"
    to_node.symlink_to(node)
    r = sv3dvision("measure", case.project, "--json", to_node)
    assert r.returncode == 0, r.stderr.decode()
    assert to_node.is_symlink() and is_null_node(node)
    # a link to a regular file: that file is replaced (with --force: it exists), the link kept
    target = elsewhere / "m.json"
    target.write_text("old")
    link = tmp_path / "m.json"
    link.symlink_to(target)
    one_line_error(sv3dvision("measure", case.project, "--json", link), "exists", "--force")
    assert target.read_text() == "old"
    r = sv3dvision("measure", case.project, "--json", link, "--force")
    assert r.returncode == 0, r.stderr.decode()
    assert link.is_symlink() and json.loads(target.read_text())["measurements"]
    # a link to the photo is the photo
    to_photo = tmp_path / "photo.json"
    to_photo.symlink_to(case.photo)
    one_line_error(
        sv3dvision("measure", case.project, "--json", to_photo, "--force"),
        "refusing to overwrite the image",
    )
    assert case.inputs_intact()


@posix_only
def test_an_audit_log_that_is_a_fifo_nobody_reads_is_a_warning_not_a_hang(
    case, tmp_path, monkeypatch
):
    log = tmp_path / "log"
    log.mkdir()
    os.mkfifo(log / "audit.log")
    monkeypatch.setenv("SV3DVISION_LOG_DIR", str(log))
    r = sv3dvision("measure", case.project, "--json", tmp_path / "m.json", timeout=120)
    assert r.returncode == 0, r.stderr.decode()
    assert "cannot write the audit log" in r.stderr.decode()
    assert stat.S_ISFIFO(os.lstat(log / "audit.log").st_mode)


# --- issue 12 D1: no output, side files included, over the photo or an existing file ------


@pytest.mark.parametrize("fmt", ["wrl", "obj"])
def test_an_export_never_writes_its_texture_over_the_photo(tmp_path, fmt):
    case = Case(tmp_path / "case", photo_name="X_floor.png")
    before = case.listing()
    r = sv3dvision("export", case.project, case.folder / f"X.{fmt}", "--force")
    one_line_error(r, "X_floor.png", "refusing to overwrite the image")
    assert case.inputs_intact() and case.listing() == before  # nothing at all was written


def test_an_existing_side_file_is_replaced_only_with_force(case):
    other = case.folder / "X_floor.png"
    other.write_bytes(b"someone else's file")
    r = sv3dvision("export", case.project, case.folder / "X.wrl")
    one_line_error(r, "X_floor.png", "exists", "--force")
    assert other.read_bytes() == b"someone else's file"
    assert not (case.folder / "X.wrl").exists()
    r = sv3dvision("export", case.project, case.folder / "X.wrl", "--force")
    assert r.returncode == 0, r.stderr.decode()
    assert other.read_bytes()[:4] == b"\x89PNG" and case.inputs_intact()


def test_measure_replaces_an_existing_output_only_with_force(case):
    out = case.folder / "m.json"
    out.write_text("keep me")
    one_line_error(sv3dvision("measure", case.project, "--json", out), "exists", "--force")
    assert out.read_text() == "keep me"
    assert sv3dvision("measure", case.project, "--json", out, "--force").returncode == 0
    assert json.loads(out.read_text())["measurements"] and case.inputs_intact()


def test_analyze_json_and_project_on_one_file_are_refused(case):
    out = case.folder / "both.json"
    r = sv3dvision("analyze", case.photo, "--json", out, "--project", out)
    one_line_error(r, "written twice")
    assert not out.exists() and case.inputs_intact()


# --- D6: a summary never replaces a project ------------------------------------------------


def test_analyze_out_dir_never_replaces_a_project_file(tmp_path):
    case = Case(tmp_path / "case")
    project = case.folder / "room.json"  # the project of room.jpg, named as its summary would be
    shutil.copyfile(case.project, project)
    case.project.unlink()
    kept = sha256(project)
    r = sv3dvision("analyze", case.folder, "--out-dir", case.folder)
    assert r.returncode == 0, r.stderr.decode()
    assert sha256(project) == kept and sha256(case.photo) == case.photo_sha
    summary = json.loads((case.folder / "room.analysis.json").read_text())
    assert summary["image"]["sha256"] == case.photo_sha
    err = r.stderr.decode()
    assert "room.json is a project file" in err and "room.analysis.json" in err


def test_measure_json_never_replaces_a_project_file_even_with_force(case):
    other = case.folder / "other.project.json"
    shutil.copyfile(case.project, other)
    kept = sha256(other)
    r = sv3dvision("measure", case.project, "--json", other, "--force")
    one_line_error(r, "is a project file")
    assert sha256(other) == kept and case.inputs_intact()


# --- D15: a failed export leaves nothing behind ----------------------------------------------


@posix_only
def test_a_failed_export_leaves_none_of_its_files(tmp_path):
    import resource
    import signal

    # two textured faces: the table top's small texture, then the floor's large one
    faces = [
        {
            "id": "table_top_area",
            "points": ["table_top_0", "table_top_1", "table_top_2", "table_top_3"],
        },
        {"id": "floor", "proposal": True},
    ]
    case = Case(tmp_path / "case", faces=faces)
    ref = sv3dvision("export", case.project, tmp_path / "ref.wrl")
    assert ref.returncode == 0, ref.stderr.decode()
    small, large = (
        (tmp_path / "ref_table_top_area.png").stat().st_size,
        (tmp_path / "ref_floor.png").stat().st_size,
    )
    assert small < large
    limit = (small + large) // 2  # the first texture fits, the second does not: "disk full"

    def limit_file_size():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of a kill
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    out = tmp_path / "out"
    out.mkdir()
    r = sv3dvision("export", case.project, out / "scene.wrl", preexec_fn=limit_file_size)
    assert r.returncode == 2, r.stderr.decode()
    assert list(out.iterdir()) == [], "a failed export left files behind"
    assert "nothing was written" in r.stderr.decode()
    assert case.inputs_intact()


# --- D16: names made from ids are unique ---------------------------------------------------


def test_faces_whose_ids_map_to_one_name_get_their_own_textures(tmp_path):
    faces = [
        {"id": "face-A", "points": ["table_top_0", "table_top_1", "table_top_2", "table_top_3"]},
        {
            "id": "face_A",
            "points": [
                "cabinet_front_BL",
                "cabinet_front_BR",
                "cabinet_front_TR",
                "cabinet_front_TL",
            ],
        },
    ]
    case = Case(tmp_path / "case", faces=faces)
    r = sv3dvision("export", case.project, case.folder / "X.wrl")
    assert r.returncode == 0, r.stderr.decode()
    a, b = case.folder / "X_face_A.png", case.folder / "X_face_A_2.png"
    assert a.is_file() and b.is_file() and sha256(a) != sha256(b)
    wrl = (case.folder / "X.wrl").read_text()
    assert '"X_face_A.png"' in wrl and '"X_face_A_2.png"' in wrl
    defs = re.findall(r"\bDEF (\S+)", wrl)
    assert "face_face_A" in defs and "face_face_A_2" in defs
    assert len(defs) == len(set(defs)), "duplicate DEF names"
    assert case.inputs_intact()


# --- D2: only regular files are read ---------------------------------------------------------


@posix_only
def test_a_fifo_as_project_or_photo_is_refused_at_once(tmp_path):
    fifo = tmp_path / "input.json"
    os.mkfifo(fifo)
    one_line_error(sv3dvision("measure", fifo, timeout=60), "FIFO", "not a regular file")
    photo = tmp_path / "photo.jpg"
    os.mkfifo(photo)
    one_line_error(sv3dvision("analyze", photo, timeout=60), "FIFO", "not a regular file")


def _at_most_4_gb():
    # a reader that does not stop at /dev/zero's end (it has none) fails here, not the machine
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


@posix_only
@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")
def test_dev_zero_as_project_or_photo_is_refused_at_once():
    # /dev/zero is only read here, never written
    for command in ("measure", "analyze"):
        r = sv3dvision(command, "/dev/zero", timeout=60, preexec_fn=_at_most_4_gb)
        one_line_error(r, "character device")


@posix_only
def test_an_export_through_a_link_writes_its_textures_beside_the_target(case, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    link = tmp_path / "scene.obj"
    link.symlink_to(elsewhere / "real.obj")  # dangling: the export creates real.obj
    r = sv3dvision("export", case.project, link)
    assert r.returncode == 0, r.stderr.decode()
    assert link.is_symlink() and (elsewhere / "real.obj").is_file()
    mtl = (elsewhere / "real.mtl").read_text()
    assert "map_Kd real_floor.png" in mtl and (elsewhere / "real_floor.png").is_file()
    assert not list(tmp_path.glob("scene_*.png")) and case.inputs_intact()
