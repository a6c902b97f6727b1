"""A small, deterministic, learnable window dataset in the training format (trainer/batch.py).

Each window has four terrain patches: near-left, near-right, far-left, far-right. The ground
frames show them as the two halves of the lower and upper image, the aerial patches as the
quadrants of a rotated layout, both with noise and occasional occlusion (a blank view), so
either view can carry the answer. The label at step i is the class of the near (first half of
the horizon) or far (second half) patch on the side the cumulative steering points to, so the
labels depend on the images AND the action sequence, as the real task does.

For tests, smoke runs (`offroad train --data synthetic:512`) and benchmarks; no claim beyond that.
"""

from __future__ import annotations

import hashlib

import numpy as np

from trainer.batch import DatasetInfo

SIM_CLASSES = ("smooth", "medium", "rough", "obstacle")


class SyntheticWindows:
    def __init__(self, count: int, seed: int = 0, horizon: int = 12, history: int = 4, image_hw=(72, 128),
                 class_names=SIM_CLASSES, views=("ground", "aerial"), occlusion: float = 0.15, offset: int = 0):
        self.count, self.seed, self.horizon, self.history = count, seed, horizon, history
        self.image_hw, self.class_names, self.views = tuple(image_hw), tuple(class_names), tuple(views)
        self.occlusion, self.offset = occlusion, offset

    def __len__(self) -> int:
        return self.count

    def __getitem__(self, index: int) -> dict:
        if not 0 <= index < self.count:
            raise IndexError(index)
        rng = np.random.default_rng([self.seed, self.offset + index])
        c = len(self.class_names)
        quad = rng.integers(0, c, 4)  # near-left, near-right, far-left, far-right
        # held steering segments, like the exploration policy
        actions = np.empty(self.horizon, np.float32)
        t = 0
        while t < self.horizon:
            n = int(rng.integers(2, 6))
            actions[t:t + n] = rng.uniform(-1, 1)
            t += n
        side = (np.cumsum(actions) >= 0).astype(int)  # 0 left, 1 right
        far = (np.arange(self.horizon) >= self.horizon // 2).astype(int)
        labels = quad[2 * far + side].astype(np.int64)
        h, w = self.image_hw
        item = {"actions": actions, "labels": labels, "turn": bool(abs(actions.mean()) > 0.5)}
        blank = rng.random() < self.occlusion
        blank_view = self.views[int(rng.integers(0, len(self.views)))] if blank and len(self.views) > 1 else None
        for view in self.views:
            base = np.empty((3, h, w), np.float32)
            level = quad.astype(np.float32) / (c - 1)
            if view == "ground":  # rows: far above near; columns: left | right
                base[:, : h // 2, : w // 2] = level[2]
                base[:, : h // 2, w // 2:] = level[3]
                base[:, h // 2:, : w // 2] = level[0]
                base[:, h // 2:, w // 2:] = level[1]
            else:  # aerial: the same patches, rotated: near on the left, far on the right
                base[:, : h // 2, : w // 2] = level[0]
                base[:, h // 2:, : w // 2] = level[1]
                base[:, : h // 2, w // 2:] = level[2]
                base[:, h // 2:, w // 2:] = level[3]
            base[1] *= 0.8  # a little colour structure
            frames = base[None] + rng.normal(0, 0.12, (self.history, 3, h, w)).astype(np.float32)
            if view == blank_view:
                frames[:] = 0.5
            item[view] = np.clip(frames * 255, 0, 255).astype(np.uint8)
        return item

    def info(self) -> DatasetInfo:
        key = f"synthetic:{self.count}:{self.seed}:{self.horizon}:{self.history}:{self.image_hw}:{self.class_names}"
        return DatasetInfo(dataset_hash=hashlib.sha256(key.encode()).hexdigest()[:16], class_names=self.class_names,
                           horizon=self.horizon, history=self.history, image_hw=self.image_hw, views=self.views)


def open_synthetic(count: int = 512, seed: int = 0, val_fraction: float = 0.25, **kw):
    """(train_ds, val_ds, info): a 3:1 split, as the paper's."""
    n_val = max(1, int(round(count * val_fraction)))
    train = SyntheticWindows(count - n_val, seed=seed, **kw)
    val = SyntheticWindows(n_val, seed=seed, offset=count - n_val, **kw)
    info = SyntheticWindows(count, seed=seed, **kw).info()
    return train, val, info
