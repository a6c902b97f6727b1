import hashlib

import pytest

from protocol.dialect import mavlink
from protocol.endpoint import MavEndpoint
from protocol.links import MemoryLink
from protocol.signing import KeyFileError, SignatureGate, SigningConfig, Verdict, load_key, utc_us_to_signing_timestamp

KEY = bytes(range(32))
NOW_US = 1_800_000_000 * 1_000_000


def signed(key=KEY, ts=None, sysid=1):
    m = mavlink.MAVLink(None, sysid, 191)
    m.signing.secret_key = key
    m.signing.sign_outgoing = True
    m.signing.timestamp = ts if ts is not None else utc_us_to_signing_timestamp(NOW_US)
    return mavlink.MAVLink_manual_control_message(1, 0, 500, 1000, 0, 0).pack(m)


def unsigned():
    return mavlink.MAVLink_manual_control_message(1, 0, 500, 1000, 0, 0).pack(mavlink.MAVLink(None, 1, 191))


def gate(require=True):
    return SignatureGate(SigningConfig(KEY, require=require), lambda: NOW_US)


def test_correctly_signed_accepted_and_decodable():
    g = gate()
    f = signed()
    assert g.check(f) == Verdict.ACCEPT_SIGNED
    assert mavlink.MAVLink(None, 0, 0).decode(bytearray(f)).y == 500


def test_unsigned_rejected_only_when_required():
    assert gate(require=True).check(unsigned()) == Verdict.REJECT_UNSIGNED
    assert gate(require=False).check(unsigned()) == Verdict.ACCEPT_UNSIGNED


def test_wrong_key_and_replay_are_told_apart():
    g = gate()
    assert g.check(signed(key=bytes(32))) == Verdict.REJECT_BAD_SIGNATURE
    f = signed()
    assert g.check(f) == Verdict.ACCEPT_SIGNED
    assert g.check(f) == Verdict.REJECT_REPLAY
    assert g.counts == {"bad_signature": 1, "signed": 1, "replayed": 1}


def test_forged_future_timestamp_does_not_lock_out_the_real_sender():
    g = gate()
    future = utc_us_to_signing_timestamp(NOW_US) + 10**9
    assert g.check(signed(key=bytes(32), ts=future)) == Verdict.REJECT_BAD_SIGNATURE
    assert g.check(signed()) == Verdict.ACCEPT_SIGNED


def test_old_new_stream_rejected():
    old = utc_us_to_signing_timestamp(NOW_US - 120 * 1_000_000)
    assert gate().check(signed(ts=old)) == Verdict.REJECT_REPLAY


def test_an_endpoint_signs_and_judges_by_one_clock():
    """Two ends of an in-process pair on a shared simulated clock (years behind the wall clock)
    take each other's signed frames, also when the clock is set after the endpoints are made."""
    a_link, b_link = MemoryLink.pair("signed")
    a = MavEndpoint(a_link, 1, 1, SigningConfig(KEY, require=True))
    b = MavEndpoint(b_link, 1, 191, SigningConfig(KEY, require=True))
    for ep in (a, b):
        ep.clock_utc_us = lambda: 1_600_000_000 * 1_000_000
    hb = mavlink.MAVLink_heartbeat_message(18, 8, 0, 0, 4, 3)
    a.send(hb)
    b.send(hb)
    assert len(b.receive()) == 1 and len(a.receive()) == 1
    assert a.gate.counts == b.gate.counts == {"signed": 1}


def test_key_file_formats(tmp_path):
    (tmp_path / "hex").write_text(KEY.hex() + "\n")
    (tmp_path / "raw").write_bytes(KEY)
    (tmp_path / "pass").write_text("correct horse\n")
    assert load_key(tmp_path / "hex") == KEY
    assert load_key(tmp_path / "raw") == KEY
    assert load_key(tmp_path / "pass") == hashlib.sha256(b"correct horse").digest()
    # a passphrase of exactly 32 characters, saved without a newline, is still a passphrase
    (tmp_path / "pass32").write_bytes(b"thirty-two characters of phrase!")
    assert load_key(tmp_path / "pass32") == hashlib.sha256(b"thirty-two characters of phrase!").digest()
    (tmp_path / "pass31").write_text("thirty-one characters of phrase\n")  # 32 bytes with the newline
    assert load_key(tmp_path / "pass31") == hashlib.sha256(b"thirty-one characters of phrase").digest()
    (tmp_path / "empty").write_text("")
    with pytest.raises(KeyFileError):
        load_key(tmp_path / "empty")
    with pytest.raises(KeyFileError):
        load_key(tmp_path / "missing")
