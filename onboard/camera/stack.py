"""The frame history the model takes (SPEC: model contract): M = 4 frames, oldest first, as one
float32 [3M, H, W] tensor in [0, 1] with channels [f0.R, f0.G, f0.B, f1.R, ...]."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from onboard.camera.source import Frame


@dataclass(frozen=True)
class StackedFrames:
    tensor: np.ndarray  # float32 [3M, H, W]
    seqs: tuple[int, ...]  # oldest first
    times_usec: tuple[int, ...]
    # No frame lost or skipped between: the sequence numbers follow each other or, for a stacker
    # given the control period (frames a step apart from a faster camera), no step is missing.
    consecutive: bool

    @property
    def max_gap_s(self) -> float:
        """The longest time between two neighbouring frames of the stack."""
        t = self.times_usec
        return max((b - a for a, b in zip(t, t[1:])), default=0) * 1e-6

    @property
    def min_gap_s(self) -> float:
        """The shortest time between two neighbouring frames of the stack (inf for one frame)."""
        t = self.times_usec
        return min((b - a for a, b in zip(t, t[1:])), default=float("inf")) * 1e-6

    @property
    def time_usec(self) -> int:
        """Board time of the newest frame, the instant the stack describes."""
        return self.times_usec[-1]


class FrameStacker:
    def __init__(self, history: int = 4, size: tuple[int, int] = (72, 128), step_s: float | None = None):
        """step_s: the control period, when the frames pushed are one a step from a faster camera
        (onboard/camera/steps.py): the stack is consecutive when no gap reaches 1.5 steps."""
        if history < 1:
            raise ValueError("history must be at least 1")
        self.history = history
        self.size = tuple(size)
        self.step_s = step_s
        self._frames: deque[Frame] = deque(maxlen=history)
        self._buf = np.empty((history, 3, size[0], size[1]), dtype=np.float32)

    def clear(self) -> None:
        self._frames.clear()

    def push(self, frame: Frame) -> bool:
        """Add the newest frame; True when it starts a new history (the source restarted)."""
        if frame.image.shape != (self.size[0], self.size[1], 3) or frame.image.dtype != np.uint8:
            raise ValueError(f"frame {frame.seq} is {frame.image.shape} {frame.image.dtype}; the stack takes {self.size[0]}x{self.size[1]}x3 uint8")
        restarted = bool(self._frames) and frame.seq <= self._frames[-1].seq
        if restarted:
            self._frames.clear()  # the source restarted: older frames are another sequence
        self._frames.append(frame)
        return restarted

    @property
    def ready(self) -> bool:
        return len(self._frames) == self.history

    def stack(self) -> StackedFrames | None:
        """The tensor of the last M frames, or None until M frames have been pushed."""
        if not self.ready:
            return None
        frames = list(self._frames)
        buf = self._buf
        for i, f in enumerate(frames):
            # HxWx3 uint8 -> 3xHxW in [0, 1]
            np.multiply(np.moveaxis(f.image, 2, 0), np.float32(1.0 / 255.0), out=buf[i], casting="unsafe")
        seqs = tuple(f.seq for f in frames)
        times = tuple(f.time_usec for f in frames)
        if self.step_s is None:
            consecutive = all(b - a == 1 for a, b in zip(seqs, seqs[1:]))
        else:
            consecutive = all((b - a) * 1e-6 < 1.5 * self.step_s for a, b in zip(times, times[1:]))
        tensor = buf.reshape(3 * self.history, self.size[0], self.size[1]).copy()
        return StackedFrames(tensor, seqs, times, consecutive)

