"""What a tool that scores a reproduce run's models (tools/turn_accuracy, tools/obstacle_anticipation)
checks before minutes of scoring."""

from __future__ import annotations

from pathlib import Path

from protocol.argtypes import check_output_file


def run_problem(out: Path, outputs: dict[str, str | None]) -> str | None:
    """Why the models of the reproduce folder `out` cannot be scored into `outputs` ({flag: path
    or None}), or None: not a reproduce folder, no torch, an output that cannot be written."""
    if not (out / "data").is_dir() or not (out / "runs").is_dir():
        return f"{out} is not a reproduce folder (no data/ and runs/)"
    try:
        import torch  # noqa: F401
    except ImportError:
        return "needs torch (pip install -e '.[train]')"
    try:
        for flag, path in outputs.items():
            if path:
                check_output_file(path, flag)
    except ValueError as e:
        return str(e)
    return None
