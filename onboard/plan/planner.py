"""Batched K-shooting MPC over the terrain model (the paper's planning step, SPEC "Planner").

Per control step: draw K steering sequences [K, H], score all of them in ONE model call,
score = -sum_i sum_c c * p(y_{t+i} = c) (0 is the smoothest class, so higher is smoother; the
costs c per class can be set, PlannerConfig.class_costs, and the horizon's clear end given a
value, PlannerConfig.tail_steps),
apply the first action of the best. CEM and MPPI, when configured, repeat the call a few
times with the sampling distribution refitted to the scores.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from onboard.plan import samplers
from onboard.plan.config import PlannerConfig


class Scorer(Protocol):
    """What the planner needs of a model: onboard.infer.ModelSession is one."""

    @property
    def horizon(self) -> int: ...

    @property
    def class_names(self) -> tuple[str, ...]: ...

    def run(self, ground: np.ndarray | None, aerial: np.ndarray | None, actions: np.ndarray) -> np.ndarray: ...


def objective(probs: np.ndarray, costs: np.ndarray | None = None, tail_steps: float = 0.0) -> np.ndarray:
    """probs [K, H, C] -> score [K] = -sum_i sum_c cost(c) * p(y_{t+i} = c), cost(c) = c unless
    `costs` [C] says otherwise; with `tail_steps` > 0, minus tail_steps * (cost(last class) -
    cost(first)) * p(y_{t+H} = last class): the horizon's clear end worth that many more steps
    on the smoothest class (PlannerConfig.tail_steps)."""
    k, h, c = probs.shape
    w = np.arange(c, dtype=probs.dtype) if costs is None else np.asarray(costs, dtype=probs.dtype)
    expected = probs.reshape(k * h, c) @ w  # expected cost per step
    score = -expected.reshape(k, h).sum(axis=1)
    if tail_steps:
        score -= np.float32(tail_steps * (w[-1] - w[0])) * probs[:, -1, -1]
    return score


@dataclass
class PlanResult:
    action: float  # the first action of the best sequence: what is sent
    sequence: np.ndarray  # [H] the best sequence
    score: float
    score_stats: dict[str, float]  # over the last call's K sequences
    top: list[tuple[float, list[float]]]  # the best few (score, sequence), best first
    calls: int
    k: int
    timings_ms: dict[str, float]
    iteration_scores: list[dict[str, float]] = field(default_factory=list)  # per call: best, mean, elite mean
    # distinct first actions of the best sequences, best first (PlannerConfig.alternatives)
    alternatives: list[float] = field(default_factory=list)
    # [H] the best sequence's predicted probability of the last class (the obstacle) at each step
    obstacle_p: np.ndarray | None = None

    def to_log(self) -> dict:
        return {"action": self.action, "score": self.score, "sequence": [round(float(v), 4) for v in self.sequence],
                "score_stats": self.score_stats, "top": self.top, "calls": self.calls, "k": self.k,
                "timings_ms": self.timings_ms, "iterations": self.iteration_scores,
                "obstacle_p": None if self.obstacle_p is None else [round(float(v), 4) for v in self.obstacle_p]}


class Planner:
    def __init__(self, scorer: Scorer, config: PlannerConfig = PlannerConfig()):
        self.scorer = scorer
        self.config = config
        self.horizon = int(scorer.horizon)
        self.costs = None
        if config.class_costs is not None:
            names = tuple(scorer.class_names)
            if len(config.class_costs) != len(names):
                raise ValueError(f"{len(config.class_costs)} class costs for the model's {len(names)} classes {names}")
            self.costs = np.asarray(config.class_costs, dtype=np.float32)
        self.rng = np.random.default_rng(config.seed)
        self._previous: np.ndarray | None = None

    def reset(self, seed: int | None = None) -> None:
        """Forget the previous plan and restart the random stream (same seed = same plans)."""
        self.rng = np.random.default_rng(self.config.seed if seed is None else seed)
        self._previous = None

    # ---------------------------------------------------------------- one control step

    def plan(self, ground: np.ndarray | None, aerial: np.ndarray | None) -> PlanResult:
        cfg = self.config
        t0 = time.perf_counter()
        timings = {"sample_ms": 0.0, "infer_ms": 0.0, "score_ms": 0.0}
        shifted = self._shifted_previous() if cfg.warm_start else None
        if cfg.sampler in ("uniform", "held"):
            best, stats_src, iters, calls = self._shoot(ground, aerial, shifted, timings)
        else:
            best, stats_src, iters, calls = self._refine(ground, aerial, shifted, timings)
        scores, actions = stats_src
        best_score, best_seq, best_obstacle_p = best
        self._previous = best_seq.copy()
        t_stats = time.perf_counter()
        ranked = self._ranked(scores, max(cfg.top_n, cfg.alternatives))
        result = PlanResult(
            action=float(best_seq[0]), sequence=best_seq, score=float(best_score),
            score_stats=self._stats(scores), top=self._top(scores, actions, ranked[:cfg.top_n]), calls=calls, k=cfg.k,
            timings_ms=timings, iteration_scores=iters, alternatives=self._alternatives(actions, ranked[:cfg.alternatives]),
            obstacle_p=best_obstacle_p,
        )
        timings["stats_ms"] = (time.perf_counter() - t_stats) * 1e3
        timings["total_ms"] = (time.perf_counter() - t0) * 1e3
        return result

    def _evaluate(self, ground, aerial, actions: np.ndarray, timings: dict) -> tuple[np.ndarray, np.ndarray]:
        t0 = time.perf_counter()
        probs = self.scorer.run(ground, aerial, actions)
        t1 = time.perf_counter()
        scores = objective(probs, self.costs, self.config.tail_steps)
        t2 = time.perf_counter()
        timings["infer_ms"] += (t1 - t0) * 1e3
        timings["score_ms"] += (t2 - t1) * 1e3
        return scores, probs

    def _shoot(self, ground, aerial, shifted, timings):
        cfg = self.config
        t0 = time.perf_counter()
        if cfg.sampler == "uniform":
            actions = samplers.uniform(self.rng, cfg.k, self.horizon)
        else:
            actions = samplers.held(self.rng, cfg.k, self.horizon, cfg.held.min_steps, cfg.held.max_steps)
        if shifted is not None:
            actions[0] = shifted
        timings["sample_ms"] += (time.perf_counter() - t0) * 1e3
        scores, probs = self._evaluate(ground, aerial, actions, timings)
        i = int(np.argmax(scores))  # ties: the first, so a seed gives one answer
        iters = [{"best": float(scores[i]), "mean": float(scores.mean())}]
        return (scores[i], actions[i].copy(), probs[i, :, -1].copy()), (scores, actions), iters, 1

    def _refine(self, ground, aerial, shifted, timings):
        cfg = self.config
        h = self.horizon
        is_cem = cfg.sampler == "cem"
        opts = cfg.cem if is_cem else cfg.mppi
        mean = shifted.astype(np.float32) if shifted is not None else np.zeros(h, np.float32)
        std = np.full(h, opts.init_std, np.float32)
        best_score, best_seq, best_obstacle_p = -np.inf, mean.copy(), None
        iters = []
        scores = actions = None
        for _ in range(opts.iterations):
            t0 = time.perf_counter()
            actions = samplers.gaussian(self.rng, cfg.k, mean, std)
            actions[0] = np.clip(mean, -1, 1)  # the current mean is always a candidate
            timings["sample_ms"] += (time.perf_counter() - t0) * 1e3
            scores, probs = self._evaluate(ground, aerial, actions, timings)
            i = int(np.argmax(scores))
            if scores[i] > best_score:
                best_score, best_seq, best_obstacle_p = float(scores[i]), actions[i].copy(), probs[i, :, -1].copy()
            t0 = time.perf_counter()
            if is_cem:
                n_elite = max(2, int(round(cfg.cem.elite_fraction * cfg.k)))
                elite = actions[np.argpartition(-scores, min(n_elite, cfg.k) - 1)[:n_elite]]
                fit_mean, fit_std = elite.mean(axis=0), elite.std(axis=0)
                a = cfg.cem.momentum
                mean = a * mean + (1 - a) * fit_mean
                std = np.maximum(a * std + (1 - a) * fit_std, cfg.cem.min_std)
                elite_mean = float(np.sort(scores)[-n_elite:].mean())
            else:
                w = np.exp((scores - scores.max()) / cfg.mppi.temperature)
                w /= w.sum()
                mean = (w[:, None] * actions).sum(axis=0)
                std = np.full(h, cfg.mppi.noise_std, np.float32)
                elite_mean = float((w * scores).sum())
            mean = mean.astype(np.float32)
            timings["sample_ms"] += (time.perf_counter() - t0) * 1e3
            iters.append({"best": float(scores[i]), "mean": float(scores.mean()), "elite_mean": elite_mean})
        return (best_score, best_seq, best_obstacle_p), (scores, actions), iters, opts.iterations

    def _shifted_previous(self) -> np.ndarray | None:
        if self._previous is None:
            return None
        return np.concatenate([self._previous[1:], self._previous[-1:]]).astype(np.float32)

    @staticmethod
    def _stats(scores: np.ndarray) -> dict[str, float]:
        return {"min": float(scores.min()), "median": float(np.median(scores)), "mean": float(scores.mean()),
                "max": float(scores.max()), "std": float(scores.std())}

    @staticmethod
    def _ranked(scores: np.ndarray, n: int) -> np.ndarray:
        """Indices of the n best scores, best first, ties by index."""
        n = min(n, scores.size)
        if n == 0:
            return np.zeros(0, dtype=np.int64)
        idx = np.argpartition(-scores, n - 1)[:n]
        return idx[np.lexsort((idx, -scores[idx]))]

    @staticmethod
    def _alternatives(actions: np.ndarray, ranked: np.ndarray) -> list[float]:
        seen, out = set(), []
        for a in np.clip(actions[ranked, 0], -1.0, 1.0):
            key = round(float(a), 2)  # steering closer than 0.01 sweeps the same path
            if key not in seen:
                seen.add(key)
                out.append(float(a))
        return out

    @staticmethod
    def _top(scores: np.ndarray, actions: np.ndarray, ranked: np.ndarray) -> list[tuple[float, list[float]]]:
        return [(float(scores[i]), [round(float(v), 4) for v in actions[i]]) for i in ranked]
