"""The CPU cores this process may use: what collection, training and evaluation share out."""

from __future__ import annotations

import os


def usable_cores() -> int:
    """The cores the scheduler lets this process run on (a container's or taskset's share, not
    the machine's count); where the platform cannot say (macOS), the machine's logical CPUs."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1
