"""`offroad log`: what a drive log or an emulator tlog holds.

    offroad log summary DRIVE [--json FILE] [--classes N]
    offroad log plot DRIVE [--out DIR] [--map MAP_DIR] [--steps N]
    offroad log dump DRIVE [--types HEARTBEAT,GPS_RAW_INT] [--source board|onboard|SYS/COMP] [--json] [--limit N]
    offroad log dump DRIVE --records [--kinds camera,lidar,aerial,step] | --steps
    offroad log estimator RUN.tlog [--window START:END ...] [--json OUT]

A drive cut off mid-write (killed: no ended_unix_s in meta.json, torn last records) is read up
to its last whole record and said to be cut off.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from protocol.argtypes import check_output_file


def _window(text: str) -> tuple[float, float]:
    try:
        a, b = (float(v) for v in text.split(":"))
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"a window is START:END in seconds, not {text!r}") from e
    if not (0 <= a < b < float("inf")):
        raise argparse.ArgumentTypeError(f"a window's START must be 0 or more and before its END: {text!r}")
    return a, b


def _positive(text: str) -> int:
    try:
        v = int(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from e
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {v}")
    return v


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="offroad log", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sm = sub.add_parser("summary", help="what a drive holds: duration, distance, rates, drops, events, steps, labels, return")
    sm.add_argument("drive")
    sm.add_argument("--json", metavar="FILE", help="write the summary here as JSON too")
    sm.add_argument("--classes", type=_positive, metavar="N",
                    help="classes |C| for the episode return [the model's in meta.json, else labels.npz's, else 4]")
    pl = sub.add_parser("plot", help="PNG figures: trajectory over the aerial map, RMS vs speed, the planner's paths")
    pl.add_argument("drive")
    pl.add_argument("--out", metavar="DIR", help="folder for the PNG files [DRIVE/plots]")
    pl.add_argument("--map", metavar="MAP_DIR", help="the aligned aerial map [meta.json's aerial_map]")
    pl.add_argument("--steps", type=_positive, default=4, metavar="N", help="control steps whose plans are drawn [4]")
    dp = sub.add_parser("dump", help="messages (or records, or step records) one a line, as text or JSON lines")
    dp.add_argument("drive")
    what = dp.add_mutually_exclusive_group()
    what.add_argument("--records", action="store_true", help="list the record store's records instead of messages")
    what.add_argument("--steps", action="store_true", help="print the control-step records instead of messages")
    dp.add_argument("--types", metavar="T1,T2", help="only these message types")
    dp.add_argument("--source", metavar="WHO", help="only messages from board (1/1), onboard (1/191) or SYS/COMP")
    dp.add_argument("--kinds", metavar="K1,K2", help="with --records: only these kinds (camera, lidar, aerial, step)")
    dp.add_argument("--json", action="store_true", help="JSON lines (mavlogdump's {meta, data} for messages)")
    dp.add_argument("--limit", type=_positive, metavar="N", help="stop after N lines")
    est = sub.add_parser("estimator", help="estimator accuracy against the emulator's ground truth")
    est.add_argument("tlog")
    est.add_argument("--window", type=_window, action="append", default=[], metavar="START:END",
                     help="also report the errors inside this window of boot time, in seconds (repeatable)")
    est.add_argument("--json", metavar="FILE", help="write the report here too")
    return ap


def _err(text: str) -> int:
    print(f"offroad log: {text}", file=sys.stderr)
    return 2


def _summary(args) -> int:
    from tools.log.summary import main_summary

    return main_summary(args.drive, args.json, args.classes)


def _plot(args) -> int:
    from tools.log.plots import plot_all
    from tools.log.summary import cut_off_reasons, read_drive

    if args.map:
        from onboard.aerial import load_map

        load_map(args.map)  # a map asked for must be usable (AerialMapError says why)
    data = read_drive(args.drive)
    try:
        out = Path(args.out) if args.out else data.folder / "plots"
        result = plot_all(data, out, args.map, args.steps)
        why = cut_off_reasons(data)
    finally:
        data.close()
    if why:
        print(f"offroad log: {args.drive} was cut off ({'; '.join(why)}): plotted up to its last whole record")
    for info in result["written"].values():
        note = f"  ({info['note']})" if info.get("note") else ""
        print(f"wrote {info['file']}{note}")
    for name, reason in result["skipped"].items():
        print(f"skipped {name}: {reason}")
    return 0 if result["written"] else 1


def _dump(args) -> int:
    from tools.log.dump import dump

    if args.kinds and not args.records:
        return _err("--kinds goes with --records")
    if (args.types or args.source) and (args.records or args.steps):
        return _err("--types and --source filter messages; they do not go with --records or --steps")
    source = args.source
    if source is not None and source not in ("board", "onboard") and "/" not in source:
        return _err(f"--source is board, onboard or SYS/COMP, not {source!r}")

    def out(line: str) -> None:
        sys.stdout.write(line + "\n")

    try:
        info = dump(args.drive, out, types=args.types, source=source, records=args.records, kinds=args.kinds,
                    steps=args.steps, as_json=args.json, limit=args.limit)
        sys.stdout.flush()
    except BrokenPipeError:
        # The reader (head, less) went away: not an error. Keep the interpreter's exit flush quiet.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    if info["cut_off"]:
        print(f"offroad log: {args.drive} was cut off ({'; '.join(info['cut_off'])}): dumped up to its last whole record",
              file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "estimator":
        from tools.log.estimator import analyse

        try:
            if args.json:
                check_output_file(args.json, "--json")
            report = analyse(args.tlog, args.window)
        except (OSError, ValueError) as e:
            return _err(str(e))
        text = json.dumps(report, indent=2)
        print(text)
        if args.json:
            try:
                with open(args.json, "w") as f:
                    f.write(text + "\n")
            except OSError as e:
                return _err(f"cannot write {args.json}: {e.strerror or e}")
        return 0
    run = {"summary": _summary, "plot": _plot, "dump": _dump}[args.command]
    try:
        return run(args)
    except (OSError, ValueError) as e:  # DriveLogError, StoreError, AerialMapError, DumpError are ValueErrors
        return _err(str(e))


if __name__ == "__main__":
    sys.exit(main())
