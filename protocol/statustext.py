"""STATUSTEXT of any length: MAVLink 2 splits a text longer than one message's 50 characters into
chunks that share a nonzero `id` and count up in `chunk_seq`; a chunk shorter than 50 (a null in
its text) is the last. A text that fits is one message with id 0, as MAVLink 1 had it.
"""

from __future__ import annotations

from protocol.dialect import mavlink

TEXT_LEN = 50  # characters of one STATUSTEXT
MAX_CHUNKS = 8  # a text longer than this many chunks is cut (an event is a sentence, not a report)


class TextIds:
    """The ids a sender gives its chunked texts: 1..65535, then round again (0 means unchunked)."""

    def __init__(self) -> None:
        self._last = 0

    def next(self) -> int:
        self._last = self._last % 0xFFFF + 1
        return self._last


def statustext_messages(severity: int, text: str, ids: TextIds) -> list:
    """The STATUSTEXT messages that carry `text` whole (up to MAX_CHUNKS chunks). ASCII only
    ('?' for anything else): a chunk boundary inside a UTF-8 character would spoil both halves."""
    data = text.encode("ascii", "replace")
    if len(data) <= TEXT_LEN:
        return [mavlink.MAVLink_statustext_message(severity, data, 0, 0)]
    chunks = [data[i : i + TEXT_LEN] for i in range(0, min(len(data), TEXT_LEN * MAX_CHUNKS), TEXT_LEN)]
    if len(chunks[-1]) == TEXT_LEN and len(chunks) < MAX_CHUNKS:
        chunks.append(b"")  # the null that says the text ended
    msg_id = ids.next()
    return [mavlink.MAVLink_statustext_message(severity, c, msg_id, k) for k, c in enumerate(chunks)]


def _text(msg) -> str:
    t = msg.text
    return (t if isinstance(t, str) else bytes(t).decode("utf-8", "replace")).split("\x00")[0]


class TextJoiner:
    """Whole texts from STATUSTEXT messages, per sender. A chunked text whose chunks stop coming
    (a lost chunk, a new text begun, the end of a log) is given as far as it got, ending in
    ' [...]'."""

    def __init__(self) -> None:
        self._open: dict[object, tuple[int, int, int, list[str]]] = {}  # sender -> (id, severity, next seq, chunks)

    def feed(self, sender, msg) -> list[tuple[int, str]]:
        """(severity, text) of every text this message completes or cuts off."""
        out = []
        data, msg_id, seq = _text(msg), int(getattr(msg, "id", 0) or 0), int(getattr(msg, "chunk_seq", 0) or 0)
        pending = self._open.get(sender)
        if pending is not None and (msg_id != pending[0] or seq != pending[2]):
            out.append(self._cut(sender))
        if msg_id == 0:
            return out + [(int(msg.severity), data)]
        if seq != 0 and sender not in self._open:
            return out + [(int(msg.severity), "[...] " + data)]  # its start was lost
        _, sev, _, chunks = self._open.get(sender, (msg_id, int(msg.severity), 0, []))
        chunks.append(data)
        if len(data) < TEXT_LEN or len(chunks) >= MAX_CHUNKS:
            self._open.pop(sender, None)
            return out + [(sev, "".join(chunks))]
        self._open[sender] = (msg_id, sev, seq + 1, chunks)
        return out

    def _cut(self, sender) -> tuple[int, str]:
        _, sev, _, chunks = self._open.pop(sender)
        return sev, "".join(chunks) + " [...]"

    def flush(self) -> list[tuple[object, int, str]]:
        """(sender, severity, text) of the texts still open: cut off."""
        return [(s, *self._cut(s)) for s in list(self._open)]
