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
    assert p.feed(hb()[:-3], datagram=True) == []
    assert p.stats.dropped[TRUNCATED] == 1 and p.pending() == 0
    assert len(p.feed(hb(), datagram=True)) == 1


def test_a_torn_frame_in_a_datagram_hides_none_of_the_whole_frames_after_it():
    # A frame cut short inside a datagram claims more bytes than it has: the frames after it
    # would be read as its payload and lost with it.
    m = mavlink.MAVLink(None, 1, 1)
    text = mavlink.MAVLink_statustext_message(6, b"x" * 50).pack(m)
    datagram = hb(1) + text[:12] + hb(3) + hb(4)
    assert len(text) > 12 + 2 * len(hb()), "the torn frame must claim past the datagram's end"
    p = FrameParser()
    frames = p.feed(datagram, datagram=True)
    assert [f[4] for f in frames] == [1, 3, 4]  # sequence numbers
    assert p.stats.dropped[TRUNCATED] == 1 and p.pending() == 0
    # a stream waits for the rest instead: the same bytes are not judged yet
    s = FrameParser()
    assert s.feed(text[:12]) == [] and s.pending() == 12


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


def test_every_whole_frame_of_a_datagram_survives_a_tear_anywhere_in_it():
    rng = random.Random(7)
    m = mavlink.MAVLink(None, 1, 1)
    kinds = [
        lambda: mavlink.MAVLink_heartbeat_message(10, 0, 0, 0, 3, 3),
        lambda: mavlink.MAVLink_statustext_message(6, bytes(rng.randrange(32, 127) for _ in range(rng.randint(1, 50)))),
        lambda: mavlink.MAVLink_highres_imu_message(rng.randrange(1 << 40), *[rng.uniform(-20, 20) for _ in range(13)], 0, 0),
        lambda: mavlink.MAVLink_gps_raw_int_message(rng.randrange(1 << 40), 6, rng.randrange(1 << 31), rng.randrange(1 << 31),
                                                     100, 10, 10, 5, 0, 12),
    ]
    for _ in range(300):
        frames = []
        for i in range(rng.randint(2, 6)):
            m.seq = i
            frames.append(rng.choice(kinds)().pack(m))
        torn = rng.randrange(len(frames))
        cut = frames[torn][: rng.randint(1, len(frames[torn]) - 1)]
        head = b"".join(frames[:torn])
        datagram = head + cut + b"".join(frames[torn + 1 :])
        if datagram[len(head) : len(head) + len(frames[torn])] == frames[torn]:
            continue  # the bytes after the cut are the ones it lost (a CRC byte equal to an STX): whole again
        p = FrameParser()
        got = p.feed(datagram, datagram=True)
        assert got == frames[:torn] + frames[torn + 1 :]
        assert p.stats.dropped[TRUNCATED] <= 1 and p.pending() == 0


def test_an_unknown_frames_bytes_are_judged_alike_however_a_stream_splits_them():
    # An STX byte with an unknown message id whose claimed length covers whole frames after it:
    # on a stream, the frames inside must be waited for, not skipped with it, wherever a read
    # happens to end.
    fake = bytes([0xFE, 40, 0, 1, 1, 0xEE]) + b"\x00" * 24  # v1 header, id 0xEE unknown, 30 bytes in all
    data = fake + hb(1) + hb(2)
    for cut in range(1, len(data)):
        p = FrameParser()
        frames = p.feed(data[:cut]) + p.feed(data[cut:])
        assert [f[4] for f in frames] == [1, 2], cut
        assert p.stats.dropped[UNKNOWN_ID] == 0


def test_hostile_unknown_frames_are_searched_once_per_byte(monkeypatch):
    # Unknown-id headers one after another, each claiming a frame that covers the next ones:
    # each STX byte is checked for a frame once, not once per header whose span covers it
    # (which a flood of such datagrams would make quadratic).
    import protocol.framing as framing

    calls = []
    check = framing._checked_frame_at
    monkeypatch.setattr(framing, "_checked_frame_at", lambda buf, q: (calls.append(q), check(buf, q))[1])
    unknown = bytes([0xFE, 250, 0, 1, 1, 3])  # a v1 header of message 3, which no dialect here has
    data = b"".join(unknown * 30 + hb(i % 256) for i in range(50))  # each header's span covers the frame after
    p = FrameParser()
    frames = p.feed(data, datagram=True)
    assert len(frames) == 50  # every whole frame kept
    stx = sum(1 for b in data if b in (0xFE, 0xFD))
    assert len(calls) <= stx, (len(calls), stx)
