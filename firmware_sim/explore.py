"""The exploration driver: the paper's off-policy scheme, acting as the hand-held remote.

A hold interval is drawn from a Gaussian, a steering action uniformly from [-1, 1] is held
over it with small Gaussian noise added at every control step, and this repeats. Throttle is
constant (full cruise). It drives through the remote's radio channels, so the board treats it
exactly as a person with the remote.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from protocol import ids


@dataclass(frozen=True)
class ExploreParams:
    hold_mean_s: float = 2.0
    hold_std_s: float = 1.0
    hold_min_s: float = 0.3
    noise_std: float = 0.1
    step_s: float = 1.0 / 6.0
    throttle: float = 1.0  # fraction of cruise speed


class ExploreDriver:
    def __init__(self, rng: np.random.Generator, params: ExploreParams | None = None):
        self.rng = rng
        self.p = params or ExploreParams()
        self._hold_until_s = -1.0
        self._held = 0.0
        self._next_step_s = 0.0
        self.action = 0.0

    def update(self, t_s: float) -> float:
        """Steering action in [-1, 1] for time t_s (changes only at control-step boundaries)."""
        if t_s + 1e-9 < self._next_step_s:
            return self.action
        p = self.p
        self._next_step_s += p.step_s
        if t_s >= self._hold_until_s:
            self._held = float(self.rng.uniform(-1.0, 1.0))
            self._hold_until_s = t_s + max(p.hold_min_s, float(self.rng.normal(p.hold_mean_s, p.hold_std_s)))
        self.action = float(np.clip(self._held + self.rng.normal(0.0, p.noise_std), -1.0, 1.0))
        return self.action

    def channels(self, t_s: float) -> list[int]:
        a = self.update(t_s)
        ch = [ids.RC_NEUTRAL_US] * 8
        ch[ids.RC_STEERING - 1] = int(round(ids.RC_NEUTRAL_US + 500 * a))
        ch[ids.RC_THROTTLE - 1] = int(round(ids.RC_NEUTRAL_US + 500 * self.p.throttle))
        ch[ids.RC_MODE - 1] = ids.RC_MIN_US
        ch[ids.RC_ARM - 1] = ids.RC_MAX_US
        return ch


def neutral_channels() -> list[int]:
    """A remote lying on the table: sticks centred, mode switch in MANUAL, arm switch off."""
    ch = [ids.RC_NEUTRAL_US] * 8
    ch[ids.RC_MODE - 1] = ids.RC_MIN_US
    ch[ids.RC_ARM - 1] = ids.RC_MIN_US
    return ch
