"""Batched K-shooting planning over the terrain model."""

from onboard.plan.config import CemConfig, HeldConfig, MppiConfig, PlannerConfig
from onboard.plan.planner import Planner, PlanResult, objective

__all__ = ["CemConfig", "HeldConfig", "MppiConfig", "PlannerConfig", "Planner", "PlanResult", "objective"]
