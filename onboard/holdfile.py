"""The pilot's hold, kept across daemon restarts.

After a failsafe or the remote taking over, the pilot brakes and takes COMPANION no more
(onboard/pilot.py, Engage.HELD). A daemon restarted then (systemd, a crash) finds the board in
MANUAL, as a power-up leaves it, and could not tell it was held: this file tells it. A daemon
that stops while driving puts the board in HOLD and is held too ("stopped"), so that one started
with --reengage-after-failsafe does not take that HOLD for a failsafe. It is written when the
pilot is held and when it engages again; the file is small JSON:

    {"held": true, "why": "override", "text": "board left COMPANION mode (...)", "at_unix_s": 1798000000.0}
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

from onboard.recorder.drivelog import write_json_atomic

WHYS = ("failsafe", "override", "stopped", "unknown")


class HoldFileError(ValueError):
    """A state file that cannot be read as one."""


@dataclass(frozen=True)
class Hold:
    why: str  # one of WHYS
    text: str
    at_unix_s: float


def load_hold(path: str | Path) -> Hold | None:
    """The hold the file keeps; None when there is no file or it says not held."""
    path = Path(path)
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text())
        if not data.get("held"):
            return None
        why = str(data["why"])
        if why not in WHYS:
            raise ValueError(f"why {why!r} is none of {', '.join(WHYS)}")
        return Hold(why, str(data.get("text", "")), float(data.get("at_unix_s", 0.0)))
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise HoldFileError(f"{path}: not a pilot state file ({type(e).__name__}: {e})") from e


def save_hold(path: str | Path, hold: Hold | None) -> None:
    """Write the hold (None: not held) so that a power cut leaves the old file or the new one."""
    path = Path(path)
    data = {"held": False} if hold is None else {"held": True, "why": hold.why, "text": hold.text, "at_unix_s": hold.at_unix_s}
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json_atomic(path, data, fsync=True)  # the contents and the rename on disk


def hold_now(why: str, text: str) -> Hold:
    return Hold(why, text, time.time())
