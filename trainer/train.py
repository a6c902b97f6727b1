"""Off-policy training of the terrain model (the paper's Sec. "Off-Policy Training").

    offroad train --data DATASET --run-dir runs/fusion                 # one process
    torchrun --nproc_per_node 2 -m trainer.train --data DATASET ...    # DistributedDataParallel, gloo on CPU

Loss: cross-entropy summed over the H steps (mean over the batch) + l2 * sum of squared weights;
Adam. The run directory holds config.json, checkpoints/ (atomic; a killed run resumes from the
last one), metrics.csv, val_accuracy.json/.png (per-horizon validation accuracy, the paper's
Fig. 6) and tb/ when TensorBoard is installed. `train(config, train_ds, val_ds, info)` takes any
datasets in the trainer/batch.py format.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import io
import json
import math
import os
import random
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.distributed as dist
import torch.nn.functional as F
from torch.nn.parallel import DistributedDataParallel
from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn
from torch.utils.data import DataLoader, DistributedSampler

from onboard.aerial.patch import PatchSpec
from trainer.batch import HIDDEN_CANOPY, HIDDEN_GRASS, DatasetInfo, check_item, collate
from trainer.files import atomic_write, set_aside_checkpoints
from trainer.model import (
    DEFAULT_HIDDEN_SIZE,
    ConvBranch,
    ModelConfig,
    TerrainModel,
    check_view_dropout,
    frames_to_input,
    l2_penalty,
)

CHECKPOINT_FORMAT = 1


@dataclass
class TrainConfig:
    run_dir: str = "runs/default"
    data: str | None = None  # dataset path for trainer.dataset.open_dataset, or synthetic[:N]
    variant: str = "fusion"  # fusion | ground | air
    hidden_size: int = DEFAULT_HIDDEN_SIZE
    state_fc_size: int = 256  # the layer between the image features and the LSTM's initial state
    dropout: float = 0.0
    view_dropout: float = 0.0  # fusion: share of samples with one view's features zeroed
    path_readout: int = 0  # fusion, air: aerial channels read along each step's path (ModelConfig.path_readout)
    # share of training samples mirrored left-right (trainer.train.mirror): what the exploration met
    # on its right it is also shown on its left. 0: the paper's training, no augmentation.
    mirror: float = 0.0
    # per-class weights of the training loss, comma-separated in class order ("1,1,1,4"); unset: the
    # paper's unweighted cross-entropy. The validation loss stays unweighted.
    class_weights: str | None = None
    # 0: every window. Else only the windows whose vehicle moves at least this fast (m/s) at their
    # own sample, in training and validation: the planner plans while driving, and the exploration
    # stands at each obstacle it is stopped for until it is "stuck", so about half the obstacle
    # labels of the windows follow a still history of frames, from which a model learns to read
    # "obstacle" as "standing" (tools/obstacle_anticipation).
    min_start_speed_mps: float = 0.0
    batch_size: int = 32  # per process; the global batch is batch_size x processes
    lr: float = 1e-4
    l2: float = 1e-6  # lambda of the L2 weight penalty (added to the loss)
    # 0: validation, best.pt and export take the weights as trained. Else an exponential moving
    # average of them, updated after every step with this decay (0.999: about the last 1,000
    # steps): at a constant learning rate the weights of one step wander, and the validation
    # accuracy with them, by a point or more between evaluations 2,000 steps apart.
    ema_decay: float = 0.0
    max_steps: int = 28000  # optimiser steps (the paper: "over 28,000 timesteps")
    eval_every: int = 1000
    checkpoint_every: int = 1000
    keep_checkpoints: int = 3
    val_max_windows: int = 0  # 0: the whole validation set; else this many, spread over it (every drive)
    seed: int = 0
    num_workers: int = 0
    torch_threads: int = 0  # 0: torch's default (per process)
    device: str = "cpu"  # cpu | cuda | cuda:N | auto (cuda when there is one); under torchrun, cuda is the local rank's GPU
    progress: bool = True
    progress_row: int = 0  # the bar's line when several trainings share a terminal (offroad reproduce --train-jobs)
    tensorboard: bool = True  # used when installed
    check_items: bool = True  # validate the first items against the window format
    resume: str | None = None  # a checkpoint path, or "last"; the run dir's last one is used anyway unless no_auto_resume
    no_auto_resume: bool = False

    def __post_init__(self) -> None:
        counts = {"batch_size": 1, "max_steps": 1, "eval_every": 1, "checkpoint_every": 1, "keep_checkpoints": 1,
                  "hidden_size": 1, "state_fc_size": 1, "path_readout": 0, "val_max_windows": 0, "num_workers": 0, "torch_threads": 0}
        for name, least in counts.items():
            if getattr(self, name) < least:
                raise ValueError(f"--{name.replace('_', '-')} must be {least} or more, not {getattr(self, name)}")
        if not (0 < self.lr < math.inf) or not (0 <= self.l2 < math.inf):
            raise ValueError(f"--lr must be positive and --l2 not negative (finite), not {self.lr} and {self.l2}")
        if not 0 <= self.dropout < 1:
            raise ValueError(f"--dropout must be in [0, 1), not {self.dropout}")
        check_view_dropout(self.view_dropout)
        check_mirror(self.mirror)
        check_ema_decay(self.ema_decay)
        check_min_start_speed(self.min_start_speed_mps)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


# ---------------------------------------------------------------- data

def open_data(data: str, config: TrainConfig | None = None):
    """(train_ds, val_ds, info) for `--data`: synthetic[:N] or a dataset path (trainer.dataset)."""
    if data == "synthetic" or data.startswith("synthetic:"):
        from trainer.synthetic import open_synthetic

        if config and config.min_start_speed_mps:
            raise ValueError(f"--data {data}: synthetic windows have no speed for --min-start-speed-mps")
        _, _, n = data.partition(":")
        if n and (not n.isdigit() or int(n) < 4):
            raise ValueError(f"--data {data}: synthetic:N needs a whole number N of 4 or more windows")
        return open_synthetic(int(n) if n else 512, seed=config.seed if config else 0)
    from trainer.dataset import open_dataset  # the dataset module (data collection, labels, windows)

    train_ds, val_ds, info = open_dataset(data)
    least = config.min_start_speed_mps if config else 0.0
    if least > 0:
        n_train, n_val = len(train_ds), len(val_ds)
        train_ds, val_ds = train_ds.moving(least), val_ds.moving(least)
        print(f"train: the windows moving at {least:g} m/s or more at their start: {len(train_ds):,} of {n_train:,} "
              f"training, {len(val_ds):,} of {n_val:,} validation", file=sys.stderr)
        if not len(train_ds) or not len(val_ds):
            raise ValueError(f"--min-start-speed-mps {least:g}: no training or no validation window left")
    return train_ds, val_ds, info


# ---------------------------------------------------------------- checkpoints

def checkpoint_paths(run_dir: str | Path) -> list[Path]:
    d = Path(run_dir) / "checkpoints"
    return sorted(d.glob("step_*.pt")) if d.is_dir() else []


def load_checkpoint(path: str | Path) -> dict:
    try:
        ck = torch.load(path, map_location="cpu", weights_only=False)
    except FileNotFoundError:
        raise
    except Exception as e:  # noqa: BLE001 - a torn or foreign file: one clear error type for the callers
        raise ValueError(f"{path}: unreadable checkpoint ({type(e).__name__}: {e})") from e
    if not isinstance(ck, dict) or ck.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(f"{path}: not an offroad checkpoint (format {ck.get('format') if isinstance(ck, dict) else '?'})")
    return ck


def last_checkpoint(run_dir: str | Path) -> tuple[Path, dict] | None:
    """The newest checkpoint that loads (an unreadable one is skipped, not fatal)."""
    for p in reversed(checkpoint_paths(run_dir)):
        try:
            return p, load_checkpoint(p)
        except Exception as e:  # noqa: BLE001 - fall back to the previous checkpoint
            print(f"train: skipping unreadable checkpoint {p}: {e}", file=sys.stderr)
    return None


def _rng_state(device: torch.device = torch.device("cpu")) -> dict:
    """The random streams a training draws from: the CPU's, and on a GPU its own generator's
    (dropout, view dropout and the mirror draw there when the model trains there)."""
    state = {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}
    if device.type == "cuda":
        state["cuda"] = torch.cuda.get_rng_state(device)
    return state


def _set_rng_state(s: dict, device: torch.device = torch.device("cpu")) -> None:
    """Restore _rng_state's streams. A checkpoint saved on the CPU has no GPU stream (the GPU's
    stays as seeded) and one saved on a GPU resumes on the CPU without its GPU stream."""
    torch.set_rng_state(s["torch"])
    np.random.set_state(s["numpy"])
    random.setstate(s["python"])
    if device.type == "cuda" and s.get("cuda") is not None:
        torch.cuda.set_rng_state(s["cuda"], device)


# The settings of a training that decide its weights (beside the dataset and the model config
# the dataset gives): a run resumed with another of them would go on as neither run, so it is
# refused. The rest (max_steps: a longer run continuing; eval_every, checkpoint_every,
# keep_checkpoints, progress, tensorboard, torch_threads, device, num_workers, data, run_dir
# and how the run resumes) may change on resume. val_max_windows decides which checkpoint best.pt holds: the losses it
# compares must be over the same windows.
RESUME_FIXED = ("variant", "hidden_size", "state_fc_size", "dropout", "view_dropout", "path_readout", "lr", "batch_size", "l2", "seed",
                "mirror", "class_weights", "val_max_windows", "ema_decay", "min_start_speed_mps")


def _setting(name: str, value: Any) -> Any:
    """A setting as compared on resume: class weights as numbers ("1,1,1,4" is "1,1,1,4.0")."""
    if name == "class_weights" and value:
        try:
            return tuple(float(v) for v in str(value).split(","))
        except ValueError:
            return value
    return value


def _word(value: Any) -> str:
    return "none" if value is None else str(value)


def resume_differences(ck: dict, config: TrainConfig, world: int) -> list[str]:
    """Each setting that decides the weights and is not the checkpoint's, in words. A key the
    checkpoint lacks (a field added since) had the default it was trained with; a checkpoint
    from before the process count was kept has one RNG state per process."""
    defaults, saved = TrainConfig(), ck.get("train_config", {})
    out = []
    for name in RESUME_FIXED:
        was, now = saved.get(name, getattr(defaults, name)), getattr(config, name)
        if _setting(name, was) != _setting(name, now):
            out.append(f"--{name.replace('_', '-')} {_word(was)} (this run's {_word(now)})")
    was_world = int(ck.get("world_size", len(ck.get("rng", [None]))))
    if was_world != world:
        out.append(f"{was_world} process(es) (this run's {world}): the global batch and the data order are per process count")
    return out


@dataclass
class RunInfo:
    model: TerrainModel
    model_config: ModelConfig
    train_config: TrainConfig
    dataset_hash: str
    checkpoint_path: Path
    step: int


def best_checkpoint_path(run_dir: str | Path) -> Path:
    """The checkpoint of the evaluation with the lowest validation loss (written as training goes)."""
    return Path(run_dir) / "checkpoints" / "best.pt"


def load_run(run_dir: str | Path, checkpoint: str | Path | None = None) -> RunInfo:
    """The model of a run directory for export and evaluation: checkpoint "best" (the lowest
    validation loss; the last where a run has none), "last", None (= "last") or a file."""
    run_dir = Path(run_dir)
    if checkpoint == "best" and best_checkpoint_path(run_dir).exists():
        checkpoint = best_checkpoint_path(run_dir)
    elif checkpoint in ("best", "last"):
        if checkpoint == "best" and checkpoint_paths(run_dir):
            print(f"train: {run_dir} has no best.pt (no validation pass has saved one); using its last checkpoint",
                  file=sys.stderr)
        checkpoint = None
    if checkpoint is not None:
        path, ck = Path(checkpoint), load_checkpoint(checkpoint)
    else:
        found = last_checkpoint(run_dir)
        if found is None:
            raise FileNotFoundError(f"{run_dir}: no checkpoints (is it a training run directory?)")
        path, ck = found
    mc = ModelConfig.from_dict(ck["model_config"])
    tc_fields = {f.name for f in dataclasses.fields(TrainConfig)}
    tc = TrainConfig(**{k: v for k, v in ck["train_config"].items() if k in tc_fields})
    model = TerrainModel(mc)
    model.load_state_dict(ck.get("ema_model", ck["model"]))  # the averaged weights where the run kept them: what it validated
    return RunInfo(model.eval(), mc, tc, ck["dataset_hash"], path, int(ck["step"]))


# ---------------------------------------------------------------- metrics

class Metrics:
    """metrics.csv (one row per logged step; rows past a resumed step are dropped so a resumed
    run's file reads as an uninterrupted one), TensorBoard when installed."""

    FIELDS = ["step", "epoch", "time_s", "train_loss", "train_ce_per_step", "lr", "val_loss", "val_accuracy", "steps_per_s",
              "data_wait_s", "compute_s"]

    def __init__(self, run_dir: Path, resume_step: int, tensorboard: bool):
        self.path = run_dir / "metrics.csv"
        rows = []
        if self.path.exists() and resume_step > 0:
            with open(self.path, newline="") as f:
                rows = [r for r in csv.DictReader(f) if r.get("step") and int(r["step"]) <= resume_step]
        with open(self.path, "w", newline="") as f:
            w = csv.DictWriter(f, self.FIELDS)
            w.writeheader()
            w.writerows(rows)
        self.tb = None
        if tensorboard:
            try:
                from torch.utils.tensorboard import SummaryWriter

                self.tb = SummaryWriter(str(run_dir / "tb"), purge_step=resume_step + 1 if resume_step else None)
            except Exception:  # noqa: BLE001 - TensorBoard is optional
                self.tb = None

    def log(self, row: dict) -> None:
        with open(self.path, "a", newline="") as f:
            csv.DictWriter(f, self.FIELDS).writerow({k: row.get(k, "") for k in self.FIELDS})
            f.flush()
        if self.tb is not None:
            for k, v in row.items():
                if k not in ("step", "epoch") and isinstance(v, (int, float)):
                    self.tb.add_scalar(k, v, row["step"])

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()


def improves(ev: dict, best: dict | None) -> bool:
    """Whether an evaluation replaces best.pt: a finite loss over some windows, lower than the
    best one's (the earlier evaluation keeps a tie)."""
    loss = ev["val_loss"]
    return ev["windows"] > 0 and math.isfinite(loss) and (best is None or loss < best["val_loss"])


def _best_on_resume(run_dir: Path, ck: dict | None, step: int, dataset_hash: str) -> dict | None:
    """What best.pt holds, checked against the checkpoint the run resumes from; a best.pt that
    does not belong to this run's history (another run, a later step, a fresh start) is removed
    so that the next evaluation writes one."""
    path = best_checkpoint_path(run_dir)
    best = None if ck is None else ck.get("best")
    if not path.exists():
        return None
    try:
        on_disk = load_checkpoint(path)
    except ValueError:
        on_disk = None
    history = {} if ck is None else {e["step"]: e for e in ck.get("val_history", [])}
    if on_disk is not None and ck is not None and on_disk["dataset_hash"] == dataset_hash and on_disk["step"] <= step:
        s = on_disk["step"]
        if best is not None and on_disk.get("best") == best:
            return best
        if best is None and "best" not in ck and s in history:  # a checkpoint from before the "best" entry
            return {"step": s, "val_loss": history[s]["val_loss"]}
    path.unlink()
    return None


def write_val_accuracy(run_dir: Path, history: list[dict], best: dict | None = None) -> None:
    """val_accuracy.json (every evaluation, and the step and loss of the one best.pt holds) and
    val_accuracy.png (accuracy per horizon step at the last evaluation)."""
    doc = {"evaluations": history, "best": None if best is None else {**best, "by": "val_loss", "checkpoint": "checkpoints/best.pt"}}
    atomic_write(run_dir / "val_accuracy.json", lambda f: f.write(json.dumps(doc, indent=1).encode()))
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception:  # noqa: BLE001 - the JSON is the record; the plot is a convenience
        return
    last = history[-1]
    steps = np.arange(1, len(last["horizon_accuracy"]) + 1)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(steps, last["horizon_accuracy"], "o-", label="all windows")
    for key, label in (("turn_horizon_accuracy", "turning (>= 45 deg)"), ("straight_horizon_accuracy", "not turning")):
        if last.get(key):
            ax.plot(steps, last[key], "s--", label=label)
    ax.set_xlabel("prediction step i (t + i)")
    ax.set_ylabel("validation accuracy")
    ax.set_ylim(0, 1)
    ax.set_title(f"{last['variant']}: step {last['step']}, {last['windows']} windows")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    buf = _png(fig)
    plt.close(fig)
    atomic_write(run_dir / "val_accuracy.png", lambda f: f.write(buf))


def exported_evaluation(run: str | Path) -> dict:
    """The validation entry of the checkpoint that export takes by default (best.pt: the lowest
    validation loss; the newest entry for a run from before best.pt)."""
    doc = json.loads((Path(run) / "val_accuracy.json").read_text())
    by_step = {e["step"]: e for e in doc["evaluations"]}
    return by_step.get((doc.get("best") or {}).get("step"), doc["evaluations"][-1])


def _png(fig) -> bytes:
    b = io.BytesIO()
    fig.savefig(b, format="png", dpi=100)
    return b.getvalue()


# ---------------------------------------------------------------- evaluation

def _images(batch: dict, mc: ModelConfig, device: torch.device = torch.device("cpu")) -> tuple[torch.Tensor | None, torch.Tensor | None]:
    # uint8 goes to the device (a quarter of the bytes), the conversion to float happens there,
    # after the uint8 is put in the convolutions' memory order (a quarter of the bytes again)
    def one(frames: torch.Tensor) -> torch.Tensor:
        return frames_to_input(frames.to(device, non_blocking=True), ConvBranch.memory_format)

    return (one(batch["ground"]) if mc.uses_ground else None), (one(batch["aerial"]) if mc.uses_aerial else None)


def check_ema_decay(decay: float) -> None:
    if not 0 <= decay < 1:
        raise ValueError(f"--ema-decay must be in [0, 1) (0: no average), not {decay}")


def check_min_start_speed(speed_mps: float) -> None:
    if not 0 <= speed_mps < math.inf:
        raise ValueError(f"--min-start-speed-mps {speed_mps}: a speed in m/s, 0 or more")


def check_mirror(share: float) -> None:
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"--mirror {share}: a share of the training samples, from 0 to 1")


def mirror(g: torch.Tensor | None, a: torch.Tensor | None, actions: torch.Tensor, share: float
           ) -> tuple[torch.Tensor | None, torch.Tensor | None, torch.Tensor]:
    """Mirror a random `share` of the batch across the vehicle's heading: every image flipped left
    to right (the camera sits on the centre line and the aerial patch's columns run across the
    heading, centred on the vehicle), the steering negated (+1 full right becomes full left). The
    labels stay: the mirrored drive meets the same terrain, and the obstacle label (the Lidar along
    the commanded path) is mirrored with the path. The world has no left or right but its sun."""
    if share <= 0.0:
        return g, a, actions
    flip = torch.rand(actions.shape[0], device=actions.device) < share  # the batch is on one device
    sel = flip.view(-1, 1, 1, 1)
    g = None if g is None else torch.where(sel, g.flip(-1), g)
    a = None if a is None else torch.where(sel, a.flip(-1), a)
    return g, a, torch.where(flip.view(-1, 1), -actions, actions)


def pick_device(name: str) -> torch.device:
    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and "LOCAL_RANK" in os.environ:
        name = f"cuda:{int(os.environ['LOCAL_RANK'])}"
    try:
        dev = torch.device(name)
    except RuntimeError:
        raise ValueError(f"--device {name}: not a device (cpu, cuda, cuda:N or auto)") from None
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise ValueError(f"--device {name}: this torch has no CUDA (install the CUDA build: docs/install.md)")
    if dev.type == "cuda" and dev.index is not None and dev.index >= torch.cuda.device_count():
        raise ValueError(f"--device {name}: this machine has {torch.cuda.device_count()} CUDA device(s)")
    return dev


# validation subsets scored apart: name -> which windows of a batch belong to it
SUBSETS = {
    "turn": lambda b: b["turn"] if "turn" in b else None,
    "straight": lambda b: ~b["turn"] if "turn" in b else None,
    "grass": lambda b: (b["hidden"] >= 0) & ((b["hidden"] & HIDDEN_GRASS) != 0) if "hidden" in b else None,
    "canopy": lambda b: (b["hidden"] >= 0) & ((b["hidden"] & HIDDEN_CANOPY) != 0) if "hidden" in b else None,
    "clear": lambda b: b["hidden"] == 0 if "hidden" in b else None,
}
BLINDED_SUBSETS = ("grass", "canopy", "clear")  # a path hidden from the ground camera, from the aerial image, from neither


def val_indices(n_windows: int, max_windows: int, rank: int = 0, world: int = 1) -> list[int]:
    """The validation windows this process scores: all of them, or `max_windows` spread evenly
    over the set (the windows are in drive order: the first ones would be the first drives
    only), dealt out over the processes."""
    m = n_windows if not max_windows else min(n_windows, max_windows)
    chosen = [i * n_windows // m for i in range(m)]
    return chosen[rank::world]


@torch.no_grad()
def evaluate(model: TerrainModel, val_ds, mc: ModelConfig, config: TrainConfig, rank: int, world: int) -> dict:
    """Per-horizon accuracy and loss over the validation set, sharded over the processes; the
    same accuracy on the SUBSETS (turning windows; paths through tall grass or under canopy, where
    the dataset knows); and how much the prediction depends on the steering: the mean total
    variation between the class distributions for each window's actions and for the same actions
    negated (0 = the model ignores the actions, which makes every plan score alike)."""
    model.eval()
    idx = val_indices(len(val_ds), config.val_max_windows, rank, world)
    hz = mc.horizon
    # rows: correct per horizon step over all windows, then over each subset; the TV per step;
    # then (loss sum, 0...), (window count, 0...), (each subset's window count, 0...)
    names = list(SUBSETS)
    k_all, k_tv, k_loss, k_count, k_sub = 0, 1 + len(names), 2 + len(names), 3 + len(names), 4 + len(names)
    sums = torch.zeros(k_sub + len(names), hz, dtype=torch.float64)
    confusion = torch.zeros(mc.num_classes, mc.num_classes, dtype=torch.float64)  # true rows, predicted columns, all steps
    if idx:
        loader = DataLoader(val_ds, batch_size=config.batch_size, sampler=idx, collate_fn=collate,
                            num_workers=config.num_workers, generator=torch.Generator().manual_seed(0))
        dev = next(model.parameters()).device
        for batch in loader:
            g, a = _images(batch, mc, dev)
            state = model.encode(g, a)  # the images once, the two action sets from the same state
            actions = batch["actions"].to(dev)
            logits = model.rollout(state, actions)
            flipped = model.rollout(state, -actions)
            sums[k_tv] += (0.5 * (logits.softmax(-1) - flipped.softmax(-1)).abs().sum(-1)).sum(0).double().cpu()
            y = batch["labels"].to(dev)
            ce = F.cross_entropy(logits.reshape(-1, mc.num_classes), y.reshape(-1), reduction="none").view(y.shape)
            pred = logits.argmax(-1)
            correct = (pred == y).double().cpu()
            confusion += torch.bincount((y * mc.num_classes + pred).reshape(-1).cpu(), minlength=mc.num_classes**2).view_as(confusion)
            sums[k_all] += correct.sum(0)
            for i, name in enumerate(names):
                m = SUBSETS[name](batch)
                if m is not None:
                    m = m.double()[:, None]
                    sums[1 + i] += (correct * m).sum(0)
                    sums[k_sub + i, 0] += m.sum()
            sums[k_loss, 0] += ce.cpu().sum()
            sums[k_count, 0] += y.shape[0]
    if world > 1:  # on the model's device: NCCL reduces CUDA tensors only (gloo: the CPU, no copy)
        on = next(model.parameters()).device
        sums, confusion = sums.to(on), confusion.to(on)
        dist.all_reduce(sums)
        dist.all_reduce(confusion)
        sums, confusion = sums.cpu(), confusion.cpu()
    count = sums[k_count, 0].item()
    out = {"windows": int(count), "val_loss": sums[k_loss, 0].item() / max(count, 1),
           "horizon_accuracy": (sums[k_all] / max(count, 1)).tolist()}
    out["val_accuracy"] = float(np.mean(out["horizon_accuracy"]))
    out["action_sensitivity_tv"] = (sums[k_tv] / max(count, 1)).tolist()
    # per class over every horizon step: a model that misses the obstacle class drives into it
    # however accurate it is on the terrain
    out["confusion_truth_rows_pred_cols"] = confusion.long().tolist()
    rows, cols = confusion.sum(1), confusion.sum(0)
    out["class_recall"] = [float(confusion[c, c] / rows[c]) if rows[c] > 0 else None for c in range(mc.num_classes)]
    out["class_precision"] = [float(confusion[c, c] / cols[c]) if cols[c] > 0 else None for c in range(mc.num_classes)]
    for i, name in enumerate(names):
        c = sums[k_sub + i, 0].item()
        if c > 0:
            out[f"{name}_windows"] = int(c)
            out[f"{name}_horizon_accuracy"] = (sums[1 + i] / c).tolist()
    return out


# ---------------------------------------------------------------- training

def flush_denormals() -> None:
    """Treat denormal floats as zero on the CPU. As a run goes on, Adam's moments and the
    gradients drift into denormal range, which x86 computes in microcode: by step 10,000 of the
    paper profile a step took 3.4x longer (0.53 s against 0.16 s on one thread, same weights).
    The mode is per thread and intra-op threads copy it when they start, so it is set at import
    too, before the first parallel operation creates them."""
    torch.set_flush_denormal(True)


flush_denormals()


def parse_class_weights(text: str | None, class_names: tuple[str, ...]) -> torch.Tensor | None:
    """"1,1,1,4" -> a tensor of one positive weight per class, or None (unweighted)."""
    if not text:
        return None
    try:
        w = [float(v) for v in text.split(",")]
    except ValueError:
        raise ValueError(f"--class-weights must be numbers separated by commas, not {text!r}") from None
    if len(w) != len(class_names) or not all(math.isfinite(v) and v > 0 for v in w):
        raise ValueError(f"--class-weights needs {len(class_names)} positive weights, one per class {class_names}, not {text!r}")
    return torch.tensor(w, dtype=torch.float32)


def _patch_m(patch: dict | None, variant: str) -> tuple[float, float, float] | None:
    """The dataset's aerial patch geometry for the model config: None for a model without the
    aerial view and for the SPEC's geometry (so configs and checkpoints made before it was
    recorded stay equal)."""
    return None if variant == "ground" else ModelConfig.patch_m(PatchSpec.from_meta(patch))


def _steps(sampling: dict | None) -> dict:
    """The model config's step fields from the dataset's sampling (docs/model.md): the period
    as a rate to a thousandth of a hertz (the data's median interval, 166,667 us in the
    emulator, is the 6 Hz it was driven at); none where the dataset did not say."""
    if not sampling:
        return {}
    return {"control_period_s": 1.0 / round(1.0 / float(sampling["step_s"]), 3), "sampling": str(sampling["by"]),
            "step_m": round(float(sampling["step_m"]), 4)}


def check_splits(train_ds, val_ds) -> None:
    """Refuse a split without training or without validation windows, before any work. The
    split is by drive (trainer/dataset.py): one drive all goes to training, and two whose first
    in the split's order is short can both go to validation."""
    empty = [name for name, ds in (("training", train_ds), ("validation", val_ds)) if len(ds) == 0]
    if not empty:
        return
    split = ""  # in-memory windows (trainer/batch.py ListWindows) know no drives
    if hasattr(train_ds, "drives") and hasattr(val_ds, "drives"):
        split = (f" (its {len(train_ds.drives) + len(val_ds.drives)} drive(s) split by drive: {len(train_ds.drives)} to "
                 f"training, {len(val_ds.drives)} to validation)")
    raise ValueError(f"the dataset has no {' and no '.join(empty)} windows{split}: collect more drives (a quarter of the "
                     "windows, by drive, go to validation)")


def train(config: TrainConfig, train_ds, val_ds, info: Any) -> TerrainModel:
    """Train (or resume) in config.run_dir. Runs under torchrun when WORLD_SIZE > 1. Returns the model
    as trained (with --ema-decay, load_run gives the average that was validated and is exported)."""
    # --- processes: torchrun sets WORLD_SIZE / RANK; gloo runs DDP on CPU
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    device = pick_device(config.device)
    if device.type == "cuda" and device.index is not None:
        # NCCL's object collectives (the best.pt broadcast, the RNG gather) put their tensors on
        # the current device: without this every rank's would be on GPU 0 (torchrun's ranks have
        # an index from LOCAL_RANK; a plain "cuda" is the current device already)
        torch.cuda.set_device(device)
    if world > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    main_proc = rank == 0
    check_mirror(config.mirror)
    if config.torch_threads:
        torch.set_num_threads(config.torch_threads)
    flush_denormals()

    # --- the model's configuration comes from the dataset (classes, horizon, history)
    check_splits(train_ds, val_ds)
    info = DatasetInfo.coerce(info)
    first = train_ds[0]
    horizon = info.horizon or int(np.asarray(first["actions"]).shape[0])
    history = info.history or int(np.asarray(first.get("ground", first.get("aerial"))).shape[0])
    mc = ModelConfig(variant=config.variant, class_names=info.class_names, horizon=horizon, history=history,
                     image_hw=info.image_hw, hidden_size=config.hidden_size, state_fc_size=config.state_fc_size,
                     dropout=config.dropout, view_dropout=config.view_dropout, path_readout=config.path_readout,
                     aerial_patch_m=_patch_m(info.aerial_patch, config.variant),
                     **_steps(info.sampling))
    weights = parse_class_weights(config.class_weights, mc.class_names)
    if weights is not None:
        weights = weights.to(device)
    views = [v for v in ("ground", "aerial") if getattr(mc, "uses_" + v)]
    if config.check_items:
        for ds in (train_ds, val_ds):
            for i in {0, len(ds) - 1}:
                check_item(ds[i], mc.num_classes, horizon, history, mc.image_hw, views)

    run_dir = Path(config.run_dir)
    if main_proc:
        run_dir.mkdir(parents=True, exist_ok=True)

    # --- seeding: the same seed gives the same initial weights on every rank (DDP also broadcasts them)
    torch.manual_seed(config.seed)
    np.random.seed(config.seed)
    random.seed(config.seed)
    model = TerrainModel(mc).to(device)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr)
    # the same on every rank: DDP leaves every rank the same weights after each step
    ema = AveragedModel(model, multi_avg_fn=get_ema_multi_avg_fn(config.ema_decay)) if config.ema_decay else None
    step, epoch, batch_in_epoch = 0, 0, 0
    val_history: list[dict] = []

    # --- resume: an explicit checkpoint, else the run directory's last one
    found = None
    if config.resume and config.resume != "last":
        found = (Path(config.resume), load_checkpoint(config.resume))
    elif config.resume == "last" or not config.no_auto_resume:
        found = last_checkpoint(run_dir)
        if found is None and config.resume == "last":
            raise FileNotFoundError(f"--resume: no checkpoint in {run_dir / 'checkpoints'}")
    if found is None and main_proc:
        aside = set_aside_checkpoints(run_dir)
        if aside is not None:
            print(f"train: starting anew: the checkpoints of the run before are set aside in {aside}", file=sys.stderr)
    if found is not None:
        path, ck = found
        differ = resume_differences(ck, config, world)
        if differ:
            raise ValueError(f"{path}: trained with other settings than this run's: {'; '.join(differ)}. They decide the weights, "
                             "so the run cannot go on with these: pass the checkpoint's to continue it, or train anew in another "
                             "--run-dir (or here with --no-auto-resume)")
        # Compared as configs, not dicts: a checkpoint from before a field existed lacks its key,
        # and from_dict gives it the default it was trained with; but for the steps' length,
        # which says what the data was, not how the model is made.
        # (A checkpoint without `sampling` had the default period, whatever its data's was.)
        steps = {} if "sampling" in ck["model_config"] else {k: getattr(mc, k) for k in ("control_period_s", "sampling", "step_m")}
        if ModelConfig.from_dict({**ck["model_config"], **steps}) != mc:
            raise ValueError(f"{path}: checkpoint model config {ck['model_config']} differs from this run's {mc.to_dict()}")
        if ck["dataset_hash"] != info.dataset_hash:
            raise ValueError(f"{path}: trained on dataset {ck['dataset_hash']}, this run has {info.dataset_hash} "
                             "(move the run's folder away to train on this dataset anew)")
        model.load_state_dict(ck["model"])  # load_checkpoint maps to the CPU; the copy lands on the model's device
        optimizer.load_state_dict(ck["optimizer"])
        if ema is not None:
            ema.module.load_state_dict(ck["ema_model"])
            ema.n_averaged.fill_(int(ck["ema_n_averaged"]))
        step, epoch, batch_in_epoch = ck["step"], ck["epoch"], ck["batch_in_epoch"]
        val_history = ck.get("val_history", [])
        states = ck["rng"]
        _set_rng_state(states[rank] if rank < len(states) else states[0], device)
        if main_proc:
            print(f"train: resumed from {path} at step {step}", file=sys.stderr)
            # An older checkpoint resumed by hand: the later ones of the run it left would be
            # pruned in place of this run's and win the next resume by name. Set aside, kept.
            best_path = best_checkpoint_path(run_dir)
            try:
                later_best = best_path.exists() and load_checkpoint(best_path)["step"] > step
            except ValueError:  # unreadable: _best_on_resume below removes it
                later_best = False
            aside = set_aside_checkpoints(run_dir, after_step=step, also=[best_path] if later_best else [])
            if aside is not None:
                print(f"train: the checkpoints after step {step} are set aside in {aside}", file=sys.stderr)
    best = _best_on_resume(run_dir, None if found is None else found[1], step, info.dataset_hash) if main_proc else None
    if world > 1:
        shared = [best]
        dist.broadcast_object_list(shared, src=0)  # every rank must agree on when best.pt is written
        best = shared[0]
    if main_proc:
        atomic_write(run_dir / "config.json", lambda f: f.write(json.dumps(
            {"train": config.to_dict(), "model": mc.to_dict(), "dataset": info.to_dict(), "world_size": world}, indent=2).encode()))

    net = DistributedDataParallel(model, device_ids=[device.index] if device.type == "cuda" else None) if world > 1 else model
    metrics = Metrics(run_dir, step, config.tensorboard) if main_proc else None

    # --- data order: a permutation per epoch from (seed, epoch), each rank its share, so a resumed
    # run replays the same batches (the loader gets its own generator and leaves torch's RNG alone)
    sampler = DistributedSampler(train_ds, num_replicas=world, rank=rank, shuffle=True, seed=config.seed, drop_last=True)
    steps_per_epoch = len(sampler) // config.batch_size
    if steps_per_epoch == 0:
        raise ValueError(f"{len(train_ds)} training windows are too few for batch {config.batch_size} x {world} processes")

    def save_checkpoint(regular: bool, as_best: bool) -> None:
        states = [None] * world
        if world > 1:
            dist.all_gather_object(states, _rng_state(device))
        else:
            states = [_rng_state(device)]
        if main_proc:
            ck = {"format": CHECKPOINT_FORMAT, "step": step, "epoch": epoch, "batch_in_epoch": batch_in_epoch,
                  "model": model.state_dict(), "optimizer": optimizer.state_dict(), "rng": states,
                  "model_config": mc.to_dict(), "train_config": config.to_dict(), "dataset_hash": info.dataset_hash,
                  "class_names": list(mc.class_names), "val_history": val_history, "best": best, "world_size": world}
            if ema is not None:
                ck |= {"ema_model": ema.module.state_dict(), "ema_n_averaged": int(ema.n_averaged)}
            buf = io.BytesIO()
            torch.save(ck, buf)  # once, for one or both files
            if as_best:
                atomic_write(best_checkpoint_path(run_dir), lambda f: f.write(buf.getbuffer()))
            if regular:
                atomic_write(run_dir / "checkpoints" / f"step_{step:08d}.pt", lambda f: f.write(buf.getbuffer()))
                for old in checkpoint_paths(run_dir)[:-config.keep_checkpoints]:
                    old.unlink(missing_ok=True)
        if world > 1:
            dist.barrier()

    progress = None
    if main_proc and config.progress:
        from tqdm import tqdm

        progress = tqdm(total=config.max_steps, initial=step, desc=f"train {mc.variant}", unit="step", dynamic_ncols=True,
                        position=config.progress_row)
    t_start, t_last, steps_last = time.time(), time.time(), step

    while step < config.max_steps:
        sampler.set_epoch(epoch)
        order = list(sampler)
        batches = [order[i * config.batch_size:(i + 1) * config.batch_size] for i in range(batch_in_epoch, steps_per_epoch)]
        loader = DataLoader(train_ds, batch_sampler=batches, collate_fn=collate, num_workers=config.num_workers,
                            generator=torch.Generator().manual_seed(config.seed + epoch))
        t_fetch = time.perf_counter()
        for batch in loader:
            # --- one optimiser step (timed apart from the wait for its batch: the data loader's share)
            data_wait_s = time.perf_counter() - t_fetch
            net.train()
            g, a = _images(batch, mc, device)
            g, a, actions = mirror(g, a, batch["actions"].to(device), config.mirror)
            logits = net(g, a, actions)  # [B, H, C]
            y = batch["labels"].to(device)
            ce = F.cross_entropy(logits.reshape(-1, mc.num_classes), y.reshape(-1), reduction="none",
                                 weight=weights).view(y.shape)
            loss = ce.sum(1).mean() + config.l2 * l2_penalty(model)  # the paper's Eq. 4, averaged over the batch
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            optimizer.step()
            if ema is not None:
                ema.update_parameters(model)
            compute_s = time.perf_counter() - t_fetch - data_wait_s
            step += 1
            batch_in_epoch += 1

            # --- log, evaluate, checkpoint
            row = None
            if main_proc:
                now = time.time()
                row = {"step": step, "epoch": epoch, "time_s": round(now - t_start, 3), "train_loss": loss.item(),
                       "train_ce_per_step": ce.mean().item(), "lr": optimizer.param_groups[0]["lr"],
                       "data_wait_s": round(data_wait_s, 5), "compute_s": round(compute_s, 5)}
                if progress is not None:
                    progress.update(1)
                    progress.set_postfix(loss=f"{loss.item():.3f}")
            evaluated = new_best = False
            if step % config.eval_every == 0 or step == config.max_steps:
                evaluated = True
                ev = evaluate(model if ema is None else ema.module, val_ds, mc, config, rank, world)  # the same numbers on every rank (all_reduce)
                ev |= {"step": step, "variant": mc.variant}
                val_history.append(ev)
                # Keep the model as of its lowest validation loss: a long run over-fits (9,000
                # samples did within 2,500 steps) and export takes this one by default.
                if improves(ev, best):
                    best, new_best = {"step": step, "val_loss": ev["val_loss"]}, True
                if main_proc:
                    row |= {"val_loss": ev["val_loss"], "val_accuracy": ev["val_accuracy"]}
            if main_proc:
                now = time.time()
                row["steps_per_s"] = round((step - steps_last) / max(now - t_last, 1e-9), 3)
                t_last, steps_last = now, step
                metrics.log(row)
            regular = step % config.checkpoint_every == 0 or step == config.max_steps
            if regular or new_best:
                save_checkpoint(regular, new_best)
            if main_proc and evaluated:
                write_val_accuracy(run_dir, val_history, best)  # after best.pt, so the file names what is on disk
            if step >= config.max_steps:
                break
            t_fetch = time.perf_counter()  # evaluation and checkpoints above are not the loader's wait
        else:
            epoch += 1
            batch_in_epoch = 0
            continue
        break

    if progress is not None:
        progress.close()
    if metrics is not None:
        metrics.close()
    return model


# ---------------------------------------------------------------- command line

def parse_args(argv: list[str] | None) -> TrainConfig:
    ap = argparse.ArgumentParser(prog="offroad train", description="train the terrain model (trainer/train.py)")
    defaults = TrainConfig()
    for f in dataclasses.fields(TrainConfig):
        name = "--" + f.name.replace("_", "-")
        default = getattr(defaults, f.name)
        if f.type in ("bool", bool):
            if default:
                ap.add_argument("--no-" + f.name.replace("_", "-"), dest=f.name, action="store_false", help=f"disable {f.name}")
            else:
                ap.add_argument(name, dest=f.name, action="store_true")
        elif f.name == "resume":
            ap.add_argument(name, nargs="?", const="last", default=None,
                            help="resume: from the run directory's last checkpoint, or from the named one")
        else:
            typ = {"int": int, "float": float}.get(str(f.type), str)
            ap.add_argument(name, dest=f.name, type=typ, default=default, help=f"(default {default})")
    return TrainConfig(**vars(ap.parse_args(argv)))


def main(argv: list[str] | None = None) -> int:
    try:
        config = parse_args(argv)
    except ValueError as e:
        print(f"offroad train: {e}", file=sys.stderr)
        return 2
    if not config.data:
        print("offroad train: --data is required (a dataset path, or synthetic[:N])", file=sys.stderr)
        return 2
    try:
        train_ds, val_ds, info = open_data(config.data, config)
        train(config, train_ds, val_ds, info)
    except (OSError, ValueError, ImportError) as e:  # a bad dataset or run directory: say so, no traceback
        print(f"offroad train: {e}", file=sys.stderr)
        return 2
    finally:
        if dist.is_initialized():
            dist.destroy_process_group()
    return 0


if __name__ == "__main__":
    sys.exit(main())
