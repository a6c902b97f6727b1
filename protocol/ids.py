"""System and component ids, custom modes and remote-control channel conventions.

These are the numbers the board and its peers must agree on (docs/mavlink.md explains them).
"""

from __future__ import annotations

from enum import IntEnum

from protocol.dialect import mavlink

# One vehicle is one MAVLink system; the board and the on-board computer share its id.
VEHICLE_SYSTEM_ID = 1
BOARD_COMPONENT_ID = mavlink.MAV_COMP_ID_AUTOPILOT1  # 1
ONBOARD_COMPONENT_ID = mavlink.MAV_COMP_ID_ONBOARD_COMPUTER  # 191
# Ground stations conventionally use system 255; the RTK base station is its own system.
GCS_SYSTEM_ID = 255
GCS_COMPONENT_ID = mavlink.MAV_COMP_ID_MISSIONPLANNER  # 190
BASE_STATION_SYSTEM_ID = 2
BASE_STATION_COMPONENT_ID = mavlink.MAV_COMP_ID_GPS  # 220


def from_board(msg) -> bool:
    """Whether a decoded message comes from this vehicle's board (not a ground station, a base
    station or another vehicle's autopilot on the same link)."""
    return msg.get_srcSystem() == VEHICLE_SYSTEM_ID and msg.get_srcComponent() == BOARD_COMPONENT_ID


def param_name(msg) -> str:
    """A PARAM_* message's parameter id as text (pymavlink gives str or bytes, NUL-padded)."""
    name = msg.param_id
    return (name.decode(errors="replace") if isinstance(name, bytes) else str(name)).rstrip("\x00")


class CustomMode(IntEnum):
    """Board modes, carried in HEARTBEAT.custom_mode (numbers follow ArduPilot Rover's)."""

    MANUAL = 0  # the hand-held remote drives
    HOLD = 4  # braked; entered by failsafe or command
    COMPANION = 15  # the on-board computer drives with MANUAL_CONTROL (Rover's GUIDED slot)


# RC channels (1-based, microseconds) of the hand-held remote, as in RC_CHANNELS.
RC_STEERING = 1  # 1000 full left, 1500 centre, 2000 full right
RC_THROTTLE = 3  # 1500 neutral, 2000 full cruise speed, below 1450 brake
RC_MODE = 5  # mode switch, reported only (engaging COMPANION is a MAVLink command)
RC_ARM = 6  # arm switch: moving it above 1700 arms, below 1300 disarms
RC_NEUTRAL_US = 1500
RC_MIN_US = 1000
RC_MAX_US = 2000

# MANUAL_CONTROL scaling (SPEC): y = steering in -1000..1000 (+ right), z = throttle in 0..1000.
MANUAL_CONTROL_STEER_SCALE = 1000
MANUAL_CONTROL_THROTTLE_SCALE = 1000
