"""The `offroad` command: one entry point, one subcommand per job.

Subcommands are imported only when run, so the on-board install (no torch) can run
`offroad onboard` and `offroad sim` without the training stack.
"""

from __future__ import annotations

import importlib
import sys

# subcommand -> (module with main(argv), one-line help)
COMMANDS = {
    "sim": ("firmware_sim.cli", "run the emulated vehicle (board firmware, sensors, world)"),
    "onboard": ("onboard.cli", "the on-board computer's daemon (estimator, model, planner, recorder)"),
    "demo": ("tools.demo", "the main job: the emulated vehicle, end to end"),
    "collect": ("trainer.collect", "record exploration drives from the emulated vehicle (off-policy data)"),
    "label": ("trainer.label", "self-supervised terrain labels from the IMU and Lidar of drive logs"),
    "align": ("tools.align", "georeference an aerial mosaic from surveyed landmarks (writes the aerial map)"),
    "train": ("trainer.train", "train the terrain model on a window dataset (DDP with torchrun)"),
    "export": ("trainer.export", "export a training run's model to ONNX (the model contract)"),
    "eval": ("trainer.evaluate", "on-policy episodes in the paper's units (Table I)"),
    "reproduce": ("trainer.reproduce", "the paper's simulation experiment end to end, with a report"),
    "log": ("tools.log.cli", "inspect a drive log or an emulator tlog"),
}


def usage() -> str:
    width = max(len(c) for c in COMMANDS)
    lines = ["usage: offroad COMMAND [options]   (offroad COMMAND --help for its options; offroad --version)", "", "commands:"]
    lines += [f"  {name:<{width}}  {help_}" for name, (_, help_) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(usage())
        return 0
    if argv[0] in ("-V", "--version"):  # what a bug report should quote
        from importlib.metadata import PackageNotFoundError, version

        from onboard.recorder.drivelog import software_versions

        v = software_versions()
        for extra in ("torch", "onnx", "scikit-learn", "matplotlib"):  # the train extra's, where installed (not imported)
            try:
                v[extra] = version(extra)
            except PackageNotFoundError:
                pass
        print(f"offroad {v.pop('offroad', 'unknown')} ({', '.join(f'{k} {x}' for k, x in v.items())})")
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"offroad: unknown command {name!r}\n\n{usage()}", file=sys.stderr)
        return 2
    module = importlib.import_module(COMMANDS[name][0])
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
