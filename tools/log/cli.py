"""`offroad log`: what a drive log or an emulator tlog holds.

    offroad log estimator RUN.tlog [--window START:END ...] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import sys


def _window(text: str) -> tuple[float, float]:
    try:
        a, b = (float(v) for v in text.split(":"))
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"a window is START:END in seconds, not {text!r}") from e
    return a, b


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="offroad log", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    est = sub.add_parser("estimator", help="estimator accuracy against the emulator's ground truth")
    est.add_argument("tlog")
    est.add_argument("--window", type=_window, action="append", default=[], metavar="START:END",
                     help="also report the errors inside this window of boot time, in seconds (repeatable)")
    est.add_argument("--json", metavar="FILE", help="write the report here too")
    args = ap.parse_args(argv)
    if args.command == "estimator":
        from tools.log.estimator import analyse

        try:
            report = analyse(args.tlog, args.window)
        except (OSError, ValueError) as e:
            print(f"offroad log: {e}", file=sys.stderr)
            return 2
        text = json.dumps(report, indent=2)
        print(text)
        if args.json:
            with open(args.json, "w") as f:
                f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
