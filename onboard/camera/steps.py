"""One frame a control step from a camera that runs faster (a Jetson's CSI camera at 30 Hz).

The model takes M frames one control step apart (SPEC: model contract), and the pilot plans once
a step. A realtime daemon that planned every frame of a 30 Hz camera would step at the camera's
rate and stack frames 33 ms apart, a motion the model never saw. So the daemon plans a frame
only once a control period has passed on the frames' own clock since the last it planned,
within a tolerance of half the camera's frame interval (a quarter period at most), and keeps
to the step grid: a camera a little slower or faster than a whole multiple of the control
rate does not drift the steps. After a stall (no frame for more than a step) the grid starts
again at the next frame. A camera at the control rate gives every frame.
"""

from __future__ import annotations

from collections import deque

from onboard.camera.source import Frame


class StepFrames:
    def __init__(self, period_s: float):
        if period_s <= 0:
            raise ValueError("the control period must be positive")
        self.period_us = period_s * 1e6
        self._due_us: float | None = None  # the next step's instant on the frames' clock
        self._last_us: int | None = None
        self._intervals: deque[int] = deque(maxlen=15)  # the camera's recent frame intervals
        self.between = 0  # frames that fell between two steps (not planned, not lost)

    @property
    def frame_interval_s(self) -> float | None:
        """The camera's frame interval (the median of the last few), None before two frames."""
        if not self._intervals:
            return None
        return sorted(self._intervals)[len(self._intervals) // 2] * 1e-6

    def tolerance_us(self) -> float:
        tol = self.period_us / 4
        interval = self.frame_interval_s
        return tol if interval is None else min(tol, interval * 1e6 / 2)

    def take(self, frame: Frame) -> bool:
        """True when `frame` starts a control step (plan it); False when it falls between two."""
        t = frame.time_usec
        if self._last_us is not None:
            if t <= self._last_us:  # the camera restarted, or its clock went back: start again
                self._due_us = None
                self._intervals.clear()
            else:
                self._intervals.append(t - self._last_us)
        self._last_us = t
        tol = self.tolerance_us()
        if self._due_us is not None and t < self._due_us - tol:
            self.between += 1
            return False
        # On the grid, but never a step's frame sooner than a period (less the tolerance) after
        # this one: a late frame (a hiccup at a step's boundary) pushes the next slot on. A frame
        # more than a step past its slot (a stall) starts the grid again.
        on_grid = self._due_us is not None and t < self._due_us + self.period_us - tol
        self._due_us = max(self._due_us + self.period_us, t + self.period_us - tol) if on_grid else t + self.period_us
        return True
