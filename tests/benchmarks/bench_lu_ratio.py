"""Speed against a peer: our automatic analysis per photo over lu-vp-detect's (Xiaohu Lu's
vanishing-point detection, the PyPI package) *given the true camera*, in the same run on the
same YUD photos, with both methods' VP errors (issue 17: the ratio must be <= 1.0).

Run by hand (not collected by pytest)::

    python3 -m venv /tmp/luvenv
    /tmp/luvenv/bin/pip install lu-vp-detect "opencv-contrib-python<5"
    python tests/benchmarks/bench_lu_ratio.py [YUD_DIR] --lu-python /tmp/luvenv/bin/python \
        [--half A|B] [--runs 3] [--limit N]

lu-vp-detect needs OpenCV < 5 (its LSD), ours runs on OpenCV 5, so the peer runs in its own
environment: a worker process of this same script (``--worker``, importing nothing of
sv3dvision) that reads one photo per line on stdin and answers with the median time of
``--runs`` calls of ``find_vps`` on the decoded image and its three VPs. For each photo the
two methods run one after the other (never at once: the machine has 2 cores and both use
one), ours on the grey image decoded the same way, nothing told about the camera
(``analyze``'s default), the peer given YUD's focal length and principal point (as its
authors' evaluation was). Decoding is outside both timings.

Printed per photo and per half (A = even, B = odd positions of the sorted names, as in
bench_yud.py): both times, their ratio, both VP errors (deg, through the true K, matched
one-to-one as in bench_yud.py). The headline ``ratio`` is the median of ours over the median
of the peer's; the median of the per-photo ratios is printed beside it, and the ratio of
the CPU times (process time; ours runs LSD in two threads, so on idle cores its wall time is
below its CPU time).
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data", "yud"))


def worker(runs: int) -> None:
    """The peer's side: ``{"path", "f", "pp"}`` per stdin line -> ``{"t", "vps"}`` per line."""
    import cv2
    import numpy as np
    from lu_vp_detect import VPDetection

    for line in sys.stdin:
        job = json.loads(line)
        img = cv2.imread(job["path"], cv2.IMREAD_COLOR)
        times, cpus, vps = [], [], None
        for _ in range(runs):
            vpd = VPDetection(
                length_thresh=30, principal_point=tuple(job["pp"]), focal_length=job["f"], seed=0
            )
            t, c = time.perf_counter(), time.process_time()
            vpd.find_vps(img)
            times.append(time.perf_counter() - t)
            cpus.append(time.process_time() - c)
            vps = np.asarray(vpd.vps, float)
        out = {"t": statistics.median(times), "cpu": statistics.median(cpus), "vps": vps.tolist()}
        sys.stdout.write(json.dumps(out) + "\n")
        sys.stdout.flush()


def main() -> None:
    import cv2
    import numpy as np
    from bench_common import halves
    from bench_yud import load_gt, matched_errors, true_camera

    from sv3dvision.core.auto import analyze_image

    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=DEFAULT)
    ap.add_argument("--lu-python", required=True, help="python of the env with lu-vp-detect")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--half", choices=("A", "B"))
    a = ap.parse_args()
    K = true_camera(a.root)
    Ki = np.linalg.inv(K)
    names = sorted(os.path.basename(d) for d in glob.glob(os.path.join(a.root, "P*")))
    if a.limit:
        names = names[: a.limit]
    A, B = halves(names)
    if a.half:
        names = A if a.half == "A" else B
    peer = subprocess.Popen(
        [a.lu_python, os.path.abspath(__file__), "--worker", "--runs", str(a.runs)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"},
    )
    rows = []
    print(f"{'image':10s} {'ours ms':>8s} {'lu ms':>8s} {'ratio':>6s}  VP err ours / lu (deg)")
    for n in names:
        path = os.path.join(a.root, n, n + ".jpg")
        gray = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        D = load_gt(a.root, n)
        ts, cs = [], []
        for _ in range(a.runs):
            t, c = time.perf_counter(), time.process_time()
            r = analyze_image(gray)
            ts.append(time.perf_counter() - t)
            cs.append(time.process_time() - c)
        ours, ours_cpu = statistics.median(ts), statistics.median(cs)
        job = {"path": path, "f": float(K[0, 0]), "pp": [float(K[0, 2]), float(K[1, 2])]}
        peer.stdin.write(json.dumps(job) + "\n")
        peer.stdin.flush()
        ans = json.loads(peer.stdout.readline())
        est = [Ki @ vp.h for vp in r.vps.values()]
        e_ours = matched_errors([e / np.linalg.norm(e) for e in est], D)
        # the peer's directions: camera frame, x right, y down (its 2-D VPs are K times them)
        e_lu = matched_errors([np.asarray(v) / np.linalg.norm(v) for v in ans["vps"]], D)
        rows.append(
            dict(
                name=n,
                ours=ours,
                lu=ans["t"],
                c_ours=ours_cpu,
                c_lu=ans["cpu"],
                e_ours=e_ours,
                e_lu=e_lu,
            )
        )
        print(
            f"{n:10s} {1000 * ours:8.1f} {1000 * ans['t']:8.1f} {ours / ans['t']:6.2f}  "
            f"{np.median(e_ours):5.2f} / {np.median(e_lu):5.2f}"
        )
    peer.stdin.close()
    peer.wait()
    for label, part in (("half A", set(A)), ("half B", set(B)), ("all", set(names))):
        rs = [r for r in rows if r["name"] in part]
        if not rs:
            continue
        t_o = statistics.median(r["ours"] for r in rs)
        t_l = statistics.median(r["lu"] for r in rs)
        per = statistics.median(r["ours"] / r["lu"] for r in rs)
        eo = np.concatenate([r["e_ours"] for r in rs])
        el = np.concatenate([r["e_lu"] for r in rs])
        print(
            f"== {label}: {len(rs)} photos: ours {1000 * t_o:.1f} ms (camera not given), "
            f"lu-vp-detect {1000 * t_l:.1f} ms (true camera given): ratio {t_o / t_l:.2f} "
            f"(median of per-photo ratios {per:.2f}); VP error median ours {np.median(eo):.3f} "
            f"deg, lu-vp-detect {np.median(el):.3f} deg"
        )
        c_o = statistics.median(r["c_ours"] for r in rs)
        c_l = statistics.median(r["c_lu"] for r in rs)
        print(
            f"   CPU time (both threads of ours): ours {1000 * c_o:.1f} ms, lu-vp-detect "
            f"{1000 * c_l:.1f} ms: ratio {c_o / c_l:.2f} (less hit by a loaded host than wall)"
        )


if __name__ == "__main__":
    if "--worker" in sys.argv:
        ap = argparse.ArgumentParser()
        ap.add_argument("--worker", action="store_true")
        ap.add_argument("--runs", type=int, default=3)
        worker(ap.parse_args().runs)
    else:
        sys.path.insert(0, os.path.join(HERE, "..", ".."))
        main()
