"""Validation accuracy by how far each window turns: where the aerial view should help.

The paper found fusion's gain over the ground camera alone at turning trajectories (the aerial
image sees round the bend). This splits a reproduce run's validation windows by the heading
change over their horizon (degrees, 0-180) and scores each model of the run (its best.pt, the
checkpoint the report and the export use) on each range: mean accuracy over the horizon,
fusion's lead over ground-only, and the report's "current class held" yardstick (how often the
terrain ahead is the terrain of now); and each range again by what hides the window's path (in
the open, through tall grass, under canopy: the emulator's truth), to tell a lead on turns from
a lead in the grass.

    python -m tools.turn_accuracy runs/paper [--bins 0,45,90,135,180] [--json OUT] [--png OUT]

Needs the train extra (torch). Windows whose heading is not known count in no range.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from tools.run_models import score_run, write_outputs

VARIANTS = ("fusion", "ground", "air")


def parse_bins(text: str) -> list[float]:
    bins = [float(b) for b in text.split(",")]
    if len(bins) < 2 or any(b >= c for b, c in zip(bins, bins[1:])) or bins[0] < 0 or bins[-1] > 180:
        raise ValueError(f"--bins must rise from 0 or more to 180 or less, at least two edges: {text!r}")
    return bins


def bin_masks(turn_deg: np.ndarray, bins: list[float]) -> list[np.ndarray]:
    """A mask of the windows in each range [lo, hi), the last one [lo, hi]; NaN in none."""
    last = len(bins) - 2
    return [(turn_deg >= lo) & ((turn_deg < hi) if k < last else (turn_deg <= hi)) for k, (lo, hi) in enumerate(zip(bins, bins[1:]))]


def window_accuracy(run_dir: Path, val, progress: bool) -> tuple[np.ndarray, int]:
    """Each validation window's accuracy over the horizon under the run's best checkpoint."""
    import torch
    from torch.utils.data import DataLoader
    from tqdm import tqdm

    from trainer.batch import collate
    from trainer.train import _images, load_run

    run = load_run(run_dir, "best")
    acc = np.empty(len(val))
    loader = DataLoader(val, batch_size=256, collate_fn=collate)
    i = 0
    with torch.no_grad():
        for batch in tqdm(loader, desc=f"scoring {run_dir.name}", unit="batch", disable=not progress):
            g, a = _images(batch, run.model_config)
            pred = run.model.rollout(run.model.encode(g, a), batch["actions"]).argmax(-1)
            acc[i : i + len(pred)] = (pred == batch["labels"]).double().mean(1).numpy()
            i += len(pred)
    return acc, run.step


def turn_accuracy(out: Path, bins: list[float], progress: bool = True) -> dict:
    from firmware_sim.sensors.camera import CameraParams
    from trainer.dataset import open_dataset

    if not any((out / "runs" / v).is_dir() for v in VARIANTS):
        raise FileNotFoundError(f"{out / 'runs'}: no trained model ({', '.join(VARIANTS)}) to score")
    _, val, _ = open_dataset(out / "data", progress=progress)
    labels, now, turn = val.horizon_labels()
    ranges = bin_masks(turn, bins)
    hidden = val.path_hidden()
    result = {"run": str(out), "bins_deg": bins, "windows": [int(m.sum()) for m in ranges], "accuracy": {}, "checkpoint_step": {}}
    # The yardstick of the report's "current class held": the window's own label for its whole
    # horizon (windows whose own label is known). Near it, the terrain ahead is the terrain of now.
    held = np.where(now >= 0, (labels == now[:, None]).mean(1), np.nan)
    result["current_class_held"] = [round(float(np.nanmean(held[m])), 4) if np.isfinite(held[m]).any() else None for m in ranges]
    # The geometry: the share of each range whose path ends outside the ground camera's field
    # of view (seen from where the window starts): there only the aerial image saw it.
    half_fov = CameraParams().hfov_deg / 2
    ends = val.path_end_bearings()
    result["ground_camera_half_fov_deg"] = half_fov
    result["path_ends_outside_ground_view"] = [round(float((ends[m] > half_fov).mean()), 4) if m.any() else None for m in ranges]
    # Each range again by what hides the window's path (emulator drives only): where the ground
    # camera sees the path, a lead of fusion's cannot come from the grass it cannot see through.
    places = {name: [m & in_place for m in ranges] for name, in_place in place_masks(hidden).items()}
    result["places"] = {name: {"windows": [int(m.sum()) for m in masks], "accuracy": {}} for name, masks in places.items()}
    for v in VARIANTS:
        if not (out / "runs" / v).is_dir():
            continue
        acc, step = window_accuracy(out / "runs" / v, val, progress)
        result["accuracy"][v] = mean_per_range(acc, ranges)
        result["checkpoint_step"][v] = step
        for name, masks in places.items():
            result["places"][name]["accuracy"][v] = mean_per_range(acc, masks)
    for part in (result, *result["places"].values()):
        a = part["accuracy"]
        if "fusion" in a and "ground" in a:
            part["fusion_minus_ground"] = [None if f is None or g is None else round(f - g, 4) for f, g in zip(a["fusion"], a["ground"])]
    return result


def place_masks(hidden: np.ndarray) -> dict[str, np.ndarray]:
    """Which windows' paths run in each place, from their `hidden` bits (-1 unknown: none); grass
    and canopy overlap where grass grows under a crown."""
    from trainer.batch import HIDDEN_CANOPY, HIDDEN_GRASS

    known = hidden >= 0
    return {"open": hidden == 0, "grass": known & ((hidden & HIDDEN_GRASS) > 0), "canopy": known & ((hidden & HIDDEN_CANOPY) > 0)}


PLACE_WORDS = {"open": "in the open", "grass": "through tall grass", "canopy": "under canopy"}


def mean_per_range(acc: np.ndarray, masks: list[np.ndarray]) -> list[float | None]:
    return [round(float(acc[m].mean()), 4) if m.any() else None for m in masks]


def plot(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    bins, acc = result["bins_deg"], result["accuracy"]
    x = np.arange(len(bins) - 1)
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    width = 0.8 / max(1, len(acc))
    for k, (v, ys) in enumerate(acc.items()):
        ax.bar(x + (k - (len(acc) - 1) / 2) * width, [100 * (y or 0) for y in ys], width, label=v)
    held = [(k, 100 * y) for k, y in enumerate(result["current_class_held"]) if y is not None]
    ax.hlines([y for _, y in held], [k - 0.45 for k, _ in held], [k + 0.45 for k, _ in held], colors="black", lw=2, label="current class held")
    ax.set_xticks(x, [f"{lo:g}-{hi:g}°\n{n:,} windows" for lo, hi, n in zip(bins, bins[1:], result["windows"])])
    lows = [100 * y for ys in [*acc.values(), result["current_class_held"]] for y in ys if y is not None]
    ax.set_ylim(max(0.0, min(lows, default=0) - 10), 100)
    ax.set_ylabel("mean accuracy over the horizon (%)")
    ax.set_title("validation accuracy by heading change over the horizon")
    ax.legend(loc="upper left", ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.turn_accuracy", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="an offroad reproduce folder (its data/ and runs/)")
    ap.add_argument("--bins", default="0,45,90,135,180", help="edges of the heading-change ranges, degrees [0,45,90,135,180]")
    ap.add_argument("--json", default=None, help="write the result here")
    ap.add_argument("--png", default=None, help="a bar chart here")
    args = ap.parse_args(argv)
    try:
        bins = parse_bins(args.bins)
    except ValueError as e:
        ap.error(str(e))
    out = Path(args.run)
    result = score_run("turn_accuracy", out, {"--json": args.json, "--png": args.png}, lambda: turn_accuracy(out, bins))
    if result is None:
        return 2
    write_outputs(result, args.json, args.png, plot)
    for k, (lo, hi) in enumerate(zip(bins, bins[1:])):
        row = "  ".join(f"{v} {100 * ys[k]:.1f}%" for v, ys in result["accuracy"].items() if ys[k] is not None)
        if result["current_class_held"][k] is not None:
            row += f"  (current class held {100 * result['current_class_held'][k]:.1f}%)"
        if result["path_ends_outside_ground_view"][k] is not None:
            row += f"  (path ends outside the ground camera's view: {100 * result['path_ends_outside_ground_view'][k]:.0f}%)"
        print(f"{lo:g}-{hi:g} deg, {result['windows'][k]:,} windows: {row}")
        for name, part in result["places"].items():
            if part["windows"][k]:
                row = "  ".join(f"{v} {100 * ys[k]:.1f}%" for v, ys in part["accuracy"].items() if ys[k] is not None)
                print(f"    path {PLACE_WORDS[name]}, {part['windows'][k]:,} windows: {row}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
