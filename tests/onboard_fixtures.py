"""Shared fixtures for the on-board daemon tests: a randomly initialised model that follows the
contract, and the emulator's aligned aerial map."""

from __future__ import annotations

import subprocess
from pathlib import Path

from conftest import offroad_cmd


def export_random_model(path: Path, variant: str = "fusion", classes=("smooth", "medium", "rough", "obstacle"), horizon: int = 12,
                        seed: int = 0) -> Path:
    import torch

    from trainer.export import export_onnx
    from trainer.model import ModelConfig, TerrainModel

    torch.manual_seed(seed)
    cfg = ModelConfig(variant=variant, class_names=tuple(classes), horizon=horizon)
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

