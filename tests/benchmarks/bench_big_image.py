"""Memory and time of a very large photo (issue 7: "a 100-megapixel image, refused or handled
within memory"): read + verify (sv3dvision.io.image.read_image), the colour raster the
canvas asks for, and the automatic line extraction (core.auto), each in a fresh process so
the peak resident memory (ru_maxrss) of each stage is its own.

    python tests/benchmarks/bench_big_image.py [--megapixels 100] [--keep]

The photo is the bundled sample room scaled up to the size asked (JPEG, quality 90).
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

STAGE = r"""
import json, resource, sys, time
sys.path.insert(0, {repo!r})
from sv3dvision.io.image import read_image
t0 = time.perf_counter()
img = read_image({path!r})
t1 = time.perf_counter()
out = {{"read_s": t1 - t0, "size": [img.width, img.height]}}
if {stage!r} == "bgr":
    img.bgr(); out["bgr_s"] = time.perf_counter() - t1
elif {stage!r} == "auto":
    from sv3dvision.core.auto import AutoParams, analyze_image
    r = analyze_image(img.gray(), None, AutoParams(seed=0))
    out["auto_s"] = time.perf_counter() - t1
    out["auto_ok"] = r.ok
out["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps(out))
"""


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--megapixels", type=float, default=100.0)
    ap.add_argument("--keep", action="store_true", help="keep the generated photo")
    args = ap.parse_args()
    import cv2

    src = cv2.imread(str(REPO / "resources" / "samples" / "room.jpg"))
    h, w = src.shape[:2]
    s = math.sqrt(args.megapixels * 1e6 / (w * h))
    big = cv2.resize(src, (round(w * s), round(h * s)), interpolation=cv2.INTER_LINEAR)
    folder = Path(tempfile.mkdtemp())
    path = folder / "big.jpg"
    cv2.imwrite(str(path), big, [cv2.IMWRITE_JPEG_QUALITY, 90])
    del big
    print(
        f"photo {path}: {path.stat().st_size / 2**20:.1f} MB on disk, "
        f"{round(w * s)}x{round(h * s)} = {round(w * s) * round(h * s) / 1e6:.1f} MP"
    )
    for stage in ("read", "bgr", "auto"):
        t = time.perf_counter()
        proc = subprocess.run(
            [sys.executable, "-c", STAGE.format(repo=str(REPO), path=str(path), stage=stage)],
            capture_output=True,
            text=True,
        )
        if proc.returncode:
            print(f"{stage}: failed\n{proc.stderr}")
            return 1
        res = json.loads(proc.stdout.strip().splitlines()[-1])
        print(
            f"{stage:5s}: peak RSS {res['peak_rss_mb']:.0f} MB; "
            + ", ".join(f"{k} {v:.2f}" for k, v in res.items() if k.endswith("_s"))
            + f" (process {time.perf_counter() - t:.1f} s)"
        )
    if not args.keep:
        path.unlink()
        folder.rmdir()
    return 0


if __name__ == "__main__":
    sys.exit(main())
