"""Camera source (b): a real camera through OpenCV: a device index (/dev/videoN), a GStreamer
pipeline string (a Jetson CSI camera: `nvarguscamerasrc ! ... ! appsink`), or a video file.

Frames are read on a background thread as soon as the driver delivers them, stamped with the
host's monotonic clock at that instant and mapped to the board's clock by `clock_map` (the
daemon's clock synchronisation, passed in), converted to RGB and resized to `size`.
Sequence numbers come from the frame counter; when the driver skips frames (the interval
between two frames is a whole number of frame periods longer than one), the sequence skips
too, so the skipped frames count as dropped.
"""

from __future__ import annotations

import sys
import threading
import time
from collections import deque
from collections.abc import Callable

import cv2
import numpy as np

from onboard.camera.source import CameraError, Frame, FrameSource


def jetson_csi_pipeline(sensor_id: int = 0, width: int = 1280, height: int = 720, fps: int = 30) -> str:
    """A GStreamer pipeline for a Jetson CSI camera (nvarguscamerasrc), ending in BGR for OpenCV."""
    return (
        f"nvarguscamerasrc sensor-id={sensor_id} ! video/x-raw(memory:NVMM),width={width},height={height},framerate={fps}/1 ! "
        "nvvidconv ! video/x-raw,format=BGRx ! videoconvert ! video/x-raw,format=BGR ! appsink drop=true max-buffers=2"
    )


class OpenCvSource(FrameSource):
    name = "opencv"
    close_timeout_s = 2.0  # for the reader thread to leave cap.read()

    def __init__(self, device: int | str, clock_map: Callable[[float], int], size: tuple[int, int] | None = (72, 128),
                 stale_after_s: float = 0.5, fps: float | None = None, pace: bool = False, max_pending: int = 32,
                 clock: Callable[[], float] = time.monotonic):
        """device: an index, a GStreamer pipeline (a string with '!'), or a video file path.
        clock_map: host monotonic seconds -> board time_usec. size: (height, width) or None
        to keep the camera's. fps: nominal rate for drop detection (default: the driver's).
        pace: play a file at its frame rate instead of as fast as it decodes."""
        super().__init__(stale_after_s, max_pending, clock)
        self.device = device
        self.clock_map = clock_map
        self.size = size
        self.pace = pace
        self.is_file = isinstance(device, str) and "!" not in device
        if isinstance(device, str) and "!" in device:
            cap = cv2.VideoCapture(device, cv2.CAP_GSTREAMER)
        else:
            cap = cv2.VideoCapture(device)
        if not cap.isOpened():
            cap.release()
            what = "GStreamer pipeline" if isinstance(device, str) and "!" in device else ("video file" if self.is_file else "camera device")
            raise CameraError(f"cannot open {what} {device!r} with OpenCV")
        self.cap = cap
        driver_fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0)
        self.fps = fps if fps else (driver_fps if 1.0 <= driver_fps <= 1000.0 else None)
        self.label = f"opencv:{device}"
        self.ended = False  # a file reached its end, or the device went away
        self.read_errors = 0
        self._q: deque[Frame] = deque()
        self._cv = threading.Condition()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"camera-{device}", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        seq = -1
        last_t: float | None = None
        period = 1.0 / self.fps if self.fps else None
        next_due = time.monotonic()
        while not self._stop.is_set():
            ok, bgr = self.cap.read()
            t = time.monotonic()
            if not ok or bgr is None:
                self.read_errors += 1
                if self.is_file:
                    break
                time.sleep(0.05)  # a device that stopped delivering: the source goes stale
                continue
            if self.pace and period:
                next_due += period
                if next_due > t:
                    time.sleep(next_due - t)
                t = time.monotonic()
            step = 1
            if period and last_t is not None and not self.is_file:
                step = max(1, int(round((t - last_t) / period)))
            last_t = t
            seq += step
            img = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB) if bgr.ndim == 3 else cv2.cvtColor(bgr, cv2.COLOR_GRAY2RGB)
            if self.size is not None and img.shape[:2] != tuple(self.size):
                img = cv2.resize(img, (self.size[1], self.size[0]), interpolation=cv2.INTER_AREA)
            frame = Frame(seq, int(self.clock_map(t)), np.ascontiguousarray(img), self.clock(), self.label)
            with self._cv:
                self._q.append(frame)
                self._cv.notify_all()
        self.ended = True
        with self._cv:
            self._cv.notify_all()

    def _read(self) -> list[Frame]:
        with self._cv:
            out = list(self._q)
            self._q.clear()
        return out

    def _wait_input(self, timeout_s: float) -> None:
        with self._cv:
            if not self._q and not self.ended:
                self._cv.wait(timeout_s)
            elif self.ended and not self._q:
                time.sleep(timeout_s)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=self.close_timeout_s)
        if self._thread.is_alive():
            # Still inside cap.read(): a hung driver (a stalled CSI pipeline). Releasing the
            # capture under that read can crash the process before the drive log is closed;
            # the process's exit frees it instead.
            print(f"offroad onboard: camera {self.device!r} hangs in its read; not released", file=sys.stderr)
            return
        self.cap.release()
