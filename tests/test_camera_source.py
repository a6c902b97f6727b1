"""The on-board camera sources over real sockets and a real video file, and the frame stacker."""

from __future__ import annotations

import threading
import time

import cv2
import numpy as np
import pytest

from firmware_sim.runner import RunnerConfig, SimRunner
from firmware_sim.simulation import SimConfig, Simulation
from onboard.camera import CameraError, Frame, FrameStacker, OpenCvSource, PeripheralStreamSource
from protocol.links import TcpServerLink
from protocol.peripheral import CameraFrame, LidarScan, encode_camera, encode_lidar


def image(k: int, h: int = 72, w: int = 128) -> np.ndarray:
    img = np.zeros((h, w, 3), dtype=np.uint8)
    img[..., 0] = k % 256
    img[..., 1] = (3 * k) % 256
    img[..., 2] = 200
    return img


def cam_record(seq: int, t_us: int | None = None) -> bytes:
    return encode_camera(CameraFrame(0, seq, t_us if t_us is not None else 1000 + seq * 166_667, image(seq)))


def scan_record(seq: int, sensor: int = 0, range_m: float = 5.0) -> bytes:
    r = np.full(1081, range_m, dtype=np.float32)
    return encode_lidar(LidarScan(sensor, seq, 2000 + seq * 100_000, -2.35, 0.00436, 0.1, 30.0, r))


@pytest.fixture
def server():
    srv = TcpServerLink("127.0.0.1", 0)
    yield srv
    srv.close()


def connect(srv: TcpServerLink, **kw) -> PeripheralStreamSource:
    src = PeripheralStreamSource(f"tcp:127.0.0.1:{srv.address[1]}", **kw)
    deadline = time.monotonic() + 2.0
    while not srv.clients and time.monotonic() < deadline:
        srv.recv()  # accepts
        time.sleep(0.01)
    assert srv.clients, "the client did not connect"
    return src


def collect(src: PeripheralStreamSource, n: int, timeout_s: float = 2.0) -> list[Frame]:
    out: list[Frame] = []
    deadline = time.monotonic() + timeout_s
    while len(out) < n and time.monotonic() < deadline:
        out += src.wait(0.1)
    return out


def test_stream_delivers_frames_and_scans(server):
    src = connect(server)
    for k in range(5):
        server.send(cam_record(k))
        if k % 2 == 0:
            server.send(scan_record(k // 2))
            server.send(scan_record(10 + k, sensor=1, range_m=0.5))  # another Lidar (a rear one): not the forward stop's
    frames = collect(src, 5)
    assert [f.seq for f in frames] == [0, 1, 2, 3, 4]
    assert np.array_equal(frames[3].image, image(3)) and frames[3].time_usec == 1000 + 3 * 166_667
    assert src.latest().seq == 4 and not src.stale
    scan = src.latest_scan()
    assert scan is not None and scan.seq == 2 and len(scan.ranges_m) == 1081 and scan.sensor == 0 and scan.ranges_m.max() == 5.0
    st = src.status()
    assert st.stats.frames == 5 and st.stats.dropped == 0 and src.scans == 3 and src.scans_dropped == 0
    src.close()


def test_stream_counts_dropped_and_skipped_frames(server):
    src = connect(server)
    for k in (0, 1, 2, 5, 6, 9):
        server.send(cam_record(k))
    frames = collect(src, 6)
    assert [f.seq for f in frames] == [0, 1, 2, 5, 6, 9]
    assert src.stats.dropped == 4  # 3, 4, 7, 8 never arrived
    # A consumer that only takes the newest frame skips the ones before it.
    for k in (10, 11, 12):
        server.send(cam_record(k))
    time.sleep(0.1)
    assert src.latest().seq == 12
    assert src.stats.skipped == 2
    # The stacker flags a history with a gap.
    stack = FrameStacker()
    for f in frames[-4:]:
        stack.push(f)
    s = stack.stack()
    assert s.seqs == (2, 5, 6, 9) and not s.consecutive
    src.close()


def test_a_stalled_stream_is_reported_stale_never_silently(server):
    src = connect(server, stale_after_s=0.2, scan_stale_after_s=0.2)
    server.send(cam_record(0))
    server.send(scan_record(0))
    assert collect(src, 1)
    assert src.latest() is not None and src.latest_scan() is not None
    time.sleep(0.35)  # the emulator stops sending
    assert src.stale
    assert src.latest() is None  # the old frame is not handed out as if it were new
    assert src.latest_scan() is None and src.scan_stale
    assert src.status().stale and src.status().age_s > 0.2
    assert src.stats.stalls == 1
    server.send(cam_record(1))
    assert collect(src, 1)[0].seq == 1
    assert not src.stale and src.latest().seq == 1
    src.close()


def test_stream_survives_garbage_restarts_and_reconnects(server):
    src = connect(server)
    server.send(cam_record(0))
    server.send(b"\x00garbage ORPS not a header" * 10)
    server.send(cam_record(1)[:-10] + b"0123456789")  # a frame whose payload is corrupted
    server.send(cam_record(2))
    got = collect(src, 2)
    assert [f.seq for f in got] == [0, 2]
    assert src.corrupt_records >= 1 and src.stats.dropped == 1
    server.send(cam_record(0))  # the emulator restarted: its sequence starts again
    assert collect(src, 1)[0].seq == 0 and src.stats.restarts == 1
    # The server drops the client; the source reconnects by itself and carries on.
    for s in list(server.clients.values()):
        s.close()
    server.clients.clear()
    deadline = time.monotonic() + 4.0
    while not server.clients and time.monotonic() < deadline:
        src.poll()
        server.recv()
        time.sleep(0.05)
    assert server.clients
    server.send(cam_record(7))
    assert collect(src, 1)[0].seq == 7
    assert src.stats.reconnects == 1 and src.stats.restarts == 1  # a new connection is not a restart
    src.close()


def free_port() -> int:
    srv = TcpServerLink("127.0.0.1", 0)
    port = srv.address[1]
    srv.close()
    return port


def test_no_server_is_stale_not_a_crash():
    src = PeripheralStreamSource(f"tcp:127.0.0.1:{free_port()}", stale_after_s=0.1)
    assert src.poll() == [] and src.latest() is None and not src.connected
    time.sleep(0.15)
    assert src.stale and src.latest_scan() is None and src.stats.stalls == 1
    src.close()
    with pytest.raises(CameraError, match="tcp:HOST:PORT"):
        PeripheralStreamSource("udpin:0.0.0.0:5770")


def test_frames_from_the_running_emulator():
    """The emulator's runner serves its camera over TCP; the on-board source reads it."""
    srv = TcpServerLink("127.0.0.1", 0)
    src = connect(srv)
    sim = Simulation(SimConfig(world="train", seed=6, drive="explore", base_station=False))
    runner = SimRunner(sim, [], RunnerConfig(lockstep=False, speedup=4.0, duration_s=2.0, status_period_s=0), peripherals=srv, out=None)
    th = threading.Thread(target=runner.run)
    th.start()
    frames = []
    while th.is_alive():
        frames += src.wait(0.1)
    th.join()
    frames += src.wait(0.3)
    srv.close()
    assert len(frames) >= 10
    seqs = [f.seq for f in frames]
    assert seqs == sorted(seqs) and src.stats.dropped == 0
    assert frames[0].image.shape == (72, 128, 3)
    assert src.scans >= 15  # the same stream carries the Lidar
    stack = FrameStacker()
    for f in frames[-4:]:
        stack.push(f)
    s = stack.stack()
    assert s.consecutive and s.tensor.shape == (12, 72, 128)
    src.close()


def test_frame_stacker_layout():
    st = FrameStacker(history=4)
    frames = [Frame(10 + k, 5000 + k, image(40 * k + 1), 0.0) for k in range(5)]
    st.push(frames[0])
    assert st.stack() is None  # until four frames
    for f in frames[1:]:
        st.push(f)
    s = st.stack()
    assert s.tensor.dtype == np.float32 and s.tensor.shape == (12, 72, 128)
    assert s.seqs == (11, 12, 13, 14) and s.consecutive and s.time_usec == 5004
    one = FrameStacker(history=1, step_s=1 / 6)  # a model of one frame: no gap to judge
    one.push(frames[0])
    assert one.stack().min_gap_s == float("inf") and one.stack().consecutive
    for i, f in enumerate(frames[1:]):  # oldest first, [f0.R, f0.G, f0.B, f1.R, ...]
        for c in range(3):
            assert np.allclose(s.tensor[3 * i + c], f.image[..., c] / 255.0)
    assert 0.0 <= s.tensor.min() and s.tensor.max() <= 1.0
    st.push(Frame(3, 9000, image(1), 0.0))  # the source restarted
    assert st.stack() is None
    with pytest.raises(ValueError, match="72x128x3"):
        st.push(Frame(4, 9100, np.zeros((10, 10, 3), np.uint8), 0.0))


def test_opencv_source_reads_a_video_file(tmp_path):
    path = str(tmp_path / "clip.avi")
    vw = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), 30.0, (160, 96))
    assert vw.isOpened()
    for k in range(12):
        bgr = np.zeros((96, 160, 3), np.uint8)
        bgr[..., 2] = 220  # red in BGR
        bgr[:, : 10 + 10 * k, 1] = 180
        vw.write(bgr)
    vw.release()
    offset_us = 7_000_000
    src = OpenCvSource(path, clock_map=lambda t: int(t * 1e6) + offset_us, size=(72, 128))
    frames: list[Frame] = []
    deadline = time.monotonic() + 5.0
    while len(frames) < 12 and time.monotonic() < deadline:
        frames += src.wait(0.2)
    src.close()
    assert [f.seq for f in frames] == list(range(12)) and src.stats.dropped == 0
    f = frames[0]
    assert f.image.shape == (72, 128, 3) and f.image.dtype == np.uint8
    assert f.image[..., 0].mean() > 180 and f.image[..., 2].mean() < 60  # RGB, not BGR
    t = [fr.time_usec for fr in frames]
    assert t == sorted(t) and t[0] > offset_us  # stamped through the clock map
    assert src.ended


def test_a_camera_that_hangs_in_its_read_is_not_released_under_it(monkeypatch):
    """A stalled CSI pipeline: cap.read() never returns. Releasing the capture under that read
    can crash the process before the drive log is closed, so close() leaves it to the exit."""
    import threading

    from onboard.camera import opencv

    class HungCapture:  # the camera driver, at the outer edge
        def __init__(self, *_args):
            self.reading, self.go, self.released = threading.Event(), threading.Event(), False

        def isOpened(self):
            return True

        def get(self, _prop):
            return 30.0

        def read(self):
            self.reading.set()
            self.go.wait(10.0)
            return False, None

        def release(self):
            self.released = True

    monkeypatch.setattr(opencv.cv2, "VideoCapture", HungCapture)
    monkeypatch.setattr(OpenCvSource, "close_timeout_s", 0.1)
    src = OpenCvSource(0, clock_map=lambda t: int(t * 1e6))
    assert src.cap.reading.wait(2.0)
    src.close()
    assert not src.cap.released
    src.cap.go.set()  # the driver comes back: the thread ends


def test_opencv_source_refuses_a_missing_camera(tmp_path):
    with pytest.raises(CameraError, match="cannot open"):
        OpenCvSource(str(tmp_path / "no-such-clip.avi"), clock_map=lambda t: int(t * 1e6))


def _planned(times_s, period_s=1 / 6):
    from onboard.camera.steps import StepFrames

    steps = StepFrames(period_s)
    frames = [Frame(k, int(round(t * 1e6)), image(0), 0.0) for k, t in enumerate(times_s)]
    return [f.time_usec * 1e-6 for f in frames if steps.take(f)], steps


def test_one_frame_a_control_step_from_a_faster_camera():
    """A 30 Hz camera: every fifth frame, 1/6 s apart; 25 Hz (not a whole multiple): 6 a second
    on average, none closer than 0.16 s; a 6 Hz camera with jitter: every frame; after a stall
    the steps start again at the next frame; a camera restarted (its clock back) too."""
    t30 = np.arange(90) / 30
    planned, steps = _planned(t30)
    assert np.allclose(np.diff(planned), 1 / 6) and len(planned) == 18 and steps.between == 72
    assert steps.frame_interval_s == pytest.approx(1 / 30, abs=2e-6)
    planned, _ = _planned(np.arange(100) / 25)
    assert len(planned) == 24 and min(np.diff(planned)) >= 0.16 - 1e-9  # 4 s at 6 Hz, on the step grid
    jitter = np.random.default_rng(0).uniform(-0.02, 0.02, 30)
    planned, steps = _planned(np.arange(30) / 6 + jitter)
    assert len(planned) == 30 and steps.between == 0
    stall = np.concatenate([np.arange(30) / 30, 2.0 + np.arange(30) / 30])  # nothing for a second
    planned, _ = _planned(stall)
    assert 2.0 in planned and np.allclose(np.diff([t for t in planned if t >= 2.0]), 1 / 6)
    late = np.delete(np.arange(90) / 30, [15, 16, 17])  # a 100 ms hiccup at a step's boundary (0.5 s)
    planned, _ = _planned(late)
    assert min(np.diff(planned)) >= 1 / 6 - 1 / 30 - 1e-9, np.diff(planned)  # the next step's frame not soon after the late one
    restarted = np.concatenate([np.arange(30) / 30, np.arange(30) / 30])
    planned, _ = _planned(restarted)
    assert planned.count(0.0) == 2 and len(planned) == 12
