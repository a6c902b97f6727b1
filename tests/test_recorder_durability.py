"""The drive recorder against power cuts (periodic fsync off the caller's thread) and full or
failing disks (the recording stops, the caller never sees the error)."""

import errno
import io
import os
import threading
import time

import numpy as np
import pytest

import onboard.recorder.store as store_module
import protocol.tlog as tlog_module
from onboard.recorder.drivelog import DriveLog, DriveLogError, DriveLogWriter
from protocol.peripheral import CameraFrame
from protocol.tlog import read_tlog

HEARTBEAT = bytes.fromhex("fd0900000001010000000000000000000000000000")
IMAGE = np.zeros((72, 128, 3), np.uint8)
FRAME_BYTES = 72 * 128 * 3 + 32 + 8  # a camera record with its header and camera meta, roughly


def wait_for(condition, timeout_s: float = 5.0) -> bool:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.005)
    return True


def test_the_files_are_fsynced_periodically_off_the_callers_thread_until_close(tmp_path, monkeypatch):
    calls = []  # (fd, thread) of every fsync
    real_fsync = os.fsync

    def fsync(fd):
        calls.append((fd, threading.current_thread()))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    period_s = 0.05
    w = DriveLogWriter(tmp_path / "d", {"source": "test"}, fsync_period_s=period_s)
    files = {*w.store.filenos(), w.tlog.fileno()}
    t0 = time.monotonic()
    w.step(0, 1000, {"reason": "plan"})
    w.telemetry(1, HEARTBEAT)

    def background():
        return [(fd, t) for fd, t in calls if t is not threading.main_thread() and fd in files]

    # Three rounds over all three files, each at least a period after the last.
    assert wait_for(lambda: all(sum(fd == f for fd, _ in background()) >= 3 for f in files)), calls
    assert time.monotonic() - t0 >= 2 * period_s
    syncer = background()[0][1]
    w.close()
    assert not syncer.is_alive()  # joined before the files closed
    n = len(background())
    time.sleep(4 * period_s)
    assert len(background()) == n
    log = DriveLog(tmp_path / "d")
    assert log.steps() == [{"reason": "plan"}] and log.scan().closed_cleanly
    log.close()


def test_no_fsync_thread_when_disabled(tmp_path, monkeypatch):
    threads = []
    monkeypatch.setattr(os, "fsync", lambda fd: threads.append(threading.current_thread()))
    w = DriveLogWriter(tmp_path / "d", {"source": "test"}, fsync_period_s=None)
    w.step(0, 1000, {})
    time.sleep(0.1)
    assert all(t is threading.main_thread() for t in threads)
    w.close()


class FullDisk:
    """Files whose writes the disk takes until `free_bytes` are used up: then a short write, as
    write(2) does, and ENOSPC."""

    def __init__(self, free_bytes: int):
        self.free_bytes = free_bytes

    def open(self, path, mode="r", *args, **kwargs):
        if not any(c in mode for c in "wax+"):  # reading is not the disk's problem
            return open(path, mode, *args, **kwargs)
        return io.BufferedWriter(_Raw(self, path, mode))


class _Raw(io.FileIO):
    def __init__(self, disk: FullDisk, path, mode):
        super().__init__(path, mode)
        self.disk = disk

    def write(self, b):
        n = min(len(b), self.disk.free_bytes)
        if n == 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        n = super().write(memoryview(b)[:n])
        self.disk.free_bytes -= n
        return n


@pytest.mark.parametrize("space_at_close", [False, True], ids=["still-full-at-close", "space-back-at-close"])
def test_a_full_disk_stops_the_recording_not_the_caller(tmp_path, monkeypatch, space_at_close):
    disk = FullDisk(free_bytes=10 * FRAME_BYTES)
    monkeypatch.setattr(store_module, "open", disk.open, raising=False)
    monkeypatch.setattr(tlog_module, "open", disk.open, raising=False)
    w = DriveLogWriter(tmp_path / "d", {"source": "test"})
    n, flushed = 40, 0  # flushed: control steps whose records all reached the OS before the failure
    counts_at_failure = None
    for i in range(n):
        w.camera(CameraFrame(0, i, i * 1000, IMAGE))
        w.step(i, i * 1000, {"i": i})
        w.telemetry(1_700_000_000_000_000 + i, HEARTBEAT)
        w.flush()
        if w.failed is None:
            flushed = i + 1
        elif counts_at_failure is None:
            counts_at_failure = dict(w.counts)
    assert w.failed is not None and w.failed.startswith("No space left on device ") and "\n" not in w.failed, w.failed
    assert 0 < flushed < n
    # Every record was either written or dropped, and none was written after the failure.
    assert sum(w.counts.values()) + w.dropped_records == 3 * n
    assert w.counts == counts_at_failure and w.dropped_records >= 3 * (n - flushed - 1)
    if space_at_close:
        disk.free_bytes = 10**9
    w.camera(CameraFrame(0, 999, 999_000, IMAGE))  # dropped even when the disk has room again
    w.close({"distance_m": 1.0})  # never raises, full disk or not

    log = DriveLog(tmp_path / "d")
    seqs = [e.seq for e in log.frames()]
    assert seqs == list(range(len(seqs))) and len(seqs) >= flushed  # a clean prefix, with all that was flushed
    assert all(log.store.decode(e).image.shape == (72, 128, 3) for e in log.frames())
    steps = [s["i"] for s in log.steps()]
    assert steps == list(range(len(steps))) and len(steps) >= flushed
    assert sum(1 for _ in read_tlog(tmp_path / "d" / "telemetry.tlog", decode=False)) >= flushed
    if space_at_close:  # the buffered records went out at close, meta.json says why the drive stopped
        assert len(seqs) >= w.counts["camera"] and len(steps) >= w.counts["steps"]
        assert log.scan().recorder_failed == w.failed and log.meta["dropped_records"] == w.dropped_records
        from tools.log.summary import read_drive, summarise

        s = summarise(read_drive(tmp_path / "d"))  # `offroad log summary` says the drive stopped early
        assert s["cut_off"] and any(w.failed in why for why in s["cut_off_reasons"]), s["cut_off_reasons"]
    log.close()


def test_a_failing_fsync_stops_the_recording(tmp_path, monkeypatch):
    w = DriveLogWriter(tmp_path / "d", {"source": "test"}, fsync_period_s=0.02)
    w.step(0, 1000, {"i": 0})
    w.flush()

    def fsync(fd):
        raise OSError(errno.EIO, os.strerror(errno.EIO))

    monkeypatch.setattr(os, "fsync", fsync)
    assert wait_for(lambda: w.failed is not None)
    assert w.failed == "Input/output error syncing the drive log to disk"
    w.step(1, 2000, {"i": 1})
    assert w.dropped_records == 1 and w.counts["steps"] == 1
    w.close()  # its own fsyncs and meta.json's fail as well: caught
    assert w.failed == "Input/output error syncing the drive log to disk"  # the first cause is kept
    with pytest.raises(DriveLogError, match="the drive log failed: Input/output error syncing"):
        w.raise_if_failed()  # what collection and evaluation do after each episode
    assert not [p for p in (tmp_path / "d").iterdir() if p.name.endswith(".tmp")]  # meta.json's temporary removed
    log = DriveLog(tmp_path / "d")
    assert log.steps() == [{"i": 0}] and not log.scan().closed_cleanly
    log.close()
