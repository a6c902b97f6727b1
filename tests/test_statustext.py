"""STATUSTEXT of any length: chunks on the wire (real MAVLink 2 bytes), whole texts back."""

from __future__ import annotations

from protocol.dialect import mavlink
from protocol.statustext import MAX_CHUNKS, TEXT_LEN, TextIds, TextJoiner, statustext_messages


def wire(msgs, system=1, component=1):
    """Each message packed and decoded again, as a receiver gets it."""
    tx, rx = mavlink.MAVLink(None, system, component), mavlink.MAVLink(None)
    return [rx.decode(bytearray(m.pack(tx))) for m in msgs]


def joined(msgs, sender="board"):
    j = TextJoiner()
    out = [t for m in msgs for t in j.feed(sender, m)]
    return out + [(sev, text) for _, sev, text in j.flush()]


def test_texts_of_any_length_come_back_whole():
    ids = TextIds()
    short = wire(statustext_messages(4, "FAILSAFE: companion stale", ids))
    assert len(short) == 1 and short[0].id == 0 and joined(short) == [(4, "FAILSAFE: companion stale")]
    assert len(wire(statustext_messages(4, "x" * TEXT_LEN, ids))) == 1  # it fits: one message, as MAVLink 1 had it
    for n in (TEXT_LEN + 1, 2 * TEXT_LEN, 2 * TEXT_LEN + 7):
        text = "".join(chr(ord("a") + k % 26) for k in range(n))
        msgs = wire(statustext_messages(5, text, ids))
        assert len(msgs) == n // TEXT_LEN + 1  # a text of whole chunks ends with an empty one (its null)
        assert len({m.id for m in msgs}) == 1 and msgs[0].id != 0 and [m.chunk_seq for m in msgs] == list(range(len(msgs)))
        assert joined(msgs) == [(5, text)]
    assert len({statustext_messages(6, "y" * 60, ids)[0].id for _ in range(3)}) == 3  # a new id per text
    cut = statustext_messages(6, "z" * (TEXT_LEN * MAX_CHUNKS + 30), ids)
    assert len(cut) == MAX_CHUNKS and joined(wire(cut)) == [(6, "z" * TEXT_LEN * MAX_CHUNKS)]
    assert joined(wire(statustext_messages(6, "pose within 3 \u03c3 of the board's", ids))) == [(6, "pose within 3 ? of the board's")]


def test_lost_chunks_and_interleaved_senders():
    ids = TextIds()
    a = wire(statustext_messages(4, "A" * 70, ids))
    b = wire(statustext_messages(6, "B" * 120, ids), component=191)
    j = TextJoiner()
    out = []
    for m, who in ((a[0], "board"), (b[0], "onboard"), (a[1], "board"), (b[1], "onboard"), (b[2], "onboard")):
        out += j.feed(who, m)
    assert out == [(4, "A" * 70), (6, "B" * 120)] and j.flush() == []
    # the middle chunk lost: what came is given, marked; a chunk whose start was lost too
    long = wire(statustext_messages(3, "C" * 140, ids))
    assert joined([long[0], long[2]]) == [(3, "C" * 50 + " [...]"), (3, "[...] " + "C" * 40)]
    # a text cut off by the end of the log
    assert joined(long[:2]) == [(3, "C" * 100 + " [...]")]


def test_the_pilots_long_events_go_whole():
    from onboard import events as ev
    from onboard.estimator.estimator import Estimator
    from onboard.pilot import Pilot, PilotConfig

    pilot = Pilot(PilotConfig(), Estimator())
    text = "braking: an earlier patch of the stack ran off the aerial map"
    pilot._event(ev.Kind.AERIAL_OFF_MAP, ev.WARNING, text)
    msgs = wire(pilot.take_outbox(), component=191)
    assert len(msgs) == 2 and joined(msgs, "onboard") == [(ev.WARNING, "OBC: " + text)]
