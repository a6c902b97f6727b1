"""Byte links that carry MAVLink: UDP, TCP, serial and an in-memory pair.

Every link moves the same bytes; only the transport differs. Connection strings are pymavlink's
(`udpin:HOST:PORT`, `udp:` (same as udpin), `udpout:HOST:PORT`, `tcp:HOST:PORT`,
`tcpin:HOST:PORT`, a serial device path with an optional `,BAUD`). Links never block and never
raise on a transient transport error: they count it, because a telemetry link going away must
not stop the vehicle's firmware.
"""

from __future__ import annotations

import collections
import errno
import select
import socket
import time
from collections.abc import Hashable
from dataclasses import dataclass

DEFAULT_BAUD = 921600
UDP_PEER_TIMEOUT_S = 10.0
TCP_RECONNECT_S = 1.0
TCP_CONNECT_TIMEOUT_S = 3.0  # a reconnect the server never answers is given up and tried anew
# Bytes read from one TCP peer per recv() call: a peer that sends faster than the loop reads
# must not keep it reading (the rest waits in the socket, and TCP slows the sender).
MAX_TCP_BYTES_PER_RECV = 1 << 20
# A byte stream read with a `limit` (datagrams, on a datagram link) reads at most this many
# bytes for each: about one short MAVLink frame, so that a limited read costs the parser about
# as much on a stream as on UDP (the emulator's realtime slices, firmware_sim/runner.py).
STREAM_BYTES_PER_DATAGRAM = 32
_RECV_SIZE = 65536


def _stream_budget(limit: int | None) -> int:
    return MAX_TCP_BYTES_PER_RECV if limit is None else limit * STREAM_BYTES_PER_DATAGRAM


class LinkError(ValueError):
    """A connection string that cannot be opened."""


@dataclass
class LinkCounters:
    tx_bytes: int = 0
    rx_bytes: int = 0
    tx_errors: int = 0
    kernel_dropped: int = 0  # datagrams the OS dropped because we read too slowly


class Link:
    url: str = ""
    datagram: bool = False  # each received chunk holds whole frames

    def __init__(self) -> None:
        self.counters = LinkCounters()

    def send(self, data: bytes) -> None:
        raise NotImplementedError

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        """What is readable now, as (source, bytes); never blocks. A datagram link reads at most
        `limit` datagrams (MAX_DATAGRAMS_PER_RECV if None); a byte stream at most
        `limit * STREAM_BYTES_PER_DATAGRAM` bytes from each peer (MAX_TCP_BYTES_PER_RECV if None).
        What is not read waits in the OS's buffer."""
        raise NotImplementedError

    def filenos(self) -> list[int]:
        """File descriptors to select() on; empty for in-memory links."""
        return []

    def close(self) -> None:
        pass

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.url}>"


def _split_host_port(rest: str, url: str) -> tuple[str, int]:
    host, sep, port = rest.rpartition(":")
    if not sep or not port.isdigit():
        raise LinkError(f"{url!r}: expected HOST:PORT")
    if not 0 < int(port) <= 65535:
        raise LinkError(f"{url!r}: port {port} is not in 1..65535")
    return host or "0.0.0.0", int(port)


# Datagrams read per recv() call: a flood must not stall the loop that reads them (the rest
# waits in the socket buffer, and what overflows it is lost there, as on a saturated radio).
MAX_DATAGRAMS_PER_RECV = 256
# Linux tells, with each datagram, how many the kernel dropped on this socket so far.
_SO_RXQ_OVFL = 40


class _UdpLink(Link):
    """A UDP socket: one datagram is one whole MAVLink frame."""

    datagram = True
    sock: socket.socket

    def filenos(self) -> list[int]:
        return [self.sock.fileno()]

    def close(self) -> None:
        self.sock.close()


class UdpInLink(_UdpLink):
    """Listens on a port; sends to every peer heard from in the last UDP_PEER_TIMEOUT_S."""

    def __init__(self, host: str, port: int, url: str = ""):
        super().__init__()
        self.url = url or f"udpin:{host}:{port}"
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self.sock.bind((host, port))
        except OSError as e:
            self.sock.close()
            raise LinkError(f"{self.url}: cannot bind: {e.strerror}") from e
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
        try:
            self.sock.setsockopt(socket.SOL_SOCKET, _SO_RXQ_OVFL, 1)
            self._ovfl = True
        except OSError:
            self._ovfl = False
        self.sock.setblocking(False)
        self.peers: dict[tuple, float] = {}

    @property
    def address(self) -> tuple[str, int]:
        return self.sock.getsockname()

    def send(self, data: bytes) -> None:
        now = time.monotonic()
        for addr, seen in list(self.peers.items()):
            if now - seen > UDP_PEER_TIMEOUT_S:
                del self.peers[addr]
                continue
            try:
                self.sock.sendto(data, addr)
                self.counters.tx_bytes += len(data)
            except OSError:
                self.counters.tx_errors += 1

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        out = []
        for _ in range(MAX_DATAGRAMS_PER_RECV if limit is None else limit):
            try:
                if self._ovfl:
                    data, anc, _flags, addr = self.sock.recvmsg(_RECV_SIZE, 64)
                    for level, kind, payload in anc:
                        if level == socket.SOL_SOCKET and kind == _SO_RXQ_OVFL and len(payload) >= 4:
                            self.counters.kernel_dropped = int.from_bytes(payload[:4], "little")
                else:
                    data, addr = self.sock.recvfrom(_RECV_SIZE)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                self.counters.tx_errors += 1  # e.g. ICMP port unreachable for an earlier send
                continue
            self.peers[addr] = time.monotonic()
            self.counters.rx_bytes += len(data)
            out.append((addr, data))
        return out


class UdpOutLink(_UdpLink):
    """Sends to a fixed address and hears its replies."""

    def __init__(self, host: str, port: int, url: str = ""):
        super().__init__()
        self.url = url or f"udpout:{host}:{port}"
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setblocking(False)
        try:
            self.addr = (socket.gethostbyname(host), port)
        except OSError as e:
            raise LinkError(f"{self.url}: unknown host {host!r}") from e

    def send(self, data: bytes) -> None:
        try:
            self.sock.sendto(data, self.addr)
            self.counters.tx_bytes += len(data)
        except OSError:
            self.counters.tx_errors += 1

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        out = []
        for _ in range(MAX_DATAGRAMS_PER_RECV if limit is None else limit):
            try:
                data, addr = self.sock.recvfrom(_RECV_SIZE)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                continue  # nobody listening yet (ICMP port unreachable)
            self.counters.rx_bytes += len(data)
            out.append((addr, data))
        return out


def _numeric_address(host: str, port: int) -> tuple[tuple[str, int], bool]:
    """((IPv4 address, port), True) for a host name; ((the name, port), False) when it does not resolve."""
    try:
        return socket.getaddrinfo(host, port, socket.AF_INET, socket.SOCK_STREAM)[0][4][:2], True
    except OSError:
        return (host, port), False


class TcpClientLink(Link):
    """Connects to a server, and reconnects every TCP_RECONNECT_S while it is away."""

    def __init__(self, host: str, port: int, url: str = ""):
        super().__init__()
        self.url = url or f"tcp:{host}:{port}"
        # Looked up once, so reconnects do not wait on DNS (a name that did not resolve is
        # looked up again at each reconnect: give the vehicle an IP address).
        self.addr, self._resolved = _numeric_address(host, port)
        self.sock: socket.socket | None = None
        self._pending: socket.socket | None = None  # a reconnect under way
        self._pending_since = 0.0
        self._next_try = 0.0
        self._connect(wait_s=0.2)  # at start a short wait is fine; a reconnect never waits

    def _connect(self, wait_s: float = 0.0) -> None:
        now = time.monotonic()
        if now < self._next_try:
            return
        self._next_try = now + TCP_RECONNECT_S
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        if wait_s > 0:
            s.settimeout(wait_s)
            try:
                s.connect(self.addr)
            except OSError:
                s.close()
                return
            s.setblocking(False)
            self.sock = s
            return
        s.setblocking(False)
        if not self._resolved:  # it did not resolve at start: try again now
            self.addr, self._resolved = _numeric_address(*self.addr)
        try:
            err = s.connect_ex(self.addr)
        except OSError:  # a name that does not resolve (connect_ex returns only connect's errors)
            s.close()
            return
        if err == 0:
            self.sock = s
        elif err in (errno.EINPROGRESS, errno.EWOULDBLOCK, errno.EALREADY):
            self._pending, self._pending_since = s, now
        else:
            s.close()

    def _finish_connect(self) -> None:
        """A reconnect under way: connected, refused, or given up after TCP_CONNECT_TIMEOUT_S."""
        s = self._pending
        _, writable, _ = select.select([], [s], [], 0)
        if writable:
            self._pending = None
            if s.getsockopt(socket.SOL_SOCKET, socket.SO_ERROR) == 0:
                self.sock = s
            else:
                s.close()
        elif time.monotonic() - self._pending_since > TCP_CONNECT_TIMEOUT_S:
            self._pending = None
            s.close()

    def connected(self) -> bool:
        if self.sock is None:
            if self._pending is not None:
                self._finish_connect()
            else:
                self._connect()
        return self.sock is not None

    def _drop(self) -> None:
        if self.sock is not None:
            self.sock.close()
        self.sock = None

    def send(self, data: bytes) -> None:
        if not self.connected():
            self.counters.tx_errors += 1
            return
        try:
            self.sock.sendall(data)
            self.counters.tx_bytes += len(data)
        except (BlockingIOError, InterruptedError):
            self.counters.tx_errors += 1
        except OSError:
            self.counters.tx_errors += 1
            self._drop()

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        if not self.connected():
            return []
        chunks, got, budget = [], 0, _stream_budget(limit)
        while got < budget:
            try:
                data = self.sock.recv(min(_RECV_SIZE, budget - got))
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                self._drop()
                break
            if not data:
                self._drop()
                break
            self.counters.rx_bytes += len(data)
            got += len(data)
            chunks.append(data)
        return [(self.addr, b"".join(chunks))] if chunks else []

    def filenos(self) -> list[int]:
        return [self.sock.fileno()] if self.sock is not None else []

    def close(self) -> None:
        self._drop()
        if self._pending is not None:
            self._pending.close()
            self._pending = None


class TcpServerLink(Link):
    """Accepts any number of clients; sends to all of them."""

    def __init__(self, host: str, port: int, url: str = ""):
        super().__init__()
        self.url = url or f"tcpin:{host}:{port}"
        self.server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self.server.bind((host, port))
        except OSError as e:
            self.server.close()
            raise LinkError(f"{self.url}: cannot bind: {e.strerror}") from e
        self.server.listen(8)
        self.server.setblocking(False)
        self.clients: dict[tuple, socket.socket] = {}

    @property
    def address(self) -> tuple[str, int]:
        return self.server.getsockname()

    def _accept(self) -> None:
        while True:
            try:
                s, addr = self.server.accept()
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                return
            s.setblocking(False)
            s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self.clients[addr] = s

    def send(self, data: bytes) -> None:
        self._accept()
        for addr, s in list(self.clients.items()):
            try:
                s.sendall(data)
                self.counters.tx_bytes += len(data)
            except (BlockingIOError, InterruptedError):
                self.counters.tx_errors += 1
            except OSError:
                self.counters.tx_errors += 1
                s.close()
                del self.clients[addr]

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        self._accept()
        out, budget = [], _stream_budget(limit)
        for addr, s in list(self.clients.items()):
            chunks, got = [], 0
            while got < budget:
                try:
                    data = s.recv(min(_RECV_SIZE, budget - got))
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    data = b""
                if not data:
                    s.close()
                    del self.clients[addr]
                    break
                got += len(data)
                chunks.append(data)
            if chunks:
                blob = b"".join(chunks)
                self.counters.rx_bytes += len(blob)
                out.append((addr, blob))
        return out

    def filenos(self) -> list[int]:
        return [self.server.fileno()] + [s.fileno() for s in self.clients.values()]

    def close(self) -> None:
        for s in self.clients.values():
            s.close()
        self.server.close()


class SerialLink(Link):
    """A UART through pyserial (a real port, or a pty in tests)."""

    def __init__(self, device: str, baud: int = DEFAULT_BAUD, url: str = ""):
        super().__init__()
        import serial  # pyserial; imported here so socket-only users need not load it

        self.url = url or f"{device},{baud}"
        try:
            self.port = serial.Serial(device, baudrate=baud, timeout=0, write_timeout=0)
        except (serial.SerialException, OSError) as e:
            raise LinkError(f"{self.url}: cannot open serial port: {e}") from e
        self._serial = serial

    def send(self, data: bytes) -> None:
        try:
            n = self.port.write(data)
            self.counters.tx_bytes += n or 0
            if n is not None and n < len(data):
                self.counters.tx_errors += 1
        except (self._serial.SerialTimeoutException, self._serial.SerialException, OSError):
            self.counters.tx_errors += 1

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        try:
            waiting = min(self.port.in_waiting, _stream_budget(limit))
            data = self.port.read(waiting) if waiting else b""
        except (self._serial.SerialException, OSError):
            self.counters.tx_errors += 1
            return []
        if not data:
            return []
        self.counters.rx_bytes += len(data)
        return [(self.url, data)]

    def filenos(self) -> list[int]:
        try:
            return [self.port.fileno()]
        except Exception:
            return []

    def close(self) -> None:
        self.port.close()


class MemoryLink(Link):
    """One end of an in-process pair: what one end sends, the other receives, as datagrams."""

    datagram = True

    def __init__(self, url: str = "mem:"):
        super().__init__()
        self.url = url
        self.inbox: collections.deque[bytes] = collections.deque()
        self.peer: MemoryLink | None = None

    @classmethod
    def pair(cls, name: str = "mem") -> tuple[MemoryLink, MemoryLink]:
        a, b = cls(f"mem:{name}/a"), cls(f"mem:{name}/b")
        a.peer, b.peer = b, a
        return a, b

    def send(self, data: bytes) -> None:
        if self.peer is not None:
            self.peer.inbox.append(data if type(data) is bytes else bytes(data))  # immutable: no copy needed
            self.counters.tx_bytes += len(data)

    def recv(self, limit: int | None = None) -> list[tuple[Hashable, bytes]]:
        out = []
        inbox = self.inbox
        while inbox and (limit is None or len(out) < limit):
            data = inbox.popleft()
            self.counters.rx_bytes += len(data)
            out.append((self.url, data))
        return out


def open_link(url: str) -> Link:
    """Open a link from a pymavlink-style connection string."""
    scheme, sep, rest = url.partition(":")
    if sep and scheme in ("udpin", "udp"):
        return UdpInLink(*_split_host_port(rest, url), url=url)
    if sep and scheme == "udpout":
        return UdpOutLink(*_split_host_port(rest, url), url=url)
    if sep and scheme == "tcp":
        return TcpClientLink(*_split_host_port(rest, url), url=url)
    if sep and scheme == "tcpin":
        return TcpServerLink(*_split_host_port(rest, url), url=url)
    if url.startswith("/") or url.upper().startswith("COM"):
        device, _, baud = url.partition(",")
        if baud and not baud.isdigit():
            raise LinkError(f"{url!r}: baud rate must be a number")
        return SerialLink(device, int(baud) if baud else DEFAULT_BAUD, url=url)
    raise LinkError(
        f"unknown connection string {url!r}: use udpin:HOST:PORT, udpout:HOST:PORT, "
        "tcp:HOST:PORT, tcpin:HOST:PORT or /dev/DEVICE[,BAUD]"
    )


def wait_readable(links: list[Link], timeout_s: float) -> None:
    """Sleep until one of the links has input or the timeout passes."""
    import select

    fds = [fd for link in links for fd in link.filenos()]
    if timeout_s <= 0:
        return
    if not fds:
        time.sleep(timeout_s)
        return
    try:
        select.select(fds, [], [], timeout_s)
    except (OSError, ValueError) as e:
        if getattr(e, "errno", None) not in (errno.EINTR, errno.EBADF, None):
            raise
