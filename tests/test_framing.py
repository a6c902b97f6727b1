import random

from protocol.dialect import mavlink
from protocol.framing import BAD_CRC, BAD_LENGTH, GARBAGE, TRUNCATED, UNKNOWN_ID, FrameParser, frame_info


def hb(seq=0, sysid=1):
    m = mavlink.MAVLink(None, sysid, 1)
    m.seq = seq
    return mavlink.MAVLink_heartbeat_message(10, 0, 0, 0, 3, 3).pack(m)


def test_whole_frames_pass_and_identify():
    p = FrameParser()
    frames = p.feed(hb(1) + hb(2, sysid=7))
    assert len(frames) == 2
    assert frame_info(frames[1])[:3] == (0, 7, 1)
    assert p.stats.total_dropped() == 0


def test_stream_split_anywhere_reassembles():
    data = b"".join(hb(i) for i in range(20))
    p = FrameParser()
    out = []
    rng = random.Random(1)
    i = 0
    while i < len(data):
        j = i + rng.randint(1, 7)
        out += p.feed(data[i:j])
        i = j
    assert len(out) == 20 and p.stats.total_dropped() == 0


def test_bad_crc_is_dropped_and_following_frame_kept():
    bad = bytearray(hb())
    bad[-1] ^= 0xFF
    p = FrameParser()
    frames = p.feed(bytes(bad) + hb(5))
    assert len(frames) == 1 and frames[0][4] == 5
    assert p.stats.dropped[BAD_CRC] == 1


def test_truncated_datagram_counted():
    p = FrameParser()
    assert p.feed(hb()[:-3]) == []
    p.end_datagram()
    assert p.stats.dropped[TRUNCATED] == 1
    assert len(p.feed(hb())) == 1


def test_unknown_id_and_bad_length():
    frame = bytearray(hb())
    frame[7] = 0x77  # message id low byte: an id no dialect here has
    frame[8] = 0x77
    p = FrameParser()
    p.feed(bytes(frame))
    assert p.stats.dropped[UNKNOWN_ID] == 1
    frame = bytearray(hb())
    frame[1] = 200  # HEARTBEAT payload is 9 bytes at most
    p = FrameParser()
    p.feed(bytes(frame) + bytes(250))
    assert p.stats.dropped[BAD_LENGTH] >= 1


def test_garbage_between_frames_skipped():
    p = FrameParser()
    frames = p.feed(b"\x00\x01hello" + hb() + b"\x55" * 10 + hb())
    assert len(frames) == 2
    assert p.stats.dropped[GARBAGE] == 17
