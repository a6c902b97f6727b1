"""Two trainings at once against one after the other (`offroad reproduce --train-jobs`): the
optimiser steps per second of each model alone on all the CPUs, and of fusion beside ground and
beside air on a share each, from trainer/train.py's own per-step timing (metrics.csv), and what
that makes of a profile's three trainings.

    python bench/train_jobs.py --data runs/small/data --json bench/results/train_jobs.json

Each model trains as the profiles train it (mirror 0.5; fusion with view dropout 0.3), in a
process of its own (`python -m trainer.train`). Beside fusion, the other model trains until
fusion's steps are done, so every step timed ran while both did; the first --skip steps of each
are left out (start-up). The profile estimates count steps only, not validations or checkpoints.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import machine, step_times, write  # noqa: E402

from trainer.cores import usable_cores  # noqa: E402

VARIANTS = ("fusion", "ground", "air")


def command(data: str, run_dir: Path, variant: str, steps: int, threads: int) -> list[str]:
    return ([sys.executable, "-m", "trainer.train", "--data", data, "--run-dir", str(run_dir), "--variant", variant,
             "--max-steps", str(steps), "--eval-every", str(10 * steps), "--checkpoint-every", str(10 * steps),
             "--torch-threads", str(threads), "--mirror", "0.5", "--no-progress", "--no-tensorboard", "--no-auto-resume"]
            + (["--view-dropout", "0.3"] if variant == "fusion" else []))


def dataset_name(data: str) -> dict:
    """The dataset's hash and size as trainer/dataset.py wrote them (dataset.json), where it did."""
    import json

    from trainer.dataset import INFO

    f = Path(data) / INFO
    info = json.loads(f.read_text()) if f.exists() else {}
    return {k: info[k] for k in ("dataset_hash", "train_windows", "val_windows") if k in info}


def steps_per_s(run_dir: Path, skip: int) -> dict:
    wait, compute = step_times(run_dir, skip)
    step = np.array(wait) + np.array(compute)
    if step.size == 0:
        raise RuntimeError(f"{run_dir}: no steps past the first {skip}")
    return {"steps_timed": int(step.size), "median_step_s": round(float(np.median(step)), 4),
            "steps_per_s": round(1.0 / float(np.median(step)), 2)}


def alone(data: str, tmp: Path, variant: str, steps: int, threads: int, skip: int) -> dict:
    run_dir = tmp / f"{variant}-alone"
    subprocess.run(command(data, run_dir, variant, steps, threads), cwd=ROOT, check=True, capture_output=True)
    return {"torch_threads": threads, **steps_per_s(run_dir, skip)}


def beside_fusion(data: str, tmp: Path, partner: str, steps: int, threads: int, skip: int) -> dict:
    f_dir, p_dir = tmp / f"fusion-beside-{partner}", tmp / f"{partner}-beside-fusion"
    other = subprocess.Popen(command(data, p_dir, partner, 100 * steps, threads), cwd=ROOT,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        subprocess.run(command(data, f_dir, "fusion", steps, threads), cwd=ROOT, check=True, capture_output=True)
    finally:
        other.terminate()
        other.wait()
    return {"torch_threads": threads, "fusion": steps_per_s(f_dir, skip), partner: steps_per_s(p_dir, skip)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="a reproduce run's data folder (collected, labelled)")
    ap.add_argument("--steps", type=int, default=400, help="fusion's steps per measurement")
    ap.add_argument("--skip", type=int, default=50, help="first steps of each training left out of the timing")
    ap.add_argument("--profile-steps", type=int, nargs="+", default=[8000, 28000],
                    help="steps per model of the profiles to estimate (small, paper)")
    ap.add_argument("--json")
    args = ap.parse_args()
    cpus = usable_cores()
    if cpus < 2:
        print("train_jobs: needs 2 or more CPUs (two trainings at once)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="offroad-train-jobs-") as d:
        tmp = Path(d)
        solo = {}
        for v in VARIANTS:
            print(f"train_jobs: {v} alone on {cpus} threads ...", file=sys.stderr, flush=True)
            solo[v] = alone(args.data, tmp, v, args.steps, cpus, args.skip)
        pairs = {}
        for partner in ("ground", "air"):
            print(f"train_jobs: fusion beside {partner}, {cpus // 2} thread(s) each ...", file=sys.stderr, flush=True)
            pairs[partner] = beside_fusion(args.data, tmp, partner, args.steps, cpus // 2, args.skip)
    estimates = {}
    for n in args.profile_steps:
        one_after = sum(n / solo[v]["steps_per_s"] for v in VARIANTS)
        # fusion on one worker throughout; ground, then air, on the other
        fusion_s = n / np.mean([pairs[p]["fusion"]["steps_per_s"] for p in ("ground", "air")])
        others_s = n / pairs["ground"]["ground"]["steps_per_s"] + n / pairs["air"]["air"]["steps_per_s"]
        estimates[f"{n}_steps"] = {"one_after_the_other_min": round(one_after / 60, 1), "two_at_a_time_min": round(max(fusion_s, others_s) / 60, 1),
                                   "speedup": round(one_after / max(fusion_s, others_s), 2)}
    write({"benchmark": "optimiser steps per second of the three models alone on all CPUs and two at a time (fusion beside ground, "
                        "beside air) on a share each; batch 32, the profiles' augmentation; trainer/train.py's own step timing",
           "machine": machine(), "dataset": dataset_name(args.data), "steps": args.steps, "skipped_steps": args.skip,
           "alone": solo, "beside_fusion": pairs, "profile_estimates": estimates}, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
