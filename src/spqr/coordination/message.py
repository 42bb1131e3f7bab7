"""The team message: a compact versioned binary record, at most 128 bytes, signed with a
truncated HMAC-SHA256 over a team key.

Layout (little endian), 61 bytes plus plan tokens:

    magic "SQ" | version u8 | flags u8 | team u8 | player u8 | seq u32 | time u32 (ms)
    pose x, y i16 (mm) | theta i16 (1e-4 rad) | deviation u16 (mm)
    ball x, y, vx, vy i16 (mm, mm/s) | ball age u16 (10 ms)
    utilities 4 x u16 (1e-4, `ROLES` order) | role u8
    previous bid: utilities 4 x u16 | role u8 | age u16 (ms before `time`, 0: none)
    token count u8 | tokens | tag 8 bytes

The previous bid repeats what the sender's last message announced, so that a receiver that
lost that one copy still holds every bid the team assigns from (`Teammates.hear`).

A plan token carries one message of the PNP multi-robot protocol (`spqr.deliberation.pnp`):
kind u8 | peer u8 (receiver number, 0 = everyone) | seq u16 | [length u8 | transition id].
"""

from __future__ import annotations

import hashlib
import struct
from dataclasses import dataclass
from enum import IntEnum, IntFlag
from functools import lru_cache
from typing import Any, NamedTuple

from spqr.coordination.errors import CoordinationError
from spqr.coordination.roles import ROLES
from spqr.representations.coordination import Role

MAGIC = b"SQ"
VERSION = 2
MAX_BYTES = 128
TAG_BYTES = 8
BODY = struct.Struct("<2sBBBBII hhhH hhhhH 4HB 4HBH B")
MIN_BYTES = BODY.size + TAG_BYTES
TEAM_BYTE = 4  # the team's offset in the body (after magic, version, flags)
TOKEN = struct.Struct("<BBH")
ROLE_CODE = {Role.NONE: 0} | {r: i + 1 for i, r in enumerate(ROLES)}
CODE_ROLE = {c: r for r, c in ROLE_CODE.items()}
MAX_TRANSITION_ID = 32


class Flags(IntFlag):
    PENALIZED = 1
    FALLEN = 2
    BALL_SEEN = 4


PENALIZED, FALLEN, BALL_SEEN = (int(f) for f in Flags)
FLAG_SETS = tuple(Flags(bits) for bits in range(8))
"""Every combination of the flags, indexed by its bits: the very members `Flags(bits)` returns,
without its ~1.5 µs a call (each packet sent and each packet read has one)."""


class TokenKind(IntEnum):
    FIRE = 1
    ACK = 2
    BEAT = 3


@dataclass(frozen=True, slots=True)
class PlanToken:
    """One PNP synchronisation message: FIRE (with the transition id), ACK, or BEAT."""

    kind: TokenKind
    peer: int = 0
    seq: int = 0
    transition: str = ""

    @property
    def size(self) -> int:
        return TOKEN.size + (1 + len(self.transition.encode()) if self.kind is TokenKind.FIRE else 0)


class TeamMessage(NamedTuple):
    """What one robot tells its team (team frame, mm, rad, s). A named tuple: immutable
    like a frozen dataclass and built in a fifth of its time (each robot builds one a
    frame, and every packet read is one)."""

    team: int
    player: int
    seq: int
    time: float
    x: float = 0.0
    y: float = 0.0
    theta: float = 0.0
    deviation: float = 0.0
    ball_x: float = 0.0
    ball_y: float = 0.0
    ball_vx: float = 0.0
    ball_vy: float = 0.0
    ball_age: float = 655.35
    utilities: tuple[int, ...] = (0,) * len(ROLES)
    role: Role = Role.NONE
    flags: Flags = Flags(0)
    tokens: tuple[PlanToken, ...] = ()
    previous: tuple[int, ...] = ()    # the utilities of the sender's previous message
    previous_role: Role = Role.NONE
    previous_age: float = 0.0         # s before `time` that message was sent; 0: none

    @property
    def penalized(self) -> bool:
        return bool(int(self.flags) & PENALIZED)  # on ints: IntFlag's `&` builds a Flags

    @property
    def fallen(self) -> bool:
        return bool(int(self.flags) & FALLEN)


SEEN_PACKETS = 256
"""Packets whose tag and message are remembered: a broadcast is checked and read by every
teammate and by the replay in the same frame, and both are pure functions of the bytes."""


@lru_cache(maxsize=SEEN_PACKETS)
def sign(key: bytes, body: bytes) -> bytes:
    """HMAC-SHA256 of `body` (RFC 2104) truncated to `TAG_BYTES`, from the key's padded
    states hashed once (`hmac.new` hashes both pads again at every call: ~7 against ~3.5 µs)."""
    inner, outer = _pads(key)
    inner, outer = inner.copy(), outer.copy()
    inner.update(body)
    outer.update(inner.digest())
    return outer.digest()[:TAG_BYTES]


@lru_cache(maxsize=16)
def _pads(key: bytes) -> tuple[Any, Any]:
    """SHA-256 states after the inner and the outer pad of `key` (a key longer than the
    block is hashed first, as RFC 2104 says)."""
    block = hashlib.sha256().block_size
    padded = (hashlib.sha256(key).digest() if len(key) > block else key).ljust(block, b"\0")
    return (hashlib.sha256(bytes(b ^ 0x36 for b in padded)),
            hashlib.sha256(bytes(b ^ 0x5C for b in padded)))


NO_BID = (0,) * len(ROLES)
WIRE_LOW = (-32768,) * 3 + (0,) + (-32768,) * 4 + (0,) * 9
WIRE_HIGH = (32767,) * 3 + (65535,) + (32767,) * 4 + (65535,) * 9
"""The range of each rounded field of `encode`'s one pass, in wire order: pose x, y, theta
(i16), deviation (u16), the ball's x, y, vx, vy (i16), its age, the utilities and the
previous bid's (u16)."""


def encode(m: TeamMessage, key: bytes) -> bytes:
    """The signed packet; CoordinationError if it would exceed `MAX_BYTES` or a field is out
    of its range (values such as positions are clamped, identities are not). The numbers
    are rounded and clamped in one pass (a call per field cost ~1 µs, 17 fields a packet)."""
    (team, player, seq, time, x, y, theta, deviation, ball_x, ball_y, ball_vx, ball_vy, ball_age,
     utilities, role, flags, tokens, previous, previous_role, previous_age) = m
    if not (0 <= team < 256 and 0 < player < 256 and 0 <= seq < 2**32):
        raise CoordinationError(f"team message: team {team}, player {player}, seq {seq} "
                                "out of range")
    previous_ms = 0
    if previous:
        previous_ms = round(previous_age * 1000.0)
        if not 0 < previous_ms < 65536:
            previous_ms = 0
    else:
        previous = NO_BID
    if len(utilities) != len(ROLES) or len(previous) != len(ROLES) or len(tokens) > 255:
        raise CoordinationError(f"team message: {len(utilities)} utilities (expected "
                                f"{len(ROLES)}), {len(tokens)} tokens")
    numbers = (x, y, theta * 1e4, deviation, ball_x, ball_y, ball_vx, ball_vy, ball_age * 100.0,
               *utilities, *previous)
    wire = [low if v < low else high if v > high else v
            for low, high, v in zip(WIRE_LOW, WIRE_HIGH, map(round, numbers), strict=True)]
    body = BODY.pack(MAGIC, VERSION, int(flags), team, player, seq, round(time * 1000.0) % 2**32,
                     *wire[:13], ROLE_CODE[role], *wire[13:], ROLE_CODE[previous_role],
                     previous_ms, len(tokens))
    if tokens:
        body += b"".join(_token_bytes(t) for t in tokens)
    if len(body) + TAG_BYTES > MAX_BYTES:
        raise CoordinationError(f"team message: {len(body) + TAG_BYTES} bytes, limit {MAX_BYTES}")
    return body + sign(key, body)


def _token_bytes(t: PlanToken) -> bytes:
    head = TOKEN.pack(int(t.kind), t.peer, t.seq % 65536)
    if t.kind is not TokenKind.FIRE:
        return head
    tid = t.transition.encode()
    if len(tid) > MAX_TRANSITION_ID:
        raise CoordinationError(f"plan token: transition id {t.transition!r} longer than "
                                f"{MAX_TRANSITION_ID} bytes")
    return head + bytes([len(tid)]) + tid


def parse(body: bytes) -> TeamMessage:
    """The message in an authenticated body (tag removed); ValueError names what is wrong.
    The same bytes give the same (immutable) message object."""
    return _parse(bytes(body))


@lru_cache(maxsize=SEEN_PACKETS)
def _parse(body: bytes) -> TeamMessage:
    fields = BODY.unpack_from(body)
    (magic, version, flags, team, player, seq, ms, x, y, th, dev, bx, by, bvx, bvy, age) = fields[:16]
    utils, role, previous, previous_role, previous_ms, count = (
        fields[16:20], fields[20], fields[21:25], fields[25], fields[26], fields[27])
    if role not in CODE_ROLE or previous_role not in CODE_ROLE:
        raise ValueError(f"role code {role} / previous role code {previous_role}")
    if max(utils) > 10_000 or max(previous) > 10_000:
        raise ValueError(f"utility above 1: {utils}, previous {previous}")
    if player == 0:
        raise ValueError("player number 0")
    tokens, end = _parse_tokens(body, BODY.size, count) if count else ((), BODY.size)
    if end != len(body):
        raise ValueError(f"{len(body) - end} trailing bytes after {count} tokens")
    return TeamMessage(team, player, seq, ms / 1000.0, x, y, th / 1e4, dev, bx, by, bvx, bvy,
                       age / 100.0, utils, CODE_ROLE[role], FLAG_SETS[flags & 7], tokens,
                       previous if previous_ms else (), CODE_ROLE[previous_role],
                       previous_ms / 1000.0)


def _parse_tokens(body: bytes, at: int, count: int) -> tuple[tuple[PlanToken, ...], int]:
    tokens = []
    for _ in range(count):
        kind, peer, seq = TOKEN.unpack_from(body, at)
        at += TOKEN.size
        kind = TokenKind(kind)
        transition = ""
        if kind is TokenKind.FIRE:
            n = body[at]
            transition = body[at + 1:at + 1 + n].decode()
            if len(transition.encode()) != n:
                raise ValueError("truncated transition id")
            at += 1 + n
        tokens.append(PlanToken(kind, peer, seq, transition))
    return tuple(tokens), at
