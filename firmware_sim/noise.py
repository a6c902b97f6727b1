"""Fast scalar random draws for per-tick sensor models.

Drawing one normal at a time from numpy costs about a microsecond; the sensor models need
several per tick, so each stream pre-draws blocks and hands them out one by one. Every sensor
has its own stream spawned from the run's seed: enabling a sensor never changes another's noise.
"""

from __future__ import annotations

import numpy as np

_BLOCK = 4096


class NormalStream:
    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self._buf = rng.standard_normal(_BLOCK).tolist()
        self._i = 0

    def __call__(self) -> float:
        i = self._i
        if i >= _BLOCK:
            self._buf = self.rng.standard_normal(_BLOCK).tolist()
            i = 0
        self._i = i + 1
        return self._buf[i]


class UniformStream:
    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self._buf = rng.random(_BLOCK).tolist()
        self._i = 0

    def __call__(self) -> float:
        i = self._i
        if i >= _BLOCK:
            self._buf = self.rng.random(_BLOCK).tolist()
            i = 0
        self._i = i + 1
        return self._buf[i]


def spawn(seed: int, name: str) -> np.random.Generator:
    """An independent generator for one named consumer of the run's seed."""
    key = [int(b) for b in name.encode()]
    return np.random.default_rng(np.random.SeedSequence([int(seed) & 0xFFFFFFFF, *key]))
