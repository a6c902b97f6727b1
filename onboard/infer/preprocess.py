"""Frames -> the model's image input: the one place the on-board side builds the tensor layout
the model was trained on (docs/model.md, input_normalisation)."""

from __future__ import annotations

import numpy as np


def stack_frames(frames: np.ndarray | list[np.ndarray], channels_last: bool | None = None) -> np.ndarray:
    """M uint8 RGB frames, oldest first -> float32 [1, 3M, H, W] in [0, 1], channels
    [f0.R, f0.G, f0.B, f1.R, ...]. Accepts [M, H, W, 3] (camera layout) or [M, 3, H, W] (dataset
    layout); `channels_last` None guesses from where the 3 is."""
    x = np.asarray(frames)
    if x.ndim != 4:
        raise ValueError(f"frames must be [M, H, W, 3] or [M, 3, H, W], got {list(x.shape)}")
    if channels_last is None:
        channels_last = x.shape[-1] == 3 and x.shape[1] != 3
    if channels_last:
        x = x.transpose(0, 3, 1, 2)
    if x.shape[1] != 3:
        raise ValueError(f"frames must have 3 (RGB) channels, got {list(x.shape)}")
    m, _, h, w = x.shape
    out = x.reshape(1, 3 * m, h, w).astype(np.float32)
    if np.asarray(frames).dtype == np.uint8:
        out *= np.float32(1.0 / 255.0)
    return out
