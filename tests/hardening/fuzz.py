"""A seeded mutation fuzzer of project files (issue 12), and the runner of its cases.

``cases(seed, n)`` turns the golden project (tests/io/data/project_v1.json) into ``n``
hostile variants, each 1-3 mutations: type swaps, extreme numbers (subnormal to 1e308),
NaN/Infinity literals and overflowing numbers, deep nesting, duplicate and unknown keys,
hostile text (lone surrogates, RTL overrides, NUL, no-break spaces, emoji) as names, ids,
labels and paths, huge arrays, dropped keys. The same seed gives the same cases.

``run_cases`` runs ``sv3dvision measure`` on each. Starting Python and importing numpy,
scipy and OpenCV costs ~1-2 s, far more than a solve, so a runner process imports the
program once and forks one child per case: the child is what ``python -m sv3dvision`` runs
(``sys.exit(main(argv))``, an escaping exception printed as a traceback, exit 1) with its
own stdout and stderr files at descriptors 1 and 2, so the exit code and the bytes of
stderr are the real command's. A child over the time limit is killed and reported as a
hang. ``check_case`` states the invariants."""

from __future__ import annotations

import copy
import json
import os
import random
import sys
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text(encoding="utf-8"))
HANG_S = 30.0

EXTREMES = [
    0.0,
    -0.0,
    5e-324,
    1e-320,
    1e-310,
    1e-300,
    2.2e-308,
    1e-200,
    1e-160,
    1e-100,
    1e-12,
    1e-9,
    -1.0,
    0.5,
    1.0,
    1e6,
    1e6 + 1,
    1e15,
    2.0**53 + 1,
    1e100,
    1e300,
    1e308,
    -1e308,
    1.7976931348623157e308,
    9007199254740993,
    10**18,
]
NON_FINITE = ["NaN", "Infinity", "-Infinity", "1e999", "-1e999", "1" + "0" * 400]
TEXTS = [
    "\ud800",
    "a\udfffb",
    "\u202eevil",
    "\u200f\u05d0\u05d1",
    "nul\u0000x",
    "\u0000",
    "no\u00a0break",
    "ideo\u3000graphic",
    "\U0001f4a9",
    "e\u0301",
    "",
    " ",
    "tab\tx",
    "line\nbreak",
    "=cmd|' /C calc'!A0",
    "../../../etc/passwd",
    "x" * 5000,
    "\ufeffbom",
    "\u2028sep",
    "C:\\\\evidence\\\\photo.png",
    "\udcff.png",
]
SWAPS = [None, True, False, 0, 1.5, -7, "", "text", [], [1, 2], {}, {"k": 1}, [[1, 2, 3, 4]]]


@dataclass
class Case:
    name: str
    what: str  # the mutations, for the failure message
    text: str  # the project file's text


def _paths(doc, prefix=()):
    """Every path in ``doc`` (to containers and leaves), in document order."""
    yield prefix
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, prefix + (i,))


def _get(doc, path):
    for key in path:
        doc = doc[key]
    return doc


def _set(doc, path, value):
    if not path:
        return value
    _get(doc, path[:-1])[path[-1]] = value
    return doc


class _Mutator:
    """Mutations of one document; text-level ones (NaN, nesting, duplicate keys) leave a
    placeholder string replaced after json.dumps."""

    def __init__(self, rng: random.Random, doc):
        self.rng, self.doc = rng, doc
        self.replace: list[tuple[str, str]] = []

    def placeholder(self, text: str) -> str:
        token = f"@@{len(self.replace)}@@"
        self.replace.append((json.dumps(token), text))
        return token

    def pick(self, want=None):
        paths = [p for p in _paths(self.doc) if p and (want is None or want(_get(self.doc, p)))]
        return self.rng.choice(paths) if paths else None

    def numbers(self):
        return self.pick(lambda v: isinstance(v, (int, float)) and not isinstance(v, bool))

    # -- the mutations --------------------------------------------------------------------
    def type_swap(self):
        path = self.pick()
        value = copy.deepcopy(self.rng.choice(SWAPS))
        self.doc = _set(self.doc, path, value)
        return f"type swap {path} = {value!r}"

    def extreme_number(self):
        path = self.numbers()
        value = self.rng.choice(EXTREMES) * self.rng.choice([1, 1, -1])
        self.doc = _set(self.doc, path, value)
        return f"number {path} = {value!r}"

    def non_finite(self):
        path = self.numbers()
        literal = self.rng.choice(NON_FINITE)
        self.doc = _set(self.doc, path, self.placeholder(literal))
        return f"literal {path} = {literal[:20]}"

    def deep_nesting(self):
        path = self.pick()
        depth = self.rng.choice([8, 33, 100, 500, 900, 980, 990, 5000])
        kind = self.rng.choice(["[]", "{}"])
        text = (
            "[" * depth + "1" + "]" * depth if kind == "[]" else '{"a":' * depth + "1" + "}" * depth
        )
        self.doc = _set(self.doc, path, self.placeholder(text))
        return f"nesting {path} depth {depth} {kind}"

    def duplicate_key(self):
        path = self.pick(lambda v: isinstance(v, dict) and v) or ()
        target = _get(self.doc, path)
        key = self.rng.choice(list(target))
        token = self.placeholder(json.dumps(key))
        target[token] = copy.deepcopy(self.rng.choice(SWAPS))
        return f"duplicate key {path}.{key}"

    def unknown_key(self):
        path = self.pick(lambda v: isinstance(v, dict)) or ()
        key = self.rng.choice(["extra", "__proto__", "$ref", "schema_version2", "\u202ek"])
        _get(self.doc, path)[key] = copy.deepcopy(self.rng.choice(SWAPS))
        return f"unknown key {path}.{key!r}"

    def hostile_text(self):
        text = self.rng.choice(TEXTS)
        where = self.rng.choice(["point name", "string", "id", "label", "image path"])
        doc = self.doc
        if where == "point name" and isinstance(doc.get("points"), dict) and doc["points"]:
            old = self.rng.choice(list(doc["points"]))
            doc["points"][text] = doc["points"].pop(old)
            for m in (
                doc.get("measurements", []) if isinstance(doc.get("measurements"), list) else []
            ):
                if isinstance(m, dict) and isinstance(m.get("points"), list):
                    m["points"] = [text if p == old else p for p in m["points"]]
        elif where == "id" and isinstance(doc.get("measurements"), list) and doc["measurements"]:
            m = self.rng.choice(doc["measurements"])
            if isinstance(m, dict):
                m["id"] = text
        elif where == "label" and isinstance(doc.get("measurements"), list) and doc["measurements"]:
            m = self.rng.choice(doc["measurements"])
            if isinstance(m, dict):
                m["label"] = text
        elif where == "image path" and isinstance(doc.get("image"), dict):
            doc["image"]["path"] = text
        else:
            path = self.pick(lambda v: isinstance(v, str))
            if path:
                self.doc = _set(self.doc, path, text)
        return f"text {where} = {text[:12]!r}"

    def huge_array(self):
        rng, doc = self.rng, self.doc
        n = rng.choice([2_001, 5_000, 20_000, 100_000])
        kind = rng.choice(["lines", "points", "measurement points", "outliers", "list"])
        if kind == "lines" and isinstance(doc.get("vanishing_lines"), dict):
            doc["vanishing_lines"]["X"] = [
                [rng.uniform(0, 640), rng.uniform(0, 480), rng.uniform(0, 640), rng.uniform(0, 480)]
                for _ in range(n)
            ]
        elif kind == "points" and isinstance(doc.get("points"), dict):
            for k in range(n):
                doc["points"][f"F{k}"] = {
                    "xy": [rng.uniform(0, 640), rng.uniform(240, 480)],
                    "on": "floor",
                }
        elif kind == "measurement points" and isinstance(doc.get("measurements"), list):
            doc["measurements"].append(
                {"id": "huge", "kind": "area", "points": [f"N{k}" for k in range(n)]}
            )
        elif kind == "outliers":
            doc["outlier_lines"] = [[1.0, 2.0, 3.0, 4.0]] * n
        else:
            path = self.pick()
            self.doc = _set(self.doc, path, [0] * n)
        return f"huge array {kind} x{n}"

    def drop_key(self):
        path = self.pick(lambda v: True)
        parent = _get(self.doc, path[:-1])
        if isinstance(parent, dict):
            del parent[path[-1]]
        elif isinstance(parent, list):
            parent.pop(path[-1])
        return f"drop {path}"

    OPS = (
        "type_swap",
        "extreme_number",
        "extreme_number",
        "non_finite",
        "deep_nesting",
        "duplicate_key",
        "unknown_key",
        "hostile_text",
        "hostile_text",
        "huge_array",
        "drop_key",
    )

    def text(self) -> str:
        out = json.dumps(self.doc)
        for token, literal in self.replace:
            out = out.replace(token, literal)
        return out


def cases(seed: int, n: int) -> list[Case]:
    """``n`` hostile variants of the golden project, reproducible from ``seed``."""
    rng = random.Random(seed)
    out = []
    for k in range(n):
        m = _Mutator(rng, copy.deepcopy(GOLDEN))
        what = []
        for _ in range(rng.choice([1, 1, 2, 3])):
            op = rng.choice(_Mutator.OPS)
            try:
                what.append(getattr(m, op)())
            except (TypeError, KeyError, IndexError, AttributeError):
                what.append(f"{op} (not applicable)")  # the document was changed before
        out.append(Case(f"s{seed}-{k:05d}", "; ".join(what), m.text()))
    return out


# --- running ---------------------------------------------------------------------------------


@dataclass
class Result:
    name: str
    code: int | None  # None: killed after HANG_S
    out: bytes
    err: bytes
    seconds: float


def runner_main(argv: list[str]) -> None:
    """``python fuzz.py JOBS.json``: runs each job (name, folder, argv) in a forked child
    and prints one JSON line per job with the exit code and the files of its output."""
    import signal
    import time
    import traceback

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import sv3dvision.cli  # noqa: F401 - imported once, before the forks
    import sv3dvision.cli.measure  # noqa: F401
    import sv3dvision.model.controller  # noqa: F401
    from sv3dvision.cli import main

    jobs = json.loads(Path(argv[0]).read_text(encoding="utf-8"))
    parallel = max(1, int(argv[1]) if len(argv) > 1 else 1)
    running: dict[int, tuple[dict, float]] = {}

    def start(job):
        folder = Path(job["folder"])
        pid = os.fork()
        if pid == 0:  # the child: the command line as `python -m sv3dvision` runs it
            code = 1
            try:
                os.chdir(folder)
                for fd, name in ((1, "stdout"), (2, "stderr")):
                    os.dup2(os.open(folder / name, os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
                sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
                sys.stderr = open(
                    2, "w", encoding="utf-8", errors="backslashreplace", closefd=False
                )
                sys.argv = ["sv3dvision", *job["argv"]]
                try:
                    code = main(job["argv"])
                except SystemExit as exc:
                    code = exc.code if isinstance(exc.code, int) else int(exc.code is not None)
                except BaseException:  # noqa: BLE001 - what the interpreter does
                    traceback.print_exc()
                    code = 1
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)
        running[pid] = (job, time.monotonic())

    def report(job, code, started):
        print(
            json.dumps({"name": job["name"], "code": code, "seconds": time.monotonic() - started}),
            flush=True,
        )

    queue = list(jobs)
    while queue or running:
        while queue and len(running) < parallel:
            start(queue.pop(0))
        pid, status = os.waitpid(-1, os.WNOHANG)
        if pid == 0:
            now = time.monotonic()
            for pid_, (job, started) in list(running.items()):
                if now - started > HANG_S:
                    os.kill(pid_, signal.SIGKILL)
                    os.waitpid(pid_, 0)
                    del running[pid_]
                    report(job, None, started)
            time.sleep(0.005)
            continue
        job, started = running.pop(pid)
        code = os.waitstatus_to_exitcode(status)
        report(job, code, started)


def run_cases(
    batch: list[Case], folder: Path, *, parallel: int = 2, env=None, timeout: float | None = None
) -> list[Result]:
    """Each case's project beside a copy of the photo in its own folder, through
    ``sv3dvision measure PROJECT`` in a forked child of one runner process."""
    import shutil
    import subprocess

    jobs = []
    for case in batch:
        sub = folder / case.name
        sub.mkdir(parents=True, exist_ok=True)
        shutil.copy(DATA / "project_v1.png", sub / "project_v1.png")
        (sub / "case.json").write_text(case.text, encoding="utf-8", errors="surrogatepass")
        jobs.append({"name": case.name, "folder": str(sub), "argv": ["measure", "case.json"]})
    (folder / "jobs.json").write_text(json.dumps(jobs), encoding="utf-8")
    budget = timeout or (HANG_S + 5) * (len(jobs) / parallel + 2)
    r = subprocess.run(
        [sys.executable, str(HERE / "fuzz.py"), str(folder / "jobs.json"), str(parallel)],
        capture_output=True,
        timeout=budget,
        env=env,
    )
    assert r.returncode == 0, r.stderr.decode("utf-8", "replace")[-3000:]
    results = []
    for line in r.stdout.decode().splitlines():
        d = json.loads(line)
        sub = folder / d["name"]
        results.append(
            Result(
                d["name"],
                d["code"],
                (sub / "stdout").read_bytes(),
                (sub / "stderr").read_bytes(),
                d["seconds"],
            )
        )
    assert len(results) == len(jobs), (len(results), len(jobs))
    order = {case.name: k for k, case in enumerate(batch)}
    return sorted(results, key=lambda r: order[r.name])  # finished in any order


def check_case(result: Result, case: Case) -> str | None:
    """The invariants; None when they hold, else why not (with the case's mutations)."""
    from .cli_run import assert_honest_result, strict_json

    def fail(why):
        tail = result.err.decode("utf-8", "backslashreplace")[-600:]
        return f"{case.name} [{case.what}]: {why}; stderr: {tail!r}"

    if result.code is None:
        return fail(f"no answer in {HANG_S:g} s (a hang)")
    if result.code not in (0, 1, 2):
        return fail(f"exit {result.code}")
    if b"Traceback" in result.err:
        return fail("a traceback")
    lines = result.err.splitlines()
    if any(not ln.startswith(b"sv3dvision measure: ") for ln in lines):
        return fail("a stderr line that is not ours")
    if result.code == 2:
        if len(lines) != 1 or not result.err.endswith(b"\n") or b": error: " not in lines[0]:
            return fail(f"exit 2 with {len(lines)} stderr lines")
        if result.out:
            return fail("exit 2 with output on stdout")
        return None
    try:
        out = strict_json(result.out)
        assert_honest_result(out)
    except (AssertionError, ValueError) as err:
        return fail(f"output: {err}"[:600])
    if out.get("ok") is not (result.code == 0):
        return fail(f"exit {result.code} with ok {out.get('ok')}")
    if result.code == 1 and not any(ln.startswith(b"sv3dvision measure: error: ") for ln in lines):
        return fail("exit 1 without an error line")
    return None


if __name__ == "__main__":
    runner_main(sys.argv[1:])
