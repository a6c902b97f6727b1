"""Pictures of the vision inputs for the documentation (docs/vision.md):

    python -m tools.gallery --out docs/images [--world train]

For a few typical situations (an open smooth trail, before and inside tall grass, near a tree
under its crown, mid-turn) it writes the ground camera's frame beside the aerial patch at the
same pose, both upscaled 3x, and the survey mosaic scaled down. Situations are found by a
deterministic search of the world, so the pictures are the same on every machine.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from firmware_sim.sensors.camera import GroundCamera
from firmware_sim.survey import render_survey, truth_patch
from firmware_sim.world import SMOOTH, World, load_world

SCALE = 3
GAP = 6


@dataclass(frozen=True)
class Scene:
    name: str
    north_m: float
    east_m: float
    yaw_rad: float
    roll_rad: float = 0.0
    caption: str = ""


def _along(w: World, n: float, e: float, yaw: float, d0: float, d1: float, step: float = 0.5):
    ds = np.arange(d0, d1, step)
    return n + ds * math.cos(yaw), e + ds * math.sin(yaw)


def _frac(w: World, pts, test) -> float:
    ns, es = pts
    vals = [test(a, b) for a, b in zip(ns, es) if w.contains(a, b)]
    return float(np.mean(vals)) if vals else 0.0


def find_scenes(w: World, seed: int = 0) -> list[Scene]:
    rng = np.random.default_rng(seed)
    yaws = np.linspace(-math.pi, math.pi, 36, endpoint=False)
    clear = lambda a, b: not w.in_grass(a, b) and not w.under_canopy(a, b)  # noqa: E731
    smooth = lambda a, b: w.terrain_at(a, b) == SMOOTH and clear(a, b)  # noqa: E731
    # A trail: smooth ahead, not smooth 3.5 m to either side (a clearing would be smooth all round).
    best_trail = None
    for _ in range(3000):
        n, e = rng.uniform(w.north_min_m + 15, w.north_max_m - 15, size=2)
        if not smooth(n, e) or w.clearance_m(n, e) < 3:
            continue
        for y in yaws:
            ahead = _frac(w, _along(w, n, e, y, 1.0, 12.0), smooth)
            side = 0.0
            for off in (-3.5, 3.5):
                sn, se = n - off * math.sin(y), e + off * math.cos(y)
                side += 0.5 * _frac(w, _along(w, sn, se, y, 1.0, 12.0), lambda a, b: w.terrain_at(a, b) == SMOOTH)
            score = ahead - side
            if best_trail is None or score > best_trail[0]:
                best_trail = (score, n, e, y)
        if best_trail[0] > 0.9:
            break
    _, tn, te, ty = best_trail
    scenes = [Scene("ground_trail", tn, te, ty, caption="open smooth trail")]
    # Mid-turn: the same place, the vehicle turned 45 degrees off the trail and leaning.
    scenes.append(Scene("ground_turn", tn, te, ty + math.radians(45), 0.035, caption="mid-turn, the trail leaves the view"))

    # Before and inside tall grass.
    gi, gj = np.nonzero(w.grass)
    order = rng.permutation(len(gi))
    before = inside = None
    for k in order[:4000]:
        n = w.north_min_m + (gi[k] + 0.5) * w.resolution_m
        e = w.east_min_m + (gj[k] + 0.5) * w.resolution_m
        if inside is None and _frac(w, _along(w, n, e, 0.0, -2.0, 2.0), lambda a, b: w.in_grass(a, b)) == 1.0 and w.clearance_m(n, e) > 2:
            inside = Scene("ground_grass_inside", n, e, float(rng.uniform(-math.pi, math.pi)), caption="inside tall grass")
        if before is None:
            for y in yaws:
                bn, be = n - 4.0 * math.cos(y), e - 4.0 * math.sin(y)
                if not w.contains(bn, be, 5) or w.in_grass(bn, be) or w.clearance_m(bn, be) < 2:
                    continue
                if _frac(w, _along(w, bn, be, y, 0.5, 3.0), clear) == 1.0 and _frac(w, _along(w, bn, be, y, 4.5, 8.0), lambda a, b: w.in_grass(a, b)) == 1.0:
                    before = Scene("ground_grass_before", bn, be, y, caption="3 m before a stand of tall grass")
                    break
        if before is not None and inside is not None:
            break
    scenes += [s for s in (before, inside) if s is not None]

    # Near a tree, under its crown, facing the trunk.
    for o in sorted((o for o in w.obstacles if o.kind == "tree"), key=lambda o: (o.north_m ** 2 + o.east_m ** 2)):
        found = None
        for y in yaws:
            d = 4.0 + o.radius_m
            n, e = o.north_m - d * math.cos(y), o.east_m - d * math.sin(y)
            # Deep in a wood (crowns all around) with no grass between the camera and the trunk.
            around = [(n + a, e + b) for a in (-3.0, 0.0, 3.0) for b in (-3.0, 0.0, 3.0)]
            line = [(n + t * d * math.cos(y), e + t * d * math.sin(y)) for t in np.linspace(0, 1, 9)]
            if (w.contains(n, e, 5) and w.clearance_m(n, e) > 1.5 and all(w.under_canopy(*p) for p in around)
                    and not any(w.in_grass(*p) for p in line)):
                found = Scene("ground_tree", n, e, y, caption="under a crown, a trunk 3.3 m ahead of the camera")
                break
        if found:
            scenes.append(found)
            break
    return scenes


def _up(img: np.ndarray) -> np.ndarray:
    return cv2.resize(img, (img.shape[1] * SCALE, img.shape[0] * SCALE), interpolation=cv2.INTER_NEAREST)


def render_scene(w: World, cam: GroundCamera, s: Scene) -> np.ndarray:
    # A few frames first, so the auto-exposure has settled as it would while driving.
    for _ in range(6):
        frame = cam.render(s.north_m, s.east_m, s.yaw_rad, s.roll_rad, 0.0)
    patch = truth_patch(w, s.north_m, s.east_m, s.yaw_rad)
    a, b = _up(frame), _up(patch)
    gap = np.full((a.shape[0], GAP, 3), 255, dtype=np.uint8)
    return np.hstack([a, gap, b])


def write_png(path: Path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise OSError(f"cannot write {path}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.gallery", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="docs/images", help="folder for the PNGs [docs/images]")
    ap.add_argument("--world", default="train", help="train, test or a world file [train]")
    ap.add_argument("--survey-px", type=int, default=800, help="width of the scaled-down survey [800]")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    w = load_world(args.world)
    cam = GroundCamera(w, np.random.default_rng(1))
    for s in find_scenes(w):
        write_png(out / f"{s.name}.png", render_scene(w, cam, s))
        print(f"{out / (s.name + '.png')}: {s.caption} at N {s.north_m:.1f} E {s.east_m:.1f} heading {math.degrees(s.yaw_rad) % 360:.0f} deg")
    img, _ = render_survey(w)
    k = args.survey_px / img.shape[1]
    small = cv2.resize(img, (args.survey_px, int(round(img.shape[0] * k))), interpolation=cv2.INTER_AREA)
    small = (small // 4) * 4 + 2  # 6 bits a channel: invisible at this size, a quarter smaller file
    write_png(out / "survey.png", small)
    print(f"{out / 'survey.png'}: the survey of world {w.name}, {img.shape[1]}x{img.shape[0]} px scaled to {small.shape[1]}x{small.shape[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
