"""The training window format: what a dataset delivers to trainer/train.py (docs/training.md).

A dataset is any Sized, indexable object (a torch Dataset fits) whose items are dicts:

    ground   uint8  [M, 3, 72, 128]  M frames oldest first, RGB   (absent for an air-only dataset)
    aerial   uint8  [M, 3, 72, 128]  the aligned aerial patches   (absent for a ground-only dataset)
    actions  float32 [H]             steering a_t .. a_{t+H-1} in [-1, 1]
    labels   int64  [H]              terrain class y_{t+1} .. y_{t+H}, 0 .. C-1
    turn     bool                    optional: the window turns by >= 45 deg over the horizon
    hidden   int                     optional: its path runs through tall grass (bit 0: hidden from
                                     the ground camera) or under canopy (bit 1: from the aerial
                                     image), by the emulator's truth; -1 unknown

and a DatasetInfo (or any object / mapping with those fields) gives the dataset hash and the
class names. trainer.dataset.open_dataset(path) -> (train_ds, val_ds, info) is the entry point
train.py uses for `--data PATH`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np
import torch

IMAGE_KEYS = ("ground", "aerial")
HIDDEN_GRASS = 1  # bits of an item's `hidden`
HIDDEN_CANOPY = 2


class DatasetFormatError(ValueError):
    """A dataset item or info that does not follow the window format."""


@runtime_checkable
class WindowDataset(Protocol):
    def __len__(self) -> int: ...

    def __getitem__(self, index: int) -> Mapping[str, Any]: ...


@dataclass(frozen=True)
class DatasetInfo:
    dataset_hash: str
    class_names: tuple[str, ...]
    horizon: int | None = None  # None: read from the first item
    history: int | None = None
    image_hw: tuple[int, int] = (72, 128)
    views: tuple[str, ...] = IMAGE_KEYS  # which image keys the items carry
    # The aerial patches' geometry (onboard.aerial.PatchSpec.to_meta()); None: the SPEC's.
    aerial_patch: dict | None = None
    # How the samples were spaced (trainer.dataset.drive_sampling: by, step_s, step_m); None: unknown.
    sampling: dict | None = None

    @classmethod
    def coerce(cls, info: Any) -> DatasetInfo:
        """A DatasetInfo from a DatasetInfo, a mapping or any object with the same attribute names."""
        if isinstance(info, DatasetInfo):
            return info
        get = info.get if isinstance(info, Mapping) else (lambda k, d=None: getattr(info, k, d))
        h = get("dataset_hash")
        names = get("class_names")
        if not h or not names:
            raise DatasetFormatError("dataset info needs dataset_hash and class_names")
        hw = get("image_hw") or get("image_size") or (72, 128)
        return cls(dataset_hash=str(h), class_names=tuple(str(n) for n in names), horizon=get("horizon"),
                   history=get("history"), image_hw=tuple(int(v) for v in hw),
                   views=tuple(get("views") or IMAGE_KEYS), aerial_patch=get("aerial_patch"), sampling=get("sampling"))

    def to_dict(self) -> dict:
        return {"dataset_hash": self.dataset_hash, "class_names": list(self.class_names), "horizon": self.horizon,
                "history": self.history, "image_hw": list(self.image_hw), "views": list(self.views),
                "aerial_patch": self.aerial_patch, "sampling": self.sampling}


def check_item(item: Mapping[str, Any], num_classes: int, horizon: int, history: int, image_hw: Sequence[int],
               views: Sequence[str]) -> None:
    """Raise DatasetFormatError naming what is wrong with one item."""
    if not isinstance(item, Mapping):
        raise DatasetFormatError(f"items must be dicts, got {type(item).__name__}")
    for key in views:
        if key not in item:
            raise DatasetFormatError(f"item lacks {key!r} (the model needs it)")
        x = np.asarray(item[key])
        want = (history, 3, *image_hw)
        if x.dtype != np.uint8 or x.shape != want:
            raise DatasetFormatError(f"{key} must be uint8 {list(want)}, got {x.dtype} {list(x.shape)}")
    a = np.asarray(item.get("actions"))
    if a.shape != (horizon,) or not np.issubdtype(a.dtype, np.floating):
        raise DatasetFormatError(f"actions must be float32 [{horizon}], got {a.dtype} {list(a.shape)}")
    if not np.all(np.abs(a) <= 1.0 + 1e-6):
        raise DatasetFormatError("actions must be in [-1, 1]")
    y = np.asarray(item.get("labels"))
    if y.shape != (horizon,) or not np.issubdtype(y.dtype, np.integer):
        raise DatasetFormatError(f"labels must be int64 [{horizon}], got {y.dtype} {list(y.shape)}")
    if y.min() < 0 or y.max() >= num_classes:
        raise DatasetFormatError(f"labels must be in 0..{num_classes - 1}, got {int(y.min())}..{int(y.max())}")


def _tensor(x: Any) -> torch.Tensor:
    return x if isinstance(x, torch.Tensor) else torch.from_numpy(np.ascontiguousarray(x))


def collate(items: list[Mapping[str, Any]]) -> dict[str, torch.Tensor]:
    """Stack items into a batch: images uint8 [B, M, 3, H, W], actions [B, H], labels [B, H], turn [B],
    hidden [B] (what hides the window's path, trainer/dataset.py; -1 unknown)."""
    out: dict[str, torch.Tensor] = {}
    for key in IMAGE_KEYS:
        if key in items[0]:
            out[key] = torch.stack([_tensor(it[key]) for it in items])
    out["actions"] = torch.stack([_tensor(it["actions"]).float() for it in items])
    out["labels"] = torch.stack([_tensor(it["labels"]).long() for it in items])
    if "turn" in items[0]:
        out["turn"] = torch.tensor([bool(it["turn"]) for it in items])
    if "hidden" in items[0]:
        out["hidden"] = torch.tensor([int(it.get("hidden", -1)) for it in items], dtype=torch.int8)
    return out


class ListWindows:
    """Windows held in memory: a list of item dicts (tests, small experiments)."""

    def __init__(self, items: list[Mapping[str, Any]]):
        self.items = list(items)

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, index: int) -> Mapping[str, Any]:
        return self.items[index]
