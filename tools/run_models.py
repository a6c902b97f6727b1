"""What a tool that scores a reproduce run's models (tools/turn_accuracy, tools/obstacle_anticipation,
tools/path_regret) checks before minutes of scoring, how it says a failure, and how it writes its
result."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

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


def score_run(prog: str, out: Path, outputs: dict[str, str | None], score: Callable[[], Any]) -> Any | None:
    """score() once run_problem finds nothing in the way; None, the reason said on stderr as
    `prog: ...`, where something is (also a run without checkpoints or labelled drives)."""
    problem = run_problem(out, outputs)
    if problem:
        print(f"{prog}: {problem}", file=sys.stderr)
        return None
    try:
        return score()
    except (FileNotFoundError, OSError, ValueError) as e:  # no checkpoints, no labelled drives
        print(f"{prog}: {e}", file=sys.stderr)
        return None


def write_outputs(result: dict, json_path: str | None, png_path: str | None, plot: Callable[[dict, Path], None]) -> None:
    """The result as JSON at json_path and plotted at png_path, each where given."""
    if json_path:
        Path(json_path).write_text(json.dumps(result, indent=1) + "\n")
    if png_path:
        plot(result, Path(png_path))
