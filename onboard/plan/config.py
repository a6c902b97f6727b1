"""Configuration of the K-shooting planner."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

SAMPLERS = ("uniform", "held", "cem", "mppi")


@dataclass(frozen=True)
class HeldConfig:
    """Piecewise-constant sequences: each segment holds one uniform action for min..max steps
    (the exploration policy's shape; smoother than per-step noise for the same K)."""

    min_steps: int = 2
    max_steps: int = 6

    def __post_init__(self) -> None:
        if not 1 <= self.min_steps <= self.max_steps:
            raise ValueError(f"need 1 <= min_steps <= max_steps, got {self.min_steps}, {self.max_steps}")


@dataclass(frozen=True)
class CemConfig:
    """Cross-entropy refinement: a Gaussian per step, refitted to the elite sequences."""

    iterations: int = 3  # session calls per plan (K sequences each)
    elite_fraction: float = 0.02
    init_std: float = 0.6
    min_std: float = 0.05  # keeps the search alive when the elites agree
    momentum: float = 0.0  # 0: the new Gaussian is the elites' fit; a: a*old + (1-a)*fit

    def __post_init__(self) -> None:
        if self.iterations < 1 or not 0.0 < self.elite_fraction <= 1.0 or self.init_std <= 0 or self.min_std < 0:
            raise ValueError("cem: iterations >= 1, 0 < elite_fraction <= 1, init_std > 0, min_std >= 0")
        if not 0.0 <= self.momentum < 1.0:
            raise ValueError("cem: momentum must be in [0, 1)")


@dataclass(frozen=True)
class MppiConfig:
    """MPPI refinement: the mean moves to the score-weighted average, weights exp(score / temperature)."""

    iterations: int = 3
    temperature: float = 0.5  # in score units (expected class-sum over the horizon)
    noise_std: float = 0.5
    init_std: float = 0.6

    def __post_init__(self) -> None:
        if self.iterations < 1 or self.temperature <= 0 or self.noise_std <= 0 or self.init_std <= 0:
            raise ValueError("mppi: iterations >= 1, temperature, noise_std and init_std > 0")


@dataclass(frozen=True)
class PlannerConfig:
    k: int = 4096  # sequences scored per session call
    sampler: str = "uniform"  # uniform (the paper's) | held | cem | mppi
    held: HeldConfig = field(default_factory=HeldConfig)
    cem: CemConfig = field(default_factory=CemConfig)
    mppi: MppiConfig = field(default_factory=MppiConfig)
    # Put the previous plan, shifted one step, among the candidates (and centre CEM/MPPI on it):
    # the plan can then only get worse by the model's own judgement. Off for the paper's planner.
    warm_start: bool = False
    top_n: int = 5  # best sequences kept in the result for the log
    # First actions of the best this many sequences, best first: what the pilot steers instead
    # when the Lidar finds the best one's path blocked (before it brakes).
    alternatives: int = 64
    seed: int = 0
    # The cost of each class in the objective, in class order. None: the class index itself
    # (0, 1, ..., C-1), the paper's and the SPEC's objective; e.g. (0, 1, 2, 9) makes a predicted
    # obstacle three times as costly as there.
    class_costs: tuple[float, ...] | None = None
    # What getting through the horizon without an obstacle is worth, in steps of the smoothest
    # class's reward: the score loses tail_steps * (cost(obstacle) - cost(smoothest)) * p of the
    # obstacle at the last step. A collision ends an episode, and the SPEC's objective, a sum over
    # the horizon only, weighs one no more than a step on it. 0: the SPEC's objective.
    tail_steps: float = 0.0

    def __post_init__(self) -> None:
        if self.sampler not in SAMPLERS:
            raise ValueError(f"sampler must be one of {SAMPLERS}, not {self.sampler!r}")
        if self.k < 1 or self.top_n < 0 or self.alternatives < 0:
            raise ValueError("k must be >= 1, top_n and alternatives >= 0")
        if self.class_costs is not None and not all(math.isfinite(c) and c >= 0 for c in self.class_costs):
            raise ValueError(f"class costs must be finite and >= 0, not {self.class_costs}")
        if not (math.isfinite(self.tail_steps) and self.tail_steps >= 0):
            raise ValueError(f"tail_steps must be finite and >= 0, not {self.tail_steps}")
        if self.tail_steps and self.class_costs is not None and self.class_costs[-1] < self.class_costs[0]:
            raise ValueError("tail_steps needs the obstacle (the last class) to cost no less than the smoothest (the first)")


def parse_class_costs(text: str | None) -> tuple[float, ...] | None:
    """"0,1,2,9" -> (0.0, 1.0, 2.0, 9.0); empty or None -> None (the SPEC's costs)."""
    if not text:
        return None
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"--class-costs must be numbers separated by commas, not {text!r}") from None
