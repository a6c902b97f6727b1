"""Training windows from labelled drive logs (the window format of trainer/batch.py).

A window at sample j of a drive: the M ground frames and M aerial patches of samples j-M+1..j
(oldest first), the steering actions a_j..a_{j+H-1}, and the labels y_{j+1}..y_{j+H}. Samples
are those of `offroad label` (each control step in simulation, every 0.35 m in the field). A
window is kept only if its frames follow each other, its patches are all on the map and all its
labels are known. Drives are split 3:1 into training and validation, by drive (not by frame:
neighbouring frames are nearly the same picture), in the order of a hash of their names.

The index is built once and cached in the dataset folder (windows.npz, dataset.json); the hash
of the drives' labels, the configuration and the index names the dataset. Items are read at
random from the drives' record stores (memory-mapped).

Where the labels carry the emulator's truth flags, each window also says whether its path
(samples j+1..j+H) runs through tall grass (hidden from the ground camera) or under canopy
(hidden from the aerial image): `hidden`, bit 0 grass, bit 1 canopy, -1 unknown. Validation
scores the models on those windows apart (the paper's "robust to visual obstructions").

    open_dataset("runs/data/train")  ->  (train_windows, val_windows, DatasetInfo)
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from onboard.aerial.patch import PatchSpec
from onboard.recorder.drivelog import DriveLog, DriveLogError, find_drives
from onboard.recorder.store import KIND_AERIAL, StoreError
from protocol.dialect import mavlink as mav
from protocol.peripheral import CAMERA_META, KIND_CAMERA
from trainer.batch import HIDDEN_CANOPY, HIDDEN_GRASS, DatasetInfo
from trainer.files import atomic_write
from trainer.label import LABELS, read_labels

INDEX = "windows.npz"
INDEX_ARRAYS = ("camera", "aerial", "actions", "labels", "yaw", "starts", "hidden", "speed")  # per drive, DriveWindows' fields
INFO = "dataset.json"
# The index's rules and layout: an index of an older format is built again (2: a window spans
# no lost step, its horizon included; 3: drive folders relative to the dataset's root, so a
# dataset moved or copied whole reads its own drives; 4: each sample's speed, for a training that
# keeps to the windows whose vehicle moves). Same labels and configuration, same name.
INDEX_FORMAT = 4


@dataclass(frozen=True)
class DatasetConfig:
    horizon: int = 12
    history: int = 4
    val_fraction: float = 0.25
    turn_deg: float = 45.0  # a window "turns" when the heading changes this much over its horizon
    views: tuple[str, ...] = ("ground", "aerial")
    image_hw: tuple[int, int] = (72, 128)


def _hash(name: str) -> str:
    return hashlib.sha256(name.encode()).hexdigest()


@dataclass
class DriveWindows:
    folder: Path
    name: str
    validation: bool
    camera: np.ndarray  # [S] store entry index of each sample's frame
    aerial: np.ndarray  # [S] store entry index of the sample's aerial patch (-1: none)
    actions: np.ndarray  # [S] float32
    labels: np.ndarray  # [S] int64 (-1 unknown)
    yaw: np.ndarray  # [S] on-board heading at the sample (nan: unknown)
    starts: np.ndarray  # sample indices j of the valid windows
    hidden: np.ndarray  # [S] int8 at the sample: bit 0 in tall grass, bit 1 under canopy (-1: no truth)
    speed: np.ndarray  # [S] float32 m/s at the sample, from the labels (nan: unknown)


def drive_patch(folder: Path) -> dict:
    """The aerial patch geometry a drive's frames were paired with (its meta.json; a drive from
    before it was recorded used the SPEC's)."""
    try:
        meta = json.loads((folder / "meta.json").read_text())
    except (OSError, ValueError):
        meta = {}
    try:
        return PatchSpec.from_meta(meta.get("aerial_patch") if isinstance(meta, dict) else None).to_meta()
    except ValueError as e:
        raise DriveLogError(f"{folder}: meta.json: {e}") from e


def _scan_drive(folder: Path, cfg: DatasetConfig, classes: tuple[str, ...]) -> DriveWindows:
    lab = read_labels(folder)
    if tuple(str(c) for c in lab["classes"]) != classes:
        raise DriveLogError(f"{folder}: labelled with classes {list(lab['classes'])}, the dataset uses {list(classes)}")
    log = DriveLog(folder)
    entries = log.store.entries
    cam_idx = [i for i, e in enumerate(entries) if e.kind == KIND_CAMERA and e.stream == 0]
    aer_by_seq = {e.seq: i for i, e in enumerate(entries) if e.kind == KIND_AERIAL}
    aer_ok = {e.seq: not e.flags & 1 for e in entries if e.kind == KIND_AERIAL}  # bit 0: partly off the map
    steps = {s["seq"]: s for s in log.steps()}
    fi = lab["frame_index"].astype(np.int64)
    keep = (fi >= 0) & (fi < len(cam_idx))
    fi = fi[keep]
    labels = lab["label"].astype(np.int64)[keep]
    actions = np.clip(lab["steer"].astype(np.float32)[keep], -1.0, 1.0)
    camera = np.array([cam_idx[i] for i in fi], dtype=np.int64)
    seqs = np.array([entries[c].seq for c in camera], dtype=np.int64)
    aerial = np.array([aer_by_seq.get(int(q), -1) if aer_ok.get(int(q), False) else -1 for q in seqs], dtype=np.int64)
    yaw = np.array([steps[int(q)]["pose"][2] if int(q) in steps and "pose" in steps[int(q)] else np.nan for q in seqs])
    hidden = sample_hidden(lab["truth_flags"][keep]) if "truth_flags" in lab else np.full(len(camera), -1, np.int8)
    speed = lab["speed_mps"].astype(np.float32)[keep] if "speed_mps" in lab else np.full(len(camera), np.nan, np.float32)
    m, h = cfg.history, cfg.horizon
    s = len(camera)
    starts = []
    need_aerial = "aerial" in cfg.views
    by_step = sampled_by_step(lab, label_config(folder))
    # Sampled by step, the window's samples (its history and its horizon, whose labels and
    # actions are y_t+1..y_t+H) must be consecutive control steps: a lost frame shifts them by a
    # step. Judged by the frames' times, as the pilot stacks them: a drive of a camera faster
    # than the control rate records one frame a step, and its sequence numbers jump.
    t_frame = np.array([entries[c].time_usec for c in camera], dtype=np.int64)
    lost = np.zeros(max(0, s - 1), dtype=bool)
    if by_step and s > 1:
        gaps = np.diff(t_frame)
        lost = (gaps <= 0) | (gaps >= 1.5 * float(np.median(gaps)))  # (back in time: the board restarted)
    lost_before = np.concatenate([[0], np.cumsum(lost)])  # lost gaps among the first k samples
    for j in range(m - 1, s - h):
        if lost_before[j + h] - lost_before[j - m + 1]:  # a step lost from the history to the horizon's end
            continue
        if need_aerial and np.any(aerial[j - m + 1 : j + 1] < 0):
            continue
        if np.any(labels[j + 1 : j + 1 + h] < 0):
            continue
        starts.append(j)
    log.close()
    name = folder.name
    return DriveWindows(folder, name, False, camera, aerial, actions, labels, yaw,
                        np.array(starts, dtype=np.int64), hidden, speed)


def sample_hidden(truth_flags: np.ndarray) -> np.ndarray:
    """OFFROAD_TRUTH flags per sample -> the sample's `hidden` bits."""
    f = truth_flags.astype(np.int64)
    return (((f & mav.OFFROAD_TRUTH_IN_TALL_GRASS) != 0) * HIDDEN_GRASS
            | ((f & mav.OFFROAD_TRUTH_UNDER_CANOPY) != 0) * HIDDEN_CANOPY).astype(np.int8)


def label_config(folder: Path) -> dict:
    """The configuration the drive was labelled with (labels.json; {} for labels from before it)."""
    try:
        config = json.loads((folder / "labels.json").read_text()).get("config", {})
    except (OSError, ValueError, AttributeError):
        return {}
    return config if isinstance(config, dict) else {}


def sampled_by_step(lab, config: dict) -> bool:
    """Sampled per control step, as the labelling's config (label_config) says; for labels
    without it, when consecutive samples are consecutive frames (else by distance)."""
    said = config.get("sample")
    if said in ("step", "distance"):
        return said == "step"
    fi = lab["frame_index"]
    return len(fi) < 2 or float(np.median(np.diff(fi))) <= 1.0


MOVING_MPS = 0.2  # slower samples (standing, braking to a stop) say nothing of the step's length


def drive_sampling(folder: Path) -> dict | None:
    """How a labelled drive was sampled: {"by": "step" | "distance", "step_s", "step_m"}, the
    median time and distance between consecutive moving samples (by distance, step_m is the
    labelling's spacing); None with fewer than two moving samples. Each step of a model is one
    such step: the on-board stack checks that the vehicle will drive steps of the same length."""
    lab = read_labels(folder)
    config = label_config(folder)
    by = "step" if sampled_by_step(lab, config) else "distance"
    t_s = lab["time_us"].astype(np.int64) * 1e-6
    speed = lab["speed_mps"].astype(float)
    dt = np.diff(t_s)
    moving = (speed[:-1] > MOVING_MPS) & (speed[1:] > MOVING_MPS) & (dt > 0)
    if by == "step":
        moving &= np.diff(lab["frame_index"]) == 1  # not across a lost frame
    if moving.sum() < 2:
        return None
    step_m = float(np.median(0.5 * (speed[:-1] + speed[1:])[moving] * dt[moving]))
    if by == "distance" and config.get("sample") == "distance" and config.get("every_m"):
        step_m = float(config["every_m"])
    return {"by": by, "step_s": float(np.median(dt[moving])), "step_m": step_m}


def dataset_sampling(per_drive: list[dict]) -> dict | None:
    """The dataset's sampling: the median over its drives (their way of sampling is one, checked
    by build)."""
    if not per_drive:
        return None
    return {"by": per_drive[0]["by"], "step_s": float(np.median([d["step_s"] for d in per_drive])),
            "step_m": float(np.median([d["step_m"] for d in per_drive]))}


class WindowSet:
    """The windows of some drives, read at random. Each DataLoader worker opens its own stores."""

    def __init__(self, drives: list[DriveWindows], cfg: DatasetConfig):
        self.drives = drives
        self.cfg = cfg
        self.index = np.array([(d, j) for d, dw in enumerate(drives) for j in dw.starts], dtype=np.int64).reshape(-1, 2)
        self._logs: dict[int, DriveLog] = {}

    def start_speeds(self) -> np.ndarray:
        """Per window, in index order: the vehicle's speed at the window's own sample (m/s; NaN unknown)."""
        return np.array([self.drives[d].speed[j] for d, j in self.index], dtype=np.float32)

    def moving(self, min_speed_mps: float) -> WindowSet:
        """The windows whose vehicle moves at least this fast at their own sample (one of unknown
        speed is left out): the same drives, fewer windows."""
        out = WindowSet(self.drives, self.cfg)
        out.index = self.index[self.start_speeds() >= min_speed_mps]
        return out

    def __len__(self) -> int:
        return len(self.index)

    def __getstate__(self):
        state = dict(self.__dict__)
        state["_logs"] = {}  # memory maps do not travel to worker processes; each opens its own
        return state

    def _log(self, d: int) -> DriveLog:
        log = self._logs.get(d)
        if log is None:
            log = self._logs[d] = DriveLog(self.drives[d].folder)
        return log

    def _images(self, log: DriveLog, entry_idx: np.ndarray) -> np.ndarray:
        h, w = self.cfg.image_hw
        out = np.empty((len(entry_idx), 3, h, w), dtype=np.uint8)
        for k, ei in enumerate(entry_idx):
            e = log.store.entries[int(ei)]
            raw = np.frombuffer(log.store.payload(e, verify=False), dtype=np.uint8, offset=CAMERA_META.size)
            out[k] = raw.reshape(h, w, 3).transpose(2, 0, 1)
        return out

    def horizon_labels(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per window, in index order and without reading an image: the labels of its horizon
        [N, H], its own sample's label [N] (-1 unknown) and its heading change in degrees [N]
        (NaN where the pose was not known)."""
        h = self.cfg.horizon
        labels = np.array([self.drives[d].labels[j + 1 : j + 1 + h] for d, j in self.index], dtype=np.int64).reshape(-1, h)
        now = np.array([self.drives[d].labels[j] for d, j in self.index], dtype=np.int64)
        turn = np.array([heading_change_deg(self.drives[d], int(j), h) for d, j in self.index], dtype=float)
        return labels, now, turn

    def path_end_bearings(self) -> np.ndarray:
        """Per window, in index order and without reading an image: path_end_bearing_deg."""
        h = self.cfg.horizon
        return np.array([path_end_bearing_deg(self.drives[d], int(j), h) for d, j in self.index], dtype=float)

    def path_hidden(self) -> np.ndarray:
        """Per window, in index order and without reading an image: what hides its path, the
        items' `hidden` (bit 0 tall grass, bit 1 canopy, -1 unknown)."""
        h = self.cfg.horizon
        return np.array([hidden_bits(self.drives[d], int(j), h) for d, j in self.index], dtype=np.int64)

    def __getitem__(self, i: int) -> dict:
        d, j = self.index[i]
        dw = self.drives[d]
        log = self._log(int(d))
        m, h = self.cfg.history, self.cfg.horizon
        item = {
            "actions": dw.actions[j : j + h].astype(np.float32),
            "labels": dw.labels[j + 1 : j + 1 + h].astype(np.int64),
        }
        if "ground" in self.cfg.views:
            item["ground"] = self._images(log, dw.camera[j - m + 1 : j + 1])
        if "aerial" in self.cfg.views:
            item["aerial"] = self._images(log, dw.aerial[j - m + 1 : j + 1])
        item["turn"] = bool(heading_change_deg(dw, int(j), h) >= self.cfg.turn_deg)  # NaN (no heading): not turning
        item["hidden"] = hidden_bits(dw, int(j), h)
        return item


def hidden_bits(dw: DriveWindows, j: int, horizon: int) -> int:
    """What hides the path (samples j+1..j+H) of the window at sample j: bit 0 tall grass, bit 1
    canopy, -1 where a sample has no truth."""
    path = dw.hidden[j + 1 : j + 1 + horizon]
    return -1 if (path < 0).any() else int(np.bitwise_or.reduce(path))


def heading_change_deg(dw: DriveWindows, j: int, horizon: int) -> float:
    """How far the on-board heading turns (degrees, 0-180) over the horizon of the window at
    sample j; NaN where the pose was not known."""
    y0, y1 = dw.yaw[j], dw.yaw[min(j + horizon, len(dw.yaw) - 1)]
    if not (np.isfinite(y0) and np.isfinite(y1)):
        return float("nan")
    return abs(math.degrees(math.remainder(float(y1 - y0), 2 * math.pi)))


def path_end_bearing_deg(dw: DriveWindows, j: int, horizon: int) -> float:
    """How far off the window's starting heading (degrees, 0-180) the end of its path lies, seen
    from where it starts: the path dead-reckoned from the on-board headings at equal steps (the
    speed is constant). Beyond the ground camera's half field of view, the camera did not see
    where the path ends. NaN where a heading was not known."""
    y = dw.yaw[j : j + horizon + 1].astype(float)
    if len(y) < horizon + 1 or not np.isfinite(y).all():
        return float("nan")
    rel = np.unwrap(y) - y[0]
    mid = 0.5 * (rel[1:] + rel[:-1])  # each step along its mean heading
    return abs(math.degrees(math.atan2(float(np.sin(mid).sum()), float(np.cos(mid).sum()))))


def _labels_digest(folders: list[Path]) -> str:
    h = hashlib.sha256()
    for f in folders:
        h.update(f.name.encode())
        h.update((f / LABELS).read_bytes())
    return h.hexdigest()


def build(root: str | Path, cfg: DatasetConfig | None = None, progress: bool = True) -> dict:
    """Index the labelled drives under root (cached); returns the dataset description."""
    from tqdm import tqdm

    cfg = cfg or DatasetConfig()
    root = Path(root)
    drives = find_drives(root)
    folders = [f for f in drives if (f / LABELS).exists()]
    unlabelled = [str(f) for f in drives if not (f / LABELS).exists()]
    if not folders:
        raise DriveLogError(f"no labelled drive logs under {root} (run offroad label first)")
    classes, unreadable = None, []
    for f in folders:  # the first readable drive's; the unreadable are skipped below with the reason
        try:
            classes = tuple(str(c) for c in read_labels(f)["classes"])
            break
        except ValueError as e:
            unreadable.append(str(e))
    if classes is None:
        raise DriveLogError(f"no readable labels under {root}: " + "; ".join(unreadable[:3]))
    # One patch geometry per dataset: the first drive's; a model learns what its patches show.
    # Read once per drive, by its path under root (two collections may both hold a w0-e0000);
    # an unreadable one is the reason its drive is skipped below.
    patches: dict[Path, dict | str] = {}
    for f in folders if "aerial" in cfg.views else ():
        try:
            patches[f] = drive_patch(f)
        except ValueError as e:
            patches[f] = str(e)
    patch = next((p for p in patches.values() if isinstance(p, dict)), None)
    key = _labels_digest(folders) + json.dumps(asdict(cfg), sort_keys=True)
    # Drives of another geometry than the SPEC's name the dataset too (all of the SPEC's: the
    # hash it had before drives recorded their geometry).
    other = {str(f.relative_to(root)) if f.is_relative_to(root) else str(f): p for f, p in patches.items()
             if isinstance(p, dict) and p != PatchSpec().to_meta()}
    if other:
        key += json.dumps(other, sort_keys=True)
    digest = hashlib.sha256(key.encode()).hexdigest()[:16]
    info_path = root / INFO
    try:  # (one torn by a kill before descriptions were written whole is built again)
        info = json.loads(info_path.read_text()) if info_path.exists() else None
    except (OSError, ValueError):
        info = None
    # (an index from before the sampling was recorded is built again, checked as any; so is one
    # whose drives are gone)
    if isinstance(info, dict) and info.get("dataset_hash") == digest and (root / INDEX).exists() and "sampling" in info \
            and info.get("index_format", 1) == INDEX_FORMAT \
            and all((root / d["folder"]).is_dir() for d in info.get("drives", [])):
        return info
    drives, skipped = [], [{"drive": d, "reason": "not labelled"} for d in unlabelled]
    sampling: list[dict] = []  # of the drives kept, where known
    for f in tqdm(folders, desc="indexing drives", unit="drive", disable=not progress):
        own = patches.get(f, patch)
        if own != patch:
            why = own if isinstance(own, str) else f"{f}: aerial patches of {own}, the dataset's are {patch}"
            skipped.append({"drive": str(f), "reason": why})
            continue
        try:
            # One way of sampling per dataset, the first drive's: a model's step is one length.
            how = drive_sampling(f)
            if how is not None and sampling and how["by"] != sampling[0]["by"]:
                raise ValueError(f"{f}: sampled by {how['by']}, the dataset's drives by {sampling[0]['by']}")
            if how is not None and sampling and how["by"] == "distance" and abs(how["step_m"] - sampling[0]["step_m"]) > 1e-6:
                raise ValueError(f"{f}: sampled every {how['step_m']:g} m, the dataset's drives every {sampling[0]['step_m']:g} m")
            drives.append(_scan_drive(f, cfg, classes))
            if how is not None:
                sampling.append(how)
        except (DriveLogError, StoreError, OSError, ValueError, KeyError) as e:
            skipped.append({"drive": str(f), "reason": str(e)})
    # 3:1 by drive: drives in the order of their name's hash go to validation until it holds a
    # quarter of the windows (a plain hash test would leave the share to chance with few drives).
    total = sum(len(d.starts) for d in drives)
    val_windows = 0
    for d in sorted(drives, key=lambda d: _hash(d.name)):
        d.validation = val_windows < cfg.val_fraction * total and len(drives) > 1
        val_windows += len(d.starts) if d.validation else 0
    # Written whole (torchrun's ranks may build the same index at once), the index before its
    # description: a description on disk always names a whole index.
    atomic_write(root / INDEX, lambda f: np.savez(f, **{f"{k}_{i}": getattr(d, k) for i, d in enumerate(drives)
                                                         for k in INDEX_ARRAYS}))
    info = {
        "dataset_hash": digest,
        "index_format": INDEX_FORMAT,
        "class_names": list(classes),
        "horizon": cfg.horizon,
        "history": cfg.history,
        "image_hw": list(cfg.image_hw),
        "views": list(cfg.views),
        "aerial_patch": patch,
        "sampling": dataset_sampling(sampling),
        "config": asdict(cfg),
        # relative to root (find_drives finds them there, through the links of a run made
        # --data-from another too), so a dataset moved or copied whole reads its own drives
        "drives": [{"name": d.name, "folder": str(d.folder.relative_to(root)), "validation": bool(d.validation),
                    "windows": int(len(d.starts))} for d in drives],
        "train_windows": int(sum(len(d.starts) for d in drives if not d.validation)),
        "val_windows": int(sum(len(d.starts) for d in drives if d.validation)),
        "skipped": skipped,
    }
    atomic_write(info_path, lambda f: f.write((json.dumps(info, indent=2) + "\n").encode()))
    return info


def open_dataset(path: str | Path, cfg: DatasetConfig | None = None, progress: bool = True):
    """(train WindowSet, validation WindowSet, DatasetInfo) for the labelled drives under path."""
    cfg = cfg or DatasetConfig()
    root = Path(path)
    info = build(root, cfg, progress)
    idx = np.load(root / INDEX)
    drives = []
    for i, d in enumerate(info["drives"]):
        arrays = [idx[f"{k}_{i}"] for k in INDEX_ARRAYS]
        drives.append(DriveWindows(root / d["folder"], d["name"], d["validation"], *arrays))
    train = WindowSet([d for d in drives if not d.validation], cfg)
    val = WindowSet([d for d in drives if d.validation], cfg)
    dinfo = DatasetInfo(info["dataset_hash"], tuple(info["class_names"]), cfg.horizon, cfg.history, cfg.image_hw, cfg.views,
                        info.get("aerial_patch"), info.get("sampling"))
    return train, val, dinfo
