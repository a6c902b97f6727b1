"""Argument types for the command lines of every part: a count, a duration or a speed that makes
no sense is refused by argparse with the flag's name (exit 2) before any work starts."""

from __future__ import annotations

import argparse
import math


def _number(text: str, kind: type):
    try:
        v = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite, not {text!r}")
    return v


def positive_float(text: str) -> float:
    v = _number(text, float)
    if v <= 0:
        raise argparse.ArgumentTypeError(f"must be more than 0, not {text!r}")
    return v


def non_negative_float(text: str) -> float:
    v = _number(text, float)
    if v < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, not {text!r}")
    return v


def positive_int(text: str) -> int:
    v = _number(text, int)
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be 1 or more, not {text!r}")
    return v


def non_negative_int(text: str) -> int:
    v = _number(text, int)
    if v < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, not {text!r}")
    return v


def fraction(text: str) -> float:
    """In (0, 1]: a share of something that must not be none of it (a throttle)."""
    v = _number(text, float)
    if not 0 < v <= 1:
        raise argparse.ArgumentTypeError(f"must be in (0, 1], not {text!r}")
    return v


def check_output_file(path: str, flag: str) -> None:
    """Raise ValueError, saying why, unless a file can be written at `path` (its folder is made):
    checked before the work whose result it will hold, not after."""
    import os
    from pathlib import Path

    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{flag} {path}: is a folder, not a file")
    existing = next(a for a in (p.parent, *p.parent.parents) if a.exists() or a == Path(a.anchor or "."))
    if existing.exists() and not existing.is_dir():
        raise ValueError(f"{flag} {path}: {existing} is a file, so the folder cannot be made")
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"{flag} {path}: cannot make its folder ({e.strerror or e})") from None
    if not os.access(p.parent, os.W_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise ValueError(f"{flag} {path}: not writable")
