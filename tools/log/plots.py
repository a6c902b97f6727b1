"""`offroad log plot DRIVE`: the paper's figures from one drive log, as PNG files.

- trajectory.png: the path over the aligned aerial map (north up), coloured by the
  self-supervised label (labels.npz) and, where the log holds the emulator's truth, by the true
  class (the paper's Fig. 5 / Fig. 7); plain axes when there is no map;
- rms_vs_speed.png: vertical-acceleration RMS against speed by class (Fig. 8), from labels.npz
  or computed from the HIGHRES_IMU windows;
- plan_paths.png: the planner's best sequences of a few control steps, each integrated with the
  bicycle model into a ground path and projected into that step's camera frame, green (high
  score) to red (low) (Fig. 9), with the path the vehicle then drove (dashed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from firmware_sim.sensors.camera import CameraParams
from tools.log.summary import SIM_CLASSES, DriveData, class_names_for, truth_at_steps

CLASS_COLOURS = np.array([[70, 170, 70], [215, 175, 50], [200, 55, 45], [25, 25, 25]], dtype=np.float64) / 255.0
UNKNOWN_COLOUR = (0.6, 0.6, 0.6)
RESET_JUMP_M = 2.0  # consecutive frames farther apart than this: a reset, not driving


def class_colour(c: int, num_classes: int) -> tuple:
    if c < 0:
        return UNKNOWN_COLOUR
    if c == num_classes - 1:
        return tuple(CLASS_COLOURS[3])  # the obstacle class is always dark
    idx = 0 if num_classes <= 2 else round(c * 2 / max(1, num_classes - 2))
    return tuple(CLASS_COLOURS[min(idx, 2)])


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# --- where the vehicle was at each frame ------------------------------------------------------
def frame_track(data: DriveData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(time_us, north_m, east_m) per camera frame: the step record's pose (the on-board
    estimate at the frame's instant), else the board's LOCAL_POSITION_NED interpolated; NaN where
    neither is known."""
    t = np.array([e.time_usec for e in data.frames], dtype=np.int64)
    n = np.full(len(t), np.nan)
    e = np.full(len(t), np.nan)
    pose = {int(s["seq"]): s["pose"] for s in data.steps if "pose" in s and "seq" in s}
    for i, fr in enumerate(data.frames):
        p = pose.get(fr.seq)
        if p is not None:
            n[i], e[i] = p[0], p[1]
    lt, ln, le = data.local
    miss = np.isnan(n)
    if miss.any() and len(lt) >= 2:
        inside = miss & (t >= lt[0]) & (t <= lt[-1])
        n[inside] = np.interp(t[inside], lt, ln)
        e[inside] = np.interp(t[inside], lt, le)
    return t, n, e


def _segments(n: np.ndarray, e: np.ndarray, cls: np.ndarray):
    """Runs of consecutive known positions without a reset jump: (points [k,2] east/north, classes)."""
    ok = np.isfinite(n) & np.isfinite(e)
    start = None
    for i in range(len(n) + 1):
        end_run = i == len(n) or not ok[i] or (start is not None and math.hypot(n[i] - n[i - 1], e[i] - e[i - 1]) > RESET_JUMP_M)
        if end_run and start is not None:
            if i - start >= 2:
                yield np.stack([e[start:i], n[start:i]], axis=1), cls[start:i]
            start = None
        if i < len(n) and ok[i] and start is None:
            start = i


# --- the aerial map, north up ------------------------------------------------------------------
def map_background(map_dir: str | Path, home: tuple[float, float] | None, bounds: tuple[float, float, float, float],
                   max_px: int = 1400) -> tuple[np.ndarray, tuple[float, float, float, float], str]:
    """The aligned aerial map resampled north-up over `bounds` (east0, east1, north0, north1), in
    the vehicle's local frame (the map is re-expressed around the vehicle's home when given).
    Returns (RGB image, imshow extent, note)."""
    from onboard.aerial import load_map
    from protocol.geo import Home

    amap = load_map(map_dir)
    note = ""
    if home is not None:
        amap = amap.in_frame(Home(home[0], home[1]))
    else:
        note = "no HOME_POSITION in the log: the map is drawn in its own frame"
    e0, e1, n0, n1 = bounds
    res = max(max(e1 - e0, n1 - n0) / max_px, amap.resolution_m)
    cols, rows = max(2, int(round((e1 - e0) / res))), max(2, int(round((n1 - n0) / res)))
    e1, n0 = e0 + cols * res, n1 - rows * res
    # Output pixel (c, r) -> NED -> map pixel; only the map's part under the output is used.
    to_ned = np.array([[0.0, -res, n1 - 0.5 * res], [res, 0.0, e0 + 0.5 * res], [0.0, 0.0, 1.0]])
    n2p = np.vstack([amap.ned_to_pixel, [0.0, 0.0, 1.0]])
    m = n2p @ to_ned
    corners = m @ np.array([[0, 0, 1], [cols, 0, 1], [0, rows, 1], [cols, rows, 1]], dtype=np.float64).T
    x0 = int(np.clip(np.floor(corners[0].min()) - 4, 0, amap.width_px))
    x1 = int(np.clip(np.ceil(corners[0].max()) + 4, 0, amap.width_px))
    y0 = int(np.clip(np.floor(corners[1].min()) - 4, 0, amap.height_px))
    y1 = int(np.clip(np.ceil(corners[1].max()) + 4, 0, amap.height_px))
    if x1 - x0 < 2 or y1 - y0 < 2:
        raise ValueError(f"the drive lies outside the aerial map {map_dir}")
    src = np.ascontiguousarray(amap.image[y0:y1, x0:x1])
    level = 0
    # Halve the map until its pixels are within 1.5x of the output's, so one warp does not alias.
    while amap.resolution_m * 2 ** (level + 1) <= res * 1.5 and min(src.shape[:2]) > 64:
        src = cv2.pyrDown(src)
        level += 1
    k = 1.0 / 2**level
    crop = np.array([[k, 0.0, -x0 * k], [0.0, k, -y0 * k], [0.0, 0.0, 1.0]])
    out = cv2.warpAffine(src, (crop @ m)[:2], (cols, rows), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=(255, 255, 255, 0))
    a = out[..., 3:4].astype(np.float32) / 255.0
    rgb = out[..., :3].astype(np.float32) * a + 255.0 * (1 - a)  # no data: white
    return rgb.astype(np.uint8), (e0, e1, n0, n1), note


# --- figure 1: the trajectory --------------------------------------------------------------
def plot_trajectory(data: DriveData, path: Path, map_dir: str | Path | None = None, margin_m: float = 12.0) -> dict:
    plt = _plt()
    from matplotlib.collections import LineCollection

    t, n, e = frame_track(data)
    if not np.isfinite(n).any():
        raise ValueError("no pose for any camera frame (no step poses, no LOCAL_POSITION_NED)")
    panels = []
    names = class_names_for(data)
    lab = data.labels if data.labels and "error" not in data.labels else None
    if lab is not None and "label" in lab:
        cls = np.full(len(t), -1, dtype=np.int64)
        fi = np.asarray(lab["frame_index"], dtype=np.int64)
        ok = (fi >= 0) & (fi < len(t))
        cls[fi[ok]] = np.asarray(lab["label"], dtype=np.int64)[ok]
        lnames = [str(c) for c in lab.get("classes", names)]
        panels.append(("self-supervised label (labels.npz)", cls, lnames))
    if data.truth is not None:
        at = truth_at_steps(data.truth, t)
        cls = np.where(at["collided"], len(SIM_CLASSES) - 1, at["cls"])
        panels.append(("emulator truth (OFFROAD_TRUTH)", cls, list(SIM_CLASSES)))
    if not panels:
        panels.append(("path", np.full(len(t), -2, dtype=np.int64), []))
    ok = np.isfinite(n)
    bounds = (float(np.nanmin(e[ok])) - margin_m, float(np.nanmax(e[ok])) + margin_m,
              float(np.nanmin(n[ok])) - margin_m, float(np.nanmax(n[ok])) + margin_m)
    # Square the view, so the map is not stretched.
    side = max(bounds[1] - bounds[0], bounds[3] - bounds[2])
    ce, cn = 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3])
    bounds = (ce - side / 2, ce + side / 2, cn - side / 2, cn + side / 2)
    bg, extent, note = None, None, ""
    if map_dir is None:
        map_dir = data.meta.get("aerial_map")
        if map_dir and not Path(map_dir).is_absolute() and not Path(map_dir).exists():
            map_dir = str(data.folder / map_dir)
    used_map = None
    if map_dir:
        try:
            bg, extent, note = map_background(map_dir, data.home, bounds)
            used_map = str(map_dir)
        except (ValueError, OSError) as exc:  # AerialMapError is a ValueError: draw without the map
            note = f"no map drawn: {exc}"
    else:
        note = "no aerial map (meta.json has none; use --map)"
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 6.4), dpi=110, squeeze=False)
    for ax, (title, cls, cnames) in zip(axes[0], panels):
        if bg is not None:
            ax.imshow(bg, extent=extent, interpolation="bilinear", zorder=0)
        for pts, c in _segments(n, e, cls):
            ax.plot(pts[:, 0], pts[:, 1], color="black", lw=3.6, solid_capstyle="round", zorder=2)
            cols = [UNKNOWN_COLOUR if k == -2 else class_colour(int(k), max(2, len(cnames))) for k in c[1:]]
            if all(k == -2 for k in c):
                cols = [(0.2, 0.45, 0.95)] * (len(c) - 1)
            ax.add_collection(LineCollection(np.stack([pts[:-1], pts[1:]], axis=1), colors=cols, lw=2.2, zorder=3))
            ax.plot(*pts[0], marker="o", color="white", mec="black", ms=6, zorder=4)
        ax.set_xlim(bounds[0], bounds[1])
        ax.set_ylim(bounds[2], bounds[3])
        ax.set_aspect("equal")
        ax.set_xlabel("east (m)")
        ax.set_ylabel("north (m)")
        ax.set_title(title, fontsize=10)
        if cnames:
            handles = [plt.Line2D([], [], marker="s", ls="", color=class_colour(i, len(cnames)), label=nm) for i, nm in enumerate(cnames)]
            handles.append(plt.Line2D([], [], marker="s", ls="", color=UNKNOWN_COLOUR, label="unknown"))
            ax.legend(handles=handles, loc="lower right", fontsize=8, framealpha=0.85)
    fig.suptitle(f"{data.folder.name}: {len(t)} frames" + (f"  ({note})" if note else ""), fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return {"file": str(path), "map": used_map, "panels": [p[0] for p in panels], "note": note}


# --- figure 2: RMS vs speed ----------------------------------------------------------------
def plot_rms_speed(data: DriveData, path: Path) -> dict:
    plt = _plt()
    lab = data.labels if data.labels and "error" not in data.labels else None
    panels = []
    if lab is not None and "rms_mps2" in lab:
        rms, speed = np.asarray(lab["rms_mps2"], float), np.asarray(lab["speed_mps"], float)
        names = [str(c) for c in lab.get("classes", class_names_for(data))]
        panels.append(("self-supervised label", np.asarray(lab["label"], dtype=np.int64), names))
        if "truth" in lab:
            panels.append(("emulator truth", np.asarray(lab["truth"], dtype=np.int64), list(SIM_CLASSES)))
        source = "labels.npz"
    else:
        from trainer.label import LabelConfig, LabelError, extract

        try:
            s = extract(data.folder, LabelConfig())
        except LabelError as exc:
            raise ValueError(f"no RMS windows: {exc}") from exc
        rms, speed = s.rms_mps2, s.speed_mps
        if s.truth is not None:
            panels.append(("emulator truth", s.truth.astype(np.int64), list(SIM_CLASSES)))
        else:
            panels.append(("all samples (no labels.npz, no truth)", np.full(len(rms), -2, dtype=np.int64), []))
        source = "HIGHRES_IMU windows"
    fin = np.isfinite(speed) & np.isfinite(rms) & (rms > 0)
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.5), dpi=110, squeeze=False)
    for ax, (title, cls, names) in zip(axes[0], panels):
        kinds = sorted(set(cls[fin].tolist()))
        for c in kinds:
            sel = fin & (cls == c)
            if c == -2:
                ax.scatter(speed[sel], rms[sel], s=5, alpha=0.5, color=(0.2, 0.45, 0.95), label="sample")
                continue
            name = names[c] if 0 <= c < len(names) else "unknown"
            ax.scatter(speed[sel], rms[sel], s=5, alpha=0.45, color=class_colour(c, max(2, len(names))), label=name,
                       marker="x" if c == len(names) - 1 else "o")
        ax.set_xlabel("speed (m/s)")
        ax.set_ylabel("vertical acceleration RMS (m/s²)")
        ax.set_yscale("log")
        ax.set_title(f"RMS vs speed by {title}", fontsize=10)
        if kinds:
            ax.legend(markerscale=3, fontsize=8)
    fig.suptitle(f"{data.folder.name}: {int(fin.sum())} windows of 20 IMU samples ({source})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return {"file": str(path), "source": source, "samples": int(fin.sum())}


# --- figure 3: the planner's paths over the camera frame ------------------------------------------
@dataclass(frozen=True)
class PathModel:
    """The bicycle model a steering sequence is integrated with (the emulated buggy's)."""

    wheelbase_m: float = 0.60
    steer_max_rad: float = math.radians(30.0)
    speed_mps: float = 2.0
    control_period_s: float = 1.0 / 6.0
    substeps: int = 40  # the emulator's 240 Hz ticks per 6 Hz control step


@dataclass(frozen=True)
class CameraGeometry:
    """The ground camera: a pinhole at `forward_m` ahead of the reference point, `height_m`
    above the ground, pitched down (firmware_sim/sensors/camera.py, CameraParams)."""

    params: CameraParams = field(default_factory=CameraParams)
    width: int = 128
    height: int = 72

    @property
    def focal_px(self) -> float:
        return (self.width / 2.0) / math.tan(math.radians(self.params.hfov_deg) / 2.0)


def integrate_path(actions, model: PathModel = PathModel()) -> np.ndarray:
    """Steering actions in [-1, 1] (+ right) -> ground points [k, 2] (forward, right) in metres
    from the rear axle at the start, heading along +forward; midpoint integration as the
    emulator's vehicle (firmware_sim/vehicle.py) does."""
    dt = model.control_period_s / model.substeps
    x = y = psi = 0.0
    pts = [(0.0, 0.0)]
    for a in actions:
        w = model.speed_mps * math.tan(max(-1.0, min(1.0, float(a))) * model.steer_max_rad) / model.wheelbase_m
        for _ in range(model.substeps):
            mid = psi + 0.5 * w * dt
            x += model.speed_mps * math.cos(mid) * dt
            y += model.speed_mps * math.sin(mid) * dt
            psi += w * dt
            pts.append((x, y))
    return np.array(pts)


def project_ground(points: np.ndarray, cam: CameraGeometry = CameraGeometry()) -> tuple[np.ndarray, np.ndarray]:
    """Ground points [k, 2] (forward, right, metres from the reference point, on flat ground
    under a level vehicle) -> image pixels [k, 2] (x right, y down; pixel centres at integers)
    and a mask of the points in front of the camera."""
    p = cam.params
    pc = math.radians(p.pitch_down_deg)
    dx = points[:, 0] - p.forward_m
    dy = points[:, 1]
    dz = p.height_m  # the ground is this far below the lens (body z is down)
    depth = dx * math.cos(pc) + dz * math.sin(pc)
    down = -dx * math.sin(pc) + dz * math.cos(pc)
    front = depth > 0.05
    safe = np.where(front, depth, 1.0)
    f = cam.focal_px
    uv = np.stack([(cam.width - 1) / 2.0 + f * dy / safe, (cam.height - 1) / 2.0 + f * down / safe], axis=1)
    return uv, front


def to_body(north: np.ndarray, east: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    n0, e0, yaw = pose
    dn, de = north - n0, east - e0
    return np.stack([dn * math.cos(yaw) + de * math.sin(yaw), -dn * math.sin(yaw) + de * math.cos(yaw)], axis=1)


def _runs(mask: np.ndarray):
    start = None
    for i, m in enumerate(list(mask) + [False]):
        if m and start is None:
            start = i
        elif not m and start is not None:
            if i - start >= 2:
                yield slice(start, i)
            start = None


def plot_plans(data: DriveData, path: Path, steps: int = 4, model: PathModel = PathModel(),
               cam: CameraParams | None = None, upscale: int = 5) -> dict:
    plt = _plt()
    from matplotlib import cm
    from matplotlib.colors import Normalize

    chosen = [i for i, s in enumerate(data.steps) if isinstance(s.get("plan"), dict) and s["plan"].get("top")]
    if not chosen:
        raise ValueError("no step record holds a plan with its best sequences (plan.top): a record-only drive has none")
    by_seq = {e.seq: e for e in data.frames}
    chosen = [i for i in chosen if data.steps[i].get("seq") in by_seq]
    if not chosen:
        raise ValueError("no camera frame of the planned steps is in the log")
    n = max(1, min(steps, len(chosen)))
    picks = [chosen[int(round(k))] for k in np.linspace(0, len(chosen) - 1, n)]
    ncol = 1 if n == 1 else 2
    nrow = math.ceil(n / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.4 * ncol, 3.9 * nrow), dpi=110, squeeze=False)
    cmap = plt.get_cmap("RdYlGn")
    drawn = []
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    # The poses of all steps, for the path the vehicle then drove.
    poses = [(i, s["pose"]) for i, s in enumerate(data.steps) if "pose" in s]
    pose_idx = {i: p for i, p in poses}
    for ax, i in zip(axes.ravel(), picks):
        st = data.steps[i]
        frame = data.log.store.decode(by_seq[st["seq"]])
        img = frame.image
        h, w = img.shape[:2]
        geom = CameraGeometry(cam or CameraParams(), w, h)
        big = cv2.resize(img, (w * upscale, h * upscale), interpolation=cv2.INTER_CUBIC)
        ax.imshow(big, extent=(-0.5, w - 0.5, h - 0.5, -0.5), interpolation="bilinear")
        top = st["plan"]["top"]
        scores = np.array([float(sc) for sc, _ in top])
        norm = Normalize(vmin=float(scores.min()), vmax=float(scores.max()) if scores.max() > scores.min() else float(scores.min()) + 1e-9)
        order = np.argsort(scores)  # worst first: the best is drawn on top
        for k in order:
            uv, front = project_ground(integrate_path(top[k][1], model), geom)
            colour = cmap(norm(scores[k])) if scores.max() > scores.min() else cmap(1.0)
            for sl in _runs(front):
                ax.plot(uv[sl, 0], uv[sl, 1], color=colour, lw=2.6 if k == order[-1] else 1.6, alpha=0.95)
        # What the vehicle then did: the on-board poses of the next steps, in this step's frame.
        horizon = len(top[0][1])
        if i in pose_idx:
            p0 = pose_idx[i]
            nxt = [pose_idx[j] for j in range(i, i + horizon + 1) if j in pose_idx]
            if len(nxt) >= 2:
                arr = np.array(nxt)
                jumps = np.hypot(np.diff(arr[:, 0]), np.diff(arr[:, 1])) > RESET_JUMP_M
                if jumps.any():
                    arr = arr[: int(np.argmax(jumps)) + 1]
                body = to_body(arr[:, 0], arr[:, 1], (p0[0], p0[1], p0[2]))
                uv, front = project_ground(body, geom)
                for sl in _runs(front):
                    ax.plot(uv[sl, 0], uv[sl, 1], color="white", lw=1.4, ls="--", alpha=0.9)
        ax.set_xlim(-0.5, w - 0.5)
        ax.set_ylim(h - 0.5, -0.5)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"seq {st['seq']}  t {int(st['t_us']) * 1e-6:.1f} s  steer {float(st['plan'].get('action', 0.0)):+.2f}  "
                     f"best {scores.max():.2f}", fontsize=8)
        fig.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, fraction=0.035, pad=0.01).set_label("score", fontsize=7)
        drawn.append(int(st["seq"]))
    fig.suptitle(f"{data.folder.name}: the planner's best sequences (green high score, red low); "
                 f"dashed: the path driven next", fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return {"file": str(path), "steps": drawn}


def path_model(meta: dict) -> PathModel:
    """The path model for the drive's model: its steering scale and the length of its steps
    where the daemon recorded them (meta.json's `model`), else the emulated buggy's."""
    model = meta.get("model") if isinstance(meta.get("model"), dict) else {}
    try:
        step_m = float(model["step_m"])
        steer = float(model.get("steer_max_rad", PathModel.steer_max_rad))
    except (KeyError, TypeError, ValueError):
        return PathModel()
    if not (0 < step_m < math.inf and 0 < steer < math.inf):
        return PathModel()
    # each control step drives one model step (the pilot brakes while the speed says otherwise)
    return PathModel(steer_max_rad=steer, speed_mps=step_m / PathModel.control_period_s)


def plot_all(data: DriveData, out: Path, map_dir: str | None = None, steps: int = 4) -> dict:
    """Every figure the drive allows; a figure it does not allow is skipped with the reason."""
    out.mkdir(parents=True, exist_ok=True)
    done, skipped = {}, {}
    jobs = {
        "trajectory": lambda: plot_trajectory(data, out / "trajectory.png", map_dir),
        "rms_vs_speed": lambda: plot_rms_speed(data, out / "rms_vs_speed.png"),
        "plan_paths": lambda: plot_plans(data, out / "plan_paths.png", steps, path_model(data.meta)),
    }
    for name, job in jobs.items():
        try:
            done[name] = job()
        except ValueError as exc:
            skipped[name] = str(exc)
    return {"written": done, "skipped": skipped}
