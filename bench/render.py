"""Ground camera rendering speed on one core: frames per second at 72x128 (and 144x256).

    python bench/render.py [--repeats 7] [--poses 300] [--out bench/results/render.json]

The process is pinned to one core and OpenCV to one thread. A repeat renders the same set of
random free poses of the `train` world (a pose's frame: terrain, obstacles, grass, sky, haze,
exposure and noise); the result is the median over repeats. Baseline, measured in the same run
and interleaved with it: one plain cv2.remap of the same output size from the same ground
raster (precomputed maps), the single operation a frame cannot do without.
Target: >= 500 frames/s at 72x128.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parent))
import cv2  # noqa: E402
import numpy as np  # noqa: E402
from common import machine, median, pin_to_one_core, write  # noqa: E402

from firmware_sim.sensors.camera import GroundCamera  # noqa: E402
from firmware_sim.world import load_world  # noqa: E402

TARGET_FPS = 500.0


def time_frames(cam: GroundCamera, poses) -> float:
    t0 = time.perf_counter()
    for n, e, y, r, p in poses:
        cam.render(n, e, y, r, p)
    return len(poses) / (time.perf_counter() - t0)


def time_remap(src: np.ndarray, mx: np.ndarray, my: np.ndarray, count: int) -> float:
    t0 = time.perf_counter()
    for _ in range(count):
        cv2.remap(src, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    return count / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--poses", type=int, default=300)
    ap.add_argument("--world", default="train")
    ap.add_argument("--core", type=int, default=None, help="core to pin to [the first available]")
    ap.add_argument("--out", default=None, help="also write the JSON here")
    args = ap.parse_args(argv)
    core = pin_to_one_core(args.core)
    cv2.setNumThreads(1)
    w = load_world(args.world)
    rng = np.random.default_rng(0)
    poses = []
    for _ in range(args.poses):
        n, e, y = w.sample_free_pose(rng)
        poses.append((n, e, y, float(rng.normal(0, 0.02)), float(rng.normal(0, 0.02))))
    result = {"benchmark": "ground camera render", "world": w.name, "poses": len(poses), "repeats": args.repeats,
              "pinned_core": core, "opencv_threads": cv2.getNumThreads(), "machine": machine(),
              "cv2": cv2.__version__, "numpy": np.__version__, "target_fps_72x128": TARGET_FPS, "sizes": {}}
    for h, wd in ((72, 128), (144, 256)):
        cam = GroundCamera(w, np.random.default_rng(1), height=h, width=wd)
        src = cam.app.ground[0]
        # Baseline maps: a ground-plane view of the same size (a plain remap, nothing else).
        mx = np.ascontiguousarray(np.random.default_rng(2).uniform(0, src.shape[1] - 1, (h, wd)).astype(np.float32))
        my = np.ascontiguousarray(np.random.default_rng(3).uniform(0, src.shape[0] - 1, (h, wd)).astype(np.float32))
        mx.sort(axis=1)  # neighbouring pixels read neighbouring texels, as a camera's do
        my.sort(axis=0)
        time_frames(cam, poses[:30])  # warm up
        fps, base = [], []
        for _ in range(args.repeats):
            fps.append(time_frames(cam, poses))
            base.append(time_remap(src, mx, my, len(poses)))
        entry = {
            "frames_per_s_median": round(median(fps), 1),
            "frames_per_s_min": round(min(fps), 1),
            "frames_per_s_max": round(max(fps), 1),
            "ms_per_frame_median": round(1e3 / median(fps), 3),
            "baseline_remap_per_s_median": round(median(base), 1),
            "frame_cost_in_remaps": round(median(base) / median(fps), 1),
        }
        if (h, wd) == (72, 128):
            entry["meets_target"] = bool(median(fps) >= TARGET_FPS)
        result["sizes"][f"{h}x{wd}"] = entry
    write(result, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
