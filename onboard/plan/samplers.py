"""Steering sequence samplers: [K, H] float32 in [-1, 1], all from one numpy Generator."""

from __future__ import annotations

import numpy as np


def uniform(rng: np.random.Generator, k: int, horizon: int) -> np.ndarray:
    """Every step independently uniform in [-1, 1] (the paper's K-shooting)."""
    x = rng.random((k, horizon), dtype=np.float32)
    x *= 2.0
    x -= 1.0
    return x


def held(rng: np.random.Generator, k: int, horizon: int, min_steps: int, max_steps: int) -> np.ndarray:
    """Segments of one uniform action held for min_steps..max_steps steps (the last one is cut
    at the horizon)."""
    out = np.empty((k, horizon), np.float32)
    value = np.zeros(k, np.float32)
    left = np.zeros(k, np.int64)  # steps the current segment still holds
    for t in range(horizon):
        new = left == 0
        n_new = int(new.sum())
        if n_new:
            value[new] = rng.random(n_new, dtype=np.float32) * 2.0 - 1.0
            left[new] = rng.integers(min_steps, max_steps + 1, n_new)
        out[:, t] = value
        left -= 1
    return out


def gaussian(rng: np.random.Generator, k: int, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """mean + std * N(0, 1) per step, clipped to [-1, 1]."""
    x = rng.standard_normal((k, mean.shape[0]), dtype=np.float32)
    x *= std.astype(np.float32)
    x += mean.astype(np.float32)
    np.clip(x, -1.0, 1.0, out=x)
    return x


def segments(seq: np.ndarray) -> list[int]:
    """Lengths of the runs of equal values in one sequence (for checking held sequences)."""
    seq = np.asarray(seq)
    if seq.size == 0:
        return []
    change = np.flatnonzero(seq[1:] != seq[:-1]) + 1
    edges = np.concatenate([[0], change, [seq.size]])
    return np.diff(edges).tolist()
