"""Self-supervised terrain labels from the vehicle's own IMU and Lidar (the paper's field method).

For each sample (each control step in simulation, or every 0.35 m travelled in the field):
- roughness: the vertical acceleration in a window of 20 samples at 60 Hz around the sample,
  its FFT magnitudes put into a 15-bin histogram by frequency; K-means (k = the classes but the
  obstacle) over the histograms of every moving sample of the drives given; clusters ordered by
  vibration energy, so 0 is the smoothest;
- obstacle: the Lidar sees an obstacle within stopping distance along the path, or the IMU felt
  a collision (a deceleration no brake gives);
- unknown (-1): too slow for the vibration to tell anything (standing, starting).

No truth is used. Where the log holds the emulator's truth (OFFROAD_TRUTH), `offroad label`
reports the agreement (confusion matrix) and RMS vs speed by class (the paper's Fig. 8) as PNG.

`--source truth` writes the emulator's truth as the labels instead (the true class under the
vehicle; the obstacle class for a collision or an obstacle within stopping distance), as the
paper's simulation experiments did ("the ground-truth terrain and collision labels were queried
directly from the simulator"); the IMU labels are still computed for the report's agreement.
A drive without truth (a field drive) cannot be labelled that way and is skipped with the reason.

    offroad label DRIVE [DRIVE ...] [--classes smooth,medium,rough,obstacle] [--source imu|truth] [--report DIR]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from onboard.obstacles import StopConfig, VehicleGeometry, distance_along_path, points_in_vehicle_frame
from onboard.recorder.drivelog import DriveLog, DriveLogError, find_drives, write_json_atomic
from protocol.argtypes import positive_float
from trainer.files import atomic_write

LABELS = "labels.npz"
STALE_LABELS = "labels-stale.npz"  # a drive's labels from before a labelling that failed on it: no dataset reads them
SIM_CLASSES = ("smooth", "medium", "rough", "obstacle")
LABEL_SOURCES = ("imu", "truth")


class LabelError(ValueError):
    """A drive that cannot be labelled; the message says why."""


def read_labels(folder: str | Path) -> dict[str, np.ndarray]:
    """A drive's labels.npz, every array read; LabelError for a torn or corrupt file (a write
    cut off, a full disk), so that a dataset skips that drive with the reason."""
    import zipfile

    path = Path(folder) / LABELS
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError) as e:
        raise LabelError(f"{path}: unreadable labels ({type(e).__name__}: {e}); label the drive again") from e


def write_labels(folder: str | Path, **arrays) -> None:
    """labels.npz written whole or not at all: a temporary file renamed over the old one."""
    atomic_write(Path(folder) / LABELS, lambda f: np.savez(f, **arrays))


@dataclass(frozen=True)
class LabelConfig:
    classes: tuple[str, ...] = SIM_CLASSES  # the last one is the obstacle class
    window: int = 20  # IMU samples per window
    imu_rate_hz: float = 60.0
    bins: int = 15  # histogram bins over (0, Nyquist]
    fft_size: int = 64  # the window is zero-padded to this for a finer spectrum
    sample: str = "step"  # "step": every camera frame; "distance": every `every_m` travelled
    every_m: float = 0.35
    min_speed_mps: float = 0.5  # slower: no roughness label (unknown)
    stop_distance_m: float = 1.0  # an obstacle this close along the path is the obstacle class
    # The footprint swept along the commanded path is grown by this much: the Lidar sees only the
    # near side of an obstacle, and a near miss is as much an obstacle as a touch.
    obstacle_margin_m: float = 0.15
    collision_accel_mps2: float = 20.0  # a deceleration beyond any brake's is a collision
    seed: int = 0
    source: str = "imu"  # the labels written: "imu" (self-supervised) or "truth" (the emulator's, simulation only)

    def __post_init__(self) -> None:
        if self.source not in LABEL_SOURCES:
            raise ValueError(f"label source must be one of {LABEL_SOURCES}, not {self.source!r}")
        if len(self.classes) < 2 or len(set(self.classes)) != len(self.classes) or not all(self.classes):
            # one terrain class at least beside the obstacle, each named once
            raise ValueError(f"--classes needs 2 or more distinct names, smoothest first and the obstacle last, not {list(self.classes)}")
        if self.source == "truth" and len(self.classes) != len(SIM_CLASSES):
            raise ValueError(f"the emulator's truth has the classes {SIM_CLASSES}, not {tuple(self.classes)}")


@dataclass
class DriveSamples:
    drive: str
    time_us: np.ndarray  # sample times (board clock)
    frame_index: np.ndarray  # index of the sample's camera frame in the drive's store (-1: none)
    features: np.ndarray  # [N, bins] log histogram
    rms_mps2: np.ndarray  # vertical acceleration RMS of the window
    speed_mps: np.ndarray
    obstacle: np.ndarray  # bool: Lidar or collision
    moving: np.ndarray  # bool: fast enough for a roughness label
    steer: np.ndarray  # commanded steering at the sample (from SERVO_OUTPUT_RAW)
    truth: np.ndarray | None = None  # emulator's class at the sample, when the log has it
    truth_obstacle: np.ndarray | None = None  # emulator: obstacle within stopping distance, or collided
    truth_flags: np.ndarray | None = None  # emulator: OFFROAD_TRUTH flags at the sample (tall grass, canopy)


def on_board_clock_u32(t: np.ndarray, reference_us: int) -> np.ndarray:
    """32-bit microsecond stamps (SERVO_OUTPUT_RAW's, which wrap every 71.6 min of board time)
    on the 64-bit board clock: unwrapped within the drive, then put in the 2^32 us era nearest
    `reference_us`, a 64-bit time of the same drive (its first IMU sample). Without the era, a
    drive that starts past a wrap (a collection worker's board runs on across its episodes) had
    every sample take the drive's last command: 31% of the paper profile's 75,000 samples."""
    out = t.astype(np.int64)
    if not len(out):
        return out
    jumps = np.concatenate([[0], np.cumsum(np.diff(out) < -(1 << 31))])
    out = out + jumps * (1 << 32)
    era = int(np.round((int(reference_us) - int(out[0])) / (1 << 32)))
    return out + era * (1 << 32)


def spectrum_features(windows: np.ndarray, cfg: LabelConfig) -> np.ndarray:
    """[N, window] vertical accelerations -> [N, bins] log FFT-magnitude histogram by frequency."""
    x = windows - windows.mean(axis=1, keepdims=True)  # gravity and tilt out
    mag = np.abs(np.fft.rfft(x * np.hanning(x.shape[1]), n=cfg.fft_size, axis=1))[:, 1:]  # no DC
    freqs = np.fft.rfftfreq(cfg.fft_size, 1.0 / cfg.imu_rate_hz)[1:]
    edges = np.linspace(0.0, cfg.imu_rate_hz / 2, cfg.bins + 1)
    idx = np.clip(np.searchsorted(edges, freqs, side="right") - 1, 0, cfg.bins - 1)
    hist = np.zeros((len(windows), cfg.bins))
    for b in range(cfg.bins):
        sel = idx == b
        if sel.any():
            hist[:, b] = mag[:, sel].sum(axis=1)
    return np.log(hist + 1e-3)


def extract(folder: str | Path, cfg: LabelConfig) -> DriveSamples:
    """Read one drive log and compute its samples' features and obstacle flags."""
    log = DriveLog(folder)
    imu_t, imu_z, imu_x = [], [], []
    odo_t, odo_d = [], []
    servo_t, servo_s = [], []
    truth = []
    for _ts, m in log.messages({"HIGHRES_IMU", "WHEEL_DISTANCE", "SERVO_OUTPUT_RAW", "OFFROAD_TRUTH"}):
        t = m.get_type()
        if t == "HIGHRES_IMU":
            imu_t.append(m.time_usec)
            imu_z.append(m.zacc)
            imu_x.append(m.xacc)
        elif t == "WHEEL_DISTANCE":
            odo_t.append(m.time_usec)
            odo_d.append(m.distance[0])
        elif t == "SERVO_OUTPUT_RAW":
            servo_t.append(m.time_usec)
            servo_s.append((m.servo1_raw - 1500) / 500.0)
        else:
            truth.append((m.time_usec, m.terrain_class, bool(m.flags & 1), m.obstacle_m, m.flags))
    name = str(folder)
    if len(imu_t) < 2 * cfg.window:
        raise LabelError(f"{name}: {len(imu_t)} HIGHRES_IMU samples, too few to label")
    imu_t = np.array(imu_t, dtype=np.int64)
    dt = np.median(np.diff(imu_t)) * 1e-6
    if abs(1.0 / dt - cfg.imu_rate_hz) > 0.1 * cfg.imu_rate_hz:
        raise LabelError(f"{name}: the IMU runs at {1.0 / dt:.1f} Hz; labels need {cfg.imu_rate_hz:g} Hz windows of {cfg.window} samples")
    imu_z = np.array(imu_z)
    imu_x = np.array(imu_x)
    frames = log.frames()
    frame_t = np.array([e.time_usec for e in frames], dtype=np.int64)
    odo_t = np.array(odo_t, dtype=np.int64)
    odo_d = np.array(odo_d)
    if cfg.sample == "step":
        if not len(frames):
            raise LabelError(f"{name}: no camera frames to sample at")
        times, fidx = frame_t, np.arange(len(frames))
    else:
        if len(odo_t) < 2:
            raise LabelError(f"{name}: no WHEEL_DISTANCE, cannot sample by distance")
        marks = np.arange(odo_d[0] + cfg.every_m, odo_d[-1], cfg.every_m)
        times = np.interp(marks, odo_d, odo_t).astype(np.int64)
        fidx = np.searchsorted(frame_t, times, side="right") - 1 if len(frame_t) else np.full(len(times), -1)
    # The window centred on each sample.
    centre = np.searchsorted(imu_t, times)
    half = cfg.window // 2
    ok = (centre - half >= 0) & (centre + half <= len(imu_t))
    times, fidx, centre = times[ok], fidx[ok], centre[ok]
    idx = centre[:, None] + np.arange(-half, cfg.window - half)[None, :]
    windows = imu_z[idx]
    feats = spectrum_features(windows, cfg)
    rms = windows.std(axis=1)
    collision = np.abs(imu_x[idx]).max(axis=1) > cfg.collision_accel_mps2
    # Speed from the odometer over the window.
    if len(odo_t) >= 2:
        t0, t1 = imu_t[idx[:, 0]], imu_t[idx[:, -1]]
        speed = (np.interp(t1, odo_t, odo_d) - np.interp(t0, odo_t, odo_d)) / np.maximum((t1 - t0) * 1e-6, 1e-3)
    else:
        speed = np.full(len(times), np.nan)
    # The command in force from the sample on: the first servo output at or after it.
    servo_t = on_board_clock_u32(np.array(servo_t, dtype=np.int64), int(imu_t[0]))
    servo_s = np.array(servo_s)
    si = np.clip(np.searchsorted(servo_t, times, side="left"), 0, max(0, len(servo_t) - 1))
    steer = servo_s[si] if len(servo_s) else np.zeros(len(times))
    # Lidar: the newest scan at or before the sample, along the commanded path.
    geom, stop = VehicleGeometry(), StopConfig(stop_distance_m=cfg.stop_distance_m, margin_m=cfg.obstacle_margin_m)
    scans = log.scans()
    scan_t = np.array([e.time_usec for e in scans], dtype=np.int64)
    lidar_obs = np.zeros(len(times), dtype=bool)
    if len(scans):
        k = np.searchsorted(scan_t, times, side="right") - 1
        cache: dict[int, np.ndarray] = {}
        for n, (ki, t) in enumerate(zip(k, times)):
            age_s = (t - scan_t[ki]) * 1e-6
            if ki < 0 or age_s > 0.3:
                continue
            pts = cache.get(ki)
            if pts is None:
                pts = cache[ki] = points_in_vehicle_frame(log.store.decode(scans[ki]), geom)
            # The vehicle moved on since the scan: what it saw is that much closer now.
            d = distance_along_path(pts, float(steer[n]), geom, stop) - np.nan_to_num(speed[n]) * age_s
            lidar_obs[n] = d <= cfg.stop_distance_m
    obstacle = lidar_obs | collision
    moving = np.nan_to_num(speed, nan=0.0) >= cfg.min_speed_mps
    out = DriveSamples(name, times, fidx, feats, rms, speed, obstacle, moving, steer)
    if truth:
        tt = np.array([r[0] for r in truth], dtype=np.int64)
        j = np.clip(np.searchsorted(tt, times), 0, len(tt) - 1)
        out.truth = np.array([truth[i][1] for i in j], dtype=np.int64)
        out.truth_obstacle = np.array([truth[i][2] or truth[i][3] <= cfg.stop_distance_m or truth[i][1] == 3 for i in j])
        out.truth_flags = np.array([truth[i][4] for i in j], dtype=np.uint8)
    log.close()
    if cfg.source == "truth" and out.truth is None:
        raise LabelError("the log has no emulator truth (OFFROAD_TRUTH): --source truth is for simulated drives")
    return out


@dataclass
class LabelReport:
    drives: int
    samples: int
    skipped: list = field(default_factory=list)
    class_counts: dict = field(default_factory=dict)
    cluster_energy: list = field(default_factory=list)
    agreement: dict | None = None  # of the IMU labels with the emulator's truth, whatever the source
    source: str = "imu"  # what class_counts and labels.npz hold


def fit_and_label(samples: list[DriveSamples], cfg: LabelConfig) -> tuple[list[np.ndarray], list[float]]:
    """K-means over every moving, non-obstacle sample; labels per drive (-1 unknown)."""
    from sklearn.cluster import KMeans

    k = len(cfg.classes) - 1
    obstacle_class = len(cfg.classes) - 1
    pool = np.concatenate([s.features[s.moving & ~s.obstacle] for s in samples])
    energy = np.concatenate([s.rms_mps2[s.moving & ~s.obstacle] for s in samples])
    if len(pool) < 10 * k:
        raise LabelError(f"only {len(pool)} moving samples without obstacles: too few to find {k} terrain classes")
    mean, std = pool.mean(axis=0), pool.std(axis=0) + 1e-9
    km = KMeans(n_clusters=k, n_init=10, random_state=cfg.seed).fit((pool - mean) / std)
    order = np.argsort([energy[km.labels_ == c].mean() for c in range(k)])  # smoothest first
    rank = np.empty(k, dtype=int)
    rank[order] = np.arange(k)
    labels = []
    for s in samples:
        lab = np.full(len(s.time_us), -1, dtype=np.int64)
        if len(s.time_us):
            lab[:] = rank[km.predict((s.features - mean) / std)]
        lab[~s.moving] = -1
        lab[s.obstacle] = obstacle_class
        labels.append(lab)
    cluster_energy = [float(energy[km.labels_ == order[i]].mean()) for i in range(k)]
    return labels, cluster_energy


def agreement(samples: list[DriveSamples], labels: list[np.ndarray], cfg: LabelConfig) -> dict | None:
    if not all(s.truth is not None for s in samples):
        return None
    c = len(cfg.classes)
    truth = np.concatenate([s.truth for s in samples])
    tobs = np.concatenate([s.truth_obstacle for s in samples])
    lab = np.concatenate(labels)
    ground = ~tobs & (lab >= 0) & (truth < c - 1)
    conf = np.zeros((c, c), dtype=int)
    for t, p in zip(truth[ground], lab[ground]):
        conf[t, p] += 1
    terrain = conf[: c - 1, :]
    agree = float(np.trace(conf[: c - 1, : c - 1]) / max(1, terrain.sum()))
    recall = float(np.mean(lab[tobs] == c - 1)) if tobs.any() else float("nan")
    precision = float(np.mean(tobs[lab == c - 1])) if (lab == c - 1).any() else float("nan")
    return {
        "non_obstacle_agreement": round(agree, 4),
        "confusion_truth_rows_label_cols": conf.tolist(),
        "obstacle_recall": round(recall, 4),
        "obstacle_precision": round(precision, 4),
        "truth_obstacle_samples": int(tobs.sum()),
        "unknown_samples": int(np.sum(lab < 0)),
        "classes": list(cfg.classes),
    }


def truth_labels(s: DriveSamples, cfg: LabelConfig) -> np.ndarray:
    """The emulator's truth as labels: the true class, the obstacle class where truth_obstacle."""
    lab = np.clip(s.truth, 0, len(cfg.classes) - 1).astype(np.int64)
    lab[s.truth_obstacle] = len(cfg.classes) - 1
    return lab


def set_aside_labels(folder: str | Path) -> dict:
    """Move a drive's labels from before (labels.npz, labels.json) aside, to labels-stale.*: a
    drive that this labelling could not label must not join the dataset on another labelling's
    classes. What the skipped entry of the report says of them."""
    folder = Path(folder)
    old = folder / LABELS
    if not old.exists():
        return {}
    stale = folder / STALE_LABELS
    try:
        os.replace(old, stale)
        if (folder / "labels.json").exists():
            os.replace(folder / "labels.json", stale.with_suffix(".json"))
    except OSError as e:
        return {"old_labels": f"could not be moved aside ({e.strerror or e}): delete {old} before building a dataset"}
    return {"old_labels": f"moved aside to {stale}"}


def label_drives(folders: list[str | Path], cfg: LabelConfig, report_dir: Path | None = None, progress: bool = True) -> LabelReport:
    from tqdm import tqdm

    samples, names, skipped = [], [], []
    for f in tqdm(folders, desc="reading drives", unit="drive", disable=not progress):
        try:
            samples.append(extract(f, cfg))
            names.append(str(f))
        except (LabelError, DriveLogError, OSError, ValueError) as e:
            skipped.append({"drive": str(f), "reason": str(e)})
    if not samples:  # nothing is written: every drive keeps the labels it had
        raise LabelError("no drive could be labelled: " + "; ".join(s["reason"] for s in skipped))
    labels, energy = fit_and_label(samples, cfg)
    written = [truth_labels(s, cfg) for s in samples] if cfg.source == "truth" else labels
    for s, lab in zip(samples, written):
        write_labels(s.drive, time_us=s.time_us, frame_index=s.frame_index, label=lab, rms_mps2=s.rms_mps2,
                     speed_mps=s.speed_mps, steer=s.steer, obstacle=s.obstacle, classes=np.array(cfg.classes),
                     **({"truth": s.truth, "truth_flags": s.truth_flags} if s.truth is not None else {}))
        write_json_atomic(Path(s.drive) / "labels.json", {"config": asdict(cfg), "samples": int(len(lab))})
    # Only now, with the others labelled anew: a skipped drive's old labels are of another clustering.
    skipped = [entry | set_aside_labels(entry["drive"]) for entry in skipped]
    all_lab = np.concatenate(written)
    rep = LabelReport(len(samples), int(len(all_lab)), skipped,
                      {name: int(np.sum(all_lab == i)) for i, name in enumerate(cfg.classes)} | {"unknown": int(np.sum(all_lab < 0))},
                      energy, agreement(samples, labels, cfg), cfg.source)
    if report_dir is not None:
        report_dir.mkdir(parents=True, exist_ok=True)
        write_json_atomic(report_dir / "labels_report.json", asdict(rep))
        plot_report(samples, labels, cfg, rep, report_dir)
    return rep


def skipped_words(entry: dict) -> str:
    """A skipped drive of a LabelReport in words: the drive, why, and what became of its old labels."""
    return f"{entry['drive']}: {entry['reason']}" + (f"; its labels from before {entry['old_labels']}" if entry.get("old_labels") else "")


def plot_report(samples, labels, cfg: LabelConfig, rep: LabelReport, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = ["#3a9a3a", "#d0a030", "#c03a2a", "#222222", "#6a5acd"]
    speed = np.concatenate([s.speed_mps for s in samples])
    rms = np.concatenate([s.rms_mps2 for s in samples])
    lab = np.concatenate(labels)
    truth = np.concatenate([s.truth for s in samples]) if all(s.truth is not None for s in samples) else None
    panels = [("self-supervised label", lab)] + ([("emulator truth", truth)] if truth is not None else [])
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.5), dpi=110, squeeze=False)
    for ax, (title, cls) in zip(axes[0], panels):
        for c, name in enumerate(cfg.classes[:-1]):
            sel = (cls == c) & np.isfinite(speed)
            ax.scatter(speed[sel], rms[sel], s=3, alpha=0.35, color=colours[c], label=name)
        ax.set_xlabel("speed (m/s)")
        ax.set_ylabel("vertical acceleration RMS (m/s²)")
        ax.set_yscale("log")
        ax.set_title(f"RMS vs speed by {title}")
        ax.legend(markerscale=4)
    fig.tight_layout()
    fig.savefig(out / "rms_vs_speed.png")
    plt.close(fig)
    if rep.agreement is not None:
        conf = np.array(rep.agreement["confusion_truth_rows_label_cols"])[: len(cfg.classes) - 1]
        fig, ax = plt.subplots(figsize=(5, 4), dpi=110)
        norm = conf / np.maximum(conf.sum(axis=1, keepdims=True), 1)
        ax.imshow(norm, cmap="Greens", vmin=0, vmax=1)
        for i in range(norm.shape[0]):
            for j in range(norm.shape[1]):
                ax.text(j, i, f"{conf[i, j]}\n{norm[i, j]:.0%}", ha="center", va="center", fontsize=8)
        ax.set_xticks(range(len(cfg.classes)), cfg.classes, rotation=30)
        ax.set_yticks(range(len(cfg.classes) - 1), cfg.classes[:-1])
        ax.set_xlabel("self-supervised label")
        ax.set_ylabel("emulator truth")
        ax.set_title(f"agreement {rep.agreement['non_obstacle_agreement']:.1%} (non-obstacle steps)")
        fig.tight_layout()
        fig.savefig(out / "confusion.png")
        plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad label", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("drives", nargs="+", help="drive log folders (or folders of them)")
    ap.add_argument("--classes", default=",".join(SIM_CLASSES), help="class names, smoothest first, obstacle last")
    ap.add_argument("--sample", choices=("step", "distance"), default="step", help="every control step (sim) or every --every-m")
    ap.add_argument("--every-m", type=positive_float, default=0.35)
    ap.add_argument("--source", choices=LABEL_SOURCES, default="imu",
                    help="labels from the IMU and Lidar (self-supervised) or the emulator's truth (simulated drives only) [imu]")
    ap.add_argument("--report", default=None, help="folder for the report (JSON, PNG) [first drive's parent]")
    args = ap.parse_args(argv)
    folders = [str(f) for d in args.drives for f in find_drives(d)]
    if not folders:
        print("offroad label: no drive logs found in " + " ".join(args.drives), file=sys.stderr)
        return 2
    report_dir = Path(args.report) if args.report else Path(folders[0]).parent / "labels_report"
    try:
        cfg = LabelConfig(classes=tuple(c.strip() for c in args.classes.split(",")), sample=args.sample, every_m=args.every_m,
                          source=args.source)
        # the report's folder, made before any drive's labels are rewritten
        report_dir.mkdir(parents=True, exist_ok=True)
        if not os.access(report_dir, os.W_OK):
            raise LabelError(f"--report {report_dir}: not writable")
        rep = label_drives(folders, cfg, report_dir)
    except (LabelError, ValueError, OSError) as e:
        print(f"offroad label: {e}", file=sys.stderr)
        return 2
    for s in rep.skipped:
        print(f"offroad label: skipped {skipped_words(s)}", file=sys.stderr)
    print(json.dumps(asdict(rep), indent=2))
    print(f"offroad label: {rep.samples} samples from {rep.drives} drives labelled; report in {report_dir}")
    return 0 if math.isfinite(rep.samples) else 1


if __name__ == "__main__":
    sys.exit(main())
