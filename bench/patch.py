"""Aerial patch cutting speed on one core: milliseconds per 72x128 patch from the aligned map.

    python bench/patch.py [--repeats 7] [--patches 2000] [--out bench/results/patch.json]

Builds the `train` world's survey, aligns it with `offroad align` (in a temporary folder), loads
the map as onboard does, and cuts patches at random poses (PatchCutter.cut: one warpAffine,
the coverage count, the off-map fill). The result is the median over repeats of the mean time
per patch. Baseline, in the same run and interleaved: a plain cv2.warpAffine of the same size
from the same source (RGB, no coverage). Target: <= 1 ms per patch.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cv2  # noqa: E402
import numpy as np  # noqa: E402
from common import machine, median, pin_to_one_core, write  # noqa: E402

from firmware_sim.survey import LANDMARKS_CSV, SURVEY_IMAGE, write_survey  # noqa: E402
from firmware_sim.world import load_world  # noqa: E402
from onboard.aerial import PatchCutter, load_map  # noqa: E402
from tools import align  # noqa: E402

TARGET_MS = 1.0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--patches", type=int, default=2000)
    ap.add_argument("--core", type=int, default=None)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    core = pin_to_one_core(args.core)
    cv2.setNumThreads(1)
    w = load_world("train")
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        write_survey(w, d / "survey")
        home = f"{w.home.lat_deg:.9f},{w.home.lon_deg:.9f}"
        rc = align.main(["--image", str(d / "survey" / SURVEY_IMAGE), "--landmarks", str(d / "survey" / LANDMARKS_CSV),
                         "--out", str(d / "map"), "--home", home])
        if rc != 0:
            print("alignment failed", file=sys.stderr)
            return 1
        amap = load_map(d / "map")
    cutter = PatchCutter(amap)
    rng = np.random.default_rng(0)
    poses = [(rng.uniform(-55, 55), rng.uniform(-55, 55), rng.uniform(-math.pi, math.pi)) for _ in range(args.patches)]
    rgb = np.ascontiguousarray(cutter.source[..., :3])
    mats = [cutter.matrix(*p) for p in poses]
    size = (cutter.spec.cols, cutter.spec.rows)

    def run_cut() -> float:
        t0 = time.perf_counter()
        for p in poses:
            cutter.cut(*p)
        return (time.perf_counter() - t0) / len(poses) * 1e3

    def run_base() -> float:
        t0 = time.perf_counter()
        for m in mats:
            cv2.warpAffine(rgb, m, size, flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_CONSTANT)
        return (time.perf_counter() - t0) / len(mats) * 1e3

    run_cut()
    cut, base = [], []
    for _ in range(args.repeats):
        cut.append(run_cut())
        base.append(run_base())
    result = {
        "benchmark": "aerial patch cut (onboard.aerial.PatchCutter.cut)",
        "patch": f"{cutter.spec.rows}x{cutter.spec.cols}, {cutter.spec.length_m} m x {cutter.spec.width_m} m",
        "map_px": [amap.width_px, amap.height_px], "map_m_per_px": round(amap.resolution_m, 5), "source_level": cutter.level,
        "patches_per_repeat": len(poses), "repeats": args.repeats, "pinned_core": core, "machine": machine(),
        "ms_per_patch_median": round(median(cut), 4), "ms_per_patch_min": round(min(cut), 4), "ms_per_patch_max": round(max(cut), 4),
        "baseline_warpaffine_ms_median": round(median(base), 4),
        "target_ms": TARGET_MS, "meets_target": bool(median(cut) <= TARGET_MS),
    }
    write(result, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
