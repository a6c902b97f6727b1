import os
import subprocess
import sys

from protocol.dialect import mavlink
from protocol.tlog import TlogScan, TlogWriter, read_tlog


def write_some(path, n=50):
    m = mavlink.MAVLink(None, 1, 1)
    with TlogWriter(path) as w:
        for i in range(n):
            msg = mavlink.MAVLink_attitude_message(i * 10, 0.1, 0.2, 0.3, 0, 0, 0) if i % 2 else mavlink.MAVLink_offroad_truth_message(
                i, 1.0, 2.0, 0.1, 2.0, 0.0, 1.0, 99.0, 0, 1, 0
            )
            w.write(1_700_000_000_000_000 + i * 1000, msg.pack(m))
            m.seq = (m.seq + 1) & 0xFF


def test_round_trip(tmp_path):
    p = tmp_path / "a.tlog"
    write_some(p)
    recs = list(read_tlog(p))
    assert len(recs) == 50
    assert recs[1].msg.get_type() == "ATTITUDE" and recs[0].msg.get_type() == "OFFROAD_TRUTH"
    assert recs[-1].unix_us == 1_700_000_000_000_000 + 49_000


def test_truncated_tail_reads_up_to_last_record(tmp_path):
    p = tmp_path / "a.tlog"
    write_some(p)
    data = p.read_bytes()
    p.write_bytes(data[:-5])
    scan = TlogScan()
    recs = list(read_tlog(p, scan))
    assert len(recs) == 49 and scan.truncated_tail


def test_mavlogdump_reads_it_without_errors(tmp_path):
    p = tmp_path / "a.tlog"
    write_some(p)
    dump = os.path.join(os.path.dirname(sys.executable), "mavlogdump.py")
    out = subprocess.run([sys.executable, dump, str(p)], capture_output=True, text=True, env={**os.environ, "MAVLINK20": "1"}, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("ATTITUDE") == 25
    assert "Traceback" not in out.stderr and "BAD_DATA" not in out.stdout
