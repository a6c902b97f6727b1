"""Regenerate the Python dialect module from protocol/dialect/offroad.xml.

    python -m protocol.generate          # rewrite protocol/dialect/offroad.py
    python -m protocol.generate --check  # exit 1 if the committed module is out of date

The module is committed so that an install needs no generator; a test runs --check.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
from pathlib import Path

DIALECT_DIR = Path(__file__).resolve().parent / "dialect"
XML_NAME = "offroad.xml"
MODULE_PATH = DIALECT_DIR / "offroad.py"


def generate_source() -> str:
    """Run pymavlink's mavgen on the dialect XML and return the generated Python source."""
    from pymavlink.generator import mavgen

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "offroad.py"
        opts = mavgen.Opts(str(out), wire_protocol="2.0", language="Python3", validate=True)
        cwd = os.getcwd()
        # Relative paths keep machine-specific directories out of the generated header.
        os.chdir(DIALECT_DIR)
        try:
            with contextlib.redirect_stdout(io.StringIO()) as log:
                ok = mavgen.mavgen(opts, [XML_NAME])
        finally:
            os.chdir(cwd)
        if not ok:
            raise RuntimeError(f"mavgen failed on {XML_NAME}:\n{log.getvalue()}")
        return out.read_text()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="only compare with the committed module")
    args = parser.parse_args(argv)
    source = generate_source()
    if args.check:
        if not MODULE_PATH.exists() or MODULE_PATH.read_text() != source:
            print(f"{MODULE_PATH} is out of date: run python -m protocol.generate", file=sys.stderr)
            return 1
        print(f"{MODULE_PATH} is up to date")
        return 0
    MODULE_PATH.write_text(source)
    print(f"wrote {MODULE_PATH}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
