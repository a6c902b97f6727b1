"""Data collection speed: exploration samples (control steps with frame, patch, scan and
telemetry recorded) per wall second, with the emulator and the record-only on-board stack in
each worker process.

Measured: --samples with --workers (the target: 75,000 samples in <= 10 minutes on 2 cores),
and as the baseline in the same run, one worker on --baseline-samples.

    python bench/collect.py --json bench/results/collect.json
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine, write  # noqa: E402

from trainer.collect import CollectConfig, collect, ensure_map  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=75_000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--baseline-samples", type=int, default=3_000)
    ap.add_argument("--json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        amap = ensure_map("train", Path(d) / "map")
        base = collect(CollectConfig(samples=args.baseline_samples, out=f"{d}/base", workers=1, map_dir=str(amap)), progress_bar=False)
        full = collect(CollectConfig(samples=args.samples, out=f"{d}/full", workers=args.workers, map_dir=str(amap)), progress_bar=False)
    rate = full["samples"] / full["wall_s"]
    result = {
        "benchmark": "exploration data collection, samples per wall second (emulator + record-only on-board stack)",
        "machine": machine(),
        "measured": {"samples": full["samples"], "workers": args.workers, "wall_s": full["wall_s"], "samples_per_s": round(rate, 1),
                     "minutes_for_75000": round(75_000 / rate / 60, 2), "episodes": full["episodes"]},
        "baseline_one_worker": {"samples": base["samples"], "wall_s": base["wall_s"], "samples_per_s": round(base["samples"] / base["wall_s"], 1)},
        "target": {"samples": 75_000, "minutes": 10, "cores": 2},
        "notes": "one run each (a collection of 75,000 samples is its own repeat over ~100 episodes); map made before timing",
    }
    write(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
