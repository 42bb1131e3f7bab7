"""Team messages: the wire format, and a receiver that rejects everything not authentic,
fresh and newest, with a reason, without raising."""

import hashlib
import hmac
import struct

import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.coordination import (
    CoordinationError,
    PlanToken,
    Rejection,
    Role,
    TeamMessage,
    TeamReceiver,
    TokenKind,
)
from spqr.coordination.message import MAX_BYTES, MIN_BYTES, TAG_BYTES, Flags, encode, parse, sign

KEY = b"spqr-2005"


def message(seq=1, time=10.0, player=2, team=0, tokens=()):
    return TeamMessage(team, player, seq, time, -812.0, 340.0, 1.2345, 80.0, 120.0, -45.0, 300.0,
                       -20.0, 0.25, (1, 9000, 4500, 300), Role.STRIKER, tokens=tokens)


def receiver(**kw):
    return TeamReceiver(0, KEY, player=1, **kw)


def test_round_trip_keeps_every_field_at_wire_precision():
    m = message(tokens=(PlanToken(TokenKind.FIRE, 3, 7, "t12"), PlanToken(TokenKind.BEAT)))
    got = receiver().accept(encode(m, KEY), 10.0)
    assert got == m


def test_the_previous_bid_round_trips_and_a_message_without_one_says_none():
    m = TeamMessage(0, 2, 5, 12.5, utilities=(1, 9000, 4500, 300), role=Role.STRIKER,
                    previous=(1, 8000, 5000, 300), previous_role=Role.DEFENDER, previous_age=0.033)
    assert receiver().accept(encode(m, KEY), 12.5) == m
    first = receiver().accept(encode(message(), KEY), 10.0)
    assert first.previous == () and first.previous_age == 0.0


def test_a_plain_message_is_61_bytes_and_a_full_one_at_most_128():
    assert len(encode(message(), KEY)) == MIN_BYTES == 61
    tokens = tuple(PlanToken(TokenKind.FIRE, 2, i, "t" + "x" * 10) for i in range(4))
    assert len(encode(message(tokens=tokens), KEY)) <= MAX_BYTES


def test_a_message_that_would_exceed_128_bytes_is_refused_when_built():
    tokens = tuple(PlanToken(TokenKind.FIRE, 2, i, "x" * 30) for i in range(3))
    with pytest.raises(CoordinationError, match="limit 128"):
        encode(message(tokens=tokens), KEY)


def test_tampered_utilities_fail_the_tag():
    data = bytearray(encode(message(), KEY))
    data[34] ^= 0x40  # a utility byte
    r = receiver()
    assert r.accept(bytes(data), 10.0) is None
    assert r.rejected[Rejection.BAD_TAG] == 1 and "tampered" in r.last_reason


def test_a_packet_signed_with_another_key_fails_the_tag():
    r = receiver()
    assert r.accept(encode(message(), b"guess"), 10.0) is None
    assert r.rejected == {Rejection.BAD_TAG: 1}


@pytest.mark.parametrize("cut", [1, TAG_BYTES, 20, MIN_BYTES - 1])
def test_truncated_packets_are_rejected(cut):
    data = encode(message(tokens=(PlanToken(TokenKind.ACK, 3, 1),)), KEY)
    r = receiver()
    assert r.accept(data[:-cut], 10.0) is None
    assert sum(r.rejected.values()) == 1
    assert set(r.rejected) <= {Rejection.TOO_SHORT, Rejection.BAD_TAG}


def test_a_replayed_packet_is_rejected_and_a_newer_one_accepted():
    r = receiver()
    first = encode(message(seq=5), KEY)
    assert r.accept(first, 10.0) is not None
    assert r.accept(first, 10.1) is None
    assert r.accept(encode(message(seq=4, time=10.05), KEY), 10.1) is None
    assert r.accept(encode(message(seq=6, time=10.1), KEY), 10.1) is not None
    assert r.rejected == {Rejection.REPLAYED: 2} and r.accepted == 2


def test_a_recorded_packet_replayed_much_later_is_stale():
    r = receiver()
    old = encode(message(seq=1, time=10.0), KEY)
    assert r.accept(old, 30.0) is None
    assert r.rejected == {Rejection.STALE: 1}


def test_a_robot_that_restarts_after_a_silence_is_heard_again():
    r = receiver(restart_after=2.0)
    assert r.accept(encode(message(seq=900, time=10.0), KEY), 10.0)
    assert r.accept(encode(message(seq=1, time=11.0), KEY), 11.0) is None  # too soon: a replay
    assert r.accept(encode(message(seq=1, time=13.0), KEY), 13.0) is not None


def test_a_foreign_team_is_named_as_such():
    r = receiver()
    assert r.accept(encode(message(team=1), KEY), 10.0) is None
    assert r.rejected == {Rejection.FOREIGN_TEAM: 1} and "another team" in r.last_reason


def test_our_own_echo_is_ignored():
    r = receiver()
    assert r.accept(encode(message(player=1), KEY), 10.0) is None
    assert r.rejected == {Rejection.OWN: 1}


def test_bad_magic_and_version_are_rejected():
    data = encode(message(), KEY)
    r = receiver()
    assert r.accept(b"XX" + data[2:], 10.0) is None
    assert r.accept(data[:2] + b"\x09" + data[3:], 10.0) is None
    assert r.rejected == {Rejection.BAD_MAGIC: 1, Rejection.BAD_VERSION: 1}


def signed(body: bytes) -> bytes:
    return body + hmac.new(KEY, body, hashlib.sha256).digest()[:TAG_BYTES]


def test_an_authentic_but_inconsistent_layout_is_malformed():
    body = encode(message(), KEY)[:-TAG_BYTES]
    r = receiver()
    assert r.accept(signed(body[:-1] + b"\x02"), 10.0) is None  # claims 2 tokens, has none
    assert r.accept(signed(body + b"\x00"), 10.0) is None          # trailing byte
    assert r.rejected == {Rejection.MALFORMED: 2}


@given(st.binary(max_size=200))
def test_the_receiver_never_raises_on_arbitrary_bytes(data):
    r = receiver()
    assert r.accept(data, 10.0) is None
    assert sum(r.rejected.values()) == 1


@given(st.binary(min_size=MIN_BYTES - TAG_BYTES, max_size=MAX_BYTES - TAG_BYTES))
def test_the_parser_of_authentic_bodies_fails_only_with_value_errors(body):
    r = receiver()
    r.accept(signed(b"SQ\x01" + body[3:]), 10.0)  # passes magic and the tag: reaches the parser
    assert r.accepted + sum(r.rejected.values()) == 1


@given(st.integers(0, MIN_BYTES + 14), st.integers(1, 255))
def test_any_flipped_byte_is_rejected(index, flip):
    data = bytearray(encode(message(tokens=(PlanToken(TokenKind.FIRE, 3, 2, "t4"),)), KEY))
    index %= len(data)
    data[index] ^= flip
    r = receiver()
    assert r.accept(bytes(data), 10.0) is None


def message_of(**fields):
    """A TeamMessage of the drawn fields, the others at their defaults (hypothesis would
    draw every field of a named tuple it builds directly, out-of-range ones too)."""
    return TeamMessage(**fields)


@given(st.builds(
    message_of, team=st.just(0), player=st.integers(2, 255), seq=st.integers(0, 2**32 - 1),
    time=st.just(10.0), x=st.integers(-3000, 3000).map(float), y=st.integers(-2000, 2000).map(float),
    utilities=st.tuples(*[st.integers(0, 10_000)] * 4), role=st.sampled_from(list(Role)),
    tokens=st.lists(st.builds(PlanToken, kind=st.sampled_from(list(TokenKind)), peer=st.integers(0, 4),
                              seq=st.integers(0, 65535)), max_size=10).map(tuple)))
def test_what_is_encoded_is_decoded(m):
    m = m._replace(tokens=tuple(PlanToken(t.kind, t.peer, t.seq,
                                          "t1" if t.kind is TokenKind.FIRE else "")
                                for t in m.tokens))
    assert parse(encode(m, KEY)[:-TAG_BYTES]) == m


@given(st.binary(min_size=0, max_size=100), st.binary(min_size=0, max_size=128))
def test_the_tag_is_the_truncated_hmac_sha256_of_the_body(key, body):
    assert sign(key, body) == hmac.new(key, body, hashlib.sha256).digest()[:TAG_BYTES]


def wire_body(m: TeamMessage) -> bytes:
    """The body as the module docstring's layout reads, field by field: each number rounded
    half to even and clamped to its type's range."""
    def i16(v):
        return min(max(round(v), -32768), 32767)

    def u16(v):
        return min(max(round(v), 0), 65535)

    previous = m.previous or (0, 0, 0, 0)
    previous_ms = round(m.previous_age * 1000.0) if m.previous else 0
    code = {Role.NONE: 0, Role.GOALKEEPER: 1, Role.STRIKER: 2, Role.DEFENDER: 3, Role.SUPPORTER: 4}
    return struct.pack("<2sBBBBII hhhH hhhhH 4HB 4HBH B", b"SQ", 2, int(m.flags), m.team, m.player,
                       m.seq, round(m.time * 1000.0) % 2**32, i16(m.x), i16(m.y),
                       i16(m.theta * 1e4), u16(m.deviation), i16(m.ball_x), i16(m.ball_y),
                       i16(m.ball_vx), i16(m.ball_vy), u16(m.ball_age * 100.0),
                       *map(u16, m.utilities), code[m.role], *map(u16, previous),
                       code[m.previous_role], previous_ms if 0 < previous_ms < 65536 else 0, 0)


wide = st.floats(-5e4, 5e4, allow_nan=False)


@given(st.builds(
    message_of, team=st.integers(0, 255), player=st.integers(1, 255),
    seq=st.integers(0, 2**32 - 1), time=st.floats(0, 5e6), x=wide, y=wide,
    theta=st.floats(-4.0, 4.0), deviation=st.floats(-10.0, 7e4), ball_x=wide, ball_y=wide,
    ball_vx=wide, ball_vy=wide, ball_age=st.floats(0.0, 700.0),
    utilities=st.tuples(*[st.integers(0, 10_000)] * 4), role=st.sampled_from(list(Role)),
    flags=st.integers(0, 7).map(Flags),
    previous=st.sampled_from([(), (1, 9000, 4500, 300)]),
    previous_role=st.sampled_from(list(Role)), previous_age=st.floats(0.0, 80.0)))
def test_the_packet_is_the_documented_layout_field_by_field(m):
    assert encode(m, KEY) == signed(wire_body(m))
