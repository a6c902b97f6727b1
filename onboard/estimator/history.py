"""Timestamped pose history: the estimator appends, consumers (the aerial patch cutter, the
recorder) look up the pose at a frame's timestamp by interpolation."""

from __future__ import annotations

import bisect
import math
from collections import deque
from dataclasses import dataclass


@dataclass(frozen=True)
class Pose:
    time_us: int  # board boot clock
    north_m: float
    east_m: float
    yaw_rad: float  # from north, clockwise positive
    speed_mps: float = 0.0
    pos_sigma_m: float = 0.0  # 1-sigma horizontal position uncertainty
    yaw_sigma_rad: float = 0.0


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class PoseHistory:
    """The last `span_s` seconds of poses, in time order."""

    def __init__(self, span_s: float = 5.0, max_gap_s: float = 0.25):
        self.span_us = int(span_s * 1e6)
        self.max_gap_us = int(max_gap_s * 1e6)  # a lookup between poses further apart fails
        self._poses: deque[Pose] = deque()
        self._times: deque[int] = deque()

    def __len__(self) -> int:
        return len(self._poses)

    def clear(self) -> None:
        self._poses.clear()
        self._times.clear()

    def append(self, pose: Pose) -> None:
        if self._times and pose.time_us <= self._times[-1]:
            if pose.time_us == self._times[-1]:
                self._poses[-1] = pose
                return
            raise ValueError(f"pose at {pose.time_us} us is older than the newest ({self._times[-1]} us)")
        self._poses.append(pose)
        self._times.append(pose.time_us)
        while self._times and self._times[0] < pose.time_us - self.span_us:
            self._times.popleft()
            self._poses.popleft()

    def latest(self) -> Pose | None:
        return self._poses[-1] if self._poses else None

    def at(self, time_us: int, max_extrapolate_s: float = 0.1) -> Pose | None:
        """The pose at `time_us`, interpolated; extrapolated a little past the newest pose;
        None when the history does not cover that instant (too old, or a gap)."""
        if not self._poses:
            return None
        times = self._times
        if time_us >= times[-1]:
            last = self._poses[-1]
            dt = (time_us - last.time_us) * 1e-6
            if dt > max_extrapolate_s:
                return None
            c, s = math.cos(last.yaw_rad), math.sin(last.yaw_rad)
            return Pose(time_us, last.north_m + last.speed_mps * c * dt, last.east_m + last.speed_mps * s * dt,
                        last.yaw_rad, last.speed_mps, last.pos_sigma_m, last.yaw_sigma_rad)
        if time_us < times[0]:
            return None
        i = bisect.bisect_right(times, time_us)
        a, b = self._poses[i - 1], self._poses[i]
        if b.time_us - a.time_us > self.max_gap_us:
            return None
        f = (time_us - a.time_us) / (b.time_us - a.time_us)
        return Pose(
            time_us,
            a.north_m + f * (b.north_m - a.north_m),
            a.east_m + f * (b.east_m - a.east_m),
            _wrap(a.yaw_rad + f * _wrap(b.yaw_rad - a.yaw_rad)),
            a.speed_mps + f * (b.speed_mps - a.speed_mps),
            max(a.pos_sigma_m, b.pos_sigma_m),
            max(a.yaw_sigma_rad, b.yaw_sigma_rad),
        )
