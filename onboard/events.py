"""Typed status events of the on-board daemon: every failure it detects is one of these, sent
as STATUSTEXT and written to the drive log."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

# MAVLink severities (MAV_SEVERITY_*)
EMERGENCY, ALERT, CRITICAL, ERROR, WARNING, NOTICE, INFO = 0, 1, 2, 3, 4, 5, 6


class Kind(str, Enum):
    STARTED = "started"
    ENGAGED = "engaged"
    DISENGAGED = "disengaged"
    HANDED_BACK = "handed_back"  # a held pilot given the driving back by the remote's mode switch
    HOLD_NOT_KEPT = "hold_not_kept"  # the state file cannot be written: a restart would not know of the hold
    STALE_CAMERA = "stale_camera"  # no new frame in time
    CAMERA_INVALID = "camera_invalid"  # a frame of another size or type than the model takes
    FRAMES_DROPPED = "frames_dropped"
    STACK_GAP = "stack_gap"  # frames of the stack too far apart in time (a camera that stalled)
    STALE_POSE = "stale_pose"  # the estimator has no pose for the frame's time
    POSE_INVALID = "pose_invalid"  # not initialised, or too uncertain
    AERIAL_OFF_MAP = "aerial_off_map"
    MODEL_FAILURE = "model_failure"
    PLAN_LATE = "plan_late"  # the step missed its deadline
    OBSTACLE_STOP = "obstacle_stop"  # the Lidar sees an obstacle ahead
    LIDAR_STALE = "lidar_stale"  # the Lidar went silent, or sends only scans that cannot be one: the stop cannot see
    LIDAR_INVALID = "lidar_invalid"  # a scan whose geometry cannot be a Lidar's, dropped
    SPEED_MISMATCH = "speed_mismatch"  # the board's cruise speed drives steps of another length than the model's
    ESTIMATOR_DISAGREES = "estimator_disagrees"
    ESTIMATOR = "estimator"  # the filter's own notices (rejections, resets)
    GPS_LOST = "gps_lost"
    BOARD_FAILSAFE = "board_failsafe"
    BOARD_LOST = "board_lost"  # no telemetry from the board
    RECORDER_FAILURE = "recorder_failure"  # the drive log cannot be written (a full disk): braking
    RECOVERED = "recovered"


@dataclass(frozen=True)
class StatusEvent:
    time_us: int
    kind: Kind
    severity: int
    text: str
    data: dict = field(default_factory=dict)

    def as_record(self) -> dict:
        return {"event": self.kind.value, "severity": self.severity, "text": self.text, **self.data}
