import os
import threading
import time

import pytest

from protocol.dialect import mavlink
from protocol.endpoint import MavEndpoint
from protocol.links import STREAM_BYTES_PER_DATAGRAM, LinkError, MemoryLink, SerialLink, open_link


def frames(n=5):
    m = mavlink.MAVLink(None, 1, 1)
    out = []
    for i in range(n):
        m.seq = i
        out.append(mavlink.MAVLink_heartbeat_message(10, 0, 0, i, 3, 3).pack(m))
    return out


def drain(link, want, timeout=2.0, limit=None):
    got = b""
    end = time.monotonic() + timeout
    while len(got) < want and time.monotonic() < end:
        for _src, data in link.recv(limit):
            assert limit is None or len(data) <= limit * STREAM_BYTES_PER_DATAGRAM, len(data)
            got += data
        time.sleep(0.005)
    return got


def test_udp_in_out_carry_the_same_bytes(udp_port):
    server = open_link(f"udpin:127.0.0.1:{udp_port}")
    client = open_link(f"udpout:127.0.0.1:{udp_port}")
    try:
        data = frames()
        for f in data:
            client.send(f)
        assert drain(server, sum(map(len, data))) == b"".join(data)
        for f in data:  # the server answers every peer it heard
            server.send(f)
        assert drain(client, sum(map(len, data))) == b"".join(data)
    finally:
        server.close()
        client.close()


def test_tcp_in_and_client(tcp_port):
    server = open_link(f"tcpin:127.0.0.1:{tcp_port}")
    client = open_link(f"tcp:127.0.0.1:{tcp_port}")
    try:
        data = b"".join(frames())
        client.send(data)
        assert drain(server, len(data)) == data
        server.send(data)
        assert drain(client, len(data)) == data
    finally:
        client.close()
        server.close()


def test_serial_over_a_pty_pair():
    master, slave = os.openpty()
    link = SerialLink(os.ttyname(slave), 921600)
    try:
        data = b"".join(frames())
        link.send(data)
        got = b""
        end = time.monotonic() + 2
        while len(got) < len(data) and time.monotonic() < end:
            got += os.read(master, 4096)
        assert got == data
        os.write(master, data)
        assert drain(link, len(data)) == data
        os.write(master, data)  # read with a limit (the emulator's realtime slices): all of it, a little at a time
        assert drain(link, len(data), limit=1) == data
        # The endpoint on top decodes the same frames from the UART byte stream.
        os.write(master, data[:7])
        os.write(master, data[7:])
        ep = MavEndpoint(link, 1, 191)
        time.sleep(0.05)
        msgs = ep.receive()
        assert [r.msg.custom_mode for r in msgs] == list(range(5))
    finally:
        link.close()
        os.close(master)
        os.close(slave)


def test_memory_pair_and_endpoint_counts_drops():
    a, b = MemoryLink.pair()
    tx, rx = MavEndpoint(a, 1, 1), MavEndpoint(b, 2, 1)
    tx.send(mavlink.MAVLink_heartbeat_message(10, 0, 0, 0, 3, 3))
    a.send(b"\xfd\x09\x00\x00\x00")  # a truncated datagram
    msgs = rx.receive()
    assert [r.msg.get_type() for r in msgs] == ["HEARTBEAT"]
    assert rx.dropped()["truncated"] == 1


def test_a_datagram_link_reads_at_most_its_limit_and_keeps_the_rest(udp_port):
    """The emulator reads a flood a slice at a time in realtime: what is not read stays queued."""
    a, b = MemoryLink.pair()
    tx, rx = MavEndpoint(a, 1, 1), MavEndpoint(b, 2, 1)
    for mode in range(5):
        tx.send(mavlink.MAVLink_heartbeat_message(10, 0, 0, mode, 3, 3))
    assert [r.msg.custom_mode for r in rx.receive(limit=2)] == [0, 1]
    assert [r.msg.custom_mode for r in rx.receive()] == [2, 3, 4]
    rx_link, tx_link = open_link(f"udpin:127.0.0.1:{udp_port}"), None
    try:
        tx_link = open_link(f"udpout:127.0.0.1:{udp_port}")
        for i in range(5):
            tx_link.send(bytes([i]))
        end = time.monotonic() + 2
        got = rx_link.recv(limit=3)
        while len(got) < 3 and time.monotonic() < end:
            got += rx_link.recv(limit=3 - len(got))
        assert [d for _, d in got] == [b"\x00", b"\x01", b"\x02"]
        rest = []
        while len(rest) < 2 and time.monotonic() < end:
            rest += rx_link.recv()
        assert [d for _, d in rest] == [b"\x03", b"\x04"]
    finally:
        rx_link.close()
        if tx_link is not None:
            tx_link.close()


def test_bad_connection_strings():
    for url in ("bogus", "udpin:127.0.0.1", "udpout:host:notaport", "/dev/does-not-exist-offroad"):
        with pytest.raises(LinkError):
            open_link(url)


def test_a_tcp_reconnect_never_stalls_the_loop_and_a_flood_is_read_in_slices(tcp_port):
    import socket

    from protocol import links

    client = open_link(f"tcp:127.0.0.1:{tcp_port}")  # nothing listens yet: refused at once
    assert not client.connected()
    # A server that answers no new connection: its accept queue is full, so SYNs are dropped
    # (a server that hangs, a radio link gone quiet). A blocking connect would wait here.
    srv = socket.socket()
    srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    srv.bind(("127.0.0.1", tcp_port))
    srv.listen(0)
    fill = [socket.socket() for _ in range(3)]
    for s in fill:
        s.setblocking(False)
        s.connect_ex(("127.0.0.1", tcp_port))
    time.sleep(0.05)
    accepted = []
    try:
        worst_s = 0.0
        for _ in range(5):
            client._next_try = 0.0  # a reconnect is due at every call
            t0 = time.monotonic()
            client.recv()
            client.send(b"x")
            worst_s = max(worst_s, time.monotonic() - t0)
        assert worst_s < 0.1, f"a reconnect held the loop for {worst_s:.3f} s"
        # The server accepts again: the reconnect under way completes, and a flood of 3 MiB
        # comes in slices of at most MAX_TCP_BYTES_PER_RECV.
        peer = None
        srv.setblocking(False)
        end = time.monotonic() + 5.0
        while peer is None and time.monotonic() < end:
            try:
                accepted.append(srv.accept()[0])
            except BlockingIOError:
                pass
            if client.connected():
                peer = next((a for a in accepted if a.getpeername() == client.sock.getsockname()), None)
            time.sleep(0.01)
        assert peer is not None, "the reconnect never completed"
        blob = os.urandom(3 << 20)
        peer.setblocking(True)
        sender = threading.Thread(target=peer.sendall, args=(blob,))
        sender.start()
        got, sizes = b"", []
        end = time.monotonic() + 10.0
        while len(got) < len(blob) and time.monotonic() < end:
            for _src, data in client.recv():
                sizes.append(len(data))
                got += data
            time.sleep(0.002)
        sender.join()
        assert got == blob and max(sizes) <= links.MAX_TCP_BYTES_PER_RECV
        # Read with a limit, as the emulator's realtime slices read: at most 32 bytes a datagram
        # of the limit, and what is not read waits in the socket.
        blob = os.urandom(20_000)
        peer.sendall(blob)
        assert drain(client, len(blob), limit=16) == blob
    finally:
        client.close()
        for s in fill + accepted:
            s.close()
        srv.close()


def test_a_tcp_server_name_that_does_not_resolve_is_a_link_down_not_a_crash():
    link = open_link("tcp:nonexistent.invalid:5760")
    try:
        for _ in range(3):
            link._next_try = 0.0  # a reconnect is due
            assert link.recv() == []
            link.send(b"x")
        assert link.counters.tx_errors == 3 and not link.connected()
    finally:
        link.close()
