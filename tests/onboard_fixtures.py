"""Shared fixtures for the on-board daemon tests: a randomly initialised model that follows the
contract, and the emulator's aligned aerial map."""

from __future__ import annotations

import subprocess
from pathlib import Path

from conftest import offroad_cmd


def export_random_model(path: Path, variant: str = "fusion", classes=("smooth", "medium", "rough", "obstacle"), horizon: int = 12,
                        seed: int = 0, **config) -> Path:
    import torch

    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel

    torch.manual_seed(seed)
    cfg = ModelConfig(variant=variant, class_names=tuple(classes), horizon=horizon, **config)
    export_onnx(TerrainModel(cfg).eval(), cfg, path, parity_ks=(1, 16))
    return path


def make_map(world: str, folder: Path) -> Path:
    out = subprocess.run(offroad_cmd("sim", "--world", world, "--write-survey", str(folder / "survey")), capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    out = subprocess.run(offroad_cmd("align", "--image", str(folder / "survey" / "SURVEY.png"), "--landmarks",
                                     str(folder / "survey" / "LANDMARKS.csv"), "--out", str(folder / "map")),
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return folder / "map"


def short_map(src: Path, dst: Path, world_name: str, beyond_m: float) -> Path:
    """A copy of an aligned map whose mosaic stops `beyond_m` south of the world's fence (alpha 0
    past it): a survey flown too tight."""
    import shutil

    import cv2
    import numpy as np

    from firmware_sim.world import load_world
    from onboard.aerial import load_map

    world = load_world(world_name)
    shutil.copytree(src, dst)
    amap = load_map(dst).in_frame(world.home)
    m = amap.pixel_to_ned
    north = m[0, 0] * np.arange(amap.width_px, dtype=np.float32)[None, :] + m[0, 1] * np.arange(amap.height_px, dtype=np.float32)[:, None] + m[0, 2]
    png = dst / "aerial.png"
    img = cv2.imread(str(png), cv2.IMREAD_UNCHANGED)
    if img.shape[2] == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2BGRA)
    img[north < world.north_min_m - beyond_m, 3] = 0
    assert cv2.imwrite(str(png), img)
    return dst
