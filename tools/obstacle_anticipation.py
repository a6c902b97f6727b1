"""Does a model see an obstacle coming while it drives, or only once the vehicle stands at it?

On policy an episode ends at the first collision, so what counts is the obstacle probability a
model gives the steps ahead while the vehicle still moves. The exploration, though, stands at
every obstacle the board's proximity stop halts it at until it is stuck, so many obstacle labels
belong to windows whose history of frames is one still view. This scores each model of a
reproduce run (its best.pt) on the run's validation windows:

- `approach`: the windows that start moving (at `--moving` m/s or more at their own sample) and
  meet the obstacle class later in their horizon (not at its first step): the obstacle
  probability at the first obstacle step, and how often it is 0.5 or more;
- the same windows with their history of frames replaced by the newest frame four times (a
  vehicle standing still, the same view): a model that gives the obstacle more there reads
  "obstacle" partly from "standing";
- the obstacle probability summed over the horizon (what the planner's objective weighs, at the
  SPEC's cost of 3 a step), on the approaching windows and on up to 1,000 moving windows whose
  horizon meets no obstacle (`clear`), with how often one of those gives a step p >= 0.5;
- `standing`: obstacle recall (the obstacle class the most likely) on the obstacle steps of the
  windows that start standing.

    python -m tools.obstacle_anticipation runs/paper [--moving 0.5] [--json OUT] [--png OUT]

Needs the train extra (torch). Every validation window of the dataset is scored, whatever
windows a model was trained on (trainer.train.TrainConfig.min_start_speed_mps), so that two runs
on the same data compare on the same windows.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from tools.run_models import score_run, write_outputs

VARIANTS = ("fusion", "ground", "air")


CLEAR_WINDOWS = 1000  # of the moving windows without an obstacle, this many, evenly spread


def select(labels: np.ndarray, speed: np.ndarray, obstacle: int, moving_mps: float) -> tuple[np.ndarray, ...]:
    """From each window's horizon labels [N, H] and start speed [N]: the approaching windows'
    indices and the step of their first obstacle label, the standing windows' indices (those
    with an obstacle label), and up to CLEAR_WINDOWS of the moving windows whose horizon meets no
    obstacle. A window of unknown speed is in none."""
    has = (labels == obstacle).any(1)
    first = np.argmax(labels == obstacle, axis=1)
    moving = speed >= moving_mps
    approach = np.flatnonzero(has & moving & (first > 0))
    standing = np.flatnonzero(has & (speed < moving_mps))
    clear = np.flatnonzero(~has & moving)
    clear = clear[np.linspace(0, len(clear) - 1, min(CLEAR_WINDOWS, len(clear))).astype(int)] if len(clear) else clear
    return approach, first[approach], standing, clear


def still(frames):
    """A history of frames [B, M, 3, H, W] as a vehicle standing still sees it: the newest, M times."""
    return frames[:, -1:].expand_as(frames).contiguous()


def score(run_dir: Path, windows, labels: np.ndarray, approach: np.ndarray, first: np.ndarray, standing: np.ndarray,
          clear: np.ndarray, progress: bool) -> dict:
    import torch
    from torch.utils.data import DataLoader, Subset
    from tqdm import tqdm

    from trainer.batch import collate
    from trainer.train import _images, load_run

    run = load_run(run_dir, "best")
    obstacle = run.model_config.num_classes - 1

    def probs(idx: np.ndarray, make_still: bool):
        out = []
        loader = DataLoader(Subset(windows, idx.tolist()), batch_size=128, collate_fn=collate)
        with torch.no_grad():
            for batch in tqdm(loader, desc=f"{run_dir.name}{' (still)' if make_still else ''}", unit="batch", disable=not progress):
                if make_still:
                    batch = {k: (still(v) if k in ("ground", "aerial") else v) for k, v in batch.items()}
                g, a = _images(batch, run.model_config)
                out.append(torch.softmax(run.model.rollout(run.model.encode(g, a), batch["actions"]), -1).numpy())
        return np.concatenate(out) if out else np.zeros((0, run.model_config.horizon, obstacle + 1))

    def mean(x: np.ndarray) -> float | None:
        return round(float(x.mean()), 4) if len(x) else None

    result: dict = {"checkpoint_step": run.step}
    for name, make_still in (("approach", False), ("approach_still", True)):
        every = probs(approach, make_still)[:, :, obstacle]
        p = every[np.arange(len(approach)), first]
        # the planner's objective sums the obstacle probability over the horizon (SPEC: cost 3 each)
        result[name] = {"mean_p": mean(p), "share_p_0.5": mean(p >= 0.5), "horizon_sum_p": mean(every.sum(1))}
    every = probs(clear, False)[:, :, obstacle]
    result["clear"] = {"horizon_sum_p": mean(every.sum(1)), "share_any_p_0.5": mean(every.max(1, initial=0.0) >= 0.5)}
    if len(standing):
        truth = labels[standing]
        hit = (probs(standing, False).argmax(-1) == obstacle) & (truth == obstacle)
        result["standing_recall"] = round(float(hit.sum() / (truth == obstacle).sum()), 4)
    else:
        result["standing_recall"] = None
    return result


def obstacle_anticipation(out: Path, moving_mps: float = 0.5, progress: bool = True) -> dict:
    from trainer.dataset import open_dataset

    if not any((out / "runs" / v).is_dir() for v in VARIANTS):
        raise FileNotFoundError(f"{out / 'runs'}: no trained model ({', '.join(VARIANTS)}) to score")
    _, val, info = open_dataset(out / "data", progress=progress)
    labels, _, _ = val.horizon_labels()
    approach, first, standing, clear = select(labels, val.start_speeds(), len(info.class_names) - 1, moving_mps)
    result = {"run": str(out), "moving_mps": moving_mps, "validation_windows": len(val), "approach_windows": int(len(approach)),
              "standing_windows": int(len(standing)), "clear_windows": int(len(clear)), "models": {}}
    for v in VARIANTS:
        if (out / "runs" / v).is_dir():
            result["models"][v] = score(out / "runs" / v, val, labels, approach, first, standing, clear, progress)
    return result


def plot(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    models = result["models"]
    x = np.arange(len(models))
    fig, ax = plt.subplots(figsize=(6, 4), dpi=110)
    for k, (key, label) in enumerate((("approach", "frames as driven"), ("approach_still", "newest frame held (standing)"))):
        ax.bar(x + (k - 0.5) * 0.4, [100 * (m[key]["share_p_0.5"] or 0) for m in models.values()], 0.4, label=label)
    ax.set_xticks(x, list(models))
    ax.set_ylabel("first obstacle step given p >= 0.5 (%)")
    ax.set_title(f"{result['approach_windows']:,} validation windows that start moving and meet an obstacle", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.obstacle_anticipation", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="an offroad reproduce folder (its data/ and runs/)")
    ap.add_argument("--moving", type=float, default=0.5, help="the least speed at a window's start that counts as moving, m/s [0.5]")
    ap.add_argument("--json", default=None, help="write the result here")
    ap.add_argument("--png", default=None, help="a bar chart here")
    args = ap.parse_args(argv)
    if not args.moving > 0:
        ap.error(f"--moving {args.moving}: a speed in m/s above 0")
    out = Path(args.run)
    result = score_run("obstacle_anticipation", out, {"--json": args.json, "--png": args.png}, lambda: obstacle_anticipation(out, args.moving))
    if result is None:
        return 2
    written = True
    try:
        write_outputs(result, args.json, args.png, plot)
    except OSError as e:  # a disk filled while scoring: said, and the result printed below all the same
        print(f"obstacle_anticipation: {e}", file=sys.stderr)
        written = False
    print(f"{result['approach_windows']:,} windows start moving and meet an obstacle later in their horizon; "
          f"{result['standing_windows']:,} start standing with one")
    for v, m in result["models"].items():
        a, s = m["approach"], m["approach_still"]
        recall = "-" if m["standing_recall"] is None else f"{100 * m['standing_recall']:.1f}%"
        if a["mean_p"] is None:
            print(f"{v}: no approaching window")
            continue
        print(f"{v} (step {m['checkpoint_step']:,}): first obstacle step p >= 0.5 in {100 * a['share_p_0.5']:.1f}% "
              f"(mean p {a['mean_p']:.3f}); newest frame held {100 * s['share_p_0.5']:.1f}% (mean p {s['mean_p']:.3f}); "
              f"standing recall {recall}; obstacle p summed over the horizon {a['horizon_sum_p']:.2f} on approach, "
              f"{m['clear']['horizon_sum_p']:.2f} on {result['clear_windows']:,} clear windows")
    return 0 if written else 2


if __name__ == "__main__":
    sys.exit(main())
