"""The offroad MAVLink dialect (common.xml plus the emulator's ground-truth message).

`mavlink` is the generated module (protocol/dialect/offroad.py, made by `python -m protocol.generate`).
"""

from protocol.dialect import offroad as mavlink

__all__ = ["mavlink"]
