"""Throughput of ``sv3dvision analyze`` over many photos: ``--jobs N`` (a process pool) against
``--jobs 1``, the same photos in the same run (issue 17: >= 1.8x on 2 idle cores).

Run by hand (not collected by pytest)::

    python tests/benchmarks/bench_batch.py [YUD_DIR] [--jobs N] [--limit N] [--repeat R]

Each run is the real command in a fresh process (``python -m sv3dvision analyze PHOTOS...
--out-dir TMP --force --jobs J``), its start-up included; runs alternate (1, N, 1, N, ...)
so that a change of the host's load hits both. Printed: each run's wall time and photos per
second, the CPU time and the cores it kept busy (CPU / wall), the median of each, and their
ratio. The machine's load average is printed before
and after: the target is for idle cores, a shared host gives less.
"""

from __future__ import annotations

import argparse
import glob
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "yud"))


def run(photos: list[str], jobs: int, out_dir: str) -> tuple[float, float]:
    """Wall time and CPU time (s, the command and its worker processes) of one ``analyze``
    batch with ``--jobs jobs``."""
    cmd = [sys.executable, "-m", "sv3dvision", "analyze", *photos]
    cmd += ["--out-dir", out_dir, "--force", "--jobs", str(jobs)]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode not in (0, 1):
        raise SystemExit(f"analyze failed ({done.returncode}): {done.stderr[-500:]}")
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    photos = sorted(glob.glob(os.path.join(a.root, "P*", "P*.jpg")))
    if a.limit:
        photos = photos[: a.limit]
    print(f"{len(photos)} photos, {os.cpu_count()} cores; load average {os.getloadavg()}")
    walls: dict[int, list[float]] = {1: [], a.jobs: []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(a.repeat):
            for j in (1, a.jobs):
                w, cpu = run(photos, j, tmp)
                walls[j].append(w)
                print(
                    f"--jobs {j}: {w:6.1f} s, {len(photos) / w:5.2f} photos/s; CPU {cpu:6.1f} s, "
                    f"cores busy {cpu / w:.2f}"
                )
    m1, mn = statistics.median(walls[1]), statistics.median(walls[a.jobs])
    print(f"load average after {os.getloadavg()}")
    print(
        f"== throughput --jobs {a.jobs} / --jobs 1: {m1 / mn:.2f}x "
        f"({len(photos) / mn:.2f} against {len(photos) / m1:.2f} photos/s, medians of "
        f"{a.repeat} runs each)"
    )


if __name__ == "__main__":
    main()
