"""Board parameters, readable and settable over MAVLink's parameter protocol (PARAM_*)."""

from __future__ import annotations

from dataclasses import dataclass, fields


@dataclass
class BoardParams:
    cmd_timeout_s: float = 0.5  # MANUAL_CONTROL older than this in COMPANION -> failsafe
    hb_timeout_s: float = 1.5  # companion HEARTBEAT older than this -> failsafe (SPEC: >= 1 Hz)
    rc_timeout_s: float = 0.5  # remote silent this long in MANUAL -> brake
    rc_override_timeout_s: float = 1.0  # RC_CHANNELS_OVERRIDE holds this long
    override_deadband_us: float = 150.0  # remote stick beyond this takes over from the companion
    proximity_stop_m: float = 1.0  # brake for an obstacle this close along the path; 0 (or less): no stop
    proximity_margin_m: float = 0.15  # corridor half-width beyond the vehicle's own
    obstacle_timeout_s: float = 0.5  # OBSTACLE_DISTANCE older than this is ignored
    cruise_speed_mps: float = 2.0  # speed at full throttle (at most the vehicle's top speed)
    mag_declination_deg: float = 0.0  # local declination, for the compass heading (set from the world)


# MAVLink parameter ids (at most 16 characters) of the fields above.
PARAM_IDS = {
    "cmd_timeout_s": "FS_CMD_TIMEOUT",
    "hb_timeout_s": "FS_HB_TIMEOUT",
    "rc_timeout_s": "FS_RC_TIMEOUT",
    "rc_override_timeout_s": "RC_OVR_TIMEOUT",
    "override_deadband_us": "RC_OVR_DEADBAND",
    "proximity_stop_m": "PRX_STOP_DIST",
    "proximity_margin_m": "PRX_MARGIN",
    "obstacle_timeout_s": "PRX_TIMEOUT",
    "cruise_speed_mps": "CRUISE_SPEED",
    "mag_declination_deg": "MAG_DEC",
}
assert set(PARAM_IDS) == {f.name for f in fields(BoardParams)}
FIELD_BY_ID = {v: k for k, v in PARAM_IDS.items()}

# What PARAM_SET may set (inclusive): outside it a value is refused and the parameter keeps
# its value, as the answering PARAM_VALUE says (a failsafe timeout of hours, or a deadband wider
# than a stick's travel, would switch off what the board is there for). CRUISE_SPEED is held
# at the nearest the vehicle can drive instead (the board's motor decides its top).
PARAM_RANGES = {
    "cmd_timeout_s": (0.05, 10.0),
    "hb_timeout_s": (0.1, 10.0),
    "rc_timeout_s": (0.05, 10.0),
    "rc_override_timeout_s": (0.1, 10.0),
    "override_deadband_us": (20.0, 400.0),
    "proximity_stop_m": (-1.0, 5.0),  # 0 or less: no stop
    "proximity_margin_m": (0.0, 1.0),
    "obstacle_timeout_s": (0.05, 5.0),
    "mag_declination_deg": (-180.0, 180.0),
}
assert set(PARAM_RANGES) == set(PARAM_IDS) - {"cruise_speed_mps"}
