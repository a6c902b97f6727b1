"""The drive log's record store: random access, crash safety, damage handling."""

import os
import signal
import subprocess
import sys
import time

import numpy as np

from onboard.recorder.drivelog import DriveLog, DriveLogError, DriveLogWriter
from onboard.recorder.store import INDEX, RECORDS, StoreReader, StoreWriter
from protocol.peripheral import CameraFrame, LidarScan


def fill(folder, n=50):
    w = StoreWriter(folder)
    for i in range(n):
        w.append(1, 0, i, 1000 * i, bytes([i % 256]) * (100 + i))
    w.close()


def test_random_access_round_trip(tmp_path):
    fill(tmp_path)
    r = StoreReader(tmp_path)
    assert len(r.entries) == 50 and not r.scan.rebuilt_index
    e = r.entries[37]
    assert e.seq == 37 and e.time_usec == 37000 and r.payload(e) == bytes([37]) * 137


def test_missing_index_is_rebuilt_and_torn_tail_ignored(tmp_path):
    fill(tmp_path)
    (tmp_path / INDEX).unlink()
    data = (tmp_path / RECORDS).read_bytes()
    (tmp_path / RECORDS).write_bytes(data[:-10])  # the last record torn
    r = StoreReader(tmp_path)
    assert r.scan.rebuilt_index and len(r.entries) == 49 and r.scan.torn_tail_bytes > 0


def test_an_idle_writer_still_reaches_the_disk_within_its_flush_period(tmp_path):
    # The last records before a quiet spell (a camera that stopped) must not wait in the buffer
    # for a next write: the owner's idle calls of flush_if_due put them on disk.
    w = DriveLogWriter(tmp_path / "drive", {"source": "test"})
    w.step(1, 1000, {"reason": "plan"})
    w.telemetry(1, b"\xfd" * 20)
    time.sleep(w.store.flush_period_s + 0.05)
    w.flush_if_due()
    r = DriveLog(tmp_path / "drive")
    assert [s["reason"] for s in r.steps()] == ["plan"] and (tmp_path / "drive" / "telemetry.tlog").stat().st_size == 28
    r.close()
    w.close()


def test_corrupt_record_is_skipped(tmp_path):
    fill(tmp_path, 10)
    (tmp_path / INDEX).unlink()
    data = bytearray((tmp_path / RECORDS).read_bytes())
    data[40] ^= 0xFF  # inside the first record's payload
    (tmp_path / RECORDS).write_bytes(bytes(data))
    r = StoreReader(tmp_path)
    assert [e.seq for e in r.entries] == list(range(1, 10)) and r.scan.corrupt_records >= 1


WRITER = """
import sys, time
from onboard.recorder.drivelog import DriveLogWriter
from protocol.peripheral import CameraFrame
import numpy as np
w = DriveLogWriter(sys.argv[1], {"source": "test"})
img = np.zeros((72, 128, 3), np.uint8)
i = 0
while True:
    w.camera(CameraFrame(0, i, i * 166_667, img))
    w.telemetry(1_700_000_000_000_000 + i, bytes.fromhex("fd0900000001010000000000000000000000000000"))
    i += 1
    print(i, flush=True)
    time.sleep(0.002)
"""


def test_a_drive_killed_mid_write_reads_back_to_its_last_second(tmp_path):
    folder = tmp_path / "drive"
    p = subprocess.Popen([sys.executable, "-c", WRITER, str(folder)], stdout=subprocess.PIPE, text=True)
    progress = []  # (our clock, frames the writer had written)
    while True:
        n = int(p.stdout.readline())
        progress.append((time.monotonic(), n))
        if (n >= 400 and time.monotonic() - progress[0][0] > 2.0) or time.monotonic() - progress[0][0] > 60:
            break
    os.kill(p.pid, signal.SIGKILL)
    killed_at = time.monotonic()
    p.wait()
    log = DriveLog(folder)
    frames = log.frames()
    scan = log.scan()
    # Readable up to its last second: everything written a second before the kill is there.
    written_1s_before = max((n for t, n in progress if t <= killed_at - 1.0), default=0)
    assert len(frames) >= written_1s_before and written_1s_before > 0
    assert not scan.closed_cleanly
    img = log.store.decode(frames[-1]).image
    assert img.shape == (72, 128, 3)


def test_drive_log_round_trip_and_refusals(tmp_path):
    w = DriveLogWriter(tmp_path / "d", {"source": "sim", "world": "train"})
    w.camera(CameraFrame(0, 0, 10, np.full((72, 128, 3), 7, np.uint8)))
    w.lidar(LidarScan(0, 0, 20, -2.0, 0.01, 0.1, 30.0, np.ones(401, np.float32)))
    w.aerial(0, 10, np.full((72, 128, 3), 9, np.uint8), flags=1)
    w.step(0, 10, {"action": 0.5, "score": -1.0})
    w.close({"distance_m": 1.0})
    log = DriveLog(tmp_path / "d")
    assert log.meta["world"] == "train" and log.meta["counts"]["camera"] == 1
    assert log.store.decode(log.frames()[0]).image[0, 0, 0] == 7
    assert len(log.store.decode(log.scans()[0]).ranges_m) == 401
    assert log.steps() == [{"action": 0.5, "score": -1.0}]
    try:
        DriveLogWriter(tmp_path / "d", {})
        raise AssertionError("appended to an existing drive log")
    except DriveLogError:
        pass
    (tmp_path / "x").mkdir()
    try:
        DriveLog(tmp_path / "x")
        raise AssertionError("opened a folder that is no drive log")
    except DriveLogError as e:
        assert "not a drive log" in str(e)
