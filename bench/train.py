"""Training speed on real windows: samples per second, and the share of each optimiser step
spent waiting for its batch (target: <= 10%), from trainer/train.py's own per-step timing
(metrics.csv: data_wait_s, compute_s).

Measured on a labelled collection (--data; one is made with offroad collect + label when not
given): the fusion model at batch 32 with the data loader in the training process
(num_workers 0) and, in the same run as the comparisons, with one loader worker process, and
with the convolutions' activations in the layout before (channels first, every layer padded by a
copy: trainer.model.ConvBranch). --threads: torch's threads (the profiles of `offroad reproduce`
train two models at a time on one thread each).

    python bench/train.py --json bench/results/train.json
    python bench/train.py --threads 1 --json bench/results/train_1thread.json
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine, step_times, write  # noqa: E402


def measure(data: str, run_dir: Path, steps: int, workers: int, variant: str, threads: int, layout: str = "channels_last") -> dict:
    import torch

    from trainer import train
    from trainer.model import ConvBranch

    was = ConvBranch.memory_format
    ConvBranch.memory_format = torch.channels_last if layout == "channels_last" else torch.contiguous_format
    try:
        code = train.main(["--data", data, "--run-dir", str(run_dir), "--variant", variant, "--max-steps", str(steps),
                           "--eval-every", str(10 * steps), "--checkpoint-every", str(10 * steps), "--num-workers", str(workers),
                           "--torch-threads", str(threads), "--no-progress", "--no-tensorboard", "--no-auto-resume"])
    finally:
        ConvBranch.memory_format = was
    if code != 0:
        raise RuntimeError("training failed")
    wait, comp = map(np.array, step_times(run_dir, 10))  # past the first steps' warm-up
    step = wait + comp
    return {"num_workers": workers, "layout": layout, "torch_threads": threads, "steps_timed": len(step), "median_step_s": round(float(np.median(step)), 4),
            "samples_per_s": round(32 / float(np.median(step)), 1), "data_wait_share": round(float(wait.sum() / step.sum()), 4),
            "median_data_wait_s": round(float(np.median(wait)), 5)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", help="a labelled collection (offroad collect + offroad label)")
    ap.add_argument("--steps", type=int, default=150)
    ap.add_argument("--variant", default="fusion")
    ap.add_argument("--threads", type=int, default=2, help="torch threads")
    ap.add_argument("--json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        data = args.data
        if data is None:
            from onboard.recorder.drivelog import find_drives
            from trainer.collect import CollectConfig, collect
            from trainer.label import LabelConfig, label_drives

            data = f"{d}/data"
            collect(CollectConfig(samples=3000, out=data), progress_bar=False)
            label_drives(find_drives(data), LabelConfig(), progress=False)
        in_process = measure(data, Path(d) / "run0", args.steps, 0, args.variant, args.threads)
        one_worker = measure(data, Path(d) / "run1", args.steps, 1, args.variant, args.threads)
        before = measure(data, Path(d) / "run2", args.steps, 0, args.variant, args.threads, layout="channels_first")
    result = {
        "benchmark": f"training the {args.variant} model on real windows, batch 32 (trainer/train.py's own step timing)",
        "machine": machine(),
        "measured": in_process,
        "comparison_one_loader_worker": one_worker,
        "baseline_channels_first": before,
        "speedup_over_channels_first": round(before["median_step_s"] / in_process["median_step_s"], 3),
        "target": {"data_wait_share_max": 0.10},
    }
    write(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
