"""Shared helpers of the benchmarks: machine description, JSON output, training step times."""

from __future__ import annotations

import csv
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

from trainer.cores import usable_cores


def machine() -> dict:
    """What the numbers were measured on: CPU, vector ISA, caches, usable cores, software."""
    info: dict = {"cpu": platform.processor() or ""}
    try:
        fields = {}
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if not line.strip():
                break  # the first processor is enough
            k, _, v = line.partition(":")
            fields[k.strip()] = v.strip()
        flags = set(fields.get("flags", "").split())
        info = {"cpu": fields.get("model name", info["cpu"]),
                "family_model_stepping": [fields.get(k) for k in ("cpu family", "model", "stepping")],
                "vector_isa": sorted(flags & {"avx2", "fma", "avx512f", "avx512_bf16", "avx512_vnni", "amx_tile"}),
                "hypervisor": "hypervisor" in flags}
    except OSError:
        pass
    for idx in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        try:
            level, kind = (idx / "level").read_text().strip(), (idx / "type").read_text().strip()
            if kind != "Instruction":
                info[f"l{level}_cache"] = (idx / "size").read_text().strip()
        except OSError:
            pass
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        rev = ""
    return {
        **info,
        "logical_cpus": os.cpu_count(),
        "cores_available": usable_cores(),
        "process_nice": os.nice(0),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "git_revision": rev,
    }


def median(xs) -> float:
    return float(statistics.median(xs))


def write(result: dict, path: str | None) -> None:
    text = json.dumps(result, indent=2)
    print(text)
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(text + "\n")


def pin_to_one_core(core: int | None = None) -> int | None:
    """Restrict this process to one CPU; returns the core, or None where it cannot."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    cores = sorted(os.sched_getaffinity(0))
    core = cores[0] if core is None else core
    os.sched_setaffinity(0, {core})
    return core


def step_times(run_dir: Path, skip: int) -> tuple[list[float], list[float]]:
    """Per optimiser step, the seconds waiting for data and computing, from a training's
    metrics.csv (trainer/train.py), past its first `skip` steps (start-up)."""
    with open(Path(run_dir) / "metrics.csv") as f:
        rows = list(csv.DictReader(f))[skip:]
    return [float(r["data_wait_s"]) for r in rows], [float(r["compute_s"]) for r in rows]
