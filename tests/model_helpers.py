"""Models for the export, inference and planner tests: real TerrainModels with weights scaled
so the predictions are far from uniform and depend strongly on the actions (a freshly
initialised model predicts ~1/C everywhere, which would make parity and planner checks weak)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from trainer.export import export_onnx, random_windows
from trainer.model import ModelConfig, TerrainModel, frames_to_input


def sharp_model(cfg: ModelConfig, seed: int = 0) -> TerrainModel:
    torch.manual_seed(seed)
    m = TerrainModel(cfg).eval()
    with torch.no_grad():
        m.head.weight.mul_(25.0)
        m.head.bias.mul_(5.0)
        m.lstm.weight_ih_l0.mul_(6.0)
        m.state_out.weight.mul_(4.0)
    return m


def export(tmp: Path, cfg: ModelConfig, name: str = "model.onnx", seed: int = 0, parity_ks=(1,), **kw):
    m = sharp_model(cfg, seed)
    path = Path(tmp) / name
    report = export_onnx(m, cfg, path, dataset_hash="test-dataset", parity_windows=random_windows(cfg, 4, seed),
                         parity_ks=parity_ks, git_rev="0123abc", **kw)
    return m, path, report


def images_np(cfg: ModelConfig, seed: int = 0):
    """Random uint8 frame stacks -> the contract's float32 inputs (or None per variant)."""
    rng = np.random.default_rng(seed)

    def one(use):
        if not use:
            return None
        u8 = torch.from_numpy(rng.integers(0, 256, (1, cfg.history, 3, *cfg.image_hw), dtype=np.uint8))
        return frames_to_input(u8).numpy()

    return one(cfg.uses_ground), one(cfg.uses_aerial)
