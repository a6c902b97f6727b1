"""Cameras on board: one interface, two sources (the peripheral stream, OpenCV capture), and
the frame history the model takes."""

from onboard.camera.opencv import OpenCvSource, jetson_csi_pipeline
from onboard.camera.source import CameraError, Frame, FrameSource, SourceStats, SourceStatus
from onboard.camera.stack import FrameStacker, StackedFrames
from onboard.camera.stream import DEFAULT_URL, PeripheralStreamSource

__all__ = [
    "CameraError", "Frame", "FrameSource", "SourceStats", "SourceStatus", "OpenCvSource", "jetson_csi_pipeline",
    "PeripheralStreamSource", "DEFAULT_URL", "FrameStacker", "StackedFrames",
]
